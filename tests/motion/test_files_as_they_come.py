"""Real lab files as they come (issue 21, item 1): times printed at limited precision, gaps of
markers that the fit does not use, leading and trailing frames without a used marker.

The files are examples/data/'s public trials (see each source.toml); OpenSim reads the same
files as the reference where it can (its Python build here has no C3D adapter)."""

from __future__ import annotations

import numpy as np
import pytest

from humanbody.exceptions import MarkerError
from humanbody.motion.markers import read_markers
from humanbody.motion.opensim_table import read_table
from humanbody.motion.timebase import printed_decimals, uniform_grid
from humanbody.warnings import InputColumnsWarning, MarkerZerosWarning, TrimmedFramesWarning
from tests._cli import assert_bad_input, run_main
from tests.cli.test_bad_numbers import _trc
from tests.motion.test_ik import MODELS

DATA = MODELS.parents[1] / "examples" / "data"
WALK = DATA / "opensim-subject01-walk"
TRC = WALK / "subject01_walk1.trc"
C3D = DATA / "opensim-test-walking-c3d" / "test_walking.c3d"
#: The right-leg markers of test_walking.c3d (Vicon FULLBODY_2009).
RIGHT_LEG = ("RASI", "LASI", "RPSI", "LPSI", "RTH1", "RTH2", "RTH3", "RLFC", "RMFC", "RTB1",
             "RTB2", "RTB3", "RLMAL", "RMMAL", "RCAL", "RMT1", "RMT2")  # fmt: skip


def test_printed_precision():
    assert [printed_decimals(t) for t in ("0.017000", "0.0017", "0", "2.5", "1.6667e-02")] == [
        3, 4, 0, 1, 6
    ]  # fmt: skip
    assert printed_decimals("nan") is None


def test_opensim_trc_with_times_to_3_decimals_is_read_as_opensim_reads_it():
    """subject01_walk1.trc (60 Hz, times 0.017000, 0.033000): refused before ("Time (row 8):
    step 0.017 s: not uniform at DataRate 60 Hz"); now t = i/60, within the 0.0005 s the times
    are printed to of OpenSim's, and every marker OpenSim's value / 1000."""
    osim = pytest.importorskip("opensim")
    data = read_markers(TRC)
    table = osim.TimeSeriesTableVec3(str(TRC))
    theirs = np.array(table.getIndependentColumn())
    np.testing.assert_allclose(data.t, np.arange(151) / 60.0, rtol=0, atol=1e-15)
    assert np.abs(data.t - theirs).max() <= 0.0005
    assert list(table.getColumnLabels()) == list(data.names)
    m = table.getMatrix()
    xyz = np.array([[[m.getElt(k, j)[i] for i in range(3)] for j in range(m.ncol())]
                    for k in range(m.nrow())])  # fmt: skip
    assert np.abs(xyz / 1000.0 - data.xyz).max() <= 1e-9


def test_a_dropped_frame_is_refused_naming_its_row(tmp_path):
    lines = TRC.read_text().splitlines()
    lines[2] = lines[2].replace("       151", "       150", 1)
    del lines[6 + 40]  # frame 41 (t = 0.667 s), file line 47
    path = tmp_path / "dropped.trc"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(MarkerError, match=r"Time \(row 47\): 0\.683 s is 0\.033 s after the row"):
        read_markers(path)


def test_opensim_mot_times_agree_with_their_rate():
    """The GRF .mot (600 Hz, 0.0017, 0.0033: 4 decimals) and OpenSim's IK .mot (8 decimals):
    the grid of the rate, within half a unit of the printed digit of OpenSim's times."""
    osim = pytest.importorskip("opensim")
    for name, rate, unit in (
        ("subject01_walk1_grf.mot", 600, 5e-5),
        ("subject01_walk_IK.mot", 60, 5e-9),
    ):
        table = read_table(WALK / name)
        texts = [table.cells(k)[0] for k in range(len(table.lines))]
        theirs = np.array(osim.TimeSeriesTable(str(WALK / name)).getIndependentColumn())
        grid = uniform_grid(np.array(texts, dtype=float), texts)
        assert grid.t is not None and grid.tolerance == pytest.approx(unit)
        assert grid.step == pytest.approx(1 / rate, rel=1e-12)
        assert np.abs(grid.t - theirs).max() <= unit
        assert uniform_grid(np.delete(theirs, 40), np.delete(texts, 40)).t is None


