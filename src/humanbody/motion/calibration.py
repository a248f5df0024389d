"""A subject's model from their static trial: joint centres, segment lengths, placed markers.

``calibrate`` (``calibrate_static`` for files) is the library side of ``humanbody scale``:

1. **The static pose, averaged.** Each marker's mean position over the static frames (or a
   time range), in the model's z-up world (after ``--lab-axes``); a trial with fewer than
   ``MIN_STATIC_FRAMES`` frames, or in which a marker moves more than
   ``MAX_STATIC_MOVEMENT_M`` from its mean, is refused.
2. **Joint centres from landmarks** (the markers whose ``landmark`` names one of
   ``landmarks.LANDMARKS``): the hip by Harrington et al. (2007)'s regression on pelvic width
   and depth, or Bell et al. (1990)'s on the width when no PSIS or sacrum is given
   (``hip_centre``); the knee at the mid-point of the femoral epicondyles, the ankle at the
   mid-point of the malleoli; the shoulder below the acromion by Rab et al. (2002)'s offset,
   the elbow at the mid-point of the humeral epicondyles, the wrist at the mid-point of the
   styloids.
3. **Segment lengths from the centres** (femur hip-knee, tibia knee-ankle, foot heel-toe tip
   (de Leva's foot length, the tables' and OpenSim's ``R.Heel``-``R.Toe.Tip``), humerus
   shoulder-elbow, ulna elbow-wrist, hand wrist-fingertip, trunk mid-hips to C7, or without
   C7 to the mid-point of the shoulder centres, where the body's builder stands the shoulders
   and the neck; the body takes the mean of its two sides) -> ``Subject(lengths=...)`` ->
   the chain's builder. A length whose landmarks are missing keeps the table's estimate, said
   in one line (``CalibrationWarning``).
4. **The static pose of the new model**, by a weighted least-squares fit (as ``ik``'s, with a
   floating base) of the model's joint centres and segment axes to the measured ones (the
   pelvis or thorax frame, each joint centre, the knee's and elbow's epicondyle axes, the
   wrist's styloid axis when the elbow centre is measured (its part perpendicular to the
   forearm), the foot's heel-to-toe line) and of the markers whose offsets the
   set gives; the toes and fingers are held at 0, as OpenSim's scale setup of its subject01
   holds ``mtp_angle`` at its default; an angle the landmarks leave free is held at 0 by a
   small regularisation (``REGULARISATION``), said in one line.
5. **Markers placed**, as OpenSim's MarkerPlacer does: each marker without an offset gets
   its measured mean position expressed in its link's frame at that pose; a marker with an
   offset keeps it. The result carries a static report (``report_lines``): each marker's
   residual and spread, each fitted target's residual, each length beside the table's estimate.

Sources: Harrington M.E., Zavatsky A.B., Lawson S.E.M., Yuan Z., Theologis T.N. (2007).
Prediction of the hip joint centre in adults, children, and patients with cerebral palsy based
on magnetic resonance imaging. Journal of Biomechanics 40(3): 595-602 (the equations on pelvic
width PW and depth PD, mm, pelvis frame at the mid-point of the ASIS: x = -0.24 PD - 9.9,
y = -0.30 PW - 10.9, z = 0.33 PW + 7.3). Bell A.L., Pedersen D.R., Brand R.A. (1990). A
comparison of the accuracy of several hip center location prediction methods. Journal of
Biomechanics 23(6): 617-621 (x = -0.19 PW, y = -0.30 PW, z = 0.36 PW). Rab G., Petuskey K.,
Bagley A. (2002). A method for determination of upper extremity kinematics. Gait & Posture
15(2): 113-119 (the glenohumeral centre 17 % of the acromion-to-elbow distance below the
acromion). Wu G. et al. (2002, 2005), ISB recommendations parts I and II (the pelvis and thorax
frames). Delp S.L. et al. (2007) IEEE TBME 54(11): 1940-1950 (OpenSim's ScaleTool and
MarkerPlacer).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from humanbody.exceptions import InvalidMeasurement, MarkerError, MarkerSetError
from humanbody.model.builders import build
from humanbody.model.chain import Chain
from humanbody.model.pinocchio import load_model
from humanbody.model.urdf import to_string
from humanbody.motion.ik import Marker, MarkerSet, read_marker_set
from humanbody.motion.joint_centres import ChainPlan, Sources, Target, plan_chain, say
from humanbody.motion.lab_axes import LabAxes
from humanbody.motion.landmarks import SIDES
from humanbody.motion.static_pose import StaticFit
from humanbody.person.anthropometry import DEFAULT_TABLE, load_table, segment_length
from humanbody.person.subject import LENGTH_NAMES, Sex, Subject

Array = npt.NDArray[np.float64]

#: Chains ``scale`` calibrates.
CHAINS = ("arm", "body", "leg")
#: Fewest static frames averaged (each marker recorded in at least as many).
MIN_STATIC_FRAMES = 5
#: Largest distance of a marker from its mean over the static frames [m]: beyond, the subject
#: moved (or the trial is not a static one). Standing sway moves markers by a few mm
#: (OpenSim's subject01 static: <= 7.7 mm at the wrists, 57 mm at a temple marker).
MAX_STATIC_MOVEMENT_M = 0.10


@dataclass(frozen=True)
class LengthRow:
    """A segment length of the calibrated model beside the table's estimate for the height."""

    name: str
    length_m: float
    table_m: float
    source: str


