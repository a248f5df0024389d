"""Reading angle CSV files: every bad input raises a one-line error naming the field."""

from __future__ import annotations

import numpy as np
import pytest

from humanbody import build_arm, load_model, read_angles
from humanbody.exceptions import InputFileError, TrajectoryError
from tests.subjects import adult_male_50th


@pytest.fixture(scope="module")
def robot():
    return load_model(build_arm(adult_male_50th()))


def _csv(tmp_path, text):
    p = tmp_path / "angles.csv"
    p.write_text(text)
    return p


def test_reads_degrees_and_fills_missing_joints(robot, tmp_path):
    """Degrees are converted; joints without a column are absent from the trajectory."""
    traj = read_angles(_csv(tmp_path, "t,elbow_flexion_r\n0,0\n0.5,90\n"), robot, degrees=True)
    np.testing.assert_allclose(traj.angles[:, 0], [0, np.pi / 2])
    assert traj.joints == ("elbow_flexion_r",)
    np.testing.assert_allclose(traj.t, [0, 0.5])


@pytest.mark.parametrize(
    ("text", "field", "words"),
    [
        ("", "header", "empty"),
        ("elbow_flexion_r\n0.1\n", "t", "missing column"),
        ("t,elbow_flexion_r\n", "t", "no data rows"),
        ("t,elbow_flexion_r\n0,0.1\n0,0.2\n", "t (row 3)", "strictly increasing"),
        ("t,elbow_flexion_r\n0,0.1\n1,0.2\n0.5,0.2\n", "t (row 4)", "strictly increasing"),
        ("t,knee_flexion_r\n0,0.1\n", "knee_flexion_r", "unknown joint"),
        ("t,elbow_flexion_r,elbow_flexion_r\n0,0.1,0.1\n", "elbow_flexion_r", "twice"),
        ("t,elbow_flexion_r\n0,nan\n", "elbow_flexion_r (row 2)", "finite"),
        ("t,elbow_flexion_r\n0,abc\n", "elbow_flexion_r (row 2)", "finite"),
        ("t,elbow_flexion_r\n0,0.1,3\n", "row 2", "3 values"),
        ("t,elbow_flexion_r\n0,3.0\n", "elbow_flexion_r (row 2)", "outside the joint limits"),
    ],
)
def test_bad_angle_files(robot, tmp_path, text, field, words):
    """Each malformed file names the offending field."""
    with pytest.raises(TrajectoryError) as err:
        read_angles(_csv(tmp_path, text), robot)
    assert err.value.field == field
    assert words in str(err.value)
    assert "\n" not in str(err.value)


def test_out_of_range_accepted_when_allowed(robot, tmp_path):
    """--allow-out-of-range accepts angles beyond the limits."""
    traj = read_angles(_csv(tmp_path, "t,elbow_flexion_r\n0,3.0\n"), robot, allow_out_of_range=True)
    assert traj.angles[0, 0] == 3.0


def test_missing_file(robot, tmp_path):
    """A missing file raises InputFileError."""
    with pytest.raises(InputFileError, match="no such file"):
        read_angles(tmp_path / "nope.csv", robot)


def test_urdf_that_pinocchio_rejects(tmp_path):
    """Well-formed XML that is not a valid URDF (a joint to a missing link) is reported."""
    from humanbody.exceptions import InputFileError as Err

    p = tmp_path / "bad.urdf"
    p.write_text(
        "<robot name='r'><link name='a'/><joint name='j' type='revolute'>"
        "<parent link='a'/><child link='ghost'/><axis xyz='0 0 1'/>"
        "<limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>"
    )
    with pytest.raises(Err, match="malformed URDF"):
        load_model(p)


def test_missing_example_robot_data(monkeypatch):
    """Without example-robot-data the error says how to install it."""
    from humanbody.model import robot_data

    robot_data.robots_dir.cache_clear()
    monkeypatch.setattr(robot_data, "_candidates", lambda: [])
    with pytest.raises(InputFileError, match="pip install example-robot-data"):
        robot_data.robots_dir()
    robot_data.robots_dir.cache_clear()


def test_angles_within_a_degree_of_the_limits_are_read_and_said(robot, tmp_path):
    """Another model's IK clamps at its own limits (OpenSim's IK of Hamner's run reaches
    30.17 deg of hip extension against our 30): up to 1 deg beyond a limit is read as given,
    said in one line with the rows and the largest excursion; beyond that, refused."""
    import warnings as w

    from humanbody.warnings import InputColumnsWarning

    lo, hi = np.degrees(robot.limits("elbow_flexion_r"))
    rows = [float(hi + 0.4), float(hi - 1), float(lo - 0.9)]
    text = "t,elbow_flexion_r\n" + "".join(f"{k / 100},{v!r}\n" for k, v in enumerate(rows))
    with w.catch_warnings(record=True) as said:
        w.simplefilter("always")
        traj = read_angles(_csv(tmp_path, text), robot, degrees=True)
    np.testing.assert_allclose(np.degrees(traj.angles[:, 0]), [hi + 0.4, hi - 1, lo - 0.9])
    (line,) = [str(x.message) for x in said if x.category is InputColumnsWarning]
    assert "elbow_flexion_r in 2 rows, up to 0.9 deg beyond" in line
    too_far = f"t,elbow_flexion_r\n0,{float(hi + 1.1)!r}\n"
    with pytest.raises(TrajectoryError, match=r"outside the joint limits .* by more than 1 deg"):
        read_angles(_csv(tmp_path, too_far), robot, degrees=True)
