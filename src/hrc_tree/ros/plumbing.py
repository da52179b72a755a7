"""What every hrc_tree node needs besides its own job: start-up and exit (`run_node`), the inbox its
callbacks fill and its timer drains, its parameters checked (numbers, lists, files with the
package's defaults, the task tree), logging a cause once, timers that end quietly at shutdown, and
a thread for blocking work. The nodes import this module, never each other."""

import math
import queue
import sys
import threading
import time
import traceback
from typing import Any, Callable, Dict, List, Optional, Tuple

import rospy

from hrc_tree.files import default_config
from hrc_tree.ros import names
from hrc_tree.task_file import load_tree
from hrc_tree.tree import Tree, TreeError, name_problem


class Inbox:
    """What a node's callbacks hand to its timer: a callback only puts an item (a tuple whose first
    field says what it is); the timer takes everything that came, in order, at the start of its tick."""

    def __init__(self) -> None:
        self._items: "queue.SimpleQueue[Tuple[Any, ...]]" = queue.SimpleQueue()

    def put(self, item: Tuple[Any, ...]) -> None:
        """Hand one item over (thread-safe; never blocks)."""
        self._items.put(item)

    def take(self) -> List[Tuple[Any, ...]]:
        """Everything put since the last take, oldest first."""
        items = []
        while True:
            try:
                items.append(self._items.get_nowait())
            except queue.Empty:
                return items


def config_param(name: str, *default: str) -> str:
    """A file parameter: its value, or the package's config file `default` (e.g. "tea_table.yaml")."""
    return str_param(name, "") or default_config(*default)


def tree_param(agent: str = "") -> Tree:
    """The task of ~tree (default config/tea_table.yaml), in either format; of a UNR file, `agent`'s
    tree with the object poses of ~objects."""
    return load_tree(config_param("~tree", "tea_table.yaml"), agent, str_param("~objects", ""))


def list_param(name: str, default: List[str]) -> List[str]:
    """A list parameter given as a YAML list or a comma-separated string."""
    value = rospy.get_param(name, default)
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",") if v.strip()]
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ValueError("parameter %s must be a list of names, got %r" % (rospy.resolve_name(name), value))
    return value


def agent_param(name: str, default: str, none_ok: bool = False) -> str:
    """An agent's name: text that can be part of topic names and issue ids (hrc_tree.tree.name_problem);
    with `none_ok`, '' (no agent) too."""
    value = str_param(name, default)
    if not (none_ok and value == ""):
        _check_agents(name, [value])
    return value


def agents_param(name: str, default: List[str]) -> List[str]:
    """A list of agents' names (a YAML list or comma-separated), each as for agent_param."""
    value = list_param(name, default)
    _check_agents(name, value)
    return value


def _check_agents(name: str, agents: List[str]) -> None:
    for agent in agents:
        if name_problem(agent):
            raise ValueError("parameter %s: agent %s" % (rospy.resolve_name(name), name_problem(agent)))


def timer_callback(callback: Callable[[Any], None]) -> Callable[[Any], None]:
    """Wrap a rospy.Timer callback: a publish racing the node's shutdown ends quietly, and any other
    error is logged (with its traceback, once per kind and place) and the next tick comes as usual.
    An uncaught error would end rospy's timer thread: a node alive but doing nothing."""
    seen: Dict[Tuple[str, str], int] = {}

    def run(event: Any) -> None:
        if rospy.is_shutdown():
            return
        try:
            callback(event)
        except rospy.ROSException:
            if not (rospy.is_shutdown() or rospy.core.is_shutdown_requested()):
                _tick_failed(seen)
        except Exception:                # the tick goes on (the docstring says why)
            _tick_failed(seen)
    return run


def _tick_failed(seen: Dict[Tuple[str, str], int]) -> None:
    """Log the error being handled: its traceback the first time it is seen at its place, then a
    count every hundredth time."""
    kind, error, trace = sys.exc_info()
    place = traceback.extract_tb(trace)[-1] if trace is not None else None
    cause = (getattr(kind, "__name__", "?"), "%s:%s" % (place.filename, place.lineno) if place else "")
    count = seen.get(cause, 0) + 1
    seen[cause] = count
    if count == 1:
        rospy.logerr("%s: a tick failed, the next one comes as usual (%s: %s); logged once:\n%s",
                     rospy.get_name(), cause[0], error, traceback.format_exc())
    elif count % 100 == 0:
        rospy.logerr("%s: the tick failed %d times with %s at %s", rospy.get_name(), count, cause[0], cause[1])


def str_param(name: str, default: str) -> str:
    """A text parameter (a file path, a topic or action name, a frame, a device); ValueError naming
    the parameter for a number or a list."""
    value = rospy.get_param(name, default)
    if not isinstance(value, str):
        raise ValueError("parameter %s must be text (a name or a path), got %r" % (rospy.resolve_name(name), value))
    return value


def bool_param(name: str, default: bool) -> bool:
    """A true/false parameter; ValueError naming the parameter for anything else ('nein', 1, 'maybe')."""
    value = rospy.get_param(name, default)
    if not isinstance(value, bool):
        raise ValueError("parameter %s must be true or false, got %r" % (rospy.resolve_name(name), value))
    return value


