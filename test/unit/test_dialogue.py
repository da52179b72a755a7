"""The collision dialogue: the lines, the answer vocabulary, the Negotiator state machine, its config."""

import os
from dataclasses import replace

import pytest
import yaml

from conftest import config_path
from hrc_tree import dialogue
from hrc_tree.dialogue import (NO, YES, DialogueConfig, Hold, Line, Listen, Negotiator, Resolve, Say,
                               classify)
from hrc_tree.common import LineKind
from hrc_tree.engine import Issue, Resolution
from hrc_tree.tree import TreeError

CUP = Issue("robot-1", "cup", "cup", "cup", "cup", ("robot", "human"))
APPLE = Issue("robot-2", "apple", "apple", "apple", "apple", ("robot", "human"))
RIVALS = Issue("robot-3", "cup", "cup", "teapot", "teapot", ("robot", "human"))   # an OR collision
QUESTION = "It appears that you are going to grab the cup. Should I grab the cup?"
CONFIG = DialogueConfig(answer_timeout=5.0, follow_up_timeout=10.0, retries=1, speech_timeout=15.0)


def said(actions):
    return [a.text for a in actions if isinstance(a, Say)]


def resolutions(actions):
    return [a.resolution for a in actions if isinstance(a, Resolve)]


def asked(negotiator, issue, t=0.0, speech=3.0):
    """Raise `issue` at t; the question takes `speech` s to say. The actions of both ticks."""
    negotiator.on_issue(issue, t)
    out = negotiator.tick(t)
    negotiator.on_speech_done(t + speech)
    return out + negotiator.tick(t + speech)


def answered(negotiator, words, t):
    negotiator.on_heard(words, t)
    return negotiator.tick(t)


# --------------------------------------------------------------------------- lines and words


def test_the_papers_lines_and_the_dry_runs_calls_are_unchanged():
    assert dialogue.question("cup") == QUESTION
    assert dialogue.reply(YES, "cup") == "Alright I will place the cup."
    assert dialogue.reply(NO, "cup") == "Okay, then please place the cup. Thank you."
    assert dialogue.yield_line("cup") == "I did not understand. I will leave the cup to you."


@pytest.mark.parametrize("words,answer", [
    ("yes", YES), ("Yeah!", YES), ("yep", YES), ("sure", YES), ("go ahead", YES), ("Yes, go ahead", YES),
    ("no", NO), ("Nope.", NO), ("don't", NO), ("I will", NO), ("I'll do it", NO), ("no, I'll do it", NO),
    ("banana", None), ("", None), ("yes no", None), ("know", None), ("go", None), ("<unclear>", None)])
def test_classify_reads_the_documented_vocabulary_only(words, answer):
    assert classify(words) == answer


# --------------------------------------------------------------------------- one question


def test_yes_gives_the_object_to_the_robot_and_releases_its_hold():
    n = Negotiator(CONFIG)
    n.on_issue(CUP, 0.0)
    assert n.tick(0.0) == [Hold("cup", True, "robot"), Say(QUESTION),
                           Line(0.0, "robot", LineKind.QUESTION, QUESTION, "robot-1"),
                           Listen(True)]                     # barge-in: listening while it asks
    assert n.tick(2.0) == []
    n.on_speech_done(3.0)
    assert n.tick(3.0) == []
    assert answered(n, "yes", 4.2) == [
        Line(4.2, "human", LineKind.HEARD, "yes", "robot-1"), Listen(False),
        Resolve(Resolution("robot-1", "cup", "robot", "yes")), Hold("cup", False, "robot"),
        Say("Alright I will place the cup."), Line(4.2, "robot", LineKind.SAID, "Alright I will place the cup.",
                                                   "robot-1")]
    n.on_speech_done(5.5)
    assert n.tick(5.5) == [] and not n.busy


def test_no_gives_the_object_to_the_human_and_keeps_the_robot_held_for_the_engines_cancel():
    n = Negotiator(CONFIG)
    asked(n, CUP)
    out = answered(n, "nope", 4.0)
    assert resolutions(out) == [Resolution("robot-1", "cup", "human", "nope")]
    assert said(out) == ["Okay, then please place the cup. Thank you."]
    assert not [a for a in out if isinstance(a, Hold)]


