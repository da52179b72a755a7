"""Baxter's electric gripper as /robot/end_effector/<side>_gripper/{command,state,properties}
serve it (no ROS): the command set, the parameters and the state that baxter_interface's Gripper
relies on, over the fingers of hrc_tree.sim.grasp.

Commands (EndEffectorCommand.command, with JSON args): calibrate, clear_calibration, go
({"position": 0..100}, 0 closed), grip (go 0), release (go 100), stop, reset, reboot, configure
({"velocity", "moving_force", "holding_force", "dead_zone"}: 0..100 each), no_op,
prepare_to_grip. The state echoes the command, its sender and its sequence once the command is
taken, and the same command again (a client republishes until it sees the echo) is taken once;
a command that is ignored (bad id, JSON that does not parse, a position of 150, go before
calibrate, a move while the robot is disabled, ...) is not echoed. A move closes with
`moving_force` and ends when the fingers are within `dead_zone` of the target, or stop moving
(STALL_TIME); once both fingers have touched an object the gripper holds it with `holding_force`
and reports `gripping`; a close that ends holding nothing reports `missed`. The gripper starts
uncalibrated, as a real one after the robot boots.
"""

import json
import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Protocol

from hrc_tree.sim.ignored import Ignored

HARDWARE_ID = 65538                     # the electric gripper's id (EndEffectorState.id)
ELECTRIC_GRIPPER = 2                    # EndEffectorProperties.ui_type
DEFAULT_PARAMETERS = {"velocity": 50.0, "moving_force": 40.0, "holding_force": 30.0, "dead_zone": 5.0}
FULL_STROKE_TIME = 0.4                  # s from open to closed at velocity 100 (0.8 s at the default 50)
STALL_TIME = 0.3                        # s without progress: a move is over
PROGRESS = 0.002                        # share of the opening that counts as progress
CALIBRATION_DONE = 0.02                 # share of the opening from the end of travel: calibration goes on
MOVES = ("calibrate", "go", "grip", "release")


class FingerDrive(Protocol):
    """The fingers the gripper drives (hrc_tree.sim.grasp.Grasp)."""

    opening: float      # 0 closed .. 1 open
    held: str           # the object held ('' none)
    force: float        # N per finger

    def drive(self, opening: float, force: Optional[float] = None, speed: Optional[float] = None) -> None:
        """Drive the fingers towards `opening` with at most `force` N, at `speed` (openings per s)."""


@dataclass
class GripperProperties:
    """EndEffectorProperties of the simulated electric gripper."""

    id: int = HARDWARE_ID
    ui_type: int = ELECTRIC_GRIPPER
    manufacturer: str = "Rethink Research Robot"
    product: str = "Electric Gripper"
    serial_number: str = ""
    hardware_rev: str = "simulated"
    firmware_rev: str = "hrc_tree 1.2.0"
    firmware_date: str = "2015/02/01 00:00:00"     # baxter_interface 1.2.0 wants a date after 2014/5/20
    has_calibration: bool = True
    controls_grip: bool = True
    senses_grip: bool = True
    reverses_grip: bool = True
    controls_force: bool = True
    senses_force: bool = True
    controls_position: bool = True
    senses_position: bool = True
    properties: str = "{}"


@dataclass
class GripperState:
    """EndEffectorState's fields (the flags as 0 / 1)."""

    id: int
    enabled: int
    calibrated: int
    ready: int
    moving: int
    gripping: int
    missed: int
    error: int
    reverse: int
    position: float          # percent open
    force: float             # percent of the maximum force
    state: str
    command: str
    command_sender: str
    command_sequence: int


@dataclass
class _Move:
    kind: str                # "go" or "calibrate" (closing, then opening)
    target: float            # 0..1
    closing: bool
    last: float              # the opening at the last progress
    still: float = 0.0       # s without progress


