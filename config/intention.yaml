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
  # No home zone is needed: a movement starts where the hand rested, wherever that is, once the hand
  # is onset_distance (at least 3 × the noise measured at rest) away from it.
  home_centre: null            # [x, y, z]: movements inside this zone (home_radius) are not reaches
  home_radius: 0.0             # m
  onset_distance: 0.03         # m from where the hand rested: a movement starts
  still_radius: 0.015          # m RMS (at least 2.2 × the noise) over still_time: the hand is at rest
  still_time: 0.25             # s
  reach_radius: 0.12           # m on the table plane: a rest this close to the Started object reached it
  release_distance: 0.20       # m on the table plane: the hand this far from that object has left it
  withdraw_after: 1.5          # s at rest away from the Started object: the Started is withdrawn
  hand_lost_after: 0.2         # s without the hand seen (camera dark, hand out of view): where it is
                               # is unknown, so an object that moves meanwhile is not taken by it
  issue_lapse: 3.0             # s: while the robot asks about the Started object (/hrc/issue, repeated
                               # every second while open), a hand resting elsewhere does not withdraw
                               # it (the person listens); a question not heard again this long is over
  issue_hold: 60.0             # s: no question holds it longer (the robot's issue_timeout); once the
                               # question is over, withdraw_after runs from then
  reaim_s: 0.1                 # s another object must be the sole most likely to take the Started
  min_displacement: 0.02       # m from H0 before a frame is scored
  margin: 4                    # Chance units (about frames) the leader must be ahead by to be Started
  margin_s: 0.06               # if set: the margin in seconds (× frame_rate), used instead of margin
                               # (0.12 suits the rules paper and reach)
  frame_rate: 30               # Hz of the hand positions
  goal_tolerance: 0.03         # m: an object this close to its goal rests there (Done)
  rule: bayes                  # paper: the paper's SimScore; reach: path + reach length; bayes: the
                               # posterior of each object under wide reach models (see below)
  learn: true                  # rule bayes: learn the person's reaches (the node's ~person_file keeps them)
  tie_tolerance: 1.0e-9        # rule paper: SimScores this close to the highest tie
  path_tolerance: 0.05         # m, rule reach: paths this much farther from the hand tie
  reach_noise: 0.01            # m, rule reach: noise of the hand's distance from its rest position
  reach_confidence: 9.0        # rule reach: minimum-jerk fits within this many noise² of the best count
  reach_duration: [0.5, 3.0]   # s, rule reach: the shortest and the longest reach considered
  reach_slack: 0.08            # m, rule reach: slack on the reach length (grasping beside an object)
  # rule bayes: the priors of a person never measured (learned and narrowed as reaches are done)
  bayes_duration: [0.6, 2.0]   # s: a reach's shortest and longest duration
  bayes_profiles: [0.5, 0.4, 0.3]   # velocity peaks (share of the reach): 0.5 minimum-jerk, earlier
                               # peaks a longer deceleration
  bayes_noise: 0.01            # m: the hand position's noise per axis until it is measured at rest
  bayes_misfit: 0.004          # m: added to it: how far a person's path strays from the models
  bayes_noise_time: 0.0333     # s: the noise's correlation time (faster frames weigh less)
  bayes_grasp_offset: 0.04     # m: the hand stops this far short of the object's centre, on average
  bayes_grasp_spread: [0.03, 0.04]  # m: that stop's spread along and across the reach (0-8 cm short
                               # of or beside the object)
  bayes_curve: 0.045           # m: spread of the reach's lateral curve (up to ±8 cm)
  bayes_skew: 0.1              # spread of the profile's skew: a bump along the reach, × its length
  bayes_rest: 0.015            # m: spread of where the movement starts around the rest position
  bayes_null: 0.3              # prior probability of a movement for no object (a return, a fidget)
                               # (cheaper, e.g. 0.1: earlier Started, more wrong ones; bench/README)
  bayes_null_spread: 0.4       # m: spread of where such a movement ends (around where it started; once
                               # the person's rest places are learned, up to half of them end there)
  bayes_odds: 20               # Started once an object is this many times as likely as all else together
  bayes_two: 0.0               # prior share of reaches made of two submovements (a first one towards an
                               # intermediate point, then one to the stop: a via point, a hesitation); 0: none.
                               # 0.15: fewer wrong Started, but later ones (bench/README, "Two submovements")
  bayes_via_spread: 0.08       # m: spread of that intermediate point across the way (along it: 0.5 ± 0.3 of it)
  bayes_pause: 0.0             # prior share of reaches that pause or slow down on their own path (a quarter,
                               # half or three quarters of the way, then the rest); 0: none. 0.3: hesitant
                               # reaches led by their target 7-10 points more often at half, Started no
                               # earlier by half, later ones earlier; 1.8 times the computing (bench/README)
  bayes_stop_pause: 0.0        # prior share of the hand's stops that may be a pause in the middle of the way
                               # to the object the path heads for: such a stop names a nearer object there
                               # only against that, or once still for 0.75 s; 0: at once. With bayes_pause
                               # 0.3, 0.3 takes 0.25-1 point off wrong Started where pauses made them
                               # (bench/README, "A stop on the way may be a pause")
