"""scale: a subject's model from a static trial (``humanbody.motion.calibration``).

Static trials are synthesised from known subjects: a model built with known lengths, markers
at known offsets in its links (the landmarks where their definitions put them: the pelvis
landmarks where Harrington et al. (2007)'s regression puts the hip centre at the model's, the
epicondyles on the hinge axes, the malleoli and styloids either side of the centres, the heel
and toe tip level), posed by forward kinematics in a static pose that is not the zero pose on
a moving base. ``scale`` must give the lengths back (1 mm exact, 5 mm with 2 mm noise), the
offsets, the static angles, and a model on which ``ik`` of a synthetic walk gives the angles.
"""

from __future__ import annotations

import dataclasses
import warnings
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from humanbody.exceptions import MarkerError, MarkerSetError
from humanbody.model.builders import build
from humanbody.model.pinocchio import load_model
from humanbody.motion.calibration import MIN_STATIC_FRAMES, calibrate, calibrate_static
from humanbody.motion.ik import (
    Marker,
    MarkerModel,
    MarkerSet,
    calibrated_marker_set_path,
    find_calibrated_marker_set,
    format_marker_set,
    marker_set_path,
    parse_marker_set,
    read_marker_set,
    solve_ik,
)
from humanbody.motion.joint_centres import HARRINGTON, SHOULDER_OFFSET_FRACTION
from humanbody.motion.landmarks import LANDMARKS
from humanbody.person.subject import Subject
from humanbody.reports.calibration import write_calibration
from humanbody.warnings import CalibrationWarning

DATA = Path(__file__).resolve().parents[2] / "examples" / "data" / "opensim-subject01-walk"
LEG = {"femur": 0.44, "tibia": 0.41, "foot": 0.25}
ARM = {"humerus": 0.31, "ulna": 0.25, "hand": 0.18}
RIGHT, UP, FORWARD = np.array([0.0, -1.0, 0.0]), np.array([0.0, 0.0, 1.0]), np.array([1.0, 0, 0])


# -- synthetic subjects --------------------------------------------------------------------


def _isb(v):
    """An ISB pelvis/thorax vector (X anterior, Y superior, Z right) in the root's axes."""
    return np.array([v[0], -v[2], v[1]])


def _true_set(robot, specs):
    """A marker set from (name, frame, world vector from the frame's origin at the model's
    zero pose, landmark, anchor frame or "")."""
    model, data = robot.model, robot.model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    markers = []
    for name, frame, rel, landmark, *anchor in specs:
        f = data.oMf[model.getFrameId(frame)]
        base = data.oMf[model.getFrameId(anchor[0])].translation if anchor else f.translation
        offset = f.rotation.T @ (base + np.asarray(rel, dtype=float) - f.translation)
        markers.append(Marker(name, frame, tuple(map(float, offset)), 1.0, landmark))
    return MarkerSet(tuple(markers), "true")


def _pelvis_specs(hip_lateral, pw=0.24, pd=0.16, sides=("right",)):
    """ASIS and sacrum where Harrington's regression puts the hip centre(s) at the model's:
    ``hip_lateral`` is the root-to-hip vector of the right hip (0 for the leg's own root)."""
    (ax, bx), (ay, by), (az, bz) = HARRINGTON
    hjc = np.array([ax * pd + bx, ay * pw + by, az * pw + bz])  # right hip from mid-ASIS
    mid = _isb(-hjc) + hip_lateral
    return [
        ("RASI", "root", mid + _isb([0, 0, pw / 2]), "asis_r"),
        ("LASI", "root", mid + _isb([0, 0, -pw / 2]), "asis_l"),
        ("SACR", "root", mid + _isb([-pd, 0, 0]), "sacrum"),
    ]


