# Imported by ncap-import from cect Cook2019HermReader.json. Edit freely; re-import to refresh from data.
# command: ncap-import cook2019 -o celegans_motor.yaml
# selection: AS, DA, DB, DD, VA, VB, VD, AVA, AVB
# 73 neurons and 95 muscles in 11 classes; 59 chemical and 34 electrical class pairs from data
# class rules: ^(?P<class>AS|DA|DB|DD|VA|VB|VC|VD)(?P<index>\d+)$; ^(?P<class>M[DV])[LR](?P<index>\d+)$; then L/R pairs
# sharing: class (auto); gains from 6 classes outside AVB, DB, VB start at +-0.25
# signs: GABA inhibitory, Acetylcholine excitatory, Glutamate excitatory
name: celegans_motor
description: 'Wiring from cect Cook2019HermReader.json: the cells matching AS, DA, DB, DD, VA, VB, VD, AVA, AVB,
  grouped into classes, their chemical synapses weighted by synapse count x a learnable gain per class pair (class
  sharing) and signed by the presynaptic transmitter (GABA inhibitory, Acetylcholine excitatory, Glutamate excitatory),
  gap junctions as conductances (on). Leaky neurons (tau 0.003 s, 10 substeps a control step), graded; body-wall
  muscles per joint, torque = MD - MV; NCAP proprioception onto DB (dorsal), VB (ventral); tonic drive: AVB. Left
  out: 100 gap junctions onto muscles.'
reference: 'Cook, Jarrell, Brittin et al. (2019) Whole-animal connectomes of both Caenorhabditis elegans sexes.
  Nature 571:63-71; Wang, Vidal, Sural et al. (2024) A neurotransmitter atlas of C. elegans males and hermaphrodites.
  eLife 13:RP95402 (via cect''s OpenWormUnifiedReader: Cook 2019 chemical synapses split by the presynaptic cell''s
  transmitter)'
constants: {oscillator_period: 60}
modules:
  head_oscillators: {default: true, doc: a square wave drives the first joint's proprioceptive classes}
integration: {timestep: 0.03, substeps: 10, method: exponential}
neurons:
  q: {role: input, per: joint, source: joint_angle, label: q, doc: joint angle / limit}
  osc_d: {role: input, source: oscillator, period: oscillator_period, phase: dorsal, side: dorsal, module: head_oscillators,
    label: o^d}
  osc_v: {role: input, source: oscillator, period: oscillator_period, phase: ventral, side: ventral, module: head_oscillators,
    label: o^v}
  q_d: {role: hidden, per: joint, activation: graded, side: dorsal, label: q^d, doc: dorsal stretch}
  q_v: {role: hidden, per: joint, activation: graded, side: ventral, label: q^v, doc: ventral stretch}
  AVB:
    role: hidden
    activation: graded
    tau: 0.003
    rest: 1.0
    doc: 2 cells, tonic drive
    cells: [AVBL, AVBR]
  AVA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVAL, AVAR]
  DA:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 9 cells
    cells: {DA1: 0.005, DA2: 0.113, DA3: 0.225, DA4: 0.329, DA5: 0.412, DA6: 0.452, DA7: 0.608, DA8: 0.729, DA9: 0.915}
  DB:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    side: dorsal
    doc: 7 cells
    cells: {DB1: 0.095, DB2: 0.237, DB3: 0.326, DB4: 0.479, DB5: 0.603, DB6: 0.724, DB7: 0.905}
  AS:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 11 cells
    cells: {AS1: 0.0, AS2: 0.097, AS3: 0.184, AS4: 0.276, AS5: 0.321, AS6: 0.43, AS7: 0.549, AS8: 0.67, AS9: 0.785,
      AS10: 0.87, AS11: 0.929}
  VA:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 12 cells
    cells: {VA1: 0.038, VA2: 0.093, VA3: 0.212, VA4: 0.32, VA5: 0.378, VA6: 0.438, VA7: 0.518, VA8: 0.626, VA9: 0.7,
      VA10: 0.768, VA11: 0.846, VA12: 0.934}
  VB:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    side: ventral
    doc: 11 cells
    cells: {VB1: 0.043, VB2: 0.177, VB3: 0.306, VB4: 0.385, VB5: 0.445, VB6: 0.522, VB7: 0.633, VB8: 0.755, VB9: 0.815,
      VB10: 0.838, VB11: 0.903}
  DD:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 6 cells
    cells: {DD1: 0.102, DD2: 0.272, DD3: 0.407, DD4: 0.614, DD5: 0.815, DD6: 1.0}
  VD:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 13 cells
    cells: {VD1: 0.041, VD2: 0.106, VD3: 0.248, VD4: 0.345, VD5: 0.377, VD6: 0.454, VD7: 0.514, VD8: 0.603, VD9: 0.724,
      VD10: 0.785, VD11: 0.844, VD12: 0.892, VD13: 0.933}
  MV:
    role: hidden
    per: joint
    activation: graded
    side: ventral
    doc: body-wall muscles ventral, per joint
    cells: {MVL01: 0.0, MVR01: 0.0, MVL02: 0.0, MVR02: 0.0, MVL03: 0.0, MVR03: 0.0, MVL04: 0.0, MVR04: 0.0, MVL05: 0.0,
      MVR05: 0.0, MVL06: 0.0, MVR06: 0.0, MVL07: 0.028, MVR07: 0.028, MVL08: 0.089, MVR08: 0.089, MVL09: 0.149,
      MVR09: 0.149, MVL10: 0.21, MVR10: 0.21, MVL11: 0.27, MVR11: 0.27, MVL12: 0.331, MVR12: 0.331, MVL13: 0.391,
      MVR13: 0.391, MVL14: 0.452, MVR14: 0.452, MVL15: 0.512, MVR15: 0.512, MVL16: 0.573, MVR16: 0.573, MVL17: 0.633,
      MVR17: 0.633, MVL18: 0.694, MVR18: 0.694, MVL19: 0.755, MVR19: 0.755, MVL20: 0.815, MVR20: 0.815, MVL21: 0.876,
      MVR21: 0.876, MVL22: 0.936, MVR22: 0.936, MVL23: 0.997, MVR23: 0.997, MVR24: 1.0}
  MD:
    role: hidden
    per: joint
    activation: graded
    side: dorsal
    doc: body-wall muscles dorsal, per joint
    cells: {MDL01: 0.0, MDR01: 0.0, MDL02: 0.0, MDR02: 0.0, MDL03: 0.0, MDR03: 0.0, MDL04: 0.0, MDR04: 0.0, MDL05: 0.0,
      MDR05: 0.0, MDL06: 0.0, MDR06: 0.0, MDL07: 0.028, MDR07: 0.028, MDL08: 0.089, MDR08: 0.089, MDL09: 0.149,
      MDR09: 0.149, MDL10: 0.21, MDR10: 0.21, MDL11: 0.27, MDR11: 0.27, MDL12: 0.331, MDR12: 0.331, MDL13: 0.391,
      MDR13: 0.391, MDL14: 0.452, MDR14: 0.452, MDL15: 0.512, MDR15: 0.512, MDL16: 0.573, MDR16: 0.573, MDL17: 0.633,
      MDR17: 0.633, MDL18: 0.694, MDR18: 0.694, MDL19: 0.755, MDR19: 0.755, MDL20: 0.815, MDR20: 0.815, MDL21: 0.876,
      MDR21: 0.876, MDL22: 0.936, MDR22: 0.936, MDL23: 0.997, MDR23: 0.997, MDL24: 1.0, MDR24: 1.0}
  torque: {role: output, per: joint, activation: identity, label: τ, doc: joint torque = dorsal - ventral muscle}
