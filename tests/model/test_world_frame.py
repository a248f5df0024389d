"""Models stand in a z-up world: anatomical zero, thesis_0, sides, floating base (issue 12, 1).

References are independent of the model code: MuJoCo's ``mj_inverse`` on the same URDF text,
hand statics, the thesis's corrected matrices (``humanbody.thesis``), and the reflection
y -> -y applied to the right model's frames.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from humanbody.dynamics.inverse import rnea, root_residuals
from humanbody.dynamics.kinematics import frame_poses, frame_positions
from humanbody.model.builders import BUILDERS, build_arm3, build_leg, thesis_options
from humanbody.model.pinocchio import load_model
from humanbody.model.urdf import read_metadata, to_string
from humanbody.muscle.biceps import analyse_biceps, with_loads
from humanbody.thesis import matrices as thesis
from tests._cli import assert_bad_input, run_main
from tests.subjects import adult_male_50th

G = 9.81
SIDED = ("arm", "arm3", "leg")


@pytest.fixture(autouse=True)
def _mujoco_logs_elsewhere(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)


def _mujoco_inverse(text: str, qpos=None) -> np.ndarray:
    m = mujoco.MjModel.from_xml_string(text)
    d = mujoco.MjData(m)
    if qpos is not None:
        d.qpos[:] = qpos
    mujoco.mj_inverse(m, d)
    return d.qfrc_inverse.copy()


@pytest.mark.parametrize(
    ("kind", "side"),
    [("arm", "right"), ("arm", "left"), ("arm3", "right"), ("arm3", "left"), ("spine", None)],
)
def test_hanging_arm_and_upright_spine_need_no_torque_at_zero(kind, side):
    """Default gravity (0, 0, -9.81): RNEA and MuJoCo give 0 at every joint of the zero pose."""
    kw = {} if side is None else {"side": side}
    chain = BUILDERS[kind](adult_male_50th(), **kw)
    robot = load_model(chain)
    z = np.zeros((1, robot.model.nv))
    tau = rnea(robot, np.zeros((1, robot.model.nq)), z, z)[0]
    assert np.abs(tau).max() < 1e-12
    assert np.abs(_mujoco_inverse(to_string(chain))).max() < 1e-12


@pytest.mark.parametrize("side", ["right", "left"])
def test_standing_leg_holds_the_forward_foot(side):
    """Leg at zero: the foot points forward; hip, knee and ankle hold its weight's moment.

    Hand statics: foot mass m_f at d_f in front of the ankle, the toe link's virtual mass at
    l_foot / 2: tau = g (m_f d_f + m_t l_foot / 2), dorsiflexing at the ankle, flexing at the
    hip (positive), extending at the knee (negative: flexion is positive); MuJoCo agrees.
    """
    chain = build_leg(adult_male_50th(), side=side)
    robot = load_model(chain)
    links = {link.name: link for link in chain.links}
    m_f, d_f = links["foot"].inertial.mass, links["foot"].inertial.com[0]
    m_t = links["toes"].inertial.mass
    expected = G * (m_f * d_f + m_t * chain.length("foot") / 2)
    z = np.zeros((1, robot.model.nq))
    tau = rnea(robot, z, z, z)[0]
    names = robot.joint_names
    sfx = "_r" if side == "right" else "_l"
    for j, sign in (("hip_flexion", 1), ("knee_flexion", -1), ("ankle_dorsiflexion", 1)):
        assert tau[names.index(j + sfx)] == pytest.approx(sign * expected, rel=1e-12)
    for j in ("hip_adduction", "hip_rotation", "ankle_inversion", "toe_extension"):
        assert abs(tau[names.index(j + sfx)]) < 1e-12
    np.testing.assert_allclose(_mujoco_inverse(to_string(chain)), tau, atol=1e-12)
    toe = frame_positions(robot, z, ["effector", "ankle"])
    np.testing.assert_allclose(toe["effector"][0] - toe["ankle"][0], [chain.length("foot"), 0, 0])


#: thesis_0's axes in the world (columns x0, y0, z0), from the anatomy (docs/models.md).
THESIS_AXES = {
    "arm": [[0, 1, 0], [0, 0, -1], [-1, 0, 0]],  # x0 down, y0 forward, z0 right
    "leg": [[0, 0, 1], [0, 1, 0], [-1, 0, 0]],  # x0 down, y0 left, z0 forward
    "spine": np.eye(3),
}


@pytest.mark.parametrize("kind", ["arm", "arm3", "leg", "spine"])
def test_thesis_0_axes_and_the_anatomical_zero(kind):
    robot = load_model(BUILDERS[kind](adult_male_50th()))
    q0 = np.zeros((1, robot.model.nq))
    pose = frame_poses(robot, q0, ["thesis_0", "effector"])
    axes = THESIS_AXES.get(kind, THESIS_AXES["arm"])
    np.testing.assert_allclose(pose["thesis_0"][0][:3, :3], axes, atol=1e-15)
    np.testing.assert_allclose(pose["thesis_0"][0][:3, 3], 0.0)
    tip = pose["effector"][0][:3, 3]
    if kind == "spine":
        assert tip[2] > 0.5 and abs(tip[0]) < 1e-15
    elif kind == "leg":
        assert tip[2] < -0.8 and tip[0] > 0.2  # toes forward at ankle height
    else:
        assert tip[2] < -0.3 and np.abs(tip[:2]).max() < 1e-15  # hanging


def test_ankle_offset_is_written_and_limits_are_about_the_standing_foot():
    chain = build_leg(adult_male_50th())
    text = to_string(chain)
    assert '<thesis_offset joint="ankle_dorsiflexion_r" rad="1.5707963267948966" />' in text
    assert '<thesis_offset joint="knee_flexion_r" rad="0.0" sign="-1.0" />' in text
    meta = read_metadata(text)
    assert meta.thesis_offsets == {"knee_flexion_r": 0.0, "ankle_dorsiflexion_r": math.pi / 2}
    assert meta.thesis_signs == {"knee_flexion_r": -1.0, "ankle_dorsiflexion_r": 1.0}
    robot = load_model(chain)
    lo, hi = np.degrees(robot.limits("ankle_dorsiflexion_r"))
    # the gait leg: RajagopalLaiUhlrich2023's range, which running stays within (Hamner's run:
    # 33 deg); the thesis variant: AAOS's passive 20 deg
    assert (lo, hi) == pytest.approx((-50, 50))
    thesis = load_model(build_leg(adult_male_50th(), variant="thesis"))
    assert np.degrees(thesis.limits("ankle_dorsiflexion_r")) == pytest.approx((-50, 20))


def test_positive_dorsiflexion_lifts_the_toes_and_positive_flexion_moves_forward():
    leg = load_model(build_leg(adult_male_50th()))
    q = leg.configuration([[0.3]], ("ankle_dorsiflexion_r",))
    assert frame_positions(leg, q, ["effector"])["effector"][0, 2] > -0.86 + 0.05
    for side in ("right", "left"):
        # Knee flexion is positive on both sides (issue 12): it swings the ankle backwards.
        leg = load_model(build_leg(adult_male_50th(), side=side))
        sfx = "_r" if side == "right" else "_l"
        # The gait leg hyperextends to 10 deg (gait2392's knee_angle); the thesis's does not.
        assert np.degrees(leg.limits(f"knee_flexion{sfx}")) == pytest.approx((-10, 135))
        thesis_leg = load_model(build_leg(adult_male_50th(), side=side, variant="thesis"))
        assert np.degrees(thesis_leg.limits(f"knee_flexion{sfx}")) == pytest.approx((0, 135))
        q = leg.configuration([[math.pi / 2]], (f"knee_flexion{sfx}",))
        at = frame_positions(leg, q, ["ankle", "knee"])
        ankle, knee = at["ankle"][0], at["knee"][0]
        assert ankle[0] < -0.4 and ankle[2] == pytest.approx(knee[2], abs=1e-12)
    for side in ("right", "left"):
        arm = load_model(build_arm3(adult_male_50th(), side=side))
        sfx = "_r" if side == "right" else "_l"
        q = arm.configuration([[math.pi / 2]], (f"elbow_flexion{sfx}",))
        assert frame_positions(arm, q, ["effector"])["effector"][0, 0] > 0.04


@pytest.mark.parametrize("kind", SIDED)
def test_left_is_the_mirror_image_of_right_at_the_same_angles(kind):
    """Every frame of the left model is the right one's reflected through y = 0 (frames as
    M F D with M = diag(1, -1, 1) and D the reflection in the frame's own axes)."""
    right = load_model(BUILDERS[kind](adult_male_50th()))
    left = load_model(BUILDERS[kind](adult_male_50th(), side="left"))
    assert all(n.endswith("_r") for n in right.joint_names)
    assert [n[:-2] + "_l" for n in right.joint_names] == list(left.joint_names)
    rng = np.random.default_rng(3)
    lo, hi = right.model.lowerPositionLimit, right.model.upperPositionLimit
    q = rng.uniform(lo, hi, (50, right.model.nq))
    frames = [f.name for f in right.model.frames if f.type == pin.FrameType.BODY]
    pr, pl = frame_positions(right, q, frames), frame_positions(left, q, frames)
    for f in frames:
        np.testing.assert_allclose(pl[f], pr[f] * [1, -1, 1], atol=1e-15)


