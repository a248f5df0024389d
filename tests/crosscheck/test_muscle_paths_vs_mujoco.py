"""The elbow muscles' exported MJCF paths (via points, the TRI wrap cylinder with a side site)
in MuJoCo against ``muscle.path.muscle_path`` (the registry's rows; docs/export.md)."""

from __future__ import annotations

import pytest

from tests.crosscheck._registry import family_tests

pytest.importorskip("mujoco", reason="MuJoCo is a test dependency: pip install -e .[engines]")

FAMILY = "muscle_paths_vs_mujoco"

test_registry_check, test_negative_control = family_tests(FAMILY)
