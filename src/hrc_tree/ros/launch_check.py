"""`launch_check` node: a launch's arguments checked once, and the launch ended on a node's FATAL.

The package's launch files start it first, `required`, with their arguments and what each must be
(~args: {name: [value, rule]}). Rules: `one of A B C`, `int`, `number` (any finite), `number > 0`, `number >= 0`,
`number > 0 or max`, `bool`, `file`, `tree` (a task file of either format), `scenario` (a human
script for the ~args' tree). A bad argument is one line naming it (`launch argument seed:=abc: an
integer, not 'abc'`); the node then exits with status 2, which ends the launch. The other nodes of
the launch wait for the verdict (/hrc/launch_check: pending, ok or failed; plumbing.run_node) and
stay silent when it failed, so the mistake is reported once.

While the launch runs it ends it when any node reports a FATAL (a user's mistake, on /hrc/fatal:
plumbing.run_node), so that a node roslaunch would respawn does not fail again and again. Wall-clock
polling off any control loop (~poll, 0.5 s).
"""

import os
import sys
import time
from typing import Any, Dict, List, Optional, Tuple

import rospy

from hrc_tree import simulated
from hrc_tree.ros import names, plumbing
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError


def check(name: str, value: str, rule: str, args: Dict[str, str]) -> str:
    """Why launch argument `name`:=`value` breaks `rule` ('' when it holds)."""
    rule = rule.strip()
    if rule.startswith("one of "):
        choices = rule[len("one of "):].split()
        return "" if value in choices else "one of %s, not %r" % (", ".join(choices), value)
    if rule == "int":
        try:
            int(value)
            return ""
        except ValueError:
            return "an integer, not %r" % value
    if rule.startswith("number"):
        if rule.endswith(" or max") and value == "max":
            return ""
        try:
            number = float(value)
        except ValueError:
            number = float("nan")
        floor = rule.split()[1:3]
        finite = number == number and abs(number) != float("inf")
        ok = finite and (not floor or (number > 0 if floor == [">", "0"] else number >= 0))
        return "" if ok else "a number%s%s, not %r" % ("".join(" " + part for part in floor),
                                                       " or max" if rule.endswith(" or max") else "", value)
    if rule == "bool":
        return "" if value.lower() in ("true", "false", "1", "0") else "true or false, not %r" % value
    if rule in ("file", "tree", "scenario"):
        if not os.path.isfile(value):
            return "no such file: %r" % value
        try:
            if rule == "tree":
                load_tree(value, args.get("agent", "robot"))
            elif rule == "scenario":
                simulated.load_script(value, load_tree(args["tree"]))
        except (TreeError, ValueError, KeyError) as err:
            return str(err)
        return ""
    raise ValueError("unknown rule %r for argument %s" % (rule, name))


def problems(pairs: Dict[str, List[str]]) -> List[Tuple[str, str, str]]:
    """(name, value, why) for each bad argument, in name order; the tree before the scenario."""
    args = {name: str(pair[0]) for name, pair in pairs.items()}
    bad: List[Tuple[str, str, str]] = []
    order = sorted(pairs, key=lambda n: (str(pairs[n][1]) == "scenario", n))
    for name in order:
        value, rule = str(pairs[name][0]), str(pairs[name][1])
        if rule == "scenario" and any(b[0] == "tree" for b in bad):
            continue
        why = check(name, value, rule, args)
        if why:
            bad.append((name, value, why))
    return bad


def _pairs() -> Dict[str, List[str]]:
    pairs = rospy.get_param("~args", {})
    if not isinstance(pairs, dict) or not all(isinstance(p, list) and len(p) == 2 for p in pairs.values()):
        raise ValueError("parameter ~args must map each argument to [value, rule], got %r" % (pairs,))
    return pairs


def main(argv: Optional[List[str]] = None) -> int:
    """rosrun hrc_tree launch_check (from a launch file: see the module docstring)."""
    rospy.init_node("launch_check", argv=argv)
    try:
        period = plumbing.number_param("~poll", 0.5)
        bad = problems(_pairs())
    except ValueError as err:
        rospy.logfatal("launch_check: %s", err)
        rospy.set_param(names.LAUNCH_CHECK, "failed")
        return 2
    if rospy.has_param(names.FATAL):
        rospy.delete_param(names.FATAL)
    if bad:
        name, value, why = bad[0]
        more = " (and %s)" % ", ".join(b[0] for b in bad[1:]) if len(bad) > 1 else ""
        rospy.logfatal("launch argument %s:=%s: %s%s", name, value, why, more)
        rospy.set_param(names.LAUNCH_CHECK, "failed")
        return 2
    rospy.set_param(names.LAUNCH_CHECK, "ok")
    while not rospy.is_shutdown():
        time.sleep(period)                       # a supervisor's pace, not control logic
        try:
            fatal: Any = rospy.get_param(names.FATAL, "")
        except (ConnectionError, OSError):
            return 0                             # the master went away: the launch is ending
        if fatal:
            rospy.loginfo("launch_check: ending the launch: %s", fatal)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
