"""Junction controllers: the interface (:mod:`traffic.controllers.base`), the bundled ones, and
how a name in a scenario or on the command line becomes a class
(:mod:`traffic.controllers.registry`: a registered entry-point name, or ``module:Class``).

A new controller subclasses :class:`traffic.controllers.base.Controller`; docs/controllers.md is
the guide to writing one.
"""
