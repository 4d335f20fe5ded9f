"""Which words can start a task to run or to learn, and which are the dialogue's own.

    has_verb("dance with me")        # True: a clause one could teach
    has_verb("the green one")        # False: no verb
    learnable("skip", phrases)       # False: "skip" answers a lesson, it names no skill
"""

from __future__ import annotations

from diagbt_tui.dialogue.phrases import Phrases, normalise

#: A question to the robot ("what are you doing", "how do you open the fridge") is neither
#: a task to run nor one to learn.
QUESTION_WORDS = frozenset({"what", "where", "who", "why", "how"})
NOT_A_VERB = frozenset({"the", "a", "an", "that", "this", "it", "one", "my", "your", "no",
                        "yes", "not", "which", "on", "in", "from", "with", "at"}) | QUESTION_WORDS
#: First words of a clause no skill covers that is still nothing to learn ("I don't know",
#: "maybe", "the green one"): no verb.
NOT_TO_LEARN = NOT_A_VERB | {"i", "we", "you", "maybe", "perhaps"}
#: The answer words of skills/dialogue.yaml: a clause that is one is never a skill's name.
DIALOGUE_WORDS = ("yes", "no", "done", "skip", "nevermind", "dont_know")


def has_verb(clause: str) -> bool:
    """Whether an unknown clause starts like an action one could teach ("dance", not
    "the green one" or "I don't know")."""
    words = normalise(clause).split()
    return bool(words) and words[0] not in NOT_TO_LEARN and words[0].isalpha()


def learnable(clause: str, phrases: Phrases) -> bool:
    """Whether a clause no skill covers could be taught: it starts with a verb and is
    no word of the dialogue itself ("done", "skip", "never mind")."""
    return (has_verb(clause) and not phrases.starts_with_word("yes_no_question", clause)
            and not any(phrases.is_word(kind, clause) for kind in DIALOGUE_WORDS))
