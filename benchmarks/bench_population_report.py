"""The population report's work, piece by piece: the CPU time each piece takes, beside the
time the issue allows the report (20 % of the run at 10^6 subjects, issue 23).

Run: python benchmarks/bench_population_report.py [--dataset OUT] [--subjects N] [--cores C]

Without ``--dataset`` it first runs ``humanbody population --n N --workers 2 --no-report -o
OUT`` (default N = 1,000,000) in a temporary folder. "The run" is the dataset's own
``_summary.json`` seconds (the command's "analysed ... in X s").

Each piece runs in this process, one after the other (one BLAS thread, as the report runs
them), and is timed by its CPU time (``time.process_time``: all of this process's threads) and
wall time: reading the report's sample (``read_sample``), the statistics over every subject
(``everyone_statistics``; within ``population`` the pass ``_summary.json`` was computed from,
kept: printed, not summed), the two CSV tables, the four figures drawn and encoded as PNG, the
surrogate's 8,000-subject fit and its 11/5 protocol (``spine.surrogate_scale``, default draws).
The imports the report needs (its module with matplotlib; scikit-learn and the surrogate) are
timed in fresh processes after the command line's own imports; scikit-learn's is printed, not
summed, because ``population`` starts the surrogate's process, which makes it, before the run.

The floor is the sum of the CPU times over ``--cores`` (default: this machine's): the shortest
wall time any split of this work over those cores can reach. It is printed beside 20 % of the
run; the report's own time within ``population`` is printed by the command ("wrote the summary
report in X s") and by ``bench_population.py``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: The imports before the report's, in a fresh process: what ``population`` has loaded by then.
_BEFORE = "import humanbody.cli, dask.distributed, pyarrow.parquet, numpy"


#: Pieces printed, not summed: ``population`` keeps the pass that gave ``_summary.json`` for its
#: report, and the surrogate's process imports scikit-learn while the workers compute.
KEPT = "(kept, not summed) "
DURING = "(during the run, not summed) "


def _import_cpu(module: str) -> tuple[float, float]:
    """CPU and wall seconds of ``import module`` in a fresh process after ``_BEFORE``."""
    code = (
        f"{_BEFORE}\nimport time\nc, w = time.process_time(), time.perf_counter()\n"
        f"import {module}\nprint(time.process_time() - c, time.perf_counter() - w)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    cpu, wall = (float(x) for x in out.stdout.split())
    return cpu, wall


def _timed(rows: list, label: str, f, *args, **kwargs):
    c, w = time.process_time(), time.perf_counter()
    result = f(*args, **kwargs)
    rows.append((label, time.process_time() - c, time.perf_counter() - w))
    return result


def measure(dataset: Path) -> tuple[list, float, int]:
    """The pieces' (label, CPU s, wall s), the run's seconds and the dataset's subjects."""
    from threadpoolctl import threadpool_limits

    from humanbody.files import render_figure
    from humanbody.reports import population as report
    from humanbody.spine import surrogate  # noqa: F401  (its import is timed apart, below)
    from humanbody.spine.surrogate_scale import DEFAULT_REPEATS
    from humanbody.workflows.spine import columns_surrogate

    summary = json.loads((dataset / "_summary.json").read_text())
    rows: list = []
    cpu, wall = _import_cpu("humanbody.reports.population")
    rows.append(("import humanbody.reports.population (with matplotlib)", cpu, wall))
    cpu, wall = _import_cpu("humanbody.spine.surrogate")
    rows.append((f"{DURING}import humanbody.spine.surrogate (scikit-learn)", cpu, wall))
    with threadpool_limits(1), tempfile.TemporaryDirectory() as tmp:
        sample, n = _timed(rows, "read_sample (the report's 10,000)", report.read_sample, dataset)
        every = KEPT + "everyone_statistics"
        scan = _timed(rows, every, report.everyone_statistics, dataset)
        r = report.scan_correlations(scan)

        def tables() -> None:
            report.write_rows(Path(tmp) / "p.csv", ["x"], report.percentile_rows(scan))
            report.write_rows(Path(tmp) / "c.csv", ["x"], [[k, *v] for k, v in r.items()])

        _timed(rows, "the two CSV tables", tables)
        _timed(rows, "distributions.png", lambda: render_figure(report.distribution_figure(scan)))
        for against in ("height_m", "mass_kg"):
            _timed(
                rows,
                f"extremes_vs_{against.split('_')[0]}.png",
                lambda a=against: render_figure(report.extremes_figure(sample, a, n=n, r=r)),
            )
        fit = "surrogate: the big fit and baselines"
        big = _timed(rows, fit, columns_surrogate, sample, repeats=0)
        both = _timed(rows, "with the protocol", columns_surrogate, sample, repeats=DEFAULT_REPEATS)
        _, cpu, wall = rows.pop()
        _, big_cpu, big_wall = rows[-1]
        label = f"surrogate: the 11/5 protocol, {DEFAULT_REPEATS} draws"
        rows.append((label, cpu - big_cpu, wall - big_wall))
        _timed(rows, "surrogate_scale.png", lambda: render_figure(report.surrogate_figure(both)))
        assert big.n_train == both.n_train
    return rows, float(summary["seconds"]), n


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dataset", type=Path, help="a folder written by humanbody population")
    parser.add_argument("--subjects", type=int, default=1_000_000)
    parser.add_argument("--cores", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args(argv)
    tmp = None
    dataset = args.dataset
    print(f"load average before: {os.getloadavg()}")
    if dataset is None:
        tmp = Path(tempfile.mkdtemp(prefix="hb-bench-report-"))
        dataset = tmp / "p"
        cmd = [sys.executable, "-m", "humanbody", "population", "--n", str(args.subjects)]
        cmd += ["--workers", "2", "--no-report", "-o", str(dataset)]
        subprocess.run(cmd, check=True, capture_output=True)
    try:
        rows, run_s, n = measure(dataset)
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
    print(f"{n:,} subjects, the run {run_s:.1f} s ({dataset})")
    print(f"  {'piece':66s} {'CPU s':>7s} {'wall s':>7s}")
    for label, cpu, wall in rows:
        print(f"  {label:66s} {cpu:7.2f} {wall:7.2f}")
    total = sum(cpu for label, cpu, _ in rows if not label.startswith((KEPT, DURING)))
    floor = total / args.cores
    budget = 0.2 * run_s
    print(
        f"  {'all of it (summed)':66s} {total:7.2f}\n"
        f"floor on {args.cores} cores: {floor:.2f} s ({100 * floor / run_s:.0f} % of the run); "
        f"20 % of the run: {budget:.2f} s, {budget * args.cores:.2f} CPU s on {args.cores} cores "
        f"(the pieces take {total / (budget * args.cores):.2f}x that)"
    )
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