@pytest.mark.parametrize(("kind", "mirror"), [("arm", (1, 1, -1)), ("leg", (1, -1, 1))])
def test_left_model_against_the_mirrored_thesis_product(kind, mirror):
    """Left effector in its thesis_0 = D H_6^0(theta) D, theta = sign * ours + offset (the
    thesis variant of the leg)."""
    chain = BUILDERS[kind](adult_male_50th(), side="left", **thesis_options(kind))
    robot = load_model(chain)
    _, corrected, names = thesis.CHAINS[kind]
    lengths = [chain.length(n) for n in names]
    offsets, signs = np.zeros(6), np.ones(6)
    for joint, rad in robot.metadata.thesis_offsets.items():
        offsets[robot.joint_names.index(joint)] = rad
        signs[robot.joint_names.index(joint)] = robot.metadata.thesis_signs[joint]
    d = np.diag([*mirror, 1.0])
    rng = np.random.default_rng(4)
    qs = rng.uniform(robot.model.lowerPositionLimit, robot.model.upperPositionLimit, (100, 6))
    poses = frame_poses(robot, qs, ["effector"], relative_to="thesis_0")["effector"]
    for q, pose in zip(qs, poses, strict=True):
        h = d @ thesis.product(corrected(signs * q + offsets, *lengths)) @ d
        np.testing.assert_allclose(pose, h, atol=1e-12)


