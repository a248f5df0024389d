"""Population sampler and the ``population`` command on a real Dask cluster."""

from __future__ import annotations

import json
import threading
import time
import tomllib
from importlib import resources

import numpy as np
import pytest

from humanbody.exceptions import PopulationTableError
from humanbody.model.builders import build_spine
from humanbody.person.sampling import (
    load_population,
    parse_population_table,
    read_population_table,
    sample_population,
)
from humanbody.person.subject import Sex, Subject
from humanbody.spine.analysis import analyse_spine, spine_motion
from humanbody.spine.population import EXTREME_COLUMNS, analyse_chunk
from tests._cli import assert_bad_input, run_main

distributed = pytest.importorskip("dask.distributed")
pq = pytest.importorskip("pyarrow.parquet")

GOOD = (
    "sex,share,height_mean_m,height_sd_m,mass_mean_kg,mass_sd_kg,height_mass_r\n"
    "female,0.5,1.62,0.06,62.0,10.0,0.4\n"
    "male,0.5,1.76,0.07,78.0,12.0,0.5\n"
)


@pytest.fixture(scope="module")
def cluster(dask_cluster):
    """The session's Dask cluster (tests/conftest.py)."""
    return dask_cluster


def test_sampler_is_seeded_and_matches_the_table():
    """Same seed, same subjects; 200,000 draws have the table's means, SDs, r and shares."""
    a, b = sample_population(1000, seed=7), sample_population(1000, seed=7)
    assert np.array_equal(a.height, b.height) and np.array_equal(a.sex, b.sex)
    assert not np.array_equal(a.height, sample_population(1000, seed=8).height)
    table = parse_population_table(GOOD, "good.csv")
    p = sample_population(200_000, seed=1, table=table)
    for sex, d in table.rows.items():
        w = p.sex == str(sex)
        n = w.sum()
        assert n / len(p) == pytest.approx(d.share, abs=4 * np.sqrt(0.25 / len(p)))
        # Standard errors: SD / sqrt(n) for the mean; ~SD / sqrt(2n) for the SD (4 SE each);
        # truncation at 4 SD shrinks the SD by 0.1 %.
        assert p.height[w].mean() == pytest.approx(d.height_mean, abs=4 * d.height_sd / n**0.5)
        assert p.mass[w].mean() == pytest.approx(d.mass_mean, abs=4 * d.mass_sd / n**0.5)
        assert p.height[w].std() == pytest.approx(d.height_sd, rel=0.01)
        assert p.mass[w].std() == pytest.approx(d.mass_sd, rel=0.01)
        assert np.corrcoef(p.height[w], p.mass[w])[0, 1] == pytest.approx(d.r, abs=0.01)


def test_packaged_survey_loads_with_its_citation():
    table = load_population()
    assert "Gordon" in table.citation
    assert set(table.rows) == {Sex.FEMALE, Sex.MALE}
    only = sample_population(500, sex="female", seed=0)
    assert set(only.sex) == {"female"}


def test_packaged_shares_are_the_survey_counts():
    """ANSUR II's shares are its subject counts (sidecar [sample]) over their sum, to 1e-4."""
    base = resources.files("humanbody").joinpath("data/population")
    meta = tomllib.loads(base.joinpath("ansur2_2012.toml").read_text(encoding="utf-8"))
    counts = {Sex(s): n for s, n in meta["sample"].items()}
    assert f"{counts[Sex.MALE]:,} men and {counts[Sex.FEMALE]:,} women" in meta["population"]
    table = load_population()
    for sex, n in counts.items():
        assert table.rows[sex].share == pytest.approx(n / sum(counts.values()), abs=0.5e-4)


