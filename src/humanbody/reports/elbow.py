"""Files and figures of the seven-muscle elbow analysis (issue 14)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from humanbody.anthropometry import arm26_moment_arms_opensim
from humanbody.body import Chain
from humanbody.files import save_figure, write_rows
from humanbody.muscle.elbow import ElbowResult, moment_arm_table

#: Angles of ``moment_arms.csv`` [deg]: the elbow's range in steps of 1 deg.
TABLE_ANGLES = np.arange(0.0, 161.0, 1.0)


def arm26_reference(chain: Chain) -> dict[str, np.ndarray]:
    """OpenSim's arm26 elbow moment arms, scaled by ``chain``'s humerus over arm26's 0.2904 m."""
    ref = arm26_moment_arms_opensim()
    scale = chain.length("humerus") / 0.2904
    return {k: (v if k == "angle" else v * scale) for k, v in ref.items()}


def elbow_figures(
    res: ElbowResult, table: tuple[np.ndarray, np.ndarray], reference: dict[str, np.ndarray] | None
) -> dict[str, Figure]:
    """Moment arms (with OpenSim's arm26 values when given), forces and activations, moments."""
    angles, arms = table
    fig = Figure(figsize=(8, 5), layout="constrained")
    ax = fig.add_subplot()
    for i, name in enumerate(res.names):
        (line,) = ax.plot(angles, arms[:, i] * 1000, label=name)
        if reference is not None and name in reference:
            ax.plot(reference["angle"], reference[name] * 1000, "o", color=line.get_color(), ms=4)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("elbow flexion [deg]")
    ax.set_ylabel("moment arm [mm] (flexion +)")
    ax.set_title(
        "Elbow moment arms\nlines: humanbody; dots: OpenSim 4.6 on arm26, scaled to the humerus"
    )
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    figs = {"moment_arms.png": fig}
    t = res.motion.t
    fig = Figure(figsize=(8, 6), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    for i, name in enumerate(res.names):
        top.plot(t, res.forces[:, i], label=name)
        bottom.plot(t, res.activations[:, i], label=name)
    top.set_ylabel("tendon force [N]")
    bottom.set_ylabel("activation [-]")
    bottom.set_xlabel("t [s]")
    reserve = f", reserve actuator {res.reserve:g} N m" if res.reserve is not None else ""
    top.set_title(
        f"Static optimisation, {res.tendon} tendon, {res.hand_load:g} N in the hand{reserve}"
    )
    top.legend(fontsize=8, ncol=2)
    for a in (top, bottom):
        a.grid(True, alpha=0.3)
    figs["forces_activations.png"] = fig
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.add_subplot()
    ax.plot(res.angle_deg, res.torque_id, label="inverse dynamics (dynamic)")
    ax.plot(res.angle_deg, res.torque_muscles, "--", label="sum of muscle moments")
    if res.reserve is not None and res.torque_reserve is not None:
        ax.plot(
            res.angle_deg,
            res.torque_reserve,
            "-.",
            label=f"reserve actuator (optimal torque {res.reserve:g} N m)",
        )
    ax.plot(res.angle_deg, res.capacity_flexion, ":", label="flexors at full activation")
    ax.plot(res.angle_deg, res.capacity_extension, ":", label="extensors at full activation")
    ax.set_xlabel("elbow flexion [deg]")
    ax.set_ylabel("elbow moment [N m]")
    ax.set_title("Elbow moment against the muscles' capacity")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    figs["moments_capacity.png"] = fig
    return figs


def write_elbow(
    res: ElbowResult, outdir: Path, reference: dict[str, np.ndarray] | None = None
) -> list[Path]:
    """Write ``moment_arms.csv``, ``forces.csv`` and the figures into ``outdir``.

    ``reference``: OpenSim's arm26 moment arms by muscle name (and ``"angle"``), drawn as dots.
    """
    outdir.mkdir(parents=True, exist_ok=True)
    table = moment_arm_table(res.chain, TABLE_ANGLES)
    names = res.names
    written = [
        write_rows(
            outdir / "moment_arms.csv",
            ["elbow_flexion_deg", *[f"{n}_moment_arm_m" for n in names]],
            [[float(a), *row] for a, row in zip(table[0], table[1].tolist(), strict=True)],
        )
    ]
    written.append(write_forces(res, outdir / "forces.csv"))
    for name, fig in elbow_figures(res, table, reference).items():
        written.append(save_figure(fig, outdir / name))
    return written


def write_forces(res: ElbowResult, path: Path) -> Path:
    """``forces.csv``: t, each muscle's force and activation, the ID and muscle torques (and the
    reserve's, when the analysis has one)."""
    names = res.names
    header = ["t"]
    for n in names:
        header += [f"{n}_N", f"{n}_activation"]
    header += ["elbow_torque_id_Nm", "elbow_torque_muscles_Nm"]
    reserve = res.torque_reserve if res.reserve is not None else None
    if reserve is not None:
        header.append("elbow_torque_reserve_Nm")
    rows = []
    for k in range(len(res.motion.t)):
        row: list[float] = [float(res.motion.t[k])]
        for i in range(len(names)):
            row += [float(res.forces[k, i]), float(res.activations[k, i])]
        row += [float(res.torque_id[k]), float(res.torque_muscles[k])]
        rows.append([*row, float(reserve[k])] if reserve is not None else row)
    return write_rows(path, header, rows)