@dataclass
class ElectricGripper:
    """One electric gripper: `command()` on each command message, `update(dt)` every step."""

    side: str
    fingers: FingerDrive
    max_force: float                                  # N per finger at force 100
    parameters: Dict[str, float] = field(default_factory=lambda: dict(DEFAULT_PARAMETERS))
    calibrated: bool = False
    gripping: bool = False
    missed: bool = False
    error: bool = False
    last_command: str = ""
    sender: str = ""
    sequence: int = 0
    move: Optional[_Move] = None

    @property
    def properties(self) -> GripperProperties:
        """What the gripper is (published latched)."""
        return GripperProperties(serial_number="hrc_tree-sim-%s" % self.side)

    def command(self, hardware_id: int, name: str, args: str, sender: str, sequence: int,
                robot_enabled: bool) -> List[Ignored]:
        """Take an EndEffectorCommand; what was ignored (then nothing changed and nothing is echoed)."""
        if (name, sender, sequence) == (self.last_command, self.sender, self.sequence) and sender:
            return []            # a client republishing its command until acknowledged: taken once
        where = "%s_gripper: command %r" % (self.side, name)
        if hardware_id != HARDWARE_ID:
            return [Ignored("id", "%s ignored: id %d is not this gripper's (%d, EndEffectorState.id)"
                            % (where, hardware_id, HARDWARE_ID))]
        try:
            parsed = json.loads(args) if args.strip() else {}
        except ValueError as err:
            return [Ignored("json", "%s ignored: args are not JSON (%s): %r" % (where, err, args[:80]))]
        if not isinstance(parsed, dict):
            return [Ignored("json", "%s ignored: args must be a JSON object, got %r" % (where, args[:80]))]
        if name in MOVES and not robot_enabled:
            return [Ignored("disabled", "%s ignored: the robot is disabled (enable it first)" % where)]
        if name in ("go", "grip", "release") and not self.calibrated:
            return [Ignored("uncalibrated", "%s ignored: the gripper is not calibrated (send calibrate first)"
                            % where)]
        handler = getattr(self, "_" + name, None) if name in _COMMANDS else None
        if handler is None:
            return [Ignored("command", "%s ignored: not an electric gripper's command (%s)"
                            % (where, ", ".join(_COMMANDS)))]
        why = handler(parsed)
        if why:
            return [Ignored(name, "%s ignored: %s" % (where, why))]
        self.last_command, self.sender, self.sequence = name, sender, sequence
        return []

    # ------------------------------------------------------------- the commands (a reason, or '')

    def _no_op(self, args: Dict[str, Any]) -> str:
        return ""

    _prepare_to_grip = _no_op

    def _configure(self, args: Dict[str, Any]) -> str:
        values = {}
        for key, value in args.items():
            if key not in DEFAULT_PARAMETERS:
                return "unknown parameter %r (expected %s)" % (key, ", ".join(DEFAULT_PARAMETERS))
            if not _percent(value):
                return "%s must be a number from 0 to 100, got %r" % (key, value)
            values[key] = float(value)
        self.parameters.update(values)
        return ""

    def _calibrate(self, args: Dict[str, Any]) -> str:
        self.calibrated = self.gripping = self.missed = False
        self._start("calibrate", 0.0, speed=1.0 / FULL_STROKE_TIME, force=self.max_force)
        return ""

    def _clear_calibration(self, args: Dict[str, Any]) -> str:
        self.calibrated = False
        return ""

    def _reset(self, args: Dict[str, Any]) -> str:
        self.error = False
        return ""

    def _reboot(self, args: Dict[str, Any]) -> str:
        self.calibrated = self.error = False
        self.parameters = dict(DEFAULT_PARAMETERS)
        self._stop(args)
        return ""

    def _go(self, args: Dict[str, Any]) -> str:
        position = args.get("position")
        if not _percent(position):
            return "position must be a number from 0 (closed) to 100 (open), got %r" % (position,)
        speed = self.parameters["velocity"] / 100.0 / FULL_STROKE_TIME
        self._start("go", float(position) / 100.0, speed, self.max_force * self.parameters["moving_force"] / 100.0)
        return ""

    def _grip(self, args: Dict[str, Any]) -> str:
        return self._go({"position": 0.0})

    def _release(self, args: Dict[str, Any]) -> str:
        return self._go({"position": 100.0})

    def _stop(self, args: Dict[str, Any]) -> str:
        self.move = None
        self.fingers.drive(self.fingers.opening, force=self._holding_force())
        return ""

    # ------------------------------------------------------------- moving

    def _start(self, kind: str, target: float, speed: float, force: float) -> None:
        opening = self.fingers.opening
        closing = target < opening
        self.move = _Move(kind, target, closing, opening)
        self.missed = False
        self.gripping = self.gripping and closing and bool(self.fingers.held)
        self.fingers.drive(target, force=force, speed=speed)

    def _holding_force(self) -> float:
        return self.max_force * self.parameters["holding_force"] / 100.0

    def update(self, dt: float) -> None:
        """Follow the fingers for one step of `dt` s: end a move that arrived, held or stalled."""
        move = self.move
        if move is None:
            return
        opening = self.fingers.opening
        if abs(opening - move.last) > PROGRESS:
            move.last, move.still = opening, 0.0
        else:
            move.still += dt
        if move.kind == "go" and move.closing and self.fingers.held:
            self._end(gripping=True)
            return
        tolerance = CALIBRATION_DONE if move.kind == "calibrate" else self.parameters["dead_zone"] / 100.0
        if abs(opening - move.target) > tolerance and move.still < STALL_TIME:
            return
        if move.kind == "calibrate" and move.closing:                 # closed: now open fully
            self.move = _Move("calibrate", 1.0, False, opening)
            self.fingers.drive(1.0, force=self.max_force, speed=1.0 / FULL_STROKE_TIME)
        elif move.kind == "calibrate":
            self.calibrated = True
            self.move = None
        else:
            self._end(gripping=False)

    def _end(self, gripping: bool) -> None:
        move, self.move = self.move, None
        self.gripping = gripping
        self.missed = bool(move and move.closing and not gripping)
        if gripping:
            self.fingers.drive(move.target if move else 0.0, force=self._holding_force())

    def state(self) -> GripperState:
        """The state to publish."""
        moving = self.move is not None
        return GripperState(
            id=HARDWARE_ID, enabled=1, calibrated=int(self.calibrated), ready=int(not moving and not self.error),
            moving=int(moving), gripping=int(self.gripping and bool(self.fingers.held)), missed=int(self.missed),
            error=int(self.error), reverse=0, position=100.0 * self.fingers.opening,
            force=min(100.0, 100.0 * self.fingers.force / self.max_force) if self.max_force > 0 else 0.0,
            state="{}", command=self.last_command, command_sender=self.sender, command_sequence=self.sequence)


_COMMANDS = ("calibrate", "clear_calibration", "configure", "go", "grip", "no_op", "prepare_to_grip", "reboot",
             "release", "reset", "stop")


def _percent(value: Any) -> bool:
    """A number from 0 to 100 (not a bool)."""
    return (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
            and 0.0 <= value <= 100.0)
