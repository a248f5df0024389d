"""Effector trajectories of the thesis's 2-, 4- and 6-DoF arm and leg cases (PNG + CSV).

Run: python examples/plot_thesis_cases.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import humanbody as hb


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples/cases"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)

    # Describe the subject.
    subject = hb.Subject(height=1.75, mass=75.0, name="cases")  # [m], [kg]

    # Run every case and write its CSV and figure.
    lines = hb.write_thesis_cases(subject, args.output_dir)
    for line in lines:
        print(line)
    return {"lines": lines}


if __name__ == "__main__":
    main()
