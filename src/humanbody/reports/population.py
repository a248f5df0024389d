"""The summary of a ``population`` dataset: distributions, correlations, the extremes'
percentiles, figures, and the chapter-2.6 surrogate trained at scale.

Everything is read back from the written Parquet dataset, one file at a time (exact statistics:
``workflows.dataset_scan``; a seeded sample for the figures and the surrogate: ``read_sample``),
so the report describes what is on disk. It goes to ``OUT/_report/``: a ``report.md``
beside the Parquet parts would be taken for one by dataset readers, which skip names that
start with ``_`` or ``.``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt
from matplotlib.figure import Figure

from humanbody.constants import POPULATION_SURROGATE_MIN_N
from humanbody.files import save_figure, write_rows, write_text
from humanbody.reports import style
from humanbody.spine.population import EXTREME_COLUMNS
from humanbody.spine.surrogate_scale import ScaleReport
from humanbody.spine.targets import TARGETS
from humanbody.workflows.dataset_scan import (
    ALL,
    QUANTILES,
    DatasetScan,
    dataset_files,
    histogram_bins,
    memory_parts,
    parquet_parts,
    scan_dataset,
    scan_parts,
)
from humanbody.workflows.population import PERCENTILES

if TYPE_CHECKING:
    from humanbody.reports._surrogate_aside import Aside

#: The report's folder inside the dataset folder (dataset readers skip a leading underscore).
REPORT_DIR = "_report"
#: Datasets of at least this many subjects get the surrogate-at-scale section
#: (``constants.POPULATION_SURROGATE_MIN_N``).
SURROGATE_MIN_N = POPULATION_SURROGATE_MIN_N
#: The report's sample: the extremes' binned medians and scatters and the surrogate at scale
#: are computed on a seeded random sample of at most this many subjects (``read_sample``), so
#: that the report's time and memory do not grow with the population; counts, histograms,
#: percentiles and Pearson's r use every subject (``everyone_statistics``).
REPORT_SAMPLE = 10_000
#: The extremes' scatters draw at most this many subjects of the report's sample (the caption
#: says how many).
SCATTER_SAMPLE = 2000
#: Seed of that sample (``numpy.random.default_rng``).
SCATTER_SEED = 0
#: The sample is drawn in this many batches, the sexes alternating, so neither covers the other.
SCATTER_BATCHES = 4
#: Bins of equal count along height or mass of each sex's median line.
MEDIAN_BINS = 12
#: Each sex's colour (Okabe-Ito), marker and line style: apart in colour, shape and dash.
SEX_STYLE: dict[str, dict[str, Any]] = {
    "female": {"color": style.PALETTE[1], "marker": "o", "linestyle": "-"},
    "male": {"color": style.PALETTE[0], "marker": "^", "linestyle": "--"},
}
#: The axis of each column the extremes are drawn against (``style.LABELS`` keys).
_AGAINST = {"height_m": "height", "mass_kg": "mass"}


def _numpy_columns(table: Any) -> dict[str, npt.NDArray]:
    """A pyarrow table's columns as numpy arrays, rows in subject order; ``sex`` (the hive
    partition's values) decoded from its few labels, no Python string per row."""
    order = np.argsort(table.column("subject").to_numpy(), kind="stable")
    return {name: _numpy(table.column(name))[order] for name in table.schema.names}


def _numpy(column: Any) -> npt.NDArray:
    import pyarrow as pa

    if pa.types.is_string(column.type):  # codes into its few labels
        enc = column.dictionary_encode().combine_chunks()
        labels = np.asarray(enc.dictionary.to_pylist(), dtype=str)
        return labels[enc.indices.to_numpy()]
    return column.to_numpy()


def _dataset(folder: str | Path) -> Any:
    import pyarrow.dataset as ds

    return ds.dataset(Path(folder), format="parquet", partitioning="hive")


def read_dataset(folder: str | Path) -> dict[str, npt.NDArray]:
    """Every column of a ``population`` dataset, rows in subject order.

    ``sex`` comes from the hive partitioning (``sex=female/``, ``sex=male/``).
    """
    return _numpy_columns(_dataset(folder).to_table())