def test_id_low_pass_filters_opensims_3d_ik_mot(tmp_path):
    """subject01_walk1_ik.mot (gait2354, 60 Hz, times printed 0.417000; both plates' columns
    named ground_force_vx ...): refused before ("ground_force_vx: column appears twice"), and
    its times were not even for --cutoff; now filtered, at OpenSim's times to 0.0005 s. An old
    motion file without version and inDegrees is in degrees, as OpenSim's Storage reads it."""
    osim = pytest.importorskip("opensim")
    mot = WALK / "subject01_walk1_ik.mot"
    out = tmp_path / "id.csv"
    argv = ["id", MODELS / "leg_default.urdf", "--angles", mot, "--coordinate-map",
            "opensim-gait2392", "--skip-unknown-columns", "--allow-out-of-range", "--cutoff", "6",
            "-o", out]  # fmt: skip
    status, _, err = run_main(argv)
    assert status == 0, err
    assert "angles read in degrees, as OpenSim's Storage reads such a file" in err
    assert osim.Storage(str(mot)).isInDegrees()
    t = np.loadtxt(out, delimiter=",", skiprows=1, usecols=0)
    theirs = np.array(osim.TimeSeriesTable(str(mot)).getIndependentColumn())
    assert np.abs(t - theirs).max() <= 0.0005
    np.testing.assert_allclose(np.diff(t), 1 / 60, rtol=1e-9)
    lines = mot.read_text().splitlines()
    first = lines.index("endheader") + 2
    del lines[first + 30]  # a dropped frame (t = 0.9 s): still refused, naming the sample
    dropped = tmp_path / "dropped.mot"
    dropped.write_text("\n".join(lines).replace("nRows=73", "nRows=72") + "\n")
    argv[3] = dropped
    assert_bad_input(run_main(argv), "t (sample 31, t = 0.917 s): step 0.034 s against the median")


def test_c3d_gaps_of_unused_markers_are_not_judged_and_the_edges_are_trimmed():
    """test_walking.c3d: refused before for C7, which a leg's set does not use ("C7: missing
    for 65 frames"); with the right-leg markers, frames 1-293 and 714-806 (where they are not
    all recorded) are left out with one warning, and the rest is read as ezc3d reads it."""
    ezc3d = pytest.importorskip("ezc3d")
    with pytest.raises(MarkerError, match="C7: missing for 65 frames"):
        read_markers(C3D)
    with pytest.warns(TrimmedFramesWarning) as caught:
        data = read_markers(C3D, used=RIGHT_LEG)
    assert [str(w.message) for w in caught] == [
        f"{C3D}: left out frames 1-293 (t = 0-1.168 s), where LPSI (and 4 more used markers) is "
        "missing; frames 714-806 (t = 2.852-3.22 s), where RLFC (and 4 more used markers) is "
        "missing; kept frames 294-713 (t = 1.172-2.848 s)"
    ]
    assert data.first_frame == 293 and data.xyz.shape == (420, 40, 3)
    assert data.trimmed == ((0, 292, "LPSI"), (713, 805, "RLFC"))
    np.testing.assert_allclose(data.t, np.arange(293, 713) / 250.0, rtol=0, atol=1e-12)
    points = ezc3d.c3d(str(C3D))["data"]["points"][:3, :, 293:713] / 1000.0
    expect = np.transpose(points, (2, 1, 0))
    used = [data.names.index(n) for n in RIGHT_LEG]
    assert np.abs(data.xyz[:, used] - expect[:, used]).max() <= 1e-9
    c7 = data.names.index("C7")  # unused: kept as recorded, missing where it is missing
    assert np.isnan(data.xyz[742 - 294 :, c7]).all() and data.filled["C7"] == 0