@dataclass(frozen=True)
class MarkerRow:
    """A marker of the calibrated set in the static pose.

    Attributes:
        residual_m: Distance of the model marker from the measured mean (0 for a placed one).
        spread_m: RMS distance of the static frames' positions from their mean.
    """

    name: str
    frame: str
    landmark: str
    placed: bool
    offset: tuple[float, float, float]
    residual_m: float
    spread_m: float


@dataclass(frozen=True)
class TargetRow:
    """A joint centre or segment axis fitted in the static pose and its residual [m]."""

    name: str
    frame: str
    residual_m: float


@dataclass(frozen=True)
class CalibrationResult:
    """A subject's model calibrated from a static trial.

    Attributes:
        kind: The chain (``CHAINS``).
        subject: The subject built (measured lengths, mass, height, sex).
        chain: The built chain (``urdf`` is its URDF).
        urdf: The URDF text.
        marker_set: The calibrated set: every tracking marker with its offset (those with
            ``track = false`` left out).
        centres: Joint centres and landmark-derived points in the world [m], by name.
        lengths: The chain's lengths beside the table's.
        markers: Each marker in the static pose.
        targets: Each fitted centre or axis and its residual.
        static_angles: The static pose's joint angles [rad], by joint.
        static_base: The static pose of the root in the world (x, y, z, qx, qy, qz, qw).
        frames: Static frames averaged.
        time_range: First and last time averaged [s].
        notes: The lines said by ``CalibrationWarning`` (fallbacks, estimates).
        source: The static trial.
    """

    kind: str
    subject: Subject
    chain: Chain
    urdf: str
    marker_set: MarkerSet
    centres: Mapping[str, tuple[float, float, float]]
    lengths: tuple[LengthRow, ...]
    markers: tuple[MarkerRow, ...]
    targets: tuple[TargetRow, ...]
    static_angles: Mapping[str, float]
    static_base: tuple[float, ...]
    frames: int
    time_range: tuple[float, float]
    notes: tuple[str, ...]
    source: str
    lab_axes: str = "x,y,z"

    def report_lines(self) -> list[str]:
        """The static report: lengths beside the tables, markers, targets, then the static
        pose's joint angles beside their limits (a standing knee's hyperextension, a joint at
        its stop)."""
        s = self.subject
        out = [
            f"scale {self.kind}: {self.frames} static frames of {self.source} "
            f"(t = {self.time_range[0]:.6g}-{self.time_range[1]:.6g} s); subject "
            f"{s.height:.4g} m, {s.mass:g} kg, {s.sex}",
            f"{'length':<10}{'model [m]':>11}{'table [m]':>11}{'diff':>8}  from",
        ]
        for r in self.lengths:
            diff = 100 * (r.length_m / r.table_m - 1)
            out.append(
                f"{r.name:<10}{r.length_m:>11.4f}{r.table_m:>11.4f}{diff:>+7.1f}%  {r.source}"
            )
        out.append(f"{'marker':<16}{'frame':<14}{'placed':<8}{'residual':>10}{'spread':>9}")
        for m in self.markers:
            out.append(
                f"{m.name:<16}{m.frame:<14}{'yes' if m.placed else 'no':<8}"
                f"{1e3 * m.residual_m:>8.2f}mm{1e3 * m.spread_m:>7.2f}mm"
            )
        out.append(f"{'fitted':<32}{'frame':<14}{'residual':>10}")
        out += [f"{t.name:<32}{t.frame:<14}{1e3 * t.residual_m:>8.2f}mm" for t in self.targets]
        out.append(f"{'static pose [deg]':<24}{'angle':>8}  limits")
        limits = {j.name: (j.lower, j.upper) for j in self.chain.joints}
        for name, q in self.static_angles.items():
            lo, hi = limits.get(name, (None, None))
            span = (
                ""
                if lo is None or hi is None
                else f"{math.degrees(lo):.0f} .. {math.degrees(hi):.0f}"
            )
            edge = lo is not None and hi is not None and min(q - lo, hi - q) < math.radians(1)
            out.append(
                f"{name:<24}{math.degrees(q):>8.1f}  {span}{' (at a limit)' if edge else ''}"
            )
        return out


