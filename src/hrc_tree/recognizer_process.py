"""The yes/no recogniser (hrc_tree.speech.YesNoRecognizer) in a child process, for a node whose tick
must not wait for it. No ROS.

`feed(chunk)`, `robot_says(text)` and `reset()` only put the event on a queue and return; a thread
sends the events, in that order, to the child, which runs them on its recogniser as the node did in
its own thread. Each tick, `results()` takes the utterances the child has finished since, without
waiting. The order is kept: a `robot_says` before a chunk applies to that chunk, and a `reset` drops
the results of the audio fed before it, even one that the child finishes after it.

Why a process: pocketsphinx holds the interpreter lock while it decodes (two decoders in two
threads of one interpreter: 59 ms against 70 ms), so in a thread of the node it would still delay
the tick (a 100 ms chunk: 0.1 ms median, 80-120 ms at the grammars' decoding at a pause). The child
is a fresh interpreter (hrc_tree.child_process: subprocess, not multiprocessing's fork of a process
that runs rospy's threads).

A child that dies (a crash, a kill), or that answers no chunk for `hang_timeout` while chunks wait
(hung: it is killed), is replaced at once by a new one, which gets the robot's words and the audio
fed after the death (it catches up). The utterance the dead one was hearing, and any
chunk it had not answered, are lost: `results()` gives one `Heard` with `lost` set and the words
UNCLEAR in their place, so that a question is asked again, never answered by a guess.

While no child reads (none could be started: the tries back off up to 30 s; or one reads slower
than the audio comes), at most `backlog` s of audio wait: beyond it the oldest chunks are dropped
(counted in `dropped_chunks`), never a `robot_says` or a `reset`, which keep their places. The child
hears the drop as a gap: it forgets the utterance in progress, gives one UNCLEAR `Heard` with `gap`
set (the question is asked again), and takes the utterance the kept audio begins in as unclear too
(it may be the tail of an answer: "... do it" of "no, I'll do it").
"""

import queue
import threading
import time
from collections import deque
from dataclasses import dataclass
from multiprocessing.connection import Connection
from typing import Any, Deque, List, Optional, Tuple

from hrc_tree.child_process import ChildProcess, child_pipe
from hrc_tree.dialogue import DEFAULT_VOCABULARY, ASRConfig, Vocabulary
from hrc_tree.speech import RATE, UNCLEAR, Audio, Recognition, SpeechError, YesNoRecognizer, samples_of

START_TIMEOUT = 30.0        # s a new child may take to build its decoders (about 0.7 s on an idle machine)
BACKOFF = (1.0, 30.0)       # s before trying again after a child failed to start, doubling up to the second
HANG_TIMEOUT = 10.0         # s without an answer while chunks wait: the child is hung (a 5 s utterance: 2 s)
BACKLOG = 30.0              # s of audio kept while no child reads (a question lasts 2 x answer_timeout, 10 s)


@dataclass(frozen=True)
class Heard:
    """One utterance the child finished (or lost)."""

    recognition: Recognition    # its words (Negotiator.on_heard), answer, hypothesis and margins
    chunk: int                  # the number feed() returned for the chunk on which it ended (or was lost)
    compute_s: float = 0.0      # the child's time on that chunk
    lost: str = ""              # how the child ended, when the utterance was lost with it (words UNCLEAR)
    gap: float = 0.0            # s of audio dropped before its chunk while no child read (words UNCLEAR)


