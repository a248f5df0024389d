"""A virtual population's chapter-2 analysis on Dask, written as a partitioned Parquet dataset."""

from __future__ import annotations

import json
import math
import time
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from humanbody.constants import (
    POPULATION_CHUNK_MAX,
    POPULATION_CHUNK_MIN,
    POPULATION_CHUNKS_PER_WORKER,
)
from humanbody.exceptions import SchedulerUnreachable
from humanbody.files import output_dir, write_parquet, write_text
from humanbody.person.sampling import Population, PopulationPlan
from humanbody.spine.fast import CROSS_CHECK_RTOL
from humanbody.spine.population import COLUMNS, EXTREME_COLUMNS, analyse_chunk
from humanbody.workflows.dataset_scan import PERCENTILES, scan_dataset


def default_chunk(n: int, workers: int) -> int:
    """``population``'s subjects per task for ``n`` subjects on ``workers`` workers: about
    ``POPULATION_CHUNKS_PER_WORKER`` tasks a worker, within [``POPULATION_CHUNK_MIN``,
    ``POPULATION_CHUNK_MAX``]."""
    share = -(-n // (POPULATION_CHUNKS_PER_WORKER * max(workers, 1)))
    return min(POPULATION_CHUNK_MAX, max(POPULATION_CHUNK_MIN, share))


#: How many times Dask re-runs a failed chunk before it is reported as failed.
RETRIES = 2
#: Where the local cluster's dashboard listens: this machine only, on a free port (Dask's
#: ``dashboard_address=None`` still serves it on 0.0.0.0:8787, open to the network).
LOCAL_DASHBOARD = "127.0.0.1:0"
#: Seconds to wait for a ``--scheduler`` to answer.
CONNECT_TIMEOUT_S = 3.0
#: Seconds to wait for a ``--scheduler`` without workers to gain one before refusing it.
WORKER_TIMEOUT_S = 10.0
#: Bytes of Parquet per subject, measured (about 110 B: 16 float64/int64 columns, compressed),
#: with a margin, to refuse an ``--n`` the output disk cannot hold.
BYTES_PER_SUBJECT = 200


@dataclass(frozen=True)
class PopulationRun:
    """What a ``population`` run did.

    Attributes:
        n: Subjects asked for.
        written: Subjects in the dataset.
        failed: ``(first subject, last subject, reason)`` of each chunk that failed after its
            retries.
        seconds: Wall time of the analysis and writing [s].
        workers: Dask workers that served the run.
        files: Paths written.
        summary: Percentiles and correlations of the extremes.
        retried: ``(first subject, last subject, why)`` of each chunk that was written after
            Dask ran it more than once (it raised, or the worker running it died).
    """

    n: int
    written: int
    failed: tuple[tuple[int, int, str], ...]
    seconds: float
    workers: int
    files: tuple[Path, ...]
    summary: dict = field(default_factory=dict)
    retried: tuple[tuple[int, int, str], ...] = ()


def _rerun_reason(client, key: str) -> str | None:
    """Why the scheduler ran the finished task ``key`` more than once, or None if it did not.

    Reads the scheduler's task state: ``suspicious`` counts the workers that died while running
    it (Dask then reschedules it, up to ``distributed.scheduler.allowed-failures`` times), and
    ``retries`` counts down the re-runs left after it raised.
    """

    def state(dask_scheduler=None, key=key):  # nested: pickled by value, no import on the scheduler
        ts = dask_scheduler.tasks.get(key)
        return None if ts is None else (int(ts.suspicious), int(ts.retries))

    try:
        got = client.run_on_scheduler(state)
    except Exception:  # a scheduler that refuses run_on_scheduler: nothing to report
        return None
    if got is None:
        return None
    died, left = got
    raised = RETRIES - left
    why = []
    if died:
        # a dead worker's running chunk and the chunks queued on it alike (Dask cannot tell them)
        why.append(f"{died} worker(s) holding it died")
    if raised > 0:
        why.append(f"it raised {raised} time(s)")
    return "; ".join(why) + ", re-run" if why else None


def connect(scheduler: str, workers: int):
    """A Dask client: a local cluster of ``workers`` processes, or the scheduler at an address.

    Raises:
        SchedulerUnreachable: The address does not answer within ``CONNECT_TIMEOUT_S``.
    """
    import logging

    from dask.distributed import Client, LocalCluster

    if scheduler == "local":
        cluster = LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=LOCAL_DASHBOARD,
            # the workers' own log lines (a heartbeat that fails while the cluster closes on
            # Ctrl-C, a cancelled task) are Dask's chatter: the run reports retries and deaths
            silence_logs=logging.CRITICAL,
        )
        try:
            return Client(cluster), cluster
        except BaseException:
            cluster.close()
            raise
    probe_scheduler(scheduler)
    try:
        client = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
    except (OSError, TimeoutError, ValueError, MemoryError) as err:
        reason = str(err).splitlines()[0] if str(err) else type(err).__name__
        raise SchedulerUnreachable(scheduler, CONNECT_TIMEOUT_S, reason) from None
    try:
        client.wait_for_workers(1, timeout=WORKER_TIMEOUT_S)
    except (TimeoutError, OSError) as err:
        client.close()
        raise SchedulerUnreachable(
            scheduler,
            WORKER_TIMEOUT_S,
            "the scheduler answered but has no worker",
            problem=f"no Dask worker joined the scheduler within {WORKER_TIMEOUT_S:g} s",
            expected="a scheduler with at least one worker (dask worker ADDRESS)",
        ) from err
    return client, None