# -- the static trial ----------------------------------------------------------------------


def static_mean(
    names: Sequence[str],
    t: npt.ArrayLike,
    xyz: npt.ArrayLike,
    used: Sequence[str],
    *,
    time_range: tuple[float, float] | None = None,
    source: str = "static trial",
) -> tuple[dict[str, Array], dict[str, float], int, tuple[float, float]]:
    """Mean position and RMS spread of each ``used`` marker over the static frames.

    A marker missing (NaN) in some frames is averaged over the others; one missing in every
    frame is left out (absent from the result).

    Returns:
        (mean by marker [m], spread by marker [m], frames averaged, (first, last) time [s]).

    Raises:
        MarkerError: Fewer than ``MIN_STATIC_FRAMES`` frames (in ``time_range``), a marker
            recorded in fewer, or one that moves more than ``MAX_STATIC_MOVEMENT_M``.
    """
    t = np.asarray(t, dtype=float)
    xyz = np.asarray(xyz, dtype=float)
    keep = np.ones(t.shape, dtype=bool)
    if time_range is not None:
        keep = (t >= time_range[0] - 1e-9) & (t <= time_range[1] + 1e-9)
    field = "frames" if time_range is None else f"time range {time_range[0]:g}-{time_range[1]:g} s"
    n = int(keep.sum())
    if n < MIN_STATIC_FRAMES:
        raise MarkerError(
            source,
            field,
            f"{n} frames: expected at least {MIN_STATIC_FRAMES} static frames to average"
            + (f" (the trial's frames span t = {t[0]:g}-{t[-1]:g} s)" if len(t) else ""),
        )
    index = {name: i for i, name in enumerate(names)}
    mean, spread = {}, {}
    for name in used:
        if name not in index:
            continue
        x = xyz[keep, index[name]]
        ok = np.isfinite(x).all(axis=1)
        if not ok.any():
            continue
        if ok.sum() < MIN_STATIC_FRAMES:
            raise MarkerError(
                source,
                f"marker {name!r}",
                f"recorded in {ok.sum()} of {n} frames: expected at least {MIN_STATIC_FRAMES}",
            )
        m = x[ok].mean(axis=0)
        d = np.linalg.norm(x[ok] - m, axis=1)
        if d.max() > MAX_STATIC_MOVEMENT_M:
            k = int(np.flatnonzero(keep)[np.flatnonzero(ok)[int(d.argmax())]])
            raise MarkerError(
                source,
                f"marker {name!r}",
                f"{1e3 * d.max():.0f} mm from its mean at t = {t[k]:.6g} s: expected a static "
                f"trial (each marker within {1e3 * MAX_STATIC_MOVEMENT_M:g} mm; a time range "
                "where the subject stands still)",
            )
        mean[name], spread[name] = m, float(np.sqrt(np.mean(d**2)))
    kept_t = t[keep]
    return mean, spread, n, (float(kept_t[0]), float(kept_t[-1]))


