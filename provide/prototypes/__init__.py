"""Variable prototypes (8.9, chapter 12): decision patterns built on PROViDE variables.

Each prototype wraps one or two shared variables of a :class:`~provide.node.Node`, declares them
with the methods its pattern needs, and offers an application interface that takes the local
time as an argument, so it runs on the simulated medium and on UDP alike.
"""

from .mutex import FREE, MUTEX_ORDER, LockView, Mutex, MutexState, MutexVariant

__all__ = ["FREE", "LockView", "MUTEX_ORDER", "Mutex", "MutexState", "MutexVariant"]