def test_words_that_are_neither_ask_again_then_a_yes_counts():
    n = Negotiator(CONFIG)
    asked(n, CUP)
    out = answered(n, "banana", 4.0)
    assert said(out) == [QUESTION] and not resolutions(out)
    assert out[-4:] == [Listen(False), Say(QUESTION), Line(4.0, "robot", LineKind.QUESTION, QUESTION, "robot-1"),
                        Listen(True)]
    n.on_speech_done(7.0)
    assert n.tick(7.0) == []
    assert resolutions(answered(n, "yes", 8.0)) == [Resolution("robot-1", "cup", "robot", "yes")]


def test_garbled_twice_yields_to_the_person_saying_it_did_not_understand():
    n = Negotiator(CONFIG)
    asked(n, CUP)
    answered(n, "banana", 4.0)
    n.on_speech_done(7.0)
    n.tick(7.0)
    out = answered(n, "maybe", 8.0)
    assert said(out) == ["I did not understand. I will leave the cup to you."]
    assert resolutions(out) == [Resolution("robot-1", "cup", "human", "maybe")]


def test_silence_twice_asks_once_more_then_yields_to_the_person():
    n = Negotiator(CONFIG)
    asked(n, CUP)                                            # said by t=3: the answer is due by t=8
    assert n.tick(7.9) == []
    out = n.tick(8.0)
    assert said(out) == [QUESTION] and Listen(False) in out and not resolutions(out)
    n.on_speech_done(11.0)
    n.tick(11.0)
    assert n.tick(15.9) == []
    out = n.tick(16.0)
    assert said(out) == ["I did not hear an answer. I will leave the cup to you."]
    assert resolutions(out) == [Resolution("robot-1", "cup", "human", "")]


def test_retries_zero_yields_at_the_first_silence():
    n = Negotiator(DialogueConfig(retries=0))
    asked(n, CUP)
    assert resolutions(n.tick(8.0)) == [Resolution("robot-1", "cup", "human", "")]


def test_a_clear_answer_given_while_the_question_is_being_said_counts_at_once():
    n = Negotiator(CONFIG)
    n.on_issue(CUP, 0.0)
    n.tick(0.0)
    out = answered(n, "yes please", 2.5)
    assert resolutions(out) == [Resolution("robot-1", "cup", "robot", "yes please")]
    assert said(out) == ["Alright I will place the cup."]    # said after the question
    n.on_speech_done(3.0)                                    # the question
    n.on_issue(APPLE, 3.5)
    assert said(n.tick(3.5)) == []                           # the reply is still being said
    n.on_speech_done(4.5)                                    # the reply
    assert said(n.tick(4.5)) == ["It appears that you are going to grab the apple. Should I grab the apple?"]


def test_while_the_robot_asks_unclear_words_and_its_own_words_are_ignored():
    n = Negotiator(CONFIG)
    n.on_issue(CUP, 0.0)
    n.tick(0.0)
    # not asked again
    assert answered(n, "banana", 1.0) == [Line(1.0, "human", LineKind.HEARD, "banana", "robot-1")]
    out = answered(n, "should I grab the cup", 2.0)
    assert out == [Line(2.0, "human", LineKind.HEARD, "should I grab the cup (the robot's own words: ignored)",
                        "robot-1")]
    n.on_speech_done(3.0)
    assert answered(n, "grab the", 3.4) == [Line(3.4, "human", LineKind.HEARD,
                                                 "grab the (the robot's own words: ignored)", "robot-1")]
    assert said(answered(n, "maybe", 3.5)) == []           # begun while the robot spoke (echo_tail)
    assert said(answered(n, "maybe", 4.0)) == [QUESTION]    # after it: asked again
    n.on_speech_done(7.0)
    assert resolutions(answered(n, "no I'll do it", 8.0)) == [Resolution("robot-1", "cup", "human", "no I'll do it")]


def test_blank_words_are_nothing_heard():
    n = Negotiator(CONFIG)
    asked(n, CUP)
    assert answered(n, "  ", 4.0) == []
    assert resolutions(answered(n, "yes", 4.5)) == [Resolution("robot-1", "cup", "robot", "yes")]