#: Most bytes a Dask handshake (the first message a scheduler sends, a small msgpack dict) may
#: announce; a larger length is not a Dask scheduler speaking.
_HANDSHAKE_MAX_BYTES = 1 << 20


def probe_scheduler(address: str, timeout: float | None = None) -> None:
    """Refuse, within ``timeout`` seconds, a ``tcp://`` address that is not a Dask scheduler.

    A Dask server sends its handshake as soon as a connection is accepted: an 8-byte length,
    then a msgpack dict naming ``compression``, ``python`` and ``pickle-protocol``. Anything
    else (silence, an HTTP or SSH server's bytes, a length of exabytes) is refused here, before
    Dask's client reads it (it would try to allocate the announced length, or wait for ever).
    Other protocols (``tls://``, ``inproc://``, ...) are left to Dask's client.

    Raises:
        SchedulerUnreachable: Nothing answers, or what answers is not a Dask scheduler.
    """
    import socket
    import struct
    from urllib.parse import urlsplit

    timeout = CONNECT_TIMEOUT_S if timeout is None else timeout
    text = address if "://" in address else f"tcp://{address}"
    parts = urlsplit(text)
    if parts.scheme != "tcp":
        return
    try:
        host, port = parts.hostname, parts.port
    except ValueError as err:
        raise SchedulerUnreachable(address, timeout, f"bad port ({err})") from None
    if not host or port is None:
        raise SchedulerUnreachable(address, timeout, "expected tcp://HOST:PORT")
    deadline = time.monotonic() + timeout

    def not_dask(why: str) -> SchedulerUnreachable:
        return SchedulerUnreachable(
            address, timeout, why, problem="the address answered, but not as a Dask scheduler"
        )

    try:
        sock = socket.create_connection((host, port), timeout=timeout)
    except OSError as err:
        raise SchedulerUnreachable(address, timeout, err.strerror or str(err)) from None
    with sock:

        def read(n: int) -> bytes:
            got = b""
            while len(got) < n:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise TimeoutError
                sock.settimeout(left)
                chunk = sock.recv(n - len(got))
                if not chunk:
                    raise ConnectionResetError
                got += chunk
            return got

        def read_or_refuse(n: int) -> bytes:
            try:
                return read(n)
            except TimeoutError:
                raise not_dask(f"no Dask handshake within {timeout:g} s") from None
            except OSError as err:  # reset, closed
                raise not_dask(f"it closed the connection ({type(err).__name__})") from None

        (size,) = struct.unpack("<Q", read_or_refuse(8))
        if not 0 < size <= _HANDSHAKE_MAX_BYTES:
            raise not_dask(f"it announced a first message of {size:,} bytes")
        body = read_or_refuse(size)
    if b"pickle-protocol" not in body:
        raise not_dask("its first message is not a Dask handshake")


def summarise_dataset(parts: list[Path], summarised: Sequence[str] = EXTREME_COLUMNS) -> dict:
    """The percentiles of each column of ``summarised`` over the Parquet files ``parts``, and
    its Pearson r with height and mass: ``workflows.dataset_scan.scan_dataset``, which reads
    one part at a time (the driver's memory does not grow with the population) and keeps its
    answer for the report that follows."""
    everyone = scan_dataset(parts, summarised).groups["all"]
    return {
        "percentiles": {  # the quantiles between min and max
            name: {
                f"p{p}": float(v)
                for p, v in zip(PERCENTILES, everyone.quantiles[name][1:-1], strict=True)
            }
            for name in summarised
        },
        "correlation_height": {name: everyone.r(name, 0) for name in summarised},
        "correlation_mass": {name: everyone.r(name, 1) for name in summarised},
    }


