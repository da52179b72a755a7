"""Collision negotiation (paper §3.4, docs/DESIGN.md §7): what the robot says, how an answer is understood,
and the `Negotiator`, a clock-driven state machine that asks one question at a time. No ROS.

A node drives the Negotiator with plain calls that carry their own time stamps and carries out the
actions that `tick(now)` returns. Nothing here blocks, sleeps or starts a thread. A sketch:

    /hrc/issue            -> negotiator.on_issue(issue, now)
    object statuses       -> negotiator.on_object_status(obj, started, done, now)
    every loop (20 Hz):      words from the recogniser, the keyboard or /hrc/answer -> on_heard(words, now)
                             for _ in range(tts.poll()): on_speech_done(now)
                             for action in negotiator.tick(now):
                                 Say     -> tts.say(action.text)
                                 Listen  -> open / close the recogniser (recognizer.reset() on open)
                                 Hold    -> the executor of action.agent holds / resumes leaf action.node
                                 Resolve -> publish action.resolution on /hrc/resolution
                                 Line    -> publish it on /hrc/dialogue (hrc_tree/DialogueEvent)

Wording. On a collision over one leaf (issue.node == issue.other_node) the robot names the object X:
"It appears that you are going to grab the X. Should I grab the X?". On an OR collision (the person
is going for H = issue.other_object while the robot is on R = issue.object, two rival children of an
OR) it names both: "It appears that you are going to grab the H. Should I grab the R instead?";
'yes' → "Alright I will place the R.", 'no' → "Okay, then please place the H. Thank you.". The
follow-up after a 'no' is "Should I place the X?" (OR: "Should I place the R instead?").
"""

import re
from collections import deque
from dataclasses import dataclass, field, replace
from typing import Any, Deque, Dict, List, Optional, Set, Tuple, Union

from hrc_tree import settings
from hrc_tree.common import LineKind
from hrc_tree.engine import Issue, Resolution
from hrc_tree.files import config_file, read_yaml
from hrc_tree.tree import TreeError

YES = "yes"
NO = "no"

# Words heard -> answer. "yes" gives the object to the robot, "no" to the human. These are the
# defaults without config/dialogue.yaml; its `answers:` lists the natural phrasings.
YES_WORDS = ("yes", "yeah", "yep", "sure", "go ahead")
NO_WORDS = ("no", "nope", "don't", "i will", "i'll do it")
FILLERS = ("um", "uh", "okay", "please", "thanks", "thank you")
# Words a yes phrasing may not hold: "why not" is one misheard word from "don't" (bench/README.md).
NEGATIONS = ("no", "not", "don't", "nope", "nah", "never", "won't", "can't")


# --------------------------------------------------------------------------- the lines


def question(obj: str, human_obj: Optional[str] = None) -> str:
    """The robot's question on a collision over `obj` (an OR collision: the person is on `human_obj`)."""
    if human_obj is None or human_obj == obj:
        return "It appears that you are going to grab the %s. Should I grab the %s?" % (obj, obj)
    return "It appears that you are going to grab the %s. Should I grab the %s instead?" % (human_obj, obj)


def reply(answer: str, obj: str, human_obj: Optional[str] = None) -> str:
    """The robot's reply once the answer is known: 'yes' names the robot's object, 'no' the person's."""
    if answer == YES:
        return "Alright I will place the %s." % obj
    return "Okay, then please place the %s. Thank you." % (human_obj or obj)


def yield_line(obj: str, heard: bool = True) -> str:
    """What the robot says when it got no usable answer (`heard`: words that were neither, else silence)
    and leaves the object to the person."""
    if heard:
        return "I did not understand. I will leave the %s to you." % obj
    return "I did not hear an answer. I will leave the %s to you." % obj


def follow_up_question(obj: str, instead: bool = False) -> str:
    """The question after a 'no' when the person has left the object alone."""
    return "Should I place the %s%s?" % (obj, " instead" if instead else "")


def leave_line(obj: str) -> str:
    """The robot's reply to a 'no' to the follow-up question."""
    return "Okay, I will leave the %s to you." % obj


def words_of(text: str) -> Tuple[str, ...]:
    """The lower-case words of `text` (letters and apostrophes), as the vocabulary and classify see them."""
    return tuple(re.findall(r"[a-z']+", text.lower()))


