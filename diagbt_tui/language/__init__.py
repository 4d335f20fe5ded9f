"""From an instruction to a behavior tree: parser, grounding, combiner, merger."""
