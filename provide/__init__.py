"""PROViDE: negotiation of shared decisions among mobile robots over lossy networks.

Shared variables hold one proposal per agent, replicated by a distribution method, resolved by
an acceptance method and decided by a decision method (Witsch 2016, chapter 7). The protocol is a
sans-I/O state machine (:class:`Node`); :class:`SimNetwork` drives nodes in virtual time.
"""

from .acceptance import COLLECTION, HAPPENED_AFTER, MOST_RECENT, Ordering, priority
from .config import Mode, NodeConfig
from .decision import DecisionView
from .events import (AgentJoined, AgentLeft, Change, ChangeCause, Distributed, Event,
                     LeaveReason, RequestDone)
from .methods import Acceptance, Decision, Distribution
from .node import Node, NodeStats, Outgoing
from .proposal import EMPTY, Proposal
from .sim import Channel, LinkModel, LocalClock, SimNetwork, UniformChannel
from .wire import DropReason, MsgType

__all__ = [
    "Acceptance", "AgentJoined", "AgentLeft", "COLLECTION", "Change", "ChangeCause", "Channel",
    "Decision", "DecisionView", "Distributed", "Distribution", "DropReason", "EMPTY", "Event",
    "HAPPENED_AFTER", "LeaveReason", "LinkModel", "LocalClock", "MOST_RECENT", "Mode", "MsgType",
    "Node", "NodeConfig", "NodeStats", "Ordering", "Outgoing", "Proposal", "RequestDone",
    "SimNetwork", "UniformChannel", "priority",
]
