"""Lab results as pictures (issue 24): what a lab user looks at before trusting a trial.

* :func:`ik_figures`: the joint angles over time, one panel per joint group, in degrees (and
  the pelvis's pose in the lab with a floating base), and the marker errors over time: RMS and
  largest, the worst marker named, and each marker's RMS over the trial.
* :func:`id_figures`: the net joint moments over time, one panel per joint group (the
  floating root's residual forces and moments apart); where the foot strikes are known from
  the force plates' vertical force (``stance``), the stance phases shaded and the moments
  over each gait cycle in percent (foot strike to the next foot strike of the same foot).

Each writes PNGs beside the data through ``humanbody.files.save_figure`` and returns their
paths. Names and units come from ``reports.style.LABELS``.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
from matplotlib.figure import Figure

from humanbody.files import save_figure
from humanbody.reports import style

if TYPE_CHECKING:
    from humanbody.motion.ik import IKResult
    from humanbody.motion.load_data import ExternalLoads

Array = npt.NDArray[np.float64]

#: Vertical force above which a foot is on the plate [N]: the usual force-plate threshold of
#: gait analysis for foot strike and toe-off.
CONTACT_THRESHOLD_N = 20.0
#: Points of a gait cycle in the cycle figure (0, 1, ..., 100 %).
CYCLE_POINTS = 101
#: A gait-cycle figure's caption lists each cycle's times up to this many cycles.
MAX_LISTED_CYCLES = 4
#: Height of a marker's row in the marker-error figure's bars [in] (its 7 pt label and a gap).
BAR_ROW_IN = 0.16
#: Joint groups in the order the panels take them (others follow in the order met).
GROUP_ORDER = (
    "pelvis",
    "lumbar",
    "spine",
    "neck",
    "hip",
    "knee",
    "ankle",
    "subtalar",
    "toe",
    "mtp",
    "shoulder",
    "elbow",
    "pro",
    "wrist",
    "finger",
)
#: Suffixes of OpenSim's inverse-dynamics columns, dropped for the group and the legend.
_QUANTITY_SUFFIXES = ("_moment", "_force")


def joint_group(name: str) -> str:
    """The panel a coordinate goes to: its name's first word (``hip_flexion_r`` -> ``hip``,
    ``root_tx_force`` -> ``root``), the side and OpenSim's ``_moment``/``_force`` ignored."""
    return _coordinate(name).split("_")[0]


def _coordinate(name: str) -> str:
    for suffix in _QUANTITY_SUFFIXES:
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


def group_names(names: Sequence[str]) -> dict[str, list[str]]:
    """``names`` by :func:`joint_group`, groups in :data:`GROUP_ORDER`, names in their order."""
    groups: dict[str, list[str]] = {}
    for n in names:
        groups.setdefault(joint_group(n), []).append(n)
    rank = {g: k for k, g in enumerate(GROUP_ORDER)}
    first = {g: k for k, g in enumerate(groups)}
    return dict(sorted(groups.items(), key=lambda kv: (rank.get(kv[0], len(rank)), first[kv[0]])))


def _grid(n: int) -> tuple[int, int]:
    """Rows and columns for ``n`` panels: one column up to three, else two."""
    cols = 1 if n <= 3 else 2
    return int(np.ceil(n / cols)), cols


def _panels(fig: Figure, n: int) -> list:  # type: ignore[type-arg]
    rows, cols = _grid(n)
    axes = fig.subplots(rows, cols, squeeze=False, sharex=True).ravel()
    for ax in axes[n:]:
        ax.set_visible(False)
    # The panels left at the bottom of a column carry its x tick labels.
    for col in range(cols):
        drawn = [k for k in range(col, n, cols)]
        if drawn:
            axes[drawn[-1]].xaxis.set_tick_params(labelbottom=True)
    return list(axes[:n])