class _Events:
    """The events for the child, in order, with at most `backlog` samples of audio waiting: beyond it
    the oldest chunk is dropped, and a ("gap", its number, samples dropped) takes its place (one for a
    run of dropped chunks); events of other kinds are never dropped nor moved."""

    def __init__(self, backlog: int) -> None:
        self.backlog = backlog
        self.dropped = 0                        # chunks dropped so far
        self._items: Deque[Tuple[Any, ...]] = deque()
        self._samples = 0                       # audio waiting
        self._ready = threading.Condition()

    def put(self, event: Tuple[Any, ...]) -> None:
        """Add an event (a chunk: ("chunk", number, bytes)), dropping the oldest audio beyond the backlog."""
        with self._ready:
            self._items.append(event)
            if event[0] == "chunk":
                self._samples += len(event[2]) // 2
                while self._samples > self.backlog:
                    self._drop_oldest_chunk()
            self._ready.notify()

    def get(self) -> Tuple[Any, ...]:
        """The oldest event, waiting for one."""
        with self._ready:
            self._ready.wait_for(lambda: bool(self._items))
            event = self._items.popleft()
            if event[0] == "chunk":
                self._samples -= len(event[2]) // 2
            return event

    def _drop_oldest_chunk(self) -> None:
        i = next(i for i, e in enumerate(self._items) if e[0] == "chunk")
        _, number, data = self._items[i]
        samples = len(data) // 2
        self._samples -= samples
        self.dropped += 1
        before = self._items[i - 1] if i else None
        if before is not None and before[0] == "gap":
            self._items[i - 1] = ("gap", number, before[2] + samples)
            del self._items[i]
        else:
            self._items[i] = ("gap", number, samples)


class _Child:
    """One child process and what the parent knows of it."""

    def __init__(self, process: ChildProcess) -> None:
        self.process = process
        self.reader: Optional[threading.Thread] = None
        self.sent = 0                 # the last chunk sent to it ...
        self.sent_epoch = 0           # ... in the epoch (resets) of its sending
        self.answered = 0             # the last chunk it answered ...
        self.answered_epoch = 0
        self.in_speech = False        # ... and whether an utterance was in progress after it
        self.error = ""               # what it reported before it ended (an exception)
        self.hung = False             # killed for answering nothing for hang_timeout