def _leg_specs(sfx="", side="_r", lat=RIGHT):
    """Landmarks and tracking markers of one leg (frames with the chain's suffix)."""
    s = side.upper()[1]
    return [
        (f"{s}KNE", f"knee{sfx}", 0.05 * lat, f"knee_lateral{side}"),
        (f"{s}KNM", f"knee{sfx}", -0.05 * lat, f"knee_medial{side}"),
        (f"{s}ANK", f"ankle{sfx}", 0.035 * lat + 0.004 * FORWARD, f"ankle_lateral{side}"),
        (f"{s}MED", f"ankle{sfx}", -0.035 * lat - 0.004 * FORWARD, f"ankle_medial{side}"),
        (f"{s}HEE", f"foot{sfx}", [-0.06, 0, -0.06], f"heel{side}"),
        (f"{s}TOE", f"toes{sfx}", [0.19, 0, -0.06], f"toe{side}", f"ankle{sfx}"),
        (f"{s}THI", f"thigh{sfx}", 0.07 * lat + [0.03, 0, -0.2], ""),
        (f"{s}TH2", f"thigh{sfx}", 0.02 * lat + [0.07, 0, -0.25], ""),
        (f"{s}TH3", f"thigh{sfx}", 0.06 * lat + [-0.02, 0, -0.3], ""),
        (f"{s}TIB", f"shank{sfx}", 0.06 * lat + [0.04, 0, -0.2], ""),
        (f"{s}TB2", f"shank{sfx}", [0.07, 0, -0.15], ""),
        (f"{s}TB3", f"shank{sfx}", 0.05 * lat + [0.01, 0, -0.3], ""),
        (f"{s}5MH", f"foot{sfx}", 0.04 * lat + [0.15, 0, -0.05], ""),
        (f"{s}1MH", f"foot{sfx}", -0.03 * lat + [0.16, 0, -0.055], ""),
    ]


def _leg_truth(lengths=LEG):
    subject = Subject(1.80, 72.6, lengths=lengths)
    robot = load_model(build("leg", subject))
    return subject, robot, _true_set(robot, _pelvis_specs(np.zeros(3)) + _leg_specs())


def _level_foot_base(fitter, angles, foot="foot", yaw=0.6, at=(0.4, 0.2, 0.93)):
    """The base pose that puts the foot level (foot flat) with the joints at ``angles``."""
    model, data = fitter.model, fitter.data
    q = fitter.configuration(angles, pin.SE3.Identity())
    pin.framesForwardKinematics(model, data, q)
    r_foot = data.oMf[model.getFrameId(foot)].rotation.copy()
    q0 = fitter.configuration(np.zeros(len(angles)), pin.SE3.Identity())
    pin.framesForwardKinematics(model, data, q0)
    r_zero = data.oMf[model.getFrameId(foot)].rotation.copy()
    return pin.SE3(pin.rpy.rpyToMatrix(0, 0, yaw) @ r_zero @ r_foot.T, np.asarray(at))


def _static(robot, true_set, angles_deg, base, frames=10, noise=0.0, seed=0, foot=None):
    """(names, t, xyz) of a static trial: the model at ``angles_deg`` on ``base``."""
    fitter = MarkerModel(robot, true_set, floating_base=True)
    angles = np.radians(angles_deg)
    if foot is not None:
        base = _level_foot_base(fitter, angles, foot)
    p = fitter.positions(fitter.configuration(angles, base))
    xyz = np.repeat(p[None], frames, axis=0)
    if noise:
        xyz = xyz + np.random.default_rng(seed).normal(0.0, noise, xyz.shape)
    return list(true_set.names), np.arange(frames) / 60.0, xyz


def _to_place(true_set):
    """The set given to scale: the truth's frames and landmarks, no offsets."""
    return MarkerSet(
        tuple(dataclasses.replace(m, offset=None) for m in true_set.markers), "given.toml"
    )


LEG_STATIC = [10.0, -4.0, 6.0, 8.0, 3.0, 5.0, 0.0]


def _calibrate_leg(noise=0.0, frames=10, **options):
    subject, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, frames=frames, noise=noise, foot="foot")
    result = calibrate("leg", _to_place(truth), names, t, xyz, mass=72.6, height=1.80, **options)
    return subject, robot, truth, result


# -- exact and noisy static trials ---------------------------------------------------------


def test_leg_lengths_offsets_and_static_pose_from_an_exact_static_trial():
    _, _, truth, r = _calibrate_leg()
    for row in r.lengths:
        assert abs(row.length_m - LEG[row.name]) < 1e-6, row  # the bound asked: 1 mm
    for placed, true in zip(r.marker_set.markers, truth.markers, strict=True):
        assert placed.name == true.name
        assert np.allclose(placed.offset, true.offset, atol=1e-5), placed.name
    angles = [r.static_angles[j] for j in sorted(r.static_angles, key=list(r.static_angles).index)]
    assert np.allclose(np.degrees(angles), LEG_STATIC, atol=1e-4)
    assert max(t.residual_m for t in r.targets) < 1e-6
    assert all(m.placed and m.residual_m < 1e-9 for m in r.markers)
    assert r.notes == ()


