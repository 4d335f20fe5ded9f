"""A broken file is reported with path and line, skipped, and never touched; writes are
atomic; two processes saving at once lose nothing."""

from __future__ import annotations

import multiprocessing
import os
from pathlib import Path

import pytest
from memory_samples import find_skill

from diagbt_tui import atomic
from diagbt_tui.errors import SkillStoreError, UnreadableSkillFileError
from diagbt_tui.memory.skillfile import read_skill_file
from diagbt_tui.memory.store import OVERLAY_NAME, SkillStore

BROKEN = {
    "syntax.yaml": ("name: syntax\nkind: skill\ntree: {type: sequence, children: [\n", 4,
                    "not valid YAML"),
    "field.yaml": ("name: field\nkind: skill\nparams: []\ncolour: red\n"
                   "tree: {type: action, name: go_to}\n", 4, "unknown field 'colour'"),
    "ptype.yaml": ("name: ptype\nkind: skill\nparams:\n  - {name: x, type: banana}\n"
                   "tree: {type: action, name: go_to}\n", 3, "type must be one of"),
    "tree.yaml": ("name: tree\nkind: skill\ntree:\n  type: sequence\n  children:\n"
                  "    - {type: action, name: go_to, args: {target: x}}\n"
                  "    - {type: condition, name: is_visible,\n"
                  "       children: [{type: action, name: a}]}\n",
                  7, "bad tree: a condition is a leaf"),
    "placeholder.yaml": ("name: placeholder\nkind: skill\nparams: [{name: a, type: any}]\n"
                         "tree:\n  type: sequence\n  children:\n"
                         "    - {type: action, name: go_to, args: {target: '{a}'}}\n"
                         "    - {type: action, name: pick, args: {object: '{b}'}}\n",
                         8, "has no parameter 'b'"),
    "find.yaml": ("name: find\nkind: skill\ntree: [oops\n", 4, "(opened on line 3)"),
    # a tree the engine would run wrongly: an argument a primitive does not take, a call
    # of the skill itself (loaded, the first would drive without its target)
    "args.yaml": ("name: args\nkind: skill\ntree:\n  type: sequence\n  children:\n"
                  "    - {type: action, name: look_for, args: {object: keys}}\n"
                  "    - {type: action, name: go_to, args: {destination: kitchen}}\n",
                  7, "go_to has no argument 'destination' (it takes target)"),
    "loop.yaml": ("name: loop\nkind: skill\ntree:\n  type: sequence\n  children:\n"
                  "    - {type: action, name: pick, args: {object: keys}}\n"
                  "    - {type: subtree, name: loop}\n", 7, "the tree calls the skill itself"),
}


@pytest.fixture
def broken_dir(user_dir: Path) -> Path:
    user_dir.mkdir(parents=True)
    for name, (text, _, _) in BROKEN.items():
        (user_dir / name).write_text(text, encoding="utf-8")
    return user_dir


def _bytes(folder: Path) -> dict[str, bytes]:
    return {name: (folder / name).read_bytes() for name in BROKEN}


def test_each_broken_file_is_reported_with_its_path_and_line(
    shipped_dir: Path, broken_dir: Path
) -> None:
    store = SkillStore(shipped_dir=shipped_dir, user_dir=broken_dir)
    found = {Path(p.path).name: p for p in store.problems}
    assert set(found) == set(BROKEN)
    for name, (_, line, words) in BROKEN.items():
        assert found[name].line == line, (name, str(found[name]))
        assert words in str(found[name]), str(found[name])
        assert str(found[name]).startswith(f"{broken_dir / name}:{line}: ")
    assert store.learned() == []  # all skipped, the shipped ones still work
    assert "go_to" in store


def test_a_call_of_a_learned_skill_with_arguments_it_does_not_take_is_skipped(
    shipped_dir: Path, user_dir: Path
) -> None:
    user_dir.mkdir(parents=True)
    (user_dir / "stash.yaml").write_text(
        "name: stash\nkind: skill\nparams: [{name: object, type: object}]\n"
        "tree: {type: action, name: pick, args: {object: '{object}'}}\n", encoding="utf-8")
    caller = ("name: a_caller\nkind: skill\ntree:\n  type: sequence\n  children:\n"
              "    - {type: subtree, name: stash, args: {object: keys}}\n"
              "    - {type: subtree, name: stash, args: {thing: keys}}\n")
    (user_dir / "a_caller.yaml").write_text(caller, encoding="utf-8")  # read before stash
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    (problem,) = store.problems  # found when the memory is read, not when it runs
    assert str(problem) == (f"{user_dir / 'a_caller.yaml'}:7: skill 'a_caller': stash has no "
                            "argument 'thing' (it takes object)")
    assert [s.name for s in store.learned()] == ["stash"]
    assert (user_dir / "a_caller.yaml").read_text(encoding="utf-8") == caller


