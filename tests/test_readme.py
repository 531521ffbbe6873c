"""The README's Python example runs as printed."""

import os

from conftest import ROOT


def test_readme_python_example_runs(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text()
    start = text.index("```python\n") + len("```python\n")
    code = text[start : text.index("```", start)]
    monkeypatch.chdir(ROOT)
    code = code.replace('"swimmer5.ncap"', repr(os.fspath(tmp_path / "swimmer5.ncap")))
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["torques"].shape == (32, 5)
    assert namespace["again"].module.parameter_names == namespace["swimmer"].parameter_names
