"""The skill memory: shipped skills (read-only) and learned skills (one file each).

Shipped skills come from `skills/` beside the package -- `primitives.yaml` by default,
other packs (such as `mdi-bt/cooking`) when asked for -- and are never written.
Learned skills live in the user's memory folder, one YAML file per skill, so two
processes teaching different skills never touch the same file, and one never replaces
a skill the other saved since it read the folder. Every write is atomic and done under a
folder lock (see `atomic.py`). A file a person broke by hand is
reported (path and line), skipped, and never overwritten, moved or deleted; one that
reads as a skill but calls what is not there (a skill or primitive nobody has, one
skipped itself) is reported and skipped at start too, and `remove` may still delete it.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime as _dt
import logging
from collections.abc import Generator, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, TypeVar

from diagbt_tui import paths
from diagbt_tui.atomic import atomic_write_texts, folder_lock, remove_file, sweep_stale
from diagbt_tui.bt.files import id_line
from diagbt_tui.bt.spec import ArgValue, Node, NodeType, iter_nodes
from diagbt_tui.errors import FileFormatError, SkillStoreError, UnreadableSkillFileError
from diagbt_tui.loading import read_text
from diagbt_tui.memory.calls import CALLS, call_problem, call_problems
from diagbt_tui.memory.skill import Skill
from diagbt_tui.memory.skillfile import (
    NAME_RE,
    LoadedSkill,
    dump_skill,
    parse_yaml,
    read_skill_file,
    skills_from_document,
    substitute,
    too_long,
    unknown_placeholders,
)

log = logging.getLogger(__name__)

_T = TypeVar("_T")
#: A step of settling the learned skills: it yields (skill to settle first, the chain
#: that led to it) and returns what it found.
_Steps = Generator[tuple[str, list[str]], None, _T]

#: The shipped pack the apartment uses when nothing else is asked for.
DEFAULT_PACKS: tuple[str, ...] = ("primitives",)
#: Extra synonyms for shipped skills, kept on the user's side (skills/ is never written).
OVERLAY_NAME = "_synonyms.yaml"
_SUFFIXES = (".yaml", ".yml")


class UnknownSkillError(SkillStoreError, LookupError):
    """No skill of that name (a LookupError too, so the engine lists it as unknown)."""

    def __init__(self, name: str, message: str) -> None:
        self.name = name
        self.names = [name]
        super().__init__(message)


class SkillInUseError(SkillStoreError):
    """Removing a skill that other skills call; `users` names them."""

    def __init__(self, name: str, users: Sequence[str]) -> None:
        self.name = name
        self.users = tuple(users)
        super().__init__(f"{name} is used by: {', '.join(users)}; remove anyway with force")


#: Why a learned-skill folder that is a file cannot be used.
NOT_A_FOLDER = "is a file, not a folder: the learned skills need a folder (--skills DIR)"


def taught_provenance(
    transcript: str | None = None, when: _dt.date | None = None
) -> dict[str, str]:
    """Provenance of a skill taught in a dialogue (today unless `when`)."""
    out = {"source": "taught", "date": (when or _dt.date.today()).isoformat()}
    if transcript:
        out["transcript"] = str(transcript)
    return out


def imported_provenance(source_file: str | Path, when: _dt.date | None = None) -> dict[str, str]:
    """Provenance of a skill imported from a file."""
    return {
        "source": "imported",
        "date": (when or _dt.date.today()).isoformat(),
        "file": str(source_file),
    }


def available_packs(shipped_dir: Path | None = None) -> list[str]:
    """Names of the shipped packs: top-level YAML files and folders under `skills/`."""
    root = Path(shipped_dir or paths.shipped_skills_dir())
    if not root.is_dir():
        return []
    names: list[str] = []
    for entry in sorted(root.iterdir()):
        if entry.is_file() and entry.suffix in _SUFFIXES:
            if read_skill_file(entry).is_skill_file:  # not the templates or grammar
                names.append(entry.stem)
        elif entry.is_dir() and not entry.name.startswith((".", "_")):
            names.append(entry.name)
            names += [f"{entry.name}/{sub.name}" for sub in sorted(entry.iterdir()) if sub.is_dir()]
    return names


class SkillStore:
    """Every skill the robot has: look-ups, saving, removing, expanding calls."""

    def __init__(
        self,
        shipped: Sequence[str | Path] | str | Path | None = None,
        user_dir: str | Path | None = None,
        *,
        shipped_dir: str | Path | None = None,
    ) -> None:
        """`shipped`: pack names ("primitives", "mdi-bt/cooking") or paths; None = primitives.

        `user_dir`: the learned-skill folder; None = `paths.user_skills_dir()`.
        """
        self.shipped_dir = Path(shipped_dir) if shipped_dir else paths.shipped_skills_dir()
        self.user_dir = Path(user_dir) if user_dir else paths.user_skills_dir()
        if shipped is None:
            self._shipped_specs: tuple[str | Path, ...] = DEFAULT_PACKS
            self._explicit = False
        else:
            self._shipped_specs = (shipped,) if isinstance(shipped, str | Path) else tuple(shipped)
            self._explicit = True
        self._sources = [self._resolve_pack(spec) for spec in self._shipped_specs]
        sweep_stale(self.user_dir, _SUFFIXES)  # what a save killed half-way left behind
        self.reload()

    # --- loading -----------------------------------------------------------------------
    def reload(self) -> None:
        """Read every shipped and learned file again (after another process saved, say)."""
        self._skills: dict[str, LoadedSkill] = {}
        self._shipped: set[str] = set()
        self._problems: list[FileFormatError] = []
        self._bad_files: set[Path] = set()
        #: the first problem of each skill (or learned file, by its stem) that was skipped
        self._skipped: dict[str, FileFormatError] = {}
        #: the file of each skill skipped although it reads cleanly (it calls a skill
        #: that is gone, say): `remove` may still delete it
        self._skipped_files: dict[str, LoadedSkill] = {}
        #: stems of the learned files that could not be read as a skill at all
        self._unreadable: set[str] = set()
        #: learned files read but not settled yet, by skill name, in file-name order
        self._pending: dict[str, list[LoadedSkill]] = {}
        self._overlay: dict[str, tuple[str, ...]] = {}
        for source in self._sources:
            if source is not None:
                self._load_shipped(source)
        self._load_overlay()
        self._load_learned()

    def _resolve_pack(self, spec: str | Path) -> Path | None:
        candidates = [Path(spec)]
        if not Path(spec).is_absolute():
            base = self.shipped_dir / str(spec)
            candidates = [base, *(base.with_name(base.name + s) for s in _SUFFIXES), Path(spec)]
        for candidate in candidates:
            if candidate.exists():
                return candidate
        if self._explicit:
            known = ", ".join(available_packs(self.shipped_dir)) or "none"
            raise SkillStoreError(f"no shipped skill pack {str(spec)!r} (known: {known})")
        log.warning("shipped skill pack %s not found in %s", spec, self.shipped_dir)
        return None

    def _load_shipped(self, source: Path) -> None:
        files = (
            sorted(p for p in source.rglob("*") if p.suffix in _SUFFIXES and p.is_file())
            if source.is_dir()
            else [source]
        )
        for path in files:
            result = read_skill_file(path)
            self._problems += result.problems
            for loaded in result.skills:
                provenance = {**loaded.skill.provenance, "source": "shipped"}
                skill = dataclasses.replace(loaded.skill, provenance=provenance)
                if self._add(dataclasses.replace(loaded, skill=skill)):
                    self._shipped.add(skill.name)

    def _load_learned(self) -> None:
        if self._not_a_folder():  # `--skills notes.yaml`: said once, not taken as empty
            self._problems.append(FileFormatError(self.user_dir, NOT_A_FOLDER))
        if not self.user_dir.is_dir():
            return
        candidates: list[LoadedSkill] = []
        for path in sorted(self.user_dir.iterdir()):
            if path.suffix not in _SUFFIXES or path.name.startswith((".", "_")):
                continue
            result = read_skill_file(path, single=True)
            if result.problems:
                self._bad_files.add(path)
                self._skipped.setdefault(path.stem, result.problems[0])
                self._unreadable.add(path.stem)
            self._problems += result.problems
            candidates += [c for c in map(self._as_learned, result.skills) if c is not None]
        for loaded in candidates:
            self._pending.setdefault(loaded.skill.name, []).append(loaded)
        for name in sorted(self._pending):
            self._settle(name)

    def _as_learned(self, loaded: LoadedSkill) -> LoadedSkill | None:
        """`loaded` as a learned skill, or None (reported) for what no call makes right."""
        skill = loaded.skill
        if skill.tree is None:
            self._problem(loaded, f"learned skill {skill.name!r} has no tree (kind: skill)")
            return None
        if skill.name in self._shipped:
            self._problem(loaded, f"learned skill {skill.name!r} has the name of a shipped one")
            return None
        itself = _self_call(skill.tree, skill.name)
        if itself is not None:
            self._problem(loaded, f"skill {skill.name!r}: the tree calls the skill itself",
                          _node_line(loaded, itself))
            return None
        if not skill.is_learned:  # a hand-written file with no provenance
            skill = dataclasses.replace(skill, provenance={"source": "taught"})
        return dataclasses.replace(loaded, skill=skill)

    def _settle(self, name: str) -> None:
        """Settle skill `name` and, first, each learned skill its files call.

        A stack of `_settling` steps, not recursion: a chain of a thousand skills, each
        calling the next, is read like any other.
        """
        stack = [self._settling(name, [])]
        while stack:
            try:
                callee, chain = next(stack[-1])
            except StopIteration:
                stack.pop()
            else:
                stack.append(self._settling(callee, chain))

    def _settling(self, name: str, chain: list[str]) -> _Steps[None]:
        """Take the first file of skill `name` (by file name) whose calls all fit.

        The skills it calls are settled first (it yields each one with the chain that led
        to it, for `_settle`), so each tree's calls are checked once, against the files
        that won; a call of a skill that was skipped skips it too. `chain`: the skills
        being settled that led here (a ring of calls ends in it).
        """
        for loaded in self._pending.pop(name, []):
            if name in self._skills:  # an earlier file won: this one is reported
                self._add(loaded)
                continue
            bad = yield from self._call_problem(loaded.skill, [*chain, name])
            if bad is None:
                self._add(loaded)
            else:
                node_id, message = bad
                self._problem(loaded, f"skill {name!r}: {message}", _node_line(loaded, node_id))

    def _call_problem(self, skill: Skill, chain: list[str]) -> _Steps[tuple[str, str] | None]:
        """(node id, what is wrong) for the first step of `skill` that calls a skill
        nobody has, one that was skipped, one that leads back to it, or one with
        arguments that do not fit."""
        assert skill.tree is not None
        for node_id, node in iter_nodes(skill.tree):
            if node.type not in CALLS:
                continue
            why = yield from self._callee_problem(node.name, chain)
            callee = self.get(node.name)
            if why is None and callee is not None:
                why = call_problem(node, callee, placeholders=True)
            if why is not None:
                return node_id, why
        return None

    def _callee_problem(self, name: str, chain: list[str]) -> _Steps[str | None]:
        if name in self._skills:
            return None
        if name in chain:
            ring = chain[chain.index(name):]
            return f"the tree calls itself: {' -> '.join([chain[-1], *ring])}"
        if name in self._pending:
            yield name, chain  # settled by `_settle` before this goes on
            if name in self._skills:
                return None
        skipped = self._skipped.get(name)
        if skipped is not None:
            where = f"{skipped.path}:{skipped.line}" if skipped.line else skipped.path
            return f"calls {name}, which was skipped ({where})"
        return _nobody_has(name)

    def _tree_problem(self, skill: Skill, batch: Mapping[str, Skill]) -> tuple[str, str] | None:
        """(node id, what is wrong) for a tree that loading it again would skip: one that
        calls what nobody provides (here or in `batch`, the skills saved with it), or calls
        a skill with arguments that do not fit (`go_to(destination=...)`). A call of
        itself never gets here: `_cycle_through` refuses it first."""
        assert skill.tree is not None
        for node_id, node in iter_nodes(skill.tree):
            if node.type in CALLS and node.name not in self._skills and node.name not in batch:
                return node_id, _nobody_has(node.name)
        problems = call_problems(skill.tree, lambda n: batch.get(n) or self.get(n),
                                 placeholders=True)
        return problems[0] if problems else None

    def _add(self, loaded: LoadedSkill) -> bool:
        name = loaded.skill.name
        first = self._skills.get(name)
        if first is not None:
            where = f"{first.path}:{first.line}" if first.line else str(first.path)
            self._problem(loaded, f"skill {name!r} is already defined in {where}; skipped")
            return False
        self._skills[name] = loaded
        return True

    def _problem(self, loaded: LoadedSkill, message: str, line: int | None = None) -> None:
        problem = FileFormatError(loaded.path, message, line or loaded.line)
        self._problems.append(problem)
        self._skipped.setdefault(loaded.skill.name, problem)
        if not self._is_shipped_path(loaded.path):
            self._bad_files.add(loaded.path)
            self._skipped_files.setdefault(loaded.skill.name, loaded)

    def _load_overlay(self) -> None:
        path = self.user_dir / OVERLAY_NAME
        if not path.exists():
            return
        try:
            self._overlay = self._read_overlay(path)
        except FileFormatError as err:
            self._problems.append(err)
            self._bad_files.add(path)
            return
        for name, extra in self._overlay.items():
            loaded = self._skills.get(name)
            if loaded is not None and name in self._shipped:
                self._skills[name] = dataclasses.replace(
                    loaded, skill=_with_synonyms(loaded.skill, extra)
                )

    @staticmethod
    def _read_overlay(path: Path) -> dict[str, tuple[str, ...]]:
        try:
            data, _ = parse_yaml(read_text(path), path)
        except OSError as err:  # a folder vanished under us
            raise FileFormatError(path, f"cannot read: {err}") from None
        data = data or {}
        table = data.get("synonyms") if isinstance(data, Mapping) else None
        if not isinstance(table, Mapping) or not all(
            isinstance(v, list) and all(isinstance(s, str) for s in v) for v in table.values()
        ):
            raise FileFormatError(path, "expected synonyms: {skill_name: [phrase, ...]}", 1)
        return {str(k): tuple(v) for k, v in table.items()}

    # --- reading -----------------------------------------------------------------------
    def all(self) -> list[Skill]:
        """Every skill: shipped ones in file order, then learned ones by name."""
        shipped = [e.skill for n, e in self._skills.items() if n in self._shipped]
        learned = sorted(
            (e.skill for n, e in self._skills.items() if n not in self._shipped),
            key=lambda s: s.name,
        )
        return shipped + learned

    def names(self) -> list[str]:
        return [s.name for s in self.all()]

    def get(self, name: str, default: Skill | None = None) -> Skill | None:
        """The skill called `name`, or `default`."""
        loaded = self._skills.get(name)
        return loaded.skill if loaded else default

    def __getitem__(self, name: str) -> Skill:
        loaded = self._skills.get(name)
        if loaded is None:
            raise UnknownSkillError(name, self._unknown_message(name))
        return loaded.skill

    def __contains__(self, name: object) -> bool:
        return name in self._skills

    def __iter__(self) -> Iterator[Skill]:
        return iter(self.all())

    def __len__(self) -> int:
        return len(self._skills)

    def shipped(self) -> list[Skill]:
        return [s for s in self.all() if s.name in self._shipped]

    def learned(self) -> list[Skill]:
        return [s for s in self.all() if s.name not in self._shipped]

    def is_shipped(self, name: str) -> bool:
        return name in self._shipped

    def path_of(self, name: str) -> Path | None:
        """The file a skill was read from (or will be written to)."""
        loaded = self._skills.get(name)
        return loaded.path if loaded else None

    def skipped(self, name: str) -> FileFormatError | None:
        """Why skill `name` is not here, if a file of it (or named after it) was skipped."""
        return None if name in self._skills else self._skipped.get(name)

    @property
    def problems(self) -> list[FileFormatError]:
        """Every file (or skill in a file) that could not be read, with path and line."""
        return list(self._problems)

    def users_of(self, name: str) -> list[str]:
        """Skills whose trees call `name` directly (action, condition or subtree)."""
        return sorted(
            s.name for s in self.all() if s.name != name and name in called_names(s)
        )

    # --- expanding -----------------------------------------------------------------------
    def expand(self, name: str, args: Mapping[str, ArgValue] | None = None) -> Node:
        """The tree of skill `name` with each "{param}" replaced by this call's argument.

        This is what the engine uses to resolve a `subtree` node; nested subtree calls
        stay as they are (the engine resolves them in turn).
        """
        skill = self[name]
        if skill.tree is None:
            raise SkillStoreError(f"{name} is a primitive {skill.kind}, not a skill with a tree")
        given = dict(args or {})
        missing = [p for p in skill.param_names if p not in given]
        extra = sorted(set(given) - set(skill.param_names))
        if missing or extra:
            wanted = ", ".join(skill.param_names) or "no arguments"
            got = ", ".join(sorted(given)) or "none"
            raise SkillStoreError(f"{name} takes {wanted}; got {got}")
        return substitute_tree(skill.tree, given)

    # --- writing -------------------------------------------------------------------------
    def save(self, skill: Skill) -> Skill:
        """Write a learned skill (a new version if it exists); returns what was stored.

        Refuses (SkillStoreError) to shadow a shipped skill, to overwrite a file that
        could not be read, or to store a tree that calls itself.
        """
        return self.save_all([skill])[0]

    def save_all(self, skills: Sequence[Skill]) -> list[Skill]:
        """Save several skills, or none when one of them would be refused (a call cycle
        through the others, a file of its name that cannot be used, a full disk...):
        each is checked, with the others in view, and staged before any is written."""
        batch = {s.name: s for s in skills}
        if len(batch) != len(skills):
            twice = next(s.name for s in skills if [t.name for t in skills].count(s.name) > 1)
            raise SkillStoreError(f"{twice} is given twice; nothing saved")
        for skill in skills:
            self._check_savable(skill, batch)
        with self._lock():
            staged = [self._staged(skill) for skill in skills]
            _write([(loaded.path, text) for loaded, text in staged])
        for loaded, _ in staged:
            self._skills[loaded.skill.name] = loaded
            log.info("saved skill %s v%d to %s", loaded.skill.name, loaded.skill.version,
                     loaded.path)
        return [loaded.skill for loaded, _ in staged]

    def _staged(self, skill: Skill) -> tuple[LoadedSkill, str]:
        """What saving `skill` writes, and where: the next version, re-read under the lock."""
        path = self._learned_path(skill.name)
        on_disk = self._read_for_update(path, skill.name)
        version = on_disk.version + 1 if on_disk else max(1, skill.version)
        provenance = dict(skill.provenance)
        if provenance.get("source", "shipped") == "shipped":
            provenance = taught_provenance()
        stored = dataclasses.replace(skill, version=version, provenance=provenance)
        text = dump_skill(stored)
        _check_round_trip(text, stored, path)
        return LoadedSkill(stored, path, 1), text

    def add_synonym(self, name: str, phrase: str) -> Skill:
        """Record `phrase` as another way to say skill `name` (the novelty flow)."""
        skill = self[name]
        phrase = " ".join(phrase.split())
        if not phrase:
            raise SkillStoreError("an empty phrase cannot be a synonym")
        if phrase.lower() in {s.lower() for s in skill.synonyms}:
            return skill
        if name not in self._shipped:
            return self.save(_with_synonyms(skill, (phrase,)))
        path = self.user_dir / OVERLAY_NAME
        with self._lock():
            try:
                table = self._read_overlay(path) if path.exists() else {}
            except FileFormatError as err:
                raise SkillStoreError(
                    f"refusing to overwrite a file that could not be read: {err}"
                ) from None
            self._bad_files.discard(path)
            table[name] = (*table.get(name, ()), phrase)
            _write([(path, _overlay_text(table))])
        self._overlay = table
        updated = _with_synonyms(skill, (phrase,))
        self._skills[name] = dataclasses.replace(self._skills[name], skill=updated)
        return updated

    def remove(self, name: str, force: bool = False) -> None:
        """Delete a learned skill; SkillInUseError if others call it (unless `force`)."""
        if name in self._shipped:
            raise SkillStoreError(f"{name} is a shipped skill and cannot be removed")
        loaded = self._skills.get(name) or self._skipped_files.get(name)
        if loaded is None:
            raise UnknownSkillError(name, self._unknown_message(name))
        users = self.users_of(name)
        if users and not force:
            raise SkillInUseError(name, users)
        with self._lock():
            if loaded.path.exists():
                on_disk = self._read_for_update(loaded.path, name)
                if on_disk is not None:
                    try:
                        remove_file(loaded.path)
                    except OSError as err:
                        raise SkillStoreError(f"cannot remove {loaded.path}: {err}") from None
        self._skills.pop(name, None)
        self._skipped_files.pop(name, None)

    # --- helpers -------------------------------------------------------------------------
    @contextlib.contextmanager
    def _lock(self) -> Iterator[None]:
        """The memory folder's lock; an OS error (read-only disk...) becomes one clear line."""
        try:
            with folder_lock(self.user_dir):
                yield
        except OSError as err:
            reason = NOT_A_FOLDER if self._not_a_folder() else err.strerror or err
            raise SkillStoreError(f"cannot write to {self.user_dir}: {reason}") from None

    def _not_a_folder(self) -> bool:
        return self.user_dir.exists() and not self.user_dir.is_dir()

    def _check_savable(self, skill: Skill, batch: Mapping[str, Skill] | None = None) -> None:
        if not NAME_RE.fullmatch(skill.name):
            raise SkillStoreError(f"{skill.name!r} cannot be a skill name (letters, digits, _ -)")
        if too_long(skill.name):
            raise SkillStoreError(f"{skill.name[:24]}...: {too_long(skill.name)}")
        if skill.name in self._shipped:
            kind = self._skills[skill.name].skill.kind
            raise SkillStoreError(
                f"{skill.name} is a shipped {kind}; a learned skill needs another name"
            )
        if skill.tree is None or skill.kind != "skill":
            raise SkillStoreError(f"{skill.name}: only skills with a tree (kind: skill) are saved")
        unknown = unknown_placeholders(skill)
        if unknown:
            raise SkillStoreError(
                f"{skill.name}: the tree uses {{{unknown[1]}}}, which is not a parameter"
            )
        cycle = self._cycle_through(skill, batch or {})
        if cycle:
            raise SkillStoreError(f"{skill.name} would call itself: {' -> '.join(cycle)}")
        bad = self._tree_problem(skill, batch or {})  # what loading it again would skip
        if bad is not None:
            raise SkillStoreError(f"{skill.name}: step {bad[0]}: {bad[1]}")

    def _cycle_through(self, skill: Skill, batch: Mapping[str, Skill]) -> list[str] | None:
        """A call chain from `skill` back to itself, if saving it (with `batch`, the
        skills saved together with it) would make one."""
        stack: list[tuple[str, list[str]]] = [(c, [skill.name, c]) for c in called_names(skill)]
        seen: set[str] = set()
        while stack:
            current, chain = stack.pop()
            if current == skill.name:
                return chain
            if current in seen:
                continue
            seen.add(current)
            other = batch.get(current) or self.get(current)
            if other is not None:
                stack += [(c, [*chain, c]) for c in called_names(other)]
        return None

    def _learned_path(self, name: str) -> Path:
        loaded = self._skills.get(name)
        if loaded is not None and name not in self._shipped:
            return loaded.path
        return self.user_dir / f"{name}.yaml"

    def _read_for_update(self, path: Path, name: str) -> Skill | None:
        """The skill now in `path`, re-read under the lock; refuse a file we cannot read.

        A file reported broken stays refused until it reads cleanly again (fixed by hand).
        A skill this store never read (another process saved it since) is not replaced
        either: the lesson that would replace it was not meant to.
        """
        if not path.exists():
            return None
        known = name in self._skills or path in self._bad_files
        result = read_skill_file(path, single=True)
        if result.problems or not result.skills:
            self._bad_files.add(path)
            first = result.problems[0] if result.problems else f"{path}: not a skill"
            raise UnreadableSkillFileError(
                f"refusing to overwrite a file that could not be read: {first}")
        on_disk = result.skills[0].skill
        if on_disk.name != name:  # renamed or written by hand: not ours to overwrite
            raise UnreadableSkillFileError(f"{path} holds skill {on_disk.name!r}, not {name!r}")
        if on_disk.tree is None:
            raise UnreadableSkillFileError(f"refusing to overwrite {path}: it holds no tree")
        if not known:
            raise UnreadableSkillFileError(
                f"{path} holds skill {name!r} (v{on_disk.version}), saved since this memory "
                "was read")
        self._bad_files.discard(path)
        return on_disk

    def _is_shipped_path(self, path: Path) -> bool:
        try:
            path.resolve().relative_to(self.shipped_dir.resolve())
            return True
        except ValueError:
            return any(s is not None and path == s for s in self._sources)

    def _unknown_message(self, name: str) -> str:
        skipped = self.skipped(name)
        if skipped is not None:
            how = "is in a file that could not be read" if name in self._unreadable else (
                "was skipped when the memory was read")
            return f"{name} {how}: {skipped}"
        from difflib import get_close_matches

        close = get_close_matches(name, list(self._skills), n=3)
        hint = f" (did you mean {', '.join(close)}?)" if close else ""
        return f"no skill called {name!r}{hint}"


