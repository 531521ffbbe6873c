# Imported by ncap-import from cect Cook2019HermReader.json. Edit freely; re-import to refresh from data.
# command: ncap-import cook2019 --cells '[A-Z]*' --exclude 'CEPsh*,GLR*' -o celegans_cook2019.yaml
# selection: [A-Z]* minus CEPsh*, GLR*
# 302 neurons and 95 muscles in 138 classes; 2075 chemical and 658 electrical class pairs from data
# class rules: ^(?P<class>AS|DA|DB|DD|VA|VB|VC|VD)(?P<index>\d+)$; ^(?P<class>M[DV])[LR](?P<index>\d+)$; then L/R pairs
# sharing: factorised (auto), folds dv; gains from 133 classes outside AVB, DB, VB start at +-0.25
# signs: GABA inhibitory, Acetylcholine excitatory, Glutamate excitatory
name: celegans_cook2019
description: 'Wiring from cect Cook2019HermReader.json: the cells matching [A-Z]*, grouped into classes, their chemical
  synapses weighted by synapse count x a presynaptic times a postsynaptic class''s gain (factorised sharing) and
  signed by the presynaptic transmitter (GABA inhibitory, Acetylcholine excitatory, Glutamate excitatory), gap junctions
  as conductances (on). Leaky neurons (tau 0.003 s, 10 substeps a control step), graded; body-wall muscles per joint,
  torque = MD - MV; NCAP proprioception onto DB (dorsal), VB (ventral); tonic drive: AVB. Left out: 101 gap junctions
  onto muscles.'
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
  I1:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [I1L, I1R]
  I2:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [I2L, I2R]
  I3:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [I3]
  I5:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [I5]
  I6:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [I6]
  M2:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [M2L, M2R]
  M3:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [M3L, M3R]
  MC:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [MCL, MCR]
  MI:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [MI]
  NSM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [NSML, NSMR]
  M1:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [M1]
  I4:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [I4]
  M4:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [M4]
  M5:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [M5]
  RIP:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIPL, RIPR]
  ASI:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ASIL, ASIR]
  AWA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AWAL, AWAR]
  ASG:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ASGL, ASGR]
  ASE:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ASEL, ASER]
  ADF:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ADFL, ADFR]
  AWC:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AWCL, AWCR]
  ASK:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ASKL, ASKR]
  CEPV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [CEPVL, CEPVR]
  AIY:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AIYL, AIYR]
  AIA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AIAL, AIAR]
  AIZ:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AIZL, AIZR]
  RIB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIBL, RIBR]
  AIB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AIBL, AIBR]
  SAAV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SAAVL, SAAVR]
  RIA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIAL, RIAR]
  RMF:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMFL, RMFR]
  ASH:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ASHL, ASHR]
  ADL:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ADLL, ADLR]
  ASJ:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ASJL, ASJR]
  CEPD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [CEPDL, CEPDR]
  ALA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [ALA]
  PVQ:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PVQL, PVQR]
  HSN:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [HSNL, HSNR]
  AWB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AWBL, AWBR]
  AFD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AFDL, AFDR]
  ADA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ADAL, ADAR]
  RIR:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [RIR]
  AUA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AUAL, AUAR]
  RIF:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIFL, RIFR]
  RIG:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIGL, RIGR]
  AIN:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AINL, AINR]
  AVH:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVHL, AVHR]
  AVB:
    role: hidden
    activation: graded
    tau: 0.003
    rest: 1.0
    doc: 2 cells, tonic drive
    cells: [AVBL, AVBR]
  SMBD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SMBDL, SMBDR]
  SMBV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SMBVL, SMBVR]
  URYV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [URYVL, URYVR]
  OLQV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [OLQVL, OLQVR]
  AIM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AIML, AIMR]
  IL2:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [IL2L, IL2R]
  OLL:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [OLLL, OLLR]
  URX:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [URXL, URXR]
  RIV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIVL, RIVR]
  SMDV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SMDVL, SMDVR]
  BAG:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [BAGL, BAGR]
  RIH:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [RIH]
  PVP:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PVPL, PVPR]
  AVA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVAL, AVAR]
  AVF:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVFL, AVFR]
  AVD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVDL, AVDR]
  RIM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RIML, RIMR]
  RMG:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMGL, RMGR]
  AVE:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVEL, AVER]
  PVC:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PVCL, PVCR]
  AVJ:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVJL, AVJR]
  URB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [URBL, URBR]
  RIC:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RICL, RICR]
  SIBV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SIBVL, SIBVR]
  RID:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [RID]
  URAV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [URAVL, URAVR]
  AQR:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [AQR]
  IL1D:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [IL1DL, IL1DR]
  ALM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ALML, ALMR]
  RMDD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMDDL, RMDDR]
  RMD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMDL, RMDR]
  SIAD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SIADL, SIADR]
  SIAV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SIAVL, SIAVR]
  ALN:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ALNL, ALNR]
  RMH:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMHL, RMHR]
  ADE:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [ADEL, ADER]
  SMDD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SMDDL, SMDDR]
  PLN:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PLNL, PLNR]
  SAAD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SAADL, SAADR]
  RMDV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMDVL, RMDVR]
  SDQ:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SDQL, SDQR]
  FLP:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [FLPL, FLPR]
  DVA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [DVA]
  RIS:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [RIS]
  PVR:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [PVR]
  PQR:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [PQR]
  PHB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PHBL, PHBR]
  LUA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [LUAL, LUAR]
  PVN:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PVNL, PVNR]
  AVG:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [AVG]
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
  BDU:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [BDUL, BDUR]
  AVM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [AVM]
  AVK:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [AVKL, AVKR]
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
  PVM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [PVM]
  PDE:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PDEL, PDER]
  PLM:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PLML, PLMR]
  DD:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 6 cells
    cells: {DD1: 0.102, DD2: 0.272, DD3: 0.407, DD4: 0.614, DD5: 0.815, DD6: 1.0}
  URYD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [URYDL, URYDR]
  SABD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [SABD]
  PVD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PVDL, PVDR]
  VD:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 13 cells
    cells: {VD1: 0.041, VD2: 0.106, VD3: 0.248, VD4: 0.345, VD5: 0.377, VD6: 0.454, VD7: 0.514, VD8: 0.603, VD9: 0.724,
      VD10: 0.785, VD11: 0.844, VD12: 0.892, VD13: 0.933}
  IL1:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [IL1L, IL1R]
  AVL:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [AVL]
  RME:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [RMEL, RMER]
  SIBD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SIBDL, SIBDR]
  PHA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PHAL, PHAR]
  PVT:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [PVT]
  PHC:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PHCL, PHCR]
  IL2D:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [IL2DL, IL2DR]
  OLQD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [OLQDL, OLQDR]
  URAD:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [URADL, URADR]
  RMED:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [RMED]
  RMEV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [RMEV]
  IL2V:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [IL2VL, IL2VR]
  IL1V:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [IL1VL, IL1VR]
  DVC:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [DVC]
  CAN:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [CANL, CANR]
  VC:
    role: hidden
    per: joint
    activation: graded
    tau: 0.003
    doc: 6 cells
    cells: {VC1: 0.24, VC2: 0.261, VC3: 0.435, VC4: 0.573, VC5: 0.525, VC6: 0.67}
  DVB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [DVB]
  PVW:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [PVWL, PVWR]
  PDB:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [PDB]
  PDA:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 1 cell
    cells: [PDA]
  SABV:
    role: hidden
    activation: graded
    tau: 0.003
    doc: 2 cells
    cells: [SABVL, SABVR]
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
  out_I1: {sign: excitatory, init: 0.25, doc: I1's presynaptic gain, rule: presynaptic class}
  in_I2: {sign: positive, init: 1.0, doc: I2's postsynaptic gain, rule: postsynaptic class}
  in_I3: {sign: positive, init: 1.0, doc: I3's postsynaptic gain, rule: postsynaptic class}
  in_I5: {sign: positive, init: 1.0, doc: I5's postsynaptic gain, rule: postsynaptic class}
  in_I6: {sign: positive, init: 1.0, doc: I6's postsynaptic gain, rule: postsynaptic class}
  in_M2: {sign: positive, init: 1.0, doc: M2's postsynaptic gain, rule: postsynaptic class}
  in_M3: {sign: positive, init: 1.0, doc: M3's postsynaptic gain, rule: postsynaptic class}
  in_MC: {sign: positive, init: 1.0, doc: MC's postsynaptic gain, rule: postsynaptic class}
  in_MI: {sign: positive, init: 1.0, doc: MI's postsynaptic gain, rule: postsynaptic class}
  in_NSM: {sign: positive, init: 1.0, doc: NSM's postsynaptic gain, rule: postsynaptic class}
  out_I2: {sign: excitatory, init: 0.25, doc: I2's presynaptic gain, rule: presynaptic class}
  in_I1: {sign: positive, init: 1.0, doc: I1's postsynaptic gain, rule: postsynaptic class}
  in_M1: {sign: positive, init: 1.0, doc: M1's postsynaptic gain, rule: postsynaptic class}
  in_I4: {sign: positive, init: 1.0, doc: I4's postsynaptic gain, rule: postsynaptic class}
  in_M4: {sign: positive, init: 1.0, doc: M4's postsynaptic gain, rule: postsynaptic class}
  out_I3: {sign: excitatory, init: 0.25, doc: I3's presynaptic gain, rule: presynaptic class}
  out_I5: {sign: excitatory, init: 0.25, doc: I5's presynaptic gain, rule: presynaptic class}
  in_M5: {sign: positive, init: 1.0, doc: M5's postsynaptic gain, rule: postsynaptic class}
  out_I6: {sign: unsigned, init: 0.25, doc: I6's presynaptic gain, rule: presynaptic class}
  out_M2: {sign: excitatory, init: 0.25, doc: M2's presynaptic gain, rule: presynaptic class}
  out_M3: {sign: excitatory, init: 0.25, doc: M3's presynaptic gain, rule: presynaptic class}
  out_MI: {sign: excitatory, init: 0.25, doc: MI's presynaptic gain, rule: presynaptic class}
  out_NSM: {sign: unsigned, init: 0.25, doc: NSM's presynaptic gain, rule: presynaptic class}
  out_M1: {sign: excitatory, init: 0.25, doc: M1's presynaptic gain, rule: presynaptic class}
  in_RIP: {sign: positive, init: 1.0, doc: RIP's postsynaptic gain, rule: postsynaptic class}
  out_I4: {sign: excitatory, init: 0.25, doc: I4's presynaptic gain, rule: presynaptic class}
  out_M4: {sign: excitatory, init: 0.25, doc: M4's presynaptic gain, rule: presynaptic class}
  out_M5: {sign: excitatory, init: 0.25, doc: M5's presynaptic gain, rule: presynaptic class}
  out_RIP: {sign: excitatory, init: 0.25, doc: RIP's presynaptic gain, rule: presynaptic class}
  in_ADF: {sign: positive, init: 1.0, doc: ADF's postsynaptic gain, rule: postsynaptic class}
  in_BAG: {sign: positive, init: 1.0, doc: BAG's postsynaptic gain, rule: postsynaptic class}
  in_RIH: {sign: positive, init: 1.0, doc: RIH's postsynaptic gain, rule: postsynaptic class}
  in_OLQ: {sign: positive, init: 1.0, doc: OLQ's postsynaptic gain, rule: postsynaptic class}
  in_OLL: {sign: positive, init: 1.0, doc: OLL's postsynaptic gain, rule: postsynaptic class}
  out_ASI: {sign: unsigned, init: 0.25, doc: ASI's presynaptic gain, rule: presynaptic class}
  in_AWA: {sign: positive, init: 1.0, doc: AWA's postsynaptic gain, rule: postsynaptic class}
  in_ASG: {sign: positive, init: 1.0, doc: ASG's postsynaptic gain, rule: postsynaptic class}
  in_ASE: {sign: positive, init: 1.0, doc: ASE's postsynaptic gain, rule: postsynaptic class}
  in_AWC: {sign: positive, init: 1.0, doc: AWC's postsynaptic gain, rule: postsynaptic class}
  in_ASK: {sign: positive, init: 1.0, doc: ASK's postsynaptic gain, rule: postsynaptic class}
  in_CEP: {sign: positive, init: 1.0, doc: CEP's postsynaptic gain, rule: postsynaptic class}
  in_AIY: {sign: positive, init: 1.0, doc: AIY's postsynaptic gain, rule: postsynaptic class}
  in_AIA: {sign: positive, init: 1.0, doc: AIA's postsynaptic gain, rule: postsynaptic class}
  in_AIZ: {sign: positive, init: 1.0, doc: AIZ's postsynaptic gain, rule: postsynaptic class}
  in_RIB: {sign: positive, init: 1.0, doc: RIB's postsynaptic gain, rule: postsynaptic class}
  in_AIB: {sign: positive, init: 1.0, doc: AIB's postsynaptic gain, rule: postsynaptic class}
  in_SAA: {sign: positive, init: 1.0, doc: SAA's postsynaptic gain, rule: postsynaptic class}
  in_RIA: {sign: positive, init: 1.0, doc: RIA's postsynaptic gain, rule: postsynaptic class}
  in_RMF: {sign: positive, init: 1.0, doc: RMF's postsynaptic gain, rule: postsynaptic class}
  out_AWA: {sign: excitatory, init: 0.25, doc: AWA's presynaptic gain, rule: presynaptic class}
  in_ASI: {sign: positive, init: 1.0, doc: ASI's postsynaptic gain, rule: postsynaptic class}
  in_AWB: {sign: positive, init: 1.0, doc: AWB's postsynaptic gain, rule: postsynaptic class}
  in_AFD: {sign: positive, init: 1.0, doc: AFD's postsynaptic gain, rule: postsynaptic class}
  in_RIR: {sign: positive, init: 1.0, doc: RIR's postsynaptic gain, rule: postsynaptic class}
  in_AUA: {sign: positive, init: 1.0, doc: AUA's postsynaptic gain, rule: postsynaptic class}
  in_RIF: {sign: positive, init: 1.0, doc: RIF's postsynaptic gain, rule: postsynaptic class}
  in_RIG: {sign: positive, init: 1.0, doc: RIG's postsynaptic gain, rule: postsynaptic class}
  out_ASG: {sign: excitatory, init: 0.25, doc: ASG's presynaptic gain, rule: presynaptic class}
  in_AIN: {sign: positive, init: 1.0, doc: AIN's postsynaptic gain, rule: postsynaptic class}
  out_ASE: {sign: excitatory, init: 0.25, doc: ASE's presynaptic gain, rule: presynaptic class}
  in_ASH: {sign: positive, init: 1.0, doc: ASH's postsynaptic gain, rule: postsynaptic class}
  in_ADL: {sign: positive, init: 1.0, doc: ADL's postsynaptic gain, rule: postsynaptic class}
  out_ADF: {sign: excitatory, init: 0.25, doc: ADF's presynaptic gain, rule: presynaptic class}
  in_ADA: {sign: positive, init: 1.0, doc: ADA's postsynaptic gain, rule: postsynaptic class}
  in_SMB: {sign: positive, init: 1.0, doc: SMB's postsynaptic gain, rule: postsynaptic class}
  in_URX: {sign: positive, init: 1.0, doc: URX's postsynaptic gain, rule: postsynaptic class}
  in_RIV: {sign: positive, init: 1.0, doc: RIV's postsynaptic gain, rule: postsynaptic class}
  in_SMD: {sign: positive, init: 1.0, doc: SMD's postsynaptic gain, rule: postsynaptic class}
  out_AWC: {sign: excitatory, init: 0.25, doc: AWC's presynaptic gain, rule: presynaptic class}
  in_AVA: {sign: positive, init: 1.0, doc: AVA's postsynaptic gain, rule: postsynaptic class}
  in_IL2: {sign: positive, init: 1.0, doc: IL2's postsynaptic gain, rule: postsynaptic class}
  out_ASK: {sign: excitatory, init: 0.25, doc: ASK's presynaptic gain, rule: presynaptic class}
  in_ASJ: {sign: positive, init: 1.0, doc: ASJ's postsynaptic gain, rule: postsynaptic class}
  in_AIM: {sign: positive, init: 1.0, doc: AIM's postsynaptic gain, rule: postsynaptic class}
  out_CEP: {sign: unsigned, init: 0.25, doc: CEP's presynaptic gain, rule: presynaptic class}
  in_URY: {sign: positive, init: 1.0, doc: URY's postsynaptic gain, rule: postsynaptic class}
  in_RIC: {sign: positive, init: 1.0, doc: RIC's postsynaptic gain, rule: postsynaptic class}
  in_AVE: {sign: positive, init: 1.0, doc: AVE's postsynaptic gain, rule: postsynaptic class}
  in_URA: {sign: positive, init: 1.0, doc: URA's postsynaptic gain, rule: postsynaptic class}
  in_SIA: {sign: positive, init: 1.0, doc: SIA's postsynaptic gain, rule: postsynaptic class}
  in_RMD_dv: {sign: positive, init: 1.0, doc: RMD_dv's postsynaptic gain, rule: postsynaptic class}
  in_RMH: {sign: positive, init: 1.0, doc: RMH's postsynaptic gain, rule: postsynaptic class}
  in_IL2_dv: {sign: positive, init: 1.0, doc: IL2_dv's postsynaptic gain, rule: postsynaptic class}
  in_IL1_dv: {sign: positive, init: 1.0, doc: IL1_dv's postsynaptic gain, rule: postsynaptic class}
  in_M: {sign: positive, init: 1.0, doc: M's postsynaptic gain, rule: postsynaptic class}
  out_AIY: {sign: excitatory, init: 0.25, doc: AIY's presynaptic gain, rule: presynaptic class}
  in_HSN: {sign: positive, init: 1.0, doc: HSN's postsynaptic gain, rule: postsynaptic class}
  out_AIA: {sign: excitatory, init: 0.25, doc: AIA's presynaptic gain, rule: presynaptic class}
  in_PVQ: {sign: positive, init: 1.0, doc: PVQ's postsynaptic gain, rule: postsynaptic class}
  in_RMG: {sign: positive, init: 1.0, doc: RMG's postsynaptic gain, rule: postsynaptic class}
  out_AIZ: {sign: excitatory, init: 0.25, doc: AIZ's presynaptic gain, rule: presynaptic class}
  in_RIM: {sign: positive, init: 1.0, doc: RIM's postsynaptic gain, rule: postsynaptic class}
  in_DVA: {sign: positive, init: 1.0, doc: DVA's postsynaptic gain, rule: postsynaptic class}
  in_B: {sign: positive, init: 1.0, doc: B's postsynaptic gain, rule: postsynaptic class}
  in_AVK: {sign: positive, init: 1.0, doc: AVK's postsynaptic gain, rule: postsynaptic class}
  out_RIB: {sign: inhibitory, init: -0.25, doc: RIB's presynaptic gain, rule: presynaptic class}
  in_AVB: {sign: positive, init: 1.0, doc: AVB's postsynaptic gain, rule: postsynaptic class}
  in_AVD: {sign: positive, init: 1.0, doc: AVD's postsynaptic gain, rule: postsynaptic class}
  in_RMD: {sign: positive, init: 1.0, doc: RMD's postsynaptic gain, rule: postsynaptic class}
  in_RIS: {sign: positive, init: 1.0, doc: RIS's postsynaptic gain, rule: postsynaptic class}
  in_DVC: {sign: positive, init: 1.0, doc: DVC's postsynaptic gain, rule: postsynaptic class}
  out_AIB: {sign: excitatory, init: 0.25, doc: AIB's presynaptic gain, rule: presynaptic class}
  in_FLP: {sign: positive, init: 1.0, doc: FLP's postsynaptic gain, rule: postsynaptic class}
  in_SIB: {sign: positive, init: 1.0, doc: SIB's postsynaptic gain, rule: postsynaptic class}
  out_SAA: {sign: excitatory, init: 0.25, doc: SAA's presynaptic gain, rule: presynaptic class}
  in_SAB: {sign: positive, init: 1.0, doc: SAB's postsynaptic gain, rule: postsynaptic class}
  out_RIA: {sign: excitatory, init: 0.25, doc: RIA's presynaptic gain, rule: presynaptic class}
  in_AQR: {sign: positive, init: 1.0, doc: AQR's postsynaptic gain, rule: postsynaptic class}
  out_RMF: {sign: excitatory, init: 0.25, doc: RMF's presynaptic gain, rule: presynaptic class}
  in_PVT: {sign: positive, init: 1.0, doc: PVT's postsynaptic gain, rule: postsynaptic class}
  out_ASH: {sign: excitatory, init: 0.25, doc: ASH's presynaptic gain, rule: presynaptic class}
  in_AVH: {sign: positive, init: 1.0, doc: AVH's postsynaptic gain, rule: postsynaptic class}
  in_PVP: {sign: positive, init: 1.0, doc: PVP's postsynaptic gain, rule: postsynaptic class}
  in_PVC: {sign: positive, init: 1.0, doc: PVC's postsynaptic gain, rule: postsynaptic class}
  out_ADL: {sign: excitatory, init: 0.25, doc: ADL's presynaptic gain, rule: presynaptic class}
  in_AVJ: {sign: positive, init: 1.0, doc: AVJ's postsynaptic gain, rule: postsynaptic class}
  in_URB: {sign: positive, init: 1.0, doc: URB's postsynaptic gain, rule: postsynaptic class}
  out_ASJ: {sign: excitatory, init: 0.25, doc: ASJ's presynaptic gain, rule: presynaptic class}
  in_ALA: {sign: positive, init: 1.0, doc: ALA's postsynaptic gain, rule: postsynaptic class}
  in_ALM: {sign: positive, init: 1.0, doc: ALM's postsynaptic gain, rule: postsynaptic class}
  out_ALA: {sign: inhibitory, init: -0.25, doc: ALA's presynaptic gain, rule: presynaptic class}
  in_PVD: {sign: positive, init: 1.0, doc: PVD's postsynaptic gain, rule: postsynaptic class}
  in_CAN: {sign: positive, init: 1.0, doc: CAN's postsynaptic gain, rule: postsynaptic class}
  out_PVQ: {sign: unsigned, init: 0.25, doc: PVQ's presynaptic gain, rule: presynaptic class}
  in_A: {sign: positive, init: 1.0, doc: A's postsynaptic gain, rule: postsynaptic class}
  in_D: {sign: positive, init: 1.0, doc: D's postsynaptic gain, rule: postsynaptic class}
  out_HSN: {sign: excitatory, init: 0.25, doc: HSN's presynaptic gain, rule: presynaptic class}
  in_AVF: {sign: positive, init: 1.0, doc: AVF's postsynaptic gain, rule: postsynaptic class}
  in_VC: {sign: positive, init: 1.0, doc: VC's postsynaptic gain, rule: postsynaptic class}
  in_BDU: {sign: positive, init: 1.0, doc: BDU's postsynaptic gain, rule: postsynaptic class}
  in_PVN: {sign: positive, init: 1.0, doc: PVN's postsynaptic gain, rule: postsynaptic class}
  in_AS: {sign: positive, init: 1.0, doc: AS's postsynaptic gain, rule: postsynaptic class}
  in_AVL: {sign: positive, init: 1.0, doc: AVL's postsynaptic gain, rule: postsynaptic class}
  out_AWB: {sign: excitatory, init: 0.25, doc: AWB's presynaptic gain, rule: presynaptic class}
  out_AFD: {sign: excitatory, init: 0.25, doc: AFD's presynaptic gain, rule: presynaptic class}
  out_ADA: {sign: excitatory, init: 0.25, doc: ADA's presynaptic gain, rule: presynaptic class}
  out_RIR: {sign: unsigned, init: 0.25, doc: RIR's presynaptic gain, rule: presynaptic class}
  out_AUA: {sign: unsigned, init: 0.25, doc: AUA's presynaptic gain, rule: presynaptic class}
  out_RIF: {sign: excitatory, init: 0.25, doc: RIF's presynaptic gain, rule: presynaptic class}
  out_RIG: {sign: excitatory, init: 0.25, doc: RIG's presynaptic gain, rule: presynaptic class}
  in_ALN: {sign: positive, init: 1.0, doc: ALN's postsynaptic gain, rule: postsynaptic class}
  out_AIN: {sign: excitatory, init: 0.25, doc: AIN's presynaptic gain, rule: presynaptic class}
  in_RID: {sign: positive, init: 1.0, doc: RID's postsynaptic gain, rule: postsynaptic class}
  out_AVH: {sign: unsigned, init: 0.25, doc: AVH's presynaptic gain, rule: presynaptic class}
  in_AVG: {sign: positive, init: 1.0, doc: AVG's postsynaptic gain, rule: postsynaptic class}
  out_AVB: {sign: excitatory, init: 1.0, doc: AVB's presynaptic gain, rule: presynaptic class}
  in_SDQ: {sign: positive, init: 1.0, doc: SDQ's postsynaptic gain, rule: postsynaptic class}
  out_SMB: {sign: excitatory, init: 0.25, doc: SMB's presynaptic gain, rule: presynaptic class}
  in_RME_dv: {sign: positive, init: 1.0, doc: RME_dv's postsynaptic gain, rule: postsynaptic class}
  in_PLN: {sign: positive, init: 1.0, doc: PLN's postsynaptic gain, rule: postsynaptic class}
  out_URY: {sign: excitatory, init: 0.25, doc: URY's presynaptic gain, rule: presynaptic class}
  out_OLQ: {sign: excitatory, init: 0.25, doc: OLQ's presynaptic gain, rule: presynaptic class}
  in_RME: {sign: positive, init: 1.0, doc: RME's postsynaptic gain, rule: postsynaptic class}
  out_AIM: {sign: excitatory, init: 0.25, doc: AIM's presynaptic gain, rule: presynaptic class}
  in_IL1: {sign: positive, init: 1.0, doc: IL1's postsynaptic gain, rule: postsynaptic class}
  out_IL2: {sign: excitatory, init: 0.25, doc: IL2's presynaptic gain, rule: presynaptic class}
  in_ADE: {sign: positive, init: 1.0, doc: ADE's postsynaptic gain, rule: postsynaptic class}
  out_OLL: {sign: excitatory, init: 0.25, doc: OLL's presynaptic gain, rule: presynaptic class}
  out_URX: {sign: excitatory, init: 0.25, doc: URX's presynaptic gain, rule: presynaptic class}
  out_RIV: {sign: excitatory, init: 0.25, doc: RIV's presynaptic gain, rule: presynaptic class}
  out_SMD: {sign: unsigned, init: 0.25, doc: SMD's presynaptic gain, rule: presynaptic class}
  in_PVR: {sign: positive, init: 1.0, doc: PVR's postsynaptic gain, rule: postsynaptic class}
  out_BAG: {sign: excitatory, init: 0.25, doc: BAG's presynaptic gain, rule: presynaptic class}
  out_RIH: {sign: excitatory, init: 0.25, doc: RIH's presynaptic gain, rule: presynaptic class}
  out_PVP: {sign: excitatory, init: 0.25, doc: PVP's presynaptic gain, rule: presynaptic class}
  out_AVA: {sign: excitatory, init: 0.25, doc: AVA's presynaptic gain, rule: presynaptic class}
  in_LUA: {sign: positive, init: 1.0, doc: LUA's postsynaptic gain, rule: postsynaptic class}
  out_AVF: {sign: unsigned, init: 0.25, doc: AVF's presynaptic gain, rule: presynaptic class}
  in_PDE: {sign: positive, init: 1.0, doc: PDE's postsynaptic gain, rule: postsynaptic class}
  in_DVB: {sign: positive, init: 1.0, doc: DVB's postsynaptic gain, rule: postsynaptic class}
  out_AVD: {sign: excitatory, init: 0.25, doc: AVD's presynaptic gain, rule: presynaptic class}
  in_PQR: {sign: positive, init: 1.0, doc: PQR's postsynaptic gain, rule: postsynaptic class}
  out_RIM: {sign: unsigned, init: 0.25, doc: RIM's presynaptic gain, rule: presynaptic class}
  out_RMG: {sign: unsigned, init: 0.25, doc: RMG's presynaptic gain, rule: presynaptic class}
  out_AVE: {sign: excitatory, init: 0.25, doc: AVE's presynaptic gain, rule: presynaptic class}
  out_PVC: {sign: excitatory, init: 0.25, doc: PVC's presynaptic gain, rule: presynaptic class}
  out_AVJ: {sign: inhibitory, init: -0.25, doc: AVJ's presynaptic gain, rule: presynaptic class}
  in_AVM: {sign: positive, init: 1.0, doc: AVM's postsynaptic gain, rule: postsynaptic class}
  out_URB: {sign: excitatory, init: 0.25, doc: URB's presynaptic gain, rule: presynaptic class}
  out_RIC: {sign: excitatory, init: 0.25, doc: RIC's presynaptic gain, rule: presynaptic class}
  out_SIB: {sign: excitatory, init: 0.25, doc: SIB's presynaptic gain, rule: presynaptic class}
  out_RID: {sign: unsigned, init: 0.25, doc: RID's presynaptic gain, rule: presynaptic class}
  out_URA: {sign: excitatory, init: 0.25, doc: URA's presynaptic gain, rule: presynaptic class}
  out_AQR: {sign: excitatory, init: 0.25, doc: AQR's presynaptic gain, rule: presynaptic class}
  out_IL1_dv: {sign: excitatory, init: 0.25, doc: IL1_dv's presynaptic gain, rule: presynaptic class}
  out_ALM: {sign: excitatory, init: 0.25, doc: ALM's presynaptic gain, rule: presynaptic class}
  out_RMD_dv: {sign: excitatory, init: 0.25, doc: RMD_dv's presynaptic gain, rule: presynaptic class}
  out_RMD: {sign: excitatory, init: 0.25, doc: RMD's presynaptic gain, rule: presynaptic class}
  out_SIA: {sign: excitatory, init: 0.25, doc: SIA's presynaptic gain, rule: presynaptic class}
  out_ALN: {sign: excitatory, init: 0.25, doc: ALN's presynaptic gain, rule: presynaptic class}
  out_RMH: {sign: excitatory, init: 0.25, doc: RMH's presynaptic gain, rule: presynaptic class}
  out_ADE: {sign: unsigned, init: 0.25, doc: ADE's presynaptic gain, rule: presynaptic class}
  out_PLN: {sign: excitatory, init: 0.25, doc: PLN's presynaptic gain, rule: presynaptic class}
  out_SDQ: {sign: excitatory, init: 0.25, doc: SDQ's presynaptic gain, rule: presynaptic class}
  out_FLP: {sign: excitatory, init: 0.25, doc: FLP's presynaptic gain, rule: presynaptic class}
  out_DVA: {sign: excitatory, init: 0.25, doc: DVA's presynaptic gain, rule: presynaptic class}
  out_RIS: {sign: inhibitory, init: -0.25, doc: RIS's presynaptic gain, rule: presynaptic class}
  out_PVR: {sign: excitatory, init: 0.25, doc: PVR's presynaptic gain, rule: presynaptic class}
  in_PVM: {sign: positive, init: 1.0, doc: PVM's postsynaptic gain, rule: postsynaptic class}
  in_PVW: {sign: positive, init: 1.0, doc: PVW's postsynaptic gain, rule: postsynaptic class}
  out_PQR: {sign: excitatory, init: 0.25, doc: PQR's presynaptic gain, rule: presynaptic class}
  in_PHB: {sign: positive, init: 1.0, doc: PHB's postsynaptic gain, rule: postsynaptic class}
  out_PHB: {sign: excitatory, init: 0.25, doc: PHB's presynaptic gain, rule: presynaptic class}
  out_LUA: {sign: excitatory, init: 0.25, doc: LUA's presynaptic gain, rule: presynaptic class}
  in_PDB: {sign: positive, init: 1.0, doc: PDB's postsynaptic gain, rule: postsynaptic class}
  out_PVN: {sign: excitatory, init: 0.25, doc: PVN's presynaptic gain, rule: presynaptic class}
  out_AVG: {sign: excitatory, init: 0.25, doc: AVG's presynaptic gain, rule: presynaptic class}
  in_PHA: {sign: positive, init: 1.0, doc: PHA's postsynaptic gain, rule: postsynaptic class}
  out_A: {sign: excitatory, init: 0.25, doc: A's presynaptic gain, rule: presynaptic class}
  out_B: {sign: excitatory, init: 1.0, doc: B's presynaptic gain, rule: presynaptic class}
  out_AS: {sign: excitatory, init: 0.25, doc: AS's presynaptic gain, rule: presynaptic class}
  out_BDU: {sign: unsigned, init: 0.25, doc: BDU's presynaptic gain, rule: presynaptic class}
  out_AVM: {sign: excitatory, init: 0.25, doc: AVM's presynaptic gain, rule: presynaptic class}
  out_AVK: {sign: unsigned, init: 0.25, doc: AVK's presynaptic gain, rule: presynaptic class}
  out_PVM: {sign: unsigned, init: 0.25, doc: PVM's presynaptic gain, rule: presynaptic class}
  out_PDE: {sign: excitatory, init: 0.25, doc: PDE's presynaptic gain, rule: presynaptic class}
  out_PLM: {sign: excitatory, init: 0.25, doc: PLM's presynaptic gain, rule: presynaptic class}
  out_D: {sign: inhibitory, init: -0.25, doc: D's presynaptic gain, rule: presynaptic class}
  out_SAB: {sign: excitatory, init: 0.25, doc: SAB's presynaptic gain, rule: presynaptic class}
  in_PHC: {sign: positive, init: 1.0, doc: PHC's postsynaptic gain, rule: postsynaptic class}
  out_PVD: {sign: excitatory, init: 0.25, doc: PVD's presynaptic gain, rule: presynaptic class}
  out_IL1: {sign: excitatory, init: 0.25, doc: IL1's presynaptic gain, rule: presynaptic class}
  out_AVL: {sign: inhibitory, init: -0.25, doc: AVL's presynaptic gain, rule: presynaptic class}
  out_RME: {sign: inhibitory, init: -0.25, doc: RME's presynaptic gain, rule: presynaptic class}
  out_PHA: {sign: excitatory, init: 0.25, doc: PHA's presynaptic gain, rule: presynaptic class}
  out_PVT: {sign: unsigned, init: 0.25, doc: PVT's presynaptic gain, rule: presynaptic class}
  out_PHC: {sign: excitatory, init: 0.25, doc: PHC's presynaptic gain, rule: presynaptic class}
  out_IL2_dv: {sign: excitatory, init: 0.25, doc: IL2_dv's presynaptic gain, rule: presynaptic class}
  out_RME_dv: {sign: inhibitory, init: -0.25, doc: RME_dv's presynaptic gain, rule: presynaptic class}
  out_DVC: {sign: excitatory, init: 0.25, doc: DVC's presynaptic gain, rule: presynaptic class}
  out_VC: {sign: excitatory, init: 0.25, doc: VC's presynaptic gain, rule: presynaptic class}
  out_DVB: {sign: inhibitory, init: -0.25, doc: DVB's presynaptic gain, rule: presynaptic class}
  in_PDA: {sign: positive, init: 1.0, doc: PDA's postsynaptic gain, rule: postsynaptic class}
  out_PVW: {sign: unsigned, init: 0.25, doc: PVW's presynaptic gain, rule: presynaptic class}
  out_PDB: {sign: excitatory, init: 0.25, doc: PDB's presynaptic gain, rule: presynaptic class}
  out_PDA: {sign: excitatory, init: 0.25, doc: PDA's presynaptic gain, rule: presynaptic class}
  gap: {sign: positive, init: 1.0, doc: every gap junction's conductance gain, rule: gap junctions}
  prop_B: {sign: excitatory, init: 1.0, doc: the previous joint's stretch onto B, rule: proprioception}
  osc_B: {sign: excitatory, init: 1.0, doc: the head oscillator onto B, rule: head oscillator}
synapses:
- from: I1
  to: I2
  map:
    contacts:
    - [I1L, I2L, 10]
    - [I1R, I2R, 6]
    normalize: true
  group: [out_I1, in_I2]
  scale: 0.01762
- from: I1
  to: I3
  map:
    contacts:
    - [I1L, I3, 3]
    - [I1R, I3, 1]
    normalize: true
  group: [out_I1, in_I3]
  scale: 0.01762
- from: I1
  to: I5
  map:
    contacts:
    - [I1L, I5, 2]
    - [I1R, I5, 2]
    normalize: true
  group: [out_I1, in_I5]
  scale: 0.01762
- from: I1
  to: I6
  map:
    contacts:
    - [I1L, I6, 1]
    normalize: true
  group: [out_I1, in_I6]
  scale: 0.01762
- from: I1
  to: M2
  map:
    contacts:
    - [I1L, M2L, 3]
    - [I1R, M2L, 1]
    - [I1R, M2R, 3]
    normalize: true
  group: [out_I1, in_M2]
  scale: 0.01762
- from: I1
  to: M3
  map:
    contacts:
    - [I1L, M3L, 8]
    - [I1L, M3R, 2]
    - [I1R, M3L, 1]
    - [I1R, M3R, 6]
    normalize: true
  group: [out_I1, in_M3]
  scale: 0.01762
- from: I1
  to: MC
  map:
    contacts:
    - [I1L, MCL, 2]
    - [I1L, MCR, 2]
    - [I1R, MCL, 3]
    - [I1R, MCR, 4]
    normalize: true
  group: [out_I1, in_MC]
  scale: 0.01762
- from: I1
  to: MI
  map:
    contacts:
    - [I1L, MI, 2]
    - [I1R, MI, 1]
    normalize: true
  group: [out_I1, in_MI]
  scale: 0.01762
- from: I1
  to: NSM
  map:
    contacts:
    - [I1L, NSML, 3]
    - [I1R, NSML, 1]
    - [I1R, NSMR, 2]
    normalize: true
  group: [out_I1, in_NSM]
  scale: 0.01762
- from: I2
  to: I1
  map:
    contacts:
    - [I2L, I1L, 2]
    - [I2R, I1R, 1]
    normalize: true
  group: [out_I2, in_I1]
  scale: 0.01762
- from: I2
  to: I5
  map:
    contacts:
    - [I2L, I5, 2]
    - [I2R, I5, 2]
    normalize: true
  group: [out_I2, in_I5]
  scale: 0.01762
- from: I2
  to: I6
  map:
    contacts:
    - [I2L, I6, 2]
    - [I2R, I6, 3]
    normalize: true
  group: [out_I2, in_I6]
  scale: 0.01762
- from: I2
  to: M3
  map:
    contacts:
    - [I2L, M3R, 3]
    - [I2R, M3R, 2]
    normalize: true
  group: [out_I2, in_M3]
  scale: 0.01762
- from: I2
  to: NSM
  map:
    contacts:
    - [I2L, NSML, 14]
    - [I2L, NSMR, 24]
    - [I2R, NSML, 34]
    - [I2R, NSMR, 7]
    normalize: true
  group: [out_I2, in_NSM]
  scale: 0.01762
- from: I2
  to: I2
  map:
    contacts:
    - [I2L, I2R, 3]
    - [I2R, I2L, 3]
    normalize: true
  group: [out_I2, in_I2]
  scale: 0.01762
- from: I2
  to: M1
  map:
    contacts:
    - [I2L, M1, 1]
    - [I2R, M1, 3]
    normalize: true
  group: [out_I2, in_M1]
  scale: 0.01762
- from: I2
  to: I4
  map:
    contacts:
    - [I2L, I4, 13]
    - [I2R, I4, 20]
    normalize: true
  group: [out_I2, in_I4]
  scale: 0.01762
- from: I2
  to: M4
  map:
    contacts:
    - [I2L, M4, 4]
    - [I2R, M4, 3]
    normalize: true
  group: [out_I2, in_M4]
  scale: 0.01762
- from: I3
  to: I1
  map:
    contacts:
    - [I3, I1L, 1]
    - [I3, I1R, 1]
    normalize: true
  group: [out_I3, in_I1]
  scale: 0.01762
- from: I3
  to: I5
  map:
    contacts:
    - [I3, I5, 2]
    normalize: true
  group: [out_I3, in_I5]
  scale: 0.01762
- from: I3
  to: I6
  map:
    contacts:
    - [I3, I6, 1]
    normalize: true
  group: [out_I3, in_I6]
  scale: 0.01762
- from: I3
  to: M2
  map:
    contacts:
    - [I3, M2L, 2]
    normalize: true
  group: [out_I3, in_M2]
  scale: 0.01762
- from: I3
  to: M3
  map:
    contacts:
    - [I3, M3L, 2]
    - [I3, M3R, 2]
    normalize: true
  group: [out_I3, in_M3]
  scale: 0.01762
- from: I3
  to: MC
  map:
    contacts:
    - [I3, MCL, 1]
    - [I3, MCR, 2]
    normalize: true
  group: [out_I3, in_MC]
  scale: 0.01762
- from: I3
  to: MI
  map:
    contacts:
    - [I3, MI, 1]
    normalize: true
  group: [out_I3, in_MI]
  scale: 0.01762
- from: I3
  to: M1
  map:
    contacts:
    - [I3, M1, 2]
    normalize: true
  group: [out_I3, in_M1]
  scale: 0.01762
- from: I3
  to: NSM
  map:
    contacts:
    - [I3, NSMR, 2]
    normalize: true
  group: [out_I3, in_NSM]
  scale: 0.01762
- from: I3
  to: M4
  map:
    contacts:
    - [I3, M4, 2]
    normalize: true
  group: [out_I3, in_M4]
  scale: 0.01762
- from: I5
  to: I1
  map:
    contacts:
    - [I5, I1L, 2]
    normalize: true
  group: [out_I5, in_I1]
  scale: 0.01762
- from: I5
  to: I2
  map:
    contacts:
    - [I5, I2L, 3]
    - [I5, I2R, 1]
    normalize: true
  group: [out_I5, in_I2]
  scale: 0.01762
- from: I5
  to: I3
  map:
    contacts:
    - [I5, I3, 1]
    normalize: true
  group: [out_I5, in_I3]
  scale: 0.01762
- from: I5
  to: M2
  map:
    contacts:
    - [I5, M2L, 4]
    normalize: true
  group: [out_I5, in_M2]
  scale: 0.01762
- from: I5
  to: M3
  map:
    contacts:
    - [I5, M3L, 4]
    - [I5, M3R, 2]
    normalize: true
  group: [out_I5, in_M3]
  scale: 0.01762
- from: I5
  to: MI
  map:
    contacts:
    - [I5, MI, 4]
    normalize: true
  group: [out_I5, in_MI]
  scale: 0.01762
- from: I5
  to: NSM
  map:
    contacts:
    - [I5, NSML, 1]
    - [I5, NSMR, 5]
    normalize: true
  group: [out_I5, in_NSM]
  scale: 0.01762
- from: I5
  to: M1
  map:
    contacts:
    - [I5, M1, 3]
    normalize: true
  group: [out_I5, in_M1]
  scale: 0.01762
- from: I5
  to: I4
  map:
    contacts:
    - [I5, I4, 7]
    normalize: true
  group: [out_I5, in_I4]
  scale: 0.01762
- from: I5
  to: M4
  map:
    contacts:
    - [I5, M4, 19]
    normalize: true
  group: [out_I5, in_M4]
  scale: 0.01762
- from: I5
  to: M5
  map:
    contacts:
    - [I5, M5, 2]
    normalize: true
  group: [out_I5, in_M5]
  scale: 0.01762
- from: I6
  to: I2
  map:
    contacts:
    - [I6, I2L, 1]
    - [I6, I2R, 4]
    normalize: true
  group: [out_I6, in_I2]
  scale: 0.01762
- from: I6
  to: I3
  map:
    contacts:
    - [I6, I3, 12]
    normalize: true
  group: [out_I6, in_I3]
  scale: 0.01762
- from: I6
  to: M3
  map:
    contacts:
    - [I6, M3L, 10]
    normalize: true
  group: [out_I6, in_M3]
  scale: 0.01762
- from: I6
  to: NSM
  map:
    contacts:
    - [I6, NSML, 24]
    - [I6, NSMR, 23]
    normalize: true
  group: [out_I6, in_NSM]
  scale: 0.01762
- from: I6
  to: I1
  map:
    contacts:
    - [I6, I1R, 1]
    normalize: true
  group: [out_I6, in_I1]
  scale: 0.01762
- from: I6
  to: M4
  map:
    contacts:
    - [I6, M4, 15]
    normalize: true
  group: [out_I6, in_M4]
  scale: 0.01762
- from: M2
  to: I3
  map:
    contacts:
    - [M2L, I3, 2]
    normalize: true
  group: [out_M2, in_I3]
  scale: 0.01762
- from: M2
  to: I5
  map:
    contacts:
    - [M2L, I5, 2]
    - [M2R, I5, 3]
    normalize: true
  group: [out_M2, in_I5]
  scale: 0.01762
- from: M2
  to: M3
  map:
    contacts:
    - [M2L, M3L, 3]
    - [M2L, M3R, 1]
    - [M2R, M3L, 2]
    - [M2R, M3R, 1]
    normalize: true
  group: [out_M2, in_M3]
  scale: 0.01762
- from: M2
  to: I4
  map:
    contacts:
    - [M2L, I4, 8]
    - [M2R, I4, 1]
    normalize: true
  group: [out_M2, in_I4]
  scale: 0.01762
- from: M3
  to: NSM
  map:
    contacts:
    - [M3L, NSML, 1]
    normalize: true
  group: [out_M3, in_NSM]
  scale: 0.01762
- from: M3
  to: M4
  map:
    contacts:
    - [M3R, M4, 2]
    normalize: true
  group: [out_M3, in_M4]
  scale: 0.01762
- from: MI
  to: I1
  map:
    contacts:
    - [MI, I1L, 1]
    normalize: true
  group: [out_MI, in_I1]
  scale: 0.01762
- from: MI
  to: I3
  map:
    contacts:
    - [MI, I3, 2]
    normalize: true
  group: [out_MI, in_I3]
  scale: 0.01762
- from: MI
  to: M2
  map:
    contacts:
    - [MI, M2L, 3]
    - [MI, M2R, 2]
    normalize: true
  group: [out_MI, in_M2]
  scale: 0.01762
- from: MI
  to: M3
  map:
    contacts:
    - [MI, M3L, 2]
    - [MI, M3R, 2]
    normalize: true
  group: [out_MI, in_M3]
  scale: 0.01762
- from: MI
  to: MC
  map:
    contacts:
    - [MI, MCL, 3]
    normalize: true
  group: [out_MI, in_MC]
  scale: 0.01762
- from: MI
  to: NSM
  map:
    contacts:
    - [MI, NSML, 1]
    - [MI, NSMR, 2]
    normalize: true
  group: [out_MI, in_NSM]
  scale: 0.01762
- from: MI
  to: M1
  map:
    contacts:
    - [MI, M1, 7]
    normalize: true
  group: [out_MI, in_M1]
  scale: 0.01762
- from: MI
  to: I4
  map:
    contacts:
    - [MI, I4, 1]
    normalize: true
  group: [out_MI, in_I4]
  scale: 0.01762
- from: NSM
  to: I6
  map:
    contacts:
    - [NSML, I6, 1]
    - [NSMR, I6, 4]
    normalize: true
  group: [out_NSM, in_I6]
  scale: 0.01762
- from: NSM
  to: M3
  map:
    contacts:
    - [NSML, M3L, 21]
    - [NSML, M3R, 1]
    - [NSMR, M3R, 24]
    normalize: true
  group: [out_NSM, in_M3]
  scale: 0.01762
- from: NSM
  to: NSM
  map:
    contacts:
    - [NSML, NSMR, 7]
    normalize: true
  group: [out_NSM, in_NSM]
  scale: 0.01762
- from: NSM
  to: I4
  map:
    contacts:
    - [NSML, I4, 1]
    - [NSMR, I4, 3]
    normalize: true
  group: [out_NSM, in_I4]
  scale: 0.01762
- from: NSM
  to: M4
  map:
    contacts:
    - [NSML, M4, 13]
    normalize: true
  group: [out_NSM, in_M4]
  scale: 0.01762
- from: I1
  to: M1
  map:
    contacts:
    - [I1R, M1, 1]
    normalize: true
  group: [out_I1, in_M1]
  scale: 0.01762
- from: I2
  to: MC
  map:
    contacts:
    - [I2R, MCL, 1]
    normalize: true
  group: [out_I2, in_MC]
  scale: 0.01762
- from: I2
  to: M2
  map:
    contacts:
    - [I2R, M2R, 2]
    normalize: true
  group: [out_I2, in_M2]
  scale: 0.01762
- from: M1
  to: I2
  map:
    contacts:
    - [M1, I2L, 3]
    - [M1, I2R, 2]
    normalize: true
  group: [out_M1, in_I2]
  scale: 0.01762
- from: M1
  to: I3
  map:
    contacts:
    - [M1, I3, 8]
    normalize: true
  group: [out_M1, in_I3]
  scale: 0.01762
- from: M1
  to: I5
  map:
    contacts:
    - [M1, I5, 2]
    normalize: true
  group: [out_M1, in_I5]
  scale: 0.01762
- from: M1
  to: MI
  map:
    contacts:
    - [M1, MI, 6]
    normalize: true
  group: [out_M1, in_MI]
  scale: 0.01762
- from: M1
  to: NSM
  map:
    contacts:
    - [M1, NSML, 2]
    normalize: true
  group: [out_M1, in_NSM]
  scale: 0.01762
- from: M1
  to: I1
  map:
    contacts:
    - [M1, I1R, 1]
    normalize: true
  group: [out_M1, in_I1]
  scale: 0.01762
- from: M1
  to: I4
  map:
    contacts:
    - [M1, I4, 1]
    normalize: true
  group: [out_M1, in_I4]
  scale: 0.01762
- from: M1
  to: M4
  map:
    contacts:
    - [M1, M4, 1]
    normalize: true
  group: [out_M1, in_M4]
  scale: 0.01762
- from: M1
  to: M5
  map:
    contacts:
    - [M1, M5, 1]
    normalize: true
  group: [out_M1, in_M5]
  scale: 0.01762
- from: M1
  to: RIP
  map:
    contacts:
    - [M1, RIPL, 1]
    normalize: true
  group: [out_M1, in_RIP]
  scale: 0.01762
- from: M2
  to: NSM
  map:
    contacts:
    - [M2R, NSMR, 1]
    normalize: true
  group: [out_M2, in_NSM]
  scale: 0.01762
- from: NSM
  to: I2
  map:
    contacts:
    - [NSMR, I2L, 1]
    - [NSMR, I2R, 1]
    normalize: true
  group: [out_NSM, in_I2]
  scale: 0.01762
- from: I4
  to: I5
  map:
    contacts:
    - [I4, I5, 2]
    normalize: true
  group: [out_I4, in_I5]
  scale: 0.01762
- from: I4
  to: M2
  map:
    contacts:
    - [I4, M2L, 5]
    normalize: true
  group: [out_I4, in_M2]
  scale: 0.01762
- from: I4
  to: M3
  map:
    contacts:
    - [I4, M3L, 6]
    - [I4, M3R, 22]
    normalize: true
  group: [out_I4, in_M3]
  scale: 0.01762
- from: I4
  to: MI
  map:
    contacts:
    - [I4, MI, 1]
    normalize: true
  group: [out_I4, in_MI]
  scale: 0.01762
- from: I4
  to: NSM
  map:
    contacts:
    - [I4, NSML, 8]
    - [I4, NSMR, 15]
    normalize: true
  group: [out_I4, in_NSM]
  scale: 0.01762
- from: I4
  to: I2
  map:
    contacts:
    - [I4, I2R, 7]
    normalize: true
  group: [out_I4, in_I2]
  scale: 0.01762
- from: M4
  to: I5
  map:
    contacts:
    - [M4, I5, 1]
    normalize: true
  group: [out_M4, in_I5]
  scale: 0.01762
- from: M4
  to: M2
  map:
    contacts:
    - [M4, M2L, 1]
    normalize: true
  group: [out_M4, in_M2]
  scale: 0.01762
- from: M4
  to: M3
  map:
    contacts:
    - [M4, M3L, 1]
    normalize: true
  group: [out_M4, in_M3]
  scale: 0.01762
- from: M4
  to: MC
  map:
    contacts:
    - [M4, MCL, 1]
    normalize: true
  group: [out_M4, in_MC]
  scale: 0.01762
- from: M4
  to: I4
  map:
    contacts:
    - [M4, I4, 5]
    normalize: true
  group: [out_M4, in_I4]
  scale: 0.01762
- from: M4
  to: M4
  map:
    contacts:
    - [M4, M4, 15]
    normalize: true
  group: [out_M4, in_M4]
  scale: 0.01762
- from: M5
  to: I5
  map:
    contacts:
    - [M5, I5, 1]
    normalize: true
  group: [out_M5, in_I5]
  scale: 0.01762
- from: M5
  to: M1
  map:
    contacts:
    - [M5, M1, 1]
    normalize: true
  group: [out_M5, in_M1]
  scale: 0.01762
- from: RIP
  to: RIP
  map:
    contacts:
    - [RIPL, RIPL, 3]
    normalize: true
  group: [out_RIP, in_RIP]
  scale: 0.01762
- from: RIP
  to: ADF
  map:
    contacts:
    - [RIPL, ADFL, 3]
    - [RIPR, ADFR, 1]
    normalize: true
  group: [out_RIP, in_ADF]
  scale: 0.01762
- from: RIP
  to: BAG
  map:
    contacts:
    - [RIPL, BAGL, 7]
    - [RIPR, BAGR, 2]
    normalize: true
  group: [out_RIP, in_BAG]
  scale: 0.01762
- from: RIP
  to: RIH
  map:
    contacts:
    - [RIPL, RIH, 2]
    - [RIPR, RIH, 1]
    normalize: true
  group: [out_RIP, in_RIH]
  scale: 0.01762
- from: RIP
  to: OLQV
  map:
    contacts:
    - [RIPL, OLQVL, 1]
    - [RIPR, OLQVR, 2]
    normalize: true
  group: [out_RIP, in_OLQ]
  scale: 0.01762
- from: RIP
  to: OLL
  map:
    contacts:
    - [RIPL, OLLL, 4]
    normalize: true
  group: [out_RIP, in_OLL]
  scale: 0.01762
- from: RIP
  to: OLQD
  map:
    contacts:
    - [RIPL, OLQDR, 2]
    - [RIPR, OLQDR, 3]
    normalize: true
  group: [out_RIP, in_OLQ]
  scale: 0.01762
- from: ASI
  to: AWA
  map:
    contacts:
    - [ASIL, AWAR, 2]
    - [ASIR, AWAR, 1]
    normalize: true
  group: [out_ASI, in_AWA]
  scale: 0.01762
- from: ASI
  to: ASG
  map:
    contacts:
    - [ASIL, ASGL, 3]
    - [ASIR, ASGR, 3]
    normalize: true
  group: [out_ASI, in_ASG]
  scale: 0.01762
- from: ASI
  to: ASE
  map:
    contacts:
    - [ASIL, ASER, 8]
    - [ASIR, ASER, 2]
    - [ASIR, ASEL, 2]
    normalize: true
  group: [out_ASI, in_ASE]
  scale: 0.01762
- from: ASI
  to: ADF
  map:
    contacts:
    - [ASIL, ADFL, 1]
    normalize: true
  group: [out_ASI, in_ADF]
  scale: 0.01762
- from: ASI
  to: AWC
  map:
    contacts:
    - [ASIL, AWCL, 3]
    - [ASIL, AWCR, 4]
    - [ASIR, AWCL, 2]
    - [ASIR, AWCR, 5]
    normalize: true
  group: [out_ASI, in_AWC]
  scale: 0.01762
- from: ASI
  to: ASK
  map:
    contacts:
    - [ASIL, ASKL, 3]
    normalize: true
  group: [out_ASI, in_ASK]
  scale: 0.01762
- from: ASI
  to: CEPV
  map:
    contacts:
    - [ASIL, CEPVR, 1]
    - [ASIR, CEPVR, 1]
    normalize: true
  group: [out_ASI, in_CEP]
  scale: 0.01762
- from: ASI
  to: AIY
  map:
    contacts:
    - [ASIL, AIYL, 3]
    - [ASIL, AIYR, 2]
    normalize: true
  group: [out_ASI, in_AIY]
  scale: 0.01762
- from: ASI
  to: AIA
  map:
    contacts:
    - [ASIL, AIAL, 2]
    - [ASIR, AIAL, 1]
    - [ASIR, AIAR, 4]
    normalize: true
  group: [out_ASI, in_AIA]
  scale: 0.01762
- from: ASI
  to: AIZ
  map:
    contacts:
    - [ASIL, AIZL, 1]
    normalize: true
  group: [out_ASI, in_AIZ]
  scale: 0.01762
- from: ASI
  to: RIB
  map:
    contacts:
    - [ASIL, RIBL, 1]
    normalize: true
  group: [out_ASI, in_RIB]
  scale: 0.01762
- from: ASI
  to: AIB
  map:
    contacts:
    - [ASIL, AIBL, 3]
    - [ASIR, AIBR, 3]
    normalize: true
  group: [out_ASI, in_AIB]
  scale: 0.01762
- from: ASI
  to: SAAV
  map:
    contacts:
    - [ASIL, SAAVL, 2]
    normalize: true
  group: [out_ASI, in_SAA]
  scale: 0.01762
- from: ASI
  to: RIA
  map:
    contacts:
    - [ASIL, RIAL, 3]
    normalize: true
  group: [out_ASI, in_RIA]
  scale: 0.01762
- from: ASI
  to: RMF
  map:
    contacts:
    - [ASIL, RMFL, 1]
    normalize: true
  group: [out_ASI, in_RMF]
  scale: 0.01762
- from: AWA
  to: ASI
  map:
    contacts:
    - [AWAR, ASIL, 2]
    normalize: true
  group: [out_AWA, in_ASI]
  scale: 0.01762
- from: AWA
  to: ASE
  map:
    contacts:
    - [AWAR, ASER, 5]
    - [AWAL, ASEL, 7]
    normalize: true
  group: [out_AWA, in_ASE]
  scale: 0.01762
- from: AWA
  to: AIY
  map:
    contacts:
    - [AWAR, AIYR, 8]
    - [AWAL, AIYL, 3]
    normalize: true
  group: [out_AWA, in_AIY]
  scale: 0.01762
- from: AWA
  to: ASG
  map:
    contacts:
    - [AWAR, ASGR, 1]
    - [AWAL, ASGL, 1]
    normalize: true
  group: [out_AWA, in_ASG]
  scale: 0.01762
- from: AWA
  to: AIA
  map:
    contacts:
    - [AWAR, AIAR, 3]
    normalize: true
  group: [out_AWA, in_AIA]
  scale: 0.01762
- from: AWA
  to: AWB
  map:
    contacts:
    - [AWAR, AWBR, 3]
    - [AWAL, AWBL, 9]
    normalize: true
  group: [out_AWA, in_AWB]
  scale: 0.01762
- from: AWA
  to: ADF
  map:
    contacts:
    - [AWAR, ADFR, 9]
    normalize: true
  group: [out_AWA, in_ADF]
  scale: 0.01762
- from: AWA
  to: AFD
  map:
    contacts:
    - [AWAR, AFDR, 23]
    - [AWAL, AFDL, 7]
    normalize: true
  group: [out_AWA, in_AFD]
  scale: 0.01762
- from: AWA
  to: RIR
  map:
    contacts:
    - [AWAR, RIR, 2]
    normalize: true
  group: [out_AWA, in_RIR]
  scale: 0.01762
- from: AWA
  to: AUA
  map:
    contacts:
    - [AWAR, AUAR, 1]
    normalize: true
  group: [out_AWA, in_AUA]
  scale: 0.01762
- from: AWA
  to: AIZ
  map:
    contacts:
    - [AWAR, AIZR, 25]
    - [AWAL, AIZL, 23]
    normalize: true
  group: [out_AWA, in_AIZ]
  scale: 0.01762
- from: AWA
  to: RIF
  map:
    contacts:
    - [AWAR, RIFR, 5]
    normalize: true
  group: [out_AWA, in_RIF]
  scale: 0.01762
- from: AWA
  to: RIG
  map:
    contacts:
    - [AWAR, RIGR, 6]
    normalize: true
  group: [out_AWA, in_RIG]
  scale: 0.01762
- from: ASG
  to: ASK
  map:
    contacts:
    - [ASGL, ASKL, 2]
    normalize: true
  group: [out_ASG, in_ASK]
  scale: 0.01762
- from: ASG
  to: AIA
  map:
    contacts:
    - [ASGL, AIAL, 46]
    - [ASGR, AIAR, 51]
    normalize: true
  group: [out_ASG, in_AIA]
  scale: 0.01762
- from: ASG
  to: AIB
  map:
    contacts:
    - [ASGL, AIBL, 17]
    - [ASGR, AIBR, 20]
    normalize: true
  group: [out_ASG, in_AIB]
  scale: 0.01762
- from: ASG
  to: AIN
  map:
    contacts:
    - [ASGL, AINR, 2]
    normalize: true
  group: [out_ASG, in_AIN]
  scale: 0.01762
- from: ASE
  to: AWA
  map:
    contacts:
    - [ASER, AWAR, 1]
    normalize: true
  group: [out_ASE, in_AWA]
  scale: 0.01762
- from: ASE
  to: AWC
  map:
    contacts:
    - [ASER, AWCL, 1]
    - [ASER, AWCR, 1]
    - [ASEL, AWCL, 16]
    - [ASEL, AWCR, 11]
    normalize: true
  group: [out_ASE, in_AWC]
  scale: 0.01762
- from: ASE
  to: ASK
  map:
    contacts:
    - [ASER, ASKL, 1]
    normalize: true
  group: [out_ASE, in_ASK]
  scale: 0.01762
- from: ASE
  to: AIY
  map:
    contacts:
    - [ASER, AIYL, 9]
    - [ASER, AIYR, 38]
    - [ASEL, AIYL, 32]
    - [ASEL, AIYR, 21]
    normalize: true
  group: [out_ASE, in_AIY]
  scale: 0.01762
- from: ASE
  to: AIA
  map:
    contacts:
    - [ASER, AIAL, 8]
    - [ASER, AIAR, 4]
    - [ASEL, AIAL, 6]
    normalize: true
  group: [out_ASE, in_AIA]
  scale: 0.01762
- from: ASE
  to: AIZ
  map:
    contacts:
    - [ASER, AIZL, 1]
    - [ASEL, AIZL, 1]
    normalize: true
  group: [out_ASE, in_AIZ]
  scale: 0.01762
- from: ASE
  to: AIB
  map:
    contacts:
    - [ASER, AIBL, 4]
    - [ASER, AIBR, 32]
    - [ASEL, AIBL, 16]
    - [ASEL, AIBR, 13]
    normalize: true
  group: [out_ASE, in_AIB]
  scale: 0.01762
- from: ASE
  to: ASE
  map:
    contacts:
    - [ASER, ASEL, 3]
    - [ASEL, ASER, 2]
    normalize: true
  group: [out_ASE, in_ASE]
  scale: 0.01762
- from: ASE
  to: ASH
  map:
    contacts:
    - [ASER, ASHR, 2]
    normalize: true
  group: [out_ASE, in_ASH]
  scale: 0.01762
- from: ASE
  to: ADL
  map:
    contacts:
    - [ASER, ADLR, 1]
    - [ASER, ADLL, 4]
    normalize: true
  group: [out_ASE, in_ADL]
  scale: 0.01762
- from: ASE
  to: AFD
  map:
    contacts:
    - [ASER, AFDL, 2]
    - [ASER, AFDR, 3]
    - [ASEL, AFDR, 3]
    normalize: true
  group: [out_ASE, in_AFD]
  scale: 0.01762
- from: ADF
  to: AWC
  map:
    contacts:
    - [ADFL, AWCR, 2]
    - [ADFR, AWCR, 1]
    normalize: true
  group: [out_ADF, in_AWC]
  scale: 0.01762
- from: ADF
  to: AIA
  map:
    contacts:
    - [ADFL, AIAL, 2]
    normalize: true
  group: [out_ADF, in_AIA]
  scale: 0.01762
- from: ADF
  to: AIZ
  map:
    contacts:
    - [ADFL, AIZL, 39]
    - [ADFR, AIZR, 37]
    normalize: true
  group: [out_ADF, in_AIZ]
  scale: 0.01762
- from: ADF
  to: RIB
  map:
    contacts:
    - [ADFL, RIBL, 4]
    normalize: true
  group: [out_ADF, in_RIB]
  scale: 0.01762
- from: ADF
  to: AIB
  map:
    contacts:
    - [ADFL, AIBL, 2]
    - [ADFL, AIBR, 1]
    normalize: true
  group: [out_ADF, in_AIB]
  scale: 0.01762
- from: ADF
  to: RIA
  map:
    contacts:
    - [ADFL, RIAL, 46]
    - [ADFR, RIAR, 61]
    normalize: true
  group: [out_ADF, in_RIA]
  scale: 0.01762
- from: ADF
  to: AWB
  map:
    contacts:
    - [ADFL, AWBL, 2]
    - [ADFR, AWBR, 4]
    normalize: true
  group: [out_ADF, in_AWB]
  scale: 0.01762
- from: ADF
  to: AFD
  map:
    contacts:
    - [ADFL, AFDL, 1]
    - [ADFR, AFDR, 1]
    normalize: true
  group: [out_ADF, in_AFD]
  scale: 0.01762
- from: ADF
  to: ADA
  map:
    contacts:
    - [ADFL, ADAL, 2]
    - [ADFR, ADAR, 4]
    normalize: true
  group: [out_ADF, in_ADA]
  scale: 0.01762
- from: ADF
  to: RIR
  map:
    contacts:
    - [ADFL, RIR, 4]
    - [ADFR, RIR, 7]
    normalize: true
  group: [out_ADF, in_RIR]
  scale: 0.01762
- from: ADF
  to: RIG
  map:
    contacts:
    - [ADFL, RIGR, 1]
    - [ADFL, RIGL, 4]
    - [ADFR, RIGR, 24]
    normalize: true
  group: [out_ADF, in_RIG]
  scale: 0.01762
- from: ADF
  to: SMBD
  map:
    contacts:
    - [ADFL, SMBDL, 1]
    - [ADFR, SMBDR, 2]
    normalize: true
  group: [out_ADF, in_SMB]
  scale: 0.01762
- from: ADF
  to: SMBV
  map:
    contacts:
    - [ADFL, SMBVL, 9]
    - [ADFR, SMBVR, 19]
    normalize: true
  group: [out_ADF, in_SMB]
  scale: 0.01762
- from: ADF
  to: ADL
  map:
    contacts:
    - [ADFL, ADLL, 1]
    normalize: true
  group: [out_ADF, in_ADL]
  scale: 0.01762
- from: ADF
  to: URX
  map:
    contacts:
    - [ADFL, URXL, 1]
    - [ADFR, URXR, 10]
    normalize: true
  group: [out_ADF, in_URX]
  scale: 0.01762
- from: ADF
  to: AUA
  map:
    contacts:
    - [ADFL, AUAL, 12]
    - [ADFR, AUAR, 9]
    normalize: true
  group: [out_ADF, in_AUA]
  scale: 0.01762
- from: ADF
  to: RIV
  map:
    contacts:
    - [ADFL, RIVL, 1]
    normalize: true
  group: [out_ADF, in_RIV]
  scale: 0.01762
- from: ADF
  to: SMDV
  map:
    contacts:
    - [ADFL, SMDVL, 1]
    normalize: true
  group: [out_ADF, in_SMD]
  scale: 0.01762
- from: AWC
  to: ASI
  map:
    contacts:
    - [AWCL, ASIL, 1]
    - [AWCR, ASIL, 2]
    - [AWCR, ASIR, 2]
    normalize: true
  group: [out_AWC, in_ASI]
  scale: 0.01762
- from: AWC
  to: ASE
  map:
    contacts:
    - [AWCL, ASER, 1]
    - [AWCR, ASER, 5]
    - [AWCR, ASEL, 8]
    normalize: true
  group: [out_AWC, in_ASE]
  scale: 0.01762
- from: AWC
  to: AWC
  map:
    contacts:
    - [AWCL, AWCR, 11]
    - [AWCR, AWCL, 17]
    normalize: true
  group: [out_AWC, in_AWC]
  scale: 0.01762
- from: AWC
  to: AIY
  map:
    contacts:
    - [AWCL, AIYL, 22]
    - [AWCR, AIYL, 12]
    - [AWCR, AIYR, 22]
    normalize: true
  group: [out_AWC, in_AIY]
  scale: 0.01762
- from: AWC
  to: AIA
  map:
    contacts:
    - [AWCL, AIAL, 2]
    - [AWCL, AIAR, 4]
    - [AWCR, AIAL, 1]
    - [AWCR, AIAR, 8]
    normalize: true
  group: [out_AWC, in_AIA]
  scale: 0.01762
- from: AWC
  to: AIZ
  map:
    contacts:
    - [AWCL, AIZL, 1]
    normalize: true
  group: [out_AWC, in_AIZ]
  scale: 0.01762
- from: AWC
  to: AIB
  map:
    contacts:
    - [AWCL, AIBL, 12]
    - [AWCL, AIBR, 2]
    - [AWCR, AIBL, 3]
    - [AWCR, AIBR, 18]
    normalize: true
  group: [out_AWC, in_AIB]
  scale: 0.01762
- from: AWC
  to: RIA
  map:
    contacts:
    - [AWCL, RIAL, 6]
    - [AWCR, RIAL, 3]
    normalize: true
  group: [out_AWC, in_RIA]
  scale: 0.01762
- from: AWC
  to: ASG
  map:
    contacts:
    - [AWCL, ASGR, 1]
    - [AWCR, ASGR, 3]
    normalize: true
  group: [out_AWC, in_ASG]
  scale: 0.01762
- from: AWC
  to: AFD
  map:
    contacts:
    - [AWCL, AFDL, 2]
    normalize: true
  group: [out_AWC, in_AFD]
  scale: 0.01762
- from: AWC
  to: SMDV
  map:
    contacts:
    - [AWCL, SMDVL, 1]
    normalize: true
  group: [out_AWC, in_SMD]
  scale: 0.01762
- from: AWC
  to: AVA
  map:
    contacts:
    - [AWCL, AVAL, 1]
    normalize: true
  group: [out_AWC, in_AVA]
  scale: 0.01762
- from: AWC
  to: ASH
  map:
    contacts:
    - [AWCR, ASHR, 1]
    normalize: true
  group: [out_AWC, in_ASH]
  scale: 0.01762
- from: AWC
  to: ADF
  map:
    contacts:
    - [AWCR, ADFR, 1]
    normalize: true
  group: [out_AWC, in_ADF]
  scale: 0.01762
- from: AWC
  to: RIV
  map:
    contacts:
    - [AWCR, RIVL, 3]
    normalize: true
  group: [out_AWC, in_RIV]
  scale: 0.01762
- from: AWC
  to: IL2
  map:
    contacts:
    - [AWCR, IL2L, 2]
    normalize: true
  group: [out_AWC, in_IL2]
  scale: 0.01762
- from: ASK
  to: ASE
  map:
    contacts:
    - [ASKL, ASER, 4]
    - [ASKR, ASER, 1]
    normalize: true
  group: [out_ASK, in_ASE]
  scale: 0.01762
- from: ASK
  to: AIA
  map:
    contacts:
    - [ASKL, AIAL, 29]
    - [ASKR, AIAL, 1]
    - [ASKR, AIAR, 35]
    normalize: true
  group: [out_ASK, in_AIA]
  scale: 0.01762
- from: ASK
  to: AIB
  map:
    contacts:
    - [ASKL, AIBL, 9]
    - [ASKR, AIBR, 2]
    normalize: true
  group: [out_ASK, in_AIB]
  scale: 0.01762
- from: ASK
  to: ASJ
  map:
    contacts:
    - [ASKL, ASJL, 1]
    normalize: true
  group: [out_ASK, in_ASJ]
  scale: 0.01762
- from: ASK
  to: AIM
  map:
    contacts:
    - [ASKL, AIML, 5]
    - [ASKR, AIMR, 5]
    normalize: true
  group: [out_ASK, in_AIM]
  scale: 0.01762
- from: CEPV
  to: RIA
  map:
    contacts:
    - [CEPVR, RIAL, 1]
    - [CEPVR, RIAR, 1]
    - [CEPVL, RIAL, 1]
    normalize: true
  group: [out_CEP, in_RIA]
  scale: 0.01762
- from: CEPV
  to: ASG
  map:
    contacts:
    - [CEPVR, ASGR, 2]
    normalize: true
  group: [out_CEP, in_ASG]
  scale: 0.01762
- from: CEPV
  to: ADL
  map:
    contacts:
    - [CEPVR, ADLR, 3]
    normalize: true
  group: [out_CEP, in_ADL]
  scale: 0.01762
- from: CEPV
  to: URYV
  map:
    contacts:
    - [CEPVR, URYVR, 2]
    - [CEPVL, URYVL, 5]
    normalize: true
  group: [out_CEP, in_URY]
  scale: 0.01762
- from: CEPV
  to: OLQV
  map:
    contacts:
    - [CEPVR, OLQVR, 11]
    - [CEPVL, OLQVL, 19]
    normalize: true
  group: [out_CEP, in_OLQ]
  scale: 0.01762
- from: CEPV
  to: OLL
  map:
    contacts:
    - [CEPVR, OLLR, 14]
    - [CEPVL, OLLL, 4]
    normalize: true
  group: [out_CEP, in_OLL]
  scale: 0.01762
- from: CEPV
  to: RIV
  map:
    contacts:
    - [CEPVR, RIVL, 2]
    normalize: true
  group: [out_CEP, in_RIV]
  scale: 0.01762
- from: CEPV
  to: SMBV
  map:
    contacts:
    - [CEPVR, SMBVR, 2]
    - [CEPVL, SMBVL, 1]
    normalize: true
  group: [out_CEP, in_SMB]
  scale: 0.01762
- from: CEPV
  to: RIC
  map:
    contacts:
    - [CEPVR, RICL, 13]
    - [CEPVR, RICR, 12]
    - [CEPVL, RICL, 20]
    - [CEPVL, RICR, 17]
    normalize: true
  group: [out_CEP, in_RIC]
  scale: 0.01762
- from: CEPV
  to: RIP
  map:
    contacts:
    - [CEPVR, RIPR, 3]
    - [CEPVL, RIPL, 4]
    normalize: true
  group: [out_CEP, in_RIP]
  scale: 0.01762
- from: CEPV
  to: AVE
  map:
    contacts:
    - [CEPVR, AVEL, 13]
    - [CEPVL, AVER, 5]
    normalize: true
  group: [out_CEP, in_AVE]
  scale: 0.01762
- from: CEPV
  to: URAV
  map:
    contacts:
    - [CEPVR, URAVR, 3]
    - [CEPVL, URAVL, 6]
    normalize: true
  group: [out_CEP, in_URA]
  scale: 0.01762
- from: CEPV
  to: CEPD
  map:
    contacts:
    - [CEPVR, CEPDR, 1]
    normalize: true
  group: [out_CEP, in_CEP]
  scale: 0.01762
- from: CEPV
  to: SIAV
  map:
    contacts:
    - [CEPVR, SIAVR, 7]
    - [CEPVL, SIAVL, 6]
    normalize: true
  group: [out_CEP, in_SIA]
  scale: 0.01762
- from: CEPV
  to: RMDD
  map:
    contacts:
    - [CEPVR, RMDDR, 4]
    - [CEPVL, RMDDL, 7]
    normalize: true
  group: [out_CEP, in_RMD_dv]
  scale: 0.01762
- from: CEPV
  to: SMDD
  map:
    contacts:
    - [CEPVR, SMDDR, 2]
    normalize: true
  group: [out_CEP, in_SMD]
  scale: 0.01762
- from: CEPV
  to: RMH
  map:
    contacts:
    - [CEPVR, RMHR, 15]
    - [CEPVL, RMHL, 10]
    - [CEPVL, RMHR, 5]
    normalize: true
  group: [out_CEP, in_RMH]
  scale: 0.01762
- from: CEPV
  to: IL2V
  map:
    contacts:
    - [CEPVR, IL2VR, 3]
    normalize: true
  group: [out_CEP, in_IL2_dv]
  scale: 0.01762
- from: CEPV
  to: IL1V
  map:
    contacts:
    - [CEPVR, IL1VR, 8]
    - [CEPVL, IL1VL, 9]
    normalize: true
  group: [out_CEP, in_IL1_dv]
  scale: 0.01762
- from: CEPV
  to: MV
  map:
    contacts:
    - [CEPVR, MVR03, 1]
    - [CEPVR, MVR05, 2]
    - [CEPVR, MVR08, 2]
    - [CEPVL, MVL05, 1]
    - [CEPVL, MVL07, 2]
    normalize: true
  group: [out_CEP, in_M]
  scale: 0.5285
- from: AIY
  to: ASE
  map:
    contacts:
    - [AIYL, ASER, 1]
    - [AIYR, ASER, 4]
    - [AIYR, ASEL, 2]
    normalize: true
  group: [out_AIY, in_ASE]
  scale: 0.01762
- from: AIY
  to: AWC
  map:
    contacts:
    - [AIYL, AWCL, 5]
    - [AIYL, AWCR, 3]
    normalize: true
  group: [out_AIY, in_AWC]
  scale: 0.01762
- from: AIY
  to: AIZ
  map:
    contacts:
    - [AIYL, AIZL, 67]
    - [AIYR, AIZR, 70]
    normalize: true
  group: [out_AIY, in_AIZ]
  scale: 0.01762
- from: AIY
  to: RIB
  map:
    contacts:
    - [AIYL, RIBL, 42]
    - [AIYR, RIBR, 60]
    normalize: true
  group: [out_AIY, in_RIB]
  scale: 0.01762
- from: AIY
  to: AIB
  map:
    contacts:
    - [AIYL, AIBL, 3]
    normalize: true
  group: [out_AIY, in_AIB]
  scale: 0.01762
- from: AIY
  to: RIA
  map:
    contacts:
    - [AIYL, RIAL, 51]
    - [AIYR, RIAR, 50]
    normalize: true
  group: [out_AIY, in_RIA]
  scale: 0.01762
- from: AIY
  to: HSN
  map:
    contacts:
    - [AIYL, HSNR, 1]
    normalize: true
  group: [out_AIY, in_HSN]
  scale: 0.01762
- from: AIY
  to: AWA
  map:
    contacts:
    - [AIYL, AWAL, 14]
    - [AIYR, AWAR, 1]
    normalize: true
  group: [out_AIY, in_AWA]
  scale: 0.01762
- from: AIY
  to: AFD
  map:
    contacts:
    - [AIYL, AFDL, 2]
    - [AIYR, AFDR, 1]
    normalize: true
  group: [out_AIY, in_AFD]
  scale: 0.01762
- from: AIY
  to: RIR
  map:
    contacts:
    - [AIYL, RIR, 1]
    normalize: true
  group: [out_AIY, in_RIR]
  scale: 0.01762
- from: AIY
  to: RIH
  map:
    contacts:
    - [AIYL, RIH, 1]
    normalize: true
  group: [out_AIY, in_RIH]
  scale: 0.01762
- from: AIY
  to: AIY
  map:
    contacts:
    - [AIYR, AIYL, 7]
    normalize: true
  group: [out_AIY, in_AIY]
  scale: 0.01762
- from: AIY
  to: ASG
  map:
    contacts:
    - [AIYR, ASGR, 2]
    normalize: true
  group: [out_AIY, in_ASG]
  scale: 0.01762
- from: AIY
  to: AWB
  map:
    contacts:
    - [AIYR, AWBR, 1]
    normalize: true
  group: [out_AIY, in_AWB]
  scale: 0.01762
- from: AIY
  to: ADF
  map:
    contacts:
    - [AIYR, ADFR, 1]
    normalize: true
  group: [out_AIY, in_ADF]
  scale: 0.01762
- from: AIY
  to: BAG
  map:
    contacts:
    - [AIYR, BAGR, 1]
    normalize: true
  group: [out_AIY, in_BAG]
  scale: 0.01762
- from: AIY
  to: AIN
  map:
    contacts:
    - [AIYR, AINL, 1]
    normalize: true
  group: [out_AIY, in_AIN]
  scale: 0.01762
- from: AIY
  to: RIV
  map:
    contacts:
    - [AIYR, RIVR, 1]
    normalize: true
  group: [out_AIY, in_RIV]
  scale: 0.01762
- from: AIA
  to: ASG
  map:
    contacts:
    - [AIAL, ASGL, 1]
    - [AIAR, ASGR, 5]
    normalize: true
  group: [out_AIA, in_ASG]
  scale: 0.01762
- from: AIA
  to: ASE
  map:
    contacts:
    - [AIAL, ASER, 10]
    - [AIAL, ASEL, 5]
    - [AIAR, ASER, 5]
    normalize: true
  group: [out_AIA, in_ASE]
  scale: 0.01762
- from: AIA
  to: ADF
  map:
    contacts:
    - [AIAL, ADFL, 2]
    normalize: true
  group: [out_AIA, in_ADF]
  scale: 0.01762
- from: AIA
  to: AWC
  map:
    contacts:
    - [AIAL, AWCL, 1]
    - [AIAL, AWCR, 6]
    - [AIAR, AWCL, 6]
    - [AIAR, AWCR, 6]
    normalize: true
  group: [out_AIA, in_AWC]
  scale: 0.01762
- from: AIA
  to: ASK
  map:
    contacts:
    - [AIAL, ASKL, 9]
    - [AIAR, ASKR, 1]
    normalize: true
  group: [out_AIA, in_ASK]
  scale: 0.01762
- from: AIA
  to: AIZ
  map:
    contacts:
    - [AIAL, AIZL, 4]
    - [AIAR, AIZR, 2]
    normalize: true
  group: [out_AIA, in_AIZ]
  scale: 0.01762
- from: AIA
  to: AIB
  map:
    contacts:
    - [AIAL, AIBL, 35]
    - [AIAR, AIBR, 33]
    normalize: true
  group: [out_AIA, in_AIB]
  scale: 0.01762
- from: AIA
  to: ASJ
  map:
    contacts:
    - [AIAL, ASJL, 4]
    normalize: true
  group: [out_AIA, in_ASJ]
  scale: 0.01762
- from: AIA
  to: PVQ
  map:
    contacts:
    - [AIAL, PVQL, 1]
    normalize: true
  group: [out_AIA, in_PVQ]
  scale: 0.01762
- from: AIA
  to: ASH
  map:
    contacts:
    - [AIAL, ASHL, 1]
    normalize: true
  group: [out_AIA, in_ASH]
  scale: 0.01762
- from: AIA
  to: ADA
  map:
    contacts:
    - [AIAL, ADAL, 1]
    - [AIAR, ADAR, 4]
    normalize: true
  group: [out_AIA, in_ADA]
  scale: 0.01762
- from: AIA
  to: RIR
  map:
    contacts:
    - [AIAL, RIR, 2]
    normalize: true
  group: [out_AIA, in_RIR]
  scale: 0.01762
- from: AIA
  to: ADL
  map:
    contacts:
    - [AIAL, ADLL, 1]
    - [AIAR, ADLR, 10]
    normalize: true
  group: [out_AIA, in_ADL]
  scale: 0.01762
- from: AIA
  to: AIM
  map:
    contacts:
    - [AIAL, AIML, 6]
    normalize: true
  group: [out_AIA, in_AIM]
  scale: 0.01762
- from: AIA
  to: RMG
  map:
    contacts:
    - [AIAL, RMGL, 2]
    normalize: true
  group: [out_AIA, in_RMG]
  scale: 0.01762
- from: AIA
  to: RIF
  map:
    contacts:
    - [AIAL, RIFL, 10]
    - [AIAR, RIFR, 10]
    normalize: true
  group: [out_AIA, in_RIF]
  scale: 0.01762
- from: AIZ
  to: ADF
  map:
    contacts:
    - [AIZL, ADFL, 1]
    - [AIZR, ADFR, 1]
    normalize: true
  group: [out_AIZ, in_ADF]
  scale: 0.01762
- from: AIZ
  to: AWC
  map:
    contacts:
    - [AIZL, AWCR, 2]
    - [AIZR, AWCR, 2]
    normalize: true
  group: [out_AIZ, in_AWC]
  scale: 0.01762
- from: AIZ
  to: AIA
  map:
    contacts:
    - [AIZL, AIAL, 12]
    - [AIZR, AIAR, 5]
    normalize: true
  group: [out_AIZ, in_AIA]
  scale: 0.01762
- from: AIZ
  to: AIB
  map:
    contacts:
    - [AIZL, AIBL, 10]
    - [AIZL, AIBR, 53]
    - [AIZR, AIBL, 50]
    - [AIZR, AIBR, 3]
    normalize: true
  group: [out_AIZ, in_AIB]
  scale: 0.01762
- from: AIZ
  to: RIA
  map:
    contacts:
    - [AIZL, RIAL, 29]
    - [AIZR, RIAR, 25]
    normalize: true
  group: [out_AIZ, in_RIA]
  scale: 0.01762
- from: AIZ
  to: ASE
  map:
    contacts:
    - [AIZL, ASEL, 4]
    - [AIZR, ASER, 2]
    normalize: true
  group: [out_AIZ, in_ASE]
  scale: 0.01762
- from: AIZ
  to: AFD
  map:
    contacts:
    - [AIZL, AFDL, 1]
    normalize: true
  group: [out_AIZ, in_AFD]
  scale: 0.01762
- from: AIZ
  to: RIG
  map:
    contacts:
    - [AIZL, RIGL, 4]
    normalize: true
  group: [out_AIZ, in_RIG]
  scale: 0.01762
- from: AIZ
  to: SMBD
  map:
    contacts:
    - [AIZL, SMBDL, 24]
    - [AIZR, SMBDR, 17]
    normalize: true
  group: [out_AIZ, in_SMB]
  scale: 0.01762
- from: AIZ
  to: SMBV
  map:
    contacts:
    - [AIZL, SMBVL, 21]
    - [AIZR, SMBVR, 10]
    normalize: true
  group: [out_AIZ, in_SMB]
  scale: 0.01762
- from: AIZ
  to: SMDV
  map:
    contacts:
    - [AIZL, SMDVL, 3]
    normalize: true
  group: [out_AIZ, in_SMD]
  scale: 0.01762
- from: AIZ
  to: RIM
  map:
    contacts:
    - [AIZL, RIML, 35]
    - [AIZR, RIMR, 34]
    normalize: true
  group: [out_AIZ, in_RIM]
  scale: 0.01762
- from: AIZ
  to: AVE
  map:
    contacts:
    - [AIZL, AVER, 26]
    - [AIZL, AVEL, 3]
    - [AIZR, AVER, 1]
    - [AIZR, AVEL, 28]
    normalize: true
  group: [out_AIZ, in_AVE]
  scale: 0.01762
- from: AIZ
  to: RIC
  map:
    contacts:
    - [AIZL, RICR, 11]
    normalize: true
  group: [out_AIZ, in_RIC]
  scale: 0.01762
- from: AIZ
  to: DVA
  map:
    contacts:
    - [AIZL, DVA, 1]
    - [AIZR, DVA, 3]
    normalize: true
  group: [out_AIZ, in_DVA]
  scale: 0.01762
- from: AIZ
  to: URYD
  map:
    contacts:
    - [AIZL, URYDL, 3]
    normalize: true
  group: [out_AIZ, in_URY]
  scale: 0.01762
- from: AIZ
  to: VB
  map:
    contacts:
    - [AIZL, VB2, 1]
    normalize: true
  group: [out_AIZ, in_B]
  scale: 0.01762
- from: AIZ
  to: MV
  map:
    contacts:
    - [AIZL, MVL07, 1]
    normalize: true
  group: [out_AIZ, in_M]
  scale: 0.5285
- from: AIZ
  to: AVK
  map:
    contacts:
    - [AIZL, AVKR, 4]
    normalize: true
  group: [out_AIZ, in_AVK]
  scale: 0.01762
- from: RIB
  to: RIA
  map:
    contacts:
    - [RIBL, RIAL, 6]
    - [RIBR, RIAR, 8]
    normalize: true
  group: [out_RIB, in_RIA]
  scale: 0.01762
- from: RIB
  to: AIB
  map:
    contacts:
    - [RIBL, AIBR, 8]
    - [RIBR, AIBL, 3]
    normalize: true
  group: [out_RIB, in_AIB]
  scale: 0.01762
- from: RIB
  to: RIG
  map:
    contacts:
    - [RIBL, RIGL, 1]
    - [RIBR, RIGR, 5]
    normalize: true
  group: [out_RIB, in_RIG]
  scale: 0.01762
- from: RIB
  to: AVB
  map:
    contacts:
    - [RIBL, AVBR, 1]
    - [RIBR, AVBL, 2]
    normalize: true
  group: [out_RIB, in_AVB]
  scale: 0.01762
- from: RIB
  to: AUA
  map:
    contacts:
    - [RIBL, AUAL, 9]
    - [RIBR, AUAR, 2]
    normalize: true
  group: [out_RIB, in_AUA]
  scale: 0.01762
- from: RIB
  to: AVA
  map:
    contacts:
    - [RIBL, AVAL, 5]
    - [RIBR, AVAR, 6]
    normalize: true
  group: [out_RIB, in_AVA]
  scale: 0.01762
- from: RIB
  to: AVD
  map:
    contacts:
    - [RIBL, AVDR, 4]
    normalize: true
  group: [out_RIB, in_AVD]
  scale: 0.01762
- from: RIB
  to: RIM
  map:
    contacts:
    - [RIBL, RIML, 1]
    normalize: true
  group: [out_RIB, in_RIM]
  scale: 0.01762
- from: RIB
  to: AVE
  map:
    contacts:
    - [RIBL, AVER, 14]
    - [RIBL, AVEL, 9]
    - [RIBR, AVER, 4]
    - [RIBR, AVEL, 6]
    normalize: true
  group: [out_RIB, in_AVE]
  scale: 0.01762
- from: RIB
  to: BAG
  map:
    contacts:
    - [RIBL, BAGR, 3]
    - [RIBR, BAGL, 8]
    normalize: true
  group: [out_RIB, in_BAG]
  scale: 0.01762
- from: RIB
  to: RMD
  map:
    contacts:
    - [RIBL, RMDR, 1]
    normalize: true
  group: [out_RIB, in_RMD]
  scale: 0.01762
- from: RIB
  to: RIS
  map:
    contacts:
    - [RIBL, RIS, 5]
    - [RIBR, RIS, 1]
    normalize: true
  group: [out_RIB, in_RIS]
  scale: 0.01762
- from: RIB
  to: CEPV
  map:
    contacts:
    - [RIBL, CEPVL, 5]
    normalize: true
  group: [out_RIB, in_CEP]
  scale: 0.01762
- from: RIB
  to: URYD
  map:
    contacts:
    - [RIBL, URYDL, 3]
    normalize: true
  group: [out_RIB, in_URY]
  scale: 0.01762
- from: RIB
  to: SMDV
  map:
    contacts:
    - [RIBL, SMDVR, 6]
    - [RIBR, SMDVL, 2]
    - [RIBR, SMDVR, 2]
    normalize: true
  group: [out_RIB, in_SMD]
  scale: 0.01762
- from: RIB
  to: DVC
  map:
    contacts:
    - [RIBL, DVC, 1]
    normalize: true
  group: [out_RIB, in_DVC]
  scale: 0.01762
- from: AIB
  to: AIB
  map:
    contacts:
    - [AIBL, AIBL, 2]
    normalize: true
  group: [out_AIB, in_AIB]
  scale: 0.01762
- from: AIB
  to: SAAV
  map:
    contacts:
    - [AIBL, SAAVL, 3]
    - [AIBL, SAAVR, 1]
    - [AIBR, SAAVR, 1]
    normalize: true
  group: [out_AIB, in_SAA]
  scale: 0.01762
- from: AIB
  to: ASH
  map:
    contacts:
    - [AIBL, ASHR, 3]
    - [AIBL, ASHL, 1]
    normalize: true
  group: [out_AIB, in_ASH]
  scale: 0.01762
- from: AIB
  to: AIZ
  map:
    contacts:
    - [AIBL, AIZR, 7]
    normalize: true
  group: [out_AIB, in_AIZ]
  scale: 0.01762
- from: AIB
  to: RIG
  map:
    contacts:
    - [AIBL, RIGR, 5]
    - [AIBR, RIGL, 1]
    normalize: true
  group: [out_AIB, in_RIG]
  scale: 0.01762
- from: AIB
  to: AVB
  map:
    contacts:
    - [AIBL, AVBL, 21]
    - [AIBR, AVBR, 13]
    normalize: true
  group: [out_AIB, in_AVB]
  scale: 0.01762
- from: AIB
  to: AVA
  map:
    contacts:
    - [AIBL, AVAL, 5]
    - [AIBR, AVAR, 2]
    normalize: true
  group: [out_AIB, in_AVA]
  scale: 0.01762
- from: AIB
  to: RIM
  map:
    contacts:
    - [AIBL, RIML, 1]
    - [AIBL, RIMR, 56]
    - [AIBR, RIML, 47]
    - [AIBR, RIMR, 5]
    normalize: true
  group: [out_AIB, in_RIM]
  scale: 0.01762
- from: AIB
  to: RIB
  map:
    contacts:
    - [AIBL, RIBR, 16]
    - [AIBR, RIBL, 11]
    normalize: true
  group: [out_AIB, in_RIB]
  scale: 0.01762
- from: AIB
  to: AVE
  map:
    contacts:
    - [AIBL, AVEL, 1]
    - [AIBR, AVEL, 4]
    normalize: true
  group: [out_AIB, in_AVE]
  scale: 0.01762
- from: AIB
  to: SIAV
  map:
    contacts:
    - [AIBL, SIAVR, 2]
    normalize: true
  group: [out_AIB, in_SIA]
  scale: 0.01762
- from: AIB
  to: SIAD
  map:
    contacts:
    - [AIBL, SIADR, 2]
    - [AIBR, SIADL, 1]
    normalize: true
  group: [out_AIB, in_SIA]
  scale: 0.01762
- from: AIB
  to: SMDD
  map:
    contacts:
    - [AIBL, SMDDR, 16]
    - [AIBR, SMDDL, 17]
    normalize: true
  group: [out_AIB, in_SMD]
  scale: 0.01762
- from: AIB
  to: SAAD
  map:
    contacts:
    - [AIBL, SAADL, 6]
    - [AIBL, SAADR, 10]
    - [AIBR, SAADL, 2]
    - [AIBR, SAADR, 2]
    normalize: true
  group: [out_AIB, in_SAA]
  scale: 0.01762
- from: AIB
  to: FLP
  map:
    contacts:
    - [AIBL, FLPL, 1]
    normalize: true
  group: [out_AIB, in_FLP]
  scale: 0.01762
- from: AIB
  to: RIF
  map:
    contacts:
    - [AIBL, RIFL, 1]
    normalize: true
  group: [out_AIB, in_RIF]
  scale: 0.01762
- from: AIB
  to: SMDV
  map:
    contacts:
    - [AIBL, SMDVR, 4]
    - [AIBR, SMDVL, 7]
    normalize: true
  group: [out_AIB, in_SMD]
  scale: 0.01762
- from: AIB
  to: SIBV
  map:
    contacts:
    - [AIBL, SIBVR, 2]
    normalize: true
  group: [out_AIB, in_SIB]
  scale: 0.01762
- from: AIB
  to: RMF
  map:
    contacts:
    - [AIBL, RMFR, 6]
    - [AIBR, RMFL, 1]
    normalize: true
  group: [out_AIB, in_RMF]
  scale: 0.01762
- from: SAAV
  to: AIB
  map:
    contacts:
    - [SAAVL, AIBL, 1]
    - [SAAVR, AIBR, 1]
    normalize: true
  group: [out_SAA, in_AIB]
  scale: 0.01762
- from: SAAV
  to: OLL
  map:
    contacts:
    - [SAAVL, OLLR, 1]
    normalize: true
  group: [out_SAA, in_OLL]
  scale: 0.01762
- from: SAAV
  to: SMDV
  map:
    contacts:
    - [SAAVL, SMDVL, 1]
    normalize: true
  group: [out_SAA, in_SMD]
  scale: 0.01762
- from: SAAV
  to: SMBD
  map:
    contacts:
    - [SAAVL, SMBDR, 2]
    - [SAAVR, SMBDL, 1]
    normalize: true
  group: [out_SAA, in_SMB]
  scale: 0.01762
- from: SAAV
  to: AVA
  map:
    contacts:
    - [SAAVL, AVAL, 56]
    - [SAAVR, AVAR, 39]
    normalize: true
  group: [out_SAA, in_AVA]
  scale: 0.01762
- from: SAAV
  to: RIM
  map:
    contacts:
    - [SAAVL, RIML, 5]
    - [SAAVL, RIMR, 33]
    - [SAAVR, RIML, 12]
    - [SAAVR, RIMR, 7]
    normalize: true
  group: [out_SAA, in_RIM]
  scale: 0.01762
- from: SAAV
  to: SMDD
  map:
    contacts:
    - [SAAVL, SMDDR, 18]
    - [SAAVR, SMDDL, 17]
    normalize: true
  group: [out_SAA, in_SMD]
  scale: 0.01762
- from: SAAV
  to: SABD
  map:
    contacts:
    - [SAAVL, SABD, 1]
    normalize: true
  group: [out_SAA, in_SAB]
  scale: 0.01762
- from: SAAV
  to: MV
  map:
    contacts:
    - [SAAVL, MVR03, 7]
    - [SAAVL, MVR04, 3]
    - [SAAVL, MVR06, 2]
    - [SAAVL, MVL09, 1]
    - [SAAVR, MVL04, 3]
    - [SAAVR, MVL03, 7]
    - [SAAVR, MVL06, 2]
    normalize: true
  group: [out_SAA, in_M]
  scale: 0.5285
- from: SAAV
  to: RMF
  map:
    contacts:
    - [SAAVL, RMFR, 11]
    normalize: true
  group: [out_SAA, in_RMF]
  scale: 0.01762
- from: RIA
  to: AIZ
  map:
    contacts:
    - [RIAL, AIZL, 1]
    normalize: true
  group: [out_RIA, in_AIZ]
  scale: 0.01762
- from: RIA
  to: RIB
  map:
    contacts:
    - [RIAL, RIBL, 2]
    - [RIAR, RIBR, 1]
    normalize: true
  group: [out_RIA, in_RIB]
  scale: 0.01762
- from: RIA
  to: CEPD
  map:
    contacts:
    - [RIAL, CEPDL, 1]
    normalize: true
  group: [out_RIA, in_CEP]
  scale: 0.01762
- from: RIA
  to: RIR
  map:
    contacts:
    - [RIAL, RIR, 3]
    normalize: true
  group: [out_RIA, in_RIR]
  scale: 0.01762
- from: RIA
  to: RIA
  map:
    contacts:
    - [RIAL, RIAR, 23]
    - [RIAR, RIAL, 38]
    - [RIAR, RIAR, 3]
    normalize: true
  group: [out_RIA, in_RIA]
  scale: 0.01762
- from: RIA
  to: URX
  map:
    contacts:
    - [RIAL, URXL, 2]
    normalize: true
  group: [out_RIA, in_URX]
  scale: 0.01762
- from: RIA
  to: RIV
  map:
    contacts:
    - [RIAL, RIVL, 8]
    - [RIAL, RIVR, 12]
    - [RIAR, RIVL, 3]
    - [RIAR, RIVR, 3]
    normalize: true
  group: [out_RIA, in_RIV]
  scale: 0.01762
- from: RIA
  to: SMDV
  map:
    contacts:
    - [RIAL, SMDVL, 14]
    - [RIAL, SMDVR, 32]
    - [RIAR, SMDVL, 43]
    - [RIAR, SMDVR, 26]
    normalize: true
  group: [out_RIA, in_SMD]
  scale: 0.01762
- from: RIA
  to: SMBD
  map:
    contacts:
    - [RIAL, SMBDR, 7]
    - [RIAR, SMBDR, 2]
    normalize: true
  group: [out_RIA, in_SMB]
  scale: 0.01762
- from: RIA
  to: AVA
  map:
    contacts:
    - [RIAL, AVAL, 2]
    - [RIAR, AVAR, 2]
    normalize: true
  group: [out_RIA, in_AVA]
  scale: 0.01762
- from: RIA
  to: RIM
  map:
    contacts:
    - [RIAL, RIML, 2]
    - [RIAL, RIMR, 2]
    normalize: true
  group: [out_RIA, in_RIM]
  scale: 0.01762
- from: RIA
  to: BAG
  map:
    contacts:
    - [RIAL, BAGR, 2]
    normalize: true
  group: [out_RIA, in_BAG]
  scale: 0.01762
- from: RIA
  to: AQR
  map:
    contacts:
    - [RIAL, AQR, 4]
    normalize: true
  group: [out_RIA, in_AQR]
  scale: 0.01762
- from: RIA
  to: RMDD
  map:
    contacts:
    - [RIAL, RMDDL, 48]
    - [RIAL, RMDDR, 35]
    - [RIAR, RMDDL, 48]
    - [RIAR, RMDDR, 53]
    normalize: true
  group: [out_RIA, in_RMD_dv]
  scale: 0.01762
- from: RIA
  to: RMD
  map:
    contacts:
    - [RIAL, RMDR, 17]
    - [RIAL, RMDL, 26]
    - [RIAR, RMDR, 35]
    - [RIAR, RMDL, 9]
    normalize: true
  group: [out_RIA, in_RMD]
  scale: 0.01762
- from: RIA
  to: SIAD
  map:
    contacts:
    - [RIAL, SIADL, 3]
    - [RIAR, SIADR, 4]
    normalize: true
  group: [out_RIA, in_SIA]
  scale: 0.01762
- from: RIA
  to: SIAV
  map:
    contacts:
    - [RIAL, SIAVR, 2]
    - [RIAR, SIAVL, 7]
    normalize: true
  group: [out_RIA, in_SIA]
  scale: 0.01762
- from: RIA
  to: SMDD
  map:
    contacts:
    - [RIAL, SMDDR, 33]
    - [RIAL, SMDDL, 22]
    - [RIAR, SMDDR, 26]
    - [RIAR, SMDDL, 32]
    normalize: true
  group: [out_RIA, in_SMD]
  scale: 0.01762
- from: RIA
  to: SAAD
  map:
    contacts:
    - [RIAL, SAADL, 1]
    - [RIAR, SAADR, 1]
    normalize: true
  group: [out_RIA, in_SAA]
  scale: 0.01762
- from: RIA
  to: RMDV
  map:
    contacts:
    - [RIAL, RMDVL, 48]
    - [RIAL, RMDVR, 48]
    - [RIAR, RMDVL, 57]
    - [RIAR, RMDVR, 47]
    normalize: true
  group: [out_RIA, in_RMD_dv]
  scale: 0.01762
- from: RMF
  to: SMDV
  map:
    contacts:
    - [RMFL, SMDVL, 1]
    normalize: true
  group: [out_RMF, in_SMD]
  scale: 0.01762
- from: RMF
  to: BAG
  map:
    contacts:
    - [RMFL, BAGL, 1]
    normalize: true
  group: [out_RMF, in_BAG]
  scale: 0.01762
- from: RMF
  to: RIB
  map:
    contacts:
    - [RMFL, RIBR, 1]
    normalize: true
  group: [out_RMF, in_RIB]
  scale: 0.01762
- from: RMF
  to: RMD
  map:
    contacts:
    - [RMFL, RMDR, 13]
    - [RMFR, RMDR, 1]
    - [RMFR, RMDL, 6]
    normalize: true
  group: [out_RMF, in_RMD]
  scale: 0.01762
- from: RMF
  to: RMH
  map:
    contacts:
    - [RMFL, RMHL, 2]
    normalize: true
  group: [out_RMF, in_RMH]
  scale: 0.01762
- from: RMF
  to: SAAV
  map:
    contacts:
    - [RMFL, SAAVR, 1]
    normalize: true
  group: [out_RMF, in_SAA]
  scale: 0.01762
- from: RMF
  to: RIS
  map:
    contacts:
    - [RMFL, RIS, 1]
    normalize: true
  group: [out_RMF, in_RIS]
  scale: 0.01762
- from: RMF
  to: AVK
  map:
    contacts:
    - [RMFL, AVKL, 9]
    - [RMFL, AVKR, 14]
    - [RMFR, AVKL, 7]
    - [RMFR, AVKR, 9]
    normalize: true
  group: [out_RMF, in_AVK]
  scale: 0.01762
- from: RMF
  to: RIM
  map:
    contacts:
    - [RMFL, RIMR, 2]
    normalize: true
  group: [out_RMF, in_RIM]
  scale: 0.01762
- from: RMF
  to: PVT
  map:
    contacts:
    - [RMFL, PVT, 3]
    normalize: true
  group: [out_RMF, in_PVT]
  scale: 0.01762
- from: RMF
  to: DVC
  map:
    contacts:
    - [RMFL, DVC, 1]
    - [RMFR, DVC, 2]
    normalize: true
  group: [out_RMF, in_DVC]
  scale: 0.01762
- from: ASI
  to: ASH
  map:
    contacts:
    - [ASIR, ASHR, 2]
    normalize: true
  group: [out_ASI, in_ASH]
  scale: 0.01762
- from: ASI
  to: ADL
  map:
    contacts:
    - [ASIR, ADLR, 1]
    normalize: true
  group: [out_ASI, in_ADL]
  scale: 0.01762
- from: ASG
  to: ASE
  map:
    contacts:
    - [ASGR, ASER, 3]
    normalize: true
  group: [out_ASG, in_ASE]
  scale: 0.01762
- from: ASG
  to: AIY
  map:
    contacts:
    - [ASGR, AIYR, 1]
    normalize: true
  group: [out_ASG, in_AIY]
  scale: 0.01762
- from: ASE
  to: ASJ
  map:
    contacts:
    - [ASEL, ASJL, 1]
    normalize: true
  group: [out_ASE, in_ASJ]
  scale: 0.01762
- from: ASE
  to: AWB
  map:
    contacts:
    - [ASEL, AWBL, 1]
    normalize: true
  group: [out_ASE, in_AWB]
  scale: 0.01762
- from: ASE
  to: ADF
  map:
    contacts:
    - [ASEL, ADFR, 1]
    normalize: true
  group: [out_ASE, in_ADF]
  scale: 0.01762
- from: ASE
  to: RIR
  map:
    contacts:
    - [ASEL, RIR, 1]
    normalize: true
  group: [out_ASE, in_RIR]
  scale: 0.01762
- from: ASE
  to: RIA
  map:
    contacts:
    - [ASEL, RIAR, 2]
    normalize: true
  group: [out_ASE, in_RIA]
  scale: 0.01762
- from: ASE
  to: IL2
  map:
    contacts:
    - [ASEL, IL2R, 1]
    normalize: true
  group: [out_ASE, in_IL2]
  scale: 0.01762
- from: ASE
  to: OLL
  map:
    contacts:
    - [ASEL, OLLR, 1]
    normalize: true
  group: [out_ASE, in_OLL]
  scale: 0.01762
- from: ASH
  to: AWA
  map:
    contacts:
    - [ASHR, AWAR, 1]
    normalize: true
  group: [out_ASH, in_AWA]
  scale: 0.01762
- from: ASH
  to: ASH
  map:
    contacts:
    - [ASHR, ASHR, 2]
    normalize: true
  group: [out_ASH, in_ASH]
  scale: 0.01762
- from: ASH
  to: ADL
  map:
    contacts:
    - [ASHR, ADLR, 13]
    - [ASHL, ADLL, 6]
    normalize: true
  group: [out_ASH, in_ADL]
  scale: 0.01762
- from: ASH
  to: AIA
  map:
    contacts:
    - [ASHR, AIAR, 28]
    - [ASHL, AIAL, 24]
    normalize: true
  group: [out_ASH, in_AIA]
  scale: 0.01762
- from: ASH
  to: AIB
  map:
    contacts:
    - [ASHR, AIBR, 7]
    - [ASHL, AIBL, 13]
    normalize: true
  group: [out_ASH, in_AIB]
  scale: 0.01762
- from: ASH
  to: HSN
  map:
    contacts:
    - [ASHR, HSNL, 4]
    - [ASHR, HSNR, 5]
    - [ASHL, HSNL, 2]
    normalize: true
  group: [out_ASH, in_HSN]
  scale: 0.01762
- from: ASH
  to: AWB
  map:
    contacts:
    - [ASHR, AWBL, 1]
    normalize: true
  group: [out_ASH, in_AWB]
  scale: 0.01762
- from: ASH
  to: ADF
  map:
    contacts:
    - [ASHR, ADFR, 3]
    - [ASHL, ADFL, 6]
    normalize: true
  group: [out_ASH, in_ADF]
  scale: 0.01762
- from: ASH
  to: RIA
  map:
    contacts:
    - [ASHR, RIAR, 3]
    - [ASHL, RIAL, 9]
    normalize: true
  group: [out_ASH, in_RIA]
  scale: 0.01762
- from: ASH
  to: AVB
  map:
    contacts:
    - [ASHR, AVBR, 6]
    - [ASHL, AVBL, 14]
    normalize: true
  group: [out_ASH, in_AVB]
  scale: 0.01762
- from: ASH
  to: ADA
  map:
    contacts:
    - [ASHR, ADAR, 5]
    - [ASHL, ADAL, 2]
    normalize: true
  group: [out_ASH, in_ADA]
  scale: 0.01762
- from: ASH
  to: AVH
  map:
    contacts:
    - [ASHR, AVHL, 1]
    - [ASHL, AVHR, 2]
    normalize: true
  group: [out_ASH, in_AVH]
  scale: 0.01762
- from: ASH
  to: PVP
  map:
    contacts:
    - [ASHR, PVPR, 1]
    normalize: true
  group: [out_ASH, in_PVP]
  scale: 0.01762
- from: ASH
  to: SMBV
  map:
    contacts:
    - [ASHR, SMBVR, 7]
    normalize: true
  group: [out_ASH, in_SMB]
  scale: 0.01762
- from: ASH
  to: AVD
  map:
    contacts:
    - [ASHR, AVDL, 27]
    - [ASHR, AVDR, 2]
    - [ASHL, AVDL, 7]
    - [ASHL, AVDR, 20]
    normalize: true
  group: [out_ASH, in_AVD]
  scale: 0.01762
- from: ASH
  to: AVA
  map:
    contacts:
    - [ASHR, AVAR, 10]
    - [ASHL, AVAL, 15]
    - [ASHL, AVAR, 1]
    normalize: true
  group: [out_ASH, in_AVA]
  scale: 0.01762
- from: ASH
  to: RMG
  map:
    contacts:
    - [ASHR, RMGR, 6]
    normalize: true
  group: [out_ASH, in_RMG]
  scale: 0.01762
- from: ASH
  to: AVE
  map:
    contacts:
    - [ASHR, AVER, 7]
    normalize: true
  group: [out_ASH, in_AVE]
  scale: 0.01762
- from: ASH
  to: PVC
  map:
    contacts:
    - [ASHR, PVCL, 3]
    normalize: true
  group: [out_ASH, in_PVC]
  scale: 0.01762
- from: ADL
  to: ASE
  map:
    contacts:
    - [ADLR, ASER, 2]
    - [ADLL, ASER, 12]
    - [ADLL, ASEL, 1]
    normalize: true
  group: [out_ADL, in_ASE]
  scale: 0.01762
- from: ADL
  to: AWC
  map:
    contacts:
    - [ADLR, AWCR, 7]
    - [ADLL, AWCL, 2]
    normalize: true
  group: [out_ADL, in_AWC]
  scale: 0.01762
- from: ADL
  to: CEPV
  map:
    contacts:
    - [ADLR, CEPVR, 1]
    normalize: true
  group: [out_ADL, in_CEP]
  scale: 0.01762
- from: ADL
  to: ASH
  map:
    contacts:
    - [ADLR, ASHR, 4]
    - [ADLL, ASHL, 6]
    normalize: true
  group: [out_ADL, in_ASH]
  scale: 0.01762
- from: ADL
  to: ADL
  map:
    contacts:
    - [ADLR, ADLR, 3]
    normalize: true
  group: [out_ADL, in_ADL]
  scale: 0.01762
- from: ADL
  to: AIA
  map:
    contacts:
    - [ADLR, AIAR, 22]
    - [ADLL, AIAL, 19]
    normalize: true
  group: [out_ADL, in_AIA]
  scale: 0.01762
- from: ADL
  to: AIB
  map:
    contacts:
    - [ADLR, AIBR, 27]
    - [ADLL, AIBL, 26]
    normalize: true
  group: [out_ADL, in_AIB]
  scale: 0.01762
- from: ADL
  to: RIF
  map:
    contacts:
    - [ADLR, RIFR, 2]
    normalize: true
  group: [out_ADL, in_RIF]
  scale: 0.01762
- from: ADL
  to: AVB
  map:
    contacts:
    - [ADLR, AVBL, 3]
    - [ADLR, AVBR, 7]
    - [ADLL, AVBL, 12]
    normalize: true
  group: [out_ADL, in_AVB]
  scale: 0.01762
- from: ADL
  to: OLQV
  map:
    contacts:
    - [ADLR, OLQVR, 1]
    - [ADLL, OLQVL, 2]
    normalize: true
  group: [out_ADL, in_OLQ]
  scale: 0.01762
- from: ADL
  to: OLL
  map:
    contacts:
    - [ADLR, OLLR, 1]
    normalize: true
  group: [out_ADL, in_OLL]
  scale: 0.01762
- from: ADL
  to: URX
  map:
    contacts:
    - [ADLR, URXR, 8]
    normalize: true
  group: [out_ADL, in_URX]
  scale: 0.01762
- from: ADL
  to: ADA
  map:
    contacts:
    - [ADLR, ADAR, 1]
    - [ADLL, ADAL, 1]
    normalize: true
  group: [out_ADL, in_ADA]
  scale: 0.01762
- from: ADL
  to: SMBV
  map:
    contacts:
    - [ADLR, SMBVR, 5]
    - [ADLL, SMBVL, 5]
    normalize: true
  group: [out_ADL, in_SMB]
  scale: 0.01762
- from: ADL
  to: AVD
  map:
    contacts:
    - [ADLR, AVDL, 26]
    - [ADLR, AVDR, 3]
    - [ADLL, AVDL, 4]
    - [ADLL, AVDR, 15]
    normalize: true
  group: [out_ADL, in_AVD]
  scale: 0.01762
- from: ADL
  to: AVA
  map:
    contacts:
    - [ADLR, AVAR, 8]
    - [ADLL, AVAL, 9]
    - [ADLL, AVAR, 5]
    normalize: true
  group: [out_ADL, in_AVA]
  scale: 0.01762
- from: ADL
  to: PVC
  map:
    contacts:
    - [ADLR, PVCL, 3]
    normalize: true
  group: [out_ADL, in_PVC]
  scale: 0.01762
- from: ADL
  to: AVJ
  map:
    contacts:
    - [ADLR, AVJL, 2]
    - [ADLR, AVJR, 3]
    - [ADLL, AVJL, 3]
    - [ADLL, AVJR, 9]
    normalize: true
  group: [out_ADL, in_AVJ]
  scale: 0.01762
- from: ADL
  to: URB
  map:
    contacts:
    - [ADLR, URBR, 6]
    normalize: true
  group: [out_ADL, in_URB]
  scale: 0.01762
- from: ADL
  to: RIC
  map:
    contacts:
    - [ADLR, RICL, 1]
    - [ADLR, RICR, 5]
    normalize: true
  group: [out_ADL, in_RIC]
  scale: 0.01762
- from: ADL
  to: RIP
  map:
    contacts:
    - [ADLR, RIPR, 2]
    - [ADLL, RIPL, 3]
    normalize: true
  group: [out_ADL, in_RIP]
  scale: 0.01762
- from: ADL
  to: SIBV
  map:
    contacts:
    - [ADLR, SIBVL, 2]
    normalize: true
  group: [out_ADL, in_SIB]
  scale: 0.01762
- from: AIA
  to: AWA
  map:
    contacts:
    - [AIAR, AWAR, 4]
    normalize: true
  group: [out_AIA, in_AWA]
  scale: 0.01762
- from: AIA
  to: ASI
  map:
    contacts:
    - [AIAR, ASIR, 2]
    normalize: true
  group: [out_AIA, in_ASI]
  scale: 0.01762
- from: AIA
  to: AIA
  map:
    contacts:
    - [AIAR, AIAR, 1]
    normalize: true
  group: [out_AIA, in_AIA]
  scale: 0.01762
- from: AIB
  to: AWC
  map:
    contacts:
    - [AIBR, AWCR, 1]
    normalize: true
  group: [out_AIB, in_AWC]
  scale: 0.01762
- from: AIB
  to: AIY
  map:
    contacts:
    - [AIBR, AIYR, 1]
    normalize: true
  group: [out_AIB, in_AIY]
  scale: 0.01762
- from: AIB
  to: RIA
  map:
    contacts:
    - [AIBR, RIAL, 2]
    normalize: true
  group: [out_AIB, in_RIA]
  scale: 0.01762
- from: AIB
  to: ADL
  map:
    contacts:
    - [AIBR, ADLR, 1]
    normalize: true
  group: [out_AIB, in_ADL]
  scale: 0.01762
- from: AIB
  to: AIA
  map:
    contacts:
    - [AIBR, AIAR, 1]
    normalize: true
  group: [out_AIB, in_AIA]
  scale: 0.01762
- from: AIB
  to: AUA
  map:
    contacts:
    - [AIBR, AUAL, 1]
    normalize: true
  group: [out_AIB, in_AUA]
  scale: 0.01762
- from: AIB
  to: RIC
  map:
    contacts:
    - [AIBR, RICR, 1]
    normalize: true
  group: [out_AIB, in_RIC]
  scale: 0.01762
- from: AIB
  to: AQR
  map:
    contacts:
    - [AIBR, AQR, 1]
    normalize: true
  group: [out_AIB, in_AQR]
  scale: 0.01762
- from: AIB
  to: DVA
  map:
    contacts:
    - [AIBR, DVA, 1]
    normalize: true
  group: [out_AIB, in_DVA]
  scale: 0.01762
- from: AIB
  to: VB
  map:
    contacts:
    - [AIBR, VB1, 3]
    normalize: true
  group: [out_AIB, in_B]
  scale: 0.01762
- from: AIB
  to: SIBD
  map:
    contacts:
    - [AIBR, SIBDR, 1]
    - [AIBR, SIBDL, 1]
    normalize: true
  group: [out_AIB, in_SIB]
  scale: 0.01762
- from: ASJ
  to: ASK
  map:
    contacts:
    - [ASJL, ASKL, 12]
    - [ASJL, ASKR, 1]
    - [ASJR, ASKR, 12]
    normalize: true
  group: [out_ASJ, in_ASK]
  scale: 0.01762
- from: ASJ
  to: CEPD
  map:
    contacts:
    - [ASJL, CEPDL, 1]
    normalize: true
  group: [out_ASJ, in_CEP]
  scale: 0.01762
- from: ASJ
  to: ALA
  map:
    contacts:
    - [ASJL, ALA, 3]
    normalize: true
  group: [out_ASJ, in_ALA]
  scale: 0.01762
- from: ASJ
  to: PVQ
  map:
    contacts:
    - [ASJL, PVQL, 34]
    - [ASJR, PVQR, 19]
    normalize: true
  group: [out_ASJ, in_PVQ]
  scale: 0.01762
- from: ASJ
  to: HSN
  map:
    contacts:
    - [ASJL, HSNL, 1]
    - [ASJL, HSNR, 1]
    - [ASJR, HSNR, 1]
    normalize: true
  group: [out_ASJ, in_HSN]
  scale: 0.01762
- from: ASK
  to: AWA
  map:
    contacts:
    - [ASKR, AWAR, 2]
    normalize: true
  group: [out_ASK, in_AWA]
  scale: 0.01762
- from: ASK
  to: CEPV
  map:
    contacts:
    - [ASKR, CEPVR, 2]
    normalize: true
  group: [out_ASK, in_CEP]
  scale: 0.01762
- from: ASK
  to: ASG
  map:
    contacts:
    - [ASKR, ASGR, 1]
    normalize: true
  group: [out_ASK, in_ASG]
  scale: 0.01762
- from: ASK
  to: ADL
  map:
    contacts:
    - [ASKR, ADLR, 3]
    normalize: true
  group: [out_ASK, in_ADL]
  scale: 0.01762
- from: ASK
  to: ALA
  map:
    contacts:
    - [ASKR, ALA, 1]
    normalize: true
  group: [out_ASK, in_ALA]
  scale: 0.01762
- from: ASK
  to: HSN
  map:
    contacts:
    - [ASKR, HSNL, 1]
    normalize: true
  group: [out_ASK, in_HSN]
  scale: 0.01762
- from: ASK
  to: RIF
  map:
    contacts:
    - [ASKR, RIFR, 1]
    normalize: true
  group: [out_ASK, in_RIF]
  scale: 0.01762
- from: CEPD
  to: RIP
  map:
    contacts:
    - [CEPDL, RIPL, 8]
    normalize: true
  group: [out_CEP, in_RIP]
  scale: 0.01762
- from: CEPD
  to: RIB
  map:
    contacts:
    - [CEPDL, RIBL, 3]
    - [CEPDR, RIBR, 3]
    normalize: true
  group: [out_CEP, in_RIB]
  scale: 0.01762
- from: CEPD
  to: AFD
  map:
    contacts:
    - [CEPDL, AFDL, 2]
    normalize: true
  group: [out_CEP, in_AFD]
  scale: 0.01762
- from: CEPD
  to: RIH
  map:
    contacts:
    - [CEPDL, RIH, 1]
    - [CEPDR, RIH, 4]
    normalize: true
  group: [out_CEP, in_RIH]
  scale: 0.01762
- from: CEPD
  to: SMBD
  map:
    contacts:
    - [CEPDL, SMBDR, 5]
    - [CEPDR, SMBDL, 1]
    normalize: true
  group: [out_CEP, in_SMB]
  scale: 0.01762
- from: CEPD
  to: AVE
  map:
    contacts:
    - [CEPDL, AVER, 13]
    - [CEPDR, AVEL, 9]
    normalize: true
  group: [out_CEP, in_AVE]
  scale: 0.01762
- from: CEPD
  to: RIC
  map:
    contacts:
    - [CEPDL, RICL, 11]
    - [CEPDL, RICR, 8]
    - [CEPDR, RICL, 13]
    - [CEPDR, RICR, 19]
    normalize: true
  group: [out_CEP, in_RIC]
  scale: 0.01762
- from: CEPD
  to: AIN
  map:
    contacts:
    - [CEPDL, AINL, 2]
    normalize: true
  group: [out_CEP, in_AIN]
  scale: 0.01762
- from: CEPD
  to: IL1D
  map:
    contacts:
    - [CEPDL, IL1DL, 18]
    - [CEPDR, IL1DR, 15]
    normalize: true
  group: [out_CEP, in_IL1_dv]
  scale: 0.01762
- from: CEPD
  to: RMG
  map:
    contacts:
    - [CEPDL, RMGL, 6]
    - [CEPDR, RMGR, 1]
    normalize: true
  group: [out_CEP, in_RMG]
  scale: 0.01762
- from: CEPD
  to: CEPD
  map:
    contacts:
    - [CEPDL, CEPDR, 1]
    - [CEPDR, CEPDR, 6]
    normalize: true
  group: [out_CEP, in_CEP]
  scale: 0.01762
- from: CEPD
  to: RMDD
  map:
    contacts:
    - [CEPDL, RMDDL, 2]
    normalize: true
  group: [out_CEP, in_RMD_dv]
  scale: 0.01762
- from: CEPD
  to: RMH
  map:
    contacts:
    - [CEPDL, RMHL, 1]
    - [CEPDL, RMHR, 8]
    - [CEPDR, RMHL, 7]
    - [CEPDR, RMHR, 1]
    normalize: true
  group: [out_CEP, in_RMH]
  scale: 0.01762
- from: CEPD
  to: SIAD
  map:
    contacts:
    - [CEPDL, SIADR, 4]
    normalize: true
  group: [out_CEP, in_SIA]
  scale: 0.01762
- from: CEPD
  to: RMDV
  map:
    contacts:
    - [CEPDL, RMDVL, 13]
    - [CEPDR, RMDVR, 3]
    normalize: true
  group: [out_CEP, in_RMD_dv]
  scale: 0.01762
- from: CEPD
  to: ALM
  map:
    contacts:
    - [CEPDL, ALML, 2]
    normalize: true
  group: [out_CEP, in_ALM]
  scale: 0.01762
- from: CEPD
  to: RIS
  map:
    contacts:
    - [CEPDL, RIS, 3]
    normalize: true
  group: [out_CEP, in_RIS]
  scale: 0.01762
- from: CEPD
  to: URYD
  map:
    contacts:
    - [CEPDL, URYDL, 7]
    - [CEPDR, URYDR, 3]
    normalize: true
  group: [out_CEP, in_URY]
  scale: 0.01762
- from: CEPD
  to: OLL
  map:
    contacts:
    - [CEPDL, OLLL, 8]
    - [CEPDR, OLLR, 13]
    normalize: true
  group: [out_CEP, in_OLL]
  scale: 0.01762
- from: CEPD
  to: URB
  map:
    contacts:
    - [CEPDL, URBL, 11]
    - [CEPDR, URBR, 14]
    normalize: true
  group: [out_CEP, in_URB]
  scale: 0.01762
- from: CEPD
  to: SIBD
  map:
    contacts:
    - [CEPDL, SIBDR, 2]
    normalize: true
  group: [out_CEP, in_SIB]
  scale: 0.01762
- from: CEPD
  to: MD
  map:
    contacts:
    - [CEPDL, MDL05, 2]
    - [CEPDR, MDR03, 5]
    - [CEPDR, MDR05, 2]
    normalize: true
  group: [out_CEP, in_M]
  scale: 0.5285
- from: CEPD
  to: IL2D
  map:
    contacts:
    - [CEPDL, IL2DL, 1]
    normalize: true
  group: [out_CEP, in_IL2_dv]
  scale: 0.01762
- from: CEPD
  to: OLQD
  map:
    contacts:
    - [CEPDL, OLQDL, 27]
    - [CEPDR, OLQDR, 20]
    normalize: true
  group: [out_CEP, in_OLQ]
  scale: 0.01762
- from: CEPD
  to: URAD
  map:
    contacts:
    - [CEPDL, URADL, 8]
    - [CEPDR, URADR, 3]
    normalize: true
  group: [out_CEP, in_URA]
  scale: 0.01762
- from: ALA
  to: ASJ
  map:
    contacts:
    - [ALA, ASJR, 4]
    normalize: true
  group: [out_ALA, in_ASJ]
  scale: 0.01762
- from: ALA
  to: RIA
  map:
    contacts:
    - [ALA, RIAR, 2]
    normalize: true
  group: [out_ALA, in_RIA]
  scale: 0.01762
- from: ALA
  to: AVD
  map:
    contacts:
    - [ALA, AVDR, 1]
    normalize: true
  group: [out_ALA, in_AVD]
  scale: 0.01762
- from: ALA
  to: AVE
  map:
    contacts:
    - [ALA, AVER, 4]
    - [ALA, AVEL, 8]
    normalize: true
  group: [out_ALA, in_AVE]
  scale: 0.01762
- from: ALA
  to: RMD
  map:
    contacts:
    - [ALA, RMDR, 3]
    normalize: true
  group: [out_ALA, in_RMD]
  scale: 0.01762
- from: ALA
  to: PVD
  map:
    contacts:
    - [ALA, PVDL, 75]
    - [ALA, PVDR, 75]
    normalize: true
  group: [out_ALA, in_PVD]
  scale: 0.01762
- from: ALA
  to: CAN
  map:
    contacts:
    - [ALA, CANL, 30]
    - [ALA, CANR, 30]
    normalize: true
  group: [out_ALA, in_CAN]
  scale: 0.01762
- from: PVQ
  to: ASK
  map:
    contacts:
    - [PVQL, ASKL, 12]
    - [PVQR, ASKR, 6]
    normalize: true
  group: [out_PVQ, in_ASK]
  scale: 0.01762
- from: PVQ
  to: AIA
  map:
    contacts:
    - [PVQL, AIAL, 10]
    - [PVQR, AIAL, 1]
    - [PVQR, AIAR, 12]
    normalize: true
  group: [out_PVQ, in_AIA]
  scale: 0.01762
- from: PVQ
  to: ASJ
  map:
    contacts:
    - [PVQL, ASJL, 3]
    - [PVQR, ASJL, 1]
    normalize: true
  group: [out_PVQ, in_ASJ]
  scale: 0.01762
- from: PVQ
  to: HSN
  map:
    contacts:
    - [PVQL, HSNL, 3]
    - [PVQL, HSNR, 6]
    normalize: true
  group: [out_PVQ, in_HSN]
  scale: 0.01762
- from: PVQ
  to: AWA
  map:
    contacts:
    - [PVQL, AWAL, 1]
    - [PVQR, AWAR, 4]
    normalize: true
  group: [out_PVQ, in_AWA]
  scale: 0.01762
- from: PVQ
  to: AVH
  map:
    contacts:
    - [PVQL, AVHR, 1]
    normalize: true
  group: [out_PVQ, in_AVH]
  scale: 0.01762
- from: PVQ
  to: RMG
  map:
    contacts:
    - [PVQL, RMGL, 1]
    - [PVQR, RMGR, 1]
    normalize: true
  group: [out_PVQ, in_RMG]
  scale: 0.01762
- from: PVQ
  to: PVP
  map:
    contacts:
    - [PVQL, PVPL, 1]
    normalize: true
  group: [out_PVQ, in_PVP]
  scale: 0.01762
- from: PVQ
  to: DA
  map:
    contacts:
    - [PVQL, DA8, 1]
    normalize: true
  group: [out_PVQ, in_A]
  scale: 0.01762
- from: PVQ
  to: MV
  map:
    contacts:
    - [PVQL, MVR10, 1]
    normalize: true
  group: [out_PVQ, in_M]
  scale: 0.5285
- from: PVQ
  to: DD
  map:
    contacts:
    - [PVQL, DD6, 1]
    - [PVQR, DD1, 1]
    - [PVQR, DD6, 2]
    normalize: true
  group: [out_PVQ, in_D]
  scale: 0.01762
- from: HSN
  to: AWA
  map:
    contacts:
    - [HSNL, AWAR, 3]
    normalize: true
  group: [out_HSN, in_AWA]
  scale: 0.01762
- from: HSN
  to: ASK
  map:
    contacts:
    - [HSNL, ASKL, 3]
    - [HSNL, ASKR, 2]
    normalize: true
  group: [out_HSN, in_ASK]
  scale: 0.01762
- from: HSN
  to: AIA
  map:
    contacts:
    - [HSNL, AIAL, 8]
    - [HSNR, AIAL, 3]
    normalize: true
  group: [out_HSN, in_AIA]
  scale: 0.01762
- from: HSN
  to: AIZ
  map:
    contacts:
    - [HSNL, AIZL, 6]
    - [HSNL, AIZR, 3]
    - [HSNR, AIZL, 3]
    - [HSNR, AIZR, 1]
    normalize: true
  group: [out_HSN, in_AIZ]
  scale: 0.01762
- from: HSN
  to: ASH
  map:
    contacts:
    - [HSNL, ASHR, 1]
    - [HSNL, ASHL, 3]
    - [HSNR, ASHL, 4]
    normalize: true
  group: [out_HSN, in_ASH]
  scale: 0.01762
- from: HSN
  to: ADL
  map:
    contacts:
    - [HSNL, ADLR, 1]
    - [HSNL, ADLL, 1]
    normalize: true
  group: [out_HSN, in_ADL]
  scale: 0.01762
- from: HSN
  to: PVQ
  map:
    contacts:
    - [HSNL, PVQL, 1]
    - [HSNR, PVQR, 1]
    normalize: true
  group: [out_HSN, in_PVQ]
  scale: 0.01762
- from: HSN
  to: HSN
  map:
    contacts:
    - [HSNL, HSNL, 1]
    - [HSNL, HSNR, 5]
    - [HSNR, HSNL, 1]
    normalize: true
  group: [out_HSN, in_HSN]
  scale: 0.01762
- from: HSN
  to: ASJ
  map:
    contacts:
    - [HSNL, ASJR, 2]
    normalize: true
  group: [out_HSN, in_ASJ]
  scale: 0.01762
- from: HSN
  to: AWB
  map:
    contacts:
    - [HSNL, AWBL, 5]
    - [HSNL, AWBR, 3]
    - [HSNR, AWBL, 2]
    normalize: true
  group: [out_HSN, in_AWB]
  scale: 0.01762
- from: HSN
  to: RIR
  map:
    contacts:
    - [HSNL, RIR, 3]
    normalize: true
  group: [out_HSN, in_RIR]
  scale: 0.01762
- from: HSN
  to: AIM
  map:
    contacts:
    - [HSNL, AIMR, 2]
    normalize: true
  group: [out_HSN, in_AIM]
  scale: 0.01762
- from: HSN
  to: AVF
  map:
    contacts:
    - [HSNL, AVFL, 11]
    - [HSNL, AVFR, 4]
    - [HSNR, AVFL, 4]
    - [HSNR, AVFR, 2]
    normalize: true
  group: [out_HSN, in_AVF]
  scale: 0.01762
- from: HSN
  to: RIM
  map:
    contacts:
    - [HSNL, RIML, 4]
    - [HSNR, RIML, 1]
    - [HSNR, RIMR, 1]
    normalize: true
  group: [out_HSN, in_RIM]
  scale: 0.01762
- from: HSN
  to: RMG
  map:
    contacts:
    - [HSNL, RMGR, 1]
    - [HSNR, RMGR, 1]
    normalize: true
  group: [out_HSN, in_RMG]
  scale: 0.01762
- from: HSN
  to: AVJ
  map:
    contacts:
    - [HSNL, AVJL, 3]
    - [HSNR, AVJL, 3]
    normalize: true
  group: [out_HSN, in_AVJ]
  scale: 0.01762
- from: HSN
  to: RIF
  map:
    contacts:
    - [HSNL, RIFL, 9]
    - [HSNR, RIFR, 6]
    normalize: true
  group: [out_HSN, in_RIF]
  scale: 0.01762
- from: HSN
  to: MV
  map:
    contacts:
    - [HSNL, MVR11, 1]
    - [HSNL, MVL11, 1]
    - [HSNL, MVL16, 1]
    - [HSNL, MVL15, 3]
    - [HSNR, MVR10, 4]
    - [HSNR, MVR09, 1]
    - [HSNR, MVR16, 2]
    - [HSNR, MVR15, 1]
    normalize: true
  group: [out_HSN, in_M]
  scale: 0.5285
- from: HSN
  to: VC
  map:
    contacts:
    - [HSNL, VC5, 9]
    - [HSNR, VC2, 6]
    - [HSNR, VC3, 1]
    - [HSNR, VC5, 2]
    - [HSNR, VC4, 1]
    normalize: true
  group: [out_HSN, in_VC]
  scale: 0.01762
- from: HSN
  to: AIB
  map:
    contacts:
    - [HSNR, AIBL, 2]
    normalize: true
  group: [out_HSN, in_AIB]
  scale: 0.01762
- from: HSN
  to: AVH
  map:
    contacts:
    - [HSNR, AVHR, 2]
    - [HSNR, AVHL, 2]
    normalize: true
  group: [out_HSN, in_AVH]
  scale: 0.01762
- from: HSN
  to: PVP
  map:
    contacts:
    - [HSNR, PVPR, 1]
    normalize: true
  group: [out_HSN, in_PVP]
  scale: 0.01762
- from: HSN
  to: AVD
  map:
    contacts:
    - [HSNR, AVDR, 1]
    normalize: true
  group: [out_HSN, in_AVD]
  scale: 0.01762
- from: HSN
  to: AVE
  map:
    contacts:
    - [HSNR, AVER, 1]
    - [HSNR, AVEL, 1]
    normalize: true
  group: [out_HSN, in_AVE]
  scale: 0.01762
- from: HSN
  to: RMDD
  map:
    contacts:
    - [HSNR, RMDDR, 1]
    normalize: true
  group: [out_HSN, in_RMD_dv]
  scale: 0.01762
- from: HSN
  to: BDU
  map:
    contacts:
    - [HSNR, BDUR, 2]
    normalize: true
  group: [out_HSN, in_BDU]
  scale: 0.01762
- from: HSN
  to: PVN
  map:
    contacts:
    - [HSNR, PVNR, 2]
    normalize: true
  group: [out_HSN, in_PVN]
  scale: 0.01762
- from: HSN
  to: SABD
  map:
    contacts:
    - [HSNR, SABD, 1]
    normalize: true
  group: [out_HSN, in_SAB]
  scale: 0.01762
- from: HSN
  to: VA
  map:
    contacts:
    - [HSNR, VA6, 2]
    normalize: true
  group: [out_HSN, in_A]
  scale: 0.01762
- from: HSN
  to: PVT
  map:
    contacts:
    - [HSNR, PVT, 1]
    normalize: true
  group: [out_HSN, in_PVT]
  scale: 0.01762
- from: HSN
  to: DA
  map:
    contacts:
    - [HSNR, DA5, 2]
    - [HSNR, DA6, 1]
    normalize: true
  group: [out_HSN, in_A]
  scale: 0.01762
- from: HSN
  to: SABV
  map:
    contacts:
    - [HSNR, SABVR, 1]
    normalize: true
  group: [out_HSN, in_SAB]
  scale: 0.01762
- from: HSN
  to: AS
  map:
    contacts:
    - [HSNR, AS5, 2]
    normalize: true
  group: [out_HSN, in_AS]
  scale: 0.01762
- from: HSN
  to: DB
  map:
    contacts:
    - [HSNR, DB5, 1]
    normalize: true
  group: [out_HSN, in_B]
  scale: 0.01762
- from: PVQ
  to: ASE
  map:
    contacts:
    - [PVQR, ASER, 2]
    normalize: true
  group: [out_PVQ, in_ASE]
  scale: 0.01762
- from: PVQ
  to: RIF
  map:
    contacts:
    - [PVQR, RIFR, 4]
    normalize: true
  group: [out_PVQ, in_RIF]
  scale: 0.01762
- from: PVQ
  to: AIM
  map:
    contacts:
    - [PVQR, AIMR, 2]
    normalize: true
  group: [out_PVQ, in_AIM]
  scale: 0.01762
- from: PVQ
  to: AVB
  map:
    contacts:
    - [PVQR, AVBR, 1]
    normalize: true
  group: [out_PVQ, in_AVB]
  scale: 0.01762
- from: PVQ
  to: AVL
  map:
    contacts:
    - [PVQR, AVL, 2]
    normalize: true
  group: [out_PVQ, in_AVL]
  scale: 0.01762
- from: PVQ
  to: PVT
  map:
    contacts:
    - [PVQR, PVT, 1]
    normalize: true
  group: [out_PVQ, in_PVT]
  scale: 0.01762
- from: PVQ
  to: DVC
  map:
    contacts:
    - [PVQR, DVC, 1]
    normalize: true
  group: [out_PVQ, in_DVC]
  scale: 0.01762
- from: PVQ
  to: AVF
  map:
    contacts:
    - [PVQR, AVFR, 1]
    normalize: true
  group: [out_PVQ, in_AVF]
  scale: 0.01762
- from: PVQ
  to: VD
  map:
    contacts:
    - [PVQR, VD1, 1]
    normalize: true
  group: [out_PVQ, in_D]
  scale: 0.01762
- from: PVQ
  to: VC
  map:
    contacts:
    - [PVQR, VC2, 1]
    normalize: true
  group: [out_PVQ, in_VC]
  scale: 0.01762
- from: AWA
  to: ASH
  map:
    contacts:
    - [AWAL, ASHL, 2]
    normalize: true
  group: [out_AWA, in_ASH]
  scale: 0.01762
- from: AWA
  to: ADA
  map:
    contacts:
    - [AWAL, ADAL, 2]
    normalize: true
  group: [out_AWA, in_ADA]
  scale: 0.01762
- from: AWB
  to: ADF
  map:
    contacts:
    - [AWBL, ADFL, 25]
    - [AWBR, ADFR, 7]
    normalize: true
  group: [out_AWB, in_ADF]
  scale: 0.01762
- from: AWB
  to: AWC
  map:
    contacts:
    - [AWBL, AWCL, 1]
    normalize: true
  group: [out_AWB, in_AWC]
  scale: 0.01762
- from: AWB
  to: AIY
  map:
    contacts:
    - [AWBL, AIYL, 1]
    - [AWBR, AIYR, 1]
    normalize: true
  group: [out_AWB, in_AIY]
  scale: 0.01762
- from: AWB
  to: AIA
  map:
    contacts:
    - [AWBL, AIAL, 4]
    normalize: true
  group: [out_AWB, in_AIA]
  scale: 0.01762
- from: AWB
  to: AIZ
  map:
    contacts:
    - [AWBL, AIZL, 15]
    - [AWBR, AIZR, 8]
    normalize: true
  group: [out_AWB, in_AIZ]
  scale: 0.01762
- from: AWB
  to: RIA
  map:
    contacts:
    - [AWBL, RIAL, 10]
    - [AWBR, RIAR, 3]
    normalize: true
  group: [out_AWB, in_RIA]
  scale: 0.01762
- from: AWB
  to: ASE
  map:
    contacts:
    - [AWBL, ASEL, 1]
    - [AWBR, ASER, 1]
    normalize: true
  group: [out_AWB, in_ASE]
  scale: 0.01762
- from: AWB
  to: AIB
  map:
    contacts:
    - [AWBL, AIBR, 1]
    normalize: true
  group: [out_AWB, in_AIB]
  scale: 0.01762
- from: AWB
  to: HSN
  map:
    contacts:
    - [AWBL, HSNL, 1]
    - [AWBR, HSNL, 2]
    - [AWBR, HSNR, 2]
    normalize: true
  group: [out_AWB, in_HSN]
  scale: 0.01762
- from: AWB
  to: AWA
  map:
    contacts:
    - [AWBL, AWAL, 2]
    normalize: true
  group: [out_AWB, in_AWA]
  scale: 0.01762
- from: AWB
  to: ASH
  map:
    contacts:
    - [AWBL, ASHL, 2]
    - [AWBR, ASHR, 2]
    normalize: true
  group: [out_AWB, in_ASH]
  scale: 0.01762
- from: AWB
  to: AVH
  map:
    contacts:
    - [AWBL, AVHR, 2]
    normalize: true
  group: [out_AWB, in_AVH]
  scale: 0.01762
- from: AWB
  to: RIG
  map:
    contacts:
    - [AWBL, RIGL, 2]
    normalize: true
  group: [out_AWB, in_RIG]
  scale: 0.01762
- from: AWB
  to: AVB
  map:
    contacts:
    - [AWBL, AVBL, 2]
    - [AWBR, AVBR, 2]
    normalize: true
  group: [out_AWB, in_AVB]
  scale: 0.01762
- from: AWB
  to: SMBD
  map:
    contacts:
    - [AWBL, SMBDL, 2]
    normalize: true
  group: [out_AWB, in_SMB]
  scale: 0.01762
- from: AWB
  to: SMBV
  map:
    contacts:
    - [AWBL, SMBVL, 3]
    normalize: true
  group: [out_AWB, in_SMB]
  scale: 0.01762
- from: AFD
  to: ASE
  map:
    contacts:
    - [AFDL, ASER, 1]
    - [AFDL, ASEL, 1]
    - [AFDR, ASER, 4]
    - [AFDR, ASEL, 1]
    normalize: true
  group: [out_AFD, in_ASE]
  scale: 0.01762
- from: AFD
  to: AIY
  map:
    contacts:
    - [AFDL, AIYL, 25]
    - [AFDR, AIYR, 29]
    normalize: true
  group: [out_AFD, in_AIY]
  scale: 0.01762
- from: AFD
  to: AIB
  map:
    contacts:
    - [AFDL, AIBL, 1]
    normalize: true
  group: [out_AFD, in_AIB]
  scale: 0.01762
- from: AFD
  to: AWB
  map:
    contacts:
    - [AFDL, AWBL, 4]
    normalize: true
  group: [out_AFD, in_AWB]
  scale: 0.01762
- from: AFD
  to: AFD
  map:
    contacts:
    - [AFDL, AFDL, 1]
    - [AFDR, AFDL, 1]
    normalize: true
  group: [out_AFD, in_AFD]
  scale: 0.01762
- from: AFD
  to: AIN
  map:
    contacts:
    - [AFDL, AINR, 3]
    normalize: true
  group: [out_AFD, in_AIN]
  scale: 0.01762
- from: ASH
  to: RIP
  map:
    contacts:
    - [ASHL, RIPL, 4]
    normalize: true
  group: [out_ASH, in_RIP]
  scale: 0.01762
- from: ASH
  to: ASK
  map:
    contacts:
    - [ASHL, ASKL, 1]
    normalize: true
  group: [out_ASH, in_ASK]
  scale: 0.01762
- from: ASH
  to: AIZ
  map:
    contacts:
    - [ASHL, AIZL, 3]
    normalize: true
  group: [out_ASH, in_AIZ]
  scale: 0.01762
- from: ASH
  to: RIR
  map:
    contacts:
    - [ASHL, RIR, 4]
    normalize: true
  group: [out_ASH, in_RIR]
  scale: 0.01762
- from: ASH
  to: URX
  map:
    contacts:
    - [ASHL, URXL, 2]
    normalize: true
  group: [out_ASH, in_URX]
  scale: 0.01762
- from: ASH
  to: AVF
  map:
    contacts:
    - [ASHL, AVFL, 2]
    normalize: true
  group: [out_ASH, in_AVF]
  scale: 0.01762
- from: ASH
  to: RIM
  map:
    contacts:
    - [ASHL, RIML, 4]
    normalize: true
  group: [out_ASH, in_RIM]
  scale: 0.01762
- from: ADA
  to: RIP
  map:
    contacts:
    - [ADAL, RIPL, 4]
    - [ADAR, RIPR, 9]
    normalize: true
  group: [out_ADA, in_RIP]
  scale: 0.01762
- from: ADA
  to: AIA
  map:
    contacts:
    - [ADAL, AIAL, 2]
    normalize: true
  group: [out_ADA, in_AIA]
  scale: 0.01762
- from: ADA
  to: AIB
  map:
    contacts:
    - [ADAL, AIBL, 2]
    - [ADAL, AIBR, 2]
    - [ADAR, AIBL, 1]
    - [ADAR, AIBR, 3]
    normalize: true
  group: [out_ADA, in_AIB]
  scale: 0.01762
- from: ADA
  to: ADA
  map:
    contacts:
    - [ADAL, ADAL, 6]
    normalize: true
  group: [out_ADA, in_ADA]
  scale: 0.01762
- from: ADA
  to: AVB
  map:
    contacts:
    - [ADAL, AVBL, 5]
    - [ADAL, AVBR, 21]
    - [ADAR, AVBL, 8]
    - [ADAR, AVBR, 15]
    normalize: true
  group: [out_ADA, in_AVB]
  scale: 0.01762
- from: ADA
  to: ADL
  map:
    contacts:
    - [ADAL, ADLL, 2]
    normalize: true
  group: [out_ADA, in_ADL]
  scale: 0.01762
- from: ADA
  to: URX
  map:
    contacts:
    - [ADAL, URXL, 2]
    - [ADAR, URXR, 2]
    normalize: true
  group: [out_ADA, in_URX]
  scale: 0.01762
- from: ADA
  to: AVA
  map:
    contacts:
    - [ADAL, AVAL, 3]
    - [ADAL, AVAR, 7]
    - [ADAR, AVAR, 8]
    normalize: true
  group: [out_ADA, in_AVA]
  scale: 0.01762
- from: ADA
  to: AVD
  map:
    contacts:
    - [ADAL, AVDL, 1]
    - [ADAL, AVDR, 2]
    - [ADAR, AVDL, 2]
    - [ADAR, AVDR, 3]
    normalize: true
  group: [out_ADA, in_AVD]
  scale: 0.01762
- from: ADA
  to: RIM
  map:
    contacts:
    - [ADAL, RIML, 9]
    - [ADAR, RIMR, 15]
    normalize: true
  group: [out_ADA, in_RIM]
  scale: 0.01762
- from: ADA
  to: AVJ
  map:
    contacts:
    - [ADAL, AVJR, 11]
    - [ADAR, AVJL, 13]
    normalize: true
  group: [out_ADA, in_AVJ]
  scale: 0.01762
- from: ADA
  to: RIC
  map:
    contacts:
    - [ADAL, RICL, 3]
    - [ADAL, RICR, 1]
    normalize: true
  group: [out_ADA, in_RIC]
  scale: 0.01762
- from: ADA
  to: AVE
  map:
    contacts:
    - [ADAL, AVEL, 3]
    - [ADAR, AVEL, 1]
    normalize: true
  group: [out_ADA, in_AVE]
  scale: 0.01762
- from: ADA
  to: PVP
  map:
    contacts:
    - [ADAL, PVPL, 1]
    normalize: true
  group: [out_ADA, in_PVP]
  scale: 0.01762
- from: ADA
  to: SMDV
  map:
    contacts:
    - [ADAL, SMDVR, 3]
    - [ADAR, SMDVL, 1]
    normalize: true
  group: [out_ADA, in_SMD]
  scale: 0.01762
- from: ADA
  to: URAV
  map:
    contacts:
    - [ADAL, URAVL, 1]
    normalize: true
  group: [out_ADA, in_URA]
  scale: 0.01762
- from: AWB
  to: ASG
  map:
    contacts:
    - [AWBR, ASGR, 1]
    normalize: true
  group: [out_AWB, in_ASG]
  scale: 0.01762
- from: AWB
  to: RIR
  map:
    contacts:
    - [AWBR, RIR, 7]
    normalize: true
  group: [out_AWB, in_RIR]
  scale: 0.01762
- from: AWB
  to: RIF
  map:
    contacts:
    - [AWBR, RIFR, 1]
    normalize: true
  group: [out_AWB, in_RIF]
  scale: 0.01762
- from: AWB
  to: URYV
  map:
    contacts:
    - [AWBR, URYVR, 1]
    normalize: true
  group: [out_AWB, in_URY]
  scale: 0.01762
- from: AWB
  to: OLQV
  map:
    contacts:
    - [AWBR, OLQVR, 1]
    normalize: true
  group: [out_AWB, in_OLQ]
  scale: 0.01762
- from: AWB
  to: AIM
  map:
    contacts:
    - [AWBR, AIMR, 1]
    normalize: true
  group: [out_AWB, in_AIM]
  scale: 0.01762
- from: ADF
  to: AWA
  map:
    contacts:
    - [ADFR, AWAR, 1]
    normalize: true
  group: [out_ADF, in_AWA]
  scale: 0.01762
- from: ADF
  to: AIY
  map:
    contacts:
    - [ADFR, AIYR, 2]
    normalize: true
  group: [out_ADF, in_AIY]
  scale: 0.01762
- from: ADF
  to: ASH
  map:
    contacts:
    - [ADFR, ASHR, 6]
    normalize: true
  group: [out_ADF, in_ASH]
  scale: 0.01762
- from: ADF
  to: ADF
  map:
    contacts:
    - [ADFR, ADFR, 1]
    normalize: true
  group: [out_ADF, in_ADF]
  scale: 0.01762
- from: ADF
  to: URYV
  map:
    contacts:
    - [ADFR, URYVR, 2]
    normalize: true
  group: [out_ADF, in_URY]
  scale: 0.01762
- from: ADF
  to: OLQV
  map:
    contacts:
    - [ADFR, OLQVR, 1]
    normalize: true
  group: [out_ADF, in_OLQ]
  scale: 0.01762
- from: ADF
  to: BAG
  map:
    contacts:
    - [ADFR, BAGL, 6]
    normalize: true
  group: [out_ADF, in_BAG]
  scale: 0.01762
- from: ADF
  to: RIH
  map:
    contacts:
    - [ADFR, RIH, 2]
    normalize: true
  group: [out_ADF, in_RIH]
  scale: 0.01762
- from: ADF
  to: AVH
  map:
    contacts:
    - [ADFR, AVHL, 1]
    normalize: true
  group: [out_ADF, in_AVH]
  scale: 0.01762
- from: ADF
  to: PVP
  map:
    contacts:
    - [ADFR, PVPR, 1]
    normalize: true
  group: [out_ADF, in_PVP]
  scale: 0.01762
- from: RIR
  to: ADF
  map:
    contacts:
    - [RIR, ADFL, 1]
    - [RIR, ADFR, 4]
    normalize: true
  group: [out_RIR, in_ADF]
  scale: 0.01762
- from: RIR
  to: AIZ
  map:
    contacts:
    - [RIR, AIZL, 12]
    - [RIR, AIZR, 15]
    normalize: true
  group: [out_RIR, in_AIZ]
  scale: 0.01762
- from: RIR
  to: RIA
  map:
    contacts:
    - [RIR, RIAL, 11]
    - [RIR, RIAR, 4]
    normalize: true
  group: [out_RIR, in_RIA]
  scale: 0.01762
- from: RIR
  to: ASH
  map:
    contacts:
    - [RIR, ASHR, 1]
    - [RIR, ASHL, 1]
    normalize: true
  group: [out_RIR, in_ASH]
  scale: 0.01762
- from: RIR
  to: HSN
  map:
    contacts:
    - [RIR, HSNL, 1]
    normalize: true
  group: [out_RIR, in_HSN]
  scale: 0.01762
- from: RIR
  to: AWB
  map:
    contacts:
    - [RIR, AWBR, 1]
    normalize: true
  group: [out_RIR, in_AWB]
  scale: 0.01762
- from: RIR
  to: AFD
  map:
    contacts:
    - [RIR, AFDR, 1]
    normalize: true
  group: [out_RIR, in_AFD]
  scale: 0.01762
- from: RIR
  to: RIG
  map:
    contacts:
    - [RIR, RIGR, 4]
    - [RIR, RIGL, 2]
    normalize: true
  group: [out_RIR, in_RIG]
  scale: 0.01762
- from: RIR
  to: AIM
  map:
    contacts:
    - [RIR, AIMR, 1]
    normalize: true
  group: [out_RIR, in_AIM]
  scale: 0.01762
- from: RIR
  to: URX
  map:
    contacts:
    - [RIR, URXL, 9]
    - [RIR, URXR, 6]
    normalize: true
  group: [out_RIR, in_URX]
  scale: 0.01762
- from: RIR
  to: AUA
  map:
    contacts:
    - [RIR, AUAL, 7]
    normalize: true
  group: [out_RIR, in_AUA]
  scale: 0.01762
- from: RIR
  to: ADA
  map:
    contacts:
    - [RIR, ADAR, 1]
    normalize: true
  group: [out_RIR, in_ADA]
  scale: 0.01762
- from: RIR
  to: PVP
  map:
    contacts:
    - [RIR, PVPR, 1]
    - [RIR, PVPL, 2]
    normalize: true
  group: [out_RIR, in_PVP]
  scale: 0.01762
- from: RIR
  to: RMG
  map:
    contacts:
    - [RIR, RMGR, 1]
    - [RIR, RMGL, 1]
    normalize: true
  group: [out_RIR, in_RMG]
  scale: 0.01762
- from: RIR
  to: BAG
  map:
    contacts:
    - [RIR, BAGR, 1]
    normalize: true
  group: [out_RIR, in_BAG]
  scale: 0.01762
- from: RIR
  to: AVE
  map:
    contacts:
    - [RIR, AVEL, 4]
    normalize: true
  group: [out_RIR, in_AVE]
  scale: 0.01762
- from: RIR
  to: AQR
  map:
    contacts:
    - [RIR, AQR, 2]
    normalize: true
  group: [out_RIR, in_AQR]
  scale: 0.01762
- from: RIR
  to: DVA
  map:
    contacts:
    - [RIR, DVA, 9]
    normalize: true
  group: [out_RIR, in_DVA]
  scale: 0.01762
- from: AUA
  to: AIY
  map:
    contacts:
    - [AUAR, AIYR, 1]
    - [AUAL, AIYL, 1]
    normalize: true
  group: [out_AUA, in_AIY]
  scale: 0.01762
- from: AUA
  to: AIZ
  map:
    contacts:
    - [AUAR, AIZR, 2]
    - [AUAL, AIZL, 2]
    normalize: true
  group: [out_AUA, in_AIZ]
  scale: 0.01762
- from: AUA
  to: AIN
  map:
    contacts:
    - [AUAR, AINR, 1]
    - [AUAR, AINL, 1]
    normalize: true
  group: [out_AUA, in_AIN]
  scale: 0.01762
- from: AUA
  to: RIA
  map:
    contacts:
    - [AUAR, RIAR, 22]
    - [AUAL, RIAL, 21]
    normalize: true
  group: [out_AUA, in_RIA]
  scale: 0.01762
- from: AUA
  to: BAG
  map:
    contacts:
    - [AUAR, BAGL, 1]
    - [AUAL, BAGR, 3]
    normalize: true
  group: [out_AUA, in_BAG]
  scale: 0.01762
- from: AUA
  to: URX
  map:
    contacts:
    - [AUAR, URXR, 5]
    - [AUAL, URXL, 1]
    normalize: true
  group: [out_AUA, in_URX]
  scale: 0.01762
- from: AUA
  to: AVA
  map:
    contacts:
    - [AUAR, AVAR, 3]
    - [AUAL, AVAL, 11]
    normalize: true
  group: [out_AUA, in_AVA]
  scale: 0.01762
- from: AUA
  to: AVE
  map:
    contacts:
    - [AUAR, AVER, 13]
    - [AUAL, AVEL, 9]
    normalize: true
  group: [out_AUA, in_AVE]
  scale: 0.01762
- from: AUA
  to: RIB
  map:
    contacts:
    - [AUAR, RIBR, 31]
    - [AUAL, RIBL, 35]
    normalize: true
  group: [out_AUA, in_RIB]
  scale: 0.01762
- from: AIZ
  to: AWA
  map:
    contacts:
    - [AIZR, AWAR, 1]
    normalize: true
  group: [out_AIZ, in_AWA]
  scale: 0.01762
- from: AIZ
  to: SIAD
  map:
    contacts:
    - [AIZR, SIADR, 1]
    normalize: true
  group: [out_AIZ, in_SIA]
  scale: 0.01762
- from: AIZ
  to: SMDD
  map:
    contacts:
    - [AIZR, SMDDR, 4]
    normalize: true
  group: [out_AIZ, in_SMD]
  scale: 0.01762
- from: RIF
  to: CEPV
  map:
    contacts:
    - [RIFR, CEPVR, 2]
    normalize: true
  group: [out_RIF, in_CEP]
  scale: 0.01762
- from: RIF
  to: AIZ
  map:
    contacts:
    - [RIFR, AIZL, 1]
    normalize: true
  group: [out_RIF, in_AIZ]
  scale: 0.01762
- from: RIF
  to: ASH
  map:
    contacts:
    - [RIFR, ASHR, 6]
    normalize: true
  group: [out_RIF, in_ASH]
  scale: 0.01762
- from: RIF
  to: ADL
  map:
    contacts:
    - [RIFR, ADLR, 1]
    normalize: true
  group: [out_RIF, in_ADL]
  scale: 0.01762
- from: RIF
  to: HSN
  map:
    contacts:
    - [RIFR, HSNL, 2]
    - [RIFR, HSNR, 3]
    normalize: true
  group: [out_RIF, in_HSN]
  scale: 0.01762
- from: RIF
  to: AWB
  map:
    contacts:
    - [RIFR, AWBR, 2]
    normalize: true
  group: [out_RIF, in_AWB]
  scale: 0.01762
- from: RIF
  to: AVB
  map:
    contacts:
    - [RIFR, AVBL, 1]
    - [RIFR, AVBR, 35]
    - [RIFL, AVBL, 26]
    - [RIFL, AVBR, 1]
    normalize: true
  group: [out_RIF, in_AVB]
  scale: 0.01762
- from: RIF
  to: RIA
  map:
    contacts:
    - [RIFR, RIAR, 1]
    normalize: true
  group: [out_RIF, in_RIA]
  scale: 0.01762
- from: RIF
  to: URX
  map:
    contacts:
    - [RIFR, URXR, 3]
    normalize: true
  group: [out_RIF, in_URX]
  scale: 0.01762
- from: RIF
  to: PVP
  map:
    contacts:
    - [RIFR, PVPR, 6]
    - [RIFL, PVPL, 8]
    normalize: true
  group: [out_RIF, in_PVP]
  scale: 0.01762
- from: RIF
  to: AVF
  map:
    contacts:
    - [RIFR, AVFL, 1]
    normalize: true
  group: [out_RIF, in_AVF]
  scale: 0.01762
- from: RIF
  to: PVC
  map:
    contacts:
    - [RIFR, PVCL, 1]
    - [RIFR, PVCR, 1]
    normalize: true
  group: [out_RIF, in_PVC]
  scale: 0.01762
- from: RIF
  to: AVJ
  map:
    contacts:
    - [RIFR, AVJL, 2]
    - [RIFR, AVJR, 2]
    - [RIFL, AVJR, 8]
    normalize: true
  group: [out_RIF, in_AVJ]
  scale: 0.01762
- from: RIF
  to: RIP
  map:
    contacts:
    - [RIFR, RIPR, 2]
    normalize: true
  group: [out_RIF, in_RIP]
  scale: 0.01762
- from: RIF
  to: RIF
  map:
    contacts:
    - [RIFR, RIFL, 1]
    normalize: true
  group: [out_RIF, in_RIF]
  scale: 0.01762
- from: RIF
  to: RIM
  map:
    contacts:
    - [RIFR, RIMR, 10]
    - [RIFL, RIML, 7]
    normalize: true
  group: [out_RIF, in_RIM]
  scale: 0.01762
- from: RIG
  to: AIB
  map:
    contacts:
    - [RIGR, AIBL, 2]
    - [RIGL, AIBR, 4]
    normalize: true
  group: [out_RIG, in_AIB]
  scale: 0.01762
- from: RIG
  to: AFD
  map:
    contacts:
    - [RIGR, AFDR, 1]
    normalize: true
  group: [out_RIG, in_AFD]
  scale: 0.01762
- from: RIG
  to: RIR
  map:
    contacts:
    - [RIGR, RIR, 5]
    - [RIGL, RIR, 8]
    normalize: true
  group: [out_RIG, in_RIR]
  scale: 0.01762
- from: RIG
  to: AIZ
  map:
    contacts:
    - [RIGR, AIZR, 5]
    - [RIGL, AIZL, 10]
    - [RIGL, AIZR, 2]
    normalize: true
  group: [out_RIG, in_AIZ]
  scale: 0.01762
- from: RIG
  to: URYV
  map:
    contacts:
    - [RIGR, URYVR, 2]
    normalize: true
  group: [out_RIG, in_URY]
  scale: 0.01762
- from: RIG
  to: OLQV
  map:
    contacts:
    - [RIGR, OLQVR, 2]
    - [RIGL, OLQVL, 2]
    normalize: true
  group: [out_RIG, in_OLQ]
  scale: 0.01762
- from: RIG
  to: RIA
  map:
    contacts:
    - [RIGR, RIAR, 3]
    normalize: true
  group: [out_RIG, in_RIA]
  scale: 0.01762
- from: RIG
  to: BAG
  map:
    contacts:
    - [RIGR, BAGL, 2]
    - [RIGL, BAGR, 3]
    normalize: true
  group: [out_RIG, in_BAG]
  scale: 0.01762
- from: RIG
  to: URX
  map:
    contacts:
    - [RIGR, URXR, 3]
    - [RIGL, URXL, 6]
    normalize: true
  group: [out_RIG, in_URX]
  scale: 0.01762
- from: RIG
  to: AVD
  map:
    contacts:
    - [RIGR, AVDL, 1]
    normalize: true
  group: [out_RIG, in_AVD]
  scale: 0.01762
- from: RIG
  to: AVE
  map:
    contacts:
    - [RIGR, AVER, 4]
    - [RIGL, AVER, 1]
    - [RIGL, AVEL, 7]
    normalize: true
  group: [out_RIG, in_AVE]
  scale: 0.01762
- from: RIG
  to: RIB
  map:
    contacts:
    - [RIGR, RIBR, 2]
    - [RIGL, RIBL, 3]
    normalize: true
  group: [out_RIG, in_RIB]
  scale: 0.01762
- from: RIG
  to: RMH
  map:
    contacts:
    - [RIGR, RMHL, 17]
    - [RIGL, RMHR, 23]
    normalize: true
  group: [out_RIG, in_RMH]
  scale: 0.01762
- from: RIG
  to: ALN
  map:
    contacts:
    - [RIGR, ALNR, 3]
    - [RIGL, ALNL, 6]
    normalize: true
  group: [out_RIG, in_ALN]
  scale: 0.01762
- from: RIG
  to: DVA
  map:
    contacts:
    - [RIGR, DVA, 4]
    - [RIGL, DVA, 1]
    normalize: true
  group: [out_RIG, in_DVA]
  scale: 0.01762
- from: RIG
  to: AVK
  map:
    contacts:
    - [RIGR, AVKL, 21]
    - [RIGR, AVKR, 5]
    - [RIGL, AVKR, 17]
    normalize: true
  group: [out_RIG, in_AVK]
  scale: 0.01762
- from: RIG
  to: PVT
  map:
    contacts:
    - [RIGR, PVT, 5]
    normalize: true
  group: [out_RIG, in_PVT]
  scale: 0.01762
- from: RIG
  to: DVC
  map:
    contacts:
    - [RIGR, DVC, 2]
    normalize: true
  group: [out_RIG, in_DVC]
  scale: 0.01762
- from: AIN
  to: ASG
  map:
    contacts:
    - [AINR, ASGL, 1]
    - [AINL, ASGR, 1]
    normalize: true
  group: [out_AIN, in_ASG]
  scale: 0.01762
- from: AIN
  to: ASE
  map:
    contacts:
    - [AINR, ASER, 3]
    - [AINR, ASEL, 1]
    - [AINL, ASEL, 1]
    normalize: true
  group: [out_AIN, in_ASE]
  scale: 0.01762
- from: AIN
  to: AWC
  map:
    contacts:
    - [AINR, AWCL, 2]
    normalize: true
  group: [out_AIN, in_AWC]
  scale: 0.01762
- from: AIN
  to: AIA
  map:
    contacts:
    - [AINR, AIAL, 2]
    - [AINL, AIAR, 1]
    normalize: true
  group: [out_AIN, in_AIA]
  scale: 0.01762
- from: AIN
  to: RIB
  map:
    contacts:
    - [AINR, RIBL, 8]
    - [AINL, RIBL, 2]
    - [AINL, RIBR, 3]
    normalize: true
  group: [out_AIN, in_RIB]
  scale: 0.01762
- from: AIN
  to: AIB
  map:
    contacts:
    - [AINR, AIBL, 2]
    normalize: true
  group: [out_AIN, in_AIB]
  scale: 0.01762
- from: AIN
  to: CEPD
  map:
    contacts:
    - [AINR, CEPDL, 2]
    normalize: true
  group: [out_AIN, in_CEP]
  scale: 0.01762
- from: AIN
  to: AFD
  map:
    contacts:
    - [AINR, AFDL, 9]
    - [AINR, AFDR, 3]
    - [AINL, AFDR, 10]
    normalize: true
  group: [out_AIN, in_AFD]
  scale: 0.01762
- from: AIN
  to: AUA
  map:
    contacts:
    - [AINR, AUAR, 2]
    - [AINR, AUAL, 1]
    - [AINL, AUAR, 2]
    normalize: true
  group: [out_AIN, in_AUA]
  scale: 0.01762
- from: AIN
  to: AIN
  map:
    contacts:
    - [AINR, AINR, 1]
    - [AINR, AINL, 1]
    normalize: true
  group: [out_AIN, in_AIN]
  scale: 0.01762
- from: AIN
  to: URX
  map:
    contacts:
    - [AINR, URXL, 2]
    - [AINR, URXR, 2]
    normalize: true
  group: [out_AIN, in_URX]
  scale: 0.01762
- from: AIN
  to: BAG
  map:
    contacts:
    - [AINR, BAGR, 9]
    - [AINL, BAGL, 5]
    normalize: true
  group: [out_AIN, in_BAG]
  scale: 0.01762
- from: AIN
  to: RID
  map:
    contacts:
    - [AINR, RID, 2]
    - [AINL, RID, 2]
    normalize: true
  group: [out_AIN, in_RID]
  scale: 0.01762
- from: AVH
  to: ADL
  map:
    contacts:
    - [AVHR, ADLR, 3]
    normalize: true
  group: [out_AVH, in_ADL]
  scale: 0.01762
- from: AVH
  to: ASK
  map:
    contacts:
    - [AVHR, ASKR, 1]
    normalize: true
  group: [out_AVH, in_ASK]
  scale: 0.01762
- from: AVH
  to: AWB
  map:
    contacts:
    - [AVHR, AWBL, 1]
    - [AVHL, AWBR, 3]
    normalize: true
  group: [out_AVH, in_AWB]
  scale: 0.01762
- from: AVH
  to: RIR
  map:
    contacts:
    - [AVHR, RIR, 8]
    - [AVHL, RIR, 2]
    normalize: true
  group: [out_AVH, in_RIR]
  scale: 0.01762
- from: AVH
  to: RIG
  map:
    contacts:
    - [AVHR, RIGL, 1]
    normalize: true
  group: [out_AVH, in_RIG]
  scale: 0.01762
- from: AVH
  to: AVB
  map:
    contacts:
    - [AVHR, AVBL, 3]
    - [AVHR, AVBR, 1]
    - [AVHL, AVBL, 2]
    - [AVHL, AVBR, 1]
    normalize: true
  group: [out_AVH, in_AVB]
  scale: 0.01762
- from: AVH
  to: SMBD
  map:
    contacts:
    - [AVHR, SMBDL, 3]
    - [AVHL, SMBDR, 4]
    normalize: true
  group: [out_AVH, in_SMB]
  scale: 0.01762
- from: AVH
  to: SMBV
  map:
    contacts:
    - [AVHR, SMBVL, 1]
    - [AVHL, SMBVR, 4]
    normalize: true
  group: [out_AVH, in_SMB]
  scale: 0.01762
- from: AVH
  to: AVH
  map:
    contacts:
    - [AVHR, AVHL, 1]
    - [AVHL, AVHR, 1]
    normalize: true
  group: [out_AVH, in_AVH]
  scale: 0.01762
- from: AVH
  to: AVA
  map:
    contacts:
    - [AVHR, AVAL, 1]
    - [AVHL, AVAR, 1]
    normalize: true
  group: [out_AVH, in_AVA]
  scale: 0.01762
- from: AVH
  to: AVF
  map:
    contacts:
    - [AVHR, AVFL, 2]
    - [AVHR, AVFR, 2]
    - [AVHL, AVFL, 1]
    - [AVHL, AVFR, 5]
    normalize: true
  group: [out_AVH, in_AVF]
  scale: 0.01762
- from: AVH
  to: AVD
  map:
    contacts:
    - [AVHR, AVDR, 1]
    - [AVHL, AVDL, 1]
    normalize: true
  group: [out_AVH, in_AVD]
  scale: 0.01762
- from: AVH
  to: AVJ
  map:
    contacts:
    - [AVHR, AVJR, 5]
    - [AVHL, AVJL, 4]
    - [AVHL, AVJR, 1]
    normalize: true
  group: [out_AVH, in_AVJ]
  scale: 0.01762
- from: AVH
  to: AQR
  map:
    contacts:
    - [AVHR, AQR, 1]
    normalize: true
  group: [out_AVH, in_AQR]
  scale: 0.01762
- from: AVH
  to: DVA
  map:
    contacts:
    - [AVHR, DVA, 1]
    normalize: true
  group: [out_AVH, in_DVA]
  scale: 0.01762
- from: AVH
  to: PVP
  map:
    contacts:
    - [AVHR, PVPL, 9]
    - [AVHL, PVPR, 2]
    - [AVHL, PVPL, 1]
    normalize: true
  group: [out_AVH, in_PVP]
  scale: 0.01762
- from: AVH
  to: AVG
  map:
    contacts:
    - [AVHR, AVG, 1]
    normalize: true
  group: [out_AVH, in_AVG]
  scale: 0.01762
- from: AVH
  to: MV
  map:
    contacts:
    - [AVHR, MVR09, 1]
    normalize: true
  group: [out_AVH, in_M]
  scale: 0.5285
- from: RIG
  to: ADF
  map:
    contacts:
    - [RIGL, ADFL, 1]
    normalize: true
  group: [out_RIG, in_ADF]
  scale: 0.01762
- from: RIG
  to: ADL
  map:
    contacts:
    - [RIGL, ADLL, 2]
    normalize: true
  group: [out_RIG, in_ADL]
  scale: 0.01762
- from: RIG
  to: RIH
  map:
    contacts:
    - [RIGL, RIH, 2]
    normalize: true
  group: [out_RIG, in_RIH]
  scale: 0.01762
- from: RIG
  to: RMG
  map:
    contacts:
    - [RIGL, RMGL, 6]
    normalize: true
  group: [out_RIG, in_RMG]
  scale: 0.01762
- from: RIG
  to: PVP
  map:
    contacts:
    - [RIGL, PVPL, 2]
    normalize: true
  group: [out_RIG, in_PVP]
  scale: 0.01762
- from: AVB
  to: AVB
  map:
    contacts:
    - [AVBL, AVBR, 6]
    - [AVBR, AVBL, 2]
    normalize: true
  group: [out_AVB, in_AVB]
  scale: 0.01762
- from: AVB
  to: PVP
  map:
    contacts:
    - [AVBL, PVPR, 3]
    normalize: true
  group: [out_AVB, in_PVP]
  scale: 0.01762
- from: AVB
  to: AVA
  map:
    contacts:
    - [AVBL, AVAL, 9]
    - [AVBL, AVAR, 14]
    - [AVBR, AVAL, 10]
    - [AVBR, AVAR, 14]
    normalize: true
  group: [out_AVB, in_AVA]
  scale: 0.01762
- from: AVB
  to: AVD
  map:
    contacts:
    - [AVBL, AVDR, 3]
    - [AVBR, AVDL, 4]
    normalize: true
  group: [out_AVB, in_AVD]
  scale: 0.01762
- from: AVB
  to: AVE
  map:
    contacts:
    - [AVBL, AVER, 1]
    - [AVBL, AVEL, 1]
    - [AVBR, AVER, 2]
    normalize: true
  group: [out_AVB, in_AVE]
  scale: 0.01762
- from: AVB
  to: AVJ
  map:
    contacts:
    - [AVBL, AVJR, 1]
    - [AVBR, AVJL, 2]
    normalize: true
  group: [out_AVB, in_AVJ]
  scale: 0.01762
- from: AVB
  to: SDQ
  map:
    contacts:
    - [AVBL, SDQL, 1]
    normalize: true
  group: [out_AVB, in_SDQ]
  scale: 0.01762
- from: AVB
  to: DVA
  map:
    contacts:
    - [AVBL, DVA, 2]
    normalize: true
  group: [out_AVB, in_DVA]
  scale: 0.01762
- from: AVB
  to: PVC
  map:
    contacts:
    - [AVBL, PVCR, 2]
    normalize: true
  group: [out_AVB, in_PVC]
  scale: 0.01762
- from: AVB
  to: PVN
  map:
    contacts:
    - [AVBL, PVNR, 3]
    normalize: true
  group: [out_AVB, in_PVN]
  scale: 0.01762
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
  group: [out_AVB, in_A]
  scale: 0.01762
- from: AVB
  to: AVL
  map:
    contacts:
    - [AVBL, AVL, 1]
    normalize: true
  group: [out_AVB, in_AVL]
  scale: 0.01762
- from: AVB
  to: VB
  map:
    contacts:
    - [AVBL, VB2, 3]
    normalize: true
  group: [out_AVB, in_B]
  scale: 0.01762
- from: AVB
  to: DA
  map:
    contacts:
    - [AVBL, DA5, 1]
    - [AVBL, DA7, 1]
    - [AVBR, DA3, 3]
    - [AVBR, DA7, 1]
    normalize: true
  group: [out_AVB, in_A]
  scale: 0.01762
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
  group: [out_AVB, in_AS]
  scale: 0.01762
- from: AVB
  to: VC
  map:
    contacts:
    - [AVBL, VC3, 3]
    normalize: true
  group: [out_AVB, in_VC]
  scale: 0.01762
- from: SMBD
  to: AIZ
  map:
    contacts:
    - [SMBDL, AIZL, 1]
    normalize: true
  group: [out_SMB, in_AIZ]
  scale: 0.01762
- from: SMBD
  to: SMBV
  map:
    contacts:
    - [SMBDL, SMBVL, 2]
    normalize: true
  group: [out_SMB, in_SMB]
  scale: 0.01762
- from: SMBD
  to: RIH
  map:
    contacts:
    - [SMBDL, RIH, 2]
    normalize: true
  group: [out_SMB, in_RIH]
  scale: 0.01762
- from: SMBD
  to: SIAD
  map:
    contacts:
    - [SMBDL, SIADL, 19]
    - [SMBDR, SIADR, 20]
    normalize: true
  group: [out_SMB, in_SIA]
  scale: 0.01762
- from: SMBD
  to: ALN
  map:
    contacts:
    - [SMBDL, ALNR, 1]
    - [SMBDR, ALNL, 5]
    normalize: true
  group: [out_SMB, in_ALN]
  scale: 0.01762
- from: SMBD
  to: SAAV
  map:
    contacts:
    - [SMBDL, SAAVR, 9]
    - [SMBDR, SAAVL, 8]
    normalize: true
  group: [out_SMB, in_SAA]
  scale: 0.01762
- from: SMBD
  to: SIAV
  map:
    contacts:
    - [SMBDL, SIAVL, 3]
    - [SMBDR, SIAVR, 1]
    normalize: true
  group: [out_SMB, in_SIA]
  scale: 0.01762
- from: SMBD
  to: SDQ
  map:
    contacts:
    - [SMBDL, SDQR, 18]
    - [SMBDR, SDQL, 18]
    normalize: true
  group: [out_SMB, in_SDQ]
  scale: 0.01762
- from: SMBD
  to: SMDD
  map:
    contacts:
    - [SMBDL, SMDDL, 7]
    - [SMBDR, SMDDR, 4]
    normalize: true
  group: [out_SMB, in_SMD]
  scale: 0.01762
- from: SMBD
  to: MD
  map:
    contacts:
    - [SMBDL, MDR04, 9]
    - [SMBDL, MDR03, 6]
    - [SMBDL, MDR05, 9]
    - [SMBDL, MDR02, 11]
    - [SMBDL, MDR07, 9]
    - [SMBDL, MDR01, 4]
    - [SMBDL, MDR06, 10]
    - [SMBDL, MDR10, 9]
    - [SMBDL, MDR08, 12]
    - [SMBDL, MDR09, 9]
    - [SMBDL, MDR11, 9]
    - [SMBDL, MDR12, 9]
    - [SMBDL, MDR13, 9]
    - [SMBDL, MDR14, 9]
    - [SMBDL, MDR15, 9]
    - [SMBDL, MDR16, 3]
    - [SMBDR, MDL05, 20]
    - [SMBDR, MDR02, 3]
    - [SMBDR, MDL06, 7]
    - [SMBDR, MDL01, 5]
    - [SMBDR, MDL02, 11]
    - [SMBDR, MDR07, 9]
    - [SMBDR, MDR01, 3]
    - [SMBDR, MDL04, 3]
    - [SMBDR, MDL13, 9]
    - [SMBDR, MDL14, 9]
    - [SMBDR, MDL07, 9]
    - [SMBDR, MDL08, 12]
    - [SMBDR, MDL09, 9]
    - [SMBDR, MDL10, 9]
    - [SMBDR, MDL11, 9]
    - [SMBDR, MDL12, 9]
    - [SMBDR, MDL15, 9]
    - [SMBDR, MDL16, 3]
    normalize: true
  group: [out_SMB, in_M]
  scale: 0.5285
- from: SMBD
  to: RMED
  map:
    contacts:
    - [SMBDL, RMED, 4]
    - [SMBDR, RMED, 25]
    normalize: true
  group: [out_SMB, in_RME_dv]
  scale: 0.01762
- from: SMBV
  to: AVH
  map:
    contacts:
    - [SMBVL, AVHR, 1]
    - [SMBVR, AVHL, 2]
    normalize: true
  group: [out_SMB, in_AVH]
  scale: 0.01762
- from: SMBV
  to: SMBD
  map:
    contacts:
    - [SMBVL, SMBDL, 2]
    - [SMBVR, SMBDR, 2]
    normalize: true
  group: [out_SMB, in_SMB]
  scale: 0.01762
- from: SMBV
  to: AVB
  map:
    contacts:
    - [SMBVL, AVBR, 1]
    normalize: true
  group: [out_SMB, in_AVB]
  scale: 0.01762
- from: SMBV
  to: AIM
  map:
    contacts:
    - [SMBVL, AIML, 1]
    normalize: true
  group: [out_SMB, in_AIM]
  scale: 0.01762
- from: SMBV
  to: AVF
  map:
    contacts:
    - [SMBVL, AVFL, 1]
    normalize: true
  group: [out_SMB, in_AVF]
  scale: 0.01762
- from: SMBV
  to: AVJ
  map:
    contacts:
    - [SMBVL, AVJR, 1]
    normalize: true
  group: [out_SMB, in_AVJ]
  scale: 0.01762
- from: SMBV
  to: PLN
  map:
    contacts:
    - [SMBVL, PLNL, 5]
    - [SMBVR, PLNR, 5]
    normalize: true
  group: [out_SMB, in_PLN]
  scale: 0.01762
- from: SMBV
  to: SAAD
  map:
    contacts:
    - [SMBVL, SAADL, 16]
    - [SMBVR, SAADR, 12]
    normalize: true
  group: [out_SMB, in_SAA]
  scale: 0.01762
- from: SMBV
  to: SIAV
  map:
    contacts:
    - [SMBVL, SIAVL, 1]
    - [SMBVR, SIAVR, 1]
    normalize: true
  group: [out_SMB, in_SIA]
  scale: 0.01762
- from: SMBV
  to: PVP
  map:
    contacts:
    - [SMBVL, PVPL, 1]
    normalize: true
  group: [out_SMB, in_PVP]
  scale: 0.01762
- from: SMBV
  to: MV
  map:
    contacts:
    - [SMBVL, MVL01, 3]
    - [SMBVL, MVL05, 5]
    - [SMBVL, MVL07, 9]
    - [SMBVL, MVL02, 8]
    - [SMBVL, MVL04, 6]
    - [SMBVL, MVL10, 2]
    - [SMBVL, MVL11, 2]
    - [SMBVL, MVL13, 2]
    - [SMBVL, MVL12, 2]
    - [SMBVL, MVL16, 1]
    - [SMBVL, MVL09, 2]
    - [SMBVL, MVL03, 5]
    - [SMBVL, MVL06, 17]
    - [SMBVL, MVL15, 2]
    - [SMBVL, MVL08, 2]
    - [SMBVL, MVL14, 2]
    - [SMBVR, MVR07, 12]
    - [SMBVR, MVR10, 2]
    - [SMBVR, MVR03, 10]
    - [SMBVR, MVR05, 2]
    - [SMBVR, MVR08, 5]
    - [SMBVR, MVR04, 12]
    - [SMBVR, MVR02, 3]
    - [SMBVR, MVR11, 2]
    - [SMBVR, MVR13, 2]
    - [SMBVR, MVR14, 2]
    - [SMBVR, MVR09, 2]
    - [SMBVR, MVR16, 1]
    - [SMBVR, MVR06, 12]
    - [SMBVR, MVR01, 7]
    - [SMBVR, MVR12, 2]
    - [SMBVR, MVR15, 2]
    normalize: true
  group: [out_SMB, in_M]
  scale: 0.5285
- from: SMBV
  to: RMEV
  map:
    contacts:
    - [SMBVL, RMEV, 20]
    - [SMBVR, RMEV, 8]
    normalize: true
  group: [out_SMB, in_RME_dv]
  scale: 0.01762
- from: SMBV
  to: RMDV
  map:
    contacts:
    - [SMBVL, RMDVR, 1]
    normalize: true
  group: [out_SMB, in_RMD_dv]
  scale: 0.01762
- from: URYV
  to: CEPV
  map:
    contacts:
    - [URYVR, CEPVR, 1]
    - [URYVL, CEPVL, 3]
    normalize: true
  group: [out_URY, in_CEP]
  scale: 0.01762
- from: URYV
  to: AVB
  map:
    contacts:
    - [URYVR, AVBL, 5]
    - [URYVL, AVBR, 1]
    normalize: true
  group: [out_URY, in_AVB]
  scale: 0.01762
- from: URYV
  to: RIA
  map:
    contacts:
    - [URYVR, RIAR, 2]
    - [URYVL, RIAL, 2]
    normalize: true
  group: [out_URY, in_RIA]
  scale: 0.01762
- from: URYV
  to: SMDV
  map:
    contacts:
    - [URYVR, SMDVL, 11]
    - [URYVL, SMDVR, 13]
    normalize: true
  group: [out_URY, in_SMD]
  scale: 0.01762
- from: URYV
  to: ADA
  map:
    contacts:
    - [URYVR, ADAR, 1]
    - [URYVL, ADAL, 1]
    normalize: true
  group: [out_URY, in_ADA]
  scale: 0.01762
- from: URYV
  to: SMBD
  map:
    contacts:
    - [URYVR, SMBDR, 1]
    normalize: true
  group: [out_URY, in_SMB]
  scale: 0.01762
- from: URYV
  to: AVA
  map:
    contacts:
    - [URYVR, AVAL, 2]
    normalize: true
  group: [out_URY, in_AVA]
  scale: 0.01762
- from: URYV
  to: SIBV
  map:
    contacts:
    - [URYVR, SIBVL, 5]
    - [URYVL, SIBVL, 1]
    - [URYVL, SIBVR, 4]
    normalize: true
  group: [out_URY, in_SIB]
  scale: 0.01762
- from: URYV
  to: RIB
  map:
    contacts:
    - [URYVR, RIBR, 19]
    - [URYVL, RIBL, 9]
    normalize: true
  group: [out_URY, in_RIB]
  scale: 0.01762
- from: URYV
  to: AVE
  map:
    contacts:
    - [URYVR, AVEL, 26]
    - [URYVL, AVER, 23]
    normalize: true
  group: [out_URY, in_AVE]
  scale: 0.01762
- from: URYV
  to: RMDD
  map:
    contacts:
    - [URYVR, RMDDR, 32]
    - [URYVL, RMDDL, 23]
    normalize: true
  group: [out_URY, in_RMD_dv]
  scale: 0.01762
- from: URYV
  to: RMDV
  map:
    contacts:
    - [URYVR, RMDVL, 19]
    - [URYVL, RMDVR, 17]
    normalize: true
  group: [out_URY, in_RMD_dv]
  scale: 0.01762
- from: URYV
  to: AVL
  map:
    contacts:
    - [URYVR, AVL, 5]
    normalize: true
  group: [out_URY, in_AVL]
  scale: 0.01762
- from: URYV
  to: RMD
  map:
    contacts:
    - [URYVR, RMDL, 2]
    normalize: true
  group: [out_URY, in_RMD]
  scale: 0.01762
- from: URYV
  to: SIBD
  map:
    contacts:
    - [URYVR, SIBDR, 4]
    normalize: true
  group: [out_URY, in_SIB]
  scale: 0.01762
- from: URYV
  to: IL1V
  map:
    contacts:
    - [URYVR, IL1VR, 3]
    - [URYVL, IL1VL, 1]
    normalize: true
  group: [out_URY, in_IL1_dv]
  scale: 0.01762
- from: OLQV
  to: RIH
  map:
    contacts:
    - [OLQVR, RIH, 18]
    normalize: true
  group: [out_OLQ, in_RIH]
  scale: 0.01762
- from: OLQV
  to: RIC
  map:
    contacts:
    - [OLQVR, RICR, 3]
    - [OLQVL, RICL, 4]
    normalize: true
  group: [out_OLQ, in_RIC]
  scale: 0.01762
- from: OLQV
  to: RIP
  map:
    contacts:
    - [OLQVR, RIPR, 18]
    normalize: true
  group: [out_OLQ, in_RIP]
  scale: 0.01762
- from: OLQV
  to: RMDV
  map:
    contacts:
    - [OLQVR, RMDVL, 18]
    - [OLQVL, RMDVR, 14]
    normalize: true
  group: [out_OLQ, in_RMD_dv]
  scale: 0.01762
- from: OLQV
  to: RMH
  map:
    contacts:
    - [OLQVR, RMHR, 1]
    - [OLQVL, RMHL, 2]
    normalize: true
  group: [out_OLQ, in_RMH]
  scale: 0.01762
- from: OLQV
  to: RME
  map:
    contacts:
    - [OLQVR, RMER, 2]
    normalize: true
  group: [out_OLQ, in_RME]
  scale: 0.01762
- from: OLQV
  to: SIBD
  map:
    contacts:
    - [OLQVR, SIBDR, 18]
    - [OLQVL, SIBDL, 13]
    normalize: true
  group: [out_OLQ, in_SIB]
  scale: 0.01762
- from: OLQV
  to: IL1V
  map:
    contacts:
    - [OLQVR, IL1VR, 2]
    normalize: true
  group: [out_OLQ, in_IL1_dv]
  scale: 0.01762
- from: AIM
  to: CEPV
  map:
    contacts:
    - [AIMR, CEPVR, 1]
    normalize: true
  group: [out_AIM, in_CEP]
  scale: 0.01762
- from: AIM
  to: ASG
  map:
    contacts:
    - [AIMR, ASGR, 6]
    - [AIML, ASGL, 8]
    normalize: true
  group: [out_AIM, in_ASG]
  scale: 0.01762
- from: AIM
  to: AIA
  map:
    contacts:
    - [AIMR, AIAR, 10]
    - [AIML, AIAL, 11]
    normalize: true
  group: [out_AIM, in_AIA]
  scale: 0.01762
- from: AIM
  to: ASK
  map:
    contacts:
    - [AIMR, ASKR, 4]
    - [AIML, ASKL, 7]
    normalize: true
  group: [out_AIM, in_ASK]
  scale: 0.01762
- from: AIM
  to: ALA
  map:
    contacts:
    - [AIMR, ALA, 2]
    normalize: true
  group: [out_AIM, in_ALA]
  scale: 0.01762
- from: AIM
  to: HSN
  map:
    contacts:
    - [AIMR, HSNL, 3]
    - [AIMR, HSNR, 3]
    normalize: true
  group: [out_AIM, in_HSN]
  scale: 0.01762
- from: AIM
  to: ASJ
  map:
    contacts:
    - [AIMR, ASJR, 4]
    - [AIML, ASJL, 2]
    normalize: true
  group: [out_AIM, in_ASJ]
  scale: 0.01762
- from: AIM
  to: ADF
  map:
    contacts:
    - [AIMR, ADFR, 2]
    normalize: true
  group: [out_AIM, in_ADF]
  scale: 0.01762
- from: AIM
  to: RIF
  map:
    contacts:
    - [AIMR, RIFR, 3]
    - [AIML, RIFL, 2]
    normalize: true
  group: [out_AIM, in_RIF]
  scale: 0.01762
- from: AIM
  to: AVH
  map:
    contacts:
    - [AIMR, AVHR, 2]
    - [AIML, AVHR, 1]
    - [AIML, AVHL, 2]
    normalize: true
  group: [out_AIM, in_AVH]
  scale: 0.01762
- from: AIM
  to: AIM
  map:
    contacts:
    - [AIMR, AIMR, 1]
    normalize: true
  group: [out_AIM, in_AIM]
  scale: 0.01762
- from: AIM
  to: URX
  map:
    contacts:
    - [AIMR, URXR, 5]
    - [AIML, URXL, 1]
    normalize: true
  group: [out_AIM, in_URX]
  scale: 0.01762
- from: AIM
  to: AVF
  map:
    contacts:
    - [AIMR, AVFL, 3]
    - [AIMR, AVFR, 4]
    - [AIML, AVFL, 5]
    - [AIML, AVFR, 4]
    normalize: true
  group: [out_AIM, in_AVF]
  scale: 0.01762
- from: AIM
  to: AVD
  map:
    contacts:
    - [AIMR, AVDR, 2]
    - [AIML, AVDL, 1]
    normalize: true
  group: [out_AIM, in_AVD]
  scale: 0.01762
- from: AIM
  to: AVA
  map:
    contacts:
    - [AIMR, AVAR, 1]
    normalize: true
  group: [out_AIM, in_AVA]
  scale: 0.01762
- from: AIM
  to: RMG
  map:
    contacts:
    - [AIMR, RMGR, 4]
    - [AIML, RMGL, 3]
    normalize: true
  group: [out_AIM, in_RMG]
  scale: 0.01762
- from: AIM
  to: AVJ
  map:
    contacts:
    - [AIMR, AVJR, 1]
    - [AIML, AVJL, 1]
    normalize: true
  group: [out_AIM, in_AVJ]
  scale: 0.01762
- from: AIM
  to: RMD
  map:
    contacts:
    - [AIMR, RMDR, 1]
    normalize: true
  group: [out_AIM, in_RMD]
  scale: 0.01762
- from: AIM
  to: BDU
  map:
    contacts:
    - [AIMR, BDUR, 2]
    normalize: true
  group: [out_AIM, in_BDU]
  scale: 0.01762
- from: AIM
  to: PVN
  map:
    contacts:
    - [AIMR, PVNR, 1]
    normalize: true
  group: [out_AIM, in_PVN]
  scale: 0.01762
- from: AIM
  to: OLQD
  map:
    contacts:
    - [AIMR, OLQDR, 1]
    normalize: true
  group: [out_AIM, in_OLQ]
  scale: 0.01762
- from: RIA
  to: CEPV
  map:
    contacts:
    - [RIAR, CEPVR, 1]
    - [RIAR, CEPVL, 1]
    normalize: true
  group: [out_RIA, in_CEP]
  scale: 0.01762
- from: RIA
  to: ADF
  map:
    contacts:
    - [RIAR, ADFR, 2]
    normalize: true
  group: [out_RIA, in_ADF]
  scale: 0.01762
- from: RIA
  to: AUA
  map:
    contacts:
    - [RIAR, AUAR, 2]
    normalize: true
  group: [out_RIA, in_AUA]
  scale: 0.01762
- from: RIA
  to: SMBV
  map:
    contacts:
    - [RIAR, SMBVR, 2]
    normalize: true
  group: [out_RIA, in_SMB]
  scale: 0.01762
- from: RIA
  to: IL1
  map:
    contacts:
    - [RIAR, IL1R, 2]
    normalize: true
  group: [out_RIA, in_IL1]
  scale: 0.01762
- from: RIA
  to: MV
  map:
    contacts:
    - [RIAR, MVL06, 2]
    normalize: true
  group: [out_RIA, in_M]
  scale: 0.5285
- from: AVB
  to: AIB
  map:
    contacts:
    - [AVBR, AIBR, 1]
    normalize: true
  group: [out_AVB, in_AIB]
  scale: 0.01762
- from: AVB
  to: HSN
  map:
    contacts:
    - [AVBR, HSNR, 1]
    normalize: true
  group: [out_AVB, in_HSN]
  scale: 0.01762
- from: AVB
  to: VD
  map:
    contacts:
    - [AVBR, VD3, 2]
    normalize: true
  group: [out_AVB, in_D]
  scale: 0.01762
- from: AVB
  to: MV
  map:
    contacts:
    - [AVBR, MVL16, 1]
    - [AVBR, MVR16, 1]
    normalize: true
  group: [out_AVB, in_M]
  scale: 0.5285
- from: IL2
  to: OLQV
  map:
    contacts:
    - [IL2R, OLQVR, 26]
    - [IL2L, OLQVL, 19]
    normalize: true
  group: [out_IL2, in_OLQ]
  scale: 0.01762
- from: IL2
  to: OLL
  map:
    contacts:
    - [IL2R, OLLR, 5]
    normalize: true
  group: [out_IL2, in_OLL]
  scale: 0.01762
- from: IL2
  to: URX
  map:
    contacts:
    - [IL2R, URXR, 1]
    - [IL2L, URXL, 3]
    normalize: true
  group: [out_IL2, in_URX]
  scale: 0.01762
- from: IL2
  to: RIH
  map:
    contacts:
    - [IL2R, RIH, 19]
    - [IL2L, RIH, 25]
    normalize: true
  group: [out_IL2, in_RIH]
  scale: 0.01762
- from: IL2
  to: RMG
  map:
    contacts:
    - [IL2R, RMGR, 1]
    normalize: true
  group: [out_IL2, in_RMG]
  scale: 0.01762
- from: IL2
  to: AVE
  map:
    contacts:
    - [IL2R, AVER, 2]
    - [IL2L, AVEL, 2]
    normalize: true
  group: [out_IL2, in_AVE]
  scale: 0.01762
- from: IL2
  to: URB
  map:
    contacts:
    - [IL2R, URBR, 3]
    normalize: true
  group: [out_IL2, in_URB]
  scale: 0.01762
- from: IL2
  to: URAV
  map:
    contacts:
    - [IL2R, URAVR, 1]
    - [IL2L, URAVL, 2]
    normalize: true
  group: [out_IL2, in_URA]
  scale: 0.01762
- from: IL2
  to: ADE
  map:
    contacts:
    - [IL2R, ADER, 5]
    - [IL2L, ADEL, 6]
    normalize: true
  group: [out_IL2, in_ADE]
  scale: 0.01762
- from: IL2
  to: RMD
  map:
    contacts:
    - [IL2R, RMDL, 3]
    - [IL2L, RMDR, 3]
    normalize: true
  group: [out_IL2, in_RMD]
  scale: 0.01762
- from: IL2
  to: IL1
  map:
    contacts:
    - [IL2R, IL1R, 2]
    - [IL2L, IL1L, 6]
    normalize: true
  group: [out_IL2, in_IL1]
  scale: 0.01762
- from: IL2
  to: RME
  map:
    contacts:
    - [IL2R, RMEL, 5]
    - [IL2L, RMER, 10]
    normalize: true
  group: [out_IL2, in_RME]
  scale: 0.01762
- from: IL2
  to: RMEV
  map:
    contacts:
    - [IL2R, RMEV, 2]
    - [IL2L, RMEV, 5]
    normalize: true
  group: [out_IL2, in_RME_dv]
  scale: 0.01762
- from: IL2
  to: OLQD
  map:
    contacts:
    - [IL2R, OLQDR, 10]
    - [IL2L, OLQDL, 20]
    normalize: true
  group: [out_IL2, in_OLQ]
  scale: 0.01762
- from: IL2
  to: URAD
  map:
    contacts:
    - [IL2R, URADR, 2]
    normalize: true
  group: [out_IL2, in_URA]
  scale: 0.01762
- from: OLL
  to: CEPV
  map:
    contacts:
    - [OLLR, CEPVR, 16]
    - [OLLL, CEPVL, 14]
    normalize: true
  group: [out_OLL, in_CEP]
  scale: 0.01762
- from: OLL
  to: IL2
  map:
    contacts:
    - [OLLR, IL2R, 1]
    normalize: true
  group: [out_OLL, in_IL2]
  scale: 0.01762
- from: OLL
  to: OLL
  map:
    contacts:
    - [OLLR, OLLR, 4]
    - [OLLL, OLLL, 4]
    normalize: true
  group: [out_OLL, in_OLL]
  scale: 0.01762
- from: OLL
  to: SMDV
  map:
    contacts:
    - [OLLR, SMDVL, 11]
    - [OLLR, SMDVR, 4]
    - [OLLL, SMDVR, 10]
    normalize: true
  group: [out_OLL, in_SMD]
  scale: 0.01762
- from: OLL
  to: RIB
  map:
    contacts:
    - [OLLR, RIBR, 21]
    - [OLLL, RIBL, 24]
    normalize: true
  group: [out_OLL, in_RIB]
  scale: 0.01762
- from: OLL
  to: AVE
  map:
    contacts:
    - [OLLR, AVEL, 39]
    - [OLLL, AVER, 53]
    normalize: true
  group: [out_OLL, in_AVE]
  scale: 0.01762
- from: OLL
  to: CEPD
  map:
    contacts:
    - [OLLR, CEPDR, 4]
    - [OLLL, CEPDL, 5]
    normalize: true
  group: [out_OLL, in_CEP]
  scale: 0.01762
- from: OLL
  to: RMD
  map:
    contacts:
    - [OLLR, RMDR, 2]
    - [OLLR, RMDL, 9]
    - [OLLL, RMDL, 6]
    normalize: true
  group: [out_OLL, in_RMD]
  scale: 0.01762
- from: OLL
  to: RMDD
  map:
    contacts:
    - [OLLR, RMDDR, 26]
    - [OLLL, RMDDL, 22]
    normalize: true
  group: [out_OLL, in_RMD_dv]
  scale: 0.01762
- from: OLL
  to: ADE
  map:
    contacts:
    - [OLLR, ADER, 2]
    - [OLLL, ADEL, 5]
    normalize: true
  group: [out_OLL, in_ADE]
  scale: 0.01762
- from: OLL
  to: SMDD
  map:
    contacts:
    - [OLLR, SMDDR, 1]
    - [OLLR, SMDDL, 3]
    - [OLLL, SMDDR, 9]
    - [OLLL, SMDDL, 8]
    normalize: true
  group: [out_OLL, in_SMD]
  scale: 0.01762
- from: OLL
  to: RIS
  map:
    contacts:
    - [OLLR, RIS, 2]
    normalize: true
  group: [out_OLL, in_RIS]
  scale: 0.01762
- from: OLL
  to: RME
  map:
    contacts:
    - [OLLR, RMER, 3]
    - [OLLL, RMEL, 5]
    normalize: true
  group: [out_OLL, in_RME]
  scale: 0.01762
- from: OLL
  to: RMED
  map:
    contacts:
    - [OLLR, RMED, 1]
    normalize: true
  group: [out_OLL, in_RME_dv]
  scale: 0.01762
- from: OLL
  to: OLQD
  map:
    contacts:
    - [OLLR, OLQDR, 1]
    normalize: true
  group: [out_OLL, in_OLQ]
  scale: 0.01762
- from: OLL
  to: IL1D
  map:
    contacts:
    - [OLLR, IL1DR, 1]
    normalize: true
  group: [out_OLL, in_IL1_dv]
  scale: 0.01762
- from: OLL
  to: IL1V
  map:
    contacts:
    - [OLLR, IL1VR, 2]
    - [OLLL, IL1VL, 3]
    normalize: true
  group: [out_OLL, in_IL1_dv]
  scale: 0.01762
- from: OLL
  to: RMDV
  map:
    contacts:
    - [OLLR, RMDVR, 6]
    - [OLLL, RMDVL, 3]
    normalize: true
  group: [out_OLL, in_RMD_dv]
  scale: 0.01762
- from: ADL
  to: ASG
  map:
    contacts:
    - [ADLL, ASGL, 2]
    normalize: true
  group: [out_ADL, in_ASG]
  scale: 0.01762
- from: ADL
  to: RIA
  map:
    contacts:
    - [ADLL, RIAL, 1]
    normalize: true
  group: [out_ADL, in_RIA]
  scale: 0.01762
- from: ADL
  to: ALA
  map:
    contacts:
    - [ADLL, ALA, 5]
    normalize: true
  group: [out_ADL, in_ALA]
  scale: 0.01762
- from: ADL
  to: AWA
  map:
    contacts:
    - [ADLL, AWAL, 1]
    normalize: true
  group: [out_ADL, in_AWA]
  scale: 0.01762
- from: ADL
  to: AWB
  map:
    contacts:
    - [ADLL, AWBL, 3]
    normalize: true
  group: [out_ADL, in_AWB]
  scale: 0.01762
- from: ADL
  to: RIR
  map:
    contacts:
    - [ADLL, RIR, 1]
    normalize: true
  group: [out_ADL, in_RIR]
  scale: 0.01762
- from: ADL
  to: RIG
  map:
    contacts:
    - [ADLL, RIGL, 1]
    normalize: true
  group: [out_ADL, in_RIG]
  scale: 0.01762
- from: URX
  to: ASI
  map:
    contacts:
    - [URXL, ASIL, 1]
    normalize: true
  group: [out_URX, in_ASI]
  scale: 0.01762
- from: URX
  to: ADF
  map:
    contacts:
    - [URXL, ADFL, 1]
    - [URXR, ADFR, 4]
    normalize: true
  group: [out_URX, in_ADF]
  scale: 0.01762
- from: URX
  to: AIZ
  map:
    contacts:
    - [URXL, AIZL, 1]
    normalize: true
  group: [out_URX, in_AIZ]
  scale: 0.01762
- from: URX
  to: RIA
  map:
    contacts:
    - [URXL, RIAL, 15]
    - [URXR, RIAR, 20]
    normalize: true
  group: [out_URX, in_RIA]
  scale: 0.01762
- from: URX
  to: CEPD
  map:
    contacts:
    - [URXL, CEPDL, 1]
    - [URXR, CEPDR, 1]
    normalize: true
  group: [out_URX, in_CEP]
  scale: 0.01762
- from: URX
  to: HSN
  map:
    contacts:
    - [URXL, HSNR, 1]
    normalize: true
  group: [out_URX, in_HSN]
  scale: 0.01762
- from: URX
  to: ASH
  map:
    contacts:
    - [URXL, ASHL, 1]
    normalize: true
  group: [out_URX, in_ASH]
  scale: 0.01762
- from: URX
  to: ADA
  map:
    contacts:
    - [URXL, ADAL, 6]
    - [URXR, ADAR, 1]
    normalize: true
  group: [out_URX, in_ADA]
  scale: 0.01762
- from: URX
  to: RIR
  map:
    contacts:
    - [URXL, RIR, 1]
    - [URXR, RIR, 4]
    normalize: true
  group: [out_URX, in_RIR]
  scale: 0.01762
- from: URX
  to: RIG
  map:
    contacts:
    - [URXL, RIGL, 6]
    - [URXR, RIGR, 7]
    normalize: true
  group: [out_URX, in_RIG]
  scale: 0.01762
- from: URX
  to: AVB
  map:
    contacts:
    - [URXL, AVBL, 4]
    - [URXR, AVBL, 2]
    - [URXR, AVBR, 3]
    normalize: true
  group: [out_URX, in_AVB]
  scale: 0.01762
- from: URX
  to: URX
  map:
    contacts:
    - [URXL, URXL, 3]
    normalize: true
  group: [out_URX, in_URX]
  scale: 0.01762
- from: URX
  to: AUA
  map:
    contacts:
    - [URXL, AUAL, 14]
    - [URXR, AUAR, 21]
    normalize: true
  group: [out_URX, in_AUA]
  scale: 0.01762
- from: URX
  to: AVA
  map:
    contacts:
    - [URXL, AVAL, 1]
    - [URXR, AVAR, 2]
    normalize: true
  group: [out_URX, in_AVA]
  scale: 0.01762
- from: URX
  to: IL2
  map:
    contacts:
    - [URXL, IL2L, 1]
    normalize: true
  group: [out_URX, in_IL2]
  scale: 0.01762
- from: URX
  to: AIM
  map:
    contacts:
    - [URXL, AIML, 2]
    - [URXR, AIMR, 3]
    normalize: true
  group: [out_URX, in_AIM]
  scale: 0.01762
- from: URX
  to: AVD
  map:
    contacts:
    - [URXL, AVDR, 1]
    normalize: true
  group: [out_URX, in_AVD]
  scale: 0.01762
- from: URX
  to: OLQV
  map:
    contacts:
    - [URXL, OLQVL, 2]
    - [URXR, OLQVR, 2]
    normalize: true
  group: [out_URX, in_OLQ]
  scale: 0.01762
- from: URX
  to: AVJ
  map:
    contacts:
    - [URXL, AVJR, 4]
    normalize: true
  group: [out_URX, in_AVJ]
  scale: 0.01762
- from: URX
  to: RIC
  map:
    contacts:
    - [URXL, RICL, 8]
    - [URXR, RICR, 3]
    normalize: true
  group: [out_URX, in_RIC]
  scale: 0.01762
- from: URX
  to: BAG
  map:
    contacts:
    - [URXL, BAGR, 2]
    normalize: true
  group: [out_URX, in_BAG]
  scale: 0.01762
- from: URX
  to: AVE
  map:
    contacts:
    - [URXL, AVEL, 9]
    - [URXR, AVER, 2]
    normalize: true
  group: [out_URX, in_AVE]
  scale: 0.01762
- from: URX
  to: RID
  map:
    contacts:
    - [URXL, RID, 1]
    normalize: true
  group: [out_URX, in_RID]
  scale: 0.01762
- from: URX
  to: IL1D
  map:
    contacts:
    - [URXL, IL1DL, 2]
    normalize: true
  group: [out_URX, in_IL1_dv]
  scale: 0.01762
- from: URX
  to: RMG
  map:
    contacts:
    - [URXL, RMGL, 5]
    - [URXR, RMGR, 6]
    normalize: true
  group: [out_URX, in_RMG]
  scale: 0.01762
- from: AUA
  to: ADF
  map:
    contacts:
    - [AUAL, ADFL, 1]
    normalize: true
  group: [out_AUA, in_ADF]
  scale: 0.01762
- from: AUA
  to: AIB
  map:
    contacts:
    - [AUAL, AIBR, 1]
    normalize: true
  group: [out_AUA, in_AIB]
  scale: 0.01762
- from: AUA
  to: AVD
  map:
    contacts:
    - [AUAL, AVDR, 2]
    normalize: true
  group: [out_AUA, in_AVD]
  scale: 0.01762
- from: AUA
  to: DVA
  map:
    contacts:
    - [AUAL, DVA, 2]
    normalize: true
  group: [out_AUA, in_DVA]
  scale: 0.01762
- from: RIV
  to: RIA
  map:
    contacts:
    - [RIVL, RIAL, 5]
    - [RIVL, RIAR, 2]
    - [RIVR, RIAL, 6]
    - [RIVR, RIAR, 2]
    normalize: true
  group: [out_RIV, in_RIA]
  scale: 0.01762
- from: RIV
  to: SMDV
  map:
    contacts:
    - [RIVL, SMDVL, 2]
    - [RIVR, SMDVR, 3]
    normalize: true
  group: [out_RIV, in_SMD]
  scale: 0.01762
- from: RIV
  to: RIV
  map:
    contacts:
    - [RIVL, RIVR, 1]
    - [RIVR, RIVL, 8]
    normalize: true
  group: [out_RIV, in_RIV]
  scale: 0.01762
- from: RIV
  to: SIAV
  map:
    contacts:
    - [RIVL, SIAVR, 5]
    - [RIVR, SIAVL, 5]
    normalize: true
  group: [out_RIV, in_SIA]
  scale: 0.01762
- from: RIV
  to: SMDD
  map:
    contacts:
    - [RIVL, SMDDR, 8]
    - [RIVR, SMDDL, 6]
    normalize: true
  group: [out_RIV, in_SMD]
  scale: 0.01762
- from: RIV
  to: SAAD
  map:
    contacts:
    - [RIVL, SAADR, 11]
    - [RIVR, SAADL, 12]
    normalize: true
  group: [out_RIV, in_SAA]
  scale: 0.01762
- from: RIV
  to: RMDV
  map:
    contacts:
    - [RIVL, RMDVL, 5]
    - [RIVR, RMDVR, 1]
    normalize: true
  group: [out_RIV, in_RMD_dv]
  scale: 0.01762
- from: RIV
  to: MV
  map:
    contacts:
    - [RIVL, MVR07, 18]
    - [RIVL, MVR05, 6]
    - [RIVL, MVR06, 3]
    - [RIVR, MVR07, 14]
    - [RIVR, MVL07, 9]
    - [RIVR, MVL04, 1]
    - [RIVR, MVR06, 8]
    - [RIVR, MVL03, 2]
    normalize: true
  group: [out_RIV, in_M]
  scale: 0.5285
- from: RIV
  to: RMD
  map:
    contacts:
    - [RIVL, RMDL, 4]
    - [RIVR, RMDR, 4]
    normalize: true
  group: [out_RIV, in_RMD]
  scale: 0.01762
- from: SMDV
  to: CEPV
  map:
    contacts:
    - [SMDVL, CEPVR, 1]
    - [SMDVR, CEPVL, 1]
    normalize: true
  group: [out_SMD, in_CEP]
  scale: 0.01762
- from: SMDV
  to: RIA
  map:
    contacts:
    - [SMDVL, RIAL, 19]
    - [SMDVL, RIAR, 31]
    - [SMDVR, RIAL, 24]
    - [SMDVR, RIAR, 16]
    normalize: true
  group: [out_SMD, in_RIA]
  scale: 0.01762
- from: SMDV
  to: RIV
  map:
    contacts:
    - [SMDVL, RIVL, 6]
    - [SMDVR, RIVR, 1]
    normalize: true
  group: [out_SMD, in_RIV]
  scale: 0.01762
- from: SMDV
  to: IL2
  map:
    contacts:
    - [SMDVL, IL2L, 1]
    normalize: true
  group: [out_SMD, in_IL2]
  scale: 0.01762
- from: SMDV
  to: SIBV
  map:
    contacts:
    - [SMDVL, SIBVL, 30]
    - [SMDVR, SIBVR, 30]
    normalize: true
  group: [out_SMD, in_SIB]
  scale: 0.01762
- from: SMDV
  to: RIB
  map:
    contacts:
    - [SMDVL, RIBR, 1]
    normalize: true
  group: [out_SMD, in_RIB]
  scale: 0.01762
- from: SMDV
  to: SIAV
  map:
    contacts:
    - [SMDVL, SIAVR, 30]
    - [SMDVR, SIAVL, 30]
    normalize: true
  group: [out_SMD, in_SIA]
  scale: 0.01762
- from: SMDV
  to: ALN
  map:
    contacts:
    - [SMDVL, ALNL, 2]
    - [SMDVL, ALNR, 6]
    normalize: true
  group: [out_SMD, in_ALN]
  scale: 0.01762
- from: SMDV
  to: RMDD
  map:
    contacts:
    - [SMDVL, RMDDR, 3]
    - [SMDVR, RMDDL, 3]
    normalize: true
  group: [out_SMD, in_RMD_dv]
  scale: 0.01762
- from: SMDV
  to: SIAD
  map:
    contacts:
    - [SMDVL, SIADR, 1]
    normalize: true
  group: [out_SMD, in_SIA]
  scale: 0.01762
- from: SMDV
  to: SMDD
  map:
    contacts:
    - [SMDVL, SMDDR, 22]
    - [SMDVR, SMDDL, 14]
    normalize: true
  group: [out_SMD, in_SMD]
  scale: 0.01762
- from: SMDV
  to: PLN
  map:
    contacts:
    - [SMDVL, PLNL, 6]
    - [SMDVR, PLNL, 6]
    normalize: true
  group: [out_SMD, in_PLN]
  scale: 0.01762
- from: SMDV
  to: PVR
  map:
    contacts:
    - [SMDVL, PVR, 1]
    normalize: true
  group: [out_SMD, in_PVR]
  scale: 0.01762
- from: SMDV
  to: MV
  map:
    contacts:
    - [SMDVL, MVR07, 15]
    - [SMDVL, MVR10, 15]
    - [SMDVL, MVR03, 8]
    - [SMDVL, MVR05, 15]
    - [SMDVL, MVR08, 20]
    - [SMDVL, MVR02, 7]
    - [SMDVL, MVR11, 15]
    - [SMDVL, MVR13, 15]
    - [SMDVL, MVR14, 15]
    - [SMDVL, MVR09, 15]
    - [SMDVL, MVR16, 7]
    - [SMDVL, MVR06, 16]
    - [SMDVL, MVR12, 15]
    - [SMDVL, MVR15, 15]
    - [SMDVR, MVL05, 19]
    - [SMDVR, MVL07, 15]
    - [SMDVR, MVL02, 9]
    - [SMDVR, MVL04, 5]
    - [SMDVR, MVL10, 15]
    - [SMDVR, MVL11, 15]
    - [SMDVR, MVL13, 15]
    - [SMDVR, MVL12, 15]
    - [SMDVR, MVL16, 7]
    - [SMDVR, MVL09, 15]
    - [SMDVR, MVL03, 9]
    - [SMDVR, MVL06, 14]
    - [SMDVR, MVL15, 15]
    - [SMDVR, MVL08, 19]
    - [SMDVR, MVL14, 15]
    normalize: true
  group: [out_SMD, in_M]
  scale: 0.5285
- from: SMDV
  to: SMDV
  map:
    contacts:
    - [SMDVL, SMDVR, 2]
    - [SMDVR, SMDVL, 1]
    normalize: true
  group: [out_SMD, in_SMD]
  scale: 0.01762
- from: SMDV
  to: MD
  map:
    contacts:
    - [SMDVL, MDL01, 3]
    - [SMDVL, MDL02, 3]
    normalize: true
  group: [out_SMD, in_M]
  scale: 0.5285
- from: BAG
  to: CEPV
  map:
    contacts:
    - [BAGL, CEPVR, 2]
    normalize: true
  group: [out_BAG, in_CEP]
  scale: 0.01762
- from: BAG
  to: AIB
  map:
    contacts:
    - [BAGL, AIBL, 2]
    normalize: true
  group: [out_BAG, in_AIB]
  scale: 0.01762
- from: BAG
  to: ADF
  map:
    contacts:
    - [BAGL, ADFR, 1]
    normalize: true
  group: [out_BAG, in_ADF]
  scale: 0.01762
- from: BAG
  to: AUA
  map:
    contacts:
    - [BAGL, AUAR, 2]
    normalize: true
  group: [out_BAG, in_AUA]
  scale: 0.01762
- from: BAG
  to: AIZ
  map:
    contacts:
    - [BAGL, AIZR, 2]
    normalize: true
  group: [out_BAG, in_AIZ]
  scale: 0.01762
- from: BAG
  to: RIG
  map:
    contacts:
    - [BAGL, RIGR, 7]
    - [BAGL, RIGL, 3]
    - [BAGR, RIGL, 10]
    normalize: true
  group: [out_BAG, in_RIG]
  scale: 0.01762
- from: BAG
  to: RIA
  map:
    contacts:
    - [BAGL, RIAR, 18]
    - [BAGR, RIAL, 18]
    normalize: true
  group: [out_BAG, in_RIA]
  scale: 0.01762
- from: BAG
  to: URX
  map:
    contacts:
    - [BAGL, URXR, 1]
    normalize: true
  group: [out_BAG, in_URX]
  scale: 0.01762
- from: BAG
  to: AVA
  map:
    contacts:
    - [BAGL, AVAR, 3]
    - [BAGR, AVAL, 4]
    normalize: true
  group: [out_BAG, in_AVA]
  scale: 0.01762
- from: BAG
  to: AVE
  map:
    contacts:
    - [BAGL, AVER, 7]
    - [BAGL, AVEL, 2]
    - [BAGR, AVEL, 8]
    normalize: true
  group: [out_BAG, in_AVE]
  scale: 0.01762
- from: BAG
  to: RIP
  map:
    contacts:
    - [BAGL, RIPR, 1]
    normalize: true
  group: [out_BAG, in_RIP]
  scale: 0.01762
- from: BAG
  to: BAG
  map:
    contacts:
    - [BAGL, BAGR, 1]
    - [BAGR, BAGL, 3]
    normalize: true
  group: [out_BAG, in_BAG]
  scale: 0.01762
- from: BAG
  to: AIN
  map:
    contacts:
    - [BAGL, AINL, 1]
    normalize: true
  group: [out_BAG, in_AIN]
  scale: 0.01762
- from: BAG
  to: RIB
  map:
    contacts:
    - [BAGL, RIBR, 19]
    - [BAGR, RIBL, 22]
    - [BAGR, RIBR, 1]
    normalize: true
  group: [out_BAG, in_RIB]
  scale: 0.01762
- from: BAG
  to: RID
  map:
    contacts:
    - [BAGL, RID, 3]
    normalize: true
  group: [out_BAG, in_RID]
  scale: 0.01762
- from: BAG
  to: URAV
  map:
    contacts:
    - [BAGL, URAVR, 1]
    normalize: true
  group: [out_BAG, in_URA]
  scale: 0.01762
- from: BAG
  to: RIV
  map:
    contacts:
    - [BAGL, RIVR, 2]
    normalize: true
  group: [out_BAG, in_RIV]
  scale: 0.01762
- from: URX
  to: ADL
  map:
    contacts:
    - [URXR, ADLR, 3]
    normalize: true
  group: [out_URX, in_ADL]
  scale: 0.01762
- from: URX
  to: AWB
  map:
    contacts:
    - [URXR, AWBR, 2]
    normalize: true
  group: [out_URX, in_AWB]
  scale: 0.01762
- from: URX
  to: RIF
  map:
    contacts:
    - [URXR, RIFR, 3]
    normalize: true
  group: [out_URX, in_RIF]
  scale: 0.01762
- from: URX
  to: SMBV
  map:
    contacts:
    - [URXR, SMBVR, 7]
    normalize: true
  group: [out_URX, in_SMB]
  scale: 0.01762
- from: URX
  to: URB
  map:
    contacts:
    - [URXR, URBR, 8]
    normalize: true
  group: [out_URX, in_URB]
  scale: 0.01762
- from: URX
  to: RIP
  map:
    contacts:
    - [URXR, RIPR, 10]
    normalize: true
  group: [out_URX, in_RIP]
  scale: 0.01762
- from: URX
  to: ALM
  map:
    contacts:
    - [URXR, ALMR, 1]
    normalize: true
  group: [out_URX, in_ALM]
  scale: 0.01762
- from: URX
  to: RMDD
  map:
    contacts:
    - [URXR, RMDDL, 2]
    normalize: true
  group: [out_URX, in_RMD_dv]
  scale: 0.01762
- from: URX
  to: RMD
  map:
    contacts:
    - [URXR, RMDR, 8]
    normalize: true
  group: [out_URX, in_RMD]
  scale: 0.01762
- from: URX
  to: SIAD
  map:
    contacts:
    - [URXR, SIADL, 2]
    normalize: true
  group: [out_URX, in_SIA]
  scale: 0.01762
- from: URX
  to: SIAV
  map:
    contacts:
    - [URXR, SIAVR, 4]
    normalize: true
  group: [out_URX, in_SIA]
  scale: 0.01762
- from: RIH
  to: RIP
  map:
    contacts:
    - [RIH, RIPL, 18]
    - [RIH, RIPR, 7]
    normalize: true
  group: [out_RIH, in_RIP]
  scale: 0.01762
- from: RIH
  to: CEPV
  map:
    contacts:
    - [RIH, CEPVR, 6]
    - [RIH, CEPVL, 3]
    normalize: true
  group: [out_RIH, in_CEP]
  scale: 0.01762
- from: RIH
  to: AIY
  map:
    contacts:
    - [RIH, AIYL, 3]
    - [RIH, AIYR, 4]
    normalize: true
  group: [out_RIH, in_AIY]
  scale: 0.01762
- from: RIH
  to: AIZ
  map:
    contacts:
    - [RIH, AIZL, 12]
    - [RIH, AIZR, 19]
    normalize: true
  group: [out_RIH, in_AIZ]
  scale: 0.01762
- from: RIH
  to: RIB
  map:
    contacts:
    - [RIH, RIBL, 18]
    - [RIH, RIBR, 15]
    normalize: true
  group: [out_RIH, in_RIB]
  scale: 0.01762
- from: RIH
  to: RIA
  map:
    contacts:
    - [RIH, RIAL, 34]
    - [RIH, RIAR, 36]
    normalize: true
  group: [out_RIH, in_RIA]
  scale: 0.01762
- from: RIH
  to: CEPD
  map:
    contacts:
    - [RIH, CEPDL, 6]
    normalize: true
  group: [out_RIH, in_CEP]
  scale: 0.01762
- from: RIH
  to: ADF
  map:
    contacts:
    - [RIH, ADFR, 3]
    normalize: true
  group: [out_RIH, in_ADF]
  scale: 0.01762
- from: RIH
  to: AUA
  map:
    contacts:
    - [RIH, AUAR, 2]
    normalize: true
  group: [out_RIH, in_AUA]
  scale: 0.01762
- from: RIH
  to: URYV
  map:
    contacts:
    - [RIH, URYVR, 4]
    normalize: true
  group: [out_RIH, in_URY]
  scale: 0.01762
- from: RIH
  to: OLQV
  map:
    contacts:
    - [RIH, OLQVR, 7]
    - [RIH, OLQVL, 13]
    normalize: true
  group: [out_RIH, in_OLQ]
  scale: 0.01762
- from: RIH
  to: IL2
  map:
    contacts:
    - [RIH, IL2R, 3]
    - [RIH, IL2L, 2]
    normalize: true
  group: [out_RIH, in_IL2]
  scale: 0.01762
- from: RIH
  to: BAG
  map:
    contacts:
    - [RIH, BAGL, 2]
    - [RIH, BAGR, 5]
    normalize: true
  group: [out_RIH, in_BAG]
  scale: 0.01762
- from: RIH
  to: URAV
  map:
    contacts:
    - [RIH, URAVR, 1]
    normalize: true
  group: [out_RIH, in_URA]
  scale: 0.01762
- from: RIH
  to: RME
  map:
    contacts:
    - [RIH, RMER, 6]
    normalize: true
  group: [out_RIH, in_RME]
  scale: 0.01762
- from: RIH
  to: OLQD
  map:
    contacts:
    - [RIH, OLQDL, 11]
    - [RIH, OLQDR, 7]
    normalize: true
  group: [out_RIH, in_OLQ]
  scale: 0.01762
- from: RIH
  to: RMEV
  map:
    contacts:
    - [RIH, RMEV, 10]
    normalize: true
  group: [out_RIH, in_RME_dv]
  scale: 0.01762
- from: RIH
  to: IL2V
  map:
    contacts:
    - [RIH, IL2VL, 4]
    - [RIH, IL2VR, 5]
    normalize: true
  group: [out_RIH, in_IL2_dv]
  scale: 0.01762
- from: ADA
  to: ASH
  map:
    contacts:
    - [ADAR, ASHR, 2]
    normalize: true
  group: [out_ADA, in_ASH]
  scale: 0.01762
- from: ADA
  to: RIF
  map:
    contacts:
    - [ADAR, RIFR, 1]
    normalize: true
  group: [out_ADA, in_RIF]
  scale: 0.01762
- from: ADA
  to: RIV
  map:
    contacts:
    - [ADAR, RIVR, 5]
    normalize: true
  group: [out_ADA, in_RIV]
  scale: 0.01762
- from: ADA
  to: PVR
  map:
    contacts:
    - [ADAR, PVR, 6]
    normalize: true
  group: [out_ADA, in_PVR]
  scale: 0.01762
- from: ADA
  to: URYD
  map:
    contacts:
    - [ADAR, URYDR, 2]
    normalize: true
  group: [out_ADA, in_URY]
  scale: 0.01762
- from: AVH
  to: ASH
  map:
    contacts:
    - [AVHL, ASHR, 1]
    normalize: true
  group: [out_AVH, in_ASH]
  scale: 0.01762
- from: AVH
  to: PVQ
  map:
    contacts:
    - [AVHL, PVQR, 3]
    normalize: true
  group: [out_AVH, in_PVQ]
  scale: 0.01762
- from: AVH
  to: ADF
  map:
    contacts:
    - [AVHL, ADFR, 5]
    normalize: true
  group: [out_AVH, in_ADF]
  scale: 0.01762
- from: AVH
  to: RIF
  map:
    contacts:
    - [AVHL, RIFR, 1]
    normalize: true
  group: [out_AVH, in_RIF]
  scale: 0.01762
- from: AVH
  to: BDU
  map:
    contacts:
    - [AVHL, BDUR, 1]
    normalize: true
  group: [out_AVH, in_BDU]
  scale: 0.01762
- from: AVH
  to: DD
  map:
    contacts:
    - [AVHL, DD1, 1]
    normalize: true
  group: [out_AVH, in_D]
  scale: 0.01762
- from: AVH
  to: RIM
  map:
    contacts:
    - [AVHL, RIMR, 1]
    normalize: true
  group: [out_AVH, in_RIM]
  scale: 0.01762
- from: AVH
  to: SABD
  map:
    contacts:
    - [AVHL, SABD, 1]
    normalize: true
  group: [out_AVH, in_SAB]
  scale: 0.01762
- from: AVH
  to: VD
  map:
    contacts:
    - [AVHL, VD1, 1]
    normalize: true
  group: [out_AVH, in_D]
  scale: 0.01762
- from: PVP
  to: ASH
  map:
    contacts:
    - [PVPR, ASHR, 2]
    normalize: true
  group: [out_PVP, in_ASH]
  scale: 0.01762
- from: PVP
  to: HSN
  map:
    contacts:
    - [PVPR, HSNR, 2]
    normalize: true
  group: [out_PVP, in_HSN]
  scale: 0.01762
- from: PVP
  to: PVQ
  map:
    contacts:
    - [PVPR, PVQR, 1]
    normalize: true
  group: [out_PVP, in_PVQ]
  scale: 0.01762
- from: PVP
  to: ADF
  map:
    contacts:
    - [PVPR, ADFR, 2]
    normalize: true
  group: [out_PVP, in_ADF]
  scale: 0.01762
- from: PVP
  to: RIG
  map:
    contacts:
    - [PVPR, RIGR, 2]
    - [PVPL, RIGL, 3]
    normalize: true
  group: [out_PVP, in_RIG]
  scale: 0.01762
- from: PVP
  to: AVB
  map:
    contacts:
    - [PVPR, AVBL, 8]
    - [PVPR, AVBR, 11]
    - [PVPL, AVBL, 13]
    - [PVPL, AVBR, 12]
    normalize: true
  group: [out_PVP, in_AVB]
  scale: 0.01762
- from: PVP
  to: RIA
  map:
    contacts:
    - [PVPR, RIAR, 2]
    normalize: true
  group: [out_PVP, in_RIA]
  scale: 0.01762
- from: PVP
  to: URX
  map:
    contacts:
    - [PVPR, URXR, 1]
    normalize: true
  group: [out_PVP, in_URX]
  scale: 0.01762
- from: PVP
  to: AVH
  map:
    contacts:
    - [PVPR, AVHL, 3]
    - [PVPL, AVHR, 3]
    normalize: true
  group: [out_PVP, in_AVH]
  scale: 0.01762
- from: PVP
  to: AVA
  map:
    contacts:
    - [PVPR, AVAL, 1]
    - [PVPR, AVAR, 5]
    - [PVPL, AVAL, 4]
    - [PVPL, AVAR, 3]
    normalize: true
  group: [out_PVP, in_AVA]
  scale: 0.01762
- from: PVP
  to: PVC
  map:
    contacts:
    - [PVPR, PVCL, 6]
    - [PVPR, PVCR, 13]
    - [PVPL, PVCL, 3]
    - [PVPL, PVCR, 9]
    normalize: true
  group: [out_PVP, in_PVC]
  scale: 0.01762
- from: PVP
  to: AVJ
  map:
    contacts:
    - [PVPR, AVJL, 2]
    normalize: true
  group: [out_PVP, in_AVJ]
  scale: 0.01762
- from: PVP
  to: AQR
  map:
    contacts:
    - [PVPR, AQR, 5]
    - [PVPL, AQR, 8]
    normalize: true
  group: [out_PVP, in_AQR]
  scale: 0.01762
- from: PVP
  to: AVG
  map:
    contacts:
    - [PVPR, AVG, 1]
    normalize: true
  group: [out_PVP, in_AVG]
  scale: 0.01762
- from: PVP
  to: MV
  map:
    contacts:
    - [PVPR, MVR10, 1]
    - [PVPR, MVR11, 1]
    - [PVPL, MVL10, 2]
    normalize: true
  group: [out_PVP, in_M]
  scale: 0.5285
- from: PVP
  to: RIM
  map:
    contacts:
    - [PVPR, RIMR, 1]
    normalize: true
  group: [out_PVP, in_RIM]
  scale: 0.01762
- from: PVP
  to: AVL
  map:
    contacts:
    - [PVPR, AVL, 4]
    normalize: true
  group: [out_PVP, in_AVL]
  scale: 0.01762
- from: PVP
  to: DVC
  map:
    contacts:
    - [PVPR, DVC, 3]
    normalize: true
  group: [out_PVP, in_DVC]
  scale: 0.01762
- from: PVP
  to: DD
  map:
    contacts:
    - [PVPR, DD2, 1]
    normalize: true
  group: [out_PVP, in_D]
  scale: 0.01762
- from: SMBD
  to: SMBD
  map:
    contacts:
    - [SMBDR, SMBDL, 3]
    normalize: true
  group: [out_SMB, in_SMB]
  scale: 0.01762
- from: SMBD
  to: RIV
  map:
    contacts:
    - [SMBDR, RIVL, 1]
    normalize: true
  group: [out_SMB, in_RIV]
  scale: 0.01762
- from: SMBD
  to: AVA
  map:
    contacts:
    - [SMBDR, AVAL, 1]
    normalize: true
  group: [out_SMB, in_AVA]
  scale: 0.01762
- from: SMBV
  to: CEPV
  map:
    contacts:
    - [SMBVR, CEPVR, 8]
    normalize: true
  group: [out_SMB, in_CEP]
  scale: 0.01762
- from: SMBV
  to: ADL
  map:
    contacts:
    - [SMBVR, ADLR, 2]
    normalize: true
  group: [out_SMB, in_ADL]
  scale: 0.01762
- from: SMBV
  to: RIA
  map:
    contacts:
    - [SMBVR, RIAR, 1]
    normalize: true
  group: [out_SMB, in_RIA]
  scale: 0.01762
- from: SMBV
  to: RMG
  map:
    contacts:
    - [SMBVR, RMGR, 3]
    normalize: true
  group: [out_SMB, in_RMG]
  scale: 0.01762
- from: SMBV
  to: RMD
  map:
    contacts:
    - [SMBVR, RMDR, 3]
    - [SMBVR, RMDL, 2]
    normalize: true
  group: [out_SMB, in_RMD]
  scale: 0.01762
- from: SMBV
  to: PVR
  map:
    contacts:
    - [SMBVR, PVR, 2]
    normalize: true
  group: [out_SMB, in_PVR]
  scale: 0.01762
- from: SMBV
  to: MD
  map:
    contacts:
    - [SMBVR, MDR04, 1]
    normalize: true
  group: [out_SMB, in_M]
  scale: 0.5285
- from: AVA
  to: RIA
  map:
    contacts:
    - [AVAL, RIAL, 3]
    normalize: true
  group: [out_AVA, in_RIA]
  scale: 0.01762
- from: AVA
  to: AVB
  map:
    contacts:
    - [AVAL, AVBL, 2]
    - [AVAR, AVBL, 3]
    - [AVAR, AVBR, 4]
    normalize: true
  group: [out_AVA, in_AVB]
  scale: 0.01762
- from: AVA
  to: AVD
  map:
    contacts:
    - [AVAL, AVDL, 3]
    - [AVAL, AVDR, 2]
    - [AVAR, AVDL, 3]
    - [AVAR, AVDR, 6]
    normalize: true
  group: [out_AVA, in_AVD]
  scale: 0.01762
- from: AVA
  to: AVA
  map:
    contacts:
    - [AVAL, AVAR, 12]
    - [AVAR, AVAL, 7]
    normalize: true
  group: [out_AVA, in_AVA]
  scale: 0.01762
- from: AVA
  to: AVE
  map:
    contacts:
    - [AVAL, AVER, 2]
    - [AVAL, AVEL, 1]
    - [AVAR, AVER, 3]
    - [AVAR, AVEL, 2]
    normalize: true
  group: [out_AVA, in_AVE]
  scale: 0.01762
- from: AVA
  to: PVC
  map:
    contacts:
    - [AVAL, PVCL, 21]
    - [AVAL, PVCR, 16]
    - [AVAR, PVCL, 20]
    - [AVAR, PVCR, 20]
    normalize: true
  group: [out_AVA, in_PVC]
  scale: 0.01762
- from: AVA
  to: LUA
  map:
    contacts:
    - [AVAL, LUAR, 2]
    - [AVAL, LUAL, 6]
    - [AVAR, LUAR, 16]
    - [AVAR, LUAL, 4]
    normalize: true
  group: [out_AVA, in_LUA]
  scale: 0.01762
- from: AVA
  to: PVN
  map:
    contacts:
    - [AVAL, PVNL, 1]
    normalize: true
  group: [out_AVA, in_PVN]
  scale: 0.01762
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
  group: [out_AVA, in_A]
  scale: 0.01762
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
  group: [out_AVA, in_B]
  scale: 0.01762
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
  group: [out_AVA, in_AS]
  scale: 0.01762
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
  group: [out_AVA, in_A]
  scale: 0.01762
- from: AVA
  to: SABV
  map:
    contacts:
    - [AVAL, SABVL, 2]
    - [AVAR, SABVR, 2]
    normalize: true
  group: [out_AVA, in_SAB]
  scale: 0.01762
- from: IL2
  to: RIC
  map:
    contacts:
    - [IL2L, RICL, 1]
    normalize: true
  group: [out_IL2, in_RIC]
  scale: 0.01762
- from: AIM
  to: CEPD
  map:
    contacts:
    - [AIML, CEPDL, 3]
    normalize: true
  group: [out_AIM, in_CEP]
  scale: 0.01762
- from: AIM
  to: PVQ
  map:
    contacts:
    - [AIML, PVQL, 1]
    normalize: true
  group: [out_AIM, in_PVQ]
  scale: 0.01762
- from: AIM
  to: SMBV
  map:
    contacts:
    - [AIML, SMBVL, 4]
    normalize: true
  group: [out_AIM, in_SMB]
  scale: 0.01762
- from: AIM
  to: RID
  map:
    contacts:
    - [AIML, RID, 2]
    normalize: true
  group: [out_AIM, in_RID]
  scale: 0.01762
- from: AIM
  to: ALM
  map:
    contacts:
    - [AIML, ALML, 1]
    normalize: true
  group: [out_AIM, in_ALM]
  scale: 0.01762
- from: AVF
  to: PVQ
  map:
    contacts:
    - [AVFL, PVQL, 1]
    - [AVFL, PVQR, 1]
    - [AVFR, PVQL, 2]
    normalize: true
  group: [out_AVF, in_PVQ]
  scale: 0.01762
- from: AVF
  to: HSN
  map:
    contacts:
    - [AVFL, HSNL, 2]
    - [AVFL, HSNR, 3]
    - [AVFR, HSNL, 4]
    - [AVFR, HSNR, 3]
    normalize: true
  group: [out_AVF, in_HSN]
  scale: 0.01762
- from: AVF
  to: RIF
  map:
    contacts:
    - [AVFL, RIFR, 1]
    - [AVFL, RIFL, 1]
    normalize: true
  group: [out_AVF, in_RIF]
  scale: 0.01762
- from: AVF
  to: AVH
  map:
    contacts:
    - [AVFL, AVHR, 1]
    - [AVFL, AVHL, 4]
    - [AVFR, AVHR, 3]
    - [AVFR, AVHL, 3]
    normalize: true
  group: [out_AVF, in_AVH]
  scale: 0.01762
- from: AVF
  to: AVB
  map:
    contacts:
    - [AVFL, AVBL, 4]
    - [AVFL, AVBR, 1]
    - [AVFR, AVBL, 6]
    - [AVFR, AVBR, 6]
    normalize: true
  group: [out_AVF, in_AVB]
  scale: 0.01762
- from: AVF
  to: SMBV
  map:
    contacts:
    - [AVFL, SMBVL, 1]
    normalize: true
  group: [out_AVF, in_SMB]
  scale: 0.01762
- from: AVF
  to: AIM
  map:
    contacts:
    - [AVFL, AIML, 1]
    - [AVFR, AIML, 1]
    normalize: true
  group: [out_AVF, in_AIM]
  scale: 0.01762
- from: AVF
  to: AVJ
  map:
    contacts:
    - [AVFL, AVJL, 2]
    - [AVFR, AVJL, 5]
    - [AVFR, AVJR, 1]
    normalize: true
  group: [out_AVF, in_AVJ]
  scale: 0.01762
- from: AVF
  to: PVN
  map:
    contacts:
    - [AVFL, PVNL, 1]
    normalize: true
  group: [out_AVF, in_PVN]
  scale: 0.01762
- from: AVF
  to: AVG
  map:
    contacts:
    - [AVFL, AVG, 5]
    - [AVFR, AVG, 1]
    normalize: true
  group: [out_AVF, in_AVG]
  scale: 0.01762
- from: AVF
  to: PDE
  map:
    contacts:
    - [AVFL, PDER, 1]
    normalize: true
  group: [out_AVF, in_PDE]
  scale: 0.01762
- from: AVF
  to: VB
  map:
    contacts:
    - [AVFL, VB1, 2]
    - [AVFL, VB2, 2]
    normalize: true
  group: [out_AVF, in_B]
  scale: 0.01762
- from: AVF
  to: AVL
  map:
    contacts:
    - [AVFL, AVL, 5]
    normalize: true
  group: [out_AVF, in_AVL]
  scale: 0.01762
- from: AVF
  to: AVF
  map:
    contacts:
    - [AVFL, AVFR, 12]
    - [AVFR, AVFL, 7]
    normalize: true
  group: [out_AVF, in_AVF]
  scale: 0.01762
- from: AVF
  to: DVB
  map:
    contacts:
    - [AVFL, DVB, 1]
    normalize: true
  group: [out_AVF, in_DVB]
  scale: 0.01762
- from: AVF
  to: AS
  map:
    contacts:
    - [AVFL, AS10, 1]
    normalize: true
  group: [out_AVF, in_AS]
  scale: 0.01762
- from: AVF
  to: MV
  map:
    contacts:
    - [AVFL, MVL10, 1]
    - [AVFL, MVL11, 1]
    - [AVFL, MVL13, 1]
    - [AVFL, MVR13, 1]
    - [AVFR, MVR10, 1]
    - [AVFR, MVL11, 1]
    - [AVFR, MVL12, 1]
    - [AVFR, MVR14, 2]
    normalize: true
  group: [out_AVF, in_M]
  scale: 0.5285
- from: AVF
  to: VC
  map:
    contacts:
    - [AVFL, VC1, 1]
    normalize: true
  group: [out_AVF, in_VC]
  scale: 0.01762
- from: AVD
  to: AVA
  map:
    contacts:
    - [AVDL, AVAL, 37]
    - [AVDL, AVAR, 37]
    - [AVDR, AVAL, 41]
    - [AVDR, AVAR, 52]
    normalize: true
  group: [out_AVD, in_AVA]
  scale: 0.01762
- from: AVD
  to: AVD
  map:
    contacts:
    - [AVDL, AVDR, 5]
    - [AVDR, AVDL, 3]
    normalize: true
  group: [out_AVD, in_AVD]
  scale: 0.01762
- from: AVD
  to: PVC
  map:
    contacts:
    - [AVDL, PVCL, 1]
    - [AVDR, PVCR, 2]
    normalize: true
  group: [out_AVD, in_PVC]
  scale: 0.01762
- from: AVD
  to: AVJ
  map:
    contacts:
    - [AVDL, AVJL, 1]
    - [AVDR, AVJR, 1]
    normalize: true
  group: [out_AVD, in_AVJ]
  scale: 0.01762
- from: AVD
  to: AVE
  map:
    contacts:
    - [AVDL, AVEL, 5]
    - [AVDR, AVER, 2]
    normalize: true
  group: [out_AVD, in_AVE]
  scale: 0.01762
- from: AVD
  to: DA
  map:
    contacts:
    - [AVDL, DA8, 2]
    - [AVDL, DA1, 4]
    - [AVDL, DA2, 2]
    - [AVDL, DA5, 1]
    - [AVDL, DA3, 9]
    - [AVDL, DA4, 3]
    - [AVDR, DA8, 1]
    - [AVDR, DA1, 5]
    - [AVDR, DA2, 5]
    - [AVDR, DA9, 1]
    - [AVDR, DA5, 3]
    - [AVDR, DA3, 3]
    - [AVDR, DA4, 2]
    - [AVDR, DA6, 1]
    normalize: true
  group: [out_AVD, in_A]
  scale: 0.01762
- from: AVD
  to: AS
  map:
    contacts:
    - [AVDL, AS11, 4]
    - [AVDL, AS10, 1]
    - [AVDL, AS4, 2]
    - [AVDR, AS11, 3]
    - [AVDR, AS10, 2]
    normalize: true
  group: [out_AVD, in_AS]
  scale: 0.01762
- from: AVD
  to: VA
  map:
    contacts:
    - [AVDL, VA1, 2]
    - [AVDL, VA12, 1]
    - [AVDL, VA5, 1]
    - [AVDL, VA3, 3]
    - [AVDL, VA10, 2]
    - [AVDR, VA2, 1]
    - [AVDR, VA5, 3]
    - [AVDR, VA11, 1]
    - [AVDR, VA3, 2]
    normalize: true
  group: [out_AVD, in_A]
  scale: 0.01762
- from: AVD
  to: SABD
  map:
    contacts:
    - [AVDL, SABD, 5]
    - [AVDR, SABD, 1]
    normalize: true
  group: [out_AVD, in_SAB]
  scale: 0.01762
- from: AVD
  to: LUA
  map:
    contacts:
    - [AVDL, LUAL, 2]
    - [AVDR, LUAL, 3]
    normalize: true
  group: [out_AVD, in_LUA]
  scale: 0.01762
- from: AVD
  to: DVC
  map:
    contacts:
    - [AVDL, DVC, 2]
    - [AVDR, DVC, 4]
    normalize: true
  group: [out_AVD, in_DVC]
  scale: 0.01762
- from: AVD
  to: SABV
  map:
    contacts:
    - [AVDL, SABVL, 2]
    - [AVDL, SABVR, 5]
    - [AVDR, SABVL, 5]
    - [AVDR, SABVR, 1]
    normalize: true
  group: [out_AVD, in_SAB]
  scale: 0.01762
- from: AVD
  to: ALA
  map:
    contacts:
    - [AVDR, ALA, 1]
    normalize: true
  group: [out_AVD, in_ALA]
  scale: 0.01762
- from: AVD
  to: AVB
  map:
    contacts:
    - [AVDR, AVBL, 1]
    normalize: true
  group: [out_AVD, in_AVB]
  scale: 0.01762
- from: AVD
  to: PQR
  map:
    contacts:
    - [AVDR, PQR, 3]
    normalize: true
  group: [out_AVD, in_PQR]
  scale: 0.01762
- from: AVD
  to: DB
  map:
    contacts:
    - [AVDR, DB4, 1]
    - [AVDR, DB1, 1]
    normalize: true
  group: [out_AVD, in_B]
  scale: 0.01762
- from: RIM
  to: RIB
  map:
    contacts:
    - [RIML, RIBL, 9]
    - [RIMR, RIBR, 4]
    normalize: true
  group: [out_RIM, in_RIB]
  scale: 0.01762
- from: RIM
  to: AIB
  map:
    contacts:
    - [RIML, AIBL, 1]
    - [RIML, AIBR, 22]
    - [RIMR, AIBL, 15]
    normalize: true
  group: [out_RIM, in_AIB]
  scale: 0.01762
- from: RIM
  to: SAAV
  map:
    contacts:
    - [RIML, SAAVL, 10]
    - [RIML, SAAVR, 10]
    - [RIMR, SAAVL, 11]
    - [RIMR, SAAVR, 8]
    normalize: true
  group: [out_RIM, in_SAA]
  scale: 0.01762
- from: RIM
  to: RIA
  map:
    contacts:
    - [RIML, RIAL, 3]
    normalize: true
  group: [out_RIM, in_RIA]
  scale: 0.01762
- from: RIM
  to: RMF
  map:
    contacts:
    - [RIML, RMFL, 2]
    - [RIML, RMFR, 2]
    - [RIMR, RMFL, 1]
    - [RIMR, RMFR, 7]
    normalize: true
  group: [out_RIM, in_RMF]
  scale: 0.01762
- from: RIM
  to: AVB
  map:
    contacts:
    - [RIML, AVBL, 9]
    - [RIML, AVBR, 11]
    - [RIMR, AVBL, 9]
    - [RIMR, AVBR, 12]
    normalize: true
  group: [out_RIM, in_AVB]
  scale: 0.01762
- from: RIM
  to: SMDV
  map:
    contacts:
    - [RIML, SMDVL, 11]
    - [RIMR, SMDVL, 2]
    - [RIMR, SMDVR, 3]
    normalize: true
  group: [out_RIM, in_SMD]
  scale: 0.01762
- from: RIM
  to: AVA
  map:
    contacts:
    - [RIML, AVAL, 5]
    - [RIML, AVAR, 2]
    - [RIMR, AVAL, 9]
    normalize: true
  group: [out_RIM, in_AVA]
  scale: 0.01762
- from: RIM
  to: RIM
  map:
    contacts:
    - [RIML, RIML, 11]
    - [RIML, RIMR, 2]
    - [RIMR, RIML, 4]
    normalize: true
  group: [out_RIM, in_RIM]
  scale: 0.01762
- from: RIM
  to: AVE
  map:
    contacts:
    - [RIML, AVER, 5]
    normalize: true
  group: [out_RIM, in_AVE]
  scale: 0.01762
- from: RIM
  to: RIC
  map:
    contacts:
    - [RIML, RICR, 1]
    normalize: true
  group: [out_RIM, in_RIC]
  scale: 0.01762
- from: RIM
  to: RMD
  map:
    contacts:
    - [RIML, RMDR, 21]
    - [RIML, RMDL, 9]
    - [RIMR, RMDR, 12]
    - [RIMR, RMDL, 15]
    normalize: true
  group: [out_RIM, in_RMD]
  scale: 0.01762
- from: RIM
  to: SMDD
  map:
    contacts:
    - [RIML, SMDDR, 14]
    - [RIML, SMDDL, 11]
    - [RIMR, SMDDR, 14]
    - [RIMR, SMDDL, 9]
    normalize: true
  group: [out_RIM, in_SMD]
  scale: 0.01762
- from: RIM
  to: SAAD
  map:
    contacts:
    - [RIML, SAADL, 1]
    - [RIML, SAADR, 4]
    normalize: true
  group: [out_RIM, in_SAA]
  scale: 0.01762
- from: RIM
  to: VB
  map:
    contacts:
    - [RIML, VB1, 8]
    - [RIMR, VB1, 2]
    normalize: true
  group: [out_RIM, in_B]
  scale: 0.01762
- from: RIM
  to: MD
  map:
    contacts:
    - [RIML, MDR05, 6]
    - [RIMR, MDL05, 15]
    normalize: true
  group: [out_RIM, in_M]
  scale: 0.5285
- from: RIM
  to: MV
  map:
    contacts:
    - [RIML, MVR04, 2]
    - [RIMR, MVL04, 5]
    normalize: true
  group: [out_RIM, in_M]
  scale: 0.5285
- from: RIM
  to: AVK
  map:
    contacts:
    - [RIML, AVKR, 1]
    - [RIMR, AVKL, 1]
    normalize: true
  group: [out_RIM, in_AVK]
  scale: 0.01762
- from: AVA
  to: RIG
  map:
    contacts:
    - [AVAR, RIGL, 1]
    normalize: true
  group: [out_AVA, in_RIG]
  scale: 0.01762
- from: AVA
  to: SAAV
  map:
    contacts:
    - [AVAR, SAAVR, 6]
    normalize: true
  group: [out_AVA, in_SAA]
  scale: 0.01762
- from: AVA
  to: PDE
  map:
    contacts:
    - [AVAR, PDEL, 3]
    - [AVAR, PDER, 3]
    normalize: true
  group: [out_AVA, in_PDE]
  scale: 0.01762
- from: AVA
  to: SMDV
  map:
    contacts:
    - [AVAR, SMDVR, 1]
    normalize: true
  group: [out_AVA, in_SMD]
  scale: 0.01762
- from: RMG
  to: ASH
  map:
    contacts:
    - [RMGR, ASHR, 1]
    - [RMGL, ASHL, 1]
    normalize: true
  group: [out_RMG, in_ASH]
  scale: 0.01762
- from: RMG
  to: RIR
  map:
    contacts:
    - [RMGR, RIR, 1]
    normalize: true
  group: [out_RMG, in_RIR]
  scale: 0.01762
- from: RMG
  to: RIG
  map:
    contacts:
    - [RMGR, RIGR, 2]
    normalize: true
  group: [out_RMG, in_RIG]
  scale: 0.01762
- from: RMG
  to: AVB
  map:
    contacts:
    - [RMGR, AVBL, 2]
    - [RMGR, AVBR, 3]
    - [RMGL, AVBR, 3]
    normalize: true
  group: [out_RMG, in_AVB]
  scale: 0.01762
- from: RMG
  to: AIM
  map:
    contacts:
    - [RMGR, AIMR, 2]
    - [RMGL, AIML, 3]
    normalize: true
  group: [out_RMG, in_AIM]
  scale: 0.01762
- from: RMG
  to: IL2
  map:
    contacts:
    - [RMGR, IL2R, 2]
    normalize: true
  group: [out_RMG, in_IL2]
  scale: 0.01762
- from: RMG
  to: OLL
  map:
    contacts:
    - [RMGR, OLLR, 1]
    normalize: true
  group: [out_RMG, in_OLL]
  scale: 0.01762
- from: RMG
  to: URX
  map:
    contacts:
    - [RMGR, URXR, 3]
    - [RMGL, URXL, 3]
    normalize: true
  group: [out_RMG, in_URX]
  scale: 0.01762
- from: RMG
  to: ADA
  map:
    contacts:
    - [RMGR, ADAR, 2]
    - [RMGL, ADAL, 4]
    normalize: true
  group: [out_RMG, in_ADA]
  scale: 0.01762
- from: RMG
  to: SMBV
  map:
    contacts:
    - [RMGR, SMBVR, 1]
    - [RMGL, SMBVL, 2]
    normalize: true
  group: [out_RMG, in_SMB]
  scale: 0.01762
- from: RMG
  to: AVA
  map:
    contacts:
    - [RMGR, AVAL, 1]
    - [RMGL, AVAL, 3]
    normalize: true
  group: [out_RMG, in_AVA]
  scale: 0.01762
- from: RMG
  to: AVD
  map:
    contacts:
    - [RMGR, AVDL, 2]
    normalize: true
  group: [out_RMG, in_AVD]
  scale: 0.01762
- from: RMG
  to: AVE
  map:
    contacts:
    - [RMGR, AVER, 6]
    - [RMGL, AVEL, 2]
    normalize: true
  group: [out_RMG, in_AVE]
  scale: 0.01762
- from: RMG
  to: AVJ
  map:
    contacts:
    - [RMGR, AVJL, 4]
    normalize: true
  group: [out_RMG, in_AVJ]
  scale: 0.01762
- from: RMG
  to: ALM
  map:
    contacts:
    - [RMGR, ALMR, 1]
    normalize: true
  group: [out_RMG, in_ALM]
  scale: 0.01762
- from: RMG
  to: RMDD
  map:
    contacts:
    - [RMGR, RMDDL, 1]
    - [RMGL, RMDDR, 1]
    normalize: true
  group: [out_RMG, in_RMD_dv]
  scale: 0.01762
- from: RMG
  to: RMD
  map:
    contacts:
    - [RMGR, RMDR, 7]
    - [RMGR, RMDL, 20]
    - [RMGL, RMDR, 16]
    - [RMGL, RMDL, 2]
    normalize: true
  group: [out_RMG, in_RMD]
  scale: 0.01762
- from: RMG
  to: SIAD
  map:
    contacts:
    - [RMGR, SIADL, 1]
    - [RMGL, SIADL, 2]
    - [RMGL, SIADR, 2]
    normalize: true
  group: [out_RMG, in_SIA]
  scale: 0.01762
- from: RMG
  to: SIAV
  map:
    contacts:
    - [RMGR, SIAVR, 2]
    - [RMGL, SIAVL, 4]
    normalize: true
  group: [out_RMG, in_SIA]
  scale: 0.01762
- from: RMG
  to: ALN
  map:
    contacts:
    - [RMGR, ALNR, 4]
    normalize: true
  group: [out_RMG, in_ALN]
  scale: 0.01762
- from: RMG
  to: ADE
  map:
    contacts:
    - [RMGR, ADER, 2]
    normalize: true
  group: [out_RMG, in_ADE]
  scale: 0.01762
- from: RMG
  to: SAAV
  map:
    contacts:
    - [RMGR, SAAVR, 1]
    normalize: true
  group: [out_RMG, in_SAA]
  scale: 0.01762
- from: RMG
  to: SAAD
  map:
    contacts:
    - [RMGR, SAADL, 3]
    - [RMGL, SAADL, 1]
    normalize: true
  group: [out_RMG, in_SAA]
  scale: 0.01762
- from: RMG
  to: RMDV
  map:
    contacts:
    - [RMGR, RMDVR, 23]
    - [RMGL, RMDVL, 15]
    normalize: true
  group: [out_RMG, in_RMD_dv]
  scale: 0.01762
- from: RMG
  to: MD
  map:
    contacts:
    - [RMGR, MDR05, 3]
    - [RMGL, MDL05, 1]
    - [RMGL, MDL04, 7]
    normalize: true
  group: [out_RMG, in_M]
  scale: 0.5285
- from: RMG
  to: MV
  map:
    contacts:
    - [RMGR, MVR08, 2]
    - [RMGL, MVL05, 2]
    normalize: true
  group: [out_RMG, in_M]
  scale: 0.5285
- from: RMG
  to: SIBD
  map:
    contacts:
    - [RMGR, SIBDL, 2]
    - [RMGL, SIBDR, 1]
    normalize: true
  group: [out_RMG, in_SIB]
  scale: 0.01762
- from: AVE
  to: CEPD
  map:
    contacts:
    - [AVER, CEPDL, 1]
    normalize: true
  group: [out_AVE, in_CEP]
  scale: 0.01762
- from: AVE
  to: AIZ
  map:
    contacts:
    - [AVER, AIZR, 1]
    normalize: true
  group: [out_AVE, in_AIZ]
  scale: 0.01762
- from: AVE
  to: URX
  map:
    contacts:
    - [AVER, URXR, 1]
    normalize: true
  group: [out_AVE, in_URX]
  scale: 0.01762
- from: AVE
  to: AVA
  map:
    contacts:
    - [AVER, AVAL, 14]
    - [AVER, AVAR, 33]
    - [AVEL, AVAL, 17]
    - [AVEL, AVAR, 3]
    normalize: true
  group: [out_AVE, in_AVA]
  scale: 0.01762
- from: AVE
  to: AVD
  map:
    contacts:
    - [AVER, AVDL, 4]
    - [AVER, AVDR, 4]
    - [AVEL, AVDL, 5]
    normalize: true
  group: [out_AVE, in_AVD]
  scale: 0.01762
- from: AVE
  to: RMG
  map:
    contacts:
    - [AVER, RMGR, 1]
    - [AVEL, RMGL, 2]
    normalize: true
  group: [out_AVE, in_RMG]
  scale: 0.01762
- from: AVE
  to: AVE
  map:
    contacts:
    - [AVER, AVEL, 3]
    normalize: true
  group: [out_AVE, in_AVE]
  scale: 0.01762
- from: AVE
  to: DA
  map:
    contacts:
    - [AVER, DA1, 11]
    - [AVER, DA2, 7]
    - [AVER, DA3, 3]
    - [AVEL, DA1, 11]
    - [AVEL, DA2, 5]
    - [AVEL, DA3, 6]
    - [AVEL, DA4, 1]
    normalize: true
  group: [out_AVE, in_A]
  scale: 0.01762
- from: AVE
  to: VA
  map:
    contacts:
    - [AVER, VA2, 4]
    - [AVER, VA1, 5]
    - [AVER, VA3, 1]
    - [AVER, VA4, 2]
    - [AVEL, VA1, 12]
    - [AVEL, VA3, 1]
    - [AVEL, VA4, 1]
    normalize: true
  group: [out_AVE, in_A]
  scale: 0.01762
- from: AVE
  to: RIM
  map:
    contacts:
    - [AVER, RIMR, 1]
    normalize: true
  group: [out_AVE, in_RIM]
  scale: 0.01762
- from: AVE
  to: SABD
  map:
    contacts:
    - [AVER, SABD, 1]
    - [AVEL, SABD, 18]
    normalize: true
  group: [out_AVE, in_SAB]
  scale: 0.01762
- from: AVE
  to: DB
  map:
    contacts:
    - [AVER, DB3, 1]
    - [AVEL, DB3, 1]
    - [AVEL, DB4, 1]
    normalize: true
  group: [out_AVE, in_B]
  scale: 0.01762
- from: AVE
  to: OLL
  map:
    contacts:
    - [AVER, OLLL, 1]
    normalize: true
  group: [out_AVE, in_OLL]
  scale: 0.01762
- from: AVE
  to: SABV
  map:
    contacts:
    - [AVER, SABVL, 12]
    - [AVER, SABVR, 11]
    - [AVEL, SABVL, 16]
    - [AVEL, SABVR, 12]
    normalize: true
  group: [out_AVE, in_SAB]
  scale: 0.01762
- from: AVE
  to: AS
  map:
    contacts:
    - [AVER, AS1, 6]
    - [AVER, AS3, 1]
    - [AVER, AS2, 4]
    - [AVEL, AS1, 3]
    - [AVEL, AS3, 2]
    normalize: true
  group: [out_AVE, in_AS]
  scale: 0.01762
- from: PVC
  to: ASH
  map:
    contacts:
    - [PVCL, ASHR, 2]
    normalize: true
  group: [out_PVC, in_ASH]
  scale: 0.01762
- from: PVC
  to: ADL
  map:
    contacts:
    - [PVCL, ADLR, 2]
    normalize: true
  group: [out_PVC, in_ADL]
  scale: 0.01762
- from: PVC
  to: AVB
  map:
    contacts:
    - [PVCL, AVBL, 7]
    - [PVCL, AVBR, 27]
    - [PVCR, AVBL, 21]
    - [PVCR, AVBR, 14]
    normalize: true
  group: [out_PVC, in_AVB]
  scale: 0.01762
- from: PVC
  to: SMBV
  map:
    contacts:
    - [PVCL, SMBVR, 3]
    normalize: true
  group: [out_PVC, in_SMB]
  scale: 0.01762
- from: PVC
  to: AVA
  map:
    contacts:
    - [PVCL, AVAL, 5]
    - [PVCL, AVAR, 7]
    - [PVCR, AVAL, 10]
    - [PVCR, AVAR, 5]
    normalize: true
  group: [out_PVC, in_AVA]
  scale: 0.01762
- from: PVC
  to: AVD
  map:
    contacts:
    - [PVCL, AVDL, 7]
    - [PVCL, AVDR, 11]
    - [PVCR, AVDL, 16]
    - [PVCR, AVDR, 6]
    normalize: true
  group: [out_PVC, in_AVD]
  scale: 0.01762
- from: PVC
  to: AVE
  map:
    contacts:
    - [PVCL, AVER, 7]
    - [PVCL, AVEL, 2]
    - [PVCR, AVER, 6]
    - [PVCR, AVEL, 6]
    normalize: true
  group: [out_PVC, in_AVE]
  scale: 0.01762
- from: PVC
  to: PVC
  map:
    contacts:
    - [PVCL, PVCL, 1]
    - [PVCL, PVCR, 10]
    - [PVCR, PVCL, 5]
    normalize: true
  group: [out_PVC, in_PVC]
  scale: 0.01762
- from: PVC
  to: AVJ
  map:
    contacts:
    - [PVCL, AVJL, 3]
    - [PVCL, AVJR, 2]
    normalize: true
  group: [out_PVC, in_AVJ]
  scale: 0.01762
- from: PVC
  to: SIBV
  map:
    contacts:
    - [PVCL, SIBVL, 7]
    - [PVCR, SIBVR, 10]
    normalize: true
  group: [out_PVC, in_SIB]
  scale: 0.01762
- from: PVC
  to: RID
  map:
    contacts:
    - [PVCL, RID, 12]
    - [PVCR, RID, 19]
    normalize: true
  group: [out_PVC, in_RID]
  scale: 0.01762
- from: PVC
  to: DVA
  map:
    contacts:
    - [PVCL, DVA, 4]
    - [PVCR, DVA, 3]
    normalize: true
  group: [out_PVC, in_DVA]
  scale: 0.01762
- from: PVC
  to: RIS
  map:
    contacts:
    - [PVCL, RIS, 2]
    normalize: true
  group: [out_PVC, in_RIS]
  scale: 0.01762
- from: PVC
  to: AVG
  map:
    contacts:
    - [PVCL, AVG, 2]
    normalize: true
  group: [out_PVC, in_AVG]
  scale: 0.01762
- from: PVC
  to: DA
  map:
    contacts:
    - [PVCL, DA8, 2]
    - [PVCL, DA5, 1]
    - [PVCR, DA2, 1]
    - [PVCR, DA5, 2]
    - [PVCR, DA4, 1]
    - [PVCR, DA7, 1]
    normalize: true
  group: [out_PVC, in_A]
  scale: 0.01762
- from: PVC
  to: DB
  map:
    contacts:
    - [PVCL, DB7, 5]
    - [PVCL, DB2, 4]
    - [PVCL, DB3, 2]
    - [PVCL, DB4, 6]
    - [PVCL, DB5, 2]
    - [PVCR, DB7, 1]
    - [PVCR, DB2, 4]
    - [PVCR, DB3, 6]
    - [PVCR, DB4, 6]
    - [PVCR, DB5, 3]
    normalize: true
  group: [out_PVC, in_B]
  scale: 0.01762
- from: PVC
  to: PDE
  map:
    contacts:
    - [PVCL, PDEL, 1]
    - [PVCR, PDEL, 1]
    normalize: true
  group: [out_PVC, in_PDE]
  scale: 0.01762
- from: PVC
  to: VB
  map:
    contacts:
    - [PVCL, VB7, 1]
    - [PVCL, VB11, 1]
    - [PVCL, VB6, 2]
    - [PVCL, VB4, 3]
    - [PVCL, VB8, 1]
    - [PVCR, VB3, 1]
    - [PVCR, VB7, 1]
    - [PVCR, VB11, 3]
    - [PVCR, VB6, 4]
    - [PVCR, VB4, 1]
    - [PVCR, VB8, 2]
    normalize: true
  group: [out_PVC, in_B]
  scale: 0.01762
- from: PVC
  to: SIBD
  map:
    contacts:
    - [PVCL, SIBDL, 2]
    normalize: true
  group: [out_PVC, in_SIB]
  scale: 0.01762
- from: PVC
  to: AS
  map:
    contacts:
    - [PVCL, AS1, 1]
    - [PVCL, AS2, 1]
    normalize: true
  group: [out_PVC, in_AS]
  scale: 0.01762
- from: OLQV
  to: AVA
  map:
    contacts:
    - [OLQVL, AVAL, 1]
    normalize: true
  group: [out_OLQ, in_AVA]
  scale: 0.01762
- from: OLQV
  to: IL2
  map:
    contacts:
    - [OLQVL, IL2L, 1]
    normalize: true
  group: [out_OLQ, in_IL2]
  scale: 0.01762
- from: OLQV
  to: AVD
  map:
    contacts:
    - [OLQVL, AVDR, 1]
    normalize: true
  group: [out_OLQ, in_AVD]
  scale: 0.01762
- from: OLQV
  to: SIAV
  map:
    contacts:
    - [OLQVL, SIAVL, 9]
    normalize: true
  group: [out_OLQ, in_SIA]
  scale: 0.01762
- from: AVJ
  to: ASH
  map:
    contacts:
    - [AVJL, ASHR, 1]
    normalize: true
  group: [out_AVJ, in_ASH]
  scale: 0.01762
- from: AVJ
  to: RIF
  map:
    contacts:
    - [AVJL, RIFR, 1]
    normalize: true
  group: [out_AVJ, in_RIF]
  scale: 0.01762
- from: AVJ
  to: AVB
  map:
    contacts:
    - [AVJL, AVBL, 5]
    - [AVJL, AVBR, 6]
    - [AVJR, AVBL, 10]
    - [AVJR, AVBR, 2]
    normalize: true
  group: [out_AVJ, in_AVB]
  scale: 0.01762
- from: AVJ
  to: AVH
  map:
    contacts:
    - [AVJL, AVHL, 3]
    normalize: true
  group: [out_AVJ, in_AVH]
  scale: 0.01762
- from: AVJ
  to: AVD
  map:
    contacts:
    - [AVJL, AVDL, 1]
    - [AVJR, AVDL, 1]
    - [AVJR, AVDR, 7]
    normalize: true
  group: [out_AVJ, in_AVD]
  scale: 0.01762
- from: AVJ
  to: AVA
  map:
    contacts:
    - [AVJL, AVAR, 1]
    - [AVJR, AVAL, 4]
    - [AVJR, AVAR, 5]
    normalize: true
  group: [out_AVJ, in_AVA]
  scale: 0.01762
- from: AVJ
  to: PVC
  map:
    contacts:
    - [AVJL, PVCL, 5]
    - [AVJL, PVCR, 1]
    - [AVJR, PVCL, 5]
    - [AVJR, PVCR, 7]
    normalize: true
  group: [out_AVJ, in_PVC]
  scale: 0.01762
- from: AVJ
  to: AVJ
  map:
    contacts:
    - [AVJL, AVJR, 1]
    - [AVJR, AVJL, 1]
    normalize: true
  group: [out_AVJ, in_AVJ]
  scale: 0.01762
- from: AVJ
  to: AIN
  map:
    contacts:
    - [AVJL, AINL, 1]
    normalize: true
  group: [out_AVJ, in_AIN]
  scale: 0.01762
- from: AVJ
  to: AVE
  map:
    contacts:
    - [AVJL, AVEL, 1]
    - [AVJR, AVER, 3]
    normalize: true
  group: [out_AVJ, in_AVE]
  scale: 0.01762
- from: AVJ
  to: RIS
  map:
    contacts:
    - [AVJL, RIS, 1]
    normalize: true
  group: [out_AVJ, in_RIS]
  scale: 0.01762
- from: AVJ
  to: PVN
  map:
    contacts:
    - [AVJL, PVNR, 4]
    normalize: true
  group: [out_AVJ, in_PVN]
  scale: 0.01762
- from: AVJ
  to: SABD
  map:
    contacts:
    - [AVJL, SABD, 1]
    normalize: true
  group: [out_AVJ, in_SAB]
  scale: 0.01762
- from: AVJ
  to: PVQ
  map:
    contacts:
    - [AVJR, PVQR, 1]
    normalize: true
  group: [out_AVJ, in_PVQ]
  scale: 0.01762
- from: AVJ
  to: RID
  map:
    contacts:
    - [AVJR, RID, 2]
    normalize: true
  group: [out_AVJ, in_RID]
  scale: 0.01762
- from: AVJ
  to: ALM
  map:
    contacts:
    - [AVJR, ALML, 3]
    normalize: true
  group: [out_AVJ, in_ALM]
  scale: 0.01762
- from: AVJ
  to: AVM
  map:
    contacts:
    - [AVJR, AVM, 1]
    normalize: true
  group: [out_AVJ, in_AVM]
  scale: 0.01762
- from: AVJ
  to: FLP
  map:
    contacts:
    - [AVJR, FLPR, 2]
    normalize: true
  group: [out_AVJ, in_FLP]
  scale: 0.01762
- from: AVJ
  to: AVF
  map:
    contacts:
    - [AVJR, AVFR, 1]
    normalize: true
  group: [out_AVJ, in_AVF]
  scale: 0.01762
- from: AVJ
  to: SABV
  map:
    contacts:
    - [AVJR, SABVL, 3]
    normalize: true
  group: [out_AVJ, in_SAB]
  scale: 0.01762
- from: URB
  to: CEPV
  map:
    contacts:
    - [URBR, CEPVR, 4]
    normalize: true
  group: [out_URB, in_CEP]
  scale: 0.01762
- from: URB
  to: ADL
  map:
    contacts:
    - [URBR, ADLR, 2]
    normalize: true
  group: [out_URB, in_ADL]
  scale: 0.01762
- from: URB
  to: SMBD
  map:
    contacts:
    - [URBR, SMBDL, 4]
    - [URBL, SMBDR, 3]
    normalize: true
  group: [out_URB, in_SMB]
  scale: 0.01762
- from: URB
  to: AVB
  map:
    contacts:
    - [URBR, AVBR, 1]
    - [URBL, AVBL, 1]
    normalize: true
  group: [out_URB, in_AVB]
  scale: 0.01762
- from: URB
  to: IL2
  map:
    contacts:
    - [URBR, IL2R, 3]
    normalize: true
  group: [out_URB, in_IL2]
  scale: 0.01762
- from: URB
  to: OLL
  map:
    contacts:
    - [URBR, OLLR, 1]
    - [URBL, OLLL, 1]
    normalize: true
  group: [out_URB, in_OLL]
  scale: 0.01762
- from: URB
  to: URX
  map:
    contacts:
    - [URBR, URXR, 16]
    - [URBL, URXL, 26]
    normalize: true
  group: [out_URB, in_URX]
  scale: 0.01762
- from: URB
  to: ADA
  map:
    contacts:
    - [URBR, ADAR, 5]
    - [URBL, ADAL, 3]
    normalize: true
  group: [out_URB, in_ADA]
  scale: 0.01762
- from: URB
  to: SMBV
  map:
    contacts:
    - [URBR, SMBVR, 1]
    normalize: true
  group: [out_URB, in_SMB]
  scale: 0.01762
- from: URB
  to: AVD
  map:
    contacts:
    - [URBR, AVDL, 1]
    normalize: true
  group: [out_URB, in_AVD]
  scale: 0.01762
- from: URB
  to: RMG
  map:
    contacts:
    - [URBR, RMGR, 8]
    normalize: true
  group: [out_URB, in_RMG]
  scale: 0.01762
- from: URB
  to: RIC
  map:
    contacts:
    - [URBR, RICL, 1]
    - [URBR, RICR, 1]
    - [URBL, RICL, 1]
    - [URBL, RICR, 1]
    normalize: true
  group: [out_URB, in_RIC]
  scale: 0.01762
- from: URB
  to: CEPD
  map:
    contacts:
    - [URBR, CEPDR, 1]
    - [URBL, CEPDL, 2]
    normalize: true
  group: [out_URB, in_CEP]
  scale: 0.01762
- from: URB
  to: RMD
  map:
    contacts:
    - [URBR, RMDR, 1]
    - [URBR, RMDL, 1]
    normalize: true
  group: [out_URB, in_RMD]
  scale: 0.01762
- from: URB
  to: SIAD
  map:
    contacts:
    - [URBR, SIADL, 3]
    - [URBL, SIADR, 2]
    normalize: true
  group: [out_URB, in_SIA]
  scale: 0.01762
- from: URB
  to: SIAV
  map:
    contacts:
    - [URBR, SIAVR, 3]
    - [URBL, SIAVL, 2]
    normalize: true
  group: [out_URB, in_SIA]
  scale: 0.01762
- from: URB
  to: ADE
  map:
    contacts:
    - [URBR, ADER, 1]
    normalize: true
  group: [out_URB, in_ADE]
  scale: 0.01762
- from: URB
  to: SIBD
  map:
    contacts:
    - [URBR, SIBDR, 2]
    normalize: true
  group: [out_URB, in_SIB]
  scale: 0.01762
- from: URB
  to: IL1
  map:
    contacts:
    - [URBR, IL1R, 5]
    - [URBL, IL1L, 10]
    normalize: true
  group: [out_URB, in_IL1]
  scale: 0.01762
- from: URB
  to: OLQD
  map:
    contacts:
    - [URBR, OLQDR, 2]
    normalize: true
  group: [out_URB, in_OLQ]
  scale: 0.01762
- from: URB
  to: IL1D
  map:
    contacts:
    - [URBR, IL1DR, 2]
    normalize: true
  group: [out_URB, in_IL1_dv]
  scale: 0.01762
- from: URB
  to: SIBV
  map:
    contacts:
    - [URBR, SIBVR, 2]
    normalize: true
  group: [out_URB, in_SIB]
  scale: 0.01762
- from: RIC
  to: SAAV
  map:
    contacts:
    - [RICL, SAAVL, 2]
    normalize: true
  group: [out_RIC, in_SAA]
  scale: 0.01762
- from: RIC
  to: ADL
  map:
    contacts:
    - [RICL, ADLR, 2]
    normalize: true
  group: [out_RIC, in_ADL]
  scale: 0.01762
- from: RIC
  to: CEPD
  map:
    contacts:
    - [RICL, CEPDL, 1]
    - [RICR, CEPDL, 1]
    - [RICR, CEPDR, 1]
    normalize: true
  group: [out_RIC, in_CEP]
  scale: 0.01762
- from: RIC
  to: ADA
  map:
    contacts:
    - [RICL, ADAL, 1]
    - [RICL, ADAR, 7]
    - [RICR, ADAR, 2]
    normalize: true
  group: [out_RIC, in_ADA]
  scale: 0.01762
- from: RIC
  to: SMBD
  map:
    contacts:
    - [RICL, SMBDL, 5]
    - [RICL, SMBDR, 1]
    - [RICR, SMBDR, 3]
    normalize: true
  group: [out_RIC, in_SMB]
  scale: 0.01762
- from: RIC
  to: AVA
  map:
    contacts:
    - [RICL, AVAL, 15]
    - [RICL, AVAR, 18]
    - [RICR, AVAL, 15]
    - [RICR, AVAR, 13]
    normalize: true
  group: [out_RIC, in_AVA]
  scale: 0.01762
- from: RIC
  to: RIM
  map:
    contacts:
    - [RICL, RIML, 1]
    - [RICL, RIMR, 8]
    - [RICR, RIML, 10]
    - [RICR, RIMR, 1]
    normalize: true
  group: [out_RIC, in_RIM]
  scale: 0.01762
- from: RIC
  to: OLQV
  map:
    contacts:
    - [RICL, OLQVL, 1]
    normalize: true
  group: [out_RIC, in_OLQ]
  scale: 0.01762
- from: RIC
  to: URB
  map:
    contacts:
    - [RICL, URBR, 2]
    - [RICR, URBR, 2]
    normalize: true
  group: [out_RIC, in_URB]
  scale: 0.01762
- from: RIC
  to: RIC
  map:
    contacts:
    - [RICL, RICR, 2]
    - [RICR, RICL, 3]
    normalize: true
  group: [out_RIC, in_RIC]
  scale: 0.01762
- from: RIC
  to: RIV
  map:
    contacts:
    - [RICL, RIVR, 4]
    - [RICR, RIVL, 1]
    normalize: true
  group: [out_RIC, in_RIV]
  scale: 0.01762
- from: RIC
  to: SMDD
  map:
    contacts:
    - [RICL, SMDDR, 8]
    - [RICL, SMDDL, 11]
    - [RICR, SMDDR, 9]
    - [RICR, SMDDL, 9]
    normalize: true
  group: [out_RIC, in_SMD]
  scale: 0.01762
- from: RIC
  to: CEPV
  map:
    contacts:
    - [RICL, CEPVL, 2]
    normalize: true
  group: [out_RIC, in_CEP]
  scale: 0.01762
- from: RIC
  to: SMDV
  map:
    contacts:
    - [RICL, SMDVR, 1]
    - [RICR, SMDVL, 6]
    - [RICR, SMDVR, 3]
    normalize: true
  group: [out_RIC, in_SMD]
  scale: 0.01762
- from: RIC
  to: RMF
  map:
    contacts:
    - [RICL, RMFR, 2]
    - [RICR, RMFL, 1]
    normalize: true
  group: [out_RIC, in_RMF]
  scale: 0.01762
- from: RIC
  to: AIZ
  map:
    contacts:
    - [RICR, AIZL, 6]
    normalize: true
  group: [out_RIC, in_AIZ]
  scale: 0.01762
- from: RIC
  to: AIB
  map:
    contacts:
    - [RICR, AIBL, 2]
    - [RICR, AIBR, 2]
    normalize: true
  group: [out_RIC, in_AIB]
  scale: 0.01762
- from: RIC
  to: RMG
  map:
    contacts:
    - [RICR, RMGL, 1]
    normalize: true
  group: [out_RIC, in_RMG]
  scale: 0.01762
- from: RIC
  to: VB
  map:
    contacts:
    - [RICR, VB1, 7]
    normalize: true
  group: [out_RIC, in_B]
  scale: 0.01762
- from: RIC
  to: AVK
  map:
    contacts:
    - [RICR, AVKR, 1]
    normalize: true
  group: [out_RIC, in_AVK]
  scale: 0.01762
- from: RIP
  to: AVB
  map:
    contacts:
    - [RIPR, AVBR, 2]
    normalize: true
  group: [out_RIP, in_AVB]
  scale: 0.01762
- from: RIP
  to: URB
  map:
    contacts:
    - [RIPR, URBR, 1]
    normalize: true
  group: [out_RIP, in_URB]
  scale: 0.01762
- from: RIP
  to: URAV
  map:
    contacts:
    - [RIPR, URAVR, 1]
    normalize: true
  group: [out_RIP, in_URA]
  scale: 0.01762
- from: RIP
  to: IL1
  map:
    contacts:
    - [RIPR, IL1R, 1]
    normalize: true
  group: [out_RIP, in_IL1]
  scale: 0.01762
- from: SIBV
  to: SMBD
  map:
    contacts:
    - [SIBVL, SMBDR, 1]
    normalize: true
  group: [out_SIB, in_SMB]
  scale: 0.01762
- from: SIBV
  to: SIAV
  map:
    contacts:
    - [SIBVL, SIAVR, 5]
    - [SIBVR, SIAVL, 5]
    normalize: true
  group: [out_SIB, in_SIA]
  scale: 0.01762
- from: SIBV
  to: ALN
  map:
    contacts:
    - [SIBVL, ALNR, 1]
    normalize: true
  group: [out_SIB, in_ALN]
  scale: 0.01762
- from: SIBV
  to: MV
  map:
    contacts:
    - [SIBVL, MVR07, 10]
    - [SIBVL, MVR10, 10]
    - [SIBVL, MVR05, 10]
    - [SIBVL, MVR08, 13]
    - [SIBVL, MVL02, 1]
    - [SIBVL, MVR11, 10]
    - [SIBVL, MVR13, 10]
    - [SIBVL, MVR14, 10]
    - [SIBVL, MVR09, 10]
    - [SIBVL, MVR16, 4]
    - [SIBVL, MVR06, 3]
    - [SIBVL, MVR12, 10]
    - [SIBVL, MVR15, 10]
    - [SIBVR, MVL05, 10]
    - [SIBVR, MVL07, 10]
    - [SIBVR, MVL10, 10]
    - [SIBVR, MVL11, 10]
    - [SIBVR, MVL13, 10]
    - [SIBVR, MVL12, 10]
    - [SIBVR, MVL16, 4]
    - [SIBVR, MVL09, 10]
    - [SIBVR, MVL06, 3]
    - [SIBVR, MVL15, 10]
    - [SIBVR, MVL08, 13]
    - [SIBVR, MVL14, 10]
    normalize: true
  group: [out_SIB, in_M]
  scale: 0.5285
- from: SIBV
  to: PVP
  map:
    contacts:
    - [SIBVL, PVPL, 1]
    normalize: true
  group: [out_SIB, in_PVP]
  scale: 0.01762
- from: BAG
  to: AIY
  map:
    contacts:
    - [BAGR, AIYL, 3]
    normalize: true
  group: [out_BAG, in_AIY]
  scale: 0.01762
- from: BAG
  to: SMDV
  map:
    contacts:
    - [BAGR, SMDVL, 1]
    normalize: true
  group: [out_BAG, in_SMD]
  scale: 0.01762
- from: BAG
  to: OLQV
  map:
    contacts:
    - [BAGR, OLQVL, 2]
    normalize: true
  group: [out_BAG, in_OLQ]
  scale: 0.01762
- from: BAG
  to: AQR
  map:
    contacts:
    - [BAGR, AQR, 3]
    normalize: true
  group: [out_BAG, in_AQR]
  scale: 0.01762
- from: AIN
  to: ASI
  map:
    contacts:
    - [AINL, ASIL, 11]
    normalize: true
  group: [out_AIN, in_ASI]
  scale: 0.01762
- from: AIN
  to: SAAV
  map:
    contacts:
    - [AINL, SAAVL, 3]
    normalize: true
  group: [out_AIN, in_SAA]
  scale: 0.01762
- from: AIN
  to: RMF
  map:
    contacts:
    - [AINL, RMFL, 1]
    normalize: true
  group: [out_AIN, in_RMF]
  scale: 0.01762
- from: AIN
  to: RMDV
  map:
    contacts:
    - [AINL, RMDVL, 3]
    normalize: true
  group: [out_AIN, in_RMD_dv]
  scale: 0.01762
- from: RIB
  to: AIZ
  map:
    contacts:
    - [RIBR, AIZR, 2]
    normalize: true
  group: [out_RIB, in_AIZ]
  scale: 0.01762
- from: RIB
  to: URYV
  map:
    contacts:
    - [RIBR, URYVR, 2]
    normalize: true
  group: [out_RIB, in_URY]
  scale: 0.01762
- from: RIB
  to: OLL
  map:
    contacts:
    - [RIBR, OLLR, 1]
    normalize: true
  group: [out_RIB, in_OLL]
  scale: 0.01762
- from: RIB
  to: RIH
  map:
    contacts:
    - [RIBR, RIH, 2]
    normalize: true
  group: [out_RIB, in_RIH]
  scale: 0.01762
- from: RIB
  to: AIN
  map:
    contacts:
    - [RIBR, AINL, 1]
    normalize: true
  group: [out_RIB, in_AIN]
  scale: 0.01762
- from: RIB
  to: SMDD
  map:
    contacts:
    - [RIBR, SMDDL, 2]
    normalize: true
  group: [out_RIB, in_SMD]
  scale: 0.01762
- from: RIB
  to: RMED
  map:
    contacts:
    - [RIBR, RMED, 1]
    normalize: true
  group: [out_RIB, in_RME_dv]
  scale: 0.01762
- from: RIB
  to: RMDV
  map:
    contacts:
    - [RIBR, RMDVR, 1]
    normalize: true
  group: [out_RIB, in_RMD_dv]
  scale: 0.01762
- from: AVE
  to: PVC
  map:
    contacts:
    - [AVEL, PVCL, 1]
    - [AVEL, PVCR, 2]
    normalize: true
  group: [out_AVE, in_PVC]
  scale: 0.01762
- from: AVE
  to: ALM
  map:
    contacts:
    - [AVEL, ALML, 1]
    normalize: true
  group: [out_AVE, in_ALM]
  scale: 0.01762
- from: AVE
  to: PVT
  map:
    contacts:
    - [AVEL, PVT, 1]
    normalize: true
  group: [out_AVE, in_PVT]
  scale: 0.01762
- from: AVE
  to: VD
  map:
    contacts:
    - [AVEL, VD3, 1]
    - [AVEL, VD2, 1]
    normalize: true
  group: [out_AVE, in_D]
  scale: 0.01762
- from: RID
  to: FLP
  map:
    contacts:
    - [RID, FLPL, 1]
    normalize: true
  group: [out_RID, in_FLP]
  scale: 0.01762
- from: RID
  to: AS
  map:
    contacts:
    - [RID, AS11, 1]
    normalize: true
  group: [out_RID, in_AS]
  scale: 0.01762
- from: RID
  to: DD
  map:
    contacts:
    - [RID, DD1, 3]
    - [RID, DD2, 2]
    - [RID, DD3, 2]
    normalize: true
  group: [out_RID, in_D]
  scale: 0.01762
- from: RID
  to: DA
  map:
    contacts:
    - [RID, DA2, 1]
    - [RID, DA6, 2]
    normalize: true
  group: [out_RID, in_A]
  scale: 0.01762
- from: RID
  to: RMED
  map:
    contacts:
    - [RID, RMED, 5]
    normalize: true
  group: [out_RID, in_RME_dv]
  scale: 0.01762
- from: RID
  to: VD
  map:
    contacts:
    - [RID, VD13, 2]
    - [RID, VD5, 1]
    normalize: true
  group: [out_RID, in_D]
  scale: 0.01762
- from: RID
  to: DB
  map:
    contacts:
    - [RID, DB1, 1]
    normalize: true
  group: [out_RID, in_B]
  scale: 0.01762
- from: RID
  to: MD
  map:
    contacts:
    - [RID, MDL13, 1]
    - [RID, MDL14, 1]
    - [RID, MDR10, 1]
    normalize: true
  group: [out_RID, in_M]
  scale: 0.5285
- from: URAV
  to: URYV
  map:
    contacts:
    - [URAVR, URYVR, 1]
    normalize: true
  group: [out_URA, in_URY]
  scale: 0.01762
- from: URAV
  to: RIH
  map:
    contacts:
    - [URAVR, RIH, 1]
    normalize: true
  group: [out_URA, in_RIH]
  scale: 0.01762
- from: URAV
  to: ADA
  map:
    contacts:
    - [URAVR, ADAR, 1]
    normalize: true
  group: [out_URA, in_ADA]
  scale: 0.01762
- from: URAV
  to: RIP
  map:
    contacts:
    - [URAVR, RIPR, 13]
    - [URAVL, RIPL, 15]
    normalize: true
  group: [out_URA, in_RIP]
  scale: 0.01762
- from: URAV
  to: RMDD
  map:
    contacts:
    - [URAVR, RMDDR, 1]
    - [URAVL, RMDDL, 7]
    normalize: true
  group: [out_URA, in_RMD_dv]
  scale: 0.01762
- from: URAV
  to: RMDV
  map:
    contacts:
    - [URAVR, RMDVL, 1]
    - [URAVL, RMDVR, 1]
    normalize: true
  group: [out_URA, in_RMD_dv]
  scale: 0.01762
- from: URAV
  to: RME
  map:
    contacts:
    - [URAVR, RMER, 4]
    - [URAVR, RMEL, 1]
    - [URAVL, RMER, 3]
    - [URAVL, RMEL, 8]
    normalize: true
  group: [out_URA, in_RME]
  scale: 0.01762
- from: URAV
  to: IL1
  map:
    contacts:
    - [URAVR, IL1R, 2]
    - [URAVL, IL1L, 3]
    normalize: true
  group: [out_URA, in_IL1]
  scale: 0.01762
- from: URAV
  to: PVT
  map:
    contacts:
    - [URAVR, PVT, 3]
    normalize: true
  group: [out_URA, in_PVT]
  scale: 0.01762
- from: URAV
  to: RMEV
  map:
    contacts:
    - [URAVR, RMEV, 2]
    - [URAVL, RMEV, 10]
    normalize: true
  group: [out_URA, in_RME_dv]
  scale: 0.01762
- from: URAV
  to: IL2V
  map:
    contacts:
    - [URAVR, IL2VR, 3]
    normalize: true
  group: [out_URA, in_IL2_dv]
  scale: 0.01762
- from: URAV
  to: IL1V
  map:
    contacts:
    - [URAVR, IL1VR, 9]
    - [URAVL, IL1VL, 6]
    normalize: true
  group: [out_URA, in_IL1_dv]
  scale: 0.01762
- from: URAV
  to: MV
  map:
    contacts:
    - [URAVR, MVR03, 7]
    - [URAVR, MVR04, 18]
    - [URAVR, MVR02, 14]
    - [URAVR, MVR06, 1]
    - [URAVL, MVL01, 20]
    - [URAVL, MVL02, 17]
    - [URAVL, MVL03, 5]
    normalize: true
  group: [out_URA, in_M]
  scale: 0.5285
- from: RIV
  to: SMBV
  map:
    contacts:
    - [RIVR, SMBVL, 1]
    normalize: true
  group: [out_RIV, in_SMB]
  scale: 0.01762
- from: RIV
  to: RMDD
  map:
    contacts:
    - [RIVR, RMDDL, 1]
    normalize: true
  group: [out_RIV, in_RMD_dv]
  scale: 0.01762
- from: RIV
  to: RMH
  map:
    contacts:
    - [RIVR, RMHR, 2]
    normalize: true
  group: [out_RIV, in_RMH]
  scale: 0.01762
- from: RIV
  to: MD
  map:
    contacts:
    - [RIVR, MDR07, 1]
    normalize: true
  group: [out_RIV, in_M]
  scale: 0.5285
- from: AQR
  to: RIA
  map:
    contacts:
    - [AQR, RIAL, 8]
    - [AQR, RIAR, 4]
    normalize: true
  group: [out_AQR, in_RIA]
  scale: 0.01762
- from: AQR
  to: RIR
  map:
    contacts:
    - [AQR, RIR, 1]
    normalize: true
  group: [out_AQR, in_RIR]
  scale: 0.01762
- from: AQR
  to: RIG
  map:
    contacts:
    - [AQR, RIGL, 1]
    normalize: true
  group: [out_AQR, in_RIG]
  scale: 0.01762
- from: AQR
  to: AVB
  map:
    contacts:
    - [AQR, AVBL, 7]
    - [AQR, AVBR, 12]
    normalize: true
  group: [out_AQR, in_AVB]
  scale: 0.01762
- from: AQR
  to: URX
  map:
    contacts:
    - [AQR, URXL, 5]
    normalize: true
  group: [out_AQR, in_URX]
  scale: 0.01762
- from: AQR
  to: BAG
  map:
    contacts:
    - [AQR, BAGL, 8]
    - [AQR, BAGR, 5]
    normalize: true
  group: [out_AQR, in_BAG]
  scale: 0.01762
- from: AQR
  to: PVP
  map:
    contacts:
    - [AQR, PVPR, 1]
    - [AQR, PVPL, 3]
    normalize: true
  group: [out_AQR, in_PVP]
  scale: 0.01762
- from: AQR
  to: AVA
  map:
    contacts:
    - [AQR, AVAL, 4]
    - [AQR, AVAR, 6]
    normalize: true
  group: [out_AQR, in_AVA]
  scale: 0.01762
- from: AQR
  to: AVD
  map:
    contacts:
    - [AQR, AVDL, 3]
    - [AQR, AVDR, 2]
    normalize: true
  group: [out_AQR, in_AVD]
  scale: 0.01762
- from: AQR
  to: PVC
  map:
    contacts:
    - [AQR, PVCL, 1]
    - [AQR, PVCR, 4]
    normalize: true
  group: [out_AQR, in_PVC]
  scale: 0.01762
- from: AQR
  to: AVJ
  map:
    contacts:
    - [AQR, AVJL, 3]
    normalize: true
  group: [out_AQR, in_AVJ]
  scale: 0.01762
- from: AQR
  to: DVA
  map:
    contacts:
    - [AQR, DVA, 6]
    normalize: true
  group: [out_AQR, in_DVA]
  scale: 0.01762
- from: IL1D
  to: RIP
  map:
    contacts:
    - [IL1DL, RIPL, 11]
    - [IL1DR, RIPR, 28]
    normalize: true
  group: [out_IL1_dv, in_RIP]
  scale: 0.01762
- from: IL1D
  to: RMDD
  map:
    contacts:
    - [IL1DL, RMDDR, 3]
    - [IL1DR, RMDDL, 11]
    normalize: true
  group: [out_IL1_dv, in_RMD_dv]
  scale: 0.01762
- from: IL1D
  to: RMDV
  map:
    contacts:
    - [IL1DL, RMDVL, 3]
    - [IL1DR, RMDVR, 32]
    normalize: true
  group: [out_IL1_dv, in_RMD_dv]
  scale: 0.01762
- from: IL1D
  to: MD
  map:
    contacts:
    - [IL1DL, MDL03, 5]
    - [IL1DL, MDL06, 9]
    - [IL1DL, MDL01, 11]
    - [IL1DL, MDL02, 4]
    - [IL1DL, MDR07, 2]
    - [IL1DR, MDR03, 12]
    - [IL1DR, MDR02, 6]
    - [IL1DR, MDR01, 14]
    normalize: true
  group: [out_IL1_dv, in_M]
  scale: 0.5285
- from: IL1D
  to: IL2D
  map:
    contacts:
    - [IL1DL, IL2DL, 1]
    - [IL1DR, IL2DR, 5]
    normalize: true
  group: [out_IL1_dv, in_IL2_dv]
  scale: 0.01762
- from: IL1D
  to: URAD
  map:
    contacts:
    - [IL1DL, URADL, 10]
    - [IL1DR, URADR, 8]
    normalize: true
  group: [out_IL1_dv, in_URA]
  scale: 0.01762
- from: IL1D
  to: RME
  map:
    contacts:
    - [IL1DL, RMEL, 1]
    normalize: true
  group: [out_IL1_dv, in_RME]
  scale: 0.01762
- from: RMG
  to: AIB
  map:
    contacts:
    - [RMGL, AIBR, 2]
    normalize: true
  group: [out_RMG, in_AIB]
  scale: 0.01762
- from: RMG
  to: CEPD
  map:
    contacts:
    - [RMGL, CEPDL, 1]
    normalize: true
  group: [out_RMG, in_CEP]
  scale: 0.01762
- from: RMG
  to: ADL
  map:
    contacts:
    - [RMGL, ADLL, 1]
    normalize: true
  group: [out_RMG, in_ADL]
  scale: 0.01762
- from: RMG
  to: SIBV
  map:
    contacts:
    - [RMGL, SIBVL, 4]
    - [RMGL, SIBVR, 4]
    normalize: true
  group: [out_RMG, in_SIB]
  scale: 0.01762
- from: RMG
  to: RID
  map:
    contacts:
    - [RMGL, RID, 2]
    normalize: true
  group: [out_RMG, in_RID]
  scale: 0.01762
- from: RMG
  to: RMH
  map:
    contacts:
    - [RMGL, RMHL, 1]
    - [RMGL, RMHR, 4]
    normalize: true
  group: [out_RMG, in_RMH]
  scale: 0.01762
- from: RMG
  to: SMDD
  map:
    contacts:
    - [RMGL, SMDDR, 2]
    - [RMGL, SMDDL, 1]
    normalize: true
  group: [out_RMG, in_SMD]
  scale: 0.01762
- from: RMG
  to: PVP
  map:
    contacts:
    - [RMGL, PVPL, 1]
    normalize: true
  group: [out_RMG, in_PVP]
  scale: 0.01762
- from: RMG
  to: RIF
  map:
    contacts:
    - [RMGL, RIFL, 1]
    normalize: true
  group: [out_RMG, in_RIF]
  scale: 0.01762
- from: RMG
  to: AVF
  map:
    contacts:
    - [RMGL, AVFR, 1]
    normalize: true
  group: [out_RMG, in_AVF]
  scale: 0.01762
- from: ALM
  to: CEPV
  map:
    contacts:
    - [ALMR, CEPVR, 3]
    - [ALML, CEPVL, 3]
    normalize: true
  group: [out_ALM, in_CEP]
  scale: 0.01762
- from: ALM
  to: URB
  map:
    contacts:
    - [ALMR, URBR, 1]
    normalize: true
  group: [out_ALM, in_URB]
  scale: 0.01762
- from: ALM
  to: CEPD
  map:
    contacts:
    - [ALMR, CEPDR, 1]
    - [ALML, CEPDL, 2]
    normalize: true
  group: [out_ALM, in_CEP]
  scale: 0.01762
- from: ALM
  to: RMDD
  map:
    contacts:
    - [ALMR, RMDDL, 1]
    - [ALML, RMDDR, 1]
    normalize: true
  group: [out_ALM, in_RMD_dv]
  scale: 0.01762
- from: ALM
  to: SIAD
  map:
    contacts:
    - [ALMR, SIADL, 1]
    normalize: true
  group: [out_ALM, in_SIA]
  scale: 0.01762
- from: ALM
  to: PVC
  map:
    contacts:
    - [ALMR, PVCR, 10]
    - [ALML, PVCL, 11]
    - [ALML, PVCR, 4]
    normalize: true
  group: [out_ALM, in_PVC]
  scale: 0.01762
- from: ALM
  to: BDU
  map:
    contacts:
    - [ALMR, BDUR, 14]
    - [ALML, BDUL, 15]
    normalize: true
  group: [out_ALM, in_BDU]
  scale: 0.01762
- from: ALM
  to: SMDD
  map:
    contacts:
    - [ALMR, SMDDL, 1]
    normalize: true
  group: [out_ALM, in_SMD]
  scale: 0.01762
- from: CEPD
  to: RIF
  map:
    contacts:
    - [CEPDR, RIFR, 2]
    normalize: true
  group: [out_CEP, in_RIF]
  scale: 0.01762
- from: CEPD
  to: URX
  map:
    contacts:
    - [CEPDR, URXR, 2]
    normalize: true
  group: [out_CEP, in_URX]
  scale: 0.01762
- from: CEPD
  to: RMD
  map:
    contacts:
    - [CEPDR, RMDR, 1]
    normalize: true
  group: [out_CEP, in_RMD]
  scale: 0.01762
- from: CEPD
  to: BDU
  map:
    contacts:
    - [CEPDR, BDUR, 5]
    normalize: true
  group: [out_CEP, in_BDU]
  scale: 0.01762
- from: CEPD
  to: IL1
  map:
    contacts:
    - [CEPDR, IL1R, 1]
    normalize: true
  group: [out_CEP, in_IL1]
  scale: 0.01762
- from: CEPD
  to: SIBV
  map:
    contacts:
    - [CEPDR, SIBVR, 1]
    normalize: true
  group: [out_CEP, in_SIB]
  scale: 0.01762
- from: RMDD
  to: RIA
  map:
    contacts:
    - [RMDDL, RIAL, 1]
    normalize: true
  group: [out_RMD_dv, in_RIA]
  scale: 0.01762
- from: RMDD
  to: AVE
  map:
    contacts:
    - [RMDDL, AVER, 1]
    normalize: true
  group: [out_RMD_dv, in_AVE]
  scale: 0.01762
- from: RMDD
  to: RMH
  map:
    contacts:
    - [RMDDL, RMHL, 1]
    normalize: true
  group: [out_RMD_dv, in_RMH]
  scale: 0.01762
- from: RMDD
  to: RMDV
  map:
    contacts:
    - [RMDDL, RMDVL, 1]
    - [RMDDL, RMDVR, 22]
    - [RMDDR, RMDVL, 26]
    - [RMDDR, RMDVR, 3]
    normalize: true
  group: [out_RMD_dv, in_RMD_dv]
  scale: 0.01762
- from: RMDD
  to: CEPV
  map:
    contacts:
    - [RMDDL, CEPVL, 2]
    normalize: true
  group: [out_RMD_dv, in_CEP]
  scale: 0.01762
- from: RMDD
  to: MV
  map:
    contacts:
    - [RMDDL, MVL01, 1]
    - [RMDDR, MVL01, 2]
    normalize: true
  group: [out_RMD_dv, in_M]
  scale: 0.5285
- from: RMDD
  to: IL1
  map:
    contacts:
    - [RMDDL, IL1R, 9]
    normalize: true
  group: [out_RMD_dv, in_IL1]
  scale: 0.01762
- from: RMDD
  to: MD
  map:
    contacts:
    - [RMDDL, MDR04, 12]
    - [RMDDL, MDR03, 8]
    - [RMDDL, MDR05, 13]
    - [RMDDL, MDR02, 4]
    - [RMDDL, MDR01, 8]
    - [RMDDL, MDR06, 2]
    - [RMDDR, MDL03, 1]
    - [RMDDR, MDR02, 7]
    - [RMDDR, MDL06, 3]
    - [RMDDR, MDL01, 2]
    - [RMDDR, MDL02, 12]
    - [RMDDR, MDR07, 3]
    - [RMDDR, MDR01, 3]
    - [RMDDR, MDL04, 17]
    - [RMDDR, MDR06, 3]
    normalize: true
  group: [out_RMD_dv, in_M]
  scale: 0.5285
- from: RMDD
  to: RMEV
  map:
    contacts:
    - [RMDDL, RMEV, 2]
    normalize: true
  group: [out_RMD_dv, in_RME_dv]
  scale: 0.01762
- from: RMDD
  to: IL1D
  map:
    contacts:
    - [RMDDL, IL1DR, 2]
    normalize: true
  group: [out_RMD_dv, in_IL1_dv]
  scale: 0.01762
- from: RMD
  to: RIA
  map:
    contacts:
    - [RMDR, RIAL, 14]
    - [RMDR, RIAR, 21]
    - [RMDL, RIAL, 20]
    - [RMDL, RIAR, 22]
    normalize: true
  group: [out_RMD, in_RIA]
  scale: 0.01762
- from: RMD
  to: OLL
  map:
    contacts:
    - [RMDR, OLLR, 2]
    - [RMDL, OLLR, 3]
    normalize: true
  group: [out_RMD, in_OLL]
  scale: 0.01762
- from: RMD
  to: RMG
  map:
    contacts:
    - [RMDR, RMGL, 1]
    normalize: true
  group: [out_RMD, in_RMG]
  scale: 0.01762
- from: RMD
  to: RMDD
  map:
    contacts:
    - [RMDR, RMDDL, 6]
    - [RMDL, RMDDR, 7]
    normalize: true
  group: [out_RMD, in_RMD_dv]
  scale: 0.01762
- from: RMD
  to: SMDD
  map:
    contacts:
    - [RMDR, SMDDR, 1]
    - [RMDL, SMDDR, 1]
    normalize: true
  group: [out_RMD, in_SMD]
  scale: 0.01762
- from: RMD
  to: SIAV
  map:
    contacts:
    - [RMDR, SIAVL, 1]
    normalize: true
  group: [out_RMD, in_SIA]
  scale: 0.01762
- from: RMD
  to: RMDV
  map:
    contacts:
    - [RMDR, RMDVL, 9]
    - [RMDL, RMDVL, 2]
    - [RMDL, RMDVR, 3]
    normalize: true
  group: [out_RMD, in_RMD_dv]
  scale: 0.01762
- from: RMD
  to: RIS
  map:
    contacts:
    - [RMDR, RIS, 1]
    - [RMDL, RIS, 1]
    normalize: true
  group: [out_RMD, in_RIS]
  scale: 0.01762
- from: RMD
  to: RIM
  map:
    contacts:
    - [RMDR, RIMR, 1]
    - [RMDL, RIML, 3]
    normalize: true
  group: [out_RMD, in_RIM]
  scale: 0.01762
- from: RMD
  to: IL1
  map:
    contacts:
    - [RMDR, IL1L, 2]
    - [RMDL, IL1L, 1]
    - [RMDL, IL1R, 1]
    normalize: true
  group: [out_RMD, in_IL1]
  scale: 0.01762
- from: RMD
  to: RMD
  map:
    contacts:
    - [RMDR, RMDL, 11]
    - [RMDL, RMDR, 8]
    normalize: true
  group: [out_RMD, in_RMD]
  scale: 0.01762
- from: RMD
  to: MD
  map:
    contacts:
    - [RMDR, MDL05, 2]
    - [RMDL, MDL03, 1]
    - [RMDL, MDL05, 2]
    - [RMDL, MDR04, 6]
    - [RMDL, MDR03, 4]
    normalize: true
  group: [out_RMD, in_M]
  scale: 0.5285
- from: RMD
  to: MV
  map:
    contacts:
    - [RMDR, MVL05, 2]
    - [RMDR, MVL04, 2]
    - [RMDL, MVL01, 4]
    - [RMDL, MVR08, 1]
    - [RMDL, MVR04, 8]
    normalize: true
  group: [out_RMD, in_M]
  scale: 0.5285
- from: RMD
  to: AVK
  map:
    contacts:
    - [RMDR, AVKR, 1]
    - [RMDL, AVKR, 1]
    normalize: true
  group: [out_RMD, in_AVK]
  scale: 0.01762
- from: SIAD
  to: SMBD
  map:
    contacts:
    - [SIADL, SMBDL, 18]
    - [SIADR, SMBDR, 17]
    normalize: true
  group: [out_SIA, in_SMB]
  scale: 0.01762
- from: SIAD
  to: ALN
  map:
    contacts:
    - [SIADL, ALNR, 4]
    normalize: true
  group: [out_SIA, in_ALN]
  scale: 0.01762
- from: SIAD
  to: SDQ
  map:
    contacts:
    - [SIADL, SDQR, 4]
    - [SIADR, SDQL, 4]
    normalize: true
  group: [out_SIA, in_SDQ]
  scale: 0.01762
- from: SIAD
  to: SMDD
  map:
    contacts:
    - [SIADL, SMDDL, 17]
    - [SIADR, SMDDR, 17]
    normalize: true
  group: [out_SIA, in_SMD]
  scale: 0.01762
- from: SIAD
  to: RMD
  map:
    contacts:
    - [SIADL, RMDL, 4]
    normalize: true
  group: [out_SIA, in_RMD]
  scale: 0.01762
- from: SIAD
  to: MD
  map:
    contacts:
    - [SIADL, MDR05, 8]
    - [SIADL, MDR07, 8]
    - [SIADL, MDR06, 3]
    - [SIADL, MDR10, 8]
    - [SIADL, MDR08, 12]
    - [SIADL, MDR09, 8]
    - [SIADL, MDR11, 8]
    - [SIADL, MDR12, 8]
    - [SIADL, MDR13, 8]
    - [SIADL, MDR14, 8]
    - [SIADL, MDR15, 8]
    - [SIADL, MDR16, 3]
    - [SIADR, MDL05, 8]
    - [SIADR, MDL06, 3]
    - [SIADR, MDL13, 8]
    - [SIADR, MDL14, 8]
    - [SIADR, MDL07, 8]
    - [SIADR, MDL08, 12]
    - [SIADR, MDL09, 8]
    - [SIADR, MDL10, 8]
    - [SIADR, MDL11, 8]
    - [SIADR, MDL12, 8]
    - [SIADR, MDL15, 8]
    - [SIADR, MDL16, 3]
    normalize: true
  group: [out_SIA, in_M]
  scale: 0.5285
- from: SIAD
  to: SIBD
  map:
    contacts:
    - [SIADL, SIBDL, 4]
    - [SIADR, SIBDR, 4]
    normalize: true
  group: [out_SIA, in_SIB]
  scale: 0.01762
- from: SIAD
  to: AVF
  map:
    contacts:
    - [SIADL, AVFR, 1]
    normalize: true
  group: [out_SIA, in_AVF]
  scale: 0.01762
- from: SIAV
  to: SIBV
  map:
    contacts:
    - [SIAVR, SIBVL, 2]
    - [SIAVL, SIBVR, 2]
    normalize: true
  group: [out_SIA, in_SIB]
  scale: 0.01762
- from: SIAV
  to: PLN
  map:
    contacts:
    - [SIAVR, PLNR, 10]
    - [SIAVL, PLNL, 10]
    normalize: true
  group: [out_SIA, in_PLN]
  scale: 0.01762
- from: SIAV
  to: MV
  map:
    contacts:
    - [SIAVR, MVR07, 4]
    - [SIAVR, MVR10, 4]
    - [SIAVR, MVR05, 4]
    - [SIAVR, MVR08, 5]
    - [SIAVR, MVR11, 4]
    - [SIAVR, MVR13, 4]
    - [SIAVR, MVR14, 4]
    - [SIAVR, MVR09, 4]
    - [SIAVR, MVR16, 1]
    - [SIAVR, MVR06, 1]
    - [SIAVR, MVR12, 4]
    - [SIAVR, MVR15, 4]
    - [SIAVL, MVL05, 4]
    - [SIAVL, MVL07, 4]
    - [SIAVL, MVL10, 4]
    - [SIAVL, MVL11, 4]
    - [SIAVL, MVL13, 4]
    - [SIAVL, MVL12, 4]
    - [SIAVL, MVL16, 1]
    - [SIAVL, MVL09, 4]
    - [SIAVL, MVL06, 1]
    - [SIAVL, MVL15, 4]
    - [SIAVL, MVL08, 5]
    - [SIAVL, MVL14, 4]
    normalize: true
  group: [out_SIA, in_M]
  scale: 0.5285
- from: SIAV
  to: RMD
  map:
    contacts:
    - [SIAVR, RMDL, 1]
    normalize: true
  group: [out_SIA, in_RMD]
  scale: 0.01762
- from: ALN
  to: SAAV
  map:
    contacts:
    - [ALNL, SAAVL, 8]
    - [ALNR, SAAVR, 6]
    normalize: true
  group: [out_ALN, in_SAA]
  scale: 0.01762
- from: ALN
  to: RIA
  map:
    contacts:
    - [ALNL, RIAL, 1]
    normalize: true
  group: [out_ALN, in_RIA]
  scale: 0.01762
- from: ALN
  to: SMDV
  map:
    contacts:
    - [ALNL, SMDVL, 1]
    - [ALNR, SMDVL, 2]
    normalize: true
  group: [out_ALN, in_SMD]
  scale: 0.01762
- from: ALN
  to: SMBD
  map:
    contacts:
    - [ALNL, SMBDR, 7]
    - [ALNR, SMBDL, 4]
    normalize: true
  group: [out_ALN, in_SMB]
  scale: 0.01762
- from: ALN
  to: RMG
  map:
    contacts:
    - [ALNL, RMGL, 1]
    normalize: true
  group: [out_ALN, in_RMG]
  scale: 0.01762
- from: ALN
  to: RMDD
  map:
    contacts:
    - [ALNL, RMDDR, 1]
    normalize: true
  group: [out_ALN, in_RMD_dv]
  scale: 0.01762
- from: ALN
  to: RMH
  map:
    contacts:
    - [ALNL, RMHL, 1]
    normalize: true
  group: [out_ALN, in_RMH]
  scale: 0.01762
- from: ALN
  to: SIAD
  map:
    contacts:
    - [ALNL, SIADR, 1]
    normalize: true
  group: [out_ALN, in_SIA]
  scale: 0.01762
- from: RMDD
  to: RMDD
  map:
    contacts:
    - [RMDDR, RMDDL, 1]
    normalize: true
  group: [out_RMD_dv, in_RMD_dv]
  scale: 0.01762
- from: RMH
  to: SAAV
  map:
    contacts:
    - [RMHL, SAAVL, 1]
    normalize: true
  group: [out_RMH, in_SAA]
  scale: 0.01762
- from: RMH
  to: URX
  map:
    contacts:
    - [RMHL, URXR, 1]
    normalize: true
  group: [out_RMH, in_URX]
  scale: 0.01762
- from: RMH
  to: AVA
  map:
    contacts:
    - [RMHL, AVAR, 1]
    normalize: true
  group: [out_RMH, in_AVA]
  scale: 0.01762
- from: RMH
  to: RIC
  map:
    contacts:
    - [RMHL, RICL, 1]
    - [RMHL, RICR, 1]
    normalize: true
  group: [out_RMH, in_RIC]
  scale: 0.01762
- from: RMH
  to: RID
  map:
    contacts:
    - [RMHL, RID, 1]
    normalize: true
  group: [out_RMH, in_RID]
  scale: 0.01762
- from: RMH
  to: RMDD
  map:
    contacts:
    - [RMHL, RMDDL, 2]
    normalize: true
  group: [out_RMH, in_RMD_dv]
  scale: 0.01762
- from: RMH
  to: RMD
  map:
    contacts:
    - [RMHL, RMDR, 1]
    - [RMHR, RMDR, 1]
    - [RMHR, RMDL, 4]
    normalize: true
  group: [out_RMH, in_RMD]
  scale: 0.01762
- from: RMH
  to: IL1
  map:
    contacts:
    - [RMHL, IL1R, 2]
    normalize: true
  group: [out_RMH, in_IL1]
  scale: 0.01762
- from: RMH
  to: MD
  map:
    contacts:
    - [RMHL, MDR04, 2]
    - [RMHL, MDR03, 7]
    - [RMHL, MDR05, 2]
    - [RMHR, MDL03, 1]
    - [RMHR, MDL05, 8]
    - [RMHR, MDL04, 7]
    normalize: true
  group: [out_RMH, in_M]
  scale: 0.5285
- from: SIAD
  to: CEPD
  map:
    contacts:
    - [SIADR, CEPDL, 1]
    normalize: true
  group: [out_SIA, in_CEP]
  scale: 0.01762
- from: SIAD
  to: AVA
  map:
    contacts:
    - [SIADR, AVAL, 1]
    normalize: true
  group: [out_SIA, in_AVA]
  scale: 0.01762
- from: SIAD
  to: ALM
  map:
    contacts:
    - [SIADR, ALML, 1]
    normalize: true
  group: [out_SIA, in_ALM]
  scale: 0.01762
- from: SIAD
  to: IL1V
  map:
    contacts:
    - [SIADR, IL1VR, 1]
    normalize: true
  group: [out_SIA, in_IL1_dv]
  scale: 0.01762
- from: ALN
  to: AVA
  map:
    contacts:
    - [ALNR, AVAL, 6]
    normalize: true
  group: [out_ALN, in_AVA]
  scale: 0.01762
- from: ALN
  to: RIM
  map:
    contacts:
    - [ALNR, RIML, 5]
    normalize: true
  group: [out_ALN, in_RIM]
  scale: 0.01762
- from: ALN
  to: ADE
  map:
    contacts:
    - [ALNR, ADER, 1]
    normalize: true
  group: [out_ALN, in_ADE]
  scale: 0.01762
- from: ALN
  to: SMDD
  map:
    contacts:
    - [ALNR, SMDDR, 1]
    normalize: true
  group: [out_ALN, in_SMD]
  scale: 0.01762
- from: ADE
  to: CEPV
  map:
    contacts:
    - [ADER, CEPVR, 1]
    - [ADEL, CEPVL, 1]
    normalize: true
  group: [out_ADE, in_CEP]
  scale: 0.01762
- from: ADE
  to: ASI
  map:
    contacts:
    - [ADER, ASIR, 1]
    normalize: true
  group: [out_ADE, in_ASI]
  scale: 0.01762
- from: ADE
  to: RIG
  map:
    contacts:
    - [ADER, RIGR, 11]
    - [ADER, RIGL, 12]
    - [ADEL, RIGR, 15]
    - [ADEL, RIGL, 18]
    normalize: true
  group: [out_ADE, in_RIG]
  scale: 0.01762
- from: ADE
  to: RIA
  map:
    contacts:
    - [ADER, RIAR, 1]
    - [ADEL, RIAL, 2]
    normalize: true
  group: [out_ADE, in_RIA]
  scale: 0.01762
- from: ADE
  to: IL2
  map:
    contacts:
    - [ADER, IL2R, 1]
    - [ADEL, IL2L, 5]
    normalize: true
  group: [out_ADE, in_IL2]
  scale: 0.01762
- from: ADE
  to: OLL
  map:
    contacts:
    - [ADER, OLLR, 3]
    - [ADEL, OLLL, 6]
    normalize: true
  group: [out_ADE, in_OLL]
  scale: 0.01762
- from: ADE
  to: URX
  map:
    contacts:
    - [ADER, URXR, 2]
    normalize: true
  group: [out_ADE, in_URX]
  scale: 0.01762
- from: ADE
  to: ADA
  map:
    contacts:
    - [ADER, ADAR, 1]
    - [ADEL, ADAL, 1]
    normalize: true
  group: [out_ADE, in_ADA]
  scale: 0.01762
- from: ADE
  to: AVA
  map:
    contacts:
    - [ADER, AVAL, 9]
    - [ADER, AVAR, 4]
    - [ADEL, AVAL, 7]
    - [ADEL, AVAR, 9]
    normalize: true
  group: [out_ADE, in_AVA]
  scale: 0.01762
- from: ADE
  to: AVD
  map:
    contacts:
    - [ADER, AVDR, 5]
    - [ADEL, AVDL, 2]
    normalize: true
  group: [out_ADE, in_AVD]
  scale: 0.01762
- from: ADE
  to: RMG
  map:
    contacts:
    - [ADER, RMGR, 5]
    - [ADEL, RMGL, 7]
    normalize: true
  group: [out_ADE, in_RMG]
  scale: 0.01762
- from: ADE
  to: AVE
  map:
    contacts:
    - [ADER, AVER, 4]
    - [ADEL, AVEL, 3]
    normalize: true
  group: [out_ADE, in_AVE]
  scale: 0.01762
- from: ADE
  to: AVJ
  map:
    contacts:
    - [ADER, AVJR, 1]
    normalize: true
  group: [out_ADE, in_AVJ]
  scale: 0.01762
- from: ADE
  to: URB
  map:
    contacts:
    - [ADER, URBR, 1]
    - [ADEL, URBL, 2]
    normalize: true
  group: [out_ADE, in_URB]
  scale: 0.01762
- from: ADE
  to: CEPD
  map:
    contacts:
    - [ADER, CEPDR, 5]
    - [ADEL, CEPDL, 1]
    normalize: true
  group: [out_ADE, in_CEP]
  scale: 0.01762
- from: ADE
  to: RMD
  map:
    contacts:
    - [ADER, RMDR, 6]
    - [ADER, RMDL, 1]
    - [ADEL, RMDL, 11]
    normalize: true
  group: [out_ADE, in_RMD]
  scale: 0.01762
- from: ADE
  to: ALN
  map:
    contacts:
    - [ADER, ALNR, 1]
    normalize: true
  group: [out_ADE, in_ALN]
  scale: 0.01762
- from: ADE
  to: FLP
  map:
    contacts:
    - [ADER, FLPL, 1]
    - [ADER, FLPR, 4]
    - [ADEL, FLPL, 4]
    normalize: true
  group: [out_ADE, in_FLP]
  scale: 0.01762
- from: ADE
  to: ADE
  map:
    contacts:
    - [ADER, ADEL, 3]
    - [ADEL, ADER, 5]
    - [ADEL, ADEL, 2]
    normalize: true
  group: [out_ADE, in_ADE]
  scale: 0.01762
- from: ADE
  to: IL1
  map:
    contacts:
    - [ADER, IL1R, 1]
    - [ADEL, IL1L, 3]
    normalize: true
  group: [out_ADE, in_IL1]
  scale: 0.01762
- from: ADE
  to: SMDV
  map:
    contacts:
    - [ADER, SMDVR, 1]
    normalize: true
  group: [out_ADE, in_SMD]
  scale: 0.01762
- from: ADE
  to: MD
  map:
    contacts:
    - [ADER, MDR04, 1]
    - [ADEL, MDL03, 1]
    - [ADEL, MDL05, 1]
    normalize: true
  group: [out_ADE, in_M]
  scale: 0.5285
- from: SAAV
  to: RIP
  map:
    contacts:
    - [SAAVR, RIPL, 12]
    normalize: true
  group: [out_SAA, in_RIP]
  scale: 0.01762
- from: SAAV
  to: ASI
  map:
    contacts:
    - [SAAVR, ASIR, 1]
    normalize: true
  group: [out_SAA, in_ASI]
  scale: 0.01762
- from: SAAV
  to: AVB
  map:
    contacts:
    - [SAAVR, AVBL, 1]
    normalize: true
  group: [out_SAA, in_AVB]
  scale: 0.01762
- from: SAAV
  to: RIA
  map:
    contacts:
    - [SAAVR, RIAR, 1]
    normalize: true
  group: [out_SAA, in_RIA]
  scale: 0.01762
- from: SAAV
  to: IL1D
  map:
    contacts:
    - [SAAVR, IL1DL, 12]
    normalize: true
  group: [out_SAA, in_IL1_dv]
  scale: 0.01762
- from: SAAV
  to: ALN
  map:
    contacts:
    - [SAAVR, ALNR, 1]
    normalize: true
  group: [out_SAA, in_ALN]
  scale: 0.01762
- from: SAAV
  to: SAAV
  map:
    contacts:
    - [SAAVR, SAAVR, 1]
    normalize: true
  group: [out_SAA, in_SAA]
  scale: 0.01762
- from: SAAV
  to: RMEV
  map:
    contacts:
    - [SAAVR, RMEV, 1]
    normalize: true
  group: [out_SAA, in_RME_dv]
  scale: 0.01762
- from: SMDD
  to: ASG
  map:
    contacts:
    - [SMDDR, ASGL, 1]
    normalize: true
  group: [out_SMD, in_ASG]
  scale: 0.01762
- from: SMDD
  to: RIB
  map:
    contacts:
    - [SMDDR, RIBL, 1]
    normalize: true
  group: [out_SMD, in_RIB]
  scale: 0.01762
- from: SMDD
  to: RIA
  map:
    contacts:
    - [SMDDR, RIAL, 5]
    - [SMDDR, RIAR, 3]
    - [SMDDL, RIAL, 9]
    - [SMDDL, RIAR, 14]
    normalize: true
  group: [out_SMD, in_RIA]
  scale: 0.01762
- from: SMDD
  to: ASJ
  map:
    contacts:
    - [SMDDR, ASJL, 1]
    normalize: true
  group: [out_SMD, in_ASJ]
  scale: 0.01762
- from: SMDD
  to: AIZ
  map:
    contacts:
    - [SMDDR, AIZR, 2]
    normalize: true
  group: [out_SMD, in_AIZ]
  scale: 0.01762
- from: SMDD
  to: RIV
  map:
    contacts:
    - [SMDDR, RIVL, 1]
    - [SMDDL, RIVR, 1]
    normalize: true
  group: [out_SMD, in_RIV]
  scale: 0.01762
- from: SMDD
  to: SMDV
  map:
    contacts:
    - [SMDDR, SMDVL, 5]
    - [SMDDL, SMDVL, 2]
    - [SMDDL, SMDVR, 17]
    normalize: true
  group: [out_SMD, in_SMD]
  scale: 0.01762
- from: SMDD
  to: SMBD
  map:
    contacts:
    - [SMDDR, SMBDR, 3]
    - [SMDDL, SMBDL, 3]
    normalize: true
  group: [out_SMD, in_SMB]
  scale: 0.01762
- from: SMDD
  to: AVE
  map:
    contacts:
    - [SMDDR, AVER, 1]
    - [SMDDL, AVER, 1]
    - [SMDDL, AVEL, 1]
    normalize: true
  group: [out_SMD, in_AVE]
  scale: 0.01762
- from: SMDD
  to: RMD
  map:
    contacts:
    - [SMDDR, RMDR, 1]
    - [SMDDL, RMDR, 1]
    - [SMDDL, RMDL, 3]
    normalize: true
  group: [out_SMD, in_RMD]
  scale: 0.01762
- from: SMDD
  to: ALN
  map:
    contacts:
    - [SMDDR, ALNL, 1]
    - [SMDDR, ALNR, 2]
    normalize: true
  group: [out_SMD, in_ALN]
  scale: 0.01762
- from: SMDD
  to: SIAD
  map:
    contacts:
    - [SMDDR, SIADR, 14]
    - [SMDDL, SIADL, 14]
    normalize: true
  group: [out_SMD, in_SIA]
  scale: 0.01762
- from: SMDD
  to: RIS
  map:
    contacts:
    - [SMDDR, RIS, 3]
    - [SMDDL, RIS, 2]
    normalize: true
  group: [out_SMD, in_RIS]
  scale: 0.01762
- from: SMDD
  to: SMDD
  map:
    contacts:
    - [SMDDR, SMDDL, 4]
    - [SMDDL, SMDDR, 1]
    normalize: true
  group: [out_SMD, in_SMD]
  scale: 0.01762
- from: SMDD
  to: RIM
  map:
    contacts:
    - [SMDDR, RIMR, 3]
    - [SMDDL, RIML, 2]
    - [SMDDL, RIMR, 1]
    normalize: true
  group: [out_SMD, in_RIM]
  scale: 0.01762
- from: SMDD
  to: SIBD
  map:
    contacts:
    - [SMDDR, SIBDR, 14]
    - [SMDDL, SIBDL, 14]
    normalize: true
  group: [out_SMD, in_SIB]
  scale: 0.01762
- from: SMDD
  to: MD
  map:
    contacts:
    - [SMDDR, MDL05, 11]
    - [SMDDR, MDL06, 4]
    - [SMDDR, MDL02, 3]
    - [SMDDR, MDL13, 6]
    - [SMDDR, MDL14, 6]
    - [SMDDR, MDL07, 6]
    - [SMDDR, MDL08, 8]
    - [SMDDR, MDL09, 6]
    - [SMDDR, MDL10, 6]
    - [SMDDR, MDL11, 6]
    - [SMDDR, MDL12, 6]
    - [SMDDR, MDL15, 6]
    - [SMDDR, MDL16, 2]
    - [SMDDL, MDR04, 1]
    - [SMDDL, MDR05, 6]
    - [SMDDL, MDL06, 2]
    - [SMDDL, MDL01, 4]
    - [SMDDL, MDL02, 3]
    - [SMDDL, MDR07, 6]
    - [SMDDL, MDR01, 3]
    - [SMDDL, MDR06, 2]
    - [SMDDL, MDR10, 6]
    - [SMDDL, MDL07, 1]
    - [SMDDL, MDR08, 8]
    - [SMDDL, MDR09, 6]
    - [SMDDL, MDR11, 6]
    - [SMDDL, MDR12, 6]
    - [SMDDL, MDR13, 6]
    - [SMDDL, MDR14, 6]
    - [SMDDL, MDR15, 6]
    - [SMDDL, MDR16, 2]
    normalize: true
  group: [out_SMD, in_M]
  scale: 0.5285
- from: SMDD
  to: MV
  map:
    contacts:
    - [SMDDR, MVL02, 3]
    - [SMDDR, MVR02, 6]
    - [SMDDR, MVR06, 2]
    - [SMDDL, MVL02, 7]
    - [SMDDL, MVL03, 7]
    normalize: true
  group: [out_SMD, in_M]
  scale: 0.5285
- from: PLN
  to: SMBV
  map:
    contacts:
    - [PLNL, SMBVL, 10]
    - [PLNR, SMBVR, 10]
    normalize: true
  group: [out_PLN, in_SMB]
  scale: 0.01762
- from: PLN
  to: SAAD
  map:
    contacts:
    - [PLNL, SAADL, 5]
    - [PLNR, SAADR, 8]
    normalize: true
  group: [out_PLN, in_SAA]
  scale: 0.01762
- from: PLN
  to: SIAV
  map:
    contacts:
    - [PLNL, SIAVL, 10]
    - [PLNR, SIAVR, 10]
    normalize: true
  group: [out_PLN, in_SIA]
  scale: 0.01762
- from: SAAD
  to: AIB
  map:
    contacts:
    - [SAADL, AIBL, 1]
    - [SAADR, AIBL, 1]
    - [SAADR, AIBR, 1]
    normalize: true
  group: [out_SAA, in_AIB]
  scale: 0.01762
- from: SAAD
  to: RIG
  map:
    contacts:
    - [SAADL, RIGL, 1]
    normalize: true
  group: [out_SAA, in_RIG]
  scale: 0.01762
- from: SAAD
  to: OLL
  map:
    contacts:
    - [SAADL, OLLR, 4]
    - [SAADR, OLLL, 3]
    normalize: true
  group: [out_SAA, in_OLL]
  scale: 0.01762
- from: SAAD
  to: AVA
  map:
    contacts:
    - [SAADL, AVAL, 17]
    - [SAADR, AVAL, 1]
    - [SAADR, AVAR, 26]
    normalize: true
  group: [out_SAA, in_AVA]
  scale: 0.01762
- from: SAAD
  to: RIM
  map:
    contacts:
    - [SAADL, RIML, 11]
    - [SAADL, RIMR, 16]
    - [SAADR, RIML, 14]
    - [SAADR, RIMR, 23]
    normalize: true
  group: [out_SAA, in_RIM]
  scale: 0.01762
- from: SAAD
  to: RIV
  map:
    contacts:
    - [SAADL, RIVR, 1]
    normalize: true
  group: [out_SAA, in_RIV]
  scale: 0.01762
- from: SAAD
  to: SABD
  map:
    contacts:
    - [SAADL, SABD, 2]
    - [SAADR, SABD, 2]
    normalize: true
  group: [out_SAA, in_SAB]
  scale: 0.01762
- from: SAAD
  to: MD
  map:
    contacts:
    - [SAADL, MDR04, 3]
    - [SAADL, MDR03, 7]
    - [SAADL, MDR06, 2]
    - [SAADR, MDL03, 7]
    - [SAADR, MDL06, 2]
    - [SAADR, MDL04, 3]
    normalize: true
  group: [out_SAA, in_M]
  scale: 0.5285
- from: SAAD
  to: RMDV
  map:
    contacts:
    - [SAADL, RMDVR, 1]
    normalize: true
  group: [out_SAA, in_RMD_dv]
  scale: 0.01762
- from: SAAD
  to: SIBV
  map:
    contacts:
    - [SAADL, SIBVR, 1]
    normalize: true
  group: [out_SAA, in_SIB]
  scale: 0.01762
- from: SAAD
  to: RMF
  map:
    contacts:
    - [SAADL, RMFR, 1]
    - [SAADR, RMFL, 5]
    - [SAADR, RMFR, 1]
    normalize: true
  group: [out_SAA, in_RMF]
  scale: 0.01762
- from: SIAV
  to: SMBV
  map:
    contacts:
    - [SIAVL, SMBVL, 2]
    normalize: true
  group: [out_SIA, in_SMB]
  scale: 0.01762
- from: SIAV
  to: IL2
  map:
    contacts:
    - [SIAVL, IL2L, 1]
    normalize: true
  group: [out_SIA, in_IL2]
  scale: 0.01762
- from: SIAV
  to: ADE
  map:
    contacts:
    - [SIAVL, ADEL, 1]
    normalize: true
  group: [out_SIA, in_ADE]
  scale: 0.01762
- from: SIAV
  to: SMDV
  map:
    contacts:
    - [SIAVL, SMDVR, 10]
    normalize: true
  group: [out_SIA, in_SMD]
  scale: 0.01762
- from: PLN
  to: SAAV
  map:
    contacts:
    - [PLNR, SAAVL, 1]
    normalize: true
  group: [out_PLN, in_SAA]
  scale: 0.01762
- from: PLN
  to: SMDV
  map:
    contacts:
    - [PLNR, SMDVL, 2]
    normalize: true
  group: [out_PLN, in_SMD]
  scale: 0.01762
- from: PLN
  to: RMDV
  map:
    contacts:
    - [PLNR, RMDVL, 1]
    normalize: true
  group: [out_PLN, in_RMD_dv]
  scale: 0.01762
- from: SAAD
  to: SMDV
  map:
    contacts:
    - [SAADR, SMDVL, 5]
    normalize: true
  group: [out_SAA, in_SMD]
  scale: 0.01762
- from: SAAD
  to: SMBD
  map:
    contacts:
    - [SAADR, SMBDR, 2]
    normalize: true
  group: [out_SAA, in_SMB]
  scale: 0.01762
- from: SAAD
  to: SMBV
  map:
    contacts:
    - [SAADR, SMBVR, 1]
    normalize: true
  group: [out_SAA, in_SMB]
  scale: 0.01762
- from: SAAD
  to: RMG
  map:
    contacts:
    - [SAADR, RMGL, 1]
    normalize: true
  group: [out_SAA, in_RMG]
  scale: 0.01762
- from: SAAD
  to: PLN
  map:
    contacts:
    - [SAADR, PLNR, 1]
    normalize: true
  group: [out_SAA, in_PLN]
  scale: 0.01762
- from: RMDV
  to: CEPD
  map:
    contacts:
    - [RMDVL, CEPDL, 2]
    - [RMDVR, CEPDR, 2]
    normalize: true
  group: [out_RMD_dv, in_CEP]
  scale: 0.01762
- from: RMDV
  to: URYV
  map:
    contacts:
    - [RMDVL, URYVR, 1]
    normalize: true
  group: [out_RMD_dv, in_URY]
  scale: 0.01762
- from: RMDV
  to: OLQV
  map:
    contacts:
    - [RMDVL, OLQVR, 3]
    - [RMDVR, OLQVL, 2]
    normalize: true
  group: [out_RMD_dv, in_OLQ]
  scale: 0.01762
- from: RMDV
  to: AVE
  map:
    contacts:
    - [RMDVL, AVER, 2]
    normalize: true
  group: [out_RMD_dv, in_AVE]
  scale: 0.01762
- from: RMDV
  to: RMD
  map:
    contacts:
    - [RMDVL, RMDR, 2]
    normalize: true
  group: [out_RMD_dv, in_RMD]
  scale: 0.01762
- from: RMDV
  to: SIAV
  map:
    contacts:
    - [RMDVL, SIAVR, 2]
    - [RMDVR, SIAVL, 2]
    normalize: true
  group: [out_RMD_dv, in_SIA]
  scale: 0.01762
- from: RMDV
  to: RMDD
  map:
    contacts:
    - [RMDVL, RMDDR, 41]
    - [RMDVR, RMDDL, 43]
    normalize: true
  group: [out_RMD_dv, in_RMD_dv]
  scale: 0.01762
- from: RMDV
  to: MV
  map:
    contacts:
    - [RMDVL, MVR07, 3]
    - [RMDVL, MVR03, 11]
    - [RMDVL, MVR04, 31]
    - [RMDVL, MVR02, 20]
    - [RMDVL, MVR06, 18]
    - [RMDVR, MVR07, 2]
    - [RMDVR, MVL01, 21]
    - [RMDVR, MVL05, 8]
    - [RMDVR, MVL07, 2]
    - [RMDVR, MVR03, 2]
    - [RMDVR, MVL02, 15]
    - [RMDVR, MVL04, 19]
    - [RMDVR, MVR06, 2]
    - [RMDVR, MVL03, 8]
    - [RMDVR, MVL06, 5]
    normalize: true
  group: [out_RMD_dv, in_M]
  scale: 0.5285
- from: RMDV
  to: SIBD
  map:
    contacts:
    - [RMDVL, SIBDR, 1]
    normalize: true
  group: [out_RMD_dv, in_SIB]
  scale: 0.01762
- from: RMDV
  to: IL1
  map:
    contacts:
    - [RMDVL, IL1R, 2]
    - [RMDVR, IL1L, 1]
    normalize: true
  group: [out_RMD_dv, in_IL1]
  scale: 0.01762
- from: RMDV
  to: IL2V
  map:
    contacts:
    - [RMDVL, IL2VR, 1]
    normalize: true
  group: [out_RMD_dv, in_IL2_dv]
  scale: 0.01762
- from: RMDV
  to: RMDV
  map:
    contacts:
    - [RMDVL, RMDVR, 1]
    - [RMDVR, RMDVR, 2]
    normalize: true
  group: [out_RMD_dv, in_RMD_dv]
  scale: 0.01762
- from: SDQ
  to: RMF
  map:
    contacts:
    - [SDQL, RMFL, 3]
    normalize: true
  group: [out_SDQ, in_RMF]
  scale: 0.01762
- from: SDQ
  to: AIB
  map:
    contacts:
    - [SDQL, AIBR, 2]
    - [SDQR, AIBL, 8]
    normalize: true
  group: [out_SDQ, in_AIB]
  scale: 0.01762
- from: SDQ
  to: AVB
  map:
    contacts:
    - [SDQL, AVBL, 1]
    - [SDQL, AVBR, 2]
    - [SDQR, AVBL, 23]
    - [SDQR, AVBR, 19]
    normalize: true
  group: [out_SDQ, in_AVB]
  scale: 0.01762
- from: SDQ
  to: SMBD
  map:
    contacts:
    - [SDQL, SMBDR, 11]
    normalize: true
  group: [out_SDQ, in_SMB]
  scale: 0.01762
- from: SDQ
  to: AVA
  map:
    contacts:
    - [SDQL, AVAL, 6]
    - [SDQL, AVAR, 8]
    - [SDQR, AVAL, 8]
    normalize: true
  group: [out_SDQ, in_AVA]
  scale: 0.01762
- from: SDQ
  to: AVD
  map:
    contacts:
    - [SDQL, AVDL, 3]
    normalize: true
  group: [out_SDQ, in_AVD]
  scale: 0.01762
- from: SDQ
  to: PVC
  map:
    contacts:
    - [SDQL, PVCL, 1]
    normalize: true
  group: [out_SDQ, in_PVC]
  scale: 0.01762
- from: SDQ
  to: RIC
  map:
    contacts:
    - [SDQL, RICR, 3]
    - [SDQR, RICL, 1]
    - [SDQR, RICR, 3]
    normalize: true
  group: [out_SDQ, in_RIC]
  scale: 0.01762
- from: SDQ
  to: RIP
  map:
    contacts:
    - [SDQL, RIPR, 1]
    normalize: true
  group: [out_SDQ, in_RIP]
  scale: 0.01762
- from: SDQ
  to: SIBV
  map:
    contacts:
    - [SDQL, SIBVL, 1]
    normalize: true
  group: [out_SDQ, in_SIB]
  scale: 0.01762
- from: SDQ
  to: AVE
  map:
    contacts:
    - [SDQL, AVEL, 1]
    normalize: true
  group: [out_SDQ, in_AVE]
  scale: 0.01762
- from: SDQ
  to: SIAD
  map:
    contacts:
    - [SDQL, SIADR, 2]
    - [SDQR, SIADL, 2]
    normalize: true
  group: [out_SDQ, in_SIA]
  scale: 0.01762
- from: SDQ
  to: SAAD
  map:
    contacts:
    - [SDQL, SAADR, 2]
    normalize: true
  group: [out_SDQ, in_SAA]
  scale: 0.01762
- from: SDQ
  to: ALM
  map:
    contacts:
    - [SDQL, ALML, 1]
    - [SDQR, ALML, 1]
    normalize: true
  group: [out_SDQ, in_ALM]
  scale: 0.01762
- from: SDQ
  to: FLP
  map:
    contacts:
    - [SDQL, FLPL, 2]
    normalize: true
  group: [out_SDQ, in_FLP]
  scale: 0.01762
- from: SDQ
  to: DVA
  map:
    contacts:
    - [SDQL, DVA, 1]
    - [SDQR, DVA, 10]
    normalize: true
  group: [out_SDQ, in_DVA]
  scale: 0.01762
- from: SDQ
  to: RIS
  map:
    contacts:
    - [SDQL, RIS, 8]
    normalize: true
  group: [out_SDQ, in_RIS]
  scale: 0.01762
- from: SDQ
  to: PVR
  map:
    contacts:
    - [SDQL, PVR, 1]
    normalize: true
  group: [out_SDQ, in_PVR]
  scale: 0.01762
- from: ALM
  to: SMBD
  map:
    contacts:
    - [ALML, SMBDR, 2]
    normalize: true
  group: [out_ALM, in_SMB]
  scale: 0.01762
- from: ALM
  to: AIM
  map:
    contacts:
    - [ALML, AIML, 1]
    normalize: true
  group: [out_ALM, in_AIM]
  scale: 0.01762
- from: ALM
  to: AVD
  map:
    contacts:
    - [ALML, AVDR, 3]
    normalize: true
  group: [out_ALM, in_AVD]
  scale: 0.01762
- from: ALM
  to: RIC
  map:
    contacts:
    - [ALML, RICL, 2]
    - [ALML, RICR, 3]
    normalize: true
  group: [out_ALM, in_RIC]
  scale: 0.01762
- from: ALM
  to: AVE
  map:
    contacts:
    - [ALML, AVEL, 3]
    normalize: true
  group: [out_ALM, in_AVE]
  scale: 0.01762
- from: ALM
  to: RMG
  map:
    contacts:
    - [ALML, RMGL, 3]
    normalize: true
  group: [out_ALM, in_RMG]
  scale: 0.01762
- from: ALM
  to: SDQ
  map:
    contacts:
    - [ALML, SDQL, 2]
    normalize: true
  group: [out_ALM, in_SDQ]
  scale: 0.01762
- from: ALM
  to: ALM
  map:
    contacts:
    - [ALML, ALML, 1]
    normalize: true
  group: [out_ALM, in_ALM]
  scale: 0.01762
- from: ALM
  to: RIF
  map:
    contacts:
    - [ALML, RIFL, 2]
    normalize: true
  group: [out_ALM, in_RIF]
  scale: 0.01762
- from: FLP
  to: AIB
  map:
    contacts:
    - [FLPL, AIBL, 3]
    - [FLPL, AIBR, 3]
    normalize: true
  group: [out_FLP, in_AIB]
  scale: 0.01762
- from: FLP
  to: AVB
  map:
    contacts:
    - [FLPL, AVBL, 22]
    - [FLPL, AVBR, 22]
    - [FLPR, AVBL, 30]
    - [FLPR, AVBR, 11]
    normalize: true
  group: [out_FLP, in_AVB]
  scale: 0.01762
- from: FLP
  to: AVA
  map:
    contacts:
    - [FLPL, AVAL, 33]
    - [FLPL, AVAR, 48]
    - [FLPR, AVAL, 23]
    - [FLPR, AVAR, 10]
    normalize: true
  group: [out_FLP, in_AVA]
  scale: 0.01762
- from: FLP
  to: AVD
  map:
    contacts:
    - [FLPL, AVDL, 30]
    - [FLPL, AVDR, 34]
    - [FLPR, AVDL, 25]
    - [FLPR, AVDR, 8]
    normalize: true
  group: [out_FLP, in_AVD]
  scale: 0.01762
- from: FLP
  to: ADE
  map:
    contacts:
    - [FLPL, ADER, 3]
    - [FLPL, ADEL, 22]
    - [FLPR, ADER, 6]
    normalize: true
  group: [out_FLP, in_ADE]
  scale: 0.01762
- from: FLP
  to: DVA
  map:
    contacts:
    - [FLPL, DVA, 1]
    - [FLPR, DVA, 6]
    normalize: true
  group: [out_FLP, in_DVA]
  scale: 0.01762
- from: FLP
  to: RIS
  map:
    contacts:
    - [FLPL, RIS, 1]
    normalize: true
  group: [out_FLP, in_RIS]
  scale: 0.01762
- from: FLP
  to: PVC
  map:
    contacts:
    - [FLPL, PVCR, 6]
    - [FLPR, PVCL, 2]
    normalize: true
  group: [out_FLP, in_PVC]
  scale: 0.01762
- from: FLP
  to: FLP
  map:
    contacts:
    - [FLPL, FLPR, 2]
    - [FLPR, FLPL, 14]
    normalize: true
  group: [out_FLP, in_FLP]
  scale: 0.01762
- from: FLP
  to: DD
  map:
    contacts:
    - [FLPL, DD1, 6]
    normalize: true
  group: [out_FLP, in_D]
  scale: 0.01762
- from: FLP
  to: VA
  map:
    contacts:
    - [FLPL, VA1, 5]
    normalize: true
  group: [out_FLP, in_A]
  scale: 0.01762
- from: DVA
  to: AIZ
  map:
    contacts:
    - [DVA, AIZL, 5]
    - [DVA, AIZR, 3]
    normalize: true
  group: [out_DVA, in_AIZ]
  scale: 0.01762
- from: DVA
  to: SAAV
  map:
    contacts:
    - [DVA, SAAVL, 3]
    - [DVA, SAAVR, 1]
    normalize: true
  group: [out_DVA, in_SAA]
  scale: 0.01762
- from: DVA
  to: RIA
  map:
    contacts:
    - [DVA, RIAL, 3]
    - [DVA, RIAR, 4]
    normalize: true
  group: [out_DVA, in_RIA]
  scale: 0.01762
- from: DVA
  to: RIR
  map:
    contacts:
    - [DVA, RIR, 4]
    normalize: true
  group: [out_DVA, in_RIR]
  scale: 0.01762
- from: DVA
  to: AUA
  map:
    contacts:
    - [DVA, AUAR, 8]
    - [DVA, AUAL, 4]
    normalize: true
  group: [out_DVA, in_AUA]
  scale: 0.01762
- from: DVA
  to: AVB
  map:
    contacts:
    - [DVA, AVBL, 1]
    - [DVA, AVBR, 1]
    normalize: true
  group: [out_DVA, in_AVB]
  scale: 0.01762
- from: DVA
  to: SMBD
  map:
    contacts:
    - [DVA, SMBDL, 6]
    - [DVA, SMBDR, 6]
    normalize: true
  group: [out_DVA, in_SMB]
  scale: 0.01762
- from: DVA
  to: SMBV
  map:
    contacts:
    - [DVA, SMBVL, 5]
    - [DVA, SMBVR, 6]
    normalize: true
  group: [out_DVA, in_SMB]
  scale: 0.01762
- from: DVA
  to: URX
  map:
    contacts:
    - [DVA, URXL, 1]
    normalize: true
  group: [out_DVA, in_URX]
  scale: 0.01762
- from: DVA
  to: SMDV
  map:
    contacts:
    - [DVA, SMDVL, 1]
    normalize: true
  group: [out_DVA, in_SMD]
  scale: 0.01762
- from: DVA
  to: PVP
  map:
    contacts:
    - [DVA, PVPR, 3]
    normalize: true
  group: [out_DVA, in_PVP]
  scale: 0.01762
- from: DVA
  to: AVA
  map:
    contacts:
    - [DVA, AVAL, 6]
    - [DVA, AVAR, 2]
    normalize: true
  group: [out_DVA, in_AVA]
  scale: 0.01762
- from: DVA
  to: AVD
  map:
    contacts:
    - [DVA, AVDR, 2]
    normalize: true
  group: [out_DVA, in_AVD]
  scale: 0.01762
- from: DVA
  to: AVE
  map:
    contacts:
    - [DVA, AVER, 17]
    - [DVA, AVEL, 19]
    normalize: true
  group: [out_DVA, in_AVE]
  scale: 0.01762
- from: DVA
  to: PVC
  map:
    contacts:
    - [DVA, PVCL, 4]
    - [DVA, PVCR, 1]
    normalize: true
  group: [out_DVA, in_PVC]
  scale: 0.01762
- from: DVA
  to: AQR
  map:
    contacts:
    - [DVA, AQR, 6]
    normalize: true
  group: [out_DVA, in_AQR]
  scale: 0.01762
- from: DVA
  to: SAAD
  map:
    contacts:
    - [DVA, SAADR, 5]
    normalize: true
  group: [out_DVA, in_SAA]
  scale: 0.01762
- from: DVA
  to: PVR
  map:
    contacts:
    - [DVA, PVR, 2]
    normalize: true
  group: [out_DVA, in_PVR]
  scale: 0.01762
- from: DVA
  to: DB
  map:
    contacts:
    - [DVA, DB7, 1]
    - [DVA, DB2, 2]
    - [DVA, DB3, 3]
    - [DVA, DB4, 1]
    normalize: true
  group: [out_DVA, in_B]
  scale: 0.01762
- from: DVA
  to: VA
  map:
    contacts:
    - [DVA, VA2, 2]
    - [DVA, VA6, 1]
    - [DVA, VA8, 1]
    - [DVA, VA12, 1]
    normalize: true
  group: [out_DVA, in_A]
  scale: 0.01762
- from: DVA
  to: PDE
  map:
    contacts:
    - [DVA, PDEL, 2]
    normalize: true
  group: [out_DVA, in_PDE]
  scale: 0.01762
- from: DVA
  to: VB
  map:
    contacts:
    - [DVA, VB1, 1]
    - [DVA, VB7, 1]
    - [DVA, VB11, 2]
    normalize: true
  group: [out_DVA, in_B]
  scale: 0.01762
- from: DVA
  to: URYD
  map:
    contacts:
    - [DVA, URYDL, 3]
    normalize: true
  group: [out_DVA, in_URY]
  scale: 0.01762
- from: DVA
  to: RIM
  map:
    contacts:
    - [DVA, RIMR, 5]
    normalize: true
  group: [out_DVA, in_RIM]
  scale: 0.01762
- from: DVA
  to: SABD
  map:
    contacts:
    - [DVA, SABD, 2]
    normalize: true
  group: [out_DVA, in_SAB]
  scale: 0.01762
- from: DVA
  to: DA
  map:
    contacts:
    - [DVA, DA2, 1]
    normalize: true
  group: [out_DVA, in_A]
  scale: 0.01762
- from: DVA
  to: MV
  map:
    contacts:
    - [DVA, MVL22, 2]
    normalize: true
  group: [out_DVA, in_M]
  scale: 0.5285
- from: RIS
  to: CEPV
  map:
    contacts:
    - [RIS, CEPVR, 4]
    - [RIS, CEPVL, 7]
    normalize: true
  group: [out_RIS, in_CEP]
  scale: 0.01762
- from: RIS
  to: RIB
  map:
    contacts:
    - [RIS, RIBL, 8]
    - [RIS, RIBR, 18]
    normalize: true
  group: [out_RIS, in_RIB]
  scale: 0.01762
- from: RIS
  to: CEPD
  map:
    contacts:
    - [RIS, CEPDL, 4]
    - [RIS, CEPDR, 1]
    normalize: true
  group: [out_RIS, in_CEP]
  scale: 0.01762
- from: RIS
  to: URYV
  map:
    contacts:
    - [RIS, URYVR, 5]
    normalize: true
  group: [out_RIS, in_URY]
  scale: 0.01762
- from: RIS
  to: OLL
  map:
    contacts:
    - [RIS, OLLR, 5]
    normalize: true
  group: [out_RIS, in_OLL]
  scale: 0.01762
- from: RIS
  to: SMDV
  map:
    contacts:
    - [RIS, SMDVL, 1]
    - [RIS, SMDVR, 1]
    normalize: true
  group: [out_RIS, in_SMD]
  scale: 0.01762
- from: RIS
  to: RIM
  map:
    contacts:
    - [RIS, RIML, 10]
    - [RIS, RIMR, 15]
    normalize: true
  group: [out_RIS, in_RIM]
  scale: 0.01762
- from: RIS
  to: AVE
  map:
    contacts:
    - [RIS, AVER, 18]
    - [RIS, AVEL, 17]
    normalize: true
  group: [out_RIS, in_AVE]
  scale: 0.01762
- from: RIS
  to: RMDD
  map:
    contacts:
    - [RIS, RMDDL, 1]
    - [RIS, RMDDR, 1]
    normalize: true
  group: [out_RIS, in_RMD_dv]
  scale: 0.01762
- from: RIS
  to: RMD
  map:
    contacts:
    - [RIS, RMDR, 16]
    - [RIS, RMDL, 10]
    normalize: true
  group: [out_RIS, in_RMD]
  scale: 0.01762
- from: RIS
  to: SMDD
  map:
    contacts:
    - [RIS, SMDDR, 6]
    - [RIS, SMDDL, 1]
    normalize: true
  group: [out_RIS, in_SMD]
  scale: 0.01762
- from: RIS
  to: RIS
  map:
    contacts:
    - [RIS, RIS, 3]
    normalize: true
  group: [out_RIS, in_RIS]
  scale: 0.01762
- from: RIS
  to: AVK
  map:
    contacts:
    - [RIS, AVKL, 6]
    - [RIS, AVKR, 13]
    normalize: true
  group: [out_RIS, in_AVK]
  scale: 0.01762
- from: RIS
  to: AVL
  map:
    contacts:
    - [RIS, AVL, 9]
    normalize: true
  group: [out_RIS, in_AVL]
  scale: 0.01762
- from: RIS
  to: RMEV
  map:
    contacts:
    - [RIS, RMEV, 3]
    normalize: true
  group: [out_RIS, in_RME_dv]
  scale: 0.01762
- from: RIS
  to: URYD
  map:
    contacts:
    - [RIS, URYDR, 1]
    normalize: true
  group: [out_RIS, in_URY]
  scale: 0.01762
- from: PVR
  to: RIP
  map:
    contacts:
    - [PVR, RIPL, 16]
    - [PVR, RIPR, 19]
    normalize: true
  group: [out_PVR, in_RIP]
  scale: 0.01762
- from: PVR
  to: CEPV
  map:
    contacts:
    - [PVR, CEPVR, 2]
    normalize: true
  group: [out_PVR, in_CEP]
  scale: 0.01762
- from: PVR
  to: AVB
  map:
    contacts:
    - [PVR, AVBL, 17]
    - [PVR, AVBR, 17]
    normalize: true
  group: [out_PVR, in_AVB]
  scale: 0.01762
- from: PVR
  to: ADA
  map:
    contacts:
    - [PVR, ADAR, 1]
    normalize: true
  group: [out_PVR, in_ADA]
  scale: 0.01762
- from: PVR
  to: PVC
  map:
    contacts:
    - [PVR, PVCL, 4]
    normalize: true
  group: [out_PVR, in_PVC]
  scale: 0.01762
- from: PVR
  to: AVJ
  map:
    contacts:
    - [PVR, AVJL, 11]
    - [PVR, AVJR, 5]
    normalize: true
  group: [out_PVR, in_AVJ]
  scale: 0.01762
- from: PVR
  to: ALM
  map:
    contacts:
    - [PVR, ALMR, 2]
    normalize: true
  group: [out_PVR, in_ALM]
  scale: 0.01762
- from: PVR
  to: DVA
  map:
    contacts:
    - [PVR, DVA, 2]
    normalize: true
  group: [out_PVR, in_DVA]
  scale: 0.01762
- from: PVR
  to: PVR
  map:
    contacts:
    - [PVR, PVR, 1]
    normalize: true
  group: [out_PVR, in_PVR]
  scale: 0.01762
- from: PVR
  to: SDQ
  map:
    contacts:
    - [PVR, SDQR, 5]
    normalize: true
  group: [out_PVR, in_SDQ]
  scale: 0.01762
- from: PVR
  to: DB
  map:
    contacts:
    - [PVR, DB7, 2]
    - [PVR, DB2, 2]
    - [PVR, DB3, 3]
    - [PVR, DB4, 1]
    normalize: true
  group: [out_PVR, in_B]
  scale: 0.01762
- from: PVR
  to: AVK
  map:
    contacts:
    - [PVR, AVKL, 1]
    normalize: true
  group: [out_PVR, in_AVK]
  scale: 0.01762
- from: PVR
  to: VB
  map:
    contacts:
    - [PVR, VB3, 2]
    - [PVR, VB7, 1]
    normalize: true
  group: [out_PVR, in_B]
  scale: 0.01762
- from: PVR
  to: PVM
  map:
    contacts:
    - [PVR, PVM, 1]
    normalize: true
  group: [out_PVR, in_PVM]
  scale: 0.01762
- from: PVR
  to: PDE
  map:
    contacts:
    - [PVR, PDER, 1]
    normalize: true
  group: [out_PVR, in_PDE]
  scale: 0.01762
- from: PVR
  to: SABD
  map:
    contacts:
    - [PVR, SABD, 2]
    normalize: true
  group: [out_PVR, in_SAB]
  scale: 0.01762
- from: PVR
  to: DA
  map:
    contacts:
    - [PVR, DA9, 2]
    - [PVR, DA5, 1]
    normalize: true
  group: [out_PVR, in_A]
  scale: 0.01762
- from: PVR
  to: URAD
  map:
    contacts:
    - [PVR, URADL, 3]
    normalize: true
  group: [out_PVR, in_URA]
  scale: 0.01762
- from: PVR
  to: IL1D
  map:
    contacts:
    - [PVR, IL1DR, 5]
    normalize: true
  group: [out_PVR, in_IL1_dv]
  scale: 0.01762
- from: PVR
  to: IL1V
  map:
    contacts:
    - [PVR, IL1VL, 9]
    - [PVR, IL1VR, 9]
    normalize: true
  group: [out_PVR, in_IL1_dv]
  scale: 0.01762
- from: PVR
  to: MV
  map:
    contacts:
    - [PVR, MVR11, 1]
    normalize: true
  group: [out_PVR, in_M]
  scale: 0.5285
- from: SDQ
  to: ADL
  map:
    contacts:
    - [SDQR, ADLL, 1]
    normalize: true
  group: [out_SDQ, in_ADL]
  scale: 0.01762
- from: SDQ
  to: RMH
  map:
    contacts:
    - [SDQR, RMHL, 15]
    - [SDQR, RMHR, 7]
    normalize: true
  group: [out_SDQ, in_RMH]
  scale: 0.01762
- from: SDQ
  to: SDQ
  map:
    contacts:
    - [SDQR, SDQL, 4]
    normalize: true
  group: [out_SDQ, in_SDQ]
  scale: 0.01762
- from: SDQ
  to: MV
  map:
    contacts:
    - [SDQR, MVR07, 1]
    normalize: true
  group: [out_SDQ, in_M]
  scale: 0.5285
- from: RMH
  to: AIB
  map:
    contacts:
    - [RMHR, AIBR, 3]
    normalize: true
  group: [out_RMH, in_AIB]
  scale: 0.01762
- from: RMH
  to: RMG
  map:
    contacts:
    - [RMHR, RMGL, 8]
    normalize: true
  group: [out_RMH, in_RMG]
  scale: 0.01762
- from: RMH
  to: RMH
  map:
    contacts:
    - [RMHR, RMHL, 3]
    normalize: true
  group: [out_RMH, in_RMH]
  scale: 0.01762
- from: RMH
  to: CEPV
  map:
    contacts:
    - [RMHR, CEPVL, 1]
    normalize: true
  group: [out_RMH, in_CEP]
  scale: 0.01762
- from: RMH
  to: SMDD
  map:
    contacts:
    - [RMHR, SMDDL, 3]
    normalize: true
  group: [out_RMH, in_SMD]
  scale: 0.01762
- from: RMH
  to: RME
  map:
    contacts:
    - [RMHR, RMER, 4]
    normalize: true
  group: [out_RMH, in_RME]
  scale: 0.01762
- from: RMH
  to: MV
  map:
    contacts:
    - [RMHR, MVL01, 3]
    normalize: true
  group: [out_RMH, in_M]
  scale: 0.5285
- from: PVP
  to: ADA
  map:
    contacts:
    - [PVPL, ADAL, 1]
    normalize: true
  group: [out_PVP, in_ADA]
  scale: 0.01762
- from: PVP
  to: RIR
  map:
    contacts:
    - [PVPL, RIR, 1]
    normalize: true
  group: [out_PVP, in_RIR]
  scale: 0.01762
- from: PVP
  to: AVD
  map:
    contacts:
    - [PVPL, AVDR, 3]
    normalize: true
  group: [out_PVP, in_AVD]
  scale: 0.01762
- from: PVP
  to: PVD
  map:
    contacts:
    - [PVPL, PVDL, 1]
    normalize: true
  group: [out_PVP, in_PVD]
  scale: 0.01762
- from: PVC
  to: AVH
  map:
    contacts:
    - [PVCR, AVHL, 1]
    normalize: true
  group: [out_PVC, in_AVH]
  scale: 0.01762
- from: PVC
  to: PVP
  map:
    contacts:
    - [PVCR, PVPR, 1]
    normalize: true
  group: [out_PVC, in_PVP]
  scale: 0.01762
- from: PVC
  to: AQR
  map:
    contacts:
    - [PVCR, AQR, 2]
    normalize: true
  group: [out_PVC, in_AQR]
  scale: 0.01762
- from: PVC
  to: FLP
  map:
    contacts:
    - [PVCR, FLPL, 2]
    normalize: true
  group: [out_PVC, in_FLP]
  scale: 0.01762
- from: PVC
  to: PVR
  map:
    contacts:
    - [PVCR, PVR, 1]
    normalize: true
  group: [out_PVC, in_PVR]
  scale: 0.01762
- from: PVC
  to: LUA
  map:
    contacts:
    - [PVCR, LUAR, 1]
    normalize: true
  group: [out_PVC, in_LUA]
  scale: 0.01762
- from: PVC
  to: PVD
  map:
    contacts:
    - [PVCR, PVDL, 2]
    - [PVCR, PVDR, 1]
    normalize: true
  group: [out_PVC, in_PVD]
  scale: 0.01762
- from: PVC
  to: AVL
  map:
    contacts:
    - [PVCR, AVL, 1]
    normalize: true
  group: [out_PVC, in_AVL]
  scale: 0.01762
- from: PVC
  to: PVW
  map:
    contacts:
    - [PVCR, PVWR, 1]
    normalize: true
  group: [out_PVC, in_PVW]
  scale: 0.01762
- from: PQR
  to: AVH
  map:
    contacts:
    - [PQR, AVHL, 1]
    normalize: true
  group: [out_PQR, in_AVH]
  scale: 0.01762
- from: PQR
  to: PVP
  map:
    contacts:
    - [PQR, PVPR, 1]
    normalize: true
  group: [out_PQR, in_PVP]
  scale: 0.01762
- from: PQR
  to: AVA
  map:
    contacts:
    - [PQR, AVAL, 23]
    - [PQR, AVAR, 26]
    normalize: true
  group: [out_PQR, in_AVA]
  scale: 0.01762
- from: PQR
  to: AVD
  map:
    contacts:
    - [PQR, AVDL, 15]
    - [PQR, AVDR, 20]
    normalize: true
  group: [out_PQR, in_AVD]
  scale: 0.01762
- from: PQR
  to: PVC
  map:
    contacts:
    - [PQR, PVCL, 1]
    - [PQR, PVCR, 1]
    normalize: true
  group: [out_PQR, in_PVC]
  scale: 0.01762
- from: PQR
  to: AVJ
  map:
    contacts:
    - [PQR, AVJR, 1]
    normalize: true
  group: [out_PQR, in_AVJ]
  scale: 0.01762
- from: PQR
  to: PHB
  map:
    contacts:
    - [PQR, PHBL, 2]
    normalize: true
  group: [out_PQR, in_PHB]
  scale: 0.01762
- from: PQR
  to: LUA
  map:
    contacts:
    - [PQR, LUAR, 3]
    normalize: true
  group: [out_PQR, in_LUA]
  scale: 0.01762
- from: PQR
  to: PVN
  map:
    contacts:
    - [PQR, PVNL, 2]
    normalize: true
  group: [out_PQR, in_PVN]
  scale: 0.01762
- from: PQR
  to: AVG
  map:
    contacts:
    - [PQR, AVG, 1]
    normalize: true
  group: [out_PQR, in_AVG]
  scale: 0.01762
- from: PQR
  to: DA
  map:
    contacts:
    - [PQR, DA8, 1]
    normalize: true
  group: [out_PQR, in_A]
  scale: 0.01762
- from: PQR
  to: DB
  map:
    contacts:
    - [PQR, DB7, 2]
    normalize: true
  group: [out_PQR, in_B]
  scale: 0.01762
- from: PQR
  to: AS
  map:
    contacts:
    - [PQR, AS11, 2]
    normalize: true
  group: [out_PQR, in_AS]
  scale: 0.01762
- from: PHB
  to: AVA
  map:
    contacts:
    - [PHBL, AVAL, 48]
    - [PHBL, AVAR, 33]
    - [PHBR, AVAL, 35]
    - [PHBR, AVAR, 38]
    normalize: true
  group: [out_PHB, in_AVA]
  scale: 0.01762
- from: PHB
  to: AVD
  map:
    contacts:
    - [PHBL, AVDL, 6]
    - [PHBL, AVDR, 1]
    - [PHBR, AVDL, 7]
    - [PHBR, AVDR, 5]
    normalize: true
  group: [out_PHB, in_AVD]
  scale: 0.01762
- from: PHB
  to: PVC
  map:
    contacts:
    - [PHBL, PVCL, 71]
    - [PHBR, PVCL, 39]
    - [PHBR, PVCR, 21]
    normalize: true
  group: [out_PHB, in_PVC]
  scale: 0.01762
- from: PHB
  to: PVN
  map:
    contacts:
    - [PHBL, PVNL, 1]
    normalize: true
  group: [out_PHB, in_PVN]
  scale: 0.01762
- from: PHB
  to: AVG
  map:
    contacts:
    - [PHBL, AVG, 1]
    normalize: true
  group: [out_PHB, in_AVG]
  scale: 0.01762
- from: PHB
  to: DA
  map:
    contacts:
    - [PHBL, DA8, 1]
    normalize: true
  group: [out_PHB, in_A]
  scale: 0.01762
- from: PHB
  to: AS
  map:
    contacts:
    - [PHBL, AS11, 1]
    normalize: true
  group: [out_PHB, in_AS]
  scale: 0.01762
- from: PHB
  to: VA
  map:
    contacts:
    - [PHBL, VA12, 5]
    - [PHBR, VA12, 1]
    normalize: true
  group: [out_PHB, in_A]
  scale: 0.01762
- from: PHB
  to: PHB
  map:
    contacts:
    - [PHBL, PHBR, 4]
    - [PHBR, PHBL, 3]
    normalize: true
  group: [out_PHB, in_PHB]
  scale: 0.01762
- from: LUA
  to: AVA
  map:
    contacts:
    - [LUAR, AVAL, 13]
    - [LUAR, AVAR, 31]
    - [LUAL, AVAL, 27]
    - [LUAL, AVAR, 23]
    normalize: true
  group: [out_LUA, in_AVA]
  scale: 0.01762
- from: LUA
  to: AVD
  map:
    contacts:
    - [LUAR, AVDL, 5]
    - [LUAR, AVDR, 14]
    - [LUAL, AVDL, 27]
    - [LUAL, AVDR, 6]
    normalize: true
  group: [out_LUA, in_AVD]
  scale: 0.01762
- from: LUA
  to: AVJ
  map:
    contacts:
    - [LUAR, AVJR, 4]
    - [LUAL, AVJL, 4]
    - [LUAL, AVJR, 1]
    normalize: true
  group: [out_LUA, in_AVJ]
  scale: 0.01762
- from: LUA
  to: PVR
  map:
    contacts:
    - [LUAR, PVR, 2]
    normalize: true
  group: [out_LUA, in_PVR]
  scale: 0.01762
- from: LUA
  to: PVC
  map:
    contacts:
    - [LUAR, PVCR, 9]
    normalize: true
  group: [out_LUA, in_PVC]
  scale: 0.01762
- from: LUA
  to: PQR
  map:
    contacts:
    - [LUAR, PQR, 7]
    normalize: true
  group: [out_LUA, in_PQR]
  scale: 0.01762
- from: LUA
  to: PVN
  map:
    contacts:
    - [LUAR, PVNL, 1]
    - [LUAL, PVNL, 1]
    normalize: true
  group: [out_LUA, in_PVN]
  scale: 0.01762
- from: LUA
  to: PVW
  map:
    contacts:
    - [LUAR, PVWL, 3]
    - [LUAR, PVWR, 2]
    - [LUAL, PVWL, 1]
    normalize: true
  group: [out_LUA, in_PVW]
  scale: 0.01762
- from: LUA
  to: PDB
  map:
    contacts:
    - [LUAR, PDB, 2]
    normalize: true
  group: [out_LUA, in_PDB]
  scale: 0.01762
- from: PVN
  to: AVB
  map:
    contacts:
    - [PVNL, AVBR, 2]
    - [PVNR, AVBR, 1]
    normalize: true
  group: [out_PVN, in_AVB]
  scale: 0.01762
- from: PVN
  to: PVP
  map:
    contacts:
    - [PVNL, PVPR, 1]
    normalize: true
  group: [out_PVN, in_PVP]
  scale: 0.01762
- from: PVN
  to: AVA
  map:
    contacts:
    - [PVNL, AVAL, 6]
    - [PVNR, AVAL, 5]
    normalize: true
  group: [out_PVN, in_AVA]
  scale: 0.01762
- from: PVN
  to: AVD
  map:
    contacts:
    - [PVNL, AVDL, 7]
    - [PVNL, AVDR, 6]
    - [PVNR, AVDL, 1]
    - [PVNR, AVDR, 2]
    normalize: true
  group: [out_PVN, in_AVD]
  scale: 0.01762
- from: PVN
  to: PVC
  map:
    contacts:
    - [PVNL, PVCL, 5]
    - [PVNR, PVCR, 2]
    normalize: true
  group: [out_PVN, in_PVC]
  scale: 0.01762
- from: PVN
  to: AVJ
  map:
    contacts:
    - [PVNL, AVJL, 6]
    - [PVNL, AVJR, 8]
    - [PVNR, AVJL, 1]
    - [PVNR, AVJR, 1]
    normalize: true
  group: [out_PVN, in_AVJ]
  scale: 0.01762
- from: PVN
  to: PQR
  map:
    contacts:
    - [PVNL, PQR, 5]
    - [PVNR, PQR, 4]
    normalize: true
  group: [out_PVN, in_PQR]
  scale: 0.01762
- from: PVN
  to: AVG
  map:
    contacts:
    - [PVNL, AVG, 2]
    normalize: true
  group: [out_PVN, in_AVG]
  scale: 0.01762
- from: PVN
  to: BDU
  map:
    contacts:
    - [PVNL, BDUL, 5]
    - [PVNL, BDUR, 2]
    - [PVNR, BDUL, 1]
    normalize: true
  group: [out_PVN, in_BDU]
  scale: 0.01762
- from: PVN
  to: PVN
  map:
    contacts:
    - [PVNL, PVNR, 9]
    - [PVNR, PVNR, 1]
    normalize: true
  group: [out_PVN, in_PVN]
  scale: 0.01762
- from: PVN
  to: DD
  map:
    contacts:
    - [PVNL, DD1, 5]
    - [PVNR, DD2, 1]
    normalize: true
  group: [out_PVN, in_D]
  scale: 0.01762
- from: PVN
  to: VA
  map:
    contacts:
    - [PVNL, VA12, 1]
    - [PVNR, VA5, 1]
    - [PVNR, VA11, 1]
    normalize: true
  group: [out_PVN, in_A]
  scale: 0.01762
- from: PVN
  to: PVD
  map:
    contacts:
    - [PVNL, PVDL, 3]
    - [PVNR, PVDR, 5]
    normalize: true
  group: [out_PVN, in_PVD]
  scale: 0.01762
- from: PVN
  to: AVL
  map:
    contacts:
    - [PVNL, AVL, 1]
    - [PVNR, AVL, 3]
    normalize: true
  group: [out_PVN, in_AVL]
  scale: 0.01762
- from: PVN
  to: PVT
  map:
    contacts:
    - [PVNL, PVT, 6]
    - [PVNR, PVT, 3]
    normalize: true
  group: [out_PVN, in_PVT]
  scale: 0.01762
- from: PVN
  to: LUA
  map:
    contacts:
    - [PVNL, LUAL, 3]
    normalize: true
  group: [out_PVN, in_LUA]
  scale: 0.01762
- from: PVN
  to: MV
  map:
    contacts:
    - [PVNL, MVR11, 5]
    - [PVNL, MVL11, 5]
    - [PVNL, MVL20, 1]
    - [PVNL, MVR20, 1]
    - [PVNR, MVR20, 1]
    - [PVNR, MVL21, 3]
    - [PVNR, MVR21, 1]
    normalize: true
  group: [out_PVN, in_M]
  scale: 0.5285
- from: PVN
  to: PVW
  map:
    contacts:
    - [PVNL, PVWL, 4]
    - [PVNL, PVWR, 1]
    - [PVNR, PVWL, 9]
    - [PVNR, PVWR, 2]
    normalize: true
  group: [out_PVN, in_PVW]
  scale: 0.01762
- from: PVN
  to: VD
  map:
    contacts:
    - [PVNL, VD12, 1]
    - [PVNR, VD12, 1]
    - [PVNR, VD3, 3]
    - [PVNR, VD4, 6]
    - [PVNR, VD6, 1]
    - [PVNR, VD7, 1]
    - [PVNR, VD13, 1]
    normalize: true
  group: [out_PVN, in_D]
  scale: 0.01762
- from: AVG
  to: PVQ
  map:
    contacts:
    - [AVG, PVQR, 2]
    normalize: true
  group: [out_AVG, in_PVQ]
  scale: 0.01762
- from: AVG
  to: AVB
  map:
    contacts:
    - [AVG, AVBL, 5]
    - [AVG, AVBR, 3]
    normalize: true
  group: [out_AVG, in_AVB]
  scale: 0.01762
- from: AVG
  to: AVA
  map:
    contacts:
    - [AVG, AVAL, 3]
    - [AVG, AVAR, 3]
    normalize: true
  group: [out_AVG, in_AVA]
  scale: 0.01762
- from: AVG
  to: AVF
  map:
    contacts:
    - [AVG, AVFL, 3]
    normalize: true
  group: [out_AVG, in_AVF]
  scale: 0.01762
- from: AVG
  to: AVD
  map:
    contacts:
    - [AVG, AVDL, 1]
    - [AVG, AVDR, 3]
    normalize: true
  group: [out_AVG, in_AVD]
  scale: 0.01762
- from: AVG
  to: AVE
  map:
    contacts:
    - [AVG, AVER, 1]
    - [AVG, AVEL, 2]
    normalize: true
  group: [out_AVG, in_AVE]
  scale: 0.01762
- from: AVG
  to: PVC
  map:
    contacts:
    - [AVG, PVCL, 1]
    - [AVG, PVCR, 2]
    normalize: true
  group: [out_AVG, in_PVC]
  scale: 0.01762
- from: AVG
  to: AVJ
  map:
    contacts:
    - [AVG, AVJL, 7]
    - [AVG, AVJR, 3]
    normalize: true
  group: [out_AVG, in_AVJ]
  scale: 0.01762
- from: AVG
  to: PVN
  map:
    contacts:
    - [AVG, PVNL, 2]
    - [AVG, PVNR, 4]
    normalize: true
  group: [out_AVG, in_PVN]
  scale: 0.01762
- from: AVG
  to: AVG
  map:
    contacts:
    - [AVG, AVG, 2]
    normalize: true
  group: [out_AVG, in_AVG]
  scale: 0.01762
- from: AVG
  to: DA
  map:
    contacts:
    - [AVG, DA8, 1]
    normalize: true
  group: [out_AVG, in_A]
  scale: 0.01762
- from: AVG
  to: VA
  map:
    contacts:
    - [AVG, VA6, 1]
    normalize: true
  group: [out_AVG, in_A]
  scale: 0.01762
- from: AVG
  to: PHA
  map:
    contacts:
    - [AVG, PHAL, 3]
    normalize: true
  group: [out_AVG, in_PHA]
  scale: 0.01762
- from: AVG
  to: PVT
  map:
    contacts:
    - [AVG, PVT, 2]
    normalize: true
  group: [out_AVG, in_PVT]
  scale: 0.01762
- from: AVG
  to: DVC
  map:
    contacts:
    - [AVG, DVC, 2]
    normalize: true
  group: [out_AVG, in_DVC]
  scale: 0.01762
- from: AVG
  to: MV
  map:
    contacts:
    - [AVG, MVL10, 1]
    - [AVG, MVL11, 2]
    - [AVG, MVL16, 2]
    - [AVG, MVR16, 2]
    normalize: true
  group: [out_AVG, in_M]
  scale: 0.5285
- from: AVG
  to: VC
  map:
    contacts:
    - [AVG, VC1, 2]
    normalize: true
  group: [out_AVG, in_VC]
  scale: 0.01762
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
  group: [out_A, in_B]
  scale: 0.01762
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
  group: [out_A, in_D]
  scale: 0.01762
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
  group: [out_A, in_D]
  scale: 0.01762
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
  group: [out_A, in_A]
  scale: 0.01762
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
  group: [out_A, in_M]
  scale: 0.5285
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
  group: [out_B, in_AS]
  scale: 0.01762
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
  group: [out_B, in_D]
  scale: 0.01762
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
  group: [out_B, in_A]
  scale: 0.01762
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
  group: [out_B, in_D]
  scale: 0.01762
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
  group: [out_B, in_M]
  scale: 0.5285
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
  group: [out_AS, in_B]
  scale: 0.01762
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
  group: [out_AS, in_D]
  scale: 0.01762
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
  group: [out_AS, in_D]
  scale: 0.01762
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
  group: [out_AS, in_M]
  scale: 0.5285
- from: CEPV
  to: RIB
  map:
    contacts:
    - [CEPVL, RIBL, 3]
    normalize: true
  group: [out_CEP, in_RIB]
  scale: 0.01762
- from: CEPV
  to: URX
  map:
    contacts:
    - [CEPVL, URXL, 2]
    normalize: true
  group: [out_CEP, in_URX]
  scale: 0.01762
- from: CEPV
  to: RMG
  map:
    contacts:
    - [CEPVL, RMGL, 2]
    normalize: true
  group: [out_CEP, in_RMG]
  scale: 0.01762
- from: CEPV
  to: PVR
  map:
    contacts:
    - [CEPVL, PVR, 3]
    normalize: true
  group: [out_CEP, in_PVR]
  scale: 0.01762
- from: CEPV
  to: SMDV
  map:
    contacts:
    - [CEPVL, SMDVR, 1]
    normalize: true
  group: [out_CEP, in_SMD]
  scale: 0.01762
- from: CEPV
  to: RMDV
  map:
    contacts:
    - [CEPVL, RMDVR, 8]
    normalize: true
  group: [out_CEP, in_RMD_dv]
  scale: 0.01762
- from: RIF
  to: AVH
  map:
    contacts:
    - [RIFL, AVHR, 1]
    normalize: true
  group: [out_RIF, in_AVH]
  scale: 0.01762
- from: RIF
  to: ALM
  map:
    contacts:
    - [RIFL, ALML, 5]
    normalize: true
  group: [out_RIF, in_ALM]
  scale: 0.01762
- from: RIF
  to: MD
  map:
    contacts:
    - [RIFL, MDL05, 2]
    normalize: true
  group: [out_RIF, in_M]
  scale: 0.5285
- from: BDU
  to: HSN
  map:
    contacts:
    - [BDUL, HSNL, 3]
    - [BDUR, HSNR, 8]
    normalize: true
  group: [out_BDU, in_HSN]
  scale: 0.01762
- from: BDU
  to: ADA
  map:
    contacts:
    - [BDUL, ADAL, 2]
    normalize: true
  group: [out_BDU, in_ADA]
  scale: 0.01762
- from: BDU
  to: AVH
  map:
    contacts:
    - [BDUL, AVHL, 2]
    - [BDUR, AVHL, 2]
    normalize: true
  group: [out_BDU, in_AVH]
  scale: 0.01762
- from: BDU
  to: AVJ
  map:
    contacts:
    - [BDUL, AVJR, 2]
    - [BDUR, AVJL, 5]
    normalize: true
  group: [out_BDU, in_AVJ]
  scale: 0.01762
- from: BDU
  to: RMG
  map:
    contacts:
    - [BDUL, RMGL, 3]
    normalize: true
  group: [out_BDU, in_RMG]
  scale: 0.01762
- from: BDU
  to: SAAD
  map:
    contacts:
    - [BDUL, SAADL, 3]
    normalize: true
  group: [out_BDU, in_SAA]
  scale: 0.01762
- from: BDU
  to: ALM
  map:
    contacts:
    - [BDUL, ALML, 1]
    - [BDUR, ALMR, 4]
    normalize: true
  group: [out_BDU, in_ALM]
  scale: 0.01762
- from: BDU
  to: PVN
  map:
    contacts:
    - [BDUL, PVNL, 2]
    - [BDUL, PVNR, 4]
    - [BDUR, PVNL, 11]
    - [BDUR, PVNR, 5]
    normalize: true
  group: [out_BDU, in_PVN]
  scale: 0.01762
- from: BDU
  to: RIF
  map:
    contacts:
    - [BDUL, RIFL, 2]
    normalize: true
  group: [out_BDU, in_RIF]
  scale: 0.01762
- from: BDU
  to: ADE
  map:
    contacts:
    - [BDUL, ADEL, 6]
    - [BDUR, ADER, 4]
    normalize: true
  group: [out_BDU, in_ADE]
  scale: 0.01762
- from: BDU
  to: MD
  map:
    contacts:
    - [BDUL, MDL05, 3]
    - [BDUR, MDR06, 1]
    normalize: true
  group: [out_BDU, in_M]
  scale: 0.5285
- from: BDU
  to: URAD
  map:
    contacts:
    - [BDUL, URADL, 3]
    - [BDUR, URADR, 3]
    normalize: true
  group: [out_BDU, in_URA]
  scale: 0.01762
- from: BDU
  to: CEPV
  map:
    contacts:
    - [BDUR, CEPVR, 1]
    normalize: true
  group: [out_BDU, in_CEP]
  scale: 0.01762
- from: BDU
  to: AVB
  map:
    contacts:
    - [BDUR, AVBR, 1]
    normalize: true
  group: [out_BDU, in_AVB]
  scale: 0.01762
- from: BDU
  to: AVA
  map:
    contacts:
    - [BDUR, AVAL, 7]
    normalize: true
  group: [out_BDU, in_AVA]
  scale: 0.01762
- from: BDU
  to: PVC
  map:
    contacts:
    - [BDUR, PVCL, 3]
    normalize: true
  group: [out_BDU, in_PVC]
  scale: 0.01762
- from: BDU
  to: SDQ
  map:
    contacts:
    - [BDUR, SDQL, 2]
    normalize: true
  group: [out_BDU, in_SDQ]
  scale: 0.01762
- from: SMDD
  to: SAAV
  map:
    contacts:
    - [SMDDL, SAAVR, 1]
    normalize: true
  group: [out_SMD, in_SAA]
  scale: 0.01762
- from: SMDD
  to: URYD
  map:
    contacts:
    - [SMDDL, URYDL, 1]
    normalize: true
  group: [out_SMD, in_URY]
  scale: 0.01762
- from: AVM
  to: AVB
  map:
    contacts:
    - [AVM, AVBL, 13]
    - [AVM, AVBR, 9]
    normalize: true
  group: [out_AVM, in_AVB]
  scale: 0.01762
- from: AVM
  to: AVH
  map:
    contacts:
    - [AVM, AVHL, 3]
    normalize: true
  group: [out_AVM, in_AVH]
  scale: 0.01762
- from: AVM
  to: AVD
  map:
    contacts:
    - [AVM, AVDL, 1]
    - [AVM, AVDR, 1]
    normalize: true
  group: [out_AVM, in_AVD]
  scale: 0.01762
- from: AVM
  to: PVC
  map:
    contacts:
    - [AVM, PVCL, 10]
    - [AVM, PVCR, 17]
    normalize: true
  group: [out_AVM, in_PVC]
  scale: 0.01762
- from: AVM
  to: AVJ
  map:
    contacts:
    - [AVM, AVJR, 1]
    normalize: true
  group: [out_AVM, in_AVJ]
  scale: 0.01762
- from: AVM
  to: SIBV
  map:
    contacts:
    - [AVM, SIBVL, 4]
    normalize: true
  group: [out_AVM, in_SIB]
  scale: 0.01762
- from: AVM
  to: RID
  map:
    contacts:
    - [AVM, RID, 2]
    normalize: true
  group: [out_AVM, in_RID]
  scale: 0.01762
- from: AVM
  to: ADE
  map:
    contacts:
    - [AVM, ADER, 4]
    normalize: true
  group: [out_AVM, in_ADE]
  scale: 0.01762
- from: AVM
  to: PVR
  map:
    contacts:
    - [AVM, PVR, 6]
    normalize: true
  group: [out_AVM, in_PVR]
  scale: 0.01762
- from: AVM
  to: PVN
  map:
    contacts:
    - [AVM, PVNL, 4]
    - [AVM, PVNR, 3]
    normalize: true
  group: [out_AVM, in_PVN]
  scale: 0.01762
- from: AVM
  to: BDU
  map:
    contacts:
    - [AVM, BDUL, 3]
    - [AVM, BDUR, 5]
    normalize: true
  group: [out_AVM, in_BDU]
  scale: 0.01762
- from: AVM
  to: AVK
  map:
    contacts:
    - [AVM, AVKL, 1]
    normalize: true
  group: [out_AVM, in_AVK]
  scale: 0.01762
- from: AVM
  to: DA
  map:
    contacts:
    - [AVM, DA1, 2]
    normalize: true
  group: [out_AVM, in_A]
  scale: 0.01762
- from: AVM
  to: VA
  map:
    contacts:
    - [AVM, VA2, 1]
    normalize: true
  group: [out_AVM, in_A]
  scale: 0.01762
- from: AVM
  to: VB
  map:
    contacts:
    - [AVM, VB3, 1]
    normalize: true
  group: [out_AVM, in_B]
  scale: 0.01762
- from: PVN
  to: CEPD
  map:
    contacts:
    - [PVNR, CEPDL, 2]
    normalize: true
  group: [out_PVN, in_CEP]
  scale: 0.01762
- from: PVN
  to: HSN
  map:
    contacts:
    - [PVNR, HSNR, 1]
    normalize: true
  group: [out_PVN, in_HSN]
  scale: 0.01762
- from: PVN
  to: URX
  map:
    contacts:
    - [PVNR, URXL, 2]
    normalize: true
  group: [out_PVN, in_URX]
  scale: 0.01762
- from: PVN
  to: AVE
  map:
    contacts:
    - [PVNR, AVEL, 5]
    normalize: true
  group: [out_PVN, in_AVE]
  scale: 0.01762
- from: PVN
  to: ALM
  map:
    contacts:
    - [PVNR, ALML, 2]
    normalize: true
  group: [out_PVN, in_ALM]
  scale: 0.01762
- from: PVN
  to: PVR
  map:
    contacts:
    - [PVNR, PVR, 1]
    normalize: true
  group: [out_PVN, in_PVR]
  scale: 0.01762
- from: PVN
  to: DB
  map:
    contacts:
    - [PVNR, DB3, 1]
    normalize: true
  group: [out_PVN, in_B]
  scale: 0.01762
- from: PVN
  to: URB
  map:
    contacts:
    - [PVNR, URBL, 2]
    normalize: true
  group: [out_PVN, in_URB]
  scale: 0.01762
- from: PVN
  to: VC
  map:
    contacts:
    - [PVNR, VC2, 1]
    normalize: true
  group: [out_PVN, in_VC]
  scale: 0.01762
- from: AVK
  to: RMF
  map:
    contacts:
    - [AVKL, RMFL, 2]
    - [AVKR, RMFL, 2]
    normalize: true
  group: [out_AVK, in_RMF]
  scale: 0.01762
- from: AVK
  to: AVB
  map:
    contacts:
    - [AVKL, AVBL, 2]
    normalize: true
  group: [out_AVK, in_AVB]
  scale: 0.01762
- from: AVK
  to: RIV
  map:
    contacts:
    - [AVKL, RIVL, 5]
    normalize: true
  group: [out_AVK, in_RIV]
  scale: 0.01762
- from: AVK
  to: RIM
  map:
    contacts:
    - [AVKL, RIML, 3]
    - [AVKL, RIMR, 2]
    - [AVKR, RIML, 5]
    - [AVKR, RIMR, 3]
    normalize: true
  group: [out_AVK, in_RIM]
  scale: 0.01762
- from: AVK
  to: AVE
  map:
    contacts:
    - [AVKL, AVER, 2]
    - [AVKL, AVEL, 4]
    normalize: true
  group: [out_AVK, in_AVE]
  scale: 0.01762
- from: AVK
  to: SIAV
  map:
    contacts:
    - [AVKL, SIAVR, 2]
    normalize: true
  group: [out_AVK, in_SIA]
  scale: 0.01762
- from: AVK
  to: SAAD
  map:
    contacts:
    - [AVKL, SAADL, 1]
    - [AVKL, SAADR, 3]
    - [AVKR, SAADL, 2]
    normalize: true
  group: [out_AVK, in_SAA]
  scale: 0.01762
- from: AVK
  to: DVA
  map:
    contacts:
    - [AVKL, DVA, 1]
    normalize: true
  group: [out_AVK, in_DVA]
  scale: 0.01762
- from: AVK
  to: AVM
  map:
    contacts:
    - [AVKL, AVM, 2]
    normalize: true
  group: [out_AVK, in_AVM]
  scale: 0.01762
- from: AVK
  to: PDE
  map:
    contacts:
    - [AVKL, PDEL, 2]
    - [AVKL, PDER, 1]
    normalize: true
  group: [out_AVK, in_PDE]
  scale: 0.01762
- from: AVK
  to: VB
  map:
    contacts:
    - [AVKL, VB1, 3]
    normalize: true
  group: [out_AVK, in_B]
  scale: 0.01762
- from: AVK
  to: RMD
  map:
    contacts:
    - [AVKL, RMDL, 1]
    - [AVKR, RMDR, 2]
    - [AVKR, RMDL, 1]
    normalize: true
  group: [out_AVK, in_RMD]
  scale: 0.01762
- from: AVK
  to: SIBD
  map:
    contacts:
    - [AVKL, SIBDR, 2]
    normalize: true
  group: [out_AVK, in_SIB]
  scale: 0.01762
- from: AVK
  to: MV
  map:
    contacts:
    - [AVKL, MVR11, 3]
    - [AVKL, MVL11, 3]
    - [AVKL, MVR06, 2]
    - [AVKR, MVL11, 1]
    - [AVKR, MVR09, 1]
    - [AVKR, MVL09, 2]
    - [AVKR, MVR22, 3]
    normalize: true
  group: [out_AVK, in_M]
  scale: 0.5285
- from: DA
  to: FLP
  map:
    contacts:
    - [DA1, FLPR, 2]
    normalize: true
  group: [out_A, in_FLP]
  scale: 0.01762
- from: DA
  to: AS
  map:
    contacts:
    - [DA1, AS1, 13]
    - [DA2, AS2, 1]
    - [DA9, AS11, 1]
    - [DA3, AS4, 2]
    normalize: true
  group: [out_A, in_AS]
  scale: 0.01762
- from: VA
  to: AVA
  map:
    contacts:
    - [VA2, AVAL, 1]
    - [VA6, AVAR, 1]
    - [VA12, AVAL, 3]
    - [VA4, AVAR, 1]
    normalize: true
  group: [out_A, in_AVA]
  scale: 0.01762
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
  group: [out_A, in_M]
  scale: 0.5285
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
  group: [out_A, in_D]
  scale: 0.01762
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
  group: [out_A, in_A]
  scale: 0.01762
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
  group: [out_A, in_B]
  scale: 0.01762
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
  group: [out_A, in_D]
  scale: 0.01762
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
  group: [out_B, in_M]
  scale: 0.5285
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
  group: [out_B, in_D]
  scale: 0.01762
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
  group: [out_B, in_A]
  scale: 0.01762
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
  group: [out_B, in_D]
  scale: 0.01762
- from: PVM
  to: PVC
  map:
    contacts:
    - [PVM, PVCL, 1]
    - [PVM, PVCR, 2]
    normalize: true
  group: [out_PVM, in_PVC]
  scale: 0.01762
- from: PVM
  to: DVA
  map:
    contacts:
    - [PVM, DVA, 3]
    normalize: true
  group: [out_PVM, in_DVA]
  scale: 0.01762
- from: PVM
  to: PVR
  map:
    contacts:
    - [PVM, PVR, 3]
    normalize: true
  group: [out_PVM, in_PVR]
  scale: 0.01762
- from: PVM
  to: AVM
  map:
    contacts:
    - [PVM, AVM, 2]
    normalize: true
  group: [out_PVM, in_AVM]
  scale: 0.01762
- from: PVM
  to: AVK
  map:
    contacts:
    - [PVM, AVKL, 15]
    normalize: true
  group: [out_PVM, in_AVK]
  scale: 0.01762
- from: PVM
  to: PVM
  map:
    contacts:
    - [PVM, PVM, 6]
    normalize: true
  group: [out_PVM, in_PVM]
  scale: 0.01762
- from: PVM
  to: PDE
  map:
    contacts:
    - [PVM, PDEL, 10]
    - [PVM, PDER, 7]
    normalize: true
  group: [out_PVM, in_PDE]
  scale: 0.01762
- from: PVM
  to: MV
  map:
    contacts:
    - [PVM, MVR10, 2]
    normalize: true
  group: [out_PVM, in_M]
  scale: 0.5285
- from: PDE
  to: DVA
  map:
    contacts:
    - [PDEL, DVA, 7]
    - [PDER, DVA, 1]
    normalize: true
  group: [out_PDE, in_DVA]
  scale: 0.01762
- from: PDE
  to: PVR
  map:
    contacts:
    - [PDEL, PVR, 2]
    normalize: true
  group: [out_PDE, in_PVR]
  scale: 0.01762
- from: PDE
  to: AVK
  map:
    contacts:
    - [PDEL, AVKL, 5]
    - [PDER, AVKL, 16]
    normalize: true
  group: [out_PDE, in_AVK]
  scale: 0.01762
- from: PDE
  to: PVM
  map:
    contacts:
    - [PDEL, PVM, 3]
    - [PDER, PVM, 1]
    normalize: true
  group: [out_PDE, in_PVM]
  scale: 0.01762
- from: PDE
  to: PDE
  map:
    contacts:
    - [PDEL, PDER, 4]
    normalize: true
  group: [out_PDE, in_PDE]
  scale: 0.01762
- from: PDE
  to: PVC
  map:
    contacts:
    - [PDER, PVCL, 1]
    - [PDER, PVCR, 1]
    normalize: true
  group: [out_PDE, in_PVC]
  scale: 0.01762
- from: PDE
  to: VB
  map:
    contacts:
    - [PDER, VB2, 1]
    normalize: true
  group: [out_PDE, in_B]
  scale: 0.01762
- from: PLM
  to: AVA
  map:
    contacts:
    - [PLML, AVAL, 4]
    - [PLML, AVAR, 5]
    - [PLMR, AVAL, 3]
    - [PLMR, AVAR, 5]
    normalize: true
  group: [out_PLM, in_AVA]
  scale: 0.01762
- from: PLM
  to: AVD
  map:
    contacts:
    - [PLML, AVDR, 5]
    - [PLMR, AVDL, 8]
    - [PLMR, AVDR, 5]
    normalize: true
  group: [out_PLM, in_AVD]
  scale: 0.01762
- from: PLM
  to: DVA
  map:
    contacts:
    - [PLML, DVA, 9]
    - [PLMR, DVA, 19]
    normalize: true
  group: [out_PLM, in_DVA]
  scale: 0.01762
- from: PLM
  to: PDE
  map:
    contacts:
    - [PLML, PDEL, 16]
    - [PLML, PDER, 19]
    - [PLMR, PDEL, 18]
    - [PLMR, PDER, 10]
    normalize: true
  group: [out_PLM, in_PDE]
  scale: 0.01762
- from: PLM
  to: VA
  map:
    contacts:
    - [PLML, VA9, 6]
    normalize: true
  group: [out_PLM, in_A]
  scale: 0.01762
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
  group: [out_A, in_AS]
  scale: 0.01762
- from: FLP
  to: ADA
  map:
    contacts:
    - [FLPR, ADAL, 1]
    - [FLPR, ADAR, 1]
    normalize: true
  group: [out_FLP, in_ADA]
  scale: 0.01762
- from: FLP
  to: AVE
  map:
    contacts:
    - [FLPR, AVER, 7]
    - [FLPR, AVEL, 21]
    normalize: true
  group: [out_FLP, in_AVE]
  scale: 0.01762
- from: FLP
  to: AVJ
  map:
    contacts:
    - [FLPR, AVJL, 2]
    - [FLPR, AVJR, 2]
    normalize: true
  group: [out_FLP, in_AVJ]
  scale: 0.01762
- from: FLP
  to: VB
  map:
    contacts:
    - [FLPR, VB1, 1]
    normalize: true
  group: [out_FLP, in_B]
  scale: 0.01762
- from: ADE
  to: SMBV
  map:
    contacts:
    - [ADEL, SMBVL, 2]
    normalize: true
  group: [out_ADE, in_SMB]
  scale: 0.01762
- from: ADE
  to: RIV
  map:
    contacts:
    - [ADEL, RIVL, 2]
    - [ADEL, RIVR, 2]
    normalize: true
  group: [out_ADE, in_RIV]
  scale: 0.01762
- from: ADE
  to: RIH
  map:
    contacts:
    - [ADEL, RIH, 3]
    normalize: true
  group: [out_ADE, in_RIH]
  scale: 0.01762
- from: ADE
  to: AVH
  map:
    contacts:
    - [ADEL, AVHL, 2]
    normalize: true
  group: [out_ADE, in_AVH]
  scale: 0.01762
- from: ADE
  to: SMBD
  map:
    contacts:
    - [ADEL, SMBDR, 1]
    normalize: true
  group: [out_ADE, in_SMB]
  scale: 0.01762
- from: ADE
  to: RMH
  map:
    contacts:
    - [ADEL, RMHL, 1]
    - [ADEL, RMHR, 2]
    normalize: true
  group: [out_ADE, in_RMH]
  scale: 0.01762
- from: ADE
  to: SIAD
  map:
    contacts:
    - [ADEL, SIADR, 2]
    normalize: true
  group: [out_ADE, in_SIA]
  scale: 0.01762
- from: ADE
  to: SAAD
  map:
    contacts:
    - [ADEL, SAADR, 1]
    normalize: true
  group: [out_ADE, in_SAA]
  scale: 0.01762
- from: ADE
  to: ALM
  map:
    contacts:
    - [ADEL, ALML, 1]
    normalize: true
  group: [out_ADE, in_ALM]
  scale: 0.01762
- from: ADE
  to: RIF
  map:
    contacts:
    - [ADEL, RIFL, 1]
    normalize: true
  group: [out_ADE, in_RIF]
  scale: 0.01762
- from: ADE
  to: BDU
  map:
    contacts:
    - [ADEL, BDUL, 1]
    normalize: true
  group: [out_ADE, in_BDU]
  scale: 0.01762
- from: ADE
  to: VB
  map:
    contacts:
    - [ADEL, VB1, 2]
    normalize: true
  group: [out_ADE, in_B]
  scale: 0.01762
- from: ADE
  to: AVL
  map:
    contacts:
    - [ADEL, AVL, 1]
    normalize: true
  group: [out_ADE, in_AVL]
  scale: 0.01762
- from: ADE
  to: RME
  map:
    contacts:
    - [ADEL, RMER, 1]
    normalize: true
  group: [out_ADE, in_RME]
  scale: 0.01762
- from: ADE
  to: SIBD
  map:
    contacts:
    - [ADEL, SIBDR, 2]
    normalize: true
  group: [out_ADE, in_SIB]
  scale: 0.01762
- from: ADE
  to: MV
  map:
    contacts:
    - [ADEL, MVL01, 4]
    normalize: true
  group: [out_ADE, in_M]
  scale: 0.5285
- from: DD
  to: DA
  map:
    contacts:
    - [DD1, DA2, 3]
    - [DD2, DA3, 2]
    - [DD3, DA5, 1]
    normalize: true
  group: [out_D, in_A]
  scale: 0.01762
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
  group: [out_D, in_M]
  scale: 0.5285
- from: DD
  to: VD
  map:
    contacts:
    - [DD1, VD2, 1]
    - [DD6, VD13, 3]
    - [DD2, VD3, 1]
    - [DD2, VD4, 1]
    normalize: true
  group: [out_D, in_D]
  scale: 0.01762
- from: VA
  to: DA
  map:
    contacts:
    - [VA1, DA2, 1]
    - [VA12, DA8, 9]
    - [VA12, DA9, 17]
    normalize: true
  group: [out_A, in_A]
  scale: 0.01762
- from: VB
  to: RMF
  map:
    contacts:
    - [VB1, RMFL, 10]
    normalize: true
  group: [out_B, in_RMF]
  scale: 0.01762
- from: VB
  to: AIB
  map:
    contacts:
    - [VB1, AIBR, 2]
    normalize: true
  group: [out_B, in_AIB]
  scale: 0.01762
- from: VB
  to: ADA
  map:
    contacts:
    - [VB1, ADAL, 5]
    normalize: true
  group: [out_B, in_ADA]
  scale: 0.01762
- from: VB
  to: SMBV
  map:
    contacts:
    - [VB1, SMBVL, 3]
    normalize: true
  group: [out_B, in_SMB]
  scale: 0.01762
- from: VB
  to: RIM
  map:
    contacts:
    - [VB1, RIML, 10]
    normalize: true
  group: [out_B, in_RIM]
  scale: 0.01762
- from: VB
  to: SAAD
  map:
    contacts:
    - [VB1, SAADL, 18]
    - [VB1, SAADR, 5]
    normalize: true
  group: [out_B, in_SAA]
  scale: 0.01762
- from: VB
  to: SABD
  map:
    contacts:
    - [VB1, SABD, 1]
    normalize: true
  group: [out_B, in_SAB]
  scale: 0.01762
- from: VB
  to: VB
  map:
    contacts:
    - [VB1, VB2, 1]
    - [VB6, VB7, 1]
    - [VB4, VB5, 1]
    normalize: true
  group: [out_B, in_B]
  scale: 0.01762
- from: URYD
  to: AIZ
  map:
    contacts:
    - [URYDL, AIZL, 1]
    normalize: true
  group: [out_URY, in_AIZ]
  scale: 0.01762
- from: URYD
  to: RIB
  map:
    contacts:
    - [URYDL, RIBL, 8]
    - [URYDR, RIBR, 1]
    normalize: true
  group: [out_URY, in_RIB]
  scale: 0.01762
- from: URYD
  to: AVE
  map:
    contacts:
    - [URYDL, AVER, 9]
    - [URYDL, AVEL, 1]
    - [URYDR, AVER, 2]
    - [URYDR, AVEL, 5]
    normalize: true
  group: [out_URY, in_AVE]
  scale: 0.01762
- from: URYD
  to: IL1D
  map:
    contacts:
    - [URYDL, IL1DL, 3]
    - [URYDR, IL1DR, 5]
    normalize: true
  group: [out_URY, in_IL1_dv]
  scale: 0.01762
- from: URYD
  to: RMDD
  map:
    contacts:
    - [URYDL, RMDDR, 15]
    - [URYDR, RMDDL, 9]
    normalize: true
  group: [out_URY, in_RMD_dv]
  scale: 0.01762
- from: URYD
  to: SMDD
  map:
    contacts:
    - [URYDL, SMDDR, 3]
    - [URYDL, SMDDL, 2]
    - [URYDR, SMDDL, 11]
    normalize: true
  group: [out_URY, in_SMD]
  scale: 0.01762
- from: URYD
  to: RMDV
  map:
    contacts:
    - [URYDL, RMDVL, 18]
    - [URYDR, RMDVR, 12]
    normalize: true
  group: [out_URY, in_RMD_dv]
  scale: 0.01762
- from: URYD
  to: OLL
  map:
    contacts:
    - [URYDL, OLLL, 3]
    normalize: true
  group: [out_URY, in_OLL]
  scale: 0.01762
- from: URYD
  to: OLQD
  map:
    contacts:
    - [URYDL, OLQDL, 2]
    - [URYDR, OLQDR, 1]
    normalize: true
  group: [out_URY, in_OLQ]
  scale: 0.01762
- from: RIM
  to: ADA
  map:
    contacts:
    - [RIMR, ADAR, 9]
    normalize: true
  group: [out_RIM, in_ADA]
  scale: 0.01762
- from: RIM
  to: AVJ
  map:
    contacts:
    - [RIMR, AVJL, 4]
    normalize: true
  group: [out_RIM, in_AVJ]
  scale: 0.01762
- from: RIM
  to: RIS
  map:
    contacts:
    - [RIMR, RIS, 2]
    normalize: true
  group: [out_RIM, in_RIS]
  scale: 0.01762
- from: SABD
  to: SAAD
  map:
    contacts:
    - [SABD, SAADL, 4]
    - [SABD, SAADR, 4]
    normalize: true
  group: [out_SAB, in_SAA]
  scale: 0.01762
- from: SABD
  to: MD
  map:
    contacts:
    - [SABD, MDL03, 67]
    - [SABD, MDR04, 63]
    - [SABD, MDR03, 67]
    - [SABD, MDL06, 20]
    - [SABD, MDL01, 15]
    - [SABD, MDR01, 15]
    - [SABD, MDL04, 63]
    - [SABD, MDR06, 20]
    normalize: true
  group: [out_SAB, in_M]
  scale: 0.5285
- from: VA
  to: PVC
  map:
    contacts:
    - [VA12, PVCL, 3]
    - [VA12, PVCR, 4]
    normalize: true
  group: [out_A, in_PVC]
  scale: 0.01762
- from: VA
  to: DB
  map:
    contacts:
    - [VA12, DB7, 10]
    normalize: true
  group: [out_A, in_B]
  scale: 0.01762
- from: VA
  to: PHC
  map:
    contacts:
    - [VA12, PHCR, 1]
    normalize: true
  group: [out_A, in_PHC]
  scale: 0.01762
- from: VA
  to: LUA
  map:
    contacts:
    - [VA12, LUAL, 2]
    normalize: true
  group: [out_A, in_LUA]
  scale: 0.01762
- from: VB
  to: PVC
  map:
    contacts:
    - [VB11, PVCR, 1]
    normalize: true
  group: [out_B, in_PVC]
  scale: 0.01762
- from: VB
  to: PVW
  map:
    contacts:
    - [VB11, PVWL, 1]
    - [VB11, PVWR, 1]
    normalize: true
  group: [out_B, in_PVW]
  scale: 0.01762
- from: PVD
  to: AVA
  map:
    contacts:
    - [PVDL, AVAL, 13]
    - [PVDL, AVAR, 29]
    - [PVDR, AVAL, 9]
    - [PVDR, AVAR, 30]
    normalize: true
  group: [out_PVD, in_AVA]
  scale: 0.01762
- from: PVD
  to: AVF
  map:
    contacts:
    - [PVDL, AVFL, 1]
    normalize: true
  group: [out_PVD, in_AVF]
  scale: 0.01762
- from: PVD
  to: AVD
  map:
    contacts:
    - [PVDL, AVDL, 1]
    - [PVDL, AVDR, 1]
    - [PVDR, AVDL, 1]
    normalize: true
  group: [out_PVD, in_AVD]
  scale: 0.01762
- from: PVD
  to: PVC
  map:
    contacts:
    - [PVDL, PVCL, 13]
    - [PVDL, PVCR, 36]
    - [PVDR, PVCL, 29]
    - [PVDR, PVCR, 29]
    normalize: true
  group: [out_PVD, in_PVC]
  scale: 0.01762
- from: PVD
  to: PVP
  map:
    contacts:
    - [PVDL, PVPL, 1]
    normalize: true
  group: [out_PVD, in_PVP]
  scale: 0.01762
- from: PVD
  to: AVG
  map:
    contacts:
    - [PVDL, AVG, 8]
    normalize: true
  group: [out_PVD, in_AVG]
  scale: 0.01762
- from: PVD
  to: PVD
  map:
    contacts:
    - [PVDL, PVDR, 10]
    - [PVDR, PVDL, 2]
    normalize: true
  group: [out_PVD, in_PVD]
  scale: 0.01762
- from: PVD
  to: DD
  map:
    contacts:
    - [PVDL, DD5, 3]
    normalize: true
  group: [out_PVD, in_D]
  scale: 0.01762
- from: PVD
  to: VD
  map:
    contacts:
    - [PVDL, VD10, 3]
    normalize: true
  group: [out_PVD, in_D]
  scale: 0.01762
- from: PVD
  to: DVA
  map:
    contacts:
    - [PVDR, DVA, 5]
    normalize: true
  group: [out_PVD, in_DVA]
  scale: 0.01762
- from: PVD
  to: PVR
  map:
    contacts:
    - [PVDR, PVR, 4]
    normalize: true
  group: [out_PVD, in_PVR]
  scale: 0.01762
- from: PVD
  to: VA
  map:
    contacts:
    - [PVDR, VA9, 2]
    - [PVDR, VA12, 3]
    normalize: true
  group: [out_PVD, in_A]
  scale: 0.01762
- from: PVD
  to: VB
  map:
    contacts:
    - [PVDR, VB5, 2]
    - [PVDR, VB6, 4]
    normalize: true
  group: [out_PVD, in_B]
  scale: 0.01762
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
  group: [out_D, in_M]
  scale: 0.5285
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
  group: [out_D, in_A]
  scale: 0.01762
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
  group: [out_D, in_B]
  scale: 0.01762
- from: VB
  to: DVA
  map:
    contacts:
    - [VB6, DVA, 1]
    normalize: true
  group: [out_B, in_DVA]
  scale: 0.01762
- from: VB
  to: PVN
  map:
    contacts:
    - [VB6, PVNR, 1]
    normalize: true
  group: [out_B, in_PVN]
  scale: 0.01762
- from: OLL
  to: URYD
  map:
    contacts:
    - [OLLL, URYDL, 2]
    normalize: true
  group: [out_OLL, in_URY]
  scale: 0.01762
- from: OLL
  to: URYV
  map:
    contacts:
    - [OLLL, URYVL, 1]
    normalize: true
  group: [out_OLL, in_URY]
  scale: 0.01762
- from: IL1
  to: IL2
  map:
    contacts:
    - [IL1L, IL2L, 1]
    normalize: true
  group: [out_IL1, in_IL2]
  scale: 0.01762
- from: IL1
  to: AVE
  map:
    contacts:
    - [IL1L, AVER, 5]
    - [IL1R, AVER, 5]
    - [IL1R, AVEL, 2]
    normalize: true
  group: [out_IL1, in_AVE]
  scale: 0.01762
- from: IL1
  to: RMG
  map:
    contacts:
    - [IL1L, RMGL, 1]
    normalize: true
  group: [out_IL1, in_RMG]
  scale: 0.01762
- from: IL1
  to: RMDD
  map:
    contacts:
    - [IL1L, RMDDL, 20]
    - [IL1R, RMDDL, 8]
    - [IL1R, RMDDR, 12]
    normalize: true
  group: [out_IL1, in_RMD_dv]
  scale: 0.01762
- from: IL1
  to: RMD
  map:
    contacts:
    - [IL1L, RMDR, 9]
    - [IL1R, RMDR, 4]
    - [IL1R, RMDL, 11]
    normalize: true
  group: [out_IL1, in_RMD]
  scale: 0.01762
- from: IL1
  to: RMDV
  map:
    contacts:
    - [IL1L, RMDVL, 22]
    - [IL1L, RMDVR, 5]
    - [IL1R, RMDVL, 8]
    - [IL1R, RMDVR, 17]
    normalize: true
  group: [out_IL1, in_RMD_dv]
  scale: 0.01762
- from: IL1
  to: ADE
  map:
    contacts:
    - [IL1L, ADEL, 3]
    normalize: true
  group: [out_IL1, in_ADE]
  scale: 0.01762
- from: IL1
  to: OLL
  map:
    contacts:
    - [IL1L, OLLL, 1]
    - [IL1R, OLLR, 1]
    normalize: true
  group: [out_IL1, in_OLL]
  scale: 0.01762
- from: IL1
  to: URB
  map:
    contacts:
    - [IL1L, URBL, 1]
    normalize: true
  group: [out_IL1, in_URB]
  scale: 0.01762
- from: IL1
  to: RME
  map:
    contacts:
    - [IL1L, RMER, 4]
    - [IL1R, RMEL, 5]
    normalize: true
  group: [out_IL1, in_RME]
  scale: 0.01762
- from: IL1
  to: MD
  map:
    contacts:
    - [IL1L, MDL03, 16]
    - [IL1L, MDL05, 7]
    - [IL1L, MDL04, 15]
    - [IL1R, MDR04, 3]
    - [IL1R, MDR03, 16]
    - [IL1R, MDR05, 13]
    normalize: true
  group: [out_IL1, in_M]
  scale: 0.5285
- from: IL1
  to: MV
  map:
    contacts:
    - [IL1L, MVL01, 20]
    - [IL1L, MVL02, 6]
    - [IL1L, MVL04, 4]
    - [IL1R, MVR04, 19]
    normalize: true
  group: [out_IL1, in_M]
  scale: 0.5285
- from: IL1
  to: URAV
  map:
    contacts:
    - [IL1L, URAVL, 4]
    normalize: true
  group: [out_IL1, in_URA]
  scale: 0.01762
- from: URB
  to: RMDD
  map:
    contacts:
    - [URBL, RMDDR, 2]
    normalize: true
  group: [out_URB, in_RMD_dv]
  scale: 0.01762
- from: URB
  to: PVR
  map:
    contacts:
    - [URBL, PVR, 1]
    normalize: true
  group: [out_URB, in_PVR]
  scale: 0.01762
- from: URB
  to: RMH
  map:
    contacts:
    - [URBL, RMHR, 5]
    normalize: true
  group: [out_URB, in_RMH]
  scale: 0.01762
- from: URB
  to: URYD
  map:
    contacts:
    - [URBL, URYDL, 1]
    normalize: true
  group: [out_URB, in_URY]
  scale: 0.01762
- from: URB
  to: URB
  map:
    contacts:
    - [URBL, URBL, 1]
    normalize: true
  group: [out_URB, in_URB]
  scale: 0.01762
- from: AVL
  to: HSN
  map:
    contacts:
    - [AVL, HSNR, 2]
    normalize: true
  group: [out_AVL, in_HSN]
  scale: 0.01762
- from: AVL
  to: PVP
  map:
    contacts:
    - [AVL, PVPR, 2]
    normalize: true
  group: [out_AVL, in_PVP]
  scale: 0.01762
- from: AVL
  to: AVE
  map:
    contacts:
    - [AVL, AVEL, 3]
    normalize: true
  group: [out_AVL, in_AVE]
  scale: 0.01762
- from: AVL
  to: RIS
  map:
    contacts:
    - [AVL, RIS, 1]
    normalize: true
  group: [out_AVL, in_RIS]
  scale: 0.01762
- from: AVL
  to: DD
  map:
    contacts:
    - [AVL, DD1, 4]
    - [AVL, DD6, 1]
    normalize: true
  group: [out_AVL, in_D]
  scale: 0.01762
- from: AVL
  to: RIM
  map:
    contacts:
    - [AVL, RIMR, 2]
    normalize: true
  group: [out_AVL, in_RIM]
  scale: 0.01762
- from: AVL
  to: SABD
  map:
    contacts:
    - [AVL, SABD, 9]
    normalize: true
  group: [out_AVL, in_SAB]
  scale: 0.01762
- from: AVL
  to: DVC
  map:
    contacts:
    - [AVL, DVC, 2]
    normalize: true
  group: [out_AVL, in_DVC]
  scale: 0.01762
- from: AVL
  to: MV
  map:
    contacts:
    - [AVL, MVR08, 4]
    - [AVL, MVR11, 2]
    - [AVL, MVL10, 5]
    - [AVL, MVL11, 4]
    - [AVL, MVL12, 1]
    - [AVL, MVL15, 1]
    normalize: true
  group: [out_AVL, in_M]
  scale: 0.5285
- from: AVL
  to: AVK
  map:
    contacts:
    - [AVL, AVKR, 2]
    normalize: true
  group: [out_AVL, in_AVK]
  scale: 0.01762
- from: AVL
  to: VC
  map:
    contacts:
    - [AVL, VC2, 2]
    - [AVL, VC1, 2]
    - [AVL, VC6, 1]
    normalize: true
  group: [out_AVL, in_VC]
  scale: 0.01762
- from: AVL
  to: DVB
  map:
    contacts:
    - [AVL, DVB, 1]
    normalize: true
  group: [out_AVL, in_DVB]
  scale: 0.01762
- from: AVL
  to: PVW
  map:
    contacts:
    - [AVL, PVWL, 1]
    normalize: true
  group: [out_AVL, in_PVW]
  scale: 0.01762
- from: AVL
  to: VD
  map:
    contacts:
    - [AVL, VD12, 3]
    normalize: true
  group: [out_AVL, in_D]
  scale: 0.01762
- from: AVL
  to: SABV
  map:
    contacts:
    - [AVL, SABVL, 9]
    - [AVL, SABVR, 6]
    normalize: true
  group: [out_AVL, in_SAB]
  scale: 0.01762
- from: RME
  to: RMH
  map:
    contacts:
    - [RMER, RMHR, 3]
    normalize: true
  group: [out_RME, in_RMH]
  scale: 0.01762
- from: RME
  to: IL1
  map:
    contacts:
    - [RMER, IL1L, 4]
    - [RMEL, IL1R, 2]
    normalize: true
  group: [out_RME, in_IL1]
  scale: 0.01762
- from: RME
  to: RME
  map:
    contacts:
    - [RMER, RMER, 5]
    normalize: true
  group: [out_RME, in_RME]
  scale: 0.01762
- from: RME
  to: MD
  map:
    contacts:
    - [RMER, MDL03, 45]
    - [RMER, MDL04, 4]
    - [RMEL, MDR03, 22]
    - [RMEL, MDR05, 7]
    normalize: true
  group: [out_RME, in_M]
  scale: 0.5285
- from: RME
  to: MV
  map:
    contacts:
    - [RMER, MVL01, 14]
    - [RMER, MVL04, 7]
    - [RMEL, MVR04, 9]
    normalize: true
  group: [out_RME, in_M]
  scale: 0.5285
- from: RMD
  to: RIV
  map:
    contacts:
    - [RMDL, RIVL, 1]
    normalize: true
  group: [out_RMD, in_RIV]
  scale: 0.01762
- from: RMD
  to: URX
  map:
    contacts:
    - [RMDL, URXR, 1]
    normalize: true
  group: [out_RMD, in_URX]
  scale: 0.01762
- from: RMD
  to: SMBV
  map:
    contacts:
    - [RMDL, SMBVR, 2]
    normalize: true
  group: [out_RMD, in_SMB]
  scale: 0.01762
- from: RMD
  to: RIB
  map:
    contacts:
    - [RMDL, RIBR, 1]
    normalize: true
  group: [out_RMD, in_RIB]
  scale: 0.01762
- from: RMD
  to: RMH
  map:
    contacts:
    - [RMDL, RMHL, 3]
    normalize: true
  group: [out_RMD, in_RMH]
  scale: 0.01762
- from: RMD
  to: ADE
  map:
    contacts:
    - [RMDL, ADER, 3]
    normalize: true
  group: [out_RMD, in_ADE]
  scale: 0.01762
- from: RMD
  to: SIBV
  map:
    contacts:
    - [RMDL, SIBVR, 3]
    normalize: true
  group: [out_RMD, in_SIB]
  scale: 0.01762
- from: RMD
  to: RMF
  map:
    contacts:
    - [RMDL, RMFR, 1]
    normalize: true
  group: [out_RMD, in_RMF]
  scale: 0.01762
- from: SIBD
  to: SIAD
  map:
    contacts:
    - [SIBDR, SIADR, 2]
    - [SIBDL, SIADL, 2]
    normalize: true
  group: [out_SIB, in_SIA]
  scale: 0.01762
- from: SIBD
  to: SMDD
  map:
    contacts:
    - [SIBDR, SMDDR, 10]
    normalize: true
  group: [out_SIB, in_SMD]
  scale: 0.01762
- from: SIBD
  to: MD
  map:
    contacts:
    - [SIBDR, MDL05, 3]
    - [SIBDR, MDR04, 1]
    - [SIBDR, MDL06, 1]
    - [SIBDR, MDL13, 3]
    - [SIBDR, MDL14, 3]
    - [SIBDR, MDL07, 3]
    - [SIBDR, MDL08, 4]
    - [SIBDR, MDL09, 3]
    - [SIBDR, MDL10, 3]
    - [SIBDR, MDL11, 3]
    - [SIBDR, MDL12, 3]
    - [SIBDR, MDL15, 3]
    - [SIBDR, MDL16, 1]
    - [SIBDL, MDR05, 3]
    - [SIBDL, MDR07, 3]
    - [SIBDL, MDR06, 1]
    - [SIBDL, MDR10, 3]
    - [SIBDL, MDR08, 4]
    - [SIBDL, MDR09, 3]
    - [SIBDL, MDR11, 3]
    - [SIBDL, MDR12, 3]
    - [SIBDL, MDR13, 3]
    - [SIBDL, MDR14, 3]
    - [SIBDL, MDR15, 3]
    - [SIBDL, MDR16, 1]
    normalize: true
  group: [out_SIB, in_M]
  scale: 0.5285
- from: IL1
  to: URX
  map:
    contacts:
    - [IL1R, URXR, 1]
    normalize: true
  group: [out_IL1, in_URX]
  scale: 0.01762
- from: IL1
  to: RMH
  map:
    contacts:
    - [IL1R, RMHL, 3]
    normalize: true
  group: [out_IL1, in_RMH]
  scale: 0.01762
- from: SMDV
  to: AIB
  map:
    contacts:
    - [SMDVR, AIBR, 1]
    normalize: true
  group: [out_SMD, in_AIB]
  scale: 0.01762
- from: SMDV
  to: RIM
  map:
    contacts:
    - [SMDVR, RIML, 1]
    normalize: true
  group: [out_SMD, in_RIM]
  scale: 0.01762
- from: SMDV
  to: AVA
  map:
    contacts:
    - [SMDVR, AVAR, 1]
    normalize: true
  group: [out_SMD, in_AVA]
  scale: 0.01762
- from: SMDV
  to: AVE
  map:
    contacts:
    - [SMDVR, AVER, 1]
    normalize: true
  group: [out_SMD, in_AVE]
  scale: 0.01762
- from: SMDV
  to: VB
  map:
    contacts:
    - [SMDVR, VB1, 1]
    normalize: true
  group: [out_SMD, in_B]
  scale: 0.01762
- from: SMDV
  to: RMED
  map:
    contacts:
    - [SMDVR, RMED, 9]
    normalize: true
  group: [out_SMD, in_RME_dv]
  scale: 0.01762
- from: VB
  to: AVE
  map:
    contacts:
    - [VB2, AVEL, 1]
    normalize: true
  group: [out_B, in_AVE]
  scale: 0.01762
- from: VB
  to: VC
  map:
    contacts:
    - [VB2, VC2, 1]
    normalize: true
  group: [out_B, in_VC]
  scale: 0.01762
- from: PHA
  to: PVQ
  map:
    contacts:
    - [PHAL, PVQL, 3]
    - [PHAR, PVQL, 4]
    - [PHAR, PVQR, 1]
    normalize: true
  group: [out_PHA, in_PVQ]
  scale: 0.01762
- from: PHA
  to: AVH
  map:
    contacts:
    - [PHAL, AVHR, 1]
    - [PHAL, AVHL, 4]
    - [PHAR, AVHR, 1]
    normalize: true
  group: [out_PHA, in_AVH]
  scale: 0.01762
- from: PHA
  to: AVF
  map:
    contacts:
    - [PHAL, AVFL, 4]
    normalize: true
  group: [out_PHA, in_AVF]
  scale: 0.01762
- from: PHA
  to: AVD
  map:
    contacts:
    - [PHAL, AVDR, 2]
    - [PHAR, AVDR, 2]
    normalize: true
  group: [out_PHA, in_AVD]
  scale: 0.01762
- from: PHA
  to: DVA
  map:
    contacts:
    - [PHAL, DVA, 2]
    - [PHAR, DVA, 6]
    normalize: true
  group: [out_PHA, in_DVA]
  scale: 0.01762
- from: PHA
  to: PHB
  map:
    contacts:
    - [PHAL, PHBL, 7]
    - [PHAL, PHBR, 10]
    - [PHAR, PHBL, 3]
    - [PHAR, PHBR, 8]
    normalize: true
  group: [out_PHA, in_PHB]
  scale: 0.01762
- from: PHA
  to: AVG
  map:
    contacts:
    - [PHAL, AVG, 11]
    - [PHAR, AVG, 9]
    normalize: true
  group: [out_PHA, in_AVG]
  scale: 0.01762
- from: PHA
  to: DA
  map:
    contacts:
    - [PHAL, DA8, 3]
    - [PHAR, DA8, 2]
    normalize: true
  group: [out_PHA, in_A]
  scale: 0.01762
- from: PHA
  to: PHA
  map:
    contacts:
    - [PHAL, PHAR, 13]
    - [PHAR, PHAL, 11]
    normalize: true
  group: [out_PHA, in_PHA]
  scale: 0.01762
- from: PHA
  to: PVP
  map:
    contacts:
    - [PHAR, PVPL, 3]
    normalize: true
  group: [out_PHA, in_PVP]
  scale: 0.01762
- from: PHA
  to: PVT
  map:
    contacts:
    - [PHAR, PVT, 2]
    normalize: true
  group: [out_PHA, in_PVT]
  scale: 0.01762
- from: PHB
  to: PHC
  map:
    contacts:
    - [PHBR, PHCL, 1]
    - [PHBR, PHCR, 3]
    normalize: true
  group: [out_PHB, in_PHC]
  scale: 0.01762
- from: PVT
  to: AIB
  map:
    contacts:
    - [PVT, AIBL, 5]
    - [PVT, AIBR, 10]
    normalize: true
  group: [out_PVT, in_AIB]
  scale: 0.01762
- from: PVT
  to: RMF
  map:
    contacts:
    - [PVT, RMFL, 3]
    - [PVT, RMFR, 7]
    normalize: true
  group: [out_PVT, in_RMF]
  scale: 0.01762
- from: PVT
  to: RIG
  map:
    contacts:
    - [PVT, RIGR, 6]
    - [PVT, RIGL, 1]
    normalize: true
  group: [out_PVT, in_RIG]
  scale: 0.01762
- from: PVT
  to: RIH
  map:
    contacts:
    - [PVT, RIH, 2]
    normalize: true
  group: [out_PVT, in_RIH]
  scale: 0.01762
- from: PVT
  to: RIS
  map:
    contacts:
    - [PVT, RIS, 1]
    normalize: true
  group: [out_PVT, in_RIS]
  scale: 0.01762
- from: PVT
  to: AVK
  map:
    contacts:
    - [PVT, AVKL, 7]
    - [PVT, AVKR, 8]
    normalize: true
  group: [out_PVT, in_AVK]
  scale: 0.01762
- from: PVT
  to: AVL
  map:
    contacts:
    - [PVT, AVL, 3]
    normalize: true
  group: [out_PVT, in_AVL]
  scale: 0.01762
- from: PVT
  to: RMEV
  map:
    contacts:
    - [PVT, RMEV, 4]
    normalize: true
  group: [out_PVT, in_RME_dv]
  scale: 0.01762
- from: PVT
  to: DVC
  map:
    contacts:
    - [PVT, DVC, 3]
    normalize: true
  group: [out_PVT, in_DVC]
  scale: 0.01762
- from: PHC
  to: PVQ
  map:
    contacts:
    - [PHCL, PVQR, 2]
    - [PHCR, PVQR, 4]
    normalize: true
  group: [out_PHC, in_PVQ]
  scale: 0.01762
- from: PHC
  to: AVH
  map:
    contacts:
    - [PHCL, AVHR, 1]
    - [PHCR, AVHR, 2]
    normalize: true
  group: [out_PHC, in_AVH]
  scale: 0.01762
- from: PHC
  to: AVA
  map:
    contacts:
    - [PHCL, AVAL, 5]
    normalize: true
  group: [out_PHC, in_AVA]
  scale: 0.01762
- from: PHC
  to: PVC
  map:
    contacts:
    - [PHCL, PVCL, 7]
    - [PHCR, PVCR, 25]
    normalize: true
  group: [out_PHC, in_PVC]
  scale: 0.01762
- from: PHC
  to: DVA
  map:
    contacts:
    - [PHCL, DVA, 12]
    - [PHCR, DVA, 22]
    normalize: true
  group: [out_PHC, in_DVA]
  scale: 0.01762
- from: PHC
  to: VA
  map:
    contacts:
    - [PHCL, VA12, 6]
    - [PHCR, VA12, 8]
    normalize: true
  group: [out_PHC, in_A]
  scale: 0.01762
- from: PHC
  to: PHA
  map:
    contacts:
    - [PHCL, PHAR, 1]
    - [PHCR, PHAR, 2]
    normalize: true
  group: [out_PHC, in_PHA]
  scale: 0.01762
- from: PHC
  to: PHC
  map:
    contacts:
    - [PHCL, PHCR, 2]
    - [PHCR, PHCL, 4]
    normalize: true
  group: [out_PHC, in_PHC]
  scale: 0.01762
- from: PHC
  to: LUA
  map:
    contacts:
    - [PHCL, LUAL, 2]
    - [PHCR, LUAR, 6]
    normalize: true
  group: [out_PHC, in_LUA]
  scale: 0.01762
- from: PHC
  to: DA
  map:
    contacts:
    - [PHCL, DA9, 1]
    - [PHCR, DA9, 23]
    normalize: true
  group: [out_PHC, in_A]
  scale: 0.01762
- from: LUA
  to: PHB
  map:
    contacts:
    - [LUAL, PHBL, 2]
    normalize: true
  group: [out_LUA, in_PHB]
  scale: 0.01762
- from: DA
  to: DVA
  map:
    contacts:
    - [DA9, DVA, 1]
    normalize: true
  group: [out_A, in_DVA]
  scale: 0.01762
- from: DA
  to: VA
  map:
    contacts:
    - [DA9, VA12, 1]
    - [DA9, VA11, 1]
    normalize: true
  group: [out_A, in_A]
  scale: 0.01762
- from: IL2D
  to: RIP
  map:
    contacts:
    - [IL2DL, RIPL, 28]
    - [IL2DR, RIPL, 1]
    - [IL2DR, RIPR, 43]
    normalize: true
  group: [out_IL2_dv, in_RIP]
  scale: 0.01762
- from: IL2D
  to: RIB
  map:
    contacts:
    - [IL2DL, RIBL, 1]
    normalize: true
  group: [out_IL2_dv, in_RIB]
  scale: 0.01762
- from: IL2D
  to: AVB
  map:
    contacts:
    - [IL2DL, AVBR, 2]
    normalize: true
  group: [out_IL2_dv, in_AVB]
  scale: 0.01762
- from: IL2D
  to: AUA
  map:
    contacts:
    - [IL2DL, AUAL, 2]
    normalize: true
  group: [out_IL2_dv, in_AUA]
  scale: 0.01762
- from: IL2D
  to: RIH
  map:
    contacts:
    - [IL2DL, RIH, 2]
    normalize: true
  group: [out_IL2_dv, in_RIH]
  scale: 0.01762
- from: IL2D
  to: IL1D
  map:
    contacts:
    - [IL2DL, IL1DL, 17]
    - [IL2DR, IL1DR, 28]
    normalize: true
  group: [out_IL2_dv, in_IL1_dv]
  scale: 0.01762
- from: IL2D
  to: RMH
  map:
    contacts:
    - [IL2DL, RMHL, 1]
    normalize: true
  group: [out_IL2_dv, in_RMH]
  scale: 0.01762
- from: IL2D
  to: RME
  map:
    contacts:
    - [IL2DL, RMER, 8]
    - [IL2DL, RMEL, 11]
    - [IL2DR, RMER, 11]
    - [IL2DR, RMEL, 12]
    normalize: true
  group: [out_IL2_dv, in_RME]
  scale: 0.01762
- from: IL2D
  to: IL2D
  map:
    contacts:
    - [IL2DL, IL2DL, 2]
    normalize: true
  group: [out_IL2_dv, in_IL2_dv]
  scale: 0.01762
- from: IL2D
  to: OLQD
  map:
    contacts:
    - [IL2DL, OLQDL, 2]
    - [IL2DR, OLQDR, 2]
    normalize: true
  group: [out_IL2_dv, in_OLQ]
  scale: 0.01762
- from: IL2D
  to: URAD
  map:
    contacts:
    - [IL2DL, URADL, 8]
    - [IL2DR, URADR, 5]
    normalize: true
  group: [out_IL2_dv, in_URA]
  scale: 0.01762
- from: IL2D
  to: RMED
  map:
    contacts:
    - [IL2DL, RMED, 2]
    - [IL2DR, RMED, 3]
    normalize: true
  group: [out_IL2_dv, in_RME_dv]
  scale: 0.01762
- from: IL2D
  to: RMEV
  map:
    contacts:
    - [IL2DL, RMEV, 1]
    - [IL2DR, RMEV, 5]
    normalize: true
  group: [out_IL2_dv, in_RME_dv]
  scale: 0.01762
- from: OLQD
  to: CEPD
  map:
    contacts:
    - [OLQDL, CEPDL, 3]
    normalize: true
  group: [out_OLQ, in_CEP]
  scale: 0.01762
- from: OLQD
  to: RIH
  map:
    contacts:
    - [OLQDL, RIH, 3]
    - [OLQDR, RIH, 2]
    normalize: true
  group: [out_OLQ, in_RIH]
  scale: 0.01762
- from: OLQD
  to: RIC
  map:
    contacts:
    - [OLQDL, RICR, 6]
    - [OLQDR, RICL, 2]
    - [OLQDR, RICR, 2]
    normalize: true
  group: [out_OLQ, in_RIC]
  scale: 0.01762
- from: OLQD
  to: SIBV
  map:
    contacts:
    - [OLQDL, SIBVL, 10]
    - [OLQDR, SIBVR, 6]
    normalize: true
  group: [out_OLQ, in_SIB]
  scale: 0.01762
- from: OLQD
  to: RMDD
  map:
    contacts:
    - [OLQDL, RMDDL, 1]
    - [OLQDL, RMDDR, 10]
    - [OLQDR, RMDDL, 11]
    normalize: true
  group: [out_OLQ, in_RMD_dv]
  scale: 0.01762
- from: OLQD
  to: RMH
  map:
    contacts:
    - [OLQDL, RMHL, 1]
    - [OLQDR, RMHR, 3]
    normalize: true
  group: [out_OLQ, in_RMH]
  scale: 0.01762
- from: OLQD
  to: URYD
  map:
    contacts:
    - [OLQDL, URYDL, 3]
    normalize: true
  group: [out_OLQ, in_URY]
  scale: 0.01762
- from: OLQD
  to: RME
  map:
    contacts:
    - [OLQDL, RMEL, 2]
    - [OLQDR, RMER, 1]
    normalize: true
  group: [out_OLQ, in_RME]
  scale: 0.01762
- from: OLQD
  to: RMED
  map:
    contacts:
    - [OLQDL, RMED, 1]
    normalize: true
  group: [out_OLQ, in_RME_dv]
  scale: 0.01762
- from: OLQD
  to: MD
  map:
    contacts:
    - [OLQDL, MDL06, 1]
    normalize: true
  group: [out_OLQ, in_M]
  scale: 0.5285
- from: URAD
  to: RIP
  map:
    contacts:
    - [URADL, RIPL, 12]
    - [URADR, RIPR, 16]
    normalize: true
  group: [out_URA, in_RIP]
  scale: 0.01762
- from: URAD
  to: RIH
  map:
    contacts:
    - [URADL, RIH, 3]
    normalize: true
  group: [out_URA, in_RIH]
  scale: 0.01762
- from: URAD
  to: IL1D
  map:
    contacts:
    - [URADL, IL1DL, 4]
    - [URADR, IL1DR, 3]
    normalize: true
  group: [out_URA, in_IL1_dv]
  scale: 0.01762
- from: URAD
  to: RME
  map:
    contacts:
    - [URADL, RMEL, 8]
    - [URADR, RMER, 1]
    normalize: true
  group: [out_URA, in_RME]
  scale: 0.01762
- from: URAD
  to: MD
  map:
    contacts:
    - [URADL, MDL06, 11]
    - [URADL, MDL01, 2]
    - [URADL, MDL02, 7]
    - [URADR, MDR04, 4]
    - [URADR, MDR03, 4]
    - [URADR, MDR05, 7]
    - [URADR, MDR02, 5]
    - [URADR, MDR01, 15]
    normalize: true
  group: [out_URA, in_M]
  scale: 0.5285
- from: RME
  to: OLL
  map:
    contacts:
    - [RMEL, OLLR, 1]
    normalize: true
  group: [out_RME, in_OLL]
  scale: 0.01762
- from: RME
  to: RIP
  map:
    contacts:
    - [RMEL, RIPR, 1]
    normalize: true
  group: [out_RME, in_RIP]
  scale: 0.01762
- from: RME
  to: RMEV
  map:
    contacts:
    - [RMEL, RMEV, 1]
    normalize: true
  group: [out_RME, in_RME_dv]
  scale: 0.01762
- from: RMED
  to: RIB
  map:
    contacts:
    - [RMED, RIBL, 1]
    - [RMED, RIBR, 1]
    normalize: true
  group: [out_RME_dv, in_RIB]
  scale: 0.01762
- from: RMED
  to: SMDD
  map:
    contacts:
    - [RMED, SMDDR, 4]
    - [RMED, SMDDL, 1]
    normalize: true
  group: [out_RME_dv, in_SMD]
  scale: 0.01762
- from: RMED
  to: RMED
  map:
    contacts:
    - [RMED, RMED, 1]
    normalize: true
  group: [out_RME_dv, in_RME_dv]
  scale: 0.01762
- from: RMED
  to: MV
  map:
    contacts:
    - [RMED, MVR03, 26]
    - [RMED, MVL02, 15]
    - [RMED, MVR02, 25]
    - [RMED, MVR06, 2]
    - [RMED, MVL03, 10]
    normalize: true
  group: [out_RME_dv, in_M]
  scale: 0.5285
- from: RMEV
  to: SMDV
  map:
    contacts:
    - [RMEV, SMDVL, 1]
    normalize: true
  group: [out_RME_dv, in_SMD]
  scale: 0.01762
- from: RMEV
  to: RIH
  map:
    contacts:
    - [RMEV, RIH, 2]
    normalize: true
  group: [out_RME_dv, in_RIH]
  scale: 0.01762
- from: RMEV
  to: RIB
  map:
    contacts:
    - [RMEV, RIBR, 2]
    normalize: true
  group: [out_RME_dv, in_RIB]
  scale: 0.01762
- from: RMEV
  to: RMDD
  map:
    contacts:
    - [RMEV, RMDDL, 1]
    - [RMEV, RMDDR, 1]
    normalize: true
  group: [out_RME_dv, in_RMD_dv]
  scale: 0.01762
- from: RMEV
  to: SMDD
  map:
    contacts:
    - [RMEV, SMDDR, 1]
    normalize: true
  group: [out_RME_dv, in_SMD]
  scale: 0.01762
- from: RMEV
  to: RIS
  map:
    contacts:
    - [RMEV, RIS, 1]
    normalize: true
  group: [out_RME_dv, in_RIS]
  scale: 0.01762
- from: RMEV
  to: RMED
  map:
    contacts:
    - [RMEV, RMED, 1]
    normalize: true
  group: [out_RME_dv, in_RME_dv]
  scale: 0.01762
- from: RMEV
  to: MD
  map:
    contacts:
    - [RMEV, MDR02, 5]
    - [RMEV, MDL01, 1]
    - [RMEV, MDL02, 5]
    - [RMEV, MDR07, 4]
    - [RMEV, MDR01, 9]
    - [RMEV, MDR06, 5]
    normalize: true
  group: [out_RME_dv, in_M]
  scale: 0.5285
- from: IL2D
  to: RIC
  map:
    contacts:
    - [IL2DR, RICL, 1]
    - [IL2DR, RICR, 2]
    normalize: true
  group: [out_IL2_dv, in_RIC]
  scale: 0.01762
- from: IL2D
  to: CEPD
  map:
    contacts:
    - [IL2DR, CEPDR, 2]
    normalize: true
  group: [out_IL2_dv, in_CEP]
  scale: 0.01762
- from: OLQD
  to: IL1D
  map:
    contacts:
    - [OLQDR, IL1DR, 1]
    normalize: true
  group: [out_OLQ, in_IL1_dv]
  scale: 0.01762
- from: IL1D
  to: OLL
  map:
    contacts:
    - [IL1DR, OLLR, 1]
    normalize: true
  group: [out_IL1_dv, in_OLL]
  scale: 0.01762
- from: IL1D
  to: PVR
  map:
    contacts:
    - [IL1DR, PVR, 5]
    normalize: true
  group: [out_IL1_dv, in_PVR]
  scale: 0.01762
- from: IL1D
  to: IL1
  map:
    contacts:
    - [IL1DR, IL1R, 2]
    normalize: true
  group: [out_IL1_dv, in_IL1]
  scale: 0.01762
- from: IL1D
  to: IL1D
  map:
    contacts:
    - [IL1DR, IL1DR, 1]
    normalize: true
  group: [out_IL1_dv, in_IL1_dv]
  scale: 0.01762
- from: IL1D
  to: URYD
  map:
    contacts:
    - [IL1DR, URYDR, 2]
    normalize: true
  group: [out_IL1_dv, in_URY]
  scale: 0.01762
- from: URAD
  to: URYD
  map:
    contacts:
    - [URADR, URYDR, 1]
    normalize: true
  group: [out_URA, in_URY]
  scale: 0.01762
- from: URAV
  to: RIB
  map:
    contacts:
    - [URAVL, RIBL, 1]
    normalize: true
  group: [out_URA, in_RIB]
  scale: 0.01762
- from: URAV
  to: AVE
  map:
    contacts:
    - [URAVL, AVER, 1]
    normalize: true
  group: [out_URA, in_AVE]
  scale: 0.01762
- from: URAV
  to: CEPV
  map:
    contacts:
    - [URAVL, CEPVL, 1]
    normalize: true
  group: [out_URA, in_CEP]
  scale: 0.01762
- from: URAV
  to: DVC
  map:
    contacts:
    - [URAVL, DVC, 1]
    normalize: true
  group: [out_URA, in_DVC]
  scale: 0.01762
- from: IL2V
  to: RIP
  map:
    contacts:
    - [IL2VL, RIPL, 36]
    - [IL2VR, RIPR, 43]
    normalize: true
  group: [out_IL2_dv, in_RIP]
  scale: 0.01762
- from: IL2V
  to: RIA
  map:
    contacts:
    - [IL2VL, RIAL, 4]
    - [IL2VR, RIAR, 2]
    normalize: true
  group: [out_IL2_dv, in_RIA]
  scale: 0.01762
- from: IL2V
  to: RIH
  map:
    contacts:
    - [IL2VL, RIH, 5]
    - [IL2VR, RIH, 5]
    normalize: true
  group: [out_IL2_dv, in_RIH]
  scale: 0.01762
- from: IL2V
  to: IL2
  map:
    contacts:
    - [IL2VL, IL2L, 1]
    normalize: true
  group: [out_IL2_dv, in_IL2]
  scale: 0.01762
- from: IL2V
  to: OLQV
  map:
    contacts:
    - [IL2VL, OLQVL, 6]
    - [IL2VR, OLQVR, 9]
    normalize: true
  group: [out_IL2_dv, in_OLQ]
  scale: 0.01762
- from: IL2V
  to: BAG
  map:
    contacts:
    - [IL2VL, BAGR, 1]
    normalize: true
  group: [out_IL2_dv, in_BAG]
  scale: 0.01762
- from: IL2V
  to: RME
  map:
    contacts:
    - [IL2VL, RMER, 6]
    - [IL2VL, RMEL, 7]
    - [IL2VR, RMER, 17]
    - [IL2VR, RMEL, 8]
    normalize: true
  group: [out_IL2_dv, in_RME]
  scale: 0.01762
- from: IL2V
  to: RMEV
  map:
    contacts:
    - [IL2VL, RMEV, 2]
    - [IL2VR, RMEV, 15]
    normalize: true
  group: [out_IL2_dv, in_RME_dv]
  scale: 0.01762
- from: IL2V
  to: URAV
  map:
    contacts:
    - [IL2VL, URAVL, 7]
    - [IL2VR, URAVR, 16]
    normalize: true
  group: [out_IL2_dv, in_URA]
  scale: 0.01762
- from: IL2V
  to: IL1V
  map:
    contacts:
    - [IL2VL, IL1VL, 27]
    - [IL2VR, IL1VR, 29]
    normalize: true
  group: [out_IL2_dv, in_IL1_dv]
  scale: 0.01762
- from: IL2V
  to: DVC
  map:
    contacts:
    - [IL2VL, DVC, 1]
    normalize: true
  group: [out_IL2_dv, in_DVC]
  scale: 0.01762
- from: IL1V
  to: RIP
  map:
    contacts:
    - [IL1VL, RIPL, 13]
    - [IL1VR, RIPR, 16]
    normalize: true
  group: [out_IL1_dv, in_RIP]
  scale: 0.01762
- from: IL1V
  to: OLQV
  map:
    contacts:
    - [IL1VL, OLQVL, 2]
    - [IL1VR, OLQVR, 5]
    normalize: true
  group: [out_IL1_dv, in_OLQ]
  scale: 0.01762
- from: IL1V
  to: RMDD
  map:
    contacts:
    - [IL1VL, RMDDL, 30]
    - [IL1VR, RMDDR, 40]
    normalize: true
  group: [out_IL1_dv, in_RMD_dv]
  scale: 0.01762
- from: IL1V
  to: RMH
  map:
    contacts:
    - [IL1VL, RMHL, 1]
    normalize: true
  group: [out_IL1_dv, in_RMH]
  scale: 0.01762
- from: IL1V
  to: IL1
  map:
    contacts:
    - [IL1VL, IL1L, 3]
    - [IL1VR, IL1R, 4]
    normalize: true
  group: [out_IL1_dv, in_IL1]
  scale: 0.01762
- from: IL1V
  to: AVL
  map:
    contacts:
    - [IL1VL, AVL, 1]
    normalize: true
  group: [out_IL1_dv, in_AVL]
  scale: 0.01762
- from: IL1V
  to: MV
  map:
    contacts:
    - [IL1VL, MVL01, 15]
    - [IL1VL, MVL02, 18]
    - [IL1VR, MVR04, 24]
    - [IL1VR, MVR02, 16]
    normalize: true
  group: [out_IL1_dv, in_M]
  scale: 0.5285
- from: IL1V
  to: URAV
  map:
    contacts:
    - [IL1VL, URAVL, 4]
    - [IL1VR, URAVR, 4]
    normalize: true
  group: [out_IL1_dv, in_URA]
  scale: 0.01762
- from: IL1V
  to: IL1V
  map:
    contacts:
    - [IL1VL, IL1VL, 5]
    normalize: true
  group: [out_IL1_dv, in_IL1_dv]
  scale: 0.01762
- from: IL1V
  to: RMDV
  map:
    contacts:
    - [IL1VL, RMDVR, 3]
    - [IL1VR, RMDVL, 5]
    normalize: true
  group: [out_IL1_dv, in_RMD_dv]
  scale: 0.01762
- from: IL1V
  to: URYV
  map:
    contacts:
    - [IL1VL, URYVL, 4]
    normalize: true
  group: [out_IL1_dv, in_URY]
  scale: 0.01762
- from: DVC
  to: RIB
  map:
    contacts:
    - [DVC, RIBL, 2]
    - [DVC, RIBR, 6]
    normalize: true
  group: [out_DVC, in_RIB]
  scale: 0.01762
- from: DVC
  to: AIB
  map:
    contacts:
    - [DVC, AIBL, 3]
    - [DVC, AIBR, 3]
    normalize: true
  group: [out_DVC, in_AIB]
  scale: 0.01762
- from: DVC
  to: RMF
  map:
    contacts:
    - [DVC, RMFL, 14]
    - [DVC, RMFR, 9]
    normalize: true
  group: [out_DVC, in_RMF]
  scale: 0.01762
- from: DVC
  to: RIG
  map:
    contacts:
    - [DVC, RIGR, 13]
    - [DVC, RIGL, 16]
    normalize: true
  group: [out_DVC, in_RIG]
  scale: 0.01762
- from: DVC
  to: AVB
  map:
    contacts:
    - [DVC, AVBL, 1]
    normalize: true
  group: [out_DVC, in_AVB]
  scale: 0.01762
- from: DVC
  to: AVA
  map:
    contacts:
    - [DVC, AVAL, 14]
    - [DVC, AVAR, 16]
    normalize: true
  group: [out_DVC, in_AVA]
  scale: 0.01762
- from: DVC
  to: RIV
  map:
    contacts:
    - [DVC, RIVR, 2]
    normalize: true
  group: [out_DVC, in_RIV]
  scale: 0.01762
- from: DVC
  to: AVK
  map:
    contacts:
    - [DVC, AVKL, 2]
    normalize: true
  group: [out_DVC, in_AVK]
  scale: 0.01762
- from: DVC
  to: PVD
  map:
    contacts:
    - [DVC, PVDR, 1]
    normalize: true
  group: [out_DVC, in_PVD]
  scale: 0.01762
- from: DVC
  to: PVT
  map:
    contacts:
    - [DVC, PVT, 1]
    normalize: true
  group: [out_DVC, in_PVT]
  scale: 0.01762
- from: DVC
  to: URAV
  map:
    contacts:
    - [DVC, URAVL, 1]
    normalize: true
  group: [out_DVC, in_URA]
  scale: 0.01762
- from: DVC
  to: MV
  map:
    contacts:
    - [DVC, MVR20, 2]
    normalize: true
  group: [out_DVC, in_M]
  scale: 0.5285
- from: DVC
  to: VD
  map:
    contacts:
    - [DVC, VD9, 2]
    normalize: true
  group: [out_DVC, in_D]
  scale: 0.01762
- from: IL2V
  to: ADL
  map:
    contacts:
    - [IL2VR, ADLR, 1]
    normalize: true
  group: [out_IL2_dv, in_ADL]
  scale: 0.01762
- from: IL2V
  to: URX
  map:
    contacts:
    - [IL2VR, URXR, 1]
    normalize: true
  group: [out_IL2_dv, in_URX]
  scale: 0.01762
- from: IL2V
  to: AVA
  map:
    contacts:
    - [IL2VR, AVAL, 1]
    normalize: true
  group: [out_IL2_dv, in_AVA]
  scale: 0.01762
- from: IL2V
  to: SIAD
  map:
    contacts:
    - [IL2VR, SIADR, 1]
    normalize: true
  group: [out_IL2_dv, in_SIA]
  scale: 0.01762
- from: IL2V
  to: RMED
  map:
    contacts:
    - [IL2VR, RMED, 2]
    normalize: true
  group: [out_IL2_dv, in_RME_dv]
  scale: 0.01762
- from: IL1V
  to: OLL
  map:
    contacts:
    - [IL1VR, OLLR, 1]
    normalize: true
  group: [out_IL1_dv, in_OLL]
  scale: 0.01762
- from: IL1V
  to: IL2V
  map:
    contacts:
    - [IL1VR, IL2VR, 2]
    normalize: true
  group: [out_IL1_dv, in_IL2_dv]
  scale: 0.01762
- from: URYD
  to: AWC
  map:
    contacts:
    - [URYDR, AWCL, 1]
    normalize: true
  group: [out_URY, in_AWC]
  scale: 0.01762
- from: URYD
  to: AVB
  map:
    contacts:
    - [URYDR, AVBL, 1]
    normalize: true
  group: [out_URY, in_AVB]
  scale: 0.01762
- from: URYD
  to: URX
  map:
    contacts:
    - [URYDR, URXR, 1]
    normalize: true
  group: [out_URY, in_URX]
  scale: 0.01762
- from: URYD
  to: CEPD
  map:
    contacts:
    - [URYDR, CEPDR, 3]
    normalize: true
  group: [out_URY, in_CEP]
  scale: 0.01762
- from: URYD
  to: SMDV
  map:
    contacts:
    - [URYDR, SMDVR, 3]
    normalize: true
  group: [out_URY, in_SMD]
  scale: 0.01762
- from: URYD
  to: RMED
  map:
    contacts:
    - [URYDR, RMED, 7]
    normalize: true
  group: [out_URY, in_RME_dv]
  scale: 0.01762
- from: URYD
  to: MD
  map:
    contacts:
    - [URYDR, MDR02, 2]
    normalize: true
  group: [out_URY, in_M]
  scale: 0.5285
- from: RMDV
  to: RIA
  map:
    contacts:
    - [RMDVR, RIAR, 1]
    normalize: true
  group: [out_RMD_dv, in_RIA]
  scale: 0.01762
- from: RMDV
  to: SMBD
  map:
    contacts:
    - [RMDVR, SMBDR, 1]
    normalize: true
  group: [out_RMD_dv, in_SMB]
  scale: 0.01762
- from: RMDV
  to: AVA
  map:
    contacts:
    - [RMDVR, AVAR, 1]
    normalize: true
  group: [out_RMD_dv, in_AVA]
  scale: 0.01762
- from: RMDV
  to: MD
  map:
    contacts:
    - [RMDVR, MDL03, 5]
    normalize: true
  group: [out_RMD_dv, in_M]
  scale: 0.5285
- from: RMDV
  to: IL1D
  map:
    contacts:
    - [RMDVR, IL1DR, 1]
    normalize: true
  group: [out_RMD_dv, in_IL1_dv]
  scale: 0.01762
- from: RMDV
  to: URAV
  map:
    contacts:
    - [RMDVR, URAVL, 8]
    normalize: true
  group: [out_RMD_dv, in_URA]
  scale: 0.01762
- from: RMDV
  to: SIBV
  map:
    contacts:
    - [RMDVR, SIBVR, 1]
    normalize: true
  group: [out_RMD_dv, in_SIB]
  scale: 0.01762
- from: SIBV
  to: AVD
  map:
    contacts:
    - [SIBVR, AVDR, 1]
    normalize: true
  group: [out_SIB, in_AVD]
  scale: 0.01762
- from: SIBV
  to: RID
  map:
    contacts:
    - [SIBVR, RID, 1]
    normalize: true
  group: [out_SIB, in_RID]
  scale: 0.01762
- from: SIBV
  to: MD
  map:
    contacts:
    - [SIBVR, MDR04, 1]
    normalize: true
  group: [out_SIB, in_M]
  scale: 0.5285
- from: URYV
  to: URX
  map:
    contacts:
    - [URYVL, URXL, 2]
    normalize: true
  group: [out_URY, in_URX]
  scale: 0.01762
- from: URYV
  to: RIH
  map:
    contacts:
    - [URYVL, RIH, 2]
    normalize: true
  group: [out_URY, in_RIH]
  scale: 0.01762
- from: URYV
  to: AVD
  map:
    contacts:
    - [URYVL, AVDR, 2]
    normalize: true
  group: [out_URY, in_AVD]
  scale: 0.01762
- from: URYV
  to: OLQV
  map:
    contacts:
    - [URYVL, OLQVL, 9]
    normalize: true
  group: [out_URY, in_OLQ]
  scale: 0.01762
- from: URYV
  to: AVJ
  map:
    contacts:
    - [URYVL, AVJR, 1]
    normalize: true
  group: [out_URY, in_AVJ]
  scale: 0.01762
- from: URYV
  to: RID
  map:
    contacts:
    - [URYVL, RID, 4]
    normalize: true
  group: [out_URY, in_RID]
  scale: 0.01762
- from: URYV
  to: RIS
  map:
    contacts:
    - [URYVL, RIS, 1]
    normalize: true
  group: [out_URY, in_RIS]
  scale: 0.01762
- from: URYV
  to: OLL
  map:
    contacts:
    - [URYVL, OLLL, 9]
    normalize: true
  group: [out_URY, in_OLL]
  scale: 0.01762
- from: AVF
  to: AIA
  map:
    contacts:
    - [AVFR, AIAL, 1]
    normalize: true
  group: [out_AVF, in_AIA]
  scale: 0.01762
- from: AVF
  to: ASH
  map:
    contacts:
    - [AVFR, ASHR, 1]
    normalize: true
  group: [out_AVF, in_ASH]
  scale: 0.01762
- from: AVF
  to: PVP
  map:
    contacts:
    - [AVFR, PVPR, 1]
    normalize: true
  group: [out_AVF, in_PVP]
  scale: 0.01762
- from: AVF
  to: AVA
  map:
    contacts:
    - [AVFR, AVAL, 1]
    normalize: true
  group: [out_AVF, in_AVA]
  scale: 0.01762
- from: AVF
  to: RMG
  map:
    contacts:
    - [AVFR, RMGL, 1]
    normalize: true
  group: [out_AVF, in_RMG]
  scale: 0.01762
- from: AVF
  to: RMDD
  map:
    contacts:
    - [AVFR, RMDDL, 1]
    normalize: true
  group: [out_AVF, in_RMD_dv]
  scale: 0.01762
- from: AVF
  to: PVC
  map:
    contacts:
    - [AVFR, PVCR, 1]
    normalize: true
  group: [out_AVF, in_PVC]
  scale: 0.01762
- from: AVF
  to: VA
  map:
    contacts:
    - [AVFR, VA2, 1]
    normalize: true
  group: [out_AVF, in_A]
  scale: 0.01762
- from: AVF
  to: PVD
  map:
    contacts:
    - [AVFR, PVDL, 1]
    normalize: true
  group: [out_AVF, in_PVD]
  scale: 0.01762
- from: AVF
  to: VD
  map:
    contacts:
    - [AVFR, VD11, 1]
    normalize: true
  group: [out_AVF, in_D]
  scale: 0.01762
- from: AVK
  to: PVQ
  map:
    contacts:
    - [AVKR, PVQL, 1]
    normalize: true
  group: [out_AVK, in_PVQ]
  scale: 0.01762
- from: AVK
  to: RIG
  map:
    contacts:
    - [AVKR, RIGL, 1]
    normalize: true
  group: [out_AVK, in_RIG]
  scale: 0.01762
- from: AVK
  to: SMBD
  map:
    contacts:
    - [AVKR, SMBDL, 3]
    normalize: true
  group: [out_AVK, in_SMB]
  scale: 0.01762
- from: AVK
  to: RMG
  map:
    contacts:
    - [AVKR, RMGL, 2]
    normalize: true
  group: [out_AVK, in_RMG]
  scale: 0.01762
- from: AVK
  to: SIAD
  map:
    contacts:
    - [AVKR, SIADL, 3]
    normalize: true
  group: [out_AVK, in_SIA]
  scale: 0.01762
- from: AVK
  to: SMDD
  map:
    contacts:
    - [AVKR, SMDDR, 3]
    normalize: true
  group: [out_AVK, in_SMD]
  scale: 0.01762
- from: AVK
  to: RMH
  map:
    contacts:
    - [AVKR, RMHR, 1]
    normalize: true
  group: [out_AVK, in_RMH]
  scale: 0.01762
- from: AVK
  to: PVP
  map:
    contacts:
    - [AVKR, PVPL, 1]
    normalize: true
  group: [out_AVK, in_PVP]
  scale: 0.01762
- from: AVK
  to: BDU
  map:
    contacts:
    - [AVKR, BDUL, 3]
    normalize: true
  group: [out_AVK, in_BDU]
  scale: 0.01762
- from: AVK
  to: AVK
  map:
    contacts:
    - [AVKR, AVKL, 3]
    normalize: true
  group: [out_AVK, in_AVK]
  scale: 0.01762
- from: AVK
  to: PVM
  map:
    contacts:
    - [AVKR, PVM, 2]
    normalize: true
  group: [out_AVK, in_PVM]
  scale: 0.01762
- from: AVK
  to: SMDV
  map:
    contacts:
    - [AVKR, SMDVR, 1]
    normalize: true
  group: [out_AVK, in_SMD]
  scale: 0.01762
- from: DD
  to: DB
  map:
    contacts:
    - [DD6, DB7, 1]
    normalize: true
  group: [out_D, in_B]
  scale: 0.01762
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
  group: [out_D, in_D]
  scale: 0.01762
- from: VC
  to: PVQ
  map:
    contacts:
    - [VC2, PVQR, 1]
    - [VC3, PVQR, 2]
    normalize: true
  group: [out_VC, in_PVQ]
  scale: 0.01762
- from: VC
  to: PVP
  map:
    contacts:
    - [VC2, PVPR, 1]
    - [VC1, PVPR, 1]
    - [VC3, PVPR, 2]
    normalize: true
  group: [out_VC, in_PVP]
  scale: 0.01762
- from: VC
  to: PVC
  map:
    contacts:
    - [VC2, PVCL, 1]
    normalize: true
  group: [out_VC, in_PVC]
  scale: 0.01762
- from: VC
  to: DD
  map:
    contacts:
    - [VC2, DD1, 6]
    - [VC2, DD2, 4]
    - [VC2, DD3, 8]
    - [VC1, DD1, 6]
    - [VC1, DD2, 8]
    - [VC1, DD3, 8]
    - [VC6, DD6, 6]
    - [VC3, DD1, 1]
    - [VC3, DD2, 3]
    - [VC3, DD3, 5]
    - [VC3, DD4, 16]
    normalize: true
  group: [out_VC, in_D]
  scale: 0.01762
- from: VC
  to: DB
  map:
    contacts:
    - [VC2, DB4, 1]
    normalize: true
  group: [out_VC, in_B]
  scale: 0.01762
- from: VC
  to: PVT
  map:
    contacts:
    - [VC2, PVT, 6]
    - [VC1, PVT, 4]
    - [VC3, PVT, 5]
    - [VC5, PVT, 1]
    normalize: true
  group: [out_VC, in_PVT]
  scale: 0.01762
- from: VC
  to: DVC
  map:
    contacts:
    - [VC2, DVC, 3]
    - [VC1, DVC, 1]
    - [VC5, DVC, 3]
    normalize: true
  group: [out_VC, in_DVC]
  scale: 0.01762
- from: VC
  to: MV
  map:
    contacts:
    - [VC2, MV, 19]
    - [VC1, MV, 6]
    - [VC6, MV, 5]
    - [VC3, MV, 14]
    - [VC5, MV, 5]
    - [VC4, MV, 4]
    normalize: true
  group: [out_VC, in_M]
  scale: 0.5285
- from: VC
  to: VD
  map:
    contacts:
    - [VC2, VD1, 2]
    - [VC2, VD4, 6]
    - [VC2, VD6, 2]
    - [VC2, VD2, 3]
    - [VC2, VD5, 4]
    - [VC1, VD1, 5]
    - [VC1, VD3, 2]
    - [VC1, VD4, 4]
    - [VC1, VD6, 1]
    - [VC1, VD2, 1]
    - [VC1, VD5, 4]
    - [VC6, VD11, 10]
    - [VC6, VD12, 7]
    - [VC3, VD1, 2]
    - [VC3, VD3, 2]
    - [VC3, VD4, 3]
    - [VC3, VD6, 5]
    - [VC3, VD7, 8]
    - [VC3, VD2, 1]
    - [VC3, VD5, 3]
    normalize: true
  group: [out_VC, in_D]
  scale: 0.01762
- from: VC
  to: VC
  map:
    contacts:
    - [VC2, VC1, 3]
    - [VC2, VC3, 4]
    - [VC1, VC2, 4]
    - [VC1, VC3, 2]
    - [VC3, VC2, 2]
    - [VC3, VC1, 5]
    - [VC5, VC5, 6]
    - [VC5, VC4, 4]
    - [VC4, VC3, 1]
    - [VC4, VC5, 2]
    normalize: true
  group: [out_VC, in_VC]
  scale: 0.01762
- from: DVB
  to: PVP
  map:
    contacts:
    - [DVB, PVPL, 10]
    normalize: true
  group: [out_DVB, in_PVP]
  scale: 0.01762
- from: DVB
  to: DA
  map:
    contacts:
    - [DVB, DA8, 10]
    normalize: true
  group: [out_DVB, in_A]
  scale: 0.01762
- from: DVB
  to: AVL
  map:
    contacts:
    - [DVB, AVL, 21]
    normalize: true
  group: [out_DVB, in_AVL]
  scale: 0.01762
- from: DVB
  to: PHC
  map:
    contacts:
    - [DVB, PHCL, 2]
    normalize: true
  group: [out_DVB, in_PHC]
  scale: 0.01762
- from: DVB
  to: DVC
  map:
    contacts:
    - [DVB, DVC, 5]
    normalize: true
  group: [out_DVB, in_DVC]
  scale: 0.01762
- from: DVB
  to: DD
  map:
    contacts:
    - [DVB, DD6, 10]
    normalize: true
  group: [out_DVB, in_D]
  scale: 0.01762
- from: DVB
  to: VD
  map:
    contacts:
    - [DVB, VD13, 1]
    normalize: true
  group: [out_DVB, in_D]
  scale: 0.01762
- from: DVB
  to: PDA
  map:
    contacts:
    - [DVB, PDA, 2]
    normalize: true
  group: [out_DVB, in_PDA]
  scale: 0.01762
- from: VC
  to: AVF
  map:
    contacts:
    - [VC1, AVFL, 1]
    - [VC5, AVFL, 2]
    - [VC5, AVFR, 1]
    normalize: true
  group: [out_VC, in_AVF]
  scale: 0.01762
- from: VC
  to: AVL
  map:
    contacts:
    - [VC1, AVL, 2]
    - [VC6, AVL, 4]
    - [VC3, AVL, 1]
    normalize: true
  group: [out_VC, in_AVL]
  scale: 0.01762
- from: VD
  to: AVA
  map:
    contacts:
    - [VD11, AVAR, 2]
    - [VD6, AVAL, 1]
    - [VD13, AVAR, 2]
    - [VD5, AVAR, 1]
    normalize: true
  group: [out_D, in_AVA]
  scale: 0.01762
- from: VD
  to: PVT
  map:
    contacts:
    - [VD11, PVT, 1]
    - [VD8, PVT, 1]
    normalize: true
  group: [out_D, in_PVT]
  scale: 0.01762
- from: PVW
  to: PVC
  map:
    contacts:
    - [PVWL, PVCL, 1]
    - [PVWL, PVCR, 1]
    - [PVWR, PVCR, 1]
    normalize: true
  group: [out_PVW, in_PVC]
  scale: 0.01762
- from: PVW
  to: AVJ
  map:
    contacts:
    - [PVWL, AVJL, 1]
    normalize: true
  group: [out_PVW, in_AVJ]
  scale: 0.01762
- from: PVW
  to: PVT
  map:
    contacts:
    - [PVWL, PVT, 1]
    - [PVWR, PVT, 2]
    normalize: true
  group: [out_PVW, in_PVT]
  scale: 0.01762
- from: PVW
  to: PVW
  map:
    contacts:
    - [PVWL, PVWR, 1]
    normalize: true
  group: [out_PVW, in_PVW]
  scale: 0.01762
- from: PVW
  to: VD
  map:
    contacts:
    - [PVWL, VD12, 1]
    normalize: true
  group: [out_PVW, in_D]
  scale: 0.01762
- from: PVW
  to: AVD
  map:
    contacts:
    - [PVWR, AVDR, 2]
    normalize: true
  group: [out_PVW, in_AVD]
  scale: 0.01762
- from: PVW
  to: AVA
  map:
    contacts:
    - [PVWR, AVAR, 1]
    normalize: true
  group: [out_PVW, in_AVA]
  scale: 0.01762
- from: PVW
  to: LUA
  map:
    contacts:
    - [PVWR, LUAR, 1]
    normalize: true
  group: [out_PVW, in_LUA]
  scale: 0.01762
- from: PVW
  to: VA
  map:
    contacts:
    - [PVWR, VA12, 1]
    normalize: true
  group: [out_PVW, in_A]
  scale: 0.01762
- from: PVW
  to: AVL
  map:
    contacts:
    - [PVWR, AVL, 1]
    normalize: true
  group: [out_PVW, in_AVL]
  scale: 0.01762
- from: PDB
  to: DD
  map:
    contacts:
    - [PDB, DD6, 2]
    normalize: true
  group: [out_PDB, in_D]
  scale: 0.01762
- from: PDB
  to: VD
  map:
    contacts:
    - [PDB, VD12, 10]
    - [PDB, VD13, 2]
    normalize: true
  group: [out_PDB, in_D]
  scale: 0.01762
- from: PDB
  to: MD
  map:
    contacts:
    - [PDB, MDL22, 2]
    - [PDB, MDL23, 2]
    - [PDB, MDL24, 3]
    - [PDB, MDR23, 3]
    - [PDB, MDR24, 2]
    normalize: true
  group: [out_PDB, in_M]
  scale: 0.5285
- from: VD
  to: VC
  map:
    contacts:
    - [VD12, VC6, 1]
    normalize: true
  group: [out_D, in_VC]
  scale: 0.01762
- from: VA
  to: PVN
  map:
    contacts:
    - [VA11, PVNR, 1]
    normalize: true
  group: [out_A, in_PVN]
  scale: 0.01762
- from: VD
  to: PVN
  map:
    contacts:
    - [VD6, PVNR, 1]
    normalize: true
  group: [out_D, in_PVN]
  scale: 0.01762
- from: VD
  to: PVC
  map:
    contacts:
    - [VD13, PVCR, 1]
    normalize: true
  group: [out_D, in_PVC]
  scale: 0.01762
- from: VD
  to: PVW
  map:
    contacts:
    - [VD13, PVWL, 1]
    normalize: true
  group: [out_D, in_PVW]
  scale: 0.01762
- from: VD
  to: VD
  map:
    contacts:
    - [VD13, VD12, 1]
    - [VD13, VD13, 2]
    normalize: true
  group: [out_D, in_D]
  scale: 0.01762
- from: VD
  to: MD
  map:
    contacts:
    - [VD13, MD, 3]
    normalize: true
  group: [out_D, in_M]
  scale: 0.5285
- from: PDA
  to: PVN
  map:
    contacts:
    - [PDA, PVNR, 1]
    normalize: true
  group: [out_PDA, in_PVN]
  scale: 0.01762
- from: PDA
  to: DA
  map:
    contacts:
    - [PDA, DA9, 1]
    normalize: true
  group: [out_PDA, in_A]
  scale: 0.01762
- from: PDA
  to: DD
  map:
    contacts:
    - [PDA, DD6, 3]
    normalize: true
  group: [out_PDA, in_D]
  scale: 0.01762
- from: PDA
  to: VD
  map:
    contacts:
    - [PDA, VD11, 10]
    - [PDA, VD12, 12]
    - [PDA, VD13, 3]
    normalize: true
  group: [out_PDA, in_D]
  scale: 0.01762
- from: PDA
  to: MD
  map:
    contacts:
    - [PDA, MDL21, 4]
    - [PDA, MDR21, 4]
    - [PDA, MDL22, 1]
    - [PDA, MDL23, 5]
    - [PDA, MDL24, 6]
    - [PDA, MDR22, 4]
    - [PDA, MDR23, 5]
    - [PDA, MDR24, 6]
    normalize: true
  group: [out_PDA, in_M]
  scale: 0.5285
- from: RMF
  to: RIH
  map:
    contacts:
    - [RMFR, RIH, 1]
    normalize: true
  group: [out_RMF, in_RIH]
  scale: 0.01762
- from: SABV
  to: RIG
  map:
    contacts:
    - [SABVL, RIGR, 1]
    normalize: true
  group: [out_SAB, in_RIG]
  scale: 0.01762
- from: SABV
  to: MV
  map:
    contacts:
    - [SABVL, MVL01, 15]
    - [SABVL, MVL04, 63]
    - [SABVL, MVL03, 67]
    - [SABVL, MVL06, 20]
    - [SABVR, MVR03, 67]
    - [SABVR, MVR04, 63]
    - [SABVR, MVR06, 20]
    - [SABVR, MVR01, 15]
    normalize: true
  group: [out_SAB, in_M]
  scale: 0.5285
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
  group: [out_AS, in_A]
  scale: 0.01762
- from: DB
  to: RID
  map:
    contacts:
    - [DB1, RID, 1]
    normalize: true
  group: [out_B, in_RID]
  scale: 0.01762
- from: DB
  to: FLP
  map:
    contacts:
    - [DB1, FLPR, 1]
    normalize: true
  group: [out_B, in_FLP]
  scale: 0.01762
- from: VC
  to: AVG
  map:
    contacts:
    - [VC6, AVG, 2]
    normalize: true
  group: [out_VC, in_AVG]
  scale: 0.01762
- from: VC
  to: PVN
  map:
    contacts:
    - [VC6, PVNR, 4]
    - [VC3, PVNR, 1]
    normalize: true
  group: [out_VC, in_PVN]
  scale: 0.01762
- from: AS
  to: AS
  map:
    contacts:
    - [AS1, AS1, 3]
    - [AS5, AS5, 3]
    normalize: true
  group: [out_AS, in_AS]
  scale: 0.01762
- from: VA
  to: AVD
  map:
    contacts:
    - [VA4, AVDL, 1]
    normalize: true
  group: [out_A, in_AVD]
  scale: 0.01762
- from: VA
  to: AVE
  map:
    contacts:
    - [VA4, AVER, 1]
    normalize: true
  group: [out_A, in_AVE]
  scale: 0.01762
- from: VD
  to: AVE
  map:
    contacts:
    - [VD2, AVEL, 1]
    normalize: true
  group: [out_D, in_AVE]
  scale: 0.01762
- from: VD
  to: AS
  map:
    contacts:
    - [VD2, AS1, 1]
    normalize: true
  group: [out_D, in_AS]
  scale: 0.01762
- from: AS
  to: RID
  map:
    contacts:
    - [AS2, RID, 2]
    normalize: true
  group: [out_AS, in_RID]
  scale: 0.01762
- from: DD
  to: MV
  map:
    contacts:
    - [DD3, MV, 1]
    normalize: true
  group: [out_D, in_M]
  scale: 0.5285
- from: AS
  to: PVD
  map:
    contacts:
    - [AS5, PVDL, 1]
    normalize: true
  group: [out_AS, in_PVD]
  scale: 0.01762
- from: VC
  to: HSN
  map:
    contacts:
    - [VC3, HSNR, 1]
    - [VC5, HSNL, 1]
    - [VC5, HSNR, 3]
    normalize: true
  group: [out_VC, in_HSN]
  scale: 0.01762
- from: VC
  to: AVB
  map:
    contacts:
    - [VC3, AVBL, 1]
    - [VC4, AVBR, 1]
    normalize: true
  group: [out_VC, in_AVB]
  scale: 0.01762
- from: VC
  to: AVJ
  map:
    contacts:
    - [VC3, AVJL, 1]
    normalize: true
  group: [out_VC, in_AVJ]
  scale: 0.01762
- from: VC
  to: VB
  map:
    contacts:
    - [VC3, VB2, 1]
    - [VC3, VB4, 1]
    normalize: true
  group: [out_VC, in_B]
  scale: 0.01762
- from: VC
  to: SABV
  map:
    contacts:
    - [VC3, SABVL, 1]
    normalize: true
  group: [out_VC, in_SAB]
  scale: 0.01762
- from: VB
  to: AVG
  map:
    contacts:
    - [VB4, AVG, 1]
    normalize: true
  group: [out_B, in_AVG]
  scale: 0.01762
- from: VB
  to: PVT
  map:
    contacts:
    - [VB10, PVT, 1]
    normalize: true
  group: [out_B, in_PVT]
  scale: 0.01762
- from: VC
  to: PVR
  map:
    contacts:
    - [VC5, PVR, 1]
    normalize: true
  group: [out_VC, in_PVR]
  scale: 0.01762
- from: VC
  to: AVH
  map:
    contacts:
    - [VC4, AVHR, 1]
    normalize: true
  group: [out_VC, in_AVH]
  scale: 0.01762
- from: I1
  to: I2
  kind: electrical
  map:
    contacts:
    - [I1L, I2L, 2]
    - [I1R, I2R, 1]
  group: gap
  scale: 0.00166
- from: I1
  to: M3
  kind: electrical
  map:
    contacts:
    - [I1L, M3L, 2]
  group: gap
  scale: 0.00166
- from: I1
  to: MC
  kind: electrical
  map:
    contacts:
    - [I1L, MCR, 1]
    - [I1R, MCR, 4]
  group: gap
  scale: 0.00166
- from: I1
  to: NSM
  kind: electrical
  map:
    contacts:
    - [I1L, NSML, 3]
    - [I1R, NSMR, 2]
  group: gap
  scale: 0.00166
- from: I1
  to: RIP
  kind: electrical
  map:
    contacts:
    - [I1L, RIPL, 2]
    - [I1R, RIPR, 2]
  group: gap
  scale: 0.00166
- from: I2
  to: M2
  kind: electrical
  map:
    contacts:
    - [I2L, M2L, 1]
    - [I2R, M2R, 1]
  group: gap
  scale: 0.00166
- from: I2
  to: I4
  kind: electrical
  map:
    contacts:
    - [I2L, I4, 1]
  group: gap
  scale: 0.00166
- from: I3
  to: MI
  kind: electrical
  map:
    contacts:
    - [I3, MI, 1]
  group: gap
  scale: 0.00166
- from: I1
  to: I3
  kind: electrical
  map:
    contacts:
    - [I1R, I3, 1]
  group: gap
  scale: 0.00166
- from: I3
  to: M1
  kind: electrical
  map:
    contacts:
    - [I3, M1, 1]
  group: gap
  scale: 0.00166
- from: I3
  to: M2
  kind: electrical
  map:
    contacts:
    - [I3, M2R, 1]
  group: gap
  scale: 0.00166
- from: I5
  to: M2
  kind: electrical
  map:
    contacts:
    - [I5, M2L, 1]
    - [I5, M2R, 1]
  group: gap
  scale: 0.00166
- from: I5
  to: M5
  kind: electrical
  map:
    contacts:
    - [I5, M5, 1]
  group: gap
  scale: 0.00166
- from: I6
  to: M4
  kind: electrical
  map:
    contacts:
    - [I6, M4, 5]
  group: gap
  scale: 0.00166
- from: M2
  to: MC
  kind: electrical
  map:
    contacts:
    - [M2L, MCL, 1]
    - [M2R, MCR, 11]
  group: gap
  scale: 0.00166
- from: M2
  to: M4
  kind: electrical
  map:
    contacts:
    - [M2L, M4, 1]
  group: gap
  scale: 0.00166
- from: M3
  to: NSM
  kind: electrical
  map:
    contacts:
    - [M3L, NSMR, 1]
    - [M3R, NSMR, 2]
  group: gap
  scale: 0.00166
- from: M2
  to: M3
  kind: electrical
  map:
    contacts:
    - [M2R, M3R, 1]
  group: gap
  scale: 0.00166
- from: I2
  to: MC
  kind: electrical
  map:
    contacts:
    - [I2R, MCR, 1]
  group: gap
  scale: 0.00166
- from: M2
  to: MI
  kind: electrical
  map:
    contacts:
    - [M2R, MI, 5]
  group: gap
  scale: 0.00166
- from: NSM
  to: NSM
  kind: electrical
  map:
    contacts:
    - [NSML, NSMR, 2]
  group: gap
  scale: 0.00166
- from: I2
  to: M1
  kind: electrical
  map:
    contacts:
    - [I2R, M1, 1]
  group: gap
  scale: 0.00166
- from: I2
  to: NSM
  kind: electrical
  map:
    contacts:
    - [I2R, NSMR, 2]
  group: gap
  scale: 0.00166
- from: I4
  to: M2
  kind: electrical
  map:
    contacts:
    - [I4, M2R, 2]
  group: gap
  scale: 0.00166
- from: I4
  to: M4
  kind: electrical
  map:
    contacts:
    - [I4, M4, 1]
  group: gap
  scale: 0.00166
- from: M4
  to: M5
  kind: electrical
  map:
    contacts:
    - [M4, M5, 2]
  group: gap
  scale: 0.00166
- from: ADF
  to: RIP
  kind: electrical
  map:
    contacts:
    - [ADFL, RIPL, 2]
  group: gap
  scale: 0.00166
- from: RIP
  to: RIP
  kind: electrical
  map:
    contacts:
    - [RIPL, RIPR, 2]
  group: gap
  scale: 0.00166
- from: IL1
  to: RIP
  kind: electrical
  map:
    contacts:
    - [IL1L, RIPL, 1]
  group: gap
  scale: 0.00166
- from: RIP
  to: RMED
  kind: electrical
  map:
    contacts:
    - [RIPL, RMED, 2]
    - [RIPR, RMED, 4]
  group: gap
  scale: 0.00166
- from: RIP
  to: URAV
  kind: electrical
  map:
    contacts:
    - [RIPL, URAVL, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: ASI
  kind: electrical
  map:
    contacts:
    - [AIAL, ASIL, 1]
    - [AIAL, ASIR, 2]
    - [AIAR, ASIR, 3]
  group: gap
  scale: 0.00166
- from: ASI
  to: ASI
  kind: electrical
  map:
    contacts:
    - [ASIL, ASIR, 3]
  group: gap
  scale: 0.00166
- from: AIN
  to: ASI
  kind: electrical
  map:
    contacts:
    - [AINR, ASIL, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: AWA
  kind: electrical
  map:
    contacts:
    - [AIAR, AWAR, 3]
    - [AIAL, AWAL, 1]
  group: gap
  scale: 0.00166
- from: AWA
  to: AWA
  kind: electrical
  map:
    contacts:
    - [AWAL, AWAR, 2]
  group: gap
  scale: 0.00166
- from: ADF
  to: AWA
  kind: electrical
  map:
    contacts:
    - [ADFR, AWAR, 3]
  group: gap
  scale: 0.00166
- from: AIZ
  to: AWA
  kind: electrical
  map:
    contacts:
    - [AIZR, AWAR, 3]
    - [AIZL, AWAL, 3]
  group: gap
  scale: 0.00166
- from: AIZ
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AIZL, ASGL, 3]
    - [AIZR, ASGR, 1]
  group: gap
  scale: 0.00166
- from: ASE
  to: ASG
  kind: electrical
  map:
    contacts:
    - [ASEL, ASGL, 3]
    - [ASER, ASGR, 3]
  group: gap
  scale: 0.00166
- from: ASG
  to: AWB
  kind: electrical
  map:
    contacts:
    - [ASGL, AWBL, 1]
  group: gap
  scale: 0.00166
- from: AIN
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AINR, ASGL, 1]
    - [AINL, ASGR, 1]
  group: gap
  scale: 0.00166
- from: AIM
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AIML, ASGL, 1]
  group: gap
  scale: 0.00166
- from: ASG
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [ASGL, SMDDR, 2]
  group: gap
  scale: 0.00166
- from: ASE
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ASER, PVQR, 1]
  group: gap
  scale: 0.00166
- from: ASE
  to: AWB
  kind: electrical
  map:
    contacts:
    - [ASER, AWBR, 1]
  group: gap
  scale: 0.00166
- from: AFD
  to: ASE
  kind: electrical
  map:
    contacts:
    - [AFDR, ASER, 1]
    - [AFDL, ASEL, 6]
    - [AFDR, ASEL, 2]
  group: gap
  scale: 0.00166
- from: ADF
  to: AWC
  kind: electrical
  map:
    contacts:
    - [ADFL, AWCL, 1]
  group: gap
  scale: 0.00166
- from: ADF
  to: AIZ
  kind: electrical
  map:
    contacts:
    - [ADFL, AIZL, 1]
  group: gap
  scale: 0.00166
- from: ADF
  to: RIA
  kind: electrical
  map:
    contacts:
    - [ADFL, RIAL, 1]
  group: gap
  scale: 0.00166
- from: ADF
  to: AFD
  kind: electrical
  map:
    contacts:
    - [ADFL, AFDL, 3]
    - [ADFR, AFDR, 5]
  group: gap
  scale: 0.00166
- from: ADF
  to: ASH
  kind: electrical
  map:
    contacts:
    - [ADFL, ASHL, 1]
  group: gap
  scale: 0.00166
- from: ADA
  to: ADF
  kind: electrical
  map:
    contacts:
    - [ADAL, ADFL, 5]
    - [ADAR, ADFR, 4]
  group: gap
  scale: 0.00166
- from: ADF
  to: URB
  kind: electrical
  map:
    contacts:
    - [ADFL, URBL, 1]
  group: gap
  scale: 0.00166
- from: ASE
  to: AWC
  kind: electrical
  map:
    contacts:
    - [ASEL, AWCL, 1]
    - [ASEL, AWCR, 2]
  group: gap
  scale: 0.00166
- from: AUA
  to: AWC
  kind: electrical
  map:
    contacts:
    - [AUAL, AWCL, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: AWC
  kind: electrical
  map:
    contacts:
    - [AIAL, AWCR, 1]
    - [AIAR, AWCR, 1]
  group: gap
  scale: 0.00166
- from: ASG
  to: AWC
  kind: electrical
  map:
    contacts:
    - [ASGR, AWCR, 2]
  group: gap
  scale: 0.00166
- from: AFD
  to: AWC
  kind: electrical
  map:
    contacts:
    - [AFDR, AWCR, 3]
  group: gap
  scale: 0.00166
- from: AIA
  to: ASK
  kind: electrical
  map:
    contacts:
    - [AIAL, ASKL, 2]
    - [AIAR, ASKR, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: ASK
  kind: electrical
  map:
    contacts:
    - [AIBL, ASKL, 1]
    - [AIBR, ASKR, 3]
  group: gap
  scale: 0.00166
- from: ASK
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ASKL, ASKR, 9]
  group: gap
  scale: 0.00166
- from: ASK
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ASKL, PVQL, 8]
    - [ASKR, PVQR, 25]
  group: gap
  scale: 0.00166
- from: ASK
  to: HSN
  kind: electrical
  map:
    contacts:
    - [ASKL, HSNL, 1]
    - [ASKR, HSNL, 3]
    - [ASKR, HSNR, 3]
  group: gap
  scale: 0.00166
- from: ASH
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ASHL, ASKL, 18]
    - [ASHR, ASKR, 2]
  group: gap
  scale: 0.00166
- from: ASK
  to: AVH
  kind: electrical
  map:
    contacts:
    - [ASKL, AVHL, 8]
    - [ASKR, AVHR, 10]
  group: gap
  scale: 0.00166
- from: CEPV
  to: OLQV
  kind: electrical
  map:
    contacts:
    - [CEPVR, OLQVR, 1]
    - [CEPVL, OLQVL, 4]
  group: gap
  scale: 0.00166
- from: AIM
  to: CEPV
  kind: electrical
  map:
    contacts:
    - [AIMR, CEPVR, 1]
  group: gap
  scale: 0.00166
- from: CEPV
  to: IL2V
  kind: electrical
  map:
    contacts:
    - [CEPVR, IL2VR, 1]
  group: gap
  scale: 0.00166
- from: AIY
  to: AIY
  kind: electrical
  map:
    contacts:
    - [AIYL, AIYR, 4]
  group: gap
  scale: 0.00166
- from: AFD
  to: AIY
  kind: electrical
  map:
    contacts:
    - [AFDL, AIYL, 2]
  group: gap
  scale: 0.00166
- from: AIY
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AIYL, RIML, 5]
    - [AIYR, RIMR, 3]
  group: gap
  scale: 0.00166
- from: AIY
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AIYL, AVKL, 1]
  group: gap
  scale: 0.00166
- from: AIY
  to: ASI
  kind: electrical
  map:
    contacts:
    - [AIYR, ASIR, 1]
  group: gap
  scale: 0.00166
- from: AIY
  to: AUA
  kind: electrical
  map:
    contacts:
    - [AIYR, AUAR, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: AIB
  kind: electrical
  map:
    contacts:
    - [AIAL, AIBL, 5]
  group: gap
  scale: 0.00166
- from: AIA
  to: AIA
  kind: electrical
  map:
    contacts:
    - [AIAL, AIAR, 7]
  group: gap
  scale: 0.00166
- from: AIA
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [AIAL, ASJL, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: AWB
  kind: electrical
  map:
    contacts:
    - [AIAL, AWBL, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: AIZ
  kind: electrical
  map:
    contacts:
    - [AIBR, AIZL, 3]
    - [AIBL, AIZR, 4]
  group: gap
  scale: 0.00166
- from: AIZ
  to: ASH
  kind: electrical
  map:
    contacts:
    - [AIZL, ASHL, 2]
    - [AIZR, ASHR, 6]
  group: gap
  scale: 0.00166
- from: AIZ
  to: AIZ
  kind: electrical
  map:
    contacts:
    - [AIZL, AIZR, 18]
  group: gap
  scale: 0.00166
- from: AIZ
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AIZL, RIGL, 1]
  group: gap
  scale: 0.00166
- from: AIZ
  to: RIH
  kind: electrical
  map:
    contacts:
    - [AIZL, RIH, 1]
  group: gap
  scale: 0.00166
- from: RIA
  to: RIB
  kind: electrical
  map:
    contacts:
    - [RIAL, RIBL, 1]
  group: gap
  scale: 0.00166
- from: RIB
  to: RIG
  kind: electrical
  map:
    contacts:
    - [RIBL, RIGL, 3]
    - [RIBR, RIGR, 2]
  group: gap
  scale: 0.00166
- from: AVB
  to: RIB
  kind: electrical
  map:
    contacts:
    - [AVBL, RIBL, 6]
    - [AVBR, RIBL, 3]
    - [AVBL, RIBR, 2]
    - [AVBR, RIBR, 3]
  group: gap
  scale: 0.00166
- from: OLQV
  to: RIB
  kind: electrical
  map:
    contacts:
    - [OLQVL, RIBL, 2]
    - [OLQVR, RIBR, 6]
  group: gap
  scale: 0.00166
- from: RIB
  to: RIB
  kind: electrical
  map:
    contacts:
    - [RIBL, RIBR, 15]
  group: gap
  scale: 0.00166
- from: RIB
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [RIBL, SIADL, 2]
    - [RIBR, SIADR, 3]
  group: gap
  scale: 0.00166
- from: RIB
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RIBL, SIAVL, 1]
    - [RIBR, SIAVR, 2]
  group: gap
  scale: 0.00166
- from: RIB
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RIBL, SMDDL, 3]
    - [RIBR, SMDDR, 2]
    - [RIBR, SMDDL, 4]
  group: gap
  scale: 0.00166
- from: OLQD
  to: RIB
  kind: electrical
  map:
    contacts:
    - [OLQDL, RIBL, 5]
    - [OLQDR, RIBR, 5]
  group: gap
  scale: 0.00166
- from: RIB
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RIBL, RMEV, 2]
  group: gap
  scale: 0.00166
- from: RIB
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RIBL, SIBVR, 2]
    - [RIBR, SIBVR, 6]
  group: gap
  scale: 0.00166
- from: RIB
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [RIBL, SIBDL, 5]
    - [RIBR, SIBDR, 2]
  group: gap
  scale: 0.00166
- from: AFD
  to: AIB
  kind: electrical
  map:
    contacts:
    - [AFDL, AIBL, 2]
    - [AFDR, AIBR, 2]
  group: gap
  scale: 0.00166
- from: AIB
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AIBL, RIGR, 3]
    - [AIBR, RIGL, 3]
  group: gap
  scale: 0.00166
- from: AIB
  to: RIV
  kind: electrical
  map:
    contacts:
    - [AIBL, RIVL, 1]
    - [AIBR, RIVR, 3]
  group: gap
  scale: 0.00166
- from: AIB
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [AIBL, SIADR, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [AIBL, SMDDR, 1]
    - [AIBR, SMDDL, 2]
  group: gap
  scale: 0.00166
- from: AIB
  to: FLP
  kind: electrical
  map:
    contacts:
    - [AIBL, FLPL, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: RIS
  kind: electrical
  map:
    contacts:
    - [AIBL, RIS, 1]
    - [AIBR, RIS, 3]
  group: gap
  scale: 0.00166
- from: AIB
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [AIBL, SDQR, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AIBL, RIMR, 1]
    - [AIBR, RIML, 2]
  group: gap
  scale: 0.00166
- from: AIB
  to: RMED
  kind: electrical
  map:
    contacts:
    - [AIBL, RMED, 2]
  group: gap
  scale: 0.00166
- from: AIB
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AIBL, DVC, 2]
    - [AIBR, DVC, 9]
  group: gap
  scale: 0.00166
- from: SAAV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [SAAVL, SMDVL, 8]
  group: gap
  scale: 0.00166
- from: SAAV
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SAAVL, SMBDR, 2]
    - [SAAVR, SMBDL, 1]
  group: gap
  scale: 0.00166
- from: SAAV
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SAAVL, SMBVR, 17]
    - [SAAVR, SMBVL, 16]
  group: gap
  scale: 0.00166
- from: SAAV
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [SAAVL, SAAVR, 1]
  group: gap
  scale: 0.00166
- from: RMDV
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SAAVL, 3]
    - [RMDVR, SAAVR, 9]
  group: gap
  scale: 0.00166
- from: AIN
  to: RIA
  kind: electrical
  map:
    contacts:
    - [AINR, RIAL, 2]
  group: gap
  scale: 0.00166
- from: RIA
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RIAL, SMDVL, 4]
    - [RIAR, SMDVR, 1]
  group: gap
  scale: 0.00166
- from: RIG
  to: RMF
  kind: electrical
  map:
    contacts:
    - [RIGR, RMFL, 1]
    - [RIGL, RMFL, 1]
  group: gap
  scale: 0.00166
- from: RIM
  to: RMF
  kind: electrical
  map:
    contacts:
    - [RIML, RMFL, 3]
  group: gap
  scale: 0.00166
- from: RMF
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [RMFL, SAAVR, 1]
  group: gap
  scale: 0.00166
- from: RMF
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RMFL, SAADR, 1]
  group: gap
  scale: 0.00166
- from: ASG
  to: ASI
  kind: electrical
  map:
    contacts:
    - [ASGR, ASIR, 4]
  group: gap
  scale: 0.00166
- from: ADL
  to: ASG
  kind: electrical
  map:
    contacts:
    - [ADLR, ASGR, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AIAR, ASGR, 3]
  group: gap
  scale: 0.00166
- from: ADF
  to: ASG
  kind: electrical
  map:
    contacts:
    - [ADFR, ASGR, 1]
  group: gap
  scale: 0.00166
- from: AIA
  to: ASH
  kind: electrical
  map:
    contacts:
    - [AIAR, ASHR, 1]
  group: gap
  scale: 0.00166
- from: ASH
  to: ASH
  kind: electrical
  map:
    contacts:
    - [ASHL, ASHR, 7]
  group: gap
  scale: 0.00166
- from: AFD
  to: ASH
  kind: electrical
  map:
    contacts:
    - [AFDR, ASHR, 4]
  group: gap
  scale: 0.00166
- from: ADA
  to: ASH
  kind: electrical
  map:
    contacts:
    - [ADAR, ASHR, 3]
    - [ADAL, ASHL, 2]
  group: gap
  scale: 0.00166
- from: ASH
  to: AVH
  kind: electrical
  map:
    contacts:
    - [ASHR, AVHL, 2]
  group: gap
  scale: 0.00166
- from: ASH
  to: AVA
  kind: electrical
  map:
    contacts:
    - [ASHR, AVAR, 2]
  group: gap
  scale: 0.00166
- from: ASH
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ASHR, RMGR, 3]
    - [ASHL, RMGL, 3]
  group: gap
  scale: 0.00166
- from: ASH
  to: AVE
  kind: electrical
  map:
    contacts:
    - [ASHR, AVER, 1]
  group: gap
  scale: 0.00166
- from: ASH
  to: RIC
  kind: electrical
  map:
    contacts:
    - [ASHR, RICR, 4]
    - [ASHL, RICL, 5]
  group: gap
  scale: 0.00166
- from: ADL
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ADLR, ASKR, 1]
  group: gap
  scale: 0.00166
- from: ADL
  to: ADL
  kind: electrical
  map:
    contacts:
    - [ADLL, ADLR, 6]
  group: gap
  scale: 0.00166
- from: ADF
  to: AIA
  kind: electrical
  map:
    contacts:
    - [ADFR, AIAR, 4]
  group: gap
  scale: 0.00166
- from: AIB
  to: RIC
  kind: electrical
  map:
    contacts:
    - [AIBR, RICR, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [AIBR, SIAVL, 1]
  group: gap
  scale: 0.00166
- from: AIB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AIBR, PVPL, 2]
  group: gap
  scale: 0.00166
- from: AIB
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AIBR, PVT, 1]
  group: gap
  scale: 0.00166
- from: ALA
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [ALA, ASJL, 2]
  group: gap
  scale: 0.00166
- from: ASJ
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ASJL, PVQL, 1]
    - [ASJR, PVQR, 5]
  group: gap
  scale: 0.00166
- from: ASJ
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [ASJL, ASJR, 7]
  group: gap
  scale: 0.00166
- from: ASJ
  to: IL2
  kind: electrical
  map:
    contacts:
    - [ASJL, IL2L, 1]
  group: gap
  scale: 0.00166
- from: ASJ
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [ASJL, SMDDR, 1]
  group: gap
  scale: 0.00166
- from: ALA
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ALA, ASKR, 1]
  group: gap
  scale: 0.00166
- from: ASK
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ASKR, RMGR, 1]
  group: gap
  scale: 0.00166
- from: CEPD
  to: OLQD
  kind: electrical
  map:
    contacts:
    - [CEPDL, OLQDL, 2]
    - [CEPDR, OLQDR, 8]
  group: gap
  scale: 0.00166
- from: ALA
  to: HSN
  kind: electrical
  map:
    contacts:
    - [ALA, HSNL, 1]
    - [ALA, HSNR, 1]
  group: gap
  scale: 0.00166
- from: ALA
  to: AVE
  kind: electrical
  map:
    contacts:
    - [ALA, AVER, 3]
  group: gap
  scale: 0.00166
- from: ALA
  to: RID
  kind: electrical
  map:
    contacts:
    - [ALA, RID, 4]
  group: gap
  scale: 0.00166
- from: ALA
  to: PVD
  kind: electrical
  map:
    contacts:
    - [ALA, PVDL, 250]
    - [ALA, PVDR, 250]
  group: gap
  scale: 0.00166
- from: ALA
  to: CAN
  kind: electrical
  map:
    contacts:
    - [ALA, CANL, 401]
    - [ALA, CANR, 401]
  group: gap
  scale: 0.00166
- from: PVQ
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PVQL, PVQR, 46]
  group: gap
  scale: 0.00166
- from: ADA
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ADAL, PVQL, 4]
    - [ADAR, PVQR, 2]
  group: gap
  scale: 0.00166
- from: AVH
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [AVHR, PVQL, 3]
    - [AVHR, PVQR, 2]
  group: gap
  scale: 0.00166
- from: PVP
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PVPL, PVQL, 8]
  group: gap
  scale: 0.00166
- from: PHB
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PHBL, PVQL, 3]
  group: gap
  scale: 0.00166
- from: DA
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [DA8, PVQL, 1]
  group: gap
  scale: 0.00166
- from: AVF
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [AVFR, PVQL, 2]
    - [AVFL, PVQR, 5]
  group: gap
  scale: 0.00166
- from: AVK
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [AVKR, PVQL, 2]
  group: gap
  scale: 0.00166
- from: HSN
  to: HSN
  kind: electrical
  map:
    contacts:
    - [HSNL, HSNR, 1]
  group: gap
  scale: 0.00166
- from: HSN
  to: PVP
  kind: electrical
  map:
    contacts:
    - [HSNL, PVPL, 1]
    - [HSNR, PVPR, 1]
  group: gap
  scale: 0.00166
- from: HSN
  to: RIF
  kind: electrical
  map:
    contacts:
    - [HSNL, RIFL, 1]
  group: gap
  scale: 0.00166
- from: BDU
  to: HSN
  kind: electrical
  map:
    contacts:
    - [BDUR, HSNL, 1]
    - [BDUR, HSNR, 1]
  group: gap
  scale: 0.00166
- from: HSN
  to: PVN
  kind: electrical
  map:
    contacts:
    - [HSNL, PVNR, 2]
    - [HSNR, PVNR, 2]
  group: gap
  scale: 0.00166
- from: DD
  to: HSN
  kind: electrical
  map:
    contacts:
    - [DD1, HSNR, 1]
  group: gap
  scale: 0.00166
- from: AIM
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [AIMR, ASJR, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ADER, PVQR, 2]
  group: gap
  scale: 0.00166
- from: PVQ
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVQR, PVT, 1]
  group: gap
  scale: 0.00166
- from: DVC
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [DVC, PVQR, 7]
  group: gap
  scale: 0.00166
- from: DVB
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [DVB, PVQR, 1]
  group: gap
  scale: 0.00166
- from: PVQ
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVQR, PVWR, 1]
  group: gap
  scale: 0.00166
- from: PDA
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PDA, PVQR, 1]
  group: gap
  scale: 0.00166
- from: ADL
  to: AWA
  kind: electrical
  map:
    contacts:
    - [ADLL, AWAL, 1]
  group: gap
  scale: 0.00166
- from: AWB
  to: AWB
  kind: electrical
  map:
    contacts:
    - [AWBL, AWBR, 3]
  group: gap
  scale: 0.00166
- from: AUA
  to: AWB
  kind: electrical
  map:
    contacts:
    - [AUAL, AWBL, 4]
    - [AUAR, AWBR, 3]
  group: gap
  scale: 0.00166
- from: AWB
  to: RMG
  kind: electrical
  map:
    contacts:
    - [AWBL, RMGL, 1]
    - [AWBR, RMGR, 1]
  group: gap
  scale: 0.00166
- from: AFD
  to: AFD
  kind: electrical
  map:
    contacts:
    - [AFDL, AFDR, 1]
  group: gap
  scale: 0.00166
- from: AFD
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AFDL, AVEL, 1]
  group: gap
  scale: 0.00166
- from: AFD
  to: URB
  kind: electrical
  map:
    contacts:
    - [AFDL, URBL, 9]
    - [AFDR, URBR, 2]
  group: gap
  scale: 0.00166
- from: ADA
  to: ADA
  kind: electrical
  map:
    contacts:
    - [ADAL, ADAR, 3]
  group: gap
  scale: 0.00166
- from: ADA
  to: AVD
  kind: electrical
  map:
    contacts:
    - [ADAL, AVDR, 2]
    - [ADAR, AVDL, 3]
  group: gap
  scale: 0.00166
- from: ADA
  to: OLQV
  kind: electrical
  map:
    contacts:
    - [ADAL, OLQVL, 4]
  group: gap
  scale: 0.00166
- from: ADF
  to: AWB
  kind: electrical
  map:
    contacts:
    - [ADFR, AWBR, 1]
  group: gap
  scale: 0.00166
- from: AWB
  to: RIC
  kind: electrical
  map:
    contacts:
    - [AWBR, RICL, 4]
  group: gap
  scale: 0.00166
- from: ADF
  to: RIH
  kind: electrical
  map:
    contacts:
    - [ADFR, RIH, 1]
  group: gap
  scale: 0.00166
- from: ADF
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [ADFR, SMBVR, 1]
  group: gap
  scale: 0.00166
- from: ADF
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [ADFR, SMDVR, 2]
  group: gap
  scale: 0.00166
- from: AFD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AFDR, RMDVR, 1]
  group: gap
  scale: 0.00166
- from: BAG
  to: RIR
  kind: electrical
  map:
    contacts:
    - [BAGL, RIR, 4]
    - [BAGR, RIR, 5]
  group: gap
  scale: 0.00166
- from: AUA
  to: AUA
  kind: electrical
  map:
    contacts:
    - [AUAL, AUAR, 2]
  group: gap
  scale: 0.00166
- from: AUA
  to: URX
  kind: electrical
  map:
    contacts:
    - [AUAR, URXR, 3]
  group: gap
  scale: 0.00166
- from: AIN
  to: AUA
  kind: electrical
  map:
    contacts:
    - [AINL, AUAR, 1]
    - [AINR, AUAL, 3]
  group: gap
  scale: 0.00166
- from: RIF
  to: RMG
  kind: electrical
  map:
    contacts:
    - [RIFR, RMGR, 1]
  group: gap
  scale: 0.00166
- from: AVJ
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVJL, RIFR, 1]
  group: gap
  scale: 0.00166
- from: AVG
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVG, RIFR, 3]
  group: gap
  scale: 0.00166
- from: DD
  to: RIF
  kind: electrical
  map:
    contacts:
    - [DD1, RIFR, 2]
  group: gap
  scale: 0.00166
- from: RIG
  to: RIG
  kind: electrical
  map:
    contacts:
    - [RIGL, RIGR, 81]
  group: gap
  scale: 0.00166
- from: OLQV
  to: RIG
  kind: electrical
  map:
    contacts:
    - [OLQVR, RIGR, 6]
    - [OLQVL, RIGL, 2]
  group: gap
  scale: 0.00166
- from: OLL
  to: RIG
  kind: electrical
  map:
    contacts:
    - [OLLR, RIGR, 5]
    - [OLLL, RIGL, 3]
  group: gap
  scale: 0.00166
- from: BAG
  to: RIG
  kind: electrical
  map:
    contacts:
    - [BAGL, RIGR, 2]
    - [BAGL, RIGL, 1]
  group: gap
  scale: 0.00166
- from: AQR
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AQR, RIGR, 3]
  group: gap
  scale: 0.00166
- from: AVK
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AVKL, RIGR, 1]
    - [AVKR, RIGR, 2]
    - [AVKL, RIGL, 2]
  group: gap
  scale: 0.00166
- from: ADE
  to: RIG
  kind: electrical
  map:
    contacts:
    - [ADEL, RIGR, 1]
  group: gap
  scale: 0.00166
- from: OLQD
  to: RIG
  kind: electrical
  map:
    contacts:
    - [OLQDR, RIGR, 4]
    - [OLQDL, RIGL, 3]
  group: gap
  scale: 0.00166
- from: RIG
  to: URYD
  kind: electrical
  map:
    contacts:
    - [RIGR, URYDR, 3]
    - [RIGL, URYDL, 4]
  group: gap
  scale: 0.00166
- from: RIG
  to: VD
  kind: electrical
  map:
    contacts:
    - [RIGR, VD1, 2]
    - [RIGL, VD1, 3]
  group: gap
  scale: 0.00166
- from: AIN
  to: BAG
  kind: electrical
  map:
    contacts:
    - [AINR, BAGL, 3]
  group: gap
  scale: 0.00166
- from: AIN
  to: AIN
  kind: electrical
  map:
    contacts:
    - [AINL, AINR, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: AIN
  kind: electrical
  map:
    contacts:
    - [ADER, AINR, 4]
    - [ADEL, AINL, 2]
  group: gap
  scale: 0.00166
- from: AVH
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVHL, AVHR, 15]
  group: gap
  scale: 0.00166
- from: AVH
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVHR, PVPR, 3]
    - [AVHR, PVPL, 4]
    - [AVHL, PVPR, 6]
  group: gap
  scale: 0.00166
- from: AVF
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVFL, AVHR, 5]
    - [AVFR, AVHR, 7]
    - [AVFL, AVHL, 4]
    - [AVFR, AVHL, 11]
  group: gap
  scale: 0.00166
- from: AVH
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVHR, AVJL, 3]
    - [AVHR, AVJR, 2]
    - [AVHL, AVJR, 6]
  group: gap
  scale: 0.00166
- from: AVH
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [AVHR, SIAVL, 1]
  group: gap
  scale: 0.00166
- from: AVH
  to: PHB
  kind: electrical
  map:
    contacts:
    - [AVHR, PHBL, 2]
    - [AVHR, PHBR, 2]
    - [AVHL, PHBL, 1]
    - [AVHL, PHBR, 10]
  group: gap
  scale: 0.00166
- from: AVG
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVG, AVHR, 4]
  group: gap
  scale: 0.00166
- from: AVH
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVHR, DA8, 5]
  group: gap
  scale: 0.00166
- from: AS
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AS11, AVHR, 17]
    - [AS11, AVHL, 3]
    - [AS10, AVHL, 1]
  group: gap
  scale: 0.00166
- from: AVH
  to: PHA
  kind: electrical
  map:
    contacts:
    - [AVHR, PHAR, 2]
    - [AVHL, PHAL, 1]
  group: gap
  scale: 0.00166
- from: AVH
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AVHR, DVC, 4]
  group: gap
  scale: 0.00166
- from: AVH
  to: DD
  kind: electrical
  map:
    contacts:
    - [AVHR, DD6, 1]
  group: gap
  scale: 0.00166
- from: AVH
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVHR, VD12, 13]
    - [AVHL, VD12, 8]
  group: gap
  scale: 0.00166
- from: PVP
  to: RIG
  kind: electrical
  map:
    contacts:
    - [PVPL, RIGL, 2]
  group: gap
  scale: 0.00166
- from: RIG
  to: RME
  kind: electrical
  map:
    contacts:
    - [RIGL, RMEL, 2]
  group: gap
  scale: 0.00166
- from: RIG
  to: URYV
  kind: electrical
  map:
    contacts:
    - [RIGL, URYVL, 3]
  group: gap
  scale: 0.00166
- from: AVB
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AVBL, AVBR, 18]
  group: gap
  scale: 0.00166
- from: AVA
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AVAR, AVBL, 3]
  group: gap
  scale: 0.00166
- from: AVB
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [AVBL, SIBVL, 2]
    - [AVBR, SIBVL, 4]
    - [AVBR, SIBVR, 1]
  group: gap
  scale: 0.00166
- from: AVB
  to: RID
  kind: electrical
  map:
    contacts:
    - [AVBL, RID, 2]
    - [AVBR, RID, 7]
  group: gap
  scale: 0.00166
- from: AQR
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AQR, AVBL, 3]
  group: gap
  scale: 0.00166
- from: AVB
  to: DVA
  kind: electrical
  map:
    contacts:
    - [AVBL, DVA, 11]
    - [AVBR, DVA, 3]
  group: gap
  scale: 0.00166
- from: AVB
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [AVBL, SDQR, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: AVB
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVBL, PVNR, 5]
    - [AVBR, PVNL, 7]
    - [AVBR, PVNR, 2]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: AS
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AS6, AVBL, 1]
    - [AS5, AVBR, 2]
    - [AS6, AVBR, 1]
  group: gap
  scale: 0.00166
- from: SIAD
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SIADL, SMBDL, 2]
    - [SIADR, SMBDR, 3]
  group: gap
  scale: 0.00166
- from: SAAD
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SAADL, SMBDL, 3]
  group: gap
  scale: 0.00166
- from: AVK
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [AVKL, SMBDL, 2]
    - [AVKR, SMBDL, 1]
    - [AVKL, SMBDR, 2]
    - [AVKR, SMBDR, 9]
  group: gap
  scale: 0.00166
- from: SIBV
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SIBVR, SMBDL, 1]
  group: gap
  scale: 0.00166
- from: SIBD
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SIBDL, SMBDL, 1]
  group: gap
  scale: 0.00166
- from: SIBV
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SIBVL, SMBVL, 2]
  group: gap
  scale: 0.00166
- from: AVK
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [AVKL, SMBVL, 6]
    - [AVKL, SMBVR, 2]
    - [AVKR, SMBVR, 6]
  group: gap
  scale: 0.00166
- from: SIBD
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SIBDL, SMBVL, 3]
    - [SIBDR, SMBVR, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: URYV
  kind: electrical
  map:
    contacts:
    - [AVAL, URYVR, 2]
    - [AVAR, URYVL, 1]
  group: gap
  scale: 0.00166
- from: OLQV
  to: URB
  kind: electrical
  map:
    contacts:
    - [OLQVR, URBR, 5]
  group: gap
  scale: 0.00166
- from: OLQV
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [OLQVR, RMDDR, 1]
    - [OLQVL, RMDDL, 3]
  group: gap
  scale: 0.00166
- from: OLQV
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [OLQVR, RMDVL, 2]
  group: gap
  scale: 0.00166
- from: OLQV
  to: RMH
  kind: electrical
  map:
    contacts:
    - [OLQVR, RMHR, 1]
  group: gap
  scale: 0.00166
- from: AIM
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [AIMR, SMBVR, 1]
  group: gap
  scale: 0.00166
- from: AIM
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AIMR, AVKR, 3]
  group: gap
  scale: 0.00166
- from: RIA
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [RIAR, RMDDL, 1]
    - [RIAR, RMDDR, 1]
  group: gap
  scale: 0.00166
- from: RIA
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RIAR, SIAVR, 1]
    - [RIAR, SIAVL, 1]
  group: gap
  scale: 0.00166
- from: RIA
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [RIAR, SAAVR, 1]
  group: gap
  scale: 0.00166
- from: RIA
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RIAR, SMDDL, 1]
  group: gap
  scale: 0.00166
- from: IL2
  to: URX
  kind: electrical
  map:
    contacts:
    - [IL2R, URXR, 4]
    - [IL2L, URXL, 1]
  group: gap
  scale: 0.00166
- from: IL2
  to: RMG
  kind: electrical
  map:
    contacts:
    - [IL2R, RMGR, 1]
    - [IL2L, RMGL, 5]
  group: gap
  scale: 0.00166
- from: IL2
  to: URB
  kind: electrical
  map:
    contacts:
    - [IL2R, URBR, 4]
    - [IL2L, URBL, 4]
  group: gap
  scale: 0.00166
- from: OLL
  to: OLL
  kind: electrical
  map:
    contacts:
    - [OLLL, OLLR, 11]
  group: gap
  scale: 0.00166
- from: ADL
  to: AVD
  kind: electrical
  map:
    contacts:
    - [ADLL, AVDR, 2]
  group: gap
  scale: 0.00166
- from: ADL
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ADLL, RMGL, 3]
  group: gap
  scale: 0.00166
- from: RMG
  to: URX
  kind: electrical
  map:
    contacts:
    - [RMGL, URXL, 3]
    - [RMGR, URXR, 5]
  group: gap
  scale: 0.00166
- from: AUA
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AUAL, RMDVL, 2]
  group: gap
  scale: 0.00166
- from: RIV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RIVL, SMDVL, 2]
    - [RIVR, SMDVR, 8]
  group: gap
  scale: 0.00166
- from: RIV
  to: RIV
  kind: electrical
  map:
    contacts:
    - [RIVL, RIVR, 28]
  group: gap
  scale: 0.00166
- from: RIV
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RIVL, SAADR, 2]
    - [RIVR, SAADL, 1]
  group: gap
  scale: 0.00166
- from: RIV
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [RIVL, SDQR, 5]
    - [RIVR, SDQR, 3]
  group: gap
  scale: 0.00166
- from: RIV
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [RIVL, SIBDR, 1]
  group: gap
  scale: 0.00166
- from: ALN
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [ALNL, SMDVL, 1]
  group: gap
  scale: 0.00166
- from: SMDD
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [SMDDR, SMDVL, 1]
  group: gap
  scale: 0.00166
- from: RMDV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SMDVL, 5]
    - [RMDVR, SMDVR, 8]
  group: gap
  scale: 0.00166
- from: RIS
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RIS, SMDVL, 2]
  group: gap
  scale: 0.00166
- from: SMDV
  to: VB
  kind: electrical
  map:
    contacts:
    - [SMDVL, VB1, 6]
  group: gap
  scale: 0.00166
- from: RMEV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RMEV, SMDVL, 1]
  group: gap
  scale: 0.00166
- from: BAG
  to: BAG
  kind: electrical
  map:
    contacts:
    - [BAGL, BAGR, 1]
  group: gap
  scale: 0.00166
- from: RIC
  to: URX
  kind: electrical
  map:
    contacts:
    - [RICR, URXR, 1]
  group: gap
  scale: 0.00166
- from: FLP
  to: RIH
  kind: electrical
  map:
    contacts:
    - [FLPL, RIH, 1]
  group: gap
  scale: 0.00166
- from: CEPV
  to: RIH
  kind: electrical
  map:
    contacts:
    - [CEPVL, RIH, 1]
  group: gap
  scale: 0.00166
- from: OLQD
  to: RIH
  kind: electrical
  map:
    contacts:
    - [OLQDR, RIH, 2]
  group: gap
  scale: 0.00166
- from: AVD
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVDL, AVHL, 2]
  group: gap
  scale: 0.00166
- from: AVH
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVHL, PVNL, 1]
  group: gap
  scale: 0.00166
- from: AVH
  to: DB
  kind: electrical
  map:
    contacts:
    - [AVHL, DB7, 3]
  group: gap
  scale: 0.00166
- from: AVH
  to: LUA
  kind: electrical
  map:
    contacts:
    - [AVHL, LUAL, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVAL, PVPR, 2]
    - [AVAL, PVPL, 1]
  group: gap
  scale: 0.00166
- from: PVP
  to: RMG
  kind: electrical
  map:
    contacts:
    - [PVPR, RMGR, 3]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVJL, PVPR, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVEL, PVPR, 1]
  group: gap
  scale: 0.00166
- from: AQR
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AQR, PVPR, 61]
    - [AQR, PVPL, 41]
  group: gap
  scale: 0.00166
- from: PVP
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PVPL, PVPR, 2]
  group: gap
  scale: 0.00166
- from: PQR
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PQR, PVPR, 10]
    - [PQR, PVPL, 16]
  group: gap
  scale: 0.00166
- from: PVN
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PVNR, PVPR, 2]
    - [PVNL, PVPL, 2]
  group: gap
  scale: 0.00166
- from: AVK
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVKL, PVPR, 6]
    - [AVKL, PVPL, 3]
    - [AVKR, PVPL, 22]
  group: gap
  scale: 0.00166
- from: AVL
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVL, PVPR, 8]
    - [AVL, PVPL, 1]
  group: gap
  scale: 0.00166
- from: PHA
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PHAL, PVPR, 7]
    - [PHAR, PVPL, 15]
  group: gap
  scale: 0.00166
- from: PVP
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVPR, PVT, 17]
    - [PVPL, PVT, 14]
  group: gap
  scale: 0.00166
- from: DVC
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DVC, PVPR, 34]
    - [DVC, PVPL, 20]
  group: gap
  scale: 0.00166
- from: DD
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DD6, PVPR, 9]
    - [DD6, PVPL, 2]
  group: gap
  scale: 0.00166
- from: DVB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DVB, PVPR, 4]
    - [DVB, PVPL, 4]
  group: gap
  scale: 0.00166
- from: PVP
  to: VC
  kind: electrical
  map:
    contacts:
    - [PVPR, VC1, 1]
  group: gap
  scale: 0.00166
- from: PVP
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVPR, PVWL, 1]
  group: gap
  scale: 0.00166
- from: PVP
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVPR, VD12, 35]
    - [PVPL, VD13, 11]
  group: gap
  scale: 0.00166
- from: SMBD
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SMBDR, SMBVR, 2]
  group: gap
  scale: 0.00166
- from: RIB
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [RIBR, SMBDR, 2]
  group: gap
  scale: 0.00166
- from: ALN
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [ALNL, SMBDR, 3]
  group: gap
  scale: 0.00166
- from: SMBD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SMBDR, SMDDR, 1]
  group: gap
  scale: 0.00166
- from: ALM
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [ALML, SMBDR, 1]
  group: gap
  scale: 0.00166
- from: RMG
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [RMGR, SMBVR, 3]
  group: gap
  scale: 0.00166
- from: SMBV
  to: URB
  kind: electrical
  map:
    contacts:
    - [SMBVR, URBR, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: AVD
  kind: electrical
  map:
    contacts:
    - [AVAL, AVDL, 7]
    - [AVAL, AVDR, 9]
    - [AVAR, AVDL, 2]
    - [AVAR, AVDR, 15]
  group: gap
  scale: 0.00166
- from: AVA
  to: AVA
  kind: electrical
  map:
    contacts:
    - [AVAL, AVAR, 18]
  group: gap
  scale: 0.00166
- from: AVA
  to: PVC
  kind: electrical
  map:
    contacts:
    - [AVAL, PVCL, 5]
    - [AVAL, PVCR, 15]
    - [AVAR, PVCL, 10]
    - [AVAR, PVCR, 22]
  group: gap
  scale: 0.00166
- from: AVA
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVAL, AVJL, 7]
    - [AVAL, AVJR, 4]
    - [AVAR, AVJR, 3]
  group: gap
  scale: 0.00166
- from: AVA
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AVAL, AVEL, 2]
    - [AVAR, AVER, 2]
  group: gap
  scale: 0.00166
- from: AVA
  to: LUA
  kind: electrical
  map:
    contacts:
    - [AVAL, LUAR, 2]
    - [AVAL, LUAL, 2]
    - [AVAR, LUAR, 4]
  group: gap
  scale: 0.00166
- from: AVA
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVAL, PVNL, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: AVA
  to: PLM
  kind: electrical
  map:
    contacts:
    - [AVAL, PLML, 2]
    - [AVAL, PLMR, 1]
    - [AVAR, PLML, 3]
  group: gap
  scale: 0.00166
- from: AVA
  to: URYD
  kind: electrical
  map:
    contacts:
    - [AVAL, URYDL, 2]
    - [AVAR, URYDR, 5]
  group: gap
  scale: 0.00166
- from: AVA
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AVAL, RIMR, 11]
    - [AVAR, RIML, 8]
    - [AVAR, RIMR, 2]
  group: gap
  scale: 0.00166
- from: AVA
  to: SABD
  kind: electrical
  map:
    contacts:
    - [AVAL, SABD, 7]
  group: gap
  scale: 0.00166
- from: AVA
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVAL, VB11, 2]
  group: gap
  scale: 0.00166
- from: AVA
  to: PVD
  kind: electrical
  map:
    contacts:
    - [AVAL, PVDR, 6]
    - [AVAR, PVDL, 4]
  group: gap
  scale: 0.00166
- from: AVA
  to: PHC
  kind: electrical
  map:
    contacts:
    - [AVAL, PHCL, 1]
    - [AVAL, PHCR, 3]
    - [AVAR, PHCR, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: AVA
  to: SABV
  kind: electrical
  map:
    contacts:
    - [AVAL, SABVR, 8]
    - [AVAR, SABVL, 15]
    - [AVAR, SABVR, 2]
  group: gap
  scale: 0.00166
- from: ADE
  to: IL2
  kind: electrical
  map:
    contacts:
    - [ADEL, IL2L, 2]
  group: gap
  scale: 0.00166
- from: IL2
  to: OLL
  kind: electrical
  map:
    contacts:
    - [IL2L, OLLL, 2]
  group: gap
  scale: 0.00166
- from: IL2
  to: RME
  kind: electrical
  map:
    contacts:
    - [IL2L, RMER, 2]
  group: gap
  scale: 0.00166
- from: IL2
  to: RMD
  kind: electrical
  map:
    contacts:
    - [IL2L, RMDL, 2]
  group: gap
  scale: 0.00166
- from: IL2
  to: URAV
  kind: electrical
  map:
    contacts:
    - [IL2L, URAVL, 1]
  group: gap
  scale: 0.00166
- from: AIM
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [AIML, SIBDR, 2]
  group: gap
  scale: 0.00166
- from: AVF
  to: PVC
  kind: electrical
  map:
    contacts:
    - [AVFL, PVCL, 1]
  group: gap
  scale: 0.00166
- from: AVF
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVFL, PVPL, 2]
    - [AVFR, PVPL, 3]
  group: gap
  scale: 0.00166
- from: AVF
  to: AVG
  kind: electrical
  map:
    contacts:
    - [AVFL, AVG, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: AVF
  kind: electrical
  map:
    contacts:
    - [AS11, AVFL, 2]
  group: gap
  scale: 0.00166
- from: AVF
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVFL, PVNR, 1]
  group: gap
  scale: 0.00166
- from: AVF
  to: AVF
  kind: electrical
  map:
    contacts:
    - [AVFL, AVFR, 31]
  group: gap
  scale: 0.00166
- from: AVF
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVFL, VD12, 3]
  group: gap
  scale: 0.00166
- from: AVF
  to: VC
  kind: electrical
  map:
    contacts:
    - [AVFL, VC5, 1]
    - [AVFL, VC4, 1]
    - [AVFR, VC5, 1]
    - [AVFR, VC4, 1]
  group: gap
  scale: 0.00166
- from: AVD
  to: AVD
  kind: electrical
  map:
    contacts:
    - [AVDL, AVDR, 6]
  group: gap
  scale: 0.00166
- from: AVD
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVDL, AVJR, 1]
    - [AVDR, AVJL, 6]
  group: gap
  scale: 0.00166
- from: AVD
  to: FLP
  kind: electrical
  map:
    contacts:
    - [AVDL, FLPL, 5]
    - [AVDL, FLPR, 9]
    - [AVDR, FLPR, 2]
  group: gap
  scale: 0.00166
- from: AVD
  to: PQR
  kind: electrical
  map:
    contacts:
    - [AVDL, PQR, 2]
    - [AVDR, PQR, 3]
  group: gap
  scale: 0.00166
- from: AVD
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVDL, RIFL, 1]
  group: gap
  scale: 0.00166
- from: AVD
  to: AVM
  kind: electrical
  map:
    contacts:
    - [AVDL, AVM, 8]
  group: gap
  scale: 0.00166
- from: AVD
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVDL, PVNR, 1]
    - [AVDR, PVNL, 1]
    - [AVDR, PVNR, 1]
  group: gap
  scale: 0.00166
- from: AVD
  to: PLM
  kind: electrical
  map:
    contacts:
    - [AVDL, PLML, 3]
    - [AVDR, PLML, 2]
  group: gap
  scale: 0.00166
- from: AVD
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVDL, PVT, 1]
  group: gap
  scale: 0.00166
- from: AVD
  to: VA
  kind: electrical
  map:
    contacts:
    - [AVDL, VA10, 1]
  group: gap
  scale: 0.00166
- from: ALM
  to: AVD
  kind: electrical
  map:
    contacts:
    - [ALMR, AVDR, 2]
  group: gap
  scale: 0.00166
- from: AVD
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [AVDR, SIADL, 1]
  group: gap
  scale: 0.00166
- from: AVD
  to: PVC
  kind: electrical
  map:
    contacts:
    - [AVDR, PVCR, 2]
  group: gap
  scale: 0.00166
- from: AVD
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [AVDR, SIBDL, 1]
  group: gap
  scale: 0.00166
- from: AVD
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVDR, PVWR, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AVER, RIML, 9]
    - [AVEL, RIML, 10]
    - [AVER, RIMR, 11]
    - [AVEL, RIMR, 7]
  group: gap
  scale: 0.00166
- from: RIM
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [RIML, SIADL, 1]
    - [RIMR, SIADR, 1]
  group: gap
  scale: 0.00166
- from: RIM
  to: RIS
  kind: electrical
  map:
    contacts:
    - [RIML, RIS, 2]
    - [RIMR, RIS, 2]
  group: gap
  scale: 0.00166
- from: RIM
  to: RMD
  kind: electrical
  map:
    contacts:
    - [RIML, RMDL, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: RMD
  kind: electrical
  map:
    contacts:
    - [AVAR, RMDR, 2]
  group: gap
  scale: 0.00166
- from: AVA
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [AVAR, SAAVR, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: PQR
  kind: electrical
  map:
    contacts:
    - [AVAR, PQR, 17]
  group: gap
  scale: 0.00166
- from: AVA
  to: PHB
  kind: electrical
  map:
    contacts:
    - [AVAR, PHBL, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVAR, PVT, 2]
  group: gap
  scale: 0.00166
- from: AVA
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AVAR, RMDVR, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [AVAR, SIBDL, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVAR, VD11, 1]
  group: gap
  scale: 0.00166
- from: AVA
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVAR, PVWR, 2]
  group: gap
  scale: 0.00166
- from: RMG
  to: RMH
  kind: electrical
  map:
    contacts:
    - [RMGR, RMHL, 1]
    - [RMGR, RMHR, 4]
    - [RMGL, RMHL, 6]
  group: gap
  scale: 0.00166
- from: ALN
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ALNR, RMGR, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AVEL, AVER, 5]
  group: gap
  scale: 0.00166
- from: AVE
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [AVER, RMDDL, 2]
  group: gap
  scale: 0.00166
- from: AVE
  to: RMD
  kind: electrical
  map:
    contacts:
    - [AVER, RMDR, 5]
  group: gap
  scale: 0.00166
- from: AVE
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [AVER, SMDDR, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AVER, RMDVL, 1]
    - [AVER, RMDVR, 7]
    - [AVEL, RMDVR, 2]
  group: gap
  scale: 0.00166
- from: AVE
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVER, RIFL, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVER, DA1, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [AVER, RMEV, 1]
    - [AVEL, RMEV, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AVER, AVKR, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AS1, AVER, 1]
    - [AS1, AVEL, 2]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PVC
  kind: electrical
  map:
    contacts:
    - [AVJL, PVCL, 3]
    - [AVJR, PVCL, 3]
    - [AVJL, PVCR, 19]
    - [AVJR, PVCR, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DVA, PVCL, 3]
    - [DVA, PVCR, 1]
  group: gap
  scale: 0.00166
- from: PVC
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PVCL, PVCR, 67]
  group: gap
  scale: 0.00166
- from: PQR
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PQR, PVCL, 2]
  group: gap
  scale: 0.00166
- from: PHB
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PHBL, PVCL, 3]
  group: gap
  scale: 0.00166
- from: PVC
  to: PVN
  kind: electrical
  map:
    contacts:
    - [PVCL, PVNL, 2]
  group: gap
  scale: 0.00166
- from: DA
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DA8, PVCL, 17]
    - [DA4, PVCL, 1]
    - [DA7, PVCL, 1]
    - [DA9, PVCR, 3]
    - [DA7, PVCR, 3]
  group: gap
  scale: 0.00166
- from: DB
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DB7, PVCL, 8]
    - [DB7, PVCR, 2]
  group: gap
  scale: 0.00166
- from: PDE
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PDEL, PVCL, 2]
    - [PDER, PVCL, 1]
    - [PDER, PVCR, 2]
  group: gap
  scale: 0.00166
- from: PLM
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PLML, PVCL, 4]
    - [PLMR, PVCR, 8]
  group: gap
  scale: 0.00166
- from: PVC
  to: VA
  kind: electrical
  map:
    contacts:
    - [PVCL, VA12, 18]
    - [PVCR, VA9, 3]
    - [PVCR, VA12, 8]
    - [PVCR, VA11, 3]
  group: gap
  scale: 0.00166
- from: PVC
  to: VB
  kind: electrical
  map:
    contacts:
    - [PVCL, VB11, 4]
    - [PVCL, VB10, 2]
    - [PVCR, VB11, 2]
    - [PVCR, VB10, 1]
  group: gap
  scale: 0.00166
- from: LUA
  to: PVC
  kind: electrical
  map:
    contacts:
    - [LUAL, PVCL, 1]
  group: gap
  scale: 0.00166
- from: DD
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DD6, PVCL, 1]
  group: gap
  scale: 0.00166
- from: PVC
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVCL, PVWL, 4]
    - [PVCR, PVWL, 10]
    - [PVCR, PVWR, 10]
  group: gap
  scale: 0.00166
- from: PVC
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVCL, VD13, 1]
  group: gap
  scale: 0.00166
- from: AVJ
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVJL, AVJR, 10]
  group: gap
  scale: 0.00166
- from: AVJ
  to: RIS
  kind: electrical
  map:
    contacts:
    - [AVJL, RIS, 15]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PQR
  kind: electrical
  map:
    contacts:
    - [AVJL, PQR, 5]
    - [AVJR, PQR, 2]
  group: gap
  scale: 0.00166
- from: AVJ
  to: LUA
  kind: electrical
  map:
    contacts:
    - [AVJL, LUAR, 1]
    - [AVJL, LUAL, 5]
    - [AVJR, LUAR, 1]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVJL, PVNL, 5]
    - [AVJR, PVNL, 1]
    - [AVJR, PVNR, 5]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVJL, PVT, 1]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVJL, PVWL, 3]
    - [AVJL, PVWR, 5]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PDB
  kind: electrical
  map:
    contacts:
    - [AVJL, PDB, 2]
  group: gap
  scale: 0.00166
- from: ADE
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [ADER, AVJR, 1]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PHB
  kind: electrical
  map:
    contacts:
    - [AVJR, PHBL, 1]
  group: gap
  scale: 0.00166
- from: AVG
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVG, AVJR, 1]
  group: gap
  scale: 0.00166
- from: AVJ
  to: PHC
  kind: electrical
  map:
    contacts:
    - [AVJR, PHCR, 1]
  group: gap
  scale: 0.00166
- from: OLQD
  to: URB
  kind: electrical
  map:
    contacts:
    - [OLQDR, URBR, 7]
    - [OLQDL, URBL, 3]
  group: gap
  scale: 0.00166
- from: AVK
  to: RIC
  kind: electrical
  map:
    contacts:
    - [AVKR, RICL, 4]
    - [AVKL, RICR, 2]
  group: gap
  scale: 0.00166
- from: RIC
  to: RMH
  kind: electrical
  map:
    contacts:
    - [RICR, RMHR, 1]
  group: gap
  scale: 0.00166
- from: SIAV
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SIAVL, SIBVL, 2]
  group: gap
  scale: 0.00166
- from: SDQ
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SDQR, SIBVL, 2]
  group: gap
  scale: 0.00166
- from: PVC
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [PVCR, SIBVL, 1]
    - [PVCR, SIBVR, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [ADEL, SIBVL, 1]
  group: gap
  scale: 0.00166
- from: RMD
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMDL, SIBVL, 2]
  group: gap
  scale: 0.00166
- from: SIBV
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SIBVL, SIBVR, 1]
  group: gap
  scale: 0.00166
- from: SIBD
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SIBDL, SIBVL, 8]
    - [SIBDR, SIBVR, 10]
  group: gap
  scale: 0.00166
- from: AVE
  to: BAG
  kind: electrical
  map:
    contacts:
    - [AVEL, BAGR, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: RMG
  kind: electrical
  map:
    contacts:
    - [AVEL, RMGL, 2]
  group: gap
  scale: 0.00166
- from: AVE
  to: RIS
  kind: electrical
  map:
    contacts:
    - [AVEL, RIS, 3]
  group: gap
  scale: 0.00166
- from: AVE
  to: AVL
  kind: electrical
  map:
    contacts:
    - [AVEL, AVL, 1]
  group: gap
  scale: 0.00166
- from: AVE
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [AVEL, SMDVR, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: RID
  kind: electrical
  map:
    contacts:
    - [AS11, RID, 1]
  group: gap
  scale: 0.00166
- from: DB
  to: RID
  kind: electrical
  map:
    contacts:
    - [DB3, RID, 1]
    - [DB1, RID, 2]
  group: gap
  scale: 0.00166
- from: DA
  to: RID
  kind: electrical
  map:
    contacts:
    - [DA9, RID, 1]
  group: gap
  scale: 0.00166
- from: PDB
  to: RID
  kind: electrical
  map:
    contacts:
    - [PDB, RID, 2]
  group: gap
  scale: 0.00166
- from: IL1V
  to: URAV
  kind: electrical
  map:
    contacts:
    - [IL1VR, URAVR, 4]
  group: gap
  scale: 0.00166
- from: AQR
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AQR, AVKL, 7]
    - [AQR, AVKR, 2]
  group: gap
  scale: 0.00166
- from: IL1
  to: IL1D
  kind: electrical
  map:
    contacts:
    - [IL1L, IL1DL, 2]
    - [IL1R, IL1DR, 8]
  group: gap
  scale: 0.00166
- from: IL1D
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [IL1DL, RMEV, 1]
    - [IL1DR, RMEV, 4]
  group: gap
  scale: 0.00166
- from: IL1D
  to: IL1D
  kind: electrical
  map:
    contacts:
    - [IL1DL, IL1DR, 3]
  group: gap
  scale: 0.00166
- from: RMDD
  to: RMG
  kind: electrical
  map:
    contacts:
    - [RMDDR, RMGL, 1]
  group: gap
  scale: 0.00166
- from: ALM
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ALML, RMGL, 3]
  group: gap
  scale: 0.00166
- from: AVF
  to: RMG
  kind: electrical
  map:
    contacts:
    - [AVFR, RMGL, 1]
  group: gap
  scale: 0.00166
- from: ALM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [ALMR, PVR, 3]
    - [ALML, PVR, 3]
  group: gap
  scale: 0.00166
- from: ALM
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [ALMR, SDQR, 2]
  group: gap
  scale: 0.00166
- from: ALM
  to: AVM
  kind: electrical
  map:
    contacts:
    - [ALMR, AVM, 16]
    - [ALML, AVM, 7]
  group: gap
  scale: 0.00166
- from: RMDD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [RMDDL, RMDVL, 2]
    - [RMDDR, RMDVR, 5]
  group: gap
  scale: 0.00166
- from: RMDD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RMDDL, SMDDL, 3]
    - [RMDDR, SMDDR, 1]
  group: gap
  scale: 0.00166
- from: RMD
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [RMDL, RMDDL, 1]
    - [RMDL, RMDDR, 1]
  group: gap
  scale: 0.00166
- from: IL1V
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [IL1VL, RMDDL, 1]
  group: gap
  scale: 0.00166
- from: RMDD
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMDDL, SIBVR, 2]
  group: gap
  scale: 0.00166
- from: RIS
  to: RMD
  kind: electrical
  map:
    contacts:
    - [RIS, RMDR, 1]
  group: gap
  scale: 0.00166
- from: RMD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [RMDR, RMDVR, 1]
    - [RMDL, RMDVL, 1]
  group: gap
  scale: 0.00166
- from: RMDD
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [RMDDR, SIADL, 1]
  group: gap
  scale: 0.00166
- from: RMDV
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SIAVR, 1]
    - [RMDVR, SIAVL, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [DVA, SIAVR, 1]
  group: gap
  scale: 0.00166
- from: SDQ
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [SDQR, SIAVR, 1]
  group: gap
  scale: 0.00166
- from: RMD
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RMDL, SIAVR, 1]
  group: gap
  scale: 0.00166
- from: ALN
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [ALNL, SMDDR, 2]
    - [ALNR, SMDDL, 1]
  group: gap
  scale: 0.00166
- from: RMDD
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RMDDR, SAADR, 1]
  group: gap
  scale: 0.00166
- from: ALM
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [ALML, RMDDR, 2]
  group: gap
  scale: 0.00166
- from: ADE
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [ADEL, RMDDR, 1]
  group: gap
  scale: 0.00166
- from: RMH
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RMHL, SMDDL, 1]
  group: gap
  scale: 0.00166
- from: RMH
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMHL, SIBVR, 3]
  group: gap
  scale: 0.00166
- from: SIAD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SIADR, SMDDR, 1]
  group: gap
  scale: 0.00166
- from: SDQ
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [SDQL, SIADR, 1]
  group: gap
  scale: 0.00166
- from: FLP
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [FLPL, SIADR, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [DVA, SIADR, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: ALN
  kind: electrical
  map:
    contacts:
    - [ADER, ALNR, 2]
  group: gap
  scale: 0.00166
- from: ALN
  to: PVR
  kind: electrical
  map:
    contacts:
    - [ALNR, PVR, 16]
  group: gap
  scale: 0.00166
- from: ADE
  to: AVK
  kind: electrical
  map:
    contacts:
    - [ADER, AVKL, 4]
  group: gap
  scale: 0.00166
- from: ADE
  to: PVM
  kind: electrical
  map:
    contacts:
    - [ADER, PVM, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: FLP
  kind: electrical
  map:
    contacts:
    - [ADER, FLPR, 4]
  group: gap
  scale: 0.00166
- from: DVA
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [DVA, SAAVR, 1]
  group: gap
  scale: 0.00166
- from: SAAV
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SAAVR, SMDDL, 4]
  group: gap
  scale: 0.00166
- from: SAAV
  to: VB
  kind: electrical
  map:
    contacts:
    - [SAAVR, VB1, 1]
  group: gap
  scale: 0.00166
- from: RIS
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RIS, SMDDR, 5]
    - [RIS, SMDDL, 2]
  group: gap
  scale: 0.00166
- from: SMDD
  to: VD
  kind: electrical
  map:
    contacts:
    - [SMDDR, VD1, 5]
  group: gap
  scale: 0.00166
- from: PHB
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PHBL, PLNL, 1]
  group: gap
  scale: 0.00166
- from: PHA
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PHAL, PLNL, 1]
    - [PHAR, PLNR, 6]
  group: gap
  scale: 0.00166
- from: PHC
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PHCL, PLNL, 2]
  group: gap
  scale: 0.00166
- from: SAAD
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [SAADL, SDQR, 1]
  group: gap
  scale: 0.00166
- from: RMDV
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RMDVR, SAADL, 1]
  group: gap
  scale: 0.00166
- from: SIAV
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [SIAVL, SIBDL, 2]
  group: gap
  scale: 0.00166
- from: PLN
  to: VA
  kind: electrical
  map:
    contacts:
    - [PLNR, VA2, 2]
  group: gap
  scale: 0.00166
- from: PLM
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PLMR, PLNR, 1]
  group: gap
  scale: 0.00166
- from: OLQD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [OLQDL, RMDVL, 1]
    - [OLQDR, RMDVR, 1]
  group: gap
  scale: 0.00166
- from: RMDV
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SIBVR, 1]
  group: gap
  scale: 0.00166
- from: FLP
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [FLPL, SDQL, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [DVA, SDQL, 1]
    - [DVA, SDQR, 1]
  group: gap
  scale: 0.00166
- from: SDQ
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [SDQL, SDQR, 2]
  group: gap
  scale: 0.00166
- from: FLP
  to: FLP
  kind: electrical
  map:
    contacts:
    - [FLPL, FLPR, 6]
  group: gap
  scale: 0.00166
- from: DD
  to: FLP
  kind: electrical
  map:
    contacts:
    - [DD1, FLPL, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [DVA, PVR, 15]
  group: gap
  scale: 0.00166
- from: DVA
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DVA, PVPL, 1]
  group: gap
  scale: 0.00166
- from: DB
  to: DVA
  kind: electrical
  map:
    contacts:
    - [DB7, DVA, 3]
    - [DB1, DVA, 3]
  group: gap
  scale: 0.00166
- from: AS
  to: DVA
  kind: electrical
  map:
    contacts:
    - [AS11, DVA, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: DVA
  kind: electrical
  map:
    contacts:
    - [AVKL, DVA, 18]
  group: gap
  scale: 0.00166
- from: DVA
  to: PVM
  kind: electrical
  map:
    contacts:
    - [DVA, PVM, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: PDE
  kind: electrical
  map:
    contacts:
    - [DVA, PDEL, 3]
    - [DVA, PDER, 6]
  group: gap
  scale: 0.00166
- from: DVA
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DVA, PVT, 8]
  group: gap
  scale: 0.00166
- from: DA
  to: DVA
  kind: electrical
  map:
    contacts:
    - [DA9, DVA, 3]
  group: gap
  scale: 0.00166
- from: DVA
  to: DVC
  kind: electrical
  map:
    contacts:
    - [DVA, DVC, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: VA
  kind: electrical
  map:
    contacts:
    - [DVA, VA11, 1]
  group: gap
  scale: 0.00166
- from: DVA
  to: PDA
  kind: electrical
  map:
    contacts:
    - [DVA, PDA, 1]
  group: gap
  scale: 0.00166
- from: RIS
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RIS, RMEV, 1]
  group: gap
  scale: 0.00166
- from: PVC
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PVCR, PVR, 19]
  group: gap
  scale: 0.00166
- from: LUA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [LUAR, PVR, 9]
    - [LUAL, PVR, 6]
  group: gap
  scale: 0.00166
- from: DB
  to: PVR
  kind: electrical
  map:
    contacts:
    - [DB7, PVR, 4]
  group: gap
  scale: 0.00166
- from: BDU
  to: PVR
  kind: electrical
  map:
    contacts:
    - [BDUR, PVR, 3]
  group: gap
  scale: 0.00166
- from: AVM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [AVM, PVR, 4]
  group: gap
  scale: 0.00166
- from: PVN
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PVNR, PVR, 5]
  group: gap
  scale: 0.00166
- from: PVM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PVM, PVR, 1]
  group: gap
  scale: 0.00166
- from: PDE
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PDEL, PVR, 8]
    - [PDER, PVR, 9]
  group: gap
  scale: 0.00166
- from: PLM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PLML, PVR, 15]
    - [PLMR, PVR, 3]
  group: gap
  scale: 0.00166
- from: PHA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PHAR, PVR, 2]
  group: gap
  scale: 0.00166
- from: DA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [DA9, PVR, 15]
  group: gap
  scale: 0.00166
- from: PVR
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVR, PVWR, 2]
  group: gap
  scale: 0.00166
- from: PDB
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PDB, PVR, 13]
  group: gap
  scale: 0.00166
- from: PVR
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVR, VD13, 1]
  group: gap
  scale: 0.00166
- from: AVG
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVG, PVPL, 3]
  group: gap
  scale: 0.00166
- from: AS
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AS11, PVPL, 6]
  group: gap
  scale: 0.00166
- from: PVP
  to: VA
  kind: electrical
  map:
    contacts:
    - [PVPL, VA12, 1]
  group: gap
  scale: 0.00166
- from: PHB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PHBR, PVPL, 1]
  group: gap
  scale: 0.00166
- from: PDB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PDB, PVPL, 1]
  group: gap
  scale: 0.00166
- from: PVC
  to: PVD
  kind: electrical
  map:
    contacts:
    - [PVCR, PVDL, 1]
    - [PVCR, PVDR, 2]
  group: gap
  scale: 0.00166
- from: PVC
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [PVCR, SIBDR, 1]
  group: gap
  scale: 0.00166
- from: PVC
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVCR, PVT, 4]
  group: gap
  scale: 0.00166
- from: PHC
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PHCR, PVCR, 5]
  group: gap
  scale: 0.00166
- from: PQR
  to: PVN
  kind: electrical
  map:
    contacts:
    - [PQR, PVNL, 3]
    - [PQR, PVNR, 2]
  group: gap
  scale: 0.00166
- from: PHB
  to: PHB
  kind: electrical
  map:
    contacts:
    - [PHBL, PHBR, 17]
  group: gap
  scale: 0.00166
- from: LUA
  to: PVN
  kind: electrical
  map:
    contacts:
    - [LUAR, PVNR, 2]
    - [LUAL, PVNL, 3]
  group: gap
  scale: 0.00166
- from: LUA
  to: PLM
  kind: electrical
  map:
    contacts:
    - [LUAR, PLMR, 9]
    - [LUAL, PLML, 8]
  group: gap
  scale: 0.00166
- from: LUA
  to: PVT
  kind: electrical
  map:
    contacts:
    - [LUAR, PVT, 4]
  group: gap
  scale: 0.00166
- from: LUA
  to: PVW
  kind: electrical
  map:
    contacts:
    - [LUAR, PVWL, 3]
    - [LUAR, PVWR, 3]
  group: gap
  scale: 0.00166
- from: BDU
  to: PVN
  kind: electrical
  map:
    contacts:
    - [BDUL, PVNL, 1]
  group: gap
  scale: 0.00166
- from: PVN
  to: PVN
  kind: electrical
  map:
    contacts:
    - [PVNL, PVNR, 2]
  group: gap
  scale: 0.00166
- from: PVN
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVNL, PVT, 2]
    - [PVNR, PVT, 3]
  group: gap
  scale: 0.00166
- from: AS
  to: AVG
  kind: electrical
  map:
    contacts:
    - [AS11, AVG, 1]
  group: gap
  scale: 0.00166
- from: AVG
  to: PVD
  kind: electrical
  map:
    contacts:
    - [AVG, PVDL, 1]
  group: gap
  scale: 0.00166
- from: AVG
  to: PHA
  kind: electrical
  map:
    contacts:
    - [AVG, PHAL, 3]
    - [AVG, PHAR, 2]
  group: gap
  scale: 0.00166
- from: AVG
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVG, PVT, 4]
  group: gap
  scale: 0.00166
- from: AVG
  to: PHC
  kind: electrical
  map:
    contacts:
    - [AVG, PHCR, 1]
  group: gap
  scale: 0.00166
- from: AVG
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AVG, DVC, 12]
  group: gap
  scale: 0.00166
- from: AVG
  to: DD
  kind: electrical
  map:
    contacts:
    - [AVG, DD6, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: DA
  to: DD
  kind: electrical
  map:
    contacts:
    - [DA8, DD6, 2]
  group: gap
  scale: 0.00166
- from: DA
  to: DVB
  kind: electrical
  map:
    contacts:
    - [DA8, DVB, 5]
  group: gap
  scale: 0.00166
- from: DA
  to: PDA
  kind: electrical
  map:
    contacts:
    - [DA8, PDA, 1]
    - [DA9, PDA, 9]
  group: gap
  scale: 0.00166
- from: AS
  to: DB
  kind: electrical
  map:
    contacts:
    - [AS10, DB7, 1]
  group: gap
  scale: 0.00166
- from: DB
  to: PDB
  kind: electrical
  map:
    contacts:
    - [DB7, PDB, 2]
  group: gap
  scale: 0.00166
- from: DB
  to: VA
  kind: electrical
  map:
    contacts:
    - [DB7, VA10, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: AS
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AS11, AVKL, 1]
    - [AS10, AVKL, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: VB
  kind: electrical
  map:
    contacts:
    - [AS11, VB11, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: DVB
  kind: electrical
  map:
    contacts:
    - [AS11, DVB, 4]
  group: gap
  scale: 0.00166
- from: AS
  to: PDB
  kind: electrical
  map:
    contacts:
    - [AS11, PDB, 4]
  group: gap
  scale: 0.00166
- from: CEPV
  to: URAV
  kind: electrical
  map:
    contacts:
    - [CEPVL, URAVL, 3]
  group: gap
  scale: 0.00166
- from: RIF
  to: VD
  kind: electrical
  map:
    contacts:
    - [RIFL, VD1, 1]
  group: gap
  scale: 0.00166
- from: RMD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RMDL, SMDDL, 2]
  group: gap
  scale: 0.00166
- from: SIBD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SIBDL, SMDDL, 3]
  group: gap
  scale: 0.00166
- from: DVC
  to: PVN
  kind: electrical
  map:
    contacts:
    - [DVC, PVNR, 1]
  group: gap
  scale: 0.00166
- from: PVN
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVNR, PVWR, 6]
  group: gap
  scale: 0.00166
- from: PVN
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVNR, VD13, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: PVM
  kind: electrical
  map:
    contacts:
    - [AVKL, PVM, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: PDE
  kind: electrical
  map:
    contacts:
    - [AVKL, PDER, 1]
    - [AVKR, PDEL, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVKL, VB11, 1]
    - [AVKL, VB10, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: AVL
  kind: electrical
  map:
    contacts:
    - [AVKL, AVL, 3]
  group: gap
  scale: 0.00166
- from: AVK
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVKL, PVT, 5]
    - [AVKR, PVT, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AVKL, AVKR, 9]
  group: gap
  scale: 0.00166
- from: DA
  to: FLP
  kind: electrical
  map:
    contacts:
    - [DA1, FLPR, 5]
    - [DA2, FLPR, 6]
    - [DA3, FLPR, 16]
  group: gap
  scale: 0.00166
- from: DA
  to: SABV
  kind: electrical
  map:
    contacts:
    - [DA1, SABVR, 1]
  group: gap
  scale: 0.00166
- from: SABD
  to: VA
  kind: electrical
  map:
    contacts:
    - [SABD, VA2, 12]
    - [SABD, VA3, 2]
  group: gap
  scale: 0.00166
- from: VA
  to: VA
  kind: electrical
  map:
    contacts:
    - [VA2, VA6, 1]
    - [VA11, VA12, 1]
    - [VA4, VA7, 1]
  group: gap
  scale: 0.00166
- from: VA
  to: VD
  kind: electrical
  map:
    contacts:
    - [VA2, VD2, 1]
    - [VA12, VD12, 8]
    - [VA12, VD13, 6]
    - [VA3, VD3, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: VA
  to: VB
  kind: electrical
  map:
    contacts:
    - [VA4, VB3, 1]
    - [VA9, VB8, 3]
    - [VA12, VB11, 7]
    - [VA11, VB10, 3]
  group: gap
  scale: 0.00166
- from: PDE
  to: PVM
  kind: electrical
  map:
    contacts:
    - [PDEL, PVM, 11]
    - [PDER, PVM, 8]
  group: gap
  scale: 0.00166
- from: DB
  to: PVM
  kind: electrical
  map:
    contacts:
    - [DB3, PVM, 2]
  group: gap
  scale: 0.00166
- from: PVM
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVM, VD9, 1]
  group: gap
  scale: 0.00166
- from: PDE
  to: PDE
  kind: electrical
  map:
    contacts:
    - [PDEL, PDER, 25]
  group: gap
  scale: 0.00166
- from: PDE
  to: PLM
  kind: electrical
  map:
    contacts:
    - [PDEL, PLML, 2]
    - [PDEL, PLMR, 4]
    - [PDER, PLML, 3]
    - [PDER, PLMR, 2]
  group: gap
  scale: 0.00166
- from: PDE
  to: VD
  kind: electrical
  map:
    contacts:
    - [PDEL, VD6, 2]
    - [PDER, VD9, 5]
  group: gap
  scale: 0.00166
- from: PDE
  to: VB
  kind: electrical
  map:
    contacts:
    - [PDEL, VB10, 1]
    - [PDER, VB9, 7]
    - [PDER, VB10, 4]
  group: gap
  scale: 0.00166
- from: PDE
  to: PVD
  kind: electrical
  map:
    contacts:
    - [PDER, PVDR, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: FLP
  kind: electrical
  map:
    contacts:
    - [AS1, FLPR, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: RME
  kind: electrical
  map:
    contacts:
    - [ADEL, RMER, 1]
  group: gap
  scale: 0.00166
- from: ADE
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [ADEL, SIBDL, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: DD
  to: VC
  kind: electrical
  map:
    contacts:
    - [DD1, VC1, 1]
    - [DD4, VC2, 2]
    - [DD4, VC3, 2]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: DD
  to: SABV
  kind: electrical
  map:
    contacts:
    - [DD1, SABVR, 1]
  group: gap
  scale: 0.00166
- from: SABD
  to: VB
  kind: electrical
  map:
    contacts:
    - [SABD, VB1, 3]
  group: gap
  scale: 0.00166
- from: AVF
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVFR, VB1, 1]
  group: gap
  scale: 0.00166
- from: AVK
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AVKR, RIMR, 1]
  group: gap
  scale: 0.00166
- from: DB
  to: DD
  kind: electrical
  map:
    contacts:
    - [DB3, DD3, 1]
    - [DB4, DD3, 1]
  group: gap
  scale: 0.00166
- from: PHC
  to: VA
  kind: electrical
  map:
    contacts:
    - [PHCL, VA12, 1]
  group: gap
  scale: 0.00166
- from: DD
  to: VA
  kind: electrical
  map:
    contacts:
    - [DD6, VA12, 7]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: DA
  to: VB
  kind: electrical
  map:
    contacts:
    - [DA9, VB11, 1]
  group: gap
  scale: 0.00166
- from: VB
  to: VD
  kind: electrical
  map:
    contacts:
    - [VB11, VD12, 1]
    - [VB10, VD11, 1]
    - [VB10, VD12, 1]
  group: gap
  scale: 0.00166
- from: PVD
  to: PVD
  kind: electrical
  map:
    contacts:
    - [PVDL, PVDR, 3]
  group: gap
  scale: 0.00166
- from: CAN
  to: PVD
  kind: electrical
  map:
    contacts:
    - [CANL, PVDL, 100]
    - [CANR, PVDR, 100]
  group: gap
  scale: 0.00166
- from: DA
  to: PVD
  kind: electrical
  map:
    contacts:
    - [DA5, PVDL, 1]
    - [DA3, PVDL, 1]
  group: gap
  scale: 0.00166
- from: PVD
  to: VA
  kind: electrical
  map:
    contacts:
    - [PVDL, VA10, 1]
  group: gap
  scale: 0.00166
- from: DB
  to: PVD
  kind: electrical
  map:
    contacts:
    - [DB1, PVDL, 1]
  group: gap
  scale: 0.00166
- from: DVC
  to: PVD
  kind: electrical
  map:
    contacts:
    - [DVC, PVDR, 1]
  group: gap
  scale: 0.00166
- from: PVD
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVDR, VD9, 1]
  group: gap
  scale: 0.00166
- from: AS
  to: PVD
  kind: electrical
  map:
    contacts:
    - [AS3, PVDR, 1]
  group: gap
  scale: 0.00166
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
  group: gap
  scale: 0.00166
- from: IL1
  to: URB
  kind: electrical
  map:
    contacts:
    - [IL1L, URBL, 2]
  group: gap
  scale: 0.00166
- from: IL1
  to: RME
  kind: electrical
  map:
    contacts:
    - [IL1L, RMER, 1]
  group: gap
  scale: 0.00166
- from: IL1
  to: IL1V
  kind: electrical
  map:
    contacts:
    - [IL1L, IL1VL, 8]
    - [IL1R, IL1VR, 8]
  group: gap
  scale: 0.00166
- from: AVL
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVL, PVT, 6]
  group: gap
  scale: 0.00166
- from: AVL
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVL, DA9, 4]
  group: gap
  scale: 0.00166
- from: AVL
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AVL, DVC, 22]
  group: gap
  scale: 0.00166
- from: AVL
  to: DD
  kind: electrical
  map:
    contacts:
    - [AVL, DD6, 28]
  group: gap
  scale: 0.00166
- from: AVL
  to: DVB
  kind: electrical
  map:
    contacts:
    - [AVL, DVB, 14]
  group: gap
  scale: 0.00166
- from: AVL
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVL, VD11, 1]
    - [AVL, VD12, 2]
    - [AVL, VD13, 5]
  group: gap
  scale: 0.00166
- from: AVL
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVL, PVWR, 3]
  group: gap
  scale: 0.00166
- from: AVL
  to: PDA
  kind: electrical
  map:
    contacts:
    - [AVL, PDA, 3]
  group: gap
  scale: 0.00166
- from: RMD
  to: RME
  kind: electrical
  map:
    contacts:
    - [RMDL, RMER, 1]
  group: gap
  scale: 0.00166
- from: RME
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RMER, RMEV, 1]
    - [RMEL, RMEV, 4]
  group: gap
  scale: 0.00166
- from: PHA
  to: PHA
  kind: electrical
  map:
    contacts:
    - [PHAL, PHAR, 7]
  group: gap
  scale: 0.00166
- from: PHA
  to: PHC
  kind: electrical
  map:
    contacts:
    - [PHAL, PHCL, 1]
    - [PHAR, PHCR, 1]
  group: gap
  scale: 0.00166
- from: PDA
  to: PHA
  kind: electrical
  map:
    contacts:
    - [PDA, PHAR, 1]
  group: gap
  scale: 0.00166
- from: PHB
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PHBR, PVT, 1]
  group: gap
  scale: 0.00166
- from: PHB
  to: PHC
  kind: electrical
  map:
    contacts:
    - [PHBR, PHCR, 1]
  group: gap
  scale: 0.00166
- from: PVT
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [PVT, RMEV, 1]
  group: gap
  scale: 0.00166
- from: PVT
  to: URAV
  kind: electrical
  map:
    contacts:
    - [PVT, URAVL, 1]
  group: gap
  scale: 0.00166
- from: DVC
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DVC, PVT, 11]
  group: gap
  scale: 0.00166
- from: DD
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DD6, PVT, 3]
  group: gap
  scale: 0.00166
- from: PVT
  to: VC
  kind: electrical
  map:
    contacts:
    - [PVT, VC2, 1]
    - [PVT, VC6, 2]
    - [PVT, VC3, 1]
    - [PVT, VC5, 2]
  group: gap
  scale: 0.00166
- from: DVB
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DVB, PVT, 3]
  group: gap
  scale: 0.00166
- from: PVT
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVT, VD11, 3]
    - [PVT, VD12, 4]
    - [PVT, VD13, 17]
  group: gap
  scale: 0.00166
- from: PVT
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVT, PVWR, 2]
  group: gap
  scale: 0.00166
- from: PHC
  to: PHC
  kind: electrical
  map:
    contacts:
    - [PHCL, PHCR, 2]
  group: gap
  scale: 0.00166
- from: DA
  to: PHC
  kind: electrical
  map:
    contacts:
    - [DA9, PHCR, 7]
  group: gap
  scale: 0.00166
- from: DA
  to: VD
  kind: electrical
  map:
    contacts:
    - [DA9, VD13, 2]
  group: gap
  scale: 0.00166
- from: IL2D
  to: URAD
  kind: electrical
  map:
    contacts:
    - [IL2DL, URADL, 1]
    - [IL2DR, URADR, 1]
  group: gap
  scale: 0.00166
- from: RMED
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RMED, RMEV, 6]
  group: gap
  scale: 0.00166
- from: IL2D
  to: RMED
  kind: electrical
  map:
    contacts:
    - [IL2DR, RMED, 1]
  group: gap
  scale: 0.00166
- from: IL1V
  to: RMED
  kind: electrical
  map:
    contacts:
    - [IL1VL, RMED, 3]
  group: gap
  scale: 0.00166
- from: IL1D
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [IL1DR, RMDVR, 1]
  group: gap
  scale: 0.00166
- from: URAD
  to: URYD
  kind: electrical
  map:
    contacts:
    - [URADR, URYDR, 1]
  group: gap
  scale: 0.00166
- from: IL2V
  to: URAV
  kind: electrical
  map:
    contacts:
    - [IL2VL, URAVL, 3]
  group: gap
  scale: 0.00166
- from: IL1V
  to: IL1V
  kind: electrical
  map:
    contacts:
    - [IL1VL, IL1VR, 11]
  group: gap
  scale: 0.00166
- from: DD
  to: DVC
  kind: electrical
  map:
    contacts:
    - [DD6, DVC, 1]
  group: gap
  scale: 0.00166
- from: DVC
  to: VD
  kind: electrical
  map:
    contacts:
    - [DVC, VD1, 2]
    - [DVC, VD11, 1]
    - [DVC, VD13, 1]
  group: gap
  scale: 0.00166
- from: DVB
  to: DVC
  kind: electrical
  map:
    contacts:
    - [DVB, DVC, 15]
  group: gap
  scale: 0.00166
- from: DVC
  to: VC
  kind: electrical
  map:
    contacts:
    - [DVC, VC6, 1]
    - [DVC, VC5, 1]
  group: gap
  scale: 0.00166
- from: IL1V
  to: IL2V
  kind: electrical
  map:
    contacts:
    - [IL1VR, IL2VR, 1]
  group: gap
  scale: 0.00166
- from: DD
  to: DVB
  kind: electrical
  map:
    contacts:
    - [DD6, DVB, 3]
  group: gap
  scale: 0.00166
- from: DD
  to: PDB
  kind: electrical
  map:
    contacts:
    - [DD6, PDB, 2]
  group: gap
  scale: 0.00166
- from: DD
  to: PDA
  kind: electrical
  map:
    contacts:
    - [DD6, PDA, 1]
  group: gap
  scale: 0.00166
- from: VC
  to: VD
  kind: electrical
  map:
    contacts:
    - [VC2, VD1, 1]
    - [VC1, VD1, 1]
  group: gap
  scale: 0.00166
- from: VC
  to: VC
  kind: electrical
  map:
    contacts:
    - [VC1, VC2, 12]
    - [VC2, VC3, 3]
    - [VC1, VC3, 7]
    - [VC5, VC6, 4]
    - [VC3, VC4, 4]
    - [VC4, VC5, 4]
  group: gap
  scale: 0.00166
- from: DVB
  to: VD
  kind: electrical
  map:
    contacts:
    - [DVB, VD13, 5]
  group: gap
  scale: 0.00166
- from: PVW
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVWL, PVWR, 2]
  group: gap
  scale: 0.00166
- from: PVW
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVWL, VD13, 1]
    - [PVWR, VD13, 2]
  group: gap
  scale: 0.00166
- from: PDB
  to: VD
  kind: electrical
  map:
    contacts:
    - [PDB, VD13, 4]
  group: gap
  scale: 0.00166
- from: PDA
  to: PDB
  kind: electrical
  map:
    contacts:
    - [PDA, PDB, 5]
  group: gap
  scale: 0.00166
- from: DA
  to: DB
  kind: electrical
  map:
    contacts:
    - [DA6, DB1, 1]
  group: gap
  scale: 0.00166
- {from: q, to: q_d, weight: 1, note: 'dorsal stretch = clamp(q, 0, 1)'}
- {from: q, to: q_v, weight: -1, note: 'ventral stretch = clamp(-q, 0, 1)'}
- {from: q_d, to: DB, map: previous, group: prop_B, note: 'NCAP proprioception: a bend travels down the body'}
- {from: osc_d, to: DB, map: head, group: osc_B, module: head_oscillators, note: starts the wave at the head}
- {from: q_v, to: VB, map: previous, group: prop_B, note: 'NCAP proprioception: a bend travels down the body'}
- {from: osc_v, to: VB, map: head, group: osc_B, module: head_oscillators, note: starts the wave at the head}
- {from: MD, to: torque, weight: 1}
- {from: MV, to: torque, weight: -1}
