"""Start-up stays light: importing humanbody and the quick commands load no heavy library.

Timing lives in benchmarks/bench_startup.py; this checks what gets imported, in a fresh
interpreter (this test process has long imported everything).
"""

from __future__ import annotations

import json
import subprocess
import sys

HEAVY = ("scipy", "sklearn", "matplotlib", "meshcat", "anastruct")

_PROBE = """
import contextlib, io, json, sys
HEAVY = {heavy!r}

def loaded():
    return sorted(m for m in sys.modules if m.split(".")[0] in HEAVY)

seen = {{}}
import humanbody
seen["import humanbody"] = loaded()
from humanbody.cli import main
seen["import humanbody.cli"] = loaded()
for argv in (["--version"], ["--help"], ["list"], ["build", "--help"]):
    with contextlib.redirect_stdout(io.StringIO()):
        try:
            main(argv)
        except SystemExit:
            pass
    seen["humanbody " + " ".join(argv)] = loaded()
print(json.dumps(seen))
"""


def test_import_and_quick_commands_load_no_heavy_library():
    """After `import humanbody`, --version, --help, list: no scipy, sklearn, matplotlib, ..."""
    r = subprocess.run(
        [sys.executable, "-c", _PROBE.format(heavy=HEAVY)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    seen = json.loads(r.stdout.strip().splitlines()[-1])
    assert list(seen) == [
        "import humanbody",
        "import humanbody.cli",
        "humanbody --version",
        "humanbody --help",
        "humanbody list",
        "humanbody build --help",
    ]
    assert seen == {step: [] for step in seen}


def test_probe_sees_a_heavy_import():
    """The probe is live: a heavy library imported before `import humanbody` is reported."""
    probe = _PROBE.replace("seen = {{}}", "seen = {{}}\nimport matplotlib")
    assert probe != _PROBE
    r = subprocess.run(
        [sys.executable, "-c", probe.format(heavy=HEAVY)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    assert "matplotlib" in json.loads(r.stdout.strip().splitlines()[-1])["import humanbody"]


_LEAN = """
import contextlib, io, json, sys
from humanbody.cli import main
for argv in (["--version"], ["--help"], ["impact", "--help"], ["view", "--help"]):
    with contextlib.redirect_stdout(io.StringIO()):
        try:
            main(argv)
        except SystemExit:
            pass
print(json.dumps(sorted(m for m in sys.modules if m.split(".")[0] in ("numpy", "pinocchio"))))
"""


def test_the_quick_commands_do_not_even_load_numpy_or_pinocchio():
    """The console script's --version and --help (and a command's --help) build the parser
    from ``constants`` only: neither numpy nor pinocchio is imported (an option's default read
    from ``impact.optimise`` once made ``humanbody --version`` take 1.76x ``import pinocchio``,
    benchmarks/bench_startup.py)."""
    r = subprocess.run([sys.executable, "-c", _LEAN], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout.strip().splitlines()[-1]) == []
