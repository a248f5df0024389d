"""Exact statistics of a partitioned Parquet dataset, read part by part: memory flat in the
number of rows.

``population`` writes one Parquet part per chunk and sex (``sex=female/part-K.parquet``). Its
``_summary.json`` and its report need, over every subject: counts, means, standard deviations,
Pearson's r with height and mass, minima, maxima and percentiles, overall and by sex; and
histograms of height and mass. ``scan_parts`` computes them holding one part at a time:

- **Moments** (count, mean, sum of squared deviations, co-moment with height and with mass) of
  each part are merged as Chan, Golub and LeVeque (1979, "Updating formulae and a pairwise
  algorithm for computing sample variances") give, in the order of the parts, so the result
  does not depend on the order the chunks finished in. Pearson's r is then
  ``C_xh / sqrt(M2_x M2_h)``: ``numpy.corrcoef``'s to rounding.
- **Percentiles** are numpy's (``method="linear"``: the order statistics at ``floor(h)`` and
  ``floor(h) + 1`` of ``h = (n - 1) q / 100``, interpolated as ``numpy.percentile`` does), exact,
  from two passes: the first (with the moments) counts each column in ``BINS`` equal bins, which
  says in which bin each needed order statistic lies and at which rank within it; the second
  keeps the distinct values of those few bins only, with their counts (tied values once). A
  bin is a monotone function of the value, so a value's bin never contradicts its order.
- **Histograms** of the columns in ``histograms`` on numpy's edges
  (``numpy.histogram_bin_edges(x, bins)`` depends on the minimum and maximum only), counted
  part by part: ``numpy.histogram``'s counts, summed.

The locating bins span the bounds the parts declare (a Parquet file's column statistics, read
from its footer; a pass of their own where a file has none). Values outside them fall in the
end bins, which keeps the bins monotone: only the number of values read back grows. A column
with a value that is not finite is computed the plain way instead, its values over every part
in memory (``numpy.percentile``'s NaN and infinity rules then apply).

The parts are read in a small thread pool (pyarrow and numpy release the GIL); their moments
are merged in the parts' order whatever the order they are read in.
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from humanbody.files import in_order

#: The percentiles ``_summary.json`` and the report give.
PERCENTILES = (1, 5, 50, 95, 99)
#: Percentiles in the order of ``GroupStatistics.quantiles``: min, ``PERCENTILES``, max.
QUANTILES = (0.0, *map(float, PERCENTILES), 100.0)
#: Bins of the locating histogram: with 10^6 rows about 60 values a bin, of which at most
#: two bins a percentile are read back.
BINS = 16384
#: The label of every row together.
ALL = "all"


def histogram_bins(n: int) -> int:
    """Bins of a histogram of ``n`` values: sqrt(n), within 10-60."""
    return min(60, max(10, int(math.sqrt(n))))


@dataclass(frozen=True)
class GroupStatistics:
    """One group's statistics (every row, or one sex), each indexed by column name.

    Attributes:
        n: Rows.
        mean: Mean of each column.
        m2: Sum of squared deviations from the mean.
        comoment: Sums of (x - mean x)(h - mean h) and (x - mean x)(m - mean m) with the two
            ``against`` columns (height and mass).
        quantiles: Each column's values at ``QUANTILES`` (min, percentiles, max).
        against: The two columns of ``comoment``.
    """

    n: int
    mean: dict[str, float]
    m2: dict[str, float]
    comoment: dict[str, tuple[float, float]]
    quantiles: dict[str, npt.NDArray[np.float64]]
    against: tuple[str, str]

    def std(self, name: str) -> float:
        """Sample standard deviation (``ddof=1``)."""
        return math.sqrt(self.m2[name] / (self.n - 1)) if self.n > 1 else math.nan

    def r(self, name: str, which: int) -> float:
        """Pearson's r of ``name`` with the ``which``-th ``against`` column (0 height, 1 mass);
        NaN where either does not vary or is not finite."""
        sxx, syy = self.m2[name], self.m2[self.against[which]]
        ok = sxx > 0 and syy > 0
        return self.comoment[name][which] / math.sqrt(sxx * syy) if ok else math.nan


@dataclass(frozen=True)
class DatasetScan:
    """``scan_parts``'s answer.

    Attributes:
        n: Rows.
        groups: ``ALL`` first, then each group in sorted order.
        histograms: For each column asked: its edges and each group's counts.
    """

    n: int
    groups: dict[str, GroupStatistics]
    histograms: dict[str, tuple[npt.NDArray[np.float64], dict[str, npt.NDArray[np.int64]]]]

    @property
    def labels(self) -> list[str]:
        """The groups but ``ALL``, sorted."""
        return [g for g in self.groups if g != ALL]


class Part:
    """A part of a table: its group's ``label`` (``ALL`` for a part outside any group)."""

    label: str

    def read(self, names: Sequence[str]) -> npt.NDArray[np.float64]:
        """The columns ``names`` as a (len(names), rows) float64 array."""
        raise NotImplementedError

    def bounds(self, names: Sequence[str]) -> tuple[npt.NDArray, npt.NDArray] | None:
        """Each column's declared minimum and maximum, or None when unknown."""
        return None


