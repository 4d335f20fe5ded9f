"""The core (bt, language, memory, dialogue) imports neither Textual nor pymunk, and
the world never imports the UI: checked on the source, module by module."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "diagbt_tui"
CORE = ("bt", "language", "memory", "dialogue")


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


def _modules(package: str) -> list[Path]:
    return sorted((PACKAGE / package).rglob("*.py"))


@pytest.mark.parametrize("package", CORE)
def test_the_core_imports_neither_textual_nor_pymunk_nor_the_world(package: str) -> None:
    for path in _modules(package):
        for name in _imports(path):
            top = name.split(".")[0]
            assert top not in ("textual", "pymunk"), f"{path} imports {name}"
            assert not name.startswith(("diagbt_tui.tui", "diagbt_tui.world")), (
                f"{path} imports {name}"
            )


def test_the_world_never_imports_the_ui() -> None:
    for path in _modules("world"):
        for name in _imports(path):
            assert name.split(".")[0] != "textual", f"{path} imports {name}"
            assert not name.startswith("diagbt_tui.tui"), f"{path} imports {name}"
