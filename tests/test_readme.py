"""The README's Library snippet runs as written."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

import humanbody as hb

README = Path(__file__).resolve().parents[1] / "README.md"


def _library_snippet() -> str:
    section = README.read_text(encoding="utf-8").split("\n## Library\n", 1)[1]
    match = re.search(r"```python\n(.*?)```", section, re.DOTALL)
    assert match is not None, "no ```python block under ## Library"
    return match.group(1)


def test_library_snippet_runs_and_its_poses_are_the_written_models(tmp_path, monkeypatch):
    """The snippet writes arm.urdf; its poses equal frame_poses on that file; humerus = 0.30 m."""
    monkeypatch.chdir(tmp_path)
    ns: dict[str, object] = {}
    exec(compile(_library_snippet(), str(README), "exec"), ns)

    assert (tmp_path / "arm.urdf").is_file()
    q, poses = ns["q"], ns["poses"]
    from_file = hb.load_model(tmp_path / "arm.urdf")
    again = hb.frame_poses(from_file, q, ["effector", "elbow", "shoulder"])
    for frame in ("effector", "elbow"):
        assert poses[frame].shape == (1, 4, 4)
        np.testing.assert_allclose(poses[frame], again[frame], atol=1e-15)
    humerus = np.linalg.norm(again["elbow"][0, :3, 3] - again["shoulder"][0, :3, 3])
    assert abs(humerus - 0.30) < 1e-12  # the measured length of the snippet's Subject
    # The snippet's q flexes the elbow: the effector is not where it is at the neutral pose.
    neutral = hb.frame_poses(from_file, np.zeros((1, from_file.model.nq)), ["effector"])
    assert np.linalg.norm(poses["effector"][0, :3, 3] - neutral["effector"][0, :3, 3]) > 0.1


def _lab_workflow() -> tuple[dict[str, str], list[list[str]]]:
    """The ``sh`` block under ## Lab workflow: its variables and its humanbody command lines."""
    import shlex

    section = README.read_text(encoding="utf-8").split("\n## Lab workflow\n", 1)[1]
    match = re.search(r"```sh\n(.*?)```", section, re.DOTALL)
    assert match is not None, "no ```sh block under ## Lab workflow"
    variables, commands = {}, []
    for line in match.group(1).splitlines():
        words = shlex.split(line, comments=True)
        if not words:
            continue
        if "=" in words[0] and len(words) == 1:
            name, value = words[0].split("=", 1)
            variables[name] = value
            continue
        assert words[0] == "humanbody", line
        commands.append(words[1:])
    return variables, commands


def _opensim_table(path: Path) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """A .mot/.sto read by OpenSim itself (an independent reader of our files)."""
    import opensim

    table = opensim.TimeSeriesTable(str(path))
    labels = list(table.getColumnLabels())
    t = np.array(table.getIndependentColumn())
    return t, {k: table.getDependentColumn(k).to_numpy() for k in labels}


@__import__("pytest").mark.slow  # the README's four lab commands end to end
@__import__("pytest").mark.drawn_figures
def test_the_lab_workflow_runs_as_written_on_the_shipped_trial(tmp_path, monkeypatch, capsys):
    """scale, ik and id of the README on OpenSim's subject 01, in-process and as written (the
    repository's root for ``D``'s relative path); the angles against OpenSim's own IK of the trial
    (gait2354, ``subject01_walk1_ik.mot``), read by OpenSim."""
    pytest = __import__("pytest")
    pytest.importorskip("opensim")
    from humanbody.cli import main

    variables, commands = _lab_workflow()
    root = README.parent
    assert [c[0] for c in commands] == ["scale", "ik", "id", "view"]
    monkeypatch.chdir(tmp_path)
    for words in commands:
        argv = [w.replace("$D", str(root / variables["D"])) for w in words]
        assert main(argv) == 0, argv
    err = capsys.readouterr().err
    assert "calcn_l" in err  # the left plate's load left out, said
    for name in (
        "s01.urdf",
        "s01.markers.toml",
        "angles.mot",
        "angles_marker_errors.sto",
        "id.sto",
        "walk.html",
    ):
        assert (tmp_path / name).is_file(), name
    # the figures the README promises beside the data, drawn (a real picture, not a stub)
    from PIL import Image

    for name in ("angles.png", "angles_marker_errors.png", "id.png", "id_gait_cycle.png"):
        with Image.open(tmp_path / name) as image:
            assert min(image.size) > 300, name

    t, ours = _opensim_table(tmp_path / "angles.mot")
    t_os, theirs = _opensim_table(root / variables["D"] / "subject01_walk1_ik.mot")
    inside = (t_os >= t[0]) & (t_os <= t[-1])
    # measured 2026-12-23: hip flexion 2.2 deg RMS (r 0.9986), knee 3.6 (0.9992), ankle 2.3 (0.972)
    for mine, osim, sign, rms_max, r_min in (
        ("hip_flexion_r", "hip_flexion_r", 1, 3.0, 0.995),
        ("knee_flexion_r", "knee_angle_r", -1, 4.5, 0.995),
        ("ankle_dorsiflexion_r", "ankle_angle_r", 1, 3.0, 0.96),
    ):
        x = np.interp(t_os[inside], t, ours[mine])
        y = sign * theirs[osim][inside]
        assert np.sqrt(np.mean((x - y) ** 2)) < rms_max, mine
        assert np.corrcoef(x, y)[0, 1] > r_min, mine
    assert ours["knee_flexion_r"].min() > -10.0 + 0.5  # never at the hyperextension limit

    _, moments = _opensim_table(tmp_path / "id.sto")
    assert len(moments["ankle_dorsiflexion_r_moment"]) == len(t)
    # Walking's push-off: a plantarflexor moment of 1-2 N m/kg (Winter 2009, Biomechanics and
    # Motor Control of Human Movement, 4th ed., ch. 5: about 1.5 N m/kg in normal gait).
    assert 1.0 < -moments["ankle_dorsiflexion_r_moment"].min() < 2.0
    # --per-kg says so in the header, read back by OpenSim as the table's metadata
    import opensim

    meta = opensim.TimeSeriesTable(str(tmp_path / "id.sto"))
    assert meta.getTableMetaDataAsString("body_mass_kg") == "72.6"  # scale --mass 72.6
    assert meta.getTableMetaDataAsString("units") == "N m/kg, N/kg"
