"""The behavior-tree core: the spec (pure data), its file formats, and the engine."""