@pytest.mark.parametrize(
    ("row", "words"),
    [
        ("female,0.5,1.62,-0.06,62.0,10.0,0.4", "height_sd_m"),
        ("female,0.5,1.62,0.06,62.0,10.0,1.5", "height_mass_r"),
        ("female,1.5,1.62,0.06,62.0,10.0,0.4", "share"),
        ("female,0.5,1.62,0.06,sixty,10.0,0.4", "mass_mean_kg"),
    ],
)
def test_bad_distribution_tables_are_refused(tmp_path, row, words):
    """A negative SD, |r| > 1, ... : one line naming the field, exit 2, no output."""
    header = GOOD.splitlines()[0]
    with pytest.raises(PopulationTableError, match=words):
        parse_population_table(f"{header}\n{row}\n", "t.csv")
    path = tmp_path / "t.csv"
    path.write_text(f"{header}\n{row}\n")
    out = tmp_path / "out.parquet"
    assert_bad_input(
        run_main(["population", "--n", "10", "--distribution", path, "-o", out]), words
    )
    assert not out.exists()


@pytest.mark.parametrize(
    ("n", "words"), [("0", "--n 0"), ("-5", "--n -5"), ("10000000000000000", "GB free")]
)
def test_bad_n_is_refused(tmp_path, n, words):
    out = tmp_path / "out.parquet"
    assert_bad_input(run_main(["population", "--n", n, "-o", out]), words)
    assert not out.exists()


def test_unreachable_scheduler_is_one_line_within_seconds(tmp_path):
    out = tmp_path / "out.parquet"
    start = time.perf_counter()
    result = run_main(["population", "--n", "10", "--scheduler", "tcp://127.0.0.1:9", "-o", out])
    assert time.perf_counter() - start < 10.0
    assert_bad_input(result, "--scheduler tcp://127.0.0.1:9")
    assert not out.exists()


@pytest.mark.slow  # a Dask cluster
def test_population_on_a_cluster_by_its_address(cluster, tmp_path, undrawn_figures):
    """The command on a running scheduler: every subject once, the sampler's statures, and
    each subject's extremes equal the one-subject pipeline (``analyse_spine``). The report's
    figures are written undrawn (tests/_figures.py): tests/reports/test_population_report.py
    draws them."""
    out = tmp_path / "pop.parquet"
    status, stdout, err = run_main(
        [
            "population",
            "--n",
            "250",
            "--seed",
            "3",
            "--chunk",
            "100",
            "--scheduler",
            cluster.scheduler_address,
            "-o",
            out,
        ]
    )
    assert status == 0, err
    assert "250 of 250 subjects" in stdout
    raw = pq.read_table(out, partitioning="hive")
    order = np.argsort(raw["subject"].to_numpy())
    col = {name: np.asarray(raw[name].to_pylist())[order] for name in raw.column_names}
    assert list(col["subject"]) == list(range(250))
    expected = sample_population(250, seed=3)
    np.testing.assert_array_equal(col["height_m"], expected.height)
    np.testing.assert_array_equal(col["sex"].astype(str), expected.sex)
    motion = spine_motion()
    for k in (0, 137, 249):
        s = Subject(expected.height[k], expected.mass[k], Sex(expected.sex[k]), name=f"s{k}")
        res = analyse_spine(build_spine(s), motion)
        for i in range(3):
            for e, f in (("max", np.max), ("min", np.min)):
                got = col[f"F{i + 1}_{e}"][k]
                assert got == pytest.approx(f(res.forces[:, i]), rel=1e-9, abs=1e-9)
                got = col[f"tau{i + 1}_{e}"][k]
                assert got == pytest.approx(f(res.tau[:, i]), rel=1e-9, abs=1e-9)
    summary = json.loads((out / "_summary.json").read_text())
    assert summary["subjects_written"] == 250 and summary["failed_chunks"] == []
    assert summary["percentiles"]["tau1_min"]["p50"] == pytest.approx(
        np.percentile(col["tau1_min"], 50)
    )


_ATTEMPTS: dict[int, int] = {}
_LOCK = threading.Lock()


def flaky_chunk(ids, sex, height, mass):
    """Fails on the first attempt of the chunk that starts at subject 100."""
    with _LOCK:
        _ATTEMPTS[int(ids[0])] = _ATTEMPTS.get(int(ids[0]), 0) + 1
        first = _ATTEMPTS[int(ids[0])] == 1
    if int(ids[0]) == 100 and first:
        raise RuntimeError("worker lost its model pool")
    return analyse_chunk(ids, sex, height, mass, duration=0.1)


