"""Silence: one event when a source goes silent, one when it comes back, with the durations."""

from hrc_tree.liveness import Silence


def test_a_source_going_silent_and_coming_back_is_two_events():
    s = Silence(1.0, ["human"], start=0.0)
    events = []
    for k in range(60):                    # heard every 0.1 s until 2 s, silent until 4.5 s, heard again
        t = 0.1 * k
        if t < 2.0 or t >= 4.5:
            s.heard("human", t)
        events += s.check(t)
    assert [e[:2] for e in events] == [("human", False), ("human", True)]
    went, back = events
    assert 1.0 < went.seconds < 1.2          # reported once the timeout has passed
    assert abs(back.seconds - 2.6) < 0.11    # silent from 1.9 s (last heard) to 4.5 s


def test_a_source_never_heard_is_silent_from_the_start():
    s = Silence(0.5, ["vision"], start=10.0)
    assert s.check(10.4) == [] and not s.is_silent("vision", 10.4)
    (event,) = s.check(10.6)
    assert event[:2] == ("vision", False) and abs(event.seconds - 0.6) < 1e-9 and s.is_silent("vision", 10.6)
    assert s.check(11.0) == []               # once


def test_late_messages_do_not_move_the_clock_back():
    s = Silence(1.0, ["a"])
    s.heard("a", 5.0)
    s.heard("a", 3.0)
    assert s.last["a"] == 5.0


def test_the_first_message_after_a_silence_reported_as_none_yet_says_so():
    s = Silence(0.5, ["vision"], start=0.0)
    (went,) = s.check(0.6)
    assert went.first and not went.back
    s.heard("vision", 0.8)
    (back,) = s.check(0.9)
    assert back.back and back.first
    s.check(2.0)                              # silent again, after being heard: not a first
    s.heard("vision", 2.5)
    (again,) = s.check(2.6)
    assert again.back and not again.first
