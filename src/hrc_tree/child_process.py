"""A child process for work that must not run in a node's interpreter (it would hold the node's
interpreter lock): a fresh interpreter, started with subprocess (no fork of a process that runs
rospy's threads), that runs one function of a module with its end of a socket pair, and the
parent's end as a multiprocessing Connection (pickled messages). No ROS.

Parent: `ChildProcess(module, function, args)`, then `pipe.send` / `pipe.recv`; `end()` when it
has died (how it ended), `close()` to end it. Child: `module.function(fd, *args)` calls
`child_pipe(fd)` for its Connection. hrc_tree.sim.ik_solver.IkProcess (the IK solver) and
hrc_tree.recognizer_process.RecognizerProcess (the speech recogniser) run theirs this way.
"""

import os
import signal
import socket
import subprocess
import sys
from multiprocessing.connection import Connection
from typing import Sequence


class ChildProcess:
    """`module.function(fd, *args)` in a fresh interpreter (this one's executable and environment),
    its output to /dev/null, its errors to ours; `pipe` is our end of the socket pair."""

    def __init__(self, module: str, function: str, args: Sequence[str] = ()) -> None:
        ours, theirs = socket.socketpair()
        for end in (ours, theirs):      # a default timeout (rospy sets one) leaves the pair non-blocking,
            end.setblocking(True)       # and Connection's reads would then fail at once
        code = "import sys; from %s import %s as run; run(int(sys.argv[1]), *sys.argv[2:])" % (module, function)
        self.process = subprocess.Popen([sys.executable, "-c", code, str(theirs.fileno())] + list(args),
                                        pass_fds=(theirs.fileno(),), stdin=subprocess.DEVNULL,
                                        stdout=subprocess.DEVNULL)
        theirs.close()
        self.pipe = Connection(ours.detach())

    @property
    def pid(self) -> int:
        """The child's process id."""
        return self.process.pid

    def end(self, timeout: float = 1.0) -> str:
        """Close our end, wait for the child (at most `timeout` s, then kill it) and say how it ended:
        'exit status N' or 'killed by SIGNAME'."""
        self.pipe.close()
        try:
            code = self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.process.kill()
            code = self.process.wait()
        if code < 0:
            try:
                return "killed by %s" % signal.Signals(-code).name
            except ValueError:
                return "killed by signal %d" % -code
        return "exit status %d" % code

    def close(self, timeout: float = 5.0) -> None:
        """Ask the child to end (None on the pipe), wait for it at most `timeout` s, then kill it."""
        try:
            self.pipe.send(None)
        except OSError:
            pass
        self.end(timeout)


def child_pipe(fd: int, niceness: int = 0) -> Connection:
    """The child's side: its Connection on the socket `fd`. Ctrl-C and roslaunch's SIGINT reach the
    whole process group: the child leaves its ending to the parent (which closes the socket; so does
    the parent's death). A `niceness` > 0 yields the CPU to the parent's loop."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if niceness:
        os.nice(niceness)
    return Connection(fd)
