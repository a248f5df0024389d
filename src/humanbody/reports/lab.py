"""The tables of ``humanbody fk`` and ``id`` (``workflows.lab``): CSV text for stdout, a CSV or
Parquet file, and OpenSim's inverse-dynamics storage file."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy.typing as npt

from humanbody.exceptions import MissingExtra
from humanbody.files import csv_columns, write_columns, write_parquet
from humanbody.reports.sto import write_sto
from humanbody.workflows.lab import FkRun, IdRun

#: Rows per Parquet row group of ``-o OUT.parquet`` (each group's table is held at a time).
PARQUET_ROWS = 1 << 17


def _fk_table(run: FkRun) -> tuple[list[str], list[npt.NDArray]]:
    return (
        ["t", *[f"{f}_{c}" for f in run.frames for c in "xyz"]],
        [run.t, *[run.positions[f][:, c] for f in run.frames for c in range(3)]],
    )


def fk_csv(run: FkRun) -> str:
    """``t`` and each frame's ``FRAME_x``, ``FRAME_y``, ``FRAME_z`` [m], as CSV text."""
    return csv_columns(*_fk_table(run))


def id_csv(run: IdRun) -> str:
    """``t`` and each generalised force, as CSV text."""
    return csv_columns(["t", *run.names], [run.t, *run.columns])


def write_table(path: str | Path, header: Sequence[str], columns: Sequence[npt.NDArray]) -> Path:
    """Equal-length float columns as ``path``: Parquet (float64 columns, through pyarrow) when
    it ends in ``.parquet``, else CSV (as :func:`~humanbody.files.csv_columns`), streamed.

    Raises:
        MissingExtra: A ``.parquet`` path without pyarrow installed.
    """
    path = Path(path)
    if path.suffix.lower() != ".parquet":
        return write_columns(path, header, columns)
    n = len(columns[0]) if columns else 0
    blocks = ([c[k : k + PARQUET_ROWS] for c in columns] for k in range(0, max(n, 1), PARQUET_ROWS))
    written = write_parquet(path, header, blocks)
    if written is None:
        raise MissingExtra("pyarrow", "lab", "-o OUT.parquet")
    return written


def write_fk(run: FkRun, path: str | Path) -> Path:
    """:func:`fk_csv`'s table as ``path`` (CSV, or Parquet: :func:`write_table`)."""
    return write_table(path, *_fk_table(run))


def write_id(run: IdRun, path: str | Path) -> Path:
    """:func:`id_csv`'s table as ``path`` (CSV, or Parquet: :func:`write_table`)."""
    return write_table(path, ["t", *run.names], [run.t, *run.columns])


def _sto_name(run: IdRun, name: str) -> str:
    """OpenSim's inverse-dynamics column of a generalised force: ``<coordinate>_moment`` or
    ``_force``."""
    if name.endswith(("_force", "_moment")):
        return name  # the floating root's residuals are named so already
    model = run.robot.model
    joint = model.joints[model.getJointId(name)]
    return f"{name}_{'force' if 'Prismatic' in joint.shortname() else 'moment'}"


def write_id_sto(run: IdRun, path: str | Path) -> Path:
    """The generalised forces as OpenSim's inverse-dynamics ``.sto`` (``time`` first); divided
    by a body mass (``id --per-kg``), the header says so: ``units=N m/kg, N/kg`` and
    ``body_mass_kg``."""
    table = {"time": run.t} | {
        _sto_name(run, n): c for n, c in zip(run.names, run.columns, strict=True)
    }
    meta = None
    if run.mass is not None:
        meta = {"units": "N m/kg, N/kg", "body_mass_kg": f"{run.mass:g}"}
    return write_sto(path, table, in_degrees=False, metadata=meta)