def broken_chunk(ids, sex, height, mass):
    """Always fails for the chunk that starts at subject 100."""
    if int(ids[0]) == 100:
        raise RuntimeError("bad chunk")
    return analyse_chunk(ids, sex, height, mass, duration=0.1)


@pytest.mark.slow  # a Dask cluster
def test_failed_chunk_is_retried(cluster, tmp_path):
    from humanbody.workflows.population import run_population

    _ATTEMPTS.clear()
    run = run_population(
        sample_population(300, seed=1),
        tmp_path / "p.parquet",
        scheduler=cluster.scheduler_address,
        chunk=100,
        task=flaky_chunk,
    )
    assert _ATTEMPTS[100] == 2
    assert run.written == 300 and run.failed == ()
    assert run.retried == ((100, 199, "it raised 1 time(s), re-run"),)


@pytest.mark.slow  # a Dask cluster
def test_chunk_failing_every_retry_is_reported(cluster, tmp_path):
    from humanbody.workflows.population import run_population

    out = tmp_path / "p.parquet"
    run = run_population(
        sample_population(300, seed=1),
        out,
        scheduler=cluster.scheduler_address,
        chunk=100,
        task=broken_chunk,
    )
    assert run.written == 200
    assert run.failed == ((100, 199, "RuntimeError: bad chunk"),)
    summary = json.loads((out / "_summary.json").read_text())
    assert summary["failed_chunks"] == [
        {"first_subject": 100, "last_subject": 199, "reason": "RuntimeError: bad chunk"}
    ]
    assert pq.read_table(out, partitioning="hive").num_rows == 200


@pytest.mark.slow  # a Dask cluster of its own
def test_worker_killed_mid_chunk_is_rescheduled_and_reported(tmp_path):
    """A worker process dies (``os._exit``) while running one chunk: every subject is written.

    Real worker processes (``processes=True``); the chunk that starts at subject 100 kills the
    process running it on its first attempt only (a marker file, created atomically, makes
    exactly one process die). Dask reschedules the chunk on a live worker; the run says so.
    """
    import os

    from humanbody.workflows.population import run_population

    marker = str(tmp_path / "died")

    def dying_chunk(ids, sex, height, mass):  # nested: pickled by value to the workers
        if int(ids[0]) == 100:
            try:
                os.close(os.open(marker, os.O_CREAT | os.O_EXCL | os.O_WRONLY))
            except FileExistsError:
                pass
            else:
                os._exit(1)
        return analyse_chunk(ids, sex, height, mass, duration=0.1)

    population = sample_population(300, seed=2)
    out = tmp_path / "p.parquet"
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        protocol="tcp",
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
    ) as c:
        run = run_population(
            population, out, scheduler=c.scheduler_address, chunk=100, task=dying_chunk
        )
    assert os.path.exists(marker)  # a worker did die
    assert run.failed == ()
    assert run.written == 300
    assert run.retried == ((100, 199, "1 worker(s) holding it died, re-run"),)
    table = pq.read_table(out, partitioning="hive")
    assert sorted(table.column("subject").to_pylist()) == list(range(300))
    summary = json.loads((out / "_summary.json").read_text())
    assert summary["subjects_written"] == 300 and summary["failed_chunks"] == []
    assert summary["retried_chunks"] == [
        {"first_subject": 100, "last_subject": 199, "reason": "1 worker(s) holding it died, re-run"}
    ]
    # the rescheduled chunk's numbers are the same as an undisturbed computation of it
    direct = analyse_chunk(
        population.ids[100:200],
        population.sex[100:200],
        population.height[100:200],
        population.mass[100:200],
        duration=0.1,
    )
    subject = np.asarray(table.column("subject").to_pylist())
    order = np.argsort(subject)
    rows = order[100:200]  # subjects 100..199 after sorting by subject
    assert (subject[rows] == direct["subject"]).all()
    for name in EXTREME_COLUMNS:
        got = np.asarray(table.column(name).to_pylist())[rows]
        np.testing.assert_allclose(got, direct[name], rtol=1e-12)


