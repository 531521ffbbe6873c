#!/usr/bin/env bash
# Regenerate every figure in docs/ (the README's picture among them) from real runs, with the commands the
# docs give for them. Runs go to runs/ and out/; the two studies to studies/ (their reports too).
#   bash scripts/figures.sh                  # everything: about 60 minutes on 2 cores (the ablation study ~20, the fast swimmer's 6 runs ~17)
#   bash scripts/figures.sh drawings video   # only some parts: drawings video activity cpg gallery fast transfer curves d4pg navigate whole studies tutorials
# Not run by CI. Rendering is headless (MUJOCO_GL=egl).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH" MUJOCO_GL=egl
mkdir -p out

frame() {  # frame N of a video, as a PNG
  python -c "import sys, imageio.v3 as iio; iio.imwrite(sys.argv[3], iio.imread(sys.argv[1], index=int(sys.argv[2])))" "$@"
}

train_once() {  # ncap-train ARGS... --out RUN, unless RUN is already trained
  local run="${*: -1}"
  [ -f "$run/log.csv" ] || { rm -rf "$run"; ncap-train "$@"; }
}

drawings() {  # docs/drawing.md, docs/compiling.md; the trained circuit is the demo's run
  train_once --circuit connectomes/swimmer.yaml --algo cmaes --links 6 --steps 1e5 --epoch-steps 3.2e4 \
    --test-episodes 10 --seed 0 --out runs/demo
  ncap-compile connectomes/swimmer.yaml --links 4 --format dot | dot -Tpng -Gdpi=60 -o docs/swimmer-graph.png
  ncap-draw runs/demo -o docs/swimmer-circuit.png
  ncap-draw connectomes/swimmer.yaml --links 6 --mlp -o docs/swimmer-mlp.png
  ncap-draw connectomes/swimmer.yaml --links 6 --embedded -o docs/swimmer-embedded.png
  ncap-draw connectomes/swimmer.yaml --links 6 --backend matplotlib -o docs/swimmer-circuit-matplotlib.png
}

video() {  # docs/training.md: a frame of the demo's video
  drawings
  ncap-play runs/demo --episodes 3 --video out/swimmer.mp4
  frame out/swimmer.mp4 300 docs/swimmer-frame.png
}

activity() {  # docs/training.md: the overlay and the kymograph
  train_once --circuit connectomes/swimmer.yaml --algo cmaes --links 6 --steps 100000 --seed 0 --out runs/cmaes
  ncap-play runs/cmaes --record out/activity.npz --overlay --video out/swim.mp4
  frame out/swim.mp4 300 docs/play-overlay.png
  ncap-plot-activity out/activity.npz -o docs/activity.png --steps 0:200
}

cpg() {  # docs/language.md, docs/results.md: the half-centre oscillator swimmer, its drawing and its rhythm
  train_once --circuit connectomes/swimmer_cpg.yaml --algo cmaes --links 6 --steps 4e5 --epoch-steps 4e4 \
    --test-episodes 10 --seed 0 --out runs/cpg
  ncap-draw runs/cpg -o docs/swimmer-cpg.png
  ncap-play runs/cpg --record out/cpg.npz
  ncap-plot-activity out/cpg.npz -o docs/cpg-activity.png --steps 0:300
}

gallery() {  # docs/gallery.md: a 10-s clip of each circuit beside its drawing (the whole worm's clip: the whole part's)
  drawings
  cpg
  train_once --circuit connectomes/celegans_motor.yaml --steps 1.5e6 --seed 0 --out runs/motor
  ncap-play runs/demo --episodes 1 --video docs/gallery-swimmer.mp4 --overlay --time-limit 10
  ncap-play runs/cpg --episodes 1 --video docs/gallery-cpg.mp4 --overlay --time-limit 10
  ncap-play runs/motor --episodes 1 --video docs/gallery-motor.mp4 --overlay --time-limit 10
  ncap-draw connectomes/celegans_motor.yaml --level class -o docs/celegans-motor-classes.png
}

transfer() {  # docs/training.md, docs/results.md: one circuit and one MLP across bodies and media
  train_once --circuit connectomes/swimmer.yaml --algo cmaes --links 6 --steps 100000 --seed 0 --out runs/cmaes
  train_once --algo ppo --model mlp --links 6 --steps 1e5 --out runs/mlp
  ncap-eval runs/cmaes runs/mlp --links 4,6,8,10,12,14 --viscosity 0,0.05,0.1 --episodes 3 --out out
  cp out/transfer.png docs/transfer.png
}

curves() {  # docs/training.md: CMA-ES, ES and PPO, 3 seeds each
  local runs=()
  for algo in cmaes es ppo; do
    for seed in 0 1 2; do
      train_once --algo "$algo" --steps 1e5 --epoch-steps 2e4 --test-episodes 5 --seed "$seed" --out "runs/$algo-$seed"
      runs+=("runs/$algo-$seed")
    done
  done
  ncap-plot "${runs[@]}" -o docs/curves.png
}

