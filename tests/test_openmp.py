"""`import humanbody` chooses OpenMP's passive wait policy, unless it is too late or the
environment already chose. Each case runs in a fresh interpreter: libgomp reads the variable once,
when pinocchio loads it, and this test process has long imported pinocchio."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

_PROBE = "import os{first}; import humanbody; print(os.environ.get('OMP_WAIT_POLICY', 'unset'))"


@pytest.mark.parametrize(
    ("first", "environment", "expected"),
    [
        ("", {}, "PASSIVE"),  # nothing chosen: humanbody chooses before pinocchio loads
        ("", {"OMP_WAIT_POLICY": "active"}, "active"),  # the user's choice wins
        ("", {"GOMP_SPINCOUNT": "10000"}, "unset"),  # so does GNU's own spin setting
        ("; import pinocchio", {}, "unset"),  # too late: left unset, so it tells the truth
    ],
)
def test_wait_policy(first, environment, expected):
    env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
    r = subprocess.run(
        [sys.executable, "-c", _PROBE.format(first=first)],
        env={**env, **environment},
        capture_output=True,
        text=True,
        check=False,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == expected
