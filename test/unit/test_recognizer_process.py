"""The recogniser in a child process (hrc_tree.recognizer_process): it hears what the recogniser in
this process hears, keeps the order of the events (robot_says, reset) with the audio, feed() never
waits for the child, and a child that dies is replaced without a guessed answer."""

import os
import shutil
import signal
import socket
import time

import numpy as np
import pytest

from conftest import ROOT
from hrc_tree import dialogue, speech
from hrc_tree.dialogue import YES
from hrc_tree.recognizer_process import RecognizerProcess, _Events

RATE = speech.RATE
needs_espeak = pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed")


def wav_yes():
    """test/data/yes.wav at 16 kHz."""
    with open(os.path.join(ROOT, "test", "data", "yes.wav"), "rb") as f:
        samples, rate = speech.parse_wav(f.read())
    return speech.resample(samples, rate, RATE)


def in_stream(*parts, seed=0):
    """Silences (seconds) and clips in a row, with a little white noise (a quiet room)."""
    x = np.concatenate([np.zeros(int(p * RATE)) if isinstance(p, float) else p.astype(float) for p in parts])
    x += np.random.default_rng(seed).normal(0.0, 30.0, len(x))
    return np.clip(np.round(x), -32768, 32767).astype(np.int16)


def hear(recognizer, chunks):
    """Feed the chunks, wait for the child to answer them; the answers of the utterances it finished."""
    for c in chunks:
        recognizer.feed(c)
    assert recognizer.wait(30.0)
    return [h.recognition.answer for h in recognizer.results()]


@pytest.fixture
def child():
    recognizer = RecognizerProcess()
    yield recognizer
    recognizer.close()


def run_here(events):
    """The events on a YesNoRecognizer in this process, as the dialogue node fed it before: for each
    chunk, the Recognition of an utterance that ended on it. [(chunk number, Recognition)]"""
    recognizer, out, n = speech.YesNoRecognizer(), [], 0
    for kind, value in events:
        if kind == "chunk":
            n += 1
            if recognizer.feed(value):
                recognizer.end_of_utterance()
                out.append((n, recognizer.last))
        elif kind == "say":
            recognizer.robot_says(value)
        else:
            recognizer.reset(noise=value)
    return out


def run_child(recognizer, events):
    """The same events on a RecognizerProcess; the results of each epoch taken before its reset."""
    out, first = [], None
    for kind, value in events:
        if kind == "chunk":
            n = recognizer.feed(value)
            first = n if first is None else first
        elif kind == "say":
            recognizer.robot_says(value)
        else:
            assert recognizer.wait(30.0)
            out += recognizer.results()
            recognizer.reset(noise=value)
    assert recognizer.wait(30.0)
    out += recognizer.results()
    return [(h.chunk - first + 1, h.recognition) for h in out]


def stream_events(*streams, robot=""):
    events = [("say", robot)]
    for x in streams:
        events.append(("reset", True))
        events += [("chunk", c) for c in speech.chunks(x)]
    return events


def test_the_child_hears_the_wav_as_the_recogniser_in_this_process_does(child):
    events = stream_events(in_stream(0.5, wav_yes(), 1.5), in_stream(0.5, wav_yes(), 0.3, wav_yes(), 1.5, seed=1))
    here = run_here(events)
    assert [r.words for _, r in here] == ["yes", "yes", "yes"]
    assert run_child(child, events) == here          # the same chunks, words, hypotheses and margins


@needs_espeak
def test_the_child_hears_answers_and_the_robots_own_words_as_the_recogniser_in_this_process_does(child):
    line = dialogue.question("cup")
    echo = speech.synthesize(line, "en-us", 160, 50)
    clips = [speech.synthesize(text, voice, 150, 50)
             for text, voice in (("no thanks", "en-gb"), ("yeah sure", "en-us"), ("i'll do it", "en-us+f3"))]
    events = stream_events(in_stream(0.5, 0.5 * echo, 0.3, clips[0], 1.5), *(in_stream(0.5, c, 1.5) for c in clips),
                           robot=line)
    here = run_here(events)
    assert len(here) >= 4 and any(r.echo for _, r in here)
    assert run_child(child, events) == here


