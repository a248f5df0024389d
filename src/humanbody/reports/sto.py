"""OpenSim storage files (``.sto``/``.mot``) as OpenSim's tools write them.

OpenSim's inverse-dynamics tool writes its result as a storage file (OpenSim 4 documentation,
"Storage (.sto) files"; ``Storage::print``): a name line, ``version=1``, ``nRows=N``,
``nColumns=M`` (``time`` included), ``inDegrees=yes|no``, ``endheader``, then one
tab-separated header row (``time`` and the column labels) and one row per time. Numbers are
written with Python's shortest round-trip representation, so that a reader parsing them with
correct rounding (``std::strtod``, as OpenSim's ``STOFileAdapter`` does) gets the same
doubles back, bit for bit.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import numpy.typing as npt

from humanbody.files import write_text

#: Header name OpenSim's inverse-dynamics tool gives its output.
INVERSE_DYNAMICS_NAME = "Inverse Dynamics Generalized Forces"


def sto_text(
    table: Mapping[str, npt.ArrayLike],
    *,
    in_degrees: bool,
    name: str = INVERSE_DYNAMICS_NAME,
    finite: bool = True,
    metadata: Mapping[str, str] | None = None,
) -> str:
    """The text of a storage file: ``table`` maps ``"time"`` (first) and each column label
    to (N,) values. ``finite=False`` lets NaN through (a frame with nothing to report).
    ``metadata``: more ``key=value`` header lines, after ``inDegrees`` (OpenSim's
    ``TimeSeriesTable`` reads them as the table's metadata).

    Raises:
        ValueError: ``time`` is not the first column, columns differ in length, a label is
            empty or holds a tab or a line break, or a value is not finite.
    """
    labels = list(table)
    if not labels or labels[0] != "time":
        raise ValueError("the first column of a storage table is 'time'")
    for label in labels:
        if not label or any(c in label for c in "\t\r\n"):
            raise ValueError(f"column label {label!r}: empty or with a tab or line break")
    columns = [np.asarray(table[k], dtype=float).reshape(-1) for k in labels]
    n = len(columns[0])
    if any(len(c) != n for c in columns):
        raise ValueError("the columns of a storage table differ in length")
    data = np.column_stack(columns) if n else np.empty((0, len(labels)))
    if not np.all(np.isfinite(data) | (not finite and np.isnan(data))):
        raise ValueError("a storage table holds a non-finite value")
    lines = [
        name,
        "version=1",
        f"nRows={n}",
        f"nColumns={len(labels)}",
        f"inDegrees={'yes' if in_degrees else 'no'}",
        *(f"{k}={v}" for k, v in (metadata or {}).items()),
        "endheader",
        "\t".join(labels),
    ]
    lines += ["\t".join(repr(float(v)) for v in row) for row in data]
    return "\n".join(lines) + "\n"


def write_sto(
    path: str | Path,
    table: Mapping[str, npt.ArrayLike],
    *,
    in_degrees: bool,
    name: str = INVERSE_DYNAMICS_NAME,
    metadata: Mapping[str, str] | None = None,
) -> Path:
    """Write ``table`` (see :func:`sto_text`) to ``path`` atomically; return the path."""
    return write_text(path, sto_text(table, in_degrees=in_degrees, name=name, metadata=metadata))