def read_sample(
    folder: str | Path, size: int | None = None, seed: int | None = None
) -> tuple[dict[str, npt.NDArray], int]:
    """A seeded random sample of at most ``size`` (default ``REPORT_SAMPLE``) subjects of a
    ``population`` dataset, every column, rows in subject order; and the dataset's size.

    The rows are drawn by position without replacement (``numpy.random.default_rng(seed)``,
    default ``SCATTER_SEED``, over the rows of the dataset's files in sorted order, each
    file's row count from its footer), then read file by file, so that the memory is the
    sample's and one file's; a dataset no larger than ``size`` is read whole.
    """
    import pyarrow.parquet as pq

    parts = parquet_parts(dataset_files(folder))
    rows = [pq.ParquetFile(p.path).metadata.num_rows for p in parts]
    n = int(sum(rows))
    size = REPORT_SAMPLE if size is None else size
    chosen = None
    if n > size:
        rng = np.random.default_rng(SCATTER_SEED if seed is None else seed)
        chosen = np.sort(rng.choice(n, size, replace=False))
    pieces: list[dict[str, npt.NDArray]] = []
    start = 0
    for part, k in zip(parts, rows, strict=True):
        take = None if chosen is None else chosen[(chosen >= start) & (chosen < start + k)] - start
        start += k
        if take is not None and not len(take):
            continue
        table = pq.ParquetFile(part.path).read()
        cols = {name: table.column(name).to_numpy() for name in table.schema.names}
        if take is not None:
            cols = {name: v[take] for name, v in cols.items()}
        cols["sex"] = np.full(len(cols["subject"]), part.label)
        pieces.append(cols)
    if not pieces:
        raise ValueError(f"{folder}: no rows in the dataset")
    merged = {name: np.concatenate([p[name] for p in pieces]) for name in pieces[0]}
    order = np.argsort(merged["subject"], kind="stable")
    return {name: v[order] for name, v in merged.items()}, n


def everyone_statistics(folder: str | Path) -> DatasetScan:
    """Counts, means, standard deviations, percentiles, Pearson's r and the histograms of
    height and mass over every subject of a ``population`` dataset, overall and by sex, read
    one file at a time (``workflows.dataset_scan.scan_dataset``: exact, memory flat in the
    number of subjects; the answer ``_summary.json`` was computed from, when it was)."""
    return scan_dataset(dataset_files(folder), EXTREME_COLUMNS)


def percentile_rows(scan: DatasetScan) -> list[list[object]]:
    """One row per extreme and sex ("all", then each sex): n, min, the percentiles, max."""
    return [
        [name, _unit(name), label, g.n, *map(float, g.quantiles[name])]
        for name in EXTREME_COLUMNS
        for label, g in scan.groups.items()
    ]


def scan_correlations(scan: DatasetScan) -> dict[str, tuple[float, float]]:
    """Pearson r of each extreme with (height, mass), over all subjects of ``scan``."""
    everyone = scan.groups[ALL]
    return {name: (everyone.r(name, 0), everyone.r(name, 1)) for name in EXTREME_COLUMNS}


def _unit(name: str) -> str:
    return "N m" if name.startswith("tau") else "N"


def correlations(columns: dict[str, npt.NDArray]) -> dict[str, tuple[float, float]]:
    """Pearson r of each extreme with (height, mass), over all subjects."""
    return {
        name: (
            float(np.corrcoef(columns[name], columns["height_m"])[0, 1]),
            float(np.corrcoef(columns[name], columns["mass_kg"])[0, 1]),
        )
        for name in EXTREME_COLUMNS
    }


def _sex_style(sex: str) -> dict[str, Any]:
    """Colour, marker and line style of a sex (``SEX_STYLE``; others after them)."""
    if sex in SEX_STYLE:
        return SEX_STYLE[sex]
    i = 2 + sum(ord(c) for c in sex) % 4
    return {"color": style.PALETTE[i], "marker": style.MARKERS[i], "linestyle": style.LINESTYLES[i]}


def scatter_sample(n: int, size: int | None = None, seed: int | None = None) -> npt.NDArray:
    """Indices of the subjects a scatter draws: all ``n`` when ``n <= size``, else a random
    sample of ``size`` (default ``SCATTER_SAMPLE``) without replacement
    (``numpy.random.default_rng(seed)``, default ``SCATTER_SEED``), in random order either way
    (the drawing order interleaves the sexes)."""
    size = SCATTER_SAMPLE if size is None else size
    rng = np.random.default_rng(SCATTER_SEED if seed is None else seed)
    order = rng.permutation(n)
    return order[: min(n, size)]


