"""Speech adapters: resampling, WAV parsing, TTS processes, end-of-utterance detection, and the yes/no
recogniser on answers synthesised by espeak-ng (several voices, speeds and pitches, clean and noisy)."""

import io
import random
import shutil
import stat
import struct
import sys
import time

import numpy as np
import pytest

from hrc_tree import speech
from hrc_tree import dialogue
from hrc_tree.dialogue import NO, NO_WORDS, YES, YES_WORDS, ASRConfig, Negotiator, Resolve
from hrc_tree.engine import Issue

ESPEAK = shutil.which("espeak-ng")
NO_ESPEAK = "espeak-ng is not installed (apt-get install espeak-ng)"
needs_espeak = pytest.mark.skipif(ESPEAK is None, reason=NO_ESPEAK)
VOICES = ("en", "en-us", "en-gb", "en+f3", "en+m3")
RATE = speech.RATE


def tone(seconds, freq=440.0, amplitude=8000.0, rate=RATE):
    t = np.arange(int(seconds * rate)) / rate
    return amplitude * np.sin(2 * np.pi * freq * t)


def pcm(x):
    return np.clip(np.round(x), -32768, 32767).astype(np.int16)


def stream(*parts, noise=30.0, seed=0):
    """Concatenated float parts (silence: a number of seconds) with white noise of std `noise`."""
    x = np.concatenate([np.zeros(int(p * RATE)) if isinstance(p, (int, float)) else p for p in parts])
    return pcm(x + np.random.default_rng(seed).normal(0.0, noise, len(x)))


# --------------------------------------------------------------------------- audio helpers


def test_resampling_keeps_a_tone_and_removes_what_the_new_rate_cannot_carry():
    src = 22050
    kept = speech.resample(pcm(tone(1.0, 1000.0, rate=src)), src, RATE)
    assert len(kept) == RATE
    expected = tone(1.0, 1000.0)
    middle = slice(1000, RATE - 1000)                 # away from the edges of the filter
    assert np.max(np.abs(kept[middle] - expected[middle])) < 0.01 * 8000
    aliased = speech.resample(pcm(tone(1.0, 10000.0, rate=src)), src, RATE)
    assert np.sqrt(np.mean(aliased[middle].astype(float) ** 2)) < 0.01 * 8000 / np.sqrt(2)  # < -40 dB
    same = pcm(tone(0.1))
    assert np.array_equal(speech.resample(same, RATE, RATE), same)


def test_a_wav_from_a_pipe_with_a_wrong_data_size_is_read_to_its_end():
    samples = pcm(tone(0.05))
    header = b"RIFF" + struct.pack("<I", 0xFFFFFFFF) + b"WAVE" + b"fmt " + struct.pack(
        "<IHHIIHH", 16, 1, 1, 22050, 44100, 2, 16) + b"data" + struct.pack("<I", 0xFFFFFFFF)
    out, rate = speech.parse_wav(header + samples.tobytes())
    assert rate == 22050 and np.array_equal(out, samples)
    with pytest.raises(speech.SpeechError, match="not a WAV"):
        speech.parse_wav(b"hello")


def test_chunks_cut_a_stream_as_an_audio_topic_does():
    parts = speech.chunks(np.zeros(3500, dtype=np.int16), 0.1)
    assert [len(p) for p in parts] == [1600, 1600, 300]


# --------------------------------------------------------------------------- speech out


def test_print_tts_prints_and_each_line_counts_as_said():
    out = io.StringIO()
    tts = speech.PrintTTS(out)
    tts.say("Hello.")
    assert out.getvalue() == "robot says: Hello.\n"
    assert tts.poll() == 1 and tts.poll() == 0


def test_a_missing_espeak_binary_is_a_clear_error():
    with pytest.raises(speech.SpeechError, match="espeak-ng-nowhere not found on PATH.*~tts none"):
        speech.EspeakTTS(binary="espeak-ng-nowhere")


def fake_espeak(tmp_path, body):
    path = tmp_path / "fake-espeak"
    path.write_text("#!/bin/sh\n" + body + "\n")
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


