"""The finite-element arm of thesis 4.3: biceps head forces over elbow flexion, with fits.

Run: python examples/compute_fem_arm.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import humanbody as hb


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples/fem"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)

    # Describe the subject and build its 3-DoF arm (the attachment points come from it).
    chain = hb.build_arm3(hb.Subject(height=1.70, mass=65.0, sex=hb.Sex.FEMALE))  # [m], [kg]

    # 16-136 deg in 10-deg steps with the thesis's loads (25 N forearm, 150 N in the hand).
    options = hb.FemOptions(forearm_weight=25.0, hand_load=150.0)  # [N]
    results = hb.fem_sweep(chain, options=options)

    # Write forces, fits, cross-checks and figures.
    hb.write_fem(chain, results, options, args.output_dir)
    peak = max(results, key=lambda r: r.forces["short"])
    print(
        f"short head peaks at {peak.forces['short']:.1f} N at {peak.angle_deg:g} deg; "
        f"wrote {args.output_dir}"
    )
    return {"peak_short_N": peak.forces["short"], "peak_angle_deg": peak.angle_deg}


if __name__ == "__main__":
    main()
