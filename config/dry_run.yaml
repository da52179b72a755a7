# Defaults of `python -m hrc_tree dry-run` (every key optional). Table frame, metres, seconds.
rate: 20            # Hz of every agent's control tick
max_time: 600       # s of simulated time before the run is called unfinished (rate × max_time <= 1e+6 ticks)
robot_spacing: 0.5  # m between the homes of several robots, along y
arm:                # a simulated robot arm
  home: [-0.45, 0.0, 0.25]   # end-effector rest position
  base: [-0.75, 0.0, 0.0]    # reach is measured from here
  reach: 1.1                 # m; farther objects are unreachable (efficiency 0)
  speed: 0.25                # m/s of the end effector
  grasp_time: 1.0
  place_time: 1.0
person:             # the simulated human, and an ideal intention tracker
  home: [0.55, 0.0, 0.15]
  reach_time: 1.2
  grasp_time: 0.5
  carry_time: 1.5
  place_time: 0.5
  return_time: 1.0
  started_after: 0.4         # share of a reach after which the tracker says Started
  patience: 2.0              # s the hand waits at an object a robot has or goes for, then gives it up
talk:               # simulated speech (the dialogue's own timings, retries and follow-up: config/dialogue.yaml's defaults)
  question_time: 3.0         # s to say a line (the question, a reply)
  reply_time: 1.0            # s from the question's end to the answer's end
engine:             # hrc_tree.engine.EngineParams
  threshold: 0.1
  falloff: 0.5
  peer_timeout: 1.0
  max_attempts: 2
  yield_hold: 15.0
  issue_timeout: 60.0
