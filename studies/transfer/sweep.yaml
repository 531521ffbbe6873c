# Transfer: train at 6 links, then score each trained policy on bodies of 4 to 14 links in three
# viscosities (the stock swimmer's fluid has viscosity 0; density 3000 is kept). A shared circuit is
# recompiled for each body with its trained weights; an MLP reads a fixed-size body, so only its
# 6-link cells are scored (the others are marked not transferable).
#
#   ncap-sweep sweeps/transfer.yaml && ncap-report studies/transfer
name: transfer
description: >-
  Trained at 6 links; scored on 4 to 14 links in viscosities 0, 0.05 and 0.1.
base:
  circuit: connectomes/swimmer.yaml
  env: {links: 6}
  steps: 100000
  epoch_steps: 25000
  test_episodes: 5
cases:
  - {name: circuit-cmaes, algo: cmaes}
  - {name: circuit-ppo, algo: ppo}
  - {name: mlp-ppo, algo: ppo, model: mlp}
seeds: 3
evaluate:
  links: [4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
  viscosity: [0.0, 0.05, 0.1]
  episodes: 5
