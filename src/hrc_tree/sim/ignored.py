"""What the simulated robot ignored of a command, and why (no ROS): the API's modules return these
instead of acting on a bad command, and the node logs each cause once."""

from typing import NamedTuple


class Ignored(NamedTuple):
    """One part of a command that was not acted on."""

    cause: str      # a stable key (e.g. "limb-mode"): the node logs one line per cause
    text: str       # what was wrong, naming the field and the value
