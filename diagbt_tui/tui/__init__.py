"""The Textual app: it presents the session; it adds no logic of its own."""
