"""The intention tracker: SimScore, Chance, Started (and its withdrawal), Done, episodes without a home
zone, the three rules, learning the person, and the config file."""

import math
import warnings
from dataclasses import replace

import numpy as np
import pytest

from conftest import config_path
from hrc_tree.geometry import min_jerk
from hrc_tree.intention import (BayesRule, Episode, IntentionConfig, IntentionTracker, ReachRule,
                                _posterior_among, load_intention_config, paper_scores, velocity_profiles)
from hrc_tree.person import PersonModel
from hrc_tree.reach import HandPath
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError

DT = 1 / 30
# The paper's rule; a movement starts 1 cm from where the hand rested; every frame after that is
# scored; Started only when a test lowers the margin.
PLAIN = IntentionConfig(rule="paper", onset_distance=0.01, still_radius=0.004, min_displacement=0.0,
                        margin=100.0, margin_s=None)
REST = 12                  # frames at rest before a movement (0.4 s: the hand is still)


def tracker(objects, **changes):
    return IntentionTracker(objects, replace(PLAIN, **changes))


def chances(views):
    return {v.object: v.chance for v in views}


def run(track, hands, t0=0.0, dt=DT):
    views = None
    for k, hand in enumerate(hands):
        views = track.update_hand(hand, t0 + k * dt)
    return views


def moving(rest, hands):
    """REST frames at `rest`, then one frame just off it (a movement is seen on its second frame
    away), then `hands`: the first of them is the first scored frame."""
    rest = np.asarray(rest, dtype=float)
    first = np.asarray(hands[0], dtype=float)
    step = rest + 0.5 * (first - rest)
    return [tuple(rest)] * REST + [tuple(step)] + [tuple(h) for h in hands]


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


def test_views_publish_the_simscore_of_each_object_from_where_the_hand_rested():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    views = run(track, moving((0, 0, 0), [(0.5, 0.5, 0)]))
    sims = {v.object: v.sim_score for v in views}
    assert track.h0 == pytest.approx((0, 0, 0))
    assert sims["a"] == pytest.approx(math.cos(math.radians(45)))
    assert sims["b"] == pytest.approx(math.cos(math.radians(45)))


# --------------------------------------------------------------------------- Chance


def test_chance_goes_to_the_highest_simscore_only():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    assert chances(run(track, moving((0, 0, 0), [(0.1, 0, 0), (0.2, 0, 0)]))) == {"a": 2, "b": 0}


def test_a_tie_gives_every_tied_object_one():
    track = tracker({"a": ((1, 1, 0), (9, 9, 9)), "b": ((1, -1, 0), (9, 9, 9)), "c": ((0, -0.3, 0), (9, 9, 9))})
    assert chances(run(track, moving((0, 0, 0), [(0.1, 0, 0)]))) == {"a": 1, "b": 1, "c": 0}


def test_on_a_tie_the_previous_highest_gets_two():
    track = tracker({"a": ((1, 1, 0), (9, 9, 9)), "b": ((1, -1, 0), (9, 9, 9))})
    # first a frame towards a (a alone is highest), then one exactly between a and b
    assert chances(run(track, moving((0, 0, 0), [(0.1, 0.05, 0), (0.2, 0, 0)]))) == {"a": 1 + 2, "b": 1}


def test_the_tie_tolerance_makes_near_equal_scores_a_tie():
    objects = {"a": ((1, 0, 0), (9, 9, 9)), "b": ((1, 0.01, 0), (9, 9, 9))}
    hands = moving((0, 0, 0), [(0.1, 0, 0)])
    assert chances(run(tracker(objects), hands)) == {"a": 1, "b": 0}
    assert chances(run(tracker(objects, tie_tolerance=0.01), hands)) == {"a": 1, "b": 1}


def test_frames_without_a_hand_change_nothing():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    before = run(track, moving((0, 0, 0), [(0.1, 0, 0)]))
    assert track.update_hand(None, 1.0) == before
    assert chances(track.update_hand((0.2, 0, 0), 1.1)) == {"a": 2, "b": 0}


# --------------------------------------------------------------------------- Started


def test_started_comes_when_the_leader_is_ahead_by_the_margin():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, margin=3)
    views = run(track, moving((0, 0, 0), [(0.1, 0, 0), (0.2, 0, 0)]))
    assert not any(v.started for v in views) and track.started is None
    views = track.update_hand((0.3, 0, 0), 1.0)
    assert [v.object for v in views if v.started] == ["a"] and track.started == "a"


def test_the_margin_counts_against_the_runner_up():
    track = tracker({"a": ((1, 1, 0), (9, 9, 9)), "b": ((1, -1, 0), (9, 9, 9))}, margin=2)
    run(track, moving((0, 0, 0), [(0.1 * k, 0, 0) for k in range(1, 6)]))   # a tie all along
    assert track.started is None


def test_the_margin_in_seconds_uses_the_frame_rate():
    assert IntentionConfig(margin=4, margin_s=0.1, frame_rate=30).margin_frames() == pytest.approx(3.0)
    assert IntentionConfig(margin=4, margin_s=None).margin_frames() == 4
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, margin_s=0.2, frame_rate=10)
    run(track, moving((0, 0, 0), [(0.1, 0, 0)]))
    assert track.started is None
    track.update_hand((0.2, 0, 0), 1.0)
    assert track.started == "a"


