"""The world file: the ids issue 3 fixes, names for the language layer, clear errors."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from diagbt_tui.errors import FileFormatError
from diagbt_tui.language.entities import fits
from diagbt_tui.world.layout import entities, load_layout

ROOMS = {"kitchen", "living_room", "bedroom", "bathroom", "hallway"}
DOORS = {"bedroom_door": False, "bathroom_door": False, "living_room_door": True,
         "kitchen_door": True}
FURNITURE = {
    "kitchen": {"fridge", "stove", "sink", "counter", "kitchen_table", "microwave"},
    "living_room": {"couch", "coffee_table", "tv", "shelf", "desk"},
    "bedroom": {"bed", "nightstand", "wardrobe"},
    "bathroom": {"bathtub", "bathroom_sink", "bathroom_cabinet"},
    "hallway": {"shoe_rack", "charging_dock"},
}
OBJECTS = {"red_mug": "counter", "cup": "counter", "bowl": "counter", "blue_mug": "kitchen_table",
           "spoon": "kitchen_table", "plate": "kitchen_table", "pot": "stove", "apple": "fridge",
           "book": "shelf", "remote": "couch", "pillow": "couch", "keys": "shoe_rack",
           "towel": None, "phone": "bed"}
HOUSEHOLD = {"kettle", "jug", "water_bottle", "soda_can", "juice", "milk", "chips", "noodles",
             "ice_cream", "syrup", "banana", "popcorn", "game", "sponge", "newspaper"}


def test_the_apartment_keeps_the_ids_of_its_rooms_doors_furniture_and_objects() -> None:
    """The ids instructions, tests and transcripts name stay where they are ("the keys"
    on the shoe rack); the household things (kettle, sponge, ...) come on top."""
    lay = load_layout("apartment")
    assert {r.id for r in lay.rooms} == ROOMS
    assert {d.id: d.open for d in lay.doors} == DOORS
    for room, ids in FURNITURE.items():
        assert {f.id for f in lay.furniture if f.room == room} >= ids
    assert {o.id: o.on for o in lay.objects if o.id in OBJECTS} == OBJECTS
    assert {o.id for o in lay.objects} >= HOUSEHOLD
    assert next(o for o in lay.objects if o.id == "apple").inside
    assert next(o for o in lay.objects if o.id == "towel").room == "bathroom"
    assert {o.id for o in lay.obstacles} == {"box", "chair"}
    assert lay.user.on == "couch" and lay.robot.start == "charging_dock"
    assert [o.id for o in lay.objects if not o.known] == ["phone"]


def test_categories_say_which_furniture_opens_and_which_switches_on() -> None:
    lay = load_layout("apartment")
    containers = {f.id for f in lay.furniture if "container" in f.categories}
    devices = {f.id for f in lay.furniture if "device" in f.categories}
    assert containers == {"fridge", "microwave", "wardrobe", "bathroom_cabinet", "pantry",
                          "drawer", "freezer"}
    assert devices == {"stove", "microwave", "tv", "lamp", "console"}


def test_entities_carry_names_aliases_kinds_for_grounding() -> None:
    ents = {e.id: e for e in entities(load_layout("apartment"))}
    assert len(ents) == 67 and all(e.id and e.name and e.aliases for e in ents.values())
    assert ents["red_mug"].name == "red mug" and "mug" in ents["red_mug"].aliases
    assert {"television", "telly"} <= set(ents["tv"].aliases)
    assert {"cell phone", "my phone"} <= set(ents["phone"].aliases)
    assert ents["phone"].room is None  # lost: the robot does not know where it is
    assert ents["kitchen"].kind == "room" and ents["bedroom_door"].kind == "door"
    assert ents["box"].kind == "obstacle" and ents["user"].kind == "user"
    assert "me" in ents["user"].aliases
    assert fits(ents["microwave"], "device") and fits(ents["microwave"], "container")
    assert fits(ents["couch"], "place") and not fits(ents["couch"], "object")


def test_the_layout_module_does_not_import_pymunk() -> None:
    path = Path(__file__).resolve().parents[2] / "diagbt_tui" / "world" / "layout.py"
    tree = ast.parse(path.read_text(encoding="utf-8"))
    names = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    names |= {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert not any(n.split(".")[0] == "pymunk" for n in names)
    assert "diagbt_tui.world.physics" not in names


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        ("size: [14, 10]\nrooms:\n  - id: a\n    rect: [0, 0, 1]\n", 3, "4 numbers"),
        ("size: [14, 10]\nrooms:\n  - {id: a, rect: [0, 0, 5, 5]}\nfurniture:\n"
         "  - {id: f, room: nowhere, rect: [0, 0, 1, 1]}\nuser: {id: u, 'on': f}\n", 5,
         "unknown room"),
        ("size: [14, 10\n", None, "not valid YAML"),
        ("size: [14, 10]\nrooms:\n  - {id: a, rect: [0, 0, 5, 5]}\nfurniture:\n"
         "  - {id: f, room: a, rect: [4, 4, 6, 6]}\nuser: {id: u, 'on': f}\nrobot: {start: f}\n", 5,
         "does not lie inside room"),
    ],
)
def test_a_bad_world_file_is_one_error_with_path_and_line(
    tmp_path: Path, text: str, line: int | None, words: str
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(FileFormatError) as info:
        load_layout(path)
    assert info.value.path == str(path)
    assert words in info.value.message
    if line is not None:
        assert info.value.line == line
    assert "\n" not in str(info.value)


def test_a_missing_world_names_the_file(tmp_path: Path) -> None:
    with pytest.raises(FileFormatError, match="no such world file"):
        load_layout(tmp_path / "nope.yaml")


APARTMENT = Path(__file__).resolve().parents[2] / "worlds" / "apartment.yaml"
ROBOT = "  start: charging_dock"  # the first line of the robot's mapping


def _line_of(text: str, words: str) -> int:
    return text[: text.index(words)].count("\n") + 1


@pytest.mark.parametrize(
    ("old", "new", "at", "words"),
    [
        # a door away from where its rooms meet, which would leave the real gap open
        ("segment: [10.9, 4, 12.1, 4]", "segment: [1, 1, 2, 1]", "  - id: bathroom_door",
         "door 'bathroom_door' does not lie where rooms 'hallway' and 'bathroom' meet"),
        ("between: [kitchen, living_room]", "between: [kitchen, kitchen]", "  - id: archway",
         "opening 'archway' does not lie where rooms"),
        # a number or a state that is not one: a traceback, or `bool("maybe")` = open
        ("mass: 60", "mass: heavy", "  - id: box", "'mass' must be a number more than 0"),
        ("radius: 0.25", "radius: big", ROBOT, "'radius' must be a number more than 0"),
        ("speed: 1.0", "speed: -1", ROBOT, "'speed' must be a number more than 0"),
        ("speed: 1.0", "speed: .nan", "speed: .nan", "'.nan' is not a finite number"),
        ("battery: 100", "battery: 120", ROBOT, "'battery' must be a number from 0 to 100"),
        ("    open: true\n", "    open: maybe\n", "  - id: kitchen_door",
         "door 'kitchen_door': 'open' must be true or false"),
        ("    known: false", "    known: nah", "  - id: phone", "'known' must be true or false"),
        # where things are: half through a wall, under a bathtub, the user outside
        ("centre: [6.7, 4.6]", "centre: [6.7, 4.0]", "  - id: box",
         "obstacle 'box' does not lie inside room 'hallway'"),
        ("pos: [10.4, 1.8]", "pos: [13, 0.5]", "  - id: towel",
         "object 'towel' lies inside furniture 'bathtub'"),
        ("pos: [10.75, 9.45]", "pos: [30, 9.45]", "  id: user",
         "the user does not lie inside room 'living_room'"),
        # a wall at its own line, not the line of the file's first key
        ("  - [0, 0, 14, 0]", "  - [0, 0, 14]", "  - [0, 0, 14]", "walls[0] must be"),
        # the second of two equal ids, at its own line (not "'between' must name two rooms")
        ("  - id: bathroom\n    name: bathroom", "  - id: bedroom\n    name: bathroom",
         "  - id: bedroom\n    name: bathroom", "the id 'bedroom' is used twice"),
        ("  - id: phone\n", "  - id: phone\n    known: true\n", "    known: false",
         "'known' is given twice"),
    ],
)
def test_a_wrong_value_in_the_apartment_is_reported_at_its_line(
    tmp_path: Path, old: str, new: str, at: str, words: str
) -> None:
    text = APARTMENT.read_text(encoding="utf-8")
    assert old in text
    changed = text.replace(old, new, 1)
    path = tmp_path / "apartment.yaml"
    path.write_text(changed, encoding="utf-8")
    with pytest.raises(FileFormatError) as info:
        load_layout(path)
    assert words in info.value.message
    assert info.value.line == _line_of(changed, at)


def test_a_world_file_that_is_not_text_is_one_error(tmp_path: Path) -> None:
    path = tmp_path / "garbled.yaml"
    path.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(FileFormatError, match="is a binary file, not text"):
        load_layout(path)
    path.write_bytes(b"name: caf\xe9\n")
    with pytest.raises(FileFormatError, match="is not UTF-8 text"):
        load_layout(path)


def test_a_room_id_twice_beside_a_section_that_is_no_list_is_one_error(tmp_path: Path) -> None:
    """Rooms are checked for equal ids before the other sections are read, and a
    "doors: 5" beside them is the file's mistake at its line, never a traceback."""
    text = APARTMENT.read_text(encoding="utf-8")
    changed = text.replace("  - id: bathroom\n    name: bathroom",
                           "  - id: bedroom\n    name: bathroom", 1)
    changed = re.sub(r"\ndoors:\n((?:[ -].*\n|\n)*)",  # the door list commented out
                     lambda m: "\ndoors: 5\n" + "".join(f"#{line}" for line in
                                                      m.group(1).splitlines(True)),
                     changed, count=1)
    assert changed.count("doors: 5") == 1
    path = tmp_path / "apartment.yaml"
    path.write_text(changed, encoding="utf-8")
    with pytest.raises(FileFormatError, match="the id 'bedroom' is used twice"):
        load_layout(path)