def binned_medians(
    x: npt.NDArray, y: npt.NDArray, bins: int = MEDIAN_BINS, order: npt.NDArray | None = None
) -> tuple[npt.NDArray, npt.NDArray]:
    """Median x and median y in ``bins`` bins of equal count along ``x`` (every point);
    ``order``: ``x``'s stable argsort, when the caller has it (one sort for many ``y``)."""
    if order is None:
        order = np.argsort(x, kind="stable")
    parts = np.array_split(order, min(bins, max(len(x), 1)))
    parts = [p for p in parts if len(p)]
    return (
        np.array([np.median(x[p]) for p in parts]),
        np.array([np.median(y[p]) for p in parts]),
    )


def _sexes(columns: dict[str, npt.NDArray]) -> list[str]:
    return [str(s) for s in np.unique(columns["sex"])]


def distribution_caption(scan: DatasetScan) -> str:
    """The caption of ``distributions.png``."""
    counts = ", ".join(f"{s} {scan.groups[s].n:,}" for s in scan.labels)
    return (
        f"Every one of the {scan.n:,} subjects counted ({counts}); "
        "common bins across the sexes, each sex's histogram filled and outlined in its own line "
        "style, so both stay visible where they overlap"
    )


def distribution_figure(scan: DatasetScan) -> Figure:
    """Histograms of height and mass by sex (every subject counted, ``everyone_statistics``
    or ``scan_columns``; common bins across sexes)."""
    fig = style.figure(10, 4.4)
    for ax, name in zip(fig.subplots(1, 2), ("height_m", "mass_kg"), strict=True):
        edges, counts = scan.histograms[name]
        for sex in scan.labels:
            look = _sex_style(sex)
            # each bin's count as the weight of one value inside it: numpy's histogram again
            kwargs = {"bins": edges, "weights": counts[sex], "color": look["color"]}
            ax.hist(edges[:-1], histtype="stepfilled", alpha=0.25, **kwargs)
            ax.hist(
                edges[:-1],
                histtype="step",
                lw=1.6,
                linestyle=look["linestyle"],
                label=f"{sex} (n = {scan.groups[sex].n:,})",
                **kwargs,
            )
        key = _AGAINST[name]
        ax.set_xlabel(style.label(key))
        ax.set_ylabel(style.label("subjects"))
        style.title(ax, f"{key.replace('mass', 'body mass').capitalize()} by sex")
        style.grid(ax)
    style.legend_outside(fig)
    style.caption(fig, distribution_caption(scan))
    return fig


def scan_columns(columns: dict[str, npt.NDArray]) -> DatasetScan:
    """``everyone_statistics`` of a population held in memory (``sex``, ``height_m``,
    ``mass_kg`` and the extremes)."""
    return scan_parts(
        memory_parts(columns),
        EXTREME_COLUMNS,
        histograms=("height_m", "mass_kg"),
        bins=histogram_bins,
    )


def extremes_caption(columns: dict[str, npt.NDArray], n: int | None = None) -> str:
    """The caption of ``extremes_vs_height.png`` and ``extremes_vs_mass.png``: ``columns`` is
    the report's sample of a dataset of ``n`` subjects (default: the sample is the dataset)."""
    size = len(columns["sex"])
    n = size if n is None else n
    drawn = min(size, SCATTER_SAMPLE)
    sample = (
        f"{drawn:,} of the {n:,} subjects drawn, a random sample (NumPy default_rng, seed "
        f"{SCATTER_SEED})"
        if drawn < n
        else f"all {n:,} subjects drawn"
    )
    medians = (
        "over every subject"
        if size == n
        else f"over a random sample of {size:,} subjects (the points are its first {drawn:,})"
    )
    return (
        f"Points: {sample}, in random order so neither sex covers the other; "
        f"lines: the median of each sex in {MEDIAN_BINS} bins of equal count along the "
        f"horizontal axis, {medians}; "
        "r: Pearson's correlation over every subject, both sexes; "
        "extremes over the thesis's motion (each element 0 to 45 degrees in 1 s); "
        "torques: what the disturbing forces or the muscles supply beyond the springs"
    )


