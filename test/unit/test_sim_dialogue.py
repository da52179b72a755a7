"""The simulated dialogue of the dry run and of human_script: the robot's real Negotiator (its
retries, its OR question, its follow-up) with simulated speech, and the person's answers planned
once per issue (SimPerson.hear_issue / answer / on_resolution)."""

from conftest import config_path
from hrc_tree import simulated
from hrc_tree.common import LineKind
from hrc_tree.dialogue import DialogueConfig, Line, Resolve
from hrc_tree.engine import Issue, ObjectObservation, Resolution
from hrc_tree.task_file import load_tree

CUP = Issue("robot-1", "cup", "cup", "cup", "cup", ("robot", "human"))
RIVALS = Issue("robot-2", "cup", "cup", "teapot", "teapot", ("robot", "human"))
TALK = simulated.TalkConfig(question_time=2.0, reply_time=1.0)


class Person:
    """Says its words in turn to each question (duck-types SimPerson's side of the protocol)."""

    def __init__(self, *words):
        self.words = list(words)
        self.heard = []

    def hear_issue(self, issue):
        self.heard.append(issue.id)

    def answer(self, issue_id):
        return self.words.pop(0) if self.words else ""


def run(talk, until, step=0.05):
    out = []
    t = 0.0
    while t <= until:
        out.extend((round(t, 2), o) for o in talk.update(round(t, 2)))
        t += step
    return out


def questions(out):
    return [(t, o.text) for t, o in out if isinstance(o, Line) and o.kind == LineKind.QUESTION]


def resolutions(out):
    return [o.resolution for _, o in out if isinstance(o, Resolve)]


def test_silence_is_asked_again_as_often_as_the_dialogue_config_says_then_the_robot_yields():
    talk = simulated.SimDialogue(TALK, DialogueConfig(answer_timeout=3.0, retries=2))
    talk.ask(CUP, 0.0)
    out = run(talk, 30.0)
    assert len(questions(out)) == 3                              # asked, then twice again
    assert resolutions(out) == [Resolution("robot-1", "cup", "human", "")]


def test_a_person_answers_after_the_question_and_is_heard_by_the_negotiator():
    person = Person("", "yes")                                   # silence, then yes when asked again
    talk = simulated.SimDialogue(TALK, DialogueConfig(answer_timeout=3.0, retries=1), person)
    talk.ask(CUP, 0.0)
    talk.ask(CUP, 0.5)                                           # published again while open: once
    out = run(talk, 20.0)
    assert person.heard == ["robot-1"]
    (t1, _), (t2, _) = questions(out)
    heard = [(t, o.text) for t, o in out if isinstance(o, Line) and o.kind == LineKind.HEARD]
    assert heard == [(t2 + TALK.question_time + TALK.reply_time, "yes")]
    assert t2 >= t1 + TALK.question_time + 3.0 - 0.05             # after the question and the silence
    assert resolutions(out) == [Resolution("robot-1", "cup", "robot", "yes")]


def test_an_or_collision_is_asked_with_the_robots_other_object():
    talk = simulated.SimDialogue(TALK, DialogueConfig(), Person("yes"))
    talk.ask(RIVALS, 0.0)
    out = run(talk, 10.0)
    (_, text), = questions(out)
    assert "grab the teapot" in text and "the cup instead" in text


def test_after_a_no_the_person_leaving_the_object_is_asked_the_follow_up():
    talk = simulated.SimDialogue(TALK, DialogueConfig(follow_up_timeout=4.0), Person("no", "yes"))
    talk.ask(CUP, 0.0)
    out = run(talk, 5.0)
    assert resolutions(out) == [Resolution("robot-1", "cup", "human", "no")]
    talk.see([ObjectObservation("cup", 0.0, False, False)], 5.0)   # the hand went away
    out = run(talk, 20.0)
    follow_ups = [o.text for _, o in out if isinstance(o, Line) and o.kind == LineKind.FOLLOW_UP]
    assert follow_ups == ["Should I place the cup?"]
    assert resolutions(out) == [Resolution("robot-1", "cup", "robot", "yes")]


def test_the_person_plans_its_answers_once_per_issue_and_forgets_them_when_settled():
    tree = load_tree(config_path("tea_table.yaml"))
    world = simulated.World(tree)
    step = simulated.Step("cup", ("maybe", "no"))
    person = simulated.SimPerson("human", simulated.PersonConfig(), world, [step], None, [])
    person.update(0.0, 0.0)
    person.hear_issue(CUP)
    person.hear_issue(CUP)
    assert person.still == {"robot-1"}                           # listening: standing still
    assert [person.answer("robot-1") for _ in range(3)] == ["maybe", "no", "no"]   # the last one again
    person.on_resolution(Resolution("robot-1", "cup", "human", "no"), 1.0)
    assert not person.still and person.answer("robot-1") == ""
    person.hear_issue(CUP)                                       # the open issue's last publication
    assert not person.still and person.answer("robot-1") == ""
    person.hear_issue(RIVALS)                                    # an OR collision: listening too
    assert person.still == {"robot-2"} and person.answer("robot-2") == "maybe"
