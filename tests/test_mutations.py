"""Every field of every shipped circuit, broken the ways a new user breaks it, loads or gives a located error.

A field is any mapping value or list item at any depth; each is replaced by a value of the wrong type, nothing, an
empty list, a list, a mapping, a boolean and a negative number, text is misspelled (a reference then names nothing)
and a mapping's key is misspelled. Each mutant is written next to copies of the shipped circuits, so an `extends`
still finds its base, and loaded: it must load, or raise a CircuitError naming file and line. Anything else is a
crash in the validator, reported with the field's path and the mutation.

By default the first field of each kind (the first neuron's bias stands for every neuron's) takes every mutation,
a few hundred mutants a circuit; `-m slow` mutates every field, three times as many.
"""

from __future__ import annotations

import functools
import json
import re
import shutil
import warnings
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

from conftest import ROOT
from ncap_graph import CircuitError, load_circuit
from ncap_graph.cli import compile_main
from ncap_graph.plumbing import run_cli

CIRCUITS = sorted((ROOT / "connectomes").glob("*.yaml"))
# The whole connectome has the motor circuit's kinds of field, thirty times over, and takes a second to load.
LARGE = {c for c in CIRCUITS if c.stat().st_size > 200_000}
FieldPath = tuple[str | int, ...]


def _fields(data: Any, path: FieldPath = ()) -> Iterator[tuple[FieldPath, Any]]:
    """(path, value) of every mapping value and list item below `data`, depth first."""
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for key, value in items:
        yield (*path, key), value
        yield from _fields(value, (*path, key))


def _set(container: Any, key: str | int, value: Any) -> Any:
    out = dict(container) if isinstance(container, dict) else list(container)
    out[key] = value
    return out


def _rename(container: dict[str, Any], key: str) -> dict[str, Any]:
    return {(f"{k}x" if k == key else k): v for k, v in container.items()}


def _edited(data: Any, path: FieldPath, edit: Callable[[Any, Any], Any]) -> Any:
    """A copy of `data` whose container at the end of `path` is `edit(container, last key)`; only the containers on
    the way are copied, so thousands of mutants stay cheap."""
    if len(path) == 1:
        return edit(data, path[0])
    return _set(data, path[0], _edited(data[path[0]], path[1:], edit))


def _mutations(path: FieldPath, value: Any) -> Iterator[tuple[str, Callable[[Any, Any], Any]]]:
    """(name, edit of the field's container) for the field at `path`."""
    replacements = {
        "wrong type": 7 if isinstance(value, str) else "seven",
        "nothing": None,
        "empty list": [],
        "list": [value, "x"],
        "mapping": {"x": value},
        "boolean": True,
        "negative": -1,
    }
    if isinstance(value, str):
        replacements["misspelled"] = value + "x"
    for name, replacement in replacements.items():
        yield name, functools.partial(_set, value=replacement)
    if isinstance(path[-1], str):
        yield "misspelled key", _rename


def _kind(path: FieldPath) -> tuple[str | int, ...]:
    """What a field is, whichever entry holds it: its path without the entry's name or position (neurons.*.bias)."""
    return tuple("*" if isinstance(p, int) or k == 1 or path[k - 1] == "cells" else p  # any entry, position or cell
                 for k, p in enumerate(path))


def _mutants(data: Any, every: bool = True) -> Iterator[tuple[str, Any]]:
    """(what was mutated, mutated document) for every field and mutation, or for the first field of each kind."""
    seen = set()
    for path, value in _fields(data):
        where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in path).lstrip(".")
        for name, edit in _mutations(path, value):
            kind = (_kind(path), name)
            if every or kind not in seen:
                seen.add(kind)
                yield f"{where}: {name}", _edited(data, path, edit)


def _dump(document: Any) -> str:
    """JSON is YAML, and json.dumps writes it far faster than a YAML dumper; one item a line keeps a line per field."""
    return json.dumps(document, indent=1, ensure_ascii=False)


def _workdir(tmp_path: Path) -> Path:
    """A folder with copies of the shipped circuits, so a mutant's `extends: swimmer.yaml` resolves."""
    for circuit in CIRCUITS:
        shutil.copy(circuit, tmp_path / circuit.name)
    return tmp_path


def _crash(path: Path) -> str | None:
    """None when the file loads or fails with a located error; else what went wrong."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            load_circuit(path)
    except CircuitError as exc:
        if exc.location.file is None or exc.location.line is None or not exc.message:
            return f"unlocated error: {exc}"
    except Exception as exc:  # any other exception is the crash this test looks for
        return f"{type(exc).__name__}: {exc}"
    return None


@pytest.mark.parametrize("every", [False, pytest.param(True, marks=pytest.mark.slow)], ids=["each kind", "every field"])
@pytest.mark.parametrize("circuit", [pytest.param(c, marks=pytest.mark.slow) if c in LARGE else c for c in CIRCUITS],
                         ids=lambda p: p.stem)
def test_every_mutation_of_every_field_loads_or_is_located(circuit, every, tmp_path):
    data = yaml.safe_load(circuit.read_text())
    target = _workdir(tmp_path) / f"mutant_{circuit.name}"
    crashes, count = [], 0
    for what, mutant in _mutants(data, every):
        count += 1
        target.write_text(_dump(mutant))
        crash = _crash(target)
        if crash:
            crashes.append(f"{what}: {crash}")
    kinds = {_kind(path) for path, _ in _fields(data)}
    assert count >= 7 * len(kinds), count  # the walk reached every kind of field, each mutated at least 7 ways
    assert not crashes, f"{len(crashes)} of {count} mutants of {circuit.name} crash the loader:\n" + "\n".join(crashes[:30])


def _broken_files() -> Iterator[tuple[str, bytes]]:
    """(name, content): the three crashes first found, bytes that are not UTF-8, and a spread of mutants."""
    text = (ROOT / "connectomes" / "swimmer.yaml").read_text()
    yield "nul.yaml", text.replace("name: swimmer", "name: swim\x00mer").encode()
    yield "list_for_a_name.yaml", text.replace("{from: b_d, to: m_d,", "{from: [q, x], to: m_d,").encode()
    yield "no_fields.yaml", re.sub(r"(?m)^  b_d: .*$", "  b_d:", text).encode()
    yield "latin1.yaml", text.encode().replace(b"name: swimmer", b"name: swimm\xe9r")
    for circuit in sorted(set(CIRCUITS) - LARGE):
        for k, (_, mutant) in enumerate(_mutants(yaml.safe_load(circuit.read_text()))):
            if k % 401 == 0:
                yield f"mutant{k}_{circuit.name}", _dump(mutant).encode()


def test_the_cli_reports_the_loaders_error_in_one_line(capsys, tmp_path):
    folder = _workdir(tmp_path)
    for name, content in _broken_files():
        path = folder / name
        path.write_bytes(content)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                load_circuit(path)
            error = None
        except CircuitError as exc:
            error = exc
        assert error is not None or name.startswith("mutant"), name
        code = run_cli(compile_main, [str(path), "--links", "4", "--format", "json"])
        out, err = capsys.readouterr()
        assert "Traceback" not in err, err
        if error is not None:
            assert code == 2 and out == "" and err.endswith(f"error: {error}\n"), (name, err)