def test_one_object_at_most_is_started():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, margin=2)
    views = run(track, moving((0, 0, 0), [(0.1, 0, 0), (0.2, 0, 0), (0.1, 0.3, 0), (0.0, 0.6, 0)]))
    assert [v.object for v in views if v.started] == ["a"]


# --------------------------------------------------------------------------- no home zone


def test_a_movement_starts_wherever_the_hand_rested():
    track = tracker({"a": ((0, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))})
    run(track, moving((0.5, 0.2, 0.1), [(0.45, 0.2, 0.1), (0.4, 0.2, 0.1)]))
    assert track.h0 == pytest.approx((0.5, 0.2, 0.1), abs=1e-6)
    # the hand comes to rest somewhere else, and moves again from there
    run(track, [(0.3, -0.1, 0.1)] * 40 + [(0.28, -0.1, 0.1), (0.25, -0.1, 0.1)], t0=1.0)
    assert track.h0 == pytest.approx((0.3, -0.1, 0.1), abs=1e-6)


def test_a_hand_at_rest_starts_nothing_however_long():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9))})
    views = run(track, [(0.5, 0.0, 0.1)] * 100)
    assert track.h0 is None and chances(views) == {"a": 0}


def test_a_home_zone_if_given_keeps_movements_inside_it_from_counting():
    objects = {"a": ((0, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}
    track = tracker(objects, home_centre=(0.5, 0.0, 0.1), home_radius=0.05)
    run(track, moving((0.5, 0, 0.1), [(0.48, 0, 0.1), (0.47, 0.01, 0.1)]))
    assert track.h0 is None                                   # still inside the zone
    run(track, [(0.44, 0.0, 0.1), (0.40, 0.0, 0.1)], t0=1.0)
    assert track.h0 is not None                               # left it


def test_frames_closer_than_the_minimum_displacement_are_not_scored():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9)), "b": ((0, 1, 0), (9, 9, 9))}, min_displacement=0.05)
    assert chances(run(track, moving((0, 0, 0), [(0.02, 0, 0), (0.04, 0.01, 0)]))) == {"a": 0, "b": 0}
    assert chances(track.update_hand((0.06, 0, 0), 1.0)) == {"a": 1, "b": 0}


def test_fidgeting_at_rest_names_no_object():
    """Rule bayes: a hand that fidgets (slow drift and quick 1-3 cm excursions) where it rests."""
    objects = load_tree(config_path("tea_table.yaml")).objects
    track = IntentionTracker(objects, IntentionConfig())
    rng = np.random.default_rng(3)
    rest = np.array([0.5, 0.1, 0.12])
    for k in range(300):                                      # 10 s
        t = k * DT
        fidget = 0.03 * np.sin(2 * math.pi * 0.7 * t) * np.array([1.0, 0.6, 0.2])
        track.update_hand(rest + fidget + rng.normal(0.0, 0.008, 3), t)
        assert track.started is None, "Started %s while fidgeting (t = %.2f)" % (track.started, t)


def test_the_noise_is_measured_at_rest():
    track = IntentionTracker({"a": ((0, 0, 0), (9, 9, 9))}, IntentionConfig())
    rng = np.random.default_rng(1)
    for k in range(120):
        track.update_hand(np.array([0.5, 0.0, 0.1]) + rng.normal(0.0, 0.006, 3), k * DT)
    assert track.noise == pytest.approx(0.006, rel=0.25)


# --------------------------------------------------------------------------- Done, objects


def test_done_only_for_the_object_this_person_started():
    track = tracker({"a": ((1, 0, 0), (1, 1, 0)), "b": ((0, 1, 0), (2, 2, 0)), "c": ((0, 2, 0), (3, 3, 0))},
                    margin=2)
    track.update_objects({"b": (2, 2, 0)}, 0.0)               # placed before anyone started anything
    assert not any(v.done for v in track.status())
    run(track, moving((0, 0, 0), [(0.1, 0, 0), (0.2, 0, 0)]))
    assert track.started == "a"
    track.update_objects({"c": (3.01, 3.0, 0.0)}, 1.0)        # someone else placed c
    assert [v.done for v in track.status()] == [False, False, False]
    track.update_objects({"a": (1.0, 0.98, 0.0)}, 2.0)        # within goal_tolerance
    views = track.status()
    assert [v.done for v in views] == [True, False, False] and not views[0].started


def test_an_object_resting_at_its_goal_is_not_a_candidate():
    track = tracker({"a": ((1, 0, 0), (1, 0, 0)), "b": ((1, 0.5, 0), (9, 9, 9))})
    assert chances(run(track, moving((0, 0, 0), [(0.1, 0, 0)]))) == {"a": 0, "b": 1}


def test_object_positions_follow_the_pose_topic():
    track = tracker({"a": ((0, 1, 0), (9, 9, 9)), "b": ((0, -1, 0), (9, 9, 9))})
    run(track, moving((0, 0, 0), [(0.1, 0, 0)]))
    assert chances(track.status()) == {"a": 1, "b": 1}
    track.update_objects({"a": (1.0, 0.0, 0.0), "stranger": (5, 5, 5)}, 1.0)   # a moved onto the way
    assert chances(track.update_hand((0.2, 0, 0), 1.1)) == {"a": 2, "b": 1}


