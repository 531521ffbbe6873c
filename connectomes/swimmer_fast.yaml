# The fastest swimmer circuit found so far with few parameters: leaky B-neurons and own stretch.
name: swimmer_fast
extends: swimmer.yaml
description: |
  The swimmer circuit (swimmer.yaml) with own stretch on (each B-neuron also senses its own joint's
  stretch on the other side: a shorter lag between joints) and leaky B-neurons: each integrates its
  input with a learnable time constant (20 ms at the start, shared by every B-neuron), which smooths
  the square wave the head oscillator and the stretch receptors feed it and lets a learner set how
  fast a B-neuron follows the bend in front of it. Six learnable parameters. Of the variants tried
  (leaky muscles, a half-centre oscillator in place of the clock, B-neurons driving the next joint's
  muscle), this one swam fastest under CMA-ES: 970.3 / 967.9 / 966.3 (3 seeds) ranking 16 candidates on
  common episodes (--set population=16 --set common_episodes=true, 4e6 steps); none reached 985, and most
  of what it misses goes in its first 1.5 s from rest (docs/results.md).
reference: Bhattasali, Zador & Engel, NeurIPS 2022

modules:
  own_stretch: {default: on, doc: B-neurons also sense their own joint's stretch on the other side}

neurons:
  b_d: {role: hidden, per: joint, activation: graded, tau: tau_b, side: dorsal, label: b^d, doc: "dorsal B-neuron, leaky"}
  b_v: {role: hidden, per: joint, activation: graded, tau: tau_b, side: ventral, label: b^v, doc: "ventral B-neuron, leaky"}

groups:
  tau_b: {sign: positive, init: 0.02, doc: "B-neuron time constant, s"}

synapses: []
