"""`fake_arm` node: a stand-in Baxter arm for users without a simulator, and for tests.

Serves the `pick_place` action (hrc_tree/PickPlace) and `pick_place/hold` (std_srvs/SetBool) with
the dry run's simulated arm: a pick-and-place takes the time its distances and the arm speed say,
honours cancel (before the grasp: retreat; after: put the object down) and hold. Publishes the
objects' poses on /hrc/object_poses and tf for the base and the gripper in the table frame.
Callbacks only enqueue; one timer moves the arm.

Parameters: ~tree (objects; default the package's config/tea_table.yaml), ~config (timings,
default config/dry_run.yaml, its `arm:` section), ~rate (50 Hz), ~frame (table), ~base_frame
(base), ~ee_frame (right_gripper), ~action (pick_place), ~object_poses (/hrc/object_poses).
"""

import queue
import sys
from typing import Any, List, Optional, Tuple

import actionlib
import rospy
import tf2_ros
from std_srvs.srv import SetBool, SetBoolResponse

from hrc_tree import dryrun
from hrc_tree.engine import CANCEL, HOLD, RESUME, START, Command
from hrc_tree.msg import ObjectPoses, PickPlaceAction, PickPlaceFeedback, PickPlaceResult
from hrc_tree.ros import convert
from hrc_tree.ros.task_tree import package_file
from hrc_tree.tree import load_tree

ARM = "right"


class FakeArm:
    """One simulated arm behind a PickPlace action server."""

    def __init__(self) -> None:
        self.tree = load_tree(rospy.get_param("~tree", "") or package_file("config", "tea_table.yaml"))
        config_path = rospy.get_param("~config", "") or package_file("config", "dry_run.yaml")
        self.config = dryrun.load_config(config_path).arm
        self.world = dryrun.World(self.tree)
        self.arm = dryrun.SimArm(rospy.get_name(), self.config, self.world, self.config.home)
        self.frame = rospy.get_param("~frame", "table")
        self.base_frame = rospy.get_param("~base_frame", "base")
        self.ee_frame = rospy.get_param("~ee_frame", "right_gripper")
        self.inbox: "queue.SimpleQueue[Tuple[str, Any]]" = queue.SimpleQueue()
        self.goal_leaf: Optional[str] = None
        self.poses_pub = rospy.Publisher(rospy.get_param("~object_poses", "/hrc/object_poses"), ObjectPoses,
                                         queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        action = rospy.get_param("~action", "pick_place")
        self.server = actionlib.SimpleActionServer(action, PickPlaceAction, auto_start=False)
        self.server.register_goal_callback(lambda: self.inbox.put(("goal", None)))
        self.server.register_preempt_callback(lambda: self.inbox.put(("preempt", None)))
        rospy.Service(action.rstrip("/") + "/hold", SetBool, self._hold)
        rate = convert.number_param("~rate", 50.0)
        self.last = rospy.get_time()
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), convert.timer_callback(self._update))
        self.server.start()
        rospy.loginfo("fake_arm: %s serving %s for %s", self.ee_frame, rospy.resolve_name(action),
                      ", ".join(sorted(self.tree.objects)))

    def _hold(self, request: Any) -> SetBoolResponse:
        self.inbox.put(("hold", request.data))
        return SetBoolResponse(success=True, message="held" if request.data else "resumed")

    def _update(self, _event: Any) -> None:
        now = rospy.get_time()
        self._drain()
        self.arm.update(max(0.0, now - self.last), now)
        self.last = now
        for result in self.arm.results:
            self._finish(result.leaf, result.success, result.reason)
        self.arm.results = []
        if self.server.is_active() and self.arm.leaf is not None:
            self.server.publish_feedback(PickPlaceFeedback(phase=self.arm.phase, progress=self._progress()))
        self._publish(now)

    def _drain(self) -> None:
        while True:
            try:
                what, item = self.inbox.get_nowait()
            except queue.Empty:
                return
            if what == "goal":
                self._accept()
            elif what == "preempt" and self.goal_leaf is not None and self.server.is_preempt_requested():
                # (a cancel that arrives after a newer goal was accepted is for the old goal)
                self.arm.send(Command(CANCEL, self.goal_leaf, ""))
                if self.arm.phase != "put_down":           # nothing in the gripper: done at once
                    self._finish(self.goal_leaf, False, "cancelled")
            elif what == "hold":
                self.arm.send(Command(HOLD if item else RESUME, self.goal_leaf or "", ""))

    def _accept(self) -> None:
        if self.server.is_active() and self.goal_leaf is not None:   # a new goal preempts the old one
            self.arm.send(Command(CANCEL, self.goal_leaf, ""))
            self.goal_leaf = None
        goal = self.server.accept_new_goal()
        leaf = next((n for n in self.tree.leaves if n.object == goal.object), None)
        if leaf is None:
            self.server.set_aborted(PickPlaceResult(False, "unknown object %r (known: %s)" % (
                goal.object, ", ".join(sorted(self.tree.objects))), ARM))
        elif leaf.name in self.world.placed_by:
            self.server.set_aborted(PickPlaceResult(False, "%s is already placed" % goal.object, ARM))
        else:
            self.goal_leaf = leaf.name
            self.arm.send(Command(START, leaf.name, leaf.object))

    def _finish(self, leaf: str, success: bool, reason: str) -> None:
        if leaf != self.goal_leaf or not self.server.is_active():
            return
        self.goal_leaf = None
        result = PickPlaceResult(success, reason, ARM)
        if success:
            self.server.set_succeeded(result)
        elif reason == "cancelled":
            self.server.set_preempted(result)
        else:
            self.server.set_aborted(result)

    def _progress(self) -> float:
        arm = self.arm
        return min(1.0, arm.elapsed / arm.phase_time) if arm.phase_time > 0 else 1.0

    def _publish(self, now: float) -> None:
        stamp = rospy.Time.from_sec(now)
        msg = ObjectPoses(names=sorted(self.world.position))
        msg.header.stamp, msg.header.frame_id = stamp, self.frame
        msg.poses = [convert.pose_msg(self.world.position[name]) for name in msg.names]
        self.poses_pub.publish(msg)
        self.tf.sendTransform([convert.transform_msg(stamp, self.frame, self.base_frame, self.config.base),
                               convert.transform_msg(stamp, self.frame, self.ee_frame, self.arm.position)])


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree fake_arm"""
    return convert.run_node("fake_arm", FakeArm, argv)


if __name__ == "__main__":
    sys.exit(main())
