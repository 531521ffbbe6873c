"""notebooks/quickstart.ipynb runs top to bottom, headless, within its budget, and is stored without outputs;
its first cell stops with a clear message outside a checkout; the site's quickstart page is the executed notebook.

The notebook is executed once (the `executed` fixture) and the site is built from that copy, so CI runs it once.
"""

import os
import subprocess
import sys
import time

import nbformat
import pytest
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

from conftest import ROOT

NOTEBOOK = ROOT / "notebooks" / "quickstart.ipynb"
BUDGET_S = 300


def execute(notebook, folder, cells=None):
    """Run `notebook` (or its first `cells` cells) in a kernel started in `folder`, as Jupyter would run it there."""
    if cells is not None:
        notebook.cells = notebook.cells[:cells]
    NotebookClient(notebook, timeout=BUDGET_S, kernel_name="python3",
                   resources={"metadata": {"path": str(folder)}}).execute()
    return notebook


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """The notebook executed from notebooks/ (its scratch folders under a temporary TMPDIR): notebook, seconds, file."""
    scratch = tmp_path_factory.mktemp("notebook")
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("TMPDIR", str(scratch))  # the notebook works in a scratch folder under it
        patch.delenv("NCAP_GRAPH_CHECKOUT", raising=False)
        start = time.monotonic()
        notebook = execute(nbformat.read(NOTEBOOK, as_version=4), NOTEBOOK.parent)
        seconds = time.monotonic() - start
    path = scratch / "quickstart.ipynb"
    nbformat.write(notebook, path)
    return notebook, seconds, path


def test_the_notebook_is_stored_without_outputs():
    for cell in nbformat.read(NOTEBOOK, as_version=4).cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, f"strip the outputs of: {cell.source[:60]!r}"


def test_the_notebook_runs_with_its_figures_and_video_inline(executed):
    notebook, seconds, _ = executed
    assert seconds < BUDGET_S
    shown = [kind for cell in notebook.cells if cell.cell_type == "code" for output in cell.outputs
             for kind in output.get("data", {})]
    assert shown.count("image/png") >= 3  # the circuit, the learning curve, the sweep's scores
    assert "text/html" in shown  # the video
    assert not [o for c in notebook.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]


def test_outside_a_checkout_the_first_cell_says_what_it_needs(tmp_path, monkeypatch):
    monkeypatch.delenv("NCAP_GRAPH_CHECKOUT", raising=False)
    with pytest.raises(CellExecutionError) as error:
        execute(nbformat.read(NOTEBOOK, as_version=4), tmp_path, cells=2)  # the title, the setup cell
    assert "No checkout of the ncap-graph repository found from" in str(error.value)
    assert "NCAP_GRAPH_CHECKOUT" in str(error.value)


def test_the_first_cell_finds_a_checkout_named_by_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("NCAP_GRAPH_CHECKOUT", str(ROOT))
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    notebook = execute(nbformat.read(NOTEBOOK, as_version=4), tmp_path, cells=2)
    printed = "".join(output.get("text", "") for output in notebook.cells[1].outputs)
    assert f"circuit: {ROOT / 'connectomes' / 'swimmer.yaml'} | working in {tmp_path}" in printed


def test_the_first_cell_installs_missing_system_packages_with_apt(tmp_path, monkeypatch):
    """Without graphviz's `dot` on the PATH, the setup cell runs apt-get update and install (a stand-in here)."""
    if os.geteuid() != 0:
        pytest.skip("the cell runs apt-get itself only as root (else through sudo)")
    bin_dir, log = tmp_path / "bin", tmp_path / "apt.log"
    bin_dir.mkdir()
    (bin_dir / "apt-get").write_text(f'#!/bin/sh\necho "$@" >> {log}\n')
    (bin_dir / "apt-get").chmod(0o755)
    monkeypatch.setenv("PATH", str(bin_dir))  # no dot; libEGL is found through ldconfig's own path
    monkeypatch.setenv("NCAP_GRAPH_CHECKOUT", str(ROOT))
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    execute(nbformat.read(NOTEBOOK, as_version=4), tmp_path, cells=2)
    assert log.read_text().splitlines() == ["update -qq", "install -y -qq --no-install-recommends graphviz"]


def test_the_site_shows_the_executed_notebook(executed, tmp_path):
    site = tmp_path / "site"
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(site)], cwd=ROOT,
                          capture_output=True, text=True,
                          env={**os.environ, "NO_MKDOCS_2_WARNING": "1", "NCAP_EXECUTED_NOTEBOOK": str(executed[2])})
    assert done.returncode == 0, done.stderr[-5000:]
    page = (site / "quickstart" / "index.html").read_text(encoding="utf-8")
    assert page.count("data:image/png;base64,") >= 3 and "<video" in page
    assert "A small ablation sweep" in page and "No checkout of the ncap-graph repository" in page  # every cell, as run
