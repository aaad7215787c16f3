"""What conditions, behaviours, utility summands and constraint builders see of the engine.

A :class:`Context` is handed to every condition check, behaviour hook and utility summand. It
gives the belief base (``world``, whatever object the application passed to the engine), the
agent's id, the current time, and the running plan it is evaluated in, with the questions plan
conditions usually ask (did a child succeed, who executes a task, how long in this state), and the
variable queries of 3.4 and 9.4.

A :class:`ConstraintContext` is handed to constraint builders when a query collects the
constraints of the active plans: it maps plan and agent variables to solver variables.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from cnsmt import Param
from cnsmt.terms import finite_number

from alica.running_plan import RunningPlan

if TYPE_CHECKING:
    from alica.engine import Engine
    from alica.queries import Negotiation, QueryResult


class Context:
    """The engine as seen from one running plan or behaviour at one time."""

    __slots__ = ("engine", "node", "now")

    def __init__(self, engine: Engine, node: RunningPlan | None, now: float) -> None:
        self.engine = engine
        self.node = node
        self.now = now

    @property
    def agent_id(self) -> int:
        return self.engine.agent_id

    @property
    def world(self) -> Any:
        return self.engine.world

    @property
    def plan_node(self) -> RunningPlan | None:
        """The plan this context belongs to: the node itself, or a behaviour's parent plan."""
        node = self.node
        if node is not None and node.is_behaviour:
            return node.parent
        return node

    # -- questions of plan conditions ------------------------------------------------------------
    def time_in_state(self) -> float:
        node = self.plan_node
        return 0.0 if node is None else self.now - node.state_since

    def child_succeeded(self, name: str | None = None) -> bool:
        """Whether a child of the current state (named ``name``, or any) succeeded."""
        return any(c.succeeded() for c in self._children(name))

    def all_children_succeeded(self) -> bool:
        children = self._children(None)
        return bool(children) and all(c.succeeded() for c in children)

    def any_child_failed(self) -> bool:
        return any(c.failed() for c in self._children(None))

    def agents_in(self, entry_point: str) -> tuple[int, ...]:
        """The agents believed to execute ``entry_point`` of the current plan."""
        node = self.plan_node
        return () if node is None else node.agents_of(entry_point)

    @property
    def entry_point(self) -> str | None:
        node = self.plan_node
        return None if node is None or node.entry_point is None else node.entry_point.name

    def _children(self, name: str | None) -> list[RunningPlan]:
        node = self.plan_node
        if node is None:
            return []
        return [c for c in node.children
                if name is None or c.element.name == name or c.abstract.name == name]

    # -- variable queries (3.4, 9.3, 9.4) --------------------------------------------------------
    def query(self, variables: Sequence[str], **options: Any) -> QueryResult:
        """Solve for ``variables`` of the current plan: see :meth:`alica.engine.Engine.query`."""
        return self.engine.query(self, variables, **options)

    def provide_query(self, name: str, variables: Sequence[str], negotiation: Negotiation | None = None,
                      **options: Any) -> QueryResult | None:
        """The value negotiated for ``variables`` as ``name``, or ``None`` until one is decided:
        see :meth:`alica.engine.Engine.provide_query`."""
        return self.engine.provide_query(self, name, variables, negotiation, **options)


class ConstraintContext:
    """Maps the variables of one running plan to solver variables while constraints are built.

    ``var(name)`` gives a plan variable (a solver variable, or a tuple of them for a vector);
    ``agent_vars(name)`` gives an agent variable as a mapping from agent id (ascending) to the
    agent's instance, over the agents currently assigned to the variable's entry point;
    ``param(name, value)`` a number that changes from query to query, as a solver parameter.
    """

    __slots__ = ("context", "_plan_vars", "_agent_vars", "values")

    def __init__(self, context: Context, plan_vars: Mapping[str, Any],
                 agent_vars: Mapping[str, Mapping[int, Any]]) -> None:
        self.context = context
        self._plan_vars = plan_vars
        self._agent_vars = agent_vars
        self.values: dict[str, float] = {}
        """The parameters' values of this query, by name."""

    def param(self, name: str, value: float) -> Param:
        """``value`` as the CNSMT parameter ``name`` (docs/cnsmt.md, "Problems with parameters").

        A constraint written with parameters in place of the numbers that change between queries
        (positions, times, other agents' plans) has the same terms at every query of the same
        shape, so the solver lowers and compiles it once and only binds the numbers afterwards;
        written with the numbers themselves, every query is a new problem. A name means one
        value within a query."""
        number = finite_number(value, f"parameter {name!r}")
        if self.values.setdefault(name, number) != number:
            raise ValueError(f"parameter {name!r} given two values in one query: "
                             f"{self.values[name]} and {number}")
        return Param(name)

    @property
    def world(self) -> Any:
        return self.context.world

    @property
    def agent_id(self) -> int:
        return self.context.agent_id

    def var(self, name: str) -> Any:
        try:
            return self._plan_vars[name]
        except KeyError:
            raise KeyError(f"{name!r} is not a plan variable of this query: list it in the "
                           "variables of the condition whose constraint uses it") from None

    def agent_vars(self, name: str) -> Mapping[int, Any]:
        try:
            return self._agent_vars[name]
        except KeyError:
            raise KeyError(f"{name!r} is not an agent variable of this query: list it in the "
                           "variables of the condition whose constraint uses it") from None
