"""``humanbody scale`` on the command line: bad input refused in one line, nothing written; a
calibrated set beside the URDF used by ``ik`` and refused once the URDF changes."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests._cli import assert_bad_input, run_main

DATA = Path(__file__).resolve().parents[2] / "examples" / "data" / "opensim-subject01-walk"
STATIC = DATA / "subject01_static.trc"
WALK = DATA / "subject01_walk1.trc"
BASE = ["--static", str(STATIC), "--marker-set", "opensim_gait_leg", "--lab-axes", "opensim"]


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["scale", "leg", *BASE], "--mass: required"),
        (["scale", "body", *BASE, "--mass", "70", "--side", "left"], "--side applies"),
        (["scale", "arm", *BASE, "--mass", "70", "--variant", "gait"], "--variant applies"),
        (["scale", "leg", *BASE, "--mass", "7000"], "mass"),
        (["scale", "leg", *BASE, "--mass", "70", "--time-range", "2,1"], "--time-range"),
        (["scale", "leg", *BASE[:2], "--marker-set", "no_such_set", "--mass", "70"], "no_such"),
        (["scale", "leg", *BASE, "--mass", "70", "--time-range", "1,1.05"], "static frames"),
    ],
)
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, argv, words):
    out = tmp_path / "s.urdf"
    assert_bad_input(run_main([*argv, "-o", str(out)]), words)
    assert sorted(tmp_path.iterdir()) == []


def test_ik_uses_the_calibrated_set_and_refuses_it_once_the_model_changes(tmp_path, capsys):
    out = tmp_path / "s.urdf"
    status, _, err = run_main(["scale", "leg", *BASE, "--mass", "72.6", "-o", str(out)])
    assert status == 0, err
    assert (tmp_path / "s.markers.toml").is_file()
    from humanbody.model.pinocchio import load_model

    assert load_model(out).metadata.provenance["subject"] == "s"  # named after its file
    angles = tmp_path / "a.csv"
    status, _, err = run_main(
        ["ik", str(out), "--markers", str(WALK), "--lab-axes", "opensim", "-o", str(angles)]
    )
    assert status == 0, err
    assert "calibrated by humanbody scale" in err
    out.write_text(out.read_text(encoding="utf-8").replace("subject", "subjekt", 1))
    result = run_main(
        [
            "ik",
            str(out),
            "--markers",
            str(WALK),
            "--lab-axes",
            "opensim",
            "-o",
            str(tmp_path / "b.csv"),
        ]
    )
    assert_bad_input(result, "model_sha256")
    assert not (tmp_path / "b.csv").exists()


def test_ik_and_id_write_their_figures_beside_the_data_unless_told_not_to(tmp_path):
    urdf = tmp_path / "s.urdf"
    argv = ["scale", "leg", *BASE, "--mass", "72.6", "--floating-base", "-o", str(urdf)]
    assert run_main(argv)[0] == 0
    ik = ["ik", str(urdf), "--markers", str(WALK), "--lab-axes", "opensim", "--floating-base"]
    assert run_main([*ik, "--no-figures", "-o", str(tmp_path / "a.mot")])[0] == 0
    assert not list(tmp_path.glob("a*.png"))
    status, stdout, err = run_main([*ik, "-o", str(tmp_path / "b.mot")])
    assert status == 0, err
    assert {p.name for p in tmp_path.glob("b*.png")} == {"b.png", "b_marker_errors.png"}
    assert "b.png" in stdout
    loads = ["--loads", str(DATA / "subject01_walk1_grf.xml"), "--coordinate-map", "opensim"]
    id_ = ["id", str(urdf), "--angles", str(tmp_path / "b.mot"), *loads, "--lab-axes", "opensim"]
    assert run_main([*id_, "-o", str(tmp_path / "m.sto")])[0] == 0
    assert {p.name for p in tmp_path.glob("m*.png")} == {"m.png", "m_gait_cycle.png"}
    assert run_main([*id_, "--no-figures", "-o", str(tmp_path / "n.sto")])[0] == 0
    assert not list(tmp_path.glob("n*.png"))
    # The same loads without --lab-axes: OpenSim's y-up lab read as our z-up world. Refused,
    # naming the plate's mean reaction over its loaded samples, from the .mot itself.
    import re

    import numpy as np

    grf = np.loadtxt(DATA / "subject01_walk1_grf.mot", skiprows=7)
    right = grf[:, 1:4]  # ground_force_vx, vy, vz of the right foot's plate
    mean = right[np.linalg.norm(right, axis=1) > 50.0].mean(axis=0)
    angle = np.degrees(np.arccos(mean[2] / np.linalg.norm(mean)))  # from our z, the lab's -y
    result = run_main([*id_[:-2], "--no-figures", "-o", str(tmp_path / "y.sto")])
    assert_bad_input(result, f"points {angle:.0f} deg from up in our z-up world (expected within")
    said = re.search(r"\((-?\d+), (-?\d+), (-?\d+)\) N\)", result[2])
    assert said is not None and np.allclose([float(v) for v in said.groups()], mean, atol=0.5)
    assert "--lab-axes X,Y,Z (opensim" in result[2]
    assert not (tmp_path / "y.sto").exists()


def test_ik_reads_the_markers_in_the_static_trials_lab_axes_and_says_a_lying_pelvis(tmp_path):
    """Without --lab-axes, ik takes the lab axes scale read the static trial in (the
    calibrated set's lab_axes), says so, and fits as with them given. Given our own axes on
    OpenSim's y-up lab, the fitted pelvis lies on its side: said in one line with its lean,
    the lean recomputed here from the written base pose."""
    import numpy as np
    import pinocchio as pin

    from humanbody.motion.opensim_table import read_table

    urdf = tmp_path / "s.urdf"
    argv = ["scale", "leg", *BASE, "--mass", "72.6", "--floating-base", "-o", str(urdf)]
    assert run_main(argv)[0] == 0
    ik = ["ik", str(urdf), "--markers", str(WALK), "--floating-base", "--no-figures"]
    status, _, err = run_main([*ik, "-o", str(tmp_path / "a.mot")])
    assert status == 0, err
    assert "its static trial's lab axes, x,-z,y; --lab-axes sets others)" in err
    assert "leans" not in err
    assert run_main([*ik, "--lab-axes", "opensim", "-o", str(tmp_path / "b.mot")])[0] == 0
    assert (tmp_path / "a.mot").read_bytes() == (tmp_path / "b.mot").read_bytes()
    status, _, err = run_main([*ik, "--lab-axes", "x,y,z", "-o", str(tmp_path / "c.mot")])
    assert status == 0, err
    table = read_table(tmp_path / "c.mot")
    values = table.values()
    rpy = np.radians(values[:, [table.labels.index(f"base_{a}") for a in ("roll", "pitch", "yaw")]])
    up = np.mean([pin.rpy.rpyToMatrix(*r)[:, 2] for r in rpy], axis=0)
    lean = np.degrees(np.arccos(up[2] / np.linalg.norm(up)))
    assert lean > 60
    assert f"the fitted base leans {lean:.0f} deg from our z-up world's up" in err
    assert "give --lab-axes" not in err  # the axes were given: no hint to give them
    # The same set given by name: not scale's default, so no lab axes; the hint then.
    mine = ["--marker-set", str(tmp_path / "s.markers.toml")]
    status, _, err = run_main([*ik, *mine, "-o", str(tmp_path / "d.mot")])
    assert status == 0, err
    assert "leans" in err and "if the lab is y-up, give --lab-axes (opensim = x,-z,y)" in err
