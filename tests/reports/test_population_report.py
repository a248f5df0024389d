"""The population summary report and the surrogate at scale, on a real dataset written by the
``population`` command on a real Dask cluster."""

from __future__ import annotations

import csv
import shutil

import numpy as np
import pytest

from humanbody.spine.surrogate import TARGETS, make_network
from humanbody.spine.surrogate_scale import THESIS_MAX_ERROR_PERCENT, surrogate_at_scale
from tests._cli import run_main
from tests._figures import undraw_figures

distributed = pytest.importorskip("dask.distributed")
pq = pytest.importorskip("pyarrow.parquet")
N = 600  # above SURROGATE_MIN_N (500): the command's report trains the surrogate


def _power_law_data(n: int, seed: int = 3):
    """Heights, masses and six targets that are exact power laws of them (signs as F1-F3)."""
    rng = np.random.default_rng(seed)
    X = np.column_stack([rng.uniform(1.5, 1.95, n), rng.uniform(50.0, 110.0, n)])
    h, m = X[:, 0], X[:, 1]
    Y = np.column_stack(
        [-4.0 * m * h**0.1, 0.7 * m**0.9, -0.15 * m, 0.02 * m * h, -0.5 * m, 0.15 * m**1.1]
    )
    return X, Y


def _read(path):
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def test_held_out_errors_by_hand_on_an_exact_power_law():
    """Targets that are exact power laws, one held-out subject's target raised by 10 %: the
    power law predicts the unraised value, so its error there is 100 * 0.1 / 1.1 = 9.0909 %
    and ~0 elsewhere; the network's errors are 100 |p - y| / |y| of the same network refitted
    on the training part."""
    X, Y = _power_law_data(60)
    first = surrogate_at_scale(X, Y, seed=1, repeats=3)
    assert (first.n_train, first.n_test) == (48, 12)
    assert set(first.train).isdisjoint(first.test)
    assert set(first.train) | set(first.test) == set(range(60))
    assert first.baseline_error.max() < 1e-9
    assert first.protocol_baseline.max() < 1e-8  # 11 exact points recover the law too
    k = int(first.test[4])
    Y2 = Y.copy()
    Y2[k] *= 1.1
    again = surrogate_at_scale(X, Y2, seed=1, repeats=0, groups=np.where(X[:, 0] > 1.7, "a", "b"))
    np.testing.assert_array_equal(again.test, first.test)  # the split does not depend on Y
    np.testing.assert_allclose(again.baseline_error[4], 100 * 0.1 / 1.1, rtol=1e-9)
    np.testing.assert_allclose(np.delete(again.baseline_error, 4, axis=0), 0, atol=1e-9)
    np.testing.assert_allclose(again.group_baseline_error[4], 100 * 0.1 / 1.1, rtol=1e-9)
    stats = again.stats(again.baseline_error)
    np.testing.assert_allclose(stats["max"], 100 * 0.1 / 1.1, rtol=1e-9)
    net = make_network(1).fit(X[again.train], Y2[again.train])
    pred, true = net.predict(X[again.test]), Y2[again.test]
    np.testing.assert_allclose(again.network_error, 100 * np.abs(pred - true) / np.abs(true))
    assert again.thesis_max_error == THESIS_MAX_ERROR_PERCENT == 2.633


def test_too_small_or_bad_inputs_are_refused():
    X, Y = _power_law_data(20)
    with pytest.raises(ValueError, match="held-out part of 4"):
        surrogate_at_scale(X, Y)
    with pytest.raises(ValueError, match="test_fraction"):
        surrogate_at_scale(X, Y, test_fraction=1.0)
    with pytest.raises(ValueError, match=r"expected X \(n, 2\)"):
        surrogate_at_scale(X, Y[:, :3])


@pytest.fixture(scope="module")
def cluster(dask_cluster):
    """The session's Dask cluster (tests/conftest.py)."""
    return dask_cluster


@pytest.fixture(scope="module")
def dataset(tmp_path_factory, cluster):
    """``humanbody population --n 600`` on a real LocalCluster passed by its address, with the
    11/5 protocol repeated 5 times instead of 50 (the rest as the command runs it)."""
    from humanbody.spine import surrogate_scale

    out = tmp_path_factory.mktemp("popreport") / "pop.parquet"
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(surrogate_scale, "DEFAULT_REPEATS", 5)
        address = cluster.scheduler_address
        argv = ["population", "--n", N, "--seed", 4, "--scheduler", address, "--analysis", "spine"]
        result = run_main([*argv, "-o", out])
    return result, out


def _columns(out):
    """The dataset read independently: pyarrow.parquet, hive partitioning."""
    table = pq.read_table(out, partitioning="hive").sort_by("subject")
    return {name: np.asarray(table.column(name).to_pylist()) for name in table.column_names}