class ParquetPart(Part):
    """A Parquet file; its bounds from its footer's column statistics."""

    def __init__(self, path: str | Path, label: str = ALL) -> None:
        self.path, self.label = Path(path), label

    def read(self, names: Sequence[str]) -> npt.NDArray[np.float64]:
        import pyarrow.parquet as pq

        table = pq.ParquetFile(self.path).read(columns=list(names))
        out = np.empty((len(names), table.num_rows))
        for i, name in enumerate(names):
            out[i] = table.column(name).to_numpy()
        return out

    def bounds(self, names: Sequence[str]) -> tuple[npt.NDArray, npt.NDArray] | None:
        import pyarrow.parquet as pq

        meta = pq.ParquetFile(self.path).metadata
        where = {meta.schema.column(j).name: j for j in range(meta.num_columns)}
        lo, hi = np.full(len(names), np.inf), np.full(len(names), -np.inf)
        for g in range(meta.num_row_groups):
            group = meta.row_group(g)
            for i, name in enumerate(names):
                st = group.column(where[name]).statistics
                if st is None or not st.has_min_max:
                    return None
                lo[i], hi[i] = min(lo[i], float(st.min)), max(hi[i], float(st.max))
        return lo, hi


class MemoryPart(Part):
    """Columns held in memory (the rows ``where`` of each)."""

    def __init__(self, columns: dict[str, npt.ArrayLike], where: npt.ArrayLike, label: str):
        self.columns, self.where, self.label = columns, where, label

    def read(self, names: Sequence[str]) -> npt.NDArray[np.float64]:
        return np.array([np.asarray(self.columns[n], float)[self.where] for n in names])


def parquet_parts(paths: Iterable[str | Path], key: str = "sex") -> list[Part]:
    """The files of a hive-partitioned dataset (``KEY=value/part.parquet``) as parts, in the
    order given; a file outside such a folder belongs to no group (``ALL``)."""
    parts: list[Part] = []
    for p in map(Path, paths):
        k, sep, value = p.parent.name.partition("=")
        parts.append(ParquetPart(p, value if sep and k == key else ALL))
    return parts


def dataset_files(folder: str | Path) -> list[Path]:
    """The Parquet files of a dataset folder, sorted, without those under a name that starts
    with ``_`` or ``.`` (which ``pyarrow.dataset`` skips too)."""
    folder = Path(folder)
    return sorted(
        p
        for p in folder.rglob("*.parquet")
        if not any(s.startswith(("_", ".")) for s in p.relative_to(folder).parts)
    )


def memory_parts(columns: dict[str, npt.ArrayLike], key: str = "sex") -> list[Part]:
    """A table held in memory as parts, one per value of ``key`` (sorted), rows in order."""
    labels = np.asarray(columns[key])
    return [MemoryPart(columns, labels == g, str(g)) for g in np.unique(labels)]


def scan_parts(
    parts: Sequence[Part],
    columns: Sequence[str],
    *,
    against: tuple[str, str] = ("height_m", "mass_kg"),
    histograms: Sequence[str] = (),
    bins: int | Callable[[int], int] = 10,
    threads: int | None = None,
) -> DatasetScan:
    """Every group's exact statistics of ``columns`` and ``against``, and histograms of the
    columns in ``histograms`` (``bins`` equal bins, or ``bins(n)`` for n rows, common to the
    groups, on ``numpy.histogram_bin_edges``'s edges).

    Each part is read twice (three times when a part does not declare its bounds), at most
    ``threads`` (default: the machine's cores, at most 4) at a time.

    Raises:
        ValueError: No rows.
    """
    threads = threads or min(4, os.cpu_count() or 1)
    with np.errstate(invalid="ignore", over="ignore"), ThreadPoolExecutor(threads) as pool:
        return _scan(parts, columns, against, histograms, bins, pool, threads)