def test_leg_lengths_within_5_mm_with_2_mm_noise():
    """2 mm Gaussian noise per coordinate and frame, 10 frames (seed 0): the lengths are
    within 5 mm (measured: femur 0.6, tibia 0.3, foot 0.6 mm)."""
    _, _, _, r = _calibrate_leg(noise=0.002, frames=10)
    errors = {row.name: abs(row.length_m - LEG[row.name]) for row in r.lengths}
    assert max(errors.values()) < 0.005, errors


@pytest.mark.parametrize("noise", [0.0, 0.002])
def test_ik_of_a_synthetic_walk_on_the_calibrated_model_gives_the_angles(noise):
    """The true model walks (angles and base moving); ``ik`` fits the calibrated model with
    its calibrated set: exact static -> 1e-4 deg; static with 2 mm noise -> 1 deg (the toe,
    which one marker fixes, 1.5 deg)."""
    _, robot, truth, r = _calibrate_leg(noise=noise, frames=10)
    fitter = MarkerModel(robot, truth, floating_base=True)
    n = 12
    s = np.linspace(0, 1, n)[:, None]
    mid, amp = np.radians([15, -2, 3, 30, 0, 0, 10]), np.radians([25, 5, 8, 28, 6, 12, 12])
    angles = mid + amp * np.sin(2 * np.pi * s + np.arange(7))
    bases = [
        pin.SE3(pin.rpy.rpyToMatrix(0.05, -0.1, 0.3 * k), np.array([0.1 * k, 0, 0.9]))
        for k in s[:, 0]
    ]
    xyz = np.stack(
        [fitter.positions(fitter.configuration(a, b)) for a, b in zip(angles, bases, strict=True)]
    )
    calibrated = load_model(r.urdf)
    fit = solve_ik(calibrated, r.marker_set, truth.names, s[:, 0], xyz, floating_base=True)
    assert fit.joints == robot.joint_names
    err = np.degrees(np.abs(fit.angles - angles)).max(axis=0)
    # Measured, noisy static: <= 0.5 deg, the toe (one marker) 0.88 deg.
    bound = np.full(err.shape, 1e-4 if noise == 0 else 1.0)
    bound[-1] *= 1 if noise == 0 else 1.5
    assert np.all(err < bound), dict(zip(fit.joints, err.round(3), strict=True))


# -- the arm -------------------------------------------------------------------------------


def _arm_truth(static_deg, base):
    subject = Subject(1.80, 72.6, lengths=ARM)
    robot = load_model(build("arm", subject))
    mid = 0.18 * -RIGHT  # the midline, medial of the right shoulder
    thorax = [
        ("CLAV", "root", mid + np.array([0.06, 0, 0.0]), "jugular_notch"),
        ("C7", "root", mid + np.array([-0.08, 0, 0.06]), "c7"),
        ("STRN", "root", mid + np.array([0.10, 0, -0.2]), "xiphoid"),
        ("T8", "root", mid + np.array([-0.12, 0, -0.14]), "t8"),
    ]
    limb = [
        ("RELB", "elbow", 0.035 * RIGHT, "elbow_lateral_r"),
        ("RMEL", "elbow", -0.035 * RIGHT, "elbow_medial_r"),
        ("RWRA", "elbow", 0.03 * RIGHT, "wrist_radial_r", "wrist"),
        ("RWRB", "elbow", -0.03 * RIGHT, "wrist_ulnar_r", "wrist"),
        ("RFTP", "effector", [0, 0, 0], "fingertip_r"),
        ("RUPA", "humerus", 0.05 * RIGHT + [0.02, 0, -0.14], ""),
        ("RUP2", "humerus", [0.05, 0, -0.18], ""),
        ("RFRM", "forearm", 0.04 * RIGHT + [0.0, 0, -0.12], ""),
        ("RFR2", "forearm", [0.04, 0, -0.15], ""),
        ("RHND", "hand", [0.02, 0, -0.05], ""),
        ("RFIN", "hand", 0.02 * RIGHT + [0.01, 0, -0.08], ""),
    ]
    partial = _true_set(robot, thorax + limb)
    # The acromion where Rab's offset puts the shoulder centre at the model's: d above the
    # centre along the thorax's vertical, d = 0.17 |acromion - elbow centre| (a contraction).
    fitter = MarkerModel(robot, partial, floating_base=True)
    q = fitter.configuration(np.radians(static_deg), base)
    pin.framesForwardKinematics(fitter.model, fitter.data, q)
    gh = fitter.data.oMf[fitter.model.getFrameId("shoulder")].translation
    elbow = fitter.data.oMf[fitter.model.getFrameId("elbow")].translation
    up = base.rotation[:, 2]
    d = 0.05
    for _ in range(100):
        d = SHOULDER_OFFSET_FRACTION * np.linalg.norm(gh + d * up - elbow)
    acromion = Marker("RSHO", "root", (0.0, 0.0, float(d)), 1.0, "acromion_r")
    truth = MarkerSet((*partial.markers, acromion), "true")
    return subject, robot, truth


