"""Rule bayes's reaches whose progress pauses on the way (opt-in ``bayes_pause``): a first
submovement along the reach's own path covers a share of the way, a second one the rest."""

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
REST_AT = np.array([0.55, 0.0, 0.12])
GRASP = np.array([0.04, 0.0, 0.05])      # the hand stops this far from an object's centre
WIDE = ((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)
SINGLE = IntentionConfig()
PAUSE = IntentionConfig(bayes_pause=0.3)


def paused(target, share, first_s=0.45, gap=0.4, second_s=0.5, rate=30.0):
    """Noise-free hand positions of a straight reach for `target` that covers `share` of the way in
    first_s, rests for `gap` and covers the rest in second_s: (times, positions, the middle of the
    pause, the reach's duration), the onset at t = 0."""
    end = np.asarray(TEA[target].start, dtype=float) + GRASP
    second_at = first_s + gap
    duration = second_at + second_s
    t = np.arange(-0.6, duration + 0.8, 1.0 / rate)
    s = share * min_jerk(t / first_s) + (1.0 - share) * min_jerk((t - second_at) / second_s)
    return t, REST_AT + s[:, None] * (end - REST_AT), first_s + gap / 2, duration


def run(config, times, hands, at):
    """(the leading object at time `at`, every object Started on the way, the Started at the end)."""
    tracker = IntentionTracker(TEA, config)
    lead, named = None, set()
    for t, hand in zip(times, hands):
        views = tracker.update_hand(hand, float(t))
        if lead is None and t >= at:
            scores = {v.object: v.sim_score for v in views}
            lead = max(scores, key=scores.get)
        if tracker.started:
            named.add(tracker.started)
    return lead, named, tracker.started


@pytest.mark.parametrize("target, share", [("cup", 0.35), ("apple", 0.35), ("cup", 0.65), ("apple", 0.65)])
def test_a_pause_on_the_way_to_a_far_object_is_led_by_it_where_single_reaches_lead_a_nearer_one(target, share):
    times, hands, pause, _ = paused(target, share)
    single_lead, _, single_last = run(SINGLE, times, hands, pause)
    lead, named, last = run(PAUSE, times, hands, pause)
    assert single_lead != target and single_last == target   # the pause reads as a stop short of another
    assert lead == target and named == {target} and last == target


def test_a_reach_that_does_not_pause_is_named_as_by_the_single_reaches():
    for target in ("teapot", "burger"):
        times, hands, _, duration = paused(target, 0.6, first_s=0.5, gap=-0.25, second_s=0.6)  # one movement
        assert run(PAUSE, times, hands, 0.5 * duration)[::2] == run(SINGLE, times, hands, 0.5 * duration)[::2]


def test_the_pause_family_is_added_only_with_a_share():
    episode = Episode([], REST_AT, 0.0, 0.005, PersonModel().priors(*WIDE))
    assert len(BayesRule(SINGLE, episode).families) == 1
    rule = BayesRule(PAUSE, episode)
    assert len(rule.families) == 2 and all(f.along_path for f in rule.families)
    shares = [math.exp(np.logaddexp.reduce(f.log_prior)) for f in rule.families]
    assert shares == pytest.approx([0.7, 0.3])


@pytest.mark.parametrize("key", ["bayes_pause", "bayes_stop_pause"])
def test_the_pause_shares_load_from_the_config_and_bad_ones_are_named(tmp_path, key):
    path = tmp_path / "pause.yaml"
    path.write_text("intention: {%s: 0.2}\n" % key)
    assert getattr(load_intention_config(str(path)), key) == 0.2
    for bad in ("1.0", "-0.1"):
        path.write_text("intention: {%s: %s}\n" % (key, bad))
        with pytest.raises(TreeError, match="intention/%s" % key):
            load_intention_config(str(path))
    if key == "bayes_stop_pause":               # built in code, not read from a file
        with pytest.raises(ValueError, match=key):
            IntentionConfig(bayes_stop_pause=1.0)
    path.write_text("intention: {bayes_pause: 0.5, bayes_two: 0.5}\n")
    with pytest.raises(TreeError, match="bayes_two and bayes_pause"):
        load_intention_config(str(path))


def test_a_pause_at_a_nearer_object_on_the_way_is_not_taken_for_its_stop_with_bayes_stop_pause():
    # the teapot lies halfway on the way from the rest to the cup: a reach for the cup that rests
    # where a reach for the teapot would stop is named the teapot by where it rests, unless a stop may
    # also be a pause on the way to the object the path headed for; a reach that ends there is
    # named the teapot all the same
    times, hands, _, _ = paused("cup", 0.4, first_s=0.35, gap=0.3, second_s=0.5)
    assert run(IntentionConfig(), times, hands, 0.0)[1:] == ({"teapot", "cup"}, "cup")
    assert run(IntentionConfig(bayes_stop_pause=0.3), times, hands, 0.0)[1:] == ({"cup"}, "cup")
    times, hands, _, _ = paused("teapot", 1.0, first_s=0.6, gap=1.0, second_s=0.3)
    assert run(IntentionConfig(bayes_stop_pause=0.3), times, hands, 0.0)[1:] == ({"teapot"}, "teapot")
    # headed for the cup, the hand stays where the teapot is (a re-aim, or the person changed their
    # mind): once it is still too long for a pause, the teapot is named there
    times, hands, _, _ = paused("cup", 0.4, first_s=0.35, gap=3.0, second_s=0.5)
    stays = times < 2.5
    assert run(IntentionConfig(bayes_stop_pause=0.3), times[stays], hands[stays], 0.0)[1:] == ({"teapot"}, "teapot")


def test_a_stop_on_the_way_to_the_object_headed_for_names_a_nearer_one_less_surely():
    objects = np.array([o.start for o in TEA.values()], dtype=float)
    every = np.ones(len(objects), dtype=bool)
    at_teapot = objects[1] + GRASP
    episode = Episode([], REST_AT, 0.0, 0.005, PersonModel().priors(*WIDE))
    for_cup, for_teapot = np.eye(len(objects))[0], np.eye(len(objects))[1]
    alone = BayesRule(IntentionConfig(), episode)
    assert alone.stop_posterior(at_teapot, objects, every, for_cup) == pytest.approx(
        alone.stop_posterior(at_teapot, objects, every))          # off: the path's heading is not used
    assert alone.stop_posterior(at_teapot, objects, every)[1] > 20 / 21
    rule = BayesRule(IntentionConfig(bayes_stop_pause=0.3), episode)
    assert rule.stop_posterior(at_teapot, objects, every, for_cup)[1] < 0.9     # a pause on the way to the cup
    assert rule.stop_posterior(at_teapot, objects, every, for_teapot)[1] > 20 / 21   # its own stop: no pause
    assert rule.stop_posterior(at_teapot, objects, every, np.zeros(len(objects)))[1] > 20 / 21
