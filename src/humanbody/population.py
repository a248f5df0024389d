"""Virtual populations: stature and mass by sex from a survey's means, SDs and correlation."""

from __future__ import annotations

import csv
import io
import math
import tomllib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
import numpy.typing as npt

from humanbody.exceptions import PopulationTableError
from humanbody.subject import HEIGHT_RANGE_M, MASS_RANGE_KG, Sex

DEFAULT_POPULATION = "ANSUR2_2012"
_FILES = {"ANSUR2_2012": "ansur2_2012"}
#: Draws beyond this many SDs from the mean are drawn again.
TRUNCATE_SD = 4.0
SEXES = ("female", "male", "both")
_COLUMNS = (
    "sex",
    "share",
    "height_mean_m",
    "height_sd_m",
    "mass_mean_kg",
    "mass_sd_kg",
    "height_mass_r",
)


@dataclass(frozen=True)
class SexDistribution:
    """Bivariate normal of stature and mass for one sex.

    Attributes:
        share: Share of the population [-].
        height_mean, height_sd: Stature mean and SD [m].
        mass_mean, mass_sd: Mass mean and SD [kg].
        r: Pearson correlation of stature and mass [-].
    """

    share: float
    height_mean: float
    height_sd: float
    mass_mean: float
    mass_sd: float
    r: float


@dataclass(frozen=True)
class PopulationTable:
    """A population's distributions by sex, with provenance."""

    key: str
    citation: str
    rows: dict[Sex, SexDistribution]


@dataclass(frozen=True)
class Population:
    """Sampled subjects: one entry per subject in each array.

    Attributes:
        ids: Subject numbers 0..n-1.
        sex: ``"female"``/``"male"`` per subject.
        height: Statures [m].
        mass: Masses [kg].
        seed: The seed drawn from.
        table: Key of the table.
    """

    ids: npt.NDArray[np.int64]
    sex: npt.NDArray[np.str_]
    height: npt.NDArray[np.float64]
    mass: npt.NDArray[np.float64]
    seed: int
    table: str

    def __len__(self) -> int:
        return len(self.ids)


