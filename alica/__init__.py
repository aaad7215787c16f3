"""ALICA: a language and engine for cooperative multi-agent plans (dissertation chapters 3 and 9).

Write a program bottom-up from :mod:`alica.model` elements (behaviours, plans with states, entry
points and transitions, plan types, roles), optionally save it to JSON with :mod:`alica.plan_json`,
and run one :class:`Engine` per agent, each ticked with the current time and talking to its team
through a :class:`Port` (for instance a PROViDE node, :mod:`alica.provide_port`).
See ``docs/alica.md`` for a guide.
"""

from alica.allocation import Allocation, allocate, assignment_utility, role_priorities
from alica.authority import AuthorityOrder
from alica.behaviour import BasicBehaviour, Status
from alica.context import ConstraintContext, Context
from alica.engine import Engine, EngineConfig, EngineStats
from alica.library import Library
from alica.messages import MessageKind
from alica.model import (Behaviour, Condition, EntryPoint, Plan, PlanType, Program, Role, State,
                         StateKind, Synchronisation, Task, Transition, Utility, Variable,
                         WeightedSummand)
from alica.plan_json import load_program, program_from_dict, program_to_dict, save_program
from alica.port import NegotiationPort, Port
from alica.provide_port import MESSAGE_METHODS, ProvidePort
from alica.queries import Negotiation, QueryResult
from alica.rules import Rule
from alica.team import exclusion_count
from alica.utility import AgentSummand, AssignmentView, AuctionHeuristic, AuctionSummand, Summand
from alica.validation import PlanError, PlanIssue

__all__ = [
    "AgentSummand", "Allocation", "AssignmentView", "AuctionHeuristic", "AuctionSummand", "AuthorityOrder",
    "BasicBehaviour", "Behaviour", "Condition", "ConstraintContext", "Context", "Engine",
    "EngineConfig", "EngineStats", "EntryPoint", "Library", "MESSAGE_METHODS", "MessageKind",
    "Negotiation", "NegotiationPort", "Plan", "PlanError", "PlanIssue", "PlanType", "Port",
    "Program", "ProvidePort", "QueryResult", "Role", "Rule", "State", "StateKind", "Status",
    "Summand", "Synchronisation", "Task", "Transition", "Utility", "Variable", "WeightedSummand",
    "allocate", "assignment_utility", "exclusion_count", "load_program", "program_from_dict",
    "program_to_dict", "role_priorities", "save_program",
]
