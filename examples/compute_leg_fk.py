"""Forward kinematics of the leg along a knee-flexion trajectory, checked against the thesis.

Run: python examples/compute_leg_fk.py [--output-dir DIR]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import humanbody as hb
from humanbody.checks import thesis_angles
from humanbody.thesis import matrices as thesis


def main(argv: list[str] | None = None) -> dict[str, float]:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--output-dir", type=Path, default=Path("out/examples"))
    parser.add_argument("--no-show", action="store_true", help="accepted for uniformity")
    args = parser.parse_args(argv)
    args.output_dir.mkdir(parents=True, exist_ok=True)

    # Describe the subject and build the leg.
    # The thesis variant: its 2-DoF hip (the default leg has the 3-DoF hip of a gait lab).
    chain = hb.build_leg(hb.Subject(height=1.80, mass=78.0), variant="thesis")  # [m], [kg]
    robot = hb.load_model(chain)

    # A trajectory: the knee flexes from 0 to 90 degrees (flexion is positive, 0..135) in 1 s.
    t = np.linspace(0.0, 1.0, 11)  # [s]
    knee = np.radians(90.0) * t  # [rad]
    q = robot.configuration(knee[:, None], ("knee_flexion_r",))

    # The effector in the world (z up) for the CSV, and in thesis_0 (the thesis's O_0) to
    # compare with the thesis's corrected H_6^0 at the thesis's angles of the same
    # configurations (its knee angle is minus ours, its ankle's zero is ours + 90 deg).
    world = hb.frame_poses(robot, q, ["effector"])["effector"]
    local = hb.frame_poses(robot, q, ["effector"], relative_to="thesis_0")["effector"]
    lengths = [chain.length(n) for n in ("femur", "tibia", "foot")]
    h60 = np.array(
        [thesis.product(thesis.leg_corrected(a, *lengths)) for a in thesis_angles(robot, q)]
    )
    position = float(np.abs(local[:, :3, 3] - h60[:, :3, 3]).max())  # [m]
    rotation = float(np.abs(local[:, :3, :3] - h60[:, :3, :3]).max())  # [-]

    out = args.output_dir / "leg_fk.csv"
    np.savetxt(
        out,
        np.column_stack([t, np.degrees(knee), world[:, :3, 3]]),
        delimiter=",",
        header="t,knee_flexion_deg,effector_x,effector_y,effector_z",
        comments="",
    )
    print(
        f"wrote {out}; max |Pinocchio - H_6^0|: position {position:.2e} m, rotation {rotation:.2e}"
    )
    return {"position": position, "rotation": rotation}


if __name__ == "__main__":
    main()
