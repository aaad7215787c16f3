"""SIGINT and SIGTERM as an exception, so that an interrupted command cleans up on its way out.

Python turns SIGINT into ``KeyboardInterrupt`` but lets SIGTERM end the process on the spot, in
the middle of whatever file SUMO or we were writing. Inside :func:`interruptible` both signals
raise :class:`Interrupted` (a ``KeyboardInterrupt``, so ``except Exception`` in a controller does
not swallow it) in the main thread: every ``finally`` runs, libsumo is closed, a half-written run
folder is removed, and the command exits with ``128 + signal`` (130, 143). A second signal while
that cleanup runs ends the process at once, as users expect of a second Ctrl-C.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType

__all__ = ["SIGNALS", "Interrupted", "interruptible", "signal_of"]

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Interrupted(KeyboardInterrupt):
    """The process was asked to stop by ``signum``."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_status(self) -> int:
        """The shell's convention for a process ended by a signal."""
        return 128 + self.signum


def signal_of(err: KeyboardInterrupt) -> int:
    """The signal behind ``err``: its own for :class:`Interrupted`, SIGINT for Python's."""
    return err.signum if isinstance(err, Interrupted) else signal.SIGINT


def _raise(signum: int, frame: FrameType | None) -> None:
    for s in SIGNALS:  # a second signal during the cleanup ends the process
        signal.signal(s, signal.SIG_DFL)
    raise Interrupted(signum)


@contextmanager
def interruptible() -> Iterator[None]:
    """Within the block, the first SIGINT or SIGTERM raises :class:`Interrupted` (main thread)."""
    previous = {s: signal.signal(s, _raise) for s in SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
