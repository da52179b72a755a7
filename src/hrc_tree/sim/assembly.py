"""Baxter's enable state, as /robot/state (AssemblyState) reports it (no ROS).

The robot starts disabled, as a real Baxter does. `enable(True)` enables it unless it is stopped;
`stop()` (set_super_stop: a software e-stop) disables and stops it until `reset()`
(set_super_reset), which clears the stop and any error and leaves the robot disabled. Only an
enabled robot moves (:attr:`Assembly.ready`); the node holds the joints still and drops the
commands otherwise.
"""

import enum
from dataclasses import dataclass
from typing import List

from hrc_tree.sim.ignored import Ignored


class EstopButton(enum.IntEnum):
    """AssemblyState.estop_button."""

    UNPRESSED = 0
    PRESSED = 1
    UNKNOWN = 2
    RELEASED = 3


class EstopSource(enum.IntEnum):
    """AssemblyState.estop_source."""

    NONE = 0
    USER = 1
    UNKNOWN = 2
    FAULT = 3
    BRAIN = 4


@dataclass
class Assembly:
    """The robot's enable state; the fields are AssemblyState's."""

    enabled: bool = False
    stopped: bool = False
    error: bool = False
    estop_button: EstopButton = EstopButton.UNPRESSED
    estop_source: EstopSource = EstopSource.NONE

    @property
    def ready(self) -> bool:
        """Enabled and ready to move."""
        return self.enabled and not self.stopped and not self.error

    def enable(self, on: bool) -> List[Ignored]:
        """set_super_enable: enable (True) or disable (False). A stopped robot stays disabled
        until it is reset."""
        if on and self.stopped:
            return [Ignored("enable-stopped", "/robot/set_super_enable true ignored: the robot is stopped "
                                              "(publish /robot/set_super_reset first)")]
        self.enabled = on
        return []

    def stop(self) -> None:
        """set_super_stop: disable and stop (a software e-stop; its source is reported UNKNOWN)."""
        self.enabled, self.stopped = False, True
        self.estop_source = EstopSource.UNKNOWN

    def reset(self) -> None:
        """set_super_reset: clear the stop and the errors; the robot is left disabled."""
        self.enabled = self.stopped = self.error = False
        self.estop_button, self.estop_source = EstopButton.UNPRESSED, EstopSource.NONE
