"""The one place files are written: atomic text writes and CSV tables.

Every writer of the package (``urdf.write``, the viewer's HTML export and the ``reports`` layer)
goes through :func:`write_text` (or, for Parquet tables, :func:`write_parquet`), so a failure
never leaves a partial file behind.

Temporary files are private: each is created beside its target with an unpredictable name
(``tempfile.mkstemp``: ``O_CREAT | O_EXCL | O_NOFOLLOW``, so nothing already there, a symbolic
link included, is opened or followed), written through the descriptor ``mkstemp`` returned and
renamed over the target. A set of files that belong together (``ik``'s ``.mot`` and its
``_marker_errors.sto``) is written with :func:`write_texts`: all of them or none.
"""

from __future__ import annotations

import contextlib
import csv
import io
import os
import shutil
import stat
import tempfile
import xml.etree.ElementTree as ET
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from humanbody import interrupts
from humanbody.exceptions import HumanbodyError

if TYPE_CHECKING:
    from concurrent.futures import Executor

#: The file a folder written by humanbody carries, so that ``--overwrite`` replaces only those.
MARKER = ".humanbody"


class OutputError(HumanbodyError, OSError):
    """An output path that must not be written: not a regular file, an input, not writable."""

    def __init__(self, flag: str, path: str | Path, problem: str) -> None:
        self.flag, self.path, self.problem = flag, str(path), problem
        super().__init__(f"{flag} {path}: {problem}")


def _kind(mode: int) -> str:
    for test, name in (
        (stat.S_ISREG, "a file"),
        (stat.S_ISDIR, "a folder"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISFIFO, "a named pipe"),
        (stat.S_ISSOCK, "a socket"),
        (stat.S_ISLNK, "a symbolic link"),
    ):
        if test(mode):
            return name
    return "not a regular file"


def _same_file(a: Path, b: Path) -> bool:
    try:
        return a.resolve() == b.resolve() or (a.exists() and b.exists() and a.samefile(b))
    except OSError:
        return False


def _identity(path: Path) -> tuple[int, int] | None:
    try:
        st = path.stat()
    except OSError:
        return None
    return (st.st_dev, st.st_ino)


def _held_inputs(folder: Path, inputs: Sequence[str | Path]) -> str | None:
    """The first of ``inputs`` that lies inside ``folder`` (as named, or with links resolved)
    or is, by inode, a file inside it (a hard link); None if none is."""
    root, named = folder.resolve(), Path(os.path.abspath(folder))
    identities: dict[tuple[int, int], str] = {}
    for given in inputs:
        inside = Path(os.path.abspath(given)).is_relative_to(named)
        if inside or Path(given).resolve().is_relative_to(root):
            return str(given)
        key = _identity(Path(given))
        if key is not None:
            identities.setdefault(key, str(given))
    for parent, _, names in os.walk(folder):  # links inside are not followed
        for name in names:
            entry = Path(parent) / name
            with contextlib.suppress(OSError):
                st = entry.lstat()
                if stat.S_ISREG(st.st_mode) and (st.st_dev, st.st_ino) in identities:
                    return identities[(st.st_dev, st.st_ino)]
    return None


#: The output files a command checked at its start, with what was at each path then: a file
#: that another run wrote there meanwhile is not replaced (``_unchanged``).
_claimed: dict[Path, tuple[str, tuple[int, int, int] | None]] = {}


def _file_state(path: Path) -> tuple[int, int, int] | None:
    try:
        st = path.stat()
    except OSError:
        return None
    return (st.st_dev, st.st_ino, st.st_mtime_ns)


def release_outputs() -> None:
    """Forget the outputs claimed by :func:`check_output_file` (the end of a command)."""
    _claimed.clear()


def _unchanged(target: Path) -> None:
    """Refuse to replace a claimed output that another run wrote since it was claimed."""
    key = target.absolute()
    if key in _claimed and _file_state(target) != _claimed[key][1]:
        raise OutputError(
            _claimed[key][0],
            target,
            "was written by another run while this one ran; this run's output was not kept "
            "(run again, or give each run its own output)",
        )


