"""ik and id results as pictures (reports.lab_figures): the files written, axis labels from the
one table of names (reports.style.LABELS), one line per series given, the gait cycle from the
plates' vertical force."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import itertools

import numpy as np
import pytest

from humanbody.motion.ik import IKResult, Marker, MarkerSet
from humanbody.reports import lab_figures as lf
from humanbody.reports.style import LABELS, caption_of

#: These tests draw the figures they check (tests/conftest.py writes the others undrawn).
pytestmark = pytest.mark.drawn_figures

JOINTS = ("hip_flexion_r", "hip_adduction_r", "knee_flexion_r", "ankle_dorsiflexion_r")
MARKERS = ("R.ASIS", "R.Thigh", "R.Knee", "R.Heel")


def _ik(n: int = 40, floating: bool = True) -> IKResult:
    """An IK result of ``n`` frames: sines for angles, a base drifting forward, marker errors
    of a few mm with the knee's the largest, one frame without markers."""
    t = np.linspace(0.0, 1.0, n)
    angles = np.column_stack([np.sin(2 * np.pi * t + k) * 0.3 for k in range(len(JOINTS))])
    errors = np.column_stack([0.002 + 0.001 * k + 0.001 * np.sin(t * 7 + k) for k in range(4)])
    errors[n // 2, 2] = 0.03  # the knee, at mid-trial
    errors[3] = np.nan  # a frame without markers
    used = np.full(n, len(MARKERS))
    used[3] = 0
    rms = np.sqrt(np.mean(errors**2, axis=1))  # NaN in the frame without markers
    largest = np.max(errors, axis=1)
    worst = tuple(
        "" if u == 0 else MARKERS[int(np.nanargmax(e))] for u, e in zip(used, errors, strict=True)
    )
    base = np.column_stack([t, 0 * t, 0.9 + 0 * t, 0 * t, 0.02 * t, 0 * t]) if floating else None
    marker_set = MarkerSet(tuple(Marker(m, "root", (0.0, 0.0, 0.0)) for m in MARKERS), "test")
    return IKResult(
        t,
        JOINTS,
        angles,
        np.zeros((n, 7)),
        base,
        errors,
        rms,
        largest,
        worst,
        used,
        marker_set,
        floating,
        "walk.trc",
    )


@pytest.mark.parametrize("where", [0.02, 0.5, 0.98])
def test_the_worst_markers_name_stays_inside_its_panel_wherever_the_peak_is(where):
    """The largest error's annotation is drawn inside the panel, also for a peak near the
    trial's end (it ran into the legend beside the panel on a 10 s run, peak at 8.9 s)."""
    import dataclasses

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.text import Annotation

    res = _ik(200)
    k = round(where * (len(res.t) - 1))
    largest = np.array(res.max_error)
    largest[k] = 0.05
    worst = list(res.worst_marker)
    worst[k] = "R.Heel"
    res = dataclasses.replace(res, max_error=largest, worst_marker=tuple(worst))
    fig = lf.marker_error_figure(res)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    top = fig.axes[0]
    (note,) = [c for c in top.get_children() if isinstance(c, Annotation)]
    assert note.get_text().startswith("R.Heel: 50.0 mm")
    inner, box = top.get_window_extent(renderer), note.get_window_extent(renderer)
    assert inner.x0 <= box.x0 and box.x1 <= inner.x1, (box, inner)


def test_forty_markers_bars_keep_their_names_apart():
    """The bars' panel grows with the markers: 40 markers' names (Hamner's full-body set has
    39) do not overlap (they did, at a fixed 2.9 in panel)."""
    import dataclasses

    from matplotlib.backends.backend_agg import FigureCanvasAgg

    res = _ik(30)
    names = [f"M{k:02d}.Marker" for k in range(40)]
    errors = np.tile(np.linspace(0.002, 0.05, 40), (30, 1))
    res = dataclasses.replace(
        res,
        marker_errors=errors,
        marker_set=MarkerSet(tuple(Marker(m, "root", (0.0, 0.0, 0.0)) for m in names), "t"),
    )
    fig = lf.marker_error_figure(res)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    renderer = canvas.get_renderer()
    labels = [t for t in fig.axes[1].get_yticklabels() if t.get_text()]
    assert len(labels) == 40
    boxes = sorted((t.get_window_extent(renderer) for t in labels), key=lambda b: b.y0)
    assert all(low.y1 <= high.y0 for low, high in itertools.pairwise(boxes))


def _data_lines(ax):  # type: ignore[no-untyped-def]
    """The lines of a panel that carry data (not the zero line or event marks)."""
    return [line for line in ax.get_lines() if len(line.get_xdata()) > 2]


def test_ik_figures_write_angles_and_marker_errors(tmp_path):
    """Two PNGs beside the angles file; one line per joint angle in its group's panel, the
    base's six in two panels; labels from the table; the worst marker named at its peak."""
    res = _ik()
    written = lf.ik_figures(res, tmp_path / "angles")
    assert [p.name for p in written] == ["angles.png", "angles_marker_errors.png"]
    assert written == lf.ik_figure_paths(tmp_path / "angles")
    assert all(p.stat().st_size > 10_000 for p in written)
    fig = lf.angles_figure(res)
    panels = [ax for ax in fig.axes if ax.get_visible()]
    assert len(panels) == 5  # hip, knee, ankle, pelvis orientation, pelvis position
    assert [len(_data_lines(ax)) for ax in panels] == [2, 1, 1, 3, 3]
    hip = panels[0]
    np.testing.assert_allclose(hip.get_lines()[0].get_ydata(), np.degrees(res.angles[:, 0]))
    assert {ax.get_ylabel() for ax in panels[:3]} == {LABELS["joint_angle"]}
    assert panels[3].get_ylabel() == LABELS["base_rotation"]
    assert panels[4].get_ylabel() == LABELS["base_position"]
    assert hip.get_legend() is not None and panels[1].get_legend() is None  # one series
    assert panels[1].get_title() == "knee flexion (right)"
    assert "\n" not in fig.get_suptitle() and "39 of 40 frames" in caption_of(fig)

    errors = lf.marker_error_figure(res)
    over_time = errors.axes[0]
    assert len(_data_lines(over_time)) == 2  # RMS and largest
    assert over_time.get_ylabel() == LABELS["marker_error"]
    assert any("R.Knee: 30.0 mm" in t.get_text() for t in over_time.texts)
    bars = errors.axes[1]
    assert len(bars.patches) == len(MARKERS)
    assert bars.get_yticklabels()[-1].get_text() == "R.Knee"  # the worst on top
    assert "gaps" in caption_of(errors)


def test_ik_figures_without_a_floating_base(tmp_path):
    fig = lf.angles_figure(_ik(floating=False))
    assert len([ax for ax in fig.axes if ax.get_visible()]) == 3


def _stance(t_end: float = 2.5):  # type: ignore[no-untyped-def]
    """A plate's vertical force: on 0-0.3 s, 0.8-1.6 s and from 2.0 s (strikes at 0.8, 2.0)."""
    t = np.linspace(0.0, t_end, 1001)
    on = (t < 0.3) | ((t > 0.8) & (t < 1.6)) | (t > 2.0)
    return t, np.where(on, 700.0, 0.0)


def _id_columns(t):  # type: ignore[no-untyped-def]
    names = [
        "root_tx_force",
        "root_ty_force",
        "root_tz_force",
        "root_rx_moment",
        "root_ry_moment",
        "root_rz_moment",
        "hip_flexion_r_moment",
        "knee_flexion_r_moment",
        "ankle_dorsiflexion_r_moment",
        "toe_extension_r_moment",
    ]
    cols = {n: np.sin(t * (k + 1)) for k, n in enumerate(names)}
    cols["toe_extension_r_moment"] = 1e-11 * np.sin(t)  # a massless toe's round-off
    return cols


def test_foot_events_interpolate_the_threshold_crossings():
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0])
    fz = np.array([0.0, 40.0, 100.0, 10.0, 0.0])
    strikes, offs = lf.foot_events(t, fz, threshold=20.0)
    np.testing.assert_allclose(strikes, [0.5])
    np.testing.assert_allclose(offs, [2.0 + 80 / 90])