def test_words_heard_without_a_question_are_logged_and_ignored():
    n = Negotiator(CONFIG)
    assert answered(n, "yes", 1.0) == [Line(1.0, "human", LineKind.HEARD, "yes")]


def test_a_tts_that_never_reports_the_end_of_a_line_is_timed_out():
    n = Negotiator(CONFIG)
    n.on_issue(CUP, 0.0)
    n.tick(0.0)
    assert n.tick(14.9) == []
    assert n.tick(15.0) == []
    assert said(n.tick(20.0)) == [QUESTION]                 # no answer 5 s after the timed-out line


def test_an_issue_delivered_twice_is_asked_once():
    n = Negotiator(CONFIG)
    asked(n, CUP)
    n.on_issue(CUP, 3.5)
    assert n.tick(3.5) == []
    answered(n, "yes", 4.0)
    n.on_speech_done(5.0)
    assert n.tick(5.0) == [] and not n.busy


def test_an_issue_without_a_robot_and_a_human_is_refused():
    with pytest.raises(ValueError, match="robot-1"):
        Negotiator().on_issue(Issue("robot-1", "cup", "cup", "cup", "cup", ("robot",)), 0.0)


def test_the_readable_lines_carry_the_time_who_spoke_and_whether_it_was_a_question():
    assert Line(12.3, "robot", LineKind.SAID, "Hello.").readable == "[12.30] robot says: Hello."
    assert Line(12.4, "robot", LineKind.QUESTION, "Should I?", "robot-1").readable == "[12.40] robot asks: Should I?"
    assert Line(13.1, "human", LineKind.HEARD, "yes").readable == "[13.10] heard from human: yes"


# --------------------------------------------------------------------------- two issues


def test_a_second_issue_is_held_at_once_and_asked_when_the_first_has_been_answered():
    n = Negotiator(CONFIG)
    asked(n, CUP)
    n.on_issue(APPLE, 3.5)
    out = n.tick(3.5)
    assert out == [Hold("apple", True, "robot")]            # held, not asked: one question at a time
    out = answered(n, "yes", 4.0)
    assert said(out) == ["Alright I will place the cup."]
    assert n.tick(4.5) == []                                 # the reply is still being said
    n.on_speech_done(5.0)
    out = n.tick(5.0)
    assert said(out) == ["It appears that you are going to grab the apple. Should I grab the apple?"]
    n.on_speech_done(8.0)
    assert n.tick(8.0) == []
    out = answered(n, "I'll do it", 9.0)
    assert resolutions(out) == [Resolution("robot-2", "apple", "human", "I'll do it")]


# --------------------------------------------------------------------------- OR collisions


def test_an_or_collision_names_what_the_person_and_the_robot_are_going_for():
    n = Negotiator(CONFIG)
    out = asked(n, RIVALS)
    assert said(out) == ["It appears that you are going to grab the teapot. Should I grab the cup instead?"]
    assert said(answered(n, "yes", 4.0)) == ["Alright I will place the cup."]
    n = Negotiator(CONFIG)
    asked(n, RIVALS)
    out = answered(n, "no", 4.0)
    assert said(out) == ["Okay, then please place the teapot. Thank you."]
    assert resolutions(out) == [Resolution("robot-3", "cup", "human", "no")]


# --------------------------------------------------------------------------- the follow-up after a 'no'


def said_no(n, issue=CUP, statuses=(("cup", True, False),)):
    """The person was going for the object (statuses before the question), then said 'no' at t=4."""
    for obj, started, done in statuses:
        n.on_object_status(obj, started, done, 0.0)
    asked(n, issue)
    answered(n, "no", 4.0)
    n.on_speech_done(6.0)
    assert n.tick(6.0) == []