def test_reset_forgets_the_task_but_not_the_person():
    objects = {"a": ((1, 0, 0), (0, 0, 5)), "b": ((0, 1, 0), (9, 9, 9))}
    person = PersonModel()
    track = IntentionTracker(objects, replace(PLAIN, margin=2), person)
    run(track, moving((0, 0, 0), [(0.1, 0, 0), (0.2, 0, 0)]))
    track.update_objects({"a": (0, 0, 5)}, 1.0)
    assert track.status()[0].done
    track.reset()
    assert track.status() == IntentionTracker(objects, track.config).status()
    assert track.h0 is None and track.started is None and track.person is person


def test_bad_inputs_raise_value_errors():
    with pytest.raises(ValueError, match="hand position"):
        tracker({"a": ((1, 0, 0), (9, 9, 9))}).update_hand((0, float("nan"), 0), 0.0)
    with pytest.raises(ValueError, match="position of a"):
        tracker({"a": ((1, 0, 0), (9, 9, 9))}).update_objects({"a": (1, 2)}, 0.0)
    with pytest.raises(ValueError, match="rule"):
        IntentionConfig(rule="guess")
    with pytest.raises(ValueError, match="bayes_profiles"):
        IntentionConfig(bayes_profiles=())
    with pytest.raises(ValueError, match="at least one object"):
        IntentionTracker({})


# --------------------------------------------------------------------------- reaches of a person

TEA = load_tree(config_path("tea_table.yaml")).objects
CUP, TEAPOT, APPLE = (np.array(TEA[n].start) for n in ("cup", "teapot", "apple"))


def reach_track(rest, end, duration=1.2, rest_s=0.6, after_s=0.6, rate=30.0, curve=0.0, lift=0.08):
    """Noise-free hand positions of a rest, a minimum-jerk reach with a lift arc (and a curve), and a
    rest at its end: (times, positions), the reach's onset at t = 0."""
    path = HandPath(np.asarray(rest, dtype=float), np.asarray(end, dtype=float), duration, lift, curve)
    t = np.arange(-rest_s, duration + after_s, 1.0 / rate)
    return t, path.at(np.maximum(t, 0.0))


def feed(track, times, hands, stop=None):
    """Feed frames; the first Started (object, t) and the tracker's Started at the end."""
    first = (None, None)
    for t, hand in zip(times, hands):
        track.update_hand(hand, float(t))
        if track.started and first[0] is None:
            first = (track.started, float(t))
        if stop is not None and t >= stop:
            break
    return first


REST_AT = np.array([0.55, 0.0, 0.12])


def test_the_bayes_rule_names_the_teapot_and_not_the_cup_behind_it():
    times, hands = reach_track(REST_AT, TEAPOT + (0.04, 0.0, 0.05))     # stops 4 cm short of the teapot
    started, at = feed(IntentionTracker(TEA, IntentionConfig()), times, hands)
    assert started == "teapot" and at < 1.2


def test_the_bayes_rule_names_the_cup_behind_the_teapot_by_the_reach_s_timing():
    times, hands = reach_track(REST_AT, CUP + (0.04, 0.0, 0.05))
    started, at = feed(IntentionTracker(TEA, IntentionConfig()), times, hands)
    assert started == "cup" and at < 1.2 * 0.85


def test_the_bayes_rule_follows_a_curved_reach():
    times, hands = reach_track(REST_AT, APPLE + (0.04, -0.02, 0.05), curve=-0.07)
    assert feed(IntentionTracker(TEA, IntentionConfig()), times, hands)[0] == "apple"


def test_the_bayes_posterior_with_no_object_sums_to_one_and_ranks_by_its_log():
    times, hands = reach_track(REST_AT, TEAPOT + (0.04, 0.0, 0.05))
    track = [(float(t), h) for t, h in zip(times, hands) if t <= 0.5]
    priors = PersonModel().priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    episode = Episode(track[:-1], REST_AT, 0.1, 0.005, priors)
    rule = BayesRule(IntentionConfig(), episode)
    rule.update(track[-1][1], track[-1][0])
    objects = np.array([TEA[n].start for n in TEA])
    posterior, rank, null = rule.score(track[-1][1], objects)
    assert posterior.sum() + math.exp(null) == pytest.approx(1.0) and np.allclose(np.log(posterior), rank)
    assert list(TEA)[int(np.argmax(posterior))] == "teapot" and rule.tolerance == pytest.approx(math.log(20))


