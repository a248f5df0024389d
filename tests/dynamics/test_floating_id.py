"""A moving subject from IK to ID (issue 21, item 4): markers of a known moving leg, in a lab,
through ``ik --floating-base`` and ``id --loads`` with a lab-frame force at the foot, against
OpenSim's ``InverseDynamicsSolver`` on the exported ``.osim`` (FreeJoint) with the true motion
and the same force as an OpenSim ``ExternalForce``."""

from __future__ import annotations

import csv

import numpy as np
import pinocchio as pin
import pytest

from humanbody.dynamics.inverse import ROOT_RESIDUALS
from tests._cli import assert_bad_input, run_main

#: The trial: 40 frames at 50 Hz. Every coordinate is a polynomial of degree <= 5 in time, which
#: the quintic spline of ``id`` differentiates exactly; the load's force and point are linear in
#: time, which OpenSim's ExternalForce (GCV splines) and our linear interpolation both reproduce.
RATE, FRAMES = 50.0, 40
T = np.arange(FRAMES) / RATE


def _poly(c0: float, c1: float, c2: float, c3: float = 0.0) -> tuple[np.ndarray, ...]:
    """Values, first and second derivatives of c0 + c1 t + c2 t^2 + c3 t^5 at ``T``."""
    t = T
    return (
        c0 + c1 * t + c2 * t**2 + c3 * t**5,
        c1 + 2 * c2 * t + 5 * c3 * t**4,
        2 * c2 + 20 * c3 * t**3,
    )


#: Base x, y, z [m] and roll, pitch, yaw [rad]: walking forward along the lab's x, swaying.
BASE = [
    _poly(0.2, 1.2, 0.3, -0.2),
    _poly(-0.05, 0.1, -0.2, 0.3),
    _poly(0.93, 0.02, -0.05, 0.1),
    _poly(0.05, -0.2, 0.3, 0.2),
    _poly(-0.04, 0.15, -0.1, -0.3),
    _poly(0.3, 0.4, -0.3, 0.5),
]
#: Joint angles [rad].
JOINTS = {
    "hip_adduction_r": _poly(0.05, -0.1, 0.1, 0.1),
    "hip_flexion_r": _poly(0.4, -1.0, 0.2, 0.5),
    "knee_flexion_r": _poly(0.2, 1.5, -1.0, 0.2),
    "ankle_inversion_r": _poly(0.02, 0.05, -0.05),
    "ankle_dorsiflexion_r": _poly(0.1, -0.3, 0.2, -0.2),
    "toe_extension_r": _poly(0.0, 0.2, -0.1),
}
#: The lab-frame force on the foot [N] and its point [m] (rows: value at t = 0, rate per s).
FORCE = np.array([[40.0, -15.0, 600.0], [-60.0, 10.0, -150.0]])


def _rpy_omega(rpy: np.ndarray, rate: np.ndarray) -> np.ndarray:
    """Angular velocity in world axes of R = Rz(yaw) Ry(pitch) Rx(roll), written out."""
    _, p, y = rpy
    ex = np.array([np.cos(y) * np.cos(p), np.sin(y) * np.cos(p), -np.sin(p)])
    ey = np.array([-np.sin(y), np.cos(y), 0.0])
    return rate[0] * ex + rate[1] * ey + rate[2] * np.array([0.0, 0.0, 1.0])


