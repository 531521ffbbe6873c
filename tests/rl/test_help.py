"""Every command's --help describes it in whole sentences: no description cut off mid-sentence."""

import importlib
import re
from pathlib import Path

import pytest
import tomllib

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]


def _main(entry: str):
    """The CLI body behind a console script: `ncap_x` in a module whose body is `x_main` (or `main`)."""
    module = importlib.import_module(entry.split(":")[0])
    bodies = [getattr(module, name) for name in dir(module) if name.endswith("_main") and callable(getattr(module, name))]
    return bodies[0] if len(bodies) == 1 else getattr(module, entry.split(":")[1].removeprefix("ncap_") + "_main")


@pytest.mark.parametrize("command", sorted(SCRIPTS))
def test_the_help_description_is_whole_sentences(command, capsys, monkeypatch):
    monkeypatch.setenv("COLUMNS", "100")
    with pytest.raises(SystemExit) as exit_:
        _main(SCRIPTS[command])(["--help"])
    assert exit_.value.code == 0
    text = capsys.readouterr().out
    description = re.split(r"\n\n", text)[1]  # after the usage lines
    assert not description.startswith(("positional arguments", "options")), f"{command} has no description"
    assert description.rstrip()[-1] in ".)", f"{command}'s description stops mid-sentence: {description!r}"
