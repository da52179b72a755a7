"""Incoming messages against what they claim (hrc_tree.ros.checks): senders, issues, answers,
object statuses; each cause of a drop logged once."""

import math

import pytest

rospy = pytest.importorskip("rospy")
msg = pytest.importorskip("hrc_tree.msg")
checks = pytest.importorskip("hrc_tree.ros.checks")

from hrc_tree.tree import build_tree  # noqa: E402

TEA = build_tree(("THEN", "tea", [("AND", "drinks", [("LEAF", "cup"), ("LEAF", "teapot")]),
                                  ("AND", "food", [("LEAF", "apple"), ("LEAF", "burger")])]))
AGENTS = ["robot", "human"]
OBJECTS = {leaf.name: leaf.leaf_object for leaf in TEA.leaves}


def sent(message, caller):
    message._connection_header = {"callerid": caller}
    return message


def issue(**fields):
    base = dict(id="robot-1a2b-1", node="cup", object="cup", other_node="cup", other_object="cup",
                agents=["robot", "human"], kind="collision")
    base.update(fields)
    return msg.Issue(**base)


@pytest.fixture
def warnings(monkeypatch):
    lines = []
    monkeypatch.setattr(rospy, "logwarn", lambda text, *args: lines.append(text % args))
    return lines


def test_a_well_formed_issue_passes():
    assert checks.issue_problem(issue(), TEA, AGENTS) == ("", "")


@pytest.mark.parametrize("fields, cause", [
    (dict(id=""), "id"),
    (dict(node="spoon", object="spoon"), "node"),
    (dict(other_node="kettle"), "other_node"),
    (dict(object="teapot"), "object"),
    (dict(agents=["robot", "bob"]), "agents"),
    (dict(agents=["robot"]), "agents"),
    (dict(agents=["robot", "robot"]), "agents"),
    (dict(kind="riot"), "kind"),
])
def test_an_issue_claiming_what_the_run_does_not_have_is_dropped(fields, cause):
    assert checks.issue_problem(issue(**fields), TEA, AGENTS)[0] == cause


@pytest.mark.parametrize("fields, cause", [
    (dict(object="teapot"), "object"),
    (dict(chance=-1.0), "chance"),
    (dict(chance=math.nan), "chance"),
    (dict(chance=math.inf), "chance"),
    (dict(sim_score=5.0), "sim_score"),
    (dict(sim_score=math.nan), "sim_score"),
    (dict(started=True, done=True), "flags"),
])
def test_an_object_status_must_hold_for_its_topic(fields, cause):
    base = dict(object="cup", chance=3.0, sim_score=0.5)
    base.update(fields)
    assert checks.object_status_problem(msg.ObjectStatus(**base), "cup")[0] == cause
    assert checks.object_status_problem(msg.ObjectStatus(object="cup", chance=3.0, sim_score=-1.0), "cup") == ("", "")


def test_a_resolution_must_answer_an_issue_of_the_run_with_its_node_and_one_of_its_agents():
    book = checks.IssueBook(OBJECTS)
    book.add("robot-1a2b-1", "cup", ["robot", "human"])
    ok = msg.Resolution(issue_id="robot-1a2b-1", node="cup", object="cup", winner="human")
    assert book.problem(ok) == ("", "")
    assert book.problem(msg.Resolution(issue_id="robot-9999-1", node="cup", object="cup", winner="robot"))[0] == "issue"
    assert book.problem(msg.Resolution(issue_id="robot-1a2b-1", node="teapot", object="teapot",
                                       winner="robot"))[0] == "node"
    nobody = msg.Resolution(issue_id="robot-1a2b-1", node="cup", object="cup", winner="nobody")
    assert book.problem(nobody)[0] == "winner"
    for other in ("teapot", ""):                              # the right issue, node and winner, another object
        assert book.problem(msg.Resolution(issue_id="robot-1a2b-1", node="cup", object=other,
                                           winner="robot"))[0] == "object"


def test_an_inherited_question_takes_an_earlier_incarnations_answer_on_its_node_only():
    book = checks.IssueBook(OBJECTS)
    book.inherit("robot-", "cup")
    own = "robot-beef-"

    def answer(issue_id, node="cup", obj="cup"):
        return msg.Resolution(issue_id=issue_id, node=node, object=obj, winner="robot")
    assert book.problem(answer("robot-1a2b-3"), own) == ("", "")
    assert book.problem(answer("robot-1a2b-3", "apple", "apple"), own)[0] == "issue"
    assert book.problem(answer("robot-beef-9"), own)[0] == "issue"
    assert book.problem(answer("r2-1a2b-3"), own)[0] == "issue"
    assert book.problem(answer("robot-1a2b-3", obj="teapot"), own)[0] == "object"