def _truth(robot):
    """Free-flyer q (N, nq) of the true motion, and per frame the world rotation, angular
    velocity and acceleration (world axes) of the root."""
    n = robot.model.nq
    q = np.tile(pin.neutral(robot.model), (FRAMES, 1))
    rpy = np.column_stack([b[0] for b in BASE[3:]])
    rate = np.column_stack([b[1] for b in BASE[3:]])
    rate2 = np.column_stack([b[2] for b in BASE[3:]])
    omega, domega = np.empty((FRAMES, 3)), np.empty((FRAMES, 3))
    h = 1e-5
    for k in range(FRAMES):
        rot = pin.rpy.rpyToMatrix(*rpy[k])
        q[k, :7] = pin.SE3ToXYZQUAT(pin.SE3(rot, np.array([b[0][k] for b in BASE[:3]])))
        omega[k] = _rpy_omega(rpy[k], rate[k])
        # omega' by a central difference of the analytic omega (error ~1e-10 rad/s^2)
        plus = _rpy_omega(rpy[k] + h * rate[k] + h * h / 2 * rate2[k], rate[k] + h * rate2[k])
        minus = _rpy_omega(rpy[k] - h * rate[k] + h * h / 2 * rate2[k], rate[k] - h * rate2[k])
        domega[k] = (plus - minus) / (2 * h)
    for name, (value, _, _) in JOINTS.items():
        q[:, robot.model.joints[robot.model.getJointId(name)].idx_q] = value
    assert q.shape == (FRAMES, n)
    return q, omega, domega


def _write_trc(path, names, xyz):
    """An OpenSim TRC file of (N, M, 3) positions [m]."""
    m = len(names)
    lines = [
        f"PathFileType\t4\t(X/Y/Z)\t{path.name}",
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
        "\tOrigNumFrames",
        f"{RATE:g}\t{RATE:g}\t{FRAMES}\t{m}\tm\t{RATE:g}\t1\t{FRAMES}",
        "Frame#\tTime\t" + "\t\t\t".join(names) + "\t\t\t",
        "\t\t" + "\t".join(f"{a}{i + 1}" for i in range(m) for a in "XYZ"),
        "",
    ]
    for k in range(FRAMES):
        values = "\t".join(repr(float(v)) for v in xyz[k].ravel())
        lines.append(f"{k + 1}\t{float(T[k])!r}\t{values}")
    path.write_text("\n".join(lines) + "\n")


@pytest.fixture(scope="module")
def trial(tmp_path_factory):
    """The leg (fixed root and --floating-base), the trial's TRC and loads, the true motion."""
    from humanbody.model.pinocchio import load_model
    from humanbody.motion.ik import MarkerModel, marker_set_path, read_marker_set

    tmp = tmp_path_factory.mktemp("floating")
    urdf, free = tmp / "leg.urdf", tmp / "leg_free.urdf"
    build = ["build", "leg", "--height", "1.78", "--mass", "72"]
    assert run_main([*build, "-o", urdf])[0] == 0
    assert run_main([*build, "--floating-base", "-o", free])[0] == 0
    robot = load_model(free)
    markers = MarkerModel(robot, read_marker_set(marker_set_path("leg"), robot))
    q, _, _ = _truth(robot)
    xyz = np.empty((FRAMES, len(markers.frames), 3))
    foot = np.empty((FRAMES, 3))
    for k in range(FRAMES):
        xyz[k] = markers.positions(q[k])
        foot[k] = markers.data.oMf[markers.model.getFrameId("foot")].translation
    _write_trc(tmp / "trial.trc", markers.marker_set.names, xyz)
    # The centre of pressure moves along the foot: from 5 cm behind the ankle at t = 0.
    point = np.array([foot[0] + [-0.05, 0.0, -0.05], (foot[-1] - foot[0]) / T[-1]])
    force = FORCE[0] + np.outer(T, FORCE[1])
    cop = point[0] + np.outer(T, point[1])
    rows = [
        "\t".join(repr(float(v)) for v in (t, *f, *p, 0.0, 0.0, 0.0))
        for t, f, p in zip(T, force, cop, strict=True)
    ]
    labels = "time\tgrf_vx\tgrf_vy\tgrf_vz\tgrf_px\tgrf_py\tgrf_pz\tgrf_mx\tgrf_my\tgrf_mz"
    header = f"grf\nversion=1\nnRows={FRAMES}\nnColumns=10\ninDegrees=no\nendheader\n{labels}\n"
    (tmp / "grf.mot").write_text(header + "\n".join(rows) + "\n")
    (tmp / "loads.toml").write_text(
        'datafile = "grf.mot"\n[loads.right_grf]\napplied_to_body = "foot"\n'
        'force_expressed_in_body = "ground"\npoint_expressed_in_body = "ground"\n'
        'force_identifier = "grf_v"\npoint_identifier = "grf_p"\ntorque_identifier = "grf_m"\n'
    )
    return {"dir": tmp, "urdf": urdf, "free": free, "robot": robot, "q": q}


