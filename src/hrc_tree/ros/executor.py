"""The robot's executor over ROS: engine commands become `pick_place` goals and hold calls.

Nothing here blocks the caller: goals go out through actionlib's non-blocking client, their
outcome comes back through `done_cb`, and `pick_place/hold` service calls run on a worker thread.
"""

import queue
from typing import Callable, Tuple

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from std_srvs.srv import SetBool

from hrc_tree.engine import CANCEL, HOLD, RESUME, START, Command, ExecResult
from hrc_tree.msg import PickPlaceAction, PickPlaceGoal
from hrc_tree.ros import convert


class HoldCaller:
    """Calls an executor's `<action>/hold` service (std_srvs/SetBool) on a worker thread, so that
    asking never blocks; a refusal or a failure is logged."""

    def __init__(self, name: str) -> None:
        self.name = name
        self._proxy = rospy.ServiceProxy(name, SetBool)
        self._calls: "queue.SimpleQueue[Tuple[bool, str]]" = queue.SimpleQueue()
        convert.serve(self._calls, self._call, "hold")

    def request(self, on: bool, why: str = "") -> None:
        """Hold (True) or resume (False) soon; `why` goes into the log of a failure."""
        self._calls.put((on, why))

    def _call(self, item: Tuple[bool, str]) -> None:
        on, why = item
        where = "%s(%s)%s" % (self.name, on, " for " + why if why else "")
        try:
            self._proxy.wait_for_service(timeout=2.0)
            reply = self._proxy(on)
            if not reply.success:
                rospy.logwarn("%s refused: %s", where, reply.message)
        except (rospy.ROSException, rospy.ServiceException) as err:
            rospy.logwarn("%s failed: %s", where, err)


class ActionExecutor:
    """Sends a robot controller's commands to a PickPlace action server."""

    def __init__(self, action: str, report: Callable[[ExecResult], None]) -> None:
        self.client = actionlib.SimpleActionClient(action, PickPlaceAction)
        self.hold = HoldCaller(action.rstrip("/") + "/hold")
        self.report = report
        self.leaf = ""

    def wait_for_server(self, timeout: float) -> bool:
        """At start-up only: is the action server there (waits up to `timeout` s)?"""
        return self.client.wait_for_server(rospy.Duration(timeout))

    def send(self, command: Command) -> None:
        """Executor interface of hrc_tree.engine."""
        if command.action == START:
            self.leaf = command.leaf
            leaf = command.leaf
            self.client.send_goal(PickPlaceGoal(object=command.object, use_goal_pose=True),
                                  done_cb=lambda state, result: self._done(leaf, state, result))
        elif command.action == CANCEL:
            if self.leaf == command.leaf:
                self.client.cancel_goal()
                self.leaf = ""
        elif command.action in (HOLD, RESUME):
            self.hold.request(command.action == HOLD)

    def _done(self, leaf: str, state: int, result: object) -> None:
        success = state == GoalStatus.SUCCEEDED and bool(getattr(result, "success", False))
        reason = getattr(result, "reason", "") or actionlib.get_name_of_constant(GoalStatus, state)
        self.report(ExecResult(leaf, success, "" if success else reason))