@pytest.mark.parametrize(("data", "words"), [
    (b"\x00\x01binary", "is a binary file, not text"),
    (b"name: caf\xe9\nkind: skill\n", ":1: is not UTF-8 text (byte 9)"),
    (b"name: ctl\x01\nkind: skill\n", "control characters are not allowed (character #x0001"),
])
def test_a_file_that_is_not_yaml_text_is_one_line(
    shipped_dir: Path, user_dir: Path, data: bytes, words: str
) -> None:
    user_dir.mkdir(parents=True)
    (user_dir / "odd.yaml").write_bytes(data)
    (problem,) = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir).problems
    assert words in str(problem) and "\n" not in str(problem), str(problem)
    assert (user_dir / "odd.yaml").read_bytes() == data


def test_broken_files_stay_byte_identical(shipped_dir: Path, broken_dir: Path) -> None:
    before = _bytes(broken_dir)
    store = SkillStore(shipped_dir=shipped_dir, user_dir=broken_dir)
    store.save(find_skill("other"))
    store.add_synonym("go_to", "zip to")
    store.reload()
    with pytest.raises(SkillStoreError, match=r"find.yaml"):
        store.save(find_skill("find"))  # same name as the corrupt find.yaml: refused
    with pytest.raises(SkillStoreError, match=r"could not be read"):
        store.remove("find")
    assert _bytes(broken_dir) == before
    assert "other" in SkillStore(shipped_dir=shipped_dir, user_dir=broken_dir)


def test_a_file_broken_after_loading_is_not_overwritten(store: SkillStore, user_dir: Path) -> None:
    store.save(find_skill())
    path = user_dir / "find.yaml"
    path.write_text("name: find\n  broken: [\n", encoding="utf-8")  # a hand edit meanwhile
    before = path.read_bytes()
    with pytest.raises(SkillStoreError, match=r"refusing to overwrite.*find.yaml:2"):
        store.save(find_skill())
    assert path.read_bytes() == before


def test_a_hand_edited_file_that_names_another_skill_is_not_clobbered(
    store: SkillStore, user_dir: Path
) -> None:
    store.save(find_skill("locate"))
    (user_dir / "locate.yaml").rename(user_dir / "find.yaml")  # holds "locate" now
    store.reload()
    with pytest.raises(SkillStoreError, match="holds skill 'locate', not 'find'"):
        store.save(find_skill("find"))


def test_a_broken_overlay_is_reported_and_kept(store: SkillStore, user_dir: Path,
                                               shipped_dir: Path) -> None:
    user_dir.mkdir(parents=True)
    (user_dir / OVERLAY_NAME).write_text("synonyms: {go_to: [a, [b]]}\n", encoding="utf-8")
    before = (user_dir / OVERLAY_NAME).read_bytes()
    fresh = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert [Path(p.path).name for p in fresh.problems] == [OVERLAY_NAME]
    with pytest.raises(SkillStoreError, match="could not be read"):
        fresh.add_synonym("go_to", "zoom")
    assert (user_dir / OVERLAY_NAME).read_bytes() == before


