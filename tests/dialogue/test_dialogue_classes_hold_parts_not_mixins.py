"""The dialogue is made of classes that hold their parts: no class of dialogue/ is built
from several bases, and the only bases dialogue/ defines for itself are the roots of a
catalogue (each question the robot asks is a `Question`, each rewrite of a request a
`Rewrite`)."""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from abc import ABC
from typing import Protocol

import diagbt_tui.dialogue as dialogue
from diagbt_tui.dialogue.questions import Question
from diagbt_tui.dialogue.routing import Rewrite

CATALOGUE_ROOTS = {Question, Rewrite}
NOT_A_MIXIN = {object, ABC, Protocol}


def _dialogue_classes() -> list[type]:
    classes = []
    for info in pkgutil.iter_modules(dialogue.__path__):
        module = importlib.import_module(f"{dialogue.__name__}.{info.name}")
        classes += [c for _, c in inspect.getmembers(module, inspect.isclass)
                    if c.__module__ == module.__name__]
    return classes


def test_every_dialogue_class_has_at_most_one_base() -> None:
    several = {c.__qualname__: [b.__name__ for b in c.__bases__]
               for c in _dialogue_classes()
               if len([b for b in c.__bases__ if b not in NOT_A_MIXIN]) > 1}
    assert several == {}


def test_a_dialogue_base_is_only_a_catalogue_root() -> None:
    inherits = {c.__qualname__: b.__name__ for c in _dialogue_classes() for b in c.__bases__
                if b.__module__.startswith(dialogue.__name__) and b not in CATALOGUE_ROOTS}
    assert inherits == {}


def test_the_check_sees_the_session_and_its_parts() -> None:
    names = {c.__name__ for c in _dialogue_classes()}
    assert {"Session", "PlanRunner", "LiveEdits", "WhichOne"} <= names
