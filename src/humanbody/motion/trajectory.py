"""Joint-angle trajectories: reading and validating motion files.

Three formats are read (``docs/lab-data.md``):

* our CSV: column ``t`` [s or ms], one column per joint [rad or deg], optional ``JOINT_v`` and
  ``JOINT_a`` derivative columns;
* OpenSim motion files (``.mot``, ``.sto``): a header closed by ``endheader``, ``inDegrees=yes|no``,
  a ``time`` column [s], one column per coordinate (OpenSim 4 states files'
  ``/jointset/J/COORD/value`` and ``.../speed`` columns too);
* Kinovea's angular-kinematics CSV export: a quoted ``Time (ms)`` column (localised, e.g.
  ``Temps (ms)``), one column per angle object, comma- or semicolon-separated with decimal points
  or commas, angles in degrees (Kinovea's default unit).

Column names that are not the model's joints are translated by a coordinate map
(``--coordinate-map opensim``, or a TOML file of the same layout): OpenSim's (or Kinovea's) name
-> our joint, our angle = sign x theirs + offset.
"""

from __future__ import annotations

import csv
import math
import re
import tomllib
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
import numpy.typing as npt

from humanbody.exceptions import InputFileError, TrajectoryError
from humanbody.model.pinocchio import RobotModel
from humanbody.motion.columnar import csv_values, read_parquet
from humanbody.motion.joint_limits import check_limits
from humanbody.motion.opensim_table import MissingEndHeader, read_table
from humanbody.motion.timebase import uniform_grid
from humanbody.warnings import InputColumnsWarning


@dataclass(frozen=True)
class Trajectory:
    """Joint angles over time.

    Attributes:
        t: (N,) strictly increasing times [s].
        joints: Joint names, one per column of ``angles``.
        angles: (N, len(joints)) joint angles [rad].
        velocities: (N, len(joints)) given angular velocities [rad/s], NaN where not given;
            None when the file had no velocity column.
        accelerations: As ``velocities``, for accelerations [rad/s^2].
        base: (N, 6) pose of a floating base in the world: x, y, z [m], roll, pitch, yaw [rad]
            (R = Rz(yaw) Ry(pitch) Rx(roll), unwrapped over time), from the file's ``base_*``
            columns (``BASE_COLUMNS`` or OpenSim's ``BASE_FREEJOINT_COLUMNS``); None without.
    """

    t: npt.NDArray[np.float64]
    joints: tuple[str, ...]
    angles: npt.NDArray[np.float64]
    velocities: npt.NDArray[np.float64] | None = None
    accelerations: npt.NDArray[np.float64] | None = None
    base: npt.NDArray[np.float64] | None = None

    def __post_init__(self) -> None:
        for arr in (self.t, self.angles, self.velocities, self.accelerations, self.base):
            if arr is not None:
                arr.setflags(write=False)


# --------------------------------------------------------------------------- coordinate maps


@dataclass(frozen=True)
class MapEntry:
    """One column name of another tool: our joint, and our angle = sign x theirs + offset."""

    joint: str
    sign: float
    offset: float  # [rad]


@dataclass(frozen=True)
class CoordinateMap:
    """Column names of another tool (OpenSim coordinates, Kinovea angles) -> our joints.

    Attributes:
        name: ``opensim``, ``opensim-gait2392`` or the TOML file's path.
        entries: Name -> joint, sign, offset.
        unmodelled: Names known to the map that no joint of ours represents (ignored).
        bodies: The other tool's body names -> our links (``[bodies]``), for external loads.
    """

    name: str
    entries: dict[str, MapEntry] = field(default_factory=dict)
    unmodelled: frozenset[str] = frozenset()
    bodies: dict[str, str] = field(default_factory=dict)


#: Shipped maps: name -> (data file, variant).
SHIPPED_MAPS = {"opensim": ("opensim", None), "opensim-gait2392": ("opensim", "gait2392")}


