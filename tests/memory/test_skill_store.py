"""The skill memory: loading, saving, versions, provenance, expansion, removal, synonyms."""

from __future__ import annotations

import dataclasses
import os
import shutil
import stat
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from memory_samples import fetch_skill, find_skill

from diagbt_tui.bt.spec import action, sequence, subtree
from diagbt_tui.errors import SkillStoreError
from diagbt_tui.memory.skill import Param, Skill
from diagbt_tui.memory.store import (
    OVERLAY_NAME,
    SkillInUseError,
    SkillStore,
    available_packs,
    taught_provenance,
)
from diagbt_tui.paths import shipped_skills_dir


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def test_the_default_store_loads_the_shipped_primitives_only(user_dir: Path) -> None:
    store = SkillStore(user_dir=user_dir)
    assert "go_to" in store and store.is_shipped("go_to")
    assert store.get("go_to").kind == "action"
    assert not store.problems
    packs = {s.provenance.get("file") for s in store.all()}
    assert not any(p and "mdi-bt" in p for p in packs)  # the mdi-bt packs are not loaded


def test_a_pack_is_loaded_on_request_by_name(shipped_dir: Path, user_dir: Path) -> None:
    plain = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert "stir" not in plain
    both = SkillStore(["primitives", "mdi-bt/cooking"], user_dir, shipped_dir=shipped_dir)
    assert {"go_to", "stir"} <= set(both.names())
    only = SkillStore(["mdi-bt/cooking"], user_dir, shipped_dir=shipped_dir)
    assert only.names() == ["stir"]
    assert "mdi-bt/cooking" in available_packs(shipped_dir)


def test_the_real_mdi_bt_packs_load_one_at_a_time(user_dir: Path) -> None:
    packs = [p for p in available_packs() if p.startswith("mdi-bt/")]
    assert packs, f"no mdi-bt packs in {shipped_skills_dir()}"
    for pack in packs:
        store = SkillStore([pack], user_dir)
        assert len(store) > 0 and not store.problems, pack


def test_an_unknown_pack_is_a_clear_error(shipped_dir: Path, user_dir: Path) -> None:
    with pytest.raises(SkillStoreError, match="no shipped skill pack 'nope'.*primitives"):
        SkillStore(["nope"], user_dir, shipped_dir=shipped_dir)


def test_a_saved_skill_is_there_after_reload_and_in_a_new_store(
    store: SkillStore, shipped_dir: Path, user_dir: Path
) -> None:
    saved = store.save(find_skill())
    assert saved.version == 1 and store.get("find") == saved
    assert (user_dir / "find.yaml").is_file()
    store.reload()
    assert store.get("find") == saved
    again = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert again.get("find") == saved and not again.is_shipped("find")
    assert again.learned() == [saved]


def test_provenance_says_taught_on_which_date_in_which_transcript(store: SkillStore) -> None:
    plain = store.save(find_skill())
    assert plain.provenance["source"] == "taught" and "date" in plain.provenance
    skill = dataclasses.replace(
        find_skill("find2"), provenance=taught_provenance("fig6.yaml")
    )
    stored = store.save(skill)
    assert stored.provenance["transcript"] == "fig6.yaml"
    assert stored.is_learned


def test_saving_again_bumps_the_version(
    store: SkillStore, shipped_dir: Path, user_dir: Path
) -> None:
    store.save(find_skill())
    changed = dataclasses.replace(find_skill(), description="find it, better")
    assert store.save(changed).version == 2
    assert SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)["find"].version == 2
    # another process saved meanwhile: the version still counts from what is on disk
    other = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    other.save(changed)
    assert store.save(changed).version == 4


def test_a_shipped_name_cannot_be_shadowed(store: SkillStore, user_dir: Path) -> None:
    clash = dataclasses.replace(find_skill(), name="go_to")
    with pytest.raises(SkillStoreError, match="go_to is a shipped action"):
        store.save(clash)
    assert not (user_dir / "go_to.yaml").exists()


def test_only_skills_with_trees_and_known_placeholders_are_saved(store: SkillStore) -> None:
    with pytest.raises(SkillStoreError, match="only skills with a tree"):
        store.save(Skill("wave", "action"))
    bad = dataclasses.replace(find_skill(), params=(Param("thing", "object"),))
    with pytest.raises(SkillStoreError, match=r"\{object\}, which is not a parameter"):
        store.save(bad)
    with pytest.raises(SkillStoreError, match="cannot be a skill name"):
        store.save(dataclasses.replace(find_skill(), name="../evil"))


def test_a_skill_that_would_call_itself_is_refused(store: SkillStore) -> None:
    store.save(find_skill())
    store.save(fetch_skill())
    loop = dataclasses.replace(
        find_skill(), tree=sequence(subtree("fetch", object="{object}"), action("say", text="x"))
    )
    with pytest.raises(SkillStoreError, match="find -> fetch -> find"):
        store.save(loop)


