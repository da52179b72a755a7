"""Who has gone silent: peers of a tree, the robot's perception, an arm's server.

`Silence` keeps the time each source was last heard and reports, once each, when one goes silent
(longer than the timeout) and when it comes back, with how long it was silent, so that a node logs
one line per event instead of one per tick.
"""

from typing import Dict, Iterable, List, NamedTuple, Set


class SilenceEvent(NamedTuple):
    """A source went silent (`back` False: silent for `seconds` so far) or came back (`back` True:
    after `seconds` of silence); `first`: it had never been heard before."""

    name: str
    back: bool
    seconds: float
    first: bool = False


class Silence:
    """The last time each named source was heard, and its silent / back transitions."""

    def __init__(self, timeout: float, names: Iterable[str] = (), start: float = 0.0) -> None:
        self.timeout = timeout
        self.last: Dict[str, float] = {name: start for name in names}
        self.ever: Set[str] = set()          # heard at least once
        self._silent: Dict[str, float] = {}   # name -> last heard before it went silent
        self._reported: Set[str] = set()      # heard once the silence was reported

    def heard(self, name: str, t: float) -> None:
        """A message from `name` at time `t`."""
        if t >= self.last.get(name, t):
            self.last[name] = t
        if name not in self.ever and name in self._silent:
            self._reported.add(name)             # its first message ends a silence reported as "none yet"
        self.ever.add(name)

    def is_silent(self, name: str, now: float) -> bool:
        """Whether `name` has been silent longer than the timeout (never heard counts from start)."""
        return now - self.last.get(name, now) > self.timeout

    def check(self, now: float) -> List[SilenceEvent]:
        """The transitions since the last check, in name order."""
        events = []
        for name in sorted(self.last):
            last = self.last[name]
            if name in self._silent:
                if last > self._silent[name]:
                    first = name in self._reported
                    self._reported.discard(name)
                    events.append(SilenceEvent(name, True, last - self._silent.pop(name), first))
            elif now - last > self.timeout:
                self._silent[name] = last
                events.append(SilenceEvent(name, False, now - last, name not in self.ever))
        return events