def test_arm_lengths_offsets_and_static_pose_from_an_exact_static_trial():
    static = [10.0, 15.0, 20.0, 5.0, 10.0, 0.0]
    base = pin.SE3(pin.rpy.rpyToMatrix(0.05, 0.02, -0.7), np.array([0.2, 0.5, 1.45]))
    _, robot, truth = _arm_truth(static, base)
    names, t, xyz = _static(robot, truth, static, base)
    r = calibrate("arm", _to_place(truth), names, t, xyz, mass=72.6, height=1.80)
    for row in r.lengths:
        assert abs(row.length_m - ARM[row.name]) < 1e-6, row
    angles = [r.static_angles[j] for j in robot.joint_names]
    assert np.allclose(np.degrees(angles), static, atol=1e-4)
    for placed, true in zip(r.marker_set.markers, truth.markers, strict=True):
        assert np.allclose(placed.offset, true.offset, atol=1e-5), placed.name


# -- the whole body ------------------------------------------------------------------------


def test_body_limb_and_trunk_lengths_from_an_exact_static_trial():
    """Both legs, both arms and the trunk (mid-hips to C7); the body's hips and shoulders
    stand where its builder puts them, so the synthetic landmarks are placed for those."""
    from humanbody.model.builders.body import HIP_LATERAL_OF_IAD, IAD_FRACTION

    lengths = {**LEG, **ARM, "trunk": 0.55}
    subject = Subject(1.80, 72.6, lengths=lengths)
    robot = load_model(build("body", subject))
    hip_y = HIP_LATERAL_OF_IAD * IAD_FRACTION * subject.height
    pw = (hip_y - HARRINGTON[2][1]) / HARRINGTON[2][0]  # Harrington's z = the body's hip
    specs = _pelvis_specs(hip_y * RIGHT, pw=pw)
    specs += _leg_specs("_r", "_r", RIGHT) + _leg_specs("_l", "_l", -RIGHT)
    specs += [
        ("C7", "cervicale", [0, 0, 0], "c7"),
        ("VERT", "effector", [0, 0, 0], "vertex"),
        ("RELB", "elbow_r", 0.035 * RIGHT, "elbow_lateral_r"),
        ("RMEL", "elbow_r", -0.035 * RIGHT, "elbow_medial_r"),
        ("LELB", "elbow_l", -0.035 * RIGHT, "elbow_lateral_l"),
        ("LMEL", "elbow_l", 0.035 * RIGHT, "elbow_medial_l"),
        ("RWRA", "elbow_r", 0.03 * RIGHT, "wrist_radial_r", "wrist_r"),
        ("RWRB", "elbow_r", -0.03 * RIGHT, "wrist_ulnar_r", "wrist_r"),
        ("LWRA", "elbow_l", -0.03 * RIGHT, "wrist_radial_l", "wrist_l"),
        ("LWRB", "elbow_l", 0.03 * RIGHT, "wrist_ulnar_l", "wrist_l"),
        ("RFTP", "arm_effector_r", [0, 0, 0], "fingertip_r"),
        ("LFTP", "arm_effector_l", [0, 0, 0], "fingertip_l"),
    ]
    truth = _true_set(robot, specs)
    names, t, xyz = _static(
        robot,
        truth,
        np.zeros(len(robot.joint_names)),
        pin.SE3(pin.rpy.rpyToMatrix(0, 0, 0.4), np.array([0.3, -0.2, 0.95])),
    )
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        r = calibrate("body", _to_place(truth), names, t, xyz, mass=72.6, height=1.80)
    got = {row.name: row.length_m for row in r.lengths}
    for name in ("femur", "tibia", "foot", "ulna", "hand", "trunk"):
        assert abs(got[name] - lengths[name]) < 1e-6, name
    # No acromion nor thorax landmarks in this trial: the humerus keeps the table's length and
    # the thorax the pelvis's axes, each said in one line.
    lines = [str(w.message) for w in said if w.category is CalibrationWarning]
    assert any(line.startswith("scale body: no landmarks for humerus") for line in lines)
    assert "thorax: no thorax landmarks nor both acromia; the pelvis's axes taken" in lines
    assert got["humerus"] == pytest.approx(r.lengths[3].table_m)