def landmark_positions(marker_set: MarkerSet, mean: Mapping[str, Array]) -> dict[str, Array]:
    """Landmark name -> the measured mean of the marker that names it (recorded ones only).

    Raises:
        MarkerSetError: Two markers name the same landmark.
    """
    out: dict[str, Array] = {}
    owner: dict[str, str] = {}
    for m in marker_set.markers:
        name = m.anatomical
        if name is None:
            continue
        if name in owner:
            raise MarkerSetError(
                marker_set.source,
                f"markers.{m.name}.landmark",
                f"{name!r} is also markers.{owner[name]}'s: one marker a landmark",
            )
        owner[name] = m.name
        if m.name in mean:
            out[name] = mean[m.name]
    return out


# -- calibrate -----------------------------------------------------------------------------


def _measured_lengths(
    kind: str, plan: ChainPlan, subject_at: Subject, table: str
) -> tuple[dict[str, float], dict[str, str], str]:
    """Lengths of ``kind`` from the plan (the sides' mean), the head and neck split as the
    table's, and the text naming those left to the table ("" if none) with their landmarks."""
    tab = load_table(table)
    lengths: dict[str, float] = {}
    how: dict[str, str] = {}
    for name, values in plan.lengths.items():
        if name == "neck+head":
            neck = segment_length(subject_at, "neck", tab)
            head = segment_length(subject_at, "head", tab)
            total = float(np.mean(values))
            lengths["neck"], lengths["head"] = (
                total * neck / (neck + head),
                total * head / (neck + head),
            )
            how["neck"] = how["head"] = plan.how[name]
            continue
        lengths[name] = float(np.mean(values))
        how[name] = plan.how[name] + (f" (mean of {len(values)} sides)" if len(values) > 1 else "")
    left = [n for n in LENGTH_NAMES[kind] if n not in lengths]
    needs = {n: plan.missing.get(n, plan.missing.get("neck+head", ())) for n in left}
    return lengths, how, "; ".join(f"{n} (needs {', '.join(needs[n])})" for n in left)


def _height(
    height: float | None,
    lengths: Mapping[str, float],
    mass: float,
    sex: Sex,
    table: str,
    notes: list[str],
) -> float:
    """The given height, or one estimated from the measured lengths and the table."""
    if height is not None:
        return float(height)
    ref = Subject(1.75, mass, sex)
    tab = load_table(table)
    estimate = sum(segment_length(ref, n, tab) for n in lengths)
    h = 1.75 * sum(lengths.values()) / estimate
    say(
        notes,
        f"height not given: {h:.3f} m from the measured {', '.join(lengths)} and table "
        f"{table} (give the height)",
    )
    return h


def _place(
    fit: StaticFit,
    q: Array,
    marker_set: MarkerSet,
    mean: Mapping[str, Array],
    spread: Mapping[str, float],
) -> tuple[MarkerSet, tuple[MarkerRow, ...]]:
    """Each marker without an offset placed at its measured mean in its frame at ``q``."""
    model, data = fit.model, fit.data
    pin.framesForwardKinematics(model, data, q)
    placed, rows = [], []
    for m in marker_set.markers:
        pose = data.oMf[model.getFrameId(m.frame)]
        was_placed = m.offset is None
        if was_placed:
            if m.name not in mean and not m.track:
                continue  # a static-only landmark the trial lacks: its length fell back
            if m.name not in mean:
                raise MarkerSetError(
                    marker_set.source,
                    f"markers.{m.name}",
                    "not recorded in the static trial, so it cannot be placed: record it "
                    "there, or give its offset",
                )
            offset = tuple(float(v) for v in pose.rotation.T @ (mean[m.name] - pose.translation))
            m = Marker(m.name, m.frame, offset, m.weight, m.landmark, m.description, m.track)  # type: ignore[arg-type]
        at = pose.rotation @ np.asarray(m.offset) + pose.translation
        residual = float(np.linalg.norm(at - mean[m.name])) if m.name in mean else math.nan
        placed.append(m)
        rows.append(
            MarkerRow(
                m.name,
                m.frame,
                m.landmark,
                was_placed,
                m.offset,  # type: ignore[arg-type]
                residual,
                spread.get(m.name, math.nan),
            )
        )
    return MarkerSet(tuple(placed), marker_set.source), tuple(rows)


