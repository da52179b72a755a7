"""Settings dataclasses filled from YAML: types follow the defaults; errors name file and key."""

from dataclasses import dataclass, field
from typing import Tuple

import pytest

from hrc_tree.settings import fill
from hrc_tree.tree import TreeError


@dataclass(frozen=True)
class Inner:
    gain: float = 1.0
    offset: float = -2.0          # a negative default: any sign allowed


@dataclass(frozen=True)
class Outer:
    home: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    on: bool = True
    count: int = 1
    name: str = "x"
    inner: Inner = field(default_factory=Inner)


def test_values_replace_the_defaults_keeping_the_rest():
    out = fill(Outer(), {"home": [1, -2, 3], "on": False, "inner": {"offset": 5}}, "f.yaml")
    assert out == Outer(home=(1.0, -2.0, 3.0), on=False, inner=Inner(offset=5.0))


@pytest.mark.parametrize("data,message", [
    ({"home": [1, 2]}, "f.yaml: home: expected [x, y, z]"),
    ({"on": 1}, "f.yaml: on: expected true or false"),
    ({"count": -1}, "f.yaml: count: expected a whole number >= 0"),
    ({"name": ""}, "f.yaml: name: expected a non-empty string"),
    ({"inner": {"gain": -1}}, "f.yaml: inner/gain: expected a number >= 0"),
    ({"inner": {"gain": float("nan")}}, "f.yaml: inner/gain: expected a finite number"),
    ({"inner": {"gian": 1}}, "f.yaml: inner/gian: unknown key (expected one of gain, offset)"),
    ([1], "f.yaml: expected a mapping, got list"),
])
def test_each_mistake_names_the_file_and_the_key(data, message):
    with pytest.raises(TreeError) as err:
        fill(Outer(), data, "f.yaml")
    assert message in str(err.value)


def test_positive_forbids_zero():
    with pytest.raises(TreeError, match="inner/gain: expected a number > 0"):
        fill(Outer(), {"inner": {"gain": 0}}, "f.yaml", positive=True)
