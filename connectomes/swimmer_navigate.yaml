# Navigate to a target: the swimmer circuit with turn and speed control on, and a hand-set controller that
# turns the target's position in the head frame into the right / left / speed commands.
name: swimmer_navigate
extends: swimmer.yaml
description: |
  The NCAP swimmer (swimmer.yaml) steered towards a target. The controller replaces the swimmer's right,
  left and speed inputs by units driven by the target: right = clamp(20 x) whenever the target is to the
  right, left likewise, speed = clamp(0.5 + 5 |y|), never below 0.5 and full once the target is 0.1 m
  ahead or behind. The target is seen from the head, which yaws about ±30° with every stroke, so x swings
  by about ±0.5 d over each oscillator cycle (d the target's distance): right and left alternate with the
  stroke, and the bearing sets how long each lasts. A steep rule makes them full commands even close to
  the target, where the swing is small: 0.2 m away, x swings about ±0.1 m, which the earlier clamp(10 x
  - 0.5) turned into half commands at most, and close targets were passed 0.1 m off.
  Speed never reaching 0 removes the stall of the binary rule (right if x > 0.1, left if x < -0.1, speed
  if |y| > 0.12): speed 0 beside the target brakes every B-neuron. A full turn command saturates the
  head's B-neuron and stops the wave; held commands on the 6-link swimmer (body weights 1) turn it at
  0.36 rad/s through a turn weight of 0.7, 0.24 at 0.8, 0.05 at 0.9 and not at all at 1; 0.8 reached
  the most targets.
  Most targets missed are far ones the swimmer runs out of time for, so both muscle weights start sharper
  than the swimmer's (1.5): squarer muscle waves swim faster, and proprioception 1.2. A target held
  beside the head pins the turn command at 1 and the head bends towards it; once a B-neuron saturates
  on the bend in front of it, that bend latched down the body, every joint bent fully to one side and
  each B-neuron held on by the bend in front, and the swimmer stalled on the spot, coiled. The coil
  reflex (swimmer.yaml's coil_reflex module) breaks the latch: once the first three joints are curled
  to one side by more than 2/3 of their limit on average, that side's turn command is silenced, the
  head oscillator unbends the head and the wave runs again. Without the reflex, proprioception had
  to stay at 1, where the latch is rarer.
reference: the official NCAP code's hand-set navigation controller (Bhattasali, Zador & Engel, NeurIPS 2022)

modules:
  speed_control: {default: on, doc: a brake (1 - speed) inhibits every B-neuron}
  turn_control:  {default: on, doc: right / left commands excite the head B-neurons}
  coil_reflex:   {default: on, doc: a head curled to one side silences that side's turn command}

neurons:
  target_x: {role: input, source: control, signal: target_x, label: x, doc: "target's offset to the right of the nose, m"}
  target_y: {role: input, source: control, signal: target_y, label: y, doc: "target's offset along the body, m (< 0 ahead)"}
  ahead:    {role: hidden, activation: relu, module: speed_control, label: "y⁻", doc: "max(-y, 0)"}
  behind:   {role: hidden, activation: relu, module: speed_control, label: "y⁺", doc: "max(y, 0)"}
  # the swimmer's control inputs, now controller units
  right:    {role: hidden, activation: graded, side: dorsal, module: turn_control, label: r, doc: "clamp(20 x)"}
  left:     {role: hidden, activation: graded, side: ventral, module: turn_control, label: l, doc: "clamp(-20 x)"}
  speed:    {role: hidden, activation: graded, bias: 0.5, module: speed_control, label: s, doc: "clamp(0.5 + 5 |y|)"}

groups:
  muscle_ipsi:   {sign: excitatory, init: 1.5, doc: B-neuron onto the muscle on its own side}
  muscle_contra: {sign: inhibitory, init: -1.5, doc: B-neuron onto the muscle on the other side}
  bneuron_turn:  {sign: excitatory, init: 0.8, doc: turn commands onto the head B-neurons}
  bneuron_prop:  {sign: excitatory, init: 1.2, doc: previous joint's stretch onto B-neurons}

synapses:
  - {from: target_y, to: ahead, weight: -1}
  - {from: target_y, to: behind, weight: 1}
  - {from: target_x, to: right, weight: 20, module: turn_control}
  - {from: target_x, to: left, weight: -20, module: turn_control}
  - {from: ahead, to: speed, weight: 5, module: speed_control}
  - {from: behind, to: speed, weight: 5, module: speed_control}
