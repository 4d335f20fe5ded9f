"""`diagbt skills import-diagbt DIR --out DIR`: a DiaGBT memory folder -> our skill pack.

A DiaGBT memory folder (the reference code's `init-memory/<scenario>/`) holds one XML
file per node under `actions/`, `conditions/` and `controllers/` (an explanation,
synonyms, regular-expression patterns) and the rules: `unambiguous_rules.xml` (a demo
instruction, its clause split, a pattern) and `ambiguous_rules.xml` (a goal and its
steps). The pack written to `--out` is plain data our loaders read:

- `skills.yaml`: a `skills:` list of our Skill records (the sub-folder, not the XML
  tag, says action or condition: some action files use `<condition>`);
- `controllers.yaml`: the controllers' explanations, synonyms and patterns;
- `rules.yaml`: the initial rules (`unambiguous:` and `ambiguous:` lists);
- `pack.yaml`: what the pack is and where it came from.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import yaml

from diagbt_tui.atomic import atomic_write_text
from diagbt_tui.errors import DiagbtError, FileFormatError
from diagbt_tui.loading import XmlElement, load_xml
from diagbt_tui.memory.skill import Skill

HELP = "turn a DiaGBT memory folder (actions/, conditions/, rules) into a skill pack"
_KINDS = {"actions": "action", "conditions": "condition"}


def help_for(action: str) -> str:
    return HELP


def add_arguments(action: str, parser: argparse.ArgumentParser) -> None:
    parser.add_argument("dir", metavar="DIR", help="the DiaGBT memory folder to read")
    parser.add_argument("--out", metavar="DIR", required=True, help="the pack folder to write")
    parser.add_argument("--name", help="pack name (default: the folder's name)")


def run(args: argparse.Namespace) -> int:
    pack = read_diagbt_folder(Path(args.dir), name=args.name)
    written = write_pack(pack, Path(args.out))
    print(
        f"imported {len(pack['skills'])} skills, {len(pack['controllers'])} controllers, "
        f"{pack['pack']['rules']} rules -> {', '.join(str(p) for p in written)}"
    )
    return 0


def read_diagbt_folder(folder: Path, name: str | None = None) -> dict[str, Any]:
    """Everything in one DiaGBT memory folder, as plain data (see the module doc)."""
    if not folder.is_dir():
        raise DiagbtError(f"{folder}: not a folder")
    skills: list[Skill] = []
    for sub, kind in _KINDS.items():
        for path in sorted((folder / sub).glob("*.xml")):
            skills.append(_skill(path, kind))
    if not skills:
        raise DiagbtError(f"{folder}: no actions/ or conditions/ XML files (not a DiaGBT memory)")
    controllers = [_node_entry(p) for p in sorted((folder / "controllers").glob("*.xml"))]
    unambiguous = [_unambiguous(r) for r in _rules(folder / "unambiguous_rules.xml")]
    ambiguous = [_ambiguous(r) for r in _rules(folder / "ambiguous_rules.xml")]
    pack_name = name or folder.name
    return {
        "pack": {
            "name": pack_name,
            "source": "DiaGBT init-memory (MDI-BT, Boost Software License 1.0)",
            "folder": folder.name,
            "actions": sorted(s.name for s in skills if s.kind == "action"),
            "conditions": sorted(s.name for s in skills if s.kind == "condition"),
            "rules": len(unambiguous) + len(ambiguous),
        },
        "skills": skills,
        "controllers": controllers,
        "rules": {"unambiguous": unambiguous, "ambiguous": ambiguous},
    }


def write_pack(pack: dict[str, Any], out: Path) -> list[Path]:
    """Write the four pack files atomically; return their paths."""
    files = {
        "pack.yaml": {"pack": pack["pack"]},
        "skills.yaml": {"skills": [s.to_dict() for s in pack["skills"]]},
        "controllers.yaml": {"controllers": pack["controllers"]},
        "rules.yaml": pack["rules"],
    }
    written = []
    for file_name, data in files.items():
        path = out / file_name
        text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100)
        atomic_write_text(path, text)
        written.append(path)
    return written


def _parse(path: Path) -> XmlElement:
    return load_xml(path)  # a pipe, too large, an entity, too deep: one line with the path


def _node_entry(path: Path) -> dict[str, Any]:
    root = _parse(path)
    element = root if root.attrs.get("name") else next(iter(root.children), None)
    if element is None:
        raise FileFormatError(path, "expected one <action>, <condition> or <controller> element")
    texts = {k: [e.text.strip() for e in element.iter(k) if e.text.strip()]
             for k in ("explanation", "synonyms", "pattern")}
    return {
        "name": element.attrs.get("name") or path.stem,
        "explanation": " ".join(texts["explanation"]),
        "synonyms": _unique(texts["synonyms"]),
        "patterns": _unique(texts["pattern"]),
    }


def _skill(path: Path, kind: str) -> Skill:
    entry = _node_entry(path)
    problem = _name_problem(path.stem)
    if problem:
        raise FileFormatError(path, f"{path.stem[:40]!r} cannot be a skill name: {problem}; "
                              "rename the file")
    if entry["name"] != path.stem:
        entry["name"] = path.stem  # the file name is what the trees use
    return Skill(
        name=entry["name"],
        kind=kind,
        description=entry["explanation"],
        synonyms=tuple(entry["synonyms"]),
        patterns=tuple(entry["patterns"]),
        provenance={"source": "imported", "file": f"{path.parent.name}/{path.name}"},
    )


def _name_problem(name: str) -> str:
    """Why the store's loader would reject `name` as a skill name, or ""."""
    from diagbt_tui.memory.skillfile import NAME_RE, too_long

    if not NAME_RE.fullmatch(name):
        return "a name is letters, digits, _ or -, starting with a letter"
    return too_long(name)


def _rules(path: Path) -> list[XmlElement]:
    if not path.exists():
        return []
    return list(_parse(path).iter("rule"))


def _findtext(element: XmlElement, tag: str) -> str:
    return next((c.text for c in element.children if c.tag == tag), "").strip()


def _unambiguous(rule: XmlElement) -> dict[str, str]:
    return {k: _findtext(rule, k) for k in ("demo", "intent", "pattern")}


def _ambiguous(rule: XmlElement) -> dict[str, Any]:
    return {
        "instruction": _findtext(rule, "instruction"),
        "steps": [s.text.strip() for s in rule.iter("step") if s.text.strip()],
    }


def _unique(items: list[str]) -> list[str]:
    return list(dict.fromkeys(items))
