"""The ROS names the hrc_tree nodes share (docs/DESIGN.md §5 lists each with its type, publishers and
subscribers). Per-node names that a launch may remap stay private parameters (~audio, ~answer,
~action, ~object_poses) whose defaults are these."""

ISSUE = "/hrc/issue"                    # hrc_tree/Issue: a collision the robot asks about (latched)
RESOLUTION = "/hrc/resolution"          # hrc_tree/Resolution: who keeps it
DIALOGUE = "/hrc/dialogue"              # hrc_tree/DialogueEvent: every line said and heard
OBJECT_POSES = "/hrc/object_poses"      # hrc_tree/ObjectPoses: where the objects are (the world)
HAND = "/hrc/hand"                      # geometry_msgs/PointStamped: the hand seen by the camera
AUDIO = "/hrc/audio"                    # hrc_tree/Audio: 16 kHz microphone chunks
ANSWER = "/hrc/answer"                  # std_msgs/String: a typed answer (asr topic)
PICK_PLACE = "pick_place"               # the arm's action (and <action>/hold, <action>/state)
HUMAN_ACTION = "/sim/human/action"      # std_msgs/String: the simulated person's phase (ground truth)
HUMAN_HAND_COMMAND = "/sim/human/hand_command"   # geometry_msgs/PointStamped: where the sim's hand goes
HUMAN_GRASP = "/sim/human/grasp"        # std_msgs/String: the object the sim's hand holds ('' none)
HUMAN_HAND = "/sim/human/hand"          # geometry_msgs/PointStamped: the sim's hand (ground truth)
AGENTS = "/hrc/agents"                  # param: the run's agents
SENDERS = "/hrc/senders/"               # params: /hrc/senders/<kind>, who may publish it
STAMP_WINDOW = "/hrc/stamp_window"       # param: s from now a tree status may be stamped
LAUNCH_CHECK = "/hrc/launch_check"      # param: a launch's verdict on its arguments: pending | ok | failed
FATAL = "/hrc/fatal"                    # param: the first node's FATAL; launch_check ends the launch


def tree_status(agent: str) -> str:
    """hrc_tree/TreeStatus of one agent's tree, every tick."""
    return "/hrc/%s/tree_status" % agent


def object_status(obj: str) -> str:
    """hrc_tree/ObjectStatus of one object: SimScore, Chance, Started, Done."""
    return "/hrc/objects/%s/status" % obj
