"""Files at a columnar library's speed (issue 23): the CSV writer and reader through pyarrow give
the bytes and numbers of the per-cell ones, and fk / id read and write Parquet."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from humanbody import files

pa = pytest.importorskip("pyarrow")

RNG = np.random.default_rng(2023)
N = 4000


@pytest.fixture(autouse=True)
def _pyarrow_for_small_tables(monkeypatch):
    """pyarrow takes tables of any size here (small ones go cell by cell otherwise)."""
    from humanbody.motion import columnar

    monkeypatch.setattr(files, "_ARROW_MIN_ROWS", 0)
    monkeypatch.setattr(columnar, "ARROW_MIN_BYTES", 0)


def _per_cell(header, columns):
    """The writer without pyarrow: repr of each float, str of each integer."""
    return files._header_text(header) + "".join(files._rows_text(columns))


def _floats():
    """Floats of every kind: random bit patterns, every decade, whole numbers, the edges of
    pyarrow's positional range, signed zeros, subnormals, NaN and infinities."""
    bits = RNG.integers(0, 2**64, N, dtype=np.uint64).view(np.float64)
    decades = 10.0 ** RNG.uniform(-330, 308, N) * RNG.choice([-1.0, 1.0], N)
    near = 10.0 ** RNG.uniform(-11, 17, N) * RNG.choice([-1.0, 1.0], N)
    whole = np.round(RNG.standard_normal(N) * 10.0 ** RNG.integers(0, 17, N))
    # where pyarrow's layout is rewritten into repr's: 0.0000ddd and d.ddde-7
    small = 10.0 ** RNG.uniform(-9.05, -3.95, N) * RNG.choice([-1.0, 1.0], N)
    edges = [0.0, -0.0, 1e-4, np.nextafter(1e-4, 0), 1e10, np.nextafter(1e10, 0), 1e15, 1e16,
             1e-9, np.nextafter(1e-9, 0), np.nextafter(1e-9, 1), -1.35e-10, 1e22,
             np.nextafter(1e16, 0), 2.0**53, 2.0**53 + 2, 5e-324, 2.2250738585072014e-308,
             1.7976931348623157e308, 0.1, 1 / 3, np.nan, -np.nan, np.inf, -np.inf,
             1e-6, np.nextafter(1e-6, 0), np.nextafter(1e-6, 1), 1e-5, np.nextafter(1e-5, 0),
             5e-5, -5e-6, 5e-7, 9.999999999999999e-05]  # fmt: skip
    return [bits, decades, near, whole, small, np.array(edges * 10)[:N].repeat(N // 200)[:N]]


def test_the_pyarrow_writer_gives_the_per_cell_writers_bytes():
    """Every float as repr writes it (pyarrow's digits, repr's layout), across chunk edges."""
    assert files._arrow() is not None  # this pyarrow passed the probe
    columns = _floats()
    header = [f"c{i}" for i in range(len(columns))]
    assert files.csv_columns(header, columns) == _per_cell(header, columns)


def test_integers_text_and_float32_as_before(monkeypatch):
    """Integers, booleans, text (CSV-quoted) and float32 columns keep their text too."""
    monkeypatch.setattr(files, "_ARROW_CHUNK", 7)  # many blocks
    n = 50
    columns = [
        RNG.integers(-(2**62), 2**62, n),
        np.arange(n, dtype=np.uint16),
        np.array([True, False] * (n // 2)),
        np.array(["a,b", 'say "hi"', "x", "two\nlines", ""] * (n // 5)),
        RNG.standard_normal(n).astype(np.float32),
        [float(i) / 7 for i in range(n)],
    ]
    header = ["i", "u", "b", "s", "f32", "list"]
    assert files.csv_columns(header, columns) == _per_cell(header, columns)


def test_written_file_is_the_same_with_and_without_pyarrow(tmp_path, monkeypatch):
    columns = [np.arange(N) / 1000.0, *_floats()[1:3]]
    header = ["t", "a", "b"]
    fast = files.write_columns(tmp_path / "fast.csv", header, columns).read_bytes()
    monkeypatch.setattr(files, "_ARROW", [None])  # as without pyarrow
    slow = files.write_columns(tmp_path / "slow.csv", header, columns).read_bytes()
    assert fast == slow == _per_cell(header, columns).encode()


# --- reading our CSV -----------------------------------------------------------------------

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "data"


def _odd_numbers():
    """Numbers as people and tools print them: every printf style, signs, bare points,
    padding, long digit strings, subnormals and the largest float."""
    x = np.concatenate([RNG.standard_normal(300), 10.0 ** RNG.uniform(-320, 308, 300)])
    texts = [f % v for v in x.tolist() for f in ("%.17g", "%r", "%.6e", "%.3f", "%E", "%g")]
    texts += ["+1.5", ".5", "5.", " 1.5", "1.5 ", "\t2", "00012", "-0", "1e0001", "-.5e-3",
              "0.1000000000000000055511151231257827021181583404541015625", "0e0",
              "1.7976931348623158e308", "2.4703282292062328e-324", "4.9e-325",
              "123456789012345678901234567890"]  # fmt: skip
    return texts


def _mot_numbers():
    """The numbers of a real OpenSim motion file as printed there (8 decimals, padding)."""
    mot = (EXAMPLES / "opensim-subject01-walk" / "subject01_walk1_ik.mot").read_text()
    rows = mot.split("endheader\n", 1)[1].splitlines()[1:]
    return [cell for row in rows for cell in row.split("\t")]


def _write(tmp_path, cells, *, columns=3, bom="", newline="\n", blank=False):
    cells = cells[: len(cells) // columns * columns]
    rows = [",".join(cells[k : k + columns]) for k in range(0, len(cells), columns)]
    if blank:  # blank lines before the header, between rows and at the end
        rows = [rows[0], "", *rows[1:3], "", "", *rows[3:], ""]
    head = ["", ""] if blank else []
    text = newline.join([*head, ",".join(f"c{j}" for j in range(columns)), *rows]) + newline
    path = tmp_path / "odd.csv"
    path.write_bytes((bom + text).encode("utf-8"))
    return path


def _readers(path, monkeypatch):
    """The values of the pyarrow path, of numpy's (pyarrow hidden) and of the per-field scan."""
    from humanbody.motion import columnar, trajectory

    fast = trajectory._read_fast(path)
    with monkeypatch.context() as m:
        m.setattr(columnar, "_pyarrow_csv", lambda: None)
        numpy_ = trajectory._read_fast(path)
    _, slow, _ = trajectory._read_slow(path, str(path), lambda header: None)
    return fast, numpy_, slow


@pytest.mark.parametrize(
    ("cells", "options"),
    [
        ("odd", {}),
        ("mot", {"columns": 7}),
        ("odd", {"bom": "\ufeff", "newline": "\r\n", "blank": True}),
        ("mot", {"columns": 5, "newline": "\r\n", "blank": True}),
    ],
)
def test_the_pyarrow_reader_gives_the_same_numbers(tmp_path, monkeypatch, cells, options):
    """pyarrow reads the file (not a fallback) and every number is the per-field reader's
    float(), to the bit, as numpy's where numpy reads it."""
    texts = _odd_numbers() if cells == "odd" else _mot_numbers()
    path = _write(tmp_path, texts, **options)
    fast, numpy_, slow = _readers(path, monkeypatch)
    from humanbody.motion import columnar

    assert columnar.arrow_csv_values(path, *_header(path), len(fast[0])) is not None
    assert fast[0] == [f"c{j}" for j in range(options.get("columns", 3))]
    assert fast[1].view(np.int64).tolist() == slow.view(np.int64).tolist()
    if numpy_ is not None:
        assert numpy_[1].view(np.int64).tolist() == slow.view(np.int64).tolist()


def _header(path):
    """The header line (as text, its line ending kept) and its file line."""
    with path.open(newline="", encoding="utf-8-sig") as fh:
        for number, text in enumerate(fh, start=1):
            if text.strip():
                return text, number
    raise AssertionError(path)


BAD = [
    "t,elbow_flexion_r\n0,1_0\n",  # float() reads it, pyarrow does not
    "t,elbow_flexion_r\n0,\u0661\n",  # an Arabic-Indic digit: float() reads it
    "t,elbow_flexion_r\n0,nan\n",
    "t,elbow_flexion_r\n0,-inf\n",
    "t,elbow_flexion_r\n0,\n",
    "t,elbow_flexion_r\n0,1.5e\n",
    't,elbow_flexion_r\n0,"0.5"\n',
    't,elbow_flexion_r\n0,"0.5\n1"\n',
    "t,elbow_flexion_r\n0,0.1,3\n",
    "t,elbow_flexion_r\n0,0.1\n1\n",
    "t,elbow_flexion_r\n0,0.1\r1,0.2\r",
    "t,elbow_flexion_r\n0,0.1\n0,0.2\n",
    "t,elbow_flexion_r\n0,3.0\n",
    "t,elbow_flexion_r\n",
    "t,elbow_flexion_r\n\n\n",
    "t,elbow_flexion_r\n0,0.1\n1,\u00a00.2\n",  # a no-break space: float() strips it
]


@pytest.mark.parametrize("text", BAD)
def test_bad_and_odd_files_read_as_without_pyarrow(tmp_path, monkeypatch, text):
    """The same values, or the same error message, with pyarrow and without it."""
    from humanbody import build_arm, load_model, read_angles
    from humanbody.motion import columnar
    from tests.subjects import adult_male_50th

    robot = load_model(build_arm(adult_male_50th()))
    path = tmp_path / "angles.csv"
    path.write_text(text, encoding="utf-8", newline="")

    def outcome():
        try:
            traj = read_angles(path, robot)
        except Exception as e:
            return type(e), str(e)
        return traj.t.tolist(), traj.angles.tolist()

    with_pyarrow = outcome()
    monkeypatch.setattr(columnar, "_pyarrow_csv", lambda: None)
    assert with_pyarrow == outcome()


# --- Parquet in and out --------------------------------------------------------------------

ARM = Path(__file__).resolve().parents[2] / "models" / "urdf" / "arm_default.urdf"


def _angles(n=1500):
    t = np.arange(n) / 500.0
    return {
        "t": t,
        "elbow_flexion_r": 1.0 + 0.7 * np.sin(3 * t),
        "shoulder_flexion_r": 0.4 * np.cos(5 * t) ** 2,
    }


def test_fk_and_id_read_and_write_parquet_as_csv(tmp_path):
    """--angles FILE.parquet reads as the same table in CSV; -o OUT.parquet holds, read back
    with pyarrow, the float64 columns of -o OUT.csv to the bit."""
    import pyarrow.parquet as pq

    from tests._cli import run_main

    table = _angles()
    csv_in = files.write_columns(tmp_path / "a.csv", list(table), list(table.values()))
    pq_in = tmp_path / "a.parquet"
    pq.write_table(pa.table(table), pq_in)
    for command in ("fk", "id"):
        outs = {}
        for given, out in ((csv_in, "o.csv"), (pq_in, "o.parquet"), (pq_in, "p.csv")):
            argv = [command, ARM, "--angles", given, "-o", tmp_path / out]
            status, _, err = run_main([*argv, *(["--no-figures"] if command == "id" else [])])
            assert status == 0, err
            outs[out] = tmp_path / out
        assert outs["p.csv"].read_bytes() == outs["o.csv"].read_bytes()  # the same numbers in
        back = pq.read_table(outs["o.parquet"])
        header = outs["o.csv"].read_text().splitlines()[0].split(",")
        assert back.column_names == header
        want = np.loadtxt(outs["o.csv"], delimiter=",", skiprows=1)
        got = np.column_stack([c.to_numpy() for c in back.columns])
        assert got.dtype == np.float64
        assert np.array_equal(got.view(np.int64), want.view(np.int64)), command


@pytest.mark.parametrize(
    ("column", "words"),
    [
        (pa.array(["a", "b", "c"]), "elbow_flexion_r: a column of string, expected numbers"),
        (pa.array([0.1, None, 0.2]), "elbow_flexion_r (row 2): empty (null), not a number"),
        (pa.array([0.1, 0.2, float("nan")]), "elbow_flexion_r (row 3): 'nan' is not a finite"),
    ],
)
def test_bad_parquet_angles_name_the_field(tmp_path, column, words):
    import pyarrow.parquet as pq

    from tests._cli import assert_bad_input, run_main

    path = tmp_path / "a.parquet"
    pq.write_table(pa.table({"t": [0.0, 0.1, 0.2], "elbow_flexion_r": column}), path)
    assert_bad_input(run_main(["fk", ARM, "--angles", path]), words)
    (tmp_path / "b.parquet").write_bytes(b"not parquet")
    assert_bad_input(
        run_main(["fk", ARM, "--angles", tmp_path / "b.parquet"]), "cannot read as Parquet"
    )


def test_parquet_without_pyarrow_names_the_extra(tmp_path, monkeypatch):
    """Without pyarrow, -o OUT.parquet stops before any work, naming the extra; CSV is
    written as before (the per-cell writer)."""
    import sys

    from tests._cli import assert_bad_input, run_main

    table = _angles(50)
    angles = files.write_columns(tmp_path / "a.csv", list(table), list(table.values()))
    monkeypatch.setitem(sys.modules, "pyarrow", None)  # import pyarrow raises ImportError
    monkeypatch.setattr(files, "_ARROW", [])
    result = run_main(["fk", ARM, "--angles", angles, "-o", tmp_path / "o.parquet"])
    assert_bad_input(result, "pip install 'humanbody[lab]'")
    assert not (tmp_path / "o.parquet").exists()
    status, _, err = run_main(["fk", ARM, "--angles", angles, "-o", tmp_path / "o.csv"])
    assert status == 0, err
    assert files._ARROW == [None]


def test_small_tables_do_not_import_pyarrow(tmp_path, monkeypatch):
    """Below the thresholds the per-cell writer and numpy's reader run (the same bytes and
    numbers), so that a small command does not pay pyarrow's import."""
    from humanbody.motion import columnar, trajectory

    monkeypatch.setattr(files, "_ARROW_MIN_ROWS", 20_000)
    monkeypatch.setattr(columnar, "ARROW_MIN_BYTES", 1 << 20)

    def refuse():
        raise AssertionError("pyarrow asked for a small table")

    monkeypatch.setattr(files, "_arrow", refuse)
    monkeypatch.setattr(columnar, "_pyarrow_csv", refuse)
    table = _angles(100)
    path = files.write_columns(tmp_path / "a.csv", list(table), list(table.values()))
    header, values = trajectory._read_fast(path)
    assert header == list(table)
    assert np.array_equal(values, np.column_stack(list(table.values())))
