"""Every rule of docs/DESIGN.md §4, one controller (or a few) at a time, on hand-made trees."""

from typing import Dict, List, Optional

import pytest

from hrc_tree.common import Action, AgentKind, State
from hrc_tree.engine import (Command, Controller, EngineParams, ExecResult, ObjectObservation, Resolution, TreeStatus)
from hrc_tree.tree import build_tree

TEA = ("THEN", "tea", [("AND", "drinks", [("LEAF", "cup"), ("LEAF", "teapot")]),
                       ("AND", "food", [("LEAF", "apple"), ("LEAF", "burger")])])
MENU = ("THEN", "menu", [("OR", "main", [("LEAF", "fish"), ("AND", "veg", [("LEAF", "bean"), ("LEAF", "pea")])]),
                         ("LEAF", "tea")])


def robot(tree, name="robot", index=0, eff: Optional[Dict[str, float]] = None, **params) -> Controller:
    """A started robot controller whose efficiency comes from a table (default 0.5)."""
    table = eff or {}
    c = Controller(tree, name, AgentKind.ROBOT, index, lambda leaf: table.get(leaf.name, 0.5), params=EngineParams(**params))
    c.start()
    return c


def human(tree, name="human", index=1, **params) -> Controller:
    c = Controller(tree, name, AgentKind.HUMAN, index, params=EngineParams(**params))
    c.start()
    return c


class Team:
    """Controllers ticking together; statuses reach the others one tick later, as over ROS."""

    def __init__(self, *controllers: Controller, dt: float = 0.05) -> None:
        self.controllers = list(controllers)
        self.t = 0.0
        self.dt = dt
        self.last: Dict[str, object] = {}

    def step(self, n: int = 1, silent=()):
        for _ in range(n):
            results = {c.agent: c.tick(self.t) for c in self.controllers}
            for name, result in results.items():
                if name in silent:
                    continue
                for c in self.controllers:
                    if c.agent != name:
                        c.on_peer_status(result.status, self.t)
            self.last = results
            self.t += self.dt
        return self.last


def states(result, *names) -> List[str]:
    return [result.status.state_of(n) for n in names]


def level(result, name) -> float:
    return result.status.levels[list(result.status.names).index(name)]


def potential(result, name) -> float:
    return result.status.potentials[list(result.status.names).index(name)]


# ----------------------------------------------------------------------------- spreading


def test_nothing_is_eligible_before_start():
    c = Controller(build_tree(TEA), "robot")
    out = c.tick(0.0)
    assert set(out.status.states) == {State.INACTIVE}
    assert out.commands == []


def test_then_spreads_to_its_first_open_child_and_and_to_every_open_child():
    c = robot(build_tree(TEA))
    out = c.tick(0.0)
    assert states(out, "tea", "drinks", "cup", "teapot", "food", "apple", "burger") == \
        [State.ACTIVE, State.ACTIVE, State.ACTIVE, State.ACTIVE, State.INACTIVE, State.INACTIVE, State.INACTIVE]
    assert level(out, "cup") == 1.0 and level(out, "food") == 0.0


def test_then_moves_on_when_its_child_is_done():
    c = robot(build_tree(TEA))
    c.tick(0.0)
    c.on_exec_result(ExecResult("cup", True))
    c.on_exec_result(ExecResult("teapot", True))
    out = c.tick(0.05)
    assert states(out, "drinks", "food", "apple", "burger") == [State.DONE, State.ACTIVE, State.ACTIVE, State.ACTIVE]


def test_levels_decay_by_the_falloff_once_no_longer_refreshed():
    tree = build_tree(MENU)
    r = robot(tree, eff={"fish": 0.9, "bean": 0.1, "pea": 0.1}, falloff=0.5)
    team = Team(r)
    team.step(2)                          # ACTIVE, then claims fish
    assert r.executing == "fish"
    out = team.step()
    assert level(out["robot"], "veg") == 0.5   # the OR spreads to its claimed child only
    out = team.step()
    assert level(out["robot"], "veg") == 0.25
    assert states(out["robot"], "veg", "bean") == [State.INACTIVE, State.INACTIVE]


def test_or_spreads_to_every_child_until_one_is_claimed():
    tree = build_tree(MENU)
    out = robot(tree, eff={"fish": 0.2, "bean": 0.9}).tick(0.0)
    assert states(out, "fish", "veg", "bean", "pea", "tea") == [State.ACTIVE, State.ACTIVE, State.ACTIVE, State.ACTIVE, State.INACTIVE]