def test_plan_draws_any_range_as_the_whole():
    """A worker drawing subjects a..b-1 alone gets the subjects of the whole population."""
    from humanbody.person.sampling import SAMPLE_BLOCK, population_plan

    plan = population_plan(3 * SAMPLE_BLOCK + 17, seed=11)
    whole = sample_population(3 * SAMPLE_BLOCK + 17, seed=11)
    for a, b in ((0, 1), (SAMPLE_BLOCK - 3, SAMPLE_BLOCK + 5), (1234, 2999), (3000, 3017)):
        part = plan.draw(a, b)
        np.testing.assert_array_equal(part.ids, np.arange(a, b))
        np.testing.assert_array_equal(part.height, whole.height[a:b])
        np.testing.assert_array_equal(part.mass, whole.mass[a:b])
        np.testing.assert_array_equal(part.sex, whole.sex[a:b])


def _dataset(out):
    raw = pq.read_table(out, partitioning="hive")
    order = np.argsort(raw["subject"].to_numpy())
    return {name: np.asarray(raw[name].to_pylist())[order] for name in raw.column_names}


@pytest.mark.slow  # a Dask cluster
def test_same_seed_same_dataset_whatever_the_workers(cluster, tmp_path):
    """A plan drawn on 2 workers, on 1 worker, and the same subjects sent from the driver (a
    ``Population``): the same rows, bit for bit, and the same summary statistics; the summary
    records the chunks' cross-checks against Pinocchio."""
    from humanbody.person.sampling import population_plan
    from humanbody.workflows.population import run_population

    plan = population_plan(1500, seed=5)
    runs = {}
    runs["2 workers"] = run_population(
        plan, tmp_path / "a", scheduler=cluster.scheduler_address, chunk=400
    )
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address="127.0.0.1:0"
    ) as one:
        runs["1 worker"] = run_population(
            plan, tmp_path / "b", scheduler=one.scheduler_address, chunk=400
        )
    runs["driver"] = run_population(
        sample_population(1500, seed=5),
        tmp_path / "c",
        scheduler=cluster.scheduler_address,
        chunk=400,
    )
    assert runs["2 workers"].workers == 2 and runs["1 worker"].workers == 1
    ref = _dataset(tmp_path / "a")
    assert ref["subject"].tolist() == list(range(1500))
    for folder in ("b", "c"):
        got = _dataset(tmp_path / folder)
        for name, col in ref.items():
            np.testing.assert_array_equal(got[name], col, err_msg=f"{folder} {name}")
    summaries = [json.loads((tmp_path / f / "_summary.json").read_text()) for f in "abc"]
    for key in ("percentiles", "correlation_height", "correlation_mass", "seed", "table"):
        assert summaries[0][key] == summaries[1][key] == summaries[2][key]
    assert summaries[0]["percentiles"]["F1_max"]["p95"] == pytest.approx(
        np.percentile(ref["F1_max"], 95), rel=1e-15
    )
    check = summaries[0]["cross_check"]
    assert check["subjects"] >= 4 * 4  # 4 chunks, at least their 4 spread subjects each
    assert 0 <= check["max_relative_difference"] < check["tolerance"] == 1e-9


def test_local_cluster_listens_on_this_machine_only():
    """The embedded cluster's scheduler and dashboard bind the loopback interface."""
    from humanbody.workflows.population import connect

    client, cluster = connect("local", 1)
    try:
        assert cluster.scheduler.address.startswith("tcp://127.0.0.1:")
        hosts = {s.getsockname()[0] for s in cluster.scheduler.http_server._sockets.values()}
        assert hosts == {"127.0.0.1"}
    finally:
        client.close()
        cluster.close()


def _someone_elses_chunk(*args, **kwargs):
    """A chunk of another client's job: one subject, id -1."""
    from humanbody.spine.population import COLUMNS

    return {c: np.array(["male"] if c == "sex" else [-1.0]) for c in COLUMNS} | {
        "subject": np.array([-1]),
        "cross_checked": np.array([], dtype=np.int64),
        "cross_check_max": np.array([0.0]),
    }


