"""``python -m humanbody.reports._surrogate_aside``: the population report's surrogate at scale
in a process of its own, and ``Aside``, which starts it and takes its answer.

The process imports scikit-learn and the surrogate first (about 2 s: scipy.stats), then reads
one line on standard input: the path of a private temporary file that holds the pickled
``(sample, seed, repeats)``; the pickled ``workflows.spine.columns_surrogate(sample,
seed=seed, repeats=repeats)`` goes to standard output. An empty line or the end of its input
ends it with nothing done, so that ``population`` can start it before the run, to import while
the workers compute, and stop it if no report follows. A fresh interpreter rather than
``multiprocessing``: a spawned process would run the caller's main script again, and a forked
one would copy a process whose Dask threads may hold locks.
"""

from __future__ import annotations

import pickle
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy.typing as npt

    from humanbody.spine.surrogate_scale import ScaleReport


#: The module the surrogate runs in, in a process of its own (``Aside``).
ASIDE_MODULE = "humanbody.reports._surrogate_aside"


class Aside:
    """``columns_surrogate`` in a process of its own (``python -m
    humanbody.reports._surrogate_aside``) while this one draws the figures: the surrogate's fits
    and scikit-learn's import are more than half of the report's CPU time, and the run's cores
    are free by then. The process starts (and imports) when the ``Aside`` is made; ``start``
    hands it its sample; ``result()`` waits for it and gives None if it failed for any reason
    (the caller then trains the surrogate itself: the same numbers, the fits being seeded and
    single-threaded); ``close()`` stops it if it still runs and removes its input."""

    def __init__(self) -> None:
        import subprocess

        self._input: str | None = None
        self._started = False
        self._proc = subprocess.Popen(
            [sys.executable, "-m", ASIDE_MODULE],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL,
        )

    def start(self, sample: dict[str, npt.NDArray], seed: int, repeats: int) -> None:
        """Hand the process its sample (once)."""
        import contextlib
        import os
        import tempfile

        if self._started:
            raise RuntimeError("this surrogate process has its sample already")
        self._started = True
        fd, self._input = tempfile.mkstemp(prefix="humanbody-surrogate-", suffix=".pickle")
        with os.fdopen(fd, "wb") as fh:
            pickle.dump((sample, seed, repeats), fh)
        stdin, self._proc.stdin = self._proc.stdin, None  # communicate() then only reads
        try:
            assert stdin is not None
            stdin.write(self._input.encode() + b"\n")
            stdin.close()
        except OSError:  # it has ended already: result() says None
            with contextlib.suppress(OSError):
                stdin.close()

    def result(self) -> ScaleReport | None:
        if not self._started:
            return None
        out, _ = self._proc.communicate()
        if self._proc.returncode != 0:
            return None
        try:
            return pickle.loads(out)
        except Exception:  # a truncated answer: trained here instead
            return None

    def close(self) -> None:
        import contextlib
        import os

        if self._proc.poll() is None:
            self._proc.kill()
            self._proc.wait()
        for pipe in (self._proc.stdin, self._proc.stdout):
            if pipe is not None:
                with contextlib.suppress(OSError):
                    pipe.close()
        if self._input is not None:
            with contextlib.suppress(OSError):
                os.unlink(self._input)


def main() -> None:
    from humanbody.spine import surrogate  # noqa: F401  (scikit-learn: imported while waiting)
    from humanbody.workflows.spine import columns_surrogate

    path = sys.stdin.readline().strip()
    if not path:
        return
    with open(path, "rb") as fh:
        sample, seed, repeats = pickle.load(fh)
    report = columns_surrogate(sample, seed=seed, repeats=repeats)
    sys.stdout.buffer.write(pickle.dumps(report))
    sys.stdout.buffer.flush()


if __name__ == "__main__":
    main()