def test_where_the_hand_stops_names_the_object_there_and_nothing_between_two_or_far_from_all():
    priors = PersonModel().priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    rule = BayesRule(IntentionConfig(), Episode([], REST_AT, 0.0, 0.005, priors))
    objects = np.array([TEA[n].start for n in TEA])
    every = np.ones(len(objects), dtype=bool)
    at_teapot = rule.stop_posterior(TEAPOT + (0.04, 0.0, 0.05), objects, every)
    assert list(TEA)[int(np.argmax(at_teapot))] == "teapot" and at_teapot.max() > 0.95
    between = rule.stop_posterior(np.array([0.1, 0.2, 0.05]), np.array([[0.05, 0.16, 0.0], [0.05, 0.24, 0.0]]),
                                  np.ones(2, dtype=bool))
    assert between.max() < 0.9                                 # two objects 8 cm apart: not sure
    nowhere = rule.stop_posterior(np.array([0.4, -0.45, 0.1]), objects, every)
    assert nowhere.sum() < 0.5                                 # far from all: no object
    assert rule.stop_posterior(TEAPOT + (0.04, 0.0, 0.05), objects, ~(np.arange(4) == 1))[1] == 0.0


def test_a_movement_away_from_every_object_is_no_object():
    """A return: from beside the teapot back to the person's side of the table."""
    times, hands = reach_track(TEAPOT + (0.04, 0.0, 0.05), (0.6, 0.15, 0.12), duration=1.0)
    track = IntentionTracker(TEA, IntentionConfig())
    assert feed(track, times, hands)[0] is None


def test_a_faster_camera_weighs_each_frame_less_in_the_bayes_rule():
    sums = {}
    priors = PersonModel().priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    for rate in (15.0, 30.0):
        for noise_time in (1 / 15, 1e-6):
            times, hands = reach_track(REST_AT, TEAPOT, rate=rate)
            track = [(float(t), h) for t, h in zip(times, hands) if t <= 0.2]
            rule = BayesRule(IntentionConfig(bayes_noise_time=noise_time), Episode(track, REST_AT, 0.2, 0.01, priors))
            for t, h in zip(times, hands):
                if 0.2 < t <= 0.6:
                    rule.update(h, float(t))
            sums[rate, noise_time] = float(rule.single.gg.max())     # Σ w·s², largest over the hypotheses
    assert sums[30.0, 1 / 15] == pytest.approx(sums[15.0, 1 / 15], rel=0.1)     # the same evidence
    assert sums[30.0, 1e-6] == pytest.approx(2 * sums[15.0, 1e-6], rel=0.1)     # unweighted: twice


def test_velocity_profiles_peak_where_asked_and_0_5_is_minimum_jerk():
    tables = velocity_profiles((0.5, 0.3))
    tau = np.linspace(0.0, 1.0, tables.shape[1])
    assert np.allclose(tables[0], min_jerk(tau), atol=1e-4)
    speed = np.diff(tables[1])
    assert tau[int(np.argmax(speed))] == pytest.approx(0.3, abs=0.01)
    assert tables[1][0] == 0.0 and tables[1][-1] == pytest.approx(1.0)


# --------------------------------------------------------------------------- Started withdrawn


def test_a_re_aim_moves_the_started_to_the_new_target_and_withdraws_the_first():
    """Heading for the burger from the right, then for the apple: the last Started is the apple."""
    rest = np.array([0.55, 0.35, 0.12])
    burger, apple = np.array(TEA["burger"].start), np.array(TEA["apple"].start)
    first = HandPath(rest, burger + (0.04, 0.0, 0.05), 1.0, 0.06)
    second = HandPath(burger + (0.04, 0.0, 0.05), apple + (0.04, 0.0, 0.05), 1.0, 0.04)
    times = np.arange(-0.6, 2.6, DT)
    switch = 0.55
    hands = [first.at(max(t, 0.0)) + second.at(t - switch) - second.at(0.0) for t in times]
    track = IntentionTracker(TEA, IntentionConfig())
    started = []
    for t, hand in zip(times, hands):
        track.update_hand(hand, float(t))
        if track.started and (not started or started[-1] != track.started):
            started.append(track.started)
    assert started[-1] == "apple" and started.count("apple") == 1
    assert [v.object for v in track.status() if v.started] == ["apple"]


def reached(objects=None):
    """A tracker whose hand reached the teapot (Started) and rests beside it."""
    track = IntentionTracker(objects or TEA, IntentionConfig())
    times, hands = reach_track(REST_AT, TEAPOT + (0.04, 0.0, 0.05), after_s=0.8)
    assert feed(track, times, hands)[0] == "teapot"
    return track, float(times[-1]), hands[-1]


def test_a_started_object_stays_started_while_the_hand_rests_at_it():
    track, t, hand = reached()
    run(track, [hand] * 90, t0=t + DT)                        # 3 s beside it
    assert track.started == "teapot"


def test_a_hand_that_leaves_a_started_object_without_it_withdraws_the_started():
    track, t, hand = reached()
    away = HandPath(hand, np.array([0.6, -0.25, 0.12]), 0.8)
    for k in range(40):
        track.update_hand(away.at(k * DT), t + (k + 1) * DT)
    assert track.started is None and not any(v.started or v.done for v in track.status())


def test_a_started_object_carried_by_the_hand_stays_started_until_it_is_done():
    track, t, hand = reached()
    goal = np.array(TEA["teapot"].goal)
    offset = TEAPOT - hand
    carry = HandPath(hand, goal - offset, 0.8)
    for k in range(30):
        h = carry.at(k * DT)
        track.update_objects({"teapot": tuple(h + offset)}, t + (k + 1) * DT)
        track.update_hand(h, t + (k + 1) * DT)
        teapot = track.status()[list(TEA).index("teapot")]
        assert teapot.started != teapot.done                  # Started on the way, then Done
    assert teapot.done and not teapot.started and track.learned == 1 and track.person.reaches == 1


