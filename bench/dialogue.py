#!/usr/bin/env python3
"""Benchmark of the spoken answer: recognition of natural phrasings in every English voice and variant
of espeak-ng, in noise, off-question speech, barge-in, and the latency to the Resolution
(hrc_tree.speech, hrc_tree.dialogue). Prints figures; measures, asserts nothing. Usage:
    tools/with-env python bench/dialogue.py [--quick] [--json] [--config FILE] [--seed N] [--split tune] [--child]

--child streams through the recogniser in a child process, as the dialogue node runs it
(hrc_tree.recognizer_process): the latency then includes the hand-over both ways.

Held out from tuning: half of the voices, every other variant and every other phrasing (see
HELD_OUT_VOICES, `held_out`); tune the ASR thresholds of config/dialogue.yaml on the tune rows only
(`--split tune` runs just those, with off-question sentences of its own, TUNE_OFF_QUESTION, said by the
tune voices in every condition); the held-out rows, and OFF_QUESTION, are reported apart.
"""

import argparse
import json
import random
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

try:
    import hrc_tree  # noqa: F401
except ImportError:  # run from a checkout: use src/ next to bench/
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "src"))
from hrc_tree import dialogue, speech
from hrc_tree.dialogue import NO, YES, DialogueConfig, Negotiator, Resolve
from hrc_tree.engine import Issue
from hrc_tree.recognizer_process import RecognizerProcess
from hrc_tree.tree import TreeError

sys.path.insert(0, str(Path(__file__).resolve().parent))
from arguments import fail, positive_int  # noqa: E402

HELD_OUT_VOICES = ("en-gb-scotland", "en-gb-x-gbclan", "en-gb-x-gbcwmd", "en-us-nyc")
CONDITIONS = ("clean", "white 20 dB", "white 10 dB", "babble 10 dB", "room")
OFF_QUESTION = ("hold on", "where is the cup", "what?", "wait a second", "hello", "maybe", "I don't know",
                "what did you say", "say that again", "just a moment", "sorry", "can you repeat that",
                "who are you", "good morning", "is it hot", "the teapot", "hmm, let me think", "banana",
                "thank you", "okay")
# Off-question speech of other wording, for --split tune only (OFF_QUESTION is held out from tuning).
TUNE_OFF_QUESTION = ("give me a minute", "one moment please", "what was that", "pardon", "excuse me", "come again",
                     "which one", "the red one", "over there", "let me see", "I'm not sure", "perhaps", "could be",
                     "what do you mean", "how are you", "nice to meet you", "is this the sugar", "where did I put it",
                     "it's cold in here", "the spoon is on the left", "wait", "stop", "listen to me", "never mind",
                     "I forgot", "huh", "hi there", "good evening", "it is raining", "is that the kettle",
                     "I need to think", "ask me later", "what time is it", "where is the robot going", "the blue cup",
                     "apple", "sandwich", "tell me again", "how does this work", "look at that")
BABBLE = ("the weather was nice yesterday afternoon", "she put the books on the shelf by the window",
          "we are meeting at the station at nine", "my brother plays the piano every evening",
          "turn left after the second traffic light", "the train was late again this morning")
CHUNK_S = 0.1        # audio topic chunks (the microphone node's default)
LEAD_S = 0.5         # s of the stream before the answer (calibrates the noise estimate)
TAIL_S = 1.5         # s of the stream after it
AIM_MS = 300.0
PLAIN = "none"       # the variant of a voice said as espeak-ng ships it, without a variant
ISSUE = Issue("robot-1", "cup", "cup", "cup", "cup", ("robot", "human"))


def espeak_voices() -> Tuple[List[str], List[str]]:
    """The English voices espeak-ng ships (its own, not MBROLA's, which need the mbrola program) and
    every voice variant, PLAIN (none) first."""
    def listing(what: str) -> List[List[str]]:
        out = subprocess.run(["espeak-ng", "--voices=%s" % what], capture_output=True, text=True, check=True)
        return [line.split() for line in out.stdout.splitlines()[1:] if line.strip()]
    voices = sorted({row[1] for row in listing("en") if row[4].startswith("gmw/")})
    variants = [PLAIN] + sorted(row[4].split("/", 1)[1] for row in listing("variant"))
    return voices, variants