def test_used_markers_the_file_lacks_or_never_records_are_refused(tmp_path):
    with pytest.raises(MarkerError, match="marker 'RKNE': used by the fit but not in the file"):
        read_markers(C3D, used=("RASI", "RKNE"))
    xyz = np.full((4, 2, 3), 0.5)  # anywhere but (0, 0, 0), which reads as missing
    xyz[:, 1] = np.nan
    trc = _trc(tmp_path / "never.trc", xyz, ["A", "B"])
    with pytest.raises(MarkerError, match=r"B: missing in every frame \(all 4\), and the fit"):
        read_markers(trc, used=("A", "B"))
    apart = np.full((4, 2, 3), 0.5)
    apart[2:, 0] = np.nan
    apart[:2, 1] = np.nan
    trc = _trc(tmp_path / "apart.trc", apart, ["A", "B"])
    with pytest.raises(MarkerError, match=r"B: first recorded at frame 3 .* after A was last"):
        read_markers(trc, used=("A", "B"))
    assert read_markers(trc).xyz.shape == (4, 2, 3)  # without used: every marker, no trimming


def test_ik_refuses_a_used_marker_that_never_appears(tmp_path):
    sets = tmp_path / "s.toml"
    sets.write_text('[markers.A]\nframe = "head"\noffset = [0, 0, 0]\n'
                    '[markers.B]\nframe = "head"\noffset = [0, 0.1, 0]\n')  # fmt: skip
    xyz = np.full((4, 3, 3), 0.5)
    xyz[:, 1] = np.nan
    trc = _trc(tmp_path / "never.trc", xyz, ["A", "B", "C"])
    argv = ["ik", MODELS / "spine_default.urdf", "--markers", trc, "--marker-set", sets]
    assert_bad_input(run_main([*argv, "-o", tmp_path / "a.csv"]), "B: missing in every frame")


def test_an_interior_gap_after_trimming_is_refused_in_one_line_naming_the_files_frames(tmp_path):
    """Frames 1-2 trimmed (B missing), then A missing in frames 5-16 (0.12 s > 0.1 s): the
    refusal names the file's frames, and is the only line (no trimming line before it)."""
    xyz = np.full((20, 2, 3), 0.5)
    xyz[:2, 1] = np.nan
    xyz[4:16, 0] = np.nan
    trc = _trc(tmp_path / "gap.trc", xyz, ["A", "B"])
    with pytest.raises(MarkerError, match=r"A: missing for 12 frames \(0\.12 s, frames 5-16, t = "):
        read_markers(trc, used=("A", "B"))
    sets = tmp_path / "s.toml"
    sets.write_text('[markers.A]\nframe = "head"\noffset = [0, 0, 0]\n'
                    '[markers.B]\nframe = "head"\noffset = [0, 0.1, 0]\n')  # fmt: skip
    argv = ["ik", MODELS / "spine_default.urdf", "--markers", trc, "--marker-set", sets]
    assert_bad_input(run_main([*argv, "-o", tmp_path / "a.csv"]), "frames 5-16, t = 0.04-0.15 s")


def test_a_trc_header_with_two_tabs_between_values_is_read_as_opensim_reads_it(tmp_path):
    """OpenSim's own opensim-core/OpenSim/Examples/Moco/example3DWalking/markers_walk.trc
    separates line 3's values by two tabs ("  100.0<tab><tab>  100.0<tab><tab>    238 ...")
    and line 2's names by one: refused before ("Units: unknown units '238'"). Empty fields are
    dropped, as OpenSim's TRCFileAdapter reads it: the same rate, units and markers."""
    osim = pytest.importorskip("opensim")
    lines = TRC.read_text().splitlines()
    values = [v.strip() for v in lines[2].split("\t")]
    lines[2] = "\t\t".join(f"  {v}" for v in values)
    path = tmp_path / "two_tabs.trc"
    path.write_text("\n".join(lines) + "\n")
    data, ref = read_markers(path), read_markers(TRC)
    assert data.rate == ref.rate == 60.0 and data.names == ref.names
    np.testing.assert_array_equal(data.xyz, ref.xyz)
    table = osim.TimeSeriesTableVec3(str(path))
    assert float(table.getTableMetaDataAsString("DataRate")) == 60.0
    assert table.getTableMetaDataAsString("Units") == "mm"
    assert list(table.getColumnLabels()) == list(data.names)