@pytest.mark.slow  # a Dask cluster
def test_command_writes_the_report_beside_a_readable_dataset(dataset):
    """The report goes to _report/, and the folder still reads as one Parquet dataset."""
    import pyarrow.dataset as ds

    (status, stdout, err), out = dataset
    assert status == 0, err
    assert f"summary and figures: {out / '_report' / 'report.md'}" in stdout
    lines = err.splitlines()
    assert lines.index("writing the summary report...") < len(lines) - 1, err
    assert lines[-1].startswith("wrote the summary report in "), err
    names = {p.name for p in (out / "_report").iterdir()}
    assert names == {
        "report.md",
        "distributions.png",
        "extremes_vs_height.png",
        "extremes_vs_mass.png",
        "extreme_percentiles.csv",
        "correlations.csv",
        "surrogate_scale.csv",
        "surrogate_scale.png",
    }
    for name in names:
        if name.endswith(".png"):
            assert (out / "_report" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert ds.dataset(out, format="parquet", partitioning="hive").count_rows() == N


@pytest.mark.slow  # a Dask cluster
def test_percentiles_and_correlations_equal_numpys_on_the_dataset(dataset):
    from humanbody.person.sampling import sample_population
    from humanbody.reports.population import read_dataset
    from humanbody.spine.population import EXTREME_COLUMNS

    _, out = dataset
    cols = _columns(out)
    got = read_dataset(out)
    np.testing.assert_array_equal(got["subject"], np.arange(N))
    np.testing.assert_array_equal(got["sex"], sample_population(N, seed=4).sex)
    np.testing.assert_array_equal(got["F2_max"], cols["F2_max"])
    rows = _read(out / "_report" / "extreme_percentiles.csv")
    assert len(rows) == len(EXTREME_COLUMNS) * 3
    for row in rows:
        x = cols[row["quantity"]]
        if row["sex"] != "all":
            x = x[cols["sex"] == row["sex"]]
        assert int(row["n"]) == len(x)
        expect = [x.min(), *np.percentile(x, (1, 5, 50, 95, 99)), x.max()]
        got_row = [float(row[k]) for k in ("min", "p1", "p5", "p50", "p95", "p99", "max")]
        np.testing.assert_allclose(got_row, expect, rtol=1e-12)
    for row in _read(out / "_report" / "correlations.csv"):
        x = cols[row["quantity"]]
        r_h = np.corrcoef(x, cols["height_m"])[0, 1]
        r_m = np.corrcoef(x, cols["mass_kg"])[0, 1]
        np.testing.assert_allclose([float(row["r_height"]), float(row["r_mass"])], [r_h, r_m])
    report = (out / "_report" / "report.md").read_text()
    med = np.percentile(cols["F1_min"], 50)
    assert f"| F1_min | {cols['F1_min'].min():.4g} |" in report and f"{med:.4g}" in report


@pytest.mark.slow  # a Dask cluster
def test_surrogate_section_compares_with_the_thesis(dataset):
    """The held-out maxima in the report are those of surrogate_scale.csv, which are those of
    the surrogate trained here on the same subjects; 2.633 % beside."""
    _, out = dataset
    rows = _read(out / "_report" / "surrogate_scale.csv")
    assert [r["target"] for r in rows if r["model"] == "network"] == list(TARGETS)
    assert {r["model"] for r in rows} == {"network", "power_law", "power_law_per_sex"}
    worst = max(float(r["max_percent"]) for r in rows if r["model"] == "network")
    report = (out / "_report" / "report.md").read_text()
    assert "## Surrogate at scale (chapter 2.6)" in report
    assert "Thesis: 2.633 % maximum on 5 test subjects" in report
    assert f"maximum over {round(0.2 * N)} held-out subjects is {worst:.3f} %" in report
    assert "on 5 draws of 16 subjects" in report
    for r in rows:
        assert float(r["median_percent"]) <= float(r["p99_percent"]) <= float(r["max_percent"])
    # the command trained it in a spawned process: the same numbers as in this one
    from humanbody.reports.population import read_dataset
    from humanbody.workflows.spine import columns_surrogate

    here = columns_surrogate(read_dataset(out), seed=0, repeats=5)
    for model, err in (("network", here.network_error), ("power_law", here.baseline_error)):
        got = [float(r["max_percent"]) for r in rows if r["model"] == model]
        assert got == here.stats(err)["max"].tolist(), model


@pytest.mark.slow  # a Dask cluster
def test_figures_show_every_subject(dataset, monkeypatch):
    """Histograms count every subject of each sex; the extremes' scatters draw every subject up
    to SCATTER_SAMPLE, above it a seeded random sample the caption states; the binned medians
    and r use every subject; every axis is named through style.LABELS."""
    from humanbody.reports import population as pr
    from humanbody.reports import style

    _, out = dataset
    cols = pr.read_dataset(out)
    counts = {s: int(np.sum(cols["sex"] == s)) for s in ("female", "male")}
    fig = pr.distribution_figure(pr.scan_columns(cols))
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend == [f"{s} (n = {n})" for s, n in counts.items()]
    assert style.caption_of(fig).startswith(f"Every one of the {N} subjects counted")
    assert [ax.get_xlabel() for ax in fig.axes] == [style.label("height"), style.label("mass")]
    fig = pr.extremes_figure(cols, "mass_kg")
    assert f"all {N} subjects drawn" in style.caption_of(fig)
    assert len(fig.axes) == len(pr.EXTREME_COLUMNS)
    by_label = {ax.get_ylabel(): ax for ax in fig.axes}
    for name in pr.EXTREME_COLUMNS:
        ax = by_label[style.label(name)]
        bottom = name.startswith("tau") and name.endswith("_max")  # the last row's
        assert ax.get_xlabel() == ("body mass [kg]" if bottom else "")
        assert sum(len(c.get_offsets()) for c in ax.collections) == N
        r = np.corrcoef(cols["mass_kg"], cols[name])[0, 1]
        assert ax.get_title() == f"r = {r:.3f}"
        female = cols["sex"] == "female"
        medians = pr.binned_medians(cols["mass_kg"][female], cols[name][female])
        np.testing.assert_array_equal(ax.lines[0].get_xydata(), np.column_stack(medians))
    monkeypatch.setattr(pr, "SCATTER_SAMPLE", 100)
    fig = pr.extremes_figure(cols, "height_m")
    caption = style.caption_of(fig)
    assert f"100 of the {N} subjects drawn, a random sample" in caption
    assert f"seed {pr.SCATTER_SEED}" in caption
    for ax in fig.axes:
        assert sum(len(c.get_offsets()) for c in ax.collections) == 100
        assert "_" not in ax.get_ylabel() + ax.get_xlabel()
    sample = pr.scatter_sample(N, 100)
    np.testing.assert_array_equal(sample, pr.scatter_sample(N, 100))  # seeded
    assert len(set(sample.tolist())) == 100


@pytest.mark.slow  # a Dask cluster
def test_above_the_report_sample_the_statistics_stay_exact_and_the_rest_is_sampled(
    dataset, tmp_path, monkeypatch
):
    """With REPORT_SAMPLE below the dataset's size: the percentiles, correlations, counts and
    histograms are still numpy's over every subject (read independently with pyarrow.parquet);
    the binned medians, scatters and the surrogate come from a seeded sample of subjects, drawn
    by row and read with all their columns, whose size the captions and report state."""
    from humanbody.reports import population as pr
    from humanbody.reports import style
    from humanbody.workflows.spine import columns_surrogate

    undraw_figures(monkeypatch, modules=("population",))
    _, out = dataset
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    shutil.rmtree(copy / "_report")
    monkeypatch.setattr(pr, "REPORT_SAMPLE", 550)
    cols = _columns(out)
    sample, n = pr.read_sample(copy)
    assert n == N and len(sample["subject"]) == 550 and len(set(sample["subject"])) == 550
    np.testing.assert_array_equal(sample["subject"], np.sort(sample["subject"]))
    for name in ("sex", "height_m", "F3_max"):  # each sampled row is that subject's
        np.testing.assert_array_equal(sample[name], cols[name][sample["subject"]])
    again, _ = pr.read_sample(copy)
    np.testing.assert_array_equal(again["subject"], sample["subject"])  # seeded
    everyone = pr.everyone_statistics(copy)
    assert everyone.n == N
    assert {s: g.n for s, g in everyone.groups.items()} == {
        "all": N, **{s: int(np.sum(cols["sex"] == s)) for s in ("female", "male")}
    }
    for row in pr.percentile_rows(everyone):
        x = cols[row[0]] if row[2] == "all" else cols[row[0]][cols["sex"] == row[2]]
        expect = [x.min(), *np.percentile(x, pr.PERCENTILES), x.max()]
        np.testing.assert_array_max_ulp(np.array(row[4:]), np.array(expect), maxulp=1)
        assert row[3] == len(x)
    for name, (r_h, r_m) in pr.scan_correlations(everyone).items():
        np.testing.assert_allclose(r_h, np.corrcoef(cols[name], cols["height_m"])[0, 1])
        np.testing.assert_allclose(r_m, np.corrcoef(cols[name], cols["mass_kg"])[0, 1])
    files = pr.write_population_report(copy, repeats=2, parallel=False)
    text = files[-1].read_text()
    here = columns_surrogate(sample, seed=0, repeats=2)  # on the sample, as the report says
    rows = [r for r in _read(copy / "_report" / "surrogate_scale.csv") if r["model"] == "network"]
    assert [float(r["max_percent"]) for r in rows] == here.stats(here.network_error)["max"].tolist()
    assert "lines: the median of each sex in 12 bins" in text
    assert "over a random sample of 550 subjects (the points are its first 550)" in text
    assert f"Trained and tested on a random sample of 550 of the {N} subjects" in text
    assert f"tested on {round(0.2 * 550)} held out" in text
    fig = pr.extremes_figure(sample, "height_m", n=N, r=pr.scan_correlations(everyone))
    ax = next(a for a in fig.axes if a.get_ylabel() == style.label("F2_min"))
    assert ax.get_title() == f"r = {np.corrcoef(cols['height_m'], cols['F2_min'])[0, 1]:.3f}"
    female = sample["sex"] == "female"
    medians = pr.binned_medians(sample["height_m"][female], sample["F2_min"][female])
    np.testing.assert_array_equal(ax.lines[0].get_xydata(), np.column_stack(medians))
    assert f"of the {N} subjects drawn" in style.caption_of(fig)


@pytest.mark.slow  # a Dask cluster
def test_a_surrogate_process_that_fails_is_replaced_by_one_here(dataset, tmp_path, monkeypatch):
    """The surrogate's own process failing (here: its module missing) leaves the report
    complete, the surrogate trained in this process instead (the numbers of one trained
    here), and no temporary input behind."""
    import tempfile

    from humanbody.reports import _surrogate_aside as aside
    from humanbody.reports import population as pr
    from humanbody.workflows.spine import columns_surrogate

    undraw_figures(monkeypatch, modules=("population",))
    monkeypatch.setattr(aside, "ASIDE_MODULE", "humanbody.reports._no_such_module")
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    _, out = dataset
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    shutil.rmtree(copy / "_report")
    pr.write_population_report(copy, repeats=2)
    here = columns_surrogate(pr.read_dataset(copy), seed=0, repeats=2)
    rows = [r for r in _read(copy / "_report" / "surrogate_scale.csv") if r["model"] == "network"]
    assert [float(r["max_percent"]) for r in rows] == here.stats(here.network_error)["max"].tolist()
    assert list((tmp_path / "tmp").iterdir()) == []


@pytest.mark.slow  # a Dask cluster
def test_small_dataset_says_the_surrogate_is_skipped(dataset, tmp_path, monkeypatch):
    """Below SURROGATE_MIN_N the report says the surrogate is skipped (the figures written
    undrawn, tests/_figures.py: the command's run above draws them)."""
    from humanbody.reports import population as pr

    undraw_figures(monkeypatch, modules=("population",))

    _, out = dataset
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    shutil.rmtree(copy / "_report")
    monkeypatch.setattr(pr, "SURROGATE_MIN_N", N + 1)
    files = pr.write_population_report(copy)
    assert files[-1] == copy / "_report" / "report.md"
    assert not (copy / "_report" / "surrogate_scale.csv").exists()
    text = files[-1].read_text()
    assert f"Skipped: {N} subjects, fewer than the {N + 1}" in text
    assert f"{N} subjects in this dataset of {N} asked" in text  # from _summary.json


@pytest.mark.slow  # a Dask cluster
def test_a_report_that_fails_leaves_no_dataset(tmp_path, monkeypatch, cluster):
    """The report is written inside the dataset before it is moved into place: a full disk while
    writing it leaves no output folder (and no temporary one), one error line after the stage
    lines, exit 1."""
    import errno

    from humanbody.reports import population as population_report

    def full(out, run=None, **kw):
        raise OSError(errno.ENOSPC, "No space left on device", str(out / "_report" / "report.md"))

    monkeypatch.setattr(population_report, "write_population_report", full)
    out = tmp_path / "pop.parquet"
    address = cluster.scheduler_address
    status, _, err = run_main(["population", "--n", 50, "--scheduler", address, "-o", out])
    assert status == 1 and "No space left on device" in err and "Traceback" not in err
    *stages, error = err.strip().splitlines()
    assert stages[-1] == "writing the summary report..." and "No space left" in error, err
    assert not out.exists() and list(tmp_path.iterdir()) == []


@pytest.mark.slow  # a Dask cluster
def test_no_report_writes_the_dataset_and_summary_only(tmp_path, cluster):
    out = tmp_path / "pop.parquet"
    address = cluster.scheduler_address
    status, stdout, err = run_main(
        ["population", "--n", 40, "--scheduler", address, "--no-report", "-o", out]
    )
    assert status == 0, err
    assert "summary and figures" not in stdout
    assert not (out / "_report").exists() and (out / "_summary.json").is_file()
    assert pq.read_table(out, partitioning="hive").num_rows == 40