def extremes_figure(
    columns: dict[str, npt.NDArray],
    against: str,
    *,
    n: int | None = None,
    r: dict[str, tuple[float, float]] | None = None,
) -> Figure:
    """Each extreme against ``height_m`` or ``mass_kg``: a seeded random sample of at most
    ``SCATTER_SAMPLE`` subjects as small translucent markers (a marker shape per sex, drawn in
    random order), and each sex's binned median.

    ``columns`` is every subject, or the report's sample (``read_sample``) of a dataset of
    ``n`` subjects whose correlations over every subject are ``r`` (``correlations``; default:
    the sample's own).
    """
    x = columns[against]
    r = correlations(columns) if r is None else r
    which = 0 if against == "height_m" else 1
    sexes = _sexes(columns)
    drawn = scatter_sample(len(x))
    batches = np.array_split(drawn, SCATTER_BATCHES)
    # Each sex's subjects and their order along x, once for the twelve panels.
    where = {sex: np.flatnonzero(columns["sex"] == sex) for sex in sexes}
    order = {sex: np.argsort(x[w], kind="stable") for sex, w in where.items()}
    drawn_sex = columns["sex"][drawn]
    fig = style.figure(13, 12.5)
    axes = fig.subplots(4, 3, sharex=True)  # x labelled on the bottom row only
    # Rows: minimum and maximum of the forces, then of the torques; columns: elements 1-3.
    layout = [
        [f"{q}{i}_{e}" for i in (1, 2, 3)]
        for q, e in (("F", "min"), ("F", "max"), ("tau", "min"), ("tau", "max"))
    ]
    for k, (row, names) in enumerate(zip(axes, layout, strict=True)):
        for ax, name in zip(row, names, strict=True):
            y = columns[name]
            for part, sex_of in zip(
                batches, np.array_split(drawn_sex, SCATTER_BATCHES), strict=True
            ):
                for sex in sexes:  # alternate the sexes batch by batch: neither covers the other
                    idx = part[sex_of == sex]
                    look = _sex_style(sex)
                    ax.scatter(
                        x[idx],
                        y[idx],
                        s=7,
                        alpha=0.35,
                        linewidths=0,
                        color=look["color"],
                        marker=look["marker"],
                        rasterized=True,
                    )
            for sex in sexes:
                w = where[sex]
                mx, my = binned_medians(x[w], y[w], order=order[sex])
                look = _sex_style(sex)
                ax.plot(
                    mx,
                    my,
                    color=look["color"],
                    linestyle=look["linestyle"],
                    lw=2.2,
                    path_effects=[_outline()],
                )
            if k == len(layout) - 1:
                ax.set_xlabel(style.label(_AGAINST[against]), fontsize=8)
            ax.set_ylabel(style.label(name), fontsize=8)
            ax.tick_params(labelsize=7)
            style.title(ax, f"r = {r[name][which]:.3f}", fontsize=9)
            style.grid(ax)
    what = style.label(_AGAINST[against]).split(" [")[0]
    style.title(fig, f"Extremes of the spine's forces and torques against {what}, by sex")
    style.legend_outside(fig, *_sex_handles(sexes))
    style.caption(fig, extremes_caption(columns, n))
    return fig


def _outline() -> Any:
    """A white outline under a median line, so it reads over the points."""
    from matplotlib import patheffects

    return patheffects.withStroke(linewidth=3.2, foreground="white")


def _sex_handles(sexes: list[str]) -> tuple[list[Any], list[str]]:
    from matplotlib.lines import Line2D

    handles: list[Any] = []
    labels: list[str] = []
    for sex in sexes:
        look = _sex_style(sex)
        handles.append(
            Line2D([], [], ls="none", marker=look["marker"], color=look["color"], alpha=0.6)
        )
        labels.append(f"{sex}: subject")
        handles.append(Line2D([], [], color=look["color"], ls=look["linestyle"], lw=2.2))
        labels.append(f"{sex}: binned median")
    return handles, labels


