"""notebooks/quickstart.ipynb runs top to bottom, headless, within its budget, and is stored without outputs."""

import time

import nbformat
from nbclient import NotebookClient

from conftest import ROOT

NOTEBOOK = ROOT / "notebooks" / "quickstart.ipynb"
BUDGET_S = 300


def test_the_notebook_is_stored_without_outputs():
    for cell in nbformat.read(NOTEBOOK, as_version=4).cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, f"strip the outputs of: {cell.source[:60]!r}"


def test_the_notebook_runs_with_its_figures_and_video_inline(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))  # the notebook works in a scratch folder under it
    notebook = nbformat.read(NOTEBOOK, as_version=4)
    start = time.monotonic()
    NotebookClient(notebook, timeout=BUDGET_S, kernel_name="python3",
                   resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    assert time.monotonic() - start < BUDGET_S
    shown = [kind for cell in notebook.cells if cell.cell_type == "code" for output in cell.outputs
             for kind in output.get("data", {})]
    assert shown.count("image/png") >= 3  # the circuit, the learning curve, the sweep's scores
    assert "text/html" in shown  # the video
