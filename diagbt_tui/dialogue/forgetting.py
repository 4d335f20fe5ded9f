"""What the robot was taught, said back and forgotten in words: `TaughtSkills`.

"what have you learned?" lists the skills taught (not the shipped ones). "forget how to
make coffee" asks first, as a skill file is deleted; "forget make coffee" is the same
when the words are a taught skill, else the merge rules' drop ("forget the cup" while a
plan runs). The CLI's `diagbt skills rm` is the same removal:

    taught.reply("forget how to make coffee")   # "Shall I forget how to make coffee?"
"""

from __future__ import annotations

from dataclasses import dataclass

from diagbt_tui.bt.spec import NodeType
from diagbt_tui.dialogue.conversation import Conversation
from diagbt_tui.dialogue.phrases import Phrases, join_words, normalise
from diagbt_tui.dialogue.questions import Forget, yes_no
from diagbt_tui.dialogue.reply import Reply, ReplyKind
from diagbt_tui.dialogue.skill_memory import SkillMemory
from diagbt_tui.dialogue.skill_words import SkillReader
from diagbt_tui.dialogue.wording import you_form


@dataclass(eq=False)
class TaughtSkills:
    """Listing and forgetting the skills taught, in the words of `phrases`."""

    conversation: Conversation
    store: SkillMemory
    reader: SkillReader
    phrases: Phrases

    def reply(self, said: str) -> list[Reply] | None:
        """The reply to "what have you learned?" or "forget how to ..."; None for other
        words (a "forget the cup" that names no taught skill is left to the merge rules)."""
        if self.phrases.is_word("skills_question", said):
            return [Reply(ReplyKind.INFO, self._skills_taught())]
        text = normalise(said).rstrip(" ?!.")
        for kind in ("forget_skill", "forget"):  # the longest start first: "forget about"
            for start in sorted(self.phrases.words.get(kind, ()), key=lambda w: (-len(w), w)):
                if text.startswith(start + " "):
                    return self._ask_forget(text[len(start):].strip(),
                                            said_how=kind == "forget_skill")
        return None

    def _skills_taught(self) -> str:
        taught = sorted((s for s in self.store.learned() if not self.store.is_shipped(s.name)),
                       key=lambda s: s.name)
        if not taught:
            return self.phrases.say("skills_none")
        return self.phrases.say("skills_taught", skills=join_words(
            [self.said_skill(s.name) for s in taught]))

    def _taught_skill(self, what: str) -> str | None:
        """The name of the taught skill `what` calls ("make coffee", "tidy up", "tidy up
        the cup"), None when it is no taught skill."""
        understood = self.reader.understand(what)
        tree, problem = understood.tree, understood.problem
        name = tree.name if tree is not None and tree.type is NodeType.SUBTREE else (
            problem.skill if problem is not None else "")
        if name and name in self.store and not self.store.is_shipped(name):
            return str(name)
        return None

    def _ask_forget(self, what: str, said_how: bool) -> list[Reply] | None:
        name = self._taught_skill(what) if what else None
        if name is None:
            if not said_how:
                return None
            return [Reply(ReplyKind.INFO, self.phrases.say("forget_unknown", what=you_form(what)))]
        self.conversation.question = Forget(what, about=name)
        return [yes_no(self.phrases.say("forget_ask", skill=self.said_skill(name)))]

    def said_skill(self, name: str) -> str:
        """How it was said when taught ("tidy the room"; the description keeps no "the"),
        or with parameters its description ("tidy up an object")."""
        skill = self.store.get(name)
        if skill is None:
            return name.replace("_", " ")
        if not skill.params and skill.examples:
            return str(skill.examples[0])
        return str(skill.description or name.replace("_", " "))