def test_a_hand_that_stops_elsewhere_withdraws_the_started_after_withdraw_after():
    track = IntentionTracker(TEA, IntentionConfig(withdraw_after=1.0))
    times, hands = reach_track(REST_AT, TEAPOT + (0.04, 0.0, 0.05), after_s=0.0)
    first, _ = feed(track, times, hands, stop=0.8)
    assert first == "teapot"
    stop = hands[int(np.searchsorted(times, 0.8))] + (0.12, 0.1, 0.0)      # it stops 20 cm away from it
    run(track, [stop] * 20, t0=0.85)
    assert track.started == "teapot"                          # a pause is not a change of mind
    run(track, [stop] * 30, t0=0.85 + 20 * DT)
    assert track.started is None


def take_teapot(dark_frames=()):
    """A tracker that names nothing itself, after a reach to the teapot and 9 frames of the hand
    lifting it (the hand not seen on `dark_frames`)."""
    track = IntentionTracker(TEA, IntentionConfig(bayes_odds=1e9))
    times, hands = reach_track(REST_AT, TEAPOT + (0.04, 0.0, 0.05), after_s=0.5)
    assert feed(track, times, hands)[0] is None
    t, hand = float(times[-1]), hands[-1]
    for k in range(1, 10):
        h = hand + (0.01 * k, 0.0, 0.01 * k)
        track.update_objects({"teapot": tuple(TEAPOT + h - hand)}, t + k * DT)
        track.update_hand(None if k in dark_frames else h, t + k * DT)
    return track


def test_an_object_taken_by_the_hand_is_started_even_if_it_was_not_named():
    assert take_teapot().started == "teapot"


def test_an_object_taken_while_the_camera_was_dark_is_started_once_the_hand_is_seen_with_it():
    """The camera goes dark early in a reach for the apple (the last hand seen is far from it); the
    person takes the apple meanwhile. Once the hand is seen again, with the apple, it is taken."""
    track = IntentionTracker(TEA, IntentionConfig(bayes_odds=1e9))   # it names nothing itself
    times, hands = reach_track(REST_AT, APPLE + (0.04, 0.0, 0.05))
    assert feed(track, times, hands, stop=0.3)[0] is None
    goal = np.array(TEA["apple"].goal)
    carry = HandPath(APPLE, goal, 1.5, 0.06)                  # the hand takes it at 1.6 s, in the dark
    started, seen = [], []
    for k in range(1, 91):                                    # 3 s of poses, the camera dark until 2.5 s
        t = 0.3 + k * DT
        apple = carry.at(min(max(t - 1.6, 0.0), 1.5))
        track.update_objects({"apple": tuple(apple)}, t)
        track.update_hand(None if t < 2.5 else apple + (0.04, 0.0, 0.05), t)   # (None: no hand seen)
        seen += [t] if t >= 2.5 else []
        started += [t] if track.started == "apple" else []
    assert started and started[0] == seen[0]                  # taken on the frame the hand is seen with it
    assert [v.object for v in track.status() if v.done] == ["apple"]    # then placed: Done


def test_an_object_moved_while_the_hand_near_it_was_not_seen_is_not_taken_by_the_hand():
    """The hand rests beside the burger; the camera goes dark and the robot lifts the burger away.
    The hand was last seen at it, but it is not known to be there: the burger is not the person's."""
    burger = np.array(TEA["burger"].start)
    track = IntentionTracker(TEA, IntentionConfig(bayes_odds=1e9))
    beside = burger + (0.08, 0.0, 0.05)
    run(track, [beside] * 30)
    lifted = burger
    for k in range(1, 61):                                    # 2 s dark; the robot lifts it from 1.4 s
        t = 1.0 + k * DT
        lift = max(0, k - 12)
        lifted = burger + (-0.006 * lift, -0.003 * lift, min(0.004 * lift, 0.1))
        track.update_objects({"burger": tuple(lifted)}, t)
        assert track.started is None, "Started %s at %.2f s" % (track.started, t)
    for k in range(20):                                       # seen again where it was: nothing taken
        track.update_hand(beside, 3.0 + k * DT)
        track.update_objects({"burger": tuple(lifted + (-0.005 * k, 0.0, 0.0))}, 3.0 + k * DT)
    assert track.started is None


def test_a_short_dropout_while_carrying_keeps_the_object_taken():
    """A frame or two without the hand while it takes the teapot (less than hand_lost_after)."""
    assert take_teapot(dark_frames=(3, 4, 5)).started == "teapot"


def test_new_episode_withdraws_the_started_and_skips_it_in_this_movement_and_the_next():
    objects = {"a": ((1, 0, 0), (9, 9, 9)), "b": ((1, 0.5, 0), (9, 9, 9))}
    track = tracker(objects, margin=2)
    run(track, moving((0, 0, 0), [(0.1, 0, 0), (0.2, 0, 0)]))
    assert track.started == "a"
    track.new_episode(1.0)
    assert track.started is None and chances(track.status())["a"] == 0
    views = run(track, [(0.3, 0, 0), (0.4, 0, 0)], t0=1.1)      # still towards a: a is not a candidate
    assert chances(views)["a"] == 0 and track.started == "b"


