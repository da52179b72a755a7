#!/usr/bin/env python3
"""Benchmark of the spoken answer: recognition rate and answer latency (hrc_tree.speech, hrc_tree.dialogue).

Prints figures; measures, asserts nothing. Usage:
    tools/with-env python bench/dialogue.py [--quick] [--json] [--config FILE] [--seed N]
"""

import argparse
import json
import random
import statistics
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np

try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
from hrc_tree import dialogue, speech
from hrc_tree.dialogue import NO, NO_WORDS, YES, YES_WORDS, DialogueConfig, Negotiator, Resolve
from hrc_tree.engine import Issue

VOICES = ("en", "en-us", "en-gb", "en+f3", "en+m3", "en-gb-x-rp", "en+f2", "en+m1")
QUICK_VOICES = ("en-us", "en+f3")
OUT_OF_VOCABULARY = ("banana", "maybe", "hello", "okay", "thank you", "yellow", "snow", "wait")
SNR_DB = 20.0        # white noise added to the noisy copy of each utterance
CHUNK_S = 0.1        # audio topic chunks
LEAD_S = 0.5         # s of the stream before the answer (calibrates the noise estimate)
TAIL_S = 1.5         # s of the stream after it
AIM_MS = 300.0


def utterance_set(voices: Tuple[str, ...], phrases: Tuple[str, ...], seed: int) -> List[Dict[str, Any]]:
    """Every phrase in every voice, at a seeded speed (130-200 wpm) and pitch (30-70)."""
    rng = random.Random(seed)
    return [{"text": text, "voice": voice, "speed": rng.randint(130, 200), "pitch": rng.randint(30, 70)}
            for text in phrases for voice in voices]


def stream_of(clip: np.ndarray, snr_db: Optional[float], rng: np.random.Generator) -> Tuple[np.ndarray, int]:
    """The clip inside a stream of silence (or white noise at `snr_db` below the clip's power); the
    sample index where the answer's audio ends."""
    lead, tail = int(LEAD_S * speech.RATE), int(TAIL_S * speech.RATE)
    x = np.concatenate([np.zeros(lead), clip.astype(np.float64), np.zeros(tail)])
    if snr_db is not None:
        power = float(np.mean(clip.astype(np.float64) ** 2))
        x += rng.normal(0.0, np.sqrt(power / 10 ** (snr_db / 10)), len(x))
    return np.clip(np.round(x), -32768, 32767).astype(np.int16), lead + len(clip)


def answer_once(recognizer: speech.YesNoRecognizer, config: DialogueConfig, stream: np.ndarray,
                end: int) -> Dict[str, Any]:
    """Feed the stream in chunks to the recogniser and a Negotiator that is waiting for an answer."""
    negotiator = Negotiator(config)
    issue = Issue("robot-1", "cup", "cup", "cup", "cup", ("robot", "human"))
    negotiator.on_issue(issue, 0.0)
    negotiator.tick(0.0)
    negotiator.on_speech_done(0.0)
    negotiator.tick(0.0)
    recognizer.reset(noise=True)
    position = 0
    for chunk in speech.chunks(stream, CHUNK_S):
        position += len(chunk)
        now = position / speech.RATE
        start = time.perf_counter()
        if not recognizer.feed(chunk):
            continue
        words = recognizer.end_of_utterance()
        resolved = None
        if words:
            negotiator.on_heard(words, now)
            resolved = next((a for a in negotiator.tick(now) if isinstance(a, Resolve)), None)
        compute = time.perf_counter() - start
        if position < end or resolved is None:      # an early burst, or noise: keep listening
            if resolved is not None:
                return {"words": words, "answer": None, "early": True}
            continue
        answer = YES if resolved.resolution.winner == "robot" else NO
        return {"words": words, "answer": answer, "endpoint_s": (position - end) / speech.RATE,
                "compute_s": compute}
    return {"words": recognizer.last.words if recognizer.last else "", "answer": None}


def run(quick: bool, config: DialogueConfig, seed: int) -> Dict[str, Any]:
    """Synthesise the set, stream every utterance clean and noisy, and collect the figures."""
    recognizer = speech.YesNoRecognizer(config.asr)
    rng = np.random.default_rng(seed)
    voices = QUICK_VOICES if quick else VOICES
    rows = []
    synth_s: List[float] = []
    for item in utterance_set(voices, YES_WORDS + NO_WORDS, seed):
        start = time.perf_counter()
        clip = speech.synthesize(item["text"], item["voice"], item["speed"], item["pitch"])
        synth_s.append(time.perf_counter() - start)
        for snr in (None, SNR_DB):
            result = answer_once(recognizer, config, *stream_of(clip, snr, rng))
            truth = YES if item["text"] in YES_WORDS else NO
            rows.append(dict(item, snr_db=snr, truth=truth, **result))
    oov = []
    for item in utterance_set(voices[:1] if quick else voices[:4], OUT_OF_VOCABULARY, seed):
        clip = speech.synthesize(item["text"], item["voice"], item["speed"], item["pitch"])
        for snr in (None, SNR_DB):
            result = answer_once(recognizer, config, *stream_of(clip, snr, rng))
            oov.append(dict(item, snr_db=snr, **result))
    return summarize(rows, oov, synth_s, config, quick)