def test_or_is_done_when_any_child_is_done_and_its_other_children_stop():
    tree = build_tree(MENU)
    c = robot(tree)
    c.tick(0.0)
    c.on_exec_result(ExecResult("fish", True))
    out = c.tick(0.05)
    assert states(out, "main", "veg", "bean", "tea") == [State.DONE, State.INACTIVE, State.INACTIVE, State.ACTIVE]
    assert potential(out, "bean") == 0.0


# ----------------------------------------------------------------------------- potentials


def test_potentials_rise_with_the_best_leaf_named_at_each_node():
    out = robot(build_tree(TEA), eff={"cup": 0.7, "teapot": 0.4, "apple": 0.9}).tick(0.0)
    assert potential(out, "cup") == 0.7 and potential(out, "teapot") == 0.4
    assert potential(out, "apple") == 0.0              # not eligible yet
    assert potential(out, "drinks") == 0.7 and potential(out, "tea") == 0.7
    best = dict(zip(out.status.names, out.status.best_leaves))
    assert best["tea"] == "cup" and best["drinks"] == "cup" and best["food"] == ""


def test_then_reports_its_current_childs_potential():
    c = robot(build_tree(("THEN", "r", [("LEAF", "a"), ("LEAF", "b")])), eff={"a": 0.2, "b": 0.9})
    out = c.tick(0.0)
    assert potential(out, "r") == 0.2


def test_an_unreachable_object_has_no_potential_and_is_not_taken():
    c = robot(build_tree(("AND", "r", [("LEAF", "a")])), eff={"a": 0.0})
    c.tick(0.0)
    out = c.tick(0.05)
    assert out.commands == [] and potential(out, "a") == 0.0


def test_a_leaf_claimed_by_a_peer_has_no_potential():
    tree = build_tree(TEA)
    r1, r2 = robot(tree, "r1", 0, {"cup": 0.9, "teapot": 0.5}), robot(tree, "r2", 1, {"cup": 0.1, "teapot": 0.5})
    team = Team(r1, r2)
    team.step(2)
    out = team.step()
    assert r1.executing == "cup" and r2.executing == "teapot"
    assert potential(out["r2"], "cup") == 0.0


# ----------------------------------------------------------------------------- selection


def test_an_idle_robot_takes_the_highest_potential_after_one_active_tick():
    c = robot(build_tree(TEA), eff={"cup": 0.3, "teapot": 0.8})
    first = c.tick(0.0)
    assert first.commands == [] and first.status.state_of("teapot") == State.ACTIVE
    second = c.tick(0.05)
    assert second.commands == [Command(Action.START, "teapot", "teapot")]
    assert second.status.state_of("teapot") == State.WORKING     # announced in the same tick
    assert second.status.state_of("drinks") == State.WORKING
    assert c.tick(0.1).commands == []                       # one leaf at a time


def test_the_injected_executor_gets_every_command():
    sent: List[Command] = []

    class Recorder:
        def send(self, command):
            sent.append(command)

    c = Controller(build_tree(TEA), "robot", AgentKind.ROBOT, 0, executor=Recorder())
    c.start()
    c.tick(0.0)
    c.tick(0.05)
    assert sent == [Command(Action.START, "cup", "cup")]


def test_a_failed_leaf_is_retried_then_left_to_others():
    c = robot(build_tree(("AND", "r", [("LEAF", "a")])), max_attempts=2)
    t = 0.0
    starts = 0
    for _ in range(20):
        out = c.tick(t)
        t += 0.05
        if any(cmd.action == Action.START for cmd in out.commands):
            starts += 1
            c.on_exec_result(ExecResult("a", False, "slipped"))
    assert starts == 2
    assert potential(out, "a") == 0.0 and out.status.state_of("a") == State.ACTIVE


# ----------------------------------------------------------------------------- done


def test_a_peer_reporting_done_completes_the_leaf_and_stops_own_work():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9})
    r.tick(0.0)
    r.tick(0.05)
    assert r.executing == "cup"
    other = robot(tree, "other", 1)
    other.on_exec_result(ExecResult("cup", True))
    r.on_peer_status(other.tick(0.05).status, 0.1)
    out = r.tick(0.1)
    assert Command(Action.CANCEL, "cup", "cup") in out.commands
    assert out.status.state_of("cup") == State.DONE and r.executing != "cup"