def _read_csv(path):
    """Header and values of a CSV, up to ik's fit columns (rms_error_m, ...)."""
    rows = list(csv.reader(path.read_text().splitlines()))
    n = rows[0].index("rms_error_m") if "rms_error_m" in rows[0] else len(rows[0])
    return rows[0][:n], np.array([[float(v) for v in r[:n]] for r in rows[1:] if r])


def _ik_id(trial, urdf, name):
    """``ik --floating-base`` then ``id --loads`` on ``urdf``, once per name: the paths of the
    angles and moments CSVs, and id's stderr."""
    runs = trial.setdefault("runs", {})
    if name in runs:
        return runs[name]
    tmp = trial["dir"]
    angles = tmp / f"{name}.csv"
    argv = ["ik", urdf, "--markers", tmp / "trial.trc", "--floating-base", "-o", angles]
    status, _, err = run_main(argv)
    assert status == 0, err
    out = tmp / f"{name}_id.csv"
    argv = ["id", urdf, "--angles", angles, "--loads", tmp / "loads.toml", "-o", out]
    status, _, err = run_main(argv)
    assert status == 0, err
    runs[name] = angles, out, err
    return runs[name]


def _opensim_id(trial):
    """OpenSim's InverseDynamicsSolver on the exported .osim at the true states, the load as
    an ExternalForce read from the same .mot: (N, nv) in our columns' order (residuals in
    world axes at the root's origin, then the joints)."""
    osim = pytest.importorskip("opensim")
    from humanbody.checks import opensim_speed_index
    from humanbody.interop.osim import OSIM_FREE_COORDINATES, freejoint_coordinates

    tmp, robot = trial["dir"], trial["robot"]
    model_file = tmp / "leg_free.osim"
    status, _, err = run_main(["export", trial["free"], "--format", "osim", "-o", model_file])
    assert status == 0, err
    model = osim.Model(str(model_file))
    data = osim.Storage(str(tmp / "grf.mot"))
    grf = osim.ExternalForce()
    grf.setName("right_grf")
    grf.set_applied_to_body("foot")
    grf.set_force_expressed_in_body("ground")
    grf.set_point_expressed_in_body("ground")
    grf.set_force_identifier("grf_v")
    grf.set_point_identifier("grf_p")
    grf.set_torque_identifier("grf_m")
    grf.setDataSource(data)
    model.addForce(grf)
    state = model.initSystem()
    coords = model.getCoordinateSet()
    names = [*OSIM_FREE_COORDINATES, *robot.joint_names]
    index = opensim_speed_index(model, state, names)
    solver = osim.InverseDynamicsSolver(model)
    q, omega, domega = _truth(robot)
    free = freejoint_coordinates(q[:, :7])
    out = np.empty((FRAMES, robot.model.nv))
    for k in range(FRAMES):
        state.setTime(float(T[k]))
        u = np.r_[omega[k], [b[1][k] for b in BASE[:3]]]
        du = np.r_[domega[k], [b[2][k] for b in BASE[:3]]]
        udot = osim.Vector(robot.model.nv, 0.0)
        for i, name in enumerate(OSIM_FREE_COORDINATES):
            coords.get(name).setValue(state, float(free[k, i]), False)
            coords.get(name).setSpeedValue(state, float(u[i]))
            udot.set(index[name], float(du[i]))
        for name, (value, rate, rate2) in JOINTS.items():
            coords.get(name).setValue(state, float(value[k]), False)
            coords.get(name).setSpeedValue(state, float(rate[k]))
            udot.set(index[name], float(rate2[k]))
        model.realizeAcceleration(state)
        tau = solver.solve(state, udot).to_numpy()
        # FreeJoint: moment (rx, ry, rz) then force (tx, ty, tz), world axes, root origin.
        out[k, :3] = [tau[index[n]] for n in OSIM_FREE_COORDINATES[3:]]
        out[k, 3:6] = [tau[index[n]] for n in OSIM_FREE_COORDINATES[:3]]
        out[k, 6:] = [tau[index[n]] for n in robot.joint_names]
    return out


