"""The robot's executor over ROS: engine commands become `pick_place` goals and hold calls.

Nothing here blocks the caller: goals go out through actionlib's ActionClient (not the simple one:
this executor tracks its own goal handle, and a transition of a goal it has replaced is dropped
quietly, where SimpleActionClient logged it as an error), their ends, the server's goal statuses
and the arm's state (`<action>/state`, hrc_tree/ArmState) are queued by the callbacks and taken by
`poll`, once per tick; `pick_place/hold` service calls run on a worker thread.

The client's side of a restart (README "Faults"): a goal the server lost (it restarted) or never
acknowledged is sent again once the server is there; a goal of another client still running on
the arm (a previous incarnation's) is reported by `busy_elsewhere`, so that nothing new is sent
over it; while the robot is careful (its perception is silent) an arm that has not grasped its
object yet is held.
"""

import queue
from typing import Any, Callable, Optional, Set, Tuple

import actionlib
import rospy
from actionlib import ClientGoalHandle, CommState
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from std_srvs.srv import SetBool

from hrc_tree.common import Action
from hrc_tree.engine import Command, ExecResult, Executor
from hrc_tree.msg import ArmState, PickPlaceAction, PickPlaceGoal
from hrc_tree.ros import plumbing

RUNNING = (GoalStatus.PENDING, GoalStatus.ACTIVE, GoalStatus.PREEMPTING, GoalStatus.RECALLING)
REACHING = ("", "approach", "descend", "reach")   # feedback phases before the grasp (no ArmState)
ACK_TIMEOUT = 2.0                                 # s for the server to list a goal sent to it


class HoldCaller:
    """Calls an executor's `<action>/hold` service (std_srvs/SetBool) on a worker thread, so that
    asking never blocks; a refusal or a failure is logged."""

    def __init__(self, name: str) -> None:
        self.name = name
        self._proxy = rospy.ServiceProxy(name, SetBool)
        self._calls: "queue.SimpleQueue[Tuple[bool, str]]" = queue.SimpleQueue()
        plumbing.serve(self._calls, self._call, "hold")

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


