# The pick_place node: how Baxter picks and places the task's objects through its SDK API (the
# same on the real robot and in baxter_sim). Every key is optional (the defaults are these values);
# hrc_tree.pick_place.load_config reads it. Metres, radians, seconds.
#
# Positions of objects come in the table frame (/hrc/object_poses, or the task file's start poses
# when nothing publishes them) and are turned into Baxter's `base` frame with tf (the calibration,
# launch/calibration.launch). Poses given here are in the `base` frame.

motion:
  approach_height: 0.12     # m above the grasp point: approach and retreat
  lift_height: 0.15         # m the object is lifted before carrying
  speed_scale: 0.6          # share of the joints' velocity limits a move may use at its peak
  velocity_limits: [1.5, 1.5, 1.5, 1.5, 4.0, 4.0, 4.0]   # rad/s of s0 s1 e0 e1 w0 w1 w2 (Baxter's URDF)
  line_step: 0.03           # m between IK waypoints of a straight (vertical) move
  grasp_below: 0.015        # m the gripper frame (the fingertips) goes below the grasp point
  place_above: 0.005        # m above the table the object is released
  settle_error: 0.02        # rad: a move has arrived when every joint is this close
  settle_time: 1.0          # s a move may take beyond its trajectory to arrive
  rate: 100                 # Hz of the joint commands (baxter_interface streams at 100 Hz)
  plan_timeout: 10.0        # s a goal may wait for its plan (the IK service's answers) before it fails
  home: [0.25, 0.40, 0.15]  # the left gripper's rest position in `base`, pointing down (right: y mirrored)

gripper:
  timeout: 3.0              # s for the gripper to grip or release before the goal fails
  holding_force: 40.0       # percent, sent with `configure` at start-up
  moving_force: 40.0
  dead_zone: 5.0            # percent: closed or open to within this is there (baxter_interface's default)

checks:
  table_size: [0.60, 1.20]  # m: the table top, centred on the table frame's origin (pick and place only there)
  on_table: 0.02            # m: an object whose bottom is higher than this is held by someone
  goal_tolerance: 0.02      # m: an object this close to its goal is placed (and "already at its goal")
  pose_timeout: 1.0         # s: object poses older than this are not used to check a placement

# Where each object is grasped: grasp_height above its bottom (the fingers close there), the
# gripper's yaws to try in degrees (fingers closing along base y turned by yaw), and whether it must
# stand upright once placed (a sphere need not).
objects:
  cup: {grasp_height: 0.07, yaws: [0, 90, -90]}
  teapot: {grasp_height: 0.115, yaws: [0, 90, -90]}
  apple: {grasp_height: 0.028, yaws: [0, 90, -90], upright: false}
  burger: {grasp_height: 0.025, yaws: [0, 90, -90]}
