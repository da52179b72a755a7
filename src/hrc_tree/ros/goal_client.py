"""Who sent an actionlib goal, and whether that node is still the one that sent it: the arm's side
of a restart (README "Faults"), for every pick_place server (the pick_place node, fake_arm)."""

import queue
import threading
import time
import xmlrpc.client
from typing import Any, Dict, Optional, Tuple

import rosgraph
import rospy


def goal_client(goal_id: str) -> str:
    """The caller id of the node that sent an actionlib goal (its id is "<caller>-<n>-<stamp>";
    ROS names have no '-')."""
    return goal_id.split("-", 1)[0]


class ClientWatch:
    """Whether an action client's node is still the one that sent the goal: on a worker thread,
    every `period` s, the master's URI for it and a getPid call to it (a respawned node has a new
    URI; a dead one does not answer). A client gone is reported as ("client_gone", goal id) on
    `report`."""

    def __init__(self, period: float, report: "queue.SimpleQueue[Tuple[str, Any]]") -> None:
        self.period = period
        self.report = report
        self.watched: Optional[Tuple[str, str]] = None      # (goal id, caller)
        self.lock = threading.Lock()
        threading.Thread(target=self._loop, name="client_watch", daemon=True).start()

    def watch(self, goal_id: str) -> None:
        """Watch the client of this goal (replacing the one watched; '' watches none)."""
        with self.lock:
            self.watched = (goal_id, goal_client(goal_id)) if goal_id else None

    def _loop(self) -> None:
        master = rosgraph.Master(rospy.get_name())
        uris: Dict[str, str] = {}                          # goal id -> client URI when first seen
        while not rospy.is_shutdown():
            time.sleep(self.period)                        # a worker's pace, not control logic
            with self.lock:
                watched = self.watched
            if watched is None:
                continue
            goal_id, caller = watched
            try:
                uri = master.lookupNode(caller)
                first = uris.setdefault(goal_id, uri)
                alive = uri == first
                if alive:
                    xmlrpc.client.ServerProxy(uri).getPid(rospy.get_name())
            except (rosgraph.MasterError, OSError, xmlrpc.client.Error):
                alive = False
            if not alive:
                with self.lock:
                    if self.watched == watched:
                        self.watched = None
                self.report.put(("client_gone", goal_id))
