"""Rest and movement of a person's hand from noisy positions: where it rests, when a movement starts
and ends, and how noisy the positions are. No fixed home zone: the hand may rest anywhere.

    motion = HandMotion(still_radius=0.015, still_time=0.3, onset_distance=0.03, noise=0.01)
    event = motion.update(t, (x, y, z))     # ONSET, STILL or ""

The hand is *still* when the samples of the last ``still_time`` seconds lie within
max(``still_radius``, 2.2·noise) RMS of their mean: fidgeting, slow drift and the sensor's noise
at rest all pass, a reach does not. While the hand rests, `rest` follows the mean of the still
samples (it drifts with a fidgeting hand), and a movement *starts* (ONSET) when two samples in a
row lie farther than max(``onset_distance``, 3·noise) from it. A movement *ends* (STILL) when
the hand is still again. The noise (m per axis) is measured between movements, from how far each
sample lies off the line through its neighbours (robust to drift and to missing frames); a
"movement" that lasts longer than any reach (3 s) was the noise of a sensor noisier than the first
guess: the hand is taken to be at rest and the noise is measured from those samples.
"""

import math
from collections import deque
from typing import Deque, List, Optional, Sequence, Tuple, Union

import numpy as np

ONSET = "onset"
STILL = "still"
_KEEP_S = 2.0            # s of samples kept
_NOISE_SAMPLES = 150     # residuals the noise is the median of
_NOISE_RANGE = (0.001, 0.05)   # m: the measured noise is clipped to this
_ENDLESS_S = 3.0         # s: a movement longer than any reach is the sensor's noise


class HandMotion:
    """The rest / movement state of one hand (see the module's doc)."""

    def __init__(self, still_radius: float, still_time: float, onset_distance: float, noise: float,
                 home: Optional[Sequence[float]] = None, home_radius: float = 0.0) -> None:
        """`home`, `home_radius`: if given, a movement inside that zone is not an onset."""
        self.still_radius = still_radius
        self.still_time = still_time
        self.onset_distance = onset_distance
        self.default_noise = noise
        self.home: Optional[np.ndarray] = None if home is None or home_radius <= 0 else np.asarray(home, dtype=float)
        self.home_radius = home_radius
        self.reset()

    def reset(self) -> None:
        """Forget the hand: the next sample is taken as a rest position."""
        self.samples: Deque[Tuple[float, np.ndarray]] = deque()
        self.rest: Optional[np.ndarray] = None     # where the hand rests (or last rested)
        self.moving = False
        self.still_since: Optional[float] = None   # while the hand is still: since when
        self.moved_at: Optional[float] = None      # the last onset
        self.rested_for = 0.0                      # s the hand had been still before the last onset
        self._still_span: Optional[Tuple[float, float]] = None   # (began, last still frame) of this stillness
        self._residuals: Deque[float] = deque(maxlen=_NOISE_SAMPLES)
        self._far = 0

    @property
    def noise(self) -> float:
        """The positions' noise per axis (m), measured at rest (the default until then)."""
        if len(self._residuals) < 20:
            return self.default_noise
        low, high = _NOISE_RANGE
        return min(high, max(low, float(np.median(self._residuals)) / 0.6745))

    def recent(self, since: float) -> List[Tuple[float, np.ndarray]]:
        """The samples at or after time `since`, oldest first."""
        return [(t, p) for t, p in self.samples if t >= since]

    def update(self, t: float, position: Union[Sequence[float], np.ndarray]) -> str:
        """One more hand sample; ONSET when a movement starts, STILL when one ends, else ''."""
        p: np.ndarray = np.asarray(position, dtype=float)
        samples = self.samples
        samples.append((t, p))
        while t - samples[0][0] > _KEEP_S:
            samples.popleft()
        if self.rest is None:
            self.rest = p.copy()
            self.still_since = t
            self._still_span = (t, t)
            return ""
        window = [q for s, q in samples if s >= t - self.still_time]
        still = False
        if len(window) >= 3 and samples[0][0] <= t - self.still_time:
            points = np.array(window)
            mean = points.mean(axis=0)
            spread = math.sqrt(float(((points - mean) ** 2).sum(axis=1).mean()))
            still = spread <= max(self.still_radius, 2.2 * self.noise)
        if not self.moving:
            self._measure_noise()
        if still:
            if self.still_since is None or self._still_span is None:   # still since its window began
                self.still_since = t if self.still_since is None else self.still_since
                self._still_span = (t - self.still_time, t)
            else:
                self._still_span = (self._still_span[0], t)
            self.rest = np.mean(window, axis=0)
        else:
            self.still_since = None
        if self.moving:
            if still:
                self.moving = False
                self._far = 0
                return STILL
            if self.moved_at is not None and t - self.moved_at > _ENDLESS_S:
                self._settle()                    # no reach lasts this long: it was noise
                return STILL
            return ""
        far = float(np.linalg.norm(p - self.rest)) > max(self.onset_distance, 3.0 * self.noise)
        in_home = self.home is not None and float(np.linalg.norm(p - self.home)) <= self.home_radius
        self._far = self._far + 1 if far and not in_home else 0
        if self._far >= 2:
            self.moving = True
            self.moved_at = t
            span = self._still_span
            self.rested_for = 0.0 if span is None else span[1] - span[0]
            self._still_span = None
            self.still_since = None
            return ONSET
        return ""

    def _settle(self) -> None:
        """Take the samples kept as the hand at rest: measure the noise from all of them."""
        self.moving = False
        self._far = 0
        kept = list(self.samples)
        for k in range(2, len(kept)):
            self._residual(kept[k - 2], kept[k - 1], kept[k])
        self.rest = np.mean([p for _, p in kept], axis=0)
        self.still_since = kept[-1][0]

    def still_for(self, t: float) -> float:
        """How long the hand has been still at time t (0 when it moves)."""
        return 0.0 if self.still_since is None else max(0.0, t - self.still_since + self.still_time)

    def _measure_noise(self) -> None:
        if len(self.samples) >= 3:
            self._residual(self.samples[-3], self.samples[-2], self.samples[-1])

    def _residual(self, first: Tuple[float, np.ndarray], middle: Tuple[float, np.ndarray],
                  last: Tuple[float, np.ndarray]) -> None:
        """The middle sample's distance from the line through its neighbours, scaled to one
        sample's noise (one residual per axis)."""
        (t0, p0), (t1, p1), (t2, p2) = first, middle, last
        span = t2 - t0
        if span <= 0 or t1 <= t0 or t2 <= t1:
            return
        a, b = (t2 - t1) / span, (t1 - t0) / span          # p1 ≈ a·p0 + b·p2
        scale = math.sqrt(1.0 + a * a + b * b)
        self._residuals.extend(float(abs(v)) / scale for v in (p1 - a * p0 - b * p2))
