"""Speech adapters of the dialogue (docs/DESIGN.md §7): the robot's voice, synthesised answers, and a yes/no
recogniser. No ROS; a node feeds them and polls them from its loop, nothing here blocks it.

- `EspeakTTS` (~tts espeak) speaks through an `espeak-ng` subprocess; `PrintTTS` (~tts none) prints.
  Both: `say(text)`, then `poll()` each tick returns how many lines have been said since the last poll.
- `synthesize(text, voice, speed, pitch)`: 16 kHz int16 audio of a line (espeak-ng --stdout, resampled
  from 22050 Hz with a windowed-sinc filter in numpy), for the simulated person and the tests.
- `YesNoRecognizer` (~asr speech): pocketsphinx 5 with the en-us acoustic model shipped in the wheel,
  a JSGF grammar per polarity of the answers (hrc_tree.dialogue.Vocabulary: a phrasing, with a filler
  before and after) and a free phone loop, side by side; the robot's own line is a path of its own
  (`robot_says`). `decode(samples)` takes one utterance; `feed(chunk)` + `end_of_utterance()` take a
  16 kHz stream in chunks and find the utterances with `EnergyEndpointer`: the phone loop decodes
  each while it is spoken, the grammars take it whole at a pause (little is left when it ends). A
  polarity that does not clearly beat the other one and the phone loop comes back as UNCLEAR (the
  dialogue asks again) rather than as a guess; the robot's own words heard back are nothing heard.
"""

import math
import os
import shutil
import subprocess
import sys
from collections import deque
from dataclasses import dataclass
from typing import Callable, Deque, Dict, List, Optional, TextIO, Tuple, Union

import numpy as np

from hrc_tree.dialogue import DEFAULT_VOCABULARY, NO, YES, ASRConfig, Vocabulary, classify, words_of

RATE = 16000            # Hz of every audio buffer here
FRAME = RATE // 100     # samples in a 10 ms frame (also pocketsphinx's frame)
UNCLEAR = "<unclear>"   # words of a low-confidence recognition; classify() reads neither yes nor no

Audio = Union[bytes, np.ndarray]


class SpeechError(RuntimeError):
    """A speech tool that is missing or failed; the message says which and what to do."""


def _binary(name: str) -> str:
    path = shutil.which(name)
    if path is None:
        raise SpeechError("%s not found on PATH: install it (apt-get install espeak-ng), "
                          "or run without speech output (~tts none)" % name)
    return path


def samples_of(audio: Audio) -> np.ndarray:
    """int16 samples from an int16 array or little-endian 16-bit bytes."""
    if isinstance(audio, (bytes, bytearray, memoryview)):
        if len(audio) % 2:
            raise ValueError("16-bit audio has an even number of bytes, got %d" % len(audio))
        return np.frombuffer(bytes(audio), dtype="<i2").astype(np.int16)
    samples = np.asarray(audio)
    if samples.ndim != 1 or samples.dtype != np.int16:
        raise ValueError("expected a 1-D int16 array, got %s %s" % (samples.dtype, samples.shape))
    return samples


def _energies(samples: np.ndarray) -> np.ndarray:
    """dB (re 1 LSB²) of each whole 10 ms frame."""
    n = len(samples) // FRAME
    frames: np.ndarray = samples[:n * FRAME].astype(np.float64).reshape(n, FRAME)
    return 10.0 * np.log10(np.mean(frames * frames, axis=1) + 1.0)


# --------------------------------------------------------------------------- speech out


class PrintTTS:
    """~tts none: each line is printed and counts as said at once."""

    def __init__(self, stream: Optional[TextIO] = None, prefix: str = "robot says: ") -> None:
        self.stream = stream
        self.prefix = prefix
        self._said = 0

    def say(self, text: str) -> None:
        """Print the line."""
        print(self.prefix + text, file=self.stream or sys.stdout, flush=True)
        self._said += 1

    def poll(self) -> int:
        """Lines said since the last poll."""
        said, self._said = self._said, 0
        return said

    def close(self) -> None:
        """Nothing to stop."""


