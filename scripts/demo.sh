#!/usr/bin/env bash
# Set up (scripts/setup.sh), then the main job: compile the swimmer circuit (summary + artifact),
# train it briefly with CMA-ES and evaluate it on held-out episodes (runs/demo/log.csv), draw the
# trained circuit (out/swimmer.svg), then play it on 3 episodes and write the first as a video
# (out/swimmer.mp4).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
.venv/bin/ncap-compile connectomes/swimmer.yaml --links 6 -o out/swimmer.ncap
rm -rf runs/demo
.venv/bin/ncap-train --circuit connectomes/swimmer.yaml --algo cmaes --links 6 --steps 1e5 --epoch-steps 3.2e4 \
  --test-episodes 10 --seed 0 --out runs/demo
.venv/bin/ncap-draw runs/demo -o out/swimmer.svg
.venv/bin/ncap-play runs/demo --episodes 3 --video out/swimmer.mp4
echo "wrote out/swimmer.ncap, out/swimmer.svg, out/swimmer.mp4 and runs/demo (config.yaml, log.csv, checkpoints/, model.ncap)"