def _scan(parts, columns, against, histograms, bins, pool, threads) -> DatasetScan:
    scan = _Scan(parts, columns, against, pool, threads)
    acc, lo, hi, counts, finite = scan.first_pass()
    n = acc[ALL][0]
    if n == 0:
        raise ValueError("no rows to summarise")
    groups = [g for g in scan.members if acc[g][0] > 0]
    varies = finite & (hi[ALL] > lo[ALL])  # located by bins; else one value, or the plain way
    wanted, need = scan.locate(groups, acc, counts, varies)
    del counts
    n_bins = bins(int(n)) if callable(bins) else bins
    names = scan.names
    edges = {
        name: np.histogram_bin_edges(np.array([lo[ALL][c], hi[ALL][c]]), n_bins)
        for name in histograms
        if finite[c := names.index(name)]
    }
    order_stats, hist = scan.second_pass(groups, wanted, need, varies, edges, n_bins)
    plain = [c for c in range(scan.k) if not finite[c]]
    values_of = scan.plain(groups, plain) if plain else {}
    for name in histograms:
        if (c := names.index(name)) in plain:
            edges[name] = e = np.histogram_bin_edges(values_of[(ALL, c)], n_bins)
            hist[name] = {g: np.histogram(values_of[(g, c)], bins=e)[0] for g in groups}

    stats: dict[str, GroupStatistics] = {}
    for g in groups:
        ng, mean, m2, ch, cm = acc[g]
        quantiles = {}
        for c, name in enumerate(names):
            if not finite[c]:
                quantiles[name] = np.percentile(values_of[(g, c)], QUANTILES)
            elif not varies[c]:  # one value throughout
                quantiles[name] = np.full(len(QUANTILES), lo[ALL][c])
            else:
                quantiles[name] = _percentiles(ng, order_stats[(g, c)], lo[g][c], hi[g][c])
        stats[g] = GroupStatistics(
            n=int(ng),
            mean={name: float(mean[c]) for c, name in enumerate(names)},
            m2={name: float(m2[c]) for c, name in enumerate(names)},
            comoment={name: (float(ch[c]), float(cm[c])) for c, name in enumerate(names)},
            quantiles=quantiles,
            against=tuple(against),
        )
    return DatasetScan(int(n), stats, {name: (edges[name], hist[name]) for name in edges})


