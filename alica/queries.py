"""Variable queries: solver queries over the active constraints (3.4, 9.1) and PROViDE queries (9.4).

A *query* asks for values of some variables of the plan a behaviour or condition runs in. It
collects the plan's constraint store — the constraints attached to its precondition and runtime
condition and to the transition that led into the current state (3.2.5) — and unfolds it: every
constraint over a queried variable is taken, its other variables become queried too, until
nothing is added (3.4). Plan variables become one solver variable each (per component for
vectors); agent variables one per agent assigned to their entry point. The problem goes to a
solver through the CNSMT solver interface (:class:`cnsmt.Solver`), seeded with the solutions the
team shared (:mod:`alica.varsync`, 9.3); a solution found is shared in turn.

A *PROViDE query* returns only a value negotiated through a PROViDE variable whose distribution,
acceptance and decision methods are named for it (:class:`Negotiation`): an agent whose own
proposal on the variable does not satisfy the current constraints supports a teammate's proposal
that does, or else runs a solver query and proposes its solution; the query returns the decided
value once the decision method yields one that satisfies the current constraints, and ``None``
until then (9.4).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from cnsmt import And, Problem, Solver, Status, Var, sum_
from cnsmt.problem import DEFAULT_EQ_TOLERANCE, verified
from provide import Acceptance, Decision, Distribution

from alica.context import ConstraintContext, Context
from alica.model import Condition, Variable
from alica.port import NegotiationPort
from alica.running_plan import RunningPlan

if TYPE_CHECKING:
    from alica.engine import Engine


@dataclass(frozen=True)
class Negotiation:
    """The PROViDE methods of a negotiated query variable (7.2.2-7.2.4).

    The default replicates proposals reliably with acknowledgements, resolves conflicts by adopting
    the latest proposal, and decides once every known agent supports the same value.
    """

    distribution: Distribution = Distribution.MONOTONIC_ACCEPTS
    acceptance: Acceptance = Acceptance.HAPPENED_AFTER
    decision: Decision = Decision.UNANIMOUS


@dataclass(frozen=True)
class QueryResult:
    """The answer to a query.

    ``values`` maps every variable of the unfolded problem to its value (a float, or a tuple for
    a vector); an agent variable maps to ``{agent: value}``. ``assignment`` holds the raw solver
    values by solver variable name. ``negotiated`` marks a value decided through PROViDE.
    """

    status: Status
    values: Mapping[str, Any]
    assignment: Mapping[str, float] | None
    utility: float | None
    agent_id: int
    negotiated: bool = False
    constraints: int = 0

    @property
    def sat(self) -> bool:
        return self.status is Status.SAT

    def value(self, name: str, agent: int | None = None) -> Any:
        """A plan variable's value, or an agent variable's value for ``agent`` (default: self)."""
        v = self.values[name]
        if isinstance(v, dict):
            return v[self.agent_id if agent is None else agent]
        return v


@dataclass
class BuiltProblem:
    """A query's problem with the map from ALICA variables to solver variables."""

    problem: Problem
    plan_vars: dict[str, Any] = field(default_factory=dict)
    agent_vars: dict[str, dict[int, Any]] = field(default_factory=dict)
    constraints: int = 0


def constraint_store(node: RunningPlan) -> list[Condition]:
    """The constraint store of a running plan (3.2.5): its plan's pre- and runtime condition
    constraints and the constraint of the transition taken into the current state."""
    plan = node.plan
    return [c for c in (plan.precondition, plan.runtime_condition, node.transition_condition)
            if c is not None and c.constraint is not None]


def unfold(store: Sequence[Condition], variables: Sequence[str]) -> tuple[list[Condition], set[str]]:
    """The constraints relevant to ``variables`` and the variables they bring in (3.4)."""
    wanted = set(variables)
    chosen: list[Condition] = []
    grew = True
    while grew:
        grew = False
        for cond in store:
            if all(cond is not c for c in chosen) and wanted & set(cond.variables):
                chosen.append(cond)
                wanted |= set(cond.variables)
                grew = True
    return chosen, wanted


def build_problem(ctx: Context, variables: Sequence[str]) -> BuiltProblem:
    """Collect and unfold the constraints of ``ctx``'s plan for ``variables`` into a problem."""
    node = ctx.plan_node
    if node is None or node.is_behaviour:
        raise RuntimeError("a query needs a running plan")
    plan = node.plan
    unknown = [v for v in variables if not plan.has_variable(v)]
    if unknown:
        raise KeyError(f"plan {plan.name!r} has no variables {unknown} "
                       f"(it has: {', '.join(v.name for v in plan.variables) or 'none'})")
    chosen, wanted = unfold(constraint_store(node), variables)
    built = BuiltProblem(Problem(True))
    solver_vars: list[Var] = []
    for var in plan.variables:
        if var.name not in wanted:
            continue
        base = f"{node.context}/{var.name}"
        if var.agent_scope is None:
            built.plan_vars[var.name] = _solver_var(base, var, solver_vars)
        else:
            built.agent_vars[var.name] = {a: _solver_var(f"{base}@{a}", var, solver_vars)
                                          for a in node.agents_of(var.agent_scope)}
    cctx = ConstraintContext(ctx, built.plan_vars, built.agent_vars)
    terms = []
    utilities = []
    for cond in chosen:
        assert cond.constraint is not None
        out = cond.constraint(cctx)
        if isinstance(out, tuple):
            term, utility = out
            utilities.append(utility)
        else:
            term = out
        terms.append(term)
    constraint = terms[0] if len(terms) == 1 else And(*terms) if terms else True
    built.problem = Problem(constraint, sum_(utilities) if utilities else None, variables=solver_vars)
    if cctx.values:                     # the parameters the constraints made and kept
        built.problem = built.problem.bind({n: cctx.values[n] for n in built.problem.parameter_names})
    built.constraints = len(terms)
    return built