def test_id_figures_over_time_and_over_the_gait_cycle(tmp_path):
    """Moments over time (residual forces and moments apart, N/kg and N m/kg), the stance
    shaded and the strikes marked; one gait cycle from 0.8 to 2.0 s, its toe-off at 67 %; a
    round-off series drawn as zero and said so."""
    t = np.linspace(0.0, 2.5, 151)
    cols = _id_columns(t)
    written = lf.id_figures(t, cols, tmp_path / "id", True, _stance())
    assert [p.name for p in written] == ["id.png", "id_gait_cycle.png"]
    assert written == lf.id_figure_paths(tmp_path / "id")
    fig = lf.moments_figure(t, cols, True, _stance())
    panels = [ax for ax in fig.axes if ax.get_visible()]
    titles = [ax.get_title() for ax in panels]
    assert titles[0] == "hip flexion (right)"
    assert "residual forces on the pelvis" in titles and "residual moments on the pelvis" in titles
    series = {ax.get_title(): len(_data_lines(ax)) for ax in panels}
    assert series["residual forces on the pelvis"] == 3
    assert sum(series.values()) == len(cols)  # one line per column given
    by_title = dict(zip(titles, panels, strict=True))
    assert by_title["residual forces on the pelvis"].get_ylabel() == LABELS["residual_force_per_kg"]
    assert by_title["hip flexion (right)"].get_ylabel() == LABELS["joint_moment_per_kg"]
    toe = next(ax for ax in panels if ax.get_title().startswith("toe extension"))
    assert "zero" in toe.get_title() and not np.any(_data_lines(toe)[0].get_ydata())
    assert len(panels[0].patches) == 3  # three stance phases shaded
    cycle = lf.cycle_figure(t, cols, True, _stance())
    cpanels = [ax for ax in cycle.axes if ax.get_visible()]
    assert len(cpanels) == 4  # no residuals over the cycle
    assert cpanels[0].get_xlabel() == "" or cpanels[-1].get_xlabel() == LABELS["gait_cycle"]
    (hip,) = _data_lines(cpanels[0])
    assert len(hip.get_xdata()) == lf.CYCLE_POINTS
    np.testing.assert_allclose(hip.get_ydata()[[0, -1]], np.sin([0.8 * 7, 2.0 * 7]), atol=2e-3)
    assert "toe-off (67 %)" in caption_of(cycle)