class _Scan:
    """The passes of ``scan_parts`` over ``parts`` (their columns ``names``)."""

    def __init__(self, parts, columns, against, pool, threads) -> None:
        self.parts, self.pool, self.threads = parts, pool, threads
        self.names = names = list(dict.fromkeys([*columns, *against]))
        self.ih, self.im = names.index(against[0]), names.index(against[1])
        self.k = len(names)
        labels = sorted({p.label for p in parts} - {ALL})
        self.members = {ALL: [*labels, ALL], **{g: [g] for g in labels}}
        # the locating bins' span: the parts' declared bounds, or a pass for them
        declared = list(self._each(lambda p: p.bounds(names)))
        if any(b is None for b in declared):
            declared = list(self._each(_quiet(lambda p: _bounds(p.read(names)))))
        span_lo = np.min([b[0] for b in declared], axis=0, initial=np.inf)
        span_hi = np.max([b[1] for b in declared], axis=0, initial=-np.inf)
        spans = np.isfinite(span_lo) & np.isfinite(span_hi) & (span_hi > span_lo)
        self.scale = np.where(spans, BINS / np.where(spans, span_hi - span_lo, 1.0), 0.0)
        self.base = np.where(spans, span_lo, 0.0)

    def _each(self, f: Callable) -> Iterable:
        return in_order(self.pool, f, self.parts, 2 * self.threads)

    @staticmethod
    def targets(part: Part) -> tuple[str, ...]:
        """The groups a part counts in."""
        return (ALL,) if part.label == ALL else (ALL, part.label)

    def first_pass(self) -> tuple:
        """Moments, minima, maxima and locating counts of each group; finite columns."""
        k, ih, im = self.k, self.ih, self.im
        offsets = (np.arange(k) * BINS)[:, None]

        @_quiet
        def first(part: Part) -> tuple | None:
            x = part.read(self.names)
            if not x.shape[1]:
                return None
            mean = x.mean(axis=1)
            d = x - mean[:, None]
            moments = [x.shape[1], mean, (d * d).sum(1), (d * d[ih]).sum(1), (d * d[im]).sum(1)]
            del d
            b = _bins(x, self.base, self.scale)
            located = np.bincount((b + offsets).ravel(), minlength=k * BINS).reshape(k, BINS)
            return moments, x.min(axis=1), x.max(axis=1), np.isfinite(x).all(axis=1), located

        empty = [0, np.zeros(k), np.zeros(k), np.zeros(k), np.zeros(k)]
        acc = {g: empty for g in self.members}
        lo = {g: np.full(k, np.inf) for g in self.members}
        hi = {g: np.full(k, -np.inf) for g in self.members}
        counts = {g: np.zeros((k, BINS), np.int64) for g in self.members}
        finite = np.ones(k, bool)
        for part, got in zip(self.parts, self._each(first), strict=True):  # in the parts' order
            if got is None:
                continue
            moments, pmin, pmax, pfinite, located = got
            finite &= pfinite
            for g in self.targets(part):
                acc[g] = _merge(acc[g], moments, ih, im)
                np.minimum(lo[g], pmin, out=lo[g])
                np.maximum(hi[g], pmax, out=hi[g])
                counts[g] += located
        return acc, lo, hi, counts, finite

    def locate(self, groups, acc, counts, varies) -> tuple:
        """The bins of each group's order statistics, {(group, column): {bin: [(rank, rank in
        the bin)]}}, and each group's needed bins as a mask."""
        wanted: dict[tuple[str, int], dict[int, list[tuple[int, int]]]] = {}
        need = {g: np.zeros((self.k, BINS), bool) for g in self.members}
        for g in groups:
            ranks = _ranks(acc[g][0])
            cum = np.cumsum(counts[g], axis=1)
            for c in np.flatnonzero(varies):
                at = np.searchsorted(cum[c], ranks, side="right")
                before = np.where(at > 0, cum[c][np.maximum(at - 1, 0)], 0)
                per_bin: dict[int, list[tuple[int, int]]] = {}
                for rank, b, within in zip(ranks, at, ranks - before, strict=True):
                    per_bin.setdefault(int(b), []).append((int(rank), int(within)))
                wanted[(g, int(c))] = per_bin
                need[g][c, list(per_bin)] = True
        return wanted, need

    def second_pass(self, groups, wanted, need, varies, edges, n_bins) -> tuple:
        """The order statistics ``wanted`` asks for, and the histograms on ``edges``."""
        names = self.names

        @_quiet
        def second(part: Part) -> tuple:
            x = part.read(names)
            b = _bins(x, self.base, self.scale)
            mask = np.zeros((self.k, x.shape[1]), bool)
            for g in self.targets(part):
                mask |= np.take_along_axis(need[g], b, axis=1)
            held = {
                int(c): _distinct(b[c][mask[c]], x[c][mask[c]], np.ones(mask[c].sum(), np.int64))
                for c in np.flatnonzero(varies)
            }
            hist = {
                name: np.histogram(x[names.index(name)], bins=n_bins, range=(e[0], e[-1]))[0]
                for name, e in edges.items()
            }
            return held, hist

        # the distinct values of those bins and their counts, by the part's group: their
        # number, not the rows', bounds the memory (tied values are kept once)
        held: dict[tuple[str, int], list[tuple[npt.NDArray, ...]]] = {}
        hist = {name: {g: np.zeros(n_bins, np.int64) for g in groups} for name in edges}
        for part, (part_held, part_hist) in zip(self.parts, self._each(second), strict=True):
            for c, got in part_held.items():
                kept = held.setdefault((part.label, c), [])
                kept.append(got)
                if len(kept) > 8:
                    kept[:] = [_distinct(*(np.concatenate(a) for a in zip(*kept, strict=True)))]
            for g in self.targets(part):
                for name, h in part_hist.items():
                    hist[name][g] += h
        order_stats: dict[tuple[str, int], dict[int, float]] = {}
        for (g, c), per_bin in wanted.items():
            pieces = [p for lab in self.members[g] for p in held.get((lab, c), [])]
            b, v, w = _distinct(*(np.concatenate(a) for a in zip(*pieces, strict=True)))
            got: dict[int, float] = {}
            for bb, asks in per_bin.items():
                here = b == bb
                values, upto = v[here], np.cumsum(w[here])  # sorted by value
                for rank, within in asks:
                    got[rank] = float(values[np.searchsorted(upto, within, side="right")])
            order_stats[(g, c)] = got
        return order_stats, hist

    def plain(self, groups, plain) -> dict[tuple[str, int], npt.NDArray]:
        """The columns ``plain`` (with a value that is not finite) of each group, in memory."""
        pieces: dict[tuple[str, int], list[npt.NDArray]] = {}
        for part in self.parts:
            x = part.read([self.names[c] for c in plain])
            for i, c in enumerate(plain):
                pieces.setdefault((part.label, c), []).append(x[i])
        return {
            (g, c): np.concatenate([v for lab in self.members[g] for v in pieces.get((lab, c), [])])
            for g in groups
            for c in plain
        }


