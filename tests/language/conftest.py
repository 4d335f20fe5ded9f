"""The real pieces for the language tests: shipped primitives, the apartment's
entities, the shared all-MiniLM-L6-v2 encoder, loaded once per session."""

from __future__ import annotations

import pytest
import yaml

from diagbt_tui import paths
from diagbt_tui.language.encoder import MiniLMEncoder, shared_encoder
from diagbt_tui.language.entities import Entity
from diagbt_tui.language.understand import Understander
from diagbt_tui.memory.skill import Skill
from diagbt_tui.world.layout import entities, load_layout


@pytest.fixture(scope="session")
def primitives() -> list[Skill]:
    text = (paths.shipped_skills_dir() / "primitives.yaml").read_text(encoding="utf-8")
    return [Skill.from_dict(d) for d in yaml.safe_load(text)["skills"]]


@pytest.fixture(scope="session")
def apartment_entities() -> list[Entity]:
    return entities(load_layout("apartment"))


@pytest.fixture(scope="session")
def encoder() -> MiniLMEncoder:
    return shared_encoder()


@pytest.fixture(scope="session")
def understander(primitives: list[Skill], apartment_entities: list[Entity],
                 encoder: MiniLMEncoder) -> Understander:
    return Understander(primitives, apartment_entities, encoder)
