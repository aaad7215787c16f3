"""The cooperative intersection on SUMO: junction geometry, scenarios, the simulation session,
controllers, metrics and the ``traffic`` command line (docs/design.md)."""