def pause(recognizer):
    os.kill(recognizer.pid, signal.SIGSTOP)


def resume(recognizer):
    os.kill(recognizer.pid, signal.SIGCONT)


def test_a_reset_drops_what_the_child_finishes_after_it_for_audio_fed_before_it(child):
    """The child is stopped, so everything is still in flight when reset() is called."""
    yes = speech.chunks(in_stream(0.5, wav_yes(), 1.0))
    pause(child)
    for c in yes:
        child.feed(c)
    resume(child)
    assert child.wait(30.0)
    assert [h.recognition.words for h in child.results()] == ["yes"]    # without a reset: heard
    pause(child)
    for c in yes:
        child.feed(c)
    child.reset(noise=True)                                               # a new question
    resume(child)
    assert child.wait(30.0)
    assert child.results() == []                                          # not an answer to it
    assert hear(child, yes) == [YES]                                      # audio after the reset counts


@needs_espeak
def test_the_robots_words_apply_to_the_chunks_fed_after_them(child):
    line = dialogue.question("cup")
    echo = speech.chunks(in_stream(0.5, 0.5 * speech.synthesize(line, "en-us", 160, 50), 1.0))
    heard = {}
    for robot in (line, ""):
        pause(child)                   # every event in flight together: only their order tells them apart
        child.robot_says(robot)
        child.reset(noise=True)
        for c in echo:
            child.feed(c)
        child.robot_says("" if robot else line)
        resume(child)
        assert child.wait(30.0)
        heard[robot] = child.results()
    assert heard[line] and any(h.recognition.echo for h in heard[line]), heard
    assert not any(h.recognition.answer for h in heard[line]), heard     # its own words are no answer
    assert not any(h.recognition.echo for h in heard[""]), heard         # without them, never its own


def test_feed_returns_at_once_while_the_child_cannot_take_the_audio(child):
    """A stopped child reads nothing: 30 s of audio (1 MB, more than the socket holds) is handed over
    without waiting, and decoded once it runs again."""
    audio = speech.chunks(in_stream(27.0, wav_yes(), 1.5))
    pause(child)
    longest = 0.0
    start = time.perf_counter()
    for c in audio:
        t = time.perf_counter()
        child.feed(c)
        longest = max(longest, time.perf_counter() - t)
    total = time.perf_counter() - start
    assert not child.wait(0.5)                     # nothing answered while it is stopped
    resume(child)
    assert total < 2.0 and longest < 0.5, (total, longest)       # (waiting would never end)
    assert child.wait(60.0)
    assert [h.recognition.words for h in child.results()] == ["yes"]


def kill(recognizer):
    pid = recognizer.pid
    os.kill(pid, signal.SIGKILL)
    deadline = time.monotonic() + 30.0
    while recognizer.pid == pid and time.monotonic() < deadline:    # replaced by the sender's thread
        time.sleep(0.01)
    assert recognizer.pid != pid


def test_a_killed_child_is_replaced_and_the_answer_it_was_hearing_is_lost_not_guessed(child):
    stream = speech.chunks(in_stream(0.5, wav_yes(), 1.5))
    for c in stream[:7]:                            # 0.5 s of room, then the first 0.2 s of the "yes"
        child.feed(c)
    assert child.wait(30.0) and child.in_speech
    kill(child)
    for c in stream[7:]:
        child.feed(c)
    assert child.wait(30.0)
    heard = child.results()
    assert [(h.recognition.words, h.recognition.answer, h.lost) for h in heard] == \
        [(speech.UNCLEAR, None, "killed by SIGKILL")]                # asked again, never a yes from nothing
    assert child.restarts == 1 and child.last_death == "killed by SIGKILL"
    kill(child)                                       # between utterances: nothing was being heard
    child.reset(noise=True)
    assert hear(child, stream) == [YES]               # (a lost one would be None)
    assert child.restarts == 2
    process = child._child.process.process
    child.close()
    assert process.poll() is not None                 # closing ends the child