def test_shipped_files_are_never_written(tmp_path: Path, shipped_dir: Path, user_dir: Path) -> None:
    ro = tmp_path / "ro"
    shutil.copytree(shipped_dir, ro)
    before = _snapshot(ro)
    for path in [ro, *ro.rglob("*")]:
        path.chmod(stat.S_IREAD | stat.S_IEXEC if path.is_dir() else stat.S_IREAD)
    try:
        store = SkillStore(["primitives", "mdi-bt/cooking"], user_dir, shipped_dir=ro)
        store.save(find_skill())
        store.add_synonym("go_to", "zoom over to")
        store.add_synonym("stir", "whisk")
        store.remove("find")
        with pytest.raises(SkillStoreError):
            store.remove("go_to")
        assert _snapshot(ro) == before
        assert "zoom over to" in SkillStore(["primitives"], user_dir, shipped_dir=ro)[
            "go_to"].synonyms
    finally:
        for path in [ro, *ro.rglob("*")]:
            path.chmod(0o755 if path.is_dir() else 0o644)


def test_expand_fills_the_parameters_in(store: SkillStore) -> None:
    store.save(find_skill())
    store.save(fetch_skill())
    tree = store.expand("find", {"object": "keys"})
    assert [leaf.arg_map for leaf in tree.leaves()] == [
        {"object": "keys"}, {"target": "kitchen"}, {"object": "keys"}
    ]
    outer = store.expand("fetch", {"object": "phone"})
    assert outer.children[0] == subtree("find", object="phone")  # resolved later by the engine


def test_expand_keeps_types_and_fills_text(user_dir: Path) -> None:
    store = SkillStore(None, user_dir)  # the primitives, with say and wait
    skill = Skill("tell", "skill", (Param("n", "number"), Param("what", "object")),
                  tree=sequence(action("say", text="I found the {what}"),
                                action("wait", seconds="{n}")))
    store.save(skill)
    tree = store.expand("tell", {"n": 3, "what": "keys"})
    assert tree.children[0].arg("text") == "I found the keys"
    assert tree.children[1].arg("seconds") == 3


def test_expand_says_what_is_wrong(store: SkillStore) -> None:
    store.save(find_skill())
    with pytest.raises(SkillStoreError, match="find takes object; got none"):
        store.expand("find", {})
    with pytest.raises(SkillStoreError, match="got object, room"):
        store.expand("find", {"object": "keys", "room": "x"})
    with pytest.raises(SkillStoreError, match="go_to is a primitive action"):
        store.expand("go_to", {"target": "x"})
    with pytest.raises(SkillStoreError, match="did you mean find"):
        store.expand("fnd", {})


def test_removing_a_used_skill_needs_force(store: SkillStore, user_dir: Path) -> None:
    store.save(find_skill())
    store.save(fetch_skill())
    with pytest.raises(SkillInUseError, match="find is used by: fetch; remove anyway with force"):
        store.remove("find")
    assert "find" in store and (user_dir / "find.yaml").exists()
    store.remove("find", force=True)
    assert "find" not in store and not (user_dir / "find.yaml").exists()
    store.remove("fetch")
    assert store.learned() == []


def test_a_synonym_for_a_learned_skill_is_a_new_version(store: SkillStore) -> None:
    store.save(find_skill())
    updated = store.add_synonym("find", "  track   down ")
    assert updated.synonyms[-1] == "track down" and updated.version == 2
    assert store.add_synonym("find", "Track Down").version == 2  # already there: no write


def test_a_synonym_for_a_shipped_skill_goes_to_the_user_overlay(
    store: SkillStore, shipped_dir: Path, user_dir: Path
) -> None:
    before = _snapshot(shipped_dir)
    store.add_synonym("look_for", "hunt for")
    assert "hunt for" in store["look_for"].synonyms
    assert (user_dir / OVERLAY_NAME).is_file()
    assert _snapshot(shipped_dir) == before
    fresh = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert fresh["look_for"].synonyms[-1] == "hunt for" and fresh.is_shipped("look_for")


def test_writes_leave_no_temporary_files(store: SkillStore, user_dir: Path) -> None:
    store.save(find_skill())
    store.save(find_skill())
    store.add_synonym("go_to", "scoot to")
    assert sorted(p.name for p in user_dir.iterdir()) == [".lock", OVERLAY_NAME, "find.yaml"]
    assert oct(os.stat(user_dir / "find.yaml").st_mode & 0o777) == oct(0o644)