def test_new_episode_without_a_started_object_changes_nothing():
    track = tracker({"a": ((1, 0, 0), (9, 9, 9))})
    track.new_episode(0.0)
    run(track, moving((0.2, 0, 0), [(0.3, 0, 0)]))
    assert chances(track.status()) == {"a": 1}


# --------------------------------------------------------------------------- a question holds the Started


def listening(**changes):
    """A tracker whose hand, reaching for the apple, froze 24 cm short of it just after the apple
    was Started, as the robot asks about it (issue q1 raised then): (track, t, hand)."""
    track = IntentionTracker(TEA, IntentionConfig(**changes))
    times, hands = reach_track(REST_AT, APPLE + (0.04, 0.0, 0.05))
    assert feed(track, times, hands, stop=0.7)[0] == "apple"
    k = int(np.searchsorted(times, 0.7))
    assert np.linalg.norm(hands[k][:2] - APPLE[:2]) > 0.2             # far from it: not reached
    track.issue_open("q1", "apple", 0.7)
    return track, 0.7, hands[k]


def still(track, hand, t0, seconds, repeat=None):
    """The hand still at `hand` from t0 for `seconds`; q1 heard again every `repeat` s; the last t
    and whether the apple stayed Started all along."""
    kept = True
    for k in range(1, int(round(seconds / DT)) + 1):
        t = t0 + k * DT
        if repeat is not None and k % int(round(repeat / DT)) == 0:
            track.issue_open("q1", "apple", t)
        track.update_hand(hand, t)
        kept = kept and track.started == "apple"
    return t0 + int(round(seconds / DT)) * DT, kept


def test_a_person_who_stops_to_listen_keeps_the_started_while_the_question_is_open():
    track, t, hand = listening()
    plain = IntentionTracker(TEA, IntentionConfig())          # the same person, nobody asking
    times, hands = reach_track(REST_AT, APPLE + (0.04, 0.0, 0.05))
    feed(plain, times, hands, stop=0.7)
    assert not still(plain, hand, t, 3.0)[1]                  # withdrawn after withdraw_after
    t, kept = still(track, hand, t, 6.0, repeat=1.0)          # six seconds of questions
    assert kept
    track.issue_closed("q1", t)                               # answered: the person may go on ...
    track.issue_open("q1", "apple", t + DT)                   # (a repeat sent before the answer: late)
    t, kept = still(track, hand, t, 1.3)
    assert kept
    still(track, hand, t, 0.4)                                # ... but stays: withdrawn withdraw_after on
    assert track.started is None and not any(v.started or v.done for v in track.status())


def test_a_question_no_longer_heard_lapses_and_none_holds_longer_than_issue_hold():
    track, t, hand = listening()                              # raised once, never heard again
    t1, kept = still(track, hand, t, 3.0 + 1.4)
    assert kept
    still(track, hand, t1, 0.3)
    assert track.started is None
    track, t, hand = listening(issue_hold=5.0)                # heard every second, never answered
    t1, kept = still(track, hand, t, 5.0 + 1.4, repeat=1.0)
    assert kept
    still(track, hand, t1, 0.3, repeat=1.0)
    assert track.started is None


def test_a_question_about_another_object_holds_nothing():
    track, t, hand = listening()
    track.issue_closed("q1", t)
    track.issue_open("q2", "burger", t)
    track.issue_open("q3", "no such object", t)
    track.issue_closed("no such question", t)
    assert not still(track, hand, t, 3.0)[1]


def test_a_person_who_listened_and_goes_for_another_object_moves_the_started_there():
    track, t, hand = listening()
    t, kept = still(track, hand, t, 3.0, repeat=1.0)
    assert kept
    times, hands = reach_track(hand, CUP + (0.04, 0.0, 0.05), rest_s=0.0)
    for dt, h in zip(times, hands):
        track.update_hand(h, t + DT + float(dt))
    assert track.started == "cup"


def test_a_resolution_the_person_lost_withdraws_a_held_started_at_once():
    track, t, hand = listening()
    t, _ = still(track, hand, t, 3.0, repeat=1.0)
    track.issue_closed("q1", t)
    track.new_episode(t)                                      # the robot keeps the apple
    assert track.started is None


def test_a_reach_resumed_after_the_question_takes_the_object_and_is_not_learned():
    track, t, hand = listening()
    t, _ = still(track, hand, t, 3.0, repeat=1.0)
    track.issue_closed("q1", t)                               # 'no': the person keeps the apple
    end = APPLE + (0.04, 0.0, 0.05)
    times, hands = reach_track(hand, end, duration=0.8, rest_s=0.0, after_s=0.3)
    for dt, h in zip(times, hands):
        track.update_hand(h, t + DT + float(dt))
        assert track.started == "apple"
    t += DT + float(times[-1])
    goal = np.array(TEA["apple"].goal)
    carry = HandPath(end, goal + (0.04, 0.0, 0.05), 0.6)
    for k in range(1, 25):
        h = carry.at(k * DT)
        track.update_objects({"apple": tuple(h - (0.04, 0.0, 0.05))}, t + k * DT)
        track.update_hand(h, t + k * DT)
    assert [v.object for v in track.status() if v.done] == ["apple"] and track.learned == 0