def load_coordinate_map(spec: str | Path) -> CoordinateMap:
    """A shipped map (``opensim``: Rajagopal 2016 and arm26 names; ``opensim-gait2392``) or a
    TOML file: ``[coordinates.NAME]`` with ``joint``, optional ``sign`` (+1 or -1, default +1)
    and ``offset_deg`` (default 0), an optional ``unmodelled`` list of names to ignore, and
    an optional ``[bodies]`` table (the other tool's body -> our link, for external loads).

    Raises:
        InputFileError: An unknown map name, a missing file, or a malformed entry.
    """
    text = str(spec)
    if text in SHIPPED_MAPS:
        stem, variant = SHIPPED_MAPS[text]
        src = f"coordinate map {text}"
        raw = resources.files("humanbody").joinpath(f"data/coordinate_maps/{stem}.toml")
        meta = tomllib.loads(raw.read_text(encoding="utf-8"))
    else:
        path = Path(spec)
        src = str(path)
        if path.suffix.lower() != ".toml" or not path.is_file():
            raise InputFileError(
                src,
                "--coordinate-map: expected one of "
                + ", ".join(SHIPPED_MAPS)
                + " or an existing FILE.toml",
            )
        try:
            meta = tomllib.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
            raise InputFileError(src, f"cannot read as TOML ({e})") from e
        variant = None
    coords = meta.get("coordinates", {})
    if not isinstance(coords, dict) or not coords:
        raise InputFileError(src, "coordinates: expected [coordinates.NAME] tables")
    overrides = {}
    if variant is not None:
        overrides = meta["variants"][variant]["coordinates"]
    entries = {}
    for name, entry in coords.items():
        where = f"coordinates.{name}"
        if not isinstance(entry, dict):
            raise InputFileError(src, f"{where}: expected a table with joint, sign, offset_deg")
        entry = {**entry, **overrides.get(name, {})}
        joint = entry.get("joint")
        if not isinstance(joint, str) or not joint:
            raise InputFileError(src, f"{where}.joint: expected a joint name")
        sign = entry.get("sign", 1)
        if isinstance(sign, bool) or sign not in (1, -1):
            raise InputFileError(src, f"{where}.sign={sign!r} not accepted: expected 1 or -1")
        offset = entry.get("offset_deg", 0.0)
        if isinstance(offset, bool) or not isinstance(offset, int | float):
            raise InputFileError(src, f"{where}.offset_deg={offset!r}: expected a number")
        if not math.isfinite(offset):
            raise InputFileError(src, f"{where}.offset_deg={offset!r}: expected a finite number")
        entries[name] = MapEntry(joint, float(sign), math.radians(offset))
    unmodelled = meta.get("unmodelled", [])
    if not isinstance(unmodelled, list) or not all(isinstance(u, str) for u in unmodelled):
        raise InputFileError(src, "unmodelled: expected a list of names")
    bodies = meta.get("bodies", {})
    if not isinstance(bodies, dict) or not all(isinstance(v, str) and v for v in bodies.values()):
        raise InputFileError(src, 'bodies: expected a table NAME = "our link"')
    return CoordinateMap(text, entries, frozenset(unmodelled), dict(bodies))


# --------------------------------------------------------------------------- reading


#: Base-pose columns of ``humanbody ik --floating-base``: x, y, z [m] of the root in the world,
#: then roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)) [rad, or deg in a ``.mot``].
BASE_COLUMNS = ("base_tx", "base_ty", "base_tz", "base_roll", "base_pitch", "base_yaw")
#: The same pose as the coordinates of the OpenSim ``FreeJoint`` our ``.osim`` export writes
#: (``humanbody.interop.osim.OSIM_FREE_COORDINATES``: R = Rx(rx) Ry(ry) Rz(rz)), as OpenSim's IK
#: writes them.
BASE_FREEJOINT_COLUMNS = ("base_tx", "base_ty", "base_tz", "base_rx", "base_ry", "base_rz")
_BASE_NAMES = frozenset(BASE_COLUMNS + BASE_FREEJOINT_COLUMNS)
#: Columns of ``humanbody ik``'s CSV that report its fit, not the motion: not read.
IK_FIT_COLUMNS = ("rms_error_m", "max_error_m", "worst_marker")

