"""The leg in meshcat, animated through the thesis's 6-DoF case, saved as an offline HTML page.

Run: python examples/show_leg_in_meshcat.py [--output-dir DIR]
(For a live viewer instead: humanbody view models/urdf/leg_default.urdf --angles ANGLES.csv)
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

    # Describe the subject and build the leg.
    robot = hb.load_model(hb.build_leg(hb.Subject(height=1.80, mass=78.0)))  # [m], [kg]

    # Ten positions that rise and return to rest, 0.3 s apart.
    _, q = hb.rise_and_return(robot, hb.THESIS_CASES["leg"][6])
    t = 0.3 * np.arange(len(q))  # [s]

    # Write the page (scene + animation, opens offline in any browser).
    page = hb.export_model_html(robot, args.output_dir / "leg.html", q, t)
    print(f"wrote {page} ({page.stat().st_size // 1024} kB)")
    return {"page": page, "positions": len(q)}


if __name__ == "__main__":
    main()