# --------------------------------------------------------------------------- learning the person


def carried_reach(track, t0, rest, obj_name, stop=(0.05, 0.0, 0.05), duration=1.2):
    """A reach from `rest` to `obj_name`, stopping `stop` from it, then carrying it to its goal."""
    obj = np.array(track._start[track.names.index(obj_name)])
    goal = np.array(TEA[obj_name].goal)
    times, hands = reach_track(rest, obj + np.asarray(stop), duration=duration)
    for t, h in zip(times, hands):
        track.update_hand(h, t0 + float(t))
    t, hand = t0 + float(times[-1]), hands[-1]
    carry = HandPath(hand, goal - (obj - hand), 0.6)
    for k in range(1, 19):
        h = carry.at(k * DT)
        track.update_objects({obj_name: tuple(h + obj - hand)}, t + k * DT)
        track.update_hand(h, t + k * DT)
    return t + 19 * DT


def test_learning_the_person_narrows_the_priors_and_names_later_reaches_earlier():
    person = PersonModel()
    config = IntentionConfig()
    stop = (0.06, 0.02, 0.05)
    t = 0.0
    for _ in range(4):                                         # four runs of the same two reaches
        track = IntentionTracker(TEA, config, person)
        t = carried_reach(track, t, REST_AT, "teapot", stop) + 1.0
        t = carried_reach(track, t, REST_AT, "apple", stop) + 1.0
    assert person.reaches == 8
    wide = PersonModel().priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    learned = person.priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    assert learned.stop_along[1] < wide.stop_along[1] / 2 and learned.curve[1] < wide.curve[1] / 2
    assert learned.log_duration[1] is not None
    times, hands = reach_track(REST_AT, CUP + (0.06, 0.02, 0.05))
    _, fresh_at = feed(IntentionTracker(TEA, config), times, hands)
    _, learned_at = feed(IntentionTracker(TEA, config, person), times, hands)
    assert learned_at < fresh_at


def test_learning_can_be_switched_off_and_a_withdrawn_started_teaches_nothing():
    person = PersonModel()
    track = IntentionTracker(TEA, IntentionConfig(learn=False), person)
    carried_reach(track, 0.0, REST_AT, "teapot")
    assert person.reaches == 0 and track.learned == 0
    track, t, hand = reached()
    away = HandPath(hand, np.array([0.6, -0.25, 0.12]), 0.8)
    for k in range(40):
        track.update_hand(away.at(k * DT), t + (k + 1) * DT)
    assert track.started is None and track.person.reaches == 0


def rests_learned(start, rest_s, **changes):
    """The rest places a new person's tracker learns from one reach (for the teapot) from `start`
    after `rest_s` at rest there."""
    person = PersonModel()
    feed(IntentionTracker(TEA, replace(IntentionConfig(), **changes), person),
         *reach_track(np.asarray(start, dtype=float), TEAPOT + (0.04, 0.0, 0.05), rest_s=rest_s))
    return person.rests


def test_where_the_hand_rested_before_a_movement_is_learned_as_a_rest_place_away_from_objects():
    assert rests_learned(REST_AT, 0.8) == [pytest.approx(list(REST_AT[:2]), abs=0.02)]   # (the onset pulls it)
    assert rests_learned(REST_AT, 0.2) == []                   # 0.2 s still: a pause, not a rest
    assert rests_learned(REST_AT, 0.8, learn=False) == []
    beside_cup = CUP + (0.08, 0.0, 0.05)                       # at an object: about to take it, maybe
    assert rests_learned(beside_cup, 0.8) == []
    assert len(rests_learned(beside_cup, 0.8, reach_radius=0.05)) == 1


def test_learned_rest_places_make_a_reach_away_from_them_less_likely_to_be_no_object():
    times, hands = reach_track(REST_AT, CUP + (0.04, 0.0, 0.05))
    track = [(float(t), h) for t, h in zip(times, hands) if t <= 0.45]
    objects = np.array([TEA[n].start for n in TEA])
    person = PersonModel()
    nulls = []
    for _ in range(2):
        priors = person.priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
        rule = BayesRule(IntentionConfig(), Episode(track[:-1], REST_AT, 0.1, 0.005, priors))
        rule.update(track[-1][1], track[-1][0])
        posterior, _, null = rule.score(track[-1][1], objects)
        assert posterior.sum() + math.exp(null) == pytest.approx(1.0)
        nulls.append(math.exp(null))
        stop = rule.stop_posterior(REST_AT + (0.02, 0.0, 0.0), objects, np.ones(len(objects), dtype=bool))
        assert stop.sum() < 0.5                                # resting where it rests: no object
        for k in range(6):                                     # this person rests around REST_AT
            person.learn_rest(REST_AT[0] + 0.02 * (k % 3 - 1), REST_AT[1] + 0.03 * (k % 2))
    assert nulls[1] < nulls[0] / 1.5


