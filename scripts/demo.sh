#!/usr/bin/env bash
# Set up (scripts/setup.sh), then the main job: compile the swimmer circuit, print its summary,
# and write the artifact and the instanced graph (DOT) under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
.venv/bin/ncap-compile connectomes/swimmer.yaml --joints 5 --modules speed,turn -o out/swimmer.ncap
.venv/bin/ncap-compile connectomes/swimmer.yaml --joints 5 --modules speed,turn --format dot > out/swimmer.dot
echo "wrote out/swimmer.ncap and out/swimmer.dot"