groups:
  AVB_AVB: {sign: excitatory, init: 1.0, doc: 'AVB -> AVB chemical gain; 2 cell pairs, mean count 4', rule: class
      pair}
  AVB_AVA: {sign: excitatory, init: 1.0, doc: 'AVB -> AVA chemical gain; 4 cell pairs, mean count 11.8', rule: class
      pair}
  AVB_VA: {sign: excitatory, init: 1.0, doc: 'AVB -> VA chemical gain; 5 cell pairs, mean count 1.6', rule: class
      pair}
  AVB_VB: {sign: excitatory, init: 1.0, doc: 'AVB -> VB chemical gain; 1 cell pairs, mean count 3', rule: class
      pair}
  AVB_DA: {sign: excitatory, init: 1.0, doc: 'AVB -> DA chemical gain; 4 cell pairs, mean count 1.5', rule: class
      pair}
  AVB_AS: {sign: excitatory, init: 1.0, doc: 'AVB -> AS chemical gain; 8 cell pairs, mean count 1.75', rule: class
      pair}
  AVB_VD: {sign: excitatory, init: 1.0, doc: 'AVB -> VD chemical gain; 1 cell pairs, mean count 2', rule: class
      pair}
  AVB_MV: {sign: excitatory, init: 1.0, doc: 'AVB -> MV chemical gain; 2 cell pairs, mean count 1', rule: class
      pair}
  AVA_AVB: {sign: excitatory, init: 0.25, doc: 'AVA -> AVB chemical gain; 3 cell pairs, mean count 3', rule: class
      pair}
  AVA_AVA: {sign: excitatory, init: 0.25, doc: 'AVA -> AVA chemical gain; 2 cell pairs, mean count 9.5', rule: class
      pair}
  AVA_DA: {sign: excitatory, init: 0.25, doc: 'AVA -> DA chemical gain; 18 cell pairs, mean count 7.61', rule: class
      pair}
  AVA_DB: {sign: excitatory, init: 0.25, doc: 'AVA -> DB chemical gain; 5 cell pairs, mean count 2', rule: class
      pair}
  AVA_AS: {sign: excitatory, init: 0.25, doc: 'AVA -> AS chemical gain; 16 cell pairs, mean count 5.06', rule: class
      pair}
  AVA_VA: {sign: excitatory, init: 0.25, doc: 'AVA -> VA chemical gain; 22 cell pairs, mean count 6.59', rule: class
      pair}
  DA_DB: {sign: excitatory, init: 0.25, doc: 'DA -> DB chemical gain; 9 cell pairs, mean count 1.33', rule: class
      pair}
  DA_DD: {sign: excitatory, init: 0.25, doc: 'DA -> DD chemical gain; 10 cell pairs, mean count 6', rule: class
      pair}
  DA_VD: {sign: excitatory, init: 0.25, doc: 'DA -> VD chemical gain; 28 cell pairs, mean count 10.3', rule: class
      pair}
  DA_DA: {sign: excitatory, init: 0.25, doc: 'DA -> DA chemical gain; 7 cell pairs, mean count 1.14', rule: class
      pair}
  DA_MD: {sign: excitatory, init: 0.25, doc: 'DA -> MD chemical gain; 9 cell pairs, mean count 38.4', rule: class
      pair}
  DB_AS: {sign: excitatory, init: 1.0, doc: 'DB -> AS chemical gain; 13 cell pairs, mean count 4.15', rule: class
      pair}
  DB_VD: {sign: excitatory, init: 1.0, doc: 'DB -> VD chemical gain; 22 cell pairs, mean count 10.7', rule: class
      pair}
  DB_DA: {sign: excitatory, init: 1.0, doc: 'DB -> DA chemical gain; 14 cell pairs, mean count 4.71', rule: class
      pair}
  DB_DD: {sign: excitatory, init: 1.0, doc: 'DB -> DD chemical gain; 11 cell pairs, mean count 9.45', rule: class
      pair}
  DB_MD: {sign: excitatory, init: 1.0, doc: 'DB -> MD chemical gain; 7 cell pairs, mean count 24.3', rule: class
      pair}
  AS_DB: {sign: excitatory, init: 0.25, doc: 'AS -> DB chemical gain; 5 cell pairs, mean count 1.6', rule: class
      pair}
  AS_DD: {sign: excitatory, init: 0.25, doc: 'AS -> DD chemical gain; 8 cell pairs, mean count 2.5', rule: class
      pair}
  AS_VD: {sign: excitatory, init: 0.25, doc: 'AS -> VD chemical gain; 13 cell pairs, mean count 16.9', rule: class
      pair}
  AS_MD: {sign: excitatory, init: 0.25, doc: 'AS -> MD chemical gain; 11 cell pairs, mean count 15.8', rule: class
      pair}
  DA_AS: {sign: excitatory, init: 0.25, doc: 'DA -> AS chemical gain; 4 cell pairs, mean count 4.25', rule: class
      pair}
  VA_AVA: {sign: excitatory, init: 0.25, doc: 'VA -> AVA chemical gain; 4 cell pairs, mean count 1.5', rule: class
      pair}
  VA_MV: {sign: excitatory, init: 0.25, doc: 'VA -> MV chemical gain; 12 cell pairs, mean count 26.5', rule: class
      pair}
  VA_DD: {sign: excitatory, init: 0.25, doc: 'VA -> DD chemical gain; 19 cell pairs, mean count 11.4', rule: class
      pair}
  VA_VA: {sign: excitatory, init: 0.25, doc: 'VA -> VA chemical gain; 6 cell pairs, mean count 2.33', rule: class
      pair}
  VA_VB: {sign: excitatory, init: 0.25, doc: 'VA -> VB chemical gain; 17 cell pairs, mean count 2.35', rule: class
      pair}
  VA_VD: {sign: excitatory, init: 0.25, doc: 'VA -> VD chemical gain; 24 cell pairs, mean count 5.71', rule: class
      pair}
  VB_MV: {sign: excitatory, init: 1.0, doc: 'VB -> MV chemical gain; 11 cell pairs, mean count 30.7', rule: class
      pair}
  VB_DD: {sign: excitatory, init: 1.0, doc: 'VB -> DD chemical gain; 16 cell pairs, mean count 18.1', rule: class
      pair}
  VB_VA: {sign: excitatory, init: 1.0, doc: 'VB -> VA chemical gain; 19 cell pairs, mean count 3.32', rule: class
      pair}
  VB_VD: {sign: excitatory, init: 1.0, doc: 'VB -> VD chemical gain; 21 cell pairs, mean count 6.71', rule: class
      pair}
  VA_AS: {sign: excitatory, init: 0.25, doc: 'VA -> AS chemical gain; 21 cell pairs, mean count 4.76', rule: class
      pair}
  DD_DA: {sign: inhibitory, init: -0.25, doc: 'DD -> DA chemical gain; 3 cell pairs, mean count 2', rule: class
      pair}
  DD_MD: {sign: inhibitory, init: -0.25, doc: 'DD -> MD chemical gain; 6 cell pairs, mean count 40.5', rule: class
      pair}
  DD_VD: {sign: inhibitory, init: -0.25, doc: 'DD -> VD chemical gain; 4 cell pairs, mean count 1.5', rule: class
      pair}
  VA_DA: {sign: excitatory, init: 0.25, doc: 'VA -> DA chemical gain; 3 cell pairs, mean count 9', rule: class pair}
  VB_VB: {sign: excitatory, init: 1.0, doc: 'VB -> VB chemical gain; 3 cell pairs, mean count 1', rule: class pair}
  VA_DB: {sign: excitatory, init: 0.25, doc: 'VA -> DB chemical gain; 1 cell pairs, mean count 10', rule: class
      pair}
  VD_MV: {sign: inhibitory, init: -0.25, doc: 'VD -> MV chemical gain; 13 cell pairs, mean count 27.8', rule: class
      pair}
  VD_VA: {sign: inhibitory, init: -0.25, doc: 'VD -> VA chemical gain; 16 cell pairs, mean count 4.38', rule: class
      pair}
  VD_VB: {sign: inhibitory, init: -0.25, doc: 'VD -> VB chemical gain; 15 cell pairs, mean count 1.87', rule: class
      pair}
  DA_VA: {sign: excitatory, init: 0.25, doc: 'DA -> VA chemical gain; 2 cell pairs, mean count 1', rule: class pair}
  DD_DB: {sign: inhibitory, init: -0.25, doc: 'DD -> DB chemical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  VD_DD: {sign: inhibitory, init: -0.25, doc: 'VD -> DD chemical gain; 10 cell pairs, mean count 2.9', rule: class
      pair}
  VD_AVA: {sign: inhibitory, init: -0.25, doc: 'VD -> AVA chemical gain; 4 cell pairs, mean count 1.5', rule: class
      pair}
  VD_VD: {sign: inhibitory, init: -0.25, doc: 'VD -> VD chemical gain; 2 cell pairs, mean count 1.5', rule: class
      pair}
  VD_MD: {sign: inhibitory, init: -0.25, doc: 'VD -> MD chemical gain; 1 cell pairs, mean count 3', rule: class
      pair}
  AS_DA: {sign: excitatory, init: 0.25, doc: 'AS -> DA chemical gain; 5 cell pairs, mean count 2.6', rule: class
      pair}
  AS_AS: {sign: excitatory, init: 0.25, doc: 'AS -> AS chemical gain; 2 cell pairs, mean count 3', rule: class pair}
  VD_AS: {sign: inhibitory, init: -0.25, doc: 'VD -> AS chemical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  DD_MV: {sign: inhibitory, init: -0.25, doc: 'DD -> MV chemical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  AVB_AVB_gap: {sign: positive, init: 1.0, doc: 'AVB -> AVB electrical gain; 1 cell pairs, mean count 18', rule: class
      pair}
  AVA_AVB_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVB electrical gain; 1 cell pairs, mean count 3', rule: class
      pair}
  AVB_DB_gap: {sign: positive, init: 1.0, doc: 'AVB -> DB electrical gain; 12 cell pairs, mean count 5.75', rule: class
      pair}
  AVB_VB_gap: {sign: positive, init: 1.0, doc: 'AVB -> VB electrical gain; 19 cell pairs, mean count 4.58', rule: class
      pair}
  AS_AVB_gap: {sign: positive, init: 1.0, doc: 'AS -> AVB electrical gain; 3 cell pairs, mean count 1.33', rule: class
      pair}
  AVA_AVA_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVA electrical gain; 1 cell pairs, mean count 18', rule: class
      pair}
  AVA_DA_gap: {sign: positive, init: 1.0, doc: 'AVA -> DA electrical gain; 17 cell pairs, mean count 4.76', rule: class
      pair}
  AVA_VA_gap: {sign: positive, init: 1.0, doc: 'AVA -> VA electrical gain; 20 cell pairs, mean count 5.65', rule: class
      pair}
  AVA_VB_gap: {sign: positive, init: 1.0, doc: 'AVA -> VB electrical gain; 1 cell pairs, mean count 2', rule: class
      pair}
  AS_AVA_gap: {sign: positive, init: 1.0, doc: 'AS -> AVA electrical gain; 5 cell pairs, mean count 2.6', rule: class
      pair}
  AVA_VD_gap: {sign: positive, init: 1.0, doc: 'AVA -> VD electrical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  AS_DA_gap: {sign: positive, init: 1.0, doc: 'AS -> DA electrical gain; 6 cell pairs, mean count 2.33', rule: class
      pair}
  DA_VA_gap: {sign: positive, init: 1.0, doc: 'DA -> VA electrical gain; 9 cell pairs, mean count 3', rule: class
      pair}
  DA_DA_gap: {sign: positive, init: 1.0, doc: 'DA -> DA electrical gain; 6 cell pairs, mean count 3.33', rule: class
      pair}
  DA_DD_gap: {sign: positive, init: 1.0, doc: 'DA -> DD electrical gain; 1 cell pairs, mean count 2', rule: class
      pair}
  AS_DB_gap: {sign: positive, init: 1.0, doc: 'AS -> DB electrical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  DB_VA_gap: {sign: positive, init: 1.0, doc: 'DB -> VA electrical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  DB_DB_gap: {sign: positive, init: 1.0, doc: 'DB -> DB electrical gain; 6 cell pairs, mean count 5.83', rule: class
      pair}
  AS_VB_gap: {sign: positive, init: 1.0, doc: 'AS -> VB electrical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  VA_VA_gap: {sign: positive, init: 1.0, doc: 'VA -> VA electrical gain; 3 cell pairs, mean count 1', rule: class
      pair}
  VA_VD_gap: {sign: positive, init: 1.0, doc: 'VA -> VD electrical gain; 4 cell pairs, mean count 4', rule: class
      pair}
  VB_VB_gap: {sign: positive, init: 1.0, doc: 'VB -> VB electrical gain; 11 cell pairs, mean count 3.73', rule: class
      pair}
  DB_VB_gap: {sign: positive, init: 1.0, doc: 'DB -> VB electrical gain; 5 cell pairs, mean count 1.8', rule: class
      pair}
  VA_VB_gap: {sign: positive, init: 1.0, doc: 'VA -> VB electrical gain; 4 cell pairs, mean count 3.5', rule: class
      pair}
  DD_VD_gap: {sign: positive, init: 1.0, doc: 'DD -> VD electrical gain; 18 cell pairs, mean count 2.39', rule: class
      pair}
  DD_DD_gap: {sign: positive, init: 1.0, doc: 'DD -> DD electrical gain; 5 cell pairs, mean count 3.4', rule: class
      pair}
  DB_DD_gap: {sign: positive, init: 1.0, doc: 'DB -> DD electrical gain; 2 cell pairs, mean count 1', rule: class
      pair}
  DD_VA_gap: {sign: positive, init: 1.0, doc: 'DD -> VA electrical gain; 1 cell pairs, mean count 7', rule: class
      pair}
  AS_VA_gap: {sign: positive, init: 1.0, doc: 'AS -> VA electrical gain; 5 cell pairs, mean count 4', rule: class
      pair}
  DA_VB_gap: {sign: positive, init: 1.0, doc: 'DA -> VB electrical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  VB_VD_gap: {sign: positive, init: 1.0, doc: 'VB -> VD electrical gain; 3 cell pairs, mean count 1', rule: class
      pair}
  VD_VD_gap: {sign: positive, init: 1.0, doc: 'VD -> VD electrical gain; 12 cell pairs, mean count 6.58', rule: class
      pair}
  DA_VD_gap: {sign: positive, init: 1.0, doc: 'DA -> VD electrical gain; 1 cell pairs, mean count 2', rule: class
      pair}
  DA_DB_gap: {sign: positive, init: 1.0, doc: 'DA -> DB electrical gain; 1 cell pairs, mean count 1', rule: class
      pair}
  prop_DB: {sign: excitatory, init: 1.0, doc: the previous joint's stretch onto DB, rule: proprioception}
  osc_DB: {sign: excitatory, init: 1.0, doc: the head oscillator onto DB, rule: head oscillator}
  prop_VB: {sign: excitatory, init: 1.0, doc: the previous joint's stretch onto VB, rule: proprioception}
  osc_VB: {sign: excitatory, init: 1.0, doc: the head oscillator onto VB, rule: head oscillator}
synapses:
- from: AVB
  to: AVB
  map:
    contacts:
    - [AVBL, AVBR, 6]
    - [AVBR, AVBL, 2]
    normalize: true
  group: AVB_AVB
  scale: 0.01913
- from: AVB
  to: AVA
  map:
    contacts:
    - [AVBL, AVAL, 9]
    - [AVBL, AVAR, 14]
    - [AVBR, AVAL, 10]
    - [AVBR, AVAR, 14]
    normalize: true
  group: AVB_AVA
  scale: 0.01913
- from: AVB
  to: VA
  map:
    contacts:
    - [AVBL, VA2, 3]
    - [AVBL, VA11, 1]
    - [AVBL, VA10, 1]
    - [AVBR, VA4, 2]
    - [AVBR, VA7, 1]
    normalize: true
  group: AVB_VA
  scale: 0.01913
- from: AVB
  to: VB
  map:
    contacts:
    - [AVBL, VB2, 3]
    normalize: true
  group: AVB_VB
  scale: 0.01913
- from: AVB
  to: DA
  map:
    contacts:
    - [AVBL, DA5, 1]
    - [AVBL, DA7, 1]
    - [AVBR, DA3, 3]
    - [AVBR, DA7, 1]
    normalize: true
  group: AVB_DA
  scale: 0.01913
- from: AVB
  to: AS
  map:
    contacts:
    - [AVBL, AS10, 2]
    - [AVBL, AS4, 1]
    - [AVBL, AS5, 2]
    - [AVBR, AS10, 1]
    - [AVBR, AS4, 1]
    - [AVBR, AS1, 2]
    - [AVBR, AS3, 3]
    - [AVBR, AS5, 2]
    normalize: true
  group: AVB_AS
  scale: 0.01913
- from: AVB
  to: VD
  map:
    contacts:
    - [AVBR, VD3, 2]
    normalize: true
  group: AVB_VD
  scale: 0.01913
- from: AVB
  to: MV
  map:
    contacts:
    - [AVBR, MVL16, 1]
    - [AVBR, MVR16, 1]
    normalize: true
  group: AVB_MV
  scale: 0.574
- from: AVA
  to: AVB
  map:
    contacts:
    - [AVAL, AVBL, 2]
    - [AVAR, AVBL, 3]
    - [AVAR, AVBR, 4]
    normalize: true
  group: AVA_AVB
  scale: 0.01913
- from: AVA
  to: AVA
  map:
    contacts:
    - [AVAL, AVAR, 12]
    - [AVAR, AVAL, 7]
    normalize: true
  group: AVA_AVA
  scale: 0.01913
- from: AVA
  to: DA
  map:
    contacts:
    - [AVAL, DA8, 5]
    - [AVAL, DA1, 6]
    - [AVAL, DA2, 10]
    - [AVAL, DA9, 3]
    - [AVAL, DA5, 14]
    - [AVAL, DA3, 12]
    - [AVAL, DA4, 12]
    - [AVAL, DA6, 1]
    - [AVAL, DA7, 4]
    - [AVAR, DA8, 20]
    - [AVAR, DA1, 2]
    - [AVAR, DA2, 9]
    - [AVAR, DA9, 3]
    - [AVAR, DA5, 9]
    - [AVAR, DA3, 8]
    - [AVAR, DA4, 9]
    - [AVAR, DA6, 4]
    - [AVAR, DA7, 6]
    normalize: true
  group: AVA_DA
  scale: 0.01913
- from: AVA
  to: DB
  map:
    contacts:
    - [AVAL, DB7, 2]
    - [AVAL, DB5, 2]
    - [AVAR, DB2, 2]
    - [AVAR, DB3, 2]
    - [AVAR, DB5, 2]
    normalize: true
  group: AVA_DB
  scale: 0.01913
- from: AVA
  to: AS
  map:
    contacts:
    - [AVAL, AS11, 8]
    - [AVAL, AS10, 5]
    - [AVAL, AS4, 2]
    - [AVAL, AS2, 2]
    - [AVAL, AS5, 6]
    - [AVAL, AS7, 6]
    - [AVAL, AS8, 6]
    - [AVAR, AS11, 10]
    - [AVAR, AS4, 2]
    - [AVAR, AS1, 2]
    - [AVAR, AS2, 3]
    - [AVAR, AS5, 1]
    - [AVAR, AS7, 6]
    - [AVAR, AS8, 10]
    - [AVAR, AS6, 2]
    - [AVAR, AS9, 10]
    normalize: true
  group: AVA_AS
  scale: 0.01913
- from: AVA
  to: VA
  map:
    contacts:
    - [AVAL, VA2, 8]
    - [AVAL, VA9, 7]
    - [AVAL, VA1, 2]
    - [AVAL, VA6, 8]
    - [AVAL, VA8, 7]
    - [AVAL, VA12, 5]
    - [AVAL, VA5, 7]
    - [AVAL, VA11, 6]
    - [AVAL, VA3, 6]
    - [AVAL, VA10, 9]
    - [AVAL, VA4, 7]
    - [AVAL, VA7, 7]
    - [AVAR, VA2, 5]
    - [AVAR, VA9, 7]
    - [AVAR, VA6, 9]
    - [AVAR, VA8, 7]
    - [AVAR, VA5, 2]
    - [AVAR, VA11, 13]
    - [AVAR, VA3, 6]
    - [AVAR, VA10, 4]
    - [AVAR, VA4, 6]
    - [AVAR, VA7, 7]
    normalize: true
  group: AVA_VA
  scale: 0.01913
- from: DA
  to: DB
  map:
    contacts:
    - [DA8, DB7, 1]
    - [DA1, DB1, 1]
    - [DA2, DB1, 1]
    - [DA9, DB7, 2]
    - [DA5, DB4, 1]
    - [DA3, DB3, 2]
    - [DA4, DB2, 2]
    - [DA6, DB5, 1]
    - [DA7, DB6, 1]
    normalize: true
  group: DA_DB
  scale: 0.01913
- from: DA
  to: DD
  map:
    contacts:
    - [DA8, DD5, 4]
    - [DA8, DD4, 4]
    - [DA1, DD1, 12]
    - [DA2, DD1, 7]
    - [DA9, DD6, 4]
    - [DA5, DD3, 12]
    - [DA3, DD2, 3]
    - [DA4, DD2, 4]
    - [DA6, DD3, 7]
    - [DA7, DD4, 3]
    normalize: true
  group: DA_DD
  scale: 0.01913
- from: DA
  to: VD
  map:
    contacts:
    - [DA8, VD10, 7]
    - [DA8, VD11, 5]
    - [DA8, VD12, 5]
    - [DA8, VD13, 5]
    - [DA8, VD9, 5]
    - [DA8, VD8, 5]
    - [DA1, VD1, 13]
    - [DA1, VD2, 4]
    - [DA2, VD3, 11]
    - [DA2, VD2, 17]
    - [DA9, VD10, 5]
    - [DA9, VD11, 11]
    - [DA9, VD12, 11]
    - [DA9, VD13, 4]
    - [DA9, VD9, 5]
    - [DA5, VD6, 22]
    - [DA5, VD5, 1]
    - [DA3, VD3, 43]
    - [DA3, VD4, 13]
    - [DA4, VD4, 11]
    - [DA4, VD5, 21]
    - [DA6, VD4, 3]
    - [DA6, VD6, 13]
    - [DA6, VD7, 13]
    - [DA6, VD5, 3]
    - [DA7, VD7, 10]
    - [DA7, VD9, 10]
    - [DA7, VD8, 12]
    normalize: true
  group: DA_VD
  scale: 0.01913
- from: DA
  to: DA
  map:
    contacts:
    - [DA8, DA7, 1]
    - [DA2, DA3, 1]
    - [DA9, DA8, 1]
    - [DA5, DA4, 1]
    - [DA3, DA4, 2]
    - [DA6, DA5, 1]
    - [DA7, DA6, 1]
    normalize: true
  group: DA_DA
  scale: 0.01913
- from: DA
  to: MD
  map:
    contacts:
    - [DA8, MD, 38]
    - [DA1, MD, 37]
    - [DA2, MD, 28]
    - [DA9, MD, 41]
    - [DA5, MD, 35]
    - [DA3, MD, 55]
    - [DA4, MD, 35]
    - [DA6, MD, 39]
    - [DA7, MD, 38]
    normalize: true
  group: DA_MD
  scale: 0.574
- from: DB
  to: AS
  map:
    contacts:
    - [DB7, AS11, 2]
    - [DB7, AS10, 2]
    - [DB2, AS4, 2]
    - [DB2, AS3, 3]
    - [DB3, AS4, 2]
    - [DB3, AS5, 1]
    - [DB4, AS6, 2]
    - [DB1, AS1, 28]
    - [DB1, AS2, 4]
    - [DB5, AS7, 3]
    - [DB5, AS8, 2]
    - [DB6, AS8, 2]
    - [DB6, AS9, 1]
    normalize: true
  group: DB_AS
  scale: 0.01913
- from: DB
  to: VD
  map:
    contacts:
    - [DB7, VD10, 7]
    - [DB7, VD11, 5]
    - [DB7, VD12, 5]
    - [DB7, VD13, 1]
    - [DB7, VD9, 5]
    - [DB7, VD8, 5]
    - [DB2, VD3, 33]
    - [DB2, VD4, 15]
    - [DB3, VD4, 9]
    - [DB3, VD6, 4]
    - [DB3, VD5, 24]
    - [DB4, VD6, 14]
    - [DB1, VD1, 18]
    - [DB1, VD3, 2]
    - [DB1, VD2, 24]
    - [DB5, VD4, 3]
    - [DB5, VD6, 13]
    - [DB5, VD7, 13]
    - [DB5, VD5, 3]
    - [DB6, VD7, 10]
    - [DB6, VD9, 10]
    - [DB6, VD8, 12]
    normalize: true
  group: DB_VD
  scale: 0.01913
- from: DB
  to: DA
  map:
    contacts:
    - [DB7, DA9, 3]
    - [DB2, DA2, 3]
    - [DB2, DA3, 12]
    - [DB2, DA4, 1]
    - [DB3, DA5, 1]
    - [DB3, DA4, 4]
    - [DB4, DA5, 3]
    - [DB1, DA1, 16]
    - [DB1, DA2, 2]
    - [DB5, DA8, 1]
    - [DB5, DA6, 3]
    - [DB5, DA7, 12]
    - [DB6, DA8, 4]
    - [DB6, DA9, 1]
    normalize: true
  group: DB_DA
  scale: 0.01913
- from: DB
  to: DD
  map:
    contacts:
    - [DB7, DD6, 1]
    - [DB2, DD1, 3]
    - [DB2, DD2, 16]
    - [DB3, DD5, 14]
    - [DB3, DD2, 3]
    - [DB3, DD3, 14]
    - [DB4, DD5, 9]
    - [DB4, DD6, 2]
    - [DB4, DD3, 9]
    - [DB4, DD4, 2]
    - [DB1, DD1, 31]
    normalize: true
  group: DB_DD
  scale: 0.01913
- from: DB
  to: MD
  map:
    contacts:
    - [DB7, MD, 23]
    - [DB2, MD, 27]
    - [DB3, MD, 27]
    - [DB4, MD, 25]
    - [DB1, MD, 20]
    - [DB5, MD, 24]
    - [DB6, MD, 24]
    normalize: true
  group: DB_MD
  scale: 0.574
- from: AS
  to: DB
  map:
    contacts:
    - [AS11, DB7, 1]
    - [AS4, DB2, 2]
    - [AS1, DB1, 3]
    - [AS2, DB1, 1]
    - [AS6, DB4, 1]
    normalize: true
  group: AS_DB
  scale: 0.01913
- from: AS
  to: DD
  map:
    contacts:
    - [AS11, DD6, 2]
    - [AS4, DD1, 2]
    - [AS4, DD2, 4]
    - [AS1, DD1, 2]
    - [AS3, DD1, 2]
    - [AS2, DD1, 3]
    - [AS5, DD3, 1]
    - [AS6, DD3, 4]
    normalize: true
  group: AS_DD
  scale: 0.01913
- from: AS
  to: VD
  map:
    contacts:
    - [AS11, VD12, 20]
    - [AS11, VD13, 3]
    - [AS10, VD10, 10]
    - [AS10, VD11, 10]
    - [AS4, VD4, 21]
    - [AS1, VD1, 20]
    - [AS3, VD3, 23]
    - [AS2, VD2, 21]
    - [AS5, VD5, 12]
    - [AS7, VD7, 20]
    - [AS8, VD8, 20]
    - [AS6, VD6, 20]
    - [AS9, VD9, 20]
    normalize: true
  group: AS_VD
  scale: 0.01913
- from: AS
  to: MD
  map:
    contacts:
    - [AS11, MD, 9]
    - [AS10, MD, 10]
    - [AS4, MD, 21]
    - [AS1, MD, 30]
    - [AS3, MD, 21]
    - [AS2, MD, 22]
    - [AS5, MD, 12]
    - [AS7, MD, 10]
    - [AS8, MD, 10]
    - [AS6, MD, 19]
    - [AS9, MD, 10]
    normalize: true
  group: AS_MD
  scale: 0.574
- from: DA
  to: AS
  map:
    contacts:
    - [DA1, AS1, 13]
    - [DA2, AS2, 1]
    - [DA9, AS11, 1]
    - [DA3, AS4, 2]
    normalize: true
  group: DA_AS
  scale: 0.01913
- from: VA
  to: AVA
  map:
    contacts:
    - [VA2, AVAL, 1]
    - [VA6, AVAR, 1]
    - [VA12, AVAL, 3]
    - [VA4, AVAR, 1]
    normalize: true
  group: VA_AVA
  scale: 0.01913
- from: VA
  to: MV
  map:
    contacts:
    - [VA2, MV, 31]
    - [VA9, MV, 22]
    - [VA1, MV, 18]
    - [VA6, MV, 22]
    - [VA8, MV, 24]
    - [VA12, MV, 36]
    - [VA5, MV, 23]
    - [VA11, MV, 33]
    - [VA3, MV, 34]
    - [VA10, MV, 22]
    - [VA4, MV, 22]
    - [VA7, MV, 31]
    normalize: true
  group: VA_MV
  scale: 0.574
- from: VA
  to: DD
  map:
    contacts:
    - [VA2, DD1, 20]
    - [VA9, DD5, 6]
    - [VA9, DD6, 6]
    - [VA9, DD4, 6]
    - [VA1, DD1, 12]
    - [VA6, DD3, 21]
    - [VA8, DD5, 9]
    - [VA8, DD4, 9]
    - [VA12, DD6, 2]
    - [VA5, DD2, 6]
    - [VA5, DD3, 17]
    - [VA11, DD6, 19]
    - [VA3, DD1, 18]
    - [VA3, DD2, 10]
    - [VA10, DD5, 9]
    - [VA10, DD6, 9]
    - [VA4, DD2, 17]
    - [VA7, DD3, 3]
    - [VA7, DD4, 17]
    normalize: true
  group: VA_DD
  scale: 0.01913
- from: VA
  to: VA
  map:
    contacts:
    - [VA2, VA1, 2]
    - [VA2, VA3, 2]
    - [VA6, VA5, 2]
    - [VA12, VA11, 4]
    - [VA5, VA6, 2]
    - [VA3, VA4, 2]
    normalize: true
  group: VA_VA
  scale: 0.01913
- from: VA
  to: VB
  map:
    contacts:
    - [VA2, VB1, 1]
    - [VA2, VB2, 1]
    - [VA9, VB7, 1]
    - [VA9, VB8, 1]
    - [VA6, VB5, 7]
    - [VA6, VB4, 1]
    - [VA8, VB6, 1]
    - [VA12, VB11, 4]
    - [VA5, VB4, 1]
    - [VA11, VB10, 6]
    - [VA3, VB3, 3]
    - [VA3, VB2, 1]
    - [VA10, VB8, 1]
    - [VA10, VB9, 1]
    - [VA4, VB3, 8]
    - [VA4, VB4, 1]
    - [VA7, VB6, 1]
    normalize: true
  group: VA_VB
  scale: 0.01913
- from: VA
  to: VD
  map:
    contacts:
    - [VA2, VD1, 1]
    - [VA2, VD2, 27]
    - [VA9, VD10, 3]
    - [VA9, VD11, 3]
    - [VA9, VD9, 2]
    - [VA1, VD1, 3]
    - [VA6, VD6, 6]
    - [VA6, VD5, 3]
    - [VA8, VD7, 2]
    - [VA8, VD9, 3]
    - [VA8, VD8, 3]
    - [VA12, VD12, 7]
    - [VA12, VD13, 12]
    - [VA5, VD5, 9]
    - [VA11, VD11, 5]
    - [VA11, VD12, 3]
    - [VA3, VD3, 11]
    - [VA3, VD2, 3]
    - [VA10, VD10, 2]
    - [VA10, VD11, 3]
    - [VA10, VD12, 3]
    - [VA4, VD4, 8]
    - [VA7, VD6, 2]
    - [VA7, VD7, 13]
    normalize: true
  group: VA_VD
  scale: 0.01913
- from: VB
  to: MV
  map:
    contacts:
    - [VB3, MV, 42]
    - [VB1, MV, 8]
    - [VB7, MV, 24]
    - [VB11, MV, 53]
    - [VB5, MV, 34]
    - [VB6, MV, 31]
    - [VB2, MV, 43]
    - [VB4, MV, 18]
    - [VB8, MV, 24]
    - [VB9, MV, 24]
    - [VB10, MV, 37]
    normalize: true
  group: VB_MV
  scale: 0.574
- from: VB
  to: DD
  map:
    contacts:
    - [VB3, DD2, 36]
    - [VB1, DD1, 1]
    - [VB7, DD5, 29]
    - [VB7, DD4, 11]
    - [VB11, DD6, 19]
    - [VB5, DD3, 34]
    - [VB6, DD4, 32]
    - [VB2, DD1, 30]
    - [VB2, DD2, 1]
    - [VB4, DD2, 7]
    - [VB4, DD3, 13]
    - [VB8, DD5, 10]
    - [VB8, DD6, 19]
    - [VB9, DD5, 10]
    - [VB9, DD6, 19]
    - [VB10, DD6, 19]
    normalize: true
  group: VB_DD
  scale: 0.01913
- from: VB
  to: VA
  map:
    contacts:
    - [VB3, VA5, 1]
    - [VB3, VA4, 10]
    - [VB1, VA2, 2]
    - [VB1, VA1, 7]
    - [VB1, VA3, 2]
    - [VB1, VA4, 2]
    - [VB7, VA9, 1]
    - [VB7, VA10, 1]
    - [VB11, VA12, 5]
    - [VB5, VA6, 2]
    - [VB6, VA8, 2]
    - [VB6, VA7, 3]
    - [VB2, VA2, 5]
    - [VB2, VA3, 11]
    - [VB4, VA5, 1]
    - [VB4, VA4, 1]
    - [VB8, VA11, 2]
    - [VB9, VA11, 2]
    - [VB10, VA11, 3]
    normalize: true
  group: VB_VA
  scale: 0.01913
- from: VB
  to: VD
  map:
    contacts:
    - [VB3, VD3, 4]
    - [VB3, VD4, 6]
    - [VB1, VD1, 4]
    - [VB1, VD2, 2]
    - [VB7, VD9, 6]
    - [VB7, VD8, 5]
    - [VB11, VD12, 2]
    - [VB11, VD13, 22]
    - [VB5, VD6, 10]
    - [VB6, VD6, 1]
    - [VB6, VD7, 22]
    - [VB2, VD3, 4]
    - [VB2, VD2, 14]
    - [VB4, VD4, 1]
    - [VB4, VD5, 3]
    - [VB8, VD10, 6]
    - [VB8, VD9, 5]
    - [VB9, VD10, 5]
    - [VB9, VD11, 6]
    - [VB10, VD11, 7]
    - [VB10, VD12, 6]
    normalize: true
  group: VB_VD
  scale: 0.01913
- from: VA
  to: AS
  map:
    contacts:
    - [VA9, AS7, 3]
    - [VA9, AS6, 5]
    - [VA6, AS1, 13]
    - [VA6, AS2, 1]
    - [VA8, AS4, 11]
    - [VA8, AS3, 4]
    - [VA8, AS2, 1]
    - [VA8, AS5, 3]
    - [VA12, AS11, 6]
    - [VA12, AS10, 6]
    - [VA12, AS8, 2]
    - [VA12, AS9, 8]
    - [VA11, AS7, 2]
    - [VA11, AS8, 10]
    - [VA11, AS9, 1]
    - [VA10, AS10, 1]
    - [VA10, AS7, 6]
    - [VA10, AS6, 3]
    - [VA7, AS1, 1]
    - [VA7, AS3, 3]
    - [VA7, AS2, 10]
    normalize: true
  group: VA_AS
  scale: 0.01913
- from: DD
  to: DA
  map:
    contacts:
    - [DD1, DA2, 3]
    - [DD2, DA3, 2]
    - [DD3, DA5, 1]
    normalize: true
  group: DD_DA
  scale: 0.01913
- from: DD
  to: MD
  map:
    contacts:
    - [DD1, MD, 52]
    - [DD5, MD, 38]
    - [DD6, MD, 36]
    - [DD2, MD, 32]
    - [DD3, MD, 42]
    - [DD4, MD, 43]
    normalize: true
  group: DD_MD
  scale: 0.574
- from: DD
  to: VD
  map:
    contacts:
    - [DD1, VD2, 1]
    - [DD6, VD13, 3]
    - [DD2, VD3, 1]
    - [DD2, VD4, 1]
    normalize: true
  group: DD_VD
  scale: 0.01913
- from: VA
  to: DA
  map:
    contacts:
    - [VA1, DA2, 1]
    - [VA12, DA8, 9]
    - [VA12, DA9, 17]
    normalize: true
  group: VA_DA
  scale: 0.01913
- from: VB
  to: VB
  map:
    contacts:
    - [VB1, VB2, 1]
    - [VB6, VB7, 1]
    - [VB4, VB5, 1]
    normalize: true
  group: VB_VB
  scale: 0.01913
- from: VA
  to: DB
  map:
    contacts:
    - [VA12, DB7, 10]
    normalize: true
  group: VA_DB
  scale: 0.01913
- from: VD
  to: MV
  map:
    contacts:
    - [VD10, MV, 24]
    - [VD1, MV, 14]
    - [VD11, MV, 25]
    - [VD12, MV, 37]
    - [VD3, MV, 32]
    - [VD4, MV, 22]
    - [VD6, MV, 27]
    - [VD7, MV, 30]
    - [VD13, MV, 36]
    - [VD9, MV, 24]
    - [VD2, MV, 42]
    - [VD5, MV, 25]
    - [VD8, MV, 24]
    normalize: true
  group: VD_MV
  scale: 0.574
- from: VD
  to: VA
  map:
    contacts:
    - [VD10, VA10, 2]
    - [VD1, VA1, 8]
    - [VD11, VA11, 2]
    - [VD12, VA12, 13]
    - [VD12, VA11, 3]
    - [VD3, VA3, 4]
    - [VD4, VA4, 1]
    - [VD6, VA6, 3]
    - [VD7, VA7, 2]
    - [VD13, VA12, 11]
    - [VD9, VA9, 3]
    - [VD2, VA2, 12]
    - [VD5, VA6, 1]
    - [VD5, VA5, 2]
    - [VD8, VA9, 1]
    - [VD8, VA8, 2]
    normalize: true
  group: VD_VA
  scale: 0.01913
- from: VD
  to: VB
  map:
    contacts:
    - [VD10, VB9, 1]
    - [VD1, VB1, 5]
    - [VD11, VB10, 1]
    - [VD12, VB11, 1]
    - [VD3, VB3, 1]
    - [VD3, VB2, 2]
    - [VD4, VB3, 2]
    - [VD6, VB5, 1]
    - [VD7, VB7, 1]
    - [VD7, VB6, 2]
    - [VD9, VB8, 2]
    - [VD2, VB2, 4]
    - [VD5, VB1, 1]
    - [VD5, VB4, 2]
    - [VD8, VB7, 2]
    normalize: true
  group: VD_VB
  scale: 0.01913
- from: DA
  to: VA
  map:
    contacts:
    - [DA9, VA12, 1]
    - [DA9, VA11, 1]
    normalize: true
  group: DA_VA
  scale: 0.01913
- from: DD
  to: DB
  map:
    contacts:
    - [DD6, DB7, 1]
    normalize: true
  group: DD_DB
  scale: 0.01913
- from: VD
  to: DD
  map:
    contacts:
    - [VD1, DD1, 2]
    - [VD11, DD6, 2]
    - [VD12, DD6, 2]
    - [VD3, DD1, 6]
    - [VD6, DD3, 6]
    - [VD7, DD4, 1]
    - [VD13, DD6, 3]
    - [VD2, DD1, 1]
    - [VD5, DD3, 1]
    - [VD8, DD4, 5]
    normalize: true
  group: VD_DD
  scale: 0.01913
- from: VD
  to: AVA
  map:
    contacts:
    - [VD11, AVAR, 2]
    - [VD6, AVAL, 1]
    - [VD13, AVAR, 2]
    - [VD5, AVAR, 1]
    normalize: true
  group: VD_AVA
  scale: 0.01913
- from: VD
  to: VD
  map:
    contacts:
    - [VD13, VD12, 1]
    - [VD13, VD13, 2]
    normalize: true
  group: VD_VD
  scale: 0.01913
- from: VD
  to: MD
  map:
    contacts:
    - [VD13, MD, 3]
    normalize: true
  group: VD_MD
  scale: 0.574
- from: AS
  to: DA
  map:
    contacts:
    - [AS4, DA3, 2]
    - [AS1, DA1, 8]
    - [AS3, DA3, 1]
    - [AS5, DA4, 1]
    - [AS6, DA5, 1]
    normalize: true
  group: AS_DA
  scale: 0.01913
- from: AS
  to: AS
  map:
    contacts:
    - [AS1, AS1, 3]
    - [AS5, AS5, 3]
    normalize: true
  group: AS_AS
  scale: 0.01913
- from: VD
  to: AS
  map:
    contacts:
    - [VD2, AS1, 1]
    normalize: true
  group: VD_AS
  scale: 0.01913
- from: DD
  to: MV
  map:
    contacts:
    - [DD3, MV, 1]
    normalize: true
  group: DD_MV
  scale: 0.574
- from: AVB
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AVBL, AVBR, 18]
  group: AVB_AVB_gap
  scale: 0.001308
- from: AVA
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AVAR, AVBL, 3]
  group: AVA_AVB_gap
  scale: 0.001308
- from: AVB
  to: DB
  kind: electrical
  map:
    contacts:
    - [AVBL, DB7, 13]
    - [AVBL, DB3, 9]
    - [AVBL, DB4, 4]
    - [AVBL, DB5, 3]
    - [AVBL, DB6, 4]
    - [AVBR, DB7, 3]
    - [AVBR, DB2, 3]
    - [AVBR, DB3, 2]
    - [AVBR, DB4, 5]
    - [AVBR, DB1, 15]
    - [AVBR, DB5, 4]
    - [AVBR, DB6, 4]
  group: AVB_DB_gap
  scale: 0.001308
- from: AVB
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVBL, VB1, 1]
    - [AVBL, VB7, 4]
    - [AVBL, VB11, 5]
    - [AVBL, VB5, 3]
    - [AVBL, VB6, 3]
    - [AVBL, VB2, 14]
    - [AVBL, VB4, 3]
    - [AVBL, VB8, 4]
    - [AVBL, VB9, 4]
    - [AVBL, VB10, 4]
    - [AVBR, VB3, 7]
    - [AVBR, VB7, 3]
    - [AVBR, VB11, 6]
    - [AVBR, VB5, 3]
    - [AVBR, VB6, 4]
    - [AVBR, VB2, 6]
    - [AVBR, VB4, 5]
    - [AVBR, VB8, 4]
    - [AVBR, VB9, 4]
  group: AVB_VB_gap
  scale: 0.001308
