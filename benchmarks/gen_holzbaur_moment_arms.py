"""Regenerate data/anthropometry/holzbaur_moment_arms_opensim.csv from MoBL-ARMS (not a test).

Usage: python benchmarks/gen_holzbaur_moment_arms.py PATH/MOBL_ARMS_fixed_41.osim

MoBL-ARMS 4.1 (Saul et al. 2015) is the dynamic version of Holzbaur et al. (2005)'s upper-limb
model; Holzbaur's own file is not in OpenSim's models repository. OpenSim 4.6 computes each
muscle's ``elbow_flexion`` moment arm (GeometryPath.computeMomentArm: via points, conditional
and moving points and every wrap object active) at elbow flexion 0..130 deg in steps of 10,
with the shoulder at neutral (elv_angle, shoulder_elv, shoulder_rot = 0: arm at the side) and
the forearm at pro_sup = 0. The shoulder girdle's coupled coordinates follow their constraints
(Coordinate.setValue enforces them). The last column, ``BRD_nowrap``, is BRD with its elbow
ellipsoid (Elbow_BIC_BRD) removed, the path humanbody models.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import opensim as osim

MUSCLES = ("BIClong", "BICshort", "BRA", "BRD", "TRIlong", "TRIlat", "TRImed")
NEUTRAL = {"elv_angle": 0.0, "shoulder_elv": 0.0, "shoulder_rot": 0.0, "pro_sup": 0.0}
ANGLES = range(0, 131, 10)


def _arms(model: osim.Model, names: tuple[str, ...]) -> list[list[float]]:
    state = model.initSystem()
    coords = model.getCoordinateSet()
    for name, value in NEUTRAL.items():
        coords.get(name).setValue(state, value)
    elbow = coords.get("elbow_flexion")
    table = []
    for deg in ANGLES:
        elbow.setValue(state, math.radians(deg))
        model.realizePosition(state)
        table.append(
            [
                model.getMuscles().get(m).getGeometryPath().computeMomentArm(state, elbow)
                for m in names
            ]
        )
    return table


def main(path: str) -> None:
    arms = _arms(osim.Model(path), MUSCLES)
    bare = osim.Model(path)
    wraps = bare.getMuscles().get("BRD").getGeometryPath().updWrapSet()
    while wraps.getSize():
        wraps.remove(0)
    nowrap = _arms(bare, ("BRD",))
    lines = [
        "elbow_flexion_deg,"
        + ",".join(f"{m}_moment_arm_m" for m in MUSCLES)
        + ",BRD_nowrap_moment_arm_m"
    ]
    lines += [
        f"{deg}," + ",".join(repr(a) for a in [*row, *bare_row])
        for deg, row, bare_row in zip(ANGLES, arms, nowrap, strict=True)
    ]
    out = (
        Path(__file__).parents[1]
        / "src/humanbody/data/anthropometry/holzbaur_moment_arms_opensim.csv"
    )
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