_texts = st.text(st.characters(codec="utf-8", exclude_categories=("Cs", "Cc")), max_size=12)
_values = st.one_of(_texts, st.integers(-10**6, 10**6), st.booleans(),
                    st.floats(allow_nan=False, allow_infinity=False, width=32))


@pytest.mark.slow
@settings(max_examples=40, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(description=_texts, synonyms=st.lists(_texts, max_size=3),
       values=st.lists(_values, min_size=1, max_size=4))
def test_any_text_and_values_survive_a_save_and_a_reload(
    tmp_path_factory: pytest.TempPathFactory, description: str, synonyms: list[str],
    values: list[object],
) -> None:
    folder = tmp_path_factory.mktemp("prop")
    store = SkillStore(None, folder)  # the primitives: a call of say must find say
    tree = sequence(*(action("say", text=v) for v in values))  # type: ignore[arg-type]
    skill = Skill("odd", "skill", description=description, synonyms=tuple(synonyms), tree=tree)
    saved = store.save(skill)
    assert SkillStore(None, folder).get("odd") == saved
    assert saved.tree == tree and saved.description == description


def test_a_learned_skill_runs_on_the_engine_with_its_arguments(store: SkillStore) -> None:
    import py_trees

    from diagbt_tui.bt.engine import Engine
    from diagbt_tui.bt.registry import Registry
    from diagbt_tui.bt.snapshot import Status

    calls: list[tuple[str, dict[str, object]]] = []

    def leaf(registered: str, succeeds: bool):  # type: ignore[no-untyped-def]
        def factory(name: str, args: dict[str, object]) -> py_trees.behaviour.Behaviour:
            calls.append((registered, dict(args)))
            cls = py_trees.behaviours.Success if succeeds else py_trees.behaviours.Failure
            return cls(name=name)
        return factory

    registry = Registry()
    registry.condition("is_visible", leaf("is_visible", False))
    for name in ("go_to", "look_for", "pick"):
        registry.action(name, leaf(name, True))
    store.save(find_skill())
    store.save(fetch_skill())
    engine = Engine(registry, resolve_subtree=store.expand)
    run = engine.load(subtree("fetch", object="keys"))
    snapshot = run.tick()
    assert snapshot.status is Status.SUCCESS
    assert calls == [("is_visible", {"object": "keys"}), ("go_to", {"target": "kitchen"}),
                     ("look_for", {"object": "keys"}), ("pick", {"object": "keys"})]


def test_an_unknown_skill_is_a_lookup_error_for_the_engine(store: SkillStore) -> None:
    from diagbt_tui.bt.engine import Engine
    from diagbt_tui.bt.registry import Registry

    with pytest.raises(LookupError):
        store.expand("nothing", {})
    engine = Engine(Registry(), resolve_subtree=store.expand)
    assert engine.unbound(subtree("nothing", object="x")) == ["nothing"]


def test_a_memory_folder_that_is_a_file_is_said_and_never_written(
    shipped_dir: Path, tmp_path: Path
) -> None:
    notes = tmp_path / "notes.yaml"
    notes.write_text("my notes\n", encoding="utf-8")
    store = SkillStore(shipped_dir=shipped_dir, user_dir=notes)
    (problem,) = store.problems  # reported, not read as an empty memory
    assert str(problem) == f"{notes}: is a file, not a folder: the learned skills need a " \
                           "folder (--skills DIR)"
    with pytest.raises(SkillStoreError, match=r"notes.yaml: is a file, not a folder"):
        store.save(find_skill())  # what to do, not "File exists"
    assert notes.read_text(encoding="utf-8") == "my notes\n"


def test_a_skill_name_too_long_for_a_file_is_refused_before_anything_is_written(
    store: SkillStore, user_dir: Path
) -> None:
    long = "tidy_" + "x" * 300  # too long for a file name ("File name too long")
    said = r"^tidy_x{19}\.\.\.: the name has 305 characters; at most 100$"
    with pytest.raises(SkillStoreError, match=said):
        store.save(dataclasses.replace(find_skill(), name=long))
    assert not user_dir.exists() or not list(user_dir.iterdir())
    assert store.save(dataclasses.replace(find_skill(), name="t" * 100)).name == "t" * 100


def test_a_hand_written_skill_with_a_too_long_name_is_skipped_with_its_line(
    shipped_dir: Path, user_dir: Path
) -> None:
    user_dir.mkdir(parents=True, exist_ok=True)
    path = user_dir / "long.yaml"
    text = f"kind: skill\nname: {'w' * 120}\ntree: {{type: action, name: say}}\n"
    path.write_text(text, encoding="utf-8")
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    (problem,) = store.problems
    said = str(problem)
    assert said.startswith(f"{path}:2: ") and "has 120 characters; at most 100" in said
    assert "w" * 120 not in store and path.read_text(encoding="utf-8") == text
