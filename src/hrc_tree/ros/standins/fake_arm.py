"""`fake_arm` node: a stand-in Baxter arm for users without a simulator, and for tests.

Serves the `pick_place` action (hrc_tree/PickPlace) and `pick_place/hold` (std_srvs/SetBool) with
the dry run's simulated arm: a pick-and-place takes the time its distances and the arm speed say,
honours cancel (before the grasp: retreat; after: put the object down; once it is at its place
pose: the place is finished) and hold. Publishes the objects' poses on /hrc/object_poses, tf for
the base and the gripper in the table frame, and what the arm does on `pick_place/state`
(hrc_tree/ArmState, latched). Callbacks only enqueue; one timer moves the arm.

The arm's side of a restart (README "Faults"; the same contract as the pick_place node):
- a goal whose client is gone (its node died or was restarted: checked every ~client_check s on
  the master, off the timer) is aborted; the arm then stops (before the grasp: back home) or
  finishes the place (after it), and waits: it moves again only when a client asks;
- a goal for the object the arm is working on continues that work (even a goal from a new client:
  a restarted tree); a goal for another object waits for an orphaned goal to wind down;
- a hold stays on until released, cancelled, or a goal for another object starts.
The fake world (positions, who placed what) lives in this node: it is kept on the parameter server
(~world, for this launch's /run_id) so that a restarted fake_arm finds it again; an object in the
gripper when the node died lies where it was.

Parameters: ~tree (objects; default the package's config/tea_table.yaml), ~config (timings,
default config/dry_run.yaml, its `arm:` section), ~rate (50 Hz), ~frame (table), ~base_frame
(base), ~ee_frame (right_gripper), ~action (pick_place), ~object_poses (/hrc/object_poses),
~client_check (0.5 s).
"""

import math
import queue
import sys
from typing import Any, List, Optional

import actionlib
import rospy
import tf2_ros
from std_srvs.srv import SetBool, SetBoolResponse

from hrc_tree import dryrun, simulated
from hrc_tree.common import Action
from hrc_tree.engine import Command
from hrc_tree.msg import ObjectPoses, PickPlaceAction, PickPlaceFeedback, PickPlaceResult
from hrc_tree.pick_place import ARMS
from hrc_tree.ros import convert, names, plumbing
from hrc_tree.ros.goal_client import ArmStatePublisher, ClientWatch, goal_client

ARM = "right"
REACHING = ("reach", "grasp")          # SimArm phases before the object is in the gripper


