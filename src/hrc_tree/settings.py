"""Settings files: dataclasses of defaults filled from YAML mappings, the one loader of every config
file; every mistake is a TreeError naming the file and the key (e.g. `config/dry_run.yaml: arm/speed:
expected a finite number`). A value is checked against its default's type, or by a field parser
where a key needs more (a range, a choice, null allowed): see `in_range`, `vector`, `choice`, ..."""

import math
import re
from dataclasses import is_dataclass, replace
from typing import Any, Callable, Mapping, Optional, Sequence

from hrc_tree.files import read_yaml
from hrc_tree.tree import TreeError

FieldParser = Callable[[Any, str, str], Any]     # (value, source, path) -> the value, or TreeError


def fill(default: Any, data: Any, source: str, path: str = "", positive: bool = False,
         parsers: Optional[Mapping[str, FieldParser]] = None) -> Any:
    """`default` (a dataclass) with the values of mapping `data`. A key of `parsers` is checked by its
    parser; the others against the defaults' types: nested dataclasses, booleans, whole numbers >= 0,
    strings (non-empty unless the default is ''), [x, y, z] positions, and numbers (>= 0, or > 0 with
    `positive`; any sign where the default is negative). A ValueError of the dataclass (its own
    checks across fields) becomes a TreeError naming `path`."""
    if not isinstance(data, dict):
        raise TreeError(source, path, "expected a mapping, got %s" % type(data).__name__)
    names = list(default.__dataclass_fields__)
    updates = {}
    for key, value in data.items():
        where = "%s/%s" % (path, key) if path else str(key)
        if key not in names:
            raise TreeError(source, where, "unknown key (expected one of %s)" % ", ".join(names))
        parser = (parsers or {}).get(key)
        updates[key] = parser(value, source, where) if parser else _value(getattr(default, key), value, source,
                                                                          where, positive)
    try:
        return replace(default, **updates)
    except ValueError as err:
        raise TreeError(source, path, str(err)) from None


def load_section(path: str, section: str, default: Any, parsers: Mapping[str, FieldParser],
                 sections: Sequence[str]) -> Any:
    """The dataclass `default` filled from the `section:` of the YAML file `path`, a file of the
    (each optional) `sections`; a missing or empty section leaves the defaults."""
    data = read_yaml(path)
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise TreeError(path, "", "expected a mapping with the sections %s" % ", ".join(sections))
    unknown = sorted(str(k) for k in data if k not in sections)
    if unknown:
        raise TreeError(path, "", "unknown section(s) %s (expected %s)" % (", ".join(unknown), ", ".join(sections)))
    body = data.get(section)
    if body is None:
        return default
    return fill(default, body, path, section, parsers=parsers)


def number(value: Any, source: str, path: str, positive: bool = False, signed: bool = False) -> float:
    """A finite number, >= 0 (> 0 with `positive`) unless `signed`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TreeError(source, path, "expected a finite number, got %r%s" % (value, _text_number_hint(value)))
    if not signed and (value < 0 or (positive and value == 0)):
        raise TreeError(source, path, "expected a number %s 0, got %r" % (">" if positive else ">=", value))
    return float(value)


def _text_number_hint(value: Any) -> str:
    """Why YAML read a number with an exponent as text ('' for anything else): YAML 1.1 reads an
    exponent only with a dot and a sign (1.0e+6, not 1e6 nor 1.0e6)."""
    if isinstance(value, str) and re.fullmatch(r"[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+", value.strip()):
        return " (read as text: YAML writes an exponent with a dot and a sign, as 1.0e+6)"
    return ""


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


# --------------------------------------------------------------------------- field parsers


def in_range(low: float = -math.inf, high: float = math.inf, integer: bool = False,
             low_open: bool = False) -> FieldParser:
    """A parser of one finite number in [low, high] (or (low, high] with low_open)."""
    def parse(value: Any, source: str, path: str) -> Any:
        kind = "a whole number" if integer else "a finite number"
        if (isinstance(value, bool) or not isinstance(value, (int, float))
                or (integer and not isinstance(value, int)) or not math.isfinite(value)):
            raise TreeError(source, path, "expected %s, got %r" % (kind, value))
        if value < low or value > high or (low_open and value == low):
            raise TreeError(source, path, "expected %s in %s%g, %g], got %r"
                            % (kind, "(" if low_open else "[", low, high, value))
        return int(value) if integer else float(value)
    return parse


def vector(size: int, item: FieldParser) -> FieldParser:
    """A parser of a list of `size` items, each parsed by `item`; gives a tuple."""
    def parse(value: Any, source: str, path: str) -> Any:
        if not isinstance(value, (list, tuple)) or len(value) != size:
            raise TreeError(source, path, "expected a list of %d numbers, got %r" % (size, value))
        return tuple(item(v, source, path) for v in value)
    return parse


def numbers(item: FieldParser) -> FieldParser:
    """A parser of a non-empty list of items, each parsed by `item`; gives a tuple."""
    def parse(value: Any, source: str, path: str) -> Any:
        if not isinstance(value, (list, tuple)) or not value:
            raise TreeError(source, path, "expected a list of one or more numbers, got %r" % (value,))
        return tuple(item(v, source, path) for v in value)
    return parse


def boolean() -> FieldParser:
    """A parser of true / false."""
    def parse(value: Any, source: str, path: str) -> Any:
        if not isinstance(value, bool):
            raise TreeError(source, path, "expected true or false, got %r" % (value,))
        return value
    return parse


def optional(inner: FieldParser) -> FieldParser:
    """`inner`, or null."""
    def parse(value: Any, source: str, path: str) -> Any:
        return None if value is None else inner(value, source, path)
    return parse


def choice(options: Sequence[str]) -> FieldParser:
    """One of the strings `options`."""
    def parse(value: Any, source: str, path: str) -> Any:
        if value not in options:
            raise TreeError(source, path, "expected one of %s, got %r" % (", ".join(options), value))
        return value
    return parse