- from: AS
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AS6, AVBL, 1]
    - [AS5, AVBR, 2]
    - [AS6, AVBR, 1]
  group: AS_AVB_gap
  scale: 0.001308
- from: AVA
  to: AVA
  kind: electrical
  map:
    contacts:
    - [AVAL, AVAR, 18]
  group: AVA_AVA_gap
  scale: 0.001308
- from: AVA
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVAL, DA8, 8]
    - [AVAL, DA1, 2]
    - [AVAL, DA2, 7]
    - [AVAL, DA9, 1]
    - [AVAL, DA5, 2]
    - [AVAL, DA3, 6]
    - [AVAL, DA4, 2]
    - [AVAL, DA6, 4]
    - [AVAL, DA7, 10]
    - [AVAR, DA8, 5]
    - [AVAR, DA1, 9]
    - [AVAR, DA2, 3]
    - [AVAR, DA9, 4]
    - [AVAR, DA5, 5]
    - [AVAR, DA3, 7]
    - [AVAR, DA4, 2]
    - [AVAR, DA6, 4]
  group: AVA_DA_gap
  scale: 0.001308
- from: AVA
  to: VA
  kind: electrical
  map:
    contacts:
    - [AVAL, VA2, 13]
    - [AVAL, VA9, 5]
    - [AVAL, VA1, 5]
    - [AVAL, VA6, 13]
    - [AVAL, VA8, 2]
    - [AVAL, VA11, 2]
    - [AVAL, VA3, 6]
    - [AVAL, VA10, 6]
    - [AVAL, VA4, 6]
    - [AVAL, VA7, 2]
    - [AVAR, VA9, 5]
    - [AVAR, VA1, 7]
    - [AVAR, VA8, 2]
    - [AVAR, VA12, 3]
    - [AVAR, VA5, 5]
    - [AVAR, VA11, 16]
    - [AVAR, VA3, 3]
    - [AVAR, VA10, 4]
    - [AVAR, VA4, 3]
    - [AVAR, VA7, 5]
  group: AVA_VA_gap
  scale: 0.001308