@dataclass(frozen=True)
class Vocabulary:
    """The answers the person may give: phrasings of each polarity, and fillers that may come before,
    between or after them without changing the answer ("um", "okay", "please", "thanks")."""

    yes: Tuple[str, ...] = YES_WORDS
    no: Tuple[str, ...] = NO_WORDS
    fillers: Tuple[str, ...] = FILLERS

    def __post_init__(self) -> None:
        for name in ("yes", "no", "fillers"):
            object.__setattr__(self, name, tuple(" ".join(words_of(p)) for p in getattr(self, name)))

    @property
    def words(self) -> Tuple[str, ...]:
        """Every word of the phrasings and fillers, sorted."""
        return tuple(sorted({w for p in self.yes + self.no + self.fillers for w in p.split()}))

    def problems(self) -> List[str]:
        """What makes this vocabulary unsafe or ambiguous ([] if nothing): an empty list or phrasing, a
        phrasing in two lists, a yes phrasing that holds a negation word (NEGATIONS), or one that
        starts or ends a no phrasing (a 'no' cut short at a pause, or whose first words are lost, would
        read as a 'yes')."""
        out = []
        for name in ("yes", "no"):
            if not getattr(self, name):
                out.append("%s: no phrasings" % name)
        for name in ("yes", "no", "fillers"):
            if "" in getattr(self, name):
                out.append("%s: a phrasing without words" % name)
        for a, b in (("yes", "no"), ("yes", "fillers"), ("no", "fillers")):
            for p in sorted(set(getattr(self, a)) & set(getattr(self, b))):
                kind = {"yes": "yes phrasing", "no": "no phrasing", "fillers": "filler"}
                out.append("%r is both a %s and a %s" % (p, kind[a], kind[b]))
        for y in self.yes:
            yw = y.split()
            if not yw:
                continue                                # (said above: a phrasing without words)
            if set(yw) & set(NEGATIONS):
                out.append("the yes phrasing %r holds a negation (%s): a 'no' misheard by one word would read "
                           "as a 'yes'" % (y, ", ".join(w for w in yw if w in NEGATIONS)))
            for n in self.no:
                nw = n.split()
                if len(nw) > len(yw) and (nw[:len(yw)] == yw or nw[-len(yw):] == yw):
                    out.append("the yes phrasing %r %s the no phrasing %r: a 'no' cut short would read as a "
                               "'yes'" % (y, "starts" if nw[:len(yw)] == yw else "ends", n))
        return out


DEFAULT_VOCABULARY = Vocabulary()


def classify(words: str, vocabulary: Optional[Vocabulary] = None) -> Optional[str]:
    """YES, NO or None for the words heard, read as a whole: the words must split into phrasings and
    fillers of the vocabulary, with at least one phrasing, all of one polarity. Of the splits, the one
    with the fewest parts counts (a listed "no it's mine" is one no, not "no" + "it's mine"); unknown
    words, fillers alone, both polarities, or two fewest-part splits that disagree give None."""
    v = vocabulary or DEFAULT_VOCABULARY
    tokens = words_of(words)
    phrases = [(tuple(p.split()), YES) for p in v.yes] + [(tuple(p.split()), NO) for p in v.no] + \
        [(tuple(p.split()), "") for p in v.fillers]
    # best[i]: (parts, set of polarity sets) of the fewest-part splits of tokens[:i]
    best: List[Optional[Tuple[int, Set[frozenset]]]] = [None] * (len(tokens) + 1)
    best[0] = (0, {frozenset()})
    for i in range(len(tokens)):
        here = best[i]
        if here is None:
            continue
        parts, readings = here
        for phrase, polarity in phrases:
            j = i + len(phrase)
            if tokens[i:j] != phrase:
                continue
            new = {r | {polarity} if polarity else r for r in readings}
            there = best[j]
            if there is None or parts + 1 < there[0]:
                best[j] = (parts + 1, new)
            elif parts + 1 == there[0]:
                there[1].update(new)
    whole = best[-1]
    if not tokens or whole is None:
        return None
    answers = {next(iter(r)) if len(r) == 1 else None for r in whole[1]}
    return answers.pop() if len(answers) == 1 else None


# --------------------------------------------------------------------------- actions


@dataclass(frozen=True)
class Say:
    """Speak a line; report its end with `Negotiator.on_speech_done`."""

    text: str


@dataclass(frozen=True)
class Listen:
    """Open (True) or close (False) the speech recogniser: it is closed while the robot speaks."""

    on: bool


