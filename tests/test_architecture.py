"""The layers of docs/architecture.md: imports run one way, down; only reports/ writes files."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "humanbody"
PACKAGES = ("thesis", "spine", "muscle", "fem", "reports")
TOP = ("verify", "visualization", "cli", "__main__")

#: Which layers each layer may import (besides itself).
ALLOWED = {
    "core": set(),
    "spine": {"core", "thesis"},
    "thesis": {"core"},
    "muscle": {"core"},
    "fem": {"core"},
    "verify": {"core", "thesis", "spine", "muscle", "fem"},
    "visualization": {"core"},
    "reports": {"core", "thesis", "spine", "muscle", "fem", "verify", "visualization"},
    "cli": {"core", "thesis", "spine", "muscle", "fem", "verify", "visualization", "reports"},
    "__main__": {"cli"},
    "package": {"core", "thesis", "spine", "muscle", "fem", "visualization", "reports"},
}


def _layer(module: str) -> str:
    parts = module.split(".")
    if len(parts) == 1:
        return "package"
    if parts[1] == "checks":  # the registry verify.py runs
        return "verify"
    return parts[1] if parts[1] in PACKAGES + TOP else "core"


def _modules():
    for path in sorted(SRC.rglob("*.py")):
        name = ".".join(("humanbody", *path.relative_to(SRC).with_suffix("").parts))
        yield name.removesuffix(".__init__"), ast.parse(path.read_text(encoding="utf-8"))


def _imports(tree: ast.AST):
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            if node.module == "humanbody":
                yield from (f"humanbody.{a.name}" for a in node.names)
            else:
                yield node.module
        elif isinstance(node, ast.Import):
            yield from (a.name for a in node.names)


@pytest.mark.parametrize(("module", "tree"), list(_modules()), ids=lambda x: getattr(x, "", x))
def test_imports_run_down_the_layers(module, tree):
    """Every import of ``humanbody`` code (module-level or inside functions) goes down."""
    layer = _layer(module)
    wrong = [
        target
        for target in _imports(tree)
        if target.startswith("humanbody.")
        and target != "humanbody._version"
        and _layer(target) != layer
        and _layer(target) not in ALLOWED[layer]
    ]
    assert not wrong, f"{module} ({layer}) imports {wrong}"


def test_only_reports_import_matplotlib():
    """matplotlib is the reports layer's alone."""
    users = {
        module
        for module, tree in _modules()
        if any(t.split(".")[0] == "matplotlib" for t in _imports(tree))
    }
    assert users and all(_layer(m) == "reports" for m in users), users


def test_only_reports_save_figures_and_files_go_through_one_helper():
    """Figures are saved through ``files.save_figure`` (atomic) only; no module outside
    reports/ and files.py writes with open()/write_text itself."""
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC).as_posix()
        text = path.read_text(encoding="utf-8")
        if rel != "files.py":
            assert ".savefig(" not in text, rel
        if rel.startswith("reports/") or rel == "files.py":
            continue
        assert '.open("w' not in text and "open(path, \"w" not in text, rel
        assert ".write_text(" not in text and ".write_bytes(" not in text, rel
