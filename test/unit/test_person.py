"""What the tracker learns of a person (hrc_tree.person) and where the hand rests (hrc_tree.motion)."""

import math

import numpy as np
import pytest

from hrc_tree.motion import ONSET, STILL, HandMotion
from hrc_tree.person import KEPT, PersonModel, ReachEstimate
from hrc_tree.tree import TreeError

WIDE = ((-0.04, 0.03), (0.0, 0.04), (0.0, 0.045), (0.0, 0.1), 3)


def reach(duration=1.0, along=-0.06, across=0.02, curve=0.03, skew=0.05):
    return ReachEstimate(duration, along, across, curve, skew, (0.2, 0.7, 0.1))


def test_a_new_person_has_the_wide_priors():
    priors = PersonModel().priors(*WIDE)
    assert priors.stop_along == (-0.04, 0.03) and priors.curve == (0.0, 0.045)
    assert priors.log_duration == (0.0, None) and priors.profiles == pytest.approx((1 / 3,) * 3)
    assert priors.duration_weights([0.6, 1.0, 2.0]) == pytest.approx([1 / 3] * 3)


def test_the_priors_move_to_the_person_and_narrow_as_reaches_come_in():
    person = PersonModel()
    spreads = []
    for k in range(8):
        person.learn(reach(along=-0.06 + 0.004 * (k % 3 - 1)))
        priors = person.priors(*WIDE)
        spreads.append(priors.stop_along[1])
    assert priors.stop_along[0] == pytest.approx(-0.06, abs=0.003)
    assert spreads == sorted(spreads, reverse=True) and spreads[-1] < 0.012
    assert priors.curve[0] == pytest.approx(0.03, abs=0.003)
    mean, sd = priors.log_duration
    assert mean == pytest.approx(0.0, abs=0.05) and sd is not None and sd < 0.2
    weights = priors.duration_weights([0.6, 1.0, 2.0])
    assert weights[1] > 0.8 and min(weights) > 0.0                # a flat share stays: people change
    assert priors.profiles[1] > 0.5 and priors.reaches == 8


def test_only_the_last_reaches_are_kept():
    person = PersonModel()
    for k in range(KEPT + 5):
        person.learn(reach(duration=1.0 + 0.01 * k))
    assert person.reaches == KEPT + 5 and len(person.recent["log_duration"]) == KEPT
    assert person.recent["log_duration"][0] == pytest.approx(math.log(1.05))


def test_a_non_finite_estimate_is_not_learned():
    person = PersonModel()
    person.learn(reach(curve=float("nan")))
    assert person.reaches == 0


def test_the_person_file_round_trips(tmp_path):
    path = str(tmp_path / "people" / "ann.yaml")
    assert PersonModel.load(path).reaches == 0                  # no file yet: a new person
    person = PersonModel()
    for k in range(3):
        person.learn(reach(duration=0.9 + 0.1 * k))
    person.save(path)
    again = PersonModel.load(path)
    mine, theirs = person.priors(*WIDE), again.priors(*WIDE)
    assert again.reaches == 3 and theirs.profiles == pytest.approx(mine.profiles, rel=1e-3)
    for key in ("stop_along", "stop_across", "curve", "skew", "log_duration"):
        assert getattr(theirs, key) == pytest.approx(getattr(mine, key), rel=1e-3, abs=1e-4)
    assert open(path).read().startswith("# hrc_tree intention")


