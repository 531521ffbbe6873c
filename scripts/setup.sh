#!/usr/bin/env bash
# Set up this checkout on a fresh Debian/Ubuntu machine: graphviz, headless-GL libraries and Java (jNeuroML),
# a virtualenv in .venv with the CPU build of torch, and the project with its test and documentation tools.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v dot >/dev/null || ! command -v java >/dev/null || ! ldconfig -p | grep -q libOSMesa.so \
  || ! ldconfig -p | grep -q libEGL.so; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    graphviz default-jre-headless libegl1 libgl1 libgl1-mesa-dri libglx-mesa0 libosmesa6 >/dev/null
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip 2>&1 | grep -v "^WARNING: Location" || true
# The CPU build first: an open-ended torch requirement would otherwise pull a multi-GB CUDA build.
.venv/bin/python -c "import torch" 2>/dev/null || .venv/bin/python -m pip install -q torch==2.13.0 2>&1 | grep -v "^WARNING: Location" || true
.venv/bin/python -m pip install -q -e '.[rl,test,gymnasium,tensorboard,ray,docs,neuroml]' 2>&1 | grep -v "^WARNING: Location" || true
# The C. elegans connectome datasets for ncap-import: cect's data files only (its loaders' plotting and NeuroML
# dependencies are not needed: ncap-import reads the JSON files without importing cect).
.venv/bin/python -m pip install -q --no-deps cect==0.3.5 2>&1 | grep -v "^WARNING: Location" || true
.venv/bin/python -c "import ncap_graph, torch; print('ready: torch', torch.__version__)"
