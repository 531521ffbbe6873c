# The seed's ablations (Bhattasali, Zador & Engel 2022): which of the circuit's priors matter for
# swimming? The circuit with {weight sharing on/off} × {sign constraints on/off} × {constant/uniform
# init}, trained with PPO and with ES, against a 64×64 MLP trained with PPO (ES searches a circuit's
# weights only, so the MLP case fixes algo: ppo). 17 groups × 3 seeds = 51 runs.
#
#   ncap-sweep sweeps/ablations.yaml            # -> studies/ablations/summary.csv
#   ncap-report studies/ablations               # -> studies/ablations/report.md, .html and the plots
#
# Budget: 1e5 environment steps per run (a 2-core machine: see the README). The paper trains far
# longer; raise `steps` (a new budget is a new set of runs: run directories are named by config).
name: ablations
description: >-
  Circuit priors ablated one by one (weight sharing, sign constraints, constant init) under PPO and ES,
  against a 64×64 MLP under PPO; 6-link swimmer.
base:
  circuit: connectomes/swimmer.yaml
  env: {links: 6}
  steps: 100000
  epoch_steps: 25000
  test_episodes: 5
grid:
  algo: [ppo, es]
cases:
  - name: circuit
    grid:
      compile.weight_sharing: [true, false]
      compile.sign_constraints: [true, false]
      compile.init: [constant, uniform]
  - name: mlp
    model: mlp
    algo: ppo
seeds: 3
summary:
  budgets: [35000, 70000]  # PPO tests at 28672, 57344, ...; ES (16 episodes a generation) at 32000, 64000, ...
  threshold: 850
