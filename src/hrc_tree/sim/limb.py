"""One arm's joint controller as Baxter's /robot/limb/<side>/joint_command serves it (no ROS).

A JointCommand names some of the arm's joints, in any order, and gives each a value in one of
three modes: position (rad; RAW_POSITION is taken as position), velocity (rad/s) or torque (Nm, on
top of gravity compensation). Unknown names are ignored (the others are applied); a command with
an unknown mode, a number that is not finite, or as many names as values not, is ignored whole.
In position mode the joints move at most `speed_ratio` (set_speed_ratio: 0..1, default 0.3) of
their velocity limits, and joints not named keep their targets. Velocity and torque commands must
keep coming: when none came for `timeout` s (joint_command_timeout, default 0.2), the arm holds
its position.

    limb = Limb(ARM_JOINTS["left"], limits, positions)
    ignored = limb.command(Mode.POSITION, ["left_e1"], [1.2], now)
    limb.expire(now, positions)         # every control step, before output()
    out = limb.output()                 # what to drive: out.mode, out.values, out.max_velocity
"""

import enum
import math
from dataclasses import dataclass
from typing import List, Sequence, Tuple

import numpy as np

from hrc_tree.sim.ignored import Ignored

DEFAULT_SPEED_RATIO = 0.3
DEFAULT_TIMEOUT = 0.2      # s

Limits = Tuple[float, float, float, float]     # lower, upper (rad), velocity (rad/s), effort (Nm)


class Mode(enum.IntEnum):
    """JointCommand.mode."""

    POSITION = 1
    VELOCITY = 2
    TORQUE = 3
    RAW_POSITION = 4


@dataclass
class LimbOutput:
    """What the arm's motors are to do: per joint, in the order of Limb.joints."""

    mode: Mode                   # POSITION, VELOCITY or TORQUE
    values: List[float]          # rad, rad/s or Nm
    max_velocity: List[float]    # rad/s (position mode; 0 holds the joint still)


class Limb:
    """The arm's commanded state: its mode, one value per joint, the speed ratio and the timeout."""

    def __init__(self, joints: Sequence[str], limits: Sequence[Limits], positions: Sequence[float]) -> None:
        self.joints = tuple(joints)
        self.side = self.joints[0].split("_")[0]
        self._index = {name: k for k, name in enumerate(self.joints)}
        table = np.asarray(limits, dtype=float)
        self.lower, self.upper, self.velocity, self.effort = table.T
        self.speed_ratio = DEFAULT_SPEED_RATIO
        self.timeout = DEFAULT_TIMEOUT
        self.mode = Mode.POSITION
        self.values = np.zeros(len(self.joints))
        self.last_command = -math.inf
        self.hold(positions)

    def hold(self, positions: Sequence[float]) -> None:
        """Position mode, every joint at `positions` (its present ones)."""
        self.mode = Mode.POSITION
        self.values = np.clip(np.asarray(positions, dtype=float), self.lower, self.upper)

    def set_speed_ratio(self, value: float) -> List[Ignored]:
        """set_speed_ratio: the share of the velocity limits a position move may use (clipped to 0..1)."""
        if not math.isfinite(value):
            return [Ignored("speed-ratio", "%s arm: set_speed_ratio %r ignored: not a number" % (self.side, value))]
        self.speed_ratio = min(max(float(value), 0.0), 1.0)
        return []

    def set_timeout(self, value: float) -> List[Ignored]:
        """joint_command_timeout: s without a velocity or torque command before the arm holds."""
        if not (math.isfinite(value) and value > 0):
            return [Ignored("timeout", "%s arm: joint_command_timeout %r ignored: expected seconds > 0"
                            % (self.side, value))]
        self.timeout = float(value)
        return []

    def command(self, mode: int, names: Sequence[str], values: Sequence[float], now: float,
                positions: Sequence[float]) -> List[Ignored]:
        """Apply a JointCommand received at `now` (the arm being at `positions`); what was ignored."""
        side = self.side
        if mode not in {m.value for m in Mode}:
            return [Ignored("mode", "%s arm: joint_command mode %r ignored: expected POSITION_MODE 1, "
                                    "VELOCITY_MODE 2, TORQUE_MODE 3 or RAW_POSITION_MODE 4" % (side, mode))]
        if len(names) != len(values):
            return [Ignored("length", "%s arm: joint_command ignored: %d names and %d commands"
                            % (side, len(names), len(values)))]
        if not all(math.isfinite(v) for v in values):
            return [Ignored("finite", "%s arm: joint_command ignored: a command is not a finite number" % side)]
        unknown = sorted(set(names) - set(self._index))
        ignored = [Ignored("names", "%s arm: joint_command names %s ignored: not joints of this arm (%s)"
                           % (side, ", ".join(repr(n) for n in unknown), ", ".join(self.joints)))] if unknown else []
        known = [(self._index[n], float(v)) for n, v in zip(names, values) if n in self._index]
        if not known:
            return ignored
        kind = Mode.POSITION if mode == Mode.RAW_POSITION else Mode(mode)
        if kind != self.mode:        # a new mode: the joints not named hold (still, or where they are)
            self.values = (np.clip(np.asarray(positions, dtype=float), self.lower, self.upper)
                           if kind == Mode.POSITION else np.zeros(len(self.joints)))
            self.mode = kind
        for k, value in known:
            if kind == Mode.POSITION:
                self.values[k] = min(max(value, self.lower[k]), self.upper[k])
            else:
                limit = self.velocity[k] if kind == Mode.VELOCITY else self.effort[k]
                self.values[k] = min(max(value, -limit), limit)
        self.last_command = now
        return ignored

    def expire(self, now: float, positions: Sequence[float]) -> bool:
        """Hold the arm where it is if velocity or torque commands stopped coming; whether it did."""
        if self.mode == Mode.POSITION or now - self.last_command <= self.timeout:
            return False
        self.hold(positions)
        return True

    def output(self) -> LimbOutput:
        """The motors' commands for the present state."""
        return LimbOutput(self.mode, self.values.tolist(), (self.speed_ratio * self.velocity).tolist())
