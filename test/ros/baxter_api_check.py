#!/usr/bin/env python3
"""rostest (test/baxter_api.test): baxter_sim serves Baxter's SDK API as the real robot does, to a
client that calls it the way baxter_interface does (baxter_client.py, with its timings).

a) the robot starts disabled; /rethink/software_version; joint_states with every array filled,
   endpoint_state at 100 Hz;
b) a disabled robot holds still and says so once;
c) enable, disable, a software stop that only a reset clears;
d) a joint move (move_to_joint_positions) ends within 0.0087 rad;
e) the endpoint pose is forward kinematics of the joints;
f) IK of poses in two tf frames (one unreachable): one answer per pose; moved to, the gripper is
   within 5 mm of the pose asked; the seed modes;
g) set_speed_ratio limits a position move's speed;
h) velocity and torque commands, and joint_command_timeout: the arm holds when they stop;
i) the gripper: calibrate, close on nothing (missed), open, each acknowledged;
j) the gripper grips the cup (gripping) and lets it go;
k) the head pans and nods;
l) bad commands are logged once and ignored, and the robot stays still.
"""

import json
import math
import sys
import unittest
from typing import Dict, List

import numpy as np
import rospy
import rostest
import tf2_ros
from baxter_core_msgs.msg import EndEffectorCommand, JointCommand
from baxter_core_msgs.srv import SolvePositionIK, SolvePositionIKRequest, SolvePositionIKResponse
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs.msg import JointState

from baxter_client import ARM_JOINTS, JOINT_ANGLE_TOLERANCE, Gripper, Head, Limb, RobotEnable, wait_for
from hrc_tree.msg import ObjectPoses
from hrc_tree.sim.baxter import Kinematics, find_urdf
from hrc_tree.sim.scene import load_scene

DOWN = (1.0, 0.0, 0.0, 0.0)          # x, y, z, w: the gripper pointing down (pi about x)
GRASP_BELOW = 0.015                  # m the gripper frame goes below an object's grasp point


def pose_stamped(frame: str, position, orientation=DOWN) -> PoseStamped:
    msg = PoseStamped()
    msg.header.frame_id = frame
    msg.header.stamp = rospy.Time.now()
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = position
    o = msg.pose.orientation
    o.x, o.y, o.z, o.w = orientation
    return msg


def angle(a, b) -> float:
    """rad between two (x, y, z, w) quaternions."""
    return 2.0 * math.acos(min(1.0, abs(float(np.dot(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b)))))


class BaxterApiCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("baxter_api_check")
        cls.scene = load_scene()
        cls.warnings: List[str] = []
        cls.clock: List[float] = []
        cls.joint_msgs: List[JointState] = []
        cls.poses: Dict[str, object] = {}
        rospy.Subscriber("/rosout", Log, cls._rosout, queue_size=200)
        rospy.Subscriber("/clock", Clock, lambda m: cls.clock.append(m.clock.to_sec()), queue_size=10)
        rospy.Subscriber("/robot/joint_states", JointState, lambda m: cls.joint_msgs.append(m), queue_size=200)
        rospy.Subscriber("/hrc/object_poses", ObjectPoses, lambda m: cls.poses.__setitem__("latest", m), queue_size=1)
        cls.tf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.tf)
        assert wait_for(lambda: len(cls.clock) > 10, 60.0), "no /clock from baxter_sim"
        rospy.wait_for_service("/ExternalTools/right/PositionKinematicsNode/IKService", timeout=60.0)
        cls.robot = RobotEnable()
        cls.limbs = {side: Limb(side) for side in ("left", "right")}
        cls.ik = {side: rospy.ServiceProxy("/ExternalTools/%s/PositionKinematicsNode/IKService" % side,
                                           SolvePositionIK) for side in ("left", "right")}
        cls.kinematics = Kinematics(find_urdf("")[0], (0.0, 0.0, 0.0))
        cls.grippers: Dict[str, Gripper] = {}

    @classmethod
    def tearDownClass(cls) -> None:
        cls.kinematics.close()

    @classmethod
    def _rosout(cls, msg: Log) -> None:
        if msg.name == "/baxter_sim" and msg.level == Log.WARN:
            cls.warnings.append(msg.msg)

    def said(self, text: str) -> int:
        """How many of baxter_sim's warnings contain `text`."""
        return sum(text in w for w in self.warnings)

    def gripper(self, side: str) -> Gripper:
        if side not in self.grippers:
            self.grippers[side] = Gripper(side)
        return self.grippers[side]

    def settle(self, seconds: float = 0.3) -> None:
        rospy.sleep(seconds)

    def enabled(self) -> None:
        self.assertTrue(self.robot.enable(), "RobotEnable.enable() timed out")

    def request(self, side: str, poses: List[PoseStamped], mode: int = SolvePositionIKRequest.SEED_AUTO,
                seeds: List[JointState] = ()):
        return self.ik[side](SolvePositionIKRequest(pose_stamp=poses, seed_angles=list(seeds), seed_mode=mode))

    def in_base(self, frame: str, position):
        """A point of `frame` in base (tf)."""
        t = self.tf.lookup_transform("base", frame, rospy.Time(0), rospy.Duration(5.0))
        tr = t.transform.translation
        r = t.transform.rotation
        q = np.array([r.x, r.y, r.z, r.w])
        v = np.asarray(position, dtype=float)
        u, w = q[:3], q[3]
        rotated = v + 2.0 * np.cross(u, np.cross(u, v) + w * v)
        return rotated + (tr.x, tr.y, tr.z), q

    # ------------------------------------------------------------- a, b, c: state and enable

    def test_a_starts_disabled_and_serves_its_state(self) -> None:
        self.assertEqual(rospy.get_param("/rethink/software_version"), "1.2.0")
        self.assertFalse(self.robot.state.enabled)
        self.assertFalse(self.robot.state.ready)
        joints = self.joint_msgs[-1]
        self.assertTrue({n for names in ARM_JOINTS.values() for n in names} <= set(joints.name))
        for values in (joints.position, joints.velocity, joints.effort):
            self.assertEqual(len(values), len(joints.name))
            self.assertTrue(all(math.isfinite(v) for v in values))
        count = [0]
        sub = rospy.Subscriber("/robot/limb/left/endpoint_state", rospy.AnyMsg,
                               lambda m: count.__setitem__(0, count[0] + 1))
        rospy.sleep(0.5)
        count[0], start = 0, rospy.get_time()
        rospy.sleep(2.0)
        rate = count[0] / (rospy.get_time() - start)
        sub.unregister()
        self.assertTrue(85.0 <= rate <= 115.0, "endpoint_state at %.1f Hz" % rate)
        self.assertEqual(self.limbs["left"].endpoint.header.frame_id, "base")

    def test_b_a_disabled_robot_holds_still_and_says_so_once(self) -> None:
        limb = self.limbs["left"]
        before = limb.joint_angles()
        target = dict(before)
        target["left_e0"] += 0.3
        for _ in range(3):
            limb.set_joint_positions(target)
            rospy.sleep(0.1)
        rospy.sleep(1.0)
        after = limb.joint_angles()
        self.assertLess(max(abs(after[j] - before[j]) for j in before), 1e-3, "a disabled arm moved")
        self.assertEqual(self.said("joint commands ignored: the robot is disabled"), 1, self.warnings)

    def test_c_enable_disable_and_a_stop_that_only_a_reset_clears(self) -> None:
        self.enabled()
        self.assertTrue(self.robot.state.ready)
        self.assertTrue(self.robot.disable())
        self.enabled()
        self.assertTrue(self.robot.stop())
        self.assertFalse(self.robot.state.enabled)
        self.robot.enable_pub.publish(True)                      # without a reset: refused
        rospy.sleep(0.5)
        self.assertFalse(self.robot.state.enabled)
        self.assertEqual(self.said("the robot is stopped"), 1)
        self.enabled()                                            # RobotEnable.enable() resets first
        self.assertFalse(self.robot.state.stopped)

    # ------------------------------------------------------------- d, e, f: joints, endpoint, IK

    def test_d_a_joint_move_ends_within_0_0087_rad(self) -> None:
        self.enabled()
        limb = self.limbs["left"]
        target = limb.joint_angles()
        for joint, offset in (("left_s0", 0.25), ("left_e1", -0.3), ("left_w1", 0.2), ("left_w2", -0.4)):
            target[joint] += offset
        start = rospy.get_time()
        self.assertTrue(limb.move_to_joint_positions(target), "move_to_joint_positions timed out")
        rospy.loginfo("baxter_api_check: the move took %.2f s", rospy.get_time() - start)
        angles = limb.joint_angles()
        self.assertLess(max(abs(angles[j] - target[j]) for j in target), JOINT_ANGLE_TOLERANCE)

    def test_e_the_endpoint_pose_is_forward_kinematics(self) -> None:
        for side, limb in self.limbs.items():
            self.settle()
            q = [limb.angles[j] for j in ARM_JOINTS[side]]
            position, orientation = self.kinematics.fk(side, q)
            pose = limb.endpoint.pose
            self.assertLess(np.linalg.norm(np.subtract([pose.position.x, pose.position.y, pose.position.z], position)),
                            1e-3, side)
            o = pose.orientation
            self.assertLess(angle((o.x, o.y, o.z, o.w), orientation), 2e-3, side)

    def test_f_ik_in_any_frame_puts_the_gripper_within_5_mm(self) -> None:
        self.enabled()
        asked_table = (0.0, -0.25, 0.20)
        poses = [pose_stamped("table", asked_table), pose_stamped("base", (3.0, 0.0, 0.0)),
                 pose_stamped("base", (0.65, -0.35, -0.05))]
        reply = self.request("right", poses)
        self.assertEqual([len(reply.joints), len(reply.isValid), len(reply.result_type)], [3, 3, 3])
        self.assertEqual(list(reply.isValid), [True, False, True])
        self.assertEqual(reply.result_type[1], SolvePositionIKResponse.RESULT_INVALID)
        self.assertTrue(all(t != 0 for t in (reply.result_type[0], reply.result_type[2])))
        solution = dict(zip(reply.joints[0].name, reply.joints[0].position))
        self.assertEqual(sorted(solution), sorted(ARM_JOINTS["right"]))
        limb = self.limbs["right"]
        self.assertTrue(limb.move_to_joint_positions(solution))
        self.settle(0.5)
        expected, _ = self.in_base("table", asked_table)
        p = limb.endpoint.pose.position
        error = float(np.linalg.norm(np.subtract([p.x, p.y, p.z], expected)))
        rospy.loginfo("baxter_api_check: IK moved to %.1f mm of the pose asked", 1000 * error)
        self.assertLess(error, 0.005)
        # seed modes: current (the arm is there), user
        here = pose_stamped("base", (p.x, p.y, p.z))
        reply = self.request("right", [here], SolvePositionIKRequest.SEED_CURRENT)
        self.assertEqual((list(reply.isValid), list(reply.result_type)),
                         ([True], [SolvePositionIKRequest.SEED_CURRENT]))
        seed = JointState(name=list(solution), position=list(solution.values()))
        reply = self.request("right", [here], SolvePositionIKRequest.SEED_USER, [seed])
        self.assertEqual((list(reply.isValid), list(reply.result_type)), ([True], [SolvePositionIKRequest.SEED_USER]))

    # ------------------------------------------------------------- g, h: speed ratio, velocity, torque

    def joint_speed(self, joint: str, since: float) -> float:
        speeds = [abs(m.velocity[list(m.name).index(joint)]) for m in list(self.joint_msgs)
                  if m.header.stamp.to_sec() >= since]
        return max(speeds) if speeds else 0.0

    def test_g_the_speed_ratio_limits_position_moves(self) -> None:
        self.enabled()
        limb = self.limbs["left"]
        for ratio in (0.1, 0.5):
            limb.set_joint_position_speed(ratio)
            self.settle(0.2)
            target = limb.joint_angles()
            target["left_w1"] += -0.4 if ratio < 0.3 else 0.4            # (w1 rests 0.4 rad from its upper limit)
            since = rospy.get_time()
            limb.set_joint_positions({"left_w1": target["left_w1"]})          # one command, no stream
            self.assertTrue(wait_for(lambda: abs(limb.angles["left_w1"] - target["left_w1"]) < 0.01, 5.0))
            top = self.joint_speed("left_w1", since)
            rospy.loginfo("baxter_api_check: speed ratio %.1f: %.2f rad/s at most", ratio, top)
            self.assertLessEqual(top, ratio * 4.0 * 1.05)                    # w1: 4 rad/s
            self.assertGreater(top, ratio * 4.0 * 0.7)
        limb.set_joint_position_speed(0.3)

    def test_h_velocity_and_torque_commands_hold_when_they_stop(self) -> None:
        self.enabled()
        limb = self.limbs["left"]
        start = limb.angles["left_w2"]
        until = rospy.get_time() + 1.0
        wait_for(lambda: rospy.get_time() >= until, 2.0, body=lambda: limb.send(JointCommand.VELOCITY_MODE,
                                                                                {"left_w2": 0.4}))
        moved = limb.angles["left_w2"] - start
        self.assertAlmostEqual(moved, 0.4, delta=0.12)
        self.settle(0.5)                                          # 0.2 s timeout, then it holds
        held = limb.angles["left_w2"]
        rospy.sleep(1.0)
        self.assertLess(abs(limb.angles["left_w2"] - held), 2e-3, "the arm drifted after velocity commands stopped")
        limb.set_command_timeout(0.5)                             # one command: it moves for 0.5 s only
        self.settle(0.2)
        start = limb.angles["left_w2"]
        limb.send(JointCommand.VELOCITY_MODE, {"left_w2": -0.4})
        rospy.sleep(1.5)
        self.assertAlmostEqual(limb.angles["left_w2"] - start, -0.2, delta=0.07)
        limb.set_command_timeout(0.2)
        start = limb.angles["left_w2"]
        until = rospy.get_time() + 0.6
        wait_for(lambda: rospy.get_time() >= until, 2.0, body=lambda: limb.send(JointCommand.TORQUE_MODE,
                                                                                {"left_w2": 1.5}))
        self.assertGreater(limb.angles["left_w2"] - start, 0.05, "a torque on w2 did not turn it")
        self.settle(0.5)
        held = limb.angles["left_w2"]
        rospy.sleep(1.0)
        self.assertLess(abs(limb.angles["left_w2"] - held), 2e-3, "the arm drifted after torque commands stopped")

    # ------------------------------------------------------------- i, j: the gripper

    def test_i_the_gripper_calibrates_closes_and_opens_acknowledged(self) -> None:
        self.enabled()
        gripper = self.gripper("left")
        self.assertEqual(gripper.properties.ui_type, 2)
        self.assertGreater(gripper.properties.firmware_date, "2014/05/20")     # what baxter_interface 1.2.0 checks
        self.assertTrue(gripper.calibrate(), "calibrate timed out")
        self.assertEqual(gripper.state.calibrated, 1)
        self.assertTrue(gripper.close(), "close timed out")
        self.assertTrue(wait_for(lambda: gripper.state.moving == 0, 2.0))
        self.assertEqual((gripper.state.gripping, gripper.state.missed), (0, 1))
        self.assertLess(gripper.state.position, 5.0)
        self.assertEqual(gripper.state.command_sender, rospy.get_name() + "_go")
        self.assertTrue(gripper.open(), "open timed out")
        self.assertGreater(gripper.state.position, 95.0)
        self.assertTrue(gripper.acknowledged(gripper.last))

    def object_height(self, name: str) -> float:
        msg = self.poses["latest"]
        return msg.poses[list(msg.names).index(name)].position.z

    def test_j_the_gripper_grips_the_cup_and_lets_it_go(self) -> None:
        self.enabled()
        gripper, limb = self.gripper("right"), self.limbs["right"]
        self.assertTrue(gripper.calibrate())
        cup = self.scene.objects["cup"]
        grasp = (cup.start[0], cup.start[1], cup.start[2] + cup.height - 0.03 - GRASP_BELOW)
        above = (grasp[0], grasp[1], grasp[2] + 0.12)
        for point in (above, grasp):
            reply = self.request("right", [pose_stamped("table", point)])
            self.assertTrue(reply.isValid[0], "no IK for %s" % (point,))
            self.assertTrue(limb.move_to_joint_positions(dict(zip(reply.joints[0].name, reply.joints[0].position))))
        self.assertTrue(gripper.close())
        self.assertTrue(wait_for(lambda: gripper.state.moving == 0, 2.0))
        self.assertEqual((gripper.state.gripping, gripper.state.missed), (1, 0))
        self.assertGreater(gripper.state.position, 5.0)
        reply = self.request("right", [pose_stamped("table", above)], SolvePositionIKRequest.SEED_CURRENT)
        self.assertTrue(limb.move_to_joint_positions(dict(zip(reply.joints[0].name, reply.joints[0].position))))
        self.assertTrue(wait_for(lambda: self.object_height("cup") > 0.08, 2.0), "the cup was not lifted")
        wrench = limb.endpoint.wrench.force
        self.assertAlmostEqual(wrench.z, -cup.mass * 9.81, delta=0.3)          # it weighs on the hand
        self.assertTrue(gripper.open())
        self.assertEqual(gripper.state.gripping, 0)
        self.assertTrue(wait_for(lambda: self.object_height("cup") < 0.01, 3.0), "the cup did not drop")

    # ------------------------------------------------------------- k: the head

    def test_k_the_head_pans_and_nods(self) -> None:
        self.enabled()
        head = Head()
        self.assertTrue(head.set_pan(0.6), "set_pan timed out")
        self.assertTrue(wait_for(lambda: not head.state.isTurning, 3.0))
        self.assertAlmostEqual(head.state.pan, 0.6, delta=0.02)
        self.assertTrue(head.command_nod(), "command_nod timed out")
        self.assertTrue(head.set_pan(0.0))

    # ------------------------------------------------------------- l: bad commands

    def test_l_bad_commands_are_logged_once_and_ignored(self) -> None:
        self.enabled()
        limb, gripper = self.limbs["left"], self.gripper("left")
        self.assertTrue(gripper.state.calibrated or gripper.calibrate())         # go is taken once calibrated
        self.settle(0.5)
        before = limb.joint_angles()
        sequence = gripper.state.command_sequence
        bad_joint = [JointCommand(mode=1, names=["left_elbow", "left_hand"], command=[0.5, 0.5]),
                     JointCommand(mode=1, names=["left_s0"], command=[math.nan]),
                     JointCommand(mode=1, names=["left_s0", "left_s1"], command=[0.2]),
                     JointCommand(mode=99, names=["left_s0"], command=[0.2])]
        bad_gripper = [json.dumps({"position": 150.0}), "{position: 50"]
        for _ in range(2):                                          # every one twice: logged once
            for msg in bad_joint:
                limb.command_pub.publish(msg)
                rospy.sleep(0.05)
            for args in bad_gripper:
                gripper.command_pub.publish(EndEffectorCommand(id=gripper.state.id, command="go", args=args,
                                                               sender="/baxter_api_check_bad", sequence=999))
                rospy.sleep(0.05)
        rospy.sleep(1.0)
        after = limb.joint_angles()
        self.assertLess(max(abs(after[j] - before[j]) for j in before), 2e-3, "a bad command moved the arm")
        self.assertEqual(gripper.state.command_sequence, sequence, "a bad gripper command was acknowledged")
        for text in ("'left_elbow'", "not a finite number", "2 names and 1 commands", "mode 99",
                     "position must be a number from 0", "args are not JSON"):
            self.assertEqual(self.said(text), 1, "%r: %s" % (text, [w for w in self.warnings if text in w]))


if __name__ == "__main__":
    rostest.rosrun("hrc_tree", "baxter_api_check", BaxterApiCheck, sys.argv)