#: Formats read_angles accepts, by the name the messages use.
FORMATS = ("csv", "opensim", "kinovea")

_KINOVEA_TIME = re.compile(r"[^()]*\(ms\)")
_STATES_COLUMN = re.compile(r"/jointset/[^/]+/([^/]+)/(value|speed)")


def read_angles(
    path: str | Path,
    robot: RobotModel,
    *,
    degrees: bool | None = None,
    allow_out_of_range: bool = False,
    time_unit: str | None = None,
    coordinate_map: CoordinateMap | str | Path | None = None,
    skip_unknown: bool = False,
    base: bool | None = None,
) -> Trajectory:
    """Read joint angles from our CSV, an OpenSim ``.mot``/``.sto`` or a Kinovea CSV export.

    Joints without a column stay at 0 rad. In our CSV, optional columns ``JOINT_v`` and
    ``JOINT_a`` give velocities and accelerations; in an OpenSim states file, ``.../speed``
    columns give velocities.

    Args:
        path: The motion file; ``.mot`` and ``.sto`` are read as OpenSim's, a CSV whose first
            column is Kinovea's ``Time (ms)`` as Kinovea's, any other as ours.
        robot: The model whose joints the columns name.
        degrees: Angles (and their derivatives) are in degrees (True) or radians (False).
            None takes the file's own unit: our CSV radians; OpenSim's ``inDegrees`` header,
            radians when it is missing (as OpenSim's ``Storage`` reads such a file; a warning
            says so); Kinovea degrees (its default unit, which its export does not state).
        allow_out_of_range: Accept angles outside the joint limits.
        time_unit: ``"s"`` or ``"ms"``, the unit of our CSV's column ``t`` (default s).
            OpenSim's time is in s and Kinovea's in ms; another value is refused.
        coordinate_map: Translates column names that are not the model's joints: a
            ``CoordinateMap``, a shipped map's name (``opensim``, ``opensim-gait2392``) or a
            TOML file (``load_coordinate_map``). Names the map knows but the model has no joint
            for are ignored with a warning.
        skip_unknown: Ignore (with a warning) columns that are neither the model's joints nor
            in the map, instead of refusing the file.
        base: Read the base-pose columns (``BASE_COLUMNS`` or ``BASE_FREEJOINT_COLUMNS``, all
            six or none) into ``Trajectory.base``; None reads them when the model has a
            floating base. Such columns are never skipped as unknown when read.

    Raises:
        InputFileError: The file is missing or unreadable, or the map cannot be read.
        TrajectoryError: A missing or non-monotonic time, a missing ``endheader``, a bad
            ``inDegrees``, an unknown or repeated column, an empty or non-numeric (NaN, inf)
            value, or an angle outside the joint limits.
    """
    path = Path(path)
    src = str(path)
    if not path.is_file():
        raise InputFileError(src, "no such file")
    if coordinate_map is not None and not isinstance(coordinate_map, CoordinateMap):
        coordinate_map = load_coordinate_map(coordinate_map)
    if time_unit not in (None, "s", "ms"):
        raise TrajectoryError(src, "t", f"time unit {time_unit!r} not accepted: expected s or ms")
    parquet = path.suffix.lower() == ".parquet"  # our table as Parquet, read by pyarrow
    if not parquet:
        _check_rows(path, src)
    fmt = "csv" if parquet else _detect(path)

    accept_base = robot.floating_base if base is None else base

    def plan(header: list[str]) -> _Plan:
        return _plan(src, fmt, header, robot, coordinate_map, skip_unknown, accept_base)

    if fmt == "opensim":
        table = _read_opensim(path, src, plan)
    elif fmt == "kinovea":
        table = _read_kinovea(path, src, plan)
    elif parquet:
        p, values = read_parquet(path, src, plan)
        table = _Table(p, values, lambda k: k + 1, None, None)  # rows counted from 1
    else:
        table = _read_csv(path, src, plan)
    return _assemble(src, fmt, table, robot, degrees, allow_out_of_range, time_unit)


