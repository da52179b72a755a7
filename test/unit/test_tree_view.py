"""tree_view shows only what the other nodes would believe (hrc_tree.ros.checks), unless told to
show every message (--any-sender, a bag played back)."""

import pytest

rospy = pytest.importorskip("rospy")
msg = pytest.importorskip("hrc_tree.msg")
tree_view = pytest.importorskip("hrc_tree.ros.tree_view")


def sent(message, caller, stamp=10000.0):
    message._connection_header = {"callerid": caller}
    message.header.stamp = rospy.Time.from_sec(stamp)
    return message


@pytest.fixture
def ros(monkeypatch):
    """rospy without a master: parameters from a dict, subscribers recorded, warnings kept."""
    world = {"params": {}, "callbacks": {}, "warnings": [], "now": 10000.0}

    def subscriber(topic, _type, callback, queue_size=None):
        world["callbacks"][topic] = callback
    monkeypatch.setattr(rospy, "Subscriber", subscriber)
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: world["params"].get(name, default))
    monkeypatch.setattr(rospy, "resolve_name", lambda name: name)
    monkeypatch.setattr(rospy, "get_time", lambda: world["now"])
    monkeypatch.setattr(rospy, "logwarn", lambda text, *args: world["warnings"].append(text % args))
    return world


def status(agent="human"):
    return msg.TreeStatus(agent=agent, kind=agent, tick=7,
                          nodes=[msg.NodeStatus(name="cup", kind="LEAF", state="DONE")])


def test_a_forged_or_stale_tree_status_is_not_shown_and_each_cause_is_logged_once(ros):
    view = tree_view.TreeView(["human"], {}, 5)
    callback = ros["callbacks"]["/hrc/human/tree_status"]
    callback(sent(status(), "/forger"))
    callback(sent(status(), "/forger"))
    callback(sent(status(), "/human_tree", stamp=10000.0 - 3600.0))
    callback(sent(status("robot"), "/human_tree"))
    assert view.missing() == ["human"]
    assert len(ros["warnings"]) == 3, ros["warnings"]
    assert "from /forger: only /human_tree may publish it (parameter /hrc/senders/tree_status/human)" \
        in ros["warnings"][0]
    assert "not of this run" in ros["warnings"][1] and "agent 'robot'" in ros["warnings"][2]
    callback(sent(status(), "/human_tree"))
    callback(sent(status(), "/forger"))                           # after the good one: it stays shown
    assert view.missing() == []
    assert "human" in view.snapshot(False, None) and view.latest["human"][0].tick == 7
    assert len(ros["warnings"]) == 3                              # the forger again: counted, not logged


def test_issues_resolutions_and_dialogue_lines_only_from_their_senders(ros):
    view = tree_view.TreeView(["human"], {}, 5)
    forged = sent(msg.Issue(id="robot-1", node="cup", agents=["robot", "human"]), "/forger")
    ros["callbacks"]["/hrc/issue"](forged)
    ros["callbacks"]["/hrc/resolution"](sent(msg.Resolution(issue_id="robot-1", winner="robot"), "/forger"))
    ros["callbacks"]["/hrc/dialogue"](sent(msg.DialogueEvent(speaker="robot", kind="ask", text="forged"), "/forger"))
    assert view.issue is None                                     # callbacks only put: nothing kept yet
    view.take()
    assert view.issue is None and view.resolution is None and not view.dialogue
    assert len(ros["warnings"]) == 3
    ros["callbacks"]["/hrc/issue"](sent(msg.Issue(id="robot-1", node="cup", agents=["robot", "human"]),
                                        "/robot_tree"))
    ros["callbacks"]["/hrc/dialogue"](sent(msg.DialogueEvent(speaker="robot", kind="ask", text="may I?"),
                                           "/dialogue"))
    view.take()
    assert view.issue.id == "robot-1" and len(view.dialogue) == 1


def test_any_sender_shows_a_bag_played_back(ros):
    view = tree_view.TreeView(["human"], {}, 5, any_sender=True)
    ros["callbacks"]["/hrc/human/tree_status"](sent(status(), "/play_1234", stamp=1.0))
    ros["callbacks"]["/hrc/dialogue"](sent(msg.DialogueEvent(speaker="robot", kind="ask", text="x"), "/play_1234"))
    assert view.missing() == [] and len(view.dialogue) == 1 and not ros["warnings"]


def test_a_bad_sender_parameter_is_an_error_not_a_traceback(ros, capsys, monkeypatch):
    ros["params"]["/hrc/senders/dialogue"] = [3]
    monkeypatch.setattr(tree_view.rosgraph.Master, "is_online", lambda self: True)
    monkeypatch.setattr(rospy, "init_node", lambda *a, **k: None)
    assert tree_view.main(["tree_view", "--agents", "human", "--once"]) == 2
    assert "hrc_tree: error: parameter /hrc/senders/dialogue must be a list of names" in capsys.readouterr().err


def test_an_agent_found_later_with_a_bad_sender_parameter_is_logged_and_not_shown(ros, monkeypatch):
    errors = []
    monkeypatch.setattr(rospy, "logerr_throttle", lambda period, text: errors.append(text))
    monkeypatch.setattr(rospy, "get_published_topics", lambda namespace: [
        ("/hrc/human/tree_status", "hrc_tree/TreeStatus"), ("/hrc/r2/tree_status", "hrc_tree/TreeStatus")])
    ros["params"]["/hrc/senders/tree_status/r2"] = {"node": "/r2/tree"}
    view = tree_view.TreeView(None, {}, 5)
    view.discover()
    assert view.watched == ["human"] and "/hrc/r2/tree_status" not in ros["callbacks"]
    assert errors == ["tree_view: parameter /hrc/senders/tree_status/r2 must be a list of names, "
                      "got {'node': '/r2/tree'}"]
