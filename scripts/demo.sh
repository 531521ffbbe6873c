#!/usr/bin/env bash
# Set up (scripts/setup.sh), then the main job: compile the swimmer circuit (summary + artifact),
# train it briefly with CMA-ES and evaluate it on held-out episodes (runs/demo/log.csv), and draw
# the compiled graph (out/swimmer.svg, rendered from the DOT export by graphviz), then play the
# trained policy on 3 episodes and write the first as a video (out/swimmer.mp4).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
.venv/bin/ncap-compile connectomes/swimmer.yaml --joints 5 -o out/swimmer.ncap
.venv/bin/ncap-compile connectomes/swimmer.yaml --joints 5 --format dot > out/swimmer.dot
dot -Tsvg out/swimmer.dot -o out/swimmer.svg
rm -rf runs/demo
.venv/bin/ncap-train --circuit connectomes/swimmer.yaml --algo cmaes --links 6 --steps 1e5 --epoch-steps 3.2e4 \
  --test-episodes 10 --seed 0 --out runs/demo
.venv/bin/ncap-play runs/demo --episodes 3 --video out/swimmer.mp4
echo "wrote out/swimmer.ncap, out/swimmer.svg, out/swimmer.mp4 and runs/demo (config.yaml, log.csv, checkpoints/, model.ncap)"