def _check_rows(path: Path, src: str) -> None:
    """Refuse, from its line count alone, a file longer than ``MAX_ANGLE_ROWS`` rows."""
    from humanbody.constants import MAX_ANGLE_ROWS

    lines = 0
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            lines += block.count(b"\n")
    if lines > MAX_ANGLE_ROWS + 1000:  # the rows and a header of up to 1,000 lines
        raise TrajectoryError(
            src,
            "rows",
            f"{lines:,} lines: at most {MAX_ANGLE_ROWS:,} rows a run (split the recording)",
        )


@dataclass
class _Plan:
    """What each column of a file gives: the time column, and per angle or derivative column
    (column index, joint, kind q/v/a, sign, offset [rad], the file's name)."""

    time: int
    columns: list[tuple[int, str, str, float, float, str]]


@dataclass
class _Table:
    plan: _Plan
    values: npt.NDArray[np.float64]
    line: Callable[[int], int]  # file line of data row k
    time_scale: float | None  # s per unit of the time column; None: --time-unit decides
    in_degrees: bool | None  # what the file states; None: it does not say
    old_format: bool = False  # an OpenSim file without a version line (SIMM's, pre-4.0)


def _detect(path: Path) -> str:
    if path.suffix.lower() in (".mot", ".sto"):
        return "opensim"
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            for text in fh:
                if text.strip():
                    break
            else:
                return "csv"
    except (OSError, UnicodeDecodeError):
        return "csv"  # the CSV reader reports it
    first = _split_kinovea(text, _delimiter(text))[0].strip()
    if first != "t" and (_KINOVEA_TIME.fullmatch(first) or first == "Time"):
        return "kinovea"
    return "csv"


def _model_joint(robot: RobotModel, name: str) -> str | None:
    """The model's joint for ``name``: itself; a sided name (``_r``) in a model without side
    suffixes, unsuffixed; an unsuffixed name in a model with one side of it, that side."""
    joints = robot.joint_names
    if name in joints:
        return name
    base, _, side = name.rpartition("_")
    if side == "r" and base in joints and not any(j.endswith(("_r", "_l")) for j in joints):
        return base
    sided = [j for j in (f"{name}_r", f"{name}_l") if j in joints]
    return sided[0] if len(sided) == 1 else None


_IGNORED = MapEntry("", 0.0, 0.0)


def _resolve(robot: RobotModel, cmap: CoordinateMap | None, name: str) -> MapEntry | None:
    """Joint, sign, offset of a column name; ``_IGNORED`` for a name the map knows without a
    joint in this model; None for a name neither the model nor the map knows."""
    if cmap is not None and name in cmap.entries:
        entry = cmap.entries[name]
        joint = _model_joint(robot, entry.joint)
        return _IGNORED if joint is None else MapEntry(joint, entry.sign, entry.offset)
    if cmap is not None and name in cmap.unmodelled:
        return _IGNORED
    joint = _model_joint(robot, name)
    return None if joint is None else MapEntry(joint, 1.0, 0.0)


