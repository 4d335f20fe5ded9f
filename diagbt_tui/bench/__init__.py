"""Benchmarks: MDI-BT, speed, the world's real-time factor, the TUI."""