#: The floating root's residual columns in words (world axes: x forward, y left, z up).
ROOT_WORDS = {
    "root_tx": "along x (forward)",
    "root_ty": "along y (left)",
    "root_tz": "along z (up)",
    "root_rx": "about x (forward)",
    "root_ry": "about y (left)",
    "root_rz": "about z (up)",
}
#: A series whose largest magnitude is below this is drawn as zero, said in its legend: a
#: massless segment's moment is round-off (1e-10), not a signal.
ROUND_OFF = 1e-8


def _series_label(name: str) -> str:
    coordinate = _coordinate(name)
    return ROOT_WORDS.get(coordinate, style.coordinate_label(coordinate))


def _drawn(y: Array) -> tuple[Array, str]:
    """``y``, or zeros and a note when it is round-off (:data:`ROUND_OFF`)."""
    y = np.asarray(y, dtype=float)
    if np.isfinite(y).any() and np.nanmax(np.abs(y)) < ROUND_OFF:
        return np.zeros_like(y), f" (zero: |value| < {ROUND_OFF:g})"
    return y, ""


def _draw_group(ax, x: Array, series: Sequence[tuple[str, Array]], ylabel: str, group: str):  # type: ignore[no-untyped-def]
    """One panel: a line per series (own colour, line style and marker); one series has its
    name as the panel's title and no legend, several a legend beside the panel."""
    notes = []
    for i, (name, y) in enumerate(series):
        y, note = _drawn(y)
        notes.append(note)
        ax.plot(x, y, label=_series_label(name) + note, **style.series(i, len(x)))
    ax.set_ylabel(ylabel)
    style.grid(ax)
    if len(series) == 1:
        style.title(ax, _series_label(series[0][0]) + notes[0], fontsize=10)
    else:
        style.title(ax, group, fontsize=10)
        style.legend_outside(ax)


def angles_figure(result: IKResult) -> Figure:
    """The fitted joint angles over time, one panel per joint group [deg]; with a floating
    base, the pelvis's orientation [deg] and position [m] in the lab."""
    t = np.asarray(result.t, dtype=float)
    groups = group_names(result.joints)
    index = {j: k for k, j in enumerate(result.joints)}
    panels: list[tuple[str, list[tuple[str, Array]], str]] = [
        (g, [(n, np.degrees(result.angles[:, index[n]])) for n in names], "joint_angle")
        for g, names in groups.items()
    ]
    if result.base is not None:
        base = np.asarray(result.base, dtype=float)
        panels.append(
            (
                "pelvis orientation in the lab",
                [
                    (name, np.degrees(base[:, 3 + k]))
                    for k, name in enumerate(("roll (about x)", "pitch (about y)", "yaw (about z)"))
                ],
                "base_rotation",
            )
        )
        panels.append(
            (
                "pelvis position in the lab",
                [
                    (name, base[:, k])
                    for k, name in enumerate(("x (forward)", "y (left)", "z (up)"))
                ],
                "base_position",
            )
        )
    rows, cols = _grid(len(panels))
    fig = style.figure(7.5 * cols, 2.3 * rows + 1.2)
    axes = _panels(fig, len(panels))
    for ax, (group, series, ylabel) in zip(axes, panels, strict=True):
        _draw_group(ax, t, series, style.label(ylabel), group)
    for ax in axes[-cols:]:
        ax.set_xlabel(style.label("t"))
    fitted = int((np.asarray(result.markers_used) > 0).sum())
    style.title(fig, f"Joint angles from the markers: {Path(result.source).name}")
    base = (
        "; pelvis pose in the model's z-up world (lab axes as given), roll-pitch-yaw as in URDF"
        if result.base is not None
        else ""
    )
    style.caption(
        fig,
        f"{fitted} of {len(t)} frames fitted with {len(result.marker_set.markers)} markers; "
        f"angles positive in each coordinate's positive direction (e.g. flexion){base}",
    )
    return fig


