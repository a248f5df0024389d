"""A stop signal, remembered until the run's outputs would be swapped in.

The command line turns SIGINT, SIGTERM and SIGHUP into :class:`Interrupted`, raised where the
process is. A library may swallow that exception (a bare ``except:`` around an optional import,
a solver that stops its iterations on Ctrl-C and goes on), so the signal is also noted here,
and every writer of :mod:`humanbody.files` calls :func:`check` before it renames its temporary
over the output: a run that was asked to stop never leaves an output, whatever caught the
exception.
"""

from __future__ import annotations

_pending: int | None = None


class Interrupted(KeyboardInterrupt):
    """SIGINT (Ctrl-C), SIGTERM or SIGHUP, raised where the process is, so that every temporary
    file and folder of the run is removed on the way out.

    Attributes:
        signum: The signal's number.
    """

    def __init__(self, signum: int) -> None:
        self.signum = signum
        super().__init__(signum)


def note(signum: int) -> None:
    """Remember that ``signum`` asked the run to stop."""
    global _pending
    _pending = signum


def pending() -> int | None:
    """The signal noted since the last :func:`clear`, or None."""
    return _pending


def clear() -> None:
    """Forget the noted signal (the start and end of a command)."""
    global _pending
    _pending = None


def check() -> None:
    """Raise :class:`Interrupted` if a stop signal was noted."""
    if _pending is not None:
        raise Interrupted(_pending)