def surrogate_caption(report: ScaleReport) -> str:
    """The caption of ``surrogate_scale.png``."""
    return (
        f"Left: percent error 100 |prediction - model| / |model| on {report.n_test:,} held-out "
        f"subjects (trained on {report.n_train:,}, seed {report.seed}), boxes: quartiles, "
        "whiskers: 1st-99th percentile, points beyond them drawn; "
        f"right: the thesis's protocol (11 subjects to train, 5 to test) repeated on "
        f"{len(report.protocol_network)} draws of 16 subjects, the largest of the 5 errors per "
        f"draw; dashed: the thesis's {report.thesis_max_error:g} % maximum; log scales"
    )


def surrogate_figure(report: ScaleReport) -> Figure:
    """Held-out error distribution per target (network, power law), and the 11/5 protocol's
    5-subject maxima against the thesis's 2.633 %."""
    fig = style.figure(12, 4.8)
    ax1, ax2 = fig.subplots(1, 2, width_ratios=(1.6, 1))
    pos = np.arange(len(report.targets))
    models = [
        ("network", report.network_error, -0.2, style.PALETTE[3], "////"),
        ("power law", report.baseline_error, 0.2, style.PALETTE[2], ""),
    ]
    handles: list[Any] = []
    from matplotlib.patches import Patch

    for name, err, shift, colour, hatch in models:
        parts = ax1.boxplot(
            [err[:, j] for j in range(err.shape[1])],
            positions=pos + shift,
            widths=0.35,
            whis=(1, 99),
            showfliers=True,
            flierprops={"markersize": 2, "markeredgecolor": colour},
            medianprops={"color": "black"},
            patch_artist=True,
        )
        for box in parts["boxes"]:
            box.set_facecolor(colour)
            box.set_alpha(0.7)
            box.set_hatch(hatch)
        handles.append(Patch(facecolor=colour, alpha=0.7, hatch=hatch, label=name))
    thesis = ax1.axhline(report.thesis_max_error, color="k", ls="--", lw=1)
    ax1.set_xticks(pos, [t.replace("_", " ") for t in report.targets])
    ax1.set_yscale("log")
    ax1.set_xlabel(style.label("surrogate_output"))
    ax1.set_ylabel(style.label("held_out_error"))
    style.title(ax1, f"Held-out error per output, {report.n_test:,} subjects")
    lo = max(min(report.protocol_network.min(), report.protocol_baseline.min()), 1e-3)
    hi = max(report.protocol_network.max(), report.protocol_baseline.max(), 3.0)
    bins = np.geomspace(lo, hi, 25)
    for (_, _, _, colour, hatch), values, ls in zip(
        models, (report.protocol_network, report.protocol_baseline), ("-", "--"), strict=True
    ):
        ax2.hist(values, bins=bins, histtype="stepfilled", alpha=0.3, color=colour, hatch=hatch)
        ax2.hist(values, bins=bins, histtype="step", lw=1.6, color=colour, linestyle=ls)
    ax2.axvline(report.thesis_max_error, color="k", ls="--", lw=1)
    ax2.set_xscale("log")
    ax2.set_xlabel(style.label("protocol_error"))
    ax2.set_ylabel(style.label("protocol_draws"))
    from matplotlib.ticker import MaxNLocator

    ax2.yaxis.set_major_locator(MaxNLocator(integer=True))
    style.title(ax2, "The thesis's protocol: train 11, test 5")
    for ax in (ax1, ax2):
        style.grid(ax)
    handles.append(thesis)
    labels = ["network", "power law", f"thesis's maximum, {report.thesis_max_error:g} %"]
    style.legend_outside(fig, handles, labels)
    style.caption(fig, surrogate_caption(report))
    return fig


def write_surrogate_scale(folder: Path, report: ScaleReport) -> list[Path]:
    """``surrogate_scale.csv`` (per target: max, p99 and median held-out error of each model)
    and ``surrogate_scale.png``."""
    folder.mkdir(parents=True, exist_ok=True)
    models = [("network", report.network_error), ("power_law", report.baseline_error)]
    if report.group_baseline_error is not None:
        models.append(("power_law_per_sex", report.group_baseline_error))
    rows = []
    for label, err in models:
        s = report.stats(err)
        rows += [
            [label, t, s["max"][j], s["p99"][j], s["median"][j]] for j, t in enumerate(TARGETS)
        ]
    csv = write_rows(
        folder / "surrogate_scale.csv",
        ["model", "target", "max_percent", "p99_percent", "median_percent"],
        rows,
    )
    png = save_figure(surrogate_figure(report), folder / "surrogate_scale.png")
    return [csv, png]


