"""Joint motions with velocities and accelerations: built-in minimum-jerk, or measured.

Measured angles are differentiated with a quintic interpolating spline (scipy's
``make_interp_spline``, not-a-knot ends): its derivatives are analytic, handle uneven sampling,
and keep their accuracy at both ends of the record, where central differences lose an order.
Noisy records should be low-pass filtered first (zero-lag Butterworth, ``scipy.signal``
``butter`` + ``sosfiltfilt``), because any differentiation amplifies noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from humanbody.exceptions import InvalidMeasurement, TrajectoryError
from humanbody.motion.trajectory import Trajectory

#: Accepted built-in motion parameters.
DURATION_RANGE_S = (0.01, 60.0)
RATE_RANGE_HZ = (1000.0, 100000.0)
AMPLITUDE_RANGE_DEG = (-180.0, 180.0)

#: Shortest time step a measured record may have [s] (1 MHz sampling). Motion capture and
#: inertial sensors sample at 1 Hz to about 10 kHz; the quintic spline divides by up to the
#: fifth power of the step, which overflows to inf and NaN below about 1e-61 s.
MIN_TIME_STEP_S = 1e-6


@dataclass(frozen=True)
class Motion:
    """Joint angles, velocities and accelerations over time.

    Attributes:
        t: (N,) times [s].
        joints: Joint names, one per column.
        q: (N, n) angles [rad].
        v: (N, n) angular velocities [rad/s].
        a: (N, n) angular accelerations [rad/s^2].
        base_q: (N, 7) a floating base's pose as Pinocchio's free flyer takes it: x, y, z [m]
            and the unit quaternion qx, qy, qz, qw of the root in the world; None without.
        base_v: (N, 6) its velocity as the free flyer's: linear [m/s] then angular [rad/s],
            both in the root's axes.
        base_a: (N, 6) its acceleration, the time derivative of ``base_v``'s components.
    """

    t: npt.NDArray[np.float64]
    joints: tuple[str, ...]
    q: npt.NDArray[np.float64]
    v: npt.NDArray[np.float64]
    a: npt.NDArray[np.float64]
    base_q: npt.NDArray[np.float64] | None = None
    base_v: npt.NDArray[np.float64] | None = None
    base_a: npt.NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        for arr in (self.t, self.q, self.v, self.a, self.base_q, self.base_v, self.base_a):
            if arr is not None:
                arr.setflags(write=False)

    def with_joints(self, joints: tuple[str, ...]) -> Motion:
        """This motion over ``joints``, in that order; joints it lacks stay at 0 (angle,
        velocity and acceleration), joints not named are dropped."""
        n = len(self.t)
        cols = [self.joints.index(j) if j in self.joints else None for j in joints]

        def pick(x: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
            out = np.zeros((n, len(joints)))
            for c, src in enumerate(cols):
                if src is not None:
                    out[:, c] = x[:, src]
            return out

        return Motion(
            np.array(self.t),
            tuple(joints),
            pick(self.q),
            pick(self.v),
            pick(self.a),
            self.base_q,
            self.base_v,
            self.base_a,
        )


def minimum_jerk(
    joints: tuple[str, ...],
    start_deg: tuple[float, ...],
    end_deg: tuple[float, ...],
    *,
    duration: float = 1.0,
    rate: float = 1000.0,
) -> Motion:
    """Minimum-jerk motion from ``start`` to ``end`` with analytic derivatives.

    .. math:: q(t) = q_0 + (q_1 - q_0)(10 s^3 - 15 s^4 + 6 s^5), \\quad s = t / T

    Args:
        joints: Joint names.
        start_deg: Start angles [deg].
        end_deg: End angles [deg].
        duration: Duration T [s].
        rate: Sampling rate [Hz]; the motion has round(T * rate) + 1 samples.

    Raises:
        InvalidMeasurement: duration, rate or an amplitude outside its accepted range.
    """
    for name, value, (lo, hi), unit in (
        ("duration", duration, DURATION_RANGE_S, "s"),
        ("rate", rate, RATE_RANGE_HZ, "Hz"),
    ):
        if not (np.isfinite(value) and lo <= value <= hi):
            raise InvalidMeasurement(name, value, lo, hi, unit)
    for name, values in (("start", start_deg), ("amplitude", end_deg)):
        for value in values:
            lo, hi = AMPLITUDE_RANGE_DEG
            if not (np.isfinite(value) and lo <= value <= hi):
                raise InvalidMeasurement(name, value, lo, hi, "deg")
    n = round(duration * rate) + 1
    t = np.linspace(0.0, duration, n)
    s = (t / duration)[:, None]
    q0, dq = np.radians(start_deg)[None, :], np.radians(np.subtract(end_deg, start_deg))[None, :]
    q = q0 + dq * (10 * s**3 - 15 * s**4 + 6 * s**5)
    v = dq * (30 * s**2 - 60 * s**3 + 30 * s**4) / duration
    a = dq * (60 * s - 180 * s**2 + 120 * s**3) / duration**2
    return Motion(t, tuple(joints), q, v, a)


def is_uniform(t: npt.NDArray[np.float64], rtol: float = 1e-6) -> bool:
    """True when the samples are evenly spaced (within ``rtol`` of the mean step)."""
    steps = np.diff(t)
    return bool(steps.size == 0 or np.all(np.abs(steps - steps.mean()) <= rtol * steps.mean()))


def lowpass(
    t: npt.NDArray[np.float64], x: npt.NDArray[np.float64], cutoff_hz: float, order: int = 4
) -> npt.NDArray[np.float64]:
    """Zero-lag Butterworth low-pass filter along axis 0 (forward-backward, ``sosfiltfilt``).

    Raises:
        TrajectoryError: Uneven sampling, too few samples, or a cutoff at or above Nyquist.
    """
    if not is_uniform(t):
        steps = np.diff(t)
        median = float(np.median(steps))
        k = int(np.argmax(np.abs(steps - median)))
        raise TrajectoryError(
            "filter",
            f"t (sample {k + 2}, t = {float(t[k + 1]):.6g} s)",
            f"step {steps[k]:.6g} s against the median step {median:.6g} s: low-pass "
            "filtering needs evenly spaced samples (an OpenSim file's times are taken as "
            "even where they agree with one rate to their printed precision)",
        )
    fs = 1.0 / float(np.mean(np.diff(t)))
    if not 0 < cutoff_hz < fs / 2:
        raise TrajectoryError(
            "filter", "cutoff", f"{cutoff_hz} Hz not in (0, {fs / 2:.6g}) Hz (Nyquist)"
        )
    from scipy.signal import butter, sosfiltfilt  # imported when used: fk needs neither

    sos = butter(order, cutoff_hz, fs=fs, output="sos")
    padlen = 3 * (2 * len(sos) + 1)
    if len(t) <= padlen:
        raise TrajectoryError(
            "filter", "t", f"{len(t)} samples; filtering needs more than {padlen}"
        )
    return sosfiltfilt(sos, x, axis=0)


#: Samples a window of ``differentiate``'s spline on a long record, and the samples it is
#: fitted on beyond each side.
SPLINE_WINDOW, SPLINE_OVERLAP = 65_536, 128


def differentiate(
    t: npt.NDArray[np.float64], q: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """First and second time derivatives of ``q`` (N, n) by a quintic interpolating spline.

    Records shorter than six samples use the highest spline degree they allow; a single sample
    has zero derivatives. A record longer than ``SPLINE_WINDOW`` (plus twice the overlap) is
    differentiated in windows of ``SPLINE_WINDOW`` samples, each fitted on ``SPLINE_OVERLAP``
    more samples on either side: the interpolating spline's dependence on a sample decays by a
    factor of about 0.43 a sample (the quintic B-spline interpolation filter's largest pole,
    -0.4306: Unser, Aldroubi and Eden 1993, "B-spline signal processing: Part I - Theory"), so
    the samples beyond a window's overlap weigh less than 0.43^128 = 1e-47 in it, and the
    derivatives are the whole record's spline's to rounding (bit for bit on noise, jittered
    times, the benchmark's 10^6-sample motion and a real IK output of AddBiomechanics), in a
    fixed amount of memory: scipy's banded collocation matrix for 10^6 samples alone is 128 MB.
    """
    if len(t) == 1:
        return np.zeros_like(q), np.zeros_like(q)
    k = min(5, len(t) - 1)
    from scipy.interpolate import make_interp_spline

    n = len(t)
    window = n if n <= SPLINE_WINDOW + 2 * SPLINE_OVERLAP else SPLINE_WINDOW  # one, or windows
    v, a = np.empty_like(q, dtype=float), np.empty_like(q, dtype=float)
    for lo in range(0, n, window):
        hi = min(lo + window, n)
        fit = slice(max(0, lo - SPLINE_OVERLAP), min(n, hi + SPLINE_OVERLAP))
        spline = make_interp_spline(t[fit], q[fit], k=k, axis=0)
        v[lo:hi] = spline.derivative(1)(t[lo:hi])
        a[lo:hi] = spline.derivative(2)(t[lo:hi]) if k >= 2 else 0.0
    return v, a


def base_motion(
    t: npt.NDArray[np.float64], pose: npt.NDArray[np.float64]
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """A floating base's free-flyer configuration, velocity and acceleration from its pose.

    The six pose coordinates (x, y, z [m], roll, pitch, yaw [rad], R = Rz(yaw) Ry(pitch)
    Rx(roll), continuous over time) are differentiated by the quintic spline of
    ``differentiate``; the angles' rates become the angular velocity through the RPY Jacobian
    (``pin.rpy.computeRpyJacobian``, singular at pitch = +-90 deg) and its time derivative:
    omega = E(rpy) rpy', omega' = E rpy'' + E' rpy' in world axes. With R the root's rotation,
    the free flyer's velocity is (R^T p', R^T omega) and its acceleration
    (R^T p'' - w x v, R^T omega'), w and v its own angular and linear parts.

    Returns:
        ((N, 7) x, y, z, qx, qy, qz, qw; (N, 6) velocities; (N, 6) accelerations).
    """
    import pinocchio as pin

    d1, d2 = differentiate(t, pose)
    n = len(t)
    q7, v6, a6 = np.empty((n, 7)), np.empty((n, 6)), np.empty((n, 6))
    world = pin.ReferenceFrame.WORLD
    for k in range(n):
        rpy, rate, rate2 = pose[k, 3:], d1[k, 3:], d2[k, 3:]
        rot = pin.rpy.rpyToMatrix(*rpy)
        jac = pin.rpy.computeRpyJacobian(rpy, world)
        djac = pin.rpy.computeRpyJacobianTimeDerivative(rpy, rate, world)
        omega = rot.T @ (jac @ rate)
        linear = rot.T @ d1[k, :3]
        q7[k] = pin.SE3ToXYZQUAT(pin.SE3(rot, pose[k, :3]))
        v6[k] = np.r_[linear, omega]
        a6[k] = np.r_[
            rot.T @ d2[k, :3] - np.cross(omega, linear), rot.T @ (jac @ rate2 + djac @ rate)
        ]
    return q7, v6, a6


def motion_from_trajectory(traj: Trajectory, *, cutoff_hz: float | None = None) -> Motion:
    """A Motion from measured angles: optional zero-lag filtering, then spline derivatives.

    Velocities and accelerations the trajectory carries (``JOINT_v``, ``JOINT_a`` columns) are
    used as given; the others are computed. A floating base's pose (``Trajectory.base``) is
    filtered alike and becomes the free flyer's ``base_q``, ``base_v``, ``base_a``
    (``base_motion``).

    Raises:
        TrajectoryError: A time step shorter than ``MIN_TIME_STEP_S``, or derivatives that are
            not finite.
    """
    steps = np.diff(traj.t)
    if steps.size and not steps.min() >= MIN_TIME_STEP_S:
        k = int(np.argmin(steps))
        raise TrajectoryError(
            "angles",
            "t",
            f"time step {steps[k]:.6g} s (from t={float(traj.t[k])!r} s) is shorter than "
            f"{MIN_TIME_STEP_S:g} s, the shortest step differentiated (1 MHz sampling)",
        )
    q = np.asarray(traj.angles, dtype=float)
    if cutoff_hz is not None:
        q = lowpass(traj.t, q, cutoff_hz)
    v, a = differentiate(traj.t, q)
    if traj.velocities is not None:
        v = np.where(np.isnan(traj.velocities), v, traj.velocities)
    if traj.accelerations is not None:
        a = np.where(np.isnan(traj.accelerations), a, traj.accelerations)
    base: tuple[npt.NDArray[np.float64] | None, ...] = (None, None, None)
    if traj.base is not None:
        pose = np.asarray(traj.base, dtype=float)
        if cutoff_hz is not None:
            pose = lowpass(traj.t, pose, cutoff_hz)
        base = base_motion(np.asarray(traj.t), pose)
    for name, values in (("velocities", v), ("accelerations", a), ("base", base[2])):
        if values is not None and not np.all(np.isfinite(values)):
            raise TrajectoryError("angles", name, "not finite after differentiation")
    return Motion(np.array(traj.t), traj.joints, q, v, a, *base)
