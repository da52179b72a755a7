"""Audio input for the recogniser: a sound card (python-sounddevice, PortAudio) or a WAV file played in
real time as a stand-in, both giving 16 kHz mono int16 chunks. No ROS; the `microphone` node
(hrc_tree.ros.microphone) and `python -m hrc_tree listen --mic` use it.

`open_source(device, chunk_s, gain)` gives a source; `source.read()` returns the chunks that have
arrived (never blocks); `source.close()`. A missing or busy device is a `MicrophoneError` whose
message says which and what to do; the caller retries while it is away.
"""

import math
import queue
import time
from typing import Any, List, Optional

import numpy as np

from hrc_tree.speech import RATE, parse_wav, resample

FILE_PREFIX = "file:"


class MicrophoneError(RuntimeError):
    """No device, a busy device, or one that went away; the message says which."""


def level_dbfs(samples: np.ndarray) -> float:
    """RMS level of int16 samples in dB re full scale (-inf for silence)."""
    if len(samples) == 0:
        return -math.inf
    rms = math.sqrt(float(np.mean(samples.astype(np.float64) ** 2)))
    return 20.0 * math.log10(rms / 32768.0) if rms > 0 else -math.inf


def apply_gain(samples: np.ndarray, gain: float) -> np.ndarray:
    """int16 `samples` times `gain`, clipped to the int16 range."""
    if gain == 1.0:
        return samples.astype(np.int16)
    return np.clip(np.round(samples.astype(np.float64) * gain), -32768, 32767).astype(np.int16)


class SoundDeviceSource:
    """A sound card's input through python-sounddevice: 16 kHz mono if the device takes it, else its
    default rate resampled to 16 kHz. The PortAudio callback only enqueues."""

    def __init__(self, device: Optional[str] = None, chunk_s: float = 0.1, gain: float = 1.0,
                 sd: Any = None) -> None:
        if sd is None:
            try:
                import sounddevice
            except (ImportError, OSError) as err:       # OSError: the PortAudio library is missing
                raise MicrophoneError("python-sounddevice cannot start (%s): apt-get install libportaudio2, "
                                      "pip install sounddevice" % err) from None
            sd = sounddevice
        self.sd, self.gain, self.chunk_s = sd, gain, chunk_s
        self.device = _device_id(device)
        self.name = self._check_device()
        self._chunks: "queue.SimpleQueue[np.ndarray]" = queue.SimpleQueue()
        self.overflows = 0
        self.rate = self._pick_rate()
        blocksize = max(1, int(round(chunk_s * self.rate)))
        try:
            self.stream = sd.InputStream(device=self.device, channels=1, samplerate=self.rate, dtype="int16",
                                         blocksize=blocksize, callback=self._callback)
            self.stream.start()
        except Exception as err:        # sounddevice.PortAudioError: busy, gone, refused the format
            raise MicrophoneError(_explain(err, self.name)) from None

    def _check_device(self) -> str:
        try:
            info = self.sd.query_devices(self.device, "input")
        except Exception as err:        # ValueError: no such device / no input device at all
            listing = [d["name"] for d in _devices(self.sd) if d.get("max_input_channels", 0) > 0]
            raise MicrophoneError("no input device %s (%s); input devices: %s" % (
                repr(self.device) if self.device is not None else "(the default)", err,
                ", ".join(listing) or "none: plug a microphone in, or check arecord -l")) from None
        return str(info["name"])

    def _pick_rate(self) -> int:
        try:
            self.sd.check_input_settings(device=self.device, channels=1, samplerate=RATE, dtype="int16")
            return RATE
        except Exception:
            return int(self.sd.query_devices(self.device, "input")["default_samplerate"])

    def _callback(self, indata: Any, frames: int, time_info: Any, status: Any) -> None:
        if status:
            self.overflows += 1
        self._chunks.put(np.array(indata[:, 0], dtype=np.int16))

    @property
    def active(self) -> bool:
        """The stream still runs (False once the device went away)."""
        return bool(self.stream.active)

    def read(self) -> List[np.ndarray]:
        """The 16 kHz chunks that arrived since the last read, with the gain applied."""
        out = []
        while True:
            try:
                chunk = self._chunks.get_nowait()
            except queue.Empty:
                break
            if self.rate != RATE:
                chunk = resample(chunk, self.rate, RATE)
            out.append(apply_gain(chunk, self.gain))
        if not out and not self.active:
            raise MicrophoneError("the input device %r stopped (unplugged?)" % self.name)
        return out

    def close(self) -> None:
        """Stop and close the stream."""
        try:
            self.stream.close()
        except Exception:
            pass


class WavSource:
    """A WAV file played as if a microphone heard it, in real time (chunks as the clock reaches them);
    `loop` plays it again after `pause` s. Any rate, mono 16-bit."""

    def __init__(self, path: str, chunk_s: float = 0.1, gain: float = 1.0, loop: bool = False,
                 pause: float = 1.0, clock: Any = time.monotonic) -> None:
        try:
            with open(path, "rb") as f:
                samples, rate = parse_wav(f.read())
        except OSError as err:
            raise MicrophoneError("cannot read %s: %s" % (path, err.strerror)) from None
        except Exception as err:        # SpeechError: not a mono 16-bit WAV
            raise MicrophoneError("%s: %s" % (path, err)) from None
        if len(samples) == 0:
            raise MicrophoneError("%s: no audio in it (0 frames)" % path)
        audio = resample(samples, rate, RATE) if rate != RATE else samples
        if loop:
            audio = np.concatenate([audio, np.zeros(int(pause * RATE), np.int16)])
        self.name, self.audio, self.loop, self.clock = path, apply_gain(audio, gain), loop, clock
        self.size = max(1, int(round(chunk_s * RATE)))
        self.start, self.sent = clock(), 0
        self.active = True

    def read(self) -> List[np.ndarray]:
        """The whole chunks the clock has reached; silence after the end (a microphone keeps on)."""
        due = int((self.clock() - self.start) * RATE) // self.size
        out = []
        while self.sent < due:
            begin = self.sent * self.size
            if self.loop:
                index = np.arange(begin, begin + self.size) % len(self.audio)
                out.append(self.audio[index])
            else:
                chunk = self.audio[begin:begin + self.size]
                out.append(np.concatenate([chunk, np.zeros(self.size - len(chunk), np.int16)]))
            self.sent += 1
        return out

    def close(self) -> None:
        """Nothing to release."""
        self.active = False


def open_source(device: str = "", chunk_s: float = 0.1, gain: float = 1.0, sd: Any = None) -> Any:
    """`file:PATH.wav` → WavSource (looped), else a SoundDeviceSource on `device` (an index, a name
    or part of one; '' the default input)."""
    if device.startswith(FILE_PREFIX):
        return WavSource(device[len(FILE_PREFIX):], chunk_s, gain, loop=True)
    return SoundDeviceSource(device or None, chunk_s, gain, sd=sd)


def _device_id(device: Optional[str]) -> Any:
    if device is None or device == "":
        return None
    return int(device) if str(device).isdigit() else device


def _devices(sd: Any) -> List[Any]:
    try:
        return list(sd.query_devices())
    except Exception:
        return []


def _explain(err: Exception, name: str) -> str:
    text = str(err)
    if "unavailable" in text.lower() or "busy" in text.lower() or "-9985" in text:
        return ("the input device %r is busy (another program holds it: check with fuser -v /dev/snd/*; "
                "or use the 'default' or a dsnoop/pulse device that can share it): %s" % (name, text))
    return "cannot open the input device %r: %s" % (name, text)