class RecognizerProcess:
    """A YesNoRecognizer in a child process, fed and read without waiting. Call feed() from one
    thread (an audio callback) and robot_says(), reset() and results() from one thread (the tick)."""

    def __init__(self, config: Optional[ASRConfig] = None, vocabulary: Vocabulary = DEFAULT_VOCABULARY,
                 start_timeout: float = START_TIMEOUT, hang_timeout: float = HANG_TIMEOUT,
                 backlog: float = BACKLOG) -> None:
        self.config = config or ASRConfig()
        self.vocabulary = vocabulary
        self.start_timeout = start_timeout
        self.hang_timeout = hang_timeout
        self.restarts = 0              # children replaced
        self.failed_starts = 0         # new children that could not be started (tried again, with a backoff)
        self.last_death = ""           # how the last one ended, or why the last new one did not start
        self._events = _Events(int(backlog * RATE))
        self._results: "queue.SimpleQueue[Tuple[int, Heard]]" = queue.SimpleQueue()
        self._epoch = 0                # resets so far (the tick's thread)
        self._fed = 0                  # chunks fed so far (the feeding thread)
        self._done = 0                 # the last chunk answered or lost
        self._in_speech = False
        self._waiting_since = time.monotonic()     # the child's last answer, or chunks began to wait for it
        self._progress = threading.Condition()
        self._closing = threading.Event()
        self._child = self._spawn(0, "")       # SpeechError if the recogniser cannot be built
        self._watch(self._child)
        self._sender = threading.Thread(target=self._send_loop, name="recognizer-sender", daemon=True)
        self._sender.start()

    # ------------------------------------------------------------------ the caller's side (never waits)

    def feed(self, chunk: Audio) -> int:
        """Hand over a chunk of the 16 kHz stream (ValueError if it is not 16-bit audio); its number
        (1, 2, ...), which a `Heard` that ends on it carries."""
        data = samples_of(chunk).tobytes()
        if self._done >= self._fed:
            self._waiting_since = time.monotonic()
        self._fed += 1
        self._events.put(("chunk", self._fed, data))
        return self._fed

    def robot_says(self, text: str) -> None:
        """The robot is saying `text` (YesNoRecognizer.robot_says), from the next chunk fed on."""
        self._events.put(("say", text))

    def reset(self, noise: bool = False) -> None:
        """Forget the audio so far (YesNoRecognizer.reset): results of audio fed before now are dropped."""
        self._epoch += 1
        self._events.put(("reset", self._epoch, noise))

    def results(self) -> List[Heard]:
        """The utterances finished (or lost) since the last call, oldest first, of the audio fed since
        the last reset. A child that has answered nothing for hang_timeout while chunks wait is killed
        here (and replaced)."""
        if self._fed > self._done and time.monotonic() - self._waiting_since > self.hang_timeout:
            self._kill_hung()
        out: List[Heard] = []
        while True:
            try:
                epoch, heard = self._results.get_nowait()
            except queue.Empty:
                return out
            if epoch == self._epoch:
                out.append(heard)

    @property
    def dropped_chunks(self) -> int:
        """Chunks dropped so far because more than `backlog` s of audio waited for a child."""
        return self._events.dropped

    @property
    def in_speech(self) -> bool:
        """An utterance was in progress after the last chunk the child answered."""
        return self._in_speech

    @property
    def pid(self) -> int:
        """The current child's process id."""
        return self._child.process.pid

    def wait(self, timeout: float) -> bool:
        """Wait (at most `timeout` s) until the child has answered every chunk fed so far (or they
        were lost with it): for tests and benchmarks, never for a node's tick. False on the timeout."""
        fed = self._fed
        with self._progress:
            return self._progress.wait_for(lambda: self._done >= fed, timeout)

    def close(self) -> None:
        """End the sender and the child."""
        if self._closing.is_set():
            return
        self._closing.set()
        self._events.put(("close",))
        self._sender.join(5.0)

    def _kill_hung(self) -> None:
        child = self._child
        if not child.hung and child.process.process.poll() is None:
            child.hung = True
            child.process.process.kill()      # its reader sees it end, and the sender replaces it

    # ------------------------------------------------------------------ the threads

    def _spawn(self, epoch: int, robot: str) -> _Child:
        """A new child with a recogniser built and told the robot's words, waiting for it (at most
        start_timeout); SpeechError if it could not."""
        process = ChildProcess("hrc_tree.recognizer_process", "serve")
        reply: Tuple[Any, ...] = ("error", "it did not start within %g s" % self.start_timeout)
        try:
            process.pipe.send(("start", self.config, self.vocabulary, epoch, robot))
            if process.pipe.poll(self.start_timeout):
                reply = process.pipe.recv()
        except (EOFError, OSError):
            reply = ("error", "it ended while starting")
        if reply[0] == "ready":
            return _Child(process)
        ended = process.end()
        raise SpeechError("the speech recogniser's process: %s (%s)" % (reply[1], ended))

    def _watch(self, child: _Child) -> None:
        child.reader = threading.Thread(target=self._read_loop, args=(child,), name="recognizer-reader", daemon=True)
        child.reader.start()

    def _read_loop(self, child: _Child) -> None:
        """A child's answers, until it ends; then its death is the sender's to handle."""
        pipe = child.process.pipe
        while True:
            try:
                message = pipe.recv()
            except (EOFError, OSError):
                break
            if message[0] == "error":
                child.error = message[1]
                break
            if message[0] == "gap":
                _, epoch, number, samples = message
                recognition, in_speech, compute_s = None, False, 0.0
                unclear = Recognition(UNCLEAR, None, "", rejected="gap")
                self._results.put((epoch, Heard(unclear, number, gap=samples / RATE)))
            else:
                _, epoch, number, in_speech, recognition, compute_s = message
            with self._progress:
                self._waiting_since = time.monotonic()
                child.answered, child.answered_epoch, child.in_speech = number, epoch, in_speech
                self._done, self._in_speech = max(self._done, number), in_speech
                self._progress.notify_all()
            if recognition is not None:
                self._results.put((epoch, Heard(recognition, number, compute_s)))
        self._events.put(("died", child))

    def _send_loop(self) -> None:
        """The events to the child in order; a dead child replaced."""
        child: Optional[_Child] = self._child
        epoch, robot = 0, ""
        while True:
            event = self._events.get()
            kind = event[0]
            if kind == "close":
                break
            if kind == "died":
                if event[1] is child:
                    child = self._replace(event[1], epoch, robot)
                continue
            if kind == "say":
                robot = event[1]
            elif kind == "reset":
                epoch = event[1]
            if child is None:            # closing while no child could be started
                continue
            if kind in ("chunk", "gap"):
                child.sent, child.sent_epoch = event[1], epoch
            try:
                child.process.pipe.send(event)
            except OSError:
                child = self._replace(child, epoch, robot)
        if child is not None:
            child.process.close(2.0)
            if child.reader is not None:
                child.reader.join(2.0)

    def _replace(self, child: _Child, epoch: int, robot: str) -> Optional[_Child]:
        """Reap a dead child, report what was lost with it, and start another (None when closing)."""
        if child.process.process.poll() is None:
            child.process.process.kill()
        if child.reader is not None:
            child.reader.join()
        ended = child.process.end()
        if child.hung:
            ended = "it answered nothing for %g s: killed" % self.hang_timeout
        self.last_death = "%s after %s" % (ended, child.error) if child.error else ended
        self.restarts += 1
        lost_epoch: Optional[int] = None
        if child.sent > child.answered:            # chunks it never answered
            lost_epoch = child.sent_epoch
        elif child.in_speech:                      # an utterance in progress
            lost_epoch = child.answered_epoch
        if lost_epoch is not None:
            self._results.put((lost_epoch, Heard(Recognition(UNCLEAR, None, ""), child.sent, lost=self.last_death)))
        with self._progress:
            self._done, self._in_speech = max(self._done, child.sent), False
            self._progress.notify_all()
        backoff = BACKOFF[0]
        while not self._closing.is_set():
            try:
                new = self._spawn(epoch, robot)
            except SpeechError as err:
                self.last_death = str(err)
                self.failed_starts += 1
                self._closing.wait(backoff)
                backoff = min(2.0 * backoff, BACKOFF[1])
                continue
            self._waiting_since = time.monotonic()
            self._child = new
            self._watch(new)
            return new
        return None