def _body_with_shoulders(extra=()):
    """A body whose acromia stand where Rab's offset puts the model's shoulder centres below
    them (arms hanging, elbows measured), a vertex, no thorax landmarks; ``extra`` specs
    added. The calibration of its exact static trial at the zero pose, and what it said."""
    from humanbody.model.builders.body import HIP_LATERAL_OF_IAD, IAD_FRACTION

    lengths = {**LEG, **ARM, "trunk": 0.52, "neck": 0.09, "head": 0.22}
    subject = Subject(1.80, 72.6, lengths=lengths)
    robot = load_model(build("body", subject))
    hip_y = HIP_LATERAL_OF_IAD * IAD_FRACTION * subject.height
    pw = (hip_y - HARRINGTON[2][1]) / HARRINGTON[2][0]
    # acromion a above the shoulder: a = f (a + humerus), Rab's f of acromion-to-elbow
    above = SHOULDER_OFFSET_FRACTION * ARM["humerus"] / (1 - SHOULDER_OFFSET_FRACTION)
    specs = _pelvis_specs(hip_y * RIGHT, pw=pw)
    specs += _leg_specs("_r", "_r", RIGHT) + _leg_specs("_l", "_l", -RIGHT)
    specs += [
        ("VERT", "effector", [0, 0, 0], "vertex"),
        ("RSHO", "shoulder_r", above * UP, "acromion_r"),
        ("LSHO", "shoulder_l", above * UP, "acromion_l"),
        ("RELB", "elbow_r", 0.035 * RIGHT, "elbow_lateral_r"),
        ("RMEL", "elbow_r", -0.035 * RIGHT, "elbow_medial_r"),
        ("LELB", "elbow_l", -0.035 * RIGHT, "elbow_lateral_l"),
        ("LMEL", "elbow_l", 0.035 * RIGHT, "elbow_medial_l"),
        *extra,
    ]
    truth = _true_set(robot, specs)
    names, t, xyz = _static(
        robot,
        truth,
        np.zeros(len(robot.joint_names)),
        pin.SE3(pin.rpy.rpyToMatrix(0, 0, 0.4), np.array([0.3, -0.2, 0.95])),
    )
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        r = calibrate("body", _to_place(truth), names, t, xyz, mass=72.6, height=1.80)
    lines = [str(w.message) for w in said if w.category is CalibrationWarning]
    return lengths, truth, r, lines


def test_body_trunk_without_c7_reaches_the_shoulder_centres():
    """No C7 (OpenSim's subject01 has none): the trunk's top is the mid-point of the shoulder
    centres, where the builder stands the shoulders and the neck, and the neck and head reach
    from there to the vertex: the trunk back to 1e-6 m, the neck and head together (split as
    the table's)."""
    lengths, _, r, lines = _body_with_shoulders()
    got = {row.name: row for row in r.lengths}
    for name in ("trunk", "humerus", "femur"):
        assert abs(got[name].length_m - lengths[name]) < 1e-6, name
    # the neck and head together, split as the table's
    assert abs(got["neck"].length_m + got["head"].length_m - 0.31) < 1e-6
    assert got["neck"].length_m / got["head"].length_m == pytest.approx(
        got["neck"].table_m / got["head"].table_m
    )
    assert got["trunk"].source == "mid-hips-mid-shoulder centres (no c7)"
    assert "trunk: no c7 landmark; its top at the mid-point of the shoulder centres" in lines
    assert max(tg.residual_m for tg in r.targets) < 1e-5
    assert max(abs(a) for a in r.static_angles.values()) < 1e-4


