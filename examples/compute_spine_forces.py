"""Head-neck-spine torques and disturbing forces for one subject over the thesis's motion.

Run: python examples/compute_spine_forces.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np

import humanbody as hb


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)
    args.output_dir.mkdir(parents=True, exist_ok=True)

    # Describe the subject and build the spine with limiting springs.
    subject = hb.Subject(height=1.70, mass=68.0, sex=hb.Sex.FEMALE)  # [m], [kg]
    chain = hb.build_spine(subject, stiffness=(800.0, 400.0, 150.0))  # [N/m]

    # The thesis's motion: every element 0 -> 45 deg from the vertical (absolute angles) in 1 s
    # (minimum jerk, 1 kHz), then the analysis.
    motion = hb.spine_motion((45.0, 45.0, 45.0), duration=1.0, rate=1000.0)
    result = hb.analyse_spine(chain, motion)

    # Save and summarise.
    out = args.output_dir / "spine_forces.csv"
    np.savetxt(
        out,
        np.column_stack([motion.t, result.tau, result.forces]),
        delimiter=",",
        header="t,tau1,tau2,tau3,F1,F2,F3",
        comments="",
    )
    print(
        f"wrote {out}; F1 from {result.forces[:, 0].min():.1f} to "
        f"{result.forces[:, 0].max():.1f} N, F3 from {result.forces[:, 2].min():.1f} to "
        f"{result.forces[:, 2].max():.1f} N"
    )
    return {
        "F1_min": float(result.forces[:, 0].min()),
        "F1_max": float(result.forces[:, 0].max()),
        "F3_min": float(result.forces[:, 2].min()),
        "F3_max": float(result.forces[:, 2].max()),
    }


if __name__ == "__main__":
    main()