- from: AVA
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVAL, VB11, 2]
  group: AVA_VB_gap
  scale: 0.001308
- from: AS
  to: AVA
  kind: electrical
  map:
    contacts:
    - [AS10, AVAL, 5]
    - [AS10, AVAR, 2]
    - [AS3, AVAR, 1]
    - [AS5, AVAR, 3]
    - [AS6, AVAR, 2]
  group: AS_AVA_gap
  scale: 0.001308
- from: AVA
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVAR, VD11, 1]
  group: AVA_VD_gap
  scale: 0.001308
- from: AS
  to: DA
  kind: electrical
  map:
    contacts:
    - [AS11, DA8, 1]
    - [AS3, DA2, 1]
    - [AS2, DA2, 2]
    - [AS6, DA5, 5]
    - [AS10, DA7, 1]
    - [AS4, DA3, 4]
  group: AS_DA_gap
  scale: 0.001308
- from: DA
  to: VA
  kind: electrical
  map:
    contacts:
    - [DA8, VA12, 6]
    - [DA8, VA10, 2]
    - [DA3, VA2, 1]
    - [DA2, VA1, 9]
    - [DA2, VA5, 3]
    - [DA3, VA6, 1]
    - [DA9, VA12, 1]
    - [DA9, VA11, 3]
    - [DA4, VA3, 1]
  group: DA_VA_gap
  scale: 0.001308