def test_biceps_static_moments_are_those_of_the_thesis_frame():
    """Default gravity in the world = (9.81, 0, 0) in thesis_0: the same static moments as a
    model whose thesis_0 is the world, under the thesis-frame gravity."""
    subject = adult_male_50th()
    chain = build_arm3(subject)
    res = analyse_biceps(subject, chain=chain, duration=1.0, rate=1000.0)
    flat = dataclasses.replace(
        chain,
        joints=tuple(
            dataclasses.replace(j, rpy=(0.0, 0.0, 0.0)) if j.child == "thesis_0" else j
            for j in chain.joints
        ),
    )

    robot = load_model(with_loads(flat))
    q = robot.configuration(res.motion.q, res.motion.joints)
    z = np.zeros((len(q), 3))
    old = rnea(robot, q, z, z, gravity=(G, 0.0, 0.0))[:, 2]
    np.testing.assert_allclose(res.static_moment, old, rtol=1e-12, atol=1e-12)


def test_floating_base_matches_mujoco_free_joint():
    """RNEA of the free-flyer arm against MuJoCo's mj_inverse: joint torques, and the root's
    residual force (MuJoCo: world axes) and moment (MuJoCo: the body's axes)."""
    chain = BUILDERS["arm"](adult_male_50th(), floating_base=True)
    robot = load_model(chain)
    assert robot.floating_base and (robot.model.nq, robot.model.nv) == (13, 12)
    assert len(robot.joint_names) == 6
    rng = np.random.default_rng(5)
    m = mujoco.MjModel.from_xml_string(to_string(chain))
    d = mujoco.MjData(m)
    for _ in range(20):
        quat = rng.normal(size=4)
        quat /= np.linalg.norm(quat)
        angles = rng.uniform(robot.model.lowerPositionLimit[7:], robot.model.upperPositionLimit[7:])
        q = np.r_[rng.normal(size=3), quat, angles]
        v, a = rng.normal(size=12), rng.normal(size=12)
        tau = rnea(robot, q[None], v[None], a[None])[0]
        res = root_residuals(robot, q[None], tau[None])[0]
        rot = pin.Quaternion(quat[3], *quat[:3]).matrix()
        d.qpos[:] = np.r_[q[:3], quat[3], quat[:3], angles]
        d.qvel[:] = np.r_[rot @ v[:3], v[3:]]
        d.qacc[:] = np.r_[rot @ (a[:3] + np.cross(v[3:6], v[:3])), a[3:]]
        mujoco.mj_inverse(m, d)
        f = d.qfrc_inverse
        scale = np.abs(f).max()
        np.testing.assert_allclose(f[6:], tau[6:], atol=1e-12 * scale)
        np.testing.assert_allclose(f[:3], res[:3], atol=1e-12 * scale)
        np.testing.assert_allclose(rot @ f[3:6], res[3:], atol=1e-12 * scale)


