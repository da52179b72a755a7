"""`pick_place` node: the robot's pick-and-place over Baxter's own SDK API, the same node on a
real Baxter and on `baxter_sim`.

Serves the `pick_place` action (hrc_tree/PickPlace) and `pick_place/hold` (std_srvs/SetBool) to
the task_tree, using only Baxter's API and tf, as baxter_interface's users do:
- the IK service /ExternalTools/<side>/PositionKinematicsNode/IKService (SolvePositionIK) for
  every pose of a plan (hrc_tree.pick_place), called on a worker thread, never in the loop;
- /robot/limb/<side>/joint_command (position mode), streamed at ~rate along timed trajectories,
  after `set_speed_ratio` 1.0 (the trajectory itself keeps to the speed);
- the electric gripper /robot/end_effector/<side>_gripper/command (calibrated at start-up if it
  is not; `go` to 0 to grip and to 100 to release), its state deciding success (`gripping`) and
  failure (`missed`, closed on nothing; a hold lost while carrying);
- /robot/joint_states, /robot/limb/<side>/endpoint_state and /robot/state for feedback;
  /robot/set_super_enable at start-up (~enable), as RobotEnable.enable() does.

Objects' positions come from /hrc/object_poses (table frame) while something publishes it, else
from the task file's start poses (the original deployment's taught positions); tf turns them into
Baxter's `base` frame (the calibration). Goals: the nearer arm (or the one asked), refused with a
reason when the object is unknown, not on the table (someone holds it), already at its goal, or
out of reach. Cancel before the grasp: retreat and go home; after it: put the object back where it
was picked, release, retreat, home. A goal that comes while another runs waits for that one's
cancel (it starts as the cancelled one goes home) and is rejected ("busy") if no cancel comes
within ~busy_grace. Hold freezes the arm and the plan's clock; a cancel ends a hold.

The arm's side of a restart (README "Faults"): `<action>/state` (hrc_tree/ArmState, latched) says
what the arm is doing; a goal whose client is gone (watched on the master, off the loop) is
aborted, and the arm stops (before the grasp: back home, once a hold in force is released) or
finishes the place (after it), then waits for a client; a goal for the object the arm is working
on continues that work; a goal for another object waits for such a wind-down instead of being
refused; a cancel once the object is at its place pose finishes the place (and succeeds).

Callbacks only enqueue; one timer (ROS time) drains the queue, steps the running plan and
publishes. Parameters: ~config (config/pick_place.yaml), ~tree (task file: objects' start and
goal poses; default config/tea_table.yaml), ~action (pick_place), ~frame (table), ~base_frame
(base), ~object_poses (/hrc/object_poses), ~enable (true), ~busy_grace (0.5 s), ~ik_timeout (2 s),
~client_check (0.5 s).
"""

import json
import math
import queue
import sys
from typing import Any, Dict, List, Optional, Sequence, Tuple

import actionlib
import numpy as np
import rospy
import tf2_ros
from baxter_core_msgs.msg import (AssemblyState, EndEffectorCommand, EndEffectorState, EndpointState,
                                  JointCommand)
from baxter_core_msgs.srv import SolvePositionIK, SolvePositionIKRequest
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Float64
from std_srvs.srv import SetBool, SetBoolResponse

from hrc_tree import geometry, pick_place
from hrc_tree.msg import ObjectPoses, PickPlaceAction, PickPlaceFeedback, PickPlaceResult
from hrc_tree.pick_place import (AT_PLACE, ARMS, CANCELLED, GRIP, ArmReading, Coordinates, GripperReading, Job, Planner,
                                 Quaternion, joint_names)
from hrc_tree.ros import checks, convert, names, plumbing
from hrc_tree.ros.goal_client import ArmStatePublisher, ClientWatch, goal_client

SENDER = "hrc_tree_pick_place"
GRIPPER_RESEND = 0.2        # s between repeats of a gripper command not yet acknowledged
CALIBRATE_RESEND = 5.0      # s after which a calibration that has not ended is asked again
HELD_DISTANCE = 0.15        # m: an object whose bottom is this close to a gripping gripper is in it
POSES_WAIT = 3.0            # s the node waits at start-up for the first object poses (if any come)


