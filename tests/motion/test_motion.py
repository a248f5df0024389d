"""Built-in and measured motions: analytic derivatives, spline differentiation, filtering."""

from __future__ import annotations

import numpy as np
import pytest

from humanbody.exceptions import InvalidMeasurement, TrajectoryError
from humanbody.motion.motion import differentiate, lowpass, minimum_jerk, motion_from_trajectory
from humanbody.motion.trajectory import Trajectory
from humanbody.spine.analysis import SPINE_JOINTS, spine_motion


def test_minimum_jerk_endpoints_and_derivatives():
    """0 -> 45 deg in 1 s at 1 kHz: rest at both ends; v, a match finite differences.

    The thesis's 45 deg are absolute angles (every element ends 45 deg from the vertical), so the
    relative joints end at (45, 0, 0) deg: the trunk turns, neck and head stay in line with it
    (tests/spine/test_spine_dynamics.py checks the absolute angles from Pinocchio's frames).
    """
    m = spine_motion()
    assert m.q.shape == (1001, 3)
    np.testing.assert_allclose(m.q[0], 0)
    np.testing.assert_allclose(m.q[-1], np.radians([45.0, 0.0, 0.0]), atol=1e-15)
    np.testing.assert_allclose(m.v[[0, -1]], 0, atol=1e-15)
    np.testing.assert_allclose(m.a[[0, -1]], 0, atol=1e-12)
    # Peak velocity of a minimum-jerk move is 1.875 * amplitude / duration.
    assert m.v[:, 0].max() == pytest.approx(1.875 * np.radians(45), rel=1e-6)
    dt = m.t[1] - m.t[0]
    np.testing.assert_allclose(np.gradient(m.q[:, 0], dt)[1:-1], m.v[1:-1, 0], atol=1e-5)


def test_spline_derivatives_are_accurate_at_the_ends():
    """Quintic-spline derivatives of sampled min-jerk angles: velocity 1e-6, acceleration 1e-3
    of their peaks, including the first and last samples."""
    m = minimum_jerk(("j",), (0.0,), (45.0,), duration=1.0, rate=1000.0)
    v, a = differentiate(m.t, m.q)
    assert np.abs(v - m.v).max() <= 1e-6 * np.abs(m.v).max()
    assert np.abs(a - m.a).max() <= 1e-3 * np.abs(m.a).max()
    assert abs(a[0, 0] - m.a[0, 0]) <= 1e-3 * np.abs(m.a).max()


@pytest.mark.parametrize("times", ["uniform", "jittered"])
def test_a_long_record_in_windows_gives_the_whole_records_spline(times, monkeypatch):
    """Above SPLINE_WINDOW samples the spline is fitted window by window with SPLINE_OVERLAP
    samples beyond each side: the derivatives are those of scipy's spline through the whole
    record (to 1e-13 of their peaks; bit for bit in practice), at the windows' seams too, and a
    quintic polynomial's derivatives are exact."""
    from scipy.interpolate import make_interp_spline

    from humanbody.motion import motion

    monkeypatch.setattr(motion, "SPLINE_WINDOW", 1000)  # 12 windows, and a short last one
    rng = np.random.default_rng(3)
    n = 11_500
    steps = rng.uniform(0.5, 1.5, n) if times == "jittered" else np.ones(n)
    t = np.cumsum(steps) / 1000
    q = np.column_stack(
        [
            np.cumsum(rng.normal(size=n)) * 1e-3 + 1e-4 * rng.normal(size=n),  # rough
            np.sin(7 * t),
            0.3 * t**5 - t**3 + 2 * t,  # a quintic: its spline is itself
        ]
    )
    v, a = differentiate(t, q)
    whole = make_interp_spline(t, q, k=5, axis=0)
    for got, nu in ((v, 1), (a, 2)):
        expect = whole.derivative(nu)(t)
        np.testing.assert_allclose(got, expect, rtol=0, atol=1e-13 * np.abs(expect).max())
    exact_a = 6 * t**3 - 6 * t
    np.testing.assert_allclose(v[:, 2], 1.5 * t**4 - 3 * t**2 + 2, rtol=1e-9)
    np.testing.assert_allclose(a[:, 2], exact_a, rtol=1e-7, atol=1e-9 * np.abs(exact_a).max())
    seams = np.arange(1000, n, 1000)
    assert np.all(np.isfinite(v[seams])) and np.all(np.isfinite(a[seams - 1]))


def test_given_derivatives_are_kept():
    """JOINT_v / JOINT_a values given in the file are used as given."""
    t = np.linspace(0, 1, 11)
    q = np.column_stack([t**2])
    vel = np.full((11, 1), 7.0)
    traj = Trajectory(t, ("j",), q, vel, None)
    m = motion_from_trajectory(traj)
    np.testing.assert_array_equal(m.v, 7.0)
    np.testing.assert_allclose(m.a, 2.0, atol=1e-9)


def test_lowpass_is_zero_lag():
    """A 1 Hz sine passes a 10 Hz zero-lag filter without phase shift; 100 Hz noise is cut."""
    t = np.arange(0, 2, 0.001)
    clean = np.sin(2 * np.pi * t)[:, None]
    noisy = clean + 0.05 * np.sin(2 * np.pi * 100 * t)[:, None]
    out = lowpass(t, noisy, 10.0)
    assert np.abs(out - clean)[200:-200].max() < 2e-3


@pytest.mark.parametrize(
    ("t", "cutoff", "words"),
    [
        (np.array([0, 0.1, 0.3, 0.4]), 1.0, "evenly spaced"),
        (np.arange(0, 1, 0.01), 60.0, "Nyquist"),
        (np.arange(0, 0.1, 0.01), 10.0, "samples"),
    ],
)
def test_lowpass_refuses_bad_input(t, cutoff, words):
    """Uneven sampling, a cutoff above Nyquist and too-short records are refused."""
    with pytest.raises(TrajectoryError, match=words):
        lowpass(t, np.zeros((len(t), 1)), cutoff)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [({"duration": 0.0}, "duration"), ({"rate": 100.0}, "rate"), ({"end": (400.0,)}, "amplitude")],
)
def test_bad_motion_parameters(kwargs, field):
    """Duration, rate and amplitude outside their ranges name the parameter."""
    end = kwargs.pop("end", (45.0,))
    with pytest.raises(InvalidMeasurement) as err:
        minimum_jerk(("j",), (0.0,), end, **kwargs)
    assert err.value.name == field


def test_return_motion_mirrors_out_motion():
    """The return motion is the out motion reversed in time."""
    out, back = spine_motion(), spine_motion(returning=True)
    np.testing.assert_allclose(back.q, out.q[::-1], atol=1e-15)
    np.testing.assert_allclose(back.a, out.a[::-1], atol=1e-9)
    assert back.joints == SPINE_JOINTS
