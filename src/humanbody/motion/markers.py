"""Marker trajectories from motion capture: TRC (OpenSim's marker format) and C3D (via ezc3d).

``read_markers`` returns every marker in metres in the lab frame of the file, at a uniform frame
rate (a TRC's printed times checked against its DataRate to their precision), with gaps up to
``max_gap_s`` filled by a cubic spline through the marker's recorded samples: every marker's,
or with ``used=`` only those markers', the leading and trailing frames where one of them is
missing left out (``docs/lab-data.md``).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from humanbody.constants import MAX_GAP_LIMIT_S
from humanbody.exceptions import InputFileError, MarkerError
from humanbody.motion.timebase import uniform_grid
from humanbody.warnings import InputColumnsWarning, MarkerZerosWarning, TrimmedFramesWarning

#: Length units a marker file may state: how many make a metre (dividing rounds once).
UNITS = {"mm": 1000.0, "cm": 100.0, "m": 1.0}
DEFAULT_MAX_GAP_S = 0.1
#: Largest marker coordinate accepted [m]: a lab is smaller than a kilometre (a value beyond
#: is a unit or export mistake, and its square overflows the fit).
MAX_COORDINATE_M = 1000.0


@dataclass(frozen=True)
class MarkerData:
    """Marker positions over time.

    Attributes:
        names: Marker names, one per column of ``xyz``.
        t: (N,) times [s], uniform at ``rate``.
        xyz: (N, M, 3) positions [m] in the lab frame; NaN where missing after gap filling.
        rate: Frame rate [Hz].
        source: The file read.
        filled: Frames filled by the spline, per marker (every marker listed).
        first_frame: The file's frame (from 0) that row 0 of ``t`` and ``xyz`` is: leading
            frames trimmed (``read_markers(used=...)``) are not counted.
        trimmed: The runs of the file's frames left out, (first, last, marker) from 0: where
            ``marker`` (the first used marker missing there) is missing; empty when none.
    """

    names: tuple[str, ...]
    t: npt.NDArray[np.float64]
    xyz: npt.NDArray[np.float64]
    rate: float
    source: str
    filled: dict[str, int]
    first_frame: int = 0
    trimmed: tuple[tuple[int, int, str], ...] = ()

    def __post_init__(self) -> None:
        self.t.setflags(write=False)
        self.xyz.setflags(write=False)


def read_markers(
    path: str | Path,
    *,
    max_gap_s: float = DEFAULT_MAX_GAP_S,
    allow_gaps: bool = False,
    used: Sequence[str] | None = None,
    max_frames: int | None = None,
) -> MarkerData:
    """Read a ``.trc`` or ``.c3d`` marker file, in metres, gaps up to ``max_gap_s`` filled.

    ``max_frames``: refuse a file with more frames (a TRC by its header, before its rows are
    read).

    A gap is a run of frames in which a marker is missing (empty or NaN in a TRC; NaN or a
    negative residual in a C3D; at exactly (0, 0, 0) in either, said in a
    ``MarkerZerosWarning``); it lasts (missing frames) / rate seconds. Gaps inside the
    recording up to ``max_gap_s`` are filled by a cubic spline (scipy's ``CubicSpline``, not-a-
    knot) through the marker's recorded samples. Gaps at the start or end are never
    extrapolated: they stay NaN if no longer than ``max_gap_s``.

    A TRC's times are checked against its DataRate to the precision they are printed with
    (``humanbody.motion.timebase.uniform_grid``); the rate then defines the times.

    With ``used`` (the markers a fit uses, e.g. a marker set's), only those markers' gaps are
    judged and filled (the others are kept as recorded, NaN where missing), and the leading and
    trailing frames where one of them is missing are left out, with a ``TrimmedFramesWarning``
    saying which frames and which marker.

    Args:
        path: The marker file.
        max_gap_s: Longest gap to fill [s], >= 0.
        allow_gaps: Leave longer gaps NaN instead of refusing the file.
        used: The markers whose gaps matter; None: every marker, and no frame left out.

    Raises:
        InputFileError: The file is missing, unreadable or of another format.
        MarkerError: Unknown units, a zero, negative or non-uniform frame rate, a count that
            disagrees with the data, (unless ``allow_gaps``) a gap longer than ``max_gap_s``,
            or a used marker that the file lacks, that is missing in every frame, or that is
            never recorded together with another one.
    """
    path = Path(path)
    src = str(path)
    ok = isinstance(max_gap_s, int | float) and not isinstance(max_gap_s, bool)
    if not (ok and math.isfinite(max_gap_s) and 0 <= max_gap_s <= MAX_GAP_LIMIT_S):
        raise MarkerError(
            src,
            "max_gap_s",
            f"{max_gap_s!r} not accepted: expected a number in [0, {MAX_GAP_LIMIT_S:g}] s",
        )
    if not path.is_file():
        raise InputFileError(src, "no such file")
    suffix = path.suffix.lower()
    if suffix == ".trc":
        names, t, xyz, rate = _read_trc(path, src, max_frames)
    elif suffix == ".c3d":
        names, t, xyz, rate = _read_c3d(path, src)
        _check_frames(src, "POINT", xyz.shape[0], max_frames)
    else:
        raise InputFileError(src, f"marker file type {suffix or '(none)'!r}: expected .trc or .c3d")
    zeros = _zeros_missing(xyz)
    _check_coordinates(src, names, t, xyz)
    if used is None:
        _say_zeros(src, names, zeros, len(t), range(len(names)))
        xyz, filled = _fill_gaps(src, names, t, xyz, rate, max_gap_s, allow_gaps)
        return MarkerData(tuple(names), t, xyz, rate, src, filled)
    names = _without_subject_prefix(src, names, used)
    judged = _used(src, names, used)
    _say_zeros(src, names, zeros, len(t), judged)
    first, last, trimmed = _trim(src, names, t, xyz, judged, zeros)
    said = "; ".join(_describe(names, t, xyz, run, judged) for run in trimmed)
    kept = f"kept frames {first + 1}-{last + 1} (t = {t[first]:.6g}-{t[last]:.6g} s)"
    t, xyz = t[first : last + 1], xyz[first : last + 1]
    xyz, filled = _fill_gaps(src, names, t, xyz, rate, max_gap_s, allow_gaps, judged, first)
    if trimmed:  # said once the file is accepted: a refusal stays one line
        warnings.warn(f"{src}: left out {said}; {kept}", TrimmedFramesWarning, stacklevel=2)
    runs = tuple((a, b, names[m]) for a, b, m in trimmed)
    return MarkerData(tuple(names), t, xyz, rate, src, filled, first, runs)


def _without_subject_prefix(src: str, names: list[str], used: Sequence[str]) -> list[str]:
    """The file's labels with Vicon Nexus's subject prefix taken off (``Daphnee:ASISr``, as
    ezc3d's Vicon test file has them) when that is what finds the used markers the file lacks
    under their own names: one prefix, whose labels become unique without it (said in one
    line). Labels of other prefixes (a second subject, a prop: ``boite:``) stay as they are.

    Raises:
        MarkerError: Two prefixes would each give a used marker (two subjects in one file).
    """
    present = set(names)
    lacking = [u for u in used if u not in present]
    if not lacking:
        return names
    owners: dict[str, set[str]] = {}
    for label in names:
        prefix, sep, bare = label.rpartition(":")
        if sep and bare in lacking:
            owners.setdefault(prefix, set()).add(bare)
    if not owners:
        return names
    if len(owners) > 1:
        first = sorted(owners)[:2]
        both = sorted(owners[first[0]] & owners[first[1]]) or sorted(owners[first[0]])
        raise MarkerError(
            src,
            f"marker {both[0]!r}",
            f"found under two subjects' prefixes ({first[0]}:, {first[1]}:): a file of one "
            "subject is needed, or a marker set naming the labels in full",
        )
    (prefix,) = owners
    renamed = [n.rpartition(":")[2] if n.rpartition(":")[0] == prefix else n for n in names]
    if len(set(renamed)) != len(renamed):
        return names
    warnings.warn(
        f"{src}: the labels of subject {prefix!r} read without their prefix '{prefix}:' "
        f"({sum(1 for n in names if n.rpartition(':')[0] == prefix)} markers)",
        InputColumnsWarning,
        stacklevel=3,
    )
    return renamed


def _used(src: str, names: list[str], used: Sequence[str]) -> list[int]:
    """The columns of the used markers, in their order; refuses one that the file lacks."""
    index = {n: i for i, n in enumerate(names)}
    lacking = [u for u in used if u not in index]
    if lacking:
        shown = ", ".join(names[:12]) + (" ..." if len(names) > 12 else "")
        more = f" (and {len(lacking) - 1} more)" if len(lacking) > 1 else ""
        raise MarkerError(
            src,
            f"marker {lacking[0]!r}",
            f"used by the fit but not in the file{more}; the file has: {shown}",
        )
    return [index[u] for u in dict.fromkeys(used)]


def _trim(
    src: str,
    names: list[str],
    t: npt.NDArray[np.float64],
    xyz: npt.NDArray[np.float64],
    judged: list[int],
    zeros: npt.NDArray[np.intp] | None = None,
) -> tuple[int, int, list[tuple[int, int, int]]]:
    """The first and last frame in which every used marker is present, and the runs of frames
    before and after them, (first, last, the column of a used marker missing there).

    Raises:
        MarkerError: A used marker missing in every frame, or no frame with all of them.
    """
    n = len(t)
    present = np.isfinite(xyz[:, judged, :]).all(axis=2)  # (N, used)
    never = [m for c, m in enumerate(judged) if not present[:, c].any()]
    if never:
        rest = [names[m] for m in never[1:6]]
        more = f" (and {len(never) - 1} more: {', '.join(rest)})" if len(never) > 1 else ""
        zero = zeros is not None and zeros[never[0]] == n
        how = " at exactly (0, 0, 0), which reads as missing" if zero else ""
        raise MarkerError(
            src,
            names[never[0]],
            f"missing in every frame (all {n}{how}){more}, and the fit uses it: expected a "
            "marker recorded in at least one frame (or a marker set without it)",
        )
    starts = present.argmax(axis=0)
    ends = n - 1 - present[::-1].argmax(axis=0)
    first, last = int(starts.max()), int(ends.min())
    late, early = judged[int(starts.argmax())], judged[int(ends.argmin())]
    if first > last:
        raise MarkerError(
            src,
            names[late],
            f"first recorded at frame {first + 1} (t = {t[first]:.6g} s), after {names[early]}"
            f" was last recorded (frame {last + 1}, t = {t[last]:.6g} s): expected a frame with "
            "every marker the fit uses",
        )
    runs = []
    if first > 0:
        runs.append((0, first - 1, late))
    if last < n - 1:
        runs.append((last + 1, n - 1, early))
    return first, last, runs


def _describe(
    names: list[str],
    t: npt.NDArray[np.float64],
    xyz: npt.NDArray[np.float64],
    run: tuple[int, int, int],
    judged: list[int],
) -> str:
    """``frames A-B (t = ...), where M (and K more used markers) is missing``: K counted at
    the frame beside the kept ones."""
    a, b, m = run
    edge = b if a == 0 else a
    others = sum(1 for j in judged if j != m and not np.isfinite(xyz[edge, j, :]).all())
    more = f" (and {others} more used markers)" if others else ""
    return (
        f"frames {a + 1}-{b + 1} (t = {t[a]:.6g}-{t[b]:.6g} s), where {names[m]}{more} is missing"
    )


def _zeros_missing(xyz: npt.NDArray[np.float64]) -> npt.NDArray[np.intp]:
    """Samples at exactly (0, 0, 0) made missing (NaN), in place; each marker's count of them.
    That is a tracker's blank (Hamner's running trial in opensim-models has L.Bicep at zero in
    all its 600 frames, which OpenSim's IK setup leaves out), never a measured position."""
    zero = (xyz == 0.0).all(axis=2)  # (N, M)
    xyz[zero] = np.nan
    return zero.sum(axis=0)


def _say_zeros(
    src: str, names: list[str], counts: npt.NDArray[np.intp], frames: int, markers: Iterable[int]
) -> None:
    """One line naming ``markers`` (the fit's, or every one) with samples at (0, 0, 0)."""
    hit = sorted((m for m in markers if counts[m]), key=lambda m: -int(counts[m]))
    if not hit:
        return
    listed = ", ".join(f"{names[m]} in {counts[m]} of {frames} frames" for m in hit[:5])
    more = f" (and {len(hit) - 5} more markers)" if len(hit) > 5 else ""
    warnings.warn(
        f"{src}: read as missing, at exactly (0, 0, 0): {listed}{more}",
        MarkerZerosWarning,
        stacklevel=3,
    )


def _check_coordinates(
    src: str, names: list[str], t: npt.NDArray[np.float64], xyz: npt.NDArray[np.float64]
) -> None:
    """Every recorded coordinate is finite and within ``MAX_COORDINATE_M`` (NaN: missing).

    Raises:
        MarkerError: Naming the marker, the frame and the value.
    """
    with np.errstate(invalid="ignore"):
        bad = ~np.isnan(xyz) & ~(np.abs(xyz) <= MAX_COORDINATE_M)
    if bad.any():
        k, m, axis = (int(i) for i in np.argwhere(bad)[0])
        raise MarkerError(
            src,
            names[m],
            f"{'xyz'[axis]} = {xyz[k, m, axis]:g} m at frame {k + 1} (t = {t[k]:.6g} s) not "
            f"accepted: expected a finite coordinate in [-{MAX_COORDINATE_M:g}, "
            f"{MAX_COORDINATE_M:g}] m",
        )


def _rate(src: str, field: str, value: object) -> float:
    try:
        rate = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        rate = math.nan
    if not (math.isfinite(rate) and rate > 0):
        shown = f"{rate:g}" if math.isfinite(rate) else repr(value)
        raise MarkerError(src, field, f"{shown} not accepted: expected a frame rate > 0 Hz")
    return rate


def _scale(src: str, field: str, value: object) -> float:
    unit = str(value).strip()
    if unit not in UNITS:
        raise MarkerError(src, field, f"unknown units {unit!r}: expected one of {', '.join(UNITS)}")
    return UNITS[unit]


def _check_frames(src: str, field: str, frames: int, max_frames: int | None) -> None:
    if max_frames is not None and frames > max_frames:
        raise MarkerError(
            src,
            field,
            f"{frames:,} frames; expected at most {max_frames:,} in one run (split the recording)",
        )


def _read_trc(
    path: Path, src: str, max_frames: int | None = None
) -> tuple[list[str], npt.NDArray[np.float64], npt.NDArray[np.float64], float]:
    """OpenSim's TRC: line 2 names the header fields (DataRate, NumFrames, NumMarkers, Units,
    ...), line 3 gives them, line 4 is ``Frame# Time NAME<tab><tab><tab>...``, line 5 the
    ``X1 Y1 Z1 ...`` labels, then one row per frame (frame, time, x y z per marker)."""
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as e:
        raise InputFileError(src, f"cannot read as text ({e})") from e
    lines = text.splitlines()
    if len(lines) < 5 or not lines[0].startswith("PathFileType"):
        raise InputFileError(src, "not a TRC file: expected a first line 'PathFileType 4 ...'")
    # Empty fields are dropped: OpenSim's own example3DWalking/markers_walk.trc separates the
    # values of line 3 by two tabs and their names on line 2 by one, as TRCFileAdapter reads.
    # (Only when the plain split does not pair them: a value left empty keeps its place.)
    keys = [k.strip() for k in lines[1].split("\t")]
    vals = [v.strip() for v in lines[2].split("\t")]
    while keys and not keys[-1]:
        keys.pop()
    while vals and not vals[-1]:
        vals.pop()
    if len(vals) != len(keys):
        keys, vals = [k for k in keys if k], [v for v in vals if v]
    header = dict(zip(keys, vals, strict=False))
    for key in ("DataRate", "NumFrames", "NumMarkers", "Units"):
        if key not in header:
            raise MarkerError(src, key, "missing from the TRC header (line 2)")
    rate = _rate(src, "DataRate", header["DataRate"])
    scale = _scale(src, "Units", header["Units"])
    names = [n.strip() for n in lines[3].split("\t")[2:] if n.strip()]
    try:
        n_markers, n_frames = int(header["NumMarkers"]), int(header["NumFrames"])
    except ValueError as e:
        raise MarkerError(src, "NumMarkers", f"expected whole numbers ({e})") from e
    _check_frames(src, "NumFrames", n_frames, max_frames)
    if n_markers != len(names):
        raise MarkerError(
            src, "NumMarkers", f"the header says {n_markers}; line 4 names {len(names)} markers"
        )
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise MarkerError(src, twice[0], "marker named twice on line 4")
    rows = [(i + 1, text) for i, text in enumerate(lines[5:], start=5) if text.strip()]
    if not rows:
        raise MarkerError(src, "NumFrames", "no frames")
    width = 2 + 3 * len(names)
    if n_frames != len(rows):
        _check_row_count(src, n_frames, rows, width, text.endswith(("\n", "\r")))
    data = np.full((len(rows), width), np.nan)
    for k, (number, text) in enumerate(rows):
        cells = text.split("\t")
        while len(cells) > width and not cells[-1].strip():
            cells.pop()
        if len(cells) > width:
            raise MarkerError(src, f"row {number}", f"{len(cells)} values, expected {width}")
        for j, cell in enumerate(cells):
            cell = cell.strip()
            if not cell:
                continue  # a missing marker
            try:
                data[k, j] = float(cell)
            except ValueError:
                raise MarkerError(
                    src, f"row {number}", f"{cell!r} is not a number (column {j + 1})"
                ) from None
    t = data[:, 1]
    if not np.isfinite(t).all():
        k = int(np.argmax(~np.isfinite(t)))
        raise MarkerError(src, f"Time (row {rows[k][0]})", "missing or not a finite number")
    texts = [text.split("\t")[1] if "\t" in text else "" for _, text in rows]
    grid = uniform_grid(t, texts, rate)
    if grid.t is None:
        own = uniform_grid(t, texts)  # the times agree with another rate than DataRate's
        if own.t is not None and _plausible_rate(rate, 1.0 / own.step):
            warnings.warn(
                f"{src}: DataRate {rate:g} Hz, but the times step {own.step:.6g} s "
                f"({1 / own.step:.6g} Hz) throughout: the times read as they are printed, at "
                f"{1 / own.step:.6g} Hz, as OpenSim's TRCFileAdapter reads them",
                InputColumnsWarning,
                stacklevel=4,
            )
            xyz = data[:, 2:].reshape(len(rows), len(names), 3) / scale
            return names, own.t, xyz, 1.0 / own.step
        k = grid.bad or 1
        raise MarkerError(
            src,
            f"Time (row {rows[k][0]})",
            f"{t[k]:.6g} s is {t[k] - t[k - 1]:.6g} s after the row before: not uniform at "
            f"DataRate {rate:g} Hz (1/DataRate = {1 / rate:.6g} s; the times, printed to "
            f"+-{grid.tolerance:.2g} s, must lie within that of t0 + i/DataRate)",
        )
    xyz = data[:, 2:].reshape(len(rows), len(names), 3) / scale
    t = grid.t  # the printed times, rounded, are only checked: DataRate defines the time
    return names, t, xyz, rate


#: Frame rates a motion capture file may have [Hz] (times in ms or frame numbers give less).
PLAUSIBLE_RATES_HZ = (1.0, 10_000.0)


def _plausible_rate(stated: float, printed: float) -> bool:
    """Whether times at ``printed`` Hz may stand against a DataRate of ``stated`` Hz: a frame
    rate in PLAUSIBLE_RATES_HZ, and not a power of ten from DataRate (times in ms or in tenths
    of seconds, which the times read as printed would make 1000 or 10 times too slow)."""
    lo, hi = PLAUSIBLE_RATES_HZ
    if not lo <= printed <= hi:
        return False
    decades = math.log10(stated / printed)
    return abs(decades - round(decades)) > 0.01 or round(decades) == 0


def _check_row_count(
    src: str, n_frames: int, rows: list[tuple[int, str]], width: int, ends_a_line: bool
) -> None:
    """Rows other than NumFrames says: read as they are, in one line, as OpenSim's
    TRCFileAdapter reads them (opensim-core's own walk_free_01.trc says 900 and has 73, a
    cropped trial); refused where the file looks cut short (fewer rows, and the last one
    shorter than the others or not ended by a line break: a write stopped mid-row)."""
    last = len(rows[-1][1].rstrip("\n").split("\t"))
    before = len(rows[-2][1].split("\t")) if len(rows) > 1 else width
    if len(rows) < n_frames and not ends_a_line:
        raise MarkerError(
            src,
            "NumFrames",
            f"the header says {n_frames}; the file has {len(rows)} rows, the last one "
            f"(row {rows[-1][0]}) not ended by a line break (the file is truncated)",
        )
    if len(rows) < n_frames and last < min(before, width):
        raise MarkerError(
            src,
            "NumFrames",
            f"the header says {n_frames}; the file has {len(rows)} rows, the last one "
            f"(row {rows[-1][0]}) cut short: {last} values of {min(before, width)} (the file is "
            "truncated)",
        )
    warnings.warn(
        f"{src}: NumFrames: the header says {n_frames}; the file has {len(rows)} rows: "
        f"the {len(rows)} read",
        InputColumnsWarning,
        stacklevel=5,
    )


def _read_c3d(
    path: Path, src: str
) -> tuple[list[str], npt.NDArray[np.float64], npt.NDArray[np.float64], float]:
    """C3D through ezc3d: POINT:LABELS, POINT:RATE, POINT:UNITS; a point is missing where its
    residual is negative (or its coordinates NaN, as ezc3d reads such points)."""
    try:
        import ezc3d
    except ImportError as e:  # pragma: no cover - the optional lab extra
        raise InputFileError(src, "reading C3D needs ezc3d: pip install 'humanbody[lab]'") from e
    try:
        c = ezc3d.c3d(str(path))
    except Exception as e:  # ezc3d raises RuntimeError, IOError, ... for a bad file
        raise InputFileError(src, f"cannot read as C3D ({e})") from e
    point = c["parameters"]["POINT"]
    check_c3d_size(path, src, point)
    if "RATE" not in point or len(point["RATE"]["value"]) == 0:
        raise MarkerError(src, "POINT:RATE", "missing")
    rate = _rate(src, "POINT:RATE", point["RATE"]["value"][0])
    if "UNITS" not in point or len(point["UNITS"]["value"]) == 0:
        raise MarkerError(src, "POINT:UNITS", "missing")
    scale = _scale(src, "POINT:UNITS", point["UNITS"]["value"][0])
    names = [str(n).strip() for n in point["LABELS"]["value"]]
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise MarkerError(src, twice[0], "marker named twice in POINT:LABELS")
    points = np.asarray(c["data"]["points"], dtype=np.float64)  # (4, M, N)
    if points.shape[2] == 0:
        raise MarkerError(src, "POINT", "no frames")
    xyz = np.transpose(points[:3], (2, 1, 0)) / scale  # (N, M, 3)
    residuals = np.asarray(c["data"]["meta_points"]["residuals"], dtype=np.float64)
    if residuals.size:
        missing = np.transpose(residuals[0], (1, 0)) < 0
        xyz[missing] = np.nan
    first = int(c["header"]["points"]["first_frame"])
    t = (first + np.arange(xyz.shape[0])) / rate
    return names, t, xyz, rate


#: C3D processor types (byte 4 of the parameter section) whose integers are big-endian.
_C3D_BIG_ENDIAN = (86,)  # MIPS; 84 Intel and 85 DEC are little-endian


def check_c3d_size(path: Path, src: str, point: dict) -> None:
    """Refuse a C3D shorter than its header says (ezc3d reads a truncated file as a shorter
    recording, without a word).

    The header (C3D User Guide, "The header section") gives the first and last frame (words 4,
    5), the 3D points (word 2) and analog samples (word 3) per frame, the block where the data
    start (word 9), and the scale factor (words 7-8, a float: negative when the values are
    4-byte floats, else 2-byte integers); each point is 4 values. The header's scale decides,
    as ezc3d reads the values: Kistler's plate file of ezc3d's test files
    (pyomeca/ezc3d_c3dTestFiles) has POINT:SCALE -1 but the header's +1 and 2-byte integers.
    (POINT:FRAMES cannot stand in for the header: ezc3d sets it to the frames it read.) A last
    frame of 65535 (a saturated header; the true count is in the parameters) is not checked.

    Raises:
        MarkerError: The file is shorter than the data the header describes.
    """
    import struct

    with path.open("rb") as fh:
        head = fh.read(512)
        if len(head) < 512:
            raise MarkerError(src, "file size", f"{len(head)} bytes: shorter than a C3D header")
        fh.seek(max(head[0] - 1, 0) * 512 + 3)
        processor = fh.read(1)
    order = ">" if processor and processor[0] in _C3D_BIG_ENDIAN else "<"
    words = struct.unpack(f"{order}12H", head[:24])
    points, analogs, first, last, start = words[1], words[2], words[3], words[4], words[8]
    if last == 0xFFFF or last < first or start < 1:
        return
    frames = last - first + 1
    # The sign bit of the header's scale factor (words 7-8): the top bit of the float's last
    # byte (Intel), of its first (MIPS), or of its second (DEC's VAX float: bit 15 of word 7).
    sign_byte = {"<": 15, ">": 12}[order] if not processor or processor[0] != 85 else 13
    size = 4 if head[sign_byte] & 0x80 else 2
    expected = (start - 1) * 512 + frames * (4 * points + analogs) * size
    actual = path.stat().st_size
    if actual < expected:
        raise MarkerError(
            src,
            "file size",
            f"{actual:,} bytes, expected at least {expected:,}: the header gives {frames} frames "
            f"of {points} points and {analogs} analog samples from block {start} (the file is "
            "truncated)",
        )


def _runs(missing: npt.NDArray[np.bool_]) -> list[tuple[int, int]]:
    """(first, last) frame of each run of True."""
    edges = np.diff(np.concatenate(([0], missing.astype(np.int8), [0])))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), ends.tolist(), strict=True))


