"""The variable synchronisation module: solutions shared for seeding (3.6.3, 9.3).

Every solution an agent's solver finds for a query is published (``SolverResult``, one per plan
context, newest first) and every teammate's published solutions are kept, so that all agents seed
their solvers with the same points: the solver then tends to converge to a common solution, and
old solutions that are still nearly valid make the next solution quick to find. Equal solutions
are summarised (kept once), and no history is kept beyond each agent's latest solution per
context. A solution of a query the agent asks alone (``share=False``: its problem is bound to the
agent's own numbers, so no teammate poses the same question) is kept to seed the agent's next
query and never sent: a teammate would only seed an unrelated problem with it, and every
publication costs a distribution acknowledged by the whole team. Values negotiated through
PROViDE (see :mod:`alica.queries`) are offered as seeds before everything else, so that the team
converges on what it already agreed.
"""

from __future__ import annotations

from collections.abc import Mapping

from alica.messages import SolverResult

Solution = Mapping[str, float]


class VariableSync:
    """Own and received solutions, by plan context."""

    def __init__(self, own_id: int, capacity: int = 8) -> None:
        self.own_id = own_id
        self.capacity = capacity
        self._own: dict[str, dict[str, float]] = {}
        self._kept: dict[str, dict[str, float]] = {}
        self._received: dict[int, dict[str, dict[str, float]]] = {}
        self.changed = False

    def on_results(self, sender: int, results: tuple[SolverResult, ...]) -> None:
        """A teammate's current solutions replace its earlier ones."""
        self._received[sender] = {r.context: dict(r.values) for r in results}

    def forget(self, agent: int) -> None:
        self._received.pop(agent, None)

    def publish(self, context: str, solution: Solution, share: bool = True) -> None:
        """Record this agent's newest solution for ``context``: sent with the next tick when
        ``share``, else only kept as this agent's own seed."""
        values = {k: float(v) for k, v in sorted(solution.items())}
        store = self._own if share else self._kept
        if store.get(context) == values:
            return
        store.pop(context, None)
        store[context] = values
        while len(store) > self.capacity:
            del store[next(iter(store))]
        self.changed = self.changed or share

    def outgoing(self) -> tuple[SolverResult, ...]:
        return tuple(SolverResult(c, tuple(v.items())) for c, v in sorted(self._own.items()))

    def seeds(self, context: str, first: tuple[Solution, ...] = ()) -> list[dict[str, float]]:
        """Seeds for a query in ``context``: ``first`` (negotiated values), this agent's latest
        unshared solution, then this agent's and its teammates' latest shared solutions by
        ascending agent id, each distinct solution once."""
        out: list[dict[str, float]] = []
        candidates: list[Solution] = list(first)
        if context in self._kept:
            candidates.append(self._kept[context])
        own = self._own.get(context)
        by_agent = {self.own_id: own} if own is not None else {}
        for agent, solutions in self._received.items():
            if context in solutions:
                by_agent[agent] = solutions[context]
        candidates.extend(by_agent[a] for a in sorted(by_agent))
        for c in candidates:
            values = {k: float(v) for k, v in c.items()}
            if values not in out:
                out.append(values)
        return out
