"""Argument types and the file error of the bench scripts: a user's mistake is one line, never a traceback."""

import argparse
import math
import sys
from pathlib import Path
from typing import List, NoReturn


def positive_int(text: str) -> int:
    """An argparse type: a whole number >= 1 (a count)."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError("expected a whole number >= 1, got %r" % text)
    return value


def positive_float(text: str) -> float:
    """An argparse type: a finite number > 0 (a duration, a rate, a scale)."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError("expected a finite number > 0, got %r" % text)
    return value


def positive_floats(text: str) -> List[float]:
    """An argparse type: comma-separated numbers > 0, at least one ("15,30")."""
    values = [positive_float(x.strip()) for x in text.split(",") if x.strip()]
    if not values:
        raise argparse.ArgumentTypeError("expected comma-separated numbers > 0, got %r" % text)
    return values


def real_time_factor(text: str) -> str:
    """An argparse type: the simulator's real_time_factor, a number > 0 or "max" (kept as the text)."""
    if text != "max":
        try:
            positive_float(text)
        except argparse.ArgumentTypeError:
            raise argparse.ArgumentTypeError("expected a number > 0 or max, got %r" % text) from None
    return text


def fail(script: str, message: object) -> NoReturn:
    """Print `bench/<script>: error: <message>` on stderr and exit with status 2 (argparse's)."""
    print("bench/%s: error: %s" % (Path(script).name, message), file=sys.stderr)
    sys.exit(2)
