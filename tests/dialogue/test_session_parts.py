"""Session is put together from mixins (running, robot_questions, asking, answering,
understanding, editing, putting); a mixin's stand-in for a helper another part provides
(a method that only raises NotImplementedError) must never be the one a session calls."""

from __future__ import annotations

import ast
import inspect
import textwrap
from typing import Any

from diagbt_tui.dialogue.session import Session


def _stand_in(value: Any) -> bool:
    func = value.fget if isinstance(value, property) else value
    if not inspect.isfunction(func):
        return False
    body = ast.parse(textwrap.dedent(inspect.getsource(func))).body[0].body  # type: ignore[attr-defined]
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        body = body[1:]  # the docstring
    return (len(body) == 1 and isinstance(body[0], ast.Raise)
            and "NotImplementedError" in ast.unparse(body[0]))


def test_every_helper_a_mixin_stands_in_for_is_the_real_one() -> None:
    for part in Session.__mro__[1:]:
        for name, value in vars(part).items():
            if _stand_in(value):
                used = inspect.getattr_static(Session, name)
                assert not _stand_in(used), f"Session.{name} is {part.__name__}'s stand-in"