class ServiceIK:
    """Baxter's IK service as the planner's `ik` function (blocking: for the worker thread)."""

    def __init__(self, base_frame: str, timeout: float) -> None:
        self.base_frame = base_frame
        self.timeout = timeout
        self.proxies = {arm: rospy.ServiceProxy("/ExternalTools/%s/PositionKinematicsNode/IKService" % arm,
                                                SolvePositionIK) for arm in ARMS}
        self.calls = 0

    def __call__(self, arm: str, position: Coordinates, orientation: Coordinates,
                 seed: Optional[Sequence[float]]) -> Optional[List[float]]:
        request = SolvePositionIKRequest()
        pose = PoseStamped(pose=convert.pose_msg(pick_place.vector(position), pick_place.quaternion(orientation)))
        pose.header.frame_id = self.base_frame
        pose.header.stamp = rospy.Time(0)
        request.pose_stamp = [pose]
        if seed is not None:
            request.seed_angles = [JointState(name=joint_names(arm), position=[float(v) for v in seed])]
        request.seed_mode = SolvePositionIKRequest.SEED_AUTO
        self.calls += 1
        try:
            self.proxies[arm].wait_for_service(timeout=self.timeout)
            reply = self.proxies[arm](request)
        except (rospy.ROSException, rospy.ServiceException) as err:
            rospy.logwarn_throttle(10.0, "pick_place: IK service of the %s arm: %s" % (arm, err))
            return None
        if not reply.isValid or not reply.isValid[0] or not reply.joints:
            return None
        solution = dict(zip(reply.joints[0].name, reply.joints[0].position))
        try:
            return [float(solution[name]) for name in joint_names(arm)]
        except KeyError:
            return None


class Arms:
    """The latest state of Baxter's arms and grippers, from its topics (the loop's copy)."""

    def __init__(self) -> None:
        self.joints: Dict[str, float] = {}
        self.endpoint: Dict[str, Tuple[np.ndarray, Quaternion]] = {}
        self.gripper: Dict[str, EndEffectorState] = {}
        self.robot: Optional[AssemblyState] = None

    def q(self, arm: str) -> Optional[List[float]]:
        """The arm's 7 joint positions, or None before its joint states came."""
        try:
            return [self.joints[name] for name in joint_names(arm)]
        except KeyError:
            return None

    def ready(self) -> bool:
        """Whether every state the node needs has come."""
        return (all(self.q(arm) is not None for arm in ARMS) and set(self.endpoint) >= set(ARMS)
                and set(self.gripper) >= set(ARMS) and self.robot is not None)