@pytest.mark.slow  # a Dask cluster
def test_a_run_keeps_its_own_chunks_beside_another_clients(cluster, tmp_path):
    """Another client on the same scheduler holds a finished task under the key the first chunk
    of a run had before task keys carried a run id: the run still writes its own subjects (Dask
    hands a client that submits an existing key the existing task)."""
    from humanbody.person.sampling import population_plan
    from humanbody.workflows.population import run_population

    with distributed.Client(cluster.scheduler_address, set_as_default=False) as other:
        held = other.submit(_someone_elses_chunk, key="humanbody-population-0-0", pure=False)
        held.result()
        plan = population_plan(300, seed=11)
        run_population(plan, tmp_path / "pop", scheduler=cluster.scheduler_address, chunk=100)
        got = _dataset(tmp_path / "pop")
        assert got["subject"].tolist() == list(range(300))
        np.testing.assert_array_equal(got["height_m"], plan.draw().height)
        del held


STAGES = (
    r"connected to scheduler tcp://127\.0\.0\.1:\d+ \(2 workers\)",
    r"analysing 30 subjects in 3 chunks\.\.\.",
    r"analysed 30 of 30 subjects in \d+\.\d s",
    r"writing the summary report\.\.\.",
    r"wrote the summary report in \d+\.\d s",
)


def _population_main(capsys, argv):
    """``humanbody population ARGV`` in this process: (status, stdout lines, stderr lines)."""
    from humanbody.cli import main

    status = main([str(a) for a in ["population", *argv]])
    out, err = capsys.readouterr()
    return status, out.splitlines(), err.splitlines()


@pytest.mark.slow  # a Dask cluster
def test_population_states_each_stage_on_stderr(cluster, tmp_path, capsys, monkeypatch):
    """One stderr line a stage, in order, off a terminal too (no bar there); stdout holds only
    the result lines. The report itself is stubbed: its stage lines are the CLI's."""
    import re

    from humanbody.reports import population as population_report

    monkeypatch.setattr(population_report, "write_population_report", lambda folder, **_: [])
    out = tmp_path / "pop.parquet"
    argv = ["--n", 30, "--chunk", 10, "--scheduler", cluster.scheduler_address, "-o", out]
    status, stdout, err = _population_main(capsys, argv)
    assert status == 0, err
    assert len(err) == len(STAGES), err
    for line, pattern in zip(err, STAGES, strict=True):
        assert re.fullmatch(pattern, line), (line, pattern)
    assert len(stdout) == 2, stdout
    assert re.fullmatch(
        rf"30 of 30 subjects analysed on 2 Dask worker\(s\) in \S+ s \(\S+ subjects/s\); "
        rf"wrote {re.escape(str(out))}",
        stdout[0],
    )
    assert stdout[1] == f"summary and figures: {out / '_report' / 'report.md'}"


@pytest.mark.slow  # a Dask cluster
def test_the_surrogates_process_starts_before_the_run_when_the_report_will_train_it(
    cluster, tmp_path, capsys, monkeypatch
):
    """From ``POPULATION_SURROGATE_MIN_N`` subjects the command starts the surrogate's
    process before the run (it imports scikit-learn while the workers compute), hands it to
    the report and stops it afterwards; below, or with ``--no-report``, it starts none."""
    from humanbody import constants
    from humanbody.reports import _surrogate_aside
    from humanbody.reports import population as population_report
    from humanbody.workflows import population as workflow

    events: list = []

    class Recorded(_surrogate_aside.Aside):
        def __init__(self):
            events.append("aside")
            super().__init__()

    def report(folder, aside=None, **_):
        events.append(("report", aside))
        return []

    real_run = workflow.run_population

    def run(*args, **kwargs):
        events.append("run")
        return real_run(*args, **kwargs)

    monkeypatch.setattr(_surrogate_aside, "Aside", Recorded)
    monkeypatch.setattr(population_report, "write_population_report", report)
    monkeypatch.setattr(workflow, "run_population", run)
    base = ["--chunk", 10, "--scheduler", cluster.scheduler_address]
    assert _population_main(capsys, ["--n", 30, *base, "-o", tmp_path / "a"])[0] == 0
    assert events == ["run", ("report", None)]  # 30 < 500: no process
    events.clear()
    monkeypatch.setattr(constants, "POPULATION_SURROGATE_MIN_N", 30)
    assert _population_main(capsys, ["--n", 30, *base, "-o", tmp_path / "b"])[0] == 0
    assert events[:2] == ["aside", "run"]
    ((_, handed),) = events[2:]
    assert isinstance(handed, Recorded) and handed._proc.poll() is not None  # stopped
    events.clear()
    argv = ["--n", 30, *base, "--no-report", "-o", tmp_path / "c"]
    assert _population_main(capsys, argv)[0] == 0
    assert events == ["run"]


