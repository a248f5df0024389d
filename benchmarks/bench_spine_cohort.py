"""Cohort throughput of the spine analysis beside raw ``rneaInParallel``: 1,000 subjects x 1,001
frames, interleaved rounds, on a quiet machine and under load.

Run: python benchmarks/bench_spine_cohort.py [--subjects N] [--rounds R] [--loaded K]
                                             [--wait-policy passive|active]

Each round times, in alternating order, the full analysis (RNEA torques, spring torques,
disturbing forces: ``humanbody.spine.analysis.analyse_cohort``) and raw ``pin.rneaInParallel``
on one model over the same frames (all subjects' frames in one call, all cores, column-major
input prepared beforehand, output allocated by Pinocchio). The ratio is raw time / pipeline time
in the same round. ``--loaded K`` then repeats the rounds with K busy-loop processes
(``python -c "while True: pass"``) started by this script and killed after.

``--wait-policy`` sets ``OMP_WAIT_POLICY`` before pinocchio is imported; by default ``import
humanbody`` makes it PASSIVE (``active`` shows what spinning OpenMP threads cost under load).
Targets (issue 15): pipeline >= 1,000,000 frames/s and >= 0.9x raw.
"""

from __future__ import annotations

import argparse
import importlib
import os
import statistics
import subprocess
import sys
import time
import warnings


def _rounds(analysis, raw, rounds: int) -> tuple[list[float], list[float]]:
    times: dict[str, list[float]] = {"pipeline": [], "raw": []}
    for r in range(rounds):
        order = (("pipeline", analysis), ("raw", raw))
        for name, f in order if r % 2 == 0 else order[::-1]:
            start = time.perf_counter()
            f()
            times[name].append(time.perf_counter() - start)
    return times["pipeline"], times["raw"]


def _report(label: str, frames: int, pipeline: list[float], raw: list[float]) -> None:
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"\n{label} (load average after: {load})")
    for name, seconds in (("pipeline (analyse_cohort)", pipeline), ("raw rneaInParallel", raw)):
        med, best = statistics.median(seconds), min(seconds)
        print(
            f"  {name:<26s} median {med:.3f} s = {frames / med / 1e6:5.2f} M frames/s;"
            f" best {best:.3f} s = {frames / best / 1e6:5.2f} M frames/s"
        )
    ratios = [r / p for p, r in zip(pipeline, raw, strict=True)]
    print(
        f"  pipeline / raw speed: median {statistics.median(ratios):.2f}x"
        f" (rounds: {' '.join(f'{x:.2f}' for x in ratios)})"
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--subjects", type=int, default=1000)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--loaded", type=int, default=0, metavar="K")
    parser.add_argument("--wait-policy", choices=("passive", "active"))
    args = parser.parse_args(argv)
    if args.wait_policy:  # before pinocchio (libgomp) is loaded, which reads it once
        os.environ["OMP_WAIT_POLICY"] = args.wait_policy.upper()

    # humanbody first: it chooses the OpenMP wait policy before pinocchio loads.
    importlib.import_module("humanbody")
    import numpy as np
    import pinocchio as pin

    from humanbody import Sex, Subject, build_spine, load_model
    from humanbody.spine.analysis import analyse_cohort, spine_motion
    from humanbody.warnings import OutsidePopulationWarning

    warnings.simplefilter("ignore", OutsidePopulationWarning)
    rng = np.random.default_rng(0)
    subjects = [
        Subject(float(h), float(m), Sex.MALE if i % 2 else Sex.FEMALE, name=f"s{i}")
        for i, (h, m) in enumerate(
            zip(
                rng.uniform(1.5, 1.95, args.subjects),
                rng.uniform(45, 110, args.subjects),
                strict=True,
            )
        )
    ]
    motion = spine_motion()
    n = len(motion.t)
    frames = args.subjects * n
    start = time.perf_counter()
    chains = [build_spine(s) for s in subjects]
    built = time.perf_counter() - start

    threads = os.cpu_count() or 1
    pool = pin.ModelPool(load_model(chains[0]).model, threads)
    q, v, a = (
        np.asfortranarray(np.tile(x.T, args.subjects)) for x in (motion.q, motion.v, motion.a)
    )

    def analysis():
        return analyse_cohort(chains, motion)

    def raw():
        return pin.rneaInParallel(threads, pool, q, v, a)

    check = np.abs(analysis()[0].tau_rnea - np.asarray(raw())[:, :n].T).max()
    print(
        f"{args.subjects} subjects x {n} frames = {frames:,} frames, {threads} threads,"
        f" OMP_WAIT_POLICY={os.environ.get('OMP_WAIT_POLICY', '(unset)')},"
        f" {args.rounds} interleaved rounds; subject 0: pipeline - raw torques {check:.1e} N m;"
        f" building the {args.subjects} chains {built:.3f} s (not timed below)"
    )
    load = ", ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"load average before: {load}")
    _report("quiet", frames, *_rounds(analysis, raw, args.rounds))
    if args.loaded:
        busy = [
            subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.loaded)
        ]
        try:
            time.sleep(1.0)
            _report(
                f"loaded: {args.loaded} busy-loop processes",
                frames,
                *_rounds(analysis, raw, args.rounds),
            )
        finally:
            for p in busy:
                p.kill()
                p.wait()


if __name__ == "__main__":
    main()