def _solver_var(base: str, var: Variable, out: list[Var]) -> Any:
    if not var.components:
        v = Var(base, var.lo, var.hi)
        out.append(v)
        return v
    vs = tuple(Var(f"{base}.{c}", var.lo, var.hi) for c in var.components)
    out.extend(vs)
    return vs


def _values(built: BuiltProblem, assignment: Mapping[str, float]) -> dict[str, Any]:
    def read(v: Any) -> Any:
        return tuple(assignment[x.name] for x in v) if isinstance(v, tuple) else assignment[v.name]

    values: dict[str, Any] = {name: read(v) for name, v in built.plan_vars.items()}
    values.update({name: {a: read(v) for a, v in per.items()} for name, per in built.agent_vars.items()})
    return values


def satisfies(built: BuiltProblem, value: Any) -> bool:
    """Whether ``value`` (solver name to number) assigns every variable of the problem and
    satisfies its constraint exactly."""
    if not isinstance(value, Mapping):
        return False
    names = built.problem.names
    if not all(isinstance(value.get(n), (int, float)) and not isinstance(value.get(n), bool)
               for n in names):
        return False
    ok, _ = verified(built.problem, {n: float(value[n]) for n in names}, DEFAULT_EQ_TOLERANCE)
    return ok


def _solver(engine: Engine, solver: Solver | None) -> Solver:
    chosen = solver if solver is not None else engine.solver
    if chosen is None:
        raise RuntimeError("this query needs a solver: pass solver= to the Engine or to the query")
    return chosen


def run_query(engine: Engine, ctx: Context, variables: Sequence[str], *, solver: Solver | None = None,
              time_budget: float | None = None, work_budget: int | None = None,
              seeds: Sequence[Mapping[str, float]] = (), share: bool = True) -> QueryResult:
    """A solver query (3.4, 9.1): unfold, solve with shared seeds, share the solution (keep it
    as this agent's own seed only, when not ``share``)."""
    built = build_problem(ctx, variables)
    node = ctx.plan_node
    assert node is not None
    all_seeds = engine.varsync.seeds(node.context, tuple(seeds))
    result = _solver(engine, solver).solve(built.problem, time_budget, all_seeds, work_budget=work_budget)
    if result.sat and result.assignment is not None:
        engine.varsync.publish(node.context, result.assignment, share)
        values = _values(built, result.assignment)
    else:
        values = {}
    return QueryResult(result.status, values, result.assignment, result.utility, engine.agent_id,
                       constraints=built.constraints)


@dataclass(frozen=True)
class _Checked:
    """A PROViDE query's answer and what it was computed from."""

    signature: tuple[Any, ...]
    decided: Any
    own: Any
    result: QueryResult | None
    at: float


class NegotiationMemo:
    """Recent PROViDE query answers by (plan context, name), so that a behaviour can ask every
    tick without rebuilding and re-checking the problem while nothing it depends on changed."""

    def __init__(self) -> None:
        self._answers: dict[tuple[str, str], _Checked] = {}

    def get(self, key: tuple[str, str], signature: tuple[Any, ...], decided: Any, own: Any,
            now: float, recheck: float) -> _Checked | None:
        c = self._answers.get(key)
        if (c is not None and c.signature == signature and c.decided == decided and c.own == own
                and now - c.at < recheck):
            return c
        return None

    def put(self, key: tuple[str, str], checked: _Checked) -> None:
        self._answers[key] = checked


def provide_query(engine: Engine, ctx: Context, name: str, variables: Sequence[str],
                  negotiation: Negotiation, *, solver: Solver | None = None,
                  time_budget: float | None = None, work_budget: int | None = None,
                  recheck: float = 0.5) -> QueryResult | None:
    """A PROViDE query (9.4): the negotiated value of the problem for ``variables``, or ``None``
    while the negotiation has not decided one that satisfies the current constraints.

    While the decided value, this agent's proposal and the plan's assignment stay the same, the
    answer is reused for ``recheck`` seconds before the constraints are checked again (they may
    depend on a changing world).
    """
    port = engine.port
    if not isinstance(port, NegotiationPort):
        raise TypeError("a PROViDE query needs a port that negotiates (alica.provide_port.ProvidePort)")
    node = ctx.plan_node
    assert node is not None
    key = port.negotiation(node.context, name, negotiation)
    now = ctx.now
    decided = port.decided(key, now)
    proposals = port.proposals(key, now)
    own = proposals.get(engine.agent_id)
    signature = (id(node), tuple(sorted(node.entry_of.items())), tuple(variables))
    memo_key = (node.context, name)
    cached = engine.negotiations.get(memo_key, signature, decided, own, now, recheck)
    if cached is not None:
        return cached.result
    built = build_problem(ctx, variables)
    result: QueryResult | None = None
    if satisfies(built, decided):
        assignment = {n: float(decided[n]) for n in built.problem.names}
        result = QueryResult(Status.SAT, _values(built, assignment), assignment, None, engine.agent_id,
                             negotiated=True, constraints=built.constraints)
    elif not satisfies(built, own):   # else our proposal (perhaps adopted) awaits agreement
        fitting = [p for _, p in sorted(proposals.items()) if satisfies(built, p)]
        if fitting:          # support a teammate's proposal that fits rather than compute another
            own = dict(fitting[0])
        else:
            solved = run_query(engine, ctx, variables, solver=solver, time_budget=time_budget,
                               work_budget=work_budget)
            own = dict(solved.assignment) if solved.sat and solved.assignment is not None else None
        if own is not None:
            port.propose(key, own, now)
    engine.negotiations.put(memo_key, _Checked(signature, decided, own, result, now))
    return result