@pytest.mark.skipif(sys.platform == "win32", reason="a shell script stands in for espeak-ng")
def test_espeak_tts_speaks_in_the_background_one_line_after_the_other(tmp_path):
    tts = speech.EspeakTTS(binary=fake_espeak(tmp_path, "sleep 0.2"))
    start = time.monotonic()
    tts.say("one")
    tts.say("two")
    assert time.monotonic() - start < 0.15 and tts.busy
    said, deadline = 0, time.monotonic() + 5
    while said < 2 and time.monotonic() < deadline:
        said += tts.poll()
        time.sleep(0.02)
    assert said == 2 and not tts.busy
    assert time.monotonic() - start >= 0.4                   # the two lines one after the other


def test_a_failing_espeak_run_counts_as_said_with_a_warning(tmp_path):
    warnings = []
    tts = speech.EspeakTTS(binary=fake_espeak(tmp_path, "echo 'no audio device' >&2; exit 3"),
                           warn=warnings.append)
    tts.say("Hello.")
    deadline = time.monotonic() + 5
    while not tts.poll() and time.monotonic() < deadline:
        time.sleep(0.02)
    assert warnings == ["espeak-ng exited with status 3: no audio device"]


# --------------------------------------------------------------------------- end of utterance


def test_the_endpointer_finds_one_utterance_with_its_pre_roll_and_ending_silence():
    config = ASRConfig()
    ep = speech.EnergyEndpointer(config)
    audio = stream(0.5, tone(0.4), 1.0)
    found = [u for c in speech.chunks(audio) for u in ep.push(c)]
    assert len(found) == 1
    seconds = len(found[0]) / RATE
    assert abs(seconds - (config.pre_roll + 0.4 + config.end_silence)) <= 0.015
    assert not ep.in_speech


def test_the_endpointer_drops_clicks_and_flushes_an_unfinished_utterance():
    ep = speech.EnergyEndpointer(ASRConfig())
    assert [u for c in speech.chunks(stream(0.5, tone(0.05), 0.5)) for u in ep.push(c)] == []
    for c in speech.chunks(stream(0.3, tone(0.5), seed=1)):
        assert ep.push(c) == []
    assert ep.in_speech
    assert ep.flush() is not None and not ep.in_speech


def test_the_endpointer_follows_a_louder_room_noise():
    ep = speech.EnergyEndpointer(ASRConfig(max_speech=1.0))
    quiet = speech.chunks(stream(1.0, noise=30.0))
    loud = speech.chunks(stream(3.0, noise=600.0, seed=2))
    for c in quiet + loud:                     # the step up is cut at max_speech and then learnt
        ep.push(c)
    after = [u for c in speech.chunks(stream(0.5, tone(0.4, amplitude=20000.0), 1.0, noise=600.0, seed=3))
             for u in ep.push(c)]
    assert len(after) == 1


# --------------------------------------------------------------------------- the recogniser


@pytest.fixture(scope="module")
def recognizer():
    return speech.YesNoRecognizer()


@pytest.fixture(scope="module")
def answers():
    """Every answer phrase in five voices at seeded speeds (130-200 wpm) and pitches (30-70)."""
    if ESPEAK is None:
        pytest.skip(NO_ESPEAK)
    rng = random.Random(7)
    out = []
    for text in YES_WORDS + NO_WORDS:
        for voice in VOICES:
            speed, pitch = rng.randint(130, 200), rng.randint(30, 70)
            out.append((text, voice, speed, pitch, speech.synthesize(text, voice, speed, pitch)))
    return out


