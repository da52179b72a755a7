"""hrc_tree/DialogueEvent: a dialogue line's fields travel as they are, its kinds are LineKind's."""

import pytest

from hrc_tree.common import LineKind
from hrc_tree.dialogue import Line

rospy = pytest.importorskip("rospy")
convert = pytest.importorskip("hrc_tree.ros.convert")
msg = pytest.importorskip("hrc_tree.msg")


def test_the_message_constants_are_the_line_kinds():
    constants = {msg.DialogueEvent.QUESTION, msg.DialogueEvent.FOLLOW_UP, msg.DialogueEvent.SAID,
                 msg.DialogueEvent.HEARD, msg.DialogueEvent.ANSWER}
    assert constants == {kind.value for kind in LineKind}


def test_a_line_becomes_a_message_with_its_stamp_issue_and_kind_and_reads_back_the_same():
    line = Line(12.5, "robot", LineKind.FOLLOW_UP, "Should I place the cup?", "robot-3")
    event = convert.dialogue_event_msg(line)
    assert (event.issue_id, event.speaker, event.kind, event.text) == (
        "robot-3", "robot", "follow_up", "Should I place the cup?")
    assert event.header.stamp.to_sec() == pytest.approx(12.5)
    assert line.readable == "[12.50] robot asks: Should I place the cup?"
