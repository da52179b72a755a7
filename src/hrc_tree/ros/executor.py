"""The robot's executor over ROS: engine commands become `pick_place` goals and hold calls.

Nothing here blocks the caller: goals go out through actionlib's non-blocking client, their
outcome comes back through `done_cb`, and `pick_place/hold` service calls run on a worker thread.
"""

import queue
import threading
from typing import Callable

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus
from std_srvs.srv import SetBool

from hrc_tree.engine import CANCEL, HOLD, RESUME, START, Command, ExecResult
from hrc_tree.msg import PickPlaceAction, PickPlaceGoal


class ActionExecutor:
    """Sends a robot controller's commands to a PickPlace action server."""

    def __init__(self, action: str, report: Callable[[ExecResult], None]) -> None:
        self.client = actionlib.SimpleActionClient(action, PickPlaceAction)
        self.hold_name = action.rstrip("/") + "/hold"
        self.report = report
        self.leaf = ""
        self._calls: "queue.Queue[bool]" = queue.Queue()
        threading.Thread(target=self._call_hold, name="pick_place_hold", daemon=True).start()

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
            self._calls.put(command.action == HOLD)

    def _done(self, leaf: str, state: int, result: object) -> None:
        success = state == GoalStatus.SUCCEEDED and bool(getattr(result, "success", False))
        reason = getattr(result, "reason", "") or actionlib.get_name_of_constant(GoalStatus, state)
        self.report(ExecResult(leaf, success, "" if success else reason))

    def _call_hold(self) -> None:
        proxy = rospy.ServiceProxy(self.hold_name, SetBool)
        while not rospy.is_shutdown():
            try:
                on = self._calls.get(timeout=0.5)
            except queue.Empty:
                continue
            try:
                proxy.wait_for_service(timeout=2.0)
                reply = proxy(on)
                if not reply.success:
                    rospy.logwarn("%s(%s) refused: %s", self.hold_name, on, reply.message)
            except (rospy.ROSException, rospy.ServiceException) as err:
                rospy.logwarn("%s(%s) failed: %s", self.hold_name, on, err)