def test_only_allowed_senders_pass_and_each_cause_is_logged_once(warnings):
    inbound = checks.Inbound("robot")
    allowed = ["/dialogue"]
    assert inbound.allowed("/hrc/resolution", sent(msg.Resolution(), "/dialogue"), allowed)
    for _ in range(50):
        assert not inbound.allowed("/hrc/resolution", sent(msg.Resolution(), "/forger"), allowed)
        assert not inbound.allowed("/hrc/resolution", msg.Resolution(), allowed)     # no header at all
    assert inbound.total() == 100
    assert len(warnings) == 2
    assert "dropped /hrc/resolution from /forger: only /dialogue may publish it" in warnings[0]
    assert "from an unknown sender" in warnings[1]
    allowed = checks.Senders(["/dialogue"], "/hrc/senders/resolution")      # as checks.senders gives them
    assert not checks.Inbound("robot").allowed("/hrc/resolution", sent(msg.Resolution(), "/forger"), allowed)
    assert warnings[2].endswith("only /dialogue may publish it (parameter /hrc/senders/resolution)"
                                " (logged once per cause; later ones are counted)")


def test_the_senders_and_agents_come_from_parameters(monkeypatch):
    params = {"/hrc/senders/resolution": "/dialogue, /human_script", "/hrc/agents": ["r1", "human"]}
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: params.get(name, default))
    assert checks.senders("resolution") == ["/dialogue", "/human_script"]
    assert checks.senders("issue") == ["/robot_tree"]
    assert checks.senders("issue").param == "/hrc/senders/issue"
    assert checks.run_agents() == ["r1", "human"]
    params["/hrc/agents"] = ["r1", "the-human"]
    with pytest.raises(ValueError, match="/hrc/agents: agent 'the-human' is not a name"):
        checks.run_agents()
    params["/hrc/senders/issue"] = [3]
    with pytest.raises(ValueError, match="/hrc/senders/issue must be a list of names"):
        checks.senders("issue")


def test_each_agents_tree_status_comes_from_its_own_tree_unless_a_parameter_says_otherwise(monkeypatch):
    params = {"/hrc/senders/tree_status/r2": ["/r2/tree"]}
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: params.get(name, default))
    assert checks.tree_status_senders(["human", "r2"]) == {"human": ["/human_tree"], "r2": ["/r2/tree"]}
    params["/hrc/senders/tree_status/human"] = {"node": "/human_tree"}
    with pytest.raises(ValueError, match="/hrc/senders/tree_status/human must be a list of names"):
        checks.tree_status_senders(["human"])


def test_the_stamp_window_is_a_parameter_of_the_run(monkeypatch):
    params = {}
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: params.get(name, default))
    monkeypatch.setattr(rospy, "resolve_name", lambda name: name)
    assert checks.stamp_window() == checks.STAMP_WINDOW
    params["/hrc/stamp_window"] = 2.5
    assert checks.stamp_window() == 2.5
    params["/hrc/stamp_window"] = -1
    with pytest.raises(ValueError, match="/hrc/stamp_window must be a number > 0"):
        checks.stamp_window()


def test_a_tree_status_must_be_its_topics_agent_and_of_now_not_a_recording_played_back():
    status = msg.TreeStatus(agent="human", kind="human")
    status.header.stamp = rospy.Time.from_sec(1000.0)
    assert checks.tree_status_problem(status, "human", 1003.0) == ("", "")
    assert checks.tree_status_problem(status, "robot", 1000.0)[0] == "agent"
    cause, reason = checks.tree_status_problem(status, "human", 1000.0 + 3600.0)
    assert cause == "stamp" and "3600.0 s from now" in reason
    status.header.stamp = rospy.Time.from_sec(1000.0 + checks.STAMP_WINDOW + 1.0)
    assert checks.tree_status_problem(status, "human", 1000.0)[0] == "stamp"
    assert checks.tree_status_problem(status, "human", 1000.0, window=30.0) == ("", "")
    cause, reason = checks.tree_status_problem(status, "human", 1000.0, window=2.5)
    assert cause == "stamp" and "more than 2.5 s" in reason


def test_inbound_tree_status_checks_the_sender_then_the_content_and_logs_each_cause_once(warnings):
    inbound = checks.Inbound("me")
    allowed = checks.Senders(["/human_tree"], "/hrc/senders/tree_status/human")
    status = sent(msg.TreeStatus(agent="human", kind="human"), "/human_tree")
    status.header.stamp = rospy.Time.from_sec(1000.0)
    assert inbound.tree_status("human", status, allowed, 1002.0, 10.0)
    assert not inbound.tree_status("human", status, allowed, 1020.0, 10.0)          # stale
    assert not inbound.tree_status("robot", status, allowed, 1000.0, 10.0)          # another agent's topic
    forged = sent(msg.TreeStatus(agent="human", kind="human"), "/forger")
    forged.header.stamp = rospy.Time.from_sec(1000.0)
    for _ in range(3):
        assert not inbound.tree_status("human", forged, allowed, 1000.0, 10.0)
    assert inbound.total() == 5 and len(warnings) == 3
    assert "/hrc/human/tree_status from /human_tree: stamped" in warnings[0]
    assert "/hrc/robot/tree_status from /human_tree: it says it is agent 'human'" in warnings[1]
    assert "from /forger: only /human_tree may publish it (parameter /hrc/senders/tree_status/human)" in warnings[2]
