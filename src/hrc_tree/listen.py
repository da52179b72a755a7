"""`python -m hrc_tree listen FILE.wav | --mic`: what the dialogue's recogniser makes of your voice.
Each utterance found in the audio is printed with the words heard, the polarity the dialogue would
take (yes, no, or unclear: asked again) and the confidence figures it was judged on."""

import argparse
import sys
import time
from typing import List, Optional, Sequence

import numpy as np

from hrc_tree import audio_in, dialogue, speech
from hrc_tree.tree import TreeError


def describe(t: float, r: speech.Recognition, config: dialogue.ASRConfig) -> str:
    """One line for an utterance ending at `t` s."""
    if r.echo:
        return "%6.2f s  the robot's own words (%s): not an answer" % (t, r.hypothesis)
    polarity = r.answer or "unclear (asked again)"
    if r.answer is None and r.words == speech.UNCLEAR:
        why = "low confidence: %s" % r.rejected if r.rejected and r.rejected != "words" else "low confidence"
    elif r.answer is None:
        why = "not an answer of the vocabulary"
    else:
        why = ""
    if r.answer is not None or r.words == speech.UNCLEAR:
        yes = r.best == dialogue.YES          # the thresholds of the polarity the checks were applied to
        figures = "margin %.1f (needs %.1f), phone loop %+.1f (needs <= %.1f)" % (
            r.margin, config.yes_margin if yes else config.no_margin,
            r.free, config.yes_free if yes else config.no_free)
        if yes:
            figures += ", margin - phone loop %.1f (needs %.1f)" % (r.margin - r.free, config.yes_score)
    else:
        figures = ""
    heard = " ".join(w for w in r.hypothesis.split() if not w.startswith(speech.ECHO)) or "(nothing)"
    return "%6.2f s  heard %-28r -> %s%s%s" % (t, heard, polarity, "  [%s]" % why if why else "",
                                               "  " + figures if figures else "")


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of `listen`."""
    parser = argparse.ArgumentParser(prog="python -m hrc_tree listen", description=__doc__.splitlines()[0])
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("wav", nargs="?", help="a mono 16-bit WAV file (any rate)")
    source.add_argument("--mic", action="store_true", help="listen to the microphone until Ctrl-C")
    parser.add_argument("--device", default="", help="the input device for --mic (as the microphone node's ~device)")
    parser.add_argument("--seconds", type=float, default=0.0, help="stop --mic after this long (0: Ctrl-C)")
    parser.add_argument("--config", default=None, help="dialogue settings (default config/dialogue.yaml)")
    args = parser.parse_args(argv)
    try:
        path = args.config or dialogue.default_config_path()
        config = dialogue.load_config(path) if path else dialogue.DialogueConfig()
        try:
            recognizer = speech.YesNoRecognizer(config.asr, config.answers)
        except speech.SpeechError as err:
            raise speech.SpeechError("%s: %s" % (path or "the default dialogue settings", err)) from None
        if args.mic:
            mic = audio_in.open_source(args.device, 0.1)
            print("listening to %s (Ctrl-C to stop)" % mic.name, flush=True)
        else:
            mic = audio_in.WavSource(args.wav, 0.1)
    except (TreeError, speech.SpeechError, audio_in.MicrophoneError) as err:
        print("hrc_tree listen: error: %s" % err, file=sys.stderr)
        return 2
    if not args.mic:        # the whole file at once, with the half second of room a microphone has around it
        pad: np.ndarray = np.zeros(speech.RATE // 2, np.int16)
        whole = speech.chunks(np.concatenate([pad, mic.audio, pad]), 0.1)
        mic.read = lambda: whole
    lines = 0
    fed = 0.0
    start = time.monotonic()
    try:
        while True:
            chunks: List = mic.read()
            for chunk in chunks:
                fed += len(chunk) / speech.RATE
                if recognizer.feed(chunk):
                    while True:
                        recognizer.end_of_utterance()
                        if recognizer.last is not None:     # feed() said an utterance ended
                            print(describe(fed, recognizer.last, config.asr), flush=True)
                            lines += 1
                        if not recognizer.feed(chunk[:0]):
                            break
            if not args.mic:
                break
            if args.seconds and time.monotonic() - start >= args.seconds:
                break
            time.sleep(0.02)
    except KeyboardInterrupt:
        pass
    except audio_in.MicrophoneError as err:
        print("hrc_tree listen: error: %s" % err, file=sys.stderr)
        return 2
    finally:
        mic.close()
    if recognizer.in_speech:
        recognizer.end_of_utterance()
        if recognizer.last is not None:
            print(describe(fed, recognizer.last, config.asr))
            lines += 1
    if not lines:
        print("no speech found (is the level too low? the microphone node logs it)")
    return 0