def test_after_a_no_the_robot_offers_to_place_an_object_the_person_left_alone():
    n = Negotiator(CONFIG)
    said_no(n)
    n.on_object_status("cup", False, False, 7.0)             # the hand went away: the clock starts
    assert n.tick(16.9) == []
    out = n.tick(17.0)
    assert said(out) == ["Should I place the cup?"] and not resolutions(out)
    n.on_speech_done(18.0)
    assert n.tick(18.0) == []
    out = answered(n, "yes", 19.0)
    assert resolutions(out) == [Resolution("robot-1", "cup", "robot", "yes")]
    assert said(out) == ["Alright I will place the cup."]
    n.on_speech_done(20.0)
    assert n.tick(60.0) == [] and not n.busy                 # asked once


def test_the_follow_up_question_is_a_line_of_its_own_kind_for_its_issue():
    n = Negotiator(CONFIG)
    said_no(n)
    n.on_object_status("cup", False, False, 7.0)
    lines = [a for a in n.tick(17.0) if isinstance(a, Line)]
    assert [(line.kind, line.issue_id, line.text) for line in lines] == [
        (LineKind.FOLLOW_UP, "robot-1", "Should I place the cup?")]


def test_the_follow_up_clock_restarts_when_the_person_takes_the_object_up_again():
    n = Negotiator(CONFIG)
    said_no(n)
    n.on_object_status("cup", False, False, 7.0)
    n.on_object_status("cup", True, False, 12.0)             # back on it: no question
    assert n.tick(30.0) == []
    n.on_object_status("cup", False, False, 31.0)            # and away again
    assert n.tick(40.9) == []
    assert said(n.tick(41.0)) == ["Should I place the cup?"]


def test_no_follow_up_when_the_person_places_the_object():
    n = Negotiator(CONFIG)
    said_no(n)
    n.on_object_status("cup", True, True, 9.0)
    n.on_object_status("cup", False, True, 9.1)
    assert n.tick(100.0) == [] and not n.busy


def test_without_any_status_the_follow_up_clock_runs_from_the_no():
    n = Negotiator(CONFIG)
    said_no(n, statuses=())
    assert n.tick(13.9) == []
    assert said(n.tick(14.0)) == ["Should I place the cup?"]


def test_a_no_to_the_follow_up_leaves_the_object_to_the_person():
    n = Negotiator(CONFIG)
    said_no(n, statuses=())
    n.tick(14.0)
    n.on_speech_done(15.0)
    n.tick(15.0)
    out = answered(n, "no", 16.0)
    assert said(out) == ["Okay, I will leave the cup to you."] and not resolutions(out)


def test_silence_to_the_follow_up_leaves_the_object_to_the_person_without_a_resolution():
    n = Negotiator(CONFIG)
    said_no(n, statuses=())
    n.tick(14.0)
    n.on_speech_done(15.0)
    n.tick(15.0)
    assert said(n.tick(20.0)) == ["Should I place the cup?"]
    n.on_speech_done(21.0)
    n.tick(21.0)
    out = n.tick(26.0)
    assert said(out) == ["Okay, I will leave the cup to you."] and not resolutions(out)


def test_the_follow_up_is_dropped_when_the_person_starts_the_object_while_being_asked():
    n = Negotiator(CONFIG)
    said_no(n, statuses=())
    n.tick(14.0)
    n.on_object_status("cup", True, False, 14.5)
    n.on_speech_done(15.0)
    assert n.tick(15.0) == [Listen(False)] and not n.busy    # no listening for an answer


def test_the_follow_up_waits_behind_an_issue():
    n = Negotiator(CONFIG)
    said_no(n, statuses=())
    n.on_issue(APPLE, 13.0)
    out = n.tick(14.0)
    assert said(out) == ["It appears that you are going to grab the apple. Should I grab the apple?"]
    n.on_speech_done(17.0)
    n.tick(17.0)
    answered(n, "yes", 18.0)
    n.on_speech_done(19.0)
    assert said(n.tick(19.0)) == ["Should I place the cup?"]


def test_the_follow_up_after_an_or_collision_offers_the_robots_object():
    n = Negotiator(CONFIG)
    said_no(n, RIVALS, statuses=(("teapot", True, False),))
    n.on_object_status("teapot", False, False, 7.0)
    assert said(n.tick(17.0)) == ["Should I place the cup instead?"]
    n.on_speech_done(18.0)
    n.tick(18.0)
    assert resolutions(answered(n, "sure", 19.0)) == [Resolution("robot-3", "cup", "robot", "sure")]


