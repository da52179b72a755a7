"""Collision negotiation: what the robot says, and how an answer is understood (paper §3.4)."""

import re
from typing import Optional

YES = "yes"
NO = "no"

# Words heard -> answer. "yes" gives the object to the robot, "no" to the human.
YES_WORDS = ("yes", "yeah", "yep", "sure", "go ahead")
NO_WORDS = ("no", "nope", "don't", "i will", "i'll do it")


def question(obj: str) -> str:
    """The robot's question on a collision over `obj`."""
    return "It appears that you are going to grab the %s. Should I grab the %s?" % (obj, obj)


def reply(answer: str, obj: str) -> str:
    """The robot's reply once the answer is known."""
    if answer == YES:
        return "Alright I will place the %s." % obj
    return "Okay, then please place the %s. Thank you." % obj


def yield_line(obj: str) -> str:
    """What the robot says when it got no usable answer and leaves the object to the person."""
    return "I did not understand. I will leave the %s to you." % obj


def classify(words: str) -> Optional[str]:
    """YES, NO or None (neither, or both) for the words heard."""
    text = " ".join(re.findall(r"[a-z']+", words.lower()))
    padded = " %s " % text
    said_yes = any(" %s " % w in padded for w in YES_WORDS)
    said_no = any(" %s " % w in padded for w in NO_WORDS)
    if said_yes == said_no:
        return None
    return YES if said_yes else NO