@dataclass(frozen=True)
class Hold:
    """Hold (True) or release (False) `agent`'s executor on leaf `node`. A release comes only when the
    robot keeps the leaf; after a 'no' or a yield the engine's cancel ends the held goal."""

    node: str
    on: bool
    agent: str


@dataclass(frozen=True)
class Resolve:
    """Publish this Resolution (/hrc/resolution)."""

    resolution: Resolution


@dataclass(frozen=True)
class Line:
    """A line of the dialogue at time `t`: what the robot said (a question, a follow-up question or
    another line) or what it heard from the person, with the issue it belongs to."""

    t: float
    speaker: str
    kind: LineKind
    text: str
    issue_id: str = ""

    @property
    def readable(self) -> str:
        """For logs: '[12.30] robot asks: …', '[12.90] robot says: …', '[13.10] heard from human: …'."""
        return "[%.2f] %s" % (self.t, describe(self.speaker, self.kind, self.text))


def describe(speaker: str, kind: str, text: str) -> str:
    """A dialogue line for people to read: 'robot asks: …', 'robot says: …', 'heard from human: …'
    (nothing parses it: /hrc/dialogue carries the fields)."""
    if kind == LineKind.HEARD:
        return "heard from %s: %s" % (speaker, text)
    return "%s %s: %s" % (speaker, "asks" if kind in (LineKind.QUESTION, LineKind.FOLLOW_UP) else "says", text)


Action = Union[Say, Listen, Hold, Resolve, Line]


# --------------------------------------------------------------------------- configuration


@dataclass(frozen=True)
class TTSConfig:
    """The robot's voice (hrc_tree.speech.EspeakTTS)."""

    voice: str = "en-us"
    speed: int = 160            # words per minute
    pitch: int = 50             # 0-99


@dataclass(frozen=True)
class ASRConfig:
    """The yes/no recogniser (hrc_tree.speech.YesNoRecognizer) and its end-of-utterance detector."""

    threshold_db: float = 9.0     # a 10 ms frame is speech this far above the noise estimate
    min_level_db: float = 30.0    # ... and above this absolute level (dB re 1 LSB², 16-bit audio)
    end_silence: float = 0.2      # s of non-speech that end an utterance
    min_speech: float = 0.1       # s of speech below which an utterance is a click, dropped
    max_speech: float = 5.0       # s after which an utterance is cut and decoded
    pre_roll: float = 0.2         # s of audio kept before the onset
    noise_floor: float = 10.0     # std dev (LSB) of the noise mixed in before decoding
    beam: float = 1e-60           # pocketsphinx's beams for the answer grammars (pruning of HMM states and
    word_beam: float = 1e-40      # ... of word exits); wider than its defaults (1e-48, 7e-29)
    all_senones: bool = True      # score every senone of every frame (pocketsphinx's compallsen): the
    #                               decoders' scores of one utterance then share one per-frame normaliser
    # Scores: pocketsphinx's path scores per 10 ms frame (about 0.1 nat), on the same audio.
    yes_margin: float = 4.5       # a yes: its best path beats the best no path by at least this ...
    yes_free: float = 12.0        # ... the free phone loop beats it by at most this ...
    yes_score: float = 16.0       # ... and the first less the second is at least this (it takes the object)
    no_margin: float = 0.1        # a no: its best path beats the best yes path by at least this ...
    no_free: float = 100.0        # ... and the free phone loop beats it by at most this


@dataclass(frozen=True)
class DialogueConfig:
    """Timings of the negotiation (config/dialogue.yaml), and the speech adapters' settings."""

    answer_timeout: float = 5.0     # s after the question has been said before it counts as silence
    retries: int = 1                # times the question is asked again after silence or unclear words
    follow_up: bool = True          # after a 'no', ask "Should I place the X?" if the person leaves X
    follow_up_timeout: float = 10.0  # s X must be left alone (not started, not done) after the 'no'
    speech_timeout: float = 15.0    # s after which a line counts as said though the TTS never said so
    echo_tail: float = 0.6          # s after the question in which unclear words are still ignored
    tts: TTSConfig = field(default_factory=TTSConfig)
    asr: ASRConfig = field(default_factory=ASRConfig)
    answers: Vocabulary = DEFAULT_VOCABULARY


