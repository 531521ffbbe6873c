# The fastest swimmer circuit found so far with few parameters: leaky B-neurons and own stretch.
name: swimmer_fast
extends: swimmer.yaml
description: |
  The swimmer circuit (swimmer.yaml) with own stretch on (each B-neuron also senses its own joint's
  stretch on the other side: a shorter lag between joints), leaky B-neurons (each integrates its input
  with a learnable time constant, 20 ms at the start, shared by every B-neuron, which smooths the square
  wave the head oscillator and the stretch receptors feed it and lets a learner set how fast a B-neuron
  follows the bend in front of it), a faster head oscillator (48 control steps a cycle, not 60) and 10
  integration substeps a control step (a muscle reads its B-neuron 3 ms late rather than 30).
  Six learnable parameters. Of the variants tried (leaky muscles, a half-centre oscillator in place of
  the clock, B-neurons driving the next joint's muscle, oscillator periods 36-60, 1-10 substeps), this
  one swam fastest under CMA-ES: 974.1 / 972.0 / 970.6 (3 seeds) ranking 16 candidates on common
  episodes (--set population=16 --set common_episodes=true, 4e6 steps); none reached 985. It loses
  points both in its first 1.5 s from rest and, once swimming, where its speed dips below the reward's
  (docs/results.md).
reference: Bhattasali, Zador & Engel, NeurIPS 2022

integration: {substeps: 10}  # one substep swims slower: 972.2 / 971.5 / 968.9 (docs/results.md)

constants:
  oscillator_period: 48  # the swimmer's 60 swims slower with these B-neurons (docs/results.md)

modules:
  own_stretch: {default: on, doc: B-neurons also sense their own joint's stretch on the other side}

neurons:
  b_d: {role: hidden, per: joint, activation: graded, tau: tau_b, side: dorsal, label: b^d, doc: "dorsal B-neuron, leaky"}
  b_v: {role: hidden, per: joint, activation: graded, tau: tau_b, side: ventral, label: b^v, doc: "ventral B-neuron, leaky"}

groups:
  tau_b: {sign: positive, init: 0.02, doc: "B-neuron time constant, s"}

synapses: []
