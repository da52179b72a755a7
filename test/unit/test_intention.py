"""The intention tracker: SimScore, Chance, Started, Done, episodes, the three rules, and its config file."""

import math
from dataclasses import replace

import numpy as np
import pytest

from conftest import config_path
from hrc_tree.intention import (BayesRule, IntentionConfig, IntentionTracker, ReachRule,
                                load_intention_config, min_jerk, paper_scores)
from hrc_tree.reach import HandPath
from hrc_tree.task_file import load_tree

# The paper's rule with no home zone and no minimum displacement: every hand frame after the
from hrc_tree.tree import TreeError

# The paper's rule with no home zone and no minimum displacement: every hand frame after the
# first is scored, and H0 is the first hand position.
PLAIN = IntentionConfig(rule="paper", home_centre=None, home_radius=0.0, min_displacement=0.0,
                        margin=100.0, margin_s=None)


def tracker(objects, **changes):
    return IntentionTracker(objects, replace(PLAIN, **changes))


def chances(views):
    return {v.object: v.chance for v in views}


def run(track, hands, t0=0.0, dt=1 / 30):
    views = None
    for k, hand in enumerate(hands):
        views = track.update_hand(hand, t0 + k * dt)
    return views


# --------------------------------------------------------------------------- SimScore


def test_simscore_is_the_cosine_of_the_angle_seen_from_the_object():
    h0 = np.zeros(3)
    objects = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.5, 0.5, 0.0]])
    hands = [np.array([0.5, 0.0, 0.0]), np.array([0.5, 0.5, 0.0]), np.array([1.5, 0.0, 0.0]),
             np.array([0.5, 0.5, 0.0])]
    scores = [paper_scores(h0, hand, objects)[i] for i, hand in enumerate(hands)]
    assert scores[0] == pytest.approx(1.0)                     # straight at it
    assert scores[1] == pytest.approx(math.cos(math.radians(45)))
    assert scores[2] == pytest.approx(-1.0)                    # went past it
    assert scores[3] == 1.0                                    # the hand is at the object


def test_views_publish_the_simscore_of_each_object():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    views = run(track, [(0, 0, 0), (0.5, 0.5, 0)])
    sims = {v.object: v.sim_score for v in views}
    assert sims["a"] == pytest.approx(math.cos(math.radians(45)))
    assert sims["b"] == pytest.approx(math.cos(math.radians(45)))


# --------------------------------------------------------------------------- Chance


def test_chance_goes_to_the_highest_simscore_only():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    assert chances(run(track, [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0)])) == {"a": 2, "b": 0}


def test_a_tie_gives_every_tied_object_one():
    track = tracker({"a": ((1, 1, 0), (9, 9, 9)), "b": ((1, -1, 0), (9, 9, 9)), "c": ((0, -0.3, 0), (9, 9, 9))})
    assert chances(run(track, [(0, 0, 0), (0.1, 0, 0)])) == {"a": 1, "b": 1, "c": 0}


def test_on_a_tie_the_previous_highest_gets_two():
    track = tracker({"a": ((1, 1, 0), (9, 9, 9)), "b": ((1, -1, 0), (9, 9, 9))})
    # first a frame towards a (a alone is highest), then one exactly between a and b
    assert chances(run(track, [(0, 0, 0), (0.1, 0.05, 0), (0.2, 0, 0)])) == {"a": 1 + 2, "b": 1}


def test_the_tie_tolerance_makes_near_equal_scores_a_tie():
    objects = {"a": ((1, 0, 0), (9, 9, 9)), "b": ((1, 0.01, 0), (9, 9, 9))}
    hands = [(0, 0, 0), (0.1, 0, 0)]
    assert chances(run(tracker(objects), hands)) == {"a": 1, "b": 0}
    assert chances(run(tracker(objects, tie_tolerance=0.01), hands)) == {"a": 1, "b": 1}


def test_frames_without_a_hand_change_nothing():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    before = run(track, [(0, 0, 0), (0.1, 0, 0)])
    assert track.update_hand(None, 1.0) == before
    assert chances(track.update_hand((0.2, 0, 0), 1.1)) == {"a": 2, "b": 0}


# --------------------------------------------------------------------------- Started


