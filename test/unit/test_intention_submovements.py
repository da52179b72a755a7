"""Rule bayes's two-submovement reaches (a first submovement towards an intermediate point, then a
second one to the stop): via points and hesitations."""

import math

import numpy as np
import pytest

from conftest import config_path
from hrc_tree.geometry import min_jerk
from hrc_tree.intention import BayesRule, Episode, IntentionConfig, IntentionTracker, load_intention_config
from hrc_tree.person import PersonModel
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError

TEA = load_tree(config_path("tea_table.yaml")).objects
NAMES = list(TEA)
OBJECTS = np.array([TEA[n].start for n in NAMES])
REST_AT = np.array([0.55, 0.0, 0.12])
GRASP = np.array([0.04, 0.0, 0.05])      # the hand stops this far from an object's centre
WIDE = ((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
SINGLE = IntentionConfig()               # the default: the single-submovement models only
TWO = IntentionConfig(bayes_two=0.15)    # and a share of two-submovement ones


def two_part(via, end, first_s, second_at, second_s, rate=30.0):
    """Noise-free hand positions of a rest, two minimum-jerk submovements (REST_AT -> via over first_s;
    via -> end over second_s, starting second_at after the onset: superposed on the first, or after a
    pause) and a rest at the end: (times, positions, the reach's duration), the onset at t = 0."""
    via, end = np.asarray(via, dtype=float), np.asarray(end, dtype=float)
    duration = max(first_s, second_at + second_s)
    t = np.arange(-0.6, duration + 0.8, 1.0 / rate)
    s1 = min_jerk(t / first_s)[:, None]
    s2 = min_jerk((t - second_at) / second_s)[:, None]
    return t, REST_AT + s1 * (via - REST_AT) + s2 * (end - via), duration


def first_started(config, times, hands):
    """The first Started (object, t) and the Started at the end."""
    tracker = IntentionTracker(TEA, config)
    first = (None, math.inf)
    for t, hand in zip(times, hands):
        tracker.update_hand(hand, float(t))
        if tracker.started and first[0] is None:
            first = (tracker.started, float(t))
    return first, tracker.started


# a reach for the teapot that first swings out to the right of the way, and one for the apple that
# heads first towards the burger's side
VIA_TEAPOT = ((0.4, -0.2, 0.15), TEA["teapot"].start + GRASP, 0.4, 0.25, 0.5)
VIA_APPLE = ((0.25, 0.12, 0.15), TEA["apple"].start + GRASP, 0.5, 0.3, 0.6)


@pytest.mark.parametrize("via, end, first_s, second_at, second_s", [VIA_TEAPOT, VIA_APPLE])
def test_a_via_point_reach_is_started_earlier_with_two_submovements(via, end, first_s, second_at, second_s):
    times, hands, duration = two_part(via, end, first_s, second_at, second_s)
    target = NAMES[int(np.argmin(np.linalg.norm(OBJECTS[:, :2] - end[:2], axis=1)))]
    (single, single_at), _ = first_started(SINGLE, times, hands)
    (two, two_at), last = first_started(TWO, times, hands)
    assert single == target and two == target and last == target
    assert two_at <= 0.85 * duration < single_at      # named before the end, not only once the hand stopped


def test_the_single_submovement_rule_is_the_default_with_no_share_of_two():
    episode = Episode([], REST_AT, 0.0, 0.005, PersonModel().priors(*WIDE))
    assert len(BayesRule(SINGLE, episode).families) == 1
    assert len(BayesRule(TWO, episode).families) == 2


def test_a_hesitation_midway_names_nothing_wrong_and_its_target_in_the_end():
    apple = TEA["apple"].start + GRASP
    for second_at in (0.4, 0.8):               # a slow-down, a pause of 0.3 s
        times, hands, _ = two_part(REST_AT + 0.45 * (apple - REST_AT), apple, 0.5, second_at, 0.6)
        tracker = IntentionTracker(TEA, TWO)
        named = set()
        for t, hand in zip(times, hands):
            tracker.update_hand(hand, float(t))
            if tracker.started:
                named.add(tracker.started)
        assert named == {"apple"} and tracker.started == "apple"


def test_the_share_of_two_and_its_spread_load_from_the_config_and_bad_ones_are_named(tmp_path):
    path = tmp_path / "two.yaml"
    path.write_text("intention: {bayes_two: 0.15, bayes_via_spread: 0.05}\n")
    config = load_intention_config(str(path))
    assert config.bayes_two == 0.15 and config.bayes_via_spread == 0.05
    for body, where in (("intention: {bayes_two: 1.0}\n", "intention/bayes_two"),
                        ("intention: {bayes_via_spread: 0}\n", "intention/bayes_via_spread")):
        path.write_text(body)
        with pytest.raises(TreeError, match=where):
            load_intention_config(str(path))