def _treadmill(cycles: int, period: float = 0.7, stance: float = 0.38):  # type: ignore[no-untyped-def]
    """A plate under the foot at every step: strikes every ``period`` s from 0.2 s, each
    stance lasting ``stance`` of the cycle but for a longer second one (toe-offs apart)."""
    t = np.linspace(0.0, 0.2 + period * (cycles + 0.5), 20_001)
    strikes = 0.2 + period * np.arange(cycles + 1)
    share = np.full(cycles + 1, stance)
    share[1] = stance + 0.04
    on = np.zeros_like(t, dtype=bool)
    for s, f in zip(strikes, share, strict=True):
        on |= (t >= s) & (t < s + f * period)
    return (t, np.where(on, 900.0, 0.0)), strikes, share


@pytest.mark.parametrize("cycles", [2, 13])
def test_many_gait_cycles_give_each_thin_their_mean_bold_and_one_legend_entry_a_coordinate(
    cycles,
):
    """A treadmill trial's cycles: per coordinate one thin line a cycle, the mean over the
    cycles bold (from three cycles with a band of one standard deviation), the legend one
    entry a coordinate; the mean toe-off dashed, their range shaded; the layout holds."""
    import warnings

    from matplotlib.collections import PolyCollection

    from humanbody.files import render_figure

    stance, strikes, share = _treadmill(cycles)
    t = stance[0]
    cols = {
        "hip_flexion_r_moment": np.sin(3 * t),
        "hip_adduction_r_moment": np.cos(2 * t),
        "knee_flexion_r_moment": t**2,
    }
    fig = lf.cycle_figure(t, cols, True, stance)
    hip, knee = (ax for ax in fig.axes if ax.get_visible())
    assert hip.get_title() == "hip" and knee.get_title() == "knee flexion (right)"
    labels = [text.get_text() for text in hip.get_legend().get_texts()]
    assert labels == ["hip flexion (right)", "hip adduction (right)"]
    assert knee.get_legend() is None
    p = np.linspace(0.0, 1.0, lf.CYCLE_POINTS)
    # each cycle's curve from the functions themselves, at the strikes the force gives
    curves = np.array([np.sin(3 * (a + p * (b - a))) for a, b in itertools.pairwise(strikes)])
    thin = [ln for ln in _data_lines(hip) if ln.get_linewidth() < 1]
    assert len(thin) == 2 * cycles
    (mean,) = [ln for ln in _data_lines(hip) if ln.get_label() == "hip flexion (right)"]
    np.testing.assert_allclose(mean.get_ydata(), curves.mean(axis=0), atol=3e-3)
    bands = [c for c in hip.collections if isinstance(c, PolyCollection)]
    if cycles >= 3:
        sd = curves.std(axis=0, ddof=1)
        band = bands[0].get_paths()[0].vertices[:, 1]
        np.testing.assert_allclose(band.min(), (curves.mean(axis=0) - sd).min(), atol=3e-3)
        np.testing.assert_allclose(band.max(), (curves.mean(axis=0) + sd).max(), atol=3e-3)
    else:
        assert not bands  # two cycles: no standard deviation drawn
    toe = 100 * share[:cycles]
    dashed = [
        ln for ln in hip.get_lines() if ln.get_linestyle() == "--" and len(ln.get_xdata()) == 2
    ]
    assert len(dashed) == 1
    # the events are found between samples 0.5 ms apart: within 0.2 % of a 0.7 s cycle
    np.testing.assert_allclose(dashed[0].get_xdata()[0], toe.mean(), atol=0.2)
    text = caption_of(fig)
    assert f"{cycles} cycle(s)" in text and f"mean toe-off ({toe.mean():.0f} %, of {cycles}" in text
    assert ("each 0.7-0.7 s long" in text) == (cycles > lf.MAX_LISTED_CYCLES)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the constrained layout says when it collapses
        render_figure(fig)


