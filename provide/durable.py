"""Small durable files: replaced atomically, on disk before the call returns.

State that must survive a crash (a Paxos acceptor's promises, an agent's last incarnation) is
written to a temporary file in the same directory, flushed to the disk, and renamed over the old
file; the directory is flushed too, so the rename itself survives a power loss. A crash at any
point leaves either the old or the new content, never a mixture.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def atomic_write(path: str | Path, data: bytes) -> None:
    """Replace ``path`` by ``data`` durably (temp file + fsync + ``os.replace`` + directory fsync).
    Errors name the file."""
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, temp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
        try:
            with os.fdopen(fd, "wb") as handle:
                handle.write(data)
                handle.flush()
                os.fsync(handle.fileno())
            os.replace(temp, target)
        except BaseException:
            if os.path.exists(temp):
                os.unlink(temp)
            raise
        directory = os.open(target.parent, os.O_RDONLY)
        try:
            os.fsync(directory)
        finally:
            os.close(directory)
    except OSError as error:
        raise OSError(error.errno, f"cannot write {target}: {error.strerror}") from None