def test_ik_to_id_on_a_moving_leg_equals_opensim(trial):
    """``ik --floating-base`` recovers the moving base; ``id`` reads its base_* columns,
    applies the lab-frame force to the moving foot and reports the root's residuals: equal to
    OpenSim's inverse dynamics of the true motion on the exported model to 1e-6 relative in
    the interior; the same from the fixed-root URDF (ik and id add the free root)."""
    angles, out, err = _ik_id(trial, trial["free"], "free")
    header, fitted = _read_csv(angles)
    base = [header.index(c) for c in ("base_tx", "base_ty", "base_tz")]
    assert np.abs(fitted[:, base] - np.column_stack([b[0] for b in BASE[:3]])).max() < 1e-7
    assert "id: root residuals: peak force" in err and "% of body weight" in err
    cols, ours = _read_csv(out)
    robot = trial["robot"]
    assert tuple(cols[1:7]) == ROOT_RESIDUALS
    assert cols[7:] == list(robot.joint_names)
    ref = _opensim_id(trial)
    interior = slice(3, FRAMES - 3)
    scale = np.abs(ref[interior]).max(axis=0)
    error = np.abs(ours[interior, 1:] - ref[interior]).max(axis=0) / scale
    assert error.max() < 1e-6, dict(zip(cols[1:], error, strict=True))
    knee = cols.index("knee_flexion_r") - 1
    assert scale[knee] > 20.0  # N m: the force acts on the moving foot, not one at the origin
    # The fixed-root URDF: ik --floating-base and id add the free root; the same numbers.
    _, out_fixed, _ = _ik_id(trial, trial["urdf"], "fixed")
    cols_fixed, fixed = _read_csv(out_fixed)
    assert cols_fixed == cols
    np.testing.assert_allclose(fixed, ours, rtol=0, atol=1e-6 * np.abs(ours).max())


def test_a_lab_frame_load_far_from_its_body_is_refused(trial):
    """Without the base pose the leg stays at the origin, a metre from the lab-frame force:
    refused, naming the load, the distance and the frame."""
    tmp = trial["dir"]
    header, fitted = _read_csv(_ik_id(trial, trial["free"], "free")[0])
    joints = list(trial["robot"].joint_names)
    keep = [0, *(header.index(j) for j in joints)]
    rows = [",".join(repr(float(v)) for v in r) for r in fitted[:, keep]]
    (tmp / "no_base.csv").write_text(",".join(["t", *joints]) + "\n" + "\n".join(rows) + "\n")
    argv = ["id", trial["urdf"], "--angles", tmp / "no_base.csv", "--loads", tmp / "loads.toml"]
    result = run_main(argv)
    assert_bad_input(result, "right_grf")
    assert " m from every link of body 'foot'" in result[2] and "frame 1 (t = 0 s)" in result[2]
    assert "need the base pose: `ik --floating-base`" in result[2]
    # With the base pose, a force 2 m away is another body's (a plate under the other foot).
    lines = (tmp / "grf.mot").read_text().splitlines()
    end = lines.index("endheader") + 2
    moved = [r.split("\t") for r in lines[end:]]
    for cells in moved:
        cells[4] = repr(float(cells[4]) + 2.0)  # grf_px
    (tmp / "far.mot").write_text("\n".join(lines[:end] + ["\t".join(c) for c in moved]) + "\n")
    toml = (tmp / "loads.toml").read_text().replace('"grf.mot"', '"far.mot"')
    (tmp / "far.toml").write_text(toml)
    argv = ["id", trial["urdf"], "--angles", _ik_id(trial, trial["free"], "free")[0]]
    result = run_main([*argv, "--loads", tmp / "far.toml"])
    assert_bad_input(result, "right_grf")
    assert "a plate under another foot or body (--platform-body, applied_to_body)" in result[2]