def _node_line(loaded: LoadedSkill, node_id: str) -> int | None:
    """The line of node `node_id` of a learned skill's tree in its file."""
    try:
        return id_line(read_text(loaded.path), node_id)
    except FileFormatError:
        return None


def _nobody_has(name: str) -> str:
    return f"calls {name}, which no primitive or learned skill provides"


def _self_call(tree: Node, name: str) -> str | None:
    """The id of the first step of `tree` that calls skill `name` as a subtree."""
    for node_id, node in iter_nodes(tree):
        if node.type is NodeType.SUBTREE and node.name == name:
            return node_id
    return None


def called_names(skill: Skill) -> list[str]:
    """The actions, conditions and subtrees a skill's tree calls, in tree order, once each."""
    if skill.tree is None:
        return []
    out: list[str] = []
    for leaf in skill.tree.leaves():
        if leaf.name not in out:
            out.append(leaf.name)
    return out


def substitute_tree(node: Node, args: Mapping[str, ArgValue]) -> Node:
    """`node` with the call's arguments in place of its "{param}"s: in leaf arguments, a
    switch's variable and a for_each's set; a loop's own var is left to the loop."""
    if node.is_leaf:
        new_args = {k: substitute(v, args) for k, v in node.args}
        return node.with_args(**new_args) if new_args != node.arg_map else node
    changes: dict[str, Any] = {}
    if node.variable:
        changes["variable"] = str(substitute(node.variable, args))
    inner = args
    if node.type is NodeType.FOR_EACH:
        changes["over"] = str(substitute(node.over, args))
        inner = {k: v for k, v in args.items() if k != node.var}
    changes["children"] = tuple(substitute_tree(c, inner) for c in node.children)
    return dataclasses.replace(node, **changes)


