# Thresholds of the human-intention pipeline (every key optional; the defaults are these values).
# hrc_tree.hand.load_hand_config reads `hand:`, hrc_tree.intention.load_intention_config `intention:`.
# Table frame: origin at the centre of the table top, x towards the human, y left, z up; metres.

hand:                          # skin-contour hand detection (hrc_tree.hand)
  hsv_low: [0, 48, 80]         # OpenCV HSV (H 0-180, S and V 0-255)
  hsv_high: [20, 255, 255]
  ycrcb_low: [0, 133, 77]      # a YCrCb skin range ANDed with the HSV one (null, null: HSV alone):
  ycrcb_high: [255, 173, 127]  # rejects Baxter's red arms and the apple, which pass the HSV range
  open_kernel: 5               # px, elliptic opening (removes specks); < 2: none
  close_kernel: 9              # px, elliptic closing (fills holes); < 2: none
  min_area: 300                # px at 640×480 (scaled to the frame's size): smaller contours are not a hand
  depth_window: 9              # px: side of the window around the centroid for the median depth
  workspace_min: [-0.30, -0.60, 0.015]   # the person's workspace; skin-coloured pixels outside
  workspace_max: [1.00, 0.60, 0.50]      # it (Baxter's red arms, the table top) are not the hand
  depth_unit: 0.001            # m per unit of a 16UC1 depth image (32FC1 is in metres)
  hand_length: 0.10            # m: the hand is the skin blob's end this long farthest from the person
  person_side: [1.0, 0.0, 0.0] # (the side the person stands); hand_length 0: the blob's centroid, as
                               # in the paper, which a skin-coloured forearm pulls up the arm

intention:                     # SimScore / Chance / Started / Done (hrc_tree.intention)
  home_centre: [0.55, 0.0, 0.15]   # where the person's hand rests; null: no home zone
  home_radius: 0.04            # m; an episode starts when the hand leaves the zone; 0: no zone
  min_displacement: 0.02       # m from H0 before a frame is scored
  margin: 4                    # Chance units (about frames) the leader must be ahead by to be Started
  margin_s: 0.06               # if set: the margin in seconds (× frame_rate), used instead of margin
                               # (0.12 suits the rules paper and reach)
  frame_rate: 30               # Hz of the hand positions
  goal_tolerance: 0.03         # m: an object this close to its goal rests there (Done)
  rule: bayes                  # paper: the paper's SimScore; reach: path + reach length; bayes: the
                               # posterior of each object under a minimum-jerk reach model (see below)
  tie_tolerance: 1.0e-9        # rule paper: SimScores this close to the highest tie
  path_tolerance: 0.05         # m, rule reach: paths this much farther from the hand tie
  reach_noise: 0.01            # m, rule reach: noise of the hand's distance from its rest position
  reach_confidence: 9.0        # rule reach: minimum-jerk fits within this many noise² of the best count
  reach_duration: [0.5, 3.0]   # s, rule reach: the shortest and the longest reach considered
  reach_slack: 0.08            # m, rule reach: slack on the reach length (grasping beside an object)
  bayes_duration: [1.0, 1.5]   # s, rule bayes: a reach's shortest and longest duration (the person's;
                               # a wider range is safer for a person not measured, and later)
  bayes_noise: 0.01            # m, rule bayes: the hand position's noise per axis
  bayes_noise_time: 0.0667     # s, rule bayes: the noise's correlation time (1/15 s)
  bayes_grasp_offset: 0.035    # m, rule bayes: the hand stops this far short of the object's centre
  bayes_grasp_spread: [0.015, 0.03]   # m, rule bayes: that grasp point's spread along and across the reach
  bayes_curve: 0.025           # m, rule bayes: spread of the reach's lateral curve
  bayes_odds: 20               # rule bayes: objects within this factor of the most likely one tie
