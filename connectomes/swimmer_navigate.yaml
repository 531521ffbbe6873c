# Navigate to a target: the swimmer circuit with turn and speed control on, and a hand-set controller that
# turns the target's position in the head frame into the right / left / speed commands.
name: swimmer_navigate
extends: swimmer.yaml
description: |
  The NCAP swimmer (swimmer.yaml) steered towards a target. The controller replaces the swimmer's right,
  left and speed inputs by units driven by the target: right when the target is more than about 0.1 m to
  the right (graded over 0.1 m), left likewise; speed never drops below 0.5 and is full once the target is
  0.1 m ahead or behind. This removes two stalls of the binary rule (right if x > 0.1, left if x < -0.1,
  speed if |y| > 0.12): speed 0 (a target beside the head) brakes every B-neuron, and a full turn command
  saturates the head's B-neuron; either stops the wave, and without a wave the swimmer neither swims nor
  turns. Held turn commands on the untrained 6-link swimmer turn it at 0.36 rad/s through a turn weight of
  0.7, 0.24 at 0.8, 0.05 at 0.9 and not at all at 1; 0.8 reached the most targets.
reference: the official NCAP code's hand-set navigation controller (Bhattasali, Zador & Engel, NeurIPS 2022)

modules:
  speed_control: {default: on, doc: a brake (1 - speed) inhibits every B-neuron}
  turn_control:  {default: on, doc: right / left commands excite the head B-neurons}

neurons:
  target_x: {role: input, source: control, signal: target_x, label: x, doc: "target's offset to the right of the nose, m"}
  target_y: {role: input, source: control, signal: target_y, label: y, doc: "target's offset along the body, m (< 0 ahead)"}
  ahead:    {role: hidden, activation: relu, module: speed_control, label: "y⁻", doc: "max(-y, 0)"}
  behind:   {role: hidden, activation: relu, module: speed_control, label: "y⁺", doc: "max(y, 0)"}
  # the swimmer's control inputs, now controller units
  right:    {role: hidden, activation: graded, bias: -0.5, side: dorsal, module: turn_control, label: r, doc: "clamp(10 x - 0.5)"}
  left:     {role: hidden, activation: graded, bias: -0.5, side: ventral, module: turn_control, label: l, doc: "clamp(-10 x - 0.5)"}
  speed:    {role: hidden, activation: graded, bias: 0.5, module: speed_control, label: s, doc: "clamp(0.5 + 5 |y|)"}

groups:
  bneuron_turn: {sign: excitatory, init: 0.8, doc: turn commands onto the head B-neurons}

synapses:
  - {from: target_y, to: ahead, weight: -1}
  - {from: target_y, to: behind, weight: 1}
  - {from: target_x, to: right, weight: 10, module: turn_control}
  - {from: target_x, to: left, weight: -10, module: turn_control}
  - {from: ahead, to: speed, weight: 5, module: speed_control}
  - {from: behind, to: speed, weight: 5, module: speed_control}