def _fill_gaps(
    src: str,
    names: list[str],
    t: npt.NDArray[np.float64],
    xyz: npt.NDArray[np.float64],
    rate: float,
    max_gap_s: float,
    allow_gaps: bool,
    judged: list[int] | None = None,
    first: int = 0,
) -> tuple[npt.NDArray[np.float64], dict[str, int]]:
    """Fill the judged markers' gaps (every marker's when None); the others stay as read.
    ``first``: the file's frame (from 0) of row 0, for the messages."""
    from scipy.interpolate import CubicSpline

    out = xyz.copy()
    filled: dict[str, int] = {}
    n = len(t)
    # most missing frames a gap may have (no more than the recording's: no overflow)
    limit = min(n, math.floor(min(max_gap_s * rate, n) + 1e-9))
    chosen = set(range(len(names)) if judged is None else judged)
    for m, name in enumerate(names):
        missing = ~np.isfinite(xyz[:, m, :]).all(axis=1)
        out[missing, m, :] = np.nan
        filled[name] = 0
        if not missing.any() or m not in chosen:
            continue
        runs = _runs(missing)
        long = [(a, b) for a, b in runs if b - a + 1 > limit]
        if long and not allow_gaps:
            a, b = long[0]
            more = f" (and {len(long) - 1} more gaps)" if len(long) > 1 else ""
            raise MarkerError(
                src,
                name,
                f"missing for {b - a + 1} frames ({(b - a + 1) / rate:.4g} s, frames "
                f"{first + a + 1}-{first + b + 1}, t = {t[a]:.6g}-{t[b]:.6g} s){more}, longer "
                "than the gap limit "
                f"{max_gap_s:g} s",
            )
        inner = [(a, b) for a, b in runs if b - a + 1 <= limit and a > 0 and b < n - 1]
        seen = ~missing
        if not inner or seen.sum() < 2:
            continue
        spline = CubicSpline(t[seen], xyz[seen, m, :], axis=0)
        for a, b in inner:
            out[a : b + 1, m, :] = spline(t[a : b + 1])
            filled[name] += b - a + 1
    return out, filled