def _with_synonyms(skill: Skill, extra: Sequence[str]) -> Skill:
    have = {s.lower() for s in skill.synonyms}
    added = tuple(p for p in extra if p.lower() not in have)
    return dataclasses.replace(skill, synonyms=(*skill.synonyms, *added)) if added else skill


def _check_round_trip(text: str, skill: Skill, path: Path) -> None:
    """Never write a file we could not read back as the same skill."""
    data, root = parse_yaml(text, path)
    result = skills_from_document(data, root, path, single=True)
    if result.problems or not result.skills or result.skills[0].skill != skill:
        raise SkillStoreError(f"{skill.name}: could not be written faithfully; nothing saved")


def _write(files: Sequence[tuple[Path, str]]) -> None:
    """Write every file or (a full disk, say) none, as one clear SkillStoreError."""
    try:
        atomic_write_texts(files)
    except OSError as err:
        where = ", ".join(str(p) for p, _ in files)
        raise SkillStoreError(f"cannot write {where}: {err.strerror or err}") from None


def _overlay_text(table: Mapping[str, Sequence[str]]) -> str:
    import yaml

    header = "# Extra ways to say shipped skills, recorded by diagbt (skills/ is never written).\n"
    data: dict[str, Any] = {"synonyms": {k: list(v) for k, v in sorted(table.items())}}
    return header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


def subtree_calls(tree: Node) -> list[str]:
    """Names of the skills a tree calls as subtrees, once each, in tree order."""
    out: list[str] = []
    for _, node in iter_nodes(tree):
        if node.type is NodeType.SUBTREE and node.name not in out:
            out.append(node.name)
    return out
