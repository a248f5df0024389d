"""Exact statistics part by part (``workflows.dataset_scan``) against numpy on every row at
once: percentiles to 1 ulp, Pearson's r and the moments to rounding, histograms count for
count; memory flat in the number of rows."""

from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

pq = pytest.importorskip("pyarrow.parquet")
pa = pytest.importorskip("pyarrow")

from humanbody.workflows import dataset_scan as scan_mod  # noqa: E402
from humanbody.workflows.dataset_scan import (  # noqa: E402
    QUANTILES,
    MemoryPart,
    dataset_files,
    memory_parts,
    parquet_parts,
    scan_dataset,
    scan_parts,
)

COLUMNS = ("cauchy", "ties", "constant", "skewed")


def _table(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {
        "subject": np.arange(n),
        "sex": rng.choice(["female", "male"], n),
        "height_m": rng.normal(1.7, 0.09, n),
        "mass_kg": rng.lognormal(4.2, 0.2, n),
        "cauchy": rng.standard_cauchy(n),  # a few values far out: most bins stay empty
        "ties": np.round(rng.normal(0.0, 1.0, n), 1),  # many rows a value
        "constant": np.full(n, 3.25),
        "skewed": rng.exponential(2.0, n) ** 3,
    }


def _write(folder, cols, rows_per_part: int, statistics: bool = True) -> list:
    """A hive-partitioned dataset as ``population`` writes it: sex=.../part-K.parquet."""
    n = len(cols["subject"])
    for k, a in enumerate(range(0, n, rows_per_part)):
        chunk = {c: v[a : a + rows_per_part] for c, v in cols.items()}
        for sex in np.unique(chunk["sex"]):
            where = chunk["sex"] == sex
            part = folder / f"sex={sex}" / f"part-{k:05d}.parquet"
            part.parent.mkdir(parents=True, exist_ok=True)
            table = pa.table({c: v[where] for c, v in chunk.items() if c != "sex"})
            pq.write_table(table, part, write_statistics=statistics)
    return dataset_files(folder)


def _check(scan, cols, names=(*COLUMNS, "height_m", "mass_kg")) -> None:
    for label, g in scan.groups.items():
        where = np.ones(len(cols["sex"]), bool) if label == "all" else cols["sex"] == label
        assert g.n == where.sum()
        h, m = cols["height_m"][where], cols["mass_kg"][where]
        for name in names:
            x = cols[name][where]
            expect = np.percentile(x, QUANTILES)
            assert expect[0] == x.min() and expect[-1] == x.max()
            np.testing.assert_array_max_ulp(g.quantiles[name], expect, maxulp=1)
            np.testing.assert_allclose(g.mean[name], x.mean(), rtol=1e-13, atol=1e-15)
            np.testing.assert_allclose(g.std(name), x.std(ddof=1), rtol=1e-12, atol=1e-15)
            if x.std() > 0:
                np.testing.assert_allclose(g.r(name, 0), np.corrcoef(x, h)[0, 1], atol=1e-13)
                np.testing.assert_allclose(g.r(name, 1), np.corrcoef(x, m)[0, 1], atol=1e-13)
            else:
                assert np.isnan(g.r(name, 0)) and np.isnan(g.r(name, 1))


def test_parquet_parts_by_sex_equal_numpy_on_every_row(tmp_path):
    cols = _table(30_011)
    files = _write(tmp_path, cols, 4_000)
    assert len(files) == 16
    scan = scan_parts(parquet_parts(files), COLUMNS, histograms=("height_m", "mass_kg"), bins=37)
    assert list(scan.groups) == ["all", "female", "male"] and scan.labels == ["female", "male"]
    _check(scan, cols)
    for name in ("height_m", "mass_kg"):
        edges, counts = scan.histograms[name]
        np.testing.assert_array_equal(edges, np.histogram_bin_edges(cols[name], 37))
        for label, c in counts.items():
            x = cols[name] if label == "all" else cols[name][cols["sex"] == label]
            np.testing.assert_array_equal(c, np.histogram(x, bins=edges)[0])
            assert c.sum() == len(x)


def test_files_without_statistics_and_wrong_bounds_give_the_same_numbers(tmp_path):
    """Without footer statistics the bounds get a pass of their own; bounds declared far too
    narrow only put more values in the end bins: the same exact answers either way."""
    cols = _table(12_345, seed=3)
    with_stats = scan_parts(parquet_parts(_write(tmp_path / "a", cols, 3000)), COLUMNS)
    without = scan_parts(
        parquet_parts(_write(tmp_path / "b", cols, 3000, statistics=False)), COLUMNS
    )

    class Narrow(MemoryPart):
        def bounds(self, names):
            return np.full(len(names), -0.01), np.full(len(names), 0.01)

    sex = cols["sex"]
    narrow = scan_parts([Narrow(cols, sex == s, s) for s in ("female", "male")], COLUMNS)
    _check(narrow, cols)
    for other in (without, narrow):
        for label, g in with_stats.groups.items():
            for name in COLUMNS:
                np.testing.assert_array_max_ulp(
                    other.groups[label].quantiles[name], g.quantiles[name], maxulp=1
                )


def test_values_that_are_not_finite_follow_numpys_rules():
    cols = _table(5_000, seed=1)
    cols["skewed"][17] = np.inf
    cols["cauchy"][4_000] = np.nan
    scan = scan_parts(memory_parts(cols), COLUMNS)
    for label, g in scan.groups.items():
        where = np.ones(5000, bool) if label == "all" else cols["sex"] == label
        for name in ("skewed", "cauchy"):
            with np.errstate(invalid="ignore"):  # inf - inf
                expect = np.percentile(cols[name][where], QUANTILES)
            np.testing.assert_array_equal(g.quantiles[name], expect)  # NaN where numpy's is
    assert np.isnan(scan.groups["all"].quantiles["cauchy"]).all()
    assert scan.groups["all"].quantiles["skewed"][-2] < np.inf
    _check(scan, cols, names=("ties", "constant", "height_m", "mass_kg"))


def test_the_answer_does_not_depend_on_the_threads():
    cols = _table(20_000, seed=2)
    parts = [MemoryPart(cols, slice(a, a + 1500), "all") for a in range(0, 20_000, 1500)]
    one = scan_parts(parts, COLUMNS, threads=1)
    four = scan_parts(parts, COLUMNS, threads=4)
    g1, g4 = one.groups["all"], four.groups["all"]
    assert list(one.groups) == ["all"]
    for name in COLUMNS:
        assert g1.mean[name] == g4.mean[name] and g1.m2[name] == g4.m2[name]
        np.testing.assert_array_equal(g1.quantiles[name], g4.quantiles[name])
    _check(one, {**cols, "sex": np.full(20_000, "x")}, names=COLUMNS)


def test_memory_is_flat_in_the_number_of_rows():
    """Ten times the rows in parts of the same size: the same peak of numpy's allocations
    (tracemalloc), about one part's, not a column's."""

    def peak(parts: int) -> int:
        cols = _table(10_000, seed=5)

        class Repeat(MemoryPart):  # the same 10,000 rows, read again as each part
            def read(self, names):
                return super().read(names) + 0.0

        chain = [Repeat(cols, slice(None), "all") for _ in range(parts)]
        tracemalloc.start()
        scan_parts(chain, COLUMNS, threads=1)
        top = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        return top

    small, large = peak(10), peak(100)
    column_of_large = 100 * 10_000 * 8
    assert large < 1.3 * small, (small, large)
    assert large < column_of_large, (large, column_of_large)


def test_the_last_scan_of_a_dataset_is_kept_until_a_file_changes(tmp_path):
    cols = _table(3_000, seed=6)
    files = _write(tmp_path, cols, 1000)
    first = scan_dataset(files, COLUMNS)
    assert scan_dataset(list(reversed(files)), COLUMNS) is first
    assert scan_dataset(files, COLUMNS[:2]) is not first
    table = pq.read_table(files[0])
    pq.write_table(table.slice(0, 10), files[0])  # a part rewritten: another answer
    again = scan_dataset(files, COLUMNS)
    assert again is not first and again.n == first.n - (table.num_rows - 10)
    assert scan_mod._LAST[0][1] is again
