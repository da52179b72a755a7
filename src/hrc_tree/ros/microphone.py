"""`microphone` node: a sound card's input as hrc_tree/Audio (16 kHz mono int16) on /hrc/audio, for
the dialogue's recogniser (~asr speech).

Parameters:
  ~device (''): the input device: '' the system default, an index or (part of) a name as
      `python3 -m sounddevice` lists them (e.g. 'USB'), or file:PATH.wav to play a WAV file in a loop
      as if heard (a stand-in without hardware).
  ~chunk (0.1 s; 0.01-1 s): audio per message; ~gain (1.0): a linear factor applied before publishing;
  ~topic (/hrc/audio); ~retry (2 s): how often a missing, busy or lost device is tried again;
  ~level (5 s): how often the input level is logged (RMS and peak in dBFS; 0: never).
Check the input: `rostopic hz /hrc/audio` (10 Hz at chunk 0.1) and the level lines: speech at arm's
length should peak around -20 to -6 dBFS; a room at rest sits below -50 dBFS; raise ~gain (or the
mixer's capture level, alsamixer) if speech peaks below -30 dBFS.
A missing or busy device is logged as an error naming it and what to do, and tried again every
~retry s; the node keeps running.
"""

import math
import sys
from typing import Any, List, Optional

import numpy as np
import rospy
from std_msgs.msg import Header

from hrc_tree import audio_in, speech
from hrc_tree.msg import Audio
from hrc_tree.ros import names, plumbing

CHUNK_RANGE = (0.01, 1.0)      # s of audio per message: the recogniser's frames to its end-of-speech pace


class MicrophoneNode:
    """One audio source behind the audio topic, reopened while it is away."""

    def __init__(self) -> None:
        self.device = str(plumbing.str_param("~device", ""))
        self.chunk = plumbing.number_param("~chunk", 0.1)
        if not CHUNK_RANGE[0] <= self.chunk <= CHUNK_RANGE[1]:
            raise ValueError("parameter %s must be %g to %g s of audio per message, got %g"
                             % (rospy.resolve_name("~chunk"), CHUNK_RANGE[0], CHUNK_RANGE[1], self.chunk))
        self.gain = plumbing.number_param("~gain", 1.0)
        self.retry = plumbing.number_param("~retry", 2.0)
        self.level_period = plumbing.number_param("~level", 5.0, zero_ok=True)
        self.pub = rospy.Publisher(rospy.get_param("~topic", names.AUDIO), Audio, queue_size=50)
        self.source: Any = None
        self.next_try = 0.0
        self.last_error = ""
        self.window: List[np.ndarray] = []
        self.window_start = rospy.get_time()
        self.timer = rospy.Timer(rospy.Duration(min(0.02, self.chunk / 2)), plumbing.timer_callback(self._tick))
        rospy.on_shutdown(self._close)

    def _tick(self, _event: Any) -> None:
        now = rospy.get_time()
        if self.source is None:
            if now >= self.next_try:
                self._open(now)
            return
        try:
            chunks = self.source.read()
        except audio_in.MicrophoneError as err:
            self._failed(str(err), now)
            return
        for chunk in chunks:
            self.pub.publish(Audio(header=Header(stamp=rospy.Time.now()), sample_rate=speech.RATE,
                                   samples=chunk.tolist()))
        self._level(chunks, now)

    def _open(self, now: float) -> None:
        try:
            self.source = audio_in.open_source(self.device, self.chunk, self.gain)
        except audio_in.MicrophoneError as err:
            self._failed(str(err), now)
            return
        self.last_error = ""
        rospy.loginfo("microphone: %s at %d Hz -> %s, %.3g s chunks, gain %g", self.source.name,
                      getattr(self.source, "rate", speech.RATE), self.pub.resolved_name, self.chunk, self.gain)

    def _failed(self, error: str, now: float) -> None:
        self._close()
        self.next_try = now + self.retry
        if error != self.last_error:            # once per cause, not every retry
            rospy.logerr("microphone: %s; trying again every %g s", error, self.retry)
            self.last_error = error

    def _level(self, chunks: List[np.ndarray], now: float) -> None:
        if self.level_period <= 0:
            return
        self.window.extend(chunks)
        if now - self.window_start < self.level_period:
            return
        if self.window:
            x = np.concatenate(self.window)
            peak = float(np.max(np.abs(x.astype(np.int32))))
            rospy.loginfo("microphone: level %.1f dBFS RMS, peak %.1f dBFS over %.1f s",
                          audio_in.level_dbfs(x), 20 * math.log10(max(peak, 1.0) / 32768.0), now - self.window_start)
        self.window, self.window_start = [], now

    def _close(self) -> None:
        if self.source is not None:
            self.source.close()
            self.source = None


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree microphone"""
    return plumbing.run_node("microphone", MicrophoneNode, argv)


if __name__ == "__main__":
    sys.exit(main())