def vocabulary_from_data(data: Any, source: str) -> Vocabulary:
    """A Vocabulary from the `answers:` mapping (yes, no, fillers: lists of phrasings; a missing list
    keeps its default); a mistake or an unsafe vocabulary raises TreeError naming the file and key."""
    if not isinstance(data, dict):
        raise TreeError(source, "answers", "expected a mapping with yes, no and fillers, got %r" % (data,))
    lists = {}
    for key, value in data.items():
        key = {True: "yes", False: "no"}.get(key, key) if isinstance(key, bool) else key   # YAML 1.1: yes: is True
        where = "answers/%s" % key
        if key not in ("yes", "no", "fillers"):
            raise TreeError(source, where, "unknown key (expected one of yes, no, fillers)")
        if not isinstance(value, list):
            raise TreeError(source, where, "expected a list of phrasings (strings), got %r" % (value,))
        for i, phrasing in enumerate(value):
            if not isinstance(phrasing, str):
                raise TreeError(source, "%s[%d]" % (where, i), "expected a phrasing (a string), got %r" % (phrasing,))
        lists[key] = tuple(value)
    vocabulary = replace(DEFAULT_VOCABULARY, **lists)
    problems = vocabulary.problems()
    if problems:
        raise TreeError(source, "answers", "; ".join(problems))
    return vocabulary


def config_from_data(data: Any, source: str) -> DialogueConfig:
    """A DialogueConfig from a parsed mapping (see config/dialogue.yaml); unknown keys are errors."""
    config = DialogueConfig()
    if data is None:
        return config
    if isinstance(data, dict) and "answers" in data:
        data = dict(data)
        config = replace(config, answers=vocabulary_from_data(data.pop("answers"), source))
    config = settings.fill(config, data, source, "", positive=True)
    if config.asr.min_speech >= config.asr.max_speech:
        raise TreeError(source, "asr/min_speech", "%g s is not shorter than asr/max_speech (%g s): no utterance "
                        "would ever be heard" % (config.asr.min_speech, config.asr.max_speech))
    return config


def default_config_path() -> str:
    """config/dialogue.yaml of the checkout or of the installed package ('' if neither)."""
    return config_file("dialogue.yaml")


def load_config(path: str) -> DialogueConfig:
    """Load a dialogue config file; mistakes raise TreeError naming the file and the key."""
    return config_from_data(read_yaml(path), path)


# --------------------------------------------------------------------------- the state machine


@dataclass
class _Question:
    """One question to put to the person: about an Issue, or the follow-up after a 'no'."""

    issue: Issue
    follow_up: bool
    asked: int = 0
    phase: str = "queued"           # queued | asking (being said) | waiting (listening) | closing (replying)
    deadline: float = 0.0           # of the answer, while waiting
    said_at: float = 0.0            # when the question had been said
    cancelled: bool = False         # a follow-up the person made moot while it was being said
    last_heard: str = ""

    @property
    def robot(self) -> str:
        return self.issue.agents[0]

    @property
    def human(self) -> str:
        return self.issue.agents[1]

    @property
    def robot_obj(self) -> str:
        return self.issue.object

    @property
    def human_obj(self) -> str:
        return self.issue.other_object or self.issue.object

    @property
    def rival(self) -> bool:
        """An OR collision: the person and the robot are on different objects."""
        return self.issue.node != self.issue.other_node and self.human_obj != self.robot_obj

    def text(self) -> str:
        if self.follow_up:
            return follow_up_question(self.robot_obj, instead=self.rival)
        return question(self.robot_obj, self.human_obj if self.rival else None)


@dataclass
class _Watch:
    """After a 'no': the objects the person said they would do, and since when they were left alone."""

    issue: Issue
    objects: Tuple[str, ...]
    idle_since: Optional[float]     # None while the person is on one of them
    queued: bool = False            # the follow-up question is waiting its turn


