"""`diagbt skills export` then `diagbt skills import` into a fresh folder gives the same
skills (parameters, descriptions, steps), for every skill the transcripts teach."""

from __future__ import annotations

from pathlib import Path

import pytest

from diagbt_tui.cli import main
from diagbt_tui.memory.store import SkillStore
from tests.taught import taught_skills

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("fmt", ["btcpp", "yaml"])
def test_every_taught_skill_survives_export_and_import(
        fmt: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    taught = taught_skills()
    assert sum(len(v) for v in taught.values()) >= 10  # the transcripts do teach
    for index, (folder, learned) in enumerate(taught.items()):
        out = tmp_path / f"export{index}.{'xml' if fmt == 'btcpp' else 'yaml'}"
        fresh = tmp_path / f"fresh{index}"
        assert main(["skills", "export", "--format", fmt, "--skills", str(folder),
                     "--out", str(out)]) == 0, capsys.readouterr()
        assert main(["skills", "import", str(out), "--skills", str(fresh)]) == 0, \
            capsys.readouterr()
        back = {s.name: s for s in SkillStore(user_dir=fresh).learned()}
        assert sorted(back) == sorted(s.name for s in learned), folder
        for skill in learned:
            got = back[skill.name]
            assert (got.params, got.description, got.tree) == (
                skill.params, skill.description, skill.tree), f"{folder.name}: {skill.name}"
