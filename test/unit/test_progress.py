"""GoalWatch: at the goal now, and resting there (still for `settle` s), from positions over time."""

from hypothesis import given, settings, strategies as st

from hrc_tree.progress import GoalTolerance, GoalWatch

GOALS = {"cup": (0.0, -0.35, 0.0), "apple": (0.2, 0.3, 0.0)}


def watch(**tol) -> GoalWatch:
    return GoalWatch(GOALS, GoalTolerance(**tol))


def test_an_object_still_at_its_goal_rests_there_after_settle():
    w = watch(settle=1.0)
    for k in range(11):
        w.update({"cup": (0.001, -0.351, 0.0)}, 0.1 * k)
        assert "cup" in w.at_goal
        assert ("cup" in w.resting) == (k >= 10)


def test_an_object_carried_over_its_goal_is_not_at_it():
    w = watch(settle=0.0)
    w.update({"cup": (0.0, -0.35, 0.15)}, 0.0)              # in a gripper, 15 cm up
    assert w.at_goal == set() and w.resting == set() and w.lifted == {"cup"}
    w.update({"cup": (0.1, 0.0, 0.0)}, 0.1)                 # set down elsewhere
    assert w.lifted == set() and w.positions["cup"] == (0.1, 0.0, 0.0)


def test_an_object_set_down_slowly_rests_only_once_it_stops():
    w = watch(settle=0.5)
    t = 0.0
    for k in range(20):                                       # lowered and slid 1 cm a tick: moving
        w.update({"cup": (0.0, -0.35 + 0.001 * (k % 2) * 10, 0.0)}, t)
        t += 0.1
    assert "cup" in w.at_goal and "cup" not in w.resting
    for _ in range(6):
        w.update({"cup": (0.0, -0.35, 0.0)}, t)
        t += 0.1
    assert "cup" in w.resting


def test_an_object_taken_away_from_its_goal_no_longer_rests_there():
    w = watch(settle=0.0)
    w.update({"apple": (0.2, 0.3, 0.0)}, 0.0)
    w.update({"apple": (0.2, 0.3, 0.0)}, 0.1)
    assert "apple" in w.resting
    w.update({"apple": (0.1, 0.1, 0.0)}, 0.2)
    assert w.resting == set() and w.at_goal == set()


def test_unknown_and_non_finite_positions_change_nothing():
    w = watch(settle=0.0)
    w.update({"spoon": (0.0, 0.0, 0.0), "cup": (float("nan"), 0.0, 0.0)}, 0.0)
    assert w.at_goal == set() and w.seen


@settings(max_examples=200)
@given(st.lists(st.tuples(st.floats(-0.6, 0.6), st.floats(-0.6, 0.6), st.floats(0.0, 0.3)), min_size=1, max_size=30))
def test_resting_implies_at_goal(path):
    w = watch(settle=0.2)
    for k, p in enumerate(path):
        w.update({"cup": p}, 0.1 * k)
        assert w.resting <= w.at_goal