- from: DA
  to: DA
  kind: electrical
  map:
    contacts:
    - [DA8, DA9, 15]
    - [DA7, DA8, 1]
    - [DA1, DA2, 1]
    - [DA2, DA5, 1]
    - [DA3, DA5, 1]
    - [DA3, DA4, 1]
  group: DA_DA_gap
  scale: 0.001308
- from: DA
  to: DD
  kind: electrical
  map:
    contacts:
    - [DA8, DD6, 2]
  group: DA_DD_gap
  scale: 0.001308
- from: AS
  to: DB
  kind: electrical
  map:
    contacts:
    - [AS10, DB7, 1]
  group: AS_DB_gap
  scale: 0.001308
- from: DB
  to: VA
  kind: electrical
  map:
    contacts:
    - [DB7, VA10, 1]
  group: DB_VA_gap
  scale: 0.001308
- from: DB
  to: DB
  kind: electrical
  map:
    contacts:
    - [DB6, DB7, 5]
    - [DB2, DB3, 14]
    - [DB1, DB2, 5]
    - [DB3, DB4, 1]
    - [DB4, DB5, 5]
    - [DB5, DB6, 5]
  group: DB_DB_gap
  scale: 0.001308
- from: AS
  to: VB
  kind: electrical
  map:
    contacts:
    - [AS11, VB11, 1]
  group: AS_VB_gap
  scale: 0.001308
