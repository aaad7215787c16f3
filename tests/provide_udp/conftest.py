"""Helpers for tests on real loopback sockets: every test gets its own multicast group and
port from the OS, so concurrent runs on one machine do not hear each other."""

from __future__ import annotations

import random
import socket

import pytest


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@pytest.fixture
def group() -> tuple[str, int]:
    rng = random.Random()                       # not seeded: isolation between runs, not a result
    return f"239.255.{rng.randint(1, 254)}.{rng.randint(1, 254)}", free_port()
