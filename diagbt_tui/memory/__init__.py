"""The robot's skill memory (YAML files) and the knowledge graph over it."""
