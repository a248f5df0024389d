"""Regenerate data/population/ansur2_2012.csv from the ANSUR II public data files (not a test).

Usage: python benchmarks/gen_ansur2_population.py FEMALE.csv MALE.csv

FEMALE.csv and MALE.csv: "ANSUR II FEMALE Public.csv" and "ANSUR II MALE Public.csv".

The two files are the public release of the 2012 U.S. Army anthropometric survey (Gordon et al.
2014); they are not shipped with humanbody. Per sex: the number of subjects, the mean and the
sample SD (n - 1) of ``stature`` (mm) and of ``weightkg`` (tenths of a kilogram: 855 = 85.5 kg),
and the Pearson correlation of the two; the share is the sex's count over both files' count.
Prints each file's SHA-256 and the check of the weight unit against the self-reported
``Weightlbs``.
"""

from __future__ import annotations

import csv
import hashlib
import sys
from pathlib import Path

import numpy as np

LB_KG = 0.45359237


def _columns(path: str) -> dict[str, np.ndarray]:
    with open(path, encoding="latin-1", newline="") as f:
        rows = list(csv.DictReader(f))
    names = {k.lower(): k for k in rows[0]}  # one release spells it SubjectId, another subjectid
    return {
        c: np.array([float(r[names[c]]) for r in rows])
        for c in ("stature", "weightkg", "weightlbs")
    }


def main(female: str, male: str) -> None:
    stats = {}
    for sex, path in (("female", female), ("male", male)):
        c = _columns(path)
        h, w = c["stature"] / 1000.0, c["weightkg"] / 10.0
        lbs = c["weightlbs"][c["weightlbs"] > 0]
        print(
            f"{sex}: {Path(path).name} sha256 {hashlib.sha256(Path(path).read_bytes()).hexdigest()}"
            f"; n {len(h)}; weightkg / 10 mean {w.mean():.2f} kg against self-reported"
            f" {lbs.mean() * LB_KG:.2f} kg"
        )
        stats[sex] = (
            len(h),
            h.mean(),
            h.std(ddof=1),
            w.mean(),
            w.std(ddof=1),
            np.corrcoef(h, w)[0, 1],
        )
    total = sum(s[0] for s in stats.values())
    lines = ["sex,share,height_mean_m,height_sd_m,mass_mean_kg,mass_sd_kg,height_mass_r"]
    for sex, (n, hm, hs, wm, ws, r) in stats.items():
        lines.append(f"{sex},{n / total:.4f},{hm:.4f},{hs:.4f},{wm:.2f},{ws:.2f},{r:.3f}")
    out = Path(__file__).parents[1] / "src/humanbody/data/population/ansur2_2012.csv"
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