- from: VA
  to: VA
  kind: electrical
  map:
    contacts:
    - [VA2, VA6, 1]
    - [VA11, VA12, 1]
    - [VA4, VA7, 1]
  group: VA_VA_gap
  scale: 0.001308
- from: VA
  to: VD
  kind: electrical
  map:
    contacts:
    - [VA2, VD2, 1]
    - [VA12, VD12, 8]
    - [VA12, VD13, 6]
    - [VA3, VD3, 1]
  group: VA_VD_gap
  scale: 0.001308
- from: VB
  to: VB
  kind: electrical
  map:
    contacts:
    - [VB2, VB3, 10]
    - [VB3, VB4, 1]
    - [VB1, VB2, 2]
    - [VB6, VB7, 5]
    - [VB2, VB7, 1]
    - [VB7, VB8, 5]
    - [VB5, VB6, 5]
    - [VB4, VB5, 1]
    - [VB2, VB4, 1]
    - [VB8, VB9, 5]
    - [VB10, VB9, 5]
  group: VB_VB_gap
  scale: 0.001308
- from: DB
  to: VB
  kind: electrical
  map:
    contacts:
    - [DB1, VB3, 5]
    - [DB2, VB1, 1]
    - [DB2, VB4, 1]
    - [DB3, VB6, 1]
    - [DB4, VB7, 1]
  group: DB_VB_gap
  scale: 0.001308