def _rows_trc(path, times, names=("A",), rate=100.0, frames=None):
    """A TRC of ``names`` at ``times`` (printed as given), DataRate ``rate`` and NumFrames
    ``frames`` (the rows, unless given); every marker at (i + 1, 2i + 1, 3i + 1) mm in row i
    (never at (0, 0, 0), which reads as missing)."""
    n = len(times)
    head = [
        "PathFileType\t4\t(X/Y/Z)\tx.trc",
        "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits",
        f"{rate:g}\t{rate:g}\t{frames if frames is not None else n}\t{len(names)}\tmm",
        "Frame#\tTime\t" + "\t\t\t".join(names),
        "\t\t" + "\t".join(f"X{k + 1}\tY{k + 1}\tZ{k + 1}" for k in range(len(names))),
    ]
    rows = [
        f"{i + 1}\t{t}\t" + "\t".join(f"{i + 1}\t{2 * i + 1}\t{3 * i + 1}" for _ in names)
        for i, t in enumerate(times)
    ]
    path.write_text("\n".join(head + rows) + "\n")
    return path


def test_times_rounded_then_printed_in_full_agree_with_their_rate(tmp_path):
    """opensim-models' Computed_Muscle_Control arm26_elbow_flex.trc prints 120 Hz times
    rounded to 9 decimals with 17 digits (0.09166666699999999): the precision is the 9 the
    doubles were rounded to, not 17 (refused before: "printed to +-5e-18 s")."""
    times = [f"{float(f'{i / 120:.9f}'):.17g}" for i in range(121)]
    assert times[5] == "0.041666666999999998"  # 5 / 120 rounded to 9 decimals, in 17 digits
    data = read_markers(_rows_trc(tmp_path / "arm.trc", times, rate=120))
    np.testing.assert_allclose(data.t, np.arange(121) / 120, rtol=0, atol=1e-15)


def test_a_trc_with_fewer_rows_than_numframes_is_read_with_a_line(tmp_path):
    """opensim-core's own testData/Subject01/MarkerData/walk_free_01.trc says NumFrames 900
    and has 73 rows (a cropped trial; OpenSim reads the 73): read, said in one line. A last
    row cut short (a write stopped mid-row) is refused as truncated."""
    times = [f"{i / 100:.2f}" for i in range(5)]
    path = _rows_trc(tmp_path / "cropped.trc", times, names=("A", "B"), frames=900)
    with pytest.warns(InputColumnsWarning, match="NumFrames: the header says 900; the file has 5"):
        data = read_markers(path)
    assert data.xyz.shape == (5, 2, 3)
    text = path.read_text().rstrip("\n")
    cut = tmp_path / "cut.trc"
    cut.write_text(text[: text.rindex("\t")] + "\n")  # the last row loses its last value
    with pytest.raises(MarkerError, match=r"NumFrames: .* the last one .* cut short: 7 values"):
        read_markers(cut)


def test_times_uniform_at_another_rate_than_dataratess_are_read_as_printed(tmp_path):
    """DataRate 60 Hz, the times at 0.01 s (100 Hz) throughout, as opensim-core's
    Sandbox/futureOrientationInverseKinematics.trc's first rows: OpenSim keeps the printed
    times; so do we, said in one line (refused before: "not uniform at DataRate 60 Hz")."""
    times = [f"{i / 100:.2f}" for i in range(50)]
    path = _rows_trc(tmp_path / "rate.trc", times, rate=60)
    with pytest.warns(InputColumnsWarning, match="DataRate 60 Hz, but the times step 0.01 s"):
        data = read_markers(path)
    assert data.rate == pytest.approx(100.0)
    np.testing.assert_allclose(data.t, np.arange(50) / 100, rtol=0, atol=1e-12)


