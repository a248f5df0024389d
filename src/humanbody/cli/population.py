"""population: the chapter-2 spine analysis of a sampled population on Dask, to Parquet."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from humanbody import constants as defaults
from humanbody.cli import _args, _output
from humanbody.cli._command import Command
from humanbody.cli._errors import UsageError


def _population_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--n", type=int, required=True, help="subjects to sample (>= 1)")
    p.add_argument("--sex", choices=("female", "male", "both"), default="both")
    p.add_argument("--seed", type=int, default=0, help="sampling seed (default 0)")
    p.add_argument(
        "--analysis",
        choices=("spine", "impact"),
        default="spine",
        help="per-subject analysis: spine (the chapter-2 spine torques and disturbing forces, "
        "their extremes) or impact (the belt optimisation of impact --optimise-belt under a "
        "sampled half-sine pulse, and the network that predicts the optimal belt; about 20 s a "
        "subject: docs/impact.md)",
    )
    p.add_argument(
        "--distribution",
        type=Path,
        metavar="FILE.csv",
        help="your own stature-mass table (columns of data/population/ansur2_2012.csv); "
        "default: ANSUR II 2012",
    )
    p.add_argument(
        "--scheduler",
        default="local",
        metavar="local|tcp://HOST:PORT",
        help="a local Dask cluster (default) or a running scheduler's address",
    )
    p.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    p.add_argument(
        "--chunk",
        type=int,
        default=None,
        help="subjects per task (default: about 4 tasks a worker, "
        f"{defaults.POPULATION_CHUNK_MIN}-{defaults.POPULATION_CHUNK_MAX} subjects; 1 for "
        "--analysis impact)",
    )
    p.add_argument(
        "--no-report",
        action="store_true",
        help="skip the summary report in OUT.parquet/_report/ (figures, surrogate at scale on a "
        "10,000-subject sample; about 12 s at 1,000,000 subjects on 2 cores)",
    )
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="OUT.parquet")


def cmd_population(args: argparse.Namespace) -> int:
    import shutil
    import time

    from humanbody.files import check_output_dir
    from humanbody.person.sampling import load_population, population_plan, read_population_table
    from humanbody.workflows.population import BYTES_PER_SUBJECT, run_population

    if args.n < 1:
        raise UsageError(f"--n {args.n}: expected an integer >= 1 subjects")
    if args.workers < 1:
        raise UsageError(f"--workers {args.workers}: expected an integer >= 1")
    if args.chunk is None:
        args.chunk = 1 if args.analysis == "impact" else None
    if args.analysis == "impact" and args.n < 4 and not args.no_report:
        raise UsageError(
            f"--n {args.n}: expected >= 4 subjects for --analysis impact's surrogate (2 to "
            "train on, 2 held out), or --no-report"
        )
    if args.chunk is not None and args.chunk < 1:
        raise UsageError(f"--chunk {args.chunk}: expected an integer >= 1 subjects per task")
    check_output_dir(args.output, overwrite=args.overwrite, inputs=_output.inputs(args))
    ancestor = Path(args.output).resolve()
    while not ancestor.exists():
        ancestor = ancestor.parent
    free = shutil.disk_usage(ancestor).free
    if args.n * BYTES_PER_SUBJECT > free:
        raise UsageError(
            f"--n {args.n}: about {args.n * BYTES_PER_SUBJECT / 1e9:.3g} GB of Parquet, more than "
            f"the {free / 1e9:.3g} GB free under {ancestor}; expected --n <= "
            f"{free // BYTES_PER_SUBJECT}"
        )
    table = (
        read_population_table(args.distribution)
        if args.distribution is not None
        else load_population()
    )
    # drawn chunk by chunk on the workers: the driver never holds the population
    population = population_plan(args.n, sex=args.sex, seed=args.seed, table=table)

    def stage(line: str) -> None:  # one line a stage on stderr, terminal or not
        print(line, file=sys.stderr, flush=True)

    def report(folder: Path) -> list[Path]:
        stage("writing the summary report...")
        start = time.perf_counter()
        # imported here (matplotlib, scikit-learn: about 1.5 s) once the stages have been shown
        from humanbody.reports.impact_population import write_impact_population_report
        from humanbody.reports.population import write_population_report

        files = (
            write_population_report(folder, aside=aside)
            if spine
            else write_impact_population_report(folder)
        )
        stage(f"wrote the summary report in {time.perf_counter() - start:.1f} s")
        return files

    spine = args.analysis == "spine"
    if spine:
        analysis: dict = {}
    else:
        from functools import partial

        from humanbody.impact.population import COLUMNS, SUMMARY_COLUMNS, impact_chunk

        analysis = {
            "task": partial(impact_chunk, seed=args.seed),
            "schema": COLUMNS,
            "summarised": SUMMARY_COLUMNS,
        }
    aside = None
    if spine and not args.no_report and args.n >= defaults.POPULATION_SURROGATE_MIN_N:
        # the report's surrogate: its process imports scikit-learn while the workers compute
        from humanbody.reports._surrogate_aside import Aside

        aside = Aside()
    try:
        run = run_population(
            population,
            args.output,
            scheduler=args.scheduler,
            workers=args.workers,
            chunk=args.chunk,
            overwrite=args.overwrite,
            # inside the dataset before it is moved into place
            finish=None if args.no_report else report,
            stage=stage,
            progress=_output.tty(),
            **analysis,
        )
    finally:
        if aside is not None:
            aside.close()
    print(
        f"{run.written} of {run.n} subjects analysed on {run.workers} Dask worker(s) in "
        f"{run.seconds:.3g} s ({run.written / run.seconds:.4g} subjects/s); wrote "
        f"{_output.shown(args, str(args.output))}"
    )
    if run.written and not args.no_report:
        report = Path(args.output) / "_report" / "report.md"
        print(f"summary and figures: {_output.shown(args, str(report))}")
    for first, last, reason in run.retried:
        print(f"retried: subjects {first}-{last}: {reason}", file=sys.stderr)
    for first, last, reason in run.failed:
        print(f"failed: subjects {first}-{last}: {reason}", file=sys.stderr)
    return 1 if run.failed else 0


#: -o OUT.parquet is checked by cmd_population, with the disk space it will take.
POPULATION = Command(
    name="population",
    help="the chapter-2 spine analysis (or the belt optimisation) of a sampled population on "
    "Dask, to Parquet",
    arguments=_population_arguments,
    run=cmd_population,
    bounds=_args.check_seed,
)