def _written(target: Path) -> None:
    key = target.absolute()
    if key in _claimed:  # this run's own file now: a second write of it is fine
        _claimed[key] = (_claimed[key][0], _file_state(target))


def check_output_file(
    path: str | Path, *, flag: str = "-o", inputs: Sequence[str | Path] = ()
) -> Path:
    """Check that ``path`` may be written as an output file, before any work is done.

    Accepted: a new path in an existing, writable folder, or an existing regular file that is
    none of ``inputs``. Refused: device nodes, pipes, sockets, folders and symbolic links.

    Raises:
        OutputError: With the reason, naming ``flag``.
    """
    path = Path(path)
    try:
        mode = path.lstat().st_mode
    except FileNotFoundError:
        mode = None
    if mode is not None and not stat.S_ISREG(mode):
        raise OutputError(flag, path, f"is {_kind(mode)}; write to a regular file or a new path")
    for given in inputs:
        if _same_file(path, Path(given)):
            raise OutputError(flag, path, f"is also an input ({given}); choose another output")
    parent = path.parent
    if not parent.is_dir():
        raise OutputError(flag, path, f"folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(flag, path, f"folder {parent} is not writable")
    _claimed[path.absolute()] = (flag, _file_state(path))
    return path


def check_output_dir(
    path: str | Path,
    *,
    flag: str = "-o",
    overwrite: bool = False,
    inputs: Sequence[str | Path] = (),
    update: bool = False,
) -> Path:
    """Check that ``path`` may become an output folder, before any work is done.

    ``update``: the command rewrites its own files inside an existing folder (``regenerate``),
    so a non-empty folder is fine.

    Accepted: a new path whose nearest existing ancestor is a writable folder, an empty folder,
    or (with ``overwrite``) a folder humanbody wrote before (it holds the ``.humanbody`` marker)
    that contains none of ``inputs``.

    Raises:
        OutputError: With the reason, naming ``flag``.
    """
    path = Path(path)
    if path.is_symlink() or (path.exists() and not path.is_dir()):
        mode = path.lstat().st_mode
        raise OutputError(flag, path, f"is {_kind(mode)}, not a folder")
    if path.is_dir() and not update and any(path.iterdir()):
        if not overwrite:
            raise OutputError(flag, path, "folder is not empty; give --overwrite to replace it")
        if not (path / MARKER).is_file():
            raise OutputError(
                flag, path, "folder was not written by humanbody; --overwrite replaces only those"
            )
        held = _held_inputs(path, inputs)
        if held is not None:
            raise OutputError(flag, path, f"holds the input {held}; choose another folder")
    ancestor = path if path.is_dir() else path.parent
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir() or not os.access(ancestor, os.W_OK | os.X_OK):
        raise OutputError(flag, path, f"folder {ancestor} is not writable")
    return path


@contextlib.contextmanager
def output_dir(
    path: str | Path, *, flag: str = "-o", overwrite: bool = False, command: str = ""
) -> Iterator[Path]:
    """A fresh temporary folder beside ``path`` to write into, swapped in when the block ends.

    On success the temporary folder becomes ``path`` (replacing a folder humanbody wrote before,
    when ``overwrite``); on any failure it is removed and ``path`` is left as it was. A folder
    that another run put at ``path`` meanwhile (two runs given the same ``-o``) is not
    replaced: the later run is refused (:class:`OutputError`) and the earlier run's output stays.
    """
    path = check_output_dir(path, flag=flag, overwrite=overwrite)
    created = path.parent  # the outermost folder this call creates, removed again on failure
    while not created.parent.exists():
        created = created.parent
    created = None if created.exists() else created  # type: ignore[assignment]
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent))
    before = _identity(path)  # another run that writes the same folder meanwhile changes it
    try:
        (tmp / MARKER).write_text(f"written by humanbody {command}\n".rstrip() + "\n")
        yield tmp
        interrupts.check()  # a stop signal that a library swallowed: no output after all
        if _identity(path) != before:
            raise OutputError(
                flag,
                path,
                "was written by another run while this one ran; this run's output was not kept "
                "(run again, or give each run its own folder)",
            )
        if path.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".old", dir=path.parent))
            path.replace(old / path.name)
            try:
                tmp.replace(path)
            except BaseException:
                (old / path.name).replace(path)  # put the earlier run back as it was
                old.rmdir()
                raise
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.replace(path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        if created is not None:
            shutil.rmtree(created, ignore_errors=True)
        raise


def _default_mode() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return 0o666 & ~mask


#: The permissions of a file written here: a new file's under the process's umask (``mkstemp``
#: makes its temporaries 0600, private until renamed).
_MODE = _default_mode()


def _open_temporary(
    path: Path, *, binary: bool = False, newline: str | None = None
) -> tuple[IO[Any], Path]:
    """A new private file beside ``path``, opened for writing, and its path.

    Created by ``tempfile.mkstemp`` (``O_CREAT | O_EXCL | O_NOFOLLOW``, an unpredictable name
    ``.NAME.XXXXXXXX.tmp``): a file or link already there is never opened or followed.
    """
    fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        if hasattr(os, "fchmod"):
            os.fchmod(fd, _MODE)
        if binary:
            fh: IO[Any] = os.fdopen(fd, "wb")
        else:
            fh = os.fdopen(fd, "w", encoding="utf-8", newline=newline)
    except BaseException:
        os.close(fd)
        os.unlink(name)
        raise
    return fh, Path(name)


@contextlib.contextmanager
def _replacing(
    path: str | Path, *, binary: bool = False, newline: str | None = None
) -> Iterator[IO[Any]]:
    """A private temporary file to write ``path``'s new content into, renamed over ``path``
    when the block ends; on any failure it is removed and ``path`` is left as it was."""
    target = _regular_target(path)
    fh, tmp = _open_temporary(target, binary=binary, newline=newline)
    try:
        with fh:
            yield fh
        interrupts.check()
        _unchanged(target)
        os.replace(tmp, target)
        _written(target)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def _regular_target(path: str | Path) -> Path:
    """``path``, if it is new or a regular file; a device, pipe, folder or link is refused."""
    path = Path(path)
    with contextlib.suppress(FileNotFoundError):
        mode = path.lstat().st_mode
        if not stat.S_ISREG(mode):
            raise OutputError("output", path, f"is {_kind(mode)}; not replaced")
    return path


def render_figure(figure: object, fmt: str = "png", *, dpi: int = 90) -> bytes:
    """A matplotlib ``Figure`` rendered in memory, as :func:`save_figure` writes it."""
    buf = io.BytesIO()
    figure.savefig(buf, format=fmt, dpi=dpi)  # type: ignore[attr-defined]
    return buf.getvalue()


def save_figure(figure: object, path: str | Path, *, dpi: int = 90) -> Path:
    """Render a matplotlib ``Figure`` in memory (:func:`render_figure`, format from the
    suffix) and write it atomically, like :func:`write_text`."""
    path = _regular_target(path)
    return write_bytes(path, render_figure(figure, path.suffix.lstrip(".") or "png", dpi=dpi))


def write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` through a private temporary file renamed over it (no
    partial file)."""
    with _replacing(path, binary=True) as fh:
        fh.write(data)
    return Path(path)


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` through a private temporary file renamed over it (no partial
    file; see the module docstring).

    The target must be a regular file or a new path: a device node, pipe, socket, folder or
    symbolic link is refused (``OutputError``), never replaced.

    Raises:
        OutputError: The target is not a regular file.
        OSError: The file cannot be written; the temporary file is removed first.
    """
    with _replacing(path) as fh:
        fh.write(text)
    return Path(path)


def write_texts(items: Sequence[tuple[str | Path, str]]) -> list[Path]:
    """Write several files that belong together: all of them, or none.

    Each text goes to a private temporary file beside its target first (a full disk stops
    here, with every target as it was); then each temporary is renamed over its target, the
    previous file moved aside into a private folder. If a rename fails, the ones already done
    are rolled back (previous files put back, new ones removed) before the error is raised.
    The guarantee covers failures this process sees (a full disk, a vanished folder, an
    interrupt between the renames), not a power cut in the middle of the renames.

    Raises:
        OutputError: A target is not a regular file (nothing written).
        OSError: A file cannot be written or renamed (every target left as it was).
    """
    targets = [_regular_target(p) for p, _ in items]
    temps: list[Path] = []
    try:
        for target, (_, text) in zip(targets, items, strict=True):
            fh, tmp = _open_temporary(target)
            temps.append(tmp)
            with fh:
                fh.write(text)
        _swap_in(list(zip(temps, targets, strict=True)))
    except BaseException:
        for tmp in temps:
            tmp.unlink(missing_ok=True)
        raise
    return targets


def _swap_in(pairs: Sequence[tuple[Path, Path]]) -> None:
    """Rename each temporary over its target, all or (rolled back) none."""
    interrupts.check()
    for _, target in pairs:
        _unchanged(target)
    done: list[tuple[Path, Path | None]] = []  # (target, its previous file moved aside)
    aside: list[Path] = []  # the private folders holding previous files
    try:
        for tmp, target in pairs:
            saved = None
            if os.path.lexists(target):
                folder = Path(
                    tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".old", dir=target.parent)
                )
                aside.append(folder)
                saved = folder / target.name
                os.replace(target, saved)
            try:
                os.replace(tmp, target)
            except BaseException:
                if saved is not None:
                    os.replace(saved, target)
                raise
            done.append((target, saved))
            _written(target)
    except BaseException:
        for target, saved in reversed(done):
            with contextlib.suppress(OSError):
                if saved is not None:
                    os.replace(saved, target)
                else:
                    target.unlink()
        raise
    finally:
        for folder in aside:
            shutil.rmtree(folder, ignore_errors=True)


def _fmt(value: object) -> object:
    # repr of a Python float: the shortest text that reads back as the same float64.
    return repr(float(value)) if isinstance(value, float | np.floating) else value


def csv_text(header: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A CSV table as text (floats at full round-trip precision: ``float(text)`` gives the
    same float64)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in rows:
        w.writerow([_fmt(v) for v in row])
    return buf.getvalue()


def write_rows(path: str | Path, header: Sequence[str], rows: Sequence[Sequence[object]]) -> Path:
    """Write a CSV table atomically (floats at full round-trip precision)."""
    return write_text(path, csv_text(header, rows))


#: Rows formatted at a time by :func:`csv_columns` (bounds the per-cell strings held at once).
_CHUNK = 65536


def _cells(column: npt.ArrayLike | Sequence[object]) -> list[str]:
    arr = np.asarray(column)
    if arr.dtype.kind == "f":
        return list(map(repr, arr.astype(np.float64).tolist()))
    if arr.dtype.kind in "iub":
        return list(map(str, arr.tolist()))
    return [_quote(str(v)) for v in arr.tolist()]


def _quote(text: str) -> str:
    """``text`` as one CSV field, quoted as ``csv.writer`` would (QUOTE_MINIMAL)."""
    if any(ch in text for ch in ',"\r\n'):
        return '"' + text.replace('"', '""') + '"'
    return text


def _header_text(header: Sequence[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(header)
    return buf.getvalue()


def _check_lengths(columns: Sequence[npt.ArrayLike]) -> int:
    n = len(columns[0]) if columns else 0  # type: ignore[arg-type]
    if any(len(c) != n for c in columns):  # type: ignore[arg-type]
        raise ValueError("columns of different lengths")
    return n


def _rows_text(columns: Sequence[npt.ArrayLike]) -> Iterator[str]:
    """The rows of equal-length columns as CSV text, ``_CHUNK`` rows per string."""
    n = _check_lengths(columns)
    for start in range(0, n, _CHUNK):
        cells = [_cells(c[start : start + _CHUNK]) for c in columns]  # type: ignore[index]
        yield "\n".join(map(",".join, zip(*cells, strict=True))) + "\n"


# -- the same text through pyarrow: its C++ float formatting, where it gives repr's bytes -----

#: Rows formatted at a time through pyarrow (a block's text is some 20 bytes a cell).
_ARROW_CHUNK = 1 << 15
#: Tables shorter than this are formatted cell by cell (the same bytes, without pyarrow's import).
_ARROW_MIN_ROWS = 20_000
#: |x| in [_PLAIN_LOW, _PLAIN_HIGH) (and zeros): pyarrow's shortest digits in positional
#: notation, as repr's, but for repr's ``.0`` after a whole number. Below _SCI_BELOW and from
#: _SCI_FROM both write d.ddde-XX / d.ddde+XX with the same digits (an exponent of two digits
#: or more, where repr pads and pyarrow does not). In [_SCI_BELOW, _PLAIN_LOW) the digits are
#: the same and the layout differs: pyarrow writes 0.0000ddd from 1e-6 and d.ddde-7 below it,
#: repr d.ddde-05 and d.ddde-07; _SMALL's patterns turn the one into the other.
#: repr is asked for the rest (NaN, infinities, [_PLAIN_HIGH, _SCI_FROM)).
_PLAIN_LOW, _PLAIN_HIGH = 1e-4, 1e10
_SCI_BELOW, _SCI_FROM = 1e-9, 1e16
#: (pattern, replacement) of pyarrow's text of |x| in [_SCI_BELOW, _PLAIN_LOW) to repr's: four
#: zeros after the point are an exponent of -5, five of -6; a one-digit exponent is padded.
_SMALL = (
    (r"^(-?)0\.0000([1-9])$", r"\1\2e-05"),
    (r"^(-?)0\.0000([1-9])(\d+)$", r"\1\2.\3e-05"),
    (r"^(-?)0\.00000([1-9])$", r"\1\2e-06"),
    (r"^(-?)0\.00000([1-9])(\d+)$", r"\1\2.\3e-06"),
    (r"e-([1-9])$", r"e-0\1"),
)
#: pyarrow when it is installed and formats as :func:`_arrow_cells` expects (checked once on
#: probe values against repr), else None: the per-cell writer then. Filled on first use.
_ARROW: list[Any] = []


def _arrow() -> Any:
    if not _ARROW:
        _ARROW.append(None)
        try:
            import pyarrow as pa
            import pyarrow.compute as pc
        except ImportError:
            return None
        rng = np.random.default_rng(23)
        probe = np.concatenate(
            [
                [0.0, -0.0, 1.0, -3.0, 0.1, 1 / 3, 2.5, 1e-4, 9999999999.999998, 5e-324, 1e16],
                [1e9, 123456.75, -1e-5, 1e15, np.nan, np.inf, -np.inf, 2.0**53, 1e-10],
                [1.5e-5, -2e-5, 3e-6, -1e-6, 9.99e-7, 1.5e-7, 1e-9, -4.25e-9, 9.9e-5],
                [-1.35e-10, 2.5e-100, 1e-300, 2.2250738585072014e-308, 1.5e16, -1e22, 1e300],
                10.0 ** rng.uniform(-5, 11, 64) * rng.choice([-1.0, 1.0], 64),
            ]
        )
        with contextlib.suppress(Exception):  # any surprise: the per-cell writer
            if _arrow_cells(pa, pc, probe).to_pylist() == list(map(repr, probe.tolist())):
                _ARROW[0] = (pa, pc)
    return _ARROW[0]


def _arrow_cells(pa: Any, pc: Any, column: npt.ArrayLike | Sequence[object]) -> Any:
    """A column's cells as a pyarrow string array, each cell's text that of :func:`_cells`."""
    arr = np.asarray(column)
    if arr.dtype.kind in "iu":
        return pc.cast(pa.array(np.ascontiguousarray(arr)), pa.string())  # str(int)'s digits
    if arr.dtype.kind != "f":
        return pa.array(_cells(arr), pa.string())
    x = np.ascontiguousarray(arr, dtype=np.float64)
    text = pc.cast(pa.array(x), pa.string())
    size = np.abs(x)
    with np.errstate(invalid="ignore"):
        plain = ((size >= _PLAIN_LOW) & (size < _PLAIN_HIGH)) | (x == 0)
        whole = plain & (x == np.trunc(x))
        plain |= ((size < _SCI_BELOW) & (x != 0)) | ((size >= _SCI_FROM) & (size < np.inf))
        small = (size >= _SCI_BELOW) & (size < _PLAIN_LOW)
    if whole.any():  # pyarrow writes 3 and -0 where repr writes 3.0 and -0.0
        mask = pa.array(whole)
        dotted = pc.binary_join_element_wise(text.filter(mask), ".0", "")
        text = pc.replace_with_mask(text, mask, dotted)
    if small.any():  # repr's layout of pyarrow's digits (_SMALL)
        mask = pa.array(small)
        laid = text.filter(mask)
        for pattern, replacement in _SMALL:
            laid = pc.replace_substring_regex(laid, pattern=pattern, replacement=replacement)
        text = pc.replace_with_mask(text, mask, laid)
        plain |= small
    if not plain.all():  # NaN, inf, [_PLAIN_HIGH, _SCI_FROM): repr's own text
        rest = list(map(repr, x[~plain].tolist()))
        text = pc.replace_with_mask(text, pa.array(~plain), pa.array(rest, pa.string()))
    return text


def _arrow_rows(pa: Any, pc: Any, columns: Sequence[npt.ArrayLike]) -> Iterator[memoryview]:
    """The bytes of :func:`_rows_text`, formatted by pyarrow ``_ARROW_CHUNK`` rows at a time,
    blocks formatted on as many threads as there are cores (pyarrow's casts and joins run
    without the GIL), a few blocks ahead of the one written at most (each block's memory given
    back to the system once it is written)."""
    from concurrent.futures import ThreadPoolExecutor

    n = _check_lengths(columns)
    threads = max(1, min(os.cpu_count() or 1, -(-n // _ARROW_CHUNK)))

    def block(start: int) -> Any:
        return _arrow_block(pa, pc, columns, start)

    with ThreadPoolExecutor(threads) as pool:
        for rows in in_order(pool, block, range(0, n, _ARROW_CHUNK), 2 * threads):
            offsets = np.frombuffer(rows.buffers()[1], dtype=np.int32)
            first, last = offsets[rows.offset], offsets[rows.offset + len(rows)]
            yield memoryview(rows.buffers()[2])[first:last]
            del rows, offsets
            pa.default_memory_pool().release_unused()


def in_order(pool: Executor, f: Callable[[Any], Any], items: Iterable, ahead: int) -> Iterator:
    """``f`` of each of ``items`` on ``pool``, yielded in the items' order, at most ``ahead``
    in flight (``Executor.map`` submits every item at once and holds every answer until it is
    taken: memory grows with the items)."""
    pending: deque = deque()
    for item in items:
        pending.append(pool.submit(f, item))
        if len(pending) >= ahead:
            yield pending.popleft().result()
    while pending:
        yield pending.popleft().result()


def _arrow_block(pa: Any, pc: Any, columns: Sequence[npt.ArrayLike], start: int) -> Any:
    """Rows ``start`` to ``start + _ARROW_CHUNK`` as one pyarrow string array of CSV lines."""
    stop = start + _ARROW_CHUNK
    cells = [_arrow_cells(pa, pc, c[start:stop]) for c in columns]  # type: ignore[index]
    cells[-1] = pc.binary_join_element_wise(cells[-1], "\n", "")
    return cells[0] if len(cells) == 1 else pc.binary_join_element_wise(*cells, ",")


def _rows_bytes(columns: Sequence[npt.ArrayLike]) -> Iterator[bytes | memoryview]:
    """The UTF-8 bytes of :func:`_rows_text`, through pyarrow when it is installed and the
    table has at least ``_ARROW_MIN_ROWS`` rows (a small one is not worth its import)."""
    big = bool(columns) and len(columns[0]) >= _ARROW_MIN_ROWS  # type: ignore[arg-type]
    arrow = _arrow() if big else None
    if arrow is None:
        for text in _rows_text(columns):
            yield text.encode("utf-8")
    else:
        yield from _arrow_rows(*arrow, columns)


def csv_columns(header: Sequence[str], columns: Sequence[npt.ArrayLike]) -> str:
    """A CSV table as text from equal-length columns (numpy arrays or sequences), without a
    Python object per row: floats at full round-trip precision (``repr``, the shortest text
    that reads back as the same float64), integers as such, anything else as CSV-quoted text.
    The same bytes with pyarrow (its C++ formatting where it gives repr's text) or without.
    """
    if len(columns) != len(header):
        raise ValueError(f"{len(columns)} columns for a header of {len(header)}")
    body = b"".join(_rows_bytes(columns))
    return _header_text(header) + body.decode("utf-8")


def write_columns(
    path: str | Path, header: Sequence[str], columns: Sequence[npt.ArrayLike]
) -> Path:
    """Write :func:`csv_columns` atomically, streamed a block of rows at a time."""
    return write_column_chunks(path, header, [columns])


def write_column_chunks(
    path: str | Path, header: Sequence[str], chunks: Iterable[Sequence[npt.ArrayLike]]
) -> Path:
    """Write a CSV table given as successive blocks of rows (each a list of equal-length
    columns, as for :func:`csv_columns`), streamed through a temporary file renamed over
    ``path``: memory holds one block's text, not the table's.

    Raises:
        OSError: The file cannot be written; the temporary file is removed first.
    """
    with _replacing(path, binary=True) as fh:
        fh.write(_header_text(header).encode("utf-8"))
        for columns in chunks:
            if len(columns) != len(header):
                raise ValueError(f"{len(columns)} columns for a header of {len(header)}")
            for block in _rows_bytes(columns):
                fh.write(block)
    return Path(path)


def write_parquet(
    path: str | Path, header: Sequence[str], chunks: Iterable[Sequence[npt.ArrayLike]]
) -> Path | None:
    """Write a table given as blocks of rows (as for :func:`write_column_chunks`, one Parquet
    row group each) through a temporary file renamed over ``path``; None, and nothing
    written, when ``pyarrow`` is not installed (it is optional). Float columns are float64,
    text columns strings.
    """
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return None
    with _replacing(path, binary=True) as fh:
        writer = None
        try:
            for columns in chunks:
                table = pa.table(
                    {name: np.asarray(col) for name, col in zip(header, columns, strict=True)}
                )
                if writer is None:
                    # dictionary encoding only for text: on floats it costs 3x the write time
                    # and makes larger files
                    text = [f.name for f in table.schema if pa.types.is_string(f.type)]
                    writer = pq.ParquetWriter(fh, table.schema, use_dictionary=text)
                writer.write_table(table)
                del table
                pa.default_memory_pool().release_unused()  # a block's memory, not kept resident
            if writer is None:
                raise ValueError("no rows to write")
        finally:
            if writer is not None:
                writer.close()
    return Path(path)


def urdf_mesh_files(urdf: str | Path, package_dirs: Sequence[str | Path] = ()) -> list[Path]:
    """Every existing file a URDF's ``<mesh filename=...>`` may name, looked up as the viewer
    does (``file://``, absolute paths, ``package://NAME/...`` and relative paths in the URDF's
    folder and ``package_dirs``): inputs an output may not replace.

    Lenient: a URDF that is not a regular file or does not parse names none (its reader says
    why); a name found in several folders gives each, as any of them may be the one opened.
    """
    path = Path(urdf)
    try:
        if not stat.S_ISREG(path.stat().st_mode):
            return []
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError):
        return []
    folders = [path.parent, *(Path(d) for d in package_dirs)]
    found: list[Path] = []
    for mesh in root.iter("mesh"):
        name = mesh.get("filename") or ""
        scheme, sep, rest = name.partition("://")
        if sep and scheme in ("package", "model"):
            candidates = [d / rest for d in folders]
        elif sep:
            candidates = [Path(rest)] if scheme == "file" else []
        else:
            candidates = [Path(name)] if Path(name).is_absolute() else [d / name for d in folders]
        found += [c for c in candidates if name and c.is_file()]
    return list(dict.fromkeys(found))