class EspeakTTS:
    """~tts espeak: lines spoken by espeak-ng subprocesses, one after the other, never blocking."""

    def __init__(self, voice: str = "en-us", speed: int = 160, pitch: int = 50, binary: str = "espeak-ng",
                 warn: Optional[Callable[[str], None]] = None) -> None:
        self.command = [_binary(binary), "-v", voice, "-s", str(speed), "-p", str(pitch)]
        self.warn = warn or (lambda text: print(text, file=sys.stderr))
        tried = subprocess.run(self.command + ["-q", ""], capture_output=True, text=True)   # (start-up only)
        if tried.returncode != 0 and "voice does not exist" in tried.stderr:     # (other failures: at each line)
            raise SpeechError("espeak-ng has no voice %r: pick one of `espeak-ng --voices` (tts: voice: in the "
                              "dialogue settings)" % voice)
        self._lines: Deque[str] = deque()
        self._proc: Optional["subprocess.Popen[bytes]"] = None
        self._said = 0

    @property
    def busy(self) -> bool:
        """A line is being spoken or waits its turn."""
        return self._proc is not None or bool(self._lines)

    def say(self, text: str) -> None:
        """Start speaking `text` (after the lines already given)."""
        self._lines.append(text)
        if self._proc is None:
            self._start()

    def poll(self) -> int:
        """Lines finished since the last poll; a failed espeak-ng run counts as finished, with a warning."""
        proc = self._proc
        if proc is not None and proc.poll() is not None:
            err = proc.stderr.read().decode("utf-8", "replace").strip() if proc.stderr else ""
            if proc.returncode != 0:
                self.warn("espeak-ng exited with status %d%s" % (proc.returncode, ": " + err if err else ""))
            if proc.stderr:
                proc.stderr.close()
            self._proc = None
            self._said += 1
            if self._lines:
                self._start()
        said, self._said = self._said, 0
        return said

    def close(self) -> None:
        """Stop the line being spoken and forget the others."""
        self._lines.clear()
        if self._proc is not None:
            self._proc.terminate()
            self._proc.wait()
            if self._proc.stderr:
                self._proc.stderr.close()
            self._proc = None

    def _start(self) -> None:
        text = self._lines.popleft()
        self._proc = subprocess.Popen(self.command + ["--", text], stdin=subprocess.DEVNULL,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def synthesize(text: str, voice: str = "en-us", speed: int = 160, pitch: int = 50, rate: int = RATE,
               binary: str = "espeak-ng") -> np.ndarray:
    """int16 mono audio at `rate` Hz of `text` said by espeak-ng, trimmed to the speech: leading and
    trailing 10 ms frames more than 50 dB below the loudest one are cut (espeak-ng pads its output with
    silence, and some voices with a faint breath), so the audio ends where the speech ends."""
    result = subprocess.run([_binary(binary), "--stdout", "-v", voice, "-s", str(speed), "-p", str(pitch),
                             "--", text], stdin=subprocess.DEVNULL, capture_output=True)
    if result.returncode != 0:
        raise SpeechError("espeak-ng failed (status %d) on %r: %s"
                          % (result.returncode, text, result.stderr.decode("utf-8", "replace").strip()))
    samples, source_rate = parse_wav(result.stdout)
    return resample(_trim(samples, source_rate), source_rate, rate)


def _trim(samples: np.ndarray, rate: int, below_db: float = 50.0) -> np.ndarray:
    frame = max(1, rate // 100)
    n = len(samples) // frame
    if n == 0:
        return samples[:0]
    x: np.ndarray = samples[:n * frame].astype(np.float64).reshape(n, frame)
    energy = 10.0 * np.log10(np.mean(x * x, axis=1) + 1.0)
    loud = np.flatnonzero(energy > energy.max() - below_db)
    return samples[loud[0] * frame:(loud[-1] + 1) * frame]


def parse_wav(data: bytes) -> Tuple[np.ndarray, int]:
    """(int16 samples, rate) of a mono 16-bit PCM WAV; a data chunk whose stated size is wrong (as when
    written to a pipe) runs to the end of the bytes."""
    if len(data) < 12 or data[:4] != b"RIFF" or data[8:12] != b"WAVE":
        raise SpeechError("not a WAV file (%d bytes)" % len(data))
    pos, rate, fmt_ok = 12, 0, False
    while pos + 8 <= len(data):
        kind, size = data[pos:pos + 4], int.from_bytes(data[pos + 4:pos + 8], "little")
        body = pos + 8
        if kind == b"fmt ":
            fmt = np.frombuffer(data[body:body + 16], dtype="<u2")
            rate = int.from_bytes(data[body + 4:body + 8], "little")
            fmt_ok = len(fmt) == 8 and fmt[0] == 1 and fmt[1] == 1 and fmt[7] == 16
        elif kind == b"data":
            if not fmt_ok:
                raise SpeechError("WAV audio is not 16-bit mono PCM")
            end = body + size if 0 < size <= len(data) - body else len(data)
            end -= (end - body) % 2
            return np.frombuffer(data[body:end], dtype="<i2").astype(np.int16), rate
        pos = body + size + (size & 1)
    raise SpeechError("WAV file without a data chunk")


def resample(samples: np.ndarray, source_rate: int, rate: int, half_width: int = 16) -> np.ndarray:
    """int16 `samples` from `source_rate` to `rate` Hz: band-limited (Hann-windowed sinc, cut-off at 95 %
    of the lower Nyquist frequency, `half_width` zero crossings each side)."""
    if source_rate <= 0 or rate <= 0:
        raise ValueError("sampling rates must be > 0, got %r and %r" % (source_rate, rate))
    x: np.ndarray = np.asarray(samples, dtype=np.float64)
    if source_rate == rate or len(x) == 0:
        return np.asarray(samples, dtype=np.int16).copy()
    step = source_rate / rate                       # input samples per output sample
    cutoff = 0.95 * min(1.0, 1.0 / step)            # of the input's Nyquist frequency
    reach = int(math.ceil(half_width / cutoff))     # input samples each side of an output sample
    taps = np.arange(-reach + 1, reach + 1)
    padded = np.concatenate([np.zeros(reach), x, np.zeros(reach + 1)])
    n_out = int(len(x) * rate // source_rate)
    out = np.empty(n_out)
    for start in range(0, n_out, 8192):             # blocks bound the memory of the tap matrix
        t = np.arange(start, min(start + 8192, n_out)) * step
        base = np.floor(t).astype(np.int64)
        index = base[:, None] + taps[None, :]
        offset = t[:, None] - index
        window = 0.5 + 0.5 * np.cos(np.pi * np.clip(offset / reach, -1.0, 1.0))
        kernel = cutoff * np.sinc(cutoff * offset) * window
        out[start:start + len(t)] = np.sum(padded[index + reach] * kernel, axis=1)
    return np.clip(np.round(out), -32768, 32767).astype(np.int16)


def chunks(samples: np.ndarray, seconds: float = 0.1, rate: int = RATE) -> List[np.ndarray]:
    """`samples` cut into consecutive chunks of `seconds` (the last one shorter), as an audio topic
    carries them."""
    size = max(1, int(round(seconds * rate)))
    return [samples[i:i + size] for i in range(0, len(samples), size)]


# --------------------------------------------------------------------------- end of utterance


class EnergyEndpointer:
    """Utterances in a 16 kHz stream, by the energy of 10 ms frames against a running noise estimate
    (the median of the last 3 s of non-speech frames; the stream's first 0.1 s calibrate it).

    An utterance starts after 30 ms of speech and ends after `end_silence` of non-speech; it is
    returned with `pre_roll` of audio before the onset and the ending silence. Utterances with less than
    `min_speech` of speech are dropped; one longer than `max_speech` is cut there (and its frames also
    feed the noise estimate, so a step up in the noise level is learnt).
    """

    ONSET = 3                       # frames of speech that start an utterance
    CALIBRATION = 10                # frames that only calibrate the noise estimate
    HISTORY = 300                   # non-speech frames kept for the noise estimate

    def __init__(self, config: ASRConfig) -> None:
        self.config = config
        self._noise: Deque[float] = deque(maxlen=self.HISTORY)
        self._rest: np.ndarray = np.zeros(0, dtype=np.int16)   # samples short of a whole frame
        keep = self.ONSET + int(round(config.pre_roll * 100))
        self._pre: Deque[Tuple[np.ndarray, float]] = deque(maxlen=keep)     # (frame, energy) before an onset
        self._run = 0
        self._frames: List[np.ndarray] = []                   # the utterance in progress
        self._energies: List[float] = []
        self._speech = 0
        self._silence = 0

    @property
    def in_speech(self) -> bool:
        """An utterance has started and not ended."""
        return bool(self._frames)

    def push(self, samples: np.ndarray) -> List[np.ndarray]:
        """Take more audio; the utterances it ended."""
        x = np.concatenate([self._rest, samples])            # a copy: the caller may reuse its buffer
        n = len(x) // FRAME
        self._rest = x[n * FRAME:].copy()
        if n == 0:
            return []
        energies = _energies(x[:n * FRAME])
        threshold = self._threshold()
        ended = []
        for i in range(n):
            frame, e = x[i * FRAME:(i + 1) * FRAME], float(energies[i])
            if len(self._noise) < self.CALIBRATION and not self._frames:
                self._noise.append(e)
                threshold = self._threshold()
                continue
            utterance = self._step(frame, e, e > threshold)
            if utterance is not None:
                ended.append(utterance)
        return ended

    def progress(self) -> List[np.ndarray]:
        """The frames of the utterance in progress (pre-roll first); [] between utterances."""
        return self._frames

    @property
    def silence(self) -> int:
        """Frames of non-speech since the last speech frame of the utterance in progress (0 between
        utterances); it ends at round(end_silence * 100)."""
        return self._silence if self._frames else 0

    def flush(self) -> Optional[np.ndarray]:
        """End the utterance in progress now (None if there is none, or it is too short)."""
        if not self._frames:
            return None
        return self._finish(cut=False)

    def reset(self, noise: bool = False) -> None:
        """Drop the utterance in progress; with `noise`, the noise estimate too (a new audio source)."""
        self._frames, self._energies, self._speech, self._silence, self._run = [], [], 0, 0, 0
        self._pre.clear()
        if noise:
            self._noise.clear()
            self._rest = self._rest[:0]

    def _threshold(self) -> float:
        noise = float(np.median(self._noise)) if self._noise else 0.0
        return max(noise + self.config.threshold_db, self.config.min_level_db)

    def _step(self, frame: np.ndarray, e: float, speech: bool) -> Optional[np.ndarray]:
        if not self._frames:
            self._pre.append((frame, e))
            self._run = self._run + 1 if speech else 0
            if not speech:
                self._noise.append(e)
            if self._run >= self.ONSET:
                self._frames = [f for f, _ in self._pre]
                self._energies = [v for _, v in self._pre]
                self._speech, self._silence = self._run, 0
                self._pre.clear()
            return None
        self._frames.append(frame)
        self._energies.append(e)
        if speech:
            self._speech, self._silence = self._speech + 1, 0
        else:
            self._silence += 1
        if self._silence >= int(round(self.config.end_silence * 100)):
            return self._finish(cut=False)
        if len(self._frames) >= int(round(self.config.max_speech * 100)):
            return self._finish(cut=True)
        return None

    def _finish(self, cut: bool) -> Optional[np.ndarray]:
        frames, energies, speech = self._frames, self._energies, self._speech
        self.reset()
        if cut:
            self._noise.extend(energies)
        if speech < int(round(self.config.min_speech * 100)):
            return None
        return np.concatenate(frames)


# --------------------------------------------------------------------------- the recogniser

ECHO = "robot_"   # dictionary prefix of the robot's own words in the grammar


@dataclass(frozen=True)
class Recognition:
    """What the recogniser made of one utterance. Scores are pocketsphinx's path scores per 10 ms
    frame (its units: about 0.1 nat), compared on the same audio."""

    words: str                  # what to pass to Negotiator.on_heard ('' nothing, UNCLEAR low confidence)
    answer: Optional[str]       # dialogue.YES, NO or None
    hypothesis: str             # the best path of the winning polarity, the robot's own words marked robot_
    margin: float = 0.0         # how much the winning polarity's best path beats the other's, per frame
    free: float = 0.0           # how much the free phone loop beats the winning path, per frame
    rejected: str = ""          # UNCLEAR: the check it failed (an ASRConfig key: yes_margin, ...), words, or gap
    #                             (audio was dropped within the utterance)
    best: str = ""              # the polarity whose grammar won (YES or NO), whatever the checks said; '' if none

    @property
    def echo(self) -> bool:
        """Only the robot's own words were heard."""
        return bool(self.hypothesis) and all(w.startswith(ECHO) for w in self.hypothesis.split())


def grammar(vocabulary: Vocabulary = DEFAULT_VOCABULARY, robot_words: Tuple[str, ...] = (),
            polarity: Optional[str] = None) -> str:
    """The JSGF grammar of the answers: a phrasing (of `polarity` only, if given) with an optional
    filler before and after; with `robot_words`, also those words (as robot_WORD) before the answer
    or alone."""
    def alternatives(phrases: Tuple[str, ...]) -> str:
        return " | ".join(phrases)
    phrasings = {YES: vocabulary.yes, NO: vocabulary.no}.get(polarity or "", vocabulary.yes + vocabulary.no)
    answer = "[<filler>] <answer> [<filler>]" if vocabulary.fillers else "<answer>"
    rules = ["<answer> = %s;" % alternatives(phrasings)]
    if vocabulary.fillers:
        rules.append("<filler> = %s;" % alternatives(vocabulary.fillers))
    if robot_words:
        top = "[<robot>+] %s | <robot>+" % answer
        rules.append("<robot> = %s;" % alternatives(tuple(ECHO + w for w in robot_words)))
    else:
        top = answer
    return "#JSGF V1.0;\ngrammar answer;\npublic <utterance> = %s;\n%s\n" % (top, "\n".join(rules))


@dataclass(frozen=True)
class _GrammarScores:
    """What the polarity grammars made of the first `samples` of an utterance."""

    samples: int
    scores: Dict[str, Optional[float]]
    hypotheses: Dict[str, str]


class YesNoRecognizer:
    """Yes/no answers from 16 kHz int16 audio: pocketsphinx 5 (en-us model of the wheel) decodes each
    utterance three times, side by side: with a grammar of the yes phrasings, with one of the no
    phrasings, and with a free phone loop. The polarity whose grammar explains the audio best is the
    answer if it beats the other polarity by `yes_margin` / `no_margin` and the phone loop does not
    beat it by more than `yes_free` / `no_free` (per frame), and a yes's margin less the phone loop's
    lead is at least `yes_score`; otherwise the answer is unclear. A yes also needs a path of the no
    grammar to beat (a no, which yields, needs none). Its words must also read as that polarity as a
    whole (hrc_tree.dialogue.classify). With `all_senones` (the default) every senone is scored in
    every frame, so the decoders' per-frame normalisers are the same and their scores compare.

    The grammars take the whole utterance at once (its own cepstral mean: +9 points right on the
    bench against decoding it as it comes, with the last voice's mean); in a stream they decode it as
    soon as half of `end_silence` has passed, so that little is left when it ends, and again only if
    the person speaks on. The phone loop decodes as the person speaks."""

    def __init__(self, config: Optional[ASRConfig] = None, vocabulary: Vocabulary = DEFAULT_VOCABULARY) -> None:
        try:
            import pocketsphinx
        except ImportError:
            raise SpeechError("pocketsphinx is not installed: pip install pocketsphinx==5.0.3 "
                              "(requirements.txt), or answer by keyboard or topic (~asr keyboard|topic)") \
                from None
        self.config = config or ASRConfig()
        self.vocabulary = vocabulary

        # bestpath off: its lattice search returned paths that end inside the grammar ("no need thank")
        # and took ten times as long (bench/README.md).
        def decoder(**beams: float) -> "pocketsphinx.Decoder":
            return pocketsphinx.Decoder(lm=None, samprate=RATE, loglevel="FATAL", bestpath=False,
                                        compallsen=self.config.all_senones, **beams)
        self._polarity = {YES: decoder(beam=self.config.beam, pbeam=self.config.beam, wbeam=self.config.word_beam),
                          NO: decoder(beam=self.config.beam, pbeam=self.config.beam, wbeam=self.config.word_beam)}
        self._free = decoder()
        model = self._free.get_config()["hmm"]
        phone_lm = os.path.join(os.path.dirname(model), "en-us-phone.lm.bin")
        self._free.add_allphone_file("free", phone_lm)
        self._free.activate_search("free")
        missing = [w for w in vocabulary.words if self._free.lookup_word(w) is None]
        if missing:
            where = ["%r (in %r)" % (w, next(p for p in vocabulary.yes + vocabulary.no + vocabulary.fillers
                                             if w in p.split())) for w in missing]
            raise SpeechError("answers: the pocketsphinx dictionary lacks %s: take them out of the phrasings"
                              % ", ".join(where))
        self._robot_words: Tuple[str, ...] = ()
        self._grammar_words: Optional[Tuple[str, ...]] = None      # the robot's words in the grammars
        self._decoding = 0                  # samples of the utterance in progress given to the phone loop
        self._early: Optional[_GrammarScores] = None    # the grammars on the utterance so far, at a pause ...
        self._early_end = 0                             # ... the samples of the utterance if that pause ends it
        self._end_frames = int(round(self.config.end_silence * 100))
        self._use_grammars()
        self._endpointer = EnergyEndpointer(self.config)
        self._rng = np.random.default_rng(0)
        self._ready: Deque[Recognition] = deque()
        self.last: Optional[Recognition] = None

    def robot_says(self, text: str) -> None:
        """The robot is saying `text`: its words, heard back through the microphone, are its own and
        not an answer (words the dictionary lacks are left out)."""
        self._robot_words = tuple(w for w in dict.fromkeys(words_of(text)) if self._free.lookup_word(w) is not None)
        self._use_grammars()

    def _use_grammars(self) -> None:
        if self._robot_words == self._grammar_words:
            return
        self._grammar_words = self._robot_words
        for polarity, d in self._polarity.items():
            for w in self._robot_words:
                if d.lookup_word(ECHO + w) is None:
                    d.add_word(ECHO + w, d.lookup_word(w), False)
            d.add_jsgf_string("answer", grammar(self.vocabulary, self._robot_words, polarity))
            d.activate_search("answer")

    # ------------------------------------------------------------------ one utterance

    def decode(self, samples: Audio) -> Tuple[str, Optional[str]]:
        """(words, answer) of one utterance, with some silence around the words (as `feed` cuts them:
        pre_roll before, end_silence after); words '' when nothing was recognised (or only the
        robot's own words), UNCLEAR when the recognition is not trusted; answer YES, NO or None."""
        self.last = self.recognize(samples)
        return self.last.words, self.last.answer

    def recognize(self, samples: Audio) -> Recognition:
        """The full Recognition of one utterance (see `decode`)."""
        x = samples_of(samples)
        if len(x) < FRAME:
            return Recognition("", None, "")
        self._free.start_utt()
        self._listen(x)
        return self._finish(x)

    def _dither(self, x: np.ndarray) -> bytes:
        noisy = x + self._rng.normal(0.0, self.config.noise_floor, len(x))
        return np.clip(np.round(noisy), -32768, 32767).astype(np.int16).tobytes()

    def _listen(self, x: np.ndarray) -> None:
        """More of the utterance in progress for the phone loop, which decodes it as it is spoken."""
        if len(x):
            self._free.process_raw(self._dither(x), full_utt=False)

    def _grammars(self, utterance: np.ndarray) -> _GrammarScores:
        """Each polarity's grammar on the whole `utterance` at once."""
        data = self._dither(utterance)
        scores: Dict[str, Optional[float]] = {}
        hypotheses: Dict[str, str] = {}
        for polarity, d in self._polarity.items():
            d.start_utt()
            d.process_raw(data, full_utt=True)
            d.end_utt()
            hyp = d.hyp()
            hypotheses[polarity] = hyp.hypstr if hyp is not None else ""
            scores[polarity] = d.get_logmath().log(hyp.score) if hyp is not None and hyp.score > 0 else None
        return _GrammarScores(len(utterance), scores, hypotheses)

    def _finish(self, utterance: np.ndarray, early: Optional[_GrammarScores] = None) -> Recognition:
        """End the phone loop's decoding of `utterance`, decode it with the grammars (unless `early`
        holds them: its speech, without the last of the ending silence), and judge."""
        self._free.end_utt()
        hyp = self._free.hyp()
        free_score = self._free.get_logmath().log(hyp.score) if hyp is not None and hyp.score > 0 else None
        g = early or self._grammars(utterance)
        scores, hypotheses = g.scores, g.hypotheses
        found: Dict[str, float] = {}                # the polarities that recognised something, in order
        for p in (YES, NO):
            score = scores[p]
            if score is not None:
                found[p] = score
        if not found:
            return Recognition("", None, "")
        best = max(found, key=found.__getitem__)
        hypothesis = hypotheses[best]
        heard = " ".join(w for w in hypothesis.split() if not w.startswith(ECHO))
        if not heard:
            return Recognition("", None, hypothesis)            # only the robot's own words
        frames = max(1, len(utterance) // FRAME)         # (the ending silence adds as much to both polarities)
        other = scores[NO if best == YES else YES]
        margin = (found[best] - other) / frames if other is not None else math.inf
        free = free_score / frames - found[best] / max(1, g.samples // FRAME) if free_score is not None else 0.0
        answer = classify(heard, self.vocabulary)
        rejected = "words" if answer != best else self._failed_check(best, margin, free)
        if rejected:
            return Recognition(UNCLEAR, None, hypothesis, margin, free, rejected, best)
        return Recognition(heard, answer, hypothesis, margin, free, best=best)

    def _failed_check(self, polarity: str, margin: float, free: float) -> str:
        """The first confidence check that `polarity` winning by `margin`, with the phone loop `free`
        above it, fails (its ASRConfig key); '' if it passes them all."""
        c = self.config
        checks: Tuple[Tuple[str, bool], ...]
        if polarity == YES:      # (an infinite margin: the no grammar found no path to weigh the yes against)
            checks = (("yes_margin", c.yes_margin <= margin < math.inf), ("yes_free", free <= c.yes_free),
                      ("yes_score", margin - free >= c.yes_score))
        else:
            checks = (("no_margin", margin >= c.no_margin), ("no_free", free <= c.no_free))
        return next((name for name, passed in checks if not passed), "")

    # ------------------------------------------------------------------ a stream

    @property
    def in_speech(self) -> bool:
        """An utterance has started in the stream and not ended."""
        return self._endpointer.in_speech

    def feed(self, chunk: Audio) -> bool:
        """Take a chunk of the 16 kHz stream; True when an utterance has ended (see end_of_utterance).
        The phone loop decodes the utterance in progress as it comes; the grammars take it when it ends."""
        for utterance in self._endpointer.push(samples_of(chunk)):
            if not self._decoding:
                self._free.start_utt()
            self._listen(utterance[self._decoding:])
            self._decoding = 0
            early, self._early = self._early, None
            if len(utterance) != self._early_end:
                early = None                                # the person spoke on after the pause
            self._ready.append(self._finish(utterance, early))
        if self._decoding and not self._endpointer.in_speech:   # dropped (too short): forget it
            self._stop()
        frames = self._endpointer.progress()
        if frames:
            if not self._decoding:
                self._free.start_utt()
            fresh = np.concatenate(frames[self._decoding // FRAME:]) if len(frames) * FRAME > self._decoding \
                else np.zeros(0, np.int16)
            self._listen(fresh)
            self._decoding += len(fresh)
            self._decode_at_pause(frames)
        return bool(self._ready)

    def _decode_at_pause(self, frames: List[np.ndarray]) -> None:
        """Half of end_silence into a pause, decode the utterance so far with the grammars: if the pause
        ends it, only the judging is left (and the phone loop's last frames)."""
        silence = self._endpointer.silence
        if silence < max(1, self._end_frames // 2):
            return
        end = (len(frames) + self._end_frames - silence) * FRAME     # the utterance's length if the pause ends it
        if self._early is None or self._early_end != end:             # (else this pause is decoded already)
            self._early = self._grammars(np.concatenate(frames))
            self._early_end = end

    def end_of_utterance(self) -> str:
        """The words of the oldest ended utterance, or of the one in progress (ended now); '' if none."""
        if self._ready:
            self.last = self._ready.popleft()
            return self.last.words
        utterance = self._endpointer.flush()
        self._early = None
        if utterance is None:
            if self._decoding:
                self._stop()
            return ""
        if not self._decoding:
            self._free.start_utt()
        self._listen(utterance[self._decoding:])
        self._decoding = 0
        self.last = self._finish(utterance)
        return self.last.words

    def reset(self, noise: bool = False) -> None:
        """Forget the audio so far (call when listening starts); the noise estimate stays unless
        `noise` (a new audio source)."""
        self._ready.clear()
        self._early = None
        self._endpointer.reset(noise)
        if self._decoding:
            self._stop()

    def _stop(self) -> None:
        self._free.end_utt()
        self._decoding = 0
