"""C3D files that disagree with themselves, as other labs' files do (ezc3d's test files,
pyomeca/ezc3d_c3dTestFiles, GPL-3.0, not shipped: each case is written here to show it):

* Kistler.c3d: POINT:SCALE -1 (floats) but the header's scale factor +1 and the data 2-byte
  integers (ezc3d reads integers): it was refused as truncated; and a plate-only file: POINT:RATE 0
  (the analog rate in ANALOG:RATE only) and no POINT:UNITS (its corners are in mm, ezc3d takes
  metres): it was refused for its rate, and would then have put the plate 860 m away.
"""

from __future__ import annotations

import struct
import warnings

import numpy as np
import pytest

from humanbody.exceptions import MarkerError
from humanbody.motion.loads import read_loads
from humanbody.motion.markers import check_c3d_size
from humanbody.warnings import ExternalLoadsWarning

ezc3d = pytest.importorskip("ezc3d")


def _points_c3d(path, frames=29, rate=100.0):  # two points in mm, every one recorded
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [rate]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = ["a", "b"]
    c3d["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    xyz = np.random.default_rng(0).uniform(-500, 500, (4, 2, frames))
    xyz[3] = 0.0
    c3d["data"]["points"] = xyz
    c3d.write(str(path))
    return xyz[:3]


def test_the_headers_scale_factor_gives_the_size_of_a_value(tmp_path):
    """Kistler's case: POINT:SCALE negative (floats) but the header's scale factor positive
    and the data 2-byte integers: the size the header's sign gives is the one checked."""
    path = tmp_path / "kistler.c3d"
    _points_c3d(path)
    point = ezc3d.c3d(str(path))["parameters"]["POINT"]
    assert point["SCALE"]["value"][0] < 0
    data = bytearray(path.read_bytes())
    start = (struct.unpack("<H", data[16:18])[0] - 1) * 512
    data[12:16] = struct.pack("<f", 0.1)  # words 7-8: the header's scale factor, positive
    ints = tmp_path / "ints.c3d"
    ints.write_bytes(bytes(data[: start + 29 * 2 * 4 * 2]))  # 29 frames x 2 points x 4 int16
    check_c3d_size(ints, "ints.c3d", point)  # the integers' size: accepted
    short = tmp_path / "short.c3d"
    short.write_bytes(ints.read_bytes()[:-2])
    with pytest.raises(MarkerError, match="file size"):
        check_c3d_size(short, "short.c3d", point)


def _patch_point_rate(path, old, new):
    """The points' rate, in the header (words 11-12) and each parameter that holds it (POINT
    and TRIAL's RATE): ezc3d writes no rate of 0."""
    data = bytearray(path.read_bytes())
    was, now = struct.pack("<f", old), struct.pack("<f", new)
    assert data[20:24] == was
    data[20:24] = now
    at = data.find(b"RATE")
    while at >= 0:
        if data[at + 8 : at + 12] == was:  # name, offset (2), type (1), dimensions (1): data
            data[at + 8 : at + 12] = now
        at = data.find(b"RATE", at + 1)
    path.write_bytes(bytes(data))


def _plate_c3d(path, corners_mm, force):
    from tests.motion.test_loads import _int_parameter

    n = force.shape[1]
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [60.0]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = ["m1"]
    c3d["parameters"]["POINT"]["UNITS"]["value"] = []
    c3d["data"]["points"] = np.full((4, 1, n // 10), np.nan)
    c3d["parameters"]["ANALOG"]["RATE"]["value"] = [600.0]
    c3d["parameters"]["ANALOG"]["LABELS"]["value"] = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    c3d["data"]["analogs"] = np.vstack([force, np.zeros((3, n))])[None]
    _int_parameter(c3d, "FORCE_PLATFORM", "USED", [1], [1])
    _int_parameter(c3d, "FORCE_PLATFORM", "TYPE", [2], [1])
    _int_parameter(c3d, "FORCE_PLATFORM", "ZERO", [1, 0], [2])
    _int_parameter(c3d, "FORCE_PLATFORM", "CHANNEL", range(1, 7), [6, 1])
    c3d.add_parameter("FORCE_PLATFORM", "CORNERS", np.asarray(corners_mm, float).T[:, :, None])
    c3d.add_parameter("FORCE_PLATFORM", "ORIGIN", np.zeros((3, 1)))
    c3d.write(str(path))
    _patch_point_rate(path, 60.0, 0.0)
    return path


def test_a_plate_only_file_without_a_point_rate_or_units(tmp_path):
    """Kistler's plate-only case, y-up: POINT:RATE 0, ANALOG:RATE 600 Hz, no POINT:UNITS,
    a 600 x 500 mm plate whose top is at y = 50 mm and no marker: the times are k / 600 s, the
    corners are read in mm (said in one line), and the force pushing up (+y) is the reaction."""
    n = 100
    force = np.zeros((3, n))
    force[2] = np.linspace(10.0, 800.0, n)  # the plate's z: along the lab's y (its normal)
    corners = [[860, 50, 55], [860, 50, 555], [260, 50, 555], [260, 50, 55]]
    path = _plate_c3d(tmp_path / "plates.c3d", corners, force)
    assert ezc3d.c3d(str(path))["parameters"]["POINT"]["RATE"]["value"][0] == 0.0
    with warnings.catch_warnings(record=True) as said:
        warnings.simplefilter("always")
        (load,) = read_loads(path, platform_bodies={1: "foot"}).loads
    lines = {str(w.message) for w in said if w.category is ExternalLoadsWarning}
    assert lines == {
        f"{path}: POINT:UNITS not given: the force plates' corners read in mm "
        "(the plate 600 mm long)"
    }
    np.testing.assert_allclose(load.t, np.arange(n) / 600.0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(load.point[0], [0.56, 0.05, 0.305], rtol=0, atol=1e-12)
    plate = ezc3d.c3d(str(path), extract_forceplat_data=True)["data"]["platform"][0]
    np.testing.assert_allclose(np.abs(load.force), np.abs(plate["force"].T), rtol=1e-12)
    assert np.abs(load.force[:, [0, 2]]).max() < 1e-9 * np.abs(load.force[:, 1]).max()
    assert load.force[-1, 1] == pytest.approx(800.0)  # the reaction pushes up, +y


def test_a_plate_whose_size_fits_no_unit_is_refused(tmp_path):
    force = np.zeros((3, 100))
    force[2] = 500.0
    corners = [[0, 0, 0], [0, 0, 5000], [6000, 0, 5000], [6000, 0, 0]]  # 6000 units across
    path = _plate_c3d(tmp_path / "odd.c3d", corners, force)
    with pytest.raises(Exception, match="POINT:UNITS: not given, and the plates' corners"):
        read_loads(path, platform_bodies={1: "foot"})


def _labelled_c3d(path, labels):
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [100.0]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = list(labels)
    c3d["parameters"]["POINT"]["UNITS"]["value"] = ["mm"]
    xyz = np.ones((4, len(labels), 10))
    xyz[:3] *= np.arange(len(labels))[None, :, None] * 10.0 + 5.0  # none at (0, 0, 0): missing
    c3d["data"]["points"] = xyz
    c3d.write(str(path))
    return path


def test_vicon_subject_prefixes_are_taken_off_to_find_the_used_markers(tmp_path):
    """Vicon Nexus writes each label with its subject's name (ezc3d's Vicon test file:
    ``Daphnee:ASISr`` beside a prop's ``boite:gauche_ext``): a marker set's ``ASISr`` finds
    ``Daphnee:ASISr``, said in one line; the prop's labels stay as they are."""
    from humanbody.motion.markers import read_markers
    from humanbody.warnings import InputColumnsWarning

    labels = ["boite:gauche_ext", "Daphnee:ASISr", "Daphnee:ASISl", "Daphnee:KNEr"]
    path = _labelled_c3d(tmp_path / "vicon.c3d", labels)
    with pytest.warns(
        InputColumnsWarning, match=r"subject 'Daphnee' read without their prefix 'Daphnee:' \(3"
    ):
        data = read_markers(path, used=["ASISr", "ASISl"])
    assert data.names == ("boite:gauche_ext", "ASISr", "ASISl", "KNEr")
    np.testing.assert_allclose(data.xyz[0, 1], [0.015, 0.015, 0.015])
    # Two subjects each with the marker: refused, naming both prefixes.
    two = _labelled_c3d(tmp_path / "two.c3d", ["A:ASISr", "B:ASISr", "A:ASISl"])
    with pytest.raises(MarkerError, match=r"found under two subjects' prefixes \(A:, B:\)"):
        read_markers(two, used=["ASISr"])
    # Names the file has in full need no prefix taken off, and none is.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert read_markers(path, used=["Daphnee:ASISr"]).names == tuple(labels)


def test_a_y_up_plate_is_refused_without_lab_axes_and_said_with_ours_given(tmp_path):
    """The y-up plate above (its reaction along the lab's +y): read for id on a z-up model
    without --lab-axes it is refused, naming the plate, its 90 deg from up and the option;
    with the lab's axes (opensim: our z is the lab's y) it points up, nothing said; with our
    own axes stated (x,y,z) it is said in one line and read."""
    from pathlib import Path

    from humanbody.exceptions import LoadError
    from humanbody.model.pinocchio import load_model
    from humanbody.workflows.lab import read_id_loads

    n = 100
    force = np.zeros((3, n))
    force[2] = np.linspace(100.0, 800.0, n)
    corners = [[860, 50, 55], [860, 50, 555], [260, 50, 555], [260, 50, 55]]
    path = _plate_c3d(tmp_path / "plates.c3d", corners, force)
    urdf = Path(__file__).resolve().parents[2] / "models" / "urdf" / "leg_default.urdf"
    robot = load_model(urdf)
    plate = [(1, "foot")]

    def said(**kwargs):  # the ground-reaction lines read_id_loads says
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            loads = read_id_loads(robot, path, platform_bodies=plate, **kwargs)
        return loads, [str(w.message) for w in caught if "ground reaction" in str(w.message)]

    with pytest.raises(LoadError, match=r"platform1: the ground reaction points 90 deg from up"):
        said()
    loads, lines = said(lab_axes="opensim")
    assert lines == [] and loads.loads[0].force[:, 2].min() > 0  # the lab's +y is our +z
    _, lines = said(lab_axes="x,y,z")
    assert len(lines) == 1 and lines[0].endswith("N), with the lab axes given")
    assert "90 deg from up" in lines[0] and "mostly along +y" in lines[0]
