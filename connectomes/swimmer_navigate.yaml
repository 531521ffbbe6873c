# Navigate to a target: the swimmer circuit with turn and speed control on, and a hand-set controller that
# turns the target's position in the head frame into the right / left / speed commands.
name: swimmer_navigate
extends: swimmer.yaml
description: |
  The NCAP swimmer (swimmer.yaml) steered towards a target. The controller replaces the swimmer's right,
  left and speed inputs by units driven by the target: right = clamp(20 x - 10 max(-y, 0)) when the
  target is to the right and more than 26.6° off the nose, left likewise, speed = clamp(0.5 + 5 |y|),
  never below 0.5 and full once the target is 0.1 m ahead or behind.
  The target is seen from the head, which yaws about ±30° with every stroke, so x swings by about ±0.5 d
  over each oscillator cycle (d the target's distance) and, without the dead zone, right and left
  alternate with the stroke whatever the bearing. Those stroke-by-stroke full commands cost this body's
  gait 60% of its speed (0.092 m/s held straight, 0.035 at a real target ahead); the dead zone, as
  wide as the head's yaw and only ahead, leaves the wave alone while the target is roughly in front, and
  the steep gain makes full commands beyond it, even close to the target.
  Speed never reaching 0 removes the stall of the binary rule (right if x > 0.1, left if x < -0.1, speed
  if |y| > 0.12): speed 0 beside the target brakes every B-neuron.
  Most targets missed are far ones the swimmer runs out of time for, so the body swims as fast as the
  circuit allows: both muscle weights 1.5 (squarer muscle waves), proprioception 1.2, and the
  own_stretch module on (0.6): a joint's stretch on one side also excites its own B-neuron on the other,
  so each joint starts back before the bend in front of it has switched. That shortens the lag between
  joints from 1.7 to 1.5 rad and swims 11% faster (0.092 m/s against 0.083 held straight). Own stretch and
  the dead zone work only together: either alone reaches fewer targets than neither.
  A full turn command (weight 1) saturates the head's B-neuron. A target held beside the head pins it at
  1 and the head bends towards it; once a B-neuron saturates on the bend in front of it, that bend can
  latch down the body, every joint bent fully to one side and each B-neuron held on by the bend in
  front, the swimmer stalled on the spot, coiled. The coil reflex (swimmer.yaml's coil_reflex module)
  breaks the latch: once the first three joints are curled to one side by more than 2/3 of their limit
  on average, that side's turn command is silenced, the head oscillator unbends the head and the wave
  runs again.
reference: the official NCAP code's hand-set navigation controller (Bhattasali, Zador & Engel, NeurIPS 2022)

modules:
  speed_control: {default: on, doc: a brake (1 - speed) inhibits every B-neuron}
  turn_control:  {default: on, doc: right / left commands excite the head B-neurons}
  coil_reflex:   {default: on, doc: a head curled to one side silences that side's turn command}
  own_stretch:   {default: on, doc: B-neurons also sense their own joint's stretch on the other side}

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
  bneuron_prop:  {sign: excitatory, init: 1.2, doc: previous joint's stretch onto B-neurons}
  bneuron_own:   {sign: excitatory, init: 0.6, doc: own joint's other-side stretch onto B-neurons}

synapses:
  - {from: target_y, to: ahead, weight: -1}
  - {from: target_y, to: behind, weight: 1}
  - {from: target_x, to: right, weight: 20, module: turn_control}
  - {from: target_x, to: left, weight: -20, module: turn_control}
  - {from: ahead, to: right, weight: -10, module: turn_control}
  - {from: ahead, to: left, weight: -10, module: turn_control}
  - {from: ahead, to: speed, weight: 5, module: speed_control}
  - {from: behind, to: speed, weight: 5, module: speed_control}
