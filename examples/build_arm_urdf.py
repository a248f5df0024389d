"""Build a subject-specific arm URDF, load it in Pinocchio and check its mass.

Run: python examples/build_arm_urdf.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import humanbody as hb


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)
    args.output_dir.mkdir(parents=True, exist_ok=True)

    # Describe the subject: a measured humerus overrides the estimate from height.
    subject = hb.Subject(
        height=1.68,
        mass=62.0,
        sex=hb.Sex.FEMALE,  # [m], [kg]
        lengths={"humerus": 0.30},
        name="example",
    )  # [m]

    # Build the chain and write the URDF.
    chain = hb.build_arm(subject)
    path = hb.write(chain, args.output_dir / "arm_example.urdf")

    # Load it and compare the model mass with the chain's.
    robot = hb.load_model(path)
    model_mass = sum(inertia.mass for inertia in robot.model.inertias)  # [kg]
    print(f"wrote {path}: {robot.model.nq} joints {robot.joint_names}")
    print(
        f"arm mass {model_mass:.4f} kg (chain {chain.total_mass:.4f} kg), "
        f"humerus {chain.length('humerus')} m, hand {chain.length('hand'):.4f} m"
    )
    return {
        "urdf": path,
        "joints": robot.joint_names,
        "mass": model_mass,
        "chain_mass": chain.total_mass,
        "humerus": chain.length("humerus"),
        "hand": chain.length("hand"),
    }


if __name__ == "__main__":
    main()