def test_times_in_ms_or_a_cut_mid_value_are_refused_not_read(tmp_path):
    """The readings above stop where they would mislead: times printed in ms (0, 10, 20 at
    DataRate 100 Hz: read as printed they would make the trial 1000 times too slow) are
    refused naming the Time row; a file with fewer rows than NumFrames whose last row has no
    line break (cut mid-value: 30.25 read as 3) is refused as truncated; a header value left
    empty (CameraRate) keeps the others in their places."""
    path = _rows_trc(tmp_path / "ms.trc", ["0", "10", "20", "30"], rate=100)
    with pytest.raises(MarkerError, match=r"Time \(row 7\).*not uniform at DataRate 100 Hz"):
        read_markers(path)
    cut = _rows_trc(tmp_path / "cut.trc", [f"{i / 100:.2f}" for i in range(5)], frames=9)
    cut.write_text(cut.read_text().rstrip("\n")[:-1])  # "... 12" of "... 12\n", no line break
    with pytest.raises(MarkerError, match="not ended by a line break"):
        read_markers(cut)
    empty = _rows_trc(tmp_path / "empty.trc", [f"{i / 100:.2f}" for i in range(5)])
    lines = empty.read_text().splitlines()
    lines[2] = lines[2].replace("100\t100\t", "100\t\t", 1)
    empty.write_text("\n".join(lines) + "\n")
    data = read_markers(empty)
    assert data.rate == 100.0 and data.xyz.shape == (5, 1, 3)


def test_ik_and_cases_refuse_bad_input_in_one_line_and_write_nothing(tmp_path):
    """On the command line: a TRC cut mid-row, and ``cases --frame`` other than world or
    thesis, each one line naming the field, exit 2, no output."""
    cut = _rows_trc(tmp_path / "cut.trc", [f"{i / 100:.2f}" for i in range(5)], frames=9)
    cut.write_text(cut.read_text().rstrip("\n")[:-1])
    out = tmp_path / "angles.mot"
    urdf = MODELS / "leg_default.urdf"
    assert_bad_input(
        run_main(["ik", urdf, "--markers", cut, "--marker-set", "leg", "-o", out]),
        "NumFrames: the header says 9; the file has 5 rows",
    )
    assert not out.exists()
    folder = tmp_path / "cases"
    status, _, err = run_main(["cases", "--frame", "sideways", "-o", folder])
    assert status == 2 and "--frame: invalid choice: 'sideways'" in err
    assert not folder.exists()


def test_markers_at_exactly_zero_are_read_as_missing_and_said(tmp_path):
    """(0, 0, 0) is how exports write a marker they did not track (Hamner's running trial in
    opensim-models has L.Bicep at zero in all its 600 frames; fitted as a position it pulled
    the whole body's fit to 240 mm RMS): read as missing, in one line with the counts. A
    2-frame run of zeros is a gap the spline fills; a marker at zero throughout is refused
    when the fit uses it; a single coordinate at zero is a position."""
    t = np.arange(20) / 100.0
    xyz = np.empty((20, 3, 3))
    xyz[:, 0] = np.column_stack([0.3 + 0.5 * t, 0.1 + 0 * t, 0.9 - 0.2 * t])  # straight line
    xyz[:, 1] = 0.0
    xyz[:, 2] = np.column_stack([0 * t, 0.2 + t, 1.0 + 0 * t])  # x = 0 on the lab's plane
    truth = xyz[:, 0].copy()
    xyz[5:7, 0] = 0.0
    trc = _trc(tmp_path / "zeros.trc", xyz, ["A", "B", "C"])
    with pytest.warns(
        MarkerZerosWarning,
        match=r"read as missing, at exactly \(0, 0, 0\): B in 20 of 20 frames, A in 2 of 20",
    ):
        data = read_markers(trc, allow_gaps=True)
    assert np.isnan(data.xyz[:, 1]).all()
    np.testing.assert_allclose(data.xyz[:, 0], truth, atol=1e-12)  # the gap filled on the line
    np.testing.assert_array_equal(data.xyz[:, 2], xyz[:, 2])
    with pytest.warns(MarkerZerosWarning), pytest.raises(MarkerError, match="B: missing in every"):
        read_markers(trc, used=("A", "B"))
    with pytest.warns(MarkerZerosWarning) as said:  # a fit's reading names its markers only
        read_markers(trc, used=("A", "C"))
    assert [str(w.message).split(": ", 2)[-1] for w in said] == ["A in 2 of 20 frames"]