def test_the_follow_up_can_be_switched_off():
    n = Negotiator(DialogueConfig(follow_up=False))
    said_no(n, statuses=())
    assert n.tick(100.0) == []


# --------------------------------------------------------------------------- config file


def test_the_shipped_config_holds_the_defaults_and_natural_answers():
    shipped = dialogue.load_config(config_path("dialogue.yaml"))
    assert replace(shipped, answers=dialogue.DEFAULT_VOCABULARY) == DialogueConfig()
    answers = shipped.answers
    assert len(answers.yes) >= 50 and len(answers.no) >= 50 and not answers.problems()
    assert set(dialogue.YES_WORDS) <= set(answers.yes) and set(dialogue.NO_WORDS) <= set(answers.no)
    for words in ("okay yes", "um, yeah", "yes please", "yeah sure", "sure, go ahead", "yes you can",
                  "go for it", "please do"):
        assert classify(words, answers) == YES, words
    for words in ("no thanks", "no, I'll do it", "I'll do it", "I've got it", "leave it", "let me",
                  "no no", "nope", "don't"):
        assert classify(words, answers) == NO, words
    assert os.path.realpath(dialogue.default_config_path()) == os.path.realpath(config_path("dialogue.yaml"))


@pytest.mark.parametrize("text,where", [
    ("answer_timout: 3", "answer_timout: unknown key"),
    ("answer_timeout: -1", "answer_timeout: expected a number > 0"),
    ("retries: 1.5", "retries: expected a whole number"),
    ("follow_up: 1", "follow_up: expected true or false"),
    ("asr: {end_silence: fast}", "asr/end_silence: expected a finite number"),
    ("asr: {live: true}", "asr/live: unknown key"),            # (gone: the grammars take the whole utterance)
    ("tts: {voice: ''}", "tts/voice: expected a non-empty string"),
    ("tts: 3", "tts: expected a mapping"),
    ("[1, 2]", "expected a mapping"),
    ("answers: {no: ['nope', 5]}", "answers/no[1]: expected a phrasing (a string), got 5"),
    ("asr: {min_speech: 6, max_speech: 5}", "asr/min_speech: 6 s is not shorter than asr/max_speech (5 s)"),
])
def test_config_mistakes_name_the_file_and_the_key(tmp_path, text, where):
    path = tmp_path / "dialogue.yaml"
    path.write_text(text + "\n")
    with pytest.raises(TreeError) as err:
        dialogue.load_config(str(path))
    assert str(err.value).startswith(str(path)) and where in str(err.value)


def test_a_partial_config_keeps_the_other_defaults(tmp_path):
    path = tmp_path / "dialogue.yaml"
    path.write_text("answer_timeout: 8\nasr: {end_silence: 0.3}\n")
    config = dialogue.load_config(str(path))
    assert config.answer_timeout == 8.0 and config.asr.end_silence == 0.3
    assert config.asr.yes_margin == DialogueConfig().asr.yes_margin and config.tts == DialogueConfig().tts


@pytest.mark.parametrize("answers,why", [
    ({"yes": ["of course"], "no": ["of course not"]}, "the yes phrasing 'of course' starts the no phrasing"),
    ({"yes": ["take it"], "no": ["i'll take it"]}, "the yes phrasing 'take it' ends the no phrasing"),
    ({"yes": ["why not"], "no": ["no"]}, "the yes phrasing 'why not' holds a negation (not)"),
    ({"yes": ["sure"], "no": ["sure"]}, "'sure' is both a yes phrasing and a no phrasing"),
    ({"yes": ["yes", ""], "no": ["no"]}, "yes: a phrasing without words"),
])
def test_an_unsafe_list_of_answers_is_refused_naming_the_phrasing(tmp_path, answers, why):
    path = tmp_path / "dialogue.yaml"
    path.write_text(yaml.safe_dump({"answers": answers}))
    with pytest.raises(TreeError) as err:
        dialogue.load_config(str(path))
    assert str(err.value).startswith(str(path)) and why in str(err.value)
    assert str(err.value).count(why) == 1 and "'' starts" not in str(err.value)     # said once, not per phrasing
