"""Settings files: dataclasses of defaults filled from YAML mappings; every mistake is a TreeError
naming the file and the key (e.g. `config/dry_run.yaml: arm/speed: expected a finite number`)."""

import math
from dataclasses import is_dataclass, replace
from typing import Any

from hrc_tree.tree import TreeError


def fill(default: Any, data: Any, source: str, path: str = "", positive: bool = False) -> Any:
    """`default` (a dataclass) with the values of mapping `data`, checked against the defaults' types:
    nested dataclasses, booleans, whole numbers >= 0, strings (non-empty unless the default is ''),
    [x, y, z] positions, and numbers (>= 0, or > 0 with `positive`; any sign where the default is negative)."""
    if not isinstance(data, dict):
        raise TreeError(source, path, "expected a mapping, got %s" % type(data).__name__)
    names = list(default.__dataclass_fields__)
    updates = {}
    for key, value in data.items():
        where = "%s/%s" % (path, key) if path else str(key)
        if key not in names:
            raise TreeError(source, where, "unknown key (expected one of %s)" % ", ".join(names))
        updates[key] = _value(getattr(default, key), value, source, where, positive)
    return replace(default, **updates)


def number(value: Any, source: str, path: str, positive: bool = False, signed: bool = False) -> float:
    """A finite number, >= 0 (> 0 with `positive`) unless `signed`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TreeError(source, path, "expected a finite number, got %r" % (value,))
    if not signed and (value < 0 or (positive and value == 0)):
        raise TreeError(source, path, "expected a number %s 0, got %r" % (">" if positive else ">=", value))
    return float(value)


def _value(current: Any, value: Any, source: str, where: str, positive: bool) -> Any:
    if is_dataclass(current):
        return fill(current, value, source, where, positive)
    if isinstance(current, bool):
        if not isinstance(value, bool):
            raise TreeError(source, where, "expected true or false, got %r" % (value,))
        return value
    if isinstance(current, int):
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise TreeError(source, where, "expected a whole number >= 0, got %r" % (value,))
        return value
    if isinstance(current, str):
        if not isinstance(value, str) or (not value and current):   # "" only where the default is ""
            raise TreeError(source, where, "expected a non-empty string, got %r" % (value,))
        return value
    if isinstance(current, tuple):
        if not isinstance(value, (list, tuple)) or len(value) != len(current):
            raise TreeError(source, where, "expected [x, y, z], got %r" % (value,))
        return tuple(number(v, source, where, signed=True) for v in value)
    return number(value, source, where, positive=positive, signed=current < 0)
