# The NCAP swimmer whose rhythm comes from a circuit instead of a clock: a half-centre oscillator.
name: swimmer_cpg
extends: swimmer.yaml
description: |
  The swimmer circuit (swimmer.yaml) with its head oscillators (a square wave read off the step counter)
  switched off and replaced by a central pattern generator: two leaky neurons, dorsal and ventral, that
  inhibit each other and tire. Each drives an adaptation neuron that integrates its output slowly and
  inhibits it back (a Matsuoka oscillator): the active side adapts, its inhibition of the other side
  weakens, the other side takes over, and so on. No input is periodic; the rhythm emerges from the
  dynamics, with a period set by the two time constants (about 60 control steps at the start values,
  tau 0.12 s and 0.72 s, as the square wave's) and learnable with them. A slightly stronger dorsal
  drive (rest 1 against 0.95) starts every episode on the dorsal side, as the square wave did.
  Own stretch is on: each B-neuron also senses its own joint's other-side stretch (a shorter lag).
reference: Matsuoka, Biol. Cybern. 52 (1985); Bhattasali, Zador & Engel, NeurIPS 2022

modules:
  head_oscillators: {default: off, doc: a square wave drives the head B-neurons (replaced here by the oscillator)}
  own_stretch: {default: on, doc: B-neurons also sense their own joint's stretch on the other side}

neurons:
  hco_d:   {role: hidden, activation: relu, tau: tau_hco, rest: 1.0, side: dorsal, label: h^d, doc: dorsal half-centre}
  hco_v:   {role: hidden, activation: relu, tau: tau_hco, rest: 0.95, side: ventral, label: h^v, doc: ventral half-centre}
  adapt_d: {role: hidden, activation: identity, tau: tau_adapt, side: dorsal, label: a^d, doc: the dorsal side's fatigue}
  adapt_v: {role: hidden, activation: identity, tau: tau_adapt, side: ventral, label: a^v, doc: the ventral side's fatigue}

groups:
  tau_hco:        {sign: positive, init: 0.12, doc: "half-centre time constant, s"}
  tau_adapt:      {sign: positive, init: 0.72, doc: "adaptation time constant, s"}
  hco_inhibition: {sign: inhibitory, init: -2, doc: each half-centre inhibits the other}
  hco_adaptation: {sign: inhibitory, init: -2.5, doc: a half-centre's fatigue inhibits it}
  bneuron_hco:    {sign: excitatory, init: 2, doc: half-centres onto the head B-neurons}

synapses:
  - {from: hco_d, to: hco_v, group: hco_inhibition}
  - {from: hco_v, to: hco_d, group: hco_inhibition}
  - {from: hco_d, to: adapt_d, weight: 1, note: fatigue integrates the half-centre's output}
  - {from: hco_v, to: adapt_v, weight: 1, note: fatigue integrates the half-centre's output}
  - {from: adapt_d, to: hco_d, group: hco_adaptation}
  - {from: adapt_v, to: hco_v, group: hco_adaptation}
  - {from: hco_d, to: b_d, map: head, group: bneuron_hco, note: the oscillator starts the wave}
  - {from: hco_v, to: b_v, map: head, group: bneuron_hco, note: the oscillator starts the wave}