def _quantiles(values: List[float]) -> Dict[str, Optional[float]]:
    if not values:
        return {"median": None, "p95": None, "max": None}
    ordered = sorted(values)
    return {"median": round(statistics.median(ordered), 1),
            "p95": round(ordered[min(len(ordered) - 1, int(round(0.95 * (len(ordered) - 1))))], 1),
            "max": round(ordered[-1], 1)}


def summarize(rows: List[Dict[str, Any]], oov: List[Dict[str, Any]], synth_s: List[float],
              config: DialogueConfig, quick: bool) -> Dict[str, Any]:
    """The figures of a run."""
    right = [r for r in rows if r["answer"] == r["truth"]]
    wrong = [r for r in rows if r["answer"] is not None and r["answer"] != r["truth"]]
    resolved = [r for r in rows if "endpoint_s" in r]
    total_ms = [1000 * (r["endpoint_s"] + r["compute_s"]) for r in resolved]
    by_noise = {}
    for label, snr in (("clean", None), ("noisy", SNR_DB)):
        part = [r for r in rows if r["snr_db"] == snr]
        by_noise[label] = {"utterances": len(part), "right": sum(r["answer"] == r["truth"] for r in part)}
    return {
        "quick": quick,
        "set": {"phrases": list(YES_WORDS + NO_WORDS), "voices": sorted({r["voice"] for r in rows}),
                "speeds_wpm": [130, 200], "pitches": [30, 70], "noisy_snr_db": SNR_DB, "chunk_s": CHUNK_S},
        "utterances": len(rows),
        "right": len(right),
        "unclear": sum(r["answer"] is None for r in rows),
        "wrong": len(wrong),
        "yes_for_no": sum(r["answer"] == YES and r["truth"] == NO for r in rows),
        "rate": round(len(right) / len(rows), 4) if rows else None,
        "by_noise": by_noise,
        "misses": [{"text": r["text"], "voice": r["voice"], "speed": r["speed"], "pitch": r["pitch"],
                    "snr_db": r["snr_db"], "heard": r["words"], "answer": r["answer"]}
                   for r in rows if r["answer"] != r["truth"]],
        "out_of_vocabulary": {"utterances": len(oov), "yes": sum(r["answer"] == YES for r in oov),
                              "no": sum(r["answer"] == NO for r in oov),
                              "unclear": sum(r["answer"] is None for r in oov)},
        "latency_ms": _quantiles(total_ms),
        "endpoint_ms": _quantiles([1000 * r["endpoint_s"] for r in resolved]),
        "compute_ms": _quantiles([1000 * r["compute_s"] for r in resolved]),
        "synthesis_ms": _quantiles([1000 * s for s in synth_s]),
        "aim_ms": AIM_MS,
        "end_silence_s": config.asr.end_silence,
    }


def report(res: Dict[str, Any]) -> None:
    """The figures, readable."""
    s = res["set"]
    print("spoken answers: %d utterances (%d phrases x voices %s, speeds %d-%d wpm, pitches %d-%d; "
          "each clean and with white noise at %g dB SNR), streamed in %g s chunks"
          % (res["utterances"], len(s["phrases"]), ", ".join(s["voices"]), s["speeds_wpm"][0],
             s["speeds_wpm"][1], s["pitches"][0], s["pitches"][1], s["noisy_snr_db"], s["chunk_s"]))
    print("  right %d (%.1f %%), unclear (asked again) %d, wrong %d, 'yes' for a 'no' %d"
          % (res["right"], 100 * res["rate"], res["unclear"], res["wrong"], res["yes_for_no"]))
    for label, part in res["by_noise"].items():
        print("  %-6s %d / %d right" % (label, part["right"], part["utterances"]))
    for m in res["misses"]:
        print("    miss: %-11r %-10s %3d wpm pitch %2d %-6s heard %r -> %s"
              % (m["text"], m["voice"], m["speed"], m["pitch"], "noisy" if m["snr_db"] else "clean",
                 m["heard"], m["answer"]))
    o = res["out_of_vocabulary"]
    print("  out of vocabulary: %d utterances -> yes %d, no %d, unclear %d"
          % (o["utterances"], o["yes"], o["no"], o["unclear"]))
    print("latency from the end of the answer's audio to the Resolution (resolved utterances), ms:")
    for key, what in (("latency_ms", "total"), ("endpoint_ms", "  end-of-utterance wait (audio)"),
                      ("compute_ms", "  detection + decode + Negotiator tick")):
        q = res[key]
        print("  %-40s median %6s  p95 %6s  max %6s" % (what, q["median"], q["p95"], q["max"]))
    print("  (end_silence %.2f s; espeak-ng synthesis of a line: median %s ms)"
          % (res["end_silence_s"], res["synthesis_ms"]["median"]))
    median = res["latency_ms"]["median"]
    met = median is not None and median < res["aim_ms"]
    print("aim: median latency under %d ms: %s" % (res["aim_ms"], "MET" if met else "NOT MET"))


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="two voices, a smaller out-of-vocabulary set")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    parser.add_argument("--config", default=dialogue.default_config_path(), help="dialogue config file")
    parser.add_argument("--seed", type=int, default=1, help="speeds, pitches and noise (1)")
    args = parser.parse_args(argv)
    config = dialogue.load_config(args.config) if args.config else DialogueConfig()
    res = run(args.quick, config, args.seed)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        report(res)
    return 0


if __name__ == "__main__":
    sys.exit(main())
