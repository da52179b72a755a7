"""Audio input without hardware: a fake sounddevice module (no device, a busy one, one at 48 kHz that
goes away), and a WAV file played in real time."""

import wave

import numpy as np
import pytest

from hrc_tree import audio_in
from hrc_tree.audio_in import MicrophoneError


class PortAudioError(Exception):
    pass


class FakeStream:
    def __init__(self, sd, callback, blocksize, **_):
        self.sd, self.callback, self.blocksize, self.active = sd, callback, blocksize, False
        sd.streams.append(self)

    def start(self):
        if self.sd.busy:
            raise PortAudioError("Error opening InputStream: Device unavailable [PaErrorCode -9985]")
        self.active = True

    def close(self):
        self.active = False

    def deliver(self, samples):
        self.callback(np.asarray(samples, dtype=np.int16).reshape(-1, 1), len(samples), None, None)


class FakeSoundDevice:
    """As much of python-sounddevice as the source uses."""

    def __init__(self, devices, rates=(16000,), busy=False):
        self.devices, self.rates, self.busy, self.streams = devices, rates, busy, []

    def query_devices(self, device=None, kind=None):
        if device is None and kind is None:
            return self.devices
        inputs = [d for d in self.devices if d["max_input_channels"] > 0]
        if not inputs:
            raise PortAudioError("No input device matching %r" % (device,))
        return inputs[0]

    def check_input_settings(self, samplerate, **_):
        if samplerate not in self.rates:
            raise PortAudioError("Invalid sample rate")

    def InputStream(self, **kwargs):
        return FakeStream(self, **kwargs)


USB = {"name": "USB Audio", "max_input_channels": 1, "default_samplerate": 48000.0}


def test_no_input_device_is_a_clear_error_that_lists_what_there_is():
    sd = FakeSoundDevice([{"name": "HDMI out", "max_input_channels": 0, "default_samplerate": 48000.0}])
    with pytest.raises(MicrophoneError, match=r"no input device \(the default\).*none: plug a microphone in"):
        audio_in.open_source("", sd=sd)


def test_a_busy_device_is_a_clear_error():
    with pytest.raises(MicrophoneError, match="'USB Audio' is busy .*another program"):
        audio_in.open_source("USB", sd=FakeSoundDevice([USB], busy=True))


def test_a_48khz_device_is_resampled_to_16khz_with_the_gain_and_its_loss_is_an_error():
    sd = FakeSoundDevice([USB], rates=(48000,))
    source = audio_in.open_source("1", chunk_s=0.1, gain=2.0, sd=sd)
    stream = sd.streams[0]
    assert source.rate == 48000 and stream.blocksize == 4800
    t = np.arange(4800) / 48000.0
    stream.deliver(1000 * np.sin(2 * np.pi * 440 * t))
    chunks = source.read()
    assert [len(c) for c in chunks] == [1600] and chunks[0].dtype == np.int16
    assert 1700 < np.max(np.abs(chunks[0][200:-200])) < 2100        # 2 x 1000
    assert source.read() == []
    stream.active = False                                             # unplugged
    with pytest.raises(MicrophoneError, match="stopped"):
        source.read()


def test_the_gain_clips_and_the_level_is_in_dbfs():
    assert audio_in.apply_gain(np.array([20000, -20000], np.int16), 2.0).tolist() == [32767, -32768]
    assert audio_in.level_dbfs(np.full(100, 16384, np.int16)) == pytest.approx(-6.02, abs=0.01)
    assert audio_in.level_dbfs(np.zeros(10, np.int16)) == -np.inf


def test_a_wav_file_stands_in_for_a_microphone_in_real_time(tmp_path):
    path = tmp_path / "answer.wav"
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1), w.setsampwidth(2), w.setframerate(8000)
        w.writeframes((np.ones(4000) * 1000).astype(np.int16).tobytes())     # 0.5 s at 8 kHz
    now = [0.0]
    source = audio_in.WavSource(str(path), chunk_s=0.1, clock=lambda: now[0])
    assert source.read() == []
    now[0] = 0.25
    assert [len(c) for c in source.read()] == [1600, 1600]                 # 16 kHz, whole chunks only
    now[0] = 1.0
    rest = source.read()
    assert len(rest) == 8 and np.all(rest[-1] == 0)                         # silence after the end
    with pytest.raises(MicrophoneError, match="cannot read"):
        audio_in.open_source("file:" + str(tmp_path / "missing.wav"))