def serve(items: "queue.SimpleQueue[Any]", handle: Callable[[Any], None], name: str) -> None:
    """Start a daemon thread that hands every item put on `items` to `handle`, until ROS shuts down:
    for blocking work kept off the timers (service calls, speech synthesis)."""
    def loop() -> None:
        while not rospy.is_shutdown():
            try:
                item = items.get(timeout=0.5)
            except queue.Empty:
                continue
            handle(item)
    threading.Thread(target=loop, name=name, daemon=True).start()


def start_time(timeout: float = 10.0) -> float:
    """Now, in ROS time, once there is a time: under use_sim_time, waits (start-up only, at most
    `timeout` s of wall time) for the first /clock; 0.0 if none came."""
    deadline = time.monotonic() + timeout
    while rospy.get_time() == 0.0 and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.01)
    return rospy.get_time()


def launch_verdict(timeout: float = 30.0) -> bool:
    """Start-up only: wait (at most `timeout` s of wall time) for launch_check's verdict on the
    launch's arguments, when the launch has one; False when they failed (launch_check said why)."""
    deadline = time.monotonic() + timeout
    while not rospy.is_shutdown():
        verdict = rospy.get_param(names.LAUNCH_CHECK, "ok")
        if verdict != "pending" or time.monotonic() > deadline:
            return verdict != "failed"
        time.sleep(0.05)
    return False


def run_node(name: str, make: Callable[[], Any], argv: Optional[List[str]] = None,
             spin: Optional[Callable[[Any], None]] = None) -> int:
    """init_node, build the node with `make`, spin (rospy.spin, or `spin(node)` for a node with a
    loop of its own); the exit status is the node's `exit_status` (0 without one). A user's
    mistake (bad file, parameter) is one fatal log line and exit status 2, never a traceback;
    it also ends a launch that runs launch_check (/hrc/fatal). A node whose launch's arguments
    failed their check exits 2 with one line saying so, and a shutdown while it starts is no error."""
    rospy.init_node(name, argv=argv)
    if not launch_verdict():
        rospy.logerr("%s: not started: the launch's arguments failed their check (%s is 'failed'; launch_check "
                     "said why; on a master kept from an earlier launch: rosparam delete %s)",
                     name, names.LAUNCH_CHECK, names.LAUNCH_CHECK)
        return 2
    try:
        node = make()
    except (TreeError, ValueError) as err:
        if not rospy.is_shutdown():
            rospy.logfatal("%s: %s", name, err)
            if not rospy.get_param(names.FATAL, ""):
                rospy.set_param(names.FATAL, "%s: %s" % (rospy.get_name(), err))
        return 2
    except rospy.ROSInterruptException:
        return 0
    if rospy.is_shutdown():
        return 0
    try:
        if spin is None:
            rospy.spin()
        else:
            spin(node)
    except rospy.ROSInterruptException:
        pass
    return int(getattr(node, "exit_status", 0))      # a node may tell how it ended


def number_param(name: str, default: float, zero_ok: bool = False) -> float:
    """A finite number parameter > 0 (>= 0 with `zero_ok`): a rate, a duration, a distance.
    ValueError naming the parameter otherwise."""
    value = rospy.get_param(name, default)
    ok = (not isinstance(value, bool) and isinstance(value, (int, float)) and math.isfinite(value)
          and (value >= 0 if zero_ok else value > 0))
    if not ok:
        raise ValueError("parameter %s must be a number %s 0, got %r"
                         % (rospy.resolve_name(name), ">=" if zero_ok else ">", value))
    return float(value)


def int_param(name: str, default: int, minimum: Optional[int] = None) -> int:
    """An integer parameter (a seed, an index, a count >= `minimum`); ValueError naming the parameter
    otherwise."""
    value = rospy.get_param(name, default)
    if isinstance(value, bool) or not isinstance(value, int) or (minimum is not None and value < minimum):
        raise ValueError("parameter %s must be an integer%s, got %r"
                         % (rospy.resolve_name(name), "" if minimum is None else " >= %d" % minimum, value))
    return value


class Schedule:
    """Fires every 1 / `rate` s of sim time (a node's loop publishing at several rates)."""

    def __init__(self, rate: float) -> None:
        self.period = 1.0 / rate
        self.next = 0.0

    def due(self, now: float) -> bool:
        """Whether it fires at `now` (and schedules the next)."""
        if now + 1e-9 < self.next:
            return False
        self.next = max(self.next + self.period, now)
        return True


class LogOnce:
    """Logs a warning the first time a cause is seen, then counts it quietly."""

    def __init__(self) -> None:
        self.counts = {}  # type: dict

    def warn(self, cause: str, text: str) -> None:
        """Warn about `text`, once per `cause`."""
        count = self.counts.get(cause, 0)
        self.counts[cause] = count + 1
        if count == 0:
            rospy.logwarn("%s (logged once; later ones are dropped quietly)", text)

    def info(self, cause: str, text: str) -> None:
        """Log `text` the first time `cause` is seen (a state worth one line, not a warning)."""
        count = self.counts.get(cause, 0)
        self.counts[cause] = count + 1
        if count == 0:
            rospy.loginfo(text)


def listing(items: List[str]) -> str:
    """A readable list for logs."""
    return ", ".join(items) if items else "none"