class ActionExecutor(Executor):
    """Sends a robot controller's commands to a PickPlace action server."""

    def __init__(self, action: str, report: Callable[[ExecResult], None], log: plumbing.LogOnce) -> None:
        self.action = rospy.resolve_name(action)
        self.client = actionlib.ActionClient(action, PickPlaceAction)
        self.goal: Optional[ClientGoalHandle] = None  # the goal last sent: only its transitions count
        self.hold = HoldCaller(action.rstrip("/") + "/hold")
        self.report = report
        self.log = log
        self.leaf = ""
        self.object = ""
        self.sent_at = 0.0
        self.acknowledged = False
        self.resend = False
        self.phase = ""
        self.inbox = plumbing.Inbox()
        self.arm: Optional[ArmState] = None          # the arm's latest state, if it publishes one
        self.status_at: Optional[float] = None       # when the server's goal statuses last came
        self.busy_elsewhere = False                  # a goal of another client runs on the arm
        self.sent_ids: Set[str] = set()              # goals this executor sent
        self.engine_hold = False
        self.careful = False
        self.holding = False                         # what was last asked of <action>/hold
        rospy.Subscriber(action.rstrip("/") + "/state", ArmState, lambda m: self.inbox.put(("state", m)),
                         queue_size=5)
        rospy.Subscriber(action.rstrip("/") + "/status", GoalStatusArray,
                         lambda m: self.inbox.put(("status", m)), queue_size=5)

    def wait_for_server(self, timeout: float) -> bool:
        """At start-up only: is the action server there (waits up to `timeout` s)?"""
        return self.client.wait_for_server(rospy.Duration(timeout))

    # ---------------------------------------------------------------- the engine's commands

    def send(self, command: Command) -> None:
        """Executor interface of hrc_tree.engine."""
        if command.action == Action.START:
            self.leaf, self.object = command.leaf, command.object
            self.engine_hold = False
            self._send_goal()
        elif command.action == Action.CANCEL:
            if self.leaf == command.leaf:
                if self.goal is not None:
                    self.goal.cancel()
                self.leaf = self.object = ""
                self.resend = False
                self.engine_hold = self.holding = False        # a cancel ends a hold
        elif command.action in (Action.HOLD, Action.RESUME):
            self.engine_hold = command.action == Action.HOLD
            self._sync_hold()

    def give_up(self, reason: str) -> None:
        """Cancel the running goal and report it failed (the world has made it moot)."""
        leaf = self.leaf
        if leaf:
            self.send(Command(Action.CANCEL, leaf, self.object))
            self.report(ExecResult(leaf, False, reason))

    def set_careful(self, on: bool) -> None:
        """While careful, an arm that has not grasped its object yet is held."""
        self.careful = on
        self._sync_hold()

    def _send_goal(self) -> None:
        leaf = self.leaf
        self.phase, self.acknowledged, self.resend = "", False, False
        self.sent_at = rospy.get_time()
        self.goal = self.client.send_goal(PickPlaceGoal(object=self.object, use_goal_pose=True),
                                          transition_cb=lambda gh: self._transition(gh, leaf),
                                          feedback_cb=lambda gh, fb: self.inbox.put(("feedback", (gh, fb.phase))))
        self.sent_ids.add(_goal_id(self.goal))

    def _transition(self, gh: ClientGoalHandle, leaf: str) -> None:
        """actionlib's thread (or cancel()'s caller): queue a goal's end, read as it happened."""
        if gh.get_comm_state() == CommState.DONE:
            self.inbox.put(("done", (gh, leaf, gh.get_goal_status(), gh.get_result())))

    def grasped(self) -> bool:
        """Whether the arm holds the running goal's object (its state, else the feedback's phase)."""
        return self._grasped()

    def _grasped(self) -> bool:
        arm = self.arm
        if arm is not None:
            return arm.grasped and arm.object == self.object
        return self.phase not in REACHING

    def _sync_hold(self) -> None:
        want = self.engine_hold or (self.careful and bool(self.leaf) and not self._grasped())
        if want != self.holding:
            self.holding = want
            self.hold.request(want, self.leaf)

    # ---------------------------------------------------------------- once per tick

    def poll(self, now: float) -> None:
        """Take what came from the server and the arm; re-send a lost goal once the server is there."""
        for what, item in self.inbox.take():
            if what == "state":
                self.arm = item
            elif what == "status":
                self._status(item, now)
            elif item[0] != self.goal:       # a goal replaced since (a cancelled one's PREEMPTED)
                continue
            elif what == "feedback":
                self.phase = item[1]
            else:
                self._done(*item[1:])
        live = self.server_live(now)
        if not live and self.status_at is not None:
            self.log.warn("server-silent", "%s: the server is silent: a goal waits for it" % self.action)
        if self.leaf and live and (self.resend or (not self.acknowledged and now - self.sent_at > ACK_TIMEOUT)):
            rospy.logwarn("%s: the goal for %s is sent again (%s)", self.action, self.object,
                          "the server lost it" if self.resend else "the server never listed it")
            self._send_goal()
        self._sync_hold()

    def server_live(self, now: float) -> bool:
        """Whether the server's goal statuses came in the last second (actionlib sends them at 5 Hz)."""
        return self.status_at is not None and now - self.status_at <= 1.0

    def _status(self, msg: GoalStatusArray, now: float) -> None:
        self.status_at = now
        ours = _goal_id(self.goal) if self.goal is not None else ""
        listed = {s.goal_id.id for s in msg.status_list}
        if ours in listed:
            self.acknowledged = True
        self.busy_elsewhere = any(s.status in RUNNING and s.goal_id.id not in self.sent_ids for s in msg.status_list)

    def _done(self, leaf: str, state: int, result: Any) -> None:
        if leaf != self.leaf and state == GoalStatus.LOST:
            return
        if state == GoalStatus.LOST:                     # the server restarted without our goal
            self.resend = True
            return
        success = state == GoalStatus.SUCCEEDED and bool(getattr(result, "success", False))
        reason = getattr(result, "reason", "") or actionlib.get_name_of_constant(GoalStatus, state)
        if leaf == self.leaf:
            self.leaf = self.object = ""
        self.report(ExecResult(leaf, success, "" if success else reason))


def _goal_id(goal: ClientGoalHandle) -> str:
    """The id actionlib gave a goal (ClientGoalHandle has no accessor for it)."""
    return goal.comm_state_machine.action_goal.goal_id.id