fast() {  # README, docs/results.md: the fastest few-parameter swimmer against the swimmer, CMA-ES, 3 seeds each
  local runs=()
  for circuit in swimmer_fast swimmer; do
    for seed in 0 1 2; do
      train_once --circuit "connectomes/$circuit.yaml" --algo cmaes --links 6 --steps 4e6 --epoch-steps 4e5 \
        --test-episodes 10 --set population=16 --set common_episodes=true --seed "$seed" --out "runs/fast-$circuit-$seed"
      runs+=("runs/fast-$circuit-$seed")
    done
  done
  ncap-plot "${runs[@]}" --log-x --reference "985=the goal (PPO's 64x64 MLP: 985.8 at best)" -o docs/fast-curves.png
}

d4pg() {  # docs/results.md: D4PG on the circuit, 3 seeds
  cat > out/d4pg.yaml <<'EOF'
name: d4pg
description: D4PG on the circuit, 6-link swimmer, 3 seeds.
base: {circuit: connectomes/swimmer.yaml, algo: d4pg, steps: 30000, epoch_steps: 5000}
seeds: 3
EOF
  ncap-sweep out/d4pg.yaml --out out/d4pg
  ncap-plot out/d4pg/runs/* -o docs/d4pg-curves.png
}

navigate() {  # docs/navigation.md: the hand-set circuit's swim paths
  train_once --circuit connectomes/swimmer_navigate.yaml --env navigate --algo ppo --steps 3e5 --epoch-steps 1e5 \
    --test-episodes 20 --out runs/navigate-ppo
  ncap-plot-paths runs/navigate-ppo --checkpoint none -o docs/navigate-paths.png
}

whole() {  # docs/whole-worm.md, docs/lesions.md: the whole connectome's methods, its video and its lesion map
  local c=connectomes/celegans_cook2019.yaml
  train_once --circuit $c --steps 1.2e7 --epoch-steps 5e5 --seed 0 --out runs/whole
  train_once --circuit $c --algo es --steps 4e6 --epoch-steps 5e5 --seed 0 --out runs/whole-es
  train_once --circuit $c --algo ppo --steps 1e6 --epoch-steps 1e5 --saturated-slope 0.1 --set actor_epochs=10 \
    --set actor_lr=2.4e-3 --seed 0 --out runs/whole-ppo
  ncap-plot runs/whole runs/whole-es runs/whole-ppo --log-x --reference "847.7=untrained (10 episodes)" \
    --reference "922.2=NCAP (4 parameters)" \
    -o docs/whole-worm-curves.png
  ncap-play runs/whole --episodes 1 --video docs/whole-worm.mp4 --overlay --time-limit 10
  ncap-lesion runs/whole --neurons --episodes 5 --out runs/whole/lesions
  cp runs/whole/lesions/neurons.png docs/celegans-whole-neurons.png
  python scripts/lesion_phenotypes.py runs/whole/lesions/neurons.csv
}

studies() {  # docs/results.md: the ablation and transfer studies and their reports
  ncap-sweep sweeps/ablations.yaml && ncap-report studies/ablations
  ncap-sweep sweeps/transfer.yaml && ncap-report studies/transfer
  cp studies/ablations/scores.png docs/ablations.png
}

tutorials() {  # docs/tutorials/your-own-connectome.md: the page's edge list, imported and drawn by its commands
  python - docs/tutorials/your-own-connectome.md out/chain.csv <<'EOF'
import re, sys
page = open(sys.argv[1], encoding="utf-8").read()
open(sys.argv[2], "w").write(re.search(r"```csv\n# file: chain.csv\n(.*?)```", page, re.S).group(1))
EOF
  ncap-import out/chain.csv -o out/chain.yaml --class-rule '^(?P<class>(mn|i)[DV])(?P<index>\d+)$' \
    --dorsal-muscles 'dm*' --ventral-muscles 'vm*' --proprioception mnD:dorsal,mnV:ventral
  ncap-draw out/chain.yaml --links 5 --backend matplotlib -o docs/tutorials/chain.png
}

parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(video activity cpg gallery fast transfer curves d4pg navigate whole studies tutorials)
for part in "${parts[@]}"; do
  case "$part" in
    drawings|video|activity|cpg|gallery|fast|transfer|curves|d4pg|navigate|whole|studies|tutorials) "$part" ;;
    *) echo "unknown part '$part' (drawings video activity cpg gallery fast transfer curves d4pg navigate whole studies tutorials)" >&2; exit 2 ;;
  esac
done
echo "regenerated the figures of: ${parts[*]}"