def _draw_and_run(task: Callable[..., dict], plan: PopulationPlan, a: int, b: int) -> dict:
    """A Dask task: draw subjects a..b-1 of ``plan`` on the worker, then run ``task`` on them."""
    p = plan.draw(a, b)
    return task(p.ids, p.sex, p.height, p.mass)


@dataclass
class _Chunks:
    """What the finished chunks gave, as they came in."""

    failed: list[tuple[int, int, str]] = field(default_factory=list)
    retried: list[tuple[int, int, str]] = field(default_factory=list)
    files: list[Path] = field(default_factory=list)
    parts: list[Path] = field(default_factory=list)
    written: int = 0
    checked: int = 0
    worst: float = 0.0


def _subject(population: Population | PopulationPlan, i: int) -> int:
    """The number of the population's ``i``-th subject."""
    return i if isinstance(population, PopulationPlan) else int(population.ids[i])


def _submit(
    client, population: Population | PopulationPlan, task: Callable[..., dict], bounds: list
) -> dict:
    """One Dask future per chunk ``(a, b)`` of ``bounds``: ``{future: (k, a, b)}``."""
    # One key per run: Dask hands a second client that submits an existing key the first
    # client's task, so two runs on one scheduler would otherwise share results.
    run_id = uuid.uuid4().hex
    futures = {}
    for k, (a, b) in enumerate(bounds):
        if isinstance(population, PopulationPlan):
            args: tuple = (_draw_and_run, task, population, a, b)
        else:
            args = (
                task,
                population.ids[a:b],
                population.sex[a:b],
                population.height[a:b],
                population.mass[a:b],
            )
        f = client.submit(
            *args, retries=RETRIES, pure=False, key=f"humanbody-population-{run_id}-{k}-{a}"
        )
        futures[f] = (k, a, b)
    return futures


def _write_chunk(
    columns: dict, k: int, tmp: Path, out: Path, got: _Chunks, schema: Sequence[str] = COLUMNS
) -> None:
    """Chunk ``k``'s subjects as one Parquet part per sex in ``tmp`` (to be moved to ``out``)."""
    for sex in np.unique(columns["sex"]):
        where = columns["sex"] == sex
        part = tmp / f"sex={sex}" / f"part-{k:05d}.parquet"
        part.parent.mkdir(exist_ok=True)
        names = [c for c in schema if c != "sex"]
        write_parquet(part, names, [[columns[c][where] for c in names]])
        got.files.append(out / part.relative_to(tmp))
        got.parts.append(part)
    got.written += len(columns["subject"])
    got.checked += len(columns.get("cross_checked", ()))
    got.worst = max(got.worst, float(np.max(columns.get("cross_check_max", [0.0]))))


def _collect(
    client,
    futures: dict,
    population: Population | PopulationPlan,
    tmp: Path,
    out: Path,
    bar,
    schema: Sequence[str] = COLUMNS,
) -> _Chunks:
    """Write each chunk as it completes; note the chunks that failed or were re-run."""
    from dask.distributed import as_completed

    got = _Chunks()
    for f in as_completed(futures):
        k, a, b = futures[f]
        bar.update(b - a)
        first, last = _subject(population, a), _subject(population, b - 1)
        if f.status != "finished":
            err = f.exception()
            reason = f"{type(err).__name__}: {str(err).splitlines()[0] if str(err) else ''}"
            got.failed.append((first, last, reason))
            continue
        columns = f.result()
        why = _rerun_reason(client, f.key)
        if why is not None:
            got.retried.append((first, last, why))
        f.release()
        _write_chunk(columns, k, tmp, out, got, schema)
        del columns
    return got


def _run_summary(
    population: Population | PopulationPlan,
    got: _Chunks,
    workers: int,
    seconds: float,
    summarised: Sequence[str] = EXTREME_COLUMNS,
) -> dict:
    """``_summary.json``: the written extremes' statistics and the run's facts."""
    summary = summarise_dataset(sorted(got.parts), summarised) if got.written else {}
    planned = isinstance(population, PopulationPlan)
    summary.update(
        {
            "subjects_asked": len(population),
            "subjects_written": got.written,
            "failed_chunks": [
                {"first_subject": a, "last_subject": b, "reason": r} for a, b, r in got.failed
            ],
            "retried_chunks": [
                {"first_subject": a, "last_subject": b, "reason": r}
                for a, b, r in sorted(got.retried)
            ],
            "seed": population.seed,
            "table": population.table.key if planned else population.table,  # type: ignore[union-attr]
            "workers": workers,
            "seconds": seconds,
            "subjects_per_second": got.written / seconds if seconds > 0 else math.nan,
            "cross_check": {
                "subjects": got.checked,
                "max_relative_difference": got.worst,
                "tolerance": CROSS_CHECK_RTOL,
            },
        }
    )
    return summary