def test_rest_places_give_where_movements_for_no_object_end_and_round_trip(tmp_path):
    person = PersonModel()
    assert person.priors(*WIDE).rests is None                    # none learned: anywhere
    person.learn_rest(0.55, 0.10)
    (mean, sd, share) = person.rest_places()
    assert mean == pytest.approx((0.55, 0.10)) and sd[0] > 0.1 and share == pytest.approx(1 / 3)
    for k in range(KEPT + 5):
        person.learn_rest(0.60 + 0.01 * (k % 3 - 1), -0.20 + 0.01 * (k % 5 - 2))
    person.learn_rest(float("nan"), 0.0)                         # not a place
    assert len(person.rests) == KEPT
    (mean, sd, share) = person.priors(*WIDE).rests
    assert mean == pytest.approx((0.60, -0.20), abs=0.005) and 0.03 <= min(sd) and max(sd) < 0.04
    assert share == pytest.approx(0.5)                           # the others may end anywhere
    path = str(tmp_path / "ann.yaml")
    person.save(path)
    again = PersonModel.load(path)
    (mean2, sd2, share2), (mean, sd, share) = again.rest_places(), person.rest_places()
    assert mean2 == pytest.approx(mean, abs=1e-3) and sd2 == pytest.approx(sd, abs=1e-3) and share2 == share


@pytest.mark.parametrize("body, where", [
    ("rests: {x: 1}\n", "rests: expected a list of [x, y]"),
    ("rests: [[0.5, 0.1], [0.5]]\n", "rests/1: expected [x, y]"),
    ("rests: [[0.5, north]]\n", "rests/0: expected a list of finite numbers"),
    ("[1, 2]\n", "expected a mapping"),
    ("reaches: -1\n", "reaches: expected a whole number"),
    ("reaches: 1\ncolour: red\n", "colour: unknown key"),
    ("recent: {speed: [1.0]}\n", "recent/speed: unknown key"),
    ("recent: {curve: [0.1, fast]}\n", "recent/curve: expected a list of finite numbers"),
])
def test_a_bad_person_file_names_the_file_and_the_key(tmp_path, body, where):
    path = tmp_path / "bad.yaml"
    path.write_text(body)
    with pytest.raises(TreeError) as err:
        PersonModel.load(str(path))
    assert str(err.value).startswith(str(path)) and where in str(err.value)


# --------------------------------------------------------------------------- hand motion


def feed(motion, positions, t0=0.0, dt=1 / 30):
    return [motion.update(t0 + k * dt, p) for k, p in enumerate(positions)]


def test_a_movement_starts_two_frames_beyond_the_onset_distance_and_ends_when_still():
    motion = HandMotion(still_radius=0.01, still_time=0.2, onset_distance=0.03, noise=0.002)
    rest = [(0.5, 0.0, 0.1)] * 10
    events = feed(motion, rest + [(0.48, 0.0, 0.1), (0.46, 0.0, 0.1), (0.44, 0.0, 0.1), (0.40, 0.0, 0.1)])
    assert events.index(ONSET) == 12 and motion.moving           # 4 cm, then 6 cm away
    assert motion.rest == pytest.approx((0.5, 0.0, 0.1), abs=0.005)   # (the first 2 cm pull it a little)
    events = feed(motion, [(0.2, 0.1, 0.05)] * 12, t0=1.0)
    assert STILL in events and not motion.moving
    assert motion.rest == pytest.approx((0.2, 0.1, 0.05))        # it rests where it stopped


def test_the_onset_distance_grows_with_the_measured_noise():
    rng = np.random.default_rng(4)
    motion = HandMotion(still_radius=0.015, still_time=0.25, onset_distance=0.03, noise=0.005)
    noisy = [np.array([0.5, 0.0, 0.1]) + rng.normal(0.0, 0.02, 3) for _ in range(200)]
    events = feed(motion, noisy)
    assert motion.noise == pytest.approx(0.02, rel=0.3)
    assert events[60:].count(ONSET) <= 1                          # 2 cm of noise is not a movement


def test_the_noise_measure_copes_with_missing_frames():
    rng = np.random.default_rng(5)
    motion = HandMotion(still_radius=0.015, still_time=0.25, onset_distance=0.03, noise=0.02)
    t = 0.0
    for k in range(150):
        t += (1 / 30) * (1 + (k % 7 == 0) * 3)                   # every 7th frame after a gap
        motion.update(t, np.array([0.4, 0.1, 0.1]) + 0.05 * math.sin(t) + rng.normal(0.0, 0.004, 3))
    assert motion.noise == pytest.approx(0.004, rel=0.3)          # the slow drift is not noise