def test_floating_hanging_arm_residual_is_its_weight(tmp_path):
    """At rest the root carries the arm's weight: force (0, 0, m g), moment p_com x (0, 0, m g).

    Through the command line: ``build --floating-base`` then ``id``.
    """
    urdf, angles, out = tmp_path / "arm.urdf", tmp_path / "a.csv", tmp_path / "tau.csv"
    assert run_main(["build", "arm", "--height", "1.75", "--mass", "75", "--floating-base",
                     "-o", urdf])[0] == 0  # fmt: skip
    t = np.linspace(0, 1, 11)
    angles.write_text("t,elbow_flexion_r\n" + "".join(f"{x!r},1.2\n" for x in t.tolist()))
    status, _, err = run_main(["id", urdf, "--angles", angles, "-o", out])
    assert status == 0, err
    header = out.read_text().splitlines()[0].split(",")
    assert header[:7] == ["t", "root_tx_force", "root_ty_force", "root_tz_force",
                          "root_rx_moment", "root_ry_moment", "root_rz_moment"]  # fmt: skip
    rows = np.loadtxt(out, delimiter=",", skiprows=1)
    robot = load_model(urdf)
    q = robot.configuration([[1.2]], ("elbow_flexion_r",))
    mass = sum(i.mass for i in robot.model.inertias)
    com = pin.centerOfMass(robot.model, robot.model.createData(), q[0])
    weight = np.array([0.0, 0.0, mass * G])
    np.testing.assert_allclose(rows[5, 1:4], weight, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(rows[5, 4:7], np.cross(com, weight), atol=1e-9)
    assert np.abs(rows[5, 4:7]).max() > 0.1  # the flexed forearm is in front of the shoulder


def test_fk_relative_to_thesis_0(tmp_path):
    urdf, angles = tmp_path / "leg.urdf", tmp_path / "a.csv"
    assert run_main(["build", "leg", "--height", "1.75", "--mass", "75", "-o", urdf])[0] == 0
    angles.write_text("t,knee_flexion_r\n0,0.5\n1,1.0\n")
    status, out, _ = run_main(["fk", urdf, "--angles", angles, "--relative-to", "thesis_0"])
    assert status == 0
    rel = np.loadtxt(out.splitlines()[1:], delimiter=",")[:, 1:]
    status, out, _ = run_main(["fk", urdf, "--angles", angles])
    world = np.loadtxt(out.splitlines()[1:], delimiter=",")[:, 1:]
    r = np.array(THESIS_AXES["leg"], dtype=float)
    np.testing.assert_allclose(world, rel @ r.T, atol=1e-15)
    assert_bad_input(
        run_main(["fk", urdf, "--angles", angles, "--relative-to", "nose"]), "unknown frame 'nose'"
    )


def test_side_is_refused_for_the_spine():
    assert_bad_input(
        run_main(["build", "spine", "--height", "1.75", "--mass", "75", "--side", "left"]),
        "--side",
    )
