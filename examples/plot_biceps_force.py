"""Biceps brevis contractile force and elbow moments over elbow flexion (thesis chapter 4.5).

Run: python examples/plot_biceps_force.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import humanbody as hb


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples/biceps"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)

    # Describe the subject.
    subject = hb.Subject(height=1.80, mass=80.0)  # [m], [kg]

    # Elbow 0 -> 160 deg in 1 s with full activation, De Groote curves, F_max 500 N.
    result = hb.analyse_biceps(subject, model="degroote", fmax=500.0, activation=1.0)

    # Write the CSVs and figures.
    hb.write_biceps(result, args.output_dir)
    print(
        f"peak contractile force {result.state.contractile.max():.1f} N, peak static elbow "
        f"moment {result.static_moment.max():.1f} N m; wrote {args.output_dir}"
    )
    return {
        "peak_contractile_N": float(result.state.contractile.max()),
        "peak_static_moment_Nm": float(result.static_moment.max()),
    }


if __name__ == "__main__":
    main()