def test_done_never_reverts_even_when_the_peer_stops_saying_so():
    tree = build_tree(TEA)
    r = robot(tree)
    peer = robot(tree, "peer", 1)
    peer.on_exec_result(ExecResult("cup", True))
    r.on_peer_status(peer.tick(0.0).status, 0.0)
    assert r.tick(0.0).status.state_of("cup") == State.DONE
    peer.reset()
    peer.start()
    r.on_peer_status(peer.tick(0.05).status, 0.05)       # a restarted peer: cup not done there
    assert r.tick(0.05).status.state_of("cup") == State.DONE


# ----------------------------------------------------------------------------- peers


def test_a_silent_peers_claims_lapse_but_its_done_flags_stay():
    tree = build_tree(TEA)
    r1 = robot(tree, "r1", 0, {"cup": 0.9, "teapot": 0.8}, peer_timeout=0.5)
    r2 = robot(tree, "r2", 1, {"cup": 0.1, "teapot": 0.9}, peer_timeout=0.5)
    team = Team(r1, r2)
    team.step(3)
    assert r1.executing == "cup" and r2.executing == "teapot"
    r1.on_exec_result(ExecResult("cup", True))
    team.step(2)
    assert r2.tick(team.t).status.state_of("cup") == State.DONE
    for _ in range(5):                                   # r2 goes silent while on the teapot
        out = r1.tick(team.t)
        team.t += 0.05
        assert potential(out, "teapot") == 0.0
    for _ in range(12):
        out = r1.tick(team.t)
        team.t += 0.05
    assert r1.executing == "teapot"                     # the claim lapsed: r1 took it
    assert out.status.state_of("cup") == State.DONE


def test_a_peer_running_a_different_tree_is_ignored_with_a_warning():
    r = robot(build_tree(TEA))
    stranger = robot(build_tree(("AND", "x", [("LEAF", "y")])), "stranger", 1)
    r.on_peer_status(stranger.tick(0.0).status, 0.0)
    out = r.tick(0.0)
    assert any("different tree" in w for w in out.warnings)


def test_invalid_peer_values_are_dropped():
    tree = build_tree(TEA)
    r = robot(tree)
    good = robot(tree, "peer", 1).tick(0.0).status
    bad_state = good._replace(states=["BOGUS"] + list(good.states[1:]))
    nan = good._replace(potentials=[float("nan")] * len(good.names))
    r.on_peer_status(bad_state, 0.0)
    r.on_peer_status(nan, 0.0)
    out = r.tick(0.0)
    assert len([w for w in out.warnings if "invalid" in w]) == 2


def test_a_peer_status_in_another_node_order_is_understood():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5})
    peer = robot(tree, "peer", 1, {"cup": 0.9})
    peer.tick(0.0)
    status = peer.tick(0.05).status                      # peer WORKING on cup
    order = list(reversed(range(len(status.names))))
    shuffled = TreeStatus(status.agent, status.kind, status.index, status.tick, status.stamp,
                          [status.names[i] for i in order], [status.states[i] for i in order],
                          [status.levels[i] for i in order], [status.potentials[i] for i in order],
                          [status.best_leaves[i] for i in order])
    r.on_peer_status(shuffled, 0.05)
    r.tick(0.05)
    r.on_peer_status(shuffled, 0.1)
    r.tick(0.1)
    assert r.executing == "teapot"


# ----------------------------------------------------------------------------- robot-robot


@pytest.mark.parametrize("p1,p2,winner", [(0.9, 0.5, "r1"), (0.5, 0.9, "r2"), (0.7, 0.7, "r1")])
def test_two_robots_on_one_leaf_the_higher_potential_keeps_it_ties_to_the_lower_index(p1, p2, winner):
    tree = build_tree(("AND", "r", [("LEAF", "a"), ("LEAF", "b")]))
    r1 = robot(tree, "r1", 0, {"a": p1, "b": 0.01})
    r2 = robot(tree, "r2", 1, {"a": p2, "b": 0.01})
    team = Team(r1, r2)
    team.step(2)                                         # both claim a in the same tick
    assert r1.executing == r2.executing == "a"
    out = team.step()
    loser = "r2" if winner == "r1" else "r1"
    assert dict(r1=r1, r2=r2)[winner].executing == "a"
    assert Command(Action.CANCEL, "a", "a") in out[loser].commands
    assert out[loser].status.state_of("a") == State.ACTIVE
    assert [c.winner for c in out[loser].conflicts] == [winner]
    team.step()
    assert dict(r1=r1, r2=r2)[loser].executing == "b"