def _table(header: list[str], rows: list[list[object]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(str(c) for c in row) + " |" for row in rows])


def surrogate_markdown(report: ScaleReport) -> str:
    """The surrogate-at-scale comparison with the thesis's 2.633 %, as markdown."""
    net, base = report.stats(report.network_error), report.stats(report.baseline_error)
    header = ["model", *report.targets, "all"]
    rows = []
    for label, err, s in (
        ("network", report.network_error, net),
        ("power law", report.baseline_error, base),
    ):
        for stat in ("max", "p99", "median"):
            overall = {"max": err.max(), "p99": np.percentile(err, 99), "median": np.median(err)}
            rows.append([f"{label} {stat}", *(f"{v:.3f}" for v in s[stat]), f"{overall[stat]:.3f}"])
    group = ""
    if report.group_baseline_error is not None:
        g = report.group_baseline_error
        gs = report.stats(g)
        rows.append(
            ["power law per sex, max", *(f"{v:.3f}" for v in gs["max"]), f"{np.nanmax(g):.3f}"]
        )
        group = (
            f" A power law fitted per sex reaches {np.nanmax(g):.3f} % at most: within one sex "
            "the extremes are almost exactly a power law of height and mass, and most of both "
            "models' error comes from sex, which the thesis's inputs leave out."
        )
    pn, pb = report.protocol_network, report.protocol_baseline
    share = report.protocol_share_within_thesis()
    unconverged = (
        f" ({report.protocol_unconverged} of those small fits stopped before L-BFGS converged)"
        if report.protocol_unconverged
        else ""
    )
    return (
        f"Inputs height and mass, outputs {', '.join(report.targets)} (as in the thesis's "
        f"chapter 2.6). {report.n:,} subjects: the network and the power law trained on "
        f"{report.n_train:,}, tested on {report.n_test:,} held out (seed {report.seed}; "
        f"network fit {report.seconds:.2f} s, {report.network_iterations} L-BFGS iterations"
        + ("" if report.network_converged else ", not converged")
        + ").\n\nHeld-out percent error, 100 |prediction - model| / |model| [%]:\n\n"
        + _table(header, rows)
        + f"\n\n**Thesis: 2.633 % maximum on 5 test subjects. At scale:** the network's "
        f"maximum over {report.n_test:,} held-out subjects is {report.network_error.max():.3f} % "
        f"(99th percentile {np.percentile(report.network_error, 99):.3f} %, median "
        f"{np.median(report.network_error):.3f} %); the power law's "
        f"{report.baseline_error.max():.3f} %.{group}\n\n"
        f"The thesis's protocol repeated on {len(pn)} draws of 16 subjects from this population "
        f"(train 11, test 5){unconverged}: the network's 5-subject maximum has median "
        f"{np.median(pn):.3f} % (10th-90th percentile {np.percentile(pn, 10):.3f}-"
        f"{np.percentile(pn, 90):.3f} %), and is at most 2.633 % in {100 * share:.0f} % of the "
        f"draws; the power law's has median {np.median(pb):.3f} %. A 5-subject maximum is one "
        "draw from this wide distribution, not the error a large population shows."
    )


def _run_info(out: Path, run: object | None) -> dict:
    if run is not None:
        return dict(run.summary)  # type: ignore[attr-defined]
    path = out / "_summary.json"
    return json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {}


def _write_tables(
    scan: DatasetScan, sample: dict[str, npt.NDArray], n: int, folder: Path
) -> list[Path]:
    """The three figures, ``extreme_percentiles.csv`` and ``correlations.csv`` of a dataset of
    ``n`` subjects: ``scan``'s statistics, the extremes' figures drawn from ``sample``."""
    files = [save_figure(distribution_figure(scan), folder / "distributions.png")]
    r = scan_correlations(scan)
    for against in ("height_m", "mass_kg"):
        fig = extremes_figure(sample, against, n=n, r=r)
        files.append(save_figure(fig, folder / f"extremes_vs_{against.split('_')[0]}.png"))
    return [
        *files,
        write_rows(
            folder / "extreme_percentiles.csv",
            ["quantity", "unit", "sex", "n", "min", *(f"p{p}" for p in PERCENTILES), "max"],
            percentile_rows(scan),
        ),
        write_rows(
            folder / "correlations.csv",
            ["quantity", "r_height", "r_mass"],
            [[k, v[0], v[1]] for k, v in r.items()],
        ),
    ]