def test_a_real_c7_behind_the_neck_and_pronated_forearms_leave_the_centres_exact():
    """C7 where it is on a subject, 70 mm behind the neck's axis and 40 mm above the shoulder
    centres, and the styloids of forearms held in pronation (palms to the thighs: the styloid
    line front to back, which a model without pronation cannot turn to) as OpenCap's static
    trial has them: the trunk still reaches the mid-shoulders and every centre fits to 1e-5 m
    at the true pose, C7 placed as a tracking marker. (Pinned to the trunk's top, C7 pulled
    every centre of that trial 30-90 mm off; the styloid line bent the arms 30-110 mm.)"""
    back = np.array([-0.07, 0.0, 0.04])
    extra = [
        ("C7", "cervicale", back, "c7"),
        ("RWRA", "elbow_r", [0.03, 0, 0], "wrist_radial_r", "wrist_r"),
        ("RWRB", "elbow_r", [-0.03, 0, 0], "wrist_ulnar_r", "wrist_r"),
        ("LWRA", "elbow_l", [0.03, 0, 0], "wrist_radial_l", "wrist_l"),
        ("LWRB", "elbow_l", [-0.03, 0, 0], "wrist_ulnar_l", "wrist_l"),
    ]
    lengths, truth, r, lines = _body_with_shoulders(extra)
    got = {row.name: row for row in r.lengths}
    for name in ("trunk", "humerus", "ulna", "femur"):
        assert abs(got[name].length_m - lengths[name]) < 1e-6, name
    assert got["trunk"].source == "mid-hips-mid-shoulder centres"
    assert not any(line.startswith("trunk: no c7") for line in lines)
    assert max(tg.residual_m for tg in r.targets) < 1e-5
    assert max(abs(a) for a in r.static_angles.values()) < 1e-4
    placed = {m.name: m.offset for m in r.marker_set.markers}
    true = {m.name: m.offset for m in truth.markers}
    assert np.allclose(placed["C7"], true["C7"], atol=1e-5)


# -- the real static trial -----------------------------------------------------------------


def test_opensim_subject01_static_gives_plausible_lengths_and_a_knee_inside_its_range():
    """OpenSim's subject01 (1.803 m, 72.6 kg): femur 0.4527, tibia 0.4430, foot 0.2916 m
    (OpenSim 4.6's ScaleTool with the tutorial's setup: femur 0.4541, tibia 0.4251 (its manual
    scale factors); measurements only: 0.4238, 0.4790; docs/lab-data.md); each within 15 % of
    the table's estimate, and the static knee inside the gait leg's range."""
    r = calibrate_static(
        "leg",
        DATA / "subject01_static.trc",
        marker_set_path("opensim_gait_leg"),
        mass=72.6,
        height=1.8034,
        lab_axes="opensim",
        time_range=(1.0, 2.0),
    )
    got = {row.name: row for row in r.lengths}
    assert got["femur"].length_m == pytest.approx(0.4527, abs=5e-4)
    assert got["tibia"].length_m == pytest.approx(0.4430, abs=5e-4)
    for row in r.lengths:
        assert abs(row.length_m / row.table_m - 1) < 0.15, row
    lo, hi = load_model(r.urdf).limits("knee_flexion_r")
    assert lo + 0.01 < r.static_angles["knee_flexion_r"] < hi
    assert [m.name for m in r.marker_set.markers if "Knee" in m.name or "Ankle" in m.name] == []
    assert r.frames == 61
    # The report ends with the static pose, each angle beside the model's limits (read here
    # from the URDF): the standing knee's hyperextension is there to read.
    lines = r.report_lines()
    start = lines.index(next(x for x in lines if x.startswith("static pose [deg]")))
    pose = {row.split()[0]: row.split()[1:] for row in lines[start + 1 :]}
    robot = load_model(r.urdf)
    for name, q in r.static_angles.items():
        low, high = np.degrees(robot.limits(name))
        assert pose[name][:4] == [f"{np.degrees(q):.1f}", f"{low:.0f}", "..", f"{high:.0f}"]


# -- files ---------------------------------------------------------------------------------


def test_the_calibrated_set_travels_with_the_urdf(tmp_path):
    _, _, _, r = _calibrate_leg()
    urdf = tmp_path / "s.urdf"
    written = write_calibration(r, urdf)
    assert written == [urdf, tmp_path / "s.markers.toml"]
    assert calibrated_marker_set_path(urdf) == written[1]
    robot = load_model(urdf)
    found = find_calibrated_marker_set(urdf, robot)
    assert found is not None and found.names == r.marker_set.names
    for a, b in zip(found.markers, r.marker_set.markers, strict=True):
        assert np.allclose(a.offset, b.offset, atol=1e-7) and a.frame == b.frame
    assert find_calibrated_marker_set(tmp_path / "other.urdf") is None
    urdf.write_text(urdf.read_text().replace("</robot>", "<!-- edited --></robot>"))
    with pytest.raises(MarkerSetError, match=r"model_sha256.*calibrated for another model"):
        find_calibrated_marker_set(urdf)