class PickPlaceNode:
    """The PickPlace action over Baxter's API."""

    def __init__(self) -> None:
        self.config = pick_place.load_config(plumbing.str_param("~config", ""))
        self.tree = plumbing.tree_param()
        self.frame = plumbing.str_param("~frame", "table")
        self.base_frame = plumbing.str_param("~base_frame", "base")
        self.enable = plumbing.bool_param("~enable", True)
        self.busy_grace = plumbing.number_param("~busy_grace", 0.5)
        self.ik = ServiceIK(self.base_frame, plumbing.number_param("~ik_timeout", 2.0))
        self.planner = Planner(self.config, self.ik)
        self.log = plumbing.LogOnce()
        self.inbound = checks.Inbound("pick_place")
        self.pose_senders = checks.senders("object_poses")
        self.inbox = plumbing.Inbox()
        self.plans: "queue.SimpleQueue[pick_place.Request]" = queue.SimpleQueue()
        self.arms = Arms()
        self.poses: Dict[str, Tuple[float, np.ndarray, Tuple[float, ...]]] = {}   # name -> (stamp, bottom, q)
        self.job: Optional[Job] = None               # the goal being carried out ...
        self.handle: Any = None                      # ... its action goal handle (None: its client is gone) ...
        self.place = np.zeros(3)                     # ... where its object is to stand (table) ...
        self.phase = ""                              # ... and its phase, for the log
        self.pending: Optional[Any] = None
        self.pending_since = 0.0
        self.held = False
        self.stop_when_released = False              # an orphan held before its grasp: home once released
        self.finishing = False                       # cancelled at its place pose: the place is finished
        self.placed: set = set()                     # objects placed for a client that died (a goal for one succeeds)
        self.started = False
        self.ready_at: Optional[float] = None
        self.gripper_sent: Dict[str, Tuple[str, int, float]] = {}     # arm -> (command, sequence, sent at)
        self.sequence = 0
        self.last_feedback = 0.0
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.joint_pub = {arm: rospy.Publisher("/robot/limb/%s/joint_command" % arm, JointCommand, queue_size=1,
                                               tcp_nodelay=True) for arm in ARMS}
        self.speed_pub = {arm: rospy.Publisher("/robot/limb/%s/set_speed_ratio" % arm, Float64, queue_size=1,
                                               latch=True) for arm in ARMS}
        self.gripper_pub = {arm: rospy.Publisher("/robot/end_effector/%s_gripper/command" % arm, EndEffectorCommand,
                                                 queue_size=10) for arm in ARMS}
        self.enable_pub = rospy.Publisher("/robot/set_super_enable", Bool, queue_size=10)
        put = self.inbox.put
        rospy.Subscriber("/robot/joint_states", JointState, lambda m: put(("joints", m)), queue_size=1,
                         tcp_nodelay=True)
        rospy.Subscriber("/robot/state", AssemblyState, lambda m: put(("robot", m)), queue_size=1)
        for arm in ARMS:
            rospy.Subscriber("/robot/limb/%s/endpoint_state" % arm, EndpointState,
                             lambda m, a=arm: put(("endpoint", (a, m))), queue_size=1, tcp_nodelay=True)
            rospy.Subscriber("/robot/end_effector/%s_gripper/state" % arm, EndEffectorState,
                             lambda m, a=arm: put(("gripper", (a, m))), queue_size=1)
        rospy.Subscriber(rospy.get_param("~object_poses", names.OBJECT_POSES), ObjectPoses,
                         lambda m: put(("poses", m)), queue_size=1)
        action = plumbing.str_param("~action", names.PICK_PLACE)
        self.server = actionlib.ActionServer(action, PickPlaceAction, lambda gh: put(("goal", gh)),
                                             lambda gh: put(("cancel", gh)), auto_start=False)
        self.hold_service = action.rstrip("/") + "/hold"
        self.state = ArmStatePublisher(action)
        self.clients = ClientWatch(plumbing.number_param("~client_check", 0.5), self.inbox)
        self.action = action
        plumbing.serve(self.plans, self._plan, "pick_place planner")
        rate = self.config.motion.rate
        self.timer = rospy.Timer(rospy.Duration(1.0 / rate), plumbing.timer_callback(self._tick))
        rospy.loginfo("pick_place: waiting for Baxter (/robot/state, joint states, endpoints, grippers, tf %s -> %s)",
                      self.frame, self.base_frame)

    # ------------------------------------------------------------- the loop

    def _tick(self, _event: Any) -> None:
        now = rospy.get_time()
        self._drain(now)
        if not self.started:
            self._start_up(now)
            return
        self._step(now)
        self._start_pending(now)
        self._publish_state(now)

    def _start_up(self, now: float) -> None:
        """Before serving: Baxter's states, the robot enabled, the grippers calibrated, tf."""
        if not self.arms.ready():
            return
        assert self.arms.robot is not None               # ready() waits for it
        if not self.arms.robot.enabled:
            if self.enable:
                self.enable_pub.publish(Bool(True))
            self.log.info("disabled", "pick_place: the robot is disabled%s" % (
                ": enabling it (/robot/set_super_enable)" if self.enable else "; waiting (~enable is false)"))
            return
        calibrating = False
        for arm in ARMS:
            state = self.arms.gripper[arm]
            if state.calibrated == EndEffectorState.STATE_TRUE:
                continue
            calibrating = True
            sent = self.gripper_sent.get(arm)
            if (sent is None or sent[0] != EndEffectorCommand.CMD_CALIBRATE
                    or (now - sent[2] > CALIBRATE_RESEND and state.moving != EndEffectorState.STATE_TRUE)):
                rospy.loginfo("pick_place: calibrating the %s gripper", arm)
                self._gripper_command(arm, EndEffectorCommand.CMD_CALIBRATE, {}, now)
        if calibrating:
            return
        try:
            self.tf_buffer.lookup_transform(self.base_frame, self.frame, rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
            self.log.info("tf", "pick_place: waiting for tf %s -> %s (the calibration)" % (self.frame, self.base_frame))
            return
        if not self.poses:
            if self.ready_at is None:
                self.ready_at = now
            if now - self.ready_at < POSES_WAIT:
                return                                   # where the objects are (a restart: one may be in a gripper)
            self.log.info("no-poses", "pick_place: no object poses on %s: the task file's start poses are used"
                          % rospy.resolve_name(rospy.get_param("~object_poses", names.OBJECT_POSES)))
        for arm in ARMS:
            self.speed_pub[arm].publish(Float64(1.0))
            self._gripper_command(arm, EndEffectorCommand.CMD_CONFIGURE,
                                  {"holding_force": self.config.gripper.holding_force,
                                   "moving_force": self.config.gripper.moving_force,
                                   "dead_zone": self.config.gripper.dead_zone}, now)
        rospy.Service(self.hold_service, SetBool, self._hold)
        self.server.start()
        rospy.on_shutdown(self.server.stop)     # before rospy closes the topics: actionlib's status timer
        self.started = True                     # published to a closed one at times (a traceback at Ctrl-C)
        rospy.loginfo("pick_place: serving %s with both arms of Baxter (IK service, joint commands, grippers)",
                      rospy.resolve_name(self.action))

    def _drain(self, now: float) -> None:
        for what, item in self.inbox.take():
            if what == "joints":
                self._on_joints(item)
            elif what == "robot":
                self.arms.robot = item
            elif what == "endpoint":
                arm, msg = item
                p, o = msg.pose.position, msg.pose.orientation
                self.arms.endpoint[arm] = (np.array([p.x, p.y, p.z]), (o.x, o.y, o.z, o.w))
            elif what == "gripper":
                arm, msg = item
                self.arms.gripper[arm] = msg
            elif what == "poses":
                self._on_poses(item)
            elif what == "goal":
                self._on_goal(item, now)
            elif what == "cancel":
                self._on_cancel(item, now)
            elif what == "hold":
                self._on_hold(item)
            elif what == "plan" and self.job is not None:
                self.job.planned(*item)
            elif what == "client_gone":
                self._orphan(item)

    def _on_joints(self, msg: JointState) -> None:
        if len(msg.position) != len(msg.name):
            self.log.warn("joints-length", "pick_place: /robot/joint_states with %d names and %d positions dropped"
                          % (len(msg.name), len(msg.position)))
            return
        for name, position in zip(msg.name, msg.position):
            if math.isfinite(position):
                self.arms.joints[name] = position

    def _on_poses(self, msg: ObjectPoses) -> None:
        topic = rospy.resolve_name(rospy.get_param("~object_poses", names.OBJECT_POSES))
        if not self.inbound.poses(topic, msg, self.pose_senders, self.frame):
            return
        stamp = msg.header.stamp.to_sec() or rospy.get_time()
        for name, pose in zip(msg.names, msg.poses):
            p, o = pose.position, pose.orientation
            if all(math.isfinite(v) for v in (p.x, p.y, p.z)):
                self.poses[name] = (stamp, np.array([p.x, p.y, p.z]), (o.x, o.y, o.z, o.w))

    # ------------------------------------------------------------- goals

    def _on_goal(self, handle: Any, now: float) -> None:
        job = self.job
        goal = handle.get_goal()
        if (job is not None and goal.object == job.name and not (job.cancelled or job.failure)
                and job.outcome is None):
            self._adopt(handle)
            return
        if self.pending is not None:
            self._refuse(self.pending, "replaced by a newer goal")
        self.pending, self.pending_since = handle, now

    def _adopt(self, handle: Any) -> None:
        """A goal for the object the arm is working on continues that work (a restarted client)."""
        job = self.job
        assert job is not None                           # _on_goal adopts a goal only for a running job
        if self.handle is not None:
            self.handle.set_canceled(PickPlaceResult(False, "superseded by a new goal for the same object", job.arm),
                                     "superseded")
        handle.set_accepted()
        self.handle = handle
        self.stop_when_released = False
        self.clients.watch(handle.get_goal_id().id)
        rospy.loginfo("pick_place: a new goal for %s from %s: continuing (%s)", job.name,
                      goal_client(handle.get_goal_id().id), job.phase)

    def _orphan(self, goal_id: str) -> None:
        """The client of the running goal is gone: abort it; stop before the grasp, finish the place
        after it; a hold in force stays in force; then wait for a client."""
        job = self.job
        if job is None or self.handle is None or self.handle.get_goal_id().id != goal_id:
            return
        handle, self.handle = self.handle, None
        client = goal_client(goal_id)
        handle.set_aborted(PickPlaceResult(False, "client %s gone" % client, job.arm), "client gone")
        gripping = self._gripper_reading(job.arm).gripping
        if job.cancelled or job.failure or job.phase in AT_PLACE:
            what = "winding down"
        elif gripping or job.grasped:
            what = "finishing its place"
        elif self.held:
            self.stop_when_released = True
            what = "held; back home without it once released"
        else:
            job.cancel(self._readings())
            what = "back home without it"
        rospy.logwarn("pick_place: the client of the %s goal (%s) is gone: %s, then waiting for a client",
                      job.name, client, what)

    def _on_cancel(self, handle: Any, now: float) -> None:
        goal_id = handle.get_goal_id().id
        if self.pending is not None and goal_id == self.pending.get_goal_id().id:
            self.pending.set_canceled(PickPlaceResult(False, "cancelled before it started", ""), CANCELLED)
            self.pending = None
        elif self.job is not None and self.handle is not None and goal_id == self.handle.get_goal_id().id:
            self.held = False                            # a cancel ends a hold
            if self.job.cancel(self._readings()):
                rospy.loginfo("pick_place: %s cancelled", self.job.name)
            elif not self.job.cancelled:
                self.finishing = True
                rospy.loginfo("pick_place: %s cancelled at its place pose: the place is finished", self.job.name)

    def _refuse(self, handle: Any, why: str) -> None:
        rospy.logwarn("pick_place: %s refused: %s", handle.get_goal().object or "a goal", why)
        handle.set_rejected(PickPlaceResult(False, why, ""), why)

    def _start_pending(self, now: float) -> None:
        """Start the waiting goal once the arm is free (or the cancelled goal is going home)."""
        if self.pending is None:
            return
        job = self.job
        if job is not None:
            let_go = self.handle is None or self.finishing   # its client no longer waits on the arm
            if not (job.cancelled or let_go):
                if now - self.pending_since > self.busy_grace:
                    self._refuse(self.pending, "busy with %s: cancel it first" % job.name)
                    self.pending = None
                return
            if not (job.winding_down or (let_go and job.phase == "home")):
                return                                   # the cancelled or orphaned goal is still at work
            self._end(job.failure or (CANCELLED if job.cancelled else ""))   # the next goal starts from here
        handle, self.pending = self.pending, None
        goal = handle.get_goal()
        handle.set_accepted()
        name = goal.object
        here = self._where(name) if name in self.tree.objects else np.zeros(3)
        place = self._place(goal)
        holder = self._held_by(name)                     # in one of our grippers (a restarted node)
        if holder:
            here = np.array([here[0], here[1], 0.0])     # ours to place, not someone else's
        why = pick_place.refusal(self.config.checks, name, list(self.tree.objects), goal.arm or holder, here, place)
        if why.endswith("already at its goal") and name in self.placed:
            handle.set_succeeded(PickPlaceResult(True, "", goal.arm))     # this arm placed it: done
            return
        if why:
            rospy.logwarn("pick_place: %s refused: %s", name, why)
            handle.set_aborted(PickPlaceResult(False, why, goal.arm), why)
            return
        pick = self._to_base(here)
        arms = (holder,) if holder else pick_place.arms_for(goal.arm, pick)
        self.handle, self.place = handle, place
        self.job = Job(self.config, name, arms, pick, self._to_base(place), self._readings(), holding=bool(holder))
        if holder:
            rospy.loginfo("pick_place: %s is in the %s gripper already: placing it", name, holder)
        self.held = self.stop_when_released = self.finishing = False   # a goal for another object ends a hold
        self.placed.discard(name)
        self.clients.watch(handle.get_goal_id().id)
        rospy.loginfo("pick_place: %s: planning (%s)", name, " or ".join(arms))

    def _held_by(self, name: str) -> str:
        """The arm whose gripper holds `name` now (gripping, the object by its gripper), or ''."""
        if name not in self.poses:
            return ""
        at = self._to_base(self.poses[name][1])
        for arm in ARMS:
            gripper = self._gripper_reading(arm)
            if gripper.gripping and np.linalg.norm(at - self.arms.endpoint[arm][0]) < HELD_DISTANCE:
                return arm
        return ""

    def _place(self, goal: Any) -> np.ndarray:
        """Where the goal's object is to stand (table frame)."""
        if goal.use_goal_pose:
            spec = self.tree.objects.get(goal.object)
            return np.asarray(spec.goal if spec is not None else (0.0, 0.0, 0.0), dtype=float)
        p = goal.place_pose.position
        return np.array([p.x, p.y, p.z])

    def _where(self, name: str) -> np.ndarray:
        """Where the object stands (table frame): its latest pose, else the task file's start."""
        if name in self.poses:
            return self.poses[name][1]
        return np.asarray(self.tree.objects[name].start, dtype=float)

    def _to_base(self, point: Coordinates) -> np.ndarray:
        """A table-frame point in Baxter's base frame (tf; the transform is static)."""
        t = self.tf_buffer.lookup_transform(self.base_frame, self.frame, rospy.Time(0)).transform
        q = t.rotation
        turned = geometry.rotation_matrix((q.x, q.y, q.z, q.w)) @ np.asarray(point, dtype=float)
        return turned + (t.translation.x, t.translation.y, t.translation.z)

    def _readings(self) -> Dict[str, ArmReading]:
        """Each arm as its topics last told."""
        out = {}
        for arm in ARMS:
            at, orientation = self.arms.endpoint[arm]
            q = self.arms.q(arm)
            assert q is not None                         # read once the arms are ready()
            out[arm] = ArmReading(q, pick_place.vector(at), orientation, self._gripper_reading(arm))
        return out

    # ------------------------------------------------------------- planning (worker thread)

    def _plan(self, request: pick_place.Request) -> None:
        """On the worker thread: solve a plan with the IK service; the loop collects it."""
        self.inbox.put(("plan", (request.id, self.planner.solve(request))))

    # ------------------------------------------------------------- running

    def _step(self, now: float) -> None:
        job = self.job
        if job is None:
            return
        request = job.take_request()
        if request is not None:
            self.plans.put(request)
        step = job.tick(now, self._readings())
        if step.phase != self.phase:
            self.phase = step.phase
            rospy.loginfo("pick_place: %s %s%s", job.name, step.phase,
                          " (the %s arm)" % job.arm if step.phase == "approach" else "")
        if step.target is not None:
            self._command(job.arm, step.target)
        if step.gripper:
            self._gripper_go(job.arm, step.gripper, now)
        if now - self.last_feedback >= 0.1 and self.handle is not None:
            self.last_feedback = now
            self.handle.publish_feedback(PickPlaceFeedback(phase=step.phase, progress=step.progress))
        if step.failure and job.outcome is None and not job.cancelled:
            self.log.warn("failure-" + job.name, "pick_place: %s" % job.failure)
        if job.outcome is not None:
            self._end(job.outcome or self._placement(job))

    def _placement(self, job: Job) -> str:
        """'' when the object stands at its goal (or no fresh pose says otherwise), else why not."""
        if job.name not in self.poses:
            return ""
        stamp, bottom, orientation = self.poses[job.name]
        if rospy.get_time() - stamp > self.config.checks.pose_timeout:
            return ""
        return pick_place.placement(self.config, job.name, bottom, orientation, self.place)

    def _end(self, why: str) -> None:
        """Report the goal's outcome to its client (if it is still there); the arm is free."""
        job, self.job = self.job, None
        handle, self.handle = self.handle, None
        self.finishing = False
        self.clients.watch("")
        if job is None:
            return
        if not why and job.grasped and handle is None:
            self.placed.add(job.name)                    # placed for a client that died: its successor's goal succeeds
        result = PickPlaceResult(not why, why, job.arm)
        if not why:
            rospy.loginfo("pick_place: %s placed%s", job.name, "" if handle else " (its client is gone)")
        elif why != CANCELLED:
            rospy.logwarn("pick_place: %s failed: %s", job.name, why)
        if handle is None:
            return
        if not why:
            handle.set_succeeded(result)
        elif why == CANCELLED:
            handle.set_canceled(result, why)
        else:
            handle.set_aborted(result, why)

    def _gripper_reading(self, arm: str) -> GripperReading:
        state = self.arms.gripper[arm]
        sent = self.gripper_sent.get(arm)
        acknowledged = (sent is not None and state.command_sender == SENDER
                        and state.command_sequence == sent[1])
        return GripperReading(acknowledged, state.gripping == EndEffectorState.STATE_TRUE,
                              state.missed == EndEffectorState.STATE_TRUE,
                              state.moving == EndEffectorState.STATE_TRUE, float(state.position))

    def _command(self, arm: str, q: Sequence[float]) -> None:
        self.joint_pub[arm].publish(JointCommand(mode=JointCommand.POSITION_MODE, command=[float(v) for v in q],
                                                 names=joint_names(arm)))

    def _gripper_go(self, arm: str, what: str, now: float) -> None:
        """Ask the gripper to close (GRIP) or open; repeated until its state acknowledges it."""
        args = {"position": 0.0 if what == GRIP else 100.0}
        sent = self.gripper_sent.get(arm)
        if sent is not None and sent[0] == json.dumps(args):
            if self._gripper_reading(arm).acknowledged or now - sent[2] < GRIPPER_RESEND:
                return
            self._publish_gripper(arm, EndEffectorCommand.CMD_GO, args, sent[1], now)
            return
        self._gripper_command(arm, EndEffectorCommand.CMD_GO, args, now)

    def _gripper_command(self, arm: str, command: str, args: Dict[str, float], now: float) -> None:
        self.sequence += 1
        self._publish_gripper(arm, command, args, self.sequence, now)

    def _publish_gripper(self, arm: str, command: str, args: Dict[str, float], sequence: int, now: float) -> None:
        text = json.dumps(args)
        msg = EndEffectorCommand(id=self.arms.gripper[arm].id, command=command, args=text, sender=SENDER,
                                 sequence=sequence)
        self.gripper_pub[arm].publish(msg)
        self.gripper_sent[arm] = (text if command == EndEffectorCommand.CMD_GO else command, sequence, now)

    # ------------------------------------------------------------- hold

    def _hold(self, request: Any) -> SetBoolResponse:
        self.inbox.put(("hold", bool(request.data)))
        return SetBoolResponse(success=True, message="held" if request.data else "resumed")

    def _on_hold(self, on: bool) -> None:
        if on != self.held:
            rospy.loginfo("pick_place: %s", "hold" if on else "resume")
        self.held = on
        if self.job is None:
            return
        if not on and self.stop_when_released:          # an orphan's hold released: it stops now
            self.stop_when_released = False
            self.job.cancel(self._readings())
            return
        self.job.hold(on, self._readings())

    # ------------------------------------------------------------- the arm's state

    def _publish_state(self, now: float) -> None:
        """`<action>/state` on every change, and every 0.5 s."""
        job = self.job
        # grasped: the gripper holds the object, or held it in this goal (it moved with the arm)
        grasped = job is not None and (job.grasped or self._gripper_reading(job.arm).gripping)
        self.state.publish(job.name if job else "", job.phase if job else "idle", grasped, self.held,
                           goal_client(self.handle.get_goal_id().id) if job and self.handle is not None else "", now)


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree pick_place"""
    return plumbing.run_node("pick_place", PickPlaceNode, argv if argv is not None else sys.argv)
