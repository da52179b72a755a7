# The tea-table scene of the simulator (baxter_sim), as in the paper's Fig. 4: Baxter and the
# person on opposite sides of a table, a Kinect v1 next to Baxter watching the person's side.
# Every key is optional (the defaults are these values); hrc_tree.sim.scene.load_scene reads it.
# Table frame (the simulator's world frame): origin at the centre of the table top, x from the
# robot towards the human, y to the robot's left, z up; metres, radians, seconds.
# The objects' start and goal positions are those of config/tea_table.yaml (a test checks it), so
# the robot's efficiency ranks the cup before the teapot and the apple before the burger.

physics:
  rate: 240                 # Hz of the physics steps
  gravity: -9.81
  solver_iterations: 10     # Bullet's constraint solver (its default 50 halves the speed; the grasp is rigid)
  real_time_factor: 1.0     # sim seconds per wall second; the node's ~real_time_factor (or "max") wins
  clock_rate: 100           # Hz of /clock (of sim time)

table:
  size: [0.60, 1.20]        # m along x and y (Baxter's pedestal stands just off its edge)
  height: 0.75              # m from the floor to the top (the floor is at z = -height)
  colour: [0.78, 0.78, 0.75, 1.0]   # light grey: a wooden brown would pass as skin

robot:
  base: [-0.50, 0.0, 0.10]  # Baxter's `base` frame in the table frame (its torso overhangs the table)
  yaw: 0.0                  # facing +x, towards the person
  urdf: ""                  # "": an official baxter_description when found, else urdf/baxter.urdf
  rest: [-0.25, 0.40, 0.25] # the left gripper's rest position (the right one's: y mirrored), pointing down
  grasp_force: 20.0         # N of each finger (Baxter's electric gripper: 20 N)

camera:                     # a Kinect v1 on a tall tripod next to Baxter (on its left, at the table's side),
  eye: [0.05, 0.95, 1.35]   # aimed at the person's side: it sees the person's hand, and Baxter's arms when
  target: [0.28, -0.05, 0.05]  # they reach, from above them (lower, Baxter's left arm hides the table)
  width: 320                # 640×480 or 320×240
  height: 240
  rate: 15                  # Hz of sim time (15-30)
  fov: 45.6                 # vertical field of view, degrees (Kinect v1: 43°-46°)
  near: 0.5                 # m: the Kinect v1 sees nothing nearer (depth 0 = no reading)
  far: 4.0
  frame: camera_rgb_optical_frame

human:                      # the simulated person's hand and forearm
  home: [0.55, 0.0, 0.15]   # where the simulated person's hand rests (the tracker needs no home zone)
  elbow: [0.85, 0.10, 0.10] # where the forearm points from the wrist (roughly the elbow)
  hand_size: [0.10, 0.085, 0.03]   # palm with fingers: length, width, thickness
  forearm_radius: 0.035
  forearm_length: 0.26
  colour: [0.86, 0.63, 0.47, 1.0]  # skin: HSV about (12, 116, 220)

objects:                    # shape: cylinder | sphere | box | teapot; size: see hrc_tree.sim.scene
  cup:
    shape: cylinder
    size: [0.026, 0.10]              # radius, height
    colour: [0.95, 0.95, 0.90, 1.0]
    mass: 0.15
    start: [-0.15, -0.20, 0.0]
    goal: [0.00, -0.35, 0.0]
  teapot:
    shape: teapot
    size: [0.055, 0.09, 0.018, 0.05] # body radius, body height, knob radius, knob height
    colour: [0.20, 0.35, 0.75, 1.0]
    mass: 0.40
    start: [0.20, -0.10, 0.0]
    goal: [0.00, -0.10, 0.0]
  apple:
    shape: sphere
    size: [0.028]                     # radius
    colour: [0.80, 0.08, 0.06, 1.0]
    mass: 0.12
    start: [-0.15, 0.20, 0.0]
    goal: [0.00, 0.15, 0.0]
  burger:
    shape: box
    size: [0.09, 0.05, 0.05]          # x, y, z: a boxed burger, grasped across y
    colour: [0.90, 0.78, 0.15, 1.0]   # a yellow box: a bun's brown would pass as skin
    mass: 0.20
    start: [0.20, 0.25, 0.0]
    goal: [0.00, 0.35, 0.0]