@pytest.mark.slow  # a Dask cluster
def test_population_shows_a_bar_on_a_terminal_only(cluster, tmp_path, capsys, monkeypatch):
    """On a terminal the chunks' progress is a tqdm bar on stderr, cleared when done; the
    stage lines are the same, and stdout is not touched."""
    from humanbody.cli import _output

    monkeypatch.setattr(_output, "tty", lambda: True)
    out = tmp_path / "pop.parquet"
    argv = ["--n", 20, "--chunk", 10, "--scheduler", cluster.scheduler_address, "--no-report"]
    status, stdout, err = _population_main(capsys, [*argv, "-o", out])
    assert status == 0, err
    bar = [line for line in err if line.startswith("analysing:")]  # splitlines cuts at \r
    assert bar and "/20 [" in bar[0] and "subject/s" in bar[0], err
    stages = [line for line in err if line.startswith(("connected ", "analysing ", "analysed "))]
    assert [line.split(" ")[0] for line in stages] == ["connected", "analysing", "analysed"], err
    assert len(stdout) == 1 and stdout[0].startswith("20 of 20 subjects analysed"), stdout


@pytest.mark.slow  # a Dask cluster
def test_overwrite_keeps_a_distribution_table_inside_the_output(cluster, tmp_path):
    """--overwrite replaces a folder population wrote, but not when it holds the --distribution
    table the run reads: refused in one line, the table kept."""
    out = tmp_path / "pop.parquet"
    address = cluster.scheduler_address
    argv = ["population", "--n", 20, "--scheduler", address, "--no-report", "-o", out]
    status, _, err = run_main(argv)
    assert status == 0, err
    table = out / "mine.csv"
    table.write_text(GOOD)
    result = run_main([*argv, "--distribution", table, "--overwrite"])
    assert_bad_input(result, str(table.name))
    assert table.read_text() == GOOD


@pytest.mark.parametrize(
    ("row", "words"),
    [
        ("female,0.5,1.62,0.06,62.0,10.0,1", "row 2 height_mass_r: 1: expected a correlation in"),
        ("female,0.5,1.62,1e-300,62.0,10.0,0.4", "row 2 height_sd_m: 1e-300: expected an SD in"),
        ("female,0.5,1.62,0.06,62.0,1e200,0.4", "row 2 mass_sd_kg: 1e+200: expected an SD in"),
        # only very tall / very heavy people: no draw within the bounds (it looped for ever)
        ("female,1.0,3.5,0.01,62.0,10.0,0.4", "stature 3.5 +- 0.04 m"),
        ("female,1.0,1.62,0.06,400,5,0.4", "these bounds exclude every draw"),
    ],
)
def test_distributions_that_cannot_be_sampled_are_refused(tmp_path, row, words):
    """A correlation of 1, a tiny or huge SD (LinAlgError, OverflowError on the workers), or
    bounds that admit no subject: refused before any work, naming the field or the bounds."""
    path = tmp_path / "t.csv"
    path.write_text(f"{GOOD.splitlines()[0]}\n{row}\n")
    out = tmp_path / "out.parquet"
    argv = ["population", "--n", "10", "--sex", "female", "--distribution", path, "-o", out]
    assert_bad_input(run_main(argv), words)
    assert not out.exists()


