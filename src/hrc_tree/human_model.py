"""The robot's model of a person on the task tree, driven by the intention tracker (docs/DESIGN.md §4).

The model never chooses a leaf: its DONE follows the tracker's Done, its WORKING the tracker's Started
(once the task's order allows the leaf and the person has not conceded it), and its potentials are each
object's share of the tracker's Chance.
"""

from typing import Dict, List, Optional, Set

from hrc_tree.engine_io import ObjectObservation
from hrc_tree.peers import Peer
from hrc_tree.tree_arrays import TreeArrays


def observation_problem(tree: TreeArrays, observation: ObjectObservation) -> Optional[str]:
    """Why `observation` cannot be used (an object of no leaf, NaN values), or None."""
    if observation.object not in tree.leaves_of_object:
        return "status for unknown object %r ignored" % observation.object
    if observation.chance != observation.chance or observation.sim_score != observation.sim_score:
        return "status for object %r has NaN values: ignored" % observation.object
    return None


class HumanModel:
    """What the tracker last said of each object, and the leaves the person works on."""

    def __init__(self, tree: TreeArrays) -> None:
        self.tree = tree
        self.working: Set[int] = set()
        self._observations: Dict[str, ObjectObservation] = {}
        self._conceded: Set[int] = set()    # leaves the person left to a robot

    def observe(self, observation: ObjectObservation) -> None:
        """Take the tracker's latest view of an object (checked with `observation_problem`)."""
        self._observations[observation.object] = observation

    def add_done(self, done_leaves: Set[int]) -> None:
        """Add to `done_leaves` the leaves of every object the tracker says is Done."""
        of = self.tree.leaves_of_object
        for obj, obs in self._observations.items():
            if obs.done:
                done_leaves.update(of[obj])

    def follow(self, allowed: List[bool]) -> None:
        """WORKING follows the tracker's Started, on the leaves the task's order `allowed`."""
        working: Set[int] = set()
        of = self.tree.leaves_of_object
        for obj, obs in self._observations.items():
            for i in of[obj]:
                if not obs.started:
                    self._conceded.discard(i)              # a new episode: the concession is spent
                elif allowed[i] and i not in self._conceded:
                    working.add(i)
        self.working = working

    def concede(self, node: int) -> None:
        """A Resolution gave `node` to someone else: the person leaves it (and its OR rivals) until
        the tracker starts a new episode on it."""
        for leaf in [node] + self.tree.rivals.get(node, []):
            if leaf in self.working:
                self._conceded.add(leaf)

    def leaf_potentials(self, eligible: List[bool], peer_working: Dict[int, List[Peer]],
                        potential: List[float], best: List[str]) -> None:
        """Fill in each leaf's potential, its object's share of Chance (0 when it is not eligible or a
        live peer works on it), and its best leaf."""
        observations = self._observations
        total = sum(obs.chance for obs in observations.values() if not obs.done)
        names, objects = self.tree.names, self.tree.objects
        for i in self.tree.leaves:
            value = 0.0
            if eligible[i] and i not in peer_working:
                obs = observations.get(objects[i])
                if obs is not None and total > 0:
                    value = obs.chance / total
            potential[i] = value
            best[i] = names[i] if value > 0 else ""