def _static_pose(
    chain: Chain,
    plan: ChainPlan,
    marker_set: MarkerSet,
    mean: Mapping[str, Array],
    notes: list[str],
) -> tuple[StaticFit, Array, tuple[TargetRow, ...]]:
    """The calibrated model's static pose: its centres and axes, and the markers whose offsets
    the set gives, fitted to the measured ones."""
    from humanbody.motion.ik import check_marker_set

    robot = load_model(chain)
    check_marker_set(marker_set, robot, placed=False)
    targets = list(plan.targets)
    for m in marker_set.markers:
        if m.offset is not None and m.name in mean:
            targets.append(
                Target(m.name, m.frame, np.asarray(m.offset), mean[m.name], m.weight, True)
            )
    fit = StaticFit(robot, targets)
    q = fit.solve()
    free = fit.free_joints()
    if free:
        say(notes, f"static pose: the landmarks leave {', '.join(free)} free; held at 0 there")
    rows = tuple(
        TargetRow(tg.name, tg.frame, float(np.linalg.norm(p - tg.point)))
        for tg, p in zip(targets, fit.positions(q), strict=True)
        if not tg.local
    )
    return fit, q, rows


def calibrate(
    kind: str,
    marker_set: MarkerSet,
    names: Sequence[str],
    t: npt.ArrayLike,
    xyz: npt.ArrayLike,
    *,
    mass: float,
    height: float | None = None,
    sex: Sex | str = Sex.MALE,
    side: str = "right",
    name: str = "subject",
    table: str = DEFAULT_TABLE,
    variant: str | None = None,
    floating_base: bool = False,
    time_range: tuple[float, float] | None = None,
    source: str = "static trial",
    lab_axes: str = "x,y,z",
) -> CalibrationResult:
    """Calibrate chain ``kind`` to a static trial (see the module's docstring).

    Args:
        kind: ``"leg"``, ``"arm"`` or ``"body"``.
        marker_set: The markers: their frames, landmarks, and offsets for those not placed.
        names: The trial's marker names (M).
        t: (N,) times [s].
        xyz: (N, M, 3) positions in the model's z-up world [m], NaN where missing.
        mass: Body mass [kg].
        height: Standing height [m]; None: estimated from the measured lengths (said).
        sex: Selects the table rows.
        side: The limb's side (``leg``, ``arm``); the body has both.
        name: The subject's name (in the model's provenance).
        table: Anthropometric table (lengths not measured, masses, inertias).
        variant: The builder's variant (``leg``, ``body``); None: the builder's default.
        floating_base: Build the model on a free joint.
        time_range: (first, last) time averaged [s]; None: every frame.
        source: The trial's name, for messages.
        lab_axes: The lab axes the trial was turned by (recorded with the result).

    Raises:
        UnknownChain: ``kind`` is not in ``CHAINS``.
        MarkerError: Too few static frames, a marker that moves, or a static subject who is
            not upright in the z-up world (the lab's axes not given).
        MarkerSetError: No landmark recorded, a missing root landmark, a marker to place
            that the trial lacks, a frame the model lacks, or two markers on one landmark.
        InvalidMeasurement: The subject (height, mass, a measured length) is refused.
    """
    from humanbody._version import __version__
    from humanbody.exceptions import UnknownChain

    if kind not in CHAINS:
        raise UnknownChain(kind, CHAINS)
    try:
        sex = Sex(sex)
    except ValueError as e:
        raise InvalidMeasurement("sex", sex, accepted="female or male") from e
    if kind != "body" and side not in SIDES:
        raise InvalidMeasurement("side", side, accepted="right or left")
    mean, spread, frames, span = static_mean(
        names, t, xyz, marker_set.names, time_range=time_range, source=source
    )
    lm = landmark_positions(marker_set, mean)
    notes: list[str] = []
    guess = Subject(1.75 if height is None else height, mass, sex)
    hint = segment_length(guess, "humerus", load_table(table))
    named = {m.anatomical: m.name for m in marker_set.markers if m.anatomical}
    sources = Sources(marker_set.source, source, named)
    plan = plan_chain(kind, side, lm, notes, humerus_hint=hint, sources=sources)
    lengths, how, left = _measured_lengths(kind, plan, guess, table)
    if height is None and not lengths:
        absent = [m.name for m in marker_set.markers if m.anatomical and m.name not in names]
        why = ""
        if absent:  # the set names markers the trial lacks: say so first, it is the likely cause
            more = f" (and {len(absent) - 4} more)" if len(absent) > 4 else ""
            has = ", ".join(names[:12]) + (" ..." if len(names) > 12 else "")
            why = (
                f" (the static trial lacks the set's landmark markers {', '.join(absent[:4])}"
                f"{more}; it has {has})"
            )
        raise MarkerSetError(
            marker_set.source,
            "landmark",
            f"no length of the {kind} measured: no landmarks for {left}{why}; give the height "
            "to build it from the table's lengths",
        )
    if left:
        say(notes, f"scale {kind}: no landmarks for {left}: the table's {table} lengths kept")
    h = _height(height, lengths, mass, sex, table, notes)
    subject = Subject(h, mass, sex, lengths, name=name)
    options: dict[str, object] = {"table": table, "floating_base": floating_base}
    if kind != "body":
        options["side"] = side
    if variant is not None and kind != "arm":
        options["variant"] = variant
    chain = build(kind, subject, **options)
    fit, q, target_rows = _static_pose(chain, plan, marker_set, mean, notes)
    placed, marker_rows = _place(fit, q, marker_set, mean, spread)
    tracking = tuple(m for m in placed.markers if m.track)
    placed = MarkerSet(tracking, f"{marker_set.source} calibrated on {source}")
    length_rows = _length_rows(kind, chain, Subject(h, mass, sex), table, how)
    angles = _static_angles(fit.model, q)
    header = f"humanbody scale {kind} (humanbody {__version__}) on {source}"
    return CalibrationResult(
        kind=kind,
        subject=subject,
        chain=chain,
        urdf=to_string(chain, header=header),
        marker_set=placed,
        centres={k: tuple(float(c) for c in v) for k, v in plan.centres.items()},  # type: ignore[misc]
        lengths=length_rows,
        markers=marker_rows,
        targets=target_rows,
        static_angles=angles,
        static_base=tuple(float(v) for v in q[:7]),
        frames=frames,
        time_range=span,
        notes=tuple(notes),
        source=source,
        lab_axes=lab_axes,
    )