- from: VA
  to: VB
  kind: electrical
  map:
    contacts:
    - [VA4, VB3, 1]
    - [VA9, VB8, 3]
    - [VA12, VB11, 7]
    - [VA11, VB10, 3]
  group: VA_VB_gap
  scale: 0.001308
- from: DD
  to: VD
  kind: electrical
  map:
    contacts:
    - [DD1, VD1, 1]
    - [DD1, VD3, 4]
    - [DD1, VD2, 3]
    - [DD5, VD10, 2]
    - [DD5, VD11, 1]
    - [DD5, VD9, 1]
    - [DD6, VD11, 3]
    - [DD6, VD12, 14]
    - [DD6, VD13, 2]
    - [DD2, VD3, 1]
    - [DD2, VD4, 2]
    - [DD2, VD5, 1]
    - [DD3, VD6, 2]
    - [DD3, VD7, 1]
    - [DD4, VD7, 1]
    - [DD4, VD9, 1]
    - [DD3, VD5, 1]
    - [DD4, VD8, 2]
  group: DD_VD_gap
  scale: 0.001308
- from: DD
  to: DD
  kind: electrical
  map:
    contacts:
    - [DD1, DD2, 6]
    - [DD5, DD6, 3]
    - [DD4, DD5, 3]
    - [DD2, DD3, 2]
    - [DD3, DD4, 3]
  group: DD_DD_gap
  scale: 0.001308