def test_two_robots_on_alternatives_of_an_or_settle_it_the_same_way():
    tree = build_tree(("OR", "r", [("LEAF", "a"), ("LEAF", "b")]))
    r1 = robot(tree, "r1", 0, {"a": 0.9, "b": 0.1})
    r2 = robot(tree, "r2", 1, {"a": 0.1, "b": 0.8})
    team = Team(r1, r2)
    team.step(2)
    assert (r1.executing, r2.executing) == ("a", "b")
    out = team.step()
    assert Command(Action.CANCEL, "b", "b") in out["r2"].commands and r1.executing == "a"
    team.step(2)
    assert r2.executing is None


# ----------------------------------------------------------------------------- robot-human


def see(h: Controller, obj: str, started=False, done=False, chance=0.0) -> None:
    h.on_object_status(ObjectObservation(obj, chance, started, done))


def test_the_human_model_follows_started_and_done_and_chance():
    tree = build_tree(TEA)
    h = human(tree)
    h.tick(0.0)
    see(h, "cup", chance=3.0)
    see(h, "teapot", chance=1.0)
    out = h.tick(0.05)
    assert potential(out, "cup") == 0.75 and potential(out, "teapot") == 0.25
    see(h, "cup", started=True, chance=8.0)
    assert h.tick(0.1).status.state_of("cup") == State.WORKING
    see(h, "cup", done=True)
    assert h.tick(0.15).status.state_of("cup") == State.DONE
    assert h.tick(0.2).commands == []                    # the model never selects


def test_the_human_model_does_not_work_on_a_leaf_the_task_does_not_allow_yet():
    h = human(build_tree(TEA))
    h.tick(0.0)
    see(h, "apple", started=True)
    assert h.tick(0.05).status.state_of("apple") == State.INACTIVE


def collide(obj="cup"):
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5, "apple": 0.9, "burger": 0.5})
    h = human(tree)
    team = Team(r, h)
    team.step(2)
    assert r.executing == obj
    see(h, obj, started=True, chance=5.0)
    team.step()                     # the human model goes WORKING
    out = team.step()               # the robot sees it
    return r, h, team, out


def answer(out, winner: str, words: str, *controllers: Controller) -> None:
    """Deliver the Resolution of the robot's first Issue in `out` to `controllers`."""
    issue = out["robot"].issues[0]
    for c in controllers:
        c.on_resolution(Resolution(issue.id, issue.node, winner, words))


def test_a_collision_with_the_human_raises_one_issue_and_holds_the_arm():
    r, h, team, out = collide()
    assert [(i.node, i.other_node, i.agents) for i in out["robot"].issues] == [("cup", "cup", ("robot", "human"))]
    assert Command(Action.HOLD, "cup", "cup") in out["robot"].commands
    for _ in range(10):
        assert team.step()["robot"].issues == []
    assert r.open_issue is not None and r.executing == "cup"


def test_yes_the_robot_resumes_and_the_human_model_goes_back_to_active():
    r, h, team, out = collide()
    answer(out, "robot", "yes", r, h)
    out = team.step()
    assert Command(Action.RESUME, "cup", "cup") in out["robot"].commands
    assert out["human"].status.state_of("cup") == State.ACTIVE
    for _ in range(5):
        out = team.step()
        assert out["robot"].issues == []                    # the stale Started does not ask again
    assert out["human"].status.state_of("cup") == State.ACTIVE
    see(h, "cup", started=False)                             # a new episode from where the hand is
    see(h, "teapot", started=True)
    out = team.step(2)
    assert out["human"].status.state_of("teapot") == State.WORKING and r.executing == "cup"


def test_no_the_robot_cancels_goes_active_and_takes_the_next_leaf():
    r, h, team, out = collide()
    answer(out, "human", "no", r, h)
    out = team.step()
    assert Command(Action.CANCEL, "cup", "cup") in out["robot"].commands
    assert out["robot"].status.state_of("cup") == State.ACTIVE
    assert Command(Action.START, "teapot", "teapot") in out["robot"].commands
    r.on_exec_result(ExecResult("teapot", True))
    for _ in range(int(20 / 0.05)):              # the human still works on the cup, beyond yield_hold
        out = team.step()
        assert not any(c.action == Action.START for c in out["robot"].commands)


