# NCAP swimmer circuit: one file for a body of any length (`i` runs over the joints, head first).
name: swimmer
description: |
  C. elegans-inspired motor circuit for the dm_control swimmer. Stretch receptors split each joint
  angle into dorsal and ventral halves; B-neurons sense the previous joint's same-side stretch, so a
  bend travels down the body; head oscillators start the wave; each joint has a dorsal and a ventral
  muscle with excitatory ipsilateral and inhibitory contralateral input; torque = dorsal - ventral.
reference: Bhattasali, Zador & Engel, Neural Circuit Architectural Priors for Embodied Control, NeurIPS 2022

constants:
  oscillator_period: 60   # control steps per head-oscillator cycle
  turn_joints: 1          # head joints whose B-neurons take turn commands

modules:
  proprioception:   {default: on, doc: B-neurons sense the previous joint's stretch}
  head_oscillators: {default: on, doc: a square wave drives the head B-neurons}
  speed_control:    {default: off, doc: a brake (1 - speed) inhibits every B-neuron}
  turn_control:     {default: off, doc: right / left commands excite the head B-neurons}
  coil_reflex:      {default: off, doc: a head curled to one side silences that side's turn command}
  own_stretch:      {default: off, doc: B-neurons also sense their own joint's stretch on the other side}

neurons:
  # inputs
  q:      {role: input, per: joint, source: joint_angle, label: q, doc: "joint angle / joint limit, in [-1, 1]"}
  osc_d:  {role: input, source: oscillator, period: oscillator_period, phase: dorsal, side: dorsal, module: head_oscillators, label: o^d}
  osc_v:  {role: input, source: oscillator, period: oscillator_period, phase: ventral, side: ventral, module: head_oscillators, label: o^v}
  speed:  {role: input, source: control, signal: speed, module: speed_control, label: s, doc: "0 stopped, 1 fastest"}
  right:  {role: input, source: control, signal: right, side: dorsal, module: turn_control, label: r}
  left:   {role: input, source: control, signal: left, side: ventral, module: turn_control, label: l}
  # controller units
  brake:  {role: hidden, activation: graded, bias: 1, module: speed_control, label: 1-s}
  turn_d: {role: hidden, activation: graded, side: dorsal, module: turn_control, label: t^d}
  turn_v: {role: hidden, activation: graded, side: ventral, module: turn_control, label: t^v}
  coil_d: {role: hidden, activation: graded, bias: -2, side: dorsal, module: coil_reflex, label: c^d, doc: "clamp(q_d[0] + q_d[1] + q_d[2] - 2): the first 3 joints curled dorsally"}
  coil_v: {role: hidden, activation: graded, bias: -2, side: ventral, module: coil_reflex, label: c^v, doc: "clamp(q_v[0] + q_v[1] + q_v[2] - 2): the first 3 joints curled ventrally"}
  # body, per joint
  q_d:    {role: hidden, per: joint, activation: graded, side: dorsal, module: proprioception, label: q^d, doc: dorsal stretch}
  q_v:    {role: hidden, per: joint, activation: graded, side: ventral, module: proprioception, label: q^v, doc: ventral stretch}
  b_d:    {role: hidden, per: joint, activation: graded, side: dorsal, label: b^d, doc: dorsal B-neuron}
  b_v:    {role: hidden, per: joint, activation: graded, side: ventral, label: b^v, doc: ventral B-neuron}
  m_d:    {role: hidden, per: joint, activation: graded, side: dorsal, label: m^d, doc: dorsal muscle}
  m_v:    {role: hidden, per: joint, activation: graded, side: ventral, label: m^v, doc: ventral muscle}
  torque: {role: output, per: joint, activation: identity, label: τ, doc: "joint torque in [-1, 1]"}

groups:
  bneuron_prop:  {sign: excitatory, doc: previous joint's stretch onto B-neurons}
  bneuron_own:   {sign: excitatory, doc: own joint's other-side stretch onto B-neurons}
  bneuron_osc:   {sign: excitatory, doc: head oscillators onto the first B-neurons}
  bneuron_speed: {sign: inhibitory, doc: brake onto every B-neuron}
  bneuron_turn:  {sign: excitatory, doc: turn commands onto the head B-neurons}
  muscle_ipsi:   {sign: excitatory, doc: B-neuron onto the muscle on its own side}
  muscle_contra: {sign: inhibitory, doc: B-neuron onto the muscle on the other side}

synapses:
  # stretch receptors: dorsal takes the positive half of the angle, ventral the negative half
  - {from: q, to: q_d, weight: 1, note: "dorsal stretch = clamp(q, 0, 1)"}
  - {from: q, to: q_v, weight: -1, note: "ventral stretch = clamp(-q, 0, 1)"}
  # B-neurons: proprioception from the previous joint propagates the wave down the body
  - {from: q_d, to: b_d, map: previous, group: bneuron_prop, note: "each B-neuron senses the bending of the body just in front of it (Wen et al., Neuron 2012)"}
  - {from: q_v, to: b_v, map: previous, group: bneuron_prop, note: "each B-neuron senses the bending of the body just in front of it (Wen et al., Neuron 2012)"}
  # own stretch: a joint bent to one side excites the B-neuron of the other side, so it turns back early
  - {from: q_v, to: b_d, map: same, group: bneuron_own, module: own_stretch, note: "the joint starts back before the bend in front of it has switched: a shorter lag between joints"}
  - {from: q_d, to: b_v, map: same, group: bneuron_own, module: own_stretch, note: "the joint starts back before the bend in front of it has switched: a shorter lag between joints"}
  - {from: osc_d, to: b_d, map: head, group: bneuron_osc, note: head oscillators start the wave}
  - {from: osc_v, to: b_v, map: head, group: bneuron_osc, note: head oscillators start the wave}
  # speed control: the brake inhibits all B-neurons
  - {from: speed, to: brake, weight: -1, note: "brake = clamp(1 - speed, 0, 1)"}
  - {from: brake, to: b_d, map: all, group: bneuron_speed}
  - {from: brake, to: b_v, map: all, group: bneuron_speed}
  # turn control: right excites the dorsal, left the ventral head B-neurons
  - {from: right, to: turn_d, weight: 1}
  - {from: left, to: turn_v, weight: 1}
  - {from: turn_d, to: b_d, map: {first: turn_joints}, group: bneuron_turn}
  - {from: turn_v, to: b_v, map: {first: turn_joints}, group: bneuron_turn}
  # coil reflex: a head curled to one side silences that side's turn command
  - {from: q_d, to: coil_d, map: {first: 3}, weight: 1, note: "the head's stretch, from the first three joints"}
  - {from: q_v, to: coil_v, map: {first: 3}, weight: 1, note: "the head's stretch, from the first three joints"}
  - {from: coil_d, to: turn_d, weight: -1, note: "a held turn command cannot latch the body into a coil (see swimmer_navigate.yaml)"}
  - {from: coil_v, to: turn_v, weight: -1, note: "a held turn command cannot latch the body into a coil (see swimmer_navigate.yaml)"}
  # muscles: excitatory ipsilateral, inhibitory contralateral (cross-inhibition, as in VD/DD neurons)
  - {from: b_d, to: m_d, group: muscle_ipsi}
  - {from: b_v, to: m_v, group: muscle_ipsi}
  - {from: b_v, to: m_d, group: muscle_contra}
  - {from: b_d, to: m_v, group: muscle_contra}
  # torque from the antagonistic muscle pair
  - {from: m_d, to: torque, weight: 1}
  - {from: m_v, to: torque, weight: -1}
