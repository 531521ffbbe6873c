#!/usr/bin/env bash
# Set up (scripts/setup.sh), then lint and run the fast test suite (slow tests: add -m slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/ruff check .
.venv/bin/python -m pytest -q "$@"
