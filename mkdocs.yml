# The documentation site: pip install -e '.[docs]', then `mkdocs serve` (or `mkdocs build --strict`, as the tests do).
site_name: ncap-graph
site_description: A connectome graph compiler for C. elegans-style circuits, and the swimmer they control
docs_dir: docs
site_dir: site
# Where the site is served, for its 404 page and canonical links (the default is `mkdocs serve`'s address; set
# NCAP_SITE_URL to the published address, subpath included), and the code's repository, linked in every page's
# header once NCAP_REPO_URL names it: the project has no public address of its own yet.
site_url: !ENV [NCAP_SITE_URL, "http://127.0.0.1:8000/"]
repo_url: !ENV [NCAP_REPO_URL, null]
strict: true
validation:
  anchors: warn  # with strict: a link to a missing #section fails the build

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - toc.follow
    - navigation.footer  # previous / next links under every page

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Quickstart notebook: quickstart.ipynb
  - Tutorials:
      - Overview: tutorials/index.md
      - 1. Compile and draw: tutorials/compile-and-draw.md
      - 2. Train and watch: tutorials/train-and-watch.md
      - 3. Circuits with time: tutorials/circuits-with-time.md
      - 4. Your own connectome: tutorials/your-own-connectome.md
      - 5. A study: tutorials/a-study.md
  - User guide:
      - The circuit language: language.md
      - Connectomes from data: connectomes.md
      - The whole worm: whole-worm.md
      - Compiling: compiling.md
      - Drawing: drawing.md
      - Interchange (NeuroML, LEMS): interchange.md
      - Training: training.md
      - Studies: studies.md
      - Lesions: lesions.md
      - Navigation: navigation.md
      - Command reference: cli.md
      - Troubleshooting: troubleshooting.md
  - Results:
      - Results: results.md
      - Benchmarks: benchmarks.md
      - Gallery: gallery.md
  - Project:
      - Design: design.md
      - Contributing: contributing.md
      - Papers and data: references.md
  - API reference:
      - ncap_graph: api/ncap_graph.md
      - rl: api/rl.md

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

hooks:
  - scripts/mkdocs_hooks.py  # adds notebooks/quickstart.ipynb to the site (an executed copy where one is given)

plugins:
  - search
  - mkdocs-jupyter:  # renders the quickstart notebook as a page; executing it is tests/test_notebook.py's job
      include: ["quickstart.ipynb"]
      execute: false
      allow_errors: false
      cache: false
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google  # Args / Returns / Raises / Examples as sections (ruff checks the style)
            show_source: false
            show_root_heading: true
            members_order: source
            filters: public  # a module's `__all__` (tests/test_api_examples.py holds each to the full form)
            heading_level: 2
            show_signature_annotations: true  # the types the code declares
            separate_signature: true
            merge_init_into_class: true
            show_if_no_docstring: true  # dataclass fields and undocumented public names are listed too