def _plan(
    src: str,
    fmt: str,
    header: list[str],
    robot: RobotModel,
    cmap: CoordinateMap | None,
    skip_unknown: bool,
    accept_base: bool = False,
) -> _Plan:
    """Check a header and say what each column gives; refuse unknown and repeated columns."""
    seen: set[str] = set()
    twice: set[str] = set()
    for name in header:
        if name in seen:
            twice.add(name)
        seen.add(name)
    if fmt == "opensim":
        times = [i for i, h in enumerate(header) if h.lower() == "time"]
        if not times:
            raise TrajectoryError(
                src, "time", "missing column (OpenSim's time [s]); labels are " + ", ".join(header)
            )
    elif fmt == "kinovea":
        times = [0]
    else:
        if "t" not in header:
            raise TrajectoryError(
                src, "t", "missing column (time [s]); header is " + ",".join(header)
            )
        times = [header.index("t")]
    columns: list[tuple[int, str, str, float, float, str]] = []
    unknown: list[str] = []
    ignored: list[str] = []
    for i, name in enumerate(header):
        if i == times[0]:
            continue
        if fmt == "csv" and name in IK_FIT_COLUMNS:
            continue  # ik's own report of its fit, beside the angles it wrote
        if accept_base and name in _BASE_NAMES:
            columns.append((i, name, "base", 1.0, 0.0, name))
            continue
        kind, base = "q", name
        if fmt == "opensim" and (m := _STATES_COLUMN.fullmatch(name)):
            base, kind = m.group(1), "q" if m.group(2) == "value" else "v"
        entry = _resolve(robot, cmap, base)
        if entry is None and fmt == "csv" and name[-2:] in ("_v", "_a"):
            entry = _resolve(robot, cmap, name[:-2])
            if entry is not None:
                base, kind = name[:-2], name[-1]
                if base not in header:
                    raise TrajectoryError(
                        src, name, f"derivative column without its angle column {base}"
                    )
        if name in twice and entry is not _IGNORED and (entry is not None or not skip_unknown):
            # a column named twice is refused unless it is ignored (OpenSim's gait trials
            # name each force plate's columns alike: ground_force_vx twice)
            raise TrajectoryError(src, name, "column appears twice")
        if entry is None:
            if name not in unknown:
                unknown.append(name)
        elif entry is _IGNORED:
            if name not in ignored:
                ignored.append(name)
        else:
            columns.append((i, entry.joint, kind, entry.sign, entry.offset, name))
    if unknown and not skip_unknown:
        where = (
            f"neither a joint of the model nor in coordinate map {cmap.name}"
            if cmap
            else ("unknown joint" + ("s" if len(unknown) > 1 else ""))
        )
        hint = "" if cmap or fmt == "csv" else " (give --coordinate-map opensim or a FILE.toml)"
        raise TrajectoryError(
            src,
            ", ".join(unknown),
            f"{where}; the model's joints: {', '.join(robot.joint_names)}{hint}; "
            "--skip-unknown-columns ignores them",
        )
    if unknown:
        ignored += unknown
    if ignored:
        warnings.warn(
            f"{src}: ignored {len(ignored)} column(s) with no joint in this model: "
            + ", ".join(ignored),
            InputColumnsWarning,
            stacklevel=4,
        )
    given: dict[tuple[str, str], str] = {}
    for _, joint, kind, _, _, name in columns:
        if (joint, kind) in given:
            raise TrajectoryError(
                src, name, f"gives joint {joint} as column {given[joint, kind]} does"
            )
        given[joint, kind] = name
    return _Plan(times[0], columns)