def test_a_write_that_crashes_midway_leaves_the_old_file(
    store: SkillStore, user_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    store.save(find_skill())
    path = user_dir / "find.yaml"
    before = path.read_bytes()

    def crash(fd: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic.os, "fsync", crash)  # the crash hits after half a write
    with pytest.raises(SkillStoreError, match="No space left on device"):
        store.save(find_skill())
    monkeypatch.undo()
    assert path.read_bytes() == before
    assert [p.name for p in user_dir.iterdir() if p.name.endswith(".tmp")] == []
    assert read_skill_file(path, single=True).skills[0].skill.version == 1


def test_an_interrupted_write_leaves_the_old_file(
    store: SkillStore, user_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    store.save(find_skill())
    path = user_dir / "find.yaml"
    before = path.read_bytes()

    def interrupted(src: object, dst: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(atomic.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        store.save(find_skill())
    monkeypatch.undo()
    assert path.read_bytes() == before
    assert not [p for p in user_dir.iterdir() if p.name.endswith(".tmp")]


def _save_many(shipped_dir: str, user_dir: str, prefix: str, count: int) -> None:
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    for index in range(count):
        store.save(find_skill(f"{prefix}{index}"))
        store.add_synonym("go_to", f"{prefix} way {index}")


@pytest.mark.slow
def test_two_processes_saving_at_once_lose_nothing(shipped_dir: Path, user_dir: Path) -> None:
    ctx = multiprocessing.get_context("fork")
    workers = [
        ctx.Process(target=_save_many, args=(str(shipped_dir), str(user_dir), prefix, 20))
        for prefix in ("a", "b")
    ]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(60)
        assert worker.exitcode == 0
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert not store.problems
    assert sorted(s.name for s in store.learned()) == sorted(
        f"{p}{i}" for p in "ab" for i in range(20)
    )
    # the shared overlay was read-modified-written by both under the lock: nothing lost
    said = set(store["go_to"].synonyms)
    assert {f"{p} way {i}" for p in "ab" for i in range(20)} <= said


def test_a_key_given_twice_is_reported_with_its_line(shipped_dir: Path, user_dir: Path) -> None:
    user_dir.mkdir(parents=True)
    path = user_dir / "twice.yaml"
    path.write_text("name: twice\nkind: skill\ntree: {type: action, name: go_to}\n"
                    "name: other\n", encoding="utf-8")
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert [str(p) for p in store.problems] == [f"{path}:4: 'name' is given twice"]


def test_a_file_fixed_by_hand_can_be_saved_again(store: SkillStore, user_dir: Path) -> None:
    store.save(find_skill())
    path = user_dir / "find.yaml"
    good = path.read_text(encoding="utf-8")
    path.write_text(good.replace("kind: skill", "kind: skill\n  oops: ["), encoding="utf-8")
    store.reload()
    assert [Path(p.path).name for p in store.problems] == ["find.yaml"]
    with pytest.raises(SkillStoreError, match="could not be read"):
        store.save(find_skill())
    path.write_text(good, encoding="utf-8")  # the user repaired it
    assert store.save(find_skill()).version == 2


def test_a_skill_another_process_saved_meanwhile_is_not_replaced(
        shipped_dir: Path, user_dir: Path) -> None:
    mine = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)  # started before
    theirs = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    theirs.save(find_skill())
    path = user_dir / "find.yaml"
    before = path.read_bytes()
    with pytest.raises(UnreadableSkillFileError, match="find.yaml.*since this memory was read"):
        mine.save(find_skill())
    assert path.read_bytes() == before
    mine.reload()  # once read, a new version is a new version
    assert mine.save(find_skill()).version == 2


# --- which of two files of one name wins; calls that nothing answers --------------------

STASH = ("name: stash\nkind: skill\nparams: [{name: object, type: object}]\n"
         "tree: {type: action, name: pick, args: {object: '{object}'}}\n")


def _files(folder: Path, files: dict[str, str]) -> dict[str, bytes]:
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(text, encoding="utf-8")
    return {name: (folder / name).read_bytes() for name in files}


def _hide(call: str) -> str:
    return f"name: hide\nkind: skill\ntree:\n  type: sequence\n  children:\n    - {call}\n"


def test_of_two_files_of_one_name_the_first_by_file_name_wins(
    shipped_dir: Path, user_dir: Path
) -> None:
    _files(user_dir, {"a_hide.yaml": _hide("{type: action, name: pick, args: {object: cup}}"),
                      "hide.yaml": _hide("{type: action, name: pick, args: {object: mug}}")})
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert store.path_of("hide") == user_dir / "a_hide.yaml"
    (problem,) = store.problems
    assert str(problem) == (f"{user_dir / 'hide.yaml'}:1: skill 'hide' is already defined "
                            f"in {user_dir / 'a_hide.yaml'}:1; skipped")


@pytest.mark.parametrize("bad_call", [
    "{type: action, name: pick, args: {thing: cup}}",  # a primitive
    "{type: subtree, name: stash, args: {thing: cup}}",  # a learned skill (read later)
    "{type: subtree, name: vacuum}",  # nothing at all
])
def test_a_first_file_that_is_skipped_leaves_the_name_to_the_next(
    shipped_dir: Path, user_dir: Path, bad_call: str
) -> None:
    before = _files(user_dir, {"a_hide.yaml": _hide(bad_call), "stash.yaml": STASH,
                               "hide.yaml": _hide("{type: subtree, name: stash, "
                                                  "args: {object: cup}}")})
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert sorted(s.name for s in store.learned()) == ["hide", "stash"]
    assert store.path_of("hide") == user_dir / "hide.yaml"
    (problem,) = store.problems
    assert str(problem).startswith(f"{user_dir / 'a_hide.yaml'}:6: skill 'hide': ")
    assert all((user_dir / n).read_bytes() == b for n, b in before.items())


def test_a_call_of_a_skill_nobody_has_is_reported_at_start_with_its_line(
    shipped_dir: Path, user_dir: Path
) -> None:
    tidy = ("name: tidy\nkind: skill\ntree:\n  type: sequence\n  children:\n"
            "    - {type: action, name: go_to, args: {target: kitchen}}\n"
            "    - type: action\n      name: vacuum\n")
    before = _files(user_dir, {"tidy.yaml": tidy})
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    (problem,) = store.problems
    assert str(problem) == (f"{user_dir / 'tidy.yaml'}:7: skill 'tidy': calls vacuum, which "
                            "no primitive or learned skill provides")
    assert "tidy" not in store and (user_dir / "tidy.yaml").read_bytes() == before["tidy.yaml"]
    with pytest.raises(LookupError, match=r"tidy.yaml"):
        store["tidy"]


def test_a_call_of_a_skill_whose_file_was_skipped_reports_both(
    shipped_dir: Path, user_dir: Path
) -> None:
    clean = ("name: clean\nkind: skill\ntree:\n  type: sequence\n  children:\n"
             "    - {type: action, name: go_to, args: {target: kitchen}}\n"
             "    - {type: subtree, name: tidy}\n")
    top = "name: top\nkind: skill\ntree: {type: subtree, name: clean}\n"
    before = _files(user_dir, {"clean.yaml": clean, "tidy.yaml": "name: tidy\ntree: [\n",
                               "top.yaml": top})
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    found = {Path(p.path).name: str(p) for p in store.problems}
    assert set(found) == {"clean.yaml", "tidy.yaml", "top.yaml"}
    assert found["tidy.yaml"].startswith(f"{user_dir / 'tidy.yaml'}:3: not valid YAML")
    assert found["clean.yaml"] == (f"{user_dir / 'clean.yaml'}:7: skill 'clean': calls tidy, "
                                   f"which was skipped ({user_dir / 'tidy.yaml'}:3)")
    assert found["top.yaml"] == (f"{user_dir / 'top.yaml'}:3: skill 'top': calls clean, "
                                 f"which was skipped ({user_dir / 'clean.yaml'}:7)")
    assert store.learned() == []
    assert all((user_dir / n).read_bytes() == b for n, b in before.items())


@pytest.mark.parametrize(("call", "words"), [
    ("{type: subtree, name: go_to, args: {target: kitchen}}",
     "go_to is a primitive action, not a skill: call it as {type: action, name: go_to}"),
    ("{type: action, name: stash, args: {object: cup}}",
     "stash is a learned skill: call it as {type: subtree, name: stash}"),
])
def test_a_call_of_the_wrong_kind_is_reported_at_start(
    shipped_dir: Path, user_dir: Path, call: str, words: str
) -> None:
    _files(user_dir, {"hide.yaml": _hide(call), "stash.yaml": STASH})
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    (problem,) = store.problems
    assert str(problem) == f"{user_dir / 'hide.yaml'}:6: skill 'hide': {words}"


def test_skills_that_call_each_other_in_a_ring_are_reported(
    shipped_dir: Path, user_dir: Path
) -> None:
    _files(user_dir, {"ping.yaml": "name: ping\nkind: skill\ntree: {type: subtree, name: pong}\n",
                      "pong.yaml": "name: pong\nkind: skill\ntree: {type: subtree, name: ping}\n",
                      "stash.yaml": STASH})
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    found = {Path(p.path).name: str(p) for p in store.problems}
    assert found["pong.yaml"].endswith("skill 'pong': the tree calls itself: pong -> ping -> pong")
    assert found["ping.yaml"].endswith(f"skill 'ping': calls pong, which was skipped "
                                       f"({found['pong.yaml'].split(': ')[0]})")
    assert set(found) == {"ping.yaml", "pong.yaml"}
    assert [s.name for s in store.learned()] == ["stash"]


@pytest.mark.parametrize("child", ["child:\n    ", "children:\n    - "])
@pytest.mark.parametrize(("leaf", "words"), [
    ("{type: action, name: pick, args: {object: '{b}'}}", "has no parameter 'b'"),  # read
    ("{type: action, name: vacuum}", "calls vacuum, which no primitive"),  # at start
])
def test_a_step_under_a_decorator_is_reported_on_its_own_line(
    shipped_dir: Path, user_dir: Path, child: str, leaf: str, words: str
) -> None:
    text = f"name: deco\nkind: skill\ntree:\n  type: retry\n  attempts: 2\n  {child}{leaf}\n"
    _files(user_dir, {"deco.yaml": text})
    (problem,) = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir).problems
    assert problem.line == 7 and words in problem.message, str(problem)


@pytest.mark.slow
def test_a_chain_of_a_thousand_skills_each_calling_the_next_loads(
    shipped_dir: Path, user_dir: Path
) -> None:
    count = 1200  # deeper than Python's recursion limit: still loads, no internal error
    files = {f"s{i:04d}.yaml": f"name: s{i:04d}\nkind: skill\n"
             f"tree: {{type: subtree, name: s{i + 1:04d}}}\n" for i in range(count - 1)}
    files[f"s{count - 1:04d}.yaml"] = (f"name: s{count - 1:04d}\nkind: skill\n"
                                       "tree: {type: subtree, name: gone}\n")
    _files(user_dir, files)
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert store.learned() == [] and len(store.problems) == count
    assert str(store.problems[-1]).endswith(
        f"skill 's0000': calls s0001, which was skipped ({user_dir / 's0001.yaml'}:3)")


def test_a_skill_whose_tree_holds_itself_through_an_anchor_is_skipped(
    shipped_dir: Path, user_dir: Path
) -> None:
    text = "name: y\nkind: skill\ntree: &t {type: sequence, children: [*t]}\n"
    _files(user_dir, {"y.yaml": text})  # an internal error (RecursionError) at every start
    (problem,) = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir).problems
    assert str(problem) == f"{user_dir / 'y.yaml'}:3: YAML aliases are not allowed (*t)"
    assert (user_dir / "y.yaml").read_text(encoding="utf-8") == text


def test_an_import_the_disk_fills_up_during_saves_none_of_it(
    store: SkillStore, user_dir: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    store.save(find_skill())
    before = (user_dir / "find.yaml").read_bytes()
    synced = []

    def second_fills_the_disk(fd: int) -> None:
        synced.append(fd)
        if len(synced) == 2:
            raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic.os, "fsync", second_fills_the_disk)
    with pytest.raises(SkillStoreError, match="No space left on device"):
        store.save_all([find_skill(), find_skill("other")])  # the first one was kept
    monkeypatch.undo()
    assert (user_dir / "find.yaml").read_bytes() == before
    assert sorted(p.name for p in user_dir.iterdir()) == [".lock", "find.yaml"]
    assert store.get("find") is not None and store.get("find").version == 1  # type: ignore[union-attr]
    assert "other" not in store and "other" not in SkillStore(
        shipped_dir=store.shipped_dir, user_dir=user_dir)


def test_a_batch_naming_one_skill_twice_saves_nothing(store: SkillStore, user_dir: Path) -> None:
    with pytest.raises(SkillStoreError, match="find is given twice; nothing saved"):
        store.save_all([find_skill(), find_skill()])
    assert not user_dir.exists() or not list(user_dir.glob("*.yaml"))


def test_a_pipe_or_a_device_in_the_memory_is_skipped_not_read(
    shipped_dir: Path, user_dir: Path
) -> None:
    user_dir.mkdir(parents=True)
    os.mkfifo(user_dir / "pipe.yaml")  # reading it would wait for a writer for ever
    (user_dir / "zero.yaml").symlink_to("/dev/zero")  # reading it would never end
    store = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir)
    assert sorted(str(p) for p in store.problems) == [
        f"{user_dir / name}: is not a regular file (a pipe, socket or device)"
        for name in ("pipe.yaml", "zero.yaml")]
    assert (user_dir / "pipe.yaml").is_fifo()


@pytest.mark.parametrize("text", ["", "# tidy: to do\n", "---\n"])
def test_an_empty_skill_file_says_it_is_empty(
    shipped_dir: Path, user_dir: Path, text: str
) -> None:
    _files(user_dir, {"tidy.yaml": text})
    (problem,) = SkillStore(shipped_dir=shipped_dir, user_dir=user_dir).problems
    assert problem.message == ("the file is empty; expected a skill: a mapping with name, "
                               "kind and tree")