def test_format_marker_set_round_trips_quoted_names_and_every_key():
    ms = MarkerSet(
        (
            Marker("R.ASIS", "thesis_0", (0.1, -0.2, 1e-05), 10.0, "asis_r", "ASIS, right"),
            Marker("R.Knee.Lat", "thigh", (0.4, 0.0, 0.05), 1.0, "knee_lateral_r", "", False),
            Marker("T", "shank", (0.0, 0.0, 0.0), 1.0, "free text, as before"),
        ),
        "x",
    )
    text = format_marker_set(ms, comments=("a", "b"), meta=(("model", "s.urdf"),))
    back = parse_marker_set(text, "x")
    assert back == ms


def test_shipped_marker_sets_parse_as_before():
    """Their landmark texts (descriptions with spaces) are kept as they are, no name."""
    for chain in ("arm", "arm3", "leg", "spine"):
        ms = read_marker_set(marker_set_path(chain))
        assert all(m.offset is not None and m.anatomical is None and m.track for m in ms.markers)
        assert all(" " in m.landmark for m in ms.markers)
    ms = read_marker_set(marker_set_path("opensim_gait_leg"))
    assert all(m.offset is None for m in ms.markers)
    assert {m.anatomical for m in ms.markers} - {None} <= set(LANDMARKS)


# -- bad input -----------------------------------------------------------------------------


def test_unknown_landmark_is_refused_naming_the_field_and_the_vocabulary():
    text = '[markers.RASI]\nframe = "thesis_0"\nlandmark = "asis_R"\n'
    with pytest.raises(MarkerSetError) as e:
        parse_marker_set(text, "set.toml")
    message = str(e.value)
    assert message.startswith("set.toml: markers.RASI.landmark: unknown landmark 'asis_R'; ")
    assert "accepted: acromion_l, acromion_r," in message and "\n" not in message
    assert e.value.field == "markers.RASI.landmark"


def test_a_marker_without_an_offset_is_refused_by_the_fit():
    _, robot, _ = _leg_truth()
    text = '[markers.RKNE]\nframe = "thigh"\nlandmark = "knee_lateral_r"\n'
    with pytest.raises(MarkerSetError, match=r"markers.RKNE.offset: missing.*humanbody scale"):
        parse_marker_set(text, "set.toml", robot)


def test_too_few_static_frames_are_refused():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(
        robot, truth, LEG_STATIC, None, frames=MIN_STATIC_FRAMES - 1, foot="foot"
    )
    with pytest.raises(MarkerError, match=r"frames: 4 frames: expected at least 5 static frames"):
        calibrate("leg", _to_place(truth), names, t, xyz, mass=72.6, height=1.8)


def test_a_set_without_landmarks_is_refused():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, foot="foot")
    bare = MarkerSet(
        tuple(dataclasses.replace(m, offset=None, landmark="") for m in truth.markers), "b"
    )
    with pytest.raises(MarkerSetError, match="b: landmark: no marker names a landmark; scale"):
        calibrate("leg", bare, names, t, xyz, mass=72.6, height=1.8)


def test_missing_pelvis_landmarks_are_refused_naming_them():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, foot="foot")
    keep = [i for i, n in enumerate(names) if n != "LASI"]
    with pytest.raises(
        MarkerSetError, match=r"marker 'LASI': not recorded in the static trial \(landmark asis_l\)"
    ):
        calibrate(
            "leg",
            _to_place(truth),
            [names[i] for i in keep],
            t,
            xyz[:, keep],
            mass=72.6,
            height=1.8,
        )


def test_missing_knee_landmarks_fall_back_to_the_table_in_one_line():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, foot="foot")
    keep = [i for i, n in enumerate(names) if n not in ("RKNE", "RKNM")]
    given = MarkerSet(
        tuple(m for m in _to_place(truth).markers if m.name not in ("RKNE", "RKNM")), "g"
    )
    with pytest.warns(CalibrationWarning) as said:
        r = calibrate(
            "leg", given, [names[i] for i in keep], t, xyz[:, keep], mass=72.6, height=1.8
        )
    lines = [str(w.message) for w in said if "no landmarks" in str(w.message)]
    assert len(lines) == 1 and "\n" not in lines[0]
    assert lines[0].startswith(
        "scale leg: no landmarks for femur (needs asis_r, asis_l, knee_lateral_r, knee_medial_r); "
        "tibia (needs knee_lateral_r, knee_medial_r, ankle_lateral_r, ankle_medial_r): the "
        "table's deLeva1996 lengths kept"
    )
    got = {row.name: row for row in r.lengths}
    assert got["femur"].length_m == pytest.approx(got["femur"].table_m)
    assert got["foot"].length_m == pytest.approx(LEG["foot"], abs=1e-6)