def test_the_robot_stays_off_a_yielded_leaf_for_a_while_after_the_human_stops():
    r, h, team, out = collide()
    answer(out, "human", "no", r)
    r.on_exec_result(ExecResult("teapot", True))
    team.step(int(20 / 0.05))                                # the person works on it for 20 s
    see(h, "cup", started=False)                             # then wanders off
    stopped = team.t
    starts = []
    for _ in range(int(20 / 0.05)):
        out = team.step()
        starts += [team.t for c in out["robot"].commands if c.action == Action.START and c.leaf == "cup"]
    assert starts and starts[0] - stopped > 15.0             # yield_hold: 15 s after the person stopped


def test_a_yes_to_the_follow_up_question_gives_the_yielded_leaf_back():
    r, h, team, out = collide()
    issue = out["robot"].issues[0]
    answer(out, "human", "no", r, h)
    r.on_exec_result(ExecResult("teapot", True))
    team.step(3)
    see(h, "cup", started=False)                             # the person leaves the cup alone
    team.step(3)
    assert r.executing is None                               # yield_hold: the robot stays off
    r.on_resolution(Resolution(issue.id, "cup", "robot", "yes"))   # "Should I place the cup?" - "yes"
    starts = [c for c in team.step(2)["robot"].commands if c.action == Action.START]
    assert r.executing == "cup" or starts


def test_an_unanswered_issue_yields_to_the_human():
    r, h, team, out = collide()
    r.params.issue_timeout = 1.0
    cancels = []
    for _ in range(30):
        cancels += [c for c in team.step()["robot"].commands if c.action == Action.CANCEL]
    assert cancels == [Command(Action.CANCEL, "cup", "cup")]


def test_a_collision_on_alternatives_under_an_or_names_both():
    tree = build_tree(MENU)
    r = robot(tree, eff={"fish": 0.9, "bean": 0.1, "pea": 0.1})
    h = human(tree)
    team = Team(r, h)
    team.step(2)
    assert r.executing == "fish"
    see(h, "bean", started=True)
    team.step()
    out = team.step()
    assert out["human"].status.state_of("bean") == State.WORKING   # allowed by the order, though claimed
    issue = out["robot"].issues[0]
    assert (issue.node, issue.other_node, issue.other_object) == ("fish", "bean", "bean")
    h.on_resolution(Resolution(issue.id, "fish", "robot", "yes"))
    r.on_resolution(Resolution(issue.id, "fish", "robot", "yes"))
    out = team.step()
    assert out["human"].status.state_of("bean") != State.WORKING


def test_a_silent_human_never_releases_an_open_issue():
    r, h, team, out = collide()
    r.params.peer_timeout = 0.3
    commands = []
    for _ in range(40):                                      # 2 s of silence: the arm stays held
        commands += team.step(silent=("human",))["robot"].commands
    assert commands == [] and r.open_issue is not None and r.executing == "cup"
    answer(out, "human", "no", r)                           # only the answer settles it
    assert Command(Action.CANCEL, "cup", "cup") in team.step(silent=("human",))["robot"].commands


def test_a_silent_humans_issue_still_yields_after_the_issue_timeout():
    r, h, team, out = collide()
    r.params.peer_timeout, r.params.issue_timeout = 0.3, 1.0
    cancels = []
    for _ in range(30):
        cancels += [c for c in team.step(silent=("human",))["robot"].commands if c.action == Action.CANCEL]
    assert cancels == [Command(Action.CANCEL, "cup", "cup")]


def test_a_resolution_for_someone_elses_issue_is_ignored():
    r, h, team, out = collide()
    r.on_resolution(Resolution("other-robot-1", "cup", "human", "no"))
    assert not any(c.action == Action.CANCEL for c in team.step()["robot"].commands)
    assert r.open_issue is not None


def test_reset_forgets_progress():
    c = robot(build_tree(TEA))
    c.on_exec_result(ExecResult("cup", True))
    c.tick(0.0)
    c.reset()
    assert set(c.tick(0.05).status.states) == {State.INACTIVE}


# ----------------------------------------------------------------------------- the world, restarts


