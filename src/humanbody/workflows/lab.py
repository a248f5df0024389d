"""Lab data through a model: frame positions along measured angles (``humanbody fk``), joint
torques with external loads (``id``), joint angles from measured markers (``ik``) and a model
calibrated on a static trial (``scale``). Files in, frozen results out; ``reports`` writes them.

The options are checked here in the order the command line has always checked them, and refused
with its words (``InvalidOption``: ``--platform-body applies to --loads FILE.c3d only``).
``stage``, where given, is told the name of each stage as it starts (the command line's
progress bar); ``note`` is told what a run says on the way (which marker set ``ik`` took).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from humanbody.constants import DEFAULT_GRAVITY, MAX_GAP_LIMIT_S, MAX_IK_FRAMES
from humanbody.dynamics import batched
from humanbody.dynamics.inverse import (
    body_names,
    external_forces,
    generalized_force_columns,
    residual_summary,
    rnea,
    with_free_root,
)
from humanbody.dynamics.kinematics import frame_positions
from humanbody.exceptions import InvalidOption
from humanbody.model.pinocchio import RobotModel, load_model
from humanbody.motion.lab_axes import LabAxes
from humanbody.motion.load_data import GROUND_NAMES
from humanbody.motion.loads import ExternalLoads
from humanbody.motion.motion import base_motion, motion_from_trajectory
from humanbody.workflows.angles import AngleFile

if TYPE_CHECKING:  # ik and scale import them when they run: fk and id need neither (80 ms)
    from humanbody.motion.calibration import CalibrationResult
    from humanbody.motion.ik import IKResult, MarkerSet

Array = npt.NDArray[np.float64]
#: Told the name of each stage of a run as it starts.
Stage = Callable[[str], object]
#: Told each line a run says on the way.
Note = Callable[[str], object]


def _start(stage: Stage | None, name: str) -> None:
    if stage is not None:
        stage(name)


# -- fk -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class FkRun:
    """Frame positions along a trajectory.

    Attributes:
        t: (N,) times [s].
        frames: The frames, in the order asked for.
        positions: Per frame, its (N, 3) positions [m] in the world or ``relative_to``.
        relative_to: The frame the positions are expressed in (None: the world).
    """

    t: Array
    frames: tuple[str, ...]
    positions: Mapping[str, Array]
    relative_to: str | None = None


def forward_kinematics(
    urdf: str | Path,
    angles: AngleFile,
    *,
    frames: Sequence[str] | None = None,
    relative_to: str | None = None,
    stage: Stage | None = None,
) -> FkRun:
    """The positions of ``frames`` (default: the model's effector) of the model ``urdf`` along
    the ``angles`` (a floating-base model's ``base_*`` columns move its root).

    Raises:
        InputFileError, UrdfError: The model cannot be read.
        UnknownFrame: A frame (or ``relative_to``) is not in the model.
        TrajectoryError: The angles cannot be read (see ``motion.trajectory.read_angles``).
    """
    robot = load_model(urdf)
    frames = tuple(frames or [robot.default_frame])
    for f in [*frames, *([relative_to] if relative_to else [])]:
        robot.frame_id(f)
    _start(stage, "reading the angles")
    traj = angles.read(robot)
    _start(stage, "kinematics")
    base = None
    if traj.base is not None:  # a floating-base model's base_* columns
        base = base_motion(np.asarray(traj.t), np.asarray(traj.base))[0]
    q = robot.configuration(traj.angles, traj.joints, base)
    if len(q) >= batched.MIN_CONFIGURATIONS and batched.supported(robot):
        # numpy over blocks, a sample cross-checked against Pinocchio (dynamics.batched)
        pos, _ = batched.cross_checked_positions(robot, q, list(frames), relative_to)
    else:
        pos = frame_positions(robot, q, list(frames), relative_to=relative_to)
    return FkRun(traj.t, frames, pos, relative_to)


# -- id -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class IdRun:
    """Generalised forces along a trajectory (RNEA, with the external loads).

    Attributes:
        robot: The model the forces are of (on a free root when the angles carry a base pose).
        t: (N,) times [s].
        names: A name per generalised force: the root's residuals (floating base), then the
            joints (``dynamics.inverse.generalized_force_columns``).
        columns: (N,) values per name [N m or N; per kg with ``mass``].
        mass: The body mass the forces are divided by [kg] (``per_kg``), else None.
        residuals: A floating base's root residuals, in one line; None on a fixed base.
        loads: The external loads applied, in the world frame (after the lab axes), or None.
    """

    robot: RobotModel
    t: Array
    names: tuple[str, ...]
    columns: tuple[Array, ...]
    mass: float | None = None
    residuals: str | None = None
    loads: ExternalLoads | None = None


def subject_mass(robot: RobotModel) -> float | None:
    """The subject's mass of a humanbody model (its provenance ``mass_kg``), if usable."""
    try:
        mass = float(robot.metadata.provenance.get("mass_kg"))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return None
    return mass if math.isfinite(mass) and mass > 0 else None


def normalising_mass(
    urdf: str | Path, robot: RobotModel, *, per_kg: bool, mass: float | None
) -> float | None:
    """The mass of ``per_kg``: ``mass``, else the subject's (a humanbody model's provenance),
    else the model's total mass; None without ``per_kg``.

    Raises:
        InvalidOption: ``mass`` without ``per_kg``; a mass outside the subjects' range.
    """
    import pinocchio as pin

    if not per_kg:
        if mass is not None:
            raise InvalidOption("--mass applies to --per-kg only")
        return None
    from humanbody.person.subject import MASS_RANGE_KG

    lo, hi = MASS_RANGE_KG
    accepted = f"expected a body mass in [{lo:g}, {hi:g}] kg"
    if mass is not None:
        if not (math.isfinite(mass) and lo <= mass <= hi):
            raise InvalidOption(f"--mass {mass:g}: {accepted}")
        return float(mass)
    given = robot.metadata.provenance.get("mass_kg")
    if given is not None:
        try:
            value = float(given)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and lo <= value <= hi):
            raise InvalidOption(
                f'--per-kg: {urdf}: <provenance key="mass_kg"> is {given!r}, not '
                f"accepted: {accepted}; give --mass KG"
            )
        return value
    total = float(pin.computeTotalMass(robot.model))
    if not (math.isfinite(total) and total > 0):
        raise InvalidOption(
            f"--per-kg: {urdf}: the model's total mass is {total:g} kg, not accepted: "
            "expected > 0 kg; give --mass KG"
        )
    return total


def _axes(lab_axes: str | LabAxes) -> LabAxes:
    """``lab_axes`` as ``LabAxes`` (the command line parses them; a caller may give text).

    Raises:
        InvalidOption: Text that is not a proper rotation's ``X,Y,Z`` or a preset.
    """
    if isinstance(lab_axes, LabAxes):
        return lab_axes
    from humanbody.motion.lab_axes import parse_lab_axes

    try:
        return parse_lab_axes(lab_axes)
    except ValueError as e:
        raise InvalidOption(f"--lab-axes {e}") from e


def _loads_in_world(
    robot: RobotModel,
    loads: ExternalLoads,
    coordinate_map: object | None,
    lab_axes: str | LabAxes | None,
) -> ExternalLoads:
    """Loads with their bodies mapped through the coordinate map's [bodies] (loads on bodies
    the model lacks left out, with one line) and the lab's quantities in our world."""
    from humanbody.motion.lab_axes import loads_to_world
    from humanbody.motion.opensim_loads import map_load_bodies

    bodies, map_name = None, None
    if coordinate_map is not None:
        from humanbody.motion.trajectory import load_coordinate_map

        cmap = load_coordinate_map(coordinate_map)  # type: ignore[arg-type]
        bodies, map_name = cmap.bodies, cmap.name
    loads = map_load_bodies(loads, body_names(robot), robot.joint_names, bodies, map_name)
    if lab_axes is not None:
        loads = loads_to_world(loads, _axes(lab_axes))
    return loads


def read_id_loads(
    robot: RobotModel,
    loads: str | Path | None,
    *,
    platform_bodies: Sequence[tuple[int, str]] = (),
    coordinate_map: object | None = None,
    lab_axes: str | LabAxes | None = None,
) -> ExternalLoads | None:
    """The external loads of ``id`` (None without ``loads``), their bodies mapped and checked.

    ``platform_bodies``: (platform number from 1, body) pairs of a C3D's force platforms.

    Raises:
        InvalidOption: Platforms or lab axes without loads; a platform given twice.
        And as ``motion.loads.read_loads`` and ``ExternalLoads.check_bodies``.
    """
    from humanbody.motion.loads import read_loads

    if loads is None:
        if platform_bodies:
            raise InvalidOption("--platform-body applies to --loads FILE.c3d only")
        if lab_axes is not None:
            raise InvalidOption("--lab-axes applies to --loads only (the angles are the model's)")
        return None
    platforms: dict[int, str] = {}
    for number, body in platform_bodies:
        if number in platforms:
            raise InvalidOption(f"--platform-body {number}=...: platform {number} given twice")
        platforms[number] = body
    read = read_loads(loads, platform_bodies=platforms or None)
    read = _loads_in_world(robot, read, coordinate_map, lab_axes)
    read.check_bodies(body_names(robot))
    suffix = Path(loads).suffix.lower()
    if suffix in (".c3d", ".xml"):  # force plates: ground reactions
        _check_reactions_up(read, loads, stated=lab_axes is not None, plates=suffix == ".c3d")
    return read


#: A ground reaction counts as loaded above this force [N] (the usual plate threshold, 20 N,
#: with a margin for the plates' noise).
LOADED_N = 50.0
#: A loaded ground reaction's mean must point within this angle of our world's up [deg]: a
#: walk's or a run's shear stays within about 20 deg of the vertical force.
REACTION_FROM_UP_DEG = 45.0


def _check_reactions_up(
    loads: ExternalLoads, path: str | Path, *, stated: bool, plates: bool
) -> None:
    """Each ground reaction, averaged over its loaded samples, points up in our z-up world:
    a C3D's force plates, and an OpenSim ExternalLoads file's forces in ground on a foot (a
    body of the model named foot, toe or calcn; other forces in ground, a hand's or an
    exoskeleton's, are not judged). Otherwise the lab's axes are not ours: refused when
    ``--lab-axes`` was not given (a y-up lab read as z-up gave moments a hundred times off,
    exit 0), said in one line when it was. Only a reaction of a steady direction is judged
    (its mean at least half its mean size: a foot's is about 0.95).

    Raises:
        LoadError: A reaction more than ``REACTION_FROM_UP_DEG`` from up, lab axes not given.
    """
    from humanbody.exceptions import LoadError

    axes = ("+x", "-x", "+y", "-y", "+z", "-z")
    for load in loads.loads:
        foot = any(word in load.body.lower() for word in ("foot", "toe", "calcn"))
        if load.force_frame not in GROUND_NAMES or not (plates or foot):
            continue
        force = np.asarray(load.force, dtype=float)
        size = np.linalg.norm(force, axis=1)
        loaded = size > LOADED_N
        if not loaded.any():
            continue
        mean = force[loaded].mean(axis=0)
        steady = float(np.linalg.norm(mean))
        if not steady >= 0.5 * float(size[loaded].mean()):
            continue
        angle = float(np.degrees(np.arccos(np.clip(mean[2] / steady, -1.0, 1.0))))
        if angle <= REACTION_FROM_UP_DEG:
            continue
        k = int(np.argmax(np.abs(mean)))
        told = (
            f"the ground reaction points {angle:.0f} deg from up in our z-up world (expected "
            f"within {REACTION_FROM_UP_DEG:g} deg), mostly along "
            f"{axes[2 * k + int(mean[k] < 0)]} (its mean over {int(loaded.sum())} loaded "
            f"samples: ({mean[0]:.0f}, {mean[1]:.0f}, {mean[2]:.0f}) N)"
        )
        if not stated:
            raise LoadError(
                str(path),
                load.name,
                f"{told}: give the lab's axes, --lab-axes X,Y,Z (opensim = x,-z,y: a y-up lab "
                "with x forward; x,y,z: the lab is ours, for a plate that is not under a foot)",
            )
        from humanbody.warnings import ExternalLoadsWarning

        warnings.warn(
            f"{path}: {load.name}: {told}, with the lab axes given",
            ExternalLoadsWarning,
            stacklevel=3,
        )


def _loads_cutoff(
    cutoff_hz: float | None, path: str | Path | None, loads: ExternalLoads | None
) -> float | None:
    """``cutoff_hz``, else an OpenSim ExternalLoads file's cutoff for the load kinematics
    (said, as an ``ExternalLoadsWarning``)."""
    hz = getattr(loads, "kinematics_cutoff_hz", None)
    if cutoff_hz is not None or hz is None:
        return cutoff_hz
    from humanbody.warnings import ExternalLoadsWarning

    warnings.warn(
        f"{path}: angles low-pass filtered at {hz:g} Hz, the file's "
        "lowpass_cutoff_frequency_for_load_kinematics (--cutoff overrides it)",
        ExternalLoadsWarning,
        stacklevel=3,
    )
    return float(hz)


def inverse_dynamics(
    urdf: str | Path,
    angles: AngleFile,
    *,
    loads: str | Path | None = None,
    platform_bodies: Sequence[tuple[int, str]] = (),
    lab_axes: str | LabAxes | None = None,
    per_kg: bool = False,
    mass: float | None = None,
    gravity: Sequence[float] = DEFAULT_GRAVITY,
    robot: RobotModel | None = None,
    stage: Stage | None = None,
) -> IdRun:
    """The generalised forces of the model ``urdf`` along the ``angles`` (filtered at their
    ``cutoff_hz``, else at an ExternalLoads file's own cutoff), with the external ``loads``
    (TOML, OpenSim ExternalLoads .xml, C3D force platforms; their bodies through the angles'
    coordinate map, their ground quantities through ``lab_axes``).

    Angles with a base pose (``ik --floating-base``) move the model's root on a free joint.
    ``per_kg``: divided by ``mass``, else the subject's mass in the model, else the model's
    total mass. ``robot``, when given, is ``urdf`` loaded (not reloaded).

    Raises:
        InvalidOption: As ``normalising_mass`` and ``read_id_loads``.
        And as ``motion.trajectory.read_angles`` and ``motion.loads.read_loads``.
    """
    robot = load_model(urdf) if robot is None else robot
    body_mass = normalising_mass(urdf, robot, per_kg=per_kg, mass=mass)
    _start(stage, "reading the angles")
    traj = angles.read(robot, base=True)
    if traj.base is not None and not robot.floating_base:
        # ik --floating-base's base pose: the model's root moves on a free joint, as in ik.
        robot = with_free_root(robot)
    external = read_id_loads(
        robot,
        loads,
        platform_bodies=platform_bodies,
        coordinate_map=angles.coordinate_map,
        lab_axes=lab_axes,
    )
    _start(stage, "derivatives")
    motion = motion_from_trajectory(
        traj, cutoff_hz=_loads_cutoff(angles.cutoff_hz, loads, external)
    )
    _start(stage, "dynamics")
    # the motion's own arrays where they are the model's already (deleted below: not shared)
    q = robot.configuration(motion.q, motion.joints, motion.base_q, copy=False)
    v = robot.tangent(motion.v, motion.joints, copy=False)
    a = robot.tangent(motion.a, motion.joints, copy=False)
    if motion.base_v is not None:
        v[:, :6], a[:, :6] = motion.base_v, motion.base_a
    t = motion.t
    del traj, motion  # q, v, a hold their numbers now: not kept twice (10^6 rows)
    fext = None if external is None else external_forces(robot, q, external, t)
    tau = rnea(robot, q, v, a, gravity=gravity, fext=fext)
    del v, a, fext
    residuals = None
    if robot.floating_base:
        body = body_mass if body_mass is not None else subject_mass(robot)
        residuals = residual_summary(robot, q, tau, gravity, body)
    if body_mass is not None:
        tau = tau / body_mass
    names, cols = generalized_force_columns(robot, q, tau)
    return IdRun(robot, t, tuple(names), tuple(cols), body_mass, residuals, external)


# -- ik -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class IkRun:
    """The fit of a marker recording.

    Attributes:
        result: Angles (and base pose), marker errors, the marker set fitted.
        calibrated: The calibrated set beside the URDF that was fitted (``humanbody scale``'s),
            else None.
    """

    result: IKResult
    calibrated: Path | None = None


def marker_set_file(path: str | Path) -> Path:
    """A marker set's file, or the name of a shipped set (``opensim_gait_leg``: the markers of
    OpenSim's gait models, docs/markers.md) when no such file exists."""
    from humanbody.motion.ik import marker_set_path

    path = Path(path)
    if not path.exists() and path.suffix == "" and marker_set_path(path.name).is_file():
        return marker_set_path(path.name)
    return path


def ik_marker_set(
    urdf: str | Path, robot: RobotModel, marker_set: str | Path | None = None
) -> tuple[MarkerSet, Path | None]:
    """``marker_set`` (a file or a shipped set's name), else the set ``humanbody scale``
    calibrated beside ``urdf`` (and its path), else the chain's shipped set.

    Raises:
        InvalidOption: No set given, none beside the URDF and none shipped for the chain.
        MarkerSetError: The set cannot be read, or does not fit the model.
    """
    from humanbody.motion.ik import (
        calibrated_marker_set_path,
        find_calibrated_marker_set,
        marker_set_path,
        read_marker_set,
    )

    if marker_set is not None:
        return read_marker_set(marker_set_file(marker_set), robot), None
    calibrated = find_calibrated_marker_set(urdf, robot)
    if calibrated is not None:
        return calibrated, calibrated_marker_set_path(urdf)
    kind = robot.metadata.kind
    if not kind or not marker_set_path(kind).is_file():
        raise InvalidOption(
            f"{urdf}: no default marker set for this model (chain {kind or 'unknown'}); "
            "give --marker-set FILE.toml"
        )
    return read_marker_set(marker_set_path(kind), robot), None


def inverse_kinematics(
    urdf: str | Path,
    markers: str | Path,
    *,
    marker_set: str | Path | None = None,
    floating_base: bool = False,
    lab_axes: str | LabAxes | None = None,
    max_gap: float | None = None,
    progress: bool = False,
    note: Note | None = None,
) -> IkRun:
    """The angles (and, ``floating_base``, the base pose) of the model ``urdf`` that fit the
    ``markers`` (TRC or C3D, turned by ``lab_axes``) with the set ``ik_marker_set`` finds.

    Only the set's markers are judged; the frames before the first and after the last in
    which all of them are recorded are left out (one warning line says which); gaps up to
    ``max_gap`` [s] (default: the marker reader's) are filled. ``note`` is told when the set
    is the calibrated one beside the URDF.

    Raises:
        InvalidOption: ``max_gap`` outside [0, MAX_GAP_LIMIT_S]; a frame without any marker
            of the set; as ``ik_marker_set``.
        And as ``motion.markers.read_markers`` and ``motion.ik.solve_ik``.
    """
    from humanbody.motion.ik import frames_without_markers, solve_ik
    from humanbody.motion.markers import read_markers  # the one coupling to the marker readers

    limit = MAX_GAP_LIMIT_S
    if max_gap is not None and not (math.isfinite(max_gap) and 0 <= max_gap <= limit):
        raise InvalidOption(f"--max-gap {max_gap:g}: expected a number in [0, {limit:g}] s")
    robot = load_model(urdf)
    chosen, calibrated = ik_marker_set(urdf, robot, marker_set)
    scales_axes = _calibrated_lab_axes(calibrated) if lab_axes is None else None
    if calibrated is not None and note is not None:
        axes_said = (
            f"; the markers in its static trial's lab axes, {scales_axes[0]}; --lab-axes "
            "sets others"
            if scales_axes
            else ""
        )
        note(f"ik: marker set {calibrated} (calibrated by humanbody scale{axes_said})")
    if scales_axes:
        lab_axes = scales_axes[1]
    gap = {} if max_gap is None else {"max_gap_s": max_gap}
    data = read_markers(markers, used=chosen.names, max_frames=MAX_IK_FRAMES, **gap)
    if lab_axes is not None:
        from humanbody.motion.lab_axes import markers_to_world

        data = markers_to_world(data, _axes(lab_axes))
    # A frame without any marker of the set would be a row of NaN angles, which fk, id and
    # OpenSim refuse: refused here, naming the frames. After the trimming, such frames can only
    # lie inside the recording (a gap that read_markers did not fill).
    empty = frames_without_markers(chosen, data.names, data.xyz, str(markers))
    if empty:
        (a, b), more = empty[0], sum(y - x + 1 for x, y in empty[1:])
        first = getattr(data, "first_frame", 0)
        raise InvalidOption(
            f"--markers {markers}: frames {first + a + 1}-{first + b + 1} (t = "
            f"{data.t[a]:.6g}-{data.t[b]:.6g} s){f' and {more} more' if more else ''} have none "
            f"of the marker set's {len(chosen.markers)} markers; expected at least one in "
            "every frame (fill the gap: --max-gap)"
        )
    result = solve_ik(
        robot,
        chosen,
        data.names,
        data.t,
        data.xyz,
        floating_base=floating_base,
        source=str(markers),
        progress=progress,
    )
    if result.base is not None:
        _say_if_not_upright(result.base, str(markers), lab_axes is not None)
    return IkRun(result, calibrated)


#: A fitted floating base whose up axis (its z at zero: our models stand z-up) leans more than
#: this from our world's up on average is said [deg].
UPRIGHT_DEG = 60.0


def _calibrated_lab_axes(calibrated: Path | None) -> tuple[str, LabAxes] | None:
    """The lab axes ``humanbody scale`` read the static trial in (its calibrated set's
    ``lab_axes``: the text and the axes), when other than our world's; else None.

    Raises:
        InvalidOption: ``lab_axes`` is not a proper rotation's ``X,Y,Z``.
    """
    if calibrated is None:
        return None
    import tomllib

    from humanbody.motion.lab_axes import parse_lab_axes

    try:
        text = tomllib.loads(calibrated.read_text(encoding="utf-8")).get("lab_axes")
    except (OSError, ValueError):  # read and checked already by ik_marker_set
        return None
    if text is None:
        return None
    try:
        axes = parse_lab_axes(text) if isinstance(text, str) else None
    except ValueError as e:
        raise InvalidOption(f"{calibrated}: lab_axes {e}") from e
    if axes is None:
        raise InvalidOption(f"{calibrated}: lab_axes {text!r}: expected a text X,Y,Z")
    return None if axes.is_identity else (text, axes)


def _say_if_not_upright(base: Array, source: str, stated: bool) -> None:
    """One line when the fitted base leans more than ``UPRIGHT_DEG`` from our world's up on
    average (the mean of its up axis over the frames): a subject lying down is possible, a y-up
    lab read as z-up is likelier (base roll -89 deg on Rajagopal's walking trial)."""
    import pinocchio as pin

    rpy = base[np.isfinite(base[:, 3:]).all(axis=1), 3:]
    if not len(rpy):
        return
    # the third column of R = Rz(yaw) Ry(pitch) Rx(roll): the base's up axis in our world
    mean = np.mean([pin.rpy.rpyToMatrix(*r)[:, 2] for r in rpy], axis=0)
    size = float(np.linalg.norm(mean))
    if size == 0:
        return
    lean = float(np.degrees(np.arccos(np.clip(mean[2] / size, -1.0, 1.0))))
    if lean <= UPRIGHT_DEG:
        return
    from humanbody.warnings import LabAxesWarning

    hint = "" if stated else "; if the lab is y-up, give --lab-axes (opensim = x,-z,y)"
    warnings.warn(
        f"{source}: the fitted base leans {lean:.0f} deg from our z-up world's up on average "
        f"(its up axis ({mean[0] / size:.2f}, {mean[1] / size:.2f}, {mean[2] / size:.2f})){hint}",
        LabAxesWarning,
        stacklevel=3,
    )


# -- scale --------------------------------------------------------------------------------


def scale(
    kind: str,
    static: str | Path,
    marker_set: str | Path,
    *,
    mass: float,
    name: str,
    height: float | None = None,
    sex: str = "male",
    side: str = "right",
    lab_axes: str | LabAxes | None = None,
    time_range: tuple[float, float] | None = None,
    variant: str | None = None,
    floating_base: bool = False,
) -> CalibrationResult:
    """Chain ``kind`` (arm, body, leg) of the subject ``name`` calibrated on the static trial
    with ``marker_set`` (a file or a shipped set's name): ``motion.calibration.calibrate_static``.
    ``reports.calibration.write_calibration`` writes the URDF and the calibrated set.

    Raises:
        As ``motion.calibration.calibrate_static``.
    """
    from humanbody.motion.calibration import calibrate_static

    return calibrate_static(
        kind,
        static,
        marker_set_file(marker_set),
        mass=mass,
        height=height,
        sex=sex,
        side=side,
        lab_axes=lab_axes,
        time_range=time_range,
        variant=variant,
        floating_base=floating_base,
        name=name,
    )