def test_started_comes_when_the_leader_is_ahead_by_the_margin():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, margin=3)
    views = run(track, [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0)])
    assert not any(v.started for v in views) and track.started is None
    views = track.update_hand((0.3, 0, 0), 0.2)
    assert [v.object for v in views if v.started] == ["a"] and track.started == "a"


def test_the_margin_counts_against_the_runner_up():
    track = tracker({"a": ((1, 1, 0), (9, 9, 9)), "b": ((1, -1, 0), (9, 9, 9))}, margin=2)
    run(track, [(0, 0, 0)] + [(0.1 * k, 0, 0) for k in range(1, 6)])   # a tie all along
    assert track.started is None


def test_the_margin_in_seconds_uses_the_frame_rate():
    assert IntentionConfig(margin=4, margin_s=0.1, frame_rate=30).margin_frames() == pytest.approx(3.0)
    assert IntentionConfig(margin=4, margin_s=None).margin_frames() == 4
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, margin_s=0.2, frame_rate=10)
    run(track, [(0, 0, 0), (0.1, 0, 0)])
    assert track.started is None
    track.update_hand((0.2, 0, 0), 0.2)
    assert track.started == "a"


def test_only_one_object_is_started_per_episode():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, margin=2)
    run(track, [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0)])
    assert track.started == "a"
    views = run(track, [(0.1, 0.3, 0), (0.0, 0.6, 0), (0.0, 0.8, 0)], t0=1.0)   # now towards b
    assert [v.object for v in views if v.started] == ["a"]
    assert chances(views) == {"a": 2, "b": 0}                             # scoring stopped


# --------------------------------------------------------------------------- home zone, displacement


HOME = dict(home_centre=(0.5, 0.0, 0.1), home_radius=0.05)