def in_stream(clip, snr_db, rng):
    """The clip between 0.5 s and 1.5 s of silence, or of white noise `snr_db` below the clip."""
    x = np.concatenate([np.zeros(RATE // 2), clip.astype(float), np.zeros(3 * RATE // 2)])
    if snr_db is not None:
        x += rng.normal(0.0, np.sqrt(np.mean(clip.astype(float) ** 2) / 10 ** (snr_db / 10)), len(x))
    return pcm(x)


@needs_espeak
def test_synthesized_speech_is_16khz_and_trimmed_to_the_words():
    clip = speech.synthesize("go ahead", "en-us", 160, 50)
    assert clip.dtype == np.int16 and 0.3 < len(clip) / RATE < 1.0
    assert np.abs(clip[:80]).max() > 0 and np.abs(clip[-80:]).max() > 0


@needs_espeak
def test_the_recognizer_never_hears_yes_for_no_and_gets_the_no_answers_and_a_plain_yes_right(
        recognizer, answers):
    """A yes must beat the no grammar and the phone loop clearly, a no less so (bench/dialogue.py has
    the figures: most unclear answers are yes answers in voice variants and noise)."""
    rng = np.random.default_rng(11)
    results = []
    for text, voice, speed, pitch, clip in answers:
        for snr in (None, 20.0):
            recognizer.reset(noise=True)
            heard = [recognizer.end_of_utterance()
                     for chunk in speech.chunks(in_stream(clip, snr, rng)) if recognizer.feed(chunk)]
            truth = YES if text in YES_WORDS else NO
            got = recognizer.last.answer if len(heard) == 1 else None
            results.append((text, voice, speed, pitch, snr, heard, truth, got))
    assert len(results) >= 40
    misses = [r for r in results if r[-1] != r[-2]]
    assert not [r for r in results if r[-2] == NO and r[-1] == YES], misses
    no_answers = [r for r in results if r[-2] == NO]
    assert sum(r[-1] == NO for r in no_answers) >= 0.9 * len(no_answers), misses
    plain_yes = [r for r in results if r[0] == "yes" and r[1] in ("en-us", "en-gb")]
    assert [r[-1] for r in plain_yes] == [YES] * len(plain_yes), misses


def cut(clip):
    """An utterance as the endpointer cuts it: pre_roll (0.2 s) before the words, end_silence after."""
    return pcm(np.concatenate([np.zeros(RATE // 5), clip.astype(float), np.zeros(RATE // 5)]))


@needs_espeak
def test_decode_takes_one_utterance_whatever_voice_spoke_before_and_steady_noise_is_no_utterance(answers):
    """The grammars normalise each utterance by its own cepstral mean, so a recogniser that has just
    heard other voices decodes an answer as a new one does (no dither: the room noise is in the audio)."""
    noisy = np.random.default_rng(5)
    yes = cut(next(a for a in answers if a[0] == "yes" and a[1] == "en-us")[-1])
    yes = pcm(yes + noisy.normal(0.0, 30.0, len(yes)))
    others = [cut(a[-1]) for a in answers if a[1] != "en-us"][:6]
    config = dialogue.ASRConfig(noise_floor=1e-6)
    fresh, used = speech.YesNoRecognizer(config), speech.YesNoRecognizer(config)
    for other in others:
        used.decode(other)
    assert fresh.decode(yes.tobytes()) == ("yes", YES)
    assert used.decode(yes) == ("yes", YES)
    assert abs(fresh.last.margin - used.last.margin) < 0.1 * fresh.last.margin   # (live: no yes path at all)
    assert not [c for c in speech.chunks(stream(3.0, noise=300.0)) if fresh.feed(c)]    # steady noise: no utterance
    assert fresh.decode(np.zeros(0, dtype=np.int16)) == ("", None)


@needs_espeak
def test_each_confidence_check_can_make_an_answer_unclear_and_names_itself(answers):
    """A yes needs its margin, the phone loop within yes_free, and the margin less the phone loop's
    lead at least yes_score; a no its margin and the phone loop within no_free. Each check just
    above the answer's own figure makes it unclear and is named (bench/dialogue.py counts them);
    just below, the answer stands."""
    free_rein = dict(yes_margin=-1e9, yes_free=1e9, yes_score=-1e9, no_margin=-1e9, no_free=1e9)
    for text, polarity in (("yes", YES), ("i'll do it", NO)):
        clip = cut(next(a for a in answers if a[0] == text and a[1] == "en-us")[-1])
        first = speech.YesNoRecognizer(dialogue.ASRConfig(**free_rein)).recognize(clip)
        assert first.answer == polarity and not first.rejected
        m, f = first.margin, first.free
        if polarity == YES:
            figures = {"yes_margin": (m - 0.5, m + 0.5), "yes_free": (f + 0.5, f - 0.5),
                       "yes_score": (m - f - 0.5, m - f + 0.5)}
        else:
            figures = {"no_margin": (m - 0.5, m + 0.5), "no_free": (f + 0.5, f - 0.5)}
        for key, (passes, fails) in figures.items():
            heard = speech.YesNoRecognizer(dialogue.ASRConfig(**dict(free_rein, **{key: passes}))).recognize(clip)
            assert (heard.answer, heard.rejected) == (polarity, ""), key
            heard = speech.YesNoRecognizer(dialogue.ASRConfig(**dict(free_rein, **{key: fails}))).recognize(clip)
            assert (heard.words, heard.answer, heard.rejected) == (speech.UNCLEAR, None, key)


def test_a_yes_needs_a_no_path_to_beat_and_a_no_needs_none():
    """When the no grammar finds no path, the yes margin is infinite; that is no evidence for a yes
    (on the bench a "no it's mine" in babble came out so as "please go ahead"), so the yes is
    unclear. A no, which yields the object, stands without a yes path."""
    recognizer = speech.YesNoRecognizer()
    assert recognizer._failed_check(YES, float("inf"), 0.0) == "yes_margin"
    assert recognizer._failed_check(YES, recognizer.config.yes_score + 1.0, 0.0) == ""
    assert recognizer._failed_check(NO, float("inf"), 0.0) == ""


@needs_espeak
def test_a_streamed_answer_reaches_a_waiting_negotiator(recognizer, answers):
    clip = next(a for a in answers if a[0] == "i'll do it" and a[1] == "en-gb")[-1]
    negotiator = Negotiator()
    negotiator.on_issue(Issue("robot-1", "cup", "cup", "cup", "cup", ("robot", "human")), 0.0)
    negotiator.tick(0.0)
    negotiator.on_speech_done(0.0)
    negotiator.tick(0.0)
    recognizer.reset(noise=True)
    resolutions = []
    for i, chunk in enumerate(speech.chunks(in_stream(clip, 20.0, np.random.default_rng(3)))):
        if recognizer.feed(chunk):
            negotiator.on_heard(recognizer.end_of_utterance(), 0.1 * (i + 1))
            resolutions += [a.resolution for a in negotiator.tick(0.1 * (i + 1)) if isinstance(a, Resolve)]
    assert [(r.winner, r.heard) for r in resolutions] == [("human", "i'll do it")]
    assert not recognizer.in_speech


@needs_espeak
def test_a_stream_is_decoded_at_the_pause_and_again_when_the_person_speaks_on(monkeypatch):
    """The grammars decode the utterance half of end_silence into a pause; if the pause ends it, that
    decoding is the answer (only the judging is left at the end), else the whole utterance is decoded."""
    recognizer = speech.YesNoRecognizer()
    calls = []
    grammars = recognizer._grammars
    monkeypatch.setattr(recognizer, "_grammars", lambda utterance: calls.append(len(utterance)) or grammars(utterance))
    no, thanks = (speech.synthesize(w, "en-us", 150, 50).astype(float) for w in ("no", "thanks"))
    for parts, words in (((0.5, no, 1.0), "no"), ((0.5, no, 0.15, thanks, 1.0), "no thanks")):
        calls.clear()
        recognizer.reset(noise=True)
        ended = []
        for chunk in speech.chunks(stream(*parts), 0.05):       # a chunk boundary in every pause
            before = len(calls)
            if recognizer.feed(chunk):
                ended.append((before, len(calls), recognizer.end_of_utterance()))
        assert len(ended) == 1 and ended[0][2].endswith(words), (ended, calls)
        # decoded once per pause, before the chunk that ended the utterance: none on it
        assert ended[0][0] == ended[0][1] == len(calls) == (1 if words == "no" else 2), (ended, calls)
    assert calls[0] < calls[1]            # the first pause's decoding was dropped: the person spoke on


def test_audio_in_the_wrong_format_is_refused(recognizer):
    with pytest.raises(ValueError, match="int16"):
        recognizer.feed(np.zeros(160, dtype=np.float32))
    with pytest.raises(ValueError, match="even number of bytes"):
        recognizer.feed(b"\x00\x01\x02")


def test_the_grammar_holds_the_vocabulary_with_fillers_and_the_robots_words():
    text = speech.grammar()
    assert "<answer> = %s | %s;" % (" | ".join(YES_WORDS), " | ".join(NO_WORDS)) in text
    assert "<filler> = %s;" % " | ".join(dialogue.FILLERS) in text and "robot_" not in text
    text = speech.grammar(robot_words=("should", "i"))
    assert "<robot> = robot_should | robot_i;" in text and "[<robot>+] [<filler>] <answer>" in text
    assert "<answer> = %s;" % " | ".join(YES_WORDS) in speech.grammar(polarity=YES)


@needs_espeak
def test_the_robots_question_in_the_microphone_is_not_an_answer_but_a_person_talking_over_it_is(recognizer):
    line = dialogue.question("cup")
    echo = speech.synthesize(line, "en-us", 160, 50).astype(float)
    answer = speech.synthesize("no I'll do it", "en-gb", 150, 40).astype(float)
    recognizer.robot_says(line)
    try:
        heard = []
        for person in (None, answer):
            x = np.concatenate([np.zeros(RATE // 2), 0.5 * echo, np.zeros(RATE)])
            if person is not None:                      # starts 0.5 s before the question ends
                start = RATE // 2 + len(echo) - RATE // 2
                x[start:start + len(person)] += person
            recognizer.reset(noise=True)
            heard.append([(recognizer.end_of_utterance(), recognizer.last.answer, recognizer.last.echo)
                          for c in speech.chunks(pcm(x + np.random.default_rng(2).normal(0, 30, len(x))))
                          if recognizer.feed(c)])
        assert all(answer is None for _, answer, _ in heard[0]), heard[0]     # never a yes or a no
        assert any(echo for _, _, echo in heard[0]), heard[0]                 # seen as the robot's own
        assert [a for _, a, _ in heard[1] if a is not None] == [NO], heard[1]
    finally:
        recognizer.robot_says("")


def test_listen_prints_what_was_heard_the_polarity_and_the_confidence(capsys):
    from conftest import ROOT
    from hrc_tree import cli
    import os
    if ESPEAK is None:
        pytest.skip(NO_ESPEAK)
    assert cli.main(["listen", os.path.join(ROOT, "test", "data", "yes.wav")]) == 0
    out = capsys.readouterr().out
    assert "heard 'yes'" in out and "-> yes" in out and "margin" in out and "phone loop" in out
    assert cli.main(["listen", "/nowhere/x.wav"]) == 2


def test_listen_shows_the_thresholds_of_the_polarity_that_won_even_for_a_yes_without_the_word_yes():
    from hrc_tree import listen
    asr = dialogue.ASRConfig()
    line = listen.describe(1.0, speech.Recognition(speech.UNCLEAR, None, "yep", 1.5, 0.0, "yes_margin", YES), asr)
    assert "(needs %.1f)" % asr.yes_margin in line and "margin - phone loop" in line, line
    line = listen.describe(1.0, speech.Recognition(speech.UNCLEAR, None, "nope", 0.05, 0.0, "no_margin", NO), asr)
    assert "(needs %.1f)" % asr.no_margin in line and "margin - phone loop" not in line, line


def test_listen_names_the_settings_file_and_the_phrasing_of_a_word_the_dictionary_lacks(tmp_path, capsys):
    from conftest import ROOT
    from hrc_tree import cli
    import os
    path = tmp_path / "dialogue.yaml"
    path.write_text("answers: {yes: ['yesss please', 'yes'], no: ['no']}\n")
    assert cli.main(["listen", os.path.join(ROOT, "test", "data", "yes.wav"), "--config", str(path)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "'yesss' (in 'yesss please')" in err and "config/dialogue.yaml" not in err, err


def test_a_voice_espeak_ng_does_not_have_is_an_error_at_start_up():
    if ESPEAK is None:
        pytest.skip(NO_ESPEAK)
    with pytest.raises(speech.SpeechError, match="espeak-ng has no voice 'nonexistentvoice'"):
        speech.EspeakTTS(voice="nonexistentvoice")
    assert not speech.EspeakTTS(voice="en-us+f3").busy