def voice_name(voice: str, variant: str) -> str:
    """The espeak-ng -v argument of a voice with a variant (or PLAIN: the voice itself)."""
    return voice if variant == PLAIN else "%s+%s" % (voice, variant)


def variant_family(variant: str) -> str:
    """The family of an espeak-ng voice variant: m, f, klatt, robosoft, whisper, croak, or a named one."""
    stem = re.sub(r"\d+$", "", variant)
    if stem in (PLAIN, "m", "f", "klatt", "robosoft", "croak"):
        return stem
    return "whisper" if stem.startswith("whisper") else "named (adam ... zac)"


def held_out(voice: str, variant_index: int, phrasing_index: int) -> Tuple[bool, bool]:
    """(voice held out, phrasing held out): half the voices with every other variant; every other
    phrasing of each list."""
    return voice in HELD_OUT_VOICES or variant_index % 2 == 1, phrasing_index % 2 == 1


def answer_set(vocabulary: dialogue.Vocabulary, voices: List[str], variants: List[str], per_phrasing: int,
               seed: int) -> List[Dict[str, Any]]:
    """Each phrasing `per_phrasing` times: as listed, with a filler before, with a filler after; each
    in the next voice and variant in turn, at a random speed (120-220 wpm) and pitch (10-90)."""
    rng = random.Random(seed)
    fillers = [f for f in vocabulary.fillers if f not in ("please", "thanks", "thank you")] or [""]
    tails = [f for f in vocabulary.fillers if f in ("please", "thanks", "thank you")] or [""]
    items = []
    phrasings = [(p, YES, i) for i, p in enumerate(vocabulary.yes)] + [(p, NO, i) for i, p in enumerate(vocabulary.no)]
    for k in range(per_phrasing):
        for phrase, truth, index in phrasings:
            text = phrase if k == 0 else ("%s, %s" % (rng.choice(fillers), phrase) if k == 1
                                          else "%s, %s" % (phrase, rng.choice(tails)))
            n = len(items)
            # every variant, both parities per voice
            voice, v = voices[n % len(voices)], (7 * n + n // len(voices)) % len(variants)
            voice_out, phrase_out = held_out(voice, v, index)
            items.append({"phrasing": phrase, "text": text, "truth": truth, "voice": voice,
                          "variant": variants[v], "speed": rng.randint(120, 220), "pitch": rng.randint(10, 90),
                          "held_out_voice": voice_out, "held_out_phrasing": phrase_out})
    return items


def reverb(x: np.ndarray, rng: np.random.Generator, rt60: float = 0.4) -> np.ndarray:
    """`x` in a room: convolved with exponentially decaying noise (reverberation time `rt60` s) plus
    the direct sound, at the same power."""
    n = int(rt60 * speech.RATE)
    t = np.arange(n) / speech.RATE
    ir = rng.normal(0.0, 1.0, n) * np.exp(-6.9 * t / rt60) * 0.15
    ir[0] = 1.0
    y = np.convolve(x, ir)[:len(x)]
    return y * np.sqrt(np.mean(x ** 2) / max(np.mean(y ** 2), 1e-9))


def stream_of(clip: np.ndarray, condition: str, rng: np.random.Generator, babble: List[np.ndarray],
              echo: Optional[np.ndarray] = None) -> Tuple[np.ndarray, int]:
    """The clip inside a stream with `condition`'s noise; with `echo` (the robot's question), the clip
    starts 0.5 s before the question ends (barge-in). The sample index where the clip ends."""
    lead, tail = int(LEAD_S * speech.RATE), int(TAIL_S * speech.RATE)
    start = lead if echo is None else lead + max(0, len(echo) - speech.RATE // 2)
    x = np.zeros(start + len(clip) + tail)
    x[start:start + len(clip)] = clip
    if echo is not None:
        x[lead:lead + len(echo)] += 0.5 * echo            # the robot's voice, 6 dB below the person's
    voice = clip if len(clip) else echo if echo is not None else np.ones(1)
    power = float(np.mean(voice.astype(np.float64) ** 2))      # the noise's reference: the person's speech
    if condition == "room":
        x = reverb(x, rng)
    if condition.startswith("white"):
        snr = float(condition.split()[1])
        x += rng.normal(0.0, np.sqrt(power / 10 ** (snr / 10)), len(x))
    if condition.startswith("babble") or condition == "room":
        snr = 10.0 if condition.startswith("babble") else 20.0
        mix = np.zeros(len(x))
        for b in rng.choice(len(babble), 3, replace=False):
            talk = np.tile(babble[b].astype(np.float64), 2 + len(x) // len(babble[b]))
            offset = int(rng.integers(0, len(babble[b])))
            mix += talk[offset:offset + len(x)]
        mix *= np.sqrt(power / 10 ** (snr / 10) / max(np.mean(mix ** 2), 1e-9))
        x += mix
    return np.clip(np.round(x), -32768, 32767).astype(np.int16), start + len(clip)


Recognizer = Union[speech.YesNoRecognizer, RecognizerProcess]


def hear(recognizer: Recognizer, chunk: np.ndarray) -> Tuple[List[speech.Recognition], float]:
    """One chunk through the recogniser, as the dialogue node hands it over: the utterances that
    ended on it, and the time the caller's thread spent (in a child process: handing the chunk
    over and taking the results, not the wait for them, which only this bench does)."""
    start = time.perf_counter()
    if isinstance(recognizer, speech.YesNoRecognizer):
        ended = recognizer.feed(chunk)
        if ended:
            recognizer.end_of_utterance()
        caller = time.perf_counter() - start
        return ([recognizer.last] if ended and recognizer.last is not None else []), caller
    recognizer.feed(chunk)
    fed = time.perf_counter()
    if not recognizer.wait(60.0):
        raise RuntimeError("the recogniser's process did not answer within 60 s")
    waited = time.perf_counter()
    results = recognizer.results()
    return [h.recognition for h in results], (fed - start) + (time.perf_counter() - waited)


def answer_once(recognizer: Recognizer, config: DialogueConfig, stream: np.ndarray,
                end: int, robot_line: str = "") -> Dict[str, Any]:
    """Feed the stream in chunks to the recogniser and a Negotiator that is waiting for an answer
    (still asking the question for `robot_line`: barge-in)."""
    negotiator = Negotiator(config)
    negotiator.on_issue(ISSUE, 0.0)
    negotiator.tick(0.0)
    if not robot_line:
        negotiator.on_speech_done(0.0)
        negotiator.tick(0.0)
    recognizer.robot_says(robot_line)
    recognizer.reset(noise=True)
    position = 0
    heard = []
    caller = []
    for chunk in speech.chunks(stream, CHUNK_S):
        position += len(chunk)
        now = position / speech.RATE
        start = time.perf_counter()
        recognitions, caller_s = hear(recognizer, chunk)
        caller.append(caller_s)
        actions = []
        for last in recognitions:
            heard.append([last.words, last.hypothesis, round(last.margin, 2), round(last.free, 2)])
            if last.words:
                negotiator.on_heard(last.words, now)
                actions = negotiator.tick(now)
        resolved = next((a for a in actions if isinstance(a, Resolve)), None)
        compute = time.perf_counter() - start
        if resolved is None:
            if any(isinstance(a, dialogue.Say) for a in actions):     # unclear: asked again
                last = recognitions[-1]
                polarity = dialogue.classify(" ".join(w for w in last.hypothesis.split()
                                                      if not w.startswith(speech.ECHO)), config.answers)
                return {"heard": heard, "answer": None, "caller_s": caller,
                        "rejected": last.rejected, "rejected_polarity": polarity}
            continue
        answer = YES if resolved.resolution.winner == "robot" else NO
        if position < end:
            return {"heard": heard, "answer": answer, "early": True, "caller_s": caller}
        return {"heard": heard, "answer": answer, "endpoint_s": (position - end) / speech.RATE,
                "compute_s": compute, "caller_s": caller}
    return {"heard": heard, "answer": None, "caller_s": caller}


def run(args: argparse.Namespace, config: DialogueConfig) -> Dict[str, Any]:
    """Synthesise the sets, stream every utterance in every condition, and collect the figures."""
    recognizer: Recognizer = (RecognizerProcess(config.asr, config.answers) if args.child
                              else speech.YesNoRecognizer(config.asr, config.answers))
    try:
        return _run(args, config, recognizer)
    finally:
        if isinstance(recognizer, RecognizerProcess):
            recognizer.close()


def _run(args: argparse.Namespace, config: DialogueConfig, recognizer: Recognizer) -> Dict[str, Any]:
    rng = np.random.default_rng(args.seed)
    voices, variants = espeak_voices()
    items = answer_set(config.answers, voices, variants, 1 if args.quick else 3, args.seed)
    if args.split == "tune":
        items = [i for i in items if not i["held_out_voice"] and not i["held_out_phrasing"]]
    if args.quick:
        items = items[::40]
    conditions = CONDITIONS[:1] + CONDITIONS[3:4] if args.quick else CONDITIONS
    per = len(conditions) if args.quick else min(args.conditions, len(conditions))
    babble = [speech.synthesize(text, voices[i % len(voices)], 170, 50) for i, text in enumerate(BABBLE)]
    rows, synth_s = [], []
    for n, item in enumerate(items):
        start = time.perf_counter()
        clip = speech.synthesize(item["text"], voice_name(item["voice"], item["variant"]), item["speed"], item["pitch"])
        synth_s.append(time.perf_counter() - start)
        for k in range(per):                        # the conditions in turn: each gets every voice and form
            condition = conditions[(n + k) % len(conditions)]
            result = answer_once(recognizer, config, *stream_of(clip, condition, rng, babble))
            rows.append(dict(item, condition=condition, **result))
    oov = []
    tune = args.split == "tune"
    tune_voices = [v for v in voices if v not in HELD_OUT_VOICES]
    off_question = TUNE_OFF_QUESTION if tune else OFF_QUESTION
    for n, text in enumerate(off_question[::10] if args.quick else off_question):
        for k in range(1 if args.quick else 3):
            if tune:          # the tune voices and variants, in every condition in turn
                voice = tune_voices[(n + 3 * k) % len(tune_voices)]
                variant = variants[2 * ((5 * n + 11 * k) % (len(variants) // 2))]
                off_conditions = [conditions[(n + k + j) % len(conditions)] for j in range(2)]
            else:
                voice, variant = voices[(n + 3 * k) % len(voices)], variants[(5 * n + 11 * k) % len(variants)]
                off_conditions = list(conditions[:2])
            clip = speech.synthesize(text, voice_name(voice, variant), 120 + 37 * (n + k) % 100, 10 + 29 * (n + k) % 80)
            for condition in off_conditions if not args.quick else conditions[:1]:
                result = answer_once(recognizer, config, *stream_of(clip, condition, rng, babble))
                oov.append({"text": text, "truth": None, "voice": voice, "variant": variant, "condition": condition,
                            **result})
    barge = barge_in(recognizer, config, items[::3 if args.quick else 9], rng, babble, 2 if args.quick else 10)
    return summarize(rows, oov, barge, synth_s, config, args)


def barge_in(recognizer: Recognizer, config: DialogueConfig, items: List[Dict[str, Any]],
             rng: np.random.Generator, babble: List[np.ndarray], alone_n: int) -> Dict[str, Any]:
    """The robot's question in the microphone: alone (nothing may be taken as an answer), and with
    the person's answer starting 0.5 s before it ends."""
    line = dialogue.question("cup")
    tts = config.tts
    echo = speech.synthesize(line, tts.voice, tts.speed, tts.pitch)
    alone = []
    for _ in range(alone_n):
        stream, end = stream_of(np.zeros(0, np.int16), "white 20 dB", rng, babble, echo=echo)
        stream = (stream.astype(np.float64) + rng.normal(0, 300, len(stream))).clip(-32768, 32767).astype(np.int16)
        alone.append(answer_once(recognizer, config, stream, end, robot_line=line)["answer"])
    over = []
    for item in items:
        clip = speech.synthesize(item["text"], voice_name(item["voice"], item["variant"]), item["speed"], item["pitch"])
        result = answer_once(recognizer, config, *stream_of(clip, "clean", rng, babble, echo=echo), robot_line=line)
        over.append({"text": item["text"], "truth": item["truth"], **result})
    return {"alone": len(alone), "alone_taken": sum(a is not None for a in alone),
            "over": len(over), "over_right": sum(r["answer"] == r["truth"] for r in over),
            "over_yes_for_no": sum(r["answer"] == YES and r["truth"] == NO for r in over),
            "over_wrong_rows": [r for r in over if r["answer"] is not None and r["answer"] != r["truth"]]}


def _quantiles(values: List[float], digits: int = 1) -> Dict[str, Optional[float]]:
    if not values:
        return {"median": None, "p95": None, "p99": None, "max": None}
    ordered = sorted(values)

    def at(q: float) -> float:
        return round(ordered[min(len(ordered) - 1, int(round(q * (len(ordered) - 1))))], digits)
    return {"median": round(statistics.median(ordered), digits), "p95": at(0.95), "p99": at(0.99),
            "max": round(ordered[-1], digits)}


def _tally(rows: List[Dict[str, Any]]) -> Dict[str, Any]:
    n = len(rows)
    right = sum(r["answer"] == r["truth"] for r in rows)
    return {"utterances": n, "right": right, "unclear": sum(r["answer"] is None for r in rows),
            "wrong": sum(r["answer"] is not None and r["answer"] != r["truth"] for r in rows),
            "yes_for_no": sum(r["answer"] == YES and r["truth"] == NO for r in rows),
            "rate": round(right / n, 4) if n else None}


def _checks(rows: List[Dict[str, Any]], oov: List[Dict[str, Any]]) -> Dict[str, Dict[str, int]]:
    """For each confidence check (an ASRConfig key, or words): the answers it made unclear whose
    polarity was right, those whose polarity was wrong, and the off-question utterances."""
    out: Dict[str, Dict[str, int]] = {}
    for r in rows + oov:
        check = r.get("rejected")
        if check:
            tally = out.setdefault(check, {"answers_right": 0, "answers_wrong": 0, "off_question": 0})
            if r["truth"] is None:
                tally["off_question"] += 1
            else:
                tally["answers_right" if r["rejected_polarity"] == r["truth"] else "answers_wrong"] += 1
    return dict(sorted(out.items()))


def summarize(rows: List[Dict[str, Any]], oov: List[Dict[str, Any]], barge: Dict[str, Any],
              synth_s: List[float], config: DialogueConfig, args: argparse.Namespace) -> Dict[str, Any]:
    """The figures of a run."""
    resolved = [r for r in rows if "endpoint_s" in r]
    total_ms = [1000 * (r["endpoint_s"] + r["compute_s"]) for r in resolved]
    splits = {"tune": [r for r in rows if not r["held_out_voice"] and not r["held_out_phrasing"]],
              "held-out voices": [r for r in rows if r["held_out_voice"] and not r["held_out_phrasing"]],
              "held-out phrasings": [r for r in rows if not r["held_out_voice"] and r["held_out_phrasing"]],
              "both held out": [r for r in rows if r["held_out_voice"] and r["held_out_phrasing"]]}

    def by(key: str) -> Dict[str, Any]:
        return {k: _tally([r for r in rows if r[key] == k]) for k in sorted({r[key] for r in rows})}
    return {
        "quick": args.quick, "split": args.split, "seed": args.seed, "conditions_per_answer": args.conditions,
        "rows": [{k: r[k] for k in ("text", "truth", "voice", "variant", "condition", "heard", "answer",
                                    "held_out_voice", "held_out_phrasing")} for r in rows]
        + [{"text": r["text"], "truth": None, "voice": r["voice"], "variant": r["variant"], "condition": r["condition"],
            "heard": r["heard"], "answer": r["answer"]} for r in oov],
        "set": {"voices": sorted({r["voice"] for r in rows}), "variants": len({r["variant"] for r in rows}),
                "phrasings": len({r["phrasing"] for r in rows}), "texts": len({r["text"] for r in rows}),
                "speeds_wpm": [120, 220], "pitches": [10, 90], "conditions": sorted({r["condition"] for r in rows}),
                "chunk_s": CHUNK_S},
        **_tally(rows),
        "by_polarity": by("truth"),
        "by_condition": by("condition"),
        "by_split": {k: _tally(v) for k, v in splits.items()},
        "by_voice": by("voice"),
        "by_variant": by("variant"),
        "by_family": {k: _tally([r for r in rows if variant_family(r["variant"]) == k])
                      for k in sorted({variant_family(r["variant"]) for r in rows})},
        "by_phrasing": by("phrasing"),
        "wrong_rows": [{k: r[k] for k in ("text", "voice", "variant", "speed", "pitch", "condition", "heard", "answer")}
                       for r in rows if r["answer"] is not None and r["answer"] != r["truth"]],
        "off_question": {"utterances": len(oov), "taken": sum(r["answer"] is not None for r in oov),
                         "yes": sum(r["answer"] == YES for r in oov),
                         "taken_rows": [{k: r[k] for k in ("text", "voice", "variant", "condition", "heard", "answer")}
                                        for r in oov if r["answer"] is not None]},
        "checks": _checks(rows, oov),
        "barge_in": barge,
        "latency_ms": _quantiles(total_ms),
        "endpoint_ms": _quantiles([1000 * r["endpoint_s"] for r in resolved]),
        "compute_ms": _quantiles([1000 * r["compute_s"] for r in resolved]),
        "synthesis_ms": _quantiles([1000 * s for s in synth_s]),
        "caller_ms": _quantiles([1000 * c for r in rows + oov for c in r["caller_s"]], 2),
        "child": args.child,
        "aim_ms": AIM_MS,
        "end_silence_s": config.asr.end_silence,
    }


def _row(label: str, t: Dict[str, Any], width: int = 20) -> str:
    return "  %-*s %4d  right %5.1f %%  unclear %4d  wrong %3d  yes-for-no %d" % (
        width, label, t["utterances"], 100 * (t["rate"] or 0), t["unclear"], t["wrong"], t["yes_for_no"])


def report(res: Dict[str, Any]) -> None:
    """The figures, readable."""
    s = res["set"]
    print("spoken answers: %d utterances (%d phrasings as %d texts; voices %s with %d variants; %d-%d wpm, "
          "pitch %d-%d; %s), streamed in %g s chunks%s"
          % (res["utterances"], s["phrasings"], s["texts"], ", ".join(s["voices"]), s["variants"],
             s["speeds_wpm"][0], s["speeds_wpm"][1], s["pitches"][0], s["pitches"][1],
             ", ".join(s["conditions"]), s["chunk_s"], " (tune split only)" if res["split"] == "tune" else ""))
    print("  sample: every answer in %d of the %d conditions in turn (--conditions), seed %d"
          % (min(res["conditions_per_answer"], len(s["conditions"])), len(s["conditions"]), res["seed"]))
    print(_row("all", res))
    print("by the answer's polarity (a wrong one is heard as the other polarity):")
    for k, t in res["by_polarity"].items():
        print(_row("%s answers" % k, t))
    print("by condition:")
    for k, t in res["by_condition"].items():
        print(_row(k, t))
    print("tuned on / held out from tuning:")
    for k, t in res["by_split"].items():
        if t["utterances"]:
            print(_row(k, t))
    print("by voice:")
    for k, t in res["by_voice"].items():
        print(_row(k + (" (held out)" if k in HELD_OUT_VOICES else ""), t, 28))
    print("by voice variant family:")
    for k, t in res["by_family"].items():
        print(_row(k, t, 28))
    worst = sorted(res["by_variant"].items(), key=lambda kv: kv[1]["rate"])
    print("variants, the 10 worst of %d:" % len(worst))
    for k, t in worst[:10]:
        print(_row(k, t))
    print("by phrasing (right/unclear/wrong of each, all conditions):")
    cells = ["%s %d/%d/%d" % (k, t["right"], t["unclear"], t["wrong"]) for k, t in res["by_phrasing"].items()]
    for i in range(0, len(cells), 4):
        print("  " + " | ".join(cells[i:i + 4]))
    for m in res["wrong_rows"]:
        print("    wrong: %-28r %s+%s %3d wpm pitch %2d %-12s heard %r -> %s" % (
            m["text"], m["voice"], m["variant"], m["speed"], m["pitch"], m["condition"], m["heard"], m["answer"]))
    o = res["off_question"]
    print("off the question / out of vocabulary: %d utterances, taken as an answer %d (%.1f %%), as a yes %d"
          % (o["utterances"], o["taken"], 100 * o["taken"] / max(1, o["utterances"]), o["yes"]))
    for m in o["taken_rows"]:
        print("    taken: %-24r %s+%s %-12s heard %r -> %s" % (m["text"], m["voice"], m["variant"], m["condition"],
                                                               m["heard"], m["answer"]))
    print("unclear by the check that failed (answers whose polarity was right / wrong; off-question):")
    for check, t in res["checks"].items():
        print("  %-12s answers %3d / %3d   off-question %3d" % (check, t["answers_right"], t["answers_wrong"],
                                                                t["off_question"]))
    b = res["barge_in"]
    print("barge-in: the robot's question alone in the microphone: %d of %d taken as an answer; an answer "
          "begun 0.5 s before the question ends: %d of %d right, yes-for-no %d"
          % (b["alone_taken"], b["alone"], b["over_right"], b["over"], b["over_yes_for_no"]))
    for m in b["over_wrong_rows"]:
        print("    wrong over the question: %-24r heard %r -> %s" % (m["text"], m["heard"], m["answer"]))
    print("latency from the end of the answer's audio to the Resolution (resolved utterances), ms:")
    for key, what in (("latency_ms", "total"), ("endpoint_ms", "  end-of-utterance wait (audio)"),
                      ("compute_ms", "  detection + decode + Negotiator tick")):
        q = res[key]
        print("  %-40s median %6s  p95 %6s  max %6s" % (what, q["median"], q["p95"], q["max"]))
    print("  (end_silence %.2f s; espeak-ng synthesis of a line: median %s ms; the recogniser %s)"
          % (res["end_silence_s"], res["synthesis_ms"]["median"],
             "in a child process: the decode includes the hand-over both ways" if res["child"] else "in this process"))
    q = res["caller_ms"]
    print("the caller's thread per %g s chunk (a node's tick), ms: median %s  p95 %s  p99 %s  max %s"
          % (s["chunk_s"], q["median"], q["p95"], q["p99"], q["max"]))
    o_rate = o["taken"] / max(1, o["utterances"])
    median = res["latency_ms"]["median"]
    for name, met in (("right >= 96 %", (res["rate"] or 0) >= 0.96), ("0 yes for a no", res["yes_for_no"] == 0),
                      ("off-question taken <= 2 %", o_rate <= 0.02),
                      ("median latency <= %d ms" % res["aim_ms"], median is not None and median <= res["aim_ms"])):
        print("target %-28s %s" % (name + ":", "MET" if met else "NOT MET"))


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a small subset (the smoke test)")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    parser.add_argument("--config", default=dialogue.default_config_path(), help="dialogue config file")
    parser.add_argument("--seed", type=int, default=1, help="speeds, pitches, fillers and noise (1)")
    parser.add_argument("--split", choices=("all", "tune"), default="all", help="tune: only the tuning rows")
    parser.add_argument("--conditions", type=positive_int, default=2,
                        help="conditions each answer is streamed in, in turn (2: a stratified sample; 5: all)")
    parser.add_argument("--child", action="store_true",
                        help="the recogniser in a child process, as the dialogue node runs it")
    parser.add_argument("--rows", default="", help="write every answer's row (words, margins) to this JSON file")
    args = parser.parse_args(argv)
    try:
        config = dialogue.load_config(args.config) if args.config else DialogueConfig()
        res = run(args, config)
    except (TreeError, speech.SpeechError) as err:
        fail(__file__, err)
    rows = res.pop("rows")
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        report(res)
    if args.rows:
        try:
            Path(args.rows).write_text(json.dumps(rows))
        except OSError as err:
            fail(__file__, "%s: cannot write the rows (%s)" % (args.rows, err.strerror or err))
    return 0


if __name__ == "__main__":
    sys.exit(main())