def test_a_child_that_answers_nothing_is_killed_and_replaced():
    """A hung child (here: stopped) holds no tick; results() kills it after hang_timeout and a new
    one hears the next answer."""
    recognizer = RecognizerProcess(hang_timeout=1.0)
    try:
        stream = speech.chunks(in_stream(0.5, wav_yes(), 1.5))
        for c in stream[:7]:
            recognizer.feed(c)
        assert recognizer.wait(30.0) and recognizer.in_speech
        pause(recognizer)
        recognizer.feed(stream[7])
        heard, deadline = [], time.monotonic() + 30.0
        while not heard and time.monotonic() < deadline:
            heard = recognizer.results()
            time.sleep(0.05)
        assert [(h.recognition.answer, h.lost) for h in heard] == [(None, "it answered nothing for 1 s: killed")]
        assert recognizer.restarts == 1
        recognizer.reset(noise=True)
        assert hear(recognizer, stream) == [YES]
    finally:
        recognizer.close()


def test_a_recogniser_the_child_cannot_build_is_a_clear_error_at_once():
    bad = dialogue.Vocabulary(yes=("yes",), no=("xyzzyq",), fillers=())
    start = time.monotonic()
    with pytest.raises(speech.SpeechError, match="the speech recogniser's process: answers: the pocketsphinx "
                                                 "dictionary lacks 'xyzzyq' \\(in 'xyzzyq'\\)"):
        RecognizerProcess(vocabulary=bad)
    assert time.monotonic() - start < 20.0


def test_a_new_child_that_cannot_start_is_counted_and_tried_again():
    recognizer = RecognizerProcess()
    try:
        recognizer.vocabulary = dialogue.Vocabulary(yes=("yes",), no=("xyzzyq",), fillers=())   # (a broken install)
        os.kill(recognizer.pid, signal.SIGKILL)
        deadline = time.monotonic() + 30.0
        while not recognizer.failed_starts and time.monotonic() < deadline:
            time.sleep(0.05)
        assert recognizer.restarts == 1 and recognizer.failed_starts >= 1
        assert "lacks 'xyzzyq'" in recognizer.last_death
        recognizer.vocabulary = dialogue.DEFAULT_VOCABULARY       # mended: the next try (after 1 s) starts
        assert hear(recognizer, speech.chunks(in_stream(0.5, wav_yes(), 1.0))) == [YES]
    finally:
        recognizer.close()


def test_the_child_answers_where_sockets_have_a_default_timeout():
    """rospy sets socket.setdefaulttimeout(60) (hrc_tree.child_process makes its pair blocking)."""
    before = socket.getdefaulttimeout()
    socket.setdefaulttimeout(60.0)
    try:
        recognizer = RecognizerProcess()
    finally:
        socket.setdefaulttimeout(before)
    try:
        assert hear(recognizer, speech.chunks(in_stream(0.5, wav_yes(), 1.0))) == [YES]
        assert recognizer.restarts == 0
    finally:
        recognizer.close()


def test_audio_in_the_wrong_format_is_refused_by_the_caller(child):
    with pytest.raises(ValueError, match="int16"):
        child.feed(np.zeros(160, dtype=np.float32))
    assert child.restarts == 0


def test_the_event_queue_keeps_at_most_its_backlog_of_audio_and_every_other_event_in_order():
    events = _Events(backlog=3 * 1600)                 # three 0.1 s chunks
    chunk = np.zeros(1600, dtype=np.int16).tobytes()
    events.put(("say", "shall i take the cup"))
    for n in range(1, 4):
        events.put(("chunk", n, chunk))
    events.put(("reset", 1, False))
    for n in range(4, 9):                              # two more than fit: 1 and 2 go, then 3 and 4
        events.put(("chunk", n, chunk))
    events.put(("say", ""))
    events.put(("chunk", 9, chunk))
    assert events.dropped == 6
    assert [e[:3] if e[0] == "gap" else e[:2] for e in (events.get() for _ in range(7))] == [
        ("say", "shall i take the cup"), ("gap", 3, 4800), ("reset", 1), ("gap", 6, 4800),
        ("chunk", 7), ("chunk", 8), ("say", "")]
    assert events.get()[:2] == ("chunk", 9)
    events.put(("chunk", 10, chunk))                    # taken ones no longer count
    assert events.dropped == 6 and events.get()[:2] == ("chunk", 10)