def _assemble(
    src: str,
    fmt: str,
    table: _Table,
    robot: RobotModel,
    degrees: bool | None,
    allow_out_of_range: bool,
    time_unit: str | None,
) -> Trajectory:
    values, plan, line = table.values, table.plan, table.line
    scale = table.time_scale
    if scale is None:
        scale = 1e-3 if time_unit == "ms" else 1.0
    elif time_unit is not None and (time_unit == "ms") != (scale == 1e-3):
        unit = "ms" if scale == 1e-3 else "s"
        raise TrajectoryError(
            src,
            "time",
            f"the {fmt} file's time is in {unit}; --time-unit {time_unit} does not apply",
        )
    assumed = ""
    if table.in_degrees is None:
        if degrees is None and table.old_format:
            # OpenSim's Storage reads a file without a version line as an old SIMM motion
            # file, its angles in degrees ("Old version storage/motion file encountered")
            assumed = " (read in degrees: an old motion file without inDegrees; --radians if not)"
            warnings.warn(
                f"{src}: inDegrees and version missing from the header (an old SIMM/OpenSim "
                "motion file): angles read in degrees, as OpenSim's Storage reads such a file; "
                "give --radians if they are radians",
                InputColumnsWarning,
                stacklevel=3,
            )
            degrees = True
        elif degrees is None and fmt == "opensim":
            assumed = " (read in radians: the header has no inDegrees; --degrees if they are)"
            warnings.warn(
                f"{src}: inDegrees missing from the header: angles read in radians, as OpenSim "
                "reads such a file; give --degrees if they are degrees",
                InputColumnsWarning,
                stacklevel=3,
            )
        in_degrees = (fmt == "kinovea") if degrees is None else degrees
    else:
        if degrees is not None and degrees != table.in_degrees:
            said = "yes" if table.in_degrees else "no"
            raise TrajectoryError(
                src,
                "inDegrees",
                f"the header says inDegrees={said}; --{'degrees' if degrees else 'radians'} "
                "contradicts it",
            )
        in_degrees = table.in_degrees
    t = values[:, plan.time] * scale
    steps = np.diff(t)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0)) + 1
        name = "t" if fmt == "csv" else "time"
        raise TrajectoryError(src, f"{name} (row {line(k)})", "not strictly increasing")
    angle_cols = [c for c in plan.columns if c[2] == "q"]
    joints = tuple(c[1] for c in angle_cols)
    to_rad = math.pi / 180.0 if in_degrees else 1.0
    angles = np.empty((len(t), len(joints)))
    for c, (i, _, _, sign, offset, _) in enumerate(angle_cols):
        angles[:, c] = sign * (values[:, i] * to_rad) + offset
    derivatives = {}
    for kind in ("v", "a"):
        cols = [c for c in plan.columns if c[2] == kind]
        if cols:
            d = np.full_like(angles, np.nan)
            for i, joint, _, sign, _, name in cols:
                if joint not in joints:
                    raise TrajectoryError(
                        src, name, f"derivative column without an angle column for {joint}"
                    )
                d[:, joints.index(joint)] = sign * (values[:, i] * to_rad)
            derivatives[kind] = d
    if not allow_out_of_range:
        check_limits(src, robot, angles, angle_cols, line, in_degrees, assumed)
    base = _base_pose(src, values, plan, to_rad)
    # t and angles are new arrays (arithmetic), not views of values.
    return Trajectory(t, joints, angles, derivatives.get("v"), derivatives.get("a"), base)


def _base_pose(
    src: str, values: npt.NDArray[np.float64], plan: _Plan, to_rad: float
) -> npt.NDArray[np.float64] | None:
    """(N, 6) x, y, z, roll, pitch, yaw [m, rad] from the plan's base columns, or None."""
    given = {name: i for i, _, kind, _, _, name in plan.columns if kind == "base"}
    if not given:
        return None
    kinds = [n for n in (BASE_COLUMNS, BASE_FREEJOINT_COLUMNS) if any(c in given for c in n[3:])]
    if len(kinds) > 1:
        raise TrajectoryError(
            src,
            ", ".join(sorted(given)),
            "the base's rotation given twice: base_roll, base_pitch, base_yaw or OpenSim's "
            "base_rx, base_ry, base_rz, not both",
        )
    names = kinds[0] if kinds else BASE_COLUMNS
    missing = [n for n in names if n not in given]
    if missing:
        raise TrajectoryError(
            src,
            ", ".join(missing),
            f"missing: a floating base's pose needs all six of {', '.join(names)}; the file "
            f"gives {', '.join(n for n in names if n in given)}",
        )
    pose = np.column_stack([values[:, given[n]] for n in names])
    pose[:, 3:] *= to_rad
    if names is BASE_FREEJOINT_COLUMNS:
        pose[:, 3:] = [_xyz_to_rpy(row) for row in pose[:, 3:]]
    pose[:, 3:] = np.unwrap(pose[:, 3:], axis=0)
    return pose


