"""Neural-network validation of the spine model on the illustrative cohort (thesis 2.6).

Run: python examples/validate_spine_surrogate.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import humanbody as hb


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples/surrogate"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)
    args.output_dir.mkdir(parents=True, exist_ok=True)

    # Read the shipped cohort (illustrative input, not measurements) and run the built-in motion.
    cohort = hb.read_cohort(hb.illustrative_cohort_path())
    summaries = hb.run_cohort(cohort, hb.spine_motion())

    # Train on 11 subjects, test on 5, compare with the power-law baseline.
    report = hb.fit_surrogate(*hb.surrogate_inputs(summaries), seed=0)
    hb.write_surrogate(args.output_dir, report)
    print(
        f"max test error {report.test_percent_error.max():.3f} %; leave-one-out MLP "
        f"{report.loo_mlp.mean():.3f} %, power law {report.loo_baseline.mean():.3f} %"
    )
    return {
        "max_test_percent": float(report.test_percent_error.max()),
        "loo_mlp_percent": float(report.loo_mlp.mean()),
        "loo_power_law_percent": float(report.loo_baseline.mean()),
    }


if __name__ == "__main__":
    main()