def test_a_y_up_trial_without_lab_axes_is_refused_naming_the_option():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, foot="foot")
    y_up = xyz[..., [0, 2, 1]] * [1, 1, -1]  # the lab's y is our z
    with pytest.raises(MarkerError, match=r"pelvis axes: .*give the lab's axes \(--lab-axes"):
        calibrate("leg", _to_place(truth), names, t, y_up, mass=72.6, height=1.8)


def test_a_moving_trial_is_refused_as_not_static():
    with pytest.raises(MarkerError, match=r"mm from its mean at t = .*expected a static trial"):
        calibrate_static(
            "leg",
            DATA / "subject01_walk1.trc",
            marker_set_path("opensim_gait_leg"),
            mass=72.6,
            height=1.8,
            lab_axes="opensim",
        )


def test_a_marker_to_place_that_the_static_trial_lacks_is_refused():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, foot="foot")
    keep = [i for i, n in enumerate(names) if n != "RTB3"]
    with pytest.raises(MarkerSetError, match=r"markers.RTB3: not recorded in the static trial"):
        calibrate(
            "leg",
            _to_place(truth),
            [names[i] for i in keep],
            t,
            xyz[:, keep],
            mass=72.6,
            height=1.8,
        )


def test_two_markers_on_one_landmark_are_refused():
    _, robot, truth = _leg_truth()
    names, t, xyz = _static(robot, truth, LEG_STATIC, None, foot="foot")
    given = _to_place(truth)
    twice = MarkerSet(
        tuple(
            dataclasses.replace(m, landmark="asis_r") if m.name == "LASI" else m
            for m in given.markers
        ),
        "g.toml",
    )
    with pytest.raises(
        MarkerSetError, match=r"g.toml: markers.LASI.landmark: 'asis_r' is also markers.RASI's"
    ):
        calibrate("leg", twice, names, t, xyz, mass=72.6, height=1.8)


def test_scale_writes_the_model_named_after_the_subject_and_its_set(tmp_path):
    """``workflows.lab.scale`` (a shipped set by its name) then ``write_calibration``: the URDF
    and the calibrated set beside it, which ``ik`` then finds."""
    from humanbody.workflows.lab import scale

    result = scale(
        "leg",
        DATA / "subject01_static.trc",
        "opensim_gait_leg",
        mass=72.6,
        name="s01",
        height=1.8034,
        lab_axes="opensim",
        time_range=(1.0, 2.0),
    )
    written = write_calibration(result, tmp_path / "s01.urdf")
    assert written == [tmp_path / "s01.urdf", tmp_path / "s01.markers.toml"]
    robot = load_model(written[0])
    assert robot.metadata.provenance["subject"] == "s01"
    found = find_calibrated_marker_set(written[0], robot)
    assert found is not None and len(found.markers) == 15  # the 19 less 4 static-only
    text = written[1].read_text()
    assert 'lab_axes = "x,-z,y"' in text and 'chain = "leg"' in text
    assert result.urdf == written[0].read_text()


def test_a_set_whose_landmark_markers_the_trial_lacks_says_which_first(tmp_path):
    """A set of another lab's names (Rajagopal's R.Knee, R.MKnee, ... against subject01's
    R.Knee.Lat, R.Knee.Med, ...): no length can be measured, and the refusal names the set's
    landmark markers the static trial lacks (it had asked only for the height)."""
    text = marker_set_path("opensim_gait_leg").read_text(encoding="utf-8")
    renamed = (("R.Knee.Lat", "R.Knee"), ("R.Knee.Med", "R.MKnee"), ("R.Toe.Tip", "R.Toe"))
    for theirs, ours in renamed:
        text = text.replace(f'"{theirs}"', f'"{ours}"')
    other = tmp_path / "other_lab.toml"
    other.write_text(text, encoding="utf-8")
    with pytest.raises(MarkerSetError) as e:
        calibrate_static("leg", DATA / "subject01_static.trc", other, mass=72.6, lab_axes="opensim")
    said = str(e.value)
    assert "no length of the leg measured" in said
    assert "the static trial lacks the set's landmark markers R.Knee, R.MKnee, R.Toe" in said
    assert "give the height" in said
