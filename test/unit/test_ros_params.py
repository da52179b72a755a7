"""Numeric ROS parameters of the nodes: good ones are taken, bad ones are a ValueError naming the
parameter (which run_node turns into one fatal line and exit status 2)."""

import pytest

rospy = pytest.importorskip("rospy")
plumbing = pytest.importorskip("hrc_tree.ros.plumbing")


@pytest.fixture
def params(monkeypatch):
    values = {}
    monkeypatch.setattr(rospy, "get_param", lambda name, default=None: values.get(name, default))
    monkeypatch.setattr(rospy, "resolve_name", lambda name: "/node/" + name.lstrip("~"))
    return values


def test_a_positive_parameter_takes_numbers_above_zero(params):
    assert plumbing.number_param("~rate", 20.0) == 20.0          # the default
    params["~rate"] = 5
    assert plumbing.number_param("~rate", 20.0) == 5.0


@pytest.mark.parametrize("bad", [0, -1, "fast", True, None, float("nan"), float("inf")])
def test_a_bad_positive_parameter_is_an_error_naming_it(params, bad):
    params["~rate"] = bad
    with pytest.raises(ValueError, match=r"parameter /node/rate must be a number > 0, got "):
        plumbing.number_param("~rate", 20.0)


def test_a_parameter_that_may_be_zero(params):
    params["~late_issue"] = 0
    assert plumbing.number_param("~late_issue", 5.0, zero_ok=True) == 0.0
    params["~late_issue"] = -0.5
    with pytest.raises(ValueError, match=r"/node/late_issue must be a number >= 0, got -0.5"):
        plumbing.number_param("~late_issue", 5.0, zero_ok=True)


def test_a_count_parameter_refuses_a_negative_count(params):
    params["~retries"] = 3
    assert plumbing.int_param("~retries", 1, minimum=0) == 3
    params["~retries"] = -1
    with pytest.raises(ValueError, match=r"parameter /node/retries must be an integer >= 0, got -1"):
        plumbing.int_param("~retries", 1, minimum=0)


@pytest.mark.parametrize("bad", [5, [1, 2], None, 1.5])
def test_a_text_parameter_refuses_a_number_or_a_list(params, bad):
    params["~tree"] = bad
    with pytest.raises(ValueError, match=r"parameter /node/tree must be text \(a name or a path\), got "):
        plumbing.str_param("~tree", "")
    with pytest.raises(ValueError, match=r"parameter /node/tree must be text"):
        plumbing.config_param("~tree", "tea_table.yaml")       # never open(5): the node's own socket
    params["~tree"] = "/a/tree.yaml"
    assert plumbing.str_param("~tree", "") == "/a/tree.yaml"


@pytest.mark.parametrize("bad", ["nein", "maybe", 1, 0, None])
def test_a_yes_no_parameter_takes_true_or_false_only(params, bad):
    params["~enable"] = bad
    with pytest.raises(ValueError, match=r"parameter /node/enable must be true or false, got "):
        plumbing.bool_param("~enable", True)
    params["~enable"] = False
    assert plumbing.bool_param("~enable", True) is False


def test_a_tick_that_fails_is_logged_once_and_the_next_tick_runs(monkeypatch):
    logged = []
    monkeypatch.setattr(rospy, "is_shutdown", lambda: False)
    monkeypatch.setattr(rospy, "get_name", lambda: "/node")
    monkeypatch.setattr(rospy, "logerr", lambda text, *args: logged.append(text % args))
    ticks = []

    def tick(_event):
        ticks.append(len(ticks))
        if len(ticks) % 2:
            raise TypeError("buffer is too small for requested array")
    run = plumbing.timer_callback(tick)
    for _ in range(201):
        run(None)                                 # never raises: rospy's timer thread would end
    assert len(ticks) == 201
    assert len(logged) == 2 and "buffer is too small" in logged[0] and "Traceback" in logged[0]
    assert "the tick failed 100 times with TypeError" in logged[1]


@pytest.mark.parametrize("bad", ["bad-name", "robot 2", "2robot", "/robot", ""])
def test_an_agent_name_must_be_able_to_be_part_of_topic_names(params, bad):
    params["~agent"] = bad
    with pytest.raises(ValueError, match=r"parameter /node/agent: agent .* must start with a letter"):
        plumbing.agent_param("~agent", "robot")
    params["~peers"] = "human, %s" % bad if bad else ["human", bad]
    with pytest.raises(ValueError, match=r"parameter /node/peers: agent "):
        plumbing.agents_param("~peers", ["human"])


def test_good_agent_names_are_taken_and_no_agent_only_where_allowed(params):
    params["~agent"] = "robot_2"
    assert plumbing.agent_param("~agent", "robot") == "robot_2"
    params["~peers"] = "human, robot_2"
    assert plumbing.agents_param("~peers", []) == ["human", "robot_2"]
    params["~person"] = ""
    assert plumbing.agent_param("~person", "human", none_ok=True) == ""
