"""Settings dataclasses filled from YAML: types follow the defaults; errors name file and key."""

from dataclasses import dataclass, field
from typing import Optional, Tuple

import pytest

from hrc_tree import settings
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
    ({"inner": {"gain": "1.0e6"}}, "inner/gain: expected a finite number, got '1.0e6' (read as text: YAML writes "
                                   "an exponent with a dot and a sign, as 1.0e+6)"),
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


def test_field_parsers_check_what_the_default_cannot_say_and_name_the_key():
    @dataclass(frozen=True)
    class Rule:
        rate: float = 30.0
        mode: str = "fast"
        centre: Optional[Tuple[float, float, float]] = None

    parsers = {"rate": settings.in_range(1.0, 60.0), "mode": settings.choice(("fast", "slow")),
               "centre": settings.optional(settings.vector(3, settings.in_range()))}
    assert settings.fill(Rule(), {"rate": 15, "centre": [0, 1, 2]}, "x.yaml", "rule", parsers=parsers) == \
        Rule(15.0, "fast", (0.0, 1.0, 2.0))
    with pytest.raises(TreeError, match=r"x.yaml.*rule/rate.*in \[1, 60\], got 90"):
        settings.fill(Rule(), {"rate": 90}, "x.yaml", "rule", parsers=parsers)
    with pytest.raises(TreeError, match=r"rule/mode.*expected one of fast, slow"):
        settings.fill(Rule(), {"mode": "medium"}, "x.yaml", "rule", parsers=parsers)


def test_a_section_of_a_file_fills_its_dataclass_and_other_sections_are_refused(tmp_path):
    @dataclass(frozen=True)
    class Part:
        size: float = 1.0

    path = tmp_path / "c.yaml"
    path.write_text("a: {size: 2.5}\nb: {}\n")
    assert settings.load_section(str(path), "a", Part(), {}, ("a", "b")) == Part(2.5)
    assert settings.load_section(str(path), "b", Part(), {}, ("a", "b")) == Part()
    with pytest.raises(TreeError, match=r"unknown section\(s\) b \(expected a\)"):
        settings.load_section(str(path), "a", Part(), {}, ("a",))


@pytest.mark.parametrize("content,message", [
    (b"a: \xdd\x01", "not a text YAML file (byte 0xdd at offset 3 is not UTF-8)"),
    (b"a:" + b" [" * 2000 + b"]" * 2000, "nested too deeply to read"),
])
def test_a_yaml_file_that_is_not_text_or_too_deep_is_a_one_line_error_naming_it(tmp_path, content, message):
    from hrc_tree.files import read_yaml
    path = tmp_path / "f.yaml"
    path.write_bytes(content)
    with pytest.raises(TreeError) as err:
        read_yaml(str(path))
    assert str(err.value) == "%s: %s" % (path, message)