def _xyz_to_rpy(angles: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """Roll, pitch, yaw (R = Rz Ry Rx) of the rotation R = Rx(rx) Ry(ry) Rz(rz) [rad]."""
    import pinocchio as pin

    rx, ry, rz = angles
    rot = (
        pin.rpy.rpyToMatrix(rx, 0.0, 0.0)
        @ pin.rpy.rpyToMatrix(0.0, ry, 0.0)
        @ pin.rpy.rpyToMatrix(0.0, 0.0, rz)
    )
    return np.asarray(pin.rpy.matrixToRpy(rot))


# ----------------------------------------------------------------------------- our CSV


def _blank(row: list[str]) -> bool:
    return not any(c.strip() for c in row)


def _read_csv(path: Path, src: str, plan: Callable[[list[str]], _Plan]) -> _Table:
    parsed = _read_fast(path)
    if parsed is None:
        header, values, lines = _read_slow(path, src, plan)
        p = plan(header)
        return _Table(p, values, lines.__getitem__, None, None)
    header, values = parsed
    p = plan(header)
    cache: list[list[int]] = []

    def line(k: int) -> int:
        """File line of data row ``k`` (blank lines counted)."""
        if not cache:
            cache.append(_read_slow(path, src, plan)[2])
        return cache[0][k]

    return _Table(p, values, line, None, None)


def _read_fast(path: Path) -> tuple[list[str], npt.NDArray[np.float64]] | None:
    """Header and values read by pyarrow or numpy, or None when anything is unusual (quotes,
    ragged or non-numeric rows, NaN, inf, no data rows): the per-field scan then reports it."""
    try:
        number = 0  # the header's file line
        with path.open(newline="", encoding="utf-8-sig") as fh:
            for text in fh:
                number += 1
                row = next(csv.reader([text]), [])
                if not _blank(row):
                    break
            else:
                return None
        if '"' in text or "\r" in text.rstrip("\r\n"):
            return None
        header = [c.strip() for c in row]
        if any(h in IK_FIT_COLUMNS for h in header):
            return None  # ik's CSV (a text column): the per-field scan skips its fit columns
        values = csv_values(path, text, number, len(header))  # pyarrow's, else numpy's
    except (OSError, UnicodeDecodeError, csv.Error, ValueError, UserWarning):
        return None
    if values.shape[0] == 0 or values.shape[1] != len(header) or not np.isfinite(values).all():
        return None
    return header, values


def _read_slow(
    path: Path, src: str, plan: Callable[[list[str]], _Plan]
) -> tuple[list[str], npt.NDArray[np.float64], list[int]]:
    """Header, values and each data row's file line, scanning field by field: the header is
    checked first, then the first bad field raises, named with its column and file line."""
    records: list[tuple[int, list[str]]] = []
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            reader = csv.reader(fh)
            previous = 0
            for row in reader:
                if not _blank(row):
                    records.append((previous + 1, row))
                previous = reader.line_num
    except (OSError, UnicodeDecodeError, csv.Error) as e:
        raise InputFileError(src, f"cannot read as CSV ({e})") from e
    if not records:
        raise TrajectoryError(src, "header", "empty file; expected a header 't,JOINT,...'")
    header = [c.strip() for c in records[0][1]]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", InputColumnsWarning)  # said once, by the caller's plan
        plan(header)
    values = _scan(src, header, records[1:], "t", skip=IK_FIT_COLUMNS)
    return header, values, [i for i, _ in records[1:]]


def _scan(
    src: str,
    header: list[str],
    records: list[tuple[int, list[str]]],
    time: str,
    convert: Callable[[str], str] = str,
    empty: str = "",
    skip: tuple[str, ...] = (),
) -> npt.NDArray[np.float64]:
    """Values of data rows (file line, cells), the first bad field named by column and line."""
    if not records:
        raise TrajectoryError(src, time, "no data rows")
    values = np.empty((len(records), len(header)))
    for k, (i, row) in enumerate(records):
        if len(row) != len(header):
            raise TrajectoryError(src, f"row {i}", f"{len(row)} values, expected {len(header)}")
        for j, cell in enumerate(row):
            if header[j] in skip:
                values[k, j] = math.nan
                continue
            try:
                v = float(convert(cell))
            except ValueError:
                v = math.nan
            if not math.isfinite(v):
                why = empty if empty and not cell.strip() else ""
                raise TrajectoryError(
                    src,
                    f"{header[j]} (row {i})",
                    f"{cell.strip()!r} is not a finite number{why}",
                )
            values[k, j] = v
    return values


# ------------------------------------------------------------------------------ OpenSim


def _read_opensim(path: Path, src: str, plan: Callable[[list[str]], _Plan]) -> _Table:
    """OpenSim's Storage / STOFileAdapter layout (``opensim_table.read_table``): ``key=value``
    header lines and free text up to a line ``endheader``, a line of tab-separated labels,
    whitespace-separated numbers."""
    try:
        table = read_table(path)
    except (OSError, UnicodeDecodeError) as e:
        raise InputFileError(src, f"cannot read as text ({e})") from e
    except MissingEndHeader:
        raise TrajectoryError(
            src, "endheader", "missing: an OpenSim motion file's header ends with a line endheader"
        ) from None
    meta = table.header
    in_degrees = None
    if "inDegrees" in meta:
        said = meta["inDegrees"].lower()
        if said not in ("yes", "no"):
            raise TrajectoryError(
                src, "inDegrees", f"{meta['inDegrees']!r} not accepted: expected yes or no"
            )
        in_degrees = said == "yes"
    if not table.labels:
        raise TrajectoryError(src, "header", "no column labels after endheader")
    header = list(table.labels)
    p = plan(header)
    n = len(table.lines)
    if "nRows" in meta and meta["nRows"].isdigit() and int(meta["nRows"]) != n:
        raise TrajectoryError(
            src, "nRows", f"the header says {meta['nRows']} rows; the file has {n}"
        )
    values = table.values()
    if values is None:
        records = [(table.lines[k], table.cells(k)) for k in range(n)]
        values = _scan(src, header, records, "time")
    # Times printed at limited precision (0.0017 at 600 Hz) that agree with one rate to that
    # precision are the rate's: t0 + i / rate (the low-pass filter needs them even). Times
    # printed in full (the grid to the last bits) are kept as printed.
    t = values[:, p.time]
    grid = uniform_grid(t, [table.cells(k)[p.time] for k in range(n)])
    if grid.t is not None and np.abs(grid.t - t).max() > 1e-12 * max(1.0, np.abs(t).max()):
        values[:, p.time] = grid.t
    return _Table(p, values, table.lines.__getitem__, 1.0, in_degrees, "version" not in meta)


# ------------------------------------------------------------------------------ Kinovea


def _delimiter(text: str) -> str:
    """Kinovea's list separator: the culture's (``,``, ``;``, tab), ``;`` where the decimal
    separator is a comma (CSVHelper.GetListSeparator); read off the header line."""
    outside = re.sub(r'"[^"]*"', "", text)
    for d in ("\t", ";"):
        if d in outside:
            return d
    return ","


def _split_kinovea(text: str, delimiter: str) -> list[str]:
    return next(csv.reader([text], delimiter=delimiter), [""]) or [""]


def _read_kinovea(path: Path, src: str, plan: Callable[[list[str]], _Plan]) -> _Table:
    """Kinovea's angular-kinematics export (FormAngularAnalysis.GetCSV): every cell quoted, a
    time column ``Time (ms)`` (rounded to whole ms), one column per angle, an empty cell where
    an angle was not tracked."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as e:
        raise InputFileError(src, f"cannot read as text ({e})") from e
    numbered = [(i + 1, t) for i, t in enumerate(text.splitlines()) if t.strip()]
    delimiter = _delimiter(numbered[0][1])
    header = [h.strip() for h in _split_kinovea(numbered[0][1], delimiter)]
    if header[0] == "Time":
        raise TrajectoryError(
            src,
            "Time",
            "normalized time (0 to 1) is not a time; export with Kinovea's Absolute or "
            "Relative time model (Time (ms))",
        )
    p = plan(header)
    records = [(i, _split_kinovea(t, delimiter)) for i, t in numbered[1:]]
    comma = delimiter != ","  # decimal commas are possible only beside another separator
    values = _scan(
        src,
        header,
        records,
        header[0],
        (lambda c: c.replace(",", ".")) if comma else str,
        " (Kinovea leaves a cell empty where the angle was not tracked at that time)",
    )
    numbers = [i for i, _ in records]
    return _Table(p, values, numbers.__getitem__, 1e-3, None)