def marker_error_figure(result: IKResult) -> Figure:
    """The marker errors of the fit over time (RMS over the markers measured in the frame and
    the largest, its marker named at its peak) and each marker's RMS error over the trial."""
    t = np.asarray(result.t, dtype=float)
    errors = np.asarray(result.marker_errors, dtype=float) * 1000
    rms = np.asarray(result.rms_error, dtype=float) * 1000
    largest = np.asarray(result.max_error, dtype=float) * 1000
    names = [m.name for m in result.marker_set.markers]
    # The bars' panel grows with the markers (7 pt labels a row apart), from 2.6 in for 16.
    low_in = max(2.6, BAR_ROW_IN * len(names))
    fig = style.figure(12, 4.6 + low_in)
    top, low = fig.subplots(2, 1, height_ratios=(3.9, low_in))
    top.plot(t, rms, label="RMS over the markers", **style.series(0, len(t)))
    top.plot(t, largest, label="largest (its marker named at the peak)", **style.series(1, len(t)))
    ok = np.isfinite(largest)
    if ok.any():
        k = int(np.nanargmax(largest))
        # a peak in the last quarter of the trial is named on its left, inside the panel
        late = len(t) > 1 and t[k] - t[0] > 0.75 * (t[-1] - t[0])
        top.annotate(
            f"{result.worst_marker[k]}: {largest[k]:.1f} mm at {t[k]:.3g} s",
            (t[k], largest[k]),
            xytext=(-8 if late else 8, -4),
            textcoords="offset points",
            fontsize=style.SMALL,
            ha="right" if late else "left",
            va="top",
            bbox={"boxstyle": "square,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.85},
            arrowprops={"arrowstyle": "-", "lw": 0.6},
        )
    top.set_ylim(bottom=0)
    top.set_xlabel(style.label("t"))
    top.set_ylabel(style.label("marker_error"))
    style.grid(top)
    style.legend_outside(top)
    style.title(top, "Marker errors over time", fontsize=10)
    with np.errstate(invalid="ignore"):
        per_marker = np.sqrt(np.nanmean(errors**2, axis=0))
    order = np.argsort(np.nan_to_num(per_marker, nan=-1.0))
    bars = low.barh(
        np.arange(len(names)),
        per_marker[order],
        color=[style.PALETTE[1] if i == order[-1] else style.PALETTE[0] for i in order],
    )
    low.set_yticks(np.arange(len(names)), [names[i] for i in order], fontsize=7)
    low.bar_label(bars, fmt="%.1f", fontsize=7, padding=2)
    low.set_xlabel(style.label("marker_rms"))
    low.set_xlim(0, np.nanmax(per_marker) * 1.15 if np.isfinite(per_marker).any() else 1)
    style.grid(low)
    style.title(low, "Each marker over the trial (worst in vermilion)", fontsize=10)
    style.title(fig, f"Marker errors of the fit: {Path(result.source).name}")
    med = np.nanmedian(rms) if ok.any() else float("nan")
    gaps = "; gaps: frames without markers" if not ok.all() else ""
    style.caption(
        fig,
        "Distance between each model marker and its measurement; RMS over the markers "
        f"measured in the frame (OpenSim's _ik_marker_errors.sto divides by all markers of the "
        f"set); median RMS {med:.3g} mm{gaps}",
    )
    return fig


def ik_figure_paths(out_stem: str | Path) -> list[Path]:
    """The files :func:`ik_figures` writes for ``out_stem`` (to check before a run)."""
    stem = Path(out_stem)
    return [_beside(stem), _beside(stem, "marker_errors")]


def id_figure_paths(out_stem: str | Path) -> list[Path]:
    """The files :func:`id_figures` may write for ``out_stem`` (the gait-cycle figure only
    with a full cycle): to check before a run."""
    stem = Path(out_stem)
    return [_beside(stem), _beside(stem, "gait_cycle")]


def ik_figures(result: IKResult, out_stem: str | Path) -> list[Path]:
    """Write ``<out_stem>.png`` (:func:`angles_figure`) and ``<out_stem>_marker_errors.png``
    (:func:`marker_error_figure`, beside OpenSim's ``<out_stem>_marker_errors.sto``); return
    their paths. ``out_stem``: the output without its suffix (``angles`` for ``angles.mot``).
    """
    stem = Path(out_stem)
    return [
        save_figure(angles_figure(result), _beside(stem)),
        save_figure(marker_error_figure(result), _beside(stem, "marker_errors")),
    ]


def _beside(stem: Path, what: str = "") -> Path:
    return stem.with_name(f"{stem.name}_{what}.png" if what else f"{stem.name}.png")


# -- id ---------------------------------------------------------------------------------------


def vertical_force(
    loads: ExternalLoads, t: Array | None = None, bodies: Sequence[str] | None = None
) -> tuple[Array, Array]:
    """The summed vertical (world z) force of the loads expressed in the lab (``ground``) on
    ``bodies`` (all when None), at ``t`` or at the first load's samples: ``(t, Fz [N])``, the
    ``stance`` of :func:`id_figures`. Loads in the world frame (after ``--lab-axes``)."""
    from humanbody.motion.load_data import GROUND_NAMES

    chosen = [
        load
        for load in loads.loads
        if (bodies is None or load.body in bodies) and load.force_frame in GROUND_NAMES
    ]
    if not chosen:
        raise ValueError("no load expressed in the lab on the bodies asked for")
    if t is None:
        sampled = next((load.t for load in chosen if load.t is not None), None)
        t = np.array([0.0]) if sampled is None else np.asarray(sampled, dtype=float)
    t = np.asarray(t, dtype=float)
    fz = sum(load.at(t)[0][:, 2] for load in chosen)
    return t, np.asarray(fz, dtype=float)


def foot_events(t: Array, fz: Array, threshold: float = CONTACT_THRESHOLD_N) -> tuple[Array, Array]:
    """Foot strikes and toe-offs: the times the vertical force rises through and falls
    through ``threshold`` [N], interpolated between samples."""
    t, fz = np.asarray(t, dtype=float), np.asarray(fz, dtype=float)
    on = fz >= threshold
    change = np.flatnonzero(on[1:] != on[:-1])
    times = t[change] + (threshold - fz[change]) / (fz[change + 1] - fz[change]) * (
        t[change + 1] - t[change]
    )
    rising = on[change + 1]
    return times[rising], times[~rising]


def _stance_spans(
    t0: float, t1: float, strikes: Array, offs: Array, on_at_start: bool
) -> list[tuple[float, float]]:
    """(start, end) of each stance phase within [t0, t1]."""
    events = sorted([(s, 1) for s in strikes] + [(o, 0) for o in offs])
    spans, start = [], t0 if on_at_start else None
    for time, rising in events:
        if rising and start is None:
            start = time
        elif not rising and start is not None:
            spans.append((max(start, t0), min(time, t1)))
            start = None
    if start is not None:
        spans.append((max(start, t0), t1))
    return [(a, b) for a, b in spans if b > t0 and a < t1]


def _moment_panels(
    columns: Mapping[str, Array], per_kg: bool
) -> list[tuple[str, list[tuple[str, Array]], str]]:
    """Panels of joint moments by joint group; the floating root's residual forces and moments
    (``root_*``) apart, with their own units."""
    kg = "_per_kg" if per_kg else ""
    panels = []
    for group, names in group_names(list(columns)).items():
        if group == "root":
            forces = [n for n in names if n.endswith("_force")]
            moments = [n for n in names if n not in forces]
            for kind, chosen in (("force", forces), ("moment", moments)):
                if chosen:
                    panels.append(
                        (
                            f"residual {kind}s on the pelvis",
                            [(n, np.asarray(columns[n], dtype=float)) for n in chosen],
                            f"residual_{kind}{kg}",
                        )
                    )
            continue
        panels.append(
            (group, [(n, np.asarray(columns[n], dtype=float)) for n in names], f"joint_moment{kg}")
        )
    return panels


def moments_figure(
    t: Array,
    columns: Mapping[str, Array],
    per_kg: bool,
    stance: tuple[Array, Array] | None = None,
) -> Figure:
    """The net joint moments over time, a panel per joint group; the stance phases of
    ``stance`` (``(t, vertical force)``) shaded and its foot strikes marked."""
    t = np.asarray(t, dtype=float)
    panels = _moment_panels(columns, per_kg)
    rows, cols = _grid(len(panels))
    fig = style.figure(7.5 * cols, 2.3 * rows + 1.2)
    axes = _panels(fig, len(panels))
    for ax, (group, series, ylabel) in zip(axes, panels, strict=True):
        _draw_group(ax, t, series, style.label(ylabel), group)
        ax.axhline(0, color="k", lw=0.5)
    detail = ""
    if stance is not None:
        strikes, offs = foot_events(*stance)
        on0 = bool(np.interp(t[0], stance[0], stance[1]) >= CONTACT_THRESHOLD_N)
        spans = _stance_spans(float(t[0]), float(t[-1]), strikes, offs, on0)
        for ax in axes:
            for a, b in spans:
                ax.axvspan(a, b, color="0.5", alpha=0.12, lw=0)
            for s in strikes:
                if t[0] <= s <= t[-1]:
                    ax.axvline(s, color="k", ls="--", lw=0.8)
        detail = (
            f"; shaded: the foot on the plate (vertical force above {CONTACT_THRESHOLD_N:g} N), "
            "dashed: foot strikes"
        )
    for ax in axes[-cols:]:
        ax.set_xlabel(style.label("t"))
    style.title(fig, "Net joint moments from inverse dynamics")
    residuals = any(p[0].startswith("residual") for p in panels)
    style.caption(fig, _moments_caption(per_kg, residuals) + detail)
    return fig


def _moments_caption(per_kg: bool, residuals: bool = True) -> str:
    unit = "Divided by body mass; m" if per_kg else "M"
    residual = (
        "; residuals: the force and moment the free pelvis needs beyond the measured loads"
        if residuals
        else ""
    )
    return (
        f"{unit}oments positive in each coordinate's positive direction (e.g. flexion): the "
        f"moment the muscles and ligaments apply about the joint{residual}"
    )


def gait_cycles(t: Array, strikes: Array) -> list[tuple[float, float]]:
    """(start, end) of each gait cycle (a foot strike to the next) within ``t``'s span."""
    inside = [float(s) for s in strikes if t[0] <= s <= t[-1]]
    return list(itertools.pairwise(inside))


def cycle_figure(
    t: Array,
    columns: Mapping[str, Array],
    per_kg: bool,
    stance: tuple[Array, Array],
) -> Figure | None:
    """The net joint moments over each gait cycle in percent (None with no full cycle).

    One cycle: a line per coordinate and its toe-off marked. Several (a treadmill trial has
    dozens): each cycle a thin line in its coordinate's colour, over them the mean across the
    cycles in the coordinate's line style and marker, with a band of one standard deviation
    (``ddof=1``) from three cycles; the mean toe-off marked, the range of the toe-offs shaded.
    The legends name the coordinates only, so that they stay one entry a coordinate.
    """
    t = np.asarray(t, dtype=float)
    strikes, offs = foot_events(*stance)
    cycles = gait_cycles(t, strikes)
    if not cycles:
        return None
    panels = [p for p in _moment_panels(columns, per_kg) if not p[0].startswith("residual")]
    if not panels:
        return None
    rows, cols = _grid(len(panels))
    fig = style.figure(7.5 * cols, 2.3 * rows + 1.2)
    axes = _panels(fig, len(panels))
    percent = np.linspace(0.0, 100.0, CYCLE_POINTS)
    toe_offs = []
    for a, b in cycles:
        off = [o for o in offs if a < o < b]
        toe_offs.append(100 * (off[0] - a) / (b - a) if off else None)
    found = [o for o in toe_offs if o is not None]
    many = len(cycles) > 1
    for ax, (group, series, ylabel) in zip(axes, panels, strict=True):
        for i, (name, y) in enumerate(series):
            drawn, note = _drawn(y)
            curves = np.array([np.interp(a + percent / 100 * (b - a), t, drawn) for a, b in cycles])
            look = style.series(i, CYCLE_POINTS)
            mean = curves.mean(axis=0)
            if many:
                for curve in curves:
                    ax.plot(percent, curve, color=look["color"], lw=0.7, alpha=0.35)
                if len(cycles) >= 3:
                    sd = curves.std(axis=0, ddof=1)
                    ax.fill_between(
                        percent, mean - sd, mean + sd, color=look["color"], alpha=0.15, lw=0
                    )
                look |= {"lw": 2.0}
            ax.plot(percent, mean, label=_series_label(name) + note, **look)
        if many and len(found) > 1:
            ax.axvspan(min(found), max(found), color="k", alpha=0.08, lw=0)
        for off in [float(np.mean(found))] if many and found else found:
            ax.axvline(off, color="k", ls="--", lw=0.8)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_ylabel(style.label(ylabel))
        style.grid(ax)
        if len(series) > 1:
            style.title(ax, group, fontsize=10)
            style.legend_outside(ax)
        else:
            style.title(ax, _series_label(series[0][0]) + _drawn(series[0][1])[1], fontsize=10)
        ax.set_xlim(0, 100)
    for ax in axes[-cols:]:
        ax.set_xlabel(style.label("gait_cycle"))
    style.title(fig, "Net joint moments over the gait cycle")
    style.caption(fig, _cycle_caption(per_kg, cycles, toe_offs))
    return fig


def _cycle_caption(
    per_kg: bool, cycles: Sequence[tuple[float, float]], toe_offs: Sequence[float | None]
) -> str:
    found = [o for o in toe_offs if o is not None]
    if len(cycles) <= MAX_LISTED_CYCLES:
        spans = ", ".join(f"{a:.3g}-{b:.3g} s" for a, b in cycles)
    else:
        lengths = [b - a for a, b in cycles]
        spans = (
            f"{cycles[0][0]:.3g}-{cycles[-1][1]:.3g} s, each {min(lengths):.3g}-"
            f"{max(lengths):.3g} s long"
        )
    if len(cycles) == 1:
        offs_text = f"toe-off ({found[0]:.0f} %)" if found else "toe-off (not in the cycle)"
        shown = ""
    else:
        if not found:
            offs_text = "toe-off (not in the cycles)"
        else:
            offs_text = (
                f"the mean toe-off ({np.mean(found):.0f} %, of {len(found)} "
                f"cycle{'s' * (len(found) != 1)})"
            )
            if len(found) > 1:
                offs_text += f", shaded: their range ({min(found):.0f}-{max(found):.0f} %)"
        band = ", the band one standard deviation" if len(cycles) >= 3 else ""
        shown = f"; thin lines: each cycle, bold: their mean{band}"
    return (
        f"{_moments_caption(per_kg, residuals=False)}; {len(cycles)} cycle(s), foot strike to "
        f"foot strike of the foot on the plate ({spans}), from its vertical force rising "
        f"through {CONTACT_THRESHOLD_N:g} N{shown}; dashed: {offs_text}"
    )


def id_figures(
    t: Array,
    columns: Mapping[str, Array],
    out_stem: str | Path,
    per_kg: bool,
    stance: tuple[Array, Array] | None = None,
) -> list[Path]:
    """Write ``<out_stem>.png`` (:func:`moments_figure`) and, when ``stance`` gives a full
    gait cycle, ``<out_stem>_gait_cycle.png`` (:func:`cycle_figure`).

    Args:
        t: (N,) times [s].
        columns: Column name (a coordinate, or OpenSim's ``<coordinate>_moment``/``_force``)
            -> (N,) generalised force [N m or N, per kg with ``per_kg``].
        out_stem: The output's path without suffix (``id`` for ``id.sto``).
        per_kg: The columns are divided by body mass.
        stance: ``(t, vertical force [N])`` of the foot the plates load (``vertical_force``),
            or None.

    Returns:
        The paths written.
    """
    stem = Path(out_stem)
    written = [save_figure(moments_figure(t, columns, per_kg, stance), _beside(stem))]
    if stance is not None:
        cycle = cycle_figure(t, columns, per_kg, stance)
        if cycle is not None:
            written.append(save_figure(cycle, _beside(stem, "gait_cycle")))
    return written
