"""Shared fixtures: a small shipped pack and an empty memory folder, both in tmp."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.memory.store import SkillStore

PRIMITIVES = """\
skills:
  - name: go_to
    kind: action
    params: [{name: target, type: place}]
    description: drive to a place
    synonyms: [go to, head to]
  - name: look_for
    kind: action
    params: [{name: object, type: object}]
    synonyms: [look for, search for]
  - name: pick
    kind: action
    params: [{name: object, type: object}]
    synonyms: [pick up, grab]
  - name: is_visible
    kind: condition
    params: [{name: object, type: object}]
"""

PACK_SKILL = """\
name: stir
kind: action
params: [{name: container, type: container}]
synonyms: [stir]
"""


@pytest.fixture
def shipped_dir(tmp_path: Path) -> Path:
    folder = tmp_path / "shipped"
    (folder / "mdi-bt" / "cooking").mkdir(parents=True)
    (folder / "primitives.yaml").write_text(PRIMITIVES, encoding="utf-8")
    (folder / "mdi-bt" / "cooking" / "stir.yaml").write_text(PACK_SKILL, encoding="utf-8")
    return folder


@pytest.fixture
def user_dir(tmp_path: Path) -> Path:
    return tmp_path / "memory"


@pytest.fixture
def store(shipped_dir: Path, user_dir: Path) -> SkillStore:
    return SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