def test_id_figures_without_stance_or_a_full_cycle(tmp_path):
    """No stance: the time figure only, no shading; a stance with one strike: no cycle."""
    t = np.linspace(0.0, 1.0, 51)
    cols = {"hip_flexion_r": np.sin(t), "knee_flexion_r": np.cos(t)}
    assert [p.name for p in lf.id_figures(t, cols, tmp_path / "m", False)] == ["m.png"]
    fig = lf.moments_figure(t, cols, False)
    assert all(not ax.patches for ax in fig.axes)
    assert fig.axes[0].get_ylabel() == LABELS["joint_moment"]
    ts, fz = _stance(1.0)
    assert lf.cycle_figure(t, cols, False, (ts, fz)) is None
    written = lf.id_figures(t, cols, tmp_path / "m", False, (ts, fz))
    assert [p.name for p in written] == ["m.png"]


def test_vertical_force_sums_the_lab_loads_on_the_bodies():
    from humanbody.motion.load_data import ExternalLoads, Load

    t = np.array([0.0, 1.0])
    force = np.array([[1.0, 2.0, 30.0], [1.0, 2.0, 50.0]])
    zero = np.zeros((2, 3))
    loads = ExternalLoads(
        (
            Load("a", "foot", "ground", "ground", t, force, zero, zero),
            Load("b", "foot", "ground", "ground", t, force, zero, zero),
            Load("c", "hand", "ground", "ground", t, force, zero, zero),
        ),
        "test",
    )
    ts, fz = lf.vertical_force(loads, bodies=["foot"])
    np.testing.assert_allclose(ts, t)
    np.testing.assert_allclose(fz, [60.0, 100.0])
    np.testing.assert_allclose(lf.vertical_force(loads, np.array([0.5]))[1], [120.0])
    with pytest.raises(ValueError, match="no load"):
        lf.vertical_force(loads, bodies=["head"])


def test_joint_groups_follow_anatomy_and_drop_the_side_and_suffix():
    names = ["root_tx_force", "knee_flexion_r", "hip_flexion_r_moment", "hip_adduction_l"]
    assert list(lf.group_names(names).items()) == [
        ("hip", ["hip_flexion_r_moment", "hip_adduction_l"]),
        ("knee", ["knee_flexion_r"]),
        ("root", ["root_tx_force"]),
    ]