# --------------------------------------------------------------------------- the reach rule


def first_started(config, objects, times, hands):
    track = IntentionTracker(objects, config)
    return feed(track, times, hands)


IN_LINE = {"near": ((0.2, 0.0, 0.0), (9, 9, 9)), "far": ((-0.2, 0.0, 0.0), (9, 9, 9)),
           "aside": ((0.0, 0.4, 0.0), (9, 9, 9))}
REACH = IntentionConfig(rule="reach", margin_s=0.12)


def test_the_reach_rule_takes_the_near_object_the_paper_takes_the_one_behind_it():
    times, hands = reach_track((0.6, 0.0, 0.1), (0.2, 0.0, 0.03), lift=0.0)
    assert first_started(REACH, IN_LINE, times, hands)[0] == "near"
    assert first_started(replace(REACH, rule="paper"), IN_LINE, times, hands)[0] == "far"


def test_the_reach_rule_takes_the_far_object_once_the_hand_passes_the_near_one_at_speed():
    times, hands = reach_track((0.6, 0.0, 0.1), (-0.2, 0.0, 0.03), lift=0.0)
    started, t = first_started(REACH, IN_LINE, times, hands)
    assert started == "far" and t < 1.2 * 0.8


def test_the_reach_rule_measures_from_where_the_hand_rested():
    rest = np.array([0.6, 0.0, 0.1])
    track = [(t, rest + (0.001 * k, 0.0, 0.0)) for k, t in enumerate(np.arange(0.0, 0.5, DT))]
    priors = PersonModel().priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    assert ReachRule(REACH, Episode(track, rest, 0.5, 0.01, priors)).origin == pytest.approx(rest[:2])


def test_the_reach_length_is_bounded_below_early_and_closes_in_as_the_hand_slows():
    rest = np.array([0.6, 0.0, 0.1])
    times, hands = reach_track(rest, (0.2, 0.0, 0.1), lift=0.0)      # 0.4 m on the table plane
    track = [(float(t), h) for t, h in zip(times, hands)]
    start = next(k for k, (t, _) in enumerate(track) if t >= 0.36)   # about a third of the reach
    priors = PersonModel().priors((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
    rule = ReachRule(REACH, Episode(track[:start + 1], rest, track[start][0], 0.01, priors))
    low, high = rule.reach_bounds()
    assert low < 0.4 < high and high > 0.8                          # still wide: D and T trade off
    for t, h in track[start + 1:]:
        rule.update(h, t)
    low, high = rule.reach_bounds()
    assert 0.38 < low <= high < 0.42                               # to within the grid's step


# --------------------------------------------------------------------------- config file


def test_the_shipped_config_loads_and_equals_the_defaults():
    config = load_intention_config(config_path("intention.yaml"))
    assert config == IntentionConfig()                         # the file and the defaults agree
    assert config.rule == "bayes" and config.home_centre is None and config.learn
    assert config.bayes_duration == (0.6, 2.0) and config.margin_frames() == pytest.approx(0.06 * 30)
    track = IntentionTracker(load_tree(config_path("tea_table.yaml")).objects, config)
    assert track.names == ["cup", "teapot", "apple", "burger"]


@pytest.mark.parametrize("body, where", [
    ("intention: {margin: 4, colour: red}\n", "intention/colour: unknown key"),
    ("intention: {margin: fast}\n", "intention/margin: expected a finite number"),
    ("intention: {margin: 0}\n", "intention/margin: expected a finite number in (0"),
    ("intention: {home_centre: [1, 2]}\n", "intention/home_centre: expected a list of 3"),
    ("intention: {rule: guess}\n", "intention/rule: expected one of paper, reach"),
    ("intention: {reach_duration: [2.0, 1.0]}\n", "intention: reach_duration"),
    ("intention: {learn: 1}\n", "intention/learn: expected true or false"),
    ("intention: {bayes_profiles: []}\n", "intention/bayes_profiles: expected a list of one or more"),
    ("intention: {bayes_profiles: [0.5, 1.2]}\n", "intention/bayes_profiles: expected a finite number in"),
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
    path.write_text("intention: {margin: 7, margin_s: null, rule: paper, bayes_profiles: [0.5]}\n"
                    "hand: {min_area: 50}\n")
    config = load_intention_config(str(path))
    assert config.margin_frames() == 7 and config.rule == "paper" and config.bayes_profiles == (0.5,)
    assert config.goal_tolerance == IntentionConfig().goal_tolerance


def test_where_the_hand_was_heading_is_a_posterior_over_the_candidates_only():
    """A done or excluded object may score far above every candidate: it must not overflow (a
    RuntimeWarning in the node's log) nor take any share; candidates that all score -inf share evenly."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        among = _posterior_among(np.array([2000.0, 1.0, 0.0]), np.array([False, True, True]))
        assert among[0] == 0.0 and among.sum() == pytest.approx(1.0) and among[1] > among[2]
        even = _posterior_among(np.array([5.0, -np.inf, -np.inf]), np.array([False, True, True]))
        assert even.tolist() == [0.0, 0.5, 0.5]
