"""mkdocs hook: notebooks/quickstart.ipynb as the site's page `quickstart/`, rendered by the mkdocs-jupyter plugin.

The notebook lives outside docs/ (it is run from the checkout), so this adds it to the site's files before the
plugin sees them. The stored notebook has no outputs; with `NCAP_EXECUTED_NOTEBOOK` set to the path of an
executed copy (a file of the same name), the page shows that copy, figures and video included. tests/test_notebook.py executes the
notebook once and builds the site from the copy it executed (docs/contributing.md, "The notebook").
"""

from __future__ import annotations

import os
from pathlib import Path

from mkdocs.plugins import event_priority
from mkdocs.structure.files import File, Files

NOTEBOOK = Path(__file__).resolve().parents[1] / "notebooks" / "quickstart.ipynb"


@event_priority(100)  # before mkdocs-jupyter's on_files, which turns .ipynb files into pages
def on_files(files: Files, config) -> Files:
    source = Path(os.environ.get("NCAP_EXECUTED_NOTEBOOK") or NOTEBOOK).resolve()
    if not source.is_file() or source.name != NOTEBOOK.name:
        raise FileNotFoundError(f"NCAP_EXECUTED_NOTEBOOK: {source} is not a file named {NOTEBOOK.name}")
    files.append(File(NOTEBOOK.name, src_dir=str(source.parent), dest_dir=config.site_dir,
                      use_directory_urls=config.use_directory_urls))
    return files
