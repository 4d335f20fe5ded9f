"""Worlds for the world tests: the default apartment loaded once, copied per test."""

from __future__ import annotations

import pytest

from diagbt_tui.world.world import World


@pytest.fixture(scope="session")
def apartment() -> World:
    """The default world as loaded (never mutate: use `world`)."""
    return World.load("apartment", seed=0)


@pytest.fixture
def world(apartment: World) -> World:
    """A fresh copy of the default world, robot at the dock."""
    return apartment.copy()