def test_opensim_freejoint_columns_give_the_same_moments_and_a_partial_base_is_refused(trial):
    """The base as OpenSim's IK writes our export's FreeJoint (base_rx, base_ry, base_rz,
    base_tx, ...; ``interop.osim.freejoint_coordinates``) gives what ik's base_roll... give; a base
    without all six columns is refused, not dropped, even with --skip-unknown-columns."""
    from humanbody.interop.osim import OSIM_FREE_COORDINATES, freejoint_coordinates
    from humanbody.motion.trajectory import BASE_COLUMNS

    tmp = trial["dir"]
    angles, out, _ = _ik_id(trial, trial["free"], "free")
    header, fitted = _read_csv(angles)
    joints = list(trial["robot"].joint_names)
    free = freejoint_coordinates(fitted[:, [header.index(c) for c in BASE_COLUMNS]])
    table = np.column_stack([fitted[:, [header.index(c) for c in ["t", *joints]]], free])
    rows = [",".join(repr(float(v)) for v in r) for r in table]
    opensim = tmp / "opensim_base.csv"
    opensim.write_text(",".join(["t", *joints, *OSIM_FREE_COORDINATES]) + "\n" + "\n".join(rows))
    moments = tmp / "opensim_base_id.csv"
    argv = ["id", trial["free"], "--angles", opensim, "--loads", tmp / "loads.toml"]
    assert run_main([*argv, "-o", moments])[0] == 0
    expected = _read_csv(out)[1]
    np.testing.assert_allclose(
        _read_csv(moments)[1], expected, rtol=0, atol=1e-9 * np.abs(expected).max()
    )
    # fk places the floating model by the same columns: the effector where the truth has it.
    status, text, _ = run_main(["fk", trial["free"], "--angles", angles])
    assert status == 0
    robot = trial["robot"]
    data = robot.model.createData()
    pin.framesForwardKinematics(robot.model, data, trial["q"][5])
    row = [float(v) for v in text.splitlines()[6].split(",")[1:4]]
    assert (
        np.abs(np.array(row) - data.oMf[robot.frame_id(robot.default_frame)].translation).max()
        < 1e-7
    )
    partial = tmp / "partial.csv"
    partial.write_text("\n".join(r.rsplit(",", 1)[0] for r in opensim.read_text().splitlines()))
    argv = ["id", trial["urdf"], "--angles", partial, "--skip-unknown-columns"]
    assert_bad_input(run_main(argv), "base_tz: missing: a floating base's pose needs all six")


def test_residuals_of_a_model_lighter_than_its_subject_say_what_they_carry():
    """A free leg of a 72.6 kg subject: the residual line says the model is the leg's mass
    (Pinocchio's total) of the subject's, which the residuals carry the rest of; a model of
    its own mass says nothing of it."""
    from pathlib import Path

    from humanbody.dynamics.inverse import residual_summary, rnea, with_free_root
    from humanbody.model.pinocchio import load_model

    models = Path(__file__).resolve().parents[2] / "models" / "urdf"
    robot = with_free_root(load_model(models / "leg_default.urdf"))
    q = np.tile(pin.neutral(robot.model), (3, 1))
    zero = np.zeros((3, robot.model.nv))
    tau = rnea(robot, q, zero, zero)
    leg = pin.computeTotalMass(robot.model)
    line = residual_summary(robot, q, tau, (0, 0, -9.81), mass=72.6)
    assert f"the model is {leg:.3g} kg of the subject's 72.6 kg" in line
    assert "the model is" not in residual_summary(robot, q, tau, (0, 0, -9.81))