class FakeArm:
    """One simulated arm behind a PickPlace action server."""

    def __init__(self) -> None:
        self.tree = plumbing.tree_param()
        config_path = plumbing.config_param("~config", "dry_run.yaml")
        self.config = dryrun.load_config(config_path).arm
        self.world = simulated.World(self.tree)
        self.agent = rospy.get_name()
        self._restore_world()
        self.arm = simulated.SimArm(self.agent, self.config, self.world, self.config.home)
        self.frame = plumbing.str_param("~frame", "table")
        self.base_frame = plumbing.str_param("~base_frame", "base")
        self.ee_frame = plumbing.str_param("~ee_frame", "right_gripper")
        self.inbox = plumbing.Inbox()
        self.goal_leaf: Optional[str] = None       # the active goal's leaf (its client is there)
        self.goal_id = ""
        self.waiting: Optional[str] = None         # an accepted goal's leaf, waiting for an orphan to end
        self.stop_when_released = False            # an orphan held before its grasp: home once released
        self.poses_pub = rospy.Publisher(rospy.get_param("~object_poses", names.OBJECT_POSES), ObjectPoses,
                                         queue_size=10)
        self.tf = tf2_ros.TransformBroadcaster()
        action = plumbing.str_param("~action", names.PICK_PLACE)
        self.state = ArmStatePublisher(action)
        self.saved: Optional[Any] = None
        self.next_save = 0.0
        self.saves: "queue.SimpleQueue[Any]" = queue.SimpleQueue()
        plumbing.serve(self.saves, lambda world: rospy.set_param("~world", world), "save_world")
        self.server = actionlib.SimpleActionServer(action, PickPlaceAction, auto_start=False)
        self.server.register_goal_callback(lambda: self.inbox.put(("goal", None)))
        self.server.register_preempt_callback(lambda: self.inbox.put(("preempt", None)))
        rospy.Service(action.rstrip("/") + "/hold", SetBool, self._hold)
        self.clients = ClientWatch(plumbing.number_param("~client_check", 0.5), self.inbox)
        rate = plumbing.number_param("~rate", 50.0)
        self.last = rospy.get_time()
        self._publish_state(self.last)
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), plumbing.timer_callback(self._update))
        self.server.start()
        rospy.on_shutdown(self.server.action_server.stop)     # see pick_place: no status after the topics close
        rospy.loginfo("fake_arm: %s serving %s for %s", self.ee_frame, rospy.resolve_name(action),
                      ", ".join(sorted(self.tree.objects)))

    # ---------------------------------------------------------------- the fake world across restarts

    def _restore_world(self) -> None:
        saved = rospy.get_param("~world", None)
        if not isinstance(saved, dict) or saved.get("run_id") != rospy.get_param("/run_id", ""):
            return                                           # another launch's world, or none
        try:
            restored = {name: (float(p[0]), float(p[1]), 0.0) for name, p in saved["position"].items()
                        if name in self.world.position}
            if not all(math.isfinite(v) for p in restored.values() for v in p):
                raise ValueError("a position is not finite")
            self.world.position.update(restored)
            for leaf, agent in saved["placed_by"].items():
                if leaf in self.tree.by_name:
                    self.world.placed_by[leaf] = str(agent)
        except (KeyError, TypeError, ValueError, IndexError):
            rospy.logwarn("fake_arm: the saved world in %s is unreadable: starting afresh",
                          rospy.resolve_name("~world"))
            return
        rospy.loginfo("fake_arm: the world of this run restored (placed: %s)",
                      plumbing.listing(sorted(self.world.placed_by)))

    def _save_world(self) -> None:
        world = {"run_id": rospy.get_param("/run_id", ""),
                 "position": {name: [round(v, 4) for v in p] for name, p in sorted(self.world.position.items())},
                 "placed_by": dict(self.world.placed_by)}
        if world != self.saved:
            self.saved = world
            self.saves.put(world)

    # ---------------------------------------------------------------- callbacks: enqueue only

    def _hold(self, request: Any) -> SetBoolResponse:
        self.inbox.put(("hold", request.data))
        return SetBoolResponse(success=True, message="held" if request.data else "resumed")

    # ---------------------------------------------------------------- the timer

    def _update(self, _event: Any) -> None:
        now = rospy.get_time()
        self._drain()
        self.arm.update(max(0.0, now - self.last), now)
        self.last = now
        for result in self.arm.results:
            self._finish(result.leaf, result.success, result.reason)
        self.arm.results = []
        if self.waiting is not None and self._free():
            leaf, self.waiting = self.waiting, None
            self._start(leaf)
        if self.server.is_active() and self.goal_leaf is not None and self.arm.leaf is not None:
            self.server.publish_feedback(PickPlaceFeedback(phase=self.arm.phase, progress=self._progress()))
        self._publish(now)
        self._publish_state(now)
        if now >= self.next_save:                            # the world saved at 2 Hz at most
            self.next_save = now + 0.5
            self._save_world()

    def _drain(self) -> None:
        for what, item in self.inbox.take():
            if what == "goal":
                self._accept()
            elif what == "preempt":
                self._preempt()
            elif what == "hold":
                leaf = self.arm.leaf.name if self.arm.leaf else ""
                if not item and self.stop_when_released:     # an orphan's hold released: it stops now
                    self.stop_when_released = False
                    self.arm.send(Command(Action.CANCEL, leaf, ""))
                else:
                    self.arm.send(Command(Action.HOLD if item else Action.RESUME, leaf, ""))
            elif what == "client_gone":
                self._orphan(item)

    def _holding(self) -> bool:
        leaf = self.arm.leaf
        return leaf is not None and self.world.holder.get(leaf.leaf_object) == self.agent

    def _free(self) -> bool:
        """Nothing to wind down: the arm is idle or going home empty-handed."""
        return self.arm.leaf is None

    # ---------------------------------------------------------------- goals

    def _accept(self) -> None:
        old = self.goal_leaf if self.server.is_active() else None
        goal = self.server.accept_new_goal()            # (an active old goal is preempted by this)
        if goal is None:
            return
        self.goal_id = self.server.current_goal.get_goal_id().id
        self.goal_leaf = None
        leaf = next((n for n in self.tree.leaves if n.object == goal.object), None)
        working = self.arm.leaf.name if self.arm.leaf is not None else None
        place = goal.place_pose.position
        if leaf is None:
            self.server.set_aborted(PickPlaceResult(False, "unknown object %r (known: %s)" % (
                goal.object, ", ".join(sorted(self.tree.objects))), ARM))
        elif goal.arm not in ("",) + ARMS:
            self.server.set_aborted(PickPlaceResult(False, "unknown arm %r (%s)" % (goal.arm, " or ".join(ARMS)),
                                                    ARM))
        elif not goal.use_goal_pose:     # (the fake arm places at the task's goal: a pose of its own is refused)
            self.server.set_aborted(PickPlaceResult(False, "a place pose (%.2f, %.2f, %.2f): this fake arm places "
                                                    "only at the task's goals (use_goal_pose)"
                                                    % (place.x, place.y, place.z), ARM))
        elif leaf.name == working and self.arm.phase != "put_down":
            self.goal_leaf = leaf.name                     # the same object: go on with it
            self.stop_when_released = False
            rospy.loginfo("fake_arm: a new goal for %s from %s: continuing (%s)", goal.object,
                          goal_client(self.goal_id), self.arm.phase)
        elif self.world.placed_by.get(leaf.name) == self.agent:
            self.server.set_succeeded(PickPlaceResult(True, "", ARM))   # this arm placed it: done
        elif leaf.name in self.world.placed_by:
            self.server.set_aborted(PickPlaceResult(False, "%s is already placed" % goal.object, ARM))
        elif old is None and not self._free():
            self.goal_leaf, self.waiting = leaf.name, leaf.name   # an orphaned goal winds down first
            rospy.loginfo("fake_arm: %s waits for the arm to finish with %s", goal.object, working)
        else:
            if old is not None:                            # a new goal preempts the running one
                self.arm.send(Command(Action.CANCEL, old, ""))
            self.goal_leaf = leaf.name
            self._start(leaf.name)
        self.clients.watch(self.goal_id if self.goal_leaf is not None else "")

    def _start(self, leaf: str) -> None:
        self.waiting = None
        self.stop_when_released = False
        self.arm.send(Command(Action.START, leaf, self.tree.node(leaf).leaf_object))

    def _preempt(self) -> None:
        if self.goal_leaf is None or not self.server.is_preempt_requested() or self.server.is_new_goal_available():
            return              # a preempt for a newer goal is handled as that goal arrives
        leaf = self.goal_leaf
        if self.waiting == leaf:
            self.waiting = None
            self._finish(leaf, False, "cancelled")
        elif self.arm.phase == "place":
            return                      # at its place pose: the place is finished (and succeeds)
        else:
            self.arm.send(Command(Action.CANCEL, leaf, ""))
            if self.arm.phase != "put_down":               # nothing in the gripper: done at once
                self._finish(leaf, False, "cancelled")

    def _orphan(self, goal_id: str) -> None:
        if goal_id != self.goal_id or self.goal_leaf is None or not self.server.is_active():
            return
        leaf, self.goal_leaf = self.goal_leaf, None
        client = goal_client(goal_id)
        if self.waiting == leaf:
            self.waiting = None
            what = "it had not started"
        elif self.arm.phase in REACHING and not self._holding():
            if self.arm.held:                              # a question is open: stay still until released
                self.stop_when_released = True
                what = "held; back home without it once released"
            else:
                self.arm.send(Command(Action.CANCEL, leaf, ""))
                what = "back home without it"
        else:
            what = "finishing its place"
        self.server.set_aborted(PickPlaceResult(False, "client %s gone" % client, ARM))
        rospy.logwarn("fake_arm: the client of the %s goal (%s) is gone: %s, then waiting for a client",
                      self.tree.node(leaf).object, client, what)

    def _finish(self, leaf: str, success: bool, reason: str) -> None:
        if leaf != self.goal_leaf or not self.server.is_active():
            return
        self.goal_leaf = None
        self.clients.watch("")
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

    # ---------------------------------------------------------------- publishing

    def _publish_state(self, now: float) -> None:
        arm = self.arm
        working = arm.leaf is not None
        self.state.publish(arm.leaf.leaf_object if arm.leaf is not None else "", arm.phase if working else "idle",
                           self._holding(), arm.held, goal_client(self.goal_id) if self.goal_leaf is not None else "",
                           now)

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
    return plumbing.run_node("fake_arm", FakeArm, argv)


if __name__ == "__main__":
    sys.exit(main())