def test_the_episode_starts_where_the_hand_leaves_the_home_zone():
    track = tracker({"a": ((0, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, **HOME)
    views = run(track, [(0.5, 0, 0.1), (0.49, 0, 0.1), (0.47, 0.01, 0.1)])
    assert track.h0 is None and chances(views) == {"a": 0, "b": 0}
    track.update_hand((0.44, 0.0, 0.1), 1.0)                  # 6 cm from the centre: out
    assert track.h0 == pytest.approx((0.44, 0.0, 0.1))
    assert chances(track.update_hand((0.40, 0.0, 0.1), 1.1)) == {"a": 1, "b": 0}


def test_no_episode_until_the_hand_has_been_home():
    track = tracker({"a": ((0, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, **HOME)
    views = run(track, [(0.3, 0, 0.1), (0.2, 0, 0.1), (0.1, 0, 0.1)])
    assert track.h0 is None and chances(views) == {"a": 0, "b": 0}


def test_back_home_before_started_abandons_the_episode():
    track = tracker({"a": ((0, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, **HOME)
    run(track, [(0.5, 0, 0.1), (0.4, 0, 0.1), (0.3, 0, 0.1)])
    assert chances(track.status()) == {"a": 1, "b": 0}
    views = track.update_hand((0.5, 0.0, 0.1), 1.0)
    assert chances(views) == {"a": 0, "b": 0} and track.h0 is None


def test_frames_closer_than_the_minimum_displacement_are_not_scored():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, min_displacement=0.05)
    assert chances(run(track, [(0, 0, 0), (0.02, 0, 0), (0.04, 0.01, 0)])) == {"a": 0, "b": 0}
    assert chances(track.update_hand((0.06, 0, 0), 1.0)) == {"a": 1, "b": 0}


# --------------------------------------------------------------------------- episodes, Done, objects


def test_a_new_episode_drops_the_started_object_and_restarts_from_the_hand():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((1, 0.5, 0), (9, 9, 9))}, margin=2)
    run(track, [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0)])
    assert track.started == "a"
    track.new_episode(1.0)
    assert track.started is None and track.h0 == pytest.approx((0.2, 0, 0))
    assert chances(track.status()) == {"a": 0, "b": 0}
    views = run(track, [(0.3, 0, 0), (0.4, 0, 0)], t0=1.1)   # still towards a: a is not a candidate
    assert chances(views) == {"a": 0, "b": 2}
    assert track.started == "b"


def test_a_new_episode_before_any_hand_starts_at_the_next_hand():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    track.new_episode(0.0)
    track.update_hand((0.2, 0.0, 0.0), 0.1)
    assert track.h0 == pytest.approx((0.2, 0.0, 0.0))


def test_reset_forgets_everything():
    objects = {"a": ((1, 0, 0), (0, 0, 5)), "b": ((0, 1, 0), (9, 9, 9))}
    track = tracker(objects, margin=2)
    run(track, [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0)])
    track.update_objects({"a": (0, 0, 5)}, 1.0)
    assert track.status()[0].done
    track.reset()
    assert track.status() == IntentionTracker(objects, track.config).status()
    assert track.h0 is None and track.started is None


def test_done_only_for_the_object_this_person_started():
    track = tracker({"a": ((1, 0, 0), (1, 1, 0)), "b": ((0, 1, 0), (2, 2, 0)), "c": ((0, 2, 0), (3, 3, 0))},
                    margin=2)
    track.update_objects({"b": (2, 2, 0)}, 0.0)               # placed before anyone started anything
    assert not any(v.done for v in track.status())
    run(track, [(0, 0, 0), (0.1, 0, 0), (0.2, 0, 0)])
    assert track.started == "a"
    track.update_objects({"c": (3.01, 3.0, 0.0)}, 1.0)        # someone else placed c
    assert [v.done for v in track.status()] == [False, False, False]
    track.update_objects({"a": (0.7, 0.5, 0.1)}, 1.5)         # on the way
    assert [v.done for v in track.status()] == [False, False, False]
    track.update_objects({"a": (1.0, 0.98, 0.0)}, 2.0)        # within goal_tolerance
    views = track.status()
    assert [v.done for v in views] == [True, False, False] and not views[0].started


def test_after_done_the_next_episode_waits_for_the_home_zone():
    track = tracker({"a": ((0, 0, 0.1), (0, -1, 0.1)), "b": ((0, 1, 0.1), (9, 9, 9))}, margin=2, **HOME)
    run(track, [(0.5, 0, 0.1), (0.4, 0, 0.1), (0.3, 0, 0.1), (0.2, 0, 0.1)])
    assert track.started == "a"
    track.update_objects({"a": (0, -1, 0.1)}, 1.0)
    views = run(track, [(0.1, 0.3, 0.1), (0.1, 0.5, 0.1)], t0=1.1)
    assert track.h0 is None and chances(views)["b"] == 0
    run(track, [(0.5, 0, 0.1), (0.4, 0.1, 0.1), (0.3, 0.3, 0.1)], t0=2.0)
    assert chances(track.status()) == {"a": 0, "b": 1}        # a is Done: not a candidate


def test_an_object_resting_at_its_goal_is_not_a_candidate():
    track = tracker({"a": ((1, 0, 0), (1, 0, 0)), "b": ((1, 0.5, 0), (9, 9, 9))})
    assert chances(run(track, [(0, 0, 0), (0.1, 0, 0)])) == {"a": 0, "b": 1}


def test_object_positions_follow_the_pose_topic():
    track = tracker({"a": ((0, 1, 0), (9, 9, 9)), "b": ((0, -1, 0), (9, 9, 9))})
    run(track, [(0, 0, 0), (0.1, 0, 0)])
    assert chances(track.status()) == {"a": 1, "b": 1}
    track.update_objects({"a": (1.0, 0.0, 0.0), "stranger": (5, 5, 5)}, 0.1)   # a moved onto the way
    assert chances(track.update_hand((0.2, 0, 0), 0.2)) == {"a": 2, "b": 1}


def test_bad_inputs_raise_value_errors():
    with pytest.raises(ValueError, match="hand position"):
        tracker({"a": ((1, 0, 0), (9, 9, 9))}).update_hand((0, float("nan"), 0), 0.0)
    with pytest.raises(ValueError, match="position of a"):
        tracker({"a": ((1, 0, 0), (9, 9, 9))}).update_objects({"a": (1, 2)}, 0.0)
    with pytest.raises(ValueError, match="rule"):
        IntentionConfig(rule="guess")
    with pytest.raises(ValueError, match="at least one object"):
        IntentionTracker({})


# --------------------------------------------------------------------------- the reach rule


def straight_reach(rest, end, duration=1.2, rate=30.0, rest_s=0.5):
    """Noise-free minimum-jerk hand positions from `rest` to `end`: (times, positions)."""
    t = np.arange(-rest_s, duration + 0.3, 1.0 / rate)
    s = min_jerk(t / duration)[:, None]
    return t, np.asarray(rest) + s * (np.asarray(end) - np.asarray(rest))


def first_started(config, objects, times, hands):
    track = IntentionTracker(objects, config)
    for t, hand in zip(times, hands):
        track.update_hand(hand, float(t))
        if track.started:
            return track.started, float(t)
    return None, None


IN_LINE = {"near": ((0.2, 0.0, 0.0), (9, 9, 9)), "far": ((-0.2, 0.0, 0.0), (9, 9, 9)),
           "aside": ((0.0, 0.4, 0.0), (9, 9, 9))}
REACH = IntentionConfig(rule="reach", home_centre=(0.6, 0.0, 0.1), home_radius=0.04)


def test_the_reach_rule_takes_the_near_object_the_paper_takes_the_one_behind_it():
    times, hands = straight_reach((0.6, 0.0, 0.1), (0.2, 0.0, 0.03))
    assert first_started(REACH, IN_LINE, times, hands)[0] == "near"
    assert first_started(replace(REACH, rule="paper"), IN_LINE, times, hands)[0] == "far"


def test_the_reach_rule_takes_the_far_object_once_the_hand_passes_the_near_one_at_speed():
    times, hands = straight_reach((0.6, 0.0, 0.1), (-0.2, 0.0, 0.03))
    started, t = first_started(REACH, IN_LINE, times, hands)
    assert started == "far" and t < 1.2 * 0.7


def test_the_reach_rule_measures_from_where_the_hand_rested():
    rest = np.array([0.6, 0.0, 0.1])
    track = [(t, rest + (0.001 * k, 0.0, 0.0)) for k, t in enumerate(np.arange(0.0, 0.5, 1 / 30))]
    track.append((0.5, np.array([0.56, 0.0, 0.1])))          # H0, where the hand left the home zone
    assert ReachRule(REACH, track).origin == pytest.approx(rest[:2] + (0.004, 0.0), abs=0.002)
    assert ReachRule(REACH, track[-1:]).origin == pytest.approx((0.56, 0.0))


def test_the_tracker_gives_the_reach_rule_the_frames_seen_at_home():
    times, hands = straight_reach((0.6, 0.0, 0.1), (0.2, 0.0, 0.03))
    track = IntentionTracker(IN_LINE, REACH)
    for t, hand in zip(times, hands):
        track.update_hand(hand, float(t))
        if track.h0 is not None:
            break
    assert np.linalg.norm(np.subtract(track.h0, (0.6, 0.0, 0.1))) > 0.04      # left the zone
    assert track._rule.origin == pytest.approx((0.6, 0.0), abs=1e-4)         # but measures from rest


def test_the_reach_length_is_bounded_below_early_and_closes_in_as_the_hand_slows():
    times, hands = straight_reach((0.6, 0.0, 0.1), (0.2, 0.0, 0.1))   # 0.4 m on the table plane
    track = [(float(t), h) for t, h in zip(times, hands)]
    start = next(k for k, (t, _) in enumerate(track) if t >= 0.36)   # about a third of the reach
    rule = ReachRule(REACH, track[:start + 1])
    low, high = rule.reach_bounds()
    assert low < 0.4 < high and high > 0.8                          # still wide: D and T trade off
    for t, h in track[start + 1:]:
        rule.update(h, t)
    low, high = rule.reach_bounds()
    assert 0.38 < low <= high < 0.42                               # to within the grid's step


BAYES = replace(REACH, rule="bayes")


def test_the_bayes_rule_takes_the_near_object_and_the_one_behind_it_by_the_reach_s_timing():
    near_t, near = straight_reach((0.6, 0.0, 0.1), (0.23, 0.0, 0.03))     # stops 3 cm short of "near"
    assert first_started(BAYES, IN_LINE, near_t, near)[0] == "near"
    far_t, far = straight_reach((0.6, 0.0, 0.1), (-0.17, 0.0, 0.03))
    started, t = first_started(BAYES, IN_LINE, far_t, far)
    assert started == "far" and t < 1.2 * 0.5                             # by half of the reach


def test_the_bayes_rule_follows_a_curved_reach():
    path = HandPath(np.array([0.6, 0.0, 0.1]), np.array([0.03, 0.37, 0.05]), 1.2, lift=0.1, curve=-0.04)
    times = np.arange(-0.5, 1.5, 1 / 30)
    hands = path.at(np.maximum(times, 0.0))
    started, t = first_started(BAYES, IN_LINE, times, hands)
    assert started == "aside" and t < 1.2 * 0.5


def test_the_bayes_posterior_sums_to_one_and_ranks_by_its_log():
    times, hands = straight_reach((0.6, 0.0, 0.1), (0.23, 0.0, 0.03))
    track = [(float(t), h) for t, h in zip(times, hands) if t <= 0.4]
    rule = BayesRule(BAYES, track)
    objects = np.array([spec[0] for spec in IN_LINE.values()])
    posterior, rank = rule.score(track[-1][1], objects)
    assert posterior.sum() == pytest.approx(1.0) and np.allclose(np.log(posterior), rank)
    assert int(np.argmax(posterior)) == 0 and rule.tolerance == pytest.approx(math.log(20))


def test_a_faster_camera_weighs_each_frame_less_in_the_bayes_rule():
    sums = {}
    for rate in (15.0, 30.0):
        for noise_time in (1 / 15, 1e-6):
            times, hands = straight_reach((0.6, 0.0, 0.1), (0.23, 0.0, 0.03), rate=rate)
            track = [(float(t), h) for t, h in zip(times, hands) if t <= 0.2]
            rule = BayesRule(replace(BAYES, bayes_noise_time=noise_time), track)
            for t, h in zip(times, hands):
                if 0.2 < t <= 0.6:
                    rule.update(h, float(t))
            sums[rate, noise_time] = float(rule._ss.max())          # Σ s², largest over the hypotheses
    assert sums[30.0, 1 / 15] == pytest.approx(sums[15.0, 1 / 15], rel=0.1)     # the same evidence
    assert sums[30.0, 1e-6] == pytest.approx(2 * sums[15.0, 1e-6], rel=0.1)     # unweighted: twice


# --------------------------------------------------------------------------- config file


def test_the_shipped_config_loads_and_fits_the_tea_table():
    config = load_intention_config(config_path("intention.yaml"))
    assert config.rule == "bayes" and config.margin_frames() == pytest.approx(0.06 * 30)
    assert config == IntentionConfig()                         # the file and the defaults agree
    assert config.home_centre == (0.55, 0.0, 0.15) and config.goal_tolerance == 0.03
    assert config.reach_duration == (0.5, 3.0)
    tree = load_tree(config_path("tea_table.yaml"))
    track = IntentionTracker(tree.objects, config)
    assert track.names == ["cup", "teapot", "apple", "burger"]


@pytest.mark.parametrize("body, where", [
    ("intention: {margin: 4, colour: red}\n", "intention/colour: unknown key"),
    ("intention: {margin: fast}\n", "intention/margin: expected a finite number"),
    ("intention: {margin: 0}\n", "intention/margin: expected a finite number in (0"),
    ("intention: {home_centre: [1, 2]}\n", "intention/home_centre: expected a list of 3"),
    ("intention: {rule: guess}\n", "intention/rule: expected one of paper, reach"),
    ("intention: {reach_duration: [2.0, 1.0]}\n", "intention: reach_duration"),
    ("intentions: {}\n", "unknown section(s) intentions"),
    ("intention: [1, 2]\n", "intention: expected a mapping"),
])
def test_config_mistakes_name_the_file_and_the_key(tmp_path, body, where):
    path = tmp_path / "bad.yaml"
    path.write_text(body)
    with pytest.raises(TreeError) as err:
        load_intention_config(str(path))
    assert str(err.value).startswith(str(path)) and where in str(err.value)


def test_missing_keys_keep_their_defaults(tmp_path):
    path = tmp_path / "some.yaml"
    path.write_text("intention: {margin: 7, margin_s: null, rule: paper}\nhand: {min_area: 50}\n")
    config = load_intention_config(str(path))
    assert config.margin_frames() == 7 and config.rule == "paper"
    assert config.goal_tolerance == IntentionConfig().goal_tolerance