def write_tables(columns: dict[str, npt.NDArray], folder: Path) -> list[Path]:
    """The report's figures and CSVs of a population held in memory (every subject drawn
    and counted: no sample), as ``write_population_report`` writes them of a dataset."""
    return _write_tables(scan_columns(columns), columns, len(columns["sex"]), folder)


def _heading_lines(n: int, info: dict) -> list[str]:
    """The report's title, what the run did, and the subjects missing from it."""
    lines = [
        "# Population summary",
        "",
        f"{n:,} subjects in this dataset"
        + (f" of {info['subjects_asked']:,} asked" if "subjects_asked" in info else "")
        + (f"; population table {info['table']}, seed {info['seed']}" if "table" in info else "")
        + (
            f"; analysed on {info['workers']} Dask worker(s) in {info['seconds']:.3g} s"
            if "seconds" in info
            else ""
        )
        + ".",
    ]
    failed = info.get("failed_chunks") or []
    if failed:
        lines += [
            "",
            "**Missing subjects** (chunks that failed after their retries): "
            + "; ".join(
                f"{c['first_subject']}-{c['last_subject']} ({c['reason']})" for c in failed
            ),
        ]
    return lines


def _distribution_rows(scan: DatasetScan) -> list[list[object]]:
    """Per sex: n, height and mass (mean ± SD, p1-p99) and their correlation."""
    p1, p99 = QUANTILES.index(1.0), QUANTILES.index(99.0)
    rows: list[list[object]] = []
    for sex in scan.labels:
        g = scan.groups[sex]
        h, m = g.quantiles["height_m"], g.quantiles["mass_kg"]
        rows.append(
            [
                sex,
                f"{g.n:,}",
                f"{g.mean['height_m']:.4f} ± {g.std('height_m'):.4f}",
                f"{h[p1]:.3f}-{h[p99]:.3f}",
                f"{g.mean['mass_kg']:.2f} ± {g.std('mass_kg'):.2f}",
                f"{m[p1]:.1f}-{m[p99]:.1f}",
                f"{g.r('mass_kg', 0):.3f}",
            ]
        )
    return rows


def _statistics_lines(scan: DatasetScan, sample: dict[str, npt.NDArray], n: int) -> list[str]:
    """The sections Distributions, Correlations and Extremes' percentiles."""
    prc, corr = percentile_rows(scan), scan_correlations(scan)
    return [
        "",
        "## Distributions",
        "",
        _table(
            [
                "sex",
                "n",
                "height mean ± SD [m]",
                "height p1-p99 [m]",
                "mass mean ± SD [kg]",
                "mass p1-p99 [kg]",
                "r(height, mass)",
            ],
            _distribution_rows(scan),
        ),
        "",
        "![distributions](distributions.png)",
        "",
        f"*{distribution_caption(scan)}.*",
        "",
        "## Correlations",
        "",
        "Pearson r of each extreme with height and mass, all subjects "
        "([correlations.csv](correlations.csv)):",
        "",
        _table(
            ["quantity", "r with height", "r with mass"],
            [[k, f"{v[0]:.3f}", f"{v[1]:.3f}"] for k, v in corr.items()],
        ),
        "",
        "![extremes against height](extremes_vs_height.png)",
        "",
        "![extremes against mass](extremes_vs_mass.png)",
        "",
        f"*{extremes_caption(sample, n)}.*",
        "",
        "## Extremes' percentiles",
        "",
        "All subjects; by sex in [extreme_percentiles.csv](extreme_percentiles.csv). "
        "F in N, tau in N m.",
        "",
        _table(
            ["quantity", "min", *(f"p{p}" for p in PERCENTILES), "max"],
            [[r[0], *(f"{v:.4g}" for v in r[4:])] for r in prc if r[2] == "all"],
        ),
        "",
        "## Surrogate at scale (chapter 2.6)",
        "",
    ]