def test_rejection_sampling_gives_up_naming_the_bounds(monkeypatch):
    """Past MAX_DRAW_FACTOR draws a subject, the draw stops (it never ended) naming the bounds."""
    from humanbody.person import sampling as population

    table = parse_population_table(GOOD, "good.csv")
    monkeypatch.setattr(population, "MAX_DRAW_FACTOR", 1)
    monkeypatch.setattr(population, "TRUNCATE_SD", 0.01)  # accepts about 1e-4 of the draws
    with pytest.raises(PopulationTableError, match=r"of 100 subjects after .* within 0.01 SD"):
        population._draw(np.random.default_rng(0), table.rows[Sex.MALE], 100)


def test_population_seed_out_of_range_is_refused(tmp_path):
    out = tmp_path / "out.parquet"
    assert_bad_input(
        run_main(["population", "--n", "10", "--seed", "-1", "-o", out]),
        "--seed -1: expected an integer in [0, 4294967295]",
    )
    with pytest.raises(PopulationTableError, match="seed"):
        sample_population(10, seed=-1)
    assert not out.exists()


@pytest.mark.slow  # a Dask cluster
def test_distribution_with_bom_and_crlf_is_read(cluster, tmp_path):
    """A UTF-8 byte-order mark and CRLF line ends (Excel's CSV): read as without them (it was
    refused, 'columns: missing sex')."""
    path = tmp_path / "bom.csv"
    path.write_bytes(b"\xef\xbb\xbf" + GOOD.replace("\n", "\r\n").encode())
    read = read_population_table(path)
    assert read.rows == parse_population_table(GOOD, "good.csv").rows
    out = tmp_path / "out.parquet"
    argv = ["population", "--n", "20", "--distribution", path, "--no-report"]
    status, _, err = run_main([*argv, "--scheduler", cluster.scheduler_address, "-o", out])
    assert status == 0, err
    assert json.loads((out / "_summary.json").read_text())["subjects_written"] == 20
    assert read.key == str(path)


def _loopback_server(handler):
    import socketserver

    server = socketserver.ThreadingTCPServer(("127.0.0.1", 0), handler)
    server.daemon_threads = True
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server, f"tcp://127.0.0.1:{server.server_address[1]}"


def test_an_address_that_is_not_a_dask_scheduler_is_refused_in_seconds(tmp_path, monkeypatch):
    """An HTTP server on loopback (Dask's client read its reply as a 3 EiB frame, or waited
    300 s), and one that speaks first with other bytes: one line naming the address."""
    import http.server

    from humanbody.workflows import population as rp

    monkeypatch.setattr(rp, "CONNECT_TIMEOUT_S", 0.5)

    class Banner(http.server.BaseHTTPRequestHandler):
        def handle(self):
            self.wfile.write(b"SSH-2.0-OpenSSH_9.6\r\n")

    for handler, words in (
        (http.server.SimpleHTTPRequestHandler, "no Dask handshake within 0.5 s"),
        (Banner, "it announced a first message of"),
    ):
        server, address = _loopback_server(handler)
        out = tmp_path / "out.parquet"
        start = time.perf_counter()
        try:
            result = run_main(["population", "--n", "10", "--scheduler", address, "-o", out])
        finally:
            server.shutdown()
            server.server_close()
        assert time.perf_counter() - start < 5.0
        assert_bad_input(result, f"--scheduler {address}: the address answered, but not as a")
        assert words in result[2]
        assert not out.exists()


def test_a_scheduler_without_workers_is_refused_after_a_bounded_wait(tmp_path, monkeypatch):
    from humanbody.workflows import population as rp

    monkeypatch.setattr(rp, "WORKER_TIMEOUT_S", 0.5)
    with distributed.LocalCluster(  # a scheduler no worker will ever join
        n_workers=0,
        processes=False,
        protocol="tcp",
        host="127.0.0.1",
        dashboard_address="127.0.0.1:0",
    ) as empty:
        out = tmp_path / "out.parquet"
        start = time.perf_counter()
        result = run_main(
            ["population", "--n", "10", "--scheduler", empty.scheduler_address, "-o", out]
        )
        assert time.perf_counter() - start < 5.0
    assert_bad_input(
        result, f"--scheduler {empty.scheduler_address}: no Dask worker joined the scheduler"
    )
    assert not out.exists()
