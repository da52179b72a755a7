"""The package's shared enumerations: a node's state, a node's kind, an agent's kind, what an
engine asks of its executor, and what a line of the dialogue is. Each is a `str` enum, so that its members
are the very strings that travel in messages and files ("DONE", "LEAF", "robot", "start") and compare equal to them.
Also the one shared constant: how far a tree status's stamp may lie from when it arrives."""

import enum

# s: a tree status stamped farther than this from when it arrives is not believed: live, not of this run
# (hrc_tree.ros.checks, parameter /hrc/stamp_window); in a bag, drawn at its receive time (hrc_tree.timeline)
STAMP_WINDOW = 10.0


class _Named(str, enum.Enum):
    """A str enum that prints as its value ("DONE", not "State.DONE")."""

    def __str__(self) -> str:
        return str(self.value)


class State(_Named):
    """A node's display state, the four of the paper's Fig. 5 (docs/DESIGN.md §4)."""

    INACTIVE = "INACTIVE"    # not yet eligible under the task's constraints
    ACTIVE = "ACTIVE"        # eligible, not done, this agent not on it
    WORKING = "WORKING"      # this agent is on it
    DONE = "DONE"            # completed, by anyone; never reverts


class Kind(_Named):
    """A node's kind in the task tree."""

    THEN = "THEN"            # children in order
    AND = "AND"              # all children, any order
    OR = "OR"                # exactly one child
    LEAF = "LEAF"            # a behaviour on one object: pick-and-place


COMPOSITES = (Kind.THEN, Kind.AND, Kind.OR)


class AgentKind(_Named):
    """Who runs a tree: a robot (selects and executes leaves) or the robot's model of a person."""

    ROBOT = "robot"
    HUMAN = "human"


class Action(_Named):
    """What an engine asks of its executor (hrc_tree.engine.Command.action)."""

    START = "start"
    CANCEL = "cancel"
    HOLD = "hold"
    RESUME = "resume"


class LineKind(_Named):
    """What a line of the collision dialogue is (hrc_tree/DialogueEvent.kind)."""

    QUESTION = "question"    # the robot asks about a collision
    FOLLOW_UP = "follow_up"  # the robot asks whether it may take an object the person left
    SAID = "said"            # the robot's other lines: replies, giving the object up
    HEARD = "heard"          # what the robot's recogniser heard
    ANSWER = "answer"        # what a simulated person said (ground truth)
