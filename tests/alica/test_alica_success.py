"""When a plan succeeds: the entry points its success requires (``success_required``)."""

from __future__ import annotations

import pytest

from alica import (Behaviour, Condition, Engine, EntryPoint, Plan, PlanError, Program, Role, State,
                   StateKind, Status, Task, Transition)
from alica_memory_port import MemoryHub, run
from alica_programs import Scripted, World, child_done

SITE = "Site/Working/Job"


def site_program(watch_required: bool | None, watch_min: int = 1, watch_can_succeed: bool = False) -> Program:
    """A digger that succeeds once its behaviour does, and a watcher that never does, in a plan
    whose success ends the master plan's Working state. ``watch_can_succeed`` gives the watcher
    a success state (which it never reaches)."""
    seen = (State("Seen", kind=StateKind.SUCCESS),) if watch_can_succeed else ()
    never = (Transition("Watch", "Seen", Condition(lambda ctx: False)),) if watch_can_succeed else ()
    job = Plan("Job",
               states=(State("Dig", (Behaviour("Shovel", Scripted),)),
                       State("Dug", kind=StateKind.SUCCESS),
                       State("Watch", (Behaviour("Look", Scripted),))) + seen,
               entry_points=(EntryPoint("dig", Task("dig"), "Dig", 1, 1),
                             EntryPoint("watch", Task("watch"), "Watch", watch_min, 1,
                                        success_required=watch_required)),
               transitions=(Transition("Dig", "Dug", Condition(child_done)),) + never)
    site = Plan("Site", (State("Working", (job,)), State("Finished")),
                (EntryPoint("crew", Task("crew"), "Working", 1, None),),
                transitions=(Transition("Working", "Finished", Condition(child_done)),))
    return Program(site, (Role("Worker", {"dig": 0.6, "watch": 0.4}),))


def crew(program: Program) -> tuple[MemoryHub, list[Engine]]:
    hub = MemoryHub()
    world = World(outcomes={"Shovel": [Status.RUNNING, Status.SUCCESS]})
    return hub, [Engine(program, i, "Worker", hub.port(i), world=world) for i in (1, 2)]


@pytest.mark.parametrize("watch_required, finished", [(False, True), (None, False)])
def test_a_watcher_not_required_for_success_does_not_block_the_plan(
        watch_required: bool | None, finished: bool) -> None:
    hub, engines = crew(site_program(watch_required))
    run(engines, hub, 0.0, 0.1)
    assert all(e.node(SITE).entry_of == {1: "dig", 2: "watch"} for e in engines)
    run(engines, hub, 0.2, 1.5)
    # by default (min 1) the watcher's task is required, and it has no success state
    for e in engines:
        assert (e.states()["Site"] == "Finished") is finished
    if not finished:
        assert all(e.node(SITE).state_of == {1: "Dug", 2: "Watch"} for e in engines)


@pytest.mark.parametrize("watch_required, finished", [(None, True), (True, False)])
def test_an_optional_task_can_be_required_to_succeed(watch_required: bool | None, finished: bool) -> None:
    """With min 0 a task is optional by default; marked required, the plan waits for one of its
    agents to succeed (the watcher's machine gets a success state it never reaches)."""
    program = site_program(watch_required, watch_min=0, watch_can_succeed=True)
    hub, engines = crew(program)
    run(engines, hub, 0.0, 0.1)
    assert all(e.node(SITE).entry_of == {1: "dig", 2: "watch"} for e in engines)
    run(engines, hub, 0.2, 1.5)
    for e in engines:
        assert (e.states()["Site"] == "Finished") is finished


def test_requiring_the_success_of_a_task_that_cannot_succeed_is_an_error() -> None:
    with pytest.raises(PlanError) as err:
        site_program(True)
    assert [(i.element, i.field) for i in err.value.issues] == [
        ("plan 'Job' / entry point 'watch'", "success_required")]
