"""The API reference's examples run: every `>>>` example in the documented modules' docstrings, as doctests."""

import doctest
import importlib
import re
from pathlib import Path

import pytest

DOCS = Path(__file__).resolve().parent.parent / "docs" / "api"
SRC = Path(__file__).resolve().parent.parent / "src"
OPTIONAL = {"rl.envs.gym": "gymnasium"}  # modules of an extra: their examples run where it is installed


def _documented() -> list[str]:
    """The modules the API reference renders (`::: module` in docs/api/*.md), those with examples only."""
    names = sorted({m for page in DOCS.glob("*.md") for m in re.findall(r"^::: ([\w.]+)", page.read_text(), re.M)})
    with_examples = []
    for name in names:
        path = SRC.joinpath(*name.split("."))
        path = path / "__init__.py" if path.is_dir() else path.with_suffix(".py")
        if ">>> " in path.read_text():
            with_examples.append(name)
    return with_examples


def test_the_reference_has_examples():
    assert {"ncap_graph.compiler.pipeline", "ncap_graph.language.loader"} <= set(_documented())


@pytest.mark.parametrize("name", _documented())
def test_examples_run(name):
    if name.split(".")[0] == "rl":
        pytest.importorskip("dm_control")  # the rl extra
    if name in OPTIONAL:
        pytest.importorskip(OPTIONAL[name])
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    tests = [t for t in finder.find(module, name) if t.examples]
    assert tests, f"{name} has no examples"
    for test in tests:
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} of {result.attempted} examples of {name} failed (see the output above)"
