"""Worked examples of ALICA programs, shipped with the package (the engine benchmark runs them)."""