def test_audio_beyond_the_backlog_while_no_child_runs_is_dropped_and_heard_as_unclear_not_guessed():
    """No child can start (a broken install) while 9 s of audio come, three "yes" in it; the queue
    keeps the last 4.2 s, which begin inside the second "yes": that gap, and the tail of the "yes" it
    cut, are unclear; the third "yes", after a pause, is heard."""
    recognizer = RecognizerProcess(backlog=4.2)
    try:
        recognizer.vocabulary = dialogue.Vocabulary(yes=("yes",), no=("xyzzyq",), fillers=())
        os.kill(recognizer.pid, signal.SIGKILL)
        deadline = time.monotonic() + 30.0
        while not recognizer.failed_starts and time.monotonic() < deadline:
            time.sleep(0.05)
        yes = wav_yes()
        stream = speech.chunks(in_stream(2.0, yes, 1.5, yes, 1.5, yes, 1.5))
        for c in stream:
            recognizer.feed(c)
        kept = 4.2 * RATE - len(stream[-1])              # (the last chunk is short)
        dropped = len(stream) - 1 - int(kept // 1600)
        assert recognizer.dropped_chunks == dropped
        cut = 0.1 * dropped - 2.0 - len(yes) / RATE - 1.5            # s into the second "yes"
        assert 0.05 < cut < len(yes) / RATE - 0.2, cut
        recognizer.vocabulary = dialogue.DEFAULT_VOCABULARY
        assert recognizer.wait(60.0)
        heard = recognizer.results()
        assert heard[0].gap == pytest.approx(0.1 * dropped) and heard[0].recognition.words == speech.UNCLEAR
        assert heard[0].recognition.rejected == "gap"
        assert [h.recognition.answer for h in heard[1:]] in ([None, YES], [YES]), heard
        assert heard[-1].gap == 0.0 and heard[-1].chunk >= 66, heard        # the third "yes" (from 6.65 s)
    finally:
        recognizer.close()


def test_the_utterance_a_gap_cut_into_is_unclear_in_a_child_that_heard_the_audio_before():
    """A child that reads too slowly (here: stopped, shorter than hang_timeout) while 17 s come:
    the socket takes some, the queue keeps the last 4.45 s, which begin 0.2 s into a "yes". A child
    that knows the room would hear the rest of it as a yes; it is unclear, and the next one is heard."""
    recognizer = RecognizerProcess(backlog=4.5)
    try:
        yes = wav_yes()
        recognizer.feed(in_stream(1.0))
        assert recognizer.wait(30.0)                      # it knows the room's noise
        stream = speech.chunks(in_stream(12.0, yes, 1.5, yes, 1.5))
        kept = len(stream[-1]) + (4.5 * RATE - len(stream[-1])) // 1600 * 1600     # whole chunks
        cut = len(yes) / RATE - (kept - len(yes)) / RATE + 3.0        # s into the first "yes": the kept audio
        assert 0.15 < cut < 0.3, cut
        pause(recognizer)
        for c in stream:
            recognizer.feed(c)
        resume(recognizer)
        assert recognizer.wait(60.0) and recognizer.restarts == 0
        heard = recognizer.results()
        assert recognizer.dropped_chunks > 0 and heard[0].gap > 0.0
        assert [(h.recognition.words, h.recognition.answer, h.recognition.rejected) for h in heard[1:]] == \
            [(speech.UNCLEAR, None, "gap"), ("yes", YES, "")], heard
    finally:
        recognizer.close()
