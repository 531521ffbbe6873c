# Navigate to a target with a learnable controller: the swimmer circuit with turn and speed control on, and
# right / left / speed each a clamped linear function of the target's x, |y| and a bias (9 parameters).
name: swimmer_navigate_linear
extends: swimmer.yaml
description: |
  The NCAP swimmer (swimmer.yaml) steered towards a target by a linear controller whose 9 weights are
  learned with the body's 7: right, left and speed = clamp(w_x x + w_y |y| + b, 0, 1), where x is the
  target's offset to the right of the nose and |y| its distance along the body (|y| = relu(y) + relu(-y),
  through one shared weight). Initialised as the hand-set controller of swimmer_navigate.yaml, within
  the CMA-ES box (|w| <= 4): right = clamp(4 x - 2 |y|), left = clamp(-4 x - 2 |y|), speed = clamp(0.5 +
  4 |y|), and its body (muscle weights 1.5, proprioception 1.2, own stretch 0.6, the coil reflex). Through
  |y| rather than the distance ahead alone, its dead zone (26.6° either side of the nose) also covers
  26.6° either side of the tail, out of which the head's ±30° yaw swings a target behind every stroke.
reference: the official NCAP code's learned navigation controller (Bhattasali, Zador & Engel, NeurIPS 2022)

modules:
  speed_control: {default: on, doc: a brake (1 - speed) inhibits every B-neuron}
  turn_control:  {default: on, doc: right / left commands excite the head B-neurons}
  coil_reflex:   {default: on, doc: a head curled to one side silences that side's turn command}
  own_stretch:   {default: on, doc: B-neurons also sense their own joint's stretch on the other side}

neurons:
  target_x: {role: input, source: control, signal: target_x, label: x, doc: "target's offset to the right of the nose, m"}
  target_y: {role: input, source: control, signal: target_y, label: y, doc: "target's offset along the body, m (< 0 ahead)"}
  ahead:    {role: hidden, activation: relu, label: "y⁻", doc: "max(-y, 0)"}
  behind:   {role: hidden, activation: relu, label: "y⁺", doc: "max(y, 0)"}
  one:      {role: hidden, activation: graded, bias: 1, label: "1", doc: a constant unit carrying the learnable biases}
  # the swimmer's control inputs, now controller units
  right:    {role: hidden, activation: graded, side: dorsal, module: turn_control, label: r}
  left:     {role: hidden, activation: graded, side: ventral, module: turn_control, label: l}
  speed:    {role: hidden, activation: graded, module: speed_control, label: s}

groups:
  muscle_ipsi:   {sign: excitatory, init: 1.5, doc: B-neuron onto the muscle on its own side}
  muscle_contra: {sign: inhibitory, init: -1.5, doc: B-neuron onto the muscle on the other side}
  bneuron_prop:  {sign: excitatory, init: 1.2, doc: previous joint's stretch onto B-neurons}
  bneuron_own:   {sign: excitatory, init: 0.6, doc: own joint's other-side stretch onto B-neurons}
  right_x:    {sign: unsigned, init: 4}
  right_y:    {sign: unsigned, init: -2}
  right_bias: {sign: unsigned, init: 0}
  left_x:     {sign: unsigned, init: -4}
  left_y:     {sign: unsigned, init: -2}
  left_bias:  {sign: unsigned, init: 0}
  speed_x:    {sign: unsigned, init: 0}
  speed_y:    {sign: unsigned, init: 4}
  speed_bias: {sign: unsigned, init: 0.5}

synapses:
  - {from: target_y, to: ahead, weight: -1}
  - {from: target_y, to: behind, weight: 1}
  - {from: target_x, to: right, group: right_x}
  - {from: ahead, to: right, group: right_y}
  - {from: behind, to: right, group: right_y}
  - {from: one, to: right, group: right_bias}
  - {from: target_x, to: left, group: left_x}
  - {from: ahead, to: left, group: left_y}
  - {from: behind, to: left, group: left_y}
  - {from: one, to: left, group: left_bias}
  - {from: target_x, to: speed, group: speed_x}
  - {from: ahead, to: speed, group: speed_y}
  - {from: behind, to: speed, group: speed_y}
  - {from: one, to: speed, group: speed_bias}