def _quiet(f: Callable) -> Callable:
    """``f`` under ``numpy.errstate`` without the warnings of values that are not finite (a
    pool's thread does not inherit the caller's)."""

    def quiet(*args: object) -> object:
        with np.errstate(invalid="ignore", over="ignore"):
            return f(*args)

    return quiet


def _bounds(x: npt.NDArray) -> tuple[npt.NDArray, npt.NDArray]:
    if not x.shape[1]:
        return np.full(len(x), np.inf), np.full(len(x), -np.inf)
    return np.nanmin(x, axis=1), np.nanmax(x, axis=1)


def _merge(a: list, b: list, ih: int, im: int) -> list:
    """Chan, Golub and LeVeque's update of (n, mean, M2, C_h, C_m) by another part's."""
    na, ma, m2a, cha, cma = a
    nb, mb, m2b, chb, cmb = b
    if na == 0:
        return [nb, mb.copy(), m2b.copy(), chb.copy(), cmb.copy()]
    n = na + nb
    delta = mb - ma
    w = na * nb / n
    return [
        n,
        ma + delta * (nb / n),
        m2a + m2b + delta * delta * w,
        cha + chb + delta * delta[ih] * w,
        cma + cmb + delta * delta[im] * w,
    ]


def _distinct(
    b: npt.NDArray, v: npt.NDArray, w: npt.NDArray
) -> tuple[npt.NDArray, npt.NDArray, npt.NDArray]:
    """(bin, value, count) triples merged: one per distinct (bin, value), sorted by both."""
    order = np.lexsort((v, b))
    b, v, w = b[order], v[order], w[order]
    first = np.ones(len(b), bool)
    first[1:] = (b[1:] != b[:-1]) | (v[1:] != v[:-1])
    at = np.flatnonzero(first)
    return b[at], v[at], np.add.reduceat(w, at) if len(at) else w[:0]


def _bins(x: npt.NDArray, base: npt.NDArray, scale: npt.NDArray) -> npt.NDArray[np.int64]:
    """Each value's locating bin, 0 .. BINS - 1: a monotone function of the value (NaN: 0)."""
    b = np.nan_to_num((x - base[:, None]) * scale[:, None], nan=0.0, posinf=BINS, neginf=0.0)
    np.clip(b, 0, BINS - 1, out=b)
    return b.astype(np.int64)


def _ranks(n: int) -> npt.NDArray[np.int64]:
    """The order statistics (0-based ranks) ``numpy.percentile`` reads at ``QUANTILES``."""
    h = (n - 1) * (np.asarray(QUANTILES) / 100)
    below = np.floor(h).astype(np.int64)
    return np.unique(np.concatenate([below, np.minimum(below + 1, n - 1)]))


def _percentiles(n: int, at: dict[int, float], lo: float, hi: float) -> npt.NDArray[np.float64]:
    """``numpy.percentile`` at ``QUANTILES`` from the order statistics ``at`` of n values
    (its linear method and its interpolation, operation for operation)."""
    q = np.asarray(QUANTILES) / 100
    h = (n - 1) * q
    below = np.floor(h)
    gamma = h - below
    out = np.empty(len(q))
    for i, (k, t) in enumerate(zip(below.astype(np.int64), gamma, strict=True)):
        a, b = at[int(k)], at[int(min(k + 1, n - 1))]
        diff = b - a
        out[i] = b - diff * (1 - t) if t >= 0.5 else a + diff * t
    out[0], out[-1] = lo, hi
    return out


_LAST: list = []  # the last ``scan_dataset``: [(key, scan)]


def scan_dataset(files: Sequence[str | Path], columns: Sequence[str]) -> DatasetScan:
    """``scan_parts`` of a ``population`` dataset's Parquet files: by sex, with histograms of
    height and mass (``histogram_bins``).

    The last answer is kept, keyed by the files' paths, sizes, modification times and inode
    numbers and by ``columns``: ``population`` writes ``_summary.json`` and then its report
    from the same files, which are then read once.
    """
    paths = sorted(Path(f) for f in files)
    stats = [p.stat() for p in paths]
    key = (
        tuple(
            (str(p), s.st_size, s.st_mtime_ns, s.st_ino) for p, s in zip(paths, stats, strict=True)
        ),
        tuple(columns),
    )
    if _LAST and _LAST[0][0] == key:
        return _LAST[0][1]
    scan = scan_parts(
        parquet_parts(paths), columns, histograms=("height_m", "mass_kg"), bins=histogram_bins
    )
    _LAST[:] = [(key, scan)]
    return scan