def run_population(
    population: Population | PopulationPlan,
    out: str | Path,
    *,
    scheduler: str = "local",
    workers: int = 2,
    chunk: int | None = None,
    task: Callable[..., dict] = analyse_chunk,
    overwrite: bool = False,
    finish: Callable[[Path], Sequence[Path]] | None = None,
    stage: Callable[[str], None] | None = None,
    progress: bool = False,
    schema: Sequence[str] = COLUMNS,
    summarised: Sequence[str] = EXTREME_COLUMNS,
) -> PopulationRun:
    """Analyse ``population`` in chunks on Dask; write ``out`` (a folder: a Parquet dataset).

    A ``PopulationPlan`` is drawn chunk by chunk on the workers (the driver never holds the
    population; the dataset is the same as for ``plan.draw()``); a ``Population`` is sent to
    them in slices.

    ``out`` holds ``sex=female/part-K.parquet`` and ``sex=male/part-K.parquet`` (hive
    partitioning; ``pyarrow.dataset.dataset(out, partitioning="hive")`` reads it), one part per
    chunk and sex, written as chunks complete (memory stays one chunk per worker), and
    ``_summary.json`` (the leading underscore keeps dataset readers off it; its percentiles and
    correlations are computed from the written files, read back a column at a time, so the
    driver's memory does not grow with the population). Dask re-runs a
    chunk that raises ``RETRIES`` times; if it still fails, its subjects are listed in the
    summary, never silently dropped. ``chunk`` subjects go to a task (None: ``default_chunk``
    of the population and the scheduler's workers). ``finish(folder)``, when given and
    subjects were written, runs on the finished dataset before it is moved into place (the
    summary report), after the cluster is closed, so that ``out`` appears complete or not at
    all; it returns the paths it wrote.

    ``stage(line)``, when given, is told each stage as it starts or ends, one line without a
    newline (starting the local cluster, connected, analysing, analysed); ``progress`` shows a
    tqdm bar of the subjects analysed on stderr. Both are off by default: the function prints
    nothing.

    ``task`` (a picklable function of ids, sex, height and mass) returns the columns of
    ``schema`` (default: the spine analysis's); ``_summary.json`` gives the percentiles and
    correlations of those in ``summarised``.

    Raises:
        SchedulerUnreachable: ``scheduler`` does not answer.
        OutputError: ``out`` cannot be written.
    """
    import dask.distributed  # noqa: F401  (a missing extra is said before any stage line)
    from tqdm import tqdm

    from humanbody.files import check_output_dir

    def say(line: str) -> None:
        if stage is not None:
            stage(line)

    check_output_dir(out, overwrite=overwrite)
    begin = time.perf_counter()
    if scheduler == "local":
        say(f"starting a local Dask cluster ({workers} worker{'s' * (workers != 1)})...")
    client, cluster = connect(scheduler, workers)
    bar = None
    try:
        n_workers = len(client.scheduler_info()["workers"])
        took = f" in {time.perf_counter() - begin:.1f} s" if scheduler == "local" else ""
        workers_ = f"{n_workers} worker{'s' * (n_workers != 1)}"
        say(f"connected to scheduler {client.scheduler.address} ({workers_}){took}")
        start = time.perf_counter()
        n = len(population)
        if chunk is None:
            chunk = default_chunk(n, n_workers)
        bounds = [(a, min(a + chunk, n)) for a in range(0, n, chunk)]
        say(f"analysing {n} subjects in {len(bounds)} chunk{'s' * (len(bounds) != 1)}...")
        futures = _submit(client, population, task, bounds)
        bar = tqdm(total=n, desc="analysing", unit="subject", disable=not progress, leave=False)
        with output_dir(out, overwrite=overwrite, command="population") as tmp:
            got = _collect(client, futures, population, tmp, Path(out), bar, schema)
            bar.close()
            seconds = time.perf_counter() - start
            say(f"analysed {got.written} of {n} subjects in {seconds:.1f} s")
            summary = _run_summary(population, got, n_workers, seconds, summarised)
            write_text(tmp / "_summary.json", json.dumps(summary, indent=1, sort_keys=True) + "\n")
            got.files.append(Path(out) / "_summary.json")
            client.close()  # the report needs no cluster: its workers' cores and memory are free
            if cluster is not None:
                cluster.close()
            if finish is not None and got.written:
                got.files += [Path(out) / Path(f).relative_to(tmp) for f in finish(tmp)]
    finally:
        if bar is not None:
            bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return PopulationRun(
        n,
        got.written,
        tuple(got.failed),
        seconds,
        n_workers,
        tuple(got.files),
        summary,
        tuple(sorted(got.retried)),
    )
