"""The shared reader: each getter's error names file:line: key, what was expected and what was written."""

import math
from dataclasses import dataclass, field

import pytest

from ncap_graph.language.errors import CircuitError
from ncap_graph.language.source import load_located
from ncap_graph.reader import EXPECTED, MUST_BE, TAKES, Reader
from ncap_graph.values import describe, got, out_of_range
from rl.errors import ConfigError

TEXT = """\
entry:
  count: 0
  ratio: 1.5
  flag: maybe
  mode: fats
  name: 3
  items: [1, x]
  nested: [1, 2]
  label: [a]
  nan: .nan
"""


@pytest.fixture
def entry():
    return load_located(TEXT, "f.yaml")["entry"]


@pytest.mark.parametrize(("get", "message"), [
    (lambda r, e: r.integer(e, "count", "entry", at_least=1), r"^f.yaml:2: entry.count: expected >= 1, got a number 0$"),
    (lambda r, e: r.integer(e, "ratio", "entry"), r"^f.yaml:3: entry.ratio: expected an integer, got a number 1.5$"),
    (lambda r, e: r.number(e, "ratio", "entry", at_most=1, expected="a fraction"),
     r"^f.yaml:3: entry.ratio: expected a fraction, got a number 1.5$"),
    (lambda r, e: r.number(e, "nan", "entry", finite=True),
     r"^f.yaml:10: entry.nan: expected a finite number, got a number nan$"),
    (lambda r, e: r.number(e, "nan", "entry", above=0), r"^f.yaml:10: entry.nan: expected > 0, got a number nan$"),
    (lambda r, e: r.number(e, "nan", "entry", above=0, finite=True, expected="a positive number"),
     r"^f.yaml:10: entry.nan: expected a finite number, got a number nan$"),
    (lambda r, e: r.boolean(e, "flag", "entry"), r"^f.yaml:4: entry.flag: expected true or false, got text 'maybe'$"),
    (lambda r, e: r.choice(e, "mode", "entry", ("fast", "slow")),
     r"^f.yaml:5: entry.mode: 'fats' is not valid here \(did you mean 'fast'\?\)$"),
    (lambda r, e: r.choice(e, "mode", "entry", ("fast", "slow"), "mode"),
     r"^f.yaml:5: entry.mode: unknown mode 'fats' \(did you mean 'fast'\?\)$"),
    (lambda r, e: r.choice(e, "name", "entry", ("fast", "slow")),
     r"^f.yaml:6: entry.name: expected one of fast, slow, got a number 3$"),
    (lambda r, e: r.value(e, "items", "entry", lambda v: all(isinstance(i, int) for i in v), "a list of integers"),
     r"^f.yaml:7: entry.items: expected a list of integers, got a list \[1, 'x'\]$"),
    (lambda r, e: r.mapping(e, "nested", "entry"), r"^f.yaml:8: entry.nested: expected a mapping, got a list \[1, 2\]$"),
    (lambda r, e: r.text(e, "label", "entry"), r"^f.yaml:9: entry.label: expected text, got a list \['a'\]$"),
    (lambda r, e: r.ref(e, "mode", "entry", ("fast",), "speed"), r"^f.yaml:5: entry.mode: unknown speed 'fats'"),
    (lambda r, e: r.unknown(e, "entry", ("count", "ratio")), r"^f.yaml:4: entry.flag: unknown field 'flag'"),
    (lambda r, e: r.fields(e, "entry", tuple(e), required=("missing",)),
     r"^f.yaml:2: entry: missing required field 'missing'$"),
    (lambda r, e: r.typed(e, "items", "entry", list[int]),
     r"^f.yaml:7: entry.items: expected a list of integers, got a list \[1, 'x'\]$"),
])
def test_each_getter_names_file_line_key_and_what_was_expected(entry, get, message):
    with pytest.raises(CircuitError, match=message):
        get(Reader("f.yaml", CircuitError), entry)


def test_the_error_type_and_the_wording_are_the_packages():
    data = load_located("seeds: -1\nsteps: 0\nitems: [3]\n", "s.yaml")
    with pytest.raises(ConfigError, match=r"^s.yaml:1: seeds: seeds takes a count, got -1$"):
        Reader("s.yaml", ConfigError, TAKES).integer(data, "seeds", "", at_least=0, expected="a count")
    with pytest.raises(ConfigError, match=r"^s.yaml:2: steps: steps must be >= 1, got 0$"):
        Reader("s.yaml", ConfigError, MUST_BE).integer(data, "steps", "", at_least=1)
    with pytest.raises(ConfigError, match=r"^s.yaml:3: items\[0\]: items\[0\] must be a mapping, got 3$"):
        Reader("s.yaml", ConfigError, MUST_BE).mapping(data["items"], 0, "items")
    assert Reader(None, CircuitError).wording == EXPECTED


def test_plain_data_is_located_by_its_key_and_defaults_fill_what_is_absent():
    reader = Reader(None, ConfigError, MUST_BE)
    with pytest.raises(ConfigError, match=r"^env.links: links must be an integer >= 3, got 2 \(three bodies\)$"):
        reader.integer({"links": 2}, "links", "env", at_least=3, expected="an integer >= 3", hint="three bodies")
    assert reader.number({}, "scale", "", default=1.0) == 1.0 and reader.number({"scale": 2}, "scale", "") == 2.0
    assert isinstance(reader.number({"scale": 2}, "scale", ""), float)
    assert reader.choice({}, "mode", "", ("a",), default=None) is None
    assert reader.boolean({}, "on", "", default=False) is False


def test_dataclass_settings_are_checked_by_annotation_and_bounds():
    @dataclass
    class Settings:
        rate: float = 0.1
        sizes: list[int] = field(default_factory=lambda: [4])
        cap: int | None = None

    reader = Reader(None, ConfigError, MUST_BE)
    reader.settings(Settings(), above={"rate": 0}, at_least={"sizes": 1, "cap": 1})
    with pytest.raises(ConfigError, match=r"^rate: rate must be > 0, got 0$"):
        reader.settings(Settings(rate=0), above={"rate": 0})
    with pytest.raises(ConfigError, match=r"^sizes: sizes must be >= 1, got \[4, 0\]$"):
        reader.settings(Settings(sizes=[4, 0]), at_least={"sizes": 1})
    with pytest.raises(ConfigError, match=r"^cap: cap must be an integer or null, got 'x'$"):
        reader.settings(Settings(cap="x"))


def test_the_helpers_describe_values_types_and_broken_bounds():
    assert got(None) == "nothing" and got([1]) == "a list [1]" and got(True) == "a boolean True"
    assert describe(dict[str, int] | None) == "a mapping (string: integer) or null"
    assert out_of_range(math.nan, above=0) == "> 0" and out_of_range(2, at_least=1, at_most=3) is None
