# The gripper frame of one arm in the robot's base frame, on /robot/limb/<side>/endpoint_state.
Header header
geometry_msgs/Pose pose
geometry_msgs/Twist twist
geometry_msgs/Wrench wrench