- from: DB
  to: DD
  kind: electrical
  map:
    contacts:
    - [DB3, DD3, 1]
    - [DB4, DD3, 1]
  group: DB_DD_gap
  scale: 0.001308
- from: DD
  to: VA
  kind: electrical
  map:
    contacts:
    - [DD6, VA12, 7]
  group: DD_VA_gap
  scale: 0.001308
- from: AS
  to: VA
  kind: electrical
  map:
    contacts:
    - [AS10, VA12, 3]
    - [AS1, VA5, 3]
    - [AS1, VA3, 3]
    - [AS2, VA3, 2]
    - [AS2, VA4, 9]
  group: AS_VA_gap
  scale: 0.001308
- from: DA
  to: VB
  kind: electrical
  map:
    contacts:
    - [DA9, VB11, 1]
  group: DA_VB_gap
  scale: 0.001308
- from: VB
  to: VD
  kind: electrical
  map:
    contacts:
    - [VB11, VD12, 1]
    - [VB10, VD11, 1]
    - [VB10, VD12, 1]
  group: VB_VD_gap
  scale: 0.001308
- from: VD
  to: VD
  kind: electrical
  map:
    contacts:
    - [VD10, VD11, 6]
    - [VD10, VD9, 6]
    - [VD1, VD2, 4]
    - [VD11, VD12, 6]
    - [VD12, VD13, 6]
    - [VD3, VD4, 6]
    - [VD2, VD3, 7]
    - [VD4, VD5, 1]
    - [VD6, VD7, 15]
    - [VD5, VD6, 10]
    - [VD7, VD8, 6]
    - [VD8, VD9, 6]
  group: VD_VD_gap
  scale: 0.001308
- from: DA
  to: VD
  kind: electrical
  map:
    contacts:
    - [DA9, VD13, 2]
  group: DA_VD_gap
  scale: 0.001308
- from: DA
  to: DB
  kind: electrical
  map:
    contacts:
    - [DA6, DB1, 1]
  group: DA_DB_gap
  scale: 0.001308
- {from: q, to: q_d, weight: 1, note: 'dorsal stretch = clamp(q, 0, 1)'}
- {from: q, to: q_v, weight: -1, note: 'ventral stretch = clamp(-q, 0, 1)'}
- {from: q_d, to: DB, map: previous, group: prop_DB, note: 'NCAP proprioception: a bend travels down the body'}
- {from: osc_d, to: DB, map: head, group: osc_DB, module: head_oscillators, note: starts the wave at the head}
- {from: q_v, to: VB, map: previous, group: prop_VB, note: 'NCAP proprioception: a bend travels down the body'}
- {from: osc_v, to: VB, map: head, group: osc_VB, module: head_oscillators, note: starts the wave at the head}
- {from: MD, to: torque, weight: 1}
- {from: MV, to: torque, weight: -1}
