"""Baxter's head as /robot/head/{command_head_pan,command_head_nod,head_state} serve it (no ROS).

A HeadPanCommand sets the pan target (rad, clipped to the joint's limits) and the speed as a share
of the head's maximum (speed_ratio 0..1, clipped); its enable_pan_request enables (1) or disables
(0) the pan motor, or leaves it as it is (2); a disabled pan holds where it is. A nod (Bool true)
shows as isNodding for NOD_TIME: the model has no nod joint (Baxter's nod is a small tilt of the
screen).
"""

import enum
import math
from dataclasses import dataclass
from typing import List, Tuple

from hrc_tree.sim.ignored import Ignored

MAX_SPEED = 1.5          # rad/s at speed_ratio 1 (the simulator's own figure)
NOD_TIME = 1.0           # s a nod lasts
TURNING = 0.01           # rad from the target: still turning


class PanRequest(enum.IntEnum):
    """HeadPanCommand.enable_pan_request."""

    DISABLE = 0
    ENABLE = 1
    VOID = 2


@dataclass
class HeadStatus:
    """HeadState's fields."""

    pan: float
    is_turning: bool
    is_nodding: bool
    is_pan_enabled: bool


class Head:
    """The pan target, its speed, the pan motor's enable and the nod."""

    def __init__(self, lower: float, upper: float, pan: float) -> None:
        self.lower, self.upper = lower, upper
        self.target = min(max(pan, lower), upper)
        self.speed_ratio = 1.0
        self.pan_enabled = True
        self.nod_until = -math.inf

    def command_pan(self, target: float, speed_ratio: float, request: int, pan: float) -> List[Ignored]:
        """Take a HeadPanCommand (the head being at `pan`); what was ignored."""
        if not (math.isfinite(target) and math.isfinite(speed_ratio)):
            return [Ignored("pan-finite", "head: command_head_pan ignored: target and speed_ratio must be finite "
                                          "numbers, got %r and %r" % (target, speed_ratio))]
        if request not in {r.value for r in PanRequest}:
            return [Ignored("pan-request", "head: command_head_pan ignored: enable_pan_request %r is not 0 "
                                           "(disable), 1 (enable) or 2 (void)" % request)]
        if request != PanRequest.VOID:
            self.pan_enabled = request == PanRequest.ENABLE
        if not self.pan_enabled:
            self.target = pan
            return []
        self.target = min(max(target, self.lower), self.upper)
        self.speed_ratio = min(max(speed_ratio, 0.0), 1.0)
        return []

    def nod(self, on: bool, now: float) -> None:
        """command_head_nod: true starts a nod (one at a time)."""
        if on and now >= self.nod_until:
            self.nod_until = now + NOD_TIME

    def hold(self, pan: float) -> None:
        """Stay at `pan` (the robot was disabled)."""
        self.target = pan

    def motor(self) -> Tuple[float, float]:
        """(target rad, max velocity rad/s) of the pan joint's motor."""
        return self.target, self.speed_ratio * MAX_SPEED

    def status(self, pan: float, now: float) -> HeadStatus:
        """The state to publish, the head being at `pan`."""
        return HeadStatus(pan, self.pan_enabled and abs(pan - self.target) > TURNING, now < self.nod_until,
                          self.pan_enabled)