def _number(src: str, row: int, rec: dict[str, str], name: str) -> float:
    text = rec.get(name)
    try:
        value = float(text)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise PopulationTableError(src, f"row {row} {name}", f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise PopulationTableError(src, f"row {row} {name}", f"{value} is not finite")
    return value


def parse_population_table(
    text: str, src: str, key: str = "", citation: str = ""
) -> PopulationTable:
    """Parse a distribution table (CSV with the columns of ``data/population/*.csv``).

    Raises:
        PopulationTableError: A column is missing, a value is not a number, an SD or mean is
            not positive, a share outside [0, 1], a correlation outside [-1, 1], a sex unknown
            or repeated, or no row.
    """
    reader = csv.DictReader(io.StringIO(text))
    missing = [c for c in _COLUMNS if c not in (reader.fieldnames or [])]
    if missing:
        raise PopulationTableError(src, "columns", f"missing {', '.join(missing)}")
    rows: dict[Sex, SexDistribution] = {}
    for row, rec in enumerate(reader, start=2):
        sex_text = (rec.get("sex") or "").strip()
        if sex_text not in ("female", "male"):
            raise PopulationTableError(
                src, f"row {row} sex", f"{sex_text!r}: expected female or male"
            )
        if Sex(sex_text) in rows:
            raise PopulationTableError(src, f"row {row} sex", f"{sex_text} given twice")
        v = {c: _number(src, row, rec, c) for c in _COLUMNS[1:]}
        for name in ("height_mean_m", "height_sd_m", "mass_mean_kg", "mass_sd_kg"):
            if v[name] <= 0:
                raise PopulationTableError(
                    src, f"row {row} {name}", f"{v[name]:g}: expected a number > 0"
                )
        if not 0 <= v["share"] <= 1:
            raise PopulationTableError(
                src, f"row {row} share", f"{v['share']:g}: expected a number in [0, 1]"
            )
        if not -1 <= v["height_mass_r"] <= 1:
            raise PopulationTableError(
                src,
                f"row {row} height_mass_r",
                f"{v['height_mass_r']:g}: expected a correlation in [-1, 1]",
            )
        rows[Sex(sex_text)] = SexDistribution(
            v["share"],
            v["height_mean_m"],
            v["height_sd_m"],
            v["mass_mean_kg"],
            v["mass_sd_kg"],
            v["height_mass_r"],
        )
    if not rows:
        raise PopulationTableError(src, "rows", "no distribution row")
    return PopulationTable(key or src, citation, rows)


def load_population(key: str = DEFAULT_POPULATION) -> PopulationTable:
    """A packaged population table (``data/population/``) with its sidecar's citation."""
    if key not in _FILES:
        raise PopulationTableError(key, "table", f"unknown; accepted: {', '.join(_FILES)}")
    base = resources.files("humanbody").joinpath("data/population")
    meta = tomllib.loads(base.joinpath(f"{_FILES[key]}.toml").read_text(encoding="utf-8"))
    text = base.joinpath(f"{_FILES[key]}.csv").read_text(encoding="utf-8")
    return parse_population_table(text, f"{_FILES[key]}.csv", meta["key"], meta["citation"])


def read_population_table(path: str | Path) -> PopulationTable:
    """A user's distribution table (CSV, the packaged tables' columns).

    Raises:
        PopulationTableError: The file cannot be read or a value is refused.
    """
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise PopulationTableError(str(path), "file", f"cannot be read ({err})") from None
    return parse_population_table(text, str(path))


def _draw(
    rng: np.random.Generator, d: SexDistribution, n: int
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """``n`` (height, mass) pairs of the truncated bivariate normal."""
    mean = np.array([d.height_mean, d.mass_mean])
    cov = np.array(
        [
            [d.height_sd**2, d.r * d.height_sd * d.mass_sd],
            [d.r * d.height_sd * d.mass_sd, d.mass_sd**2],
        ]
    )
    lo = np.maximum(
        mean - TRUNCATE_SD * np.sqrt(np.diag(cov)), [HEIGHT_RANGE_M[0], MASS_RANGE_KG[0]]
    )
    hi = np.minimum(
        mean + TRUNCATE_SD * np.sqrt(np.diag(cov)), [HEIGHT_RANGE_M[1], MASS_RANGE_KG[1]]
    )
    out = np.empty((0, 2))
    while len(out) < n:
        x = rng.multivariate_normal(mean, cov, size=max(n - len(out), 16), method="cholesky")
        out = np.vstack([out, x[np.all((x >= lo) & (x <= hi), axis=1)]])
    return out[:n, 0].copy(), out[:n, 1].copy()


#: Subjects drawn from one random stream: subject i belongs to block i // SAMPLE_BLOCK, whose
#: stream is ``SeedSequence(seed, spawn_key=(block,))``. Any range of subjects can then be drawn
#: alone (a Dask worker draws its own chunk) and gives the same subjects as the whole.
SAMPLE_BLOCK = 1000


@dataclass(frozen=True)
class PopulationPlan:
    """A population to draw: ``n`` subjects of ``table`` from ``seed``, block by block.

    ``draw(start, stop)`` gives subjects start..stop-1, equal to those of
    ``sample_population(n, ...)`` (same blocks, same streams), without drawing the others.
    """

    n: int
    sex: str
    seed: int
    table: PopulationTable

    def __len__(self) -> int:
        return self.n

    def draw(self, start: int = 0, stop: int | None = None) -> Population:
        """Subjects ``start`` .. ``stop - 1`` (default: all)."""
        stop = self.n if stop is None else min(stop, self.n)
        first, last = start // SAMPLE_BLOCK, (stop - 1) // SAMPLE_BLOCK
        parts = [self._block(k) for k in range(first, last + 1)]
        labels = np.concatenate([p[0] for p in parts])
        height = np.concatenate([p[1] for p in parts])
        mass = np.concatenate([p[2] for p in parts])
        cut = slice(start - first * SAMPLE_BLOCK, stop - first * SAMPLE_BLOCK)
        return Population(
            np.arange(start, stop),
            labels[cut].astype(str),
            height[cut].copy(),
            mass[cut].copy(),
            self.seed,
            self.table.key,
        )

    def _block(self, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Sexes, statures and masses of block ``k`` (its own stream)."""
        n = min(SAMPLE_BLOCK, self.n - k * SAMPLE_BLOCK)
        rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(k,)))
        tab = self.table
        if self.sex == "both":
            sexes = [s for s in (Sex.FEMALE, Sex.MALE) if s in tab.rows]
            shares = np.array([tab.rows[s].share for s in sexes])
            pick = rng.choice(len(sexes), size=n, p=shares / shares.sum())
            labels = np.array([str(s) for s in sexes])[pick]
        else:
            labels = np.full(n, self.sex)
        height, mass = np.empty(n), np.empty(n)
        for s in np.unique(labels):
            where = labels == s
            height[where], mass[where] = _draw(rng, tab.rows[Sex(s)], int(where.sum()))
        return labels, height, mass


def population_plan(
    n: int,
    *,
    sex: str = "both",
    seed: int = 0,
    table: str | PopulationTable = DEFAULT_POPULATION,
) -> PopulationPlan:
    """What ``sample_population`` would draw, checked, without drawing it.

    Raises:
        PopulationTableError: ``n`` < 1, ``sex`` unknown, or the table lacks the sex asked for.
    """
    if not (isinstance(n, int) and n >= 1):
        raise PopulationTableError("population", "n", f"{n!r}: expected an integer >= 1")
    if sex not in SEXES:
        raise PopulationTableError("population", "sex", f"{sex!r}: expected one of {SEXES}")
    tab = load_population(table) if isinstance(table, str) else table
    if sex == "both":
        sexes = [s for s in (Sex.FEMALE, Sex.MALE) if s in tab.rows]
        if sum(tab.rows[s].share for s in sexes) <= 0:
            raise PopulationTableError(tab.key, "share", "all shares are 0")
    elif Sex(sex) not in tab.rows:
        raise PopulationTableError(tab.key, "sex", f"the table has no {sex} row")
    return PopulationPlan(n, sex, seed, tab)


def sample_population(
    n: int,
    *,
    sex: str = "both",
    seed: int = 0,
    table: str | PopulationTable = DEFAULT_POPULATION,
) -> Population:
    """``n`` subjects' statures and masses, reproducible from ``seed``.

    With ``sex="both"`` each subject's sex is drawn with the table's shares. Subjects are drawn
    in blocks of ``SAMPLE_BLOCK``, each from its own stream of ``seed``
    (``PopulationPlan.draw`` draws any range alone, with the same result).

    Raises:
        PopulationTableError: ``n`` < 1, ``sex`` unknown, or the table lacks the sex asked for.
    """
    return population_plan(n, sex=sex, seed=seed, table=table).draw()


__all__ = [
    "DEFAULT_POPULATION",
    "SAMPLE_BLOCK",
    "Population",
    "PopulationPlan",
    "PopulationTable",
    "SexDistribution",
    "load_population",
    "parse_population_table",
    "population_plan",
    "read_population_table",
    "sample_population",
]
