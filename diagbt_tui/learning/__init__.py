"""The rule learner: rules that map instruction structure to trees, learned from
(instruction, tree) pairs. The MDI-BT benchmark uses it; the run-time dialogue does not."""
