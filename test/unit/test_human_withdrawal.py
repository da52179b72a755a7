"""The human model when the intention tracker withdraws a Started (hrc_tree.intention: a re-aim, the
hand resting elsewhere, leaving the object without it): the semantics of issue [H].

- WORKING follows Started: a withdrawn Started (started back to false, not done) takes the human
  model off the leaf at the next tick, so it no longer keeps the robot from it;
- a re-aim (one object's Started withdrawn, another's Started in the same frame) moves WORKING;
- a question already asked stands: a robot held by an Issue stays held until the answer (or the
  issue's timeout), because the person heard it and may be answering;
- a leaf the person conceded in a dialogue that they later Start again (after a withdrawal) is a
  new collision: the robot asks again.
"""

from hrc_tree.common import Action, State
from hrc_tree.engine import Command, ExecResult
from hrc_tree.tree import build_tree

from test_engine import TEA, Team, answer, collide, human, robot, see


def test_a_withdrawn_started_takes_the_human_model_off_the_leaf_and_frees_it_for_the_robot():
    tree = build_tree(TEA)
    r = robot(tree, eff={"cup": 0.9, "teapot": 0.5})
    h = human(tree)
    see(h, "cup", started=True, chance=6.0)                   # the person goes for the cup first
    team = Team(h, r)
    team.step(3)
    assert h.state("cup") == State.WORKING and r.executing == "teapot"
    r.on_exec_result(ExecResult("teapot", True))
    for _ in range(10):                                       # the cup is the person's: the robot waits
        out = team.step()
        assert not any(c.action == Action.START for c in out["robot"].commands)
    see(h, "cup", started=False, chance=6.0)                  # the Started proved wrong
    out = team.step()
    assert out["human"].status.state_of("cup") == State.ACTIVE
    out = team.step(2)
    assert r.executing == "cup"


def test_a_re_aim_moves_working_from_one_leaf_to_the_other_in_one_tick():
    h = human(build_tree(TEA))
    see(h, "cup", started=True)
    assert h.tick(0.0).status.state_of("cup") == State.WORKING
    see(h, "cup", started=False)
    see(h, "teapot", started=True)
    status = h.tick(0.05).status
    assert (status.state_of("cup"), status.state_of("teapot")) == (State.ACTIVE, State.WORKING)


def test_a_withdrawn_started_is_not_done():
    h = human(build_tree(TEA))
    see(h, "cup", started=True)
    h.tick(0.0)
    see(h, "cup", started=False)
    for k in range(1, 5):
        assert h.tick(0.05 * k).status.state_of("cup") == State.ACTIVE


def test_a_question_already_asked_stands_when_the_person_turns_away():
    r, h, team, out = collide()
    see(h, "cup", started=False)                              # the person re-aims at the teapot
    see(h, "teapot", started=True)
    for _ in range(20):
        out_now = team.step()
        assert out_now["human"].status.state_of("teapot") == State.WORKING
        assert not [c for c in out_now["robot"].commands if c.action in (Action.RESUME, Action.CANCEL)]
    assert r.open_issue is not None and r.executing == "cup"  # held: the person may be answering
    answer(out, "robot", "yes", r, h)
    assert Command(Action.RESUME, "cup", "cup") in team.step()["robot"].commands


def test_a_conceded_leaf_started_again_after_a_withdrawal_is_a_new_collision():
    r, h, team, out = collide()
    answer(out, "robot", "yes", r, h)                         # the robot keeps the cup
    team.step(2)
    assert h.state("cup") == State.ACTIVE
    see(h, "cup", started=False)                              # withdrawn: the concession is spent
    team.step(2)
    see(h, "cup", started=True)                               # the person goes for it again
    issues = []
    for _ in range(4):
        issues += team.step()["robot"].issues
    assert [i.node for i in issues] == ["cup"] and issues[0].id != out["robot"].issues[0].id


def test_done_after_a_withdrawal_and_a_new_started_is_done():
    h = human(build_tree(TEA))
    see(h, "cup", started=True)
    h.tick(0.0)
    see(h, "cup", started=False)
    h.tick(0.05)
    see(h, "cup", started=True)
    h.tick(0.1)
    see(h, "cup", done=True)
    assert h.tick(0.15).status.state_of("cup") == State.DONE