def _surrogate_section(report: ScaleReport, n: int, folder: Path) -> tuple[list[Path], list[str]]:
    """The surrogate trained at scale on the report's sample: its files and its section's
    lines."""
    files = write_surrogate_scale(folder, report)
    sample = (
        f"Trained and tested on a random sample of {report.n:,} of the {n:,} subjects "
        f"(`read_sample`, seed {SCATTER_SEED}), so that the report's time does not grow with the "
        "population. "
        if report.n < n
        else ""
    )
    return files, [
        sample + surrogate_markdown(report),
        "",
        "Per target: [surrogate_scale.csv](surrogate_scale.csv).",
        "",
        "![surrogate at scale](surrogate_scale.png)",
        "",
        f"*{surrogate_caption(report)}.*",
    ]


def write_population_report(
    out: str | Path,
    run: object | None = None,
    *,
    surrogate: bool | None = None,
    seed: int = 0,
    repeats: int | None = None,
    parallel: bool = True,
    aside: Aside | None = None,
) -> list[Path]:
    """Read the dataset in ``out``; write ``out/_report/`` (report.md, figures, CSVs).

    Counts, histograms, percentiles and correlations are over every subject, exact, read one
    file at a time (``everyone_statistics``; within ``population`` the pass ``_summary.json``
    was computed from, kept); the extremes' scatters and binned medians and the surrogate at
    scale are computed on the report's sample (``read_sample``, at most ``REPORT_SAMPLE``
    subjects), so that the report's time does not grow with the population but for those
    statistics (about 1 s a million subjects here) and its memory not at all. The surrogate is
    trained in a process of its own (``parallel``, the default; ``reports._surrogate_aside.
    Aside``) while this one draws the figures: the same numbers as in-process (the fits are
    seeded and single-threaded). (Handing it to the run's
    Dask workers saved under 10 % on 2 cores: a worker's event loop shares its GIL.)

    Args:
        out: A folder written by ``population`` (``run_population``).
        run: Its ``PopulationRun``; without it the run's facts come from ``_summary.json``.
        surrogate: Train the surrogate at scale; None: when the dataset holds at least
            ``SURROGATE_MIN_N`` subjects.
        seed: Seed of the surrogate's split and networks.
        repeats: Draws for the 11/5 protocol (default ``surrogate_scale.DEFAULT_REPEATS``).
        parallel: Train the surrogate in a process of its own while the figures are drawn.
        aside: That process, started earlier (``population`` starts it before the run, so that
            it imports scikit-learn while the workers compute); closed here in any case.

    Returns:
        The paths written, ``report.md`` last.
    """
    from humanbody.reports._surrogate_aside import Aside
    from humanbody.spine.surrogate_scale import DEFAULT_REPEATS
    from humanbody.workflows.spine import columns_surrogate  # scikit-learn: imported when fitted

    out = Path(out)
    folder = out / REPORT_DIR
    try:
        folder.mkdir(exist_ok=True)
        sample, n = read_sample(out)
        info = _run_info(out, run)
        if surrogate is None:
            surrogate = n >= SURROGATE_MIN_N
        repeats = DEFAULT_REPEATS if repeats is None else repeats
        if surrogate and parallel:
            aside = aside or Aside()
            aside.start(sample, seed, repeats)
        scan = everyone_statistics(out)
        files = _write_tables(scan, sample, n, folder)
        lines = _heading_lines(n, info) + _statistics_lines(scan, sample, n)
        if surrogate:
            report = aside.result() if aside is not None else None
            if report is None:
                report = columns_surrogate(sample, seed=seed, repeats=repeats)
    finally:
        if aside is not None:
            aside.close()
    if surrogate:
        written, section = _surrogate_section(report, n, folder)
        files += written
        lines += section
    else:
        lines.append(
            f"Skipped: {n:,} subjects, fewer than the {SURROGATE_MIN_N:,} this section needs "
            "(`humanbody surrogate` fits the thesis's 16-subject cohort)."
        )
    files.append(write_text(folder / "report.md", "\n".join(lines) + "\n"))
    return files