def _length_rows(kind: str, chain, at_height: Subject, table: str, how: dict) -> tuple:
    """Each length of the chain beside the table's estimate at the subject's height."""
    tab = load_table(table)
    return tuple(
        LengthRow(
            n, chain.length(n), segment_length(at_height, n, tab), how.get(n, f"table {table}")
        )
        for n in LENGTH_NAMES[kind]
    )


def _static_angles(model, q) -> dict[str, float]:
    """The static pose's hinge angles by joint name [rad] (the free root left out)."""
    angles = {}
    for i in range(2, model.njoints):
        j = model.joints[i]
        if j.nq == 1:
            angles[model.names[i]] = float(q[j.idx_q])
    return angles


def calibrate_static(
    kind: str,
    static: str | Path,
    marker_set: str | Path | MarkerSet,
    *,
    mass: float,
    lab_axes: str | LabAxes | None = None,
    **options: object,
) -> CalibrationResult:
    """``calibrate`` on a static trial file (TRC or C3D, read by ``read_markers`` with gaps
    left as they are) and a marker set file (or set), the trial turned by ``lab_axes``
    (``parse_lab_axes``; None: the lab is z-up already).

    Raises:
        InputFileError, MarkerError: The trial cannot be read (see ``read_markers``).
        MarkerSetError: The set cannot be read (see ``read_marker_set``).
        ValueError: ``lab_axes`` is malformed (``parse_lab_axes``' message).
        And as ``calibrate``.
    """
    from humanbody.motion.lab_axes import IDENTITY, markers_to_world, parse_lab_axes
    from humanbody.motion.markers import read_markers

    if isinstance(lab_axes, LabAxes):
        axes = lab_axes
    else:
        axes = parse_lab_axes(IDENTITY if lab_axes is None else lab_axes)
    if not isinstance(marker_set, MarkerSet):
        marker_set = read_marker_set(marker_set)
    data = markers_to_world(read_markers(static, allow_gaps=True), axes)
    return calibrate(
        kind,
        marker_set,
        data.names,
        data.t,
        data.xyz,
        mass=mass,
        source=str(static),
        lab_axes=axes.spec,
        **options,  # type: ignore[arg-type]
    )