class Negotiator:
    """The collision dialogue of one robot team with one person: one question at a time.

    Inputs (any order, each with its time): `on_issue`, `on_heard`, `on_speech_done`,
    `on_object_status`. They are queued; `tick(now)` consumes them in order, checks the timers at
    `now` and returns the actions to carry out, in order.
    """

    def __init__(self, config: Optional[DialogueConfig] = None) -> None:
        self.config = config or DialogueConfig()
        self._inbox: List[Tuple[Any, ...]] = []
        self._queue: Deque[_Question] = deque()
        self._current: Optional[_Question] = None
        self._speaking_since: Optional[float] = None     # the last Say, while lines are being said
        self._saying = 0                                  # lines given to the TTS and not yet said
        self._robot_words: Set[str] = set()               # of the lines of the current question
        self._listening = False
        self._seen: Set[str] = set()
        self._watches: List[_Watch] = []
        self._status: Dict[str, Tuple[bool, bool]] = {}   # object -> (started, done), the latest
        self._out: List[Action] = []

    # ------------------------------------------------------------------ inputs

    def on_issue(self, issue: Issue, now: float) -> None:
        """A collision to negotiate (/hrc/issue). agents[0] is the robot, agents[1] the person."""
        if len(issue.agents) < 2:
            raise ValueError("issue %s: agents must be (robot, human), got %r" % (issue.id, issue.agents))
        self._inbox.append(("issue", now, issue))

    def on_heard(self, words: str, now: float) -> None:
        """Words from the person (speech recogniser, keyboard or /hrc/answer); blank words are nothing
        heard (a recogniser's empty result) and are ignored."""
        if words.strip():
            self._inbox.append(("heard", now, words))

    def on_speech_done(self, now: float) -> None:
        """The TTS finished the last `Say`."""
        self._inbox.append(("spoken", now))

    def on_object_status(self, obj: str, started: bool, done: bool, now: float) -> None:
        """The intention tracker's view of an object (/hrc/objects/<object>/status)."""
        self._inbox.append(("object", now, obj, started, done))

    # ------------------------------------------------------------------ the tick

    def tick(self, now: float) -> List[Action]:
        """Consume the inputs, run the timers at `now`, start the next question; the actions, in order."""
        inbox, self._inbox = self._inbox, []
        for item in inbox:
            kind, t = item[0], item[1]
            if kind == "issue":
                self._take_issue(item[2])
            elif kind == "heard":
                self._take_words(item[2], t)
            elif kind == "spoken":
                self._spoken(t)
            else:
                self._take_status(item[2], item[3], item[4], t)
        self._timers(now)
        self._start_next(now)
        out, self._out = self._out, []
        return out

    @property
    def busy(self) -> bool:
        """A question is open or waiting its turn."""
        return self._current is not None or bool(self._queue)

    # ------------------------------------------------------------------ handlers

    def _take_issue(self, issue: Issue) -> None:
        if issue.id in self._seen:
            return
        self._seen.add(issue.id)
        self._out.append(Hold(issue.node, True, issue.agents[0]))
        self._queue.append(_Question(issue, follow_up=False))

    def _take_words(self, words: str, t: float) -> None:
        q = self._current
        echo = self._is_echo(words)
        self._out.append(Line(t, q.human if q is not None else "human", LineKind.HEARD,
                              words + (" (the robot's own words: ignored)" if echo else ""),
                              q.issue.id if q is not None else ""))
        if q is None or q.phase == "closing" or q.cancelled or echo:
            return
        if classify(words, self.config.answers) is None and (
                q.phase == "asking" or t - q.said_at < self.config.echo_tail):
            return          # barge-in: only a clear answer counts while the robot is asking (or just after)
        self._answer(q, words, t)

    def _is_echo(self, words: str) -> bool:
        """Words that are all the robot's own (of the lines of the current question): its voice in the
        microphone, not an answer."""
        heard = words_of(words)
        return bool(heard) and bool(self._robot_words) and set(heard) <= self._robot_words

    def _spoken(self, t: float) -> None:
        if self._speaking_since is None:
            return
        self._saying -= 1
        if self._saying > 0:
            return          # a reply given while the question was still being said (barge-in)
        self._speaking_since = None
        q = self._current
        if q is None:
            return
        if q.phase == "closing" or q.cancelled:
            self._current = None
            return
        q.phase, q.deadline, q.said_at = "waiting", t + self.config.answer_timeout, t

    def _take_status(self, obj: str, started: bool, done: bool, t: float) -> None:
        self._status[obj] = (started, done)
        if not (started or done):
            for w in self._watches:
                if obj in w.objects and w.idle_since is None and not self._on_it(w.objects):
                    w.idle_since = t        # the clock starts again from zero
            return
        self._watches = [w for w in self._watches if not (obj in w.objects and done)]
        for w in self._watches:
            if obj in w.objects:
                w.idle_since, w.queued = None, False
        q = self._current
        if q is not None and q.follow_up and obj in (q.robot_obj, q.human_obj) and q.phase != "closing":
            self._drop_follow_up(q)
        self._queue = deque(x for x in self._queue
                            if not (x.follow_up and obj in (x.robot_obj, x.human_obj)))

    def _timers(self, now: float) -> None:
        if self._speaking_since is not None and now - self._speaking_since >= self.config.speech_timeout:
            self._spoken(now)
        q = self._current
        if q is not None and q.phase == "waiting" and now >= q.deadline:
            self._unanswered(q, now, heard=False)
        wait = self.config.follow_up_timeout
        for w in self._watches:
            if not w.queued and w.idle_since is not None and now - w.idle_since >= wait:
                w.queued = True
                self._queue.append(_Question(w.issue, follow_up=True))

    def _start_next(self, now: float) -> None:
        if self._current is not None or self._speaking_since is not None or not self._queue:
            return
        issues = [q for q in self._queue if not q.follow_up]   # a held robot comes before a follow-up
        q = issues[0] if issues else self._queue[0]
        self._queue.remove(q)
        if q.follow_up:                                        # one follow-up per 'no'
            self._watches = [w for w in self._watches if w.issue.id != q.issue.id]
        self._current = q
        self._robot_words = set()
        self._ask(q, now)

    # ------------------------------------------------------------------ steps of a question

    def _ask(self, q: _Question, t: float) -> None:
        q.asked += 1
        q.phase = "asking"
        self._say(q, q.text(), t, LineKind.FOLLOW_UP if q.follow_up else LineKind.QUESTION)
        self._listen(True)              # barge-in: the person may answer before the question ends

    def _answer(self, q: _Question, words: str, t: float) -> None:
        q.last_heard = words
        answer = classify(words, self.config.answers)
        if answer is None:
            self._unanswered(q, t, heard=True)
        elif q.follow_up:
            self._settle_follow_up(q, answer, words, t)
        else:
            self._settle(q, answer, words, t)

    def _unanswered(self, q: _Question, t: float, heard: bool) -> None:
        self._listen(False)
        if q.asked <= self.config.retries:
            self._ask(q, t)
            return
        q.phase = "closing"
        if q.follow_up:
            self._say(q, leave_line(q.human_obj), t)
            return
        self._resolve(q, q.human, q.last_heard)
        self._say(q, yield_line(q.human_obj, heard=heard), t)

    def _settle(self, q: _Question, answer: str, words: str, t: float) -> None:
        self._listen(False)
        q.phase = "closing"
        issue = q.issue
        if answer == YES:
            self._resolve(q, q.robot, words)
            self._out.append(Hold(issue.node, False, q.robot))
            self._say(q, reply(YES, q.robot_obj), t)
            return
        self._resolve(q, q.human, words)
        self._say(q, reply(NO, q.robot_obj, q.human_obj), t)
        if self.config.follow_up:
            objects = (q.human_obj, q.robot_obj) if q.rival else (q.human_obj,)
            idle = None if self._on_it(objects) else t
            self._watches.append(_Watch(issue, objects, idle))

    def _settle_follow_up(self, q: _Question, answer: str, words: str, t: float) -> None:
        self._listen(False)
        q.phase = "closing"
        if answer == YES:
            self._resolve(q, q.robot, words)
            self._say(q, reply(YES, q.robot_obj), t)
        else:
            self._say(q, leave_line(q.human_obj), t)

    def _drop_follow_up(self, q: _Question) -> None:
        """The person took up the object while being asked whether the robot should: drop the question."""
        if q.phase == "asking":
            q.cancelled = True          # ends when the line has been said
            self._listen(False)
            return
        self._listen(False)
        self._current = None

    # ------------------------------------------------------------------ helpers

    def _say(self, q: _Question, text: str, t: float, kind: LineKind = LineKind.SAID) -> None:
        self._out.append(Say(text))
        self._out.append(Line(t, q.robot, kind, text, q.issue.id))
        self._speaking_since = t
        self._saying += 1
        self._robot_words |= set(words_of(text))

    def _listen(self, on: bool) -> None:
        if self._listening != on:
            self._listening = on
            self._out.append(Listen(on))

    def _resolve(self, q: _Question, winner: str, heard: str) -> None:
        issue = q.issue
        self._out.append(Resolve(Resolution(issue.id, issue.node, winner, heard)))

    def _on_it(self, objects: Tuple[str, ...]) -> bool:
        """Is the person on (started) or done with any of `objects`, by the latest statuses?"""
        return any(any(self._status.get(o, (False, False))) for o in objects)