def test_an_object_resting_at_its_goal_is_done_whoever_placed_it():
    tree = build_tree(TEA)
    r, h = robot(tree), human(tree)
    for c in (r, h):
        c.tick(0.0)
        c.on_world(["cup"], ["cup"])
        out = c.tick(0.05)
        assert out.status.state_of("cup") == State.DONE          # no Started, no Done was ever seen
    h.on_world(["cup", "teapot"], ["cup", "teapot"])
    h.tick(0.1)
    assert h.tick(0.15).status.state_of("apple") == State.ACTIVE  # the food opens on the world's word


def test_a_leaf_whose_object_is_at_its_goal_is_never_started():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5})
    r.on_world(["cup"], [])                                  # there, not yet resting: not DONE either
    starts = []
    for k in range(5):
        starts += [c.leaf for c in r.tick(0.05 * k).commands if c.action == Action.START]
    assert starts == ["teapot"] and r.state("cup") == State.ACTIVE


def test_the_world_finishing_the_robots_own_leaf_cancels_nothing_it_needs():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5})
    r.tick(0.0)
    r.tick(0.05)
    assert r.executing == "cup"
    r.on_world(["cup"], ["cup"])                             # e.g. the person placed it meanwhile
    out = r.tick(0.1)
    assert Command(Action.CANCEL, "cup", "cup") in out.commands and r.state("cup") == State.DONE


def test_a_paused_robot_starts_nothing_and_goes_on_with_what_it_does():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5})
    r.tick(0.0)
    r.tick(0.05)
    r.set_paused(True)
    r.on_exec_result(ExecResult("cup", True))
    commands = []
    for k in range(10):
        commands += r.tick(0.1 + 0.05 * k).commands
    assert commands == [] and r.state("cup") == State.DONE
    r.set_paused(False)
    assert Command(Action.START, "teapot", "teapot") in r.tick(1.0).commands


def test_a_restarted_robot_adopts_what_its_arm_is_doing():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.1, "teapot": 0.9})
    r.adopt("cup")                                           # the arm carries the cup
    out = r.tick(0.0)
    assert out.commands == [Command(Action.START, "cup", "cup")] and r.executing == "cup"
    assert r.tick(0.05).status.state_of("cup") == State.WORKING
    r.on_exec_result(ExecResult("cup", True))
    assert r.tick(0.1).status.state_of("cup") == State.DONE


def test_a_restarted_robot_adopts_nothing_the_world_shows_done():
    r = robot(build_tree(TEA), eff={"cup": 0.9, "teapot": 0.5})
    r.on_world(["cup"], ["cup"])
    r.adopt("cup")
    starts = [c.leaf for k in range(3) for c in r.tick(0.05 * k).commands if c.action == Action.START]
    assert starts == ["teapot"]


def test_an_inherited_question_keeps_the_arm_held_until_its_answer():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5})
    h = human(tree)
    team = Team(r, h)
    r.adopt("cup", held=True, peer="human")                  # the old tree asked; the arm is held
    see(h, "cup", started=True, chance=5.0)
    commands, issues = [], []
    for _ in range(20):
        out = team.step()
        commands += out["robot"].commands
        issues += out["robot"].issues
    assert commands == [Command(Action.START, "cup", "cup"), Command(Action.HOLD, "cup", "cup")]
    assert issues == [] and r.open_issue is not None
    r.on_resolution(Resolution("robot-7", "teapot", "robot", "yes"))   # another leaf: not this one
    assert team.step()["robot"].commands == []
    r.on_resolution(Resolution("robot-7", "cup", "human", "no"))       # the old question's answer
    assert Command(Action.CANCEL, "cup", "cup") in team.step()["robot"].commands


def test_issue_ids_carry_the_incarnations_prefix():
    tree = build_tree(TEA)
    r = Controller(tree, "robot", AgentKind.ROBOT, 0, lambda leaf: 0.9, issue_prefix="robot-3f2a")
    r.start()
    h = human(tree)
    team = Team(r, h)
    team.step(2)
    see(h, "cup", started=True, chance=5.0)
    team.step()
    assert [i.id for i in team.step()["robot"].issues] == ["robot-3f2a-1"]


def test_a_question_answered_again_otherwise_follows_the_persons_last_word():
    r, h, team, out = collide()
    answer(out, "robot", "yes", r, h)
    team.step()
    assert r.executing == "cup"
    answer(out, "human", "no", r)                            # asked again (a restarted dialogue): "no"
    out2 = team.step()
    assert Command(Action.CANCEL, "cup", "cup") in out2["robot"].commands and r.executing != "cup"
