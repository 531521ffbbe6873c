"""The API reference a user can work from: every public name documented in full, and every example runs.

A module the reference renders (`::: module` in docs/api/*.md) declares its public names in `__all__` (the site
renders those only). Each public function or class has an example (`>>>`, run here as a doctest); each callable
names every parameter under `Args:` and, returning something, says what under `Returns:` (or `Yields:`); each
dataclass names every field it declares under `Attributes:` (inherited ones are
its base's). Public methods of public classes name theirs too.
"""

import dataclasses
import doctest
import importlib
import inspect
import re
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parent.parent / "docs" / "api"
OPTIONAL = {"rl.envs.gym": "gymnasium"}  # modules of an extra: their examples run where it is installed
PACKAGES = {"ncap_graph", "rl"}  # rendered with `members: false`: their pages introduce, their modules document


def _documented() -> list[str]:
    """The modules the API reference renders."""
    names = {m for page in DOCS.glob("*.md") for m in re.findall(r"^::: ([\w.]+)", page.read_text(), re.M)}
    return sorted(names - PACKAGES)


def _import(name: str):
    if name.split(".")[0] == "rl":
        pytest.importorskip("dm_control")  # the rl extra
    if name in OPTIONAL:
        pytest.importorskip(OPTIONAL[name])
    return importlib.import_module(name)


def _section(doc: str, title: str) -> str | None:
    """The body of a Google-style section (`Title:` then indented lines), or None."""
    match = re.search(rf"^{title}:\n((?:[ \t]+.*\n|\n)*)", doc + "\n", re.M)
    return match.group(1) if match else None


def _names_in(section: str) -> set[str]:
    """The entries a section names: `name:` or `name (type):` at its first indentation."""
    return set(re.findall(r"^ {4}\**(\w+)(?: \(.*?\))?:", section, re.M))


def _parameters(function) -> list[str]:
    signature = inspect.signature(function)
    return [p.name for p in signature.parameters.values() if p.name not in ("self", "cls")
            and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def _returns_something(function) -> bool:
    annotation = inspect.signature(function).return_annotation
    return annotation not in (inspect.Signature.empty, None, "None")


def _callable_gaps(where: str, function, doc: str) -> list[str]:
    gaps = []
    parameters = _parameters(function)
    if parameters:
        section = _section(doc, "Args")
        missing = set(parameters) - _names_in(section or "")
        if missing:
            gaps.append(f"{where}: Args: does not name {sorted(missing)}")
    if _returns_something(function) and not (_section(doc, "Returns") or _section(doc, "Yields")):
        gaps.append(f"{where}: no Returns: section")
    return gaps


def _class_gaps(where: str, cls) -> list[str]:
    doc = inspect.getdoc(cls) or ""
    gaps = []
    if dataclasses.is_dataclass(cls):
        declared = set(vars(cls).get("__annotations__", {}))  # its own fields; a base dataclass documents the rest
        fields = {f.name for f in dataclasses.fields(cls) if not f.name.startswith("_") and f.name in declared}
        missing = fields - _names_in(_section(doc, "Attributes") or "")
        if missing:
            gaps.append(f"{where}: Attributes: does not name the fields {sorted(missing)}")
    elif "__init__" in vars(cls) and inspect.isfunction(vars(cls)["__init__"]):
        init_doc = doc + "\n" + (inspect.getdoc(vars(cls)["__init__"]) or "")
        gaps += _callable_gaps(where, vars(cls)["__init__"], init_doc)
    for name, member in vars(cls).items():
        function = member.__func__ if isinstance(member, (staticmethod, classmethod)) else member
        if name.startswith("_") or not inspect.isfunction(function):
            continue
        gaps += _callable_gaps(f"{where}.{name}", function, inspect.getdoc(function) or "")
    return gaps


def _public(module) -> list[tuple[str, object]]:
    """The classes and functions of `__all__` that the module defines (re-exports are documented at home)."""
    objects = [(name, getattr(module, name)) for name in module.__all__]
    return [(name, obj) for name, obj in objects if (inspect.isclass(obj) or inspect.isfunction(obj))
            and obj.__module__ == module.__name__]


def test_the_reference_renders_the_modules_public_names():
    config = (DOCS.parent.parent / "mkdocs.yml").read_text()
    assert re.search(r"^\s+filters: public\b", config, re.M)  # `__all__` decides what the site shows
    assert {"ncap_graph.compiler.pipeline", "ncap_graph.language.loader", "rl.trainer"} <= set(_documented())


@pytest.mark.parametrize("name", _documented())
def test_every_public_name_is_documented_in_full(name):
    module = _import(name)
    assert hasattr(module, "__all__"), f"{name} declares no __all__: which of its names are public?"
    gaps = []
    for attr, obj in _public(module):
        where = f"{name}.{attr}"
        doc = inspect.getdoc(obj) or ""
        if ">>>" not in doc:
            gaps.append(f"{where}: no example")
        gaps += _class_gaps(where, obj) if inspect.isclass(obj) else _callable_gaps(where, obj, doc)
    assert not gaps, "\n".join(gaps)


@pytest.mark.parametrize("name", _documented())
def test_examples_run(name):
    module = _import(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    tests = [t for t in finder.find(module, name) if t.examples]
    assert tests, f"{name} has no examples"
    for test in tests:
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples of {name} failed (see the output above)"