def serve(fd: int) -> None:
    """The child's loop (RecognizerProcess runs it): a YesNoRecognizer built from the first message,
    then the events in order until None or the socket closes; for each chunk, whether an utterance
    ended on it (its Recognition) and the time it took. An exception is reported, then it ends."""
    pipe = child_pipe(fd)
    try:
        start = pipe.recv()
        if start is None:
            return
        _, config, vocabulary, epoch, robot = start
        try:
            recognizer = YesNoRecognizer(config, vocabulary)
        except SpeechError as err:
            pipe.send(("error", str(err)))
            return
        recognizer.robot_says(robot)
        pipe.send(("ready",))
        listener = _Listener(recognizer, epoch, pipe)
        while True:
            event = pipe.recv()
            if event is None:
                return
            try:
                listener.run(event)
            except Exception as err:            # the parent says so and starts a new recogniser
                pipe.send(("error", "%s: %s" % (type(err).__name__, err)))
                return
    except (EOFError, OSError):                 # the parent has gone
        return


class _Listener:
    """The child's recogniser and what it knows of the stream: the epoch of the last reset, and
    whether the utterance in progress began before a gap (audio dropped: its start is missing)."""

    def __init__(self, recognizer: YesNoRecognizer, epoch: int, pipe: Connection) -> None:
        self.recognizer = recognizer
        self.epoch = epoch
        self.pipe = pipe
        self.after_gap = False

    def run(self, event: Tuple[Any, ...]) -> None:
        """One event; a chunk or a gap is answered."""
        kind, recognizer = event[0], self.recognizer
        if kind == "chunk":
            start = time.perf_counter()
            recognition = None
            if recognizer.feed(event[2]):
                recognizer.end_of_utterance()
                recognition = recognizer.last
                if self.after_gap and recognition is not None and recognition.words not in ("", UNCLEAR):
                    recognition = Recognition(UNCLEAR, None, recognition.hypothesis, recognition.margin,
                                              recognition.free, "gap", recognition.best)
                self.after_gap = False
            elif not recognizer.in_speech:
                self.after_gap = False
            self.pipe.send(("heard", self.epoch, event[1], recognizer.in_speech, recognition,
                            time.perf_counter() - start))
        elif kind == "gap":
            recognizer.reset()
            self.after_gap = True
            self.pipe.send(("gap", self.epoch, event[1], event[2]))
        elif kind == "say":
            recognizer.robot_says(event[1])
        elif kind == "reset":
            recognizer.reset(event[2])
            self.epoch = event[1]
            self.after_gap = False
