# Imported by ncap-import from cect Cook2019HermReader.json. Edit freely; re-import to refresh from data.
# command: ncap-import cook2019 --cells '[A-Z]*' --exclude 'CEPsh*,GLR*' -o celegans_cook2019.yaml
# selection: [A-Z]* minus CEPsh*, GLR*
# 302 neurons and 95 muscles in 138 classes; 2075 chemical and 658 electrical class pairs from data
# class rules: ^(?P<class>AS|DA|DB|DD|VA|VB|VC|VD)(?P<index>\d+)$; ^(?P<class>M[DV])[LR](?P<index>\d+)$; then L/R pairs
# sharing: class; signs: GABA inhibitory, Acetylcholine excitatory, Glutamate excitatory
name: celegans_cook2019
description: 'Wiring from cect Cook2019HermReader.json: the cells matching [A-Z]*, grouped into classes, their chemical
  synapses weighted by synapse count x a learnable strength per class pair (class sharing) and signed by the presynaptic
  transmitter (GABA inhibitory, Acetylcholine excitatory, Glutamate excitatory), gap junctions as conductances (on).
  Leaky neurons (tau 0.1 s), graded; body-wall muscles per joint, torque = MD - MV; NCAP proprioception onto DB
  (dorsal), VB (ventral); tonic drive: AVB. Left out: 101 gap junctions onto muscles.'
reference: 'Cook, Jarrell, Brittin et al. (2019) Whole-animal connectomes of both Caenorhabditis elegans sexes.
  Nature 571:63-71; Wang, Vidal, Sural et al. (2024) A neurotransmitter atlas of C. elegans males and hermaphrodites.
  eLife 13:RP95402 (via cect''s OpenWormUnifiedReader: Cook 2019 chemical synapses split by the presynaptic cell''s
  transmitter)'
constants: {oscillator_period: 60}
modules:
  head_oscillators: {default: true, doc: a square wave drives the first joint's proprioceptive classes}
integration: {timestep: 0.03, substeps: 1, method: exponential}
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
    tau: 0.1
    doc: 2 cells
    cells: [I1L, I1R]
  I2:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [I2L, I2R]
  I3:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [I3]
  I5:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [I5]
  I6:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [I6]
  M2:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [M2L, M2R]
  M3:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [M3L, M3R]
  MC:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [MCL, MCR]
  MI:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [MI]
  NSM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [NSML, NSMR]
  M1:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [M1]
  I4:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [I4]
  M4:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [M4]
  M5:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [M5]
  RIP:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIPL, RIPR]
  ASI:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ASIL, ASIR]
  AWA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AWAL, AWAR]
  ASG:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ASGL, ASGR]
  ASE:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ASEL, ASER]
  ADF:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ADFL, ADFR]
  AWC:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AWCL, AWCR]
  ASK:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ASKL, ASKR]
  CEPV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [CEPVL, CEPVR]
  AIY:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AIYL, AIYR]
  AIA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AIAL, AIAR]
  AIZ:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AIZL, AIZR]
  RIB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIBL, RIBR]
  AIB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AIBL, AIBR]
  SAAV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SAAVL, SAAVR]
  RIA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIAL, RIAR]
  RMF:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMFL, RMFR]
  ASH:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ASHL, ASHR]
  ADL:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ADLL, ADLR]
  ASJ:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ASJL, ASJR]
  CEPD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [CEPDL, CEPDR]
  ALA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [ALA]
  PVQ:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PVQL, PVQR]
  HSN:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [HSNL, HSNR]
  AWB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AWBL, AWBR]
  AFD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AFDL, AFDR]
  ADA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ADAL, ADAR]
  RIR:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [RIR]
  AUA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AUAL, AUAR]
  RIF:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIFL, RIFR]
  RIG:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIGL, RIGR]
  AIN:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AINL, AINR]
  AVH:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVHL, AVHR]
  AVB:
    role: hidden
    activation: graded
    tau: 0.1
    rest: 1.0
    doc: 2 cells, tonic drive
    cells: [AVBL, AVBR]
  SMBD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SMBDL, SMBDR]
  SMBV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SMBVL, SMBVR]
  URYV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [URYVL, URYVR]
  OLQV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [OLQVL, OLQVR]
  AIM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AIML, AIMR]
  IL2:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [IL2L, IL2R]
  OLL:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [OLLL, OLLR]
  URX:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [URXL, URXR]
  RIV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIVL, RIVR]
  SMDV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SMDVL, SMDVR]
  BAG:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [BAGL, BAGR]
  RIH:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [RIH]
  PVP:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PVPL, PVPR]
  AVA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVAL, AVAR]
  AVF:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVFL, AVFR]
  AVD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVDL, AVDR]
  RIM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RIML, RIMR]
  RMG:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMGL, RMGR]
  AVE:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVEL, AVER]
  PVC:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PVCL, PVCR]
  AVJ:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVJL, AVJR]
  URB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [URBL, URBR]
  RIC:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RICL, RICR]
  SIBV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SIBVL, SIBVR]
  RID:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [RID]
  URAV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [URAVL, URAVR]
  AQR:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [AQR]
  IL1D:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [IL1DL, IL1DR]
  ALM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ALML, ALMR]
  RMDD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMDDL, RMDDR]
  RMD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMDL, RMDR]
  SIAD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SIADL, SIADR]
  SIAV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SIAVL, SIAVR]
  ALN:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ALNL, ALNR]
  RMH:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMHL, RMHR]
  ADE:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [ADEL, ADER]
  SMDD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SMDDL, SMDDR]
  PLN:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PLNL, PLNR]
  SAAD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SAADL, SAADR]
  RMDV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMDVL, RMDVR]
  SDQ:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SDQL, SDQR]
  FLP:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [FLPL, FLPR]
  DVA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [DVA]
  RIS:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [RIS]
  PVR:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [PVR]
  PQR:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [PQR]
  PHB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PHBL, PHBR]
  LUA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [LUAL, LUAR]
  PVN:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PVNL, PVNR]
  AVG:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [AVG]
  DA:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    doc: 9 cells
    cells: {DA1: 0.005, DA2: 0.113, DA3: 0.225, DA4: 0.329, DA5: 0.412, DA6: 0.452, DA7: 0.608, DA8: 0.729, DA9: 0.915}
  DB:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    side: dorsal
    doc: 7 cells
    cells: {DB1: 0.095, DB2: 0.237, DB3: 0.326, DB4: 0.479, DB5: 0.603, DB6: 0.724, DB7: 0.905}
  AS:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    doc: 11 cells
    cells: {AS1: 0.0, AS2: 0.097, AS3: 0.184, AS4: 0.276, AS5: 0.321, AS6: 0.43, AS7: 0.549, AS8: 0.67, AS9: 0.785,
      AS10: 0.87, AS11: 0.929}
  BDU:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [BDUL, BDUR]
  AVM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [AVM]
  AVK:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [AVKL, AVKR]
  VA:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    doc: 12 cells
    cells: {VA1: 0.038, VA2: 0.093, VA3: 0.212, VA4: 0.32, VA5: 0.378, VA6: 0.438, VA7: 0.518, VA8: 0.626, VA9: 0.7,
      VA10: 0.768, VA11: 0.846, VA12: 0.934}
  VB:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    side: ventral
    doc: 11 cells
    cells: {VB1: 0.043, VB2: 0.177, VB3: 0.306, VB4: 0.385, VB5: 0.445, VB6: 0.522, VB7: 0.633, VB8: 0.755, VB9: 0.815,
      VB10: 0.838, VB11: 0.903}
  PVM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [PVM]
  PDE:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PDEL, PDER]
  PLM:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PLML, PLMR]
  DD:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    doc: 6 cells
    cells: {DD1: 0.102, DD2: 0.272, DD3: 0.407, DD4: 0.614, DD5: 0.815, DD6: 1.0}
  URYD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [URYDL, URYDR]
  SABD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [SABD]
  PVD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PVDL, PVDR]
  VD:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    doc: 13 cells
    cells: {VD1: 0.041, VD2: 0.106, VD3: 0.248, VD4: 0.345, VD5: 0.377, VD6: 0.454, VD7: 0.514, VD8: 0.603, VD9: 0.724,
      VD10: 0.785, VD11: 0.844, VD12: 0.892, VD13: 0.933}
  IL1:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [IL1L, IL1R]
  AVL:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [AVL]
  RME:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [RMEL, RMER]
  SIBD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [SIBDL, SIBDR]
  PHA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PHAL, PHAR]
  PVT:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [PVT]
  PHC:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PHCL, PHCR]
  IL2D:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [IL2DL, IL2DR]
  OLQD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [OLQDL, OLQDR]
  URAD:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [URADL, URADR]
  RMED:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [RMED]
  RMEV:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [RMEV]
  IL2V:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [IL2VL, IL2VR]
  IL1V:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [IL1VL, IL1VR]
  DVC:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [DVC]
  CAN:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [CANL, CANR]
  VC:
    role: hidden
    per: joint
    activation: graded
    tau: 0.1
    doc: 6 cells
    cells: {VC1: 0.24, VC2: 0.261, VC3: 0.435, VC4: 0.573, VC5: 0.525, VC6: 0.67}
  DVB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [DVB]
  PVW:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 2 cells
    cells: [PVWL, PVWR]
  PDB:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [PDB]
  PDA:
    role: hidden
    activation: graded
    tau: 0.1
    doc: 1 cell
    cells: [PDA]
  SABV:
    role: hidden
    activation: graded
    tau: 0.1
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
  I1_I2: {sign: excitatory, init: 1.0, doc: 'I1 -> I2 chemical gain; 2 cell pairs, mean count 8'}
  I1_I3: {sign: excitatory, init: 1.0, doc: 'I1 -> I3 chemical gain; 2 cell pairs, mean count 2'}
  I1_I5: {sign: excitatory, init: 1.0, doc: 'I1 -> I5 chemical gain; 2 cell pairs, mean count 2'}
  I1_I6: {sign: excitatory, init: 1.0, doc: 'I1 -> I6 chemical gain; 1 cell pairs, mean count 1'}
  I1_M2: {sign: excitatory, init: 1.0, doc: 'I1 -> M2 chemical gain; 3 cell pairs, mean count 2.33'}
  I1_M3: {sign: excitatory, init: 1.0, doc: 'I1 -> M3 chemical gain; 4 cell pairs, mean count 4.25'}
  I1_MC: {sign: excitatory, init: 1.0, doc: 'I1 -> MC chemical gain; 4 cell pairs, mean count 2.75'}
  I1_MI: {sign: excitatory, init: 1.0, doc: 'I1 -> MI chemical gain; 2 cell pairs, mean count 1.5'}
  I1_NSM: {sign: excitatory, init: 1.0, doc: 'I1 -> NSM chemical gain; 3 cell pairs, mean count 2'}
  I2_I1: {sign: excitatory, init: 1.0, doc: 'I2 -> I1 chemical gain; 2 cell pairs, mean count 1.5'}
  I2_I5: {sign: excitatory, init: 1.0, doc: 'I2 -> I5 chemical gain; 2 cell pairs, mean count 2'}
  I2_I6: {sign: excitatory, init: 1.0, doc: 'I2 -> I6 chemical gain; 2 cell pairs, mean count 2.5'}
  I2_M3: {sign: excitatory, init: 1.0, doc: 'I2 -> M3 chemical gain; 2 cell pairs, mean count 2.5'}
  I2_NSM: {sign: excitatory, init: 1.0, doc: 'I2 -> NSM chemical gain; 4 cell pairs, mean count 19.8'}
  I2_I2: {sign: excitatory, init: 1.0, doc: 'I2 -> I2 chemical gain; 2 cell pairs, mean count 3'}
  I2_M1: {sign: excitatory, init: 1.0, doc: 'I2 -> M1 chemical gain; 2 cell pairs, mean count 2'}
  I2_I4: {sign: excitatory, init: 1.0, doc: 'I2 -> I4 chemical gain; 2 cell pairs, mean count 16.5'}
  I2_M4: {sign: excitatory, init: 1.0, doc: 'I2 -> M4 chemical gain; 2 cell pairs, mean count 3.5'}
  I3_I1: {sign: excitatory, init: 1.0, doc: 'I3 -> I1 chemical gain; 2 cell pairs, mean count 1'}
  I3_I5: {sign: excitatory, init: 1.0, doc: 'I3 -> I5 chemical gain; 1 cell pairs, mean count 2'}
  I3_I6: {sign: excitatory, init: 1.0, doc: 'I3 -> I6 chemical gain; 1 cell pairs, mean count 1'}
  I3_M2: {sign: excitatory, init: 1.0, doc: 'I3 -> M2 chemical gain; 1 cell pairs, mean count 2'}
  I3_M3: {sign: excitatory, init: 1.0, doc: 'I3 -> M3 chemical gain; 2 cell pairs, mean count 2'}
  I3_MC: {sign: excitatory, init: 1.0, doc: 'I3 -> MC chemical gain; 2 cell pairs, mean count 1.5'}
  I3_MI: {sign: excitatory, init: 1.0, doc: 'I3 -> MI chemical gain; 1 cell pairs, mean count 1'}
  I3_M1: {sign: excitatory, init: 1.0, doc: 'I3 -> M1 chemical gain; 1 cell pairs, mean count 2'}
  I3_NSM: {sign: excitatory, init: 1.0, doc: 'I3 -> NSM chemical gain; 1 cell pairs, mean count 2'}
  I3_M4: {sign: excitatory, init: 1.0, doc: 'I3 -> M4 chemical gain; 1 cell pairs, mean count 2'}
  I5_I1: {sign: excitatory, init: 1.0, doc: 'I5 -> I1 chemical gain; 1 cell pairs, mean count 2'}
  I5_I2: {sign: excitatory, init: 1.0, doc: 'I5 -> I2 chemical gain; 2 cell pairs, mean count 2'}
  I5_I3: {sign: excitatory, init: 1.0, doc: 'I5 -> I3 chemical gain; 1 cell pairs, mean count 1'}
  I5_M2: {sign: excitatory, init: 1.0, doc: 'I5 -> M2 chemical gain; 1 cell pairs, mean count 4'}
  I5_M3: {sign: excitatory, init: 1.0, doc: 'I5 -> M3 chemical gain; 2 cell pairs, mean count 3'}
  I5_MI: {sign: excitatory, init: 1.0, doc: 'I5 -> MI chemical gain; 1 cell pairs, mean count 4'}
  I5_NSM: {sign: excitatory, init: 1.0, doc: 'I5 -> NSM chemical gain; 2 cell pairs, mean count 3'}
  I5_M1: {sign: excitatory, init: 1.0, doc: 'I5 -> M1 chemical gain; 1 cell pairs, mean count 3'}
  I5_I4: {sign: excitatory, init: 1.0, doc: 'I5 -> I4 chemical gain; 1 cell pairs, mean count 7'}
  I5_M4: {sign: excitatory, init: 1.0, doc: 'I5 -> M4 chemical gain; 1 cell pairs, mean count 19'}
  I5_M5: {sign: excitatory, init: 1.0, doc: 'I5 -> M5 chemical gain; 1 cell pairs, mean count 2'}
  I6_I2: {sign: unsigned, init: 1.0, doc: 'I6 -> I2 chemical gain; 2 cell pairs, mean count 2.5'}
  I6_I3: {sign: unsigned, init: 1.0, doc: 'I6 -> I3 chemical gain; 1 cell pairs, mean count 12'}
  I6_M3: {sign: unsigned, init: 1.0, doc: 'I6 -> M3 chemical gain; 1 cell pairs, mean count 10'}
  I6_NSM: {sign: unsigned, init: 1.0, doc: 'I6 -> NSM chemical gain; 2 cell pairs, mean count 23.5'}
  I6_I1: {sign: unsigned, init: 1.0, doc: 'I6 -> I1 chemical gain; 1 cell pairs, mean count 1'}
  I6_M4: {sign: unsigned, init: 1.0, doc: 'I6 -> M4 chemical gain; 1 cell pairs, mean count 15'}
  M2_I3: {sign: excitatory, init: 1.0, doc: 'M2 -> I3 chemical gain; 1 cell pairs, mean count 2'}
  M2_I5: {sign: excitatory, init: 1.0, doc: 'M2 -> I5 chemical gain; 2 cell pairs, mean count 2.5'}
  M2_M3: {sign: excitatory, init: 1.0, doc: 'M2 -> M3 chemical gain; 4 cell pairs, mean count 1.75'}
  M2_I4: {sign: excitatory, init: 1.0, doc: 'M2 -> I4 chemical gain; 2 cell pairs, mean count 4.5'}
  M3_NSM: {sign: excitatory, init: 1.0, doc: 'M3 -> NSM chemical gain; 1 cell pairs, mean count 1'}
  M3_M4: {sign: excitatory, init: 1.0, doc: 'M3 -> M4 chemical gain; 1 cell pairs, mean count 2'}
  MI_I1: {sign: excitatory, init: 1.0, doc: 'MI -> I1 chemical gain; 1 cell pairs, mean count 1'}
  MI_I3: {sign: excitatory, init: 1.0, doc: 'MI -> I3 chemical gain; 1 cell pairs, mean count 2'}
  MI_M2: {sign: excitatory, init: 1.0, doc: 'MI -> M2 chemical gain; 2 cell pairs, mean count 2.5'}
  MI_M3: {sign: excitatory, init: 1.0, doc: 'MI -> M3 chemical gain; 2 cell pairs, mean count 2'}
  MI_MC: {sign: excitatory, init: 1.0, doc: 'MI -> MC chemical gain; 1 cell pairs, mean count 3'}
  MI_NSM: {sign: excitatory, init: 1.0, doc: 'MI -> NSM chemical gain; 2 cell pairs, mean count 1.5'}
  MI_M1: {sign: excitatory, init: 1.0, doc: 'MI -> M1 chemical gain; 1 cell pairs, mean count 7'}
  MI_I4: {sign: excitatory, init: 1.0, doc: 'MI -> I4 chemical gain; 1 cell pairs, mean count 1'}
  NSM_I6: {sign: unsigned, init: 1.0, doc: 'NSM -> I6 chemical gain; 2 cell pairs, mean count 2.5'}
  NSM_M3: {sign: unsigned, init: 1.0, doc: 'NSM -> M3 chemical gain; 3 cell pairs, mean count 15.3'}
  NSM_NSM: {sign: unsigned, init: 1.0, doc: 'NSM -> NSM chemical gain; 1 cell pairs, mean count 7'}
  NSM_I4: {sign: unsigned, init: 1.0, doc: 'NSM -> I4 chemical gain; 2 cell pairs, mean count 2'}
  NSM_M4: {sign: unsigned, init: 1.0, doc: 'NSM -> M4 chemical gain; 1 cell pairs, mean count 13'}
  I1_M1: {sign: excitatory, init: 1.0, doc: 'I1 -> M1 chemical gain; 1 cell pairs, mean count 1'}
  I2_MC: {sign: excitatory, init: 1.0, doc: 'I2 -> MC chemical gain; 1 cell pairs, mean count 1'}
  I2_M2: {sign: excitatory, init: 1.0, doc: 'I2 -> M2 chemical gain; 1 cell pairs, mean count 2'}
  M1_I2: {sign: excitatory, init: 1.0, doc: 'M1 -> I2 chemical gain; 2 cell pairs, mean count 2.5'}
  M1_I3: {sign: excitatory, init: 1.0, doc: 'M1 -> I3 chemical gain; 1 cell pairs, mean count 8'}
  M1_I5: {sign: excitatory, init: 1.0, doc: 'M1 -> I5 chemical gain; 1 cell pairs, mean count 2'}
  M1_MI: {sign: excitatory, init: 1.0, doc: 'M1 -> MI chemical gain; 1 cell pairs, mean count 6'}
  M1_NSM: {sign: excitatory, init: 1.0, doc: 'M1 -> NSM chemical gain; 1 cell pairs, mean count 2'}
  M1_I1: {sign: excitatory, init: 1.0, doc: 'M1 -> I1 chemical gain; 1 cell pairs, mean count 1'}
  M1_I4: {sign: excitatory, init: 1.0, doc: 'M1 -> I4 chemical gain; 1 cell pairs, mean count 1'}
  M1_M4: {sign: excitatory, init: 1.0, doc: 'M1 -> M4 chemical gain; 1 cell pairs, mean count 1'}
  M1_M5: {sign: excitatory, init: 1.0, doc: 'M1 -> M5 chemical gain; 1 cell pairs, mean count 1'}
  M1_RIP: {sign: excitatory, init: 1.0, doc: 'M1 -> RIP chemical gain; 1 cell pairs, mean count 1'}
  M2_NSM: {sign: excitatory, init: 1.0, doc: 'M2 -> NSM chemical gain; 1 cell pairs, mean count 1'}
  NSM_I2: {sign: unsigned, init: 1.0, doc: 'NSM -> I2 chemical gain; 2 cell pairs, mean count 1'}
  I4_I5: {sign: excitatory, init: 1.0, doc: 'I4 -> I5 chemical gain; 1 cell pairs, mean count 2'}
  I4_M2: {sign: excitatory, init: 1.0, doc: 'I4 -> M2 chemical gain; 1 cell pairs, mean count 5'}
  I4_M3: {sign: excitatory, init: 1.0, doc: 'I4 -> M3 chemical gain; 2 cell pairs, mean count 14'}
  I4_MI: {sign: excitatory, init: 1.0, doc: 'I4 -> MI chemical gain; 1 cell pairs, mean count 1'}
  I4_NSM: {sign: excitatory, init: 1.0, doc: 'I4 -> NSM chemical gain; 2 cell pairs, mean count 11.5'}
  I4_I2: {sign: excitatory, init: 1.0, doc: 'I4 -> I2 chemical gain; 1 cell pairs, mean count 7'}
  M4_I5: {sign: excitatory, init: 1.0, doc: 'M4 -> I5 chemical gain; 1 cell pairs, mean count 1'}
  M4_M2: {sign: excitatory, init: 1.0, doc: 'M4 -> M2 chemical gain; 1 cell pairs, mean count 1'}
  M4_M3: {sign: excitatory, init: 1.0, doc: 'M4 -> M3 chemical gain; 1 cell pairs, mean count 1'}
  M4_MC: {sign: excitatory, init: 1.0, doc: 'M4 -> MC chemical gain; 1 cell pairs, mean count 1'}
  M4_I4: {sign: excitatory, init: 1.0, doc: 'M4 -> I4 chemical gain; 1 cell pairs, mean count 5'}
  M4_M4: {sign: excitatory, init: 1.0, doc: 'M4 -> M4 chemical gain; 1 cell pairs, mean count 15'}
  M5_I5: {sign: excitatory, init: 1.0, doc: 'M5 -> I5 chemical gain; 1 cell pairs, mean count 1'}
  M5_M1: {sign: excitatory, init: 1.0, doc: 'M5 -> M1 chemical gain; 1 cell pairs, mean count 1'}
  RIP_RIP: {sign: excitatory, init: 1.0, doc: 'RIP -> RIP chemical gain; 1 cell pairs, mean count 3'}
  RIP_ADF: {sign: excitatory, init: 1.0, doc: 'RIP -> ADF chemical gain; 2 cell pairs, mean count 2'}
  RIP_BAG: {sign: excitatory, init: 1.0, doc: 'RIP -> BAG chemical gain; 2 cell pairs, mean count 4.5'}
  RIP_RIH: {sign: excitatory, init: 1.0, doc: 'RIP -> RIH chemical gain; 2 cell pairs, mean count 1.5'}
  RIP_OLQV: {sign: excitatory, init: 1.0, doc: 'RIP -> OLQV chemical gain; 2 cell pairs, mean count 1.5'}
  RIP_OLL: {sign: excitatory, init: 1.0, doc: 'RIP -> OLL chemical gain; 1 cell pairs, mean count 4'}
  RIP_OLQD: {sign: excitatory, init: 1.0, doc: 'RIP -> OLQD chemical gain; 2 cell pairs, mean count 2.5'}
  ASI_AWA: {sign: unsigned, init: 1.0, doc: 'ASI -> AWA chemical gain; 2 cell pairs, mean count 1.5'}
  ASI_ASG: {sign: unsigned, init: 1.0, doc: 'ASI -> ASG chemical gain; 2 cell pairs, mean count 3'}
  ASI_ASE: {sign: unsigned, init: 1.0, doc: 'ASI -> ASE chemical gain; 3 cell pairs, mean count 4'}
  ASI_ADF: {sign: unsigned, init: 1.0, doc: 'ASI -> ADF chemical gain; 1 cell pairs, mean count 1'}
  ASI_AWC: {sign: unsigned, init: 1.0, doc: 'ASI -> AWC chemical gain; 4 cell pairs, mean count 3.5'}
  ASI_ASK: {sign: unsigned, init: 1.0, doc: 'ASI -> ASK chemical gain; 1 cell pairs, mean count 3'}
  ASI_CEPV: {sign: unsigned, init: 1.0, doc: 'ASI -> CEPV chemical gain; 2 cell pairs, mean count 1'}
  ASI_AIY: {sign: unsigned, init: 1.0, doc: 'ASI -> AIY chemical gain; 2 cell pairs, mean count 2.5'}
  ASI_AIA: {sign: unsigned, init: 1.0, doc: 'ASI -> AIA chemical gain; 3 cell pairs, mean count 2.33'}
  ASI_AIZ: {sign: unsigned, init: 1.0, doc: 'ASI -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  ASI_RIB: {sign: unsigned, init: 1.0, doc: 'ASI -> RIB chemical gain; 1 cell pairs, mean count 1'}
  ASI_AIB: {sign: unsigned, init: 1.0, doc: 'ASI -> AIB chemical gain; 2 cell pairs, mean count 3'}
  ASI_SAAV: {sign: unsigned, init: 1.0, doc: 'ASI -> SAAV chemical gain; 1 cell pairs, mean count 2'}
  ASI_RIA: {sign: unsigned, init: 1.0, doc: 'ASI -> RIA chemical gain; 1 cell pairs, mean count 3'}
  ASI_RMF: {sign: unsigned, init: 1.0, doc: 'ASI -> RMF chemical gain; 1 cell pairs, mean count 1'}
  AWA_ASI: {sign: excitatory, init: 1.0, doc: 'AWA -> ASI chemical gain; 1 cell pairs, mean count 2'}
  AWA_ASE: {sign: excitatory, init: 1.0, doc: 'AWA -> ASE chemical gain; 2 cell pairs, mean count 6'}
  AWA_AIY: {sign: excitatory, init: 1.0, doc: 'AWA -> AIY chemical gain; 2 cell pairs, mean count 5.5'}
  AWA_ASG: {sign: excitatory, init: 1.0, doc: 'AWA -> ASG chemical gain; 2 cell pairs, mean count 1'}
  AWA_AIA: {sign: excitatory, init: 1.0, doc: 'AWA -> AIA chemical gain; 1 cell pairs, mean count 3'}
  AWA_AWB: {sign: excitatory, init: 1.0, doc: 'AWA -> AWB chemical gain; 2 cell pairs, mean count 6'}
  AWA_ADF: {sign: excitatory, init: 1.0, doc: 'AWA -> ADF chemical gain; 1 cell pairs, mean count 9'}
  AWA_AFD: {sign: excitatory, init: 1.0, doc: 'AWA -> AFD chemical gain; 2 cell pairs, mean count 15'}
  AWA_RIR: {sign: excitatory, init: 1.0, doc: 'AWA -> RIR chemical gain; 1 cell pairs, mean count 2'}
  AWA_AUA: {sign: excitatory, init: 1.0, doc: 'AWA -> AUA chemical gain; 1 cell pairs, mean count 1'}
  AWA_AIZ: {sign: excitatory, init: 1.0, doc: 'AWA -> AIZ chemical gain; 2 cell pairs, mean count 24'}
  AWA_RIF: {sign: excitatory, init: 1.0, doc: 'AWA -> RIF chemical gain; 1 cell pairs, mean count 5'}
  AWA_RIG: {sign: excitatory, init: 1.0, doc: 'AWA -> RIG chemical gain; 1 cell pairs, mean count 6'}
  ASG_ASK: {sign: excitatory, init: 1.0, doc: 'ASG -> ASK chemical gain; 1 cell pairs, mean count 2'}
  ASG_AIA: {sign: excitatory, init: 1.0, doc: 'ASG -> AIA chemical gain; 2 cell pairs, mean count 48.5'}
  ASG_AIB: {sign: excitatory, init: 1.0, doc: 'ASG -> AIB chemical gain; 2 cell pairs, mean count 18.5'}
  ASG_AIN: {sign: excitatory, init: 1.0, doc: 'ASG -> AIN chemical gain; 1 cell pairs, mean count 2'}
  ASE_AWA: {sign: excitatory, init: 1.0, doc: 'ASE -> AWA chemical gain; 1 cell pairs, mean count 1'}
  ASE_AWC: {sign: excitatory, init: 1.0, doc: 'ASE -> AWC chemical gain; 4 cell pairs, mean count 7.25'}
  ASE_ASK: {sign: excitatory, init: 1.0, doc: 'ASE -> ASK chemical gain; 1 cell pairs, mean count 1'}
  ASE_AIY: {sign: excitatory, init: 1.0, doc: 'ASE -> AIY chemical gain; 4 cell pairs, mean count 25'}
  ASE_AIA: {sign: excitatory, init: 1.0, doc: 'ASE -> AIA chemical gain; 3 cell pairs, mean count 6'}
  ASE_AIZ: {sign: excitatory, init: 1.0, doc: 'ASE -> AIZ chemical gain; 2 cell pairs, mean count 1'}
  ASE_AIB: {sign: excitatory, init: 1.0, doc: 'ASE -> AIB chemical gain; 4 cell pairs, mean count 16.2'}
  ASE_ASE: {sign: excitatory, init: 1.0, doc: 'ASE -> ASE chemical gain; 2 cell pairs, mean count 2.5'}
  ASE_ASH: {sign: excitatory, init: 1.0, doc: 'ASE -> ASH chemical gain; 1 cell pairs, mean count 2'}
  ASE_ADL: {sign: excitatory, init: 1.0, doc: 'ASE -> ADL chemical gain; 2 cell pairs, mean count 2.5'}
  ASE_AFD: {sign: excitatory, init: 1.0, doc: 'ASE -> AFD chemical gain; 3 cell pairs, mean count 2.67'}
  ADF_AWC: {sign: excitatory, init: 1.0, doc: 'ADF -> AWC chemical gain; 2 cell pairs, mean count 1.5'}
  ADF_AIA: {sign: excitatory, init: 1.0, doc: 'ADF -> AIA chemical gain; 1 cell pairs, mean count 2'}
  ADF_AIZ: {sign: excitatory, init: 1.0, doc: 'ADF -> AIZ chemical gain; 2 cell pairs, mean count 38'}
  ADF_RIB: {sign: excitatory, init: 1.0, doc: 'ADF -> RIB chemical gain; 1 cell pairs, mean count 4'}
  ADF_AIB: {sign: excitatory, init: 1.0, doc: 'ADF -> AIB chemical gain; 2 cell pairs, mean count 1.5'}
  ADF_RIA: {sign: excitatory, init: 1.0, doc: 'ADF -> RIA chemical gain; 2 cell pairs, mean count 53.5'}
  ADF_AWB: {sign: excitatory, init: 1.0, doc: 'ADF -> AWB chemical gain; 2 cell pairs, mean count 3'}
  ADF_AFD: {sign: excitatory, init: 1.0, doc: 'ADF -> AFD chemical gain; 2 cell pairs, mean count 1'}
  ADF_ADA: {sign: excitatory, init: 1.0, doc: 'ADF -> ADA chemical gain; 2 cell pairs, mean count 3'}
  ADF_RIR: {sign: excitatory, init: 1.0, doc: 'ADF -> RIR chemical gain; 2 cell pairs, mean count 5.5'}
  ADF_RIG: {sign: excitatory, init: 1.0, doc: 'ADF -> RIG chemical gain; 3 cell pairs, mean count 9.67'}
  ADF_SMBD: {sign: excitatory, init: 1.0, doc: 'ADF -> SMBD chemical gain; 2 cell pairs, mean count 1.5'}
  ADF_SMBV: {sign: excitatory, init: 1.0, doc: 'ADF -> SMBV chemical gain; 2 cell pairs, mean count 14'}
  ADF_ADL: {sign: excitatory, init: 1.0, doc: 'ADF -> ADL chemical gain; 1 cell pairs, mean count 1'}
  ADF_URX: {sign: excitatory, init: 1.0, doc: 'ADF -> URX chemical gain; 2 cell pairs, mean count 5.5'}
  ADF_AUA: {sign: excitatory, init: 1.0, doc: 'ADF -> AUA chemical gain; 2 cell pairs, mean count 10.5'}
  ADF_RIV: {sign: excitatory, init: 1.0, doc: 'ADF -> RIV chemical gain; 1 cell pairs, mean count 1'}
  ADF_SMDV: {sign: excitatory, init: 1.0, doc: 'ADF -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  AWC_ASI: {sign: excitatory, init: 1.0, doc: 'AWC -> ASI chemical gain; 3 cell pairs, mean count 1.67'}
  AWC_ASE: {sign: excitatory, init: 1.0, doc: 'AWC -> ASE chemical gain; 3 cell pairs, mean count 4.67'}
  AWC_AWC: {sign: excitatory, init: 1.0, doc: 'AWC -> AWC chemical gain; 2 cell pairs, mean count 14'}
  AWC_AIY: {sign: excitatory, init: 1.0, doc: 'AWC -> AIY chemical gain; 3 cell pairs, mean count 18.7'}
  AWC_AIA: {sign: excitatory, init: 1.0, doc: 'AWC -> AIA chemical gain; 4 cell pairs, mean count 3.75'}
  AWC_AIZ: {sign: excitatory, init: 1.0, doc: 'AWC -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  AWC_AIB: {sign: excitatory, init: 1.0, doc: 'AWC -> AIB chemical gain; 4 cell pairs, mean count 8.75'}
  AWC_RIA: {sign: excitatory, init: 1.0, doc: 'AWC -> RIA chemical gain; 2 cell pairs, mean count 4.5'}
  AWC_ASG: {sign: excitatory, init: 1.0, doc: 'AWC -> ASG chemical gain; 2 cell pairs, mean count 2'}
  AWC_AFD: {sign: excitatory, init: 1.0, doc: 'AWC -> AFD chemical gain; 1 cell pairs, mean count 2'}
  AWC_SMDV: {sign: excitatory, init: 1.0, doc: 'AWC -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  AWC_AVA: {sign: excitatory, init: 1.0, doc: 'AWC -> AVA chemical gain; 1 cell pairs, mean count 1'}
  AWC_ASH: {sign: excitatory, init: 1.0, doc: 'AWC -> ASH chemical gain; 1 cell pairs, mean count 1'}
  AWC_ADF: {sign: excitatory, init: 1.0, doc: 'AWC -> ADF chemical gain; 1 cell pairs, mean count 1'}
  AWC_RIV: {sign: excitatory, init: 1.0, doc: 'AWC -> RIV chemical gain; 1 cell pairs, mean count 3'}
  AWC_IL2: {sign: excitatory, init: 1.0, doc: 'AWC -> IL2 chemical gain; 1 cell pairs, mean count 2'}
  ASK_ASE: {sign: excitatory, init: 1.0, doc: 'ASK -> ASE chemical gain; 2 cell pairs, mean count 2.5'}
  ASK_AIA: {sign: excitatory, init: 1.0, doc: 'ASK -> AIA chemical gain; 3 cell pairs, mean count 21.7'}
  ASK_AIB: {sign: excitatory, init: 1.0, doc: 'ASK -> AIB chemical gain; 2 cell pairs, mean count 5.5'}
  ASK_ASJ: {sign: excitatory, init: 1.0, doc: 'ASK -> ASJ chemical gain; 1 cell pairs, mean count 1'}
  ASK_AIM: {sign: excitatory, init: 1.0, doc: 'ASK -> AIM chemical gain; 2 cell pairs, mean count 5'}
  CEPV_RIA: {sign: unsigned, init: 1.0, doc: 'CEPV -> RIA chemical gain; 3 cell pairs, mean count 1'}
  CEPV_ASG: {sign: unsigned, init: 1.0, doc: 'CEPV -> ASG chemical gain; 1 cell pairs, mean count 2'}
  CEPV_ADL: {sign: unsigned, init: 1.0, doc: 'CEPV -> ADL chemical gain; 1 cell pairs, mean count 3'}
  CEPV_URYV: {sign: unsigned, init: 1.0, doc: 'CEPV -> URYV chemical gain; 2 cell pairs, mean count 3.5'}
  CEPV_OLQV: {sign: unsigned, init: 1.0, doc: 'CEPV -> OLQV chemical gain; 2 cell pairs, mean count 15'}
  CEPV_OLL: {sign: unsigned, init: 1.0, doc: 'CEPV -> OLL chemical gain; 2 cell pairs, mean count 9'}
  CEPV_RIV: {sign: unsigned, init: 1.0, doc: 'CEPV -> RIV chemical gain; 1 cell pairs, mean count 2'}
  CEPV_SMBV: {sign: unsigned, init: 1.0, doc: 'CEPV -> SMBV chemical gain; 2 cell pairs, mean count 1.5'}
  CEPV_RIC: {sign: unsigned, init: 1.0, doc: 'CEPV -> RIC chemical gain; 4 cell pairs, mean count 15.5'}
  CEPV_RIP: {sign: unsigned, init: 1.0, doc: 'CEPV -> RIP chemical gain; 2 cell pairs, mean count 3.5'}
  CEPV_AVE: {sign: unsigned, init: 1.0, doc: 'CEPV -> AVE chemical gain; 2 cell pairs, mean count 9'}
  CEPV_URAV: {sign: unsigned, init: 1.0, doc: 'CEPV -> URAV chemical gain; 2 cell pairs, mean count 4.5'}
  CEPV_CEPD: {sign: unsigned, init: 1.0, doc: 'CEPV -> CEPD chemical gain; 1 cell pairs, mean count 1'}
  CEPV_SIAV: {sign: unsigned, init: 1.0, doc: 'CEPV -> SIAV chemical gain; 2 cell pairs, mean count 6.5'}
  CEPV_RMDD: {sign: unsigned, init: 1.0, doc: 'CEPV -> RMDD chemical gain; 2 cell pairs, mean count 5.5'}
  CEPV_SMDD: {sign: unsigned, init: 1.0, doc: 'CEPV -> SMDD chemical gain; 1 cell pairs, mean count 2'}
  CEPV_RMH: {sign: unsigned, init: 1.0, doc: 'CEPV -> RMH chemical gain; 3 cell pairs, mean count 10'}
  CEPV_IL2V: {sign: unsigned, init: 1.0, doc: 'CEPV -> IL2V chemical gain; 1 cell pairs, mean count 3'}
  CEPV_IL1V: {sign: unsigned, init: 1.0, doc: 'CEPV -> IL1V chemical gain; 2 cell pairs, mean count 8.5'}
  CEPV_MV: {sign: unsigned, init: 1.0, doc: 'CEPV -> MV chemical gain; 5 cell pairs, mean count 1.6'}
  AIY_ASE: {sign: excitatory, init: 1.0, doc: 'AIY -> ASE chemical gain; 3 cell pairs, mean count 2.33'}
  AIY_AWC: {sign: excitatory, init: 1.0, doc: 'AIY -> AWC chemical gain; 2 cell pairs, mean count 4'}
  AIY_AIZ: {sign: excitatory, init: 1.0, doc: 'AIY -> AIZ chemical gain; 2 cell pairs, mean count 68.5'}
  AIY_RIB: {sign: excitatory, init: 1.0, doc: 'AIY -> RIB chemical gain; 2 cell pairs, mean count 51'}
  AIY_AIB: {sign: excitatory, init: 1.0, doc: 'AIY -> AIB chemical gain; 1 cell pairs, mean count 3'}
  AIY_RIA: {sign: excitatory, init: 1.0, doc: 'AIY -> RIA chemical gain; 2 cell pairs, mean count 50.5'}
  AIY_HSN: {sign: excitatory, init: 1.0, doc: 'AIY -> HSN chemical gain; 1 cell pairs, mean count 1'}
  AIY_AWA: {sign: excitatory, init: 1.0, doc: 'AIY -> AWA chemical gain; 2 cell pairs, mean count 7.5'}
  AIY_AFD: {sign: excitatory, init: 1.0, doc: 'AIY -> AFD chemical gain; 2 cell pairs, mean count 1.5'}
  AIY_RIR: {sign: excitatory, init: 1.0, doc: 'AIY -> RIR chemical gain; 1 cell pairs, mean count 1'}
  AIY_RIH: {sign: excitatory, init: 1.0, doc: 'AIY -> RIH chemical gain; 1 cell pairs, mean count 1'}
  AIY_AIY: {sign: excitatory, init: 1.0, doc: 'AIY -> AIY chemical gain; 1 cell pairs, mean count 7'}
  AIY_ASG: {sign: excitatory, init: 1.0, doc: 'AIY -> ASG chemical gain; 1 cell pairs, mean count 2'}
  AIY_AWB: {sign: excitatory, init: 1.0, doc: 'AIY -> AWB chemical gain; 1 cell pairs, mean count 1'}
  AIY_ADF: {sign: excitatory, init: 1.0, doc: 'AIY -> ADF chemical gain; 1 cell pairs, mean count 1'}
  AIY_BAG: {sign: excitatory, init: 1.0, doc: 'AIY -> BAG chemical gain; 1 cell pairs, mean count 1'}
  AIY_AIN: {sign: excitatory, init: 1.0, doc: 'AIY -> AIN chemical gain; 1 cell pairs, mean count 1'}
  AIY_RIV: {sign: excitatory, init: 1.0, doc: 'AIY -> RIV chemical gain; 1 cell pairs, mean count 1'}
  AIA_ASG: {sign: excitatory, init: 1.0, doc: 'AIA -> ASG chemical gain; 2 cell pairs, mean count 3'}
  AIA_ASE: {sign: excitatory, init: 1.0, doc: 'AIA -> ASE chemical gain; 3 cell pairs, mean count 6.67'}
  AIA_ADF: {sign: excitatory, init: 1.0, doc: 'AIA -> ADF chemical gain; 1 cell pairs, mean count 2'}
  AIA_AWC: {sign: excitatory, init: 1.0, doc: 'AIA -> AWC chemical gain; 4 cell pairs, mean count 4.75'}
  AIA_ASK: {sign: excitatory, init: 1.0, doc: 'AIA -> ASK chemical gain; 2 cell pairs, mean count 5'}
  AIA_AIZ: {sign: excitatory, init: 1.0, doc: 'AIA -> AIZ chemical gain; 2 cell pairs, mean count 3'}
  AIA_AIB: {sign: excitatory, init: 1.0, doc: 'AIA -> AIB chemical gain; 2 cell pairs, mean count 34'}
  AIA_ASJ: {sign: excitatory, init: 1.0, doc: 'AIA -> ASJ chemical gain; 1 cell pairs, mean count 4'}
  AIA_PVQ: {sign: excitatory, init: 1.0, doc: 'AIA -> PVQ chemical gain; 1 cell pairs, mean count 1'}
  AIA_ASH: {sign: excitatory, init: 1.0, doc: 'AIA -> ASH chemical gain; 1 cell pairs, mean count 1'}
  AIA_ADA: {sign: excitatory, init: 1.0, doc: 'AIA -> ADA chemical gain; 2 cell pairs, mean count 2.5'}
  AIA_RIR: {sign: excitatory, init: 1.0, doc: 'AIA -> RIR chemical gain; 1 cell pairs, mean count 2'}
  AIA_ADL: {sign: excitatory, init: 1.0, doc: 'AIA -> ADL chemical gain; 2 cell pairs, mean count 5.5'}
  AIA_AIM: {sign: excitatory, init: 1.0, doc: 'AIA -> AIM chemical gain; 1 cell pairs, mean count 6'}
  AIA_RMG: {sign: excitatory, init: 1.0, doc: 'AIA -> RMG chemical gain; 1 cell pairs, mean count 2'}
  AIA_RIF: {sign: excitatory, init: 1.0, doc: 'AIA -> RIF chemical gain; 2 cell pairs, mean count 10'}
  AIZ_ADF: {sign: excitatory, init: 1.0, doc: 'AIZ -> ADF chemical gain; 2 cell pairs, mean count 1'}
  AIZ_AWC: {sign: excitatory, init: 1.0, doc: 'AIZ -> AWC chemical gain; 2 cell pairs, mean count 2'}
  AIZ_AIA: {sign: excitatory, init: 1.0, doc: 'AIZ -> AIA chemical gain; 2 cell pairs, mean count 8.5'}
  AIZ_AIB: {sign: excitatory, init: 1.0, doc: 'AIZ -> AIB chemical gain; 4 cell pairs, mean count 29'}
  AIZ_RIA: {sign: excitatory, init: 1.0, doc: 'AIZ -> RIA chemical gain; 2 cell pairs, mean count 27'}
  AIZ_ASE: {sign: excitatory, init: 1.0, doc: 'AIZ -> ASE chemical gain; 2 cell pairs, mean count 3'}
  AIZ_AFD: {sign: excitatory, init: 1.0, doc: 'AIZ -> AFD chemical gain; 1 cell pairs, mean count 1'}
  AIZ_RIG: {sign: excitatory, init: 1.0, doc: 'AIZ -> RIG chemical gain; 1 cell pairs, mean count 4'}
  AIZ_SMBD: {sign: excitatory, init: 1.0, doc: 'AIZ -> SMBD chemical gain; 2 cell pairs, mean count 20.5'}
  AIZ_SMBV: {sign: excitatory, init: 1.0, doc: 'AIZ -> SMBV chemical gain; 2 cell pairs, mean count 15.5'}
  AIZ_SMDV: {sign: excitatory, init: 1.0, doc: 'AIZ -> SMDV chemical gain; 1 cell pairs, mean count 3'}
  AIZ_RIM: {sign: excitatory, init: 1.0, doc: 'AIZ -> RIM chemical gain; 2 cell pairs, mean count 34.5'}
  AIZ_AVE: {sign: excitatory, init: 1.0, doc: 'AIZ -> AVE chemical gain; 4 cell pairs, mean count 14.5'}
  AIZ_RIC: {sign: excitatory, init: 1.0, doc: 'AIZ -> RIC chemical gain; 1 cell pairs, mean count 11'}
  AIZ_DVA: {sign: excitatory, init: 1.0, doc: 'AIZ -> DVA chemical gain; 2 cell pairs, mean count 2'}
  AIZ_URYD: {sign: excitatory, init: 1.0, doc: 'AIZ -> URYD chemical gain; 1 cell pairs, mean count 3'}
  AIZ_VB: {sign: excitatory, init: 1.0, doc: 'AIZ -> VB chemical gain; 1 cell pairs, mean count 1'}
  AIZ_MV: {sign: excitatory, init: 1.0, doc: 'AIZ -> MV chemical gain; 1 cell pairs, mean count 1'}
  AIZ_AVK: {sign: excitatory, init: 1.0, doc: 'AIZ -> AVK chemical gain; 1 cell pairs, mean count 4'}
  RIB_RIA: {sign: inhibitory, init: -1.0, doc: 'RIB -> RIA chemical gain; 2 cell pairs, mean count 7'}
  RIB_AIB: {sign: inhibitory, init: -1.0, doc: 'RIB -> AIB chemical gain; 2 cell pairs, mean count 5.5'}
  RIB_RIG: {sign: inhibitory, init: -1.0, doc: 'RIB -> RIG chemical gain; 2 cell pairs, mean count 3'}
  RIB_AVB: {sign: inhibitory, init: -1.0, doc: 'RIB -> AVB chemical gain; 2 cell pairs, mean count 1.5'}
  RIB_AUA: {sign: inhibitory, init: -1.0, doc: 'RIB -> AUA chemical gain; 2 cell pairs, mean count 5.5'}
  RIB_AVA: {sign: inhibitory, init: -1.0, doc: 'RIB -> AVA chemical gain; 2 cell pairs, mean count 5.5'}
  RIB_AVD: {sign: inhibitory, init: -1.0, doc: 'RIB -> AVD chemical gain; 1 cell pairs, mean count 4'}
  RIB_RIM: {sign: inhibitory, init: -1.0, doc: 'RIB -> RIM chemical gain; 1 cell pairs, mean count 1'}
  RIB_AVE: {sign: inhibitory, init: -1.0, doc: 'RIB -> AVE chemical gain; 4 cell pairs, mean count 8.25'}
  RIB_BAG: {sign: inhibitory, init: -1.0, doc: 'RIB -> BAG chemical gain; 2 cell pairs, mean count 5.5'}
  RIB_RMD: {sign: inhibitory, init: -1.0, doc: 'RIB -> RMD chemical gain; 1 cell pairs, mean count 1'}
  RIB_RIS: {sign: inhibitory, init: -1.0, doc: 'RIB -> RIS chemical gain; 2 cell pairs, mean count 3'}
  RIB_CEPV: {sign: inhibitory, init: -1.0, doc: 'RIB -> CEPV chemical gain; 1 cell pairs, mean count 5'}
  RIB_URYD: {sign: inhibitory, init: -1.0, doc: 'RIB -> URYD chemical gain; 1 cell pairs, mean count 3'}
  RIB_SMDV: {sign: inhibitory, init: -1.0, doc: 'RIB -> SMDV chemical gain; 3 cell pairs, mean count 3.33'}
  RIB_DVC: {sign: inhibitory, init: -1.0, doc: 'RIB -> DVC chemical gain; 1 cell pairs, mean count 1'}
  AIB_AIB: {sign: excitatory, init: 1.0, doc: 'AIB -> AIB chemical gain; 1 cell pairs, mean count 2'}
  AIB_SAAV: {sign: excitatory, init: 1.0, doc: 'AIB -> SAAV chemical gain; 3 cell pairs, mean count 1.67'}
  AIB_ASH: {sign: excitatory, init: 1.0, doc: 'AIB -> ASH chemical gain; 2 cell pairs, mean count 2'}
  AIB_AIZ: {sign: excitatory, init: 1.0, doc: 'AIB -> AIZ chemical gain; 1 cell pairs, mean count 7'}
  AIB_RIG: {sign: excitatory, init: 1.0, doc: 'AIB -> RIG chemical gain; 2 cell pairs, mean count 3'}
  AIB_AVB: {sign: excitatory, init: 1.0, doc: 'AIB -> AVB chemical gain; 2 cell pairs, mean count 17'}
  AIB_AVA: {sign: excitatory, init: 1.0, doc: 'AIB -> AVA chemical gain; 2 cell pairs, mean count 3.5'}
  AIB_RIM: {sign: excitatory, init: 1.0, doc: 'AIB -> RIM chemical gain; 4 cell pairs, mean count 27.2'}
  AIB_RIB: {sign: excitatory, init: 1.0, doc: 'AIB -> RIB chemical gain; 2 cell pairs, mean count 13.5'}
  AIB_AVE: {sign: excitatory, init: 1.0, doc: 'AIB -> AVE chemical gain; 2 cell pairs, mean count 2.5'}
  AIB_SIAV: {sign: excitatory, init: 1.0, doc: 'AIB -> SIAV chemical gain; 1 cell pairs, mean count 2'}
  AIB_SIAD: {sign: excitatory, init: 1.0, doc: 'AIB -> SIAD chemical gain; 2 cell pairs, mean count 1.5'}
  AIB_SMDD: {sign: excitatory, init: 1.0, doc: 'AIB -> SMDD chemical gain; 2 cell pairs, mean count 16.5'}
  AIB_SAAD: {sign: excitatory, init: 1.0, doc: 'AIB -> SAAD chemical gain; 4 cell pairs, mean count 5'}
  AIB_FLP: {sign: excitatory, init: 1.0, doc: 'AIB -> FLP chemical gain; 1 cell pairs, mean count 1'}
  AIB_RIF: {sign: excitatory, init: 1.0, doc: 'AIB -> RIF chemical gain; 1 cell pairs, mean count 1'}
  AIB_SMDV: {sign: excitatory, init: 1.0, doc: 'AIB -> SMDV chemical gain; 2 cell pairs, mean count 5.5'}
  AIB_SIBV: {sign: excitatory, init: 1.0, doc: 'AIB -> SIBV chemical gain; 1 cell pairs, mean count 2'}
  AIB_RMF: {sign: excitatory, init: 1.0, doc: 'AIB -> RMF chemical gain; 2 cell pairs, mean count 3.5'}
  SAAV_AIB: {sign: excitatory, init: 1.0, doc: 'SAAV -> AIB chemical gain; 2 cell pairs, mean count 1'}
  SAAV_OLL: {sign: excitatory, init: 1.0, doc: 'SAAV -> OLL chemical gain; 1 cell pairs, mean count 1'}
  SAAV_SMDV: {sign: excitatory, init: 1.0, doc: 'SAAV -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  SAAV_SMBD: {sign: excitatory, init: 1.0, doc: 'SAAV -> SMBD chemical gain; 2 cell pairs, mean count 1.5'}
  SAAV_AVA: {sign: excitatory, init: 1.0, doc: 'SAAV -> AVA chemical gain; 2 cell pairs, mean count 47.5'}
  SAAV_RIM: {sign: excitatory, init: 1.0, doc: 'SAAV -> RIM chemical gain; 4 cell pairs, mean count 14.2'}
  SAAV_SMDD: {sign: excitatory, init: 1.0, doc: 'SAAV -> SMDD chemical gain; 2 cell pairs, mean count 17.5'}
  SAAV_SABD: {sign: excitatory, init: 1.0, doc: 'SAAV -> SABD chemical gain; 1 cell pairs, mean count 1'}
  SAAV_MV: {sign: excitatory, init: 1.0, doc: 'SAAV -> MV chemical gain; 7 cell pairs, mean count 3.57'}
  SAAV_RMF: {sign: excitatory, init: 1.0, doc: 'SAAV -> RMF chemical gain; 1 cell pairs, mean count 11'}
  RIA_AIZ: {sign: excitatory, init: 1.0, doc: 'RIA -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  RIA_RIB: {sign: excitatory, init: 1.0, doc: 'RIA -> RIB chemical gain; 2 cell pairs, mean count 1.5'}
  RIA_CEPD: {sign: excitatory, init: 1.0, doc: 'RIA -> CEPD chemical gain; 1 cell pairs, mean count 1'}
  RIA_RIR: {sign: excitatory, init: 1.0, doc: 'RIA -> RIR chemical gain; 1 cell pairs, mean count 3'}
  RIA_RIA: {sign: excitatory, init: 1.0, doc: 'RIA -> RIA chemical gain; 3 cell pairs, mean count 21.3'}
  RIA_URX: {sign: excitatory, init: 1.0, doc: 'RIA -> URX chemical gain; 1 cell pairs, mean count 2'}
  RIA_RIV: {sign: excitatory, init: 1.0, doc: 'RIA -> RIV chemical gain; 4 cell pairs, mean count 6.5'}
  RIA_SMDV: {sign: excitatory, init: 1.0, doc: 'RIA -> SMDV chemical gain; 4 cell pairs, mean count 28.8'}
  RIA_SMBD: {sign: excitatory, init: 1.0, doc: 'RIA -> SMBD chemical gain; 2 cell pairs, mean count 4.5'}
  RIA_AVA: {sign: excitatory, init: 1.0, doc: 'RIA -> AVA chemical gain; 2 cell pairs, mean count 2'}
  RIA_RIM: {sign: excitatory, init: 1.0, doc: 'RIA -> RIM chemical gain; 2 cell pairs, mean count 2'}
  RIA_BAG: {sign: excitatory, init: 1.0, doc: 'RIA -> BAG chemical gain; 1 cell pairs, mean count 2'}
  RIA_AQR: {sign: excitatory, init: 1.0, doc: 'RIA -> AQR chemical gain; 1 cell pairs, mean count 4'}
  RIA_RMDD: {sign: excitatory, init: 1.0, doc: 'RIA -> RMDD chemical gain; 4 cell pairs, mean count 46'}
  RIA_RMD: {sign: excitatory, init: 1.0, doc: 'RIA -> RMD chemical gain; 4 cell pairs, mean count 21.8'}
  RIA_SIAD: {sign: excitatory, init: 1.0, doc: 'RIA -> SIAD chemical gain; 2 cell pairs, mean count 3.5'}
  RIA_SIAV: {sign: excitatory, init: 1.0, doc: 'RIA -> SIAV chemical gain; 2 cell pairs, mean count 4.5'}
  RIA_SMDD: {sign: excitatory, init: 1.0, doc: 'RIA -> SMDD chemical gain; 4 cell pairs, mean count 28.2'}
  RIA_SAAD: {sign: excitatory, init: 1.0, doc: 'RIA -> SAAD chemical gain; 2 cell pairs, mean count 1'}
  RIA_RMDV: {sign: excitatory, init: 1.0, doc: 'RIA -> RMDV chemical gain; 4 cell pairs, mean count 50'}
  RMF_SMDV: {sign: excitatory, init: 1.0, doc: 'RMF -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  RMF_BAG: {sign: excitatory, init: 1.0, doc: 'RMF -> BAG chemical gain; 1 cell pairs, mean count 1'}
  RMF_RIB: {sign: excitatory, init: 1.0, doc: 'RMF -> RIB chemical gain; 1 cell pairs, mean count 1'}
  RMF_RMD: {sign: excitatory, init: 1.0, doc: 'RMF -> RMD chemical gain; 3 cell pairs, mean count 6.67'}
  RMF_RMH: {sign: excitatory, init: 1.0, doc: 'RMF -> RMH chemical gain; 1 cell pairs, mean count 2'}
  RMF_SAAV: {sign: excitatory, init: 1.0, doc: 'RMF -> SAAV chemical gain; 1 cell pairs, mean count 1'}
  RMF_RIS: {sign: excitatory, init: 1.0, doc: 'RMF -> RIS chemical gain; 1 cell pairs, mean count 1'}
  RMF_AVK: {sign: excitatory, init: 1.0, doc: 'RMF -> AVK chemical gain; 4 cell pairs, mean count 9.75'}
  RMF_RIM: {sign: excitatory, init: 1.0, doc: 'RMF -> RIM chemical gain; 1 cell pairs, mean count 2'}
  RMF_PVT: {sign: excitatory, init: 1.0, doc: 'RMF -> PVT chemical gain; 1 cell pairs, mean count 3'}
  RMF_DVC: {sign: excitatory, init: 1.0, doc: 'RMF -> DVC chemical gain; 2 cell pairs, mean count 1.5'}
  ASI_ASH: {sign: unsigned, init: 1.0, doc: 'ASI -> ASH chemical gain; 1 cell pairs, mean count 2'}
  ASI_ADL: {sign: unsigned, init: 1.0, doc: 'ASI -> ADL chemical gain; 1 cell pairs, mean count 1'}
  ASG_ASE: {sign: excitatory, init: 1.0, doc: 'ASG -> ASE chemical gain; 1 cell pairs, mean count 3'}
  ASG_AIY: {sign: excitatory, init: 1.0, doc: 'ASG -> AIY chemical gain; 1 cell pairs, mean count 1'}
  ASE_ASJ: {sign: excitatory, init: 1.0, doc: 'ASE -> ASJ chemical gain; 1 cell pairs, mean count 1'}
  ASE_AWB: {sign: excitatory, init: 1.0, doc: 'ASE -> AWB chemical gain; 1 cell pairs, mean count 1'}
  ASE_ADF: {sign: excitatory, init: 1.0, doc: 'ASE -> ADF chemical gain; 1 cell pairs, mean count 1'}
  ASE_RIR: {sign: excitatory, init: 1.0, doc: 'ASE -> RIR chemical gain; 1 cell pairs, mean count 1'}
  ASE_RIA: {sign: excitatory, init: 1.0, doc: 'ASE -> RIA chemical gain; 1 cell pairs, mean count 2'}
  ASE_IL2: {sign: excitatory, init: 1.0, doc: 'ASE -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  ASE_OLL: {sign: excitatory, init: 1.0, doc: 'ASE -> OLL chemical gain; 1 cell pairs, mean count 1'}
  ASH_AWA: {sign: excitatory, init: 1.0, doc: 'ASH -> AWA chemical gain; 1 cell pairs, mean count 1'}
  ASH_ASH: {sign: excitatory, init: 1.0, doc: 'ASH -> ASH chemical gain; 1 cell pairs, mean count 2'}
  ASH_ADL: {sign: excitatory, init: 1.0, doc: 'ASH -> ADL chemical gain; 2 cell pairs, mean count 9.5'}
  ASH_AIA: {sign: excitatory, init: 1.0, doc: 'ASH -> AIA chemical gain; 2 cell pairs, mean count 26'}
  ASH_AIB: {sign: excitatory, init: 1.0, doc: 'ASH -> AIB chemical gain; 2 cell pairs, mean count 10'}
  ASH_HSN: {sign: excitatory, init: 1.0, doc: 'ASH -> HSN chemical gain; 3 cell pairs, mean count 3.67'}
  ASH_AWB: {sign: excitatory, init: 1.0, doc: 'ASH -> AWB chemical gain; 1 cell pairs, mean count 1'}
  ASH_ADF: {sign: excitatory, init: 1.0, doc: 'ASH -> ADF chemical gain; 2 cell pairs, mean count 4.5'}
  ASH_RIA: {sign: excitatory, init: 1.0, doc: 'ASH -> RIA chemical gain; 2 cell pairs, mean count 6'}
  ASH_AVB: {sign: excitatory, init: 1.0, doc: 'ASH -> AVB chemical gain; 2 cell pairs, mean count 10'}
  ASH_ADA: {sign: excitatory, init: 1.0, doc: 'ASH -> ADA chemical gain; 2 cell pairs, mean count 3.5'}
  ASH_AVH: {sign: excitatory, init: 1.0, doc: 'ASH -> AVH chemical gain; 2 cell pairs, mean count 1.5'}
  ASH_PVP: {sign: excitatory, init: 1.0, doc: 'ASH -> PVP chemical gain; 1 cell pairs, mean count 1'}
  ASH_SMBV: {sign: excitatory, init: 1.0, doc: 'ASH -> SMBV chemical gain; 1 cell pairs, mean count 7'}
  ASH_AVD: {sign: excitatory, init: 1.0, doc: 'ASH -> AVD chemical gain; 4 cell pairs, mean count 14'}
  ASH_AVA: {sign: excitatory, init: 1.0, doc: 'ASH -> AVA chemical gain; 3 cell pairs, mean count 8.67'}
  ASH_RMG: {sign: excitatory, init: 1.0, doc: 'ASH -> RMG chemical gain; 1 cell pairs, mean count 6'}
  ASH_AVE: {sign: excitatory, init: 1.0, doc: 'ASH -> AVE chemical gain; 1 cell pairs, mean count 7'}
  ASH_PVC: {sign: excitatory, init: 1.0, doc: 'ASH -> PVC chemical gain; 1 cell pairs, mean count 3'}
  ADL_ASE: {sign: excitatory, init: 1.0, doc: 'ADL -> ASE chemical gain; 3 cell pairs, mean count 5'}
  ADL_AWC: {sign: excitatory, init: 1.0, doc: 'ADL -> AWC chemical gain; 2 cell pairs, mean count 4.5'}
  ADL_CEPV: {sign: excitatory, init: 1.0, doc: 'ADL -> CEPV chemical gain; 1 cell pairs, mean count 1'}
  ADL_ASH: {sign: excitatory, init: 1.0, doc: 'ADL -> ASH chemical gain; 2 cell pairs, mean count 5'}
  ADL_ADL: {sign: excitatory, init: 1.0, doc: 'ADL -> ADL chemical gain; 1 cell pairs, mean count 3'}
  ADL_AIA: {sign: excitatory, init: 1.0, doc: 'ADL -> AIA chemical gain; 2 cell pairs, mean count 20.5'}
  ADL_AIB: {sign: excitatory, init: 1.0, doc: 'ADL -> AIB chemical gain; 2 cell pairs, mean count 26.5'}
  ADL_RIF: {sign: excitatory, init: 1.0, doc: 'ADL -> RIF chemical gain; 1 cell pairs, mean count 2'}
  ADL_AVB: {sign: excitatory, init: 1.0, doc: 'ADL -> AVB chemical gain; 3 cell pairs, mean count 7.33'}
  ADL_OLQV: {sign: excitatory, init: 1.0, doc: 'ADL -> OLQV chemical gain; 2 cell pairs, mean count 1.5'}
  ADL_OLL: {sign: excitatory, init: 1.0, doc: 'ADL -> OLL chemical gain; 1 cell pairs, mean count 1'}
  ADL_URX: {sign: excitatory, init: 1.0, doc: 'ADL -> URX chemical gain; 1 cell pairs, mean count 8'}
  ADL_ADA: {sign: excitatory, init: 1.0, doc: 'ADL -> ADA chemical gain; 2 cell pairs, mean count 1'}
  ADL_SMBV: {sign: excitatory, init: 1.0, doc: 'ADL -> SMBV chemical gain; 2 cell pairs, mean count 5'}
  ADL_AVD: {sign: excitatory, init: 1.0, doc: 'ADL -> AVD chemical gain; 4 cell pairs, mean count 12'}
  ADL_AVA: {sign: excitatory, init: 1.0, doc: 'ADL -> AVA chemical gain; 3 cell pairs, mean count 7.33'}
  ADL_PVC: {sign: excitatory, init: 1.0, doc: 'ADL -> PVC chemical gain; 1 cell pairs, mean count 3'}
  ADL_AVJ: {sign: excitatory, init: 1.0, doc: 'ADL -> AVJ chemical gain; 4 cell pairs, mean count 4.25'}
  ADL_URB: {sign: excitatory, init: 1.0, doc: 'ADL -> URB chemical gain; 1 cell pairs, mean count 6'}
  ADL_RIC: {sign: excitatory, init: 1.0, doc: 'ADL -> RIC chemical gain; 2 cell pairs, mean count 3'}
  ADL_RIP: {sign: excitatory, init: 1.0, doc: 'ADL -> RIP chemical gain; 2 cell pairs, mean count 2.5'}
  ADL_SIBV: {sign: excitatory, init: 1.0, doc: 'ADL -> SIBV chemical gain; 1 cell pairs, mean count 2'}
  AIA_AWA: {sign: excitatory, init: 1.0, doc: 'AIA -> AWA chemical gain; 1 cell pairs, mean count 4'}
  AIA_ASI: {sign: excitatory, init: 1.0, doc: 'AIA -> ASI chemical gain; 1 cell pairs, mean count 2'}
  AIA_AIA: {sign: excitatory, init: 1.0, doc: 'AIA -> AIA chemical gain; 1 cell pairs, mean count 1'}
  AIB_AWC: {sign: excitatory, init: 1.0, doc: 'AIB -> AWC chemical gain; 1 cell pairs, mean count 1'}
  AIB_AIY: {sign: excitatory, init: 1.0, doc: 'AIB -> AIY chemical gain; 1 cell pairs, mean count 1'}
  AIB_RIA: {sign: excitatory, init: 1.0, doc: 'AIB -> RIA chemical gain; 1 cell pairs, mean count 2'}
  AIB_ADL: {sign: excitatory, init: 1.0, doc: 'AIB -> ADL chemical gain; 1 cell pairs, mean count 1'}
  AIB_AIA: {sign: excitatory, init: 1.0, doc: 'AIB -> AIA chemical gain; 1 cell pairs, mean count 1'}
  AIB_AUA: {sign: excitatory, init: 1.0, doc: 'AIB -> AUA chemical gain; 1 cell pairs, mean count 1'}
  AIB_RIC: {sign: excitatory, init: 1.0, doc: 'AIB -> RIC chemical gain; 1 cell pairs, mean count 1'}
  AIB_AQR: {sign: excitatory, init: 1.0, doc: 'AIB -> AQR chemical gain; 1 cell pairs, mean count 1'}
  AIB_DVA: {sign: excitatory, init: 1.0, doc: 'AIB -> DVA chemical gain; 1 cell pairs, mean count 1'}
  AIB_VB: {sign: excitatory, init: 1.0, doc: 'AIB -> VB chemical gain; 1 cell pairs, mean count 3'}
  AIB_SIBD: {sign: excitatory, init: 1.0, doc: 'AIB -> SIBD chemical gain; 2 cell pairs, mean count 1'}
  ASJ_ASK: {sign: excitatory, init: 1.0, doc: 'ASJ -> ASK chemical gain; 3 cell pairs, mean count 8.33'}
  ASJ_CEPD: {sign: excitatory, init: 1.0, doc: 'ASJ -> CEPD chemical gain; 1 cell pairs, mean count 1'}
  ASJ_ALA: {sign: excitatory, init: 1.0, doc: 'ASJ -> ALA chemical gain; 1 cell pairs, mean count 3'}
  ASJ_PVQ: {sign: excitatory, init: 1.0, doc: 'ASJ -> PVQ chemical gain; 2 cell pairs, mean count 26.5'}
  ASJ_HSN: {sign: excitatory, init: 1.0, doc: 'ASJ -> HSN chemical gain; 3 cell pairs, mean count 1'}
  ASK_AWA: {sign: excitatory, init: 1.0, doc: 'ASK -> AWA chemical gain; 1 cell pairs, mean count 2'}
  ASK_CEPV: {sign: excitatory, init: 1.0, doc: 'ASK -> CEPV chemical gain; 1 cell pairs, mean count 2'}
  ASK_ASG: {sign: excitatory, init: 1.0, doc: 'ASK -> ASG chemical gain; 1 cell pairs, mean count 1'}
  ASK_ADL: {sign: excitatory, init: 1.0, doc: 'ASK -> ADL chemical gain; 1 cell pairs, mean count 3'}
  ASK_ALA: {sign: excitatory, init: 1.0, doc: 'ASK -> ALA chemical gain; 1 cell pairs, mean count 1'}
  ASK_HSN: {sign: excitatory, init: 1.0, doc: 'ASK -> HSN chemical gain; 1 cell pairs, mean count 1'}
  ASK_RIF: {sign: excitatory, init: 1.0, doc: 'ASK -> RIF chemical gain; 1 cell pairs, mean count 1'}
  CEPD_RIP: {sign: unsigned, init: 1.0, doc: 'CEPD -> RIP chemical gain; 1 cell pairs, mean count 8'}
  CEPD_RIB: {sign: unsigned, init: 1.0, doc: 'CEPD -> RIB chemical gain; 2 cell pairs, mean count 3'}
  CEPD_AFD: {sign: unsigned, init: 1.0, doc: 'CEPD -> AFD chemical gain; 1 cell pairs, mean count 2'}
  CEPD_RIH: {sign: unsigned, init: 1.0, doc: 'CEPD -> RIH chemical gain; 2 cell pairs, mean count 2.5'}
  CEPD_SMBD: {sign: unsigned, init: 1.0, doc: 'CEPD -> SMBD chemical gain; 2 cell pairs, mean count 3'}
  CEPD_AVE: {sign: unsigned, init: 1.0, doc: 'CEPD -> AVE chemical gain; 2 cell pairs, mean count 11'}
  CEPD_RIC: {sign: unsigned, init: 1.0, doc: 'CEPD -> RIC chemical gain; 4 cell pairs, mean count 12.8'}
  CEPD_AIN: {sign: unsigned, init: 1.0, doc: 'CEPD -> AIN chemical gain; 1 cell pairs, mean count 2'}
  CEPD_IL1D: {sign: unsigned, init: 1.0, doc: 'CEPD -> IL1D chemical gain; 2 cell pairs, mean count 16.5'}
  CEPD_RMG: {sign: unsigned, init: 1.0, doc: 'CEPD -> RMG chemical gain; 2 cell pairs, mean count 3.5'}
  CEPD_CEPD: {sign: unsigned, init: 1.0, doc: 'CEPD -> CEPD chemical gain; 2 cell pairs, mean count 3.5'}
  CEPD_RMDD: {sign: unsigned, init: 1.0, doc: 'CEPD -> RMDD chemical gain; 1 cell pairs, mean count 2'}
  CEPD_RMH: {sign: unsigned, init: 1.0, doc: 'CEPD -> RMH chemical gain; 4 cell pairs, mean count 4.25'}
  CEPD_SIAD: {sign: unsigned, init: 1.0, doc: 'CEPD -> SIAD chemical gain; 1 cell pairs, mean count 4'}
  CEPD_RMDV: {sign: unsigned, init: 1.0, doc: 'CEPD -> RMDV chemical gain; 2 cell pairs, mean count 8'}
  CEPD_ALM: {sign: unsigned, init: 1.0, doc: 'CEPD -> ALM chemical gain; 1 cell pairs, mean count 2'}
  CEPD_RIS: {sign: unsigned, init: 1.0, doc: 'CEPD -> RIS chemical gain; 1 cell pairs, mean count 3'}
  CEPD_URYD: {sign: unsigned, init: 1.0, doc: 'CEPD -> URYD chemical gain; 2 cell pairs, mean count 5'}
  CEPD_OLL: {sign: unsigned, init: 1.0, doc: 'CEPD -> OLL chemical gain; 2 cell pairs, mean count 10.5'}
  CEPD_URB: {sign: unsigned, init: 1.0, doc: 'CEPD -> URB chemical gain; 2 cell pairs, mean count 12.5'}
  CEPD_SIBD: {sign: unsigned, init: 1.0, doc: 'CEPD -> SIBD chemical gain; 1 cell pairs, mean count 2'}
  CEPD_MD: {sign: unsigned, init: 1.0, doc: 'CEPD -> MD chemical gain; 3 cell pairs, mean count 3'}
  CEPD_IL2D: {sign: unsigned, init: 1.0, doc: 'CEPD -> IL2D chemical gain; 1 cell pairs, mean count 1'}
  CEPD_OLQD: {sign: unsigned, init: 1.0, doc: 'CEPD -> OLQD chemical gain; 2 cell pairs, mean count 23.5'}
  CEPD_URAD: {sign: unsigned, init: 1.0, doc: 'CEPD -> URAD chemical gain; 2 cell pairs, mean count 5.5'}
  ALA_ASJ: {sign: inhibitory, init: -1.0, doc: 'ALA -> ASJ chemical gain; 1 cell pairs, mean count 4'}
  ALA_RIA: {sign: inhibitory, init: -1.0, doc: 'ALA -> RIA chemical gain; 1 cell pairs, mean count 2'}
  ALA_AVD: {sign: inhibitory, init: -1.0, doc: 'ALA -> AVD chemical gain; 1 cell pairs, mean count 1'}
  ALA_AVE: {sign: inhibitory, init: -1.0, doc: 'ALA -> AVE chemical gain; 2 cell pairs, mean count 6'}
  ALA_RMD: {sign: inhibitory, init: -1.0, doc: 'ALA -> RMD chemical gain; 1 cell pairs, mean count 3'}
  ALA_PVD: {sign: inhibitory, init: -1.0, doc: 'ALA -> PVD chemical gain; 2 cell pairs, mean count 75'}
  ALA_CAN: {sign: inhibitory, init: -1.0, doc: 'ALA -> CAN chemical gain; 2 cell pairs, mean count 30'}
  PVQ_ASK: {sign: unsigned, init: 1.0, doc: 'PVQ -> ASK chemical gain; 2 cell pairs, mean count 9'}
  PVQ_AIA: {sign: unsigned, init: 1.0, doc: 'PVQ -> AIA chemical gain; 3 cell pairs, mean count 7.67'}
  PVQ_ASJ: {sign: unsigned, init: 1.0, doc: 'PVQ -> ASJ chemical gain; 2 cell pairs, mean count 2'}
  PVQ_HSN: {sign: unsigned, init: 1.0, doc: 'PVQ -> HSN chemical gain; 2 cell pairs, mean count 4.5'}
  PVQ_AWA: {sign: unsigned, init: 1.0, doc: 'PVQ -> AWA chemical gain; 2 cell pairs, mean count 2.5'}
  PVQ_AVH: {sign: unsigned, init: 1.0, doc: 'PVQ -> AVH chemical gain; 1 cell pairs, mean count 1'}
  PVQ_RMG: {sign: unsigned, init: 1.0, doc: 'PVQ -> RMG chemical gain; 2 cell pairs, mean count 1'}
  PVQ_PVP: {sign: unsigned, init: 1.0, doc: 'PVQ -> PVP chemical gain; 1 cell pairs, mean count 1'}
  PVQ_DA: {sign: unsigned, init: 1.0, doc: 'PVQ -> DA chemical gain; 1 cell pairs, mean count 1'}
  PVQ_MV: {sign: unsigned, init: 1.0, doc: 'PVQ -> MV chemical gain; 1 cell pairs, mean count 1'}
  PVQ_DD: {sign: unsigned, init: 1.0, doc: 'PVQ -> DD chemical gain; 3 cell pairs, mean count 1.33'}
  HSN_AWA: {sign: excitatory, init: 1.0, doc: 'HSN -> AWA chemical gain; 1 cell pairs, mean count 3'}
  HSN_ASK: {sign: excitatory, init: 1.0, doc: 'HSN -> ASK chemical gain; 2 cell pairs, mean count 2.5'}
  HSN_AIA: {sign: excitatory, init: 1.0, doc: 'HSN -> AIA chemical gain; 2 cell pairs, mean count 5.5'}
  HSN_AIZ: {sign: excitatory, init: 1.0, doc: 'HSN -> AIZ chemical gain; 4 cell pairs, mean count 3.25'}
  HSN_ASH: {sign: excitatory, init: 1.0, doc: 'HSN -> ASH chemical gain; 3 cell pairs, mean count 2.67'}
  HSN_ADL: {sign: excitatory, init: 1.0, doc: 'HSN -> ADL chemical gain; 2 cell pairs, mean count 1'}
  HSN_PVQ: {sign: excitatory, init: 1.0, doc: 'HSN -> PVQ chemical gain; 2 cell pairs, mean count 1'}
  HSN_HSN: {sign: excitatory, init: 1.0, doc: 'HSN -> HSN chemical gain; 3 cell pairs, mean count 2.33'}
  HSN_ASJ: {sign: excitatory, init: 1.0, doc: 'HSN -> ASJ chemical gain; 1 cell pairs, mean count 2'}
  HSN_AWB: {sign: excitatory, init: 1.0, doc: 'HSN -> AWB chemical gain; 3 cell pairs, mean count 3.33'}
  HSN_RIR: {sign: excitatory, init: 1.0, doc: 'HSN -> RIR chemical gain; 1 cell pairs, mean count 3'}
  HSN_AIM: {sign: excitatory, init: 1.0, doc: 'HSN -> AIM chemical gain; 1 cell pairs, mean count 2'}
  HSN_AVF: {sign: excitatory, init: 1.0, doc: 'HSN -> AVF chemical gain; 4 cell pairs, mean count 5.25'}
  HSN_RIM: {sign: excitatory, init: 1.0, doc: 'HSN -> RIM chemical gain; 3 cell pairs, mean count 2'}
  HSN_RMG: {sign: excitatory, init: 1.0, doc: 'HSN -> RMG chemical gain; 2 cell pairs, mean count 1'}
  HSN_AVJ: {sign: excitatory, init: 1.0, doc: 'HSN -> AVJ chemical gain; 2 cell pairs, mean count 3'}
  HSN_RIF: {sign: excitatory, init: 1.0, doc: 'HSN -> RIF chemical gain; 2 cell pairs, mean count 7.5'}
  HSN_MV: {sign: excitatory, init: 1.0, doc: 'HSN -> MV chemical gain; 8 cell pairs, mean count 1.75'}
  HSN_VC: {sign: excitatory, init: 1.0, doc: 'HSN -> VC chemical gain; 5 cell pairs, mean count 3.8'}
  HSN_AIB: {sign: excitatory, init: 1.0, doc: 'HSN -> AIB chemical gain; 1 cell pairs, mean count 2'}
  HSN_AVH: {sign: excitatory, init: 1.0, doc: 'HSN -> AVH chemical gain; 2 cell pairs, mean count 2'}
  HSN_PVP: {sign: excitatory, init: 1.0, doc: 'HSN -> PVP chemical gain; 1 cell pairs, mean count 1'}
  HSN_AVD: {sign: excitatory, init: 1.0, doc: 'HSN -> AVD chemical gain; 1 cell pairs, mean count 1'}
  HSN_AVE: {sign: excitatory, init: 1.0, doc: 'HSN -> AVE chemical gain; 2 cell pairs, mean count 1'}
  HSN_RMDD: {sign: excitatory, init: 1.0, doc: 'HSN -> RMDD chemical gain; 1 cell pairs, mean count 1'}
  HSN_BDU: {sign: excitatory, init: 1.0, doc: 'HSN -> BDU chemical gain; 1 cell pairs, mean count 2'}
  HSN_PVN: {sign: excitatory, init: 1.0, doc: 'HSN -> PVN chemical gain; 1 cell pairs, mean count 2'}
  HSN_SABD: {sign: excitatory, init: 1.0, doc: 'HSN -> SABD chemical gain; 1 cell pairs, mean count 1'}
  HSN_VA: {sign: excitatory, init: 1.0, doc: 'HSN -> VA chemical gain; 1 cell pairs, mean count 2'}
  HSN_PVT: {sign: excitatory, init: 1.0, doc: 'HSN -> PVT chemical gain; 1 cell pairs, mean count 1'}
  HSN_DA: {sign: excitatory, init: 1.0, doc: 'HSN -> DA chemical gain; 2 cell pairs, mean count 1.5'}
  HSN_SABV: {sign: excitatory, init: 1.0, doc: 'HSN -> SABV chemical gain; 1 cell pairs, mean count 1'}
  HSN_AS: {sign: excitatory, init: 1.0, doc: 'HSN -> AS chemical gain; 1 cell pairs, mean count 2'}
  HSN_DB: {sign: excitatory, init: 1.0, doc: 'HSN -> DB chemical gain; 1 cell pairs, mean count 1'}
  PVQ_ASE: {sign: unsigned, init: 1.0, doc: 'PVQ -> ASE chemical gain; 1 cell pairs, mean count 2'}
  PVQ_RIF: {sign: unsigned, init: 1.0, doc: 'PVQ -> RIF chemical gain; 1 cell pairs, mean count 4'}
  PVQ_AIM: {sign: unsigned, init: 1.0, doc: 'PVQ -> AIM chemical gain; 1 cell pairs, mean count 2'}
  PVQ_AVB: {sign: unsigned, init: 1.0, doc: 'PVQ -> AVB chemical gain; 1 cell pairs, mean count 1'}
  PVQ_AVL: {sign: unsigned, init: 1.0, doc: 'PVQ -> AVL chemical gain; 1 cell pairs, mean count 2'}
  PVQ_PVT: {sign: unsigned, init: 1.0, doc: 'PVQ -> PVT chemical gain; 1 cell pairs, mean count 1'}
  PVQ_DVC: {sign: unsigned, init: 1.0, doc: 'PVQ -> DVC chemical gain; 1 cell pairs, mean count 1'}
  PVQ_AVF: {sign: unsigned, init: 1.0, doc: 'PVQ -> AVF chemical gain; 1 cell pairs, mean count 1'}
  PVQ_VD: {sign: unsigned, init: 1.0, doc: 'PVQ -> VD chemical gain; 1 cell pairs, mean count 1'}
  PVQ_VC: {sign: unsigned, init: 1.0, doc: 'PVQ -> VC chemical gain; 1 cell pairs, mean count 1'}
  AWA_ASH: {sign: excitatory, init: 1.0, doc: 'AWA -> ASH chemical gain; 1 cell pairs, mean count 2'}
  AWA_ADA: {sign: excitatory, init: 1.0, doc: 'AWA -> ADA chemical gain; 1 cell pairs, mean count 2'}
  AWB_ADF: {sign: excitatory, init: 1.0, doc: 'AWB -> ADF chemical gain; 2 cell pairs, mean count 16'}
  AWB_AWC: {sign: excitatory, init: 1.0, doc: 'AWB -> AWC chemical gain; 1 cell pairs, mean count 1'}
  AWB_AIY: {sign: excitatory, init: 1.0, doc: 'AWB -> AIY chemical gain; 2 cell pairs, mean count 1'}
  AWB_AIA: {sign: excitatory, init: 1.0, doc: 'AWB -> AIA chemical gain; 1 cell pairs, mean count 4'}
  AWB_AIZ: {sign: excitatory, init: 1.0, doc: 'AWB -> AIZ chemical gain; 2 cell pairs, mean count 11.5'}
  AWB_RIA: {sign: excitatory, init: 1.0, doc: 'AWB -> RIA chemical gain; 2 cell pairs, mean count 6.5'}
  AWB_ASE: {sign: excitatory, init: 1.0, doc: 'AWB -> ASE chemical gain; 2 cell pairs, mean count 1'}
  AWB_AIB: {sign: excitatory, init: 1.0, doc: 'AWB -> AIB chemical gain; 1 cell pairs, mean count 1'}
  AWB_HSN: {sign: excitatory, init: 1.0, doc: 'AWB -> HSN chemical gain; 3 cell pairs, mean count 1.67'}
  AWB_AWA: {sign: excitatory, init: 1.0, doc: 'AWB -> AWA chemical gain; 1 cell pairs, mean count 2'}
  AWB_ASH: {sign: excitatory, init: 1.0, doc: 'AWB -> ASH chemical gain; 2 cell pairs, mean count 2'}
  AWB_AVH: {sign: excitatory, init: 1.0, doc: 'AWB -> AVH chemical gain; 1 cell pairs, mean count 2'}
  AWB_RIG: {sign: excitatory, init: 1.0, doc: 'AWB -> RIG chemical gain; 1 cell pairs, mean count 2'}
  AWB_AVB: {sign: excitatory, init: 1.0, doc: 'AWB -> AVB chemical gain; 2 cell pairs, mean count 2'}
  AWB_SMBD: {sign: excitatory, init: 1.0, doc: 'AWB -> SMBD chemical gain; 1 cell pairs, mean count 2'}
  AWB_SMBV: {sign: excitatory, init: 1.0, doc: 'AWB -> SMBV chemical gain; 1 cell pairs, mean count 3'}
  AFD_ASE: {sign: excitatory, init: 1.0, doc: 'AFD -> ASE chemical gain; 4 cell pairs, mean count 1.75'}
  AFD_AIY: {sign: excitatory, init: 1.0, doc: 'AFD -> AIY chemical gain; 2 cell pairs, mean count 27'}
  AFD_AIB: {sign: excitatory, init: 1.0, doc: 'AFD -> AIB chemical gain; 1 cell pairs, mean count 1'}
  AFD_AWB: {sign: excitatory, init: 1.0, doc: 'AFD -> AWB chemical gain; 1 cell pairs, mean count 4'}
  AFD_AFD: {sign: excitatory, init: 1.0, doc: 'AFD -> AFD chemical gain; 2 cell pairs, mean count 1'}
  AFD_AIN: {sign: excitatory, init: 1.0, doc: 'AFD -> AIN chemical gain; 1 cell pairs, mean count 3'}
  ASH_RIP: {sign: excitatory, init: 1.0, doc: 'ASH -> RIP chemical gain; 1 cell pairs, mean count 4'}
  ASH_ASK: {sign: excitatory, init: 1.0, doc: 'ASH -> ASK chemical gain; 1 cell pairs, mean count 1'}
  ASH_AIZ: {sign: excitatory, init: 1.0, doc: 'ASH -> AIZ chemical gain; 1 cell pairs, mean count 3'}
  ASH_RIR: {sign: excitatory, init: 1.0, doc: 'ASH -> RIR chemical gain; 1 cell pairs, mean count 4'}
  ASH_URX: {sign: excitatory, init: 1.0, doc: 'ASH -> URX chemical gain; 1 cell pairs, mean count 2'}
  ASH_AVF: {sign: excitatory, init: 1.0, doc: 'ASH -> AVF chemical gain; 1 cell pairs, mean count 2'}
  ASH_RIM: {sign: excitatory, init: 1.0, doc: 'ASH -> RIM chemical gain; 1 cell pairs, mean count 4'}
  ADA_RIP: {sign: excitatory, init: 1.0, doc: 'ADA -> RIP chemical gain; 2 cell pairs, mean count 6.5'}
  ADA_AIA: {sign: excitatory, init: 1.0, doc: 'ADA -> AIA chemical gain; 1 cell pairs, mean count 2'}
  ADA_AIB: {sign: excitatory, init: 1.0, doc: 'ADA -> AIB chemical gain; 4 cell pairs, mean count 2'}
  ADA_ADA: {sign: excitatory, init: 1.0, doc: 'ADA -> ADA chemical gain; 1 cell pairs, mean count 6'}
  ADA_AVB: {sign: excitatory, init: 1.0, doc: 'ADA -> AVB chemical gain; 4 cell pairs, mean count 12.2'}
  ADA_ADL: {sign: excitatory, init: 1.0, doc: 'ADA -> ADL chemical gain; 1 cell pairs, mean count 2'}
  ADA_URX: {sign: excitatory, init: 1.0, doc: 'ADA -> URX chemical gain; 2 cell pairs, mean count 2'}
  ADA_AVA: {sign: excitatory, init: 1.0, doc: 'ADA -> AVA chemical gain; 3 cell pairs, mean count 6'}
  ADA_AVD: {sign: excitatory, init: 1.0, doc: 'ADA -> AVD chemical gain; 4 cell pairs, mean count 2'}
  ADA_RIM: {sign: excitatory, init: 1.0, doc: 'ADA -> RIM chemical gain; 2 cell pairs, mean count 12'}
  ADA_AVJ: {sign: excitatory, init: 1.0, doc: 'ADA -> AVJ chemical gain; 2 cell pairs, mean count 12'}
  ADA_RIC: {sign: excitatory, init: 1.0, doc: 'ADA -> RIC chemical gain; 2 cell pairs, mean count 2'}
  ADA_AVE: {sign: excitatory, init: 1.0, doc: 'ADA -> AVE chemical gain; 2 cell pairs, mean count 2'}
  ADA_PVP: {sign: excitatory, init: 1.0, doc: 'ADA -> PVP chemical gain; 1 cell pairs, mean count 1'}
  ADA_SMDV: {sign: excitatory, init: 1.0, doc: 'ADA -> SMDV chemical gain; 2 cell pairs, mean count 2'}
  ADA_URAV: {sign: excitatory, init: 1.0, doc: 'ADA -> URAV chemical gain; 1 cell pairs, mean count 1'}
  AWB_ASG: {sign: excitatory, init: 1.0, doc: 'AWB -> ASG chemical gain; 1 cell pairs, mean count 1'}
  AWB_RIR: {sign: excitatory, init: 1.0, doc: 'AWB -> RIR chemical gain; 1 cell pairs, mean count 7'}
  AWB_RIF: {sign: excitatory, init: 1.0, doc: 'AWB -> RIF chemical gain; 1 cell pairs, mean count 1'}
  AWB_URYV: {sign: excitatory, init: 1.0, doc: 'AWB -> URYV chemical gain; 1 cell pairs, mean count 1'}
  AWB_OLQV: {sign: excitatory, init: 1.0, doc: 'AWB -> OLQV chemical gain; 1 cell pairs, mean count 1'}
  AWB_AIM: {sign: excitatory, init: 1.0, doc: 'AWB -> AIM chemical gain; 1 cell pairs, mean count 1'}
  ADF_AWA: {sign: excitatory, init: 1.0, doc: 'ADF -> AWA chemical gain; 1 cell pairs, mean count 1'}
  ADF_AIY: {sign: excitatory, init: 1.0, doc: 'ADF -> AIY chemical gain; 1 cell pairs, mean count 2'}
  ADF_ASH: {sign: excitatory, init: 1.0, doc: 'ADF -> ASH chemical gain; 1 cell pairs, mean count 6'}
  ADF_ADF: {sign: excitatory, init: 1.0, doc: 'ADF -> ADF chemical gain; 1 cell pairs, mean count 1'}
  ADF_URYV: {sign: excitatory, init: 1.0, doc: 'ADF -> URYV chemical gain; 1 cell pairs, mean count 2'}
  ADF_OLQV: {sign: excitatory, init: 1.0, doc: 'ADF -> OLQV chemical gain; 1 cell pairs, mean count 1'}
  ADF_BAG: {sign: excitatory, init: 1.0, doc: 'ADF -> BAG chemical gain; 1 cell pairs, mean count 6'}
  ADF_RIH: {sign: excitatory, init: 1.0, doc: 'ADF -> RIH chemical gain; 1 cell pairs, mean count 2'}
  ADF_AVH: {sign: excitatory, init: 1.0, doc: 'ADF -> AVH chemical gain; 1 cell pairs, mean count 1'}
  ADF_PVP: {sign: excitatory, init: 1.0, doc: 'ADF -> PVP chemical gain; 1 cell pairs, mean count 1'}
  RIR_ADF: {sign: unsigned, init: 1.0, doc: 'RIR -> ADF chemical gain; 2 cell pairs, mean count 2.5'}
  RIR_AIZ: {sign: unsigned, init: 1.0, doc: 'RIR -> AIZ chemical gain; 2 cell pairs, mean count 13.5'}
  RIR_RIA: {sign: unsigned, init: 1.0, doc: 'RIR -> RIA chemical gain; 2 cell pairs, mean count 7.5'}
  RIR_ASH: {sign: unsigned, init: 1.0, doc: 'RIR -> ASH chemical gain; 2 cell pairs, mean count 1'}
  RIR_HSN: {sign: unsigned, init: 1.0, doc: 'RIR -> HSN chemical gain; 1 cell pairs, mean count 1'}
  RIR_AWB: {sign: unsigned, init: 1.0, doc: 'RIR -> AWB chemical gain; 1 cell pairs, mean count 1'}
  RIR_AFD: {sign: unsigned, init: 1.0, doc: 'RIR -> AFD chemical gain; 1 cell pairs, mean count 1'}
  RIR_RIG: {sign: unsigned, init: 1.0, doc: 'RIR -> RIG chemical gain; 2 cell pairs, mean count 3'}
  RIR_AIM: {sign: unsigned, init: 1.0, doc: 'RIR -> AIM chemical gain; 1 cell pairs, mean count 1'}
  RIR_URX: {sign: unsigned, init: 1.0, doc: 'RIR -> URX chemical gain; 2 cell pairs, mean count 7.5'}
  RIR_AUA: {sign: unsigned, init: 1.0, doc: 'RIR -> AUA chemical gain; 1 cell pairs, mean count 7'}
  RIR_ADA: {sign: unsigned, init: 1.0, doc: 'RIR -> ADA chemical gain; 1 cell pairs, mean count 1'}
  RIR_PVP: {sign: unsigned, init: 1.0, doc: 'RIR -> PVP chemical gain; 2 cell pairs, mean count 1.5'}
  RIR_RMG: {sign: unsigned, init: 1.0, doc: 'RIR -> RMG chemical gain; 2 cell pairs, mean count 1'}
  RIR_BAG: {sign: unsigned, init: 1.0, doc: 'RIR -> BAG chemical gain; 1 cell pairs, mean count 1'}
  RIR_AVE: {sign: unsigned, init: 1.0, doc: 'RIR -> AVE chemical gain; 1 cell pairs, mean count 4'}
  RIR_AQR: {sign: unsigned, init: 1.0, doc: 'RIR -> AQR chemical gain; 1 cell pairs, mean count 2'}
  RIR_DVA: {sign: unsigned, init: 1.0, doc: 'RIR -> DVA chemical gain; 1 cell pairs, mean count 9'}
  AUA_AIY: {sign: unsigned, init: 1.0, doc: 'AUA -> AIY chemical gain; 2 cell pairs, mean count 1'}
  AUA_AIZ: {sign: unsigned, init: 1.0, doc: 'AUA -> AIZ chemical gain; 2 cell pairs, mean count 2'}
  AUA_AIN: {sign: unsigned, init: 1.0, doc: 'AUA -> AIN chemical gain; 2 cell pairs, mean count 1'}
  AUA_RIA: {sign: unsigned, init: 1.0, doc: 'AUA -> RIA chemical gain; 2 cell pairs, mean count 21.5'}
  AUA_BAG: {sign: unsigned, init: 1.0, doc: 'AUA -> BAG chemical gain; 2 cell pairs, mean count 2'}
  AUA_URX: {sign: unsigned, init: 1.0, doc: 'AUA -> URX chemical gain; 2 cell pairs, mean count 3'}
  AUA_AVA: {sign: unsigned, init: 1.0, doc: 'AUA -> AVA chemical gain; 2 cell pairs, mean count 7'}
  AUA_AVE: {sign: unsigned, init: 1.0, doc: 'AUA -> AVE chemical gain; 2 cell pairs, mean count 11'}
  AUA_RIB: {sign: unsigned, init: 1.0, doc: 'AUA -> RIB chemical gain; 2 cell pairs, mean count 33'}
  AIZ_AWA: {sign: excitatory, init: 1.0, doc: 'AIZ -> AWA chemical gain; 1 cell pairs, mean count 1'}
  AIZ_SIAD: {sign: excitatory, init: 1.0, doc: 'AIZ -> SIAD chemical gain; 1 cell pairs, mean count 1'}
  AIZ_SMDD: {sign: excitatory, init: 1.0, doc: 'AIZ -> SMDD chemical gain; 1 cell pairs, mean count 4'}
  RIF_CEPV: {sign: excitatory, init: 1.0, doc: 'RIF -> CEPV chemical gain; 1 cell pairs, mean count 2'}
  RIF_AIZ: {sign: excitatory, init: 1.0, doc: 'RIF -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  RIF_ASH: {sign: excitatory, init: 1.0, doc: 'RIF -> ASH chemical gain; 1 cell pairs, mean count 6'}
  RIF_ADL: {sign: excitatory, init: 1.0, doc: 'RIF -> ADL chemical gain; 1 cell pairs, mean count 1'}
  RIF_HSN: {sign: excitatory, init: 1.0, doc: 'RIF -> HSN chemical gain; 2 cell pairs, mean count 2.5'}
  RIF_AWB: {sign: excitatory, init: 1.0, doc: 'RIF -> AWB chemical gain; 1 cell pairs, mean count 2'}
  RIF_AVB: {sign: excitatory, init: 1.0, doc: 'RIF -> AVB chemical gain; 4 cell pairs, mean count 15.8'}
  RIF_RIA: {sign: excitatory, init: 1.0, doc: 'RIF -> RIA chemical gain; 1 cell pairs, mean count 1'}
  RIF_URX: {sign: excitatory, init: 1.0, doc: 'RIF -> URX chemical gain; 1 cell pairs, mean count 3'}
  RIF_PVP: {sign: excitatory, init: 1.0, doc: 'RIF -> PVP chemical gain; 2 cell pairs, mean count 7'}
  RIF_AVF: {sign: excitatory, init: 1.0, doc: 'RIF -> AVF chemical gain; 1 cell pairs, mean count 1'}
  RIF_PVC: {sign: excitatory, init: 1.0, doc: 'RIF -> PVC chemical gain; 2 cell pairs, mean count 1'}
  RIF_AVJ: {sign: excitatory, init: 1.0, doc: 'RIF -> AVJ chemical gain; 3 cell pairs, mean count 4'}
  RIF_RIP: {sign: excitatory, init: 1.0, doc: 'RIF -> RIP chemical gain; 1 cell pairs, mean count 2'}
  RIF_RIF: {sign: excitatory, init: 1.0, doc: 'RIF -> RIF chemical gain; 1 cell pairs, mean count 1'}
  RIF_RIM: {sign: excitatory, init: 1.0, doc: 'RIF -> RIM chemical gain; 2 cell pairs, mean count 8.5'}
  RIG_AIB: {sign: excitatory, init: 1.0, doc: 'RIG -> AIB chemical gain; 2 cell pairs, mean count 3'}
  RIG_AFD: {sign: excitatory, init: 1.0, doc: 'RIG -> AFD chemical gain; 1 cell pairs, mean count 1'}
  RIG_RIR: {sign: excitatory, init: 1.0, doc: 'RIG -> RIR chemical gain; 2 cell pairs, mean count 6.5'}
  RIG_AIZ: {sign: excitatory, init: 1.0, doc: 'RIG -> AIZ chemical gain; 3 cell pairs, mean count 5.67'}
  RIG_URYV: {sign: excitatory, init: 1.0, doc: 'RIG -> URYV chemical gain; 1 cell pairs, mean count 2'}
  RIG_OLQV: {sign: excitatory, init: 1.0, doc: 'RIG -> OLQV chemical gain; 2 cell pairs, mean count 2'}
  RIG_RIA: {sign: excitatory, init: 1.0, doc: 'RIG -> RIA chemical gain; 1 cell pairs, mean count 3'}
  RIG_BAG: {sign: excitatory, init: 1.0, doc: 'RIG -> BAG chemical gain; 2 cell pairs, mean count 2.5'}
  RIG_URX: {sign: excitatory, init: 1.0, doc: 'RIG -> URX chemical gain; 2 cell pairs, mean count 4.5'}
  RIG_AVD: {sign: excitatory, init: 1.0, doc: 'RIG -> AVD chemical gain; 1 cell pairs, mean count 1'}
  RIG_AVE: {sign: excitatory, init: 1.0, doc: 'RIG -> AVE chemical gain; 3 cell pairs, mean count 4'}
  RIG_RIB: {sign: excitatory, init: 1.0, doc: 'RIG -> RIB chemical gain; 2 cell pairs, mean count 2.5'}
  RIG_RMH: {sign: excitatory, init: 1.0, doc: 'RIG -> RMH chemical gain; 2 cell pairs, mean count 20'}
  RIG_ALN: {sign: excitatory, init: 1.0, doc: 'RIG -> ALN chemical gain; 2 cell pairs, mean count 4.5'}
  RIG_DVA: {sign: excitatory, init: 1.0, doc: 'RIG -> DVA chemical gain; 2 cell pairs, mean count 2.5'}
  RIG_AVK: {sign: excitatory, init: 1.0, doc: 'RIG -> AVK chemical gain; 3 cell pairs, mean count 14.3'}
  RIG_PVT: {sign: excitatory, init: 1.0, doc: 'RIG -> PVT chemical gain; 1 cell pairs, mean count 5'}
  RIG_DVC: {sign: excitatory, init: 1.0, doc: 'RIG -> DVC chemical gain; 1 cell pairs, mean count 2'}
  AIN_ASG: {sign: excitatory, init: 1.0, doc: 'AIN -> ASG chemical gain; 2 cell pairs, mean count 1'}
  AIN_ASE: {sign: excitatory, init: 1.0, doc: 'AIN -> ASE chemical gain; 3 cell pairs, mean count 1.67'}
  AIN_AWC: {sign: excitatory, init: 1.0, doc: 'AIN -> AWC chemical gain; 1 cell pairs, mean count 2'}
  AIN_AIA: {sign: excitatory, init: 1.0, doc: 'AIN -> AIA chemical gain; 2 cell pairs, mean count 1.5'}
  AIN_RIB: {sign: excitatory, init: 1.0, doc: 'AIN -> RIB chemical gain; 3 cell pairs, mean count 4.33'}
  AIN_AIB: {sign: excitatory, init: 1.0, doc: 'AIN -> AIB chemical gain; 1 cell pairs, mean count 2'}
  AIN_CEPD: {sign: excitatory, init: 1.0, doc: 'AIN -> CEPD chemical gain; 1 cell pairs, mean count 2'}
  AIN_AFD: {sign: excitatory, init: 1.0, doc: 'AIN -> AFD chemical gain; 3 cell pairs, mean count 7.33'}
  AIN_AUA: {sign: excitatory, init: 1.0, doc: 'AIN -> AUA chemical gain; 3 cell pairs, mean count 1.67'}
  AIN_AIN: {sign: excitatory, init: 1.0, doc: 'AIN -> AIN chemical gain; 2 cell pairs, mean count 1'}
  AIN_URX: {sign: excitatory, init: 1.0, doc: 'AIN -> URX chemical gain; 2 cell pairs, mean count 2'}
  AIN_BAG: {sign: excitatory, init: 1.0, doc: 'AIN -> BAG chemical gain; 2 cell pairs, mean count 7'}
  AIN_RID: {sign: excitatory, init: 1.0, doc: 'AIN -> RID chemical gain; 2 cell pairs, mean count 2'}
  AVH_ADL: {sign: unsigned, init: 1.0, doc: 'AVH -> ADL chemical gain; 1 cell pairs, mean count 3'}
  AVH_ASK: {sign: unsigned, init: 1.0, doc: 'AVH -> ASK chemical gain; 1 cell pairs, mean count 1'}
  AVH_AWB: {sign: unsigned, init: 1.0, doc: 'AVH -> AWB chemical gain; 2 cell pairs, mean count 2'}
  AVH_RIR: {sign: unsigned, init: 1.0, doc: 'AVH -> RIR chemical gain; 2 cell pairs, mean count 5'}
  AVH_RIG: {sign: unsigned, init: 1.0, doc: 'AVH -> RIG chemical gain; 1 cell pairs, mean count 1'}
  AVH_AVB: {sign: unsigned, init: 1.0, doc: 'AVH -> AVB chemical gain; 4 cell pairs, mean count 1.75'}
  AVH_SMBD: {sign: unsigned, init: 1.0, doc: 'AVH -> SMBD chemical gain; 2 cell pairs, mean count 3.5'}
  AVH_SMBV: {sign: unsigned, init: 1.0, doc: 'AVH -> SMBV chemical gain; 2 cell pairs, mean count 2.5'}
  AVH_AVH: {sign: unsigned, init: 1.0, doc: 'AVH -> AVH chemical gain; 2 cell pairs, mean count 1'}
  AVH_AVA: {sign: unsigned, init: 1.0, doc: 'AVH -> AVA chemical gain; 2 cell pairs, mean count 1'}
  AVH_AVF: {sign: unsigned, init: 1.0, doc: 'AVH -> AVF chemical gain; 4 cell pairs, mean count 2.5'}
  AVH_AVD: {sign: unsigned, init: 1.0, doc: 'AVH -> AVD chemical gain; 2 cell pairs, mean count 1'}
  AVH_AVJ: {sign: unsigned, init: 1.0, doc: 'AVH -> AVJ chemical gain; 3 cell pairs, mean count 3.33'}
  AVH_AQR: {sign: unsigned, init: 1.0, doc: 'AVH -> AQR chemical gain; 1 cell pairs, mean count 1'}
  AVH_DVA: {sign: unsigned, init: 1.0, doc: 'AVH -> DVA chemical gain; 1 cell pairs, mean count 1'}
  AVH_PVP: {sign: unsigned, init: 1.0, doc: 'AVH -> PVP chemical gain; 3 cell pairs, mean count 4'}
  AVH_AVG: {sign: unsigned, init: 1.0, doc: 'AVH -> AVG chemical gain; 1 cell pairs, mean count 1'}
  AVH_MV: {sign: unsigned, init: 1.0, doc: 'AVH -> MV chemical gain; 1 cell pairs, mean count 1'}
  RIG_ADF: {sign: excitatory, init: 1.0, doc: 'RIG -> ADF chemical gain; 1 cell pairs, mean count 1'}
  RIG_ADL: {sign: excitatory, init: 1.0, doc: 'RIG -> ADL chemical gain; 1 cell pairs, mean count 2'}
  RIG_RIH: {sign: excitatory, init: 1.0, doc: 'RIG -> RIH chemical gain; 1 cell pairs, mean count 2'}
  RIG_RMG: {sign: excitatory, init: 1.0, doc: 'RIG -> RMG chemical gain; 1 cell pairs, mean count 6'}
  RIG_PVP: {sign: excitatory, init: 1.0, doc: 'RIG -> PVP chemical gain; 1 cell pairs, mean count 2'}
  AVB_AVB: {sign: excitatory, init: 1.0, doc: 'AVB -> AVB chemical gain; 2 cell pairs, mean count 4'}
  AVB_PVP: {sign: excitatory, init: 1.0, doc: 'AVB -> PVP chemical gain; 1 cell pairs, mean count 3'}
  AVB_AVA: {sign: excitatory, init: 1.0, doc: 'AVB -> AVA chemical gain; 4 cell pairs, mean count 11.8'}
  AVB_AVD: {sign: excitatory, init: 1.0, doc: 'AVB -> AVD chemical gain; 2 cell pairs, mean count 3.5'}
  AVB_AVE: {sign: excitatory, init: 1.0, doc: 'AVB -> AVE chemical gain; 3 cell pairs, mean count 1.33'}
  AVB_AVJ: {sign: excitatory, init: 1.0, doc: 'AVB -> AVJ chemical gain; 2 cell pairs, mean count 1.5'}
  AVB_SDQ: {sign: excitatory, init: 1.0, doc: 'AVB -> SDQ chemical gain; 1 cell pairs, mean count 1'}
  AVB_DVA: {sign: excitatory, init: 1.0, doc: 'AVB -> DVA chemical gain; 1 cell pairs, mean count 2'}
  AVB_PVC: {sign: excitatory, init: 1.0, doc: 'AVB -> PVC chemical gain; 1 cell pairs, mean count 2'}
  AVB_PVN: {sign: excitatory, init: 1.0, doc: 'AVB -> PVN chemical gain; 1 cell pairs, mean count 3'}
  AVB_VA: {sign: excitatory, init: 1.0, doc: 'AVB -> VA chemical gain; 5 cell pairs, mean count 1.6'}
  AVB_AVL: {sign: excitatory, init: 1.0, doc: 'AVB -> AVL chemical gain; 1 cell pairs, mean count 1'}
  AVB_VB: {sign: excitatory, init: 1.0, doc: 'AVB -> VB chemical gain; 1 cell pairs, mean count 3'}
  AVB_DA: {sign: excitatory, init: 1.0, doc: 'AVB -> DA chemical gain; 4 cell pairs, mean count 1.5'}
  AVB_AS: {sign: excitatory, init: 1.0, doc: 'AVB -> AS chemical gain; 8 cell pairs, mean count 1.75'}
  AVB_VC: {sign: excitatory, init: 1.0, doc: 'AVB -> VC chemical gain; 1 cell pairs, mean count 3'}
  SMBD_AIZ: {sign: excitatory, init: 1.0, doc: 'SMBD -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  SMBD_SMBV: {sign: excitatory, init: 1.0, doc: 'SMBD -> SMBV chemical gain; 1 cell pairs, mean count 2'}
  SMBD_RIH: {sign: excitatory, init: 1.0, doc: 'SMBD -> RIH chemical gain; 1 cell pairs, mean count 2'}
  SMBD_SIAD: {sign: excitatory, init: 1.0, doc: 'SMBD -> SIAD chemical gain; 2 cell pairs, mean count 19.5'}
  SMBD_ALN: {sign: excitatory, init: 1.0, doc: 'SMBD -> ALN chemical gain; 2 cell pairs, mean count 3'}
  SMBD_SAAV: {sign: excitatory, init: 1.0, doc: 'SMBD -> SAAV chemical gain; 2 cell pairs, mean count 8.5'}
  SMBD_SIAV: {sign: excitatory, init: 1.0, doc: 'SMBD -> SIAV chemical gain; 2 cell pairs, mean count 2'}
  SMBD_SDQ: {sign: excitatory, init: 1.0, doc: 'SMBD -> SDQ chemical gain; 2 cell pairs, mean count 18'}
  SMBD_SMDD: {sign: excitatory, init: 1.0, doc: 'SMBD -> SMDD chemical gain; 2 cell pairs, mean count 5.5'}
  SMBD_MD: {sign: excitatory, init: 1.0, doc: 'SMBD -> MD chemical gain; 34 cell pairs, mean count 8.35'}
  SMBD_RMED: {sign: excitatory, init: 1.0, doc: 'SMBD -> RMED chemical gain; 2 cell pairs, mean count 14.5'}
  SMBV_AVH: {sign: excitatory, init: 1.0, doc: 'SMBV -> AVH chemical gain; 2 cell pairs, mean count 1.5'}
  SMBV_SMBD: {sign: excitatory, init: 1.0, doc: 'SMBV -> SMBD chemical gain; 2 cell pairs, mean count 2'}
  SMBV_AVB: {sign: excitatory, init: 1.0, doc: 'SMBV -> AVB chemical gain; 1 cell pairs, mean count 1'}
  SMBV_AIM: {sign: excitatory, init: 1.0, doc: 'SMBV -> AIM chemical gain; 1 cell pairs, mean count 1'}
  SMBV_AVF: {sign: excitatory, init: 1.0, doc: 'SMBV -> AVF chemical gain; 1 cell pairs, mean count 1'}
  SMBV_AVJ: {sign: excitatory, init: 1.0, doc: 'SMBV -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  SMBV_PLN: {sign: excitatory, init: 1.0, doc: 'SMBV -> PLN chemical gain; 2 cell pairs, mean count 5'}
  SMBV_SAAD: {sign: excitatory, init: 1.0, doc: 'SMBV -> SAAD chemical gain; 2 cell pairs, mean count 14'}
  SMBV_SIAV: {sign: excitatory, init: 1.0, doc: 'SMBV -> SIAV chemical gain; 2 cell pairs, mean count 1'}
  SMBV_PVP: {sign: excitatory, init: 1.0, doc: 'SMBV -> PVP chemical gain; 1 cell pairs, mean count 1'}
  SMBV_MV: {sign: excitatory, init: 1.0, doc: 'SMBV -> MV chemical gain; 32 cell pairs, mean count 4.62'}
  SMBV_RMEV: {sign: excitatory, init: 1.0, doc: 'SMBV -> RMEV chemical gain; 2 cell pairs, mean count 14'}
  SMBV_RMDV: {sign: excitatory, init: 1.0, doc: 'SMBV -> RMDV chemical gain; 1 cell pairs, mean count 1'}
  URYV_CEPV: {sign: excitatory, init: 1.0, doc: 'URYV -> CEPV chemical gain; 2 cell pairs, mean count 2'}
  URYV_AVB: {sign: excitatory, init: 1.0, doc: 'URYV -> AVB chemical gain; 2 cell pairs, mean count 3'}
  URYV_RIA: {sign: excitatory, init: 1.0, doc: 'URYV -> RIA chemical gain; 2 cell pairs, mean count 2'}
  URYV_SMDV: {sign: excitatory, init: 1.0, doc: 'URYV -> SMDV chemical gain; 2 cell pairs, mean count 12'}
  URYV_ADA: {sign: excitatory, init: 1.0, doc: 'URYV -> ADA chemical gain; 2 cell pairs, mean count 1'}
  URYV_SMBD: {sign: excitatory, init: 1.0, doc: 'URYV -> SMBD chemical gain; 1 cell pairs, mean count 1'}
  URYV_AVA: {sign: excitatory, init: 1.0, doc: 'URYV -> AVA chemical gain; 1 cell pairs, mean count 2'}
  URYV_SIBV: {sign: excitatory, init: 1.0, doc: 'URYV -> SIBV chemical gain; 3 cell pairs, mean count 3.33'}
  URYV_RIB: {sign: excitatory, init: 1.0, doc: 'URYV -> RIB chemical gain; 2 cell pairs, mean count 14'}
  URYV_AVE: {sign: excitatory, init: 1.0, doc: 'URYV -> AVE chemical gain; 2 cell pairs, mean count 24.5'}
  URYV_RMDD: {sign: excitatory, init: 1.0, doc: 'URYV -> RMDD chemical gain; 2 cell pairs, mean count 27.5'}
  URYV_RMDV: {sign: excitatory, init: 1.0, doc: 'URYV -> RMDV chemical gain; 2 cell pairs, mean count 18'}
  URYV_AVL: {sign: excitatory, init: 1.0, doc: 'URYV -> AVL chemical gain; 1 cell pairs, mean count 5'}
  URYV_RMD: {sign: excitatory, init: 1.0, doc: 'URYV -> RMD chemical gain; 1 cell pairs, mean count 2'}
  URYV_SIBD: {sign: excitatory, init: 1.0, doc: 'URYV -> SIBD chemical gain; 1 cell pairs, mean count 4'}
  URYV_IL1V: {sign: excitatory, init: 1.0, doc: 'URYV -> IL1V chemical gain; 2 cell pairs, mean count 2'}
  OLQV_RIH: {sign: excitatory, init: 1.0, doc: 'OLQV -> RIH chemical gain; 1 cell pairs, mean count 18'}
  OLQV_RIC: {sign: excitatory, init: 1.0, doc: 'OLQV -> RIC chemical gain; 2 cell pairs, mean count 3.5'}
  OLQV_RIP: {sign: excitatory, init: 1.0, doc: 'OLQV -> RIP chemical gain; 1 cell pairs, mean count 18'}
  OLQV_RMDV: {sign: excitatory, init: 1.0, doc: 'OLQV -> RMDV chemical gain; 2 cell pairs, mean count 16'}
  OLQV_RMH: {sign: excitatory, init: 1.0, doc: 'OLQV -> RMH chemical gain; 2 cell pairs, mean count 1.5'}
  OLQV_RME: {sign: excitatory, init: 1.0, doc: 'OLQV -> RME chemical gain; 1 cell pairs, mean count 2'}
  OLQV_SIBD: {sign: excitatory, init: 1.0, doc: 'OLQV -> SIBD chemical gain; 2 cell pairs, mean count 15.5'}
  OLQV_IL1V: {sign: excitatory, init: 1.0, doc: 'OLQV -> IL1V chemical gain; 1 cell pairs, mean count 2'}
  AIM_CEPV: {sign: excitatory, init: 1.0, doc: 'AIM -> CEPV chemical gain; 1 cell pairs, mean count 1'}
  AIM_ASG: {sign: excitatory, init: 1.0, doc: 'AIM -> ASG chemical gain; 2 cell pairs, mean count 7'}
  AIM_AIA: {sign: excitatory, init: 1.0, doc: 'AIM -> AIA chemical gain; 2 cell pairs, mean count 10.5'}
  AIM_ASK: {sign: excitatory, init: 1.0, doc: 'AIM -> ASK chemical gain; 2 cell pairs, mean count 5.5'}
  AIM_ALA: {sign: excitatory, init: 1.0, doc: 'AIM -> ALA chemical gain; 1 cell pairs, mean count 2'}
  AIM_HSN: {sign: excitatory, init: 1.0, doc: 'AIM -> HSN chemical gain; 2 cell pairs, mean count 3'}
  AIM_ASJ: {sign: excitatory, init: 1.0, doc: 'AIM -> ASJ chemical gain; 2 cell pairs, mean count 3'}
  AIM_ADF: {sign: excitatory, init: 1.0, doc: 'AIM -> ADF chemical gain; 1 cell pairs, mean count 2'}
  AIM_RIF: {sign: excitatory, init: 1.0, doc: 'AIM -> RIF chemical gain; 2 cell pairs, mean count 2.5'}
  AIM_AVH: {sign: excitatory, init: 1.0, doc: 'AIM -> AVH chemical gain; 3 cell pairs, mean count 1.67'}
  AIM_AIM: {sign: excitatory, init: 1.0, doc: 'AIM -> AIM chemical gain; 1 cell pairs, mean count 1'}
  AIM_URX: {sign: excitatory, init: 1.0, doc: 'AIM -> URX chemical gain; 2 cell pairs, mean count 3'}
  AIM_AVF: {sign: excitatory, init: 1.0, doc: 'AIM -> AVF chemical gain; 4 cell pairs, mean count 4'}
  AIM_AVD: {sign: excitatory, init: 1.0, doc: 'AIM -> AVD chemical gain; 2 cell pairs, mean count 1.5'}
  AIM_AVA: {sign: excitatory, init: 1.0, doc: 'AIM -> AVA chemical gain; 1 cell pairs, mean count 1'}
  AIM_RMG: {sign: excitatory, init: 1.0, doc: 'AIM -> RMG chemical gain; 2 cell pairs, mean count 3.5'}
  AIM_AVJ: {sign: excitatory, init: 1.0, doc: 'AIM -> AVJ chemical gain; 2 cell pairs, mean count 1'}
  AIM_RMD: {sign: excitatory, init: 1.0, doc: 'AIM -> RMD chemical gain; 1 cell pairs, mean count 1'}
  AIM_BDU: {sign: excitatory, init: 1.0, doc: 'AIM -> BDU chemical gain; 1 cell pairs, mean count 2'}
  AIM_PVN: {sign: excitatory, init: 1.0, doc: 'AIM -> PVN chemical gain; 1 cell pairs, mean count 1'}
  AIM_OLQD: {sign: excitatory, init: 1.0, doc: 'AIM -> OLQD chemical gain; 1 cell pairs, mean count 1'}
  RIA_CEPV: {sign: excitatory, init: 1.0, doc: 'RIA -> CEPV chemical gain; 2 cell pairs, mean count 1'}
  RIA_ADF: {sign: excitatory, init: 1.0, doc: 'RIA -> ADF chemical gain; 1 cell pairs, mean count 2'}
  RIA_AUA: {sign: excitatory, init: 1.0, doc: 'RIA -> AUA chemical gain; 1 cell pairs, mean count 2'}
  RIA_SMBV: {sign: excitatory, init: 1.0, doc: 'RIA -> SMBV chemical gain; 1 cell pairs, mean count 2'}
  RIA_IL1: {sign: excitatory, init: 1.0, doc: 'RIA -> IL1 chemical gain; 1 cell pairs, mean count 2'}
  RIA_MV: {sign: excitatory, init: 1.0, doc: 'RIA -> MV chemical gain; 1 cell pairs, mean count 2'}
  AVB_AIB: {sign: excitatory, init: 1.0, doc: 'AVB -> AIB chemical gain; 1 cell pairs, mean count 1'}
  AVB_HSN: {sign: excitatory, init: 1.0, doc: 'AVB -> HSN chemical gain; 1 cell pairs, mean count 1'}
  AVB_VD: {sign: excitatory, init: 1.0, doc: 'AVB -> VD chemical gain; 1 cell pairs, mean count 2'}
  AVB_MV: {sign: excitatory, init: 1.0, doc: 'AVB -> MV chemical gain; 2 cell pairs, mean count 1'}
  IL2_OLQV: {sign: excitatory, init: 1.0, doc: 'IL2 -> OLQV chemical gain; 2 cell pairs, mean count 22.5'}
  IL2_OLL: {sign: excitatory, init: 1.0, doc: 'IL2 -> OLL chemical gain; 1 cell pairs, mean count 5'}
  IL2_URX: {sign: excitatory, init: 1.0, doc: 'IL2 -> URX chemical gain; 2 cell pairs, mean count 2'}
  IL2_RIH: {sign: excitatory, init: 1.0, doc: 'IL2 -> RIH chemical gain; 2 cell pairs, mean count 22'}
  IL2_RMG: {sign: excitatory, init: 1.0, doc: 'IL2 -> RMG chemical gain; 1 cell pairs, mean count 1'}
  IL2_AVE: {sign: excitatory, init: 1.0, doc: 'IL2 -> AVE chemical gain; 2 cell pairs, mean count 2'}
  IL2_URB: {sign: excitatory, init: 1.0, doc: 'IL2 -> URB chemical gain; 1 cell pairs, mean count 3'}
  IL2_URAV: {sign: excitatory, init: 1.0, doc: 'IL2 -> URAV chemical gain; 2 cell pairs, mean count 1.5'}
  IL2_ADE: {sign: excitatory, init: 1.0, doc: 'IL2 -> ADE chemical gain; 2 cell pairs, mean count 5.5'}
  IL2_RMD: {sign: excitatory, init: 1.0, doc: 'IL2 -> RMD chemical gain; 2 cell pairs, mean count 3'}
  IL2_IL1: {sign: excitatory, init: 1.0, doc: 'IL2 -> IL1 chemical gain; 2 cell pairs, mean count 4'}
  IL2_RME: {sign: excitatory, init: 1.0, doc: 'IL2 -> RME chemical gain; 2 cell pairs, mean count 7.5'}
  IL2_RMEV: {sign: excitatory, init: 1.0, doc: 'IL2 -> RMEV chemical gain; 2 cell pairs, mean count 3.5'}
  IL2_OLQD: {sign: excitatory, init: 1.0, doc: 'IL2 -> OLQD chemical gain; 2 cell pairs, mean count 15'}
  IL2_URAD: {sign: excitatory, init: 1.0, doc: 'IL2 -> URAD chemical gain; 1 cell pairs, mean count 2'}
  OLL_CEPV: {sign: excitatory, init: 1.0, doc: 'OLL -> CEPV chemical gain; 2 cell pairs, mean count 15'}
  OLL_IL2: {sign: excitatory, init: 1.0, doc: 'OLL -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  OLL_OLL: {sign: excitatory, init: 1.0, doc: 'OLL -> OLL chemical gain; 2 cell pairs, mean count 4'}
  OLL_SMDV: {sign: excitatory, init: 1.0, doc: 'OLL -> SMDV chemical gain; 3 cell pairs, mean count 8.33'}
  OLL_RIB: {sign: excitatory, init: 1.0, doc: 'OLL -> RIB chemical gain; 2 cell pairs, mean count 22.5'}
  OLL_AVE: {sign: excitatory, init: 1.0, doc: 'OLL -> AVE chemical gain; 2 cell pairs, mean count 46'}
  OLL_CEPD: {sign: excitatory, init: 1.0, doc: 'OLL -> CEPD chemical gain; 2 cell pairs, mean count 4.5'}
  OLL_RMD: {sign: excitatory, init: 1.0, doc: 'OLL -> RMD chemical gain; 3 cell pairs, mean count 5.67'}
  OLL_RMDD: {sign: excitatory, init: 1.0, doc: 'OLL -> RMDD chemical gain; 2 cell pairs, mean count 24'}
  OLL_ADE: {sign: excitatory, init: 1.0, doc: 'OLL -> ADE chemical gain; 2 cell pairs, mean count 3.5'}
  OLL_SMDD: {sign: excitatory, init: 1.0, doc: 'OLL -> SMDD chemical gain; 4 cell pairs, mean count 5.25'}
  OLL_RIS: {sign: excitatory, init: 1.0, doc: 'OLL -> RIS chemical gain; 1 cell pairs, mean count 2'}
  OLL_RME: {sign: excitatory, init: 1.0, doc: 'OLL -> RME chemical gain; 2 cell pairs, mean count 4'}
  OLL_RMED: {sign: excitatory, init: 1.0, doc: 'OLL -> RMED chemical gain; 1 cell pairs, mean count 1'}
  OLL_OLQD: {sign: excitatory, init: 1.0, doc: 'OLL -> OLQD chemical gain; 1 cell pairs, mean count 1'}
  OLL_IL1D: {sign: excitatory, init: 1.0, doc: 'OLL -> IL1D chemical gain; 1 cell pairs, mean count 1'}
  OLL_IL1V: {sign: excitatory, init: 1.0, doc: 'OLL -> IL1V chemical gain; 2 cell pairs, mean count 2.5'}
  OLL_RMDV: {sign: excitatory, init: 1.0, doc: 'OLL -> RMDV chemical gain; 2 cell pairs, mean count 4.5'}
  ADL_ASG: {sign: excitatory, init: 1.0, doc: 'ADL -> ASG chemical gain; 1 cell pairs, mean count 2'}
  ADL_RIA: {sign: excitatory, init: 1.0, doc: 'ADL -> RIA chemical gain; 1 cell pairs, mean count 1'}
  ADL_ALA: {sign: excitatory, init: 1.0, doc: 'ADL -> ALA chemical gain; 1 cell pairs, mean count 5'}
  ADL_AWA: {sign: excitatory, init: 1.0, doc: 'ADL -> AWA chemical gain; 1 cell pairs, mean count 1'}
  ADL_AWB: {sign: excitatory, init: 1.0, doc: 'ADL -> AWB chemical gain; 1 cell pairs, mean count 3'}
  ADL_RIR: {sign: excitatory, init: 1.0, doc: 'ADL -> RIR chemical gain; 1 cell pairs, mean count 1'}
  ADL_RIG: {sign: excitatory, init: 1.0, doc: 'ADL -> RIG chemical gain; 1 cell pairs, mean count 1'}
  URX_ASI: {sign: excitatory, init: 1.0, doc: 'URX -> ASI chemical gain; 1 cell pairs, mean count 1'}
  URX_ADF: {sign: excitatory, init: 1.0, doc: 'URX -> ADF chemical gain; 2 cell pairs, mean count 2.5'}
  URX_AIZ: {sign: excitatory, init: 1.0, doc: 'URX -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  URX_RIA: {sign: excitatory, init: 1.0, doc: 'URX -> RIA chemical gain; 2 cell pairs, mean count 17.5'}
  URX_CEPD: {sign: excitatory, init: 1.0, doc: 'URX -> CEPD chemical gain; 2 cell pairs, mean count 1'}
  URX_HSN: {sign: excitatory, init: 1.0, doc: 'URX -> HSN chemical gain; 1 cell pairs, mean count 1'}
  URX_ASH: {sign: excitatory, init: 1.0, doc: 'URX -> ASH chemical gain; 1 cell pairs, mean count 1'}
  URX_ADA: {sign: excitatory, init: 1.0, doc: 'URX -> ADA chemical gain; 2 cell pairs, mean count 3.5'}
  URX_RIR: {sign: excitatory, init: 1.0, doc: 'URX -> RIR chemical gain; 2 cell pairs, mean count 2.5'}
  URX_RIG: {sign: excitatory, init: 1.0, doc: 'URX -> RIG chemical gain; 2 cell pairs, mean count 6.5'}
  URX_AVB: {sign: excitatory, init: 1.0, doc: 'URX -> AVB chemical gain; 3 cell pairs, mean count 3'}
  URX_URX: {sign: excitatory, init: 1.0, doc: 'URX -> URX chemical gain; 1 cell pairs, mean count 3'}
  URX_AUA: {sign: excitatory, init: 1.0, doc: 'URX -> AUA chemical gain; 2 cell pairs, mean count 17.5'}
  URX_AVA: {sign: excitatory, init: 1.0, doc: 'URX -> AVA chemical gain; 2 cell pairs, mean count 1.5'}
  URX_IL2: {sign: excitatory, init: 1.0, doc: 'URX -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  URX_AIM: {sign: excitatory, init: 1.0, doc: 'URX -> AIM chemical gain; 2 cell pairs, mean count 2.5'}
  URX_AVD: {sign: excitatory, init: 1.0, doc: 'URX -> AVD chemical gain; 1 cell pairs, mean count 1'}
  URX_OLQV: {sign: excitatory, init: 1.0, doc: 'URX -> OLQV chemical gain; 2 cell pairs, mean count 2'}
  URX_AVJ: {sign: excitatory, init: 1.0, doc: 'URX -> AVJ chemical gain; 1 cell pairs, mean count 4'}
  URX_RIC: {sign: excitatory, init: 1.0, doc: 'URX -> RIC chemical gain; 2 cell pairs, mean count 5.5'}
  URX_BAG: {sign: excitatory, init: 1.0, doc: 'URX -> BAG chemical gain; 1 cell pairs, mean count 2'}
  URX_AVE: {sign: excitatory, init: 1.0, doc: 'URX -> AVE chemical gain; 2 cell pairs, mean count 5.5'}
  URX_RID: {sign: excitatory, init: 1.0, doc: 'URX -> RID chemical gain; 1 cell pairs, mean count 1'}
  URX_IL1D: {sign: excitatory, init: 1.0, doc: 'URX -> IL1D chemical gain; 1 cell pairs, mean count 2'}
  URX_RMG: {sign: excitatory, init: 1.0, doc: 'URX -> RMG chemical gain; 2 cell pairs, mean count 5.5'}
  AUA_ADF: {sign: unsigned, init: 1.0, doc: 'AUA -> ADF chemical gain; 1 cell pairs, mean count 1'}
  AUA_AIB: {sign: unsigned, init: 1.0, doc: 'AUA -> AIB chemical gain; 1 cell pairs, mean count 1'}
  AUA_AVD: {sign: unsigned, init: 1.0, doc: 'AUA -> AVD chemical gain; 1 cell pairs, mean count 2'}
  AUA_DVA: {sign: unsigned, init: 1.0, doc: 'AUA -> DVA chemical gain; 1 cell pairs, mean count 2'}
  RIV_RIA: {sign: excitatory, init: 1.0, doc: 'RIV -> RIA chemical gain; 4 cell pairs, mean count 3.75'}
  RIV_SMDV: {sign: excitatory, init: 1.0, doc: 'RIV -> SMDV chemical gain; 2 cell pairs, mean count 2.5'}
  RIV_RIV: {sign: excitatory, init: 1.0, doc: 'RIV -> RIV chemical gain; 2 cell pairs, mean count 4.5'}
  RIV_SIAV: {sign: excitatory, init: 1.0, doc: 'RIV -> SIAV chemical gain; 2 cell pairs, mean count 5'}
  RIV_SMDD: {sign: excitatory, init: 1.0, doc: 'RIV -> SMDD chemical gain; 2 cell pairs, mean count 7'}
  RIV_SAAD: {sign: excitatory, init: 1.0, doc: 'RIV -> SAAD chemical gain; 2 cell pairs, mean count 11.5'}
  RIV_RMDV: {sign: excitatory, init: 1.0, doc: 'RIV -> RMDV chemical gain; 2 cell pairs, mean count 3'}
  RIV_MV: {sign: excitatory, init: 1.0, doc: 'RIV -> MV chemical gain; 8 cell pairs, mean count 7.62'}
  RIV_RMD: {sign: excitatory, init: 1.0, doc: 'RIV -> RMD chemical gain; 2 cell pairs, mean count 4'}
  SMDV_CEPV: {sign: unsigned, init: 1.0, doc: 'SMDV -> CEPV chemical gain; 2 cell pairs, mean count 1'}
  SMDV_RIA: {sign: unsigned, init: 1.0, doc: 'SMDV -> RIA chemical gain; 4 cell pairs, mean count 22.5'}
  SMDV_RIV: {sign: unsigned, init: 1.0, doc: 'SMDV -> RIV chemical gain; 2 cell pairs, mean count 3.5'}
  SMDV_IL2: {sign: unsigned, init: 1.0, doc: 'SMDV -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  SMDV_SIBV: {sign: unsigned, init: 1.0, doc: 'SMDV -> SIBV chemical gain; 2 cell pairs, mean count 30'}
  SMDV_RIB: {sign: unsigned, init: 1.0, doc: 'SMDV -> RIB chemical gain; 1 cell pairs, mean count 1'}
  SMDV_SIAV: {sign: unsigned, init: 1.0, doc: 'SMDV -> SIAV chemical gain; 2 cell pairs, mean count 30'}
  SMDV_ALN: {sign: unsigned, init: 1.0, doc: 'SMDV -> ALN chemical gain; 2 cell pairs, mean count 4'}
  SMDV_RMDD: {sign: unsigned, init: 1.0, doc: 'SMDV -> RMDD chemical gain; 2 cell pairs, mean count 3'}
  SMDV_SIAD: {sign: unsigned, init: 1.0, doc: 'SMDV -> SIAD chemical gain; 1 cell pairs, mean count 1'}
  SMDV_SMDD: {sign: unsigned, init: 1.0, doc: 'SMDV -> SMDD chemical gain; 2 cell pairs, mean count 18'}
  SMDV_PLN: {sign: unsigned, init: 1.0, doc: 'SMDV -> PLN chemical gain; 2 cell pairs, mean count 6'}
  SMDV_PVR: {sign: unsigned, init: 1.0, doc: 'SMDV -> PVR chemical gain; 1 cell pairs, mean count 1'}
  SMDV_MV: {sign: unsigned, init: 1.0, doc: 'SMDV -> MV chemical gain; 29 cell pairs, mean count 13.6'}
  SMDV_SMDV: {sign: unsigned, init: 1.0, doc: 'SMDV -> SMDV chemical gain; 2 cell pairs, mean count 1.5'}
  SMDV_MD: {sign: unsigned, init: 1.0, doc: 'SMDV -> MD chemical gain; 2 cell pairs, mean count 3'}
  BAG_CEPV: {sign: excitatory, init: 1.0, doc: 'BAG -> CEPV chemical gain; 1 cell pairs, mean count 2'}
  BAG_AIB: {sign: excitatory, init: 1.0, doc: 'BAG -> AIB chemical gain; 1 cell pairs, mean count 2'}
  BAG_ADF: {sign: excitatory, init: 1.0, doc: 'BAG -> ADF chemical gain; 1 cell pairs, mean count 1'}
  BAG_AUA: {sign: excitatory, init: 1.0, doc: 'BAG -> AUA chemical gain; 1 cell pairs, mean count 2'}
  BAG_AIZ: {sign: excitatory, init: 1.0, doc: 'BAG -> AIZ chemical gain; 1 cell pairs, mean count 2'}
  BAG_RIG: {sign: excitatory, init: 1.0, doc: 'BAG -> RIG chemical gain; 3 cell pairs, mean count 6.67'}
  BAG_RIA: {sign: excitatory, init: 1.0, doc: 'BAG -> RIA chemical gain; 2 cell pairs, mean count 18'}
  BAG_URX: {sign: excitatory, init: 1.0, doc: 'BAG -> URX chemical gain; 1 cell pairs, mean count 1'}
  BAG_AVA: {sign: excitatory, init: 1.0, doc: 'BAG -> AVA chemical gain; 2 cell pairs, mean count 3.5'}
  BAG_AVE: {sign: excitatory, init: 1.0, doc: 'BAG -> AVE chemical gain; 3 cell pairs, mean count 5.67'}
  BAG_RIP: {sign: excitatory, init: 1.0, doc: 'BAG -> RIP chemical gain; 1 cell pairs, mean count 1'}
  BAG_BAG: {sign: excitatory, init: 1.0, doc: 'BAG -> BAG chemical gain; 2 cell pairs, mean count 2'}
  BAG_AIN: {sign: excitatory, init: 1.0, doc: 'BAG -> AIN chemical gain; 1 cell pairs, mean count 1'}
  BAG_RIB: {sign: excitatory, init: 1.0, doc: 'BAG -> RIB chemical gain; 3 cell pairs, mean count 14'}
  BAG_RID: {sign: excitatory, init: 1.0, doc: 'BAG -> RID chemical gain; 1 cell pairs, mean count 3'}
  BAG_URAV: {sign: excitatory, init: 1.0, doc: 'BAG -> URAV chemical gain; 1 cell pairs, mean count 1'}
  BAG_RIV: {sign: excitatory, init: 1.0, doc: 'BAG -> RIV chemical gain; 1 cell pairs, mean count 2'}
  URX_ADL: {sign: excitatory, init: 1.0, doc: 'URX -> ADL chemical gain; 1 cell pairs, mean count 3'}
  URX_AWB: {sign: excitatory, init: 1.0, doc: 'URX -> AWB chemical gain; 1 cell pairs, mean count 2'}
  URX_RIF: {sign: excitatory, init: 1.0, doc: 'URX -> RIF chemical gain; 1 cell pairs, mean count 3'}
  URX_SMBV: {sign: excitatory, init: 1.0, doc: 'URX -> SMBV chemical gain; 1 cell pairs, mean count 7'}
  URX_URB: {sign: excitatory, init: 1.0, doc: 'URX -> URB chemical gain; 1 cell pairs, mean count 8'}
  URX_RIP: {sign: excitatory, init: 1.0, doc: 'URX -> RIP chemical gain; 1 cell pairs, mean count 10'}
  URX_ALM: {sign: excitatory, init: 1.0, doc: 'URX -> ALM chemical gain; 1 cell pairs, mean count 1'}
  URX_RMDD: {sign: excitatory, init: 1.0, doc: 'URX -> RMDD chemical gain; 1 cell pairs, mean count 2'}
  URX_RMD: {sign: excitatory, init: 1.0, doc: 'URX -> RMD chemical gain; 1 cell pairs, mean count 8'}
  URX_SIAD: {sign: excitatory, init: 1.0, doc: 'URX -> SIAD chemical gain; 1 cell pairs, mean count 2'}
  URX_SIAV: {sign: excitatory, init: 1.0, doc: 'URX -> SIAV chemical gain; 1 cell pairs, mean count 4'}
  RIH_RIP: {sign: excitatory, init: 1.0, doc: 'RIH -> RIP chemical gain; 2 cell pairs, mean count 12.5'}
  RIH_CEPV: {sign: excitatory, init: 1.0, doc: 'RIH -> CEPV chemical gain; 2 cell pairs, mean count 4.5'}
  RIH_AIY: {sign: excitatory, init: 1.0, doc: 'RIH -> AIY chemical gain; 2 cell pairs, mean count 3.5'}
  RIH_AIZ: {sign: excitatory, init: 1.0, doc: 'RIH -> AIZ chemical gain; 2 cell pairs, mean count 15.5'}
  RIH_RIB: {sign: excitatory, init: 1.0, doc: 'RIH -> RIB chemical gain; 2 cell pairs, mean count 16.5'}
  RIH_RIA: {sign: excitatory, init: 1.0, doc: 'RIH -> RIA chemical gain; 2 cell pairs, mean count 35'}
  RIH_CEPD: {sign: excitatory, init: 1.0, doc: 'RIH -> CEPD chemical gain; 1 cell pairs, mean count 6'}
  RIH_ADF: {sign: excitatory, init: 1.0, doc: 'RIH -> ADF chemical gain; 1 cell pairs, mean count 3'}
  RIH_AUA: {sign: excitatory, init: 1.0, doc: 'RIH -> AUA chemical gain; 1 cell pairs, mean count 2'}
  RIH_URYV: {sign: excitatory, init: 1.0, doc: 'RIH -> URYV chemical gain; 1 cell pairs, mean count 4'}
  RIH_OLQV: {sign: excitatory, init: 1.0, doc: 'RIH -> OLQV chemical gain; 2 cell pairs, mean count 10'}
  RIH_IL2: {sign: excitatory, init: 1.0, doc: 'RIH -> IL2 chemical gain; 2 cell pairs, mean count 2.5'}
  RIH_BAG: {sign: excitatory, init: 1.0, doc: 'RIH -> BAG chemical gain; 2 cell pairs, mean count 3.5'}
  RIH_URAV: {sign: excitatory, init: 1.0, doc: 'RIH -> URAV chemical gain; 1 cell pairs, mean count 1'}
  RIH_RME: {sign: excitatory, init: 1.0, doc: 'RIH -> RME chemical gain; 1 cell pairs, mean count 6'}
  RIH_OLQD: {sign: excitatory, init: 1.0, doc: 'RIH -> OLQD chemical gain; 2 cell pairs, mean count 9'}
  RIH_RMEV: {sign: excitatory, init: 1.0, doc: 'RIH -> RMEV chemical gain; 1 cell pairs, mean count 10'}
  RIH_IL2V: {sign: excitatory, init: 1.0, doc: 'RIH -> IL2V chemical gain; 2 cell pairs, mean count 4.5'}
  ADA_ASH: {sign: excitatory, init: 1.0, doc: 'ADA -> ASH chemical gain; 1 cell pairs, mean count 2'}
  ADA_RIF: {sign: excitatory, init: 1.0, doc: 'ADA -> RIF chemical gain; 1 cell pairs, mean count 1'}
  ADA_RIV: {sign: excitatory, init: 1.0, doc: 'ADA -> RIV chemical gain; 1 cell pairs, mean count 5'}
  ADA_PVR: {sign: excitatory, init: 1.0, doc: 'ADA -> PVR chemical gain; 1 cell pairs, mean count 6'}
  ADA_URYD: {sign: excitatory, init: 1.0, doc: 'ADA -> URYD chemical gain; 1 cell pairs, mean count 2'}
  AVH_ASH: {sign: unsigned, init: 1.0, doc: 'AVH -> ASH chemical gain; 1 cell pairs, mean count 1'}
  AVH_PVQ: {sign: unsigned, init: 1.0, doc: 'AVH -> PVQ chemical gain; 1 cell pairs, mean count 3'}
  AVH_ADF: {sign: unsigned, init: 1.0, doc: 'AVH -> ADF chemical gain; 1 cell pairs, mean count 5'}
  AVH_RIF: {sign: unsigned, init: 1.0, doc: 'AVH -> RIF chemical gain; 1 cell pairs, mean count 1'}
  AVH_BDU: {sign: unsigned, init: 1.0, doc: 'AVH -> BDU chemical gain; 1 cell pairs, mean count 1'}
  AVH_DD: {sign: unsigned, init: 1.0, doc: 'AVH -> DD chemical gain; 1 cell pairs, mean count 1'}
  AVH_RIM: {sign: unsigned, init: 1.0, doc: 'AVH -> RIM chemical gain; 1 cell pairs, mean count 1'}
  AVH_SABD: {sign: unsigned, init: 1.0, doc: 'AVH -> SABD chemical gain; 1 cell pairs, mean count 1'}
  AVH_VD: {sign: unsigned, init: 1.0, doc: 'AVH -> VD chemical gain; 1 cell pairs, mean count 1'}
  PVP_ASH: {sign: excitatory, init: 1.0, doc: 'PVP -> ASH chemical gain; 1 cell pairs, mean count 2'}
  PVP_HSN: {sign: excitatory, init: 1.0, doc: 'PVP -> HSN chemical gain; 1 cell pairs, mean count 2'}
  PVP_PVQ: {sign: excitatory, init: 1.0, doc: 'PVP -> PVQ chemical gain; 1 cell pairs, mean count 1'}
  PVP_ADF: {sign: excitatory, init: 1.0, doc: 'PVP -> ADF chemical gain; 1 cell pairs, mean count 2'}
  PVP_RIG: {sign: excitatory, init: 1.0, doc: 'PVP -> RIG chemical gain; 2 cell pairs, mean count 2.5'}
  PVP_AVB: {sign: excitatory, init: 1.0, doc: 'PVP -> AVB chemical gain; 4 cell pairs, mean count 11'}
  PVP_RIA: {sign: excitatory, init: 1.0, doc: 'PVP -> RIA chemical gain; 1 cell pairs, mean count 2'}
  PVP_URX: {sign: excitatory, init: 1.0, doc: 'PVP -> URX chemical gain; 1 cell pairs, mean count 1'}
  PVP_AVH: {sign: excitatory, init: 1.0, doc: 'PVP -> AVH chemical gain; 2 cell pairs, mean count 3'}
  PVP_AVA: {sign: excitatory, init: 1.0, doc: 'PVP -> AVA chemical gain; 4 cell pairs, mean count 3.25'}
  PVP_PVC: {sign: excitatory, init: 1.0, doc: 'PVP -> PVC chemical gain; 4 cell pairs, mean count 7.75'}
  PVP_AVJ: {sign: excitatory, init: 1.0, doc: 'PVP -> AVJ chemical gain; 1 cell pairs, mean count 2'}
  PVP_AQR: {sign: excitatory, init: 1.0, doc: 'PVP -> AQR chemical gain; 2 cell pairs, mean count 6.5'}
  PVP_AVG: {sign: excitatory, init: 1.0, doc: 'PVP -> AVG chemical gain; 1 cell pairs, mean count 1'}
  PVP_MV: {sign: excitatory, init: 1.0, doc: 'PVP -> MV chemical gain; 3 cell pairs, mean count 1.33'}
  PVP_RIM: {sign: excitatory, init: 1.0, doc: 'PVP -> RIM chemical gain; 1 cell pairs, mean count 1'}
  PVP_AVL: {sign: excitatory, init: 1.0, doc: 'PVP -> AVL chemical gain; 1 cell pairs, mean count 4'}
  PVP_DVC: {sign: excitatory, init: 1.0, doc: 'PVP -> DVC chemical gain; 1 cell pairs, mean count 3'}
  PVP_DD: {sign: excitatory, init: 1.0, doc: 'PVP -> DD chemical gain; 1 cell pairs, mean count 1'}
  SMBD_SMBD: {sign: excitatory, init: 1.0, doc: 'SMBD -> SMBD chemical gain; 1 cell pairs, mean count 3'}
  SMBD_RIV: {sign: excitatory, init: 1.0, doc: 'SMBD -> RIV chemical gain; 1 cell pairs, mean count 1'}
  SMBD_AVA: {sign: excitatory, init: 1.0, doc: 'SMBD -> AVA chemical gain; 1 cell pairs, mean count 1'}
  SMBV_CEPV: {sign: excitatory, init: 1.0, doc: 'SMBV -> CEPV chemical gain; 1 cell pairs, mean count 8'}
  SMBV_ADL: {sign: excitatory, init: 1.0, doc: 'SMBV -> ADL chemical gain; 1 cell pairs, mean count 2'}
  SMBV_RIA: {sign: excitatory, init: 1.0, doc: 'SMBV -> RIA chemical gain; 1 cell pairs, mean count 1'}
  SMBV_RMG: {sign: excitatory, init: 1.0, doc: 'SMBV -> RMG chemical gain; 1 cell pairs, mean count 3'}
  SMBV_RMD: {sign: excitatory, init: 1.0, doc: 'SMBV -> RMD chemical gain; 2 cell pairs, mean count 2.5'}
  SMBV_PVR: {sign: excitatory, init: 1.0, doc: 'SMBV -> PVR chemical gain; 1 cell pairs, mean count 2'}
  SMBV_MD: {sign: excitatory, init: 1.0, doc: 'SMBV -> MD chemical gain; 1 cell pairs, mean count 1'}
  AVA_RIA: {sign: excitatory, init: 1.0, doc: 'AVA -> RIA chemical gain; 1 cell pairs, mean count 3'}
  AVA_AVB: {sign: excitatory, init: 1.0, doc: 'AVA -> AVB chemical gain; 3 cell pairs, mean count 3'}
  AVA_AVD: {sign: excitatory, init: 1.0, doc: 'AVA -> AVD chemical gain; 4 cell pairs, mean count 3.5'}
  AVA_AVA: {sign: excitatory, init: 1.0, doc: 'AVA -> AVA chemical gain; 2 cell pairs, mean count 9.5'}
  AVA_AVE: {sign: excitatory, init: 1.0, doc: 'AVA -> AVE chemical gain; 4 cell pairs, mean count 2'}
  AVA_PVC: {sign: excitatory, init: 1.0, doc: 'AVA -> PVC chemical gain; 4 cell pairs, mean count 19.2'}
  AVA_LUA: {sign: excitatory, init: 1.0, doc: 'AVA -> LUA chemical gain; 4 cell pairs, mean count 7'}
  AVA_PVN: {sign: excitatory, init: 1.0, doc: 'AVA -> PVN chemical gain; 1 cell pairs, mean count 1'}
  AVA_DA: {sign: excitatory, init: 1.0, doc: 'AVA -> DA chemical gain; 18 cell pairs, mean count 7.61'}
  AVA_DB: {sign: excitatory, init: 1.0, doc: 'AVA -> DB chemical gain; 5 cell pairs, mean count 2'}
  AVA_AS: {sign: excitatory, init: 1.0, doc: 'AVA -> AS chemical gain; 16 cell pairs, mean count 5.06'}
  AVA_VA: {sign: excitatory, init: 1.0, doc: 'AVA -> VA chemical gain; 22 cell pairs, mean count 6.59'}
  AVA_SABV: {sign: excitatory, init: 1.0, doc: 'AVA -> SABV chemical gain; 2 cell pairs, mean count 2'}
  IL2_RIC: {sign: excitatory, init: 1.0, doc: 'IL2 -> RIC chemical gain; 1 cell pairs, mean count 1'}
  AIM_CEPD: {sign: excitatory, init: 1.0, doc: 'AIM -> CEPD chemical gain; 1 cell pairs, mean count 3'}
  AIM_PVQ: {sign: excitatory, init: 1.0, doc: 'AIM -> PVQ chemical gain; 1 cell pairs, mean count 1'}
  AIM_SMBV: {sign: excitatory, init: 1.0, doc: 'AIM -> SMBV chemical gain; 1 cell pairs, mean count 4'}
  AIM_RID: {sign: excitatory, init: 1.0, doc: 'AIM -> RID chemical gain; 1 cell pairs, mean count 2'}
  AIM_ALM: {sign: excitatory, init: 1.0, doc: 'AIM -> ALM chemical gain; 1 cell pairs, mean count 1'}
  AVF_PVQ: {sign: unsigned, init: 1.0, doc: 'AVF -> PVQ chemical gain; 3 cell pairs, mean count 1.33'}
  AVF_HSN: {sign: unsigned, init: 1.0, doc: 'AVF -> HSN chemical gain; 4 cell pairs, mean count 3'}
  AVF_RIF: {sign: unsigned, init: 1.0, doc: 'AVF -> RIF chemical gain; 2 cell pairs, mean count 1'}
  AVF_AVH: {sign: unsigned, init: 1.0, doc: 'AVF -> AVH chemical gain; 4 cell pairs, mean count 2.75'}
  AVF_AVB: {sign: unsigned, init: 1.0, doc: 'AVF -> AVB chemical gain; 4 cell pairs, mean count 4.25'}
  AVF_SMBV: {sign: unsigned, init: 1.0, doc: 'AVF -> SMBV chemical gain; 1 cell pairs, mean count 1'}
  AVF_AIM: {sign: unsigned, init: 1.0, doc: 'AVF -> AIM chemical gain; 2 cell pairs, mean count 1'}
  AVF_AVJ: {sign: unsigned, init: 1.0, doc: 'AVF -> AVJ chemical gain; 3 cell pairs, mean count 2.67'}
  AVF_PVN: {sign: unsigned, init: 1.0, doc: 'AVF -> PVN chemical gain; 1 cell pairs, mean count 1'}
  AVF_AVG: {sign: unsigned, init: 1.0, doc: 'AVF -> AVG chemical gain; 2 cell pairs, mean count 3'}
  AVF_PDE: {sign: unsigned, init: 1.0, doc: 'AVF -> PDE chemical gain; 1 cell pairs, mean count 1'}
  AVF_VB: {sign: unsigned, init: 1.0, doc: 'AVF -> VB chemical gain; 2 cell pairs, mean count 2'}
  AVF_AVL: {sign: unsigned, init: 1.0, doc: 'AVF -> AVL chemical gain; 1 cell pairs, mean count 5'}
  AVF_AVF: {sign: unsigned, init: 1.0, doc: 'AVF -> AVF chemical gain; 2 cell pairs, mean count 9.5'}
  AVF_DVB: {sign: unsigned, init: 1.0, doc: 'AVF -> DVB chemical gain; 1 cell pairs, mean count 1'}
  AVF_AS: {sign: unsigned, init: 1.0, doc: 'AVF -> AS chemical gain; 1 cell pairs, mean count 1'}
  AVF_MV: {sign: unsigned, init: 1.0, doc: 'AVF -> MV chemical gain; 8 cell pairs, mean count 1.12'}
  AVF_VC: {sign: unsigned, init: 1.0, doc: 'AVF -> VC chemical gain; 1 cell pairs, mean count 1'}
  AVD_AVA: {sign: excitatory, init: 1.0, doc: 'AVD -> AVA chemical gain; 4 cell pairs, mean count 41.8'}
  AVD_AVD: {sign: excitatory, init: 1.0, doc: 'AVD -> AVD chemical gain; 2 cell pairs, mean count 4'}
  AVD_PVC: {sign: excitatory, init: 1.0, doc: 'AVD -> PVC chemical gain; 2 cell pairs, mean count 1.5'}
  AVD_AVJ: {sign: excitatory, init: 1.0, doc: 'AVD -> AVJ chemical gain; 2 cell pairs, mean count 1'}
  AVD_AVE: {sign: excitatory, init: 1.0, doc: 'AVD -> AVE chemical gain; 2 cell pairs, mean count 3.5'}
  AVD_DA: {sign: excitatory, init: 1.0, doc: 'AVD -> DA chemical gain; 14 cell pairs, mean count 3'}
  AVD_AS: {sign: excitatory, init: 1.0, doc: 'AVD -> AS chemical gain; 5 cell pairs, mean count 2.4'}
  AVD_VA: {sign: excitatory, init: 1.0, doc: 'AVD -> VA chemical gain; 9 cell pairs, mean count 1.78'}
  AVD_SABD: {sign: excitatory, init: 1.0, doc: 'AVD -> SABD chemical gain; 2 cell pairs, mean count 3'}
  AVD_LUA: {sign: excitatory, init: 1.0, doc: 'AVD -> LUA chemical gain; 2 cell pairs, mean count 2.5'}
  AVD_DVC: {sign: excitatory, init: 1.0, doc: 'AVD -> DVC chemical gain; 2 cell pairs, mean count 3'}
  AVD_SABV: {sign: excitatory, init: 1.0, doc: 'AVD -> SABV chemical gain; 4 cell pairs, mean count 3.25'}
  AVD_ALA: {sign: excitatory, init: 1.0, doc: 'AVD -> ALA chemical gain; 1 cell pairs, mean count 1'}
  AVD_AVB: {sign: excitatory, init: 1.0, doc: 'AVD -> AVB chemical gain; 1 cell pairs, mean count 1'}
  AVD_PQR: {sign: excitatory, init: 1.0, doc: 'AVD -> PQR chemical gain; 1 cell pairs, mean count 3'}
  AVD_DB: {sign: excitatory, init: 1.0, doc: 'AVD -> DB chemical gain; 2 cell pairs, mean count 1'}
  RIM_RIB: {sign: unsigned, init: 1.0, doc: 'RIM -> RIB chemical gain; 2 cell pairs, mean count 6.5'}
  RIM_AIB: {sign: unsigned, init: 1.0, doc: 'RIM -> AIB chemical gain; 3 cell pairs, mean count 12.7'}
  RIM_SAAV: {sign: unsigned, init: 1.0, doc: 'RIM -> SAAV chemical gain; 4 cell pairs, mean count 9.75'}
  RIM_RIA: {sign: unsigned, init: 1.0, doc: 'RIM -> RIA chemical gain; 1 cell pairs, mean count 3'}
  RIM_RMF: {sign: unsigned, init: 1.0, doc: 'RIM -> RMF chemical gain; 4 cell pairs, mean count 3'}
  RIM_AVB: {sign: unsigned, init: 1.0, doc: 'RIM -> AVB chemical gain; 4 cell pairs, mean count 10.2'}
  RIM_SMDV: {sign: unsigned, init: 1.0, doc: 'RIM -> SMDV chemical gain; 3 cell pairs, mean count 5.33'}
  RIM_AVA: {sign: unsigned, init: 1.0, doc: 'RIM -> AVA chemical gain; 3 cell pairs, mean count 5.33'}
  RIM_RIM: {sign: unsigned, init: 1.0, doc: 'RIM -> RIM chemical gain; 3 cell pairs, mean count 5.67'}
  RIM_AVE: {sign: unsigned, init: 1.0, doc: 'RIM -> AVE chemical gain; 1 cell pairs, mean count 5'}
  RIM_RIC: {sign: unsigned, init: 1.0, doc: 'RIM -> RIC chemical gain; 1 cell pairs, mean count 1'}
  RIM_RMD: {sign: unsigned, init: 1.0, doc: 'RIM -> RMD chemical gain; 4 cell pairs, mean count 14.2'}
  RIM_SMDD: {sign: unsigned, init: 1.0, doc: 'RIM -> SMDD chemical gain; 4 cell pairs, mean count 12'}
  RIM_SAAD: {sign: unsigned, init: 1.0, doc: 'RIM -> SAAD chemical gain; 2 cell pairs, mean count 2.5'}
  RIM_VB: {sign: unsigned, init: 1.0, doc: 'RIM -> VB chemical gain; 2 cell pairs, mean count 5'}
  RIM_MD: {sign: unsigned, init: 1.0, doc: 'RIM -> MD chemical gain; 2 cell pairs, mean count 10.5'}
  RIM_MV: {sign: unsigned, init: 1.0, doc: 'RIM -> MV chemical gain; 2 cell pairs, mean count 3.5'}
  RIM_AVK: {sign: unsigned, init: 1.0, doc: 'RIM -> AVK chemical gain; 2 cell pairs, mean count 1'}
  AVA_RIG: {sign: excitatory, init: 1.0, doc: 'AVA -> RIG chemical gain; 1 cell pairs, mean count 1'}
  AVA_SAAV: {sign: excitatory, init: 1.0, doc: 'AVA -> SAAV chemical gain; 1 cell pairs, mean count 6'}
  AVA_PDE: {sign: excitatory, init: 1.0, doc: 'AVA -> PDE chemical gain; 2 cell pairs, mean count 3'}
  AVA_SMDV: {sign: excitatory, init: 1.0, doc: 'AVA -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  RMG_ASH: {sign: unsigned, init: 1.0, doc: 'RMG -> ASH chemical gain; 2 cell pairs, mean count 1'}
  RMG_RIR: {sign: unsigned, init: 1.0, doc: 'RMG -> RIR chemical gain; 1 cell pairs, mean count 1'}
  RMG_RIG: {sign: unsigned, init: 1.0, doc: 'RMG -> RIG chemical gain; 1 cell pairs, mean count 2'}
  RMG_AVB: {sign: unsigned, init: 1.0, doc: 'RMG -> AVB chemical gain; 3 cell pairs, mean count 2.67'}
  RMG_AIM: {sign: unsigned, init: 1.0, doc: 'RMG -> AIM chemical gain; 2 cell pairs, mean count 2.5'}
  RMG_IL2: {sign: unsigned, init: 1.0, doc: 'RMG -> IL2 chemical gain; 1 cell pairs, mean count 2'}
  RMG_OLL: {sign: unsigned, init: 1.0, doc: 'RMG -> OLL chemical gain; 1 cell pairs, mean count 1'}
  RMG_URX: {sign: unsigned, init: 1.0, doc: 'RMG -> URX chemical gain; 2 cell pairs, mean count 3'}
  RMG_ADA: {sign: unsigned, init: 1.0, doc: 'RMG -> ADA chemical gain; 2 cell pairs, mean count 3'}
  RMG_SMBV: {sign: unsigned, init: 1.0, doc: 'RMG -> SMBV chemical gain; 2 cell pairs, mean count 1.5'}
  RMG_AVA: {sign: unsigned, init: 1.0, doc: 'RMG -> AVA chemical gain; 2 cell pairs, mean count 2'}
  RMG_AVD: {sign: unsigned, init: 1.0, doc: 'RMG -> AVD chemical gain; 1 cell pairs, mean count 2'}
  RMG_AVE: {sign: unsigned, init: 1.0, doc: 'RMG -> AVE chemical gain; 2 cell pairs, mean count 4'}
  RMG_AVJ: {sign: unsigned, init: 1.0, doc: 'RMG -> AVJ chemical gain; 1 cell pairs, mean count 4'}
  RMG_ALM: {sign: unsigned, init: 1.0, doc: 'RMG -> ALM chemical gain; 1 cell pairs, mean count 1'}
  RMG_RMDD: {sign: unsigned, init: 1.0, doc: 'RMG -> RMDD chemical gain; 2 cell pairs, mean count 1'}
  RMG_RMD: {sign: unsigned, init: 1.0, doc: 'RMG -> RMD chemical gain; 4 cell pairs, mean count 11.2'}
  RMG_SIAD: {sign: unsigned, init: 1.0, doc: 'RMG -> SIAD chemical gain; 3 cell pairs, mean count 1.67'}
  RMG_SIAV: {sign: unsigned, init: 1.0, doc: 'RMG -> SIAV chemical gain; 2 cell pairs, mean count 3'}
  RMG_ALN: {sign: unsigned, init: 1.0, doc: 'RMG -> ALN chemical gain; 1 cell pairs, mean count 4'}
  RMG_ADE: {sign: unsigned, init: 1.0, doc: 'RMG -> ADE chemical gain; 1 cell pairs, mean count 2'}
  RMG_SAAV: {sign: unsigned, init: 1.0, doc: 'RMG -> SAAV chemical gain; 1 cell pairs, mean count 1'}
  RMG_SAAD: {sign: unsigned, init: 1.0, doc: 'RMG -> SAAD chemical gain; 2 cell pairs, mean count 2'}
  RMG_RMDV: {sign: unsigned, init: 1.0, doc: 'RMG -> RMDV chemical gain; 2 cell pairs, mean count 19'}
  RMG_MD: {sign: unsigned, init: 1.0, doc: 'RMG -> MD chemical gain; 3 cell pairs, mean count 3.67'}
  RMG_MV: {sign: unsigned, init: 1.0, doc: 'RMG -> MV chemical gain; 2 cell pairs, mean count 2'}
  RMG_SIBD: {sign: unsigned, init: 1.0, doc: 'RMG -> SIBD chemical gain; 2 cell pairs, mean count 1.5'}
  AVE_CEPD: {sign: excitatory, init: 1.0, doc: 'AVE -> CEPD chemical gain; 1 cell pairs, mean count 1'}
  AVE_AIZ: {sign: excitatory, init: 1.0, doc: 'AVE -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  AVE_URX: {sign: excitatory, init: 1.0, doc: 'AVE -> URX chemical gain; 1 cell pairs, mean count 1'}
  AVE_AVA: {sign: excitatory, init: 1.0, doc: 'AVE -> AVA chemical gain; 4 cell pairs, mean count 16.8'}
  AVE_AVD: {sign: excitatory, init: 1.0, doc: 'AVE -> AVD chemical gain; 3 cell pairs, mean count 4.33'}
  AVE_RMG: {sign: excitatory, init: 1.0, doc: 'AVE -> RMG chemical gain; 2 cell pairs, mean count 1.5'}
  AVE_AVE: {sign: excitatory, init: 1.0, doc: 'AVE -> AVE chemical gain; 1 cell pairs, mean count 3'}
  AVE_DA: {sign: excitatory, init: 1.0, doc: 'AVE -> DA chemical gain; 7 cell pairs, mean count 6.29'}
  AVE_VA: {sign: excitatory, init: 1.0, doc: 'AVE -> VA chemical gain; 7 cell pairs, mean count 3.71'}
  AVE_RIM: {sign: excitatory, init: 1.0, doc: 'AVE -> RIM chemical gain; 1 cell pairs, mean count 1'}
  AVE_SABD: {sign: excitatory, init: 1.0, doc: 'AVE -> SABD chemical gain; 2 cell pairs, mean count 9.5'}
  AVE_DB: {sign: excitatory, init: 1.0, doc: 'AVE -> DB chemical gain; 3 cell pairs, mean count 1'}
  AVE_OLL: {sign: excitatory, init: 1.0, doc: 'AVE -> OLL chemical gain; 1 cell pairs, mean count 1'}
  AVE_SABV: {sign: excitatory, init: 1.0, doc: 'AVE -> SABV chemical gain; 4 cell pairs, mean count 12.8'}
  AVE_AS: {sign: excitatory, init: 1.0, doc: 'AVE -> AS chemical gain; 5 cell pairs, mean count 3.2'}
  PVC_ASH: {sign: excitatory, init: 1.0, doc: 'PVC -> ASH chemical gain; 1 cell pairs, mean count 2'}
  PVC_ADL: {sign: excitatory, init: 1.0, doc: 'PVC -> ADL chemical gain; 1 cell pairs, mean count 2'}
  PVC_AVB: {sign: excitatory, init: 1.0, doc: 'PVC -> AVB chemical gain; 4 cell pairs, mean count 17.2'}
  PVC_SMBV: {sign: excitatory, init: 1.0, doc: 'PVC -> SMBV chemical gain; 1 cell pairs, mean count 3'}
  PVC_AVA: {sign: excitatory, init: 1.0, doc: 'PVC -> AVA chemical gain; 4 cell pairs, mean count 6.75'}
  PVC_AVD: {sign: excitatory, init: 1.0, doc: 'PVC -> AVD chemical gain; 4 cell pairs, mean count 10'}
  PVC_AVE: {sign: excitatory, init: 1.0, doc: 'PVC -> AVE chemical gain; 4 cell pairs, mean count 5.25'}
  PVC_PVC: {sign: excitatory, init: 1.0, doc: 'PVC -> PVC chemical gain; 3 cell pairs, mean count 5.33'}
  PVC_AVJ: {sign: excitatory, init: 1.0, doc: 'PVC -> AVJ chemical gain; 2 cell pairs, mean count 2.5'}
  PVC_SIBV: {sign: excitatory, init: 1.0, doc: 'PVC -> SIBV chemical gain; 2 cell pairs, mean count 8.5'}
  PVC_RID: {sign: excitatory, init: 1.0, doc: 'PVC -> RID chemical gain; 2 cell pairs, mean count 15.5'}
  PVC_DVA: {sign: excitatory, init: 1.0, doc: 'PVC -> DVA chemical gain; 2 cell pairs, mean count 3.5'}
  PVC_RIS: {sign: excitatory, init: 1.0, doc: 'PVC -> RIS chemical gain; 1 cell pairs, mean count 2'}
  PVC_AVG: {sign: excitatory, init: 1.0, doc: 'PVC -> AVG chemical gain; 1 cell pairs, mean count 2'}
  PVC_DA: {sign: excitatory, init: 1.0, doc: 'PVC -> DA chemical gain; 6 cell pairs, mean count 1.33'}
  PVC_DB: {sign: excitatory, init: 1.0, doc: 'PVC -> DB chemical gain; 10 cell pairs, mean count 3.9'}
  PVC_PDE: {sign: excitatory, init: 1.0, doc: 'PVC -> PDE chemical gain; 2 cell pairs, mean count 1'}
  PVC_VB: {sign: excitatory, init: 1.0, doc: 'PVC -> VB chemical gain; 11 cell pairs, mean count 1.82'}
  PVC_SIBD: {sign: excitatory, init: 1.0, doc: 'PVC -> SIBD chemical gain; 1 cell pairs, mean count 2'}
  PVC_AS: {sign: excitatory, init: 1.0, doc: 'PVC -> AS chemical gain; 2 cell pairs, mean count 1'}
  OLQV_AVA: {sign: excitatory, init: 1.0, doc: 'OLQV -> AVA chemical gain; 1 cell pairs, mean count 1'}
  OLQV_IL2: {sign: excitatory, init: 1.0, doc: 'OLQV -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  OLQV_AVD: {sign: excitatory, init: 1.0, doc: 'OLQV -> AVD chemical gain; 1 cell pairs, mean count 1'}
  OLQV_SIAV: {sign: excitatory, init: 1.0, doc: 'OLQV -> SIAV chemical gain; 1 cell pairs, mean count 9'}
  AVJ_ASH: {sign: inhibitory, init: -1.0, doc: 'AVJ -> ASH chemical gain; 1 cell pairs, mean count 1'}
  AVJ_RIF: {sign: inhibitory, init: -1.0, doc: 'AVJ -> RIF chemical gain; 1 cell pairs, mean count 1'}
  AVJ_AVB: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVB chemical gain; 4 cell pairs, mean count 5.75'}
  AVJ_AVH: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVH chemical gain; 1 cell pairs, mean count 3'}
  AVJ_AVD: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVD chemical gain; 3 cell pairs, mean count 3'}
  AVJ_AVA: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVA chemical gain; 3 cell pairs, mean count 3.33'}
  AVJ_PVC: {sign: inhibitory, init: -1.0, doc: 'AVJ -> PVC chemical gain; 4 cell pairs, mean count 4.5'}
  AVJ_AVJ: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVJ chemical gain; 2 cell pairs, mean count 1'}
  AVJ_AIN: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AIN chemical gain; 1 cell pairs, mean count 1'}
  AVJ_AVE: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVE chemical gain; 2 cell pairs, mean count 2'}
  AVJ_RIS: {sign: inhibitory, init: -1.0, doc: 'AVJ -> RIS chemical gain; 1 cell pairs, mean count 1'}
  AVJ_PVN: {sign: inhibitory, init: -1.0, doc: 'AVJ -> PVN chemical gain; 1 cell pairs, mean count 4'}
  AVJ_SABD: {sign: inhibitory, init: -1.0, doc: 'AVJ -> SABD chemical gain; 1 cell pairs, mean count 1'}
  AVJ_PVQ: {sign: inhibitory, init: -1.0, doc: 'AVJ -> PVQ chemical gain; 1 cell pairs, mean count 1'}
  AVJ_RID: {sign: inhibitory, init: -1.0, doc: 'AVJ -> RID chemical gain; 1 cell pairs, mean count 2'}
  AVJ_ALM: {sign: inhibitory, init: -1.0, doc: 'AVJ -> ALM chemical gain; 1 cell pairs, mean count 3'}
  AVJ_AVM: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVM chemical gain; 1 cell pairs, mean count 1'}
  AVJ_FLP: {sign: inhibitory, init: -1.0, doc: 'AVJ -> FLP chemical gain; 1 cell pairs, mean count 2'}
  AVJ_AVF: {sign: inhibitory, init: -1.0, doc: 'AVJ -> AVF chemical gain; 1 cell pairs, mean count 1'}
  AVJ_SABV: {sign: inhibitory, init: -1.0, doc: 'AVJ -> SABV chemical gain; 1 cell pairs, mean count 3'}
  URB_CEPV: {sign: excitatory, init: 1.0, doc: 'URB -> CEPV chemical gain; 1 cell pairs, mean count 4'}
  URB_ADL: {sign: excitatory, init: 1.0, doc: 'URB -> ADL chemical gain; 1 cell pairs, mean count 2'}
  URB_SMBD: {sign: excitatory, init: 1.0, doc: 'URB -> SMBD chemical gain; 2 cell pairs, mean count 3.5'}
  URB_AVB: {sign: excitatory, init: 1.0, doc: 'URB -> AVB chemical gain; 2 cell pairs, mean count 1'}
  URB_IL2: {sign: excitatory, init: 1.0, doc: 'URB -> IL2 chemical gain; 1 cell pairs, mean count 3'}
  URB_OLL: {sign: excitatory, init: 1.0, doc: 'URB -> OLL chemical gain; 2 cell pairs, mean count 1'}
  URB_URX: {sign: excitatory, init: 1.0, doc: 'URB -> URX chemical gain; 2 cell pairs, mean count 21'}
  URB_ADA: {sign: excitatory, init: 1.0, doc: 'URB -> ADA chemical gain; 2 cell pairs, mean count 4'}
  URB_SMBV: {sign: excitatory, init: 1.0, doc: 'URB -> SMBV chemical gain; 1 cell pairs, mean count 1'}
  URB_AVD: {sign: excitatory, init: 1.0, doc: 'URB -> AVD chemical gain; 1 cell pairs, mean count 1'}
  URB_RMG: {sign: excitatory, init: 1.0, doc: 'URB -> RMG chemical gain; 1 cell pairs, mean count 8'}
  URB_RIC: {sign: excitatory, init: 1.0, doc: 'URB -> RIC chemical gain; 4 cell pairs, mean count 1'}
  URB_CEPD: {sign: excitatory, init: 1.0, doc: 'URB -> CEPD chemical gain; 2 cell pairs, mean count 1.5'}
  URB_RMD: {sign: excitatory, init: 1.0, doc: 'URB -> RMD chemical gain; 2 cell pairs, mean count 1'}
  URB_SIAD: {sign: excitatory, init: 1.0, doc: 'URB -> SIAD chemical gain; 2 cell pairs, mean count 2.5'}
  URB_SIAV: {sign: excitatory, init: 1.0, doc: 'URB -> SIAV chemical gain; 2 cell pairs, mean count 2.5'}
  URB_ADE: {sign: excitatory, init: 1.0, doc: 'URB -> ADE chemical gain; 1 cell pairs, mean count 1'}
  URB_SIBD: {sign: excitatory, init: 1.0, doc: 'URB -> SIBD chemical gain; 1 cell pairs, mean count 2'}
  URB_IL1: {sign: excitatory, init: 1.0, doc: 'URB -> IL1 chemical gain; 2 cell pairs, mean count 7.5'}
  URB_OLQD: {sign: excitatory, init: 1.0, doc: 'URB -> OLQD chemical gain; 1 cell pairs, mean count 2'}
  URB_IL1D: {sign: excitatory, init: 1.0, doc: 'URB -> IL1D chemical gain; 1 cell pairs, mean count 2'}
  URB_SIBV: {sign: excitatory, init: 1.0, doc: 'URB -> SIBV chemical gain; 1 cell pairs, mean count 2'}
  RIC_SAAV: {sign: excitatory, init: 1.0, doc: 'RIC -> SAAV chemical gain; 1 cell pairs, mean count 2'}
  RIC_ADL: {sign: excitatory, init: 1.0, doc: 'RIC -> ADL chemical gain; 1 cell pairs, mean count 2'}
  RIC_CEPD: {sign: excitatory, init: 1.0, doc: 'RIC -> CEPD chemical gain; 3 cell pairs, mean count 1'}
  RIC_ADA: {sign: excitatory, init: 1.0, doc: 'RIC -> ADA chemical gain; 3 cell pairs, mean count 3.33'}
  RIC_SMBD: {sign: excitatory, init: 1.0, doc: 'RIC -> SMBD chemical gain; 3 cell pairs, mean count 3'}
  RIC_AVA: {sign: excitatory, init: 1.0, doc: 'RIC -> AVA chemical gain; 4 cell pairs, mean count 15.2'}
  RIC_RIM: {sign: excitatory, init: 1.0, doc: 'RIC -> RIM chemical gain; 4 cell pairs, mean count 5'}
  RIC_OLQV: {sign: excitatory, init: 1.0, doc: 'RIC -> OLQV chemical gain; 1 cell pairs, mean count 1'}
  RIC_URB: {sign: excitatory, init: 1.0, doc: 'RIC -> URB chemical gain; 2 cell pairs, mean count 2'}
  RIC_RIC: {sign: excitatory, init: 1.0, doc: 'RIC -> RIC chemical gain; 2 cell pairs, mean count 2.5'}
  RIC_RIV: {sign: excitatory, init: 1.0, doc: 'RIC -> RIV chemical gain; 2 cell pairs, mean count 2.5'}
  RIC_SMDD: {sign: excitatory, init: 1.0, doc: 'RIC -> SMDD chemical gain; 4 cell pairs, mean count 9.25'}
  RIC_CEPV: {sign: excitatory, init: 1.0, doc: 'RIC -> CEPV chemical gain; 1 cell pairs, mean count 2'}
  RIC_SMDV: {sign: excitatory, init: 1.0, doc: 'RIC -> SMDV chemical gain; 3 cell pairs, mean count 3.33'}
  RIC_RMF: {sign: excitatory, init: 1.0, doc: 'RIC -> RMF chemical gain; 2 cell pairs, mean count 1.5'}
  RIC_AIZ: {sign: excitatory, init: 1.0, doc: 'RIC -> AIZ chemical gain; 1 cell pairs, mean count 6'}
  RIC_AIB: {sign: excitatory, init: 1.0, doc: 'RIC -> AIB chemical gain; 2 cell pairs, mean count 2'}
  RIC_RMG: {sign: excitatory, init: 1.0, doc: 'RIC -> RMG chemical gain; 1 cell pairs, mean count 1'}
  RIC_VB: {sign: excitatory, init: 1.0, doc: 'RIC -> VB chemical gain; 1 cell pairs, mean count 7'}
  RIC_AVK: {sign: excitatory, init: 1.0, doc: 'RIC -> AVK chemical gain; 1 cell pairs, mean count 1'}
  RIP_AVB: {sign: excitatory, init: 1.0, doc: 'RIP -> AVB chemical gain; 1 cell pairs, mean count 2'}
  RIP_URB: {sign: excitatory, init: 1.0, doc: 'RIP -> URB chemical gain; 1 cell pairs, mean count 1'}
  RIP_URAV: {sign: excitatory, init: 1.0, doc: 'RIP -> URAV chemical gain; 1 cell pairs, mean count 1'}
  RIP_IL1: {sign: excitatory, init: 1.0, doc: 'RIP -> IL1 chemical gain; 1 cell pairs, mean count 1'}
  SIBV_SMBD: {sign: excitatory, init: 1.0, doc: 'SIBV -> SMBD chemical gain; 1 cell pairs, mean count 1'}
  SIBV_SIAV: {sign: excitatory, init: 1.0, doc: 'SIBV -> SIAV chemical gain; 2 cell pairs, mean count 5'}
  SIBV_ALN: {sign: excitatory, init: 1.0, doc: 'SIBV -> ALN chemical gain; 1 cell pairs, mean count 1'}
  SIBV_MV: {sign: excitatory, init: 1.0, doc: 'SIBV -> MV chemical gain; 25 cell pairs, mean count 8.84'}
  SIBV_PVP: {sign: excitatory, init: 1.0, doc: 'SIBV -> PVP chemical gain; 1 cell pairs, mean count 1'}
  BAG_AIY: {sign: excitatory, init: 1.0, doc: 'BAG -> AIY chemical gain; 1 cell pairs, mean count 3'}
  BAG_SMDV: {sign: excitatory, init: 1.0, doc: 'BAG -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  BAG_OLQV: {sign: excitatory, init: 1.0, doc: 'BAG -> OLQV chemical gain; 1 cell pairs, mean count 2'}
  BAG_AQR: {sign: excitatory, init: 1.0, doc: 'BAG -> AQR chemical gain; 1 cell pairs, mean count 3'}
  AIN_ASI: {sign: excitatory, init: 1.0, doc: 'AIN -> ASI chemical gain; 1 cell pairs, mean count 11'}
  AIN_SAAV: {sign: excitatory, init: 1.0, doc: 'AIN -> SAAV chemical gain; 1 cell pairs, mean count 3'}
  AIN_RMF: {sign: excitatory, init: 1.0, doc: 'AIN -> RMF chemical gain; 1 cell pairs, mean count 1'}
  AIN_RMDV: {sign: excitatory, init: 1.0, doc: 'AIN -> RMDV chemical gain; 1 cell pairs, mean count 3'}
  RIB_AIZ: {sign: inhibitory, init: -1.0, doc: 'RIB -> AIZ chemical gain; 1 cell pairs, mean count 2'}
  RIB_URYV: {sign: inhibitory, init: -1.0, doc: 'RIB -> URYV chemical gain; 1 cell pairs, mean count 2'}
  RIB_OLL: {sign: inhibitory, init: -1.0, doc: 'RIB -> OLL chemical gain; 1 cell pairs, mean count 1'}
  RIB_RIH: {sign: inhibitory, init: -1.0, doc: 'RIB -> RIH chemical gain; 1 cell pairs, mean count 2'}
  RIB_AIN: {sign: inhibitory, init: -1.0, doc: 'RIB -> AIN chemical gain; 1 cell pairs, mean count 1'}
  RIB_SMDD: {sign: inhibitory, init: -1.0, doc: 'RIB -> SMDD chemical gain; 1 cell pairs, mean count 2'}
  RIB_RMED: {sign: inhibitory, init: -1.0, doc: 'RIB -> RMED chemical gain; 1 cell pairs, mean count 1'}
  RIB_RMDV: {sign: inhibitory, init: -1.0, doc: 'RIB -> RMDV chemical gain; 1 cell pairs, mean count 1'}
  AVE_PVC: {sign: excitatory, init: 1.0, doc: 'AVE -> PVC chemical gain; 2 cell pairs, mean count 1.5'}
  AVE_ALM: {sign: excitatory, init: 1.0, doc: 'AVE -> ALM chemical gain; 1 cell pairs, mean count 1'}
  AVE_PVT: {sign: excitatory, init: 1.0, doc: 'AVE -> PVT chemical gain; 1 cell pairs, mean count 1'}
  AVE_VD: {sign: excitatory, init: 1.0, doc: 'AVE -> VD chemical gain; 2 cell pairs, mean count 1'}
  RID_FLP: {sign: unsigned, init: 1.0, doc: 'RID -> FLP chemical gain; 1 cell pairs, mean count 1'}
  RID_AS: {sign: unsigned, init: 1.0, doc: 'RID -> AS chemical gain; 1 cell pairs, mean count 1'}
  RID_DD: {sign: unsigned, init: 1.0, doc: 'RID -> DD chemical gain; 3 cell pairs, mean count 2.33'}
  RID_DA: {sign: unsigned, init: 1.0, doc: 'RID -> DA chemical gain; 2 cell pairs, mean count 1.5'}
  RID_RMED: {sign: unsigned, init: 1.0, doc: 'RID -> RMED chemical gain; 1 cell pairs, mean count 5'}
  RID_VD: {sign: unsigned, init: 1.0, doc: 'RID -> VD chemical gain; 2 cell pairs, mean count 1.5'}
  RID_DB: {sign: unsigned, init: 1.0, doc: 'RID -> DB chemical gain; 1 cell pairs, mean count 1'}
  RID_MD: {sign: unsigned, init: 1.0, doc: 'RID -> MD chemical gain; 3 cell pairs, mean count 1'}
  URAV_URYV: {sign: excitatory, init: 1.0, doc: 'URAV -> URYV chemical gain; 1 cell pairs, mean count 1'}
  URAV_RIH: {sign: excitatory, init: 1.0, doc: 'URAV -> RIH chemical gain; 1 cell pairs, mean count 1'}
  URAV_ADA: {sign: excitatory, init: 1.0, doc: 'URAV -> ADA chemical gain; 1 cell pairs, mean count 1'}
  URAV_RIP: {sign: excitatory, init: 1.0, doc: 'URAV -> RIP chemical gain; 2 cell pairs, mean count 14'}
  URAV_RMDD: {sign: excitatory, init: 1.0, doc: 'URAV -> RMDD chemical gain; 2 cell pairs, mean count 4'}
  URAV_RMDV: {sign: excitatory, init: 1.0, doc: 'URAV -> RMDV chemical gain; 2 cell pairs, mean count 1'}
  URAV_RME: {sign: excitatory, init: 1.0, doc: 'URAV -> RME chemical gain; 4 cell pairs, mean count 4'}
  URAV_IL1: {sign: excitatory, init: 1.0, doc: 'URAV -> IL1 chemical gain; 2 cell pairs, mean count 2.5'}
  URAV_PVT: {sign: excitatory, init: 1.0, doc: 'URAV -> PVT chemical gain; 1 cell pairs, mean count 3'}
  URAV_RMEV: {sign: excitatory, init: 1.0, doc: 'URAV -> RMEV chemical gain; 2 cell pairs, mean count 6'}
  URAV_IL2V: {sign: excitatory, init: 1.0, doc: 'URAV -> IL2V chemical gain; 1 cell pairs, mean count 3'}
  URAV_IL1V: {sign: excitatory, init: 1.0, doc: 'URAV -> IL1V chemical gain; 2 cell pairs, mean count 7.5'}
  URAV_MV: {sign: excitatory, init: 1.0, doc: 'URAV -> MV chemical gain; 7 cell pairs, mean count 11.7'}
  RIV_SMBV: {sign: excitatory, init: 1.0, doc: 'RIV -> SMBV chemical gain; 1 cell pairs, mean count 1'}
  RIV_RMDD: {sign: excitatory, init: 1.0, doc: 'RIV -> RMDD chemical gain; 1 cell pairs, mean count 1'}
  RIV_RMH: {sign: excitatory, init: 1.0, doc: 'RIV -> RMH chemical gain; 1 cell pairs, mean count 2'}
  RIV_MD: {sign: excitatory, init: 1.0, doc: 'RIV -> MD chemical gain; 1 cell pairs, mean count 1'}
  AQR_RIA: {sign: excitatory, init: 1.0, doc: 'AQR -> RIA chemical gain; 2 cell pairs, mean count 6'}
  AQR_RIR: {sign: excitatory, init: 1.0, doc: 'AQR -> RIR chemical gain; 1 cell pairs, mean count 1'}
  AQR_RIG: {sign: excitatory, init: 1.0, doc: 'AQR -> RIG chemical gain; 1 cell pairs, mean count 1'}
  AQR_AVB: {sign: excitatory, init: 1.0, doc: 'AQR -> AVB chemical gain; 2 cell pairs, mean count 9.5'}
  AQR_URX: {sign: excitatory, init: 1.0, doc: 'AQR -> URX chemical gain; 1 cell pairs, mean count 5'}
  AQR_BAG: {sign: excitatory, init: 1.0, doc: 'AQR -> BAG chemical gain; 2 cell pairs, mean count 6.5'}
  AQR_PVP: {sign: excitatory, init: 1.0, doc: 'AQR -> PVP chemical gain; 2 cell pairs, mean count 2'}
  AQR_AVA: {sign: excitatory, init: 1.0, doc: 'AQR -> AVA chemical gain; 2 cell pairs, mean count 5'}
  AQR_AVD: {sign: excitatory, init: 1.0, doc: 'AQR -> AVD chemical gain; 2 cell pairs, mean count 2.5'}
  AQR_PVC: {sign: excitatory, init: 1.0, doc: 'AQR -> PVC chemical gain; 2 cell pairs, mean count 2.5'}
  AQR_AVJ: {sign: excitatory, init: 1.0, doc: 'AQR -> AVJ chemical gain; 1 cell pairs, mean count 3'}
  AQR_DVA: {sign: excitatory, init: 1.0, doc: 'AQR -> DVA chemical gain; 1 cell pairs, mean count 6'}
  IL1D_RIP: {sign: excitatory, init: 1.0, doc: 'IL1D -> RIP chemical gain; 2 cell pairs, mean count 19.5'}
  IL1D_RMDD: {sign: excitatory, init: 1.0, doc: 'IL1D -> RMDD chemical gain; 2 cell pairs, mean count 7'}
  IL1D_RMDV: {sign: excitatory, init: 1.0, doc: 'IL1D -> RMDV chemical gain; 2 cell pairs, mean count 17.5'}
  IL1D_MD: {sign: excitatory, init: 1.0, doc: 'IL1D -> MD chemical gain; 8 cell pairs, mean count 7.88'}
  IL1D_IL2D: {sign: excitatory, init: 1.0, doc: 'IL1D -> IL2D chemical gain; 2 cell pairs, mean count 3'}
  IL1D_URAD: {sign: excitatory, init: 1.0, doc: 'IL1D -> URAD chemical gain; 2 cell pairs, mean count 9'}
  IL1D_RME: {sign: excitatory, init: 1.0, doc: 'IL1D -> RME chemical gain; 1 cell pairs, mean count 1'}
  RMG_AIB: {sign: unsigned, init: 1.0, doc: 'RMG -> AIB chemical gain; 1 cell pairs, mean count 2'}
  RMG_CEPD: {sign: unsigned, init: 1.0, doc: 'RMG -> CEPD chemical gain; 1 cell pairs, mean count 1'}
  RMG_ADL: {sign: unsigned, init: 1.0, doc: 'RMG -> ADL chemical gain; 1 cell pairs, mean count 1'}
  RMG_SIBV: {sign: unsigned, init: 1.0, doc: 'RMG -> SIBV chemical gain; 2 cell pairs, mean count 4'}
  RMG_RID: {sign: unsigned, init: 1.0, doc: 'RMG -> RID chemical gain; 1 cell pairs, mean count 2'}
  RMG_RMH: {sign: unsigned, init: 1.0, doc: 'RMG -> RMH chemical gain; 2 cell pairs, mean count 2.5'}
  RMG_SMDD: {sign: unsigned, init: 1.0, doc: 'RMG -> SMDD chemical gain; 2 cell pairs, mean count 1.5'}
  RMG_PVP: {sign: unsigned, init: 1.0, doc: 'RMG -> PVP chemical gain; 1 cell pairs, mean count 1'}
  RMG_RIF: {sign: unsigned, init: 1.0, doc: 'RMG -> RIF chemical gain; 1 cell pairs, mean count 1'}
  RMG_AVF: {sign: unsigned, init: 1.0, doc: 'RMG -> AVF chemical gain; 1 cell pairs, mean count 1'}
  ALM_CEPV: {sign: excitatory, init: 1.0, doc: 'ALM -> CEPV chemical gain; 2 cell pairs, mean count 3'}
  ALM_URB: {sign: excitatory, init: 1.0, doc: 'ALM -> URB chemical gain; 1 cell pairs, mean count 1'}
  ALM_CEPD: {sign: excitatory, init: 1.0, doc: 'ALM -> CEPD chemical gain; 2 cell pairs, mean count 1.5'}
  ALM_RMDD: {sign: excitatory, init: 1.0, doc: 'ALM -> RMDD chemical gain; 2 cell pairs, mean count 1'}
  ALM_SIAD: {sign: excitatory, init: 1.0, doc: 'ALM -> SIAD chemical gain; 1 cell pairs, mean count 1'}
  ALM_PVC: {sign: excitatory, init: 1.0, doc: 'ALM -> PVC chemical gain; 3 cell pairs, mean count 8.33'}
  ALM_BDU: {sign: excitatory, init: 1.0, doc: 'ALM -> BDU chemical gain; 2 cell pairs, mean count 14.5'}
  ALM_SMDD: {sign: excitatory, init: 1.0, doc: 'ALM -> SMDD chemical gain; 1 cell pairs, mean count 1'}
  CEPD_RIF: {sign: unsigned, init: 1.0, doc: 'CEPD -> RIF chemical gain; 1 cell pairs, mean count 2'}
  CEPD_URX: {sign: unsigned, init: 1.0, doc: 'CEPD -> URX chemical gain; 1 cell pairs, mean count 2'}
  CEPD_RMD: {sign: unsigned, init: 1.0, doc: 'CEPD -> RMD chemical gain; 1 cell pairs, mean count 1'}
  CEPD_BDU: {sign: unsigned, init: 1.0, doc: 'CEPD -> BDU chemical gain; 1 cell pairs, mean count 5'}
  CEPD_IL1: {sign: unsigned, init: 1.0, doc: 'CEPD -> IL1 chemical gain; 1 cell pairs, mean count 1'}
  CEPD_SIBV: {sign: unsigned, init: 1.0, doc: 'CEPD -> SIBV chemical gain; 1 cell pairs, mean count 1'}
  RMDD_RIA: {sign: excitatory, init: 1.0, doc: 'RMDD -> RIA chemical gain; 1 cell pairs, mean count 1'}
  RMDD_AVE: {sign: excitatory, init: 1.0, doc: 'RMDD -> AVE chemical gain; 1 cell pairs, mean count 1'}
  RMDD_RMH: {sign: excitatory, init: 1.0, doc: 'RMDD -> RMH chemical gain; 1 cell pairs, mean count 1'}
  RMDD_RMDV: {sign: excitatory, init: 1.0, doc: 'RMDD -> RMDV chemical gain; 4 cell pairs, mean count 13'}
  RMDD_CEPV: {sign: excitatory, init: 1.0, doc: 'RMDD -> CEPV chemical gain; 1 cell pairs, mean count 2'}
  RMDD_MV: {sign: excitatory, init: 1.0, doc: 'RMDD -> MV chemical gain; 2 cell pairs, mean count 1.5'}
  RMDD_IL1: {sign: excitatory, init: 1.0, doc: 'RMDD -> IL1 chemical gain; 1 cell pairs, mean count 9'}
  RMDD_MD: {sign: excitatory, init: 1.0, doc: 'RMDD -> MD chemical gain; 15 cell pairs, mean count 6.53'}
  RMDD_RMEV: {sign: excitatory, init: 1.0, doc: 'RMDD -> RMEV chemical gain; 1 cell pairs, mean count 2'}
  RMDD_IL1D: {sign: excitatory, init: 1.0, doc: 'RMDD -> IL1D chemical gain; 1 cell pairs, mean count 2'}
  RMD_RIA: {sign: excitatory, init: 1.0, doc: 'RMD -> RIA chemical gain; 4 cell pairs, mean count 19.2'}
  RMD_OLL: {sign: excitatory, init: 1.0, doc: 'RMD -> OLL chemical gain; 2 cell pairs, mean count 2.5'}
  RMD_RMG: {sign: excitatory, init: 1.0, doc: 'RMD -> RMG chemical gain; 1 cell pairs, mean count 1'}
  RMD_RMDD: {sign: excitatory, init: 1.0, doc: 'RMD -> RMDD chemical gain; 2 cell pairs, mean count 6.5'}
  RMD_SMDD: {sign: excitatory, init: 1.0, doc: 'RMD -> SMDD chemical gain; 2 cell pairs, mean count 1'}
  RMD_SIAV: {sign: excitatory, init: 1.0, doc: 'RMD -> SIAV chemical gain; 1 cell pairs, mean count 1'}
  RMD_RMDV: {sign: excitatory, init: 1.0, doc: 'RMD -> RMDV chemical gain; 3 cell pairs, mean count 4.67'}
  RMD_RIS: {sign: excitatory, init: 1.0, doc: 'RMD -> RIS chemical gain; 2 cell pairs, mean count 1'}
  RMD_RIM: {sign: excitatory, init: 1.0, doc: 'RMD -> RIM chemical gain; 2 cell pairs, mean count 2'}
  RMD_IL1: {sign: excitatory, init: 1.0, doc: 'RMD -> IL1 chemical gain; 3 cell pairs, mean count 1.33'}
  RMD_RMD: {sign: excitatory, init: 1.0, doc: 'RMD -> RMD chemical gain; 2 cell pairs, mean count 9.5'}
  RMD_MD: {sign: excitatory, init: 1.0, doc: 'RMD -> MD chemical gain; 5 cell pairs, mean count 3'}
  RMD_MV: {sign: excitatory, init: 1.0, doc: 'RMD -> MV chemical gain; 5 cell pairs, mean count 3.4'}
  RMD_AVK: {sign: excitatory, init: 1.0, doc: 'RMD -> AVK chemical gain; 2 cell pairs, mean count 1'}
  SIAD_SMBD: {sign: excitatory, init: 1.0, doc: 'SIAD -> SMBD chemical gain; 2 cell pairs, mean count 17.5'}
  SIAD_ALN: {sign: excitatory, init: 1.0, doc: 'SIAD -> ALN chemical gain; 1 cell pairs, mean count 4'}
  SIAD_SDQ: {sign: excitatory, init: 1.0, doc: 'SIAD -> SDQ chemical gain; 2 cell pairs, mean count 4'}
  SIAD_SMDD: {sign: excitatory, init: 1.0, doc: 'SIAD -> SMDD chemical gain; 2 cell pairs, mean count 17'}
  SIAD_RMD: {sign: excitatory, init: 1.0, doc: 'SIAD -> RMD chemical gain; 1 cell pairs, mean count 4'}
  SIAD_MD: {sign: excitatory, init: 1.0, doc: 'SIAD -> MD chemical gain; 24 cell pairs, mean count 7.5'}
  SIAD_SIBD: {sign: excitatory, init: 1.0, doc: 'SIAD -> SIBD chemical gain; 2 cell pairs, mean count 4'}
  SIAD_AVF: {sign: excitatory, init: 1.0, doc: 'SIAD -> AVF chemical gain; 1 cell pairs, mean count 1'}
  SIAV_SIBV: {sign: excitatory, init: 1.0, doc: 'SIAV -> SIBV chemical gain; 2 cell pairs, mean count 2'}
  SIAV_PLN: {sign: excitatory, init: 1.0, doc: 'SIAV -> PLN chemical gain; 2 cell pairs, mean count 10'}
  SIAV_MV: {sign: excitatory, init: 1.0, doc: 'SIAV -> MV chemical gain; 24 cell pairs, mean count 3.58'}
  SIAV_RMD: {sign: excitatory, init: 1.0, doc: 'SIAV -> RMD chemical gain; 1 cell pairs, mean count 1'}
  ALN_SAAV: {sign: excitatory, init: 1.0, doc: 'ALN -> SAAV chemical gain; 2 cell pairs, mean count 7'}
  ALN_RIA: {sign: excitatory, init: 1.0, doc: 'ALN -> RIA chemical gain; 1 cell pairs, mean count 1'}
  ALN_SMDV: {sign: excitatory, init: 1.0, doc: 'ALN -> SMDV chemical gain; 2 cell pairs, mean count 1.5'}
  ALN_SMBD: {sign: excitatory, init: 1.0, doc: 'ALN -> SMBD chemical gain; 2 cell pairs, mean count 5.5'}
  ALN_RMG: {sign: excitatory, init: 1.0, doc: 'ALN -> RMG chemical gain; 1 cell pairs, mean count 1'}
  ALN_RMDD: {sign: excitatory, init: 1.0, doc: 'ALN -> RMDD chemical gain; 1 cell pairs, mean count 1'}
  ALN_RMH: {sign: excitatory, init: 1.0, doc: 'ALN -> RMH chemical gain; 1 cell pairs, mean count 1'}
  ALN_SIAD: {sign: excitatory, init: 1.0, doc: 'ALN -> SIAD chemical gain; 1 cell pairs, mean count 1'}
  RMDD_RMDD: {sign: excitatory, init: 1.0, doc: 'RMDD -> RMDD chemical gain; 1 cell pairs, mean count 1'}
  RMH_SAAV: {sign: excitatory, init: 1.0, doc: 'RMH -> SAAV chemical gain; 1 cell pairs, mean count 1'}
  RMH_URX: {sign: excitatory, init: 1.0, doc: 'RMH -> URX chemical gain; 1 cell pairs, mean count 1'}
  RMH_AVA: {sign: excitatory, init: 1.0, doc: 'RMH -> AVA chemical gain; 1 cell pairs, mean count 1'}
  RMH_RIC: {sign: excitatory, init: 1.0, doc: 'RMH -> RIC chemical gain; 2 cell pairs, mean count 1'}
  RMH_RID: {sign: excitatory, init: 1.0, doc: 'RMH -> RID chemical gain; 1 cell pairs, mean count 1'}
  RMH_RMDD: {sign: excitatory, init: 1.0, doc: 'RMH -> RMDD chemical gain; 1 cell pairs, mean count 2'}
  RMH_RMD: {sign: excitatory, init: 1.0, doc: 'RMH -> RMD chemical gain; 3 cell pairs, mean count 2'}
  RMH_IL1: {sign: excitatory, init: 1.0, doc: 'RMH -> IL1 chemical gain; 1 cell pairs, mean count 2'}
  RMH_MD: {sign: excitatory, init: 1.0, doc: 'RMH -> MD chemical gain; 6 cell pairs, mean count 4.5'}
  SIAD_CEPD: {sign: excitatory, init: 1.0, doc: 'SIAD -> CEPD chemical gain; 1 cell pairs, mean count 1'}
  SIAD_AVA: {sign: excitatory, init: 1.0, doc: 'SIAD -> AVA chemical gain; 1 cell pairs, mean count 1'}
  SIAD_ALM: {sign: excitatory, init: 1.0, doc: 'SIAD -> ALM chemical gain; 1 cell pairs, mean count 1'}
  SIAD_IL1V: {sign: excitatory, init: 1.0, doc: 'SIAD -> IL1V chemical gain; 1 cell pairs, mean count 1'}
  ALN_AVA: {sign: excitatory, init: 1.0, doc: 'ALN -> AVA chemical gain; 1 cell pairs, mean count 6'}
  ALN_RIM: {sign: excitatory, init: 1.0, doc: 'ALN -> RIM chemical gain; 1 cell pairs, mean count 5'}
  ALN_ADE: {sign: excitatory, init: 1.0, doc: 'ALN -> ADE chemical gain; 1 cell pairs, mean count 1'}
  ALN_SMDD: {sign: excitatory, init: 1.0, doc: 'ALN -> SMDD chemical gain; 1 cell pairs, mean count 1'}
  ADE_CEPV: {sign: unsigned, init: 1.0, doc: 'ADE -> CEPV chemical gain; 2 cell pairs, mean count 1'}
  ADE_ASI: {sign: unsigned, init: 1.0, doc: 'ADE -> ASI chemical gain; 1 cell pairs, mean count 1'}
  ADE_RIG: {sign: unsigned, init: 1.0, doc: 'ADE -> RIG chemical gain; 4 cell pairs, mean count 14'}
  ADE_RIA: {sign: unsigned, init: 1.0, doc: 'ADE -> RIA chemical gain; 2 cell pairs, mean count 1.5'}
  ADE_IL2: {sign: unsigned, init: 1.0, doc: 'ADE -> IL2 chemical gain; 2 cell pairs, mean count 3'}
  ADE_OLL: {sign: unsigned, init: 1.0, doc: 'ADE -> OLL chemical gain; 2 cell pairs, mean count 4.5'}
  ADE_URX: {sign: unsigned, init: 1.0, doc: 'ADE -> URX chemical gain; 1 cell pairs, mean count 2'}
  ADE_ADA: {sign: unsigned, init: 1.0, doc: 'ADE -> ADA chemical gain; 2 cell pairs, mean count 1'}
  ADE_AVA: {sign: unsigned, init: 1.0, doc: 'ADE -> AVA chemical gain; 4 cell pairs, mean count 7.25'}
  ADE_AVD: {sign: unsigned, init: 1.0, doc: 'ADE -> AVD chemical gain; 2 cell pairs, mean count 3.5'}
  ADE_RMG: {sign: unsigned, init: 1.0, doc: 'ADE -> RMG chemical gain; 2 cell pairs, mean count 6'}
  ADE_AVE: {sign: unsigned, init: 1.0, doc: 'ADE -> AVE chemical gain; 2 cell pairs, mean count 3.5'}
  ADE_AVJ: {sign: unsigned, init: 1.0, doc: 'ADE -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  ADE_URB: {sign: unsigned, init: 1.0, doc: 'ADE -> URB chemical gain; 2 cell pairs, mean count 1.5'}
  ADE_CEPD: {sign: unsigned, init: 1.0, doc: 'ADE -> CEPD chemical gain; 2 cell pairs, mean count 3'}
  ADE_RMD: {sign: unsigned, init: 1.0, doc: 'ADE -> RMD chemical gain; 3 cell pairs, mean count 6'}
  ADE_ALN: {sign: unsigned, init: 1.0, doc: 'ADE -> ALN chemical gain; 1 cell pairs, mean count 1'}
  ADE_FLP: {sign: unsigned, init: 1.0, doc: 'ADE -> FLP chemical gain; 3 cell pairs, mean count 3'}
  ADE_ADE: {sign: unsigned, init: 1.0, doc: 'ADE -> ADE chemical gain; 3 cell pairs, mean count 3.33'}
  ADE_IL1: {sign: unsigned, init: 1.0, doc: 'ADE -> IL1 chemical gain; 2 cell pairs, mean count 2'}
  ADE_SMDV: {sign: unsigned, init: 1.0, doc: 'ADE -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  ADE_MD: {sign: unsigned, init: 1.0, doc: 'ADE -> MD chemical gain; 3 cell pairs, mean count 1'}
  SAAV_RIP: {sign: excitatory, init: 1.0, doc: 'SAAV -> RIP chemical gain; 1 cell pairs, mean count 12'}
  SAAV_ASI: {sign: excitatory, init: 1.0, doc: 'SAAV -> ASI chemical gain; 1 cell pairs, mean count 1'}
  SAAV_AVB: {sign: excitatory, init: 1.0, doc: 'SAAV -> AVB chemical gain; 1 cell pairs, mean count 1'}
  SAAV_RIA: {sign: excitatory, init: 1.0, doc: 'SAAV -> RIA chemical gain; 1 cell pairs, mean count 1'}
  SAAV_IL1D: {sign: excitatory, init: 1.0, doc: 'SAAV -> IL1D chemical gain; 1 cell pairs, mean count 12'}
  SAAV_ALN: {sign: excitatory, init: 1.0, doc: 'SAAV -> ALN chemical gain; 1 cell pairs, mean count 1'}
  SAAV_SAAV: {sign: excitatory, init: 1.0, doc: 'SAAV -> SAAV chemical gain; 1 cell pairs, mean count 1'}
  SAAV_RMEV: {sign: excitatory, init: 1.0, doc: 'SAAV -> RMEV chemical gain; 1 cell pairs, mean count 1'}
  SMDD_ASG: {sign: unsigned, init: 1.0, doc: 'SMDD -> ASG chemical gain; 1 cell pairs, mean count 1'}
  SMDD_RIB: {sign: unsigned, init: 1.0, doc: 'SMDD -> RIB chemical gain; 1 cell pairs, mean count 1'}
  SMDD_RIA: {sign: unsigned, init: 1.0, doc: 'SMDD -> RIA chemical gain; 4 cell pairs, mean count 7.75'}
  SMDD_ASJ: {sign: unsigned, init: 1.0, doc: 'SMDD -> ASJ chemical gain; 1 cell pairs, mean count 1'}
  SMDD_AIZ: {sign: unsigned, init: 1.0, doc: 'SMDD -> AIZ chemical gain; 1 cell pairs, mean count 2'}
  SMDD_RIV: {sign: unsigned, init: 1.0, doc: 'SMDD -> RIV chemical gain; 2 cell pairs, mean count 1'}
  SMDD_SMDV: {sign: unsigned, init: 1.0, doc: 'SMDD -> SMDV chemical gain; 3 cell pairs, mean count 8'}
  SMDD_SMBD: {sign: unsigned, init: 1.0, doc: 'SMDD -> SMBD chemical gain; 2 cell pairs, mean count 3'}
  SMDD_AVE: {sign: unsigned, init: 1.0, doc: 'SMDD -> AVE chemical gain; 3 cell pairs, mean count 1'}
  SMDD_RMD: {sign: unsigned, init: 1.0, doc: 'SMDD -> RMD chemical gain; 3 cell pairs, mean count 1.67'}
  SMDD_ALN: {sign: unsigned, init: 1.0, doc: 'SMDD -> ALN chemical gain; 2 cell pairs, mean count 1.5'}
  SMDD_SIAD: {sign: unsigned, init: 1.0, doc: 'SMDD -> SIAD chemical gain; 2 cell pairs, mean count 14'}
  SMDD_RIS: {sign: unsigned, init: 1.0, doc: 'SMDD -> RIS chemical gain; 2 cell pairs, mean count 2.5'}
  SMDD_SMDD: {sign: unsigned, init: 1.0, doc: 'SMDD -> SMDD chemical gain; 2 cell pairs, mean count 2.5'}
  SMDD_RIM: {sign: unsigned, init: 1.0, doc: 'SMDD -> RIM chemical gain; 3 cell pairs, mean count 2'}
  SMDD_SIBD: {sign: unsigned, init: 1.0, doc: 'SMDD -> SIBD chemical gain; 2 cell pairs, mean count 14'}
  SMDD_MD: {sign: unsigned, init: 1.0, doc: 'SMDD -> MD chemical gain; 31 cell pairs, mean count 5.03'}
  SMDD_MV: {sign: unsigned, init: 1.0, doc: 'SMDD -> MV chemical gain; 5 cell pairs, mean count 5'}
  PLN_SMBV: {sign: excitatory, init: 1.0, doc: 'PLN -> SMBV chemical gain; 2 cell pairs, mean count 10'}
  PLN_SAAD: {sign: excitatory, init: 1.0, doc: 'PLN -> SAAD chemical gain; 2 cell pairs, mean count 6.5'}
  PLN_SIAV: {sign: excitatory, init: 1.0, doc: 'PLN -> SIAV chemical gain; 2 cell pairs, mean count 10'}
  SAAD_AIB: {sign: excitatory, init: 1.0, doc: 'SAAD -> AIB chemical gain; 3 cell pairs, mean count 1'}
  SAAD_RIG: {sign: excitatory, init: 1.0, doc: 'SAAD -> RIG chemical gain; 1 cell pairs, mean count 1'}
  SAAD_OLL: {sign: excitatory, init: 1.0, doc: 'SAAD -> OLL chemical gain; 2 cell pairs, mean count 3.5'}
  SAAD_AVA: {sign: excitatory, init: 1.0, doc: 'SAAD -> AVA chemical gain; 3 cell pairs, mean count 14.7'}
  SAAD_RIM: {sign: excitatory, init: 1.0, doc: 'SAAD -> RIM chemical gain; 4 cell pairs, mean count 16'}
  SAAD_RIV: {sign: excitatory, init: 1.0, doc: 'SAAD -> RIV chemical gain; 1 cell pairs, mean count 1'}
  SAAD_SABD: {sign: excitatory, init: 1.0, doc: 'SAAD -> SABD chemical gain; 2 cell pairs, mean count 2'}
  SAAD_MD: {sign: excitatory, init: 1.0, doc: 'SAAD -> MD chemical gain; 6 cell pairs, mean count 4'}
  SAAD_RMDV: {sign: excitatory, init: 1.0, doc: 'SAAD -> RMDV chemical gain; 1 cell pairs, mean count 1'}
  SAAD_SIBV: {sign: excitatory, init: 1.0, doc: 'SAAD -> SIBV chemical gain; 1 cell pairs, mean count 1'}
  SAAD_RMF: {sign: excitatory, init: 1.0, doc: 'SAAD -> RMF chemical gain; 3 cell pairs, mean count 2.33'}
  SIAV_SMBV: {sign: excitatory, init: 1.0, doc: 'SIAV -> SMBV chemical gain; 1 cell pairs, mean count 2'}
  SIAV_IL2: {sign: excitatory, init: 1.0, doc: 'SIAV -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  SIAV_ADE: {sign: excitatory, init: 1.0, doc: 'SIAV -> ADE chemical gain; 1 cell pairs, mean count 1'}
  SIAV_SMDV: {sign: excitatory, init: 1.0, doc: 'SIAV -> SMDV chemical gain; 1 cell pairs, mean count 10'}
  PLN_SAAV: {sign: excitatory, init: 1.0, doc: 'PLN -> SAAV chemical gain; 1 cell pairs, mean count 1'}
  PLN_SMDV: {sign: excitatory, init: 1.0, doc: 'PLN -> SMDV chemical gain; 1 cell pairs, mean count 2'}
  PLN_RMDV: {sign: excitatory, init: 1.0, doc: 'PLN -> RMDV chemical gain; 1 cell pairs, mean count 1'}
  SAAD_SMDV: {sign: excitatory, init: 1.0, doc: 'SAAD -> SMDV chemical gain; 1 cell pairs, mean count 5'}
  SAAD_SMBD: {sign: excitatory, init: 1.0, doc: 'SAAD -> SMBD chemical gain; 1 cell pairs, mean count 2'}
  SAAD_SMBV: {sign: excitatory, init: 1.0, doc: 'SAAD -> SMBV chemical gain; 1 cell pairs, mean count 1'}
  SAAD_RMG: {sign: excitatory, init: 1.0, doc: 'SAAD -> RMG chemical gain; 1 cell pairs, mean count 1'}
  SAAD_PLN: {sign: excitatory, init: 1.0, doc: 'SAAD -> PLN chemical gain; 1 cell pairs, mean count 1'}
  RMDV_CEPD: {sign: excitatory, init: 1.0, doc: 'RMDV -> CEPD chemical gain; 2 cell pairs, mean count 2'}
  RMDV_URYV: {sign: excitatory, init: 1.0, doc: 'RMDV -> URYV chemical gain; 1 cell pairs, mean count 1'}
  RMDV_OLQV: {sign: excitatory, init: 1.0, doc: 'RMDV -> OLQV chemical gain; 2 cell pairs, mean count 2.5'}
  RMDV_AVE: {sign: excitatory, init: 1.0, doc: 'RMDV -> AVE chemical gain; 1 cell pairs, mean count 2'}
  RMDV_RMD: {sign: excitatory, init: 1.0, doc: 'RMDV -> RMD chemical gain; 1 cell pairs, mean count 2'}
  RMDV_SIAV: {sign: excitatory, init: 1.0, doc: 'RMDV -> SIAV chemical gain; 2 cell pairs, mean count 2'}
  RMDV_RMDD: {sign: excitatory, init: 1.0, doc: 'RMDV -> RMDD chemical gain; 2 cell pairs, mean count 42'}
  RMDV_MV: {sign: excitatory, init: 1.0, doc: 'RMDV -> MV chemical gain; 15 cell pairs, mean count 11.1'}
  RMDV_SIBD: {sign: excitatory, init: 1.0, doc: 'RMDV -> SIBD chemical gain; 1 cell pairs, mean count 1'}
  RMDV_IL1: {sign: excitatory, init: 1.0, doc: 'RMDV -> IL1 chemical gain; 2 cell pairs, mean count 1.5'}
  RMDV_IL2V: {sign: excitatory, init: 1.0, doc: 'RMDV -> IL2V chemical gain; 1 cell pairs, mean count 1'}
  RMDV_RMDV: {sign: excitatory, init: 1.0, doc: 'RMDV -> RMDV chemical gain; 2 cell pairs, mean count 1.5'}
  SDQ_RMF: {sign: excitatory, init: 1.0, doc: 'SDQ -> RMF chemical gain; 1 cell pairs, mean count 3'}
  SDQ_AIB: {sign: excitatory, init: 1.0, doc: 'SDQ -> AIB chemical gain; 2 cell pairs, mean count 5'}
  SDQ_AVB: {sign: excitatory, init: 1.0, doc: 'SDQ -> AVB chemical gain; 4 cell pairs, mean count 11.2'}
  SDQ_SMBD: {sign: excitatory, init: 1.0, doc: 'SDQ -> SMBD chemical gain; 1 cell pairs, mean count 11'}
  SDQ_AVA: {sign: excitatory, init: 1.0, doc: 'SDQ -> AVA chemical gain; 3 cell pairs, mean count 7.33'}
  SDQ_AVD: {sign: excitatory, init: 1.0, doc: 'SDQ -> AVD chemical gain; 1 cell pairs, mean count 3'}
  SDQ_PVC: {sign: excitatory, init: 1.0, doc: 'SDQ -> PVC chemical gain; 1 cell pairs, mean count 1'}
  SDQ_RIC: {sign: excitatory, init: 1.0, doc: 'SDQ -> RIC chemical gain; 3 cell pairs, mean count 2.33'}
  SDQ_RIP: {sign: excitatory, init: 1.0, doc: 'SDQ -> RIP chemical gain; 1 cell pairs, mean count 1'}
  SDQ_SIBV: {sign: excitatory, init: 1.0, doc: 'SDQ -> SIBV chemical gain; 1 cell pairs, mean count 1'}
  SDQ_AVE: {sign: excitatory, init: 1.0, doc: 'SDQ -> AVE chemical gain; 1 cell pairs, mean count 1'}
  SDQ_SIAD: {sign: excitatory, init: 1.0, doc: 'SDQ -> SIAD chemical gain; 2 cell pairs, mean count 2'}
  SDQ_SAAD: {sign: excitatory, init: 1.0, doc: 'SDQ -> SAAD chemical gain; 1 cell pairs, mean count 2'}
  SDQ_ALM: {sign: excitatory, init: 1.0, doc: 'SDQ -> ALM chemical gain; 2 cell pairs, mean count 1'}
  SDQ_FLP: {sign: excitatory, init: 1.0, doc: 'SDQ -> FLP chemical gain; 1 cell pairs, mean count 2'}
  SDQ_DVA: {sign: excitatory, init: 1.0, doc: 'SDQ -> DVA chemical gain; 2 cell pairs, mean count 5.5'}
  SDQ_RIS: {sign: excitatory, init: 1.0, doc: 'SDQ -> RIS chemical gain; 1 cell pairs, mean count 8'}
  SDQ_PVR: {sign: excitatory, init: 1.0, doc: 'SDQ -> PVR chemical gain; 1 cell pairs, mean count 1'}
  ALM_SMBD: {sign: excitatory, init: 1.0, doc: 'ALM -> SMBD chemical gain; 1 cell pairs, mean count 2'}
  ALM_AIM: {sign: excitatory, init: 1.0, doc: 'ALM -> AIM chemical gain; 1 cell pairs, mean count 1'}
  ALM_AVD: {sign: excitatory, init: 1.0, doc: 'ALM -> AVD chemical gain; 1 cell pairs, mean count 3'}
  ALM_RIC: {sign: excitatory, init: 1.0, doc: 'ALM -> RIC chemical gain; 2 cell pairs, mean count 2.5'}
  ALM_AVE: {sign: excitatory, init: 1.0, doc: 'ALM -> AVE chemical gain; 1 cell pairs, mean count 3'}
  ALM_RMG: {sign: excitatory, init: 1.0, doc: 'ALM -> RMG chemical gain; 1 cell pairs, mean count 3'}
  ALM_SDQ: {sign: excitatory, init: 1.0, doc: 'ALM -> SDQ chemical gain; 1 cell pairs, mean count 2'}
  ALM_ALM: {sign: excitatory, init: 1.0, doc: 'ALM -> ALM chemical gain; 1 cell pairs, mean count 1'}
  ALM_RIF: {sign: excitatory, init: 1.0, doc: 'ALM -> RIF chemical gain; 1 cell pairs, mean count 2'}
  FLP_AIB: {sign: excitatory, init: 1.0, doc: 'FLP -> AIB chemical gain; 2 cell pairs, mean count 3'}
  FLP_AVB: {sign: excitatory, init: 1.0, doc: 'FLP -> AVB chemical gain; 4 cell pairs, mean count 21.2'}
  FLP_AVA: {sign: excitatory, init: 1.0, doc: 'FLP -> AVA chemical gain; 4 cell pairs, mean count 28.5'}
  FLP_AVD: {sign: excitatory, init: 1.0, doc: 'FLP -> AVD chemical gain; 4 cell pairs, mean count 24.2'}
  FLP_ADE: {sign: excitatory, init: 1.0, doc: 'FLP -> ADE chemical gain; 3 cell pairs, mean count 10.3'}
  FLP_DVA: {sign: excitatory, init: 1.0, doc: 'FLP -> DVA chemical gain; 2 cell pairs, mean count 3.5'}
  FLP_RIS: {sign: excitatory, init: 1.0, doc: 'FLP -> RIS chemical gain; 1 cell pairs, mean count 1'}
  FLP_PVC: {sign: excitatory, init: 1.0, doc: 'FLP -> PVC chemical gain; 2 cell pairs, mean count 4'}
  FLP_FLP: {sign: excitatory, init: 1.0, doc: 'FLP -> FLP chemical gain; 2 cell pairs, mean count 8'}
  FLP_DD: {sign: excitatory, init: 1.0, doc: 'FLP -> DD chemical gain; 1 cell pairs, mean count 6'}
  FLP_VA: {sign: excitatory, init: 1.0, doc: 'FLP -> VA chemical gain; 1 cell pairs, mean count 5'}
  DVA_AIZ: {sign: excitatory, init: 1.0, doc: 'DVA -> AIZ chemical gain; 2 cell pairs, mean count 4'}
  DVA_SAAV: {sign: excitatory, init: 1.0, doc: 'DVA -> SAAV chemical gain; 2 cell pairs, mean count 2'}
  DVA_RIA: {sign: excitatory, init: 1.0, doc: 'DVA -> RIA chemical gain; 2 cell pairs, mean count 3.5'}
  DVA_RIR: {sign: excitatory, init: 1.0, doc: 'DVA -> RIR chemical gain; 1 cell pairs, mean count 4'}
  DVA_AUA: {sign: excitatory, init: 1.0, doc: 'DVA -> AUA chemical gain; 2 cell pairs, mean count 6'}
  DVA_AVB: {sign: excitatory, init: 1.0, doc: 'DVA -> AVB chemical gain; 2 cell pairs, mean count 1'}
  DVA_SMBD: {sign: excitatory, init: 1.0, doc: 'DVA -> SMBD chemical gain; 2 cell pairs, mean count 6'}
  DVA_SMBV: {sign: excitatory, init: 1.0, doc: 'DVA -> SMBV chemical gain; 2 cell pairs, mean count 5.5'}
  DVA_URX: {sign: excitatory, init: 1.0, doc: 'DVA -> URX chemical gain; 1 cell pairs, mean count 1'}
  DVA_SMDV: {sign: excitatory, init: 1.0, doc: 'DVA -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  DVA_PVP: {sign: excitatory, init: 1.0, doc: 'DVA -> PVP chemical gain; 1 cell pairs, mean count 3'}
  DVA_AVA: {sign: excitatory, init: 1.0, doc: 'DVA -> AVA chemical gain; 2 cell pairs, mean count 4'}
  DVA_AVD: {sign: excitatory, init: 1.0, doc: 'DVA -> AVD chemical gain; 1 cell pairs, mean count 2'}
  DVA_AVE: {sign: excitatory, init: 1.0, doc: 'DVA -> AVE chemical gain; 2 cell pairs, mean count 18'}
  DVA_PVC: {sign: excitatory, init: 1.0, doc: 'DVA -> PVC chemical gain; 2 cell pairs, mean count 2.5'}
  DVA_AQR: {sign: excitatory, init: 1.0, doc: 'DVA -> AQR chemical gain; 1 cell pairs, mean count 6'}
  DVA_SAAD: {sign: excitatory, init: 1.0, doc: 'DVA -> SAAD chemical gain; 1 cell pairs, mean count 5'}
  DVA_PVR: {sign: excitatory, init: 1.0, doc: 'DVA -> PVR chemical gain; 1 cell pairs, mean count 2'}
  DVA_DB: {sign: excitatory, init: 1.0, doc: 'DVA -> DB chemical gain; 4 cell pairs, mean count 1.75'}
  DVA_VA: {sign: excitatory, init: 1.0, doc: 'DVA -> VA chemical gain; 4 cell pairs, mean count 1.25'}
  DVA_PDE: {sign: excitatory, init: 1.0, doc: 'DVA -> PDE chemical gain; 1 cell pairs, mean count 2'}
  DVA_VB: {sign: excitatory, init: 1.0, doc: 'DVA -> VB chemical gain; 3 cell pairs, mean count 1.33'}
  DVA_URYD: {sign: excitatory, init: 1.0, doc: 'DVA -> URYD chemical gain; 1 cell pairs, mean count 3'}
  DVA_RIM: {sign: excitatory, init: 1.0, doc: 'DVA -> RIM chemical gain; 1 cell pairs, mean count 5'}
  DVA_SABD: {sign: excitatory, init: 1.0, doc: 'DVA -> SABD chemical gain; 1 cell pairs, mean count 2'}
  DVA_DA: {sign: excitatory, init: 1.0, doc: 'DVA -> DA chemical gain; 1 cell pairs, mean count 1'}
  DVA_MV: {sign: excitatory, init: 1.0, doc: 'DVA -> MV chemical gain; 1 cell pairs, mean count 2'}
  RIS_CEPV: {sign: inhibitory, init: -1.0, doc: 'RIS -> CEPV chemical gain; 2 cell pairs, mean count 5.5'}
  RIS_RIB: {sign: inhibitory, init: -1.0, doc: 'RIS -> RIB chemical gain; 2 cell pairs, mean count 13'}
  RIS_CEPD: {sign: inhibitory, init: -1.0, doc: 'RIS -> CEPD chemical gain; 2 cell pairs, mean count 2.5'}
  RIS_URYV: {sign: inhibitory, init: -1.0, doc: 'RIS -> URYV chemical gain; 1 cell pairs, mean count 5'}
  RIS_OLL: {sign: inhibitory, init: -1.0, doc: 'RIS -> OLL chemical gain; 1 cell pairs, mean count 5'}
  RIS_SMDV: {sign: inhibitory, init: -1.0, doc: 'RIS -> SMDV chemical gain; 2 cell pairs, mean count 1'}
  RIS_RIM: {sign: inhibitory, init: -1.0, doc: 'RIS -> RIM chemical gain; 2 cell pairs, mean count 12.5'}
  RIS_AVE: {sign: inhibitory, init: -1.0, doc: 'RIS -> AVE chemical gain; 2 cell pairs, mean count 17.5'}
  RIS_RMDD: {sign: inhibitory, init: -1.0, doc: 'RIS -> RMDD chemical gain; 2 cell pairs, mean count 1'}
  RIS_RMD: {sign: inhibitory, init: -1.0, doc: 'RIS -> RMD chemical gain; 2 cell pairs, mean count 13'}
  RIS_SMDD: {sign: inhibitory, init: -1.0, doc: 'RIS -> SMDD chemical gain; 2 cell pairs, mean count 3.5'}
  RIS_RIS: {sign: inhibitory, init: -1.0, doc: 'RIS -> RIS chemical gain; 1 cell pairs, mean count 3'}
  RIS_AVK: {sign: inhibitory, init: -1.0, doc: 'RIS -> AVK chemical gain; 2 cell pairs, mean count 9.5'}
  RIS_AVL: {sign: inhibitory, init: -1.0, doc: 'RIS -> AVL chemical gain; 1 cell pairs, mean count 9'}
  RIS_RMEV: {sign: inhibitory, init: -1.0, doc: 'RIS -> RMEV chemical gain; 1 cell pairs, mean count 3'}
  RIS_URYD: {sign: inhibitory, init: -1.0, doc: 'RIS -> URYD chemical gain; 1 cell pairs, mean count 1'}
  PVR_RIP: {sign: excitatory, init: 1.0, doc: 'PVR -> RIP chemical gain; 2 cell pairs, mean count 17.5'}
  PVR_CEPV: {sign: excitatory, init: 1.0, doc: 'PVR -> CEPV chemical gain; 1 cell pairs, mean count 2'}
  PVR_AVB: {sign: excitatory, init: 1.0, doc: 'PVR -> AVB chemical gain; 2 cell pairs, mean count 17'}
  PVR_ADA: {sign: excitatory, init: 1.0, doc: 'PVR -> ADA chemical gain; 1 cell pairs, mean count 1'}
  PVR_PVC: {sign: excitatory, init: 1.0, doc: 'PVR -> PVC chemical gain; 1 cell pairs, mean count 4'}
  PVR_AVJ: {sign: excitatory, init: 1.0, doc: 'PVR -> AVJ chemical gain; 2 cell pairs, mean count 8'}
  PVR_ALM: {sign: excitatory, init: 1.0, doc: 'PVR -> ALM chemical gain; 1 cell pairs, mean count 2'}
  PVR_DVA: {sign: excitatory, init: 1.0, doc: 'PVR -> DVA chemical gain; 1 cell pairs, mean count 2'}
  PVR_PVR: {sign: excitatory, init: 1.0, doc: 'PVR -> PVR chemical gain; 1 cell pairs, mean count 1'}
  PVR_SDQ: {sign: excitatory, init: 1.0, doc: 'PVR -> SDQ chemical gain; 1 cell pairs, mean count 5'}
  PVR_DB: {sign: excitatory, init: 1.0, doc: 'PVR -> DB chemical gain; 4 cell pairs, mean count 2'}
  PVR_AVK: {sign: excitatory, init: 1.0, doc: 'PVR -> AVK chemical gain; 1 cell pairs, mean count 1'}
  PVR_VB: {sign: excitatory, init: 1.0, doc: 'PVR -> VB chemical gain; 2 cell pairs, mean count 1.5'}
  PVR_PVM: {sign: excitatory, init: 1.0, doc: 'PVR -> PVM chemical gain; 1 cell pairs, mean count 1'}
  PVR_PDE: {sign: excitatory, init: 1.0, doc: 'PVR -> PDE chemical gain; 1 cell pairs, mean count 1'}
  PVR_SABD: {sign: excitatory, init: 1.0, doc: 'PVR -> SABD chemical gain; 1 cell pairs, mean count 2'}
  PVR_DA: {sign: excitatory, init: 1.0, doc: 'PVR -> DA chemical gain; 2 cell pairs, mean count 1.5'}
  PVR_URAD: {sign: excitatory, init: 1.0, doc: 'PVR -> URAD chemical gain; 1 cell pairs, mean count 3'}
  PVR_IL1D: {sign: excitatory, init: 1.0, doc: 'PVR -> IL1D chemical gain; 1 cell pairs, mean count 5'}
  PVR_IL1V: {sign: excitatory, init: 1.0, doc: 'PVR -> IL1V chemical gain; 2 cell pairs, mean count 9'}
  PVR_MV: {sign: excitatory, init: 1.0, doc: 'PVR -> MV chemical gain; 1 cell pairs, mean count 1'}
  SDQ_ADL: {sign: excitatory, init: 1.0, doc: 'SDQ -> ADL chemical gain; 1 cell pairs, mean count 1'}
  SDQ_RMH: {sign: excitatory, init: 1.0, doc: 'SDQ -> RMH chemical gain; 2 cell pairs, mean count 11'}
  SDQ_SDQ: {sign: excitatory, init: 1.0, doc: 'SDQ -> SDQ chemical gain; 1 cell pairs, mean count 4'}
  SDQ_MV: {sign: excitatory, init: 1.0, doc: 'SDQ -> MV chemical gain; 1 cell pairs, mean count 1'}
  RMH_AIB: {sign: excitatory, init: 1.0, doc: 'RMH -> AIB chemical gain; 1 cell pairs, mean count 3'}
  RMH_RMG: {sign: excitatory, init: 1.0, doc: 'RMH -> RMG chemical gain; 1 cell pairs, mean count 8'}
  RMH_RMH: {sign: excitatory, init: 1.0, doc: 'RMH -> RMH chemical gain; 1 cell pairs, mean count 3'}
  RMH_CEPV: {sign: excitatory, init: 1.0, doc: 'RMH -> CEPV chemical gain; 1 cell pairs, mean count 1'}
  RMH_SMDD: {sign: excitatory, init: 1.0, doc: 'RMH -> SMDD chemical gain; 1 cell pairs, mean count 3'}
  RMH_RME: {sign: excitatory, init: 1.0, doc: 'RMH -> RME chemical gain; 1 cell pairs, mean count 4'}
  RMH_MV: {sign: excitatory, init: 1.0, doc: 'RMH -> MV chemical gain; 1 cell pairs, mean count 3'}
  PVP_ADA: {sign: excitatory, init: 1.0, doc: 'PVP -> ADA chemical gain; 1 cell pairs, mean count 1'}
  PVP_RIR: {sign: excitatory, init: 1.0, doc: 'PVP -> RIR chemical gain; 1 cell pairs, mean count 1'}
  PVP_AVD: {sign: excitatory, init: 1.0, doc: 'PVP -> AVD chemical gain; 1 cell pairs, mean count 3'}
  PVP_PVD: {sign: excitatory, init: 1.0, doc: 'PVP -> PVD chemical gain; 1 cell pairs, mean count 1'}
  PVC_AVH: {sign: excitatory, init: 1.0, doc: 'PVC -> AVH chemical gain; 1 cell pairs, mean count 1'}
  PVC_PVP: {sign: excitatory, init: 1.0, doc: 'PVC -> PVP chemical gain; 1 cell pairs, mean count 1'}
  PVC_AQR: {sign: excitatory, init: 1.0, doc: 'PVC -> AQR chemical gain; 1 cell pairs, mean count 2'}
  PVC_FLP: {sign: excitatory, init: 1.0, doc: 'PVC -> FLP chemical gain; 1 cell pairs, mean count 2'}
  PVC_PVR: {sign: excitatory, init: 1.0, doc: 'PVC -> PVR chemical gain; 1 cell pairs, mean count 1'}
  PVC_LUA: {sign: excitatory, init: 1.0, doc: 'PVC -> LUA chemical gain; 1 cell pairs, mean count 1'}
  PVC_PVD: {sign: excitatory, init: 1.0, doc: 'PVC -> PVD chemical gain; 2 cell pairs, mean count 1.5'}
  PVC_AVL: {sign: excitatory, init: 1.0, doc: 'PVC -> AVL chemical gain; 1 cell pairs, mean count 1'}
  PVC_PVW: {sign: excitatory, init: 1.0, doc: 'PVC -> PVW chemical gain; 1 cell pairs, mean count 1'}
  PQR_AVH: {sign: excitatory, init: 1.0, doc: 'PQR -> AVH chemical gain; 1 cell pairs, mean count 1'}
  PQR_PVP: {sign: excitatory, init: 1.0, doc: 'PQR -> PVP chemical gain; 1 cell pairs, mean count 1'}
  PQR_AVA: {sign: excitatory, init: 1.0, doc: 'PQR -> AVA chemical gain; 2 cell pairs, mean count 24.5'}
  PQR_AVD: {sign: excitatory, init: 1.0, doc: 'PQR -> AVD chemical gain; 2 cell pairs, mean count 17.5'}
  PQR_PVC: {sign: excitatory, init: 1.0, doc: 'PQR -> PVC chemical gain; 2 cell pairs, mean count 1'}
  PQR_AVJ: {sign: excitatory, init: 1.0, doc: 'PQR -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  PQR_PHB: {sign: excitatory, init: 1.0, doc: 'PQR -> PHB chemical gain; 1 cell pairs, mean count 2'}
  PQR_LUA: {sign: excitatory, init: 1.0, doc: 'PQR -> LUA chemical gain; 1 cell pairs, mean count 3'}
  PQR_PVN: {sign: excitatory, init: 1.0, doc: 'PQR -> PVN chemical gain; 1 cell pairs, mean count 2'}
  PQR_AVG: {sign: excitatory, init: 1.0, doc: 'PQR -> AVG chemical gain; 1 cell pairs, mean count 1'}
  PQR_DA: {sign: excitatory, init: 1.0, doc: 'PQR -> DA chemical gain; 1 cell pairs, mean count 1'}
  PQR_DB: {sign: excitatory, init: 1.0, doc: 'PQR -> DB chemical gain; 1 cell pairs, mean count 2'}
  PQR_AS: {sign: excitatory, init: 1.0, doc: 'PQR -> AS chemical gain; 1 cell pairs, mean count 2'}
  PHB_AVA: {sign: excitatory, init: 1.0, doc: 'PHB -> AVA chemical gain; 4 cell pairs, mean count 38.5'}
  PHB_AVD: {sign: excitatory, init: 1.0, doc: 'PHB -> AVD chemical gain; 4 cell pairs, mean count 4.75'}
  PHB_PVC: {sign: excitatory, init: 1.0, doc: 'PHB -> PVC chemical gain; 3 cell pairs, mean count 43.7'}
  PHB_PVN: {sign: excitatory, init: 1.0, doc: 'PHB -> PVN chemical gain; 1 cell pairs, mean count 1'}
  PHB_AVG: {sign: excitatory, init: 1.0, doc: 'PHB -> AVG chemical gain; 1 cell pairs, mean count 1'}
  PHB_DA: {sign: excitatory, init: 1.0, doc: 'PHB -> DA chemical gain; 1 cell pairs, mean count 1'}
  PHB_AS: {sign: excitatory, init: 1.0, doc: 'PHB -> AS chemical gain; 1 cell pairs, mean count 1'}
  PHB_VA: {sign: excitatory, init: 1.0, doc: 'PHB -> VA chemical gain; 2 cell pairs, mean count 3'}
  PHB_PHB: {sign: excitatory, init: 1.0, doc: 'PHB -> PHB chemical gain; 2 cell pairs, mean count 3.5'}
  LUA_AVA: {sign: excitatory, init: 1.0, doc: 'LUA -> AVA chemical gain; 4 cell pairs, mean count 23.5'}
  LUA_AVD: {sign: excitatory, init: 1.0, doc: 'LUA -> AVD chemical gain; 4 cell pairs, mean count 13'}
  LUA_AVJ: {sign: excitatory, init: 1.0, doc: 'LUA -> AVJ chemical gain; 3 cell pairs, mean count 3'}
  LUA_PVR: {sign: excitatory, init: 1.0, doc: 'LUA -> PVR chemical gain; 1 cell pairs, mean count 2'}
  LUA_PVC: {sign: excitatory, init: 1.0, doc: 'LUA -> PVC chemical gain; 1 cell pairs, mean count 9'}
  LUA_PQR: {sign: excitatory, init: 1.0, doc: 'LUA -> PQR chemical gain; 1 cell pairs, mean count 7'}
  LUA_PVN: {sign: excitatory, init: 1.0, doc: 'LUA -> PVN chemical gain; 2 cell pairs, mean count 1'}
  LUA_PVW: {sign: excitatory, init: 1.0, doc: 'LUA -> PVW chemical gain; 3 cell pairs, mean count 2'}
  LUA_PDB: {sign: excitatory, init: 1.0, doc: 'LUA -> PDB chemical gain; 1 cell pairs, mean count 2'}
  PVN_AVB: {sign: excitatory, init: 1.0, doc: 'PVN -> AVB chemical gain; 2 cell pairs, mean count 1.5'}
  PVN_PVP: {sign: excitatory, init: 1.0, doc: 'PVN -> PVP chemical gain; 1 cell pairs, mean count 1'}
  PVN_AVA: {sign: excitatory, init: 1.0, doc: 'PVN -> AVA chemical gain; 2 cell pairs, mean count 5.5'}
  PVN_AVD: {sign: excitatory, init: 1.0, doc: 'PVN -> AVD chemical gain; 4 cell pairs, mean count 4'}
  PVN_PVC: {sign: excitatory, init: 1.0, doc: 'PVN -> PVC chemical gain; 2 cell pairs, mean count 3.5'}
  PVN_AVJ: {sign: excitatory, init: 1.0, doc: 'PVN -> AVJ chemical gain; 4 cell pairs, mean count 4'}
  PVN_PQR: {sign: excitatory, init: 1.0, doc: 'PVN -> PQR chemical gain; 2 cell pairs, mean count 4.5'}
  PVN_AVG: {sign: excitatory, init: 1.0, doc: 'PVN -> AVG chemical gain; 1 cell pairs, mean count 2'}
  PVN_BDU: {sign: excitatory, init: 1.0, doc: 'PVN -> BDU chemical gain; 3 cell pairs, mean count 2.67'}
  PVN_PVN: {sign: excitatory, init: 1.0, doc: 'PVN -> PVN chemical gain; 2 cell pairs, mean count 5'}
  PVN_DD: {sign: excitatory, init: 1.0, doc: 'PVN -> DD chemical gain; 2 cell pairs, mean count 3'}
  PVN_VA: {sign: excitatory, init: 1.0, doc: 'PVN -> VA chemical gain; 3 cell pairs, mean count 1'}
  PVN_PVD: {sign: excitatory, init: 1.0, doc: 'PVN -> PVD chemical gain; 2 cell pairs, mean count 4'}
  PVN_AVL: {sign: excitatory, init: 1.0, doc: 'PVN -> AVL chemical gain; 2 cell pairs, mean count 2'}
  PVN_PVT: {sign: excitatory, init: 1.0, doc: 'PVN -> PVT chemical gain; 2 cell pairs, mean count 4.5'}
  PVN_LUA: {sign: excitatory, init: 1.0, doc: 'PVN -> LUA chemical gain; 1 cell pairs, mean count 3'}
  PVN_MV: {sign: excitatory, init: 1.0, doc: 'PVN -> MV chemical gain; 7 cell pairs, mean count 2.43'}
  PVN_PVW: {sign: excitatory, init: 1.0, doc: 'PVN -> PVW chemical gain; 4 cell pairs, mean count 4'}
  PVN_VD: {sign: excitatory, init: 1.0, doc: 'PVN -> VD chemical gain; 7 cell pairs, mean count 2'}
  AVG_PVQ: {sign: excitatory, init: 1.0, doc: 'AVG -> PVQ chemical gain; 1 cell pairs, mean count 2'}
  AVG_AVB: {sign: excitatory, init: 1.0, doc: 'AVG -> AVB chemical gain; 2 cell pairs, mean count 4'}
  AVG_AVA: {sign: excitatory, init: 1.0, doc: 'AVG -> AVA chemical gain; 2 cell pairs, mean count 3'}
  AVG_AVF: {sign: excitatory, init: 1.0, doc: 'AVG -> AVF chemical gain; 1 cell pairs, mean count 3'}
  AVG_AVD: {sign: excitatory, init: 1.0, doc: 'AVG -> AVD chemical gain; 2 cell pairs, mean count 2'}
  AVG_AVE: {sign: excitatory, init: 1.0, doc: 'AVG -> AVE chemical gain; 2 cell pairs, mean count 1.5'}
  AVG_PVC: {sign: excitatory, init: 1.0, doc: 'AVG -> PVC chemical gain; 2 cell pairs, mean count 1.5'}
  AVG_AVJ: {sign: excitatory, init: 1.0, doc: 'AVG -> AVJ chemical gain; 2 cell pairs, mean count 5'}
  AVG_PVN: {sign: excitatory, init: 1.0, doc: 'AVG -> PVN chemical gain; 2 cell pairs, mean count 3'}
  AVG_AVG: {sign: excitatory, init: 1.0, doc: 'AVG -> AVG chemical gain; 1 cell pairs, mean count 2'}
  AVG_DA: {sign: excitatory, init: 1.0, doc: 'AVG -> DA chemical gain; 1 cell pairs, mean count 1'}
  AVG_VA: {sign: excitatory, init: 1.0, doc: 'AVG -> VA chemical gain; 1 cell pairs, mean count 1'}
  AVG_PHA: {sign: excitatory, init: 1.0, doc: 'AVG -> PHA chemical gain; 1 cell pairs, mean count 3'}
  AVG_PVT: {sign: excitatory, init: 1.0, doc: 'AVG -> PVT chemical gain; 1 cell pairs, mean count 2'}
  AVG_DVC: {sign: excitatory, init: 1.0, doc: 'AVG -> DVC chemical gain; 1 cell pairs, mean count 2'}
  AVG_MV: {sign: excitatory, init: 1.0, doc: 'AVG -> MV chemical gain; 4 cell pairs, mean count 1.75'}
  AVG_VC: {sign: excitatory, init: 1.0, doc: 'AVG -> VC chemical gain; 1 cell pairs, mean count 2'}
  DA_DB: {sign: excitatory, init: 1.0, doc: 'DA -> DB chemical gain; 9 cell pairs, mean count 1.33'}
  DA_DD: {sign: excitatory, init: 1.0, doc: 'DA -> DD chemical gain; 10 cell pairs, mean count 6'}
  DA_VD: {sign: excitatory, init: 1.0, doc: 'DA -> VD chemical gain; 28 cell pairs, mean count 10.3'}
  DA_DA: {sign: excitatory, init: 1.0, doc: 'DA -> DA chemical gain; 7 cell pairs, mean count 1.14'}
  DA_MD: {sign: excitatory, init: 1.0, doc: 'DA -> MD chemical gain; 9 cell pairs, mean count 38.4'}
  DB_AS: {sign: excitatory, init: 1.0, doc: 'DB -> AS chemical gain; 13 cell pairs, mean count 4.15'}
  DB_VD: {sign: excitatory, init: 1.0, doc: 'DB -> VD chemical gain; 22 cell pairs, mean count 10.7'}
  DB_DA: {sign: excitatory, init: 1.0, doc: 'DB -> DA chemical gain; 14 cell pairs, mean count 4.71'}
  DB_DD: {sign: excitatory, init: 1.0, doc: 'DB -> DD chemical gain; 11 cell pairs, mean count 9.45'}
  DB_MD: {sign: excitatory, init: 1.0, doc: 'DB -> MD chemical gain; 7 cell pairs, mean count 24.3'}
  AS_DB: {sign: excitatory, init: 1.0, doc: 'AS -> DB chemical gain; 5 cell pairs, mean count 1.6'}
  AS_DD: {sign: excitatory, init: 1.0, doc: 'AS -> DD chemical gain; 8 cell pairs, mean count 2.5'}
  AS_VD: {sign: excitatory, init: 1.0, doc: 'AS -> VD chemical gain; 13 cell pairs, mean count 16.9'}
  AS_MD: {sign: excitatory, init: 1.0, doc: 'AS -> MD chemical gain; 11 cell pairs, mean count 15.8'}
  CEPV_RIB: {sign: unsigned, init: 1.0, doc: 'CEPV -> RIB chemical gain; 1 cell pairs, mean count 3'}
  CEPV_URX: {sign: unsigned, init: 1.0, doc: 'CEPV -> URX chemical gain; 1 cell pairs, mean count 2'}
  CEPV_RMG: {sign: unsigned, init: 1.0, doc: 'CEPV -> RMG chemical gain; 1 cell pairs, mean count 2'}
  CEPV_PVR: {sign: unsigned, init: 1.0, doc: 'CEPV -> PVR chemical gain; 1 cell pairs, mean count 3'}
  CEPV_SMDV: {sign: unsigned, init: 1.0, doc: 'CEPV -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  CEPV_RMDV: {sign: unsigned, init: 1.0, doc: 'CEPV -> RMDV chemical gain; 1 cell pairs, mean count 8'}
  RIF_AVH: {sign: excitatory, init: 1.0, doc: 'RIF -> AVH chemical gain; 1 cell pairs, mean count 1'}
  RIF_ALM: {sign: excitatory, init: 1.0, doc: 'RIF -> ALM chemical gain; 1 cell pairs, mean count 5'}
  RIF_MD: {sign: excitatory, init: 1.0, doc: 'RIF -> MD chemical gain; 1 cell pairs, mean count 2'}
  BDU_HSN: {sign: unsigned, init: 1.0, doc: 'BDU -> HSN chemical gain; 2 cell pairs, mean count 5.5'}
  BDU_ADA: {sign: unsigned, init: 1.0, doc: 'BDU -> ADA chemical gain; 1 cell pairs, mean count 2'}
  BDU_AVH: {sign: unsigned, init: 1.0, doc: 'BDU -> AVH chemical gain; 2 cell pairs, mean count 2'}
  BDU_AVJ: {sign: unsigned, init: 1.0, doc: 'BDU -> AVJ chemical gain; 2 cell pairs, mean count 3.5'}
  BDU_RMG: {sign: unsigned, init: 1.0, doc: 'BDU -> RMG chemical gain; 1 cell pairs, mean count 3'}
  BDU_SAAD: {sign: unsigned, init: 1.0, doc: 'BDU -> SAAD chemical gain; 1 cell pairs, mean count 3'}
  BDU_ALM: {sign: unsigned, init: 1.0, doc: 'BDU -> ALM chemical gain; 2 cell pairs, mean count 2.5'}
  BDU_PVN: {sign: unsigned, init: 1.0, doc: 'BDU -> PVN chemical gain; 4 cell pairs, mean count 5.5'}
  BDU_RIF: {sign: unsigned, init: 1.0, doc: 'BDU -> RIF chemical gain; 1 cell pairs, mean count 2'}
  BDU_ADE: {sign: unsigned, init: 1.0, doc: 'BDU -> ADE chemical gain; 2 cell pairs, mean count 5'}
  BDU_MD: {sign: unsigned, init: 1.0, doc: 'BDU -> MD chemical gain; 2 cell pairs, mean count 2'}
  BDU_URAD: {sign: unsigned, init: 1.0, doc: 'BDU -> URAD chemical gain; 2 cell pairs, mean count 3'}
  BDU_CEPV: {sign: unsigned, init: 1.0, doc: 'BDU -> CEPV chemical gain; 1 cell pairs, mean count 1'}
  BDU_AVB: {sign: unsigned, init: 1.0, doc: 'BDU -> AVB chemical gain; 1 cell pairs, mean count 1'}
  BDU_AVA: {sign: unsigned, init: 1.0, doc: 'BDU -> AVA chemical gain; 1 cell pairs, mean count 7'}
  BDU_PVC: {sign: unsigned, init: 1.0, doc: 'BDU -> PVC chemical gain; 1 cell pairs, mean count 3'}
  BDU_SDQ: {sign: unsigned, init: 1.0, doc: 'BDU -> SDQ chemical gain; 1 cell pairs, mean count 2'}
  SMDD_SAAV: {sign: unsigned, init: 1.0, doc: 'SMDD -> SAAV chemical gain; 1 cell pairs, mean count 1'}
  SMDD_URYD: {sign: unsigned, init: 1.0, doc: 'SMDD -> URYD chemical gain; 1 cell pairs, mean count 1'}
  AVM_AVB: {sign: excitatory, init: 1.0, doc: 'AVM -> AVB chemical gain; 2 cell pairs, mean count 11'}
  AVM_AVH: {sign: excitatory, init: 1.0, doc: 'AVM -> AVH chemical gain; 1 cell pairs, mean count 3'}
  AVM_AVD: {sign: excitatory, init: 1.0, doc: 'AVM -> AVD chemical gain; 2 cell pairs, mean count 1'}
  AVM_PVC: {sign: excitatory, init: 1.0, doc: 'AVM -> PVC chemical gain; 2 cell pairs, mean count 13.5'}
  AVM_AVJ: {sign: excitatory, init: 1.0, doc: 'AVM -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  AVM_SIBV: {sign: excitatory, init: 1.0, doc: 'AVM -> SIBV chemical gain; 1 cell pairs, mean count 4'}
  AVM_RID: {sign: excitatory, init: 1.0, doc: 'AVM -> RID chemical gain; 1 cell pairs, mean count 2'}
  AVM_ADE: {sign: excitatory, init: 1.0, doc: 'AVM -> ADE chemical gain; 1 cell pairs, mean count 4'}
  AVM_PVR: {sign: excitatory, init: 1.0, doc: 'AVM -> PVR chemical gain; 1 cell pairs, mean count 6'}
  AVM_PVN: {sign: excitatory, init: 1.0, doc: 'AVM -> PVN chemical gain; 2 cell pairs, mean count 3.5'}
  AVM_BDU: {sign: excitatory, init: 1.0, doc: 'AVM -> BDU chemical gain; 2 cell pairs, mean count 4'}
  AVM_AVK: {sign: excitatory, init: 1.0, doc: 'AVM -> AVK chemical gain; 1 cell pairs, mean count 1'}
  AVM_DA: {sign: excitatory, init: 1.0, doc: 'AVM -> DA chemical gain; 1 cell pairs, mean count 2'}
  AVM_VA: {sign: excitatory, init: 1.0, doc: 'AVM -> VA chemical gain; 1 cell pairs, mean count 1'}
  AVM_VB: {sign: excitatory, init: 1.0, doc: 'AVM -> VB chemical gain; 1 cell pairs, mean count 1'}
  PVN_CEPD: {sign: excitatory, init: 1.0, doc: 'PVN -> CEPD chemical gain; 1 cell pairs, mean count 2'}
  PVN_HSN: {sign: excitatory, init: 1.0, doc: 'PVN -> HSN chemical gain; 1 cell pairs, mean count 1'}
  PVN_URX: {sign: excitatory, init: 1.0, doc: 'PVN -> URX chemical gain; 1 cell pairs, mean count 2'}
  PVN_AVE: {sign: excitatory, init: 1.0, doc: 'PVN -> AVE chemical gain; 1 cell pairs, mean count 5'}
  PVN_ALM: {sign: excitatory, init: 1.0, doc: 'PVN -> ALM chemical gain; 1 cell pairs, mean count 2'}
  PVN_PVR: {sign: excitatory, init: 1.0, doc: 'PVN -> PVR chemical gain; 1 cell pairs, mean count 1'}
  PVN_DB: {sign: excitatory, init: 1.0, doc: 'PVN -> DB chemical gain; 1 cell pairs, mean count 1'}
  PVN_URB: {sign: excitatory, init: 1.0, doc: 'PVN -> URB chemical gain; 1 cell pairs, mean count 2'}
  PVN_VC: {sign: excitatory, init: 1.0, doc: 'PVN -> VC chemical gain; 1 cell pairs, mean count 1'}
  AVK_RMF: {sign: unsigned, init: 1.0, doc: 'AVK -> RMF chemical gain; 2 cell pairs, mean count 2'}
  AVK_AVB: {sign: unsigned, init: 1.0, doc: 'AVK -> AVB chemical gain; 1 cell pairs, mean count 2'}
  AVK_RIV: {sign: unsigned, init: 1.0, doc: 'AVK -> RIV chemical gain; 1 cell pairs, mean count 5'}
  AVK_RIM: {sign: unsigned, init: 1.0, doc: 'AVK -> RIM chemical gain; 4 cell pairs, mean count 3.25'}
  AVK_AVE: {sign: unsigned, init: 1.0, doc: 'AVK -> AVE chemical gain; 2 cell pairs, mean count 3'}
  AVK_SIAV: {sign: unsigned, init: 1.0, doc: 'AVK -> SIAV chemical gain; 1 cell pairs, mean count 2'}
  AVK_SAAD: {sign: unsigned, init: 1.0, doc: 'AVK -> SAAD chemical gain; 3 cell pairs, mean count 2'}
  AVK_DVA: {sign: unsigned, init: 1.0, doc: 'AVK -> DVA chemical gain; 1 cell pairs, mean count 1'}
  AVK_AVM: {sign: unsigned, init: 1.0, doc: 'AVK -> AVM chemical gain; 1 cell pairs, mean count 2'}
  AVK_PDE: {sign: unsigned, init: 1.0, doc: 'AVK -> PDE chemical gain; 2 cell pairs, mean count 1.5'}
  AVK_VB: {sign: unsigned, init: 1.0, doc: 'AVK -> VB chemical gain; 1 cell pairs, mean count 3'}
  AVK_RMD: {sign: unsigned, init: 1.0, doc: 'AVK -> RMD chemical gain; 3 cell pairs, mean count 1.33'}
  AVK_SIBD: {sign: unsigned, init: 1.0, doc: 'AVK -> SIBD chemical gain; 1 cell pairs, mean count 2'}
  AVK_MV: {sign: unsigned, init: 1.0, doc: 'AVK -> MV chemical gain; 7 cell pairs, mean count 2.14'}
  DA_FLP: {sign: excitatory, init: 1.0, doc: 'DA -> FLP chemical gain; 1 cell pairs, mean count 2'}
  DA_AS: {sign: excitatory, init: 1.0, doc: 'DA -> AS chemical gain; 4 cell pairs, mean count 4.25'}
  VA_AVA: {sign: excitatory, init: 1.0, doc: 'VA -> AVA chemical gain; 4 cell pairs, mean count 1.5'}
  VA_MV: {sign: excitatory, init: 1.0, doc: 'VA -> MV chemical gain; 12 cell pairs, mean count 26.5'}
  VA_DD: {sign: excitatory, init: 1.0, doc: 'VA -> DD chemical gain; 19 cell pairs, mean count 11.4'}
  VA_VA: {sign: excitatory, init: 1.0, doc: 'VA -> VA chemical gain; 6 cell pairs, mean count 2.33'}
  VA_VB: {sign: excitatory, init: 1.0, doc: 'VA -> VB chemical gain; 17 cell pairs, mean count 2.35'}
  VA_VD: {sign: excitatory, init: 1.0, doc: 'VA -> VD chemical gain; 24 cell pairs, mean count 5.71'}
  VB_MV: {sign: excitatory, init: 1.0, doc: 'VB -> MV chemical gain; 11 cell pairs, mean count 30.7'}
  VB_DD: {sign: excitatory, init: 1.0, doc: 'VB -> DD chemical gain; 16 cell pairs, mean count 18.1'}
  VB_VA: {sign: excitatory, init: 1.0, doc: 'VB -> VA chemical gain; 19 cell pairs, mean count 3.32'}
  VB_VD: {sign: excitatory, init: 1.0, doc: 'VB -> VD chemical gain; 21 cell pairs, mean count 6.71'}
  PVM_PVC: {sign: unsigned, init: 1.0, doc: 'PVM -> PVC chemical gain; 2 cell pairs, mean count 1.5'}
  PVM_DVA: {sign: unsigned, init: 1.0, doc: 'PVM -> DVA chemical gain; 1 cell pairs, mean count 3'}
  PVM_PVR: {sign: unsigned, init: 1.0, doc: 'PVM -> PVR chemical gain; 1 cell pairs, mean count 3'}
  PVM_AVM: {sign: unsigned, init: 1.0, doc: 'PVM -> AVM chemical gain; 1 cell pairs, mean count 2'}
  PVM_AVK: {sign: unsigned, init: 1.0, doc: 'PVM -> AVK chemical gain; 1 cell pairs, mean count 15'}
  PVM_PVM: {sign: unsigned, init: 1.0, doc: 'PVM -> PVM chemical gain; 1 cell pairs, mean count 6'}
  PVM_PDE: {sign: unsigned, init: 1.0, doc: 'PVM -> PDE chemical gain; 2 cell pairs, mean count 8.5'}
  PVM_MV: {sign: unsigned, init: 1.0, doc: 'PVM -> MV chemical gain; 1 cell pairs, mean count 2'}
  PDE_DVA: {sign: excitatory, init: 1.0, doc: 'PDE -> DVA chemical gain; 2 cell pairs, mean count 4'}
  PDE_PVR: {sign: excitatory, init: 1.0, doc: 'PDE -> PVR chemical gain; 1 cell pairs, mean count 2'}
  PDE_AVK: {sign: excitatory, init: 1.0, doc: 'PDE -> AVK chemical gain; 2 cell pairs, mean count 10.5'}
  PDE_PVM: {sign: excitatory, init: 1.0, doc: 'PDE -> PVM chemical gain; 2 cell pairs, mean count 2'}
  PDE_PDE: {sign: excitatory, init: 1.0, doc: 'PDE -> PDE chemical gain; 1 cell pairs, mean count 4'}
  PDE_PVC: {sign: excitatory, init: 1.0, doc: 'PDE -> PVC chemical gain; 2 cell pairs, mean count 1'}
  PDE_VB: {sign: excitatory, init: 1.0, doc: 'PDE -> VB chemical gain; 1 cell pairs, mean count 1'}
  PLM_AVA: {sign: excitatory, init: 1.0, doc: 'PLM -> AVA chemical gain; 4 cell pairs, mean count 4.25'}
  PLM_AVD: {sign: excitatory, init: 1.0, doc: 'PLM -> AVD chemical gain; 3 cell pairs, mean count 6'}
  PLM_DVA: {sign: excitatory, init: 1.0, doc: 'PLM -> DVA chemical gain; 2 cell pairs, mean count 14'}
  PLM_PDE: {sign: excitatory, init: 1.0, doc: 'PLM -> PDE chemical gain; 4 cell pairs, mean count 15.8'}
  PLM_VA: {sign: excitatory, init: 1.0, doc: 'PLM -> VA chemical gain; 1 cell pairs, mean count 6'}
  VA_AS: {sign: excitatory, init: 1.0, doc: 'VA -> AS chemical gain; 21 cell pairs, mean count 4.76'}
  FLP_ADA: {sign: excitatory, init: 1.0, doc: 'FLP -> ADA chemical gain; 2 cell pairs, mean count 1'}
  FLP_AVE: {sign: excitatory, init: 1.0, doc: 'FLP -> AVE chemical gain; 2 cell pairs, mean count 14'}
  FLP_AVJ: {sign: excitatory, init: 1.0, doc: 'FLP -> AVJ chemical gain; 2 cell pairs, mean count 2'}
  FLP_VB: {sign: excitatory, init: 1.0, doc: 'FLP -> VB chemical gain; 1 cell pairs, mean count 1'}
  ADE_SMBV: {sign: unsigned, init: 1.0, doc: 'ADE -> SMBV chemical gain; 1 cell pairs, mean count 2'}
  ADE_RIV: {sign: unsigned, init: 1.0, doc: 'ADE -> RIV chemical gain; 2 cell pairs, mean count 2'}
  ADE_RIH: {sign: unsigned, init: 1.0, doc: 'ADE -> RIH chemical gain; 1 cell pairs, mean count 3'}
  ADE_AVH: {sign: unsigned, init: 1.0, doc: 'ADE -> AVH chemical gain; 1 cell pairs, mean count 2'}
  ADE_SMBD: {sign: unsigned, init: 1.0, doc: 'ADE -> SMBD chemical gain; 1 cell pairs, mean count 1'}
  ADE_RMH: {sign: unsigned, init: 1.0, doc: 'ADE -> RMH chemical gain; 2 cell pairs, mean count 1.5'}
  ADE_SIAD: {sign: unsigned, init: 1.0, doc: 'ADE -> SIAD chemical gain; 1 cell pairs, mean count 2'}
  ADE_SAAD: {sign: unsigned, init: 1.0, doc: 'ADE -> SAAD chemical gain; 1 cell pairs, mean count 1'}
  ADE_ALM: {sign: unsigned, init: 1.0, doc: 'ADE -> ALM chemical gain; 1 cell pairs, mean count 1'}
  ADE_RIF: {sign: unsigned, init: 1.0, doc: 'ADE -> RIF chemical gain; 1 cell pairs, mean count 1'}
  ADE_BDU: {sign: unsigned, init: 1.0, doc: 'ADE -> BDU chemical gain; 1 cell pairs, mean count 1'}
  ADE_VB: {sign: unsigned, init: 1.0, doc: 'ADE -> VB chemical gain; 1 cell pairs, mean count 2'}
  ADE_AVL: {sign: unsigned, init: 1.0, doc: 'ADE -> AVL chemical gain; 1 cell pairs, mean count 1'}
  ADE_RME: {sign: unsigned, init: 1.0, doc: 'ADE -> RME chemical gain; 1 cell pairs, mean count 1'}
  ADE_SIBD: {sign: unsigned, init: 1.0, doc: 'ADE -> SIBD chemical gain; 1 cell pairs, mean count 2'}
  ADE_MV: {sign: unsigned, init: 1.0, doc: 'ADE -> MV chemical gain; 1 cell pairs, mean count 4'}
  DD_DA: {sign: inhibitory, init: -1.0, doc: 'DD -> DA chemical gain; 3 cell pairs, mean count 2'}
  DD_MD: {sign: inhibitory, init: -1.0, doc: 'DD -> MD chemical gain; 6 cell pairs, mean count 40.5'}
  DD_VD: {sign: inhibitory, init: -1.0, doc: 'DD -> VD chemical gain; 4 cell pairs, mean count 1.5'}
  VA_DA: {sign: excitatory, init: 1.0, doc: 'VA -> DA chemical gain; 3 cell pairs, mean count 9'}
  VB_RMF: {sign: excitatory, init: 1.0, doc: 'VB -> RMF chemical gain; 1 cell pairs, mean count 10'}
  VB_AIB: {sign: excitatory, init: 1.0, doc: 'VB -> AIB chemical gain; 1 cell pairs, mean count 2'}
  VB_ADA: {sign: excitatory, init: 1.0, doc: 'VB -> ADA chemical gain; 1 cell pairs, mean count 5'}
  VB_SMBV: {sign: excitatory, init: 1.0, doc: 'VB -> SMBV chemical gain; 1 cell pairs, mean count 3'}
  VB_RIM: {sign: excitatory, init: 1.0, doc: 'VB -> RIM chemical gain; 1 cell pairs, mean count 10'}
  VB_SAAD: {sign: excitatory, init: 1.0, doc: 'VB -> SAAD chemical gain; 2 cell pairs, mean count 11.5'}
  VB_SABD: {sign: excitatory, init: 1.0, doc: 'VB -> SABD chemical gain; 1 cell pairs, mean count 1'}
  VB_VB: {sign: excitatory, init: 1.0, doc: 'VB -> VB chemical gain; 3 cell pairs, mean count 1'}
  URYD_AIZ: {sign: excitatory, init: 1.0, doc: 'URYD -> AIZ chemical gain; 1 cell pairs, mean count 1'}
  URYD_RIB: {sign: excitatory, init: 1.0, doc: 'URYD -> RIB chemical gain; 2 cell pairs, mean count 4.5'}
  URYD_AVE: {sign: excitatory, init: 1.0, doc: 'URYD -> AVE chemical gain; 4 cell pairs, mean count 4.25'}
  URYD_IL1D: {sign: excitatory, init: 1.0, doc: 'URYD -> IL1D chemical gain; 2 cell pairs, mean count 4'}
  URYD_RMDD: {sign: excitatory, init: 1.0, doc: 'URYD -> RMDD chemical gain; 2 cell pairs, mean count 12'}
  URYD_SMDD: {sign: excitatory, init: 1.0, doc: 'URYD -> SMDD chemical gain; 3 cell pairs, mean count 5.33'}
  URYD_RMDV: {sign: excitatory, init: 1.0, doc: 'URYD -> RMDV chemical gain; 2 cell pairs, mean count 15'}
  URYD_OLL: {sign: excitatory, init: 1.0, doc: 'URYD -> OLL chemical gain; 1 cell pairs, mean count 3'}
  URYD_OLQD: {sign: excitatory, init: 1.0, doc: 'URYD -> OLQD chemical gain; 2 cell pairs, mean count 1.5'}
  RIM_ADA: {sign: unsigned, init: 1.0, doc: 'RIM -> ADA chemical gain; 1 cell pairs, mean count 9'}
  RIM_AVJ: {sign: unsigned, init: 1.0, doc: 'RIM -> AVJ chemical gain; 1 cell pairs, mean count 4'}
  RIM_RIS: {sign: unsigned, init: 1.0, doc: 'RIM -> RIS chemical gain; 1 cell pairs, mean count 2'}
  SABD_SAAD: {sign: excitatory, init: 1.0, doc: 'SABD -> SAAD chemical gain; 2 cell pairs, mean count 4'}
  SABD_MD: {sign: excitatory, init: 1.0, doc: 'SABD -> MD chemical gain; 8 cell pairs, mean count 41.2'}
  VA_PVC: {sign: excitatory, init: 1.0, doc: 'VA -> PVC chemical gain; 2 cell pairs, mean count 3.5'}
  VA_DB: {sign: excitatory, init: 1.0, doc: 'VA -> DB chemical gain; 1 cell pairs, mean count 10'}
  VA_PHC: {sign: excitatory, init: 1.0, doc: 'VA -> PHC chemical gain; 1 cell pairs, mean count 1'}
  VA_LUA: {sign: excitatory, init: 1.0, doc: 'VA -> LUA chemical gain; 1 cell pairs, mean count 2'}
  VB_PVC: {sign: excitatory, init: 1.0, doc: 'VB -> PVC chemical gain; 1 cell pairs, mean count 1'}
  VB_PVW: {sign: excitatory, init: 1.0, doc: 'VB -> PVW chemical gain; 2 cell pairs, mean count 1'}
  PVD_AVA: {sign: excitatory, init: 1.0, doc: 'PVD -> AVA chemical gain; 4 cell pairs, mean count 20.2'}
  PVD_AVF: {sign: excitatory, init: 1.0, doc: 'PVD -> AVF chemical gain; 1 cell pairs, mean count 1'}
  PVD_AVD: {sign: excitatory, init: 1.0, doc: 'PVD -> AVD chemical gain; 3 cell pairs, mean count 1'}
  PVD_PVC: {sign: excitatory, init: 1.0, doc: 'PVD -> PVC chemical gain; 4 cell pairs, mean count 26.8'}
  PVD_PVP: {sign: excitatory, init: 1.0, doc: 'PVD -> PVP chemical gain; 1 cell pairs, mean count 1'}
  PVD_AVG: {sign: excitatory, init: 1.0, doc: 'PVD -> AVG chemical gain; 1 cell pairs, mean count 8'}
  PVD_PVD: {sign: excitatory, init: 1.0, doc: 'PVD -> PVD chemical gain; 2 cell pairs, mean count 6'}
  PVD_DD: {sign: excitatory, init: 1.0, doc: 'PVD -> DD chemical gain; 1 cell pairs, mean count 3'}
  PVD_VD: {sign: excitatory, init: 1.0, doc: 'PVD -> VD chemical gain; 1 cell pairs, mean count 3'}
  PVD_DVA: {sign: excitatory, init: 1.0, doc: 'PVD -> DVA chemical gain; 1 cell pairs, mean count 5'}
  PVD_PVR: {sign: excitatory, init: 1.0, doc: 'PVD -> PVR chemical gain; 1 cell pairs, mean count 4'}
  PVD_VA: {sign: excitatory, init: 1.0, doc: 'PVD -> VA chemical gain; 2 cell pairs, mean count 2.5'}
  PVD_VB: {sign: excitatory, init: 1.0, doc: 'PVD -> VB chemical gain; 2 cell pairs, mean count 3'}
  VD_MV: {sign: inhibitory, init: -1.0, doc: 'VD -> MV chemical gain; 13 cell pairs, mean count 27.8'}
  VD_VA: {sign: inhibitory, init: -1.0, doc: 'VD -> VA chemical gain; 16 cell pairs, mean count 4.38'}
  VD_VB: {sign: inhibitory, init: -1.0, doc: 'VD -> VB chemical gain; 15 cell pairs, mean count 1.87'}
  VB_DVA: {sign: excitatory, init: 1.0, doc: 'VB -> DVA chemical gain; 1 cell pairs, mean count 1'}
  VB_PVN: {sign: excitatory, init: 1.0, doc: 'VB -> PVN chemical gain; 1 cell pairs, mean count 1'}
  OLL_URYD: {sign: excitatory, init: 1.0, doc: 'OLL -> URYD chemical gain; 1 cell pairs, mean count 2'}
  OLL_URYV: {sign: excitatory, init: 1.0, doc: 'OLL -> URYV chemical gain; 1 cell pairs, mean count 1'}
  IL1_IL2: {sign: excitatory, init: 1.0, doc: 'IL1 -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  IL1_AVE: {sign: excitatory, init: 1.0, doc: 'IL1 -> AVE chemical gain; 3 cell pairs, mean count 4'}
  IL1_RMG: {sign: excitatory, init: 1.0, doc: 'IL1 -> RMG chemical gain; 1 cell pairs, mean count 1'}
  IL1_RMDD: {sign: excitatory, init: 1.0, doc: 'IL1 -> RMDD chemical gain; 3 cell pairs, mean count 13.3'}
  IL1_RMD: {sign: excitatory, init: 1.0, doc: 'IL1 -> RMD chemical gain; 3 cell pairs, mean count 8'}
  IL1_RMDV: {sign: excitatory, init: 1.0, doc: 'IL1 -> RMDV chemical gain; 4 cell pairs, mean count 13'}
  IL1_ADE: {sign: excitatory, init: 1.0, doc: 'IL1 -> ADE chemical gain; 1 cell pairs, mean count 3'}
  IL1_OLL: {sign: excitatory, init: 1.0, doc: 'IL1 -> OLL chemical gain; 2 cell pairs, mean count 1'}
  IL1_URB: {sign: excitatory, init: 1.0, doc: 'IL1 -> URB chemical gain; 1 cell pairs, mean count 1'}
  IL1_RME: {sign: excitatory, init: 1.0, doc: 'IL1 -> RME chemical gain; 2 cell pairs, mean count 4.5'}
  IL1_MD: {sign: excitatory, init: 1.0, doc: 'IL1 -> MD chemical gain; 6 cell pairs, mean count 11.7'}
  IL1_MV: {sign: excitatory, init: 1.0, doc: 'IL1 -> MV chemical gain; 4 cell pairs, mean count 12.2'}
  IL1_URAV: {sign: excitatory, init: 1.0, doc: 'IL1 -> URAV chemical gain; 1 cell pairs, mean count 4'}
  URB_RMDD: {sign: excitatory, init: 1.0, doc: 'URB -> RMDD chemical gain; 1 cell pairs, mean count 2'}
  URB_PVR: {sign: excitatory, init: 1.0, doc: 'URB -> PVR chemical gain; 1 cell pairs, mean count 1'}
  URB_RMH: {sign: excitatory, init: 1.0, doc: 'URB -> RMH chemical gain; 1 cell pairs, mean count 5'}
  URB_URYD: {sign: excitatory, init: 1.0, doc: 'URB -> URYD chemical gain; 1 cell pairs, mean count 1'}
  URB_URB: {sign: excitatory, init: 1.0, doc: 'URB -> URB chemical gain; 1 cell pairs, mean count 1'}
  AVL_HSN: {sign: inhibitory, init: -1.0, doc: 'AVL -> HSN chemical gain; 1 cell pairs, mean count 2'}
  AVL_PVP: {sign: inhibitory, init: -1.0, doc: 'AVL -> PVP chemical gain; 1 cell pairs, mean count 2'}
  AVL_AVE: {sign: inhibitory, init: -1.0, doc: 'AVL -> AVE chemical gain; 1 cell pairs, mean count 3'}
  AVL_RIS: {sign: inhibitory, init: -1.0, doc: 'AVL -> RIS chemical gain; 1 cell pairs, mean count 1'}
  AVL_DD: {sign: inhibitory, init: -1.0, doc: 'AVL -> DD chemical gain; 2 cell pairs, mean count 2.5'}
  AVL_RIM: {sign: inhibitory, init: -1.0, doc: 'AVL -> RIM chemical gain; 1 cell pairs, mean count 2'}
  AVL_SABD: {sign: inhibitory, init: -1.0, doc: 'AVL -> SABD chemical gain; 1 cell pairs, mean count 9'}
  AVL_DVC: {sign: inhibitory, init: -1.0, doc: 'AVL -> DVC chemical gain; 1 cell pairs, mean count 2'}
  AVL_MV: {sign: inhibitory, init: -1.0, doc: 'AVL -> MV chemical gain; 6 cell pairs, mean count 2.83'}
  AVL_AVK: {sign: inhibitory, init: -1.0, doc: 'AVL -> AVK chemical gain; 1 cell pairs, mean count 2'}
  AVL_VC: {sign: inhibitory, init: -1.0, doc: 'AVL -> VC chemical gain; 3 cell pairs, mean count 1.67'}
  AVL_DVB: {sign: inhibitory, init: -1.0, doc: 'AVL -> DVB chemical gain; 1 cell pairs, mean count 1'}
  AVL_PVW: {sign: inhibitory, init: -1.0, doc: 'AVL -> PVW chemical gain; 1 cell pairs, mean count 1'}
  AVL_VD: {sign: inhibitory, init: -1.0, doc: 'AVL -> VD chemical gain; 1 cell pairs, mean count 3'}
  AVL_SABV: {sign: inhibitory, init: -1.0, doc: 'AVL -> SABV chemical gain; 2 cell pairs, mean count 7.5'}
  RME_RMH: {sign: inhibitory, init: -1.0, doc: 'RME -> RMH chemical gain; 1 cell pairs, mean count 3'}
  RME_IL1: {sign: inhibitory, init: -1.0, doc: 'RME -> IL1 chemical gain; 2 cell pairs, mean count 3'}
  RME_RME: {sign: inhibitory, init: -1.0, doc: 'RME -> RME chemical gain; 1 cell pairs, mean count 5'}
  RME_MD: {sign: inhibitory, init: -1.0, doc: 'RME -> MD chemical gain; 4 cell pairs, mean count 19.5'}
  RME_MV: {sign: inhibitory, init: -1.0, doc: 'RME -> MV chemical gain; 3 cell pairs, mean count 10'}
  RMD_RIV: {sign: excitatory, init: 1.0, doc: 'RMD -> RIV chemical gain; 1 cell pairs, mean count 1'}
  RMD_URX: {sign: excitatory, init: 1.0, doc: 'RMD -> URX chemical gain; 1 cell pairs, mean count 1'}
  RMD_SMBV: {sign: excitatory, init: 1.0, doc: 'RMD -> SMBV chemical gain; 1 cell pairs, mean count 2'}
  RMD_RIB: {sign: excitatory, init: 1.0, doc: 'RMD -> RIB chemical gain; 1 cell pairs, mean count 1'}
  RMD_RMH: {sign: excitatory, init: 1.0, doc: 'RMD -> RMH chemical gain; 1 cell pairs, mean count 3'}
  RMD_ADE: {sign: excitatory, init: 1.0, doc: 'RMD -> ADE chemical gain; 1 cell pairs, mean count 3'}
  RMD_SIBV: {sign: excitatory, init: 1.0, doc: 'RMD -> SIBV chemical gain; 1 cell pairs, mean count 3'}
  RMD_RMF: {sign: excitatory, init: 1.0, doc: 'RMD -> RMF chemical gain; 1 cell pairs, mean count 1'}
  SIBD_SIAD: {sign: excitatory, init: 1.0, doc: 'SIBD -> SIAD chemical gain; 2 cell pairs, mean count 2'}
  SIBD_SMDD: {sign: excitatory, init: 1.0, doc: 'SIBD -> SMDD chemical gain; 1 cell pairs, mean count 10'}
  SIBD_MD: {sign: excitatory, init: 1.0, doc: 'SIBD -> MD chemical gain; 25 cell pairs, mean count 2.68'}
  IL1_URX: {sign: excitatory, init: 1.0, doc: 'IL1 -> URX chemical gain; 1 cell pairs, mean count 1'}
  IL1_RMH: {sign: excitatory, init: 1.0, doc: 'IL1 -> RMH chemical gain; 1 cell pairs, mean count 3'}
  SMDV_AIB: {sign: unsigned, init: 1.0, doc: 'SMDV -> AIB chemical gain; 1 cell pairs, mean count 1'}
  SMDV_RIM: {sign: unsigned, init: 1.0, doc: 'SMDV -> RIM chemical gain; 1 cell pairs, mean count 1'}
  SMDV_AVA: {sign: unsigned, init: 1.0, doc: 'SMDV -> AVA chemical gain; 1 cell pairs, mean count 1'}
  SMDV_AVE: {sign: unsigned, init: 1.0, doc: 'SMDV -> AVE chemical gain; 1 cell pairs, mean count 1'}
  SMDV_VB: {sign: unsigned, init: 1.0, doc: 'SMDV -> VB chemical gain; 1 cell pairs, mean count 1'}
  SMDV_RMED: {sign: unsigned, init: 1.0, doc: 'SMDV -> RMED chemical gain; 1 cell pairs, mean count 9'}
  VB_AVE: {sign: excitatory, init: 1.0, doc: 'VB -> AVE chemical gain; 1 cell pairs, mean count 1'}
  VB_VC: {sign: excitatory, init: 1.0, doc: 'VB -> VC chemical gain; 1 cell pairs, mean count 1'}
  PHA_PVQ: {sign: excitatory, init: 1.0, doc: 'PHA -> PVQ chemical gain; 3 cell pairs, mean count 2.67'}
  PHA_AVH: {sign: excitatory, init: 1.0, doc: 'PHA -> AVH chemical gain; 3 cell pairs, mean count 2'}
  PHA_AVF: {sign: excitatory, init: 1.0, doc: 'PHA -> AVF chemical gain; 1 cell pairs, mean count 4'}
  PHA_AVD: {sign: excitatory, init: 1.0, doc: 'PHA -> AVD chemical gain; 2 cell pairs, mean count 2'}
  PHA_DVA: {sign: excitatory, init: 1.0, doc: 'PHA -> DVA chemical gain; 2 cell pairs, mean count 4'}
  PHA_PHB: {sign: excitatory, init: 1.0, doc: 'PHA -> PHB chemical gain; 4 cell pairs, mean count 7'}
  PHA_AVG: {sign: excitatory, init: 1.0, doc: 'PHA -> AVG chemical gain; 2 cell pairs, mean count 10'}
  PHA_DA: {sign: excitatory, init: 1.0, doc: 'PHA -> DA chemical gain; 2 cell pairs, mean count 2.5'}
  PHA_PHA: {sign: excitatory, init: 1.0, doc: 'PHA -> PHA chemical gain; 2 cell pairs, mean count 12'}
  PHA_PVP: {sign: excitatory, init: 1.0, doc: 'PHA -> PVP chemical gain; 1 cell pairs, mean count 3'}
  PHA_PVT: {sign: excitatory, init: 1.0, doc: 'PHA -> PVT chemical gain; 1 cell pairs, mean count 2'}
  PHB_PHC: {sign: excitatory, init: 1.0, doc: 'PHB -> PHC chemical gain; 2 cell pairs, mean count 2'}
  PVT_AIB: {sign: unsigned, init: 1.0, doc: 'PVT -> AIB chemical gain; 2 cell pairs, mean count 7.5'}
  PVT_RMF: {sign: unsigned, init: 1.0, doc: 'PVT -> RMF chemical gain; 2 cell pairs, mean count 5'}
  PVT_RIG: {sign: unsigned, init: 1.0, doc: 'PVT -> RIG chemical gain; 2 cell pairs, mean count 3.5'}
  PVT_RIH: {sign: unsigned, init: 1.0, doc: 'PVT -> RIH chemical gain; 1 cell pairs, mean count 2'}
  PVT_RIS: {sign: unsigned, init: 1.0, doc: 'PVT -> RIS chemical gain; 1 cell pairs, mean count 1'}
  PVT_AVK: {sign: unsigned, init: 1.0, doc: 'PVT -> AVK chemical gain; 2 cell pairs, mean count 7.5'}
  PVT_AVL: {sign: unsigned, init: 1.0, doc: 'PVT -> AVL chemical gain; 1 cell pairs, mean count 3'}
  PVT_RMEV: {sign: unsigned, init: 1.0, doc: 'PVT -> RMEV chemical gain; 1 cell pairs, mean count 4'}
  PVT_DVC: {sign: unsigned, init: 1.0, doc: 'PVT -> DVC chemical gain; 1 cell pairs, mean count 3'}
  PHC_PVQ: {sign: excitatory, init: 1.0, doc: 'PHC -> PVQ chemical gain; 2 cell pairs, mean count 3'}
  PHC_AVH: {sign: excitatory, init: 1.0, doc: 'PHC -> AVH chemical gain; 2 cell pairs, mean count 1.5'}
  PHC_AVA: {sign: excitatory, init: 1.0, doc: 'PHC -> AVA chemical gain; 1 cell pairs, mean count 5'}
  PHC_PVC: {sign: excitatory, init: 1.0, doc: 'PHC -> PVC chemical gain; 2 cell pairs, mean count 16'}
  PHC_DVA: {sign: excitatory, init: 1.0, doc: 'PHC -> DVA chemical gain; 2 cell pairs, mean count 17'}
  PHC_VA: {sign: excitatory, init: 1.0, doc: 'PHC -> VA chemical gain; 2 cell pairs, mean count 7'}
  PHC_PHA: {sign: excitatory, init: 1.0, doc: 'PHC -> PHA chemical gain; 2 cell pairs, mean count 1.5'}
  PHC_PHC: {sign: excitatory, init: 1.0, doc: 'PHC -> PHC chemical gain; 2 cell pairs, mean count 3'}
  PHC_LUA: {sign: excitatory, init: 1.0, doc: 'PHC -> LUA chemical gain; 2 cell pairs, mean count 4'}
  PHC_DA: {sign: excitatory, init: 1.0, doc: 'PHC -> DA chemical gain; 2 cell pairs, mean count 12'}
  LUA_PHB: {sign: excitatory, init: 1.0, doc: 'LUA -> PHB chemical gain; 1 cell pairs, mean count 2'}
  DA_DVA: {sign: excitatory, init: 1.0, doc: 'DA -> DVA chemical gain; 1 cell pairs, mean count 1'}
  DA_VA: {sign: excitatory, init: 1.0, doc: 'DA -> VA chemical gain; 2 cell pairs, mean count 1'}
  IL2D_RIP: {sign: excitatory, init: 1.0, doc: 'IL2D -> RIP chemical gain; 3 cell pairs, mean count 24'}
  IL2D_RIB: {sign: excitatory, init: 1.0, doc: 'IL2D -> RIB chemical gain; 1 cell pairs, mean count 1'}
  IL2D_AVB: {sign: excitatory, init: 1.0, doc: 'IL2D -> AVB chemical gain; 1 cell pairs, mean count 2'}
  IL2D_AUA: {sign: excitatory, init: 1.0, doc: 'IL2D -> AUA chemical gain; 1 cell pairs, mean count 2'}
  IL2D_RIH: {sign: excitatory, init: 1.0, doc: 'IL2D -> RIH chemical gain; 1 cell pairs, mean count 2'}
  IL2D_IL1D: {sign: excitatory, init: 1.0, doc: 'IL2D -> IL1D chemical gain; 2 cell pairs, mean count 22.5'}
  IL2D_RMH: {sign: excitatory, init: 1.0, doc: 'IL2D -> RMH chemical gain; 1 cell pairs, mean count 1'}
  IL2D_RME: {sign: excitatory, init: 1.0, doc: 'IL2D -> RME chemical gain; 4 cell pairs, mean count 10.5'}
  IL2D_IL2D: {sign: excitatory, init: 1.0, doc: 'IL2D -> IL2D chemical gain; 1 cell pairs, mean count 2'}
  IL2D_OLQD: {sign: excitatory, init: 1.0, doc: 'IL2D -> OLQD chemical gain; 2 cell pairs, mean count 2'}
  IL2D_URAD: {sign: excitatory, init: 1.0, doc: 'IL2D -> URAD chemical gain; 2 cell pairs, mean count 6.5'}
  IL2D_RMED: {sign: excitatory, init: 1.0, doc: 'IL2D -> RMED chemical gain; 2 cell pairs, mean count 2.5'}
  IL2D_RMEV: {sign: excitatory, init: 1.0, doc: 'IL2D -> RMEV chemical gain; 2 cell pairs, mean count 3'}
  OLQD_CEPD: {sign: excitatory, init: 1.0, doc: 'OLQD -> CEPD chemical gain; 1 cell pairs, mean count 3'}
  OLQD_RIH: {sign: excitatory, init: 1.0, doc: 'OLQD -> RIH chemical gain; 2 cell pairs, mean count 2.5'}
  OLQD_RIC: {sign: excitatory, init: 1.0, doc: 'OLQD -> RIC chemical gain; 3 cell pairs, mean count 3.33'}
  OLQD_SIBV: {sign: excitatory, init: 1.0, doc: 'OLQD -> SIBV chemical gain; 2 cell pairs, mean count 8'}
  OLQD_RMDD: {sign: excitatory, init: 1.0, doc: 'OLQD -> RMDD chemical gain; 3 cell pairs, mean count 7.33'}
  OLQD_RMH: {sign: excitatory, init: 1.0, doc: 'OLQD -> RMH chemical gain; 2 cell pairs, mean count 2'}
  OLQD_URYD: {sign: excitatory, init: 1.0, doc: 'OLQD -> URYD chemical gain; 1 cell pairs, mean count 3'}
  OLQD_RME: {sign: excitatory, init: 1.0, doc: 'OLQD -> RME chemical gain; 2 cell pairs, mean count 1.5'}
  OLQD_RMED: {sign: excitatory, init: 1.0, doc: 'OLQD -> RMED chemical gain; 1 cell pairs, mean count 1'}
  OLQD_MD: {sign: excitatory, init: 1.0, doc: 'OLQD -> MD chemical gain; 1 cell pairs, mean count 1'}
  URAD_RIP: {sign: excitatory, init: 1.0, doc: 'URAD -> RIP chemical gain; 2 cell pairs, mean count 14'}
  URAD_RIH: {sign: excitatory, init: 1.0, doc: 'URAD -> RIH chemical gain; 1 cell pairs, mean count 3'}
  URAD_IL1D: {sign: excitatory, init: 1.0, doc: 'URAD -> IL1D chemical gain; 2 cell pairs, mean count 3.5'}
  URAD_RME: {sign: excitatory, init: 1.0, doc: 'URAD -> RME chemical gain; 2 cell pairs, mean count 4.5'}
  URAD_MD: {sign: excitatory, init: 1.0, doc: 'URAD -> MD chemical gain; 8 cell pairs, mean count 6.88'}
  RME_OLL: {sign: inhibitory, init: -1.0, doc: 'RME -> OLL chemical gain; 1 cell pairs, mean count 1'}
  RME_RIP: {sign: inhibitory, init: -1.0, doc: 'RME -> RIP chemical gain; 1 cell pairs, mean count 1'}
  RME_RMEV: {sign: inhibitory, init: -1.0, doc: 'RME -> RMEV chemical gain; 1 cell pairs, mean count 1'}
  RMED_RIB: {sign: inhibitory, init: -1.0, doc: 'RMED -> RIB chemical gain; 2 cell pairs, mean count 1'}
  RMED_SMDD: {sign: inhibitory, init: -1.0, doc: 'RMED -> SMDD chemical gain; 2 cell pairs, mean count 2.5'}
  RMED_RMED: {sign: inhibitory, init: -1.0, doc: 'RMED -> RMED chemical gain; 1 cell pairs, mean count 1'}
  RMED_MV: {sign: inhibitory, init: -1.0, doc: 'RMED -> MV chemical gain; 5 cell pairs, mean count 15.6'}
  RMEV_SMDV: {sign: inhibitory, init: -1.0, doc: 'RMEV -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  RMEV_RIH: {sign: inhibitory, init: -1.0, doc: 'RMEV -> RIH chemical gain; 1 cell pairs, mean count 2'}
  RMEV_RIB: {sign: inhibitory, init: -1.0, doc: 'RMEV -> RIB chemical gain; 1 cell pairs, mean count 2'}
  RMEV_RMDD: {sign: inhibitory, init: -1.0, doc: 'RMEV -> RMDD chemical gain; 2 cell pairs, mean count 1'}
  RMEV_SMDD: {sign: inhibitory, init: -1.0, doc: 'RMEV -> SMDD chemical gain; 1 cell pairs, mean count 1'}
  RMEV_RIS: {sign: inhibitory, init: -1.0, doc: 'RMEV -> RIS chemical gain; 1 cell pairs, mean count 1'}
  RMEV_RMED: {sign: inhibitory, init: -1.0, doc: 'RMEV -> RMED chemical gain; 1 cell pairs, mean count 1'}
  RMEV_MD: {sign: inhibitory, init: -1.0, doc: 'RMEV -> MD chemical gain; 6 cell pairs, mean count 4.83'}
  IL2D_RIC: {sign: excitatory, init: 1.0, doc: 'IL2D -> RIC chemical gain; 2 cell pairs, mean count 1.5'}
  IL2D_CEPD: {sign: excitatory, init: 1.0, doc: 'IL2D -> CEPD chemical gain; 1 cell pairs, mean count 2'}
  OLQD_IL1D: {sign: excitatory, init: 1.0, doc: 'OLQD -> IL1D chemical gain; 1 cell pairs, mean count 1'}
  IL1D_OLL: {sign: excitatory, init: 1.0, doc: 'IL1D -> OLL chemical gain; 1 cell pairs, mean count 1'}
  IL1D_PVR: {sign: excitatory, init: 1.0, doc: 'IL1D -> PVR chemical gain; 1 cell pairs, mean count 5'}
  IL1D_IL1: {sign: excitatory, init: 1.0, doc: 'IL1D -> IL1 chemical gain; 1 cell pairs, mean count 2'}
  IL1D_IL1D: {sign: excitatory, init: 1.0, doc: 'IL1D -> IL1D chemical gain; 1 cell pairs, mean count 1'}
  IL1D_URYD: {sign: excitatory, init: 1.0, doc: 'IL1D -> URYD chemical gain; 1 cell pairs, mean count 2'}
  URAD_URYD: {sign: excitatory, init: 1.0, doc: 'URAD -> URYD chemical gain; 1 cell pairs, mean count 1'}
  URAV_RIB: {sign: excitatory, init: 1.0, doc: 'URAV -> RIB chemical gain; 1 cell pairs, mean count 1'}
  URAV_AVE: {sign: excitatory, init: 1.0, doc: 'URAV -> AVE chemical gain; 1 cell pairs, mean count 1'}
  URAV_CEPV: {sign: excitatory, init: 1.0, doc: 'URAV -> CEPV chemical gain; 1 cell pairs, mean count 1'}
  URAV_DVC: {sign: excitatory, init: 1.0, doc: 'URAV -> DVC chemical gain; 1 cell pairs, mean count 1'}
  IL2V_RIP: {sign: excitatory, init: 1.0, doc: 'IL2V -> RIP chemical gain; 2 cell pairs, mean count 39.5'}
  IL2V_RIA: {sign: excitatory, init: 1.0, doc: 'IL2V -> RIA chemical gain; 2 cell pairs, mean count 3'}
  IL2V_RIH: {sign: excitatory, init: 1.0, doc: 'IL2V -> RIH chemical gain; 2 cell pairs, mean count 5'}
  IL2V_IL2: {sign: excitatory, init: 1.0, doc: 'IL2V -> IL2 chemical gain; 1 cell pairs, mean count 1'}
  IL2V_OLQV: {sign: excitatory, init: 1.0, doc: 'IL2V -> OLQV chemical gain; 2 cell pairs, mean count 7.5'}
  IL2V_BAG: {sign: excitatory, init: 1.0, doc: 'IL2V -> BAG chemical gain; 1 cell pairs, mean count 1'}
  IL2V_RME: {sign: excitatory, init: 1.0, doc: 'IL2V -> RME chemical gain; 4 cell pairs, mean count 9.5'}
  IL2V_RMEV: {sign: excitatory, init: 1.0, doc: 'IL2V -> RMEV chemical gain; 2 cell pairs, mean count 8.5'}
  IL2V_URAV: {sign: excitatory, init: 1.0, doc: 'IL2V -> URAV chemical gain; 2 cell pairs, mean count 11.5'}
  IL2V_IL1V: {sign: excitatory, init: 1.0, doc: 'IL2V -> IL1V chemical gain; 2 cell pairs, mean count 28'}
  IL2V_DVC: {sign: excitatory, init: 1.0, doc: 'IL2V -> DVC chemical gain; 1 cell pairs, mean count 1'}
  IL1V_RIP: {sign: excitatory, init: 1.0, doc: 'IL1V -> RIP chemical gain; 2 cell pairs, mean count 14.5'}
  IL1V_OLQV: {sign: excitatory, init: 1.0, doc: 'IL1V -> OLQV chemical gain; 2 cell pairs, mean count 3.5'}
  IL1V_RMDD: {sign: excitatory, init: 1.0, doc: 'IL1V -> RMDD chemical gain; 2 cell pairs, mean count 35'}
  IL1V_RMH: {sign: excitatory, init: 1.0, doc: 'IL1V -> RMH chemical gain; 1 cell pairs, mean count 1'}
  IL1V_IL1: {sign: excitatory, init: 1.0, doc: 'IL1V -> IL1 chemical gain; 2 cell pairs, mean count 3.5'}
  IL1V_AVL: {sign: excitatory, init: 1.0, doc: 'IL1V -> AVL chemical gain; 1 cell pairs, mean count 1'}
  IL1V_MV: {sign: excitatory, init: 1.0, doc: 'IL1V -> MV chemical gain; 4 cell pairs, mean count 18.2'}
  IL1V_URAV: {sign: excitatory, init: 1.0, doc: 'IL1V -> URAV chemical gain; 2 cell pairs, mean count 4'}
  IL1V_IL1V: {sign: excitatory, init: 1.0, doc: 'IL1V -> IL1V chemical gain; 1 cell pairs, mean count 5'}
  IL1V_RMDV: {sign: excitatory, init: 1.0, doc: 'IL1V -> RMDV chemical gain; 2 cell pairs, mean count 4'}
  IL1V_URYV: {sign: excitatory, init: 1.0, doc: 'IL1V -> URYV chemical gain; 1 cell pairs, mean count 4'}
  DVC_RIB: {sign: excitatory, init: 1.0, doc: 'DVC -> RIB chemical gain; 2 cell pairs, mean count 4'}
  DVC_AIB: {sign: excitatory, init: 1.0, doc: 'DVC -> AIB chemical gain; 2 cell pairs, mean count 3'}
  DVC_RMF: {sign: excitatory, init: 1.0, doc: 'DVC -> RMF chemical gain; 2 cell pairs, mean count 11.5'}
  DVC_RIG: {sign: excitatory, init: 1.0, doc: 'DVC -> RIG chemical gain; 2 cell pairs, mean count 14.5'}
  DVC_AVB: {sign: excitatory, init: 1.0, doc: 'DVC -> AVB chemical gain; 1 cell pairs, mean count 1'}
  DVC_AVA: {sign: excitatory, init: 1.0, doc: 'DVC -> AVA chemical gain; 2 cell pairs, mean count 15'}
  DVC_RIV: {sign: excitatory, init: 1.0, doc: 'DVC -> RIV chemical gain; 1 cell pairs, mean count 2'}
  DVC_AVK: {sign: excitatory, init: 1.0, doc: 'DVC -> AVK chemical gain; 1 cell pairs, mean count 2'}
  DVC_PVD: {sign: excitatory, init: 1.0, doc: 'DVC -> PVD chemical gain; 1 cell pairs, mean count 1'}
  DVC_PVT: {sign: excitatory, init: 1.0, doc: 'DVC -> PVT chemical gain; 1 cell pairs, mean count 1'}
  DVC_URAV: {sign: excitatory, init: 1.0, doc: 'DVC -> URAV chemical gain; 1 cell pairs, mean count 1'}
  DVC_MV: {sign: excitatory, init: 1.0, doc: 'DVC -> MV chemical gain; 1 cell pairs, mean count 2'}
  DVC_VD: {sign: excitatory, init: 1.0, doc: 'DVC -> VD chemical gain; 1 cell pairs, mean count 2'}
  IL2V_ADL: {sign: excitatory, init: 1.0, doc: 'IL2V -> ADL chemical gain; 1 cell pairs, mean count 1'}
  IL2V_URX: {sign: excitatory, init: 1.0, doc: 'IL2V -> URX chemical gain; 1 cell pairs, mean count 1'}
  IL2V_AVA: {sign: excitatory, init: 1.0, doc: 'IL2V -> AVA chemical gain; 1 cell pairs, mean count 1'}
  IL2V_SIAD: {sign: excitatory, init: 1.0, doc: 'IL2V -> SIAD chemical gain; 1 cell pairs, mean count 1'}
  IL2V_RMED: {sign: excitatory, init: 1.0, doc: 'IL2V -> RMED chemical gain; 1 cell pairs, mean count 2'}
  IL1V_OLL: {sign: excitatory, init: 1.0, doc: 'IL1V -> OLL chemical gain; 1 cell pairs, mean count 1'}
  IL1V_IL2V: {sign: excitatory, init: 1.0, doc: 'IL1V -> IL2V chemical gain; 1 cell pairs, mean count 2'}
  URYD_AWC: {sign: excitatory, init: 1.0, doc: 'URYD -> AWC chemical gain; 1 cell pairs, mean count 1'}
  URYD_AVB: {sign: excitatory, init: 1.0, doc: 'URYD -> AVB chemical gain; 1 cell pairs, mean count 1'}
  URYD_URX: {sign: excitatory, init: 1.0, doc: 'URYD -> URX chemical gain; 1 cell pairs, mean count 1'}
  URYD_CEPD: {sign: excitatory, init: 1.0, doc: 'URYD -> CEPD chemical gain; 1 cell pairs, mean count 3'}
  URYD_SMDV: {sign: excitatory, init: 1.0, doc: 'URYD -> SMDV chemical gain; 1 cell pairs, mean count 3'}
  URYD_RMED: {sign: excitatory, init: 1.0, doc: 'URYD -> RMED chemical gain; 1 cell pairs, mean count 7'}
  URYD_MD: {sign: excitatory, init: 1.0, doc: 'URYD -> MD chemical gain; 1 cell pairs, mean count 2'}
  RMDV_RIA: {sign: excitatory, init: 1.0, doc: 'RMDV -> RIA chemical gain; 1 cell pairs, mean count 1'}
  RMDV_SMBD: {sign: excitatory, init: 1.0, doc: 'RMDV -> SMBD chemical gain; 1 cell pairs, mean count 1'}
  RMDV_AVA: {sign: excitatory, init: 1.0, doc: 'RMDV -> AVA chemical gain; 1 cell pairs, mean count 1'}
  RMDV_MD: {sign: excitatory, init: 1.0, doc: 'RMDV -> MD chemical gain; 1 cell pairs, mean count 5'}
  RMDV_IL1D: {sign: excitatory, init: 1.0, doc: 'RMDV -> IL1D chemical gain; 1 cell pairs, mean count 1'}
  RMDV_URAV: {sign: excitatory, init: 1.0, doc: 'RMDV -> URAV chemical gain; 1 cell pairs, mean count 8'}
  RMDV_SIBV: {sign: excitatory, init: 1.0, doc: 'RMDV -> SIBV chemical gain; 1 cell pairs, mean count 1'}
  SIBV_AVD: {sign: excitatory, init: 1.0, doc: 'SIBV -> AVD chemical gain; 1 cell pairs, mean count 1'}
  SIBV_RID: {sign: excitatory, init: 1.0, doc: 'SIBV -> RID chemical gain; 1 cell pairs, mean count 1'}
  SIBV_MD: {sign: excitatory, init: 1.0, doc: 'SIBV -> MD chemical gain; 1 cell pairs, mean count 1'}
  URYV_URX: {sign: excitatory, init: 1.0, doc: 'URYV -> URX chemical gain; 1 cell pairs, mean count 2'}
  URYV_RIH: {sign: excitatory, init: 1.0, doc: 'URYV -> RIH chemical gain; 1 cell pairs, mean count 2'}
  URYV_AVD: {sign: excitatory, init: 1.0, doc: 'URYV -> AVD chemical gain; 1 cell pairs, mean count 2'}
  URYV_OLQV: {sign: excitatory, init: 1.0, doc: 'URYV -> OLQV chemical gain; 1 cell pairs, mean count 9'}
  URYV_AVJ: {sign: excitatory, init: 1.0, doc: 'URYV -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  URYV_RID: {sign: excitatory, init: 1.0, doc: 'URYV -> RID chemical gain; 1 cell pairs, mean count 4'}
  URYV_RIS: {sign: excitatory, init: 1.0, doc: 'URYV -> RIS chemical gain; 1 cell pairs, mean count 1'}
  URYV_OLL: {sign: excitatory, init: 1.0, doc: 'URYV -> OLL chemical gain; 1 cell pairs, mean count 9'}
  AVF_AIA: {sign: unsigned, init: 1.0, doc: 'AVF -> AIA chemical gain; 1 cell pairs, mean count 1'}
  AVF_ASH: {sign: unsigned, init: 1.0, doc: 'AVF -> ASH chemical gain; 1 cell pairs, mean count 1'}
  AVF_PVP: {sign: unsigned, init: 1.0, doc: 'AVF -> PVP chemical gain; 1 cell pairs, mean count 1'}
  AVF_AVA: {sign: unsigned, init: 1.0, doc: 'AVF -> AVA chemical gain; 1 cell pairs, mean count 1'}
  AVF_RMG: {sign: unsigned, init: 1.0, doc: 'AVF -> RMG chemical gain; 1 cell pairs, mean count 1'}
  AVF_RMDD: {sign: unsigned, init: 1.0, doc: 'AVF -> RMDD chemical gain; 1 cell pairs, mean count 1'}
  AVF_PVC: {sign: unsigned, init: 1.0, doc: 'AVF -> PVC chemical gain; 1 cell pairs, mean count 1'}
  AVF_VA: {sign: unsigned, init: 1.0, doc: 'AVF -> VA chemical gain; 1 cell pairs, mean count 1'}
  AVF_PVD: {sign: unsigned, init: 1.0, doc: 'AVF -> PVD chemical gain; 1 cell pairs, mean count 1'}
  AVF_VD: {sign: unsigned, init: 1.0, doc: 'AVF -> VD chemical gain; 1 cell pairs, mean count 1'}
  AVK_PVQ: {sign: unsigned, init: 1.0, doc: 'AVK -> PVQ chemical gain; 1 cell pairs, mean count 1'}
  AVK_RIG: {sign: unsigned, init: 1.0, doc: 'AVK -> RIG chemical gain; 1 cell pairs, mean count 1'}
  AVK_SMBD: {sign: unsigned, init: 1.0, doc: 'AVK -> SMBD chemical gain; 1 cell pairs, mean count 3'}
  AVK_RMG: {sign: unsigned, init: 1.0, doc: 'AVK -> RMG chemical gain; 1 cell pairs, mean count 2'}
  AVK_SIAD: {sign: unsigned, init: 1.0, doc: 'AVK -> SIAD chemical gain; 1 cell pairs, mean count 3'}
  AVK_SMDD: {sign: unsigned, init: 1.0, doc: 'AVK -> SMDD chemical gain; 1 cell pairs, mean count 3'}
  AVK_RMH: {sign: unsigned, init: 1.0, doc: 'AVK -> RMH chemical gain; 1 cell pairs, mean count 1'}
  AVK_PVP: {sign: unsigned, init: 1.0, doc: 'AVK -> PVP chemical gain; 1 cell pairs, mean count 1'}
  AVK_BDU: {sign: unsigned, init: 1.0, doc: 'AVK -> BDU chemical gain; 1 cell pairs, mean count 3'}
  AVK_AVK: {sign: unsigned, init: 1.0, doc: 'AVK -> AVK chemical gain; 1 cell pairs, mean count 3'}
  AVK_PVM: {sign: unsigned, init: 1.0, doc: 'AVK -> PVM chemical gain; 1 cell pairs, mean count 2'}
  AVK_SMDV: {sign: unsigned, init: 1.0, doc: 'AVK -> SMDV chemical gain; 1 cell pairs, mean count 1'}
  DD_DB: {sign: inhibitory, init: -1.0, doc: 'DD -> DB chemical gain; 1 cell pairs, mean count 1'}
  VD_DD: {sign: inhibitory, init: -1.0, doc: 'VD -> DD chemical gain; 10 cell pairs, mean count 2.9'}
  VC_PVQ: {sign: excitatory, init: 1.0, doc: 'VC -> PVQ chemical gain; 2 cell pairs, mean count 1.5'}
  VC_PVP: {sign: excitatory, init: 1.0, doc: 'VC -> PVP chemical gain; 3 cell pairs, mean count 1.33'}
  VC_PVC: {sign: excitatory, init: 1.0, doc: 'VC -> PVC chemical gain; 1 cell pairs, mean count 1'}
  VC_DD: {sign: excitatory, init: 1.0, doc: 'VC -> DD chemical gain; 11 cell pairs, mean count 6.45'}
  VC_DB: {sign: excitatory, init: 1.0, doc: 'VC -> DB chemical gain; 1 cell pairs, mean count 1'}
  VC_PVT: {sign: excitatory, init: 1.0, doc: 'VC -> PVT chemical gain; 4 cell pairs, mean count 4'}
  VC_DVC: {sign: excitatory, init: 1.0, doc: 'VC -> DVC chemical gain; 3 cell pairs, mean count 2.33'}
  VC_MV: {sign: excitatory, init: 1.0, doc: 'VC -> MV chemical gain; 6 cell pairs, mean count 8.83'}
  VC_VD: {sign: excitatory, init: 1.0, doc: 'VC -> VD chemical gain; 20 cell pairs, mean count 3.75'}
  VC_VC: {sign: excitatory, init: 1.0, doc: 'VC -> VC chemical gain; 10 cell pairs, mean count 3.3'}
  DVB_PVP: {sign: inhibitory, init: -1.0, doc: 'DVB -> PVP chemical gain; 1 cell pairs, mean count 10'}
  DVB_DA: {sign: inhibitory, init: -1.0, doc: 'DVB -> DA chemical gain; 1 cell pairs, mean count 10'}
  DVB_AVL: {sign: inhibitory, init: -1.0, doc: 'DVB -> AVL chemical gain; 1 cell pairs, mean count 21'}
  DVB_PHC: {sign: inhibitory, init: -1.0, doc: 'DVB -> PHC chemical gain; 1 cell pairs, mean count 2'}
  DVB_DVC: {sign: inhibitory, init: -1.0, doc: 'DVB -> DVC chemical gain; 1 cell pairs, mean count 5'}
  DVB_DD: {sign: inhibitory, init: -1.0, doc: 'DVB -> DD chemical gain; 1 cell pairs, mean count 10'}
  DVB_VD: {sign: inhibitory, init: -1.0, doc: 'DVB -> VD chemical gain; 1 cell pairs, mean count 1'}
  DVB_PDA: {sign: inhibitory, init: -1.0, doc: 'DVB -> PDA chemical gain; 1 cell pairs, mean count 2'}
  VC_AVF: {sign: excitatory, init: 1.0, doc: 'VC -> AVF chemical gain; 3 cell pairs, mean count 1.33'}
  VC_AVL: {sign: excitatory, init: 1.0, doc: 'VC -> AVL chemical gain; 3 cell pairs, mean count 2.33'}
  VD_AVA: {sign: inhibitory, init: -1.0, doc: 'VD -> AVA chemical gain; 4 cell pairs, mean count 1.5'}
  VD_PVT: {sign: inhibitory, init: -1.0, doc: 'VD -> PVT chemical gain; 2 cell pairs, mean count 1'}
  PVW_PVC: {sign: unsigned, init: 1.0, doc: 'PVW -> PVC chemical gain; 3 cell pairs, mean count 1'}
  PVW_AVJ: {sign: unsigned, init: 1.0, doc: 'PVW -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  PVW_PVT: {sign: unsigned, init: 1.0, doc: 'PVW -> PVT chemical gain; 2 cell pairs, mean count 1.5'}
  PVW_PVW: {sign: unsigned, init: 1.0, doc: 'PVW -> PVW chemical gain; 1 cell pairs, mean count 1'}
  PVW_VD: {sign: unsigned, init: 1.0, doc: 'PVW -> VD chemical gain; 1 cell pairs, mean count 1'}
  PVW_AVD: {sign: unsigned, init: 1.0, doc: 'PVW -> AVD chemical gain; 1 cell pairs, mean count 2'}
  PVW_AVA: {sign: unsigned, init: 1.0, doc: 'PVW -> AVA chemical gain; 1 cell pairs, mean count 1'}
  PVW_LUA: {sign: unsigned, init: 1.0, doc: 'PVW -> LUA chemical gain; 1 cell pairs, mean count 1'}
  PVW_VA: {sign: unsigned, init: 1.0, doc: 'PVW -> VA chemical gain; 1 cell pairs, mean count 1'}
  PVW_AVL: {sign: unsigned, init: 1.0, doc: 'PVW -> AVL chemical gain; 1 cell pairs, mean count 1'}
  PDB_DD: {sign: excitatory, init: 1.0, doc: 'PDB -> DD chemical gain; 1 cell pairs, mean count 2'}
  PDB_VD: {sign: excitatory, init: 1.0, doc: 'PDB -> VD chemical gain; 2 cell pairs, mean count 6'}
  PDB_MD: {sign: excitatory, init: 1.0, doc: 'PDB -> MD chemical gain; 5 cell pairs, mean count 2.4'}
  VD_VC: {sign: inhibitory, init: -1.0, doc: 'VD -> VC chemical gain; 1 cell pairs, mean count 1'}
  VA_PVN: {sign: excitatory, init: 1.0, doc: 'VA -> PVN chemical gain; 1 cell pairs, mean count 1'}
  VD_PVN: {sign: inhibitory, init: -1.0, doc: 'VD -> PVN chemical gain; 1 cell pairs, mean count 1'}
  VD_PVC: {sign: inhibitory, init: -1.0, doc: 'VD -> PVC chemical gain; 1 cell pairs, mean count 1'}
  VD_PVW: {sign: inhibitory, init: -1.0, doc: 'VD -> PVW chemical gain; 1 cell pairs, mean count 1'}
  VD_VD: {sign: inhibitory, init: -1.0, doc: 'VD -> VD chemical gain; 2 cell pairs, mean count 1.5'}
  VD_MD: {sign: inhibitory, init: -1.0, doc: 'VD -> MD chemical gain; 1 cell pairs, mean count 3'}
  PDA_PVN: {sign: excitatory, init: 1.0, doc: 'PDA -> PVN chemical gain; 1 cell pairs, mean count 1'}
  PDA_DA: {sign: excitatory, init: 1.0, doc: 'PDA -> DA chemical gain; 1 cell pairs, mean count 1'}
  PDA_DD: {sign: excitatory, init: 1.0, doc: 'PDA -> DD chemical gain; 1 cell pairs, mean count 3'}
  PDA_VD: {sign: excitatory, init: 1.0, doc: 'PDA -> VD chemical gain; 3 cell pairs, mean count 8.33'}
  PDA_MD: {sign: excitatory, init: 1.0, doc: 'PDA -> MD chemical gain; 8 cell pairs, mean count 4.38'}
  RMF_RIH: {sign: excitatory, init: 1.0, doc: 'RMF -> RIH chemical gain; 1 cell pairs, mean count 1'}
  SABV_RIG: {sign: excitatory, init: 1.0, doc: 'SABV -> RIG chemical gain; 1 cell pairs, mean count 1'}
  SABV_MV: {sign: excitatory, init: 1.0, doc: 'SABV -> MV chemical gain; 8 cell pairs, mean count 41.2'}
  AS_DA: {sign: excitatory, init: 1.0, doc: 'AS -> DA chemical gain; 5 cell pairs, mean count 2.6'}
  DB_RID: {sign: excitatory, init: 1.0, doc: 'DB -> RID chemical gain; 1 cell pairs, mean count 1'}
  DB_FLP: {sign: excitatory, init: 1.0, doc: 'DB -> FLP chemical gain; 1 cell pairs, mean count 1'}
  VC_AVG: {sign: excitatory, init: 1.0, doc: 'VC -> AVG chemical gain; 1 cell pairs, mean count 2'}
  VC_PVN: {sign: excitatory, init: 1.0, doc: 'VC -> PVN chemical gain; 2 cell pairs, mean count 2.5'}
  AS_AS: {sign: excitatory, init: 1.0, doc: 'AS -> AS chemical gain; 2 cell pairs, mean count 3'}
  VA_AVD: {sign: excitatory, init: 1.0, doc: 'VA -> AVD chemical gain; 1 cell pairs, mean count 1'}
  VA_AVE: {sign: excitatory, init: 1.0, doc: 'VA -> AVE chemical gain; 1 cell pairs, mean count 1'}
  VD_AVE: {sign: inhibitory, init: -1.0, doc: 'VD -> AVE chemical gain; 1 cell pairs, mean count 1'}
  VD_AS: {sign: inhibitory, init: -1.0, doc: 'VD -> AS chemical gain; 1 cell pairs, mean count 1'}
  AS_RID: {sign: excitatory, init: 1.0, doc: 'AS -> RID chemical gain; 1 cell pairs, mean count 2'}
  DD_MV: {sign: inhibitory, init: -1.0, doc: 'DD -> MV chemical gain; 1 cell pairs, mean count 1'}
  AS_PVD: {sign: excitatory, init: 1.0, doc: 'AS -> PVD chemical gain; 1 cell pairs, mean count 1'}
  VC_HSN: {sign: excitatory, init: 1.0, doc: 'VC -> HSN chemical gain; 3 cell pairs, mean count 1.67'}
  VC_AVB: {sign: excitatory, init: 1.0, doc: 'VC -> AVB chemical gain; 2 cell pairs, mean count 1'}
  VC_AVJ: {sign: excitatory, init: 1.0, doc: 'VC -> AVJ chemical gain; 1 cell pairs, mean count 1'}
  VC_VB: {sign: excitatory, init: 1.0, doc: 'VC -> VB chemical gain; 2 cell pairs, mean count 1'}
  VC_SABV: {sign: excitatory, init: 1.0, doc: 'VC -> SABV chemical gain; 1 cell pairs, mean count 1'}
  VB_AVG: {sign: excitatory, init: 1.0, doc: 'VB -> AVG chemical gain; 1 cell pairs, mean count 1'}
  VB_PVT: {sign: excitatory, init: 1.0, doc: 'VB -> PVT chemical gain; 1 cell pairs, mean count 1'}
  VC_PVR: {sign: excitatory, init: 1.0, doc: 'VC -> PVR chemical gain; 1 cell pairs, mean count 1'}
  VC_AVH: {sign: excitatory, init: 1.0, doc: 'VC -> AVH chemical gain; 1 cell pairs, mean count 1'}
  I1_I2_gap: {sign: positive, init: 1.0, doc: 'I1 -> I2 electrical gain; 2 cell pairs, mean count 1.5'}
  I1_M3_gap: {sign: positive, init: 1.0, doc: 'I1 -> M3 electrical gain; 1 cell pairs, mean count 2'}
  I1_MC_gap: {sign: positive, init: 1.0, doc: 'I1 -> MC electrical gain; 2 cell pairs, mean count 2.5'}
  I1_NSM_gap: {sign: positive, init: 1.0, doc: 'I1 -> NSM electrical gain; 2 cell pairs, mean count 2.5'}
  I1_RIP_gap: {sign: positive, init: 1.0, doc: 'I1 -> RIP electrical gain; 2 cell pairs, mean count 2'}
  I2_M2_gap: {sign: positive, init: 1.0, doc: 'I2 -> M2 electrical gain; 2 cell pairs, mean count 1'}
  I2_I4_gap: {sign: positive, init: 1.0, doc: 'I2 -> I4 electrical gain; 1 cell pairs, mean count 1'}
  I3_MI_gap: {sign: positive, init: 1.0, doc: 'I3 -> MI electrical gain; 1 cell pairs, mean count 1'}
  I1_I3_gap: {sign: positive, init: 1.0, doc: 'I1 -> I3 electrical gain; 1 cell pairs, mean count 1'}
  I3_M1_gap: {sign: positive, init: 1.0, doc: 'I3 -> M1 electrical gain; 1 cell pairs, mean count 1'}
  I3_M2_gap: {sign: positive, init: 1.0, doc: 'I3 -> M2 electrical gain; 1 cell pairs, mean count 1'}
  I5_M2_gap: {sign: positive, init: 1.0, doc: 'I5 -> M2 electrical gain; 2 cell pairs, mean count 1'}
  I5_M5_gap: {sign: positive, init: 1.0, doc: 'I5 -> M5 electrical gain; 1 cell pairs, mean count 1'}
  I6_M4_gap: {sign: positive, init: 1.0, doc: 'I6 -> M4 electrical gain; 1 cell pairs, mean count 5'}
  M2_MC_gap: {sign: positive, init: 1.0, doc: 'M2 -> MC electrical gain; 2 cell pairs, mean count 6'}
  M2_M4_gap: {sign: positive, init: 1.0, doc: 'M2 -> M4 electrical gain; 1 cell pairs, mean count 1'}
  M3_NSM_gap: {sign: positive, init: 1.0, doc: 'M3 -> NSM electrical gain; 2 cell pairs, mean count 1.5'}
  M2_M3_gap: {sign: positive, init: 1.0, doc: 'M2 -> M3 electrical gain; 1 cell pairs, mean count 1'}
  I2_MC_gap: {sign: positive, init: 1.0, doc: 'I2 -> MC electrical gain; 1 cell pairs, mean count 1'}
  M2_MI_gap: {sign: positive, init: 1.0, doc: 'M2 -> MI electrical gain; 1 cell pairs, mean count 5'}
  NSM_NSM_gap: {sign: positive, init: 1.0, doc: 'NSM -> NSM electrical gain; 1 cell pairs, mean count 2'}
  I2_M1_gap: {sign: positive, init: 1.0, doc: 'I2 -> M1 electrical gain; 1 cell pairs, mean count 1'}
  I2_NSM_gap: {sign: positive, init: 1.0, doc: 'I2 -> NSM electrical gain; 1 cell pairs, mean count 2'}
  I4_M2_gap: {sign: positive, init: 1.0, doc: 'I4 -> M2 electrical gain; 1 cell pairs, mean count 2'}
  I4_M4_gap: {sign: positive, init: 1.0, doc: 'I4 -> M4 electrical gain; 1 cell pairs, mean count 1'}
  M4_M5_gap: {sign: positive, init: 1.0, doc: 'M4 -> M5 electrical gain; 1 cell pairs, mean count 2'}
  ADF_RIP_gap: {sign: positive, init: 1.0, doc: 'ADF -> RIP electrical gain; 1 cell pairs, mean count 2'}
  RIP_RIP_gap: {sign: positive, init: 1.0, doc: 'RIP -> RIP electrical gain; 1 cell pairs, mean count 2'}
  IL1_RIP_gap: {sign: positive, init: 1.0, doc: 'IL1 -> RIP electrical gain; 1 cell pairs, mean count 1'}
  RIP_RMED_gap: {sign: positive, init: 1.0, doc: 'RIP -> RMED electrical gain; 2 cell pairs, mean count 3'}
  RIP_URAV_gap: {sign: positive, init: 1.0, doc: 'RIP -> URAV electrical gain; 1 cell pairs, mean count 1'}
  AIA_ASI_gap: {sign: positive, init: 1.0, doc: 'AIA -> ASI electrical gain; 3 cell pairs, mean count 2'}
  ASI_ASI_gap: {sign: positive, init: 1.0, doc: 'ASI -> ASI electrical gain; 1 cell pairs, mean count 3'}
  AIN_ASI_gap: {sign: positive, init: 1.0, doc: 'AIN -> ASI electrical gain; 1 cell pairs, mean count 1'}
  AIA_AWA_gap: {sign: positive, init: 1.0, doc: 'AIA -> AWA electrical gain; 2 cell pairs, mean count 2'}
  AWA_AWA_gap: {sign: positive, init: 1.0, doc: 'AWA -> AWA electrical gain; 1 cell pairs, mean count 2'}
  ADF_AWA_gap: {sign: positive, init: 1.0, doc: 'ADF -> AWA electrical gain; 1 cell pairs, mean count 3'}
  AIZ_AWA_gap: {sign: positive, init: 1.0, doc: 'AIZ -> AWA electrical gain; 2 cell pairs, mean count 3'}
  AIZ_ASG_gap: {sign: positive, init: 1.0, doc: 'AIZ -> ASG electrical gain; 2 cell pairs, mean count 2'}
  ASE_ASG_gap: {sign: positive, init: 1.0, doc: 'ASE -> ASG electrical gain; 2 cell pairs, mean count 3'}
  ASG_AWB_gap: {sign: positive, init: 1.0, doc: 'ASG -> AWB electrical gain; 1 cell pairs, mean count 1'}
  AIN_ASG_gap: {sign: positive, init: 1.0, doc: 'AIN -> ASG electrical gain; 2 cell pairs, mean count 1'}
  AIM_ASG_gap: {sign: positive, init: 1.0, doc: 'AIM -> ASG electrical gain; 1 cell pairs, mean count 1'}
  ASG_SMDD_gap: {sign: positive, init: 1.0, doc: 'ASG -> SMDD electrical gain; 1 cell pairs, mean count 2'}
  ASE_PVQ_gap: {sign: positive, init: 1.0, doc: 'ASE -> PVQ electrical gain; 1 cell pairs, mean count 1'}
  ASE_AWB_gap: {sign: positive, init: 1.0, doc: 'ASE -> AWB electrical gain; 1 cell pairs, mean count 1'}
  AFD_ASE_gap: {sign: positive, init: 1.0, doc: 'AFD -> ASE electrical gain; 3 cell pairs, mean count 3'}
  ADF_AWC_gap: {sign: positive, init: 1.0, doc: 'ADF -> AWC electrical gain; 1 cell pairs, mean count 1'}
  ADF_AIZ_gap: {sign: positive, init: 1.0, doc: 'ADF -> AIZ electrical gain; 1 cell pairs, mean count 1'}
  ADF_RIA_gap: {sign: positive, init: 1.0, doc: 'ADF -> RIA electrical gain; 1 cell pairs, mean count 1'}
  ADF_AFD_gap: {sign: positive, init: 1.0, doc: 'ADF -> AFD electrical gain; 2 cell pairs, mean count 4'}
  ADF_ASH_gap: {sign: positive, init: 1.0, doc: 'ADF -> ASH electrical gain; 1 cell pairs, mean count 1'}
  ADA_ADF_gap: {sign: positive, init: 1.0, doc: 'ADA -> ADF electrical gain; 2 cell pairs, mean count 4.5'}
  ADF_URB_gap: {sign: positive, init: 1.0, doc: 'ADF -> URB electrical gain; 1 cell pairs, mean count 1'}
  ASE_AWC_gap: {sign: positive, init: 1.0, doc: 'ASE -> AWC electrical gain; 2 cell pairs, mean count 1.5'}
  AUA_AWC_gap: {sign: positive, init: 1.0, doc: 'AUA -> AWC electrical gain; 1 cell pairs, mean count 1'}
  AIA_AWC_gap: {sign: positive, init: 1.0, doc: 'AIA -> AWC electrical gain; 2 cell pairs, mean count 1'}
  ASG_AWC_gap: {sign: positive, init: 1.0, doc: 'ASG -> AWC electrical gain; 1 cell pairs, mean count 2'}
  AFD_AWC_gap: {sign: positive, init: 1.0, doc: 'AFD -> AWC electrical gain; 1 cell pairs, mean count 3'}
  AIA_ASK_gap: {sign: positive, init: 1.0, doc: 'AIA -> ASK electrical gain; 2 cell pairs, mean count 1.5'}
  AIB_ASK_gap: {sign: positive, init: 1.0, doc: 'AIB -> ASK electrical gain; 2 cell pairs, mean count 2'}
  ASK_ASK_gap: {sign: positive, init: 1.0, doc: 'ASK -> ASK electrical gain; 1 cell pairs, mean count 9'}
  ASK_PVQ_gap: {sign: positive, init: 1.0, doc: 'ASK -> PVQ electrical gain; 2 cell pairs, mean count 16.5'}
  ASK_HSN_gap: {sign: positive, init: 1.0, doc: 'ASK -> HSN electrical gain; 3 cell pairs, mean count 2.33'}
  ASH_ASK_gap: {sign: positive, init: 1.0, doc: 'ASH -> ASK electrical gain; 2 cell pairs, mean count 10'}
  ASK_AVH_gap: {sign: positive, init: 1.0, doc: 'ASK -> AVH electrical gain; 2 cell pairs, mean count 9'}
  CEPV_OLQV_gap: {sign: positive, init: 1.0, doc: 'CEPV -> OLQV electrical gain; 2 cell pairs, mean count 2.5'}
  AIM_CEPV_gap: {sign: positive, init: 1.0, doc: 'AIM -> CEPV electrical gain; 1 cell pairs, mean count 1'}
  CEPV_IL2V_gap: {sign: positive, init: 1.0, doc: 'CEPV -> IL2V electrical gain; 1 cell pairs, mean count 1'}
  AIY_AIY_gap: {sign: positive, init: 1.0, doc: 'AIY -> AIY electrical gain; 1 cell pairs, mean count 4'}
  AFD_AIY_gap: {sign: positive, init: 1.0, doc: 'AFD -> AIY electrical gain; 1 cell pairs, mean count 2'}
  AIY_RIM_gap: {sign: positive, init: 1.0, doc: 'AIY -> RIM electrical gain; 2 cell pairs, mean count 4'}
  AIY_AVK_gap: {sign: positive, init: 1.0, doc: 'AIY -> AVK electrical gain; 1 cell pairs, mean count 1'}
  AIY_ASI_gap: {sign: positive, init: 1.0, doc: 'AIY -> ASI electrical gain; 1 cell pairs, mean count 1'}
  AIY_AUA_gap: {sign: positive, init: 1.0, doc: 'AIY -> AUA electrical gain; 1 cell pairs, mean count 1'}
  AIA_AIB_gap: {sign: positive, init: 1.0, doc: 'AIA -> AIB electrical gain; 1 cell pairs, mean count 5'}
  AIA_AIA_gap: {sign: positive, init: 1.0, doc: 'AIA -> AIA electrical gain; 1 cell pairs, mean count 7'}
  AIA_ASJ_gap: {sign: positive, init: 1.0, doc: 'AIA -> ASJ electrical gain; 1 cell pairs, mean count 1'}
  AIA_AWB_gap: {sign: positive, init: 1.0, doc: 'AIA -> AWB electrical gain; 1 cell pairs, mean count 1'}
  AIB_AIZ_gap: {sign: positive, init: 1.0, doc: 'AIB -> AIZ electrical gain; 2 cell pairs, mean count 3.5'}
  AIZ_ASH_gap: {sign: positive, init: 1.0, doc: 'AIZ -> ASH electrical gain; 2 cell pairs, mean count 4'}
  AIZ_AIZ_gap: {sign: positive, init: 1.0, doc: 'AIZ -> AIZ electrical gain; 1 cell pairs, mean count 18'}
  AIZ_RIG_gap: {sign: positive, init: 1.0, doc: 'AIZ -> RIG electrical gain; 1 cell pairs, mean count 1'}
  AIZ_RIH_gap: {sign: positive, init: 1.0, doc: 'AIZ -> RIH electrical gain; 1 cell pairs, mean count 1'}
  RIA_RIB_gap: {sign: positive, init: 1.0, doc: 'RIA -> RIB electrical gain; 1 cell pairs, mean count 1'}
  RIB_RIG_gap: {sign: positive, init: 1.0, doc: 'RIB -> RIG electrical gain; 2 cell pairs, mean count 2.5'}
  AVB_RIB_gap: {sign: positive, init: 1.0, doc: 'AVB -> RIB electrical gain; 4 cell pairs, mean count 3.5'}
  OLQV_RIB_gap: {sign: positive, init: 1.0, doc: 'OLQV -> RIB electrical gain; 2 cell pairs, mean count 4'}
  RIB_RIB_gap: {sign: positive, init: 1.0, doc: 'RIB -> RIB electrical gain; 1 cell pairs, mean count 15'}
  RIB_SIAD_gap: {sign: positive, init: 1.0, doc: 'RIB -> SIAD electrical gain; 2 cell pairs, mean count 2.5'}
  RIB_SIAV_gap: {sign: positive, init: 1.0, doc: 'RIB -> SIAV electrical gain; 2 cell pairs, mean count 1.5'}
  RIB_SMDD_gap: {sign: positive, init: 1.0, doc: 'RIB -> SMDD electrical gain; 3 cell pairs, mean count 3'}
  OLQD_RIB_gap: {sign: positive, init: 1.0, doc: 'OLQD -> RIB electrical gain; 2 cell pairs, mean count 5'}
  RIB_RMEV_gap: {sign: positive, init: 1.0, doc: 'RIB -> RMEV electrical gain; 1 cell pairs, mean count 2'}
  RIB_SIBV_gap: {sign: positive, init: 1.0, doc: 'RIB -> SIBV electrical gain; 2 cell pairs, mean count 4'}
  RIB_SIBD_gap: {sign: positive, init: 1.0, doc: 'RIB -> SIBD electrical gain; 2 cell pairs, mean count 3.5'}
  AFD_AIB_gap: {sign: positive, init: 1.0, doc: 'AFD -> AIB electrical gain; 2 cell pairs, mean count 2'}
  AIB_RIG_gap: {sign: positive, init: 1.0, doc: 'AIB -> RIG electrical gain; 2 cell pairs, mean count 3'}
  AIB_RIV_gap: {sign: positive, init: 1.0, doc: 'AIB -> RIV electrical gain; 2 cell pairs, mean count 2'}
  AIB_SIAD_gap: {sign: positive, init: 1.0, doc: 'AIB -> SIAD electrical gain; 1 cell pairs, mean count 1'}
  AIB_SMDD_gap: {sign: positive, init: 1.0, doc: 'AIB -> SMDD electrical gain; 2 cell pairs, mean count 1.5'}
  AIB_FLP_gap: {sign: positive, init: 1.0, doc: 'AIB -> FLP electrical gain; 1 cell pairs, mean count 1'}
  AIB_RIS_gap: {sign: positive, init: 1.0, doc: 'AIB -> RIS electrical gain; 2 cell pairs, mean count 2'}
  AIB_SDQ_gap: {sign: positive, init: 1.0, doc: 'AIB -> SDQ electrical gain; 1 cell pairs, mean count 1'}
  AIB_RIM_gap: {sign: positive, init: 1.0, doc: 'AIB -> RIM electrical gain; 2 cell pairs, mean count 1.5'}
  AIB_RMED_gap: {sign: positive, init: 1.0, doc: 'AIB -> RMED electrical gain; 1 cell pairs, mean count 2'}
  AIB_DVC_gap: {sign: positive, init: 1.0, doc: 'AIB -> DVC electrical gain; 2 cell pairs, mean count 5.5'}
  SAAV_SMDV_gap: {sign: positive, init: 1.0, doc: 'SAAV -> SMDV electrical gain; 1 cell pairs, mean count 8'}
  SAAV_SMBD_gap: {sign: positive, init: 1.0, doc: 'SAAV -> SMBD electrical gain; 2 cell pairs, mean count 1.5'}
  SAAV_SMBV_gap: {sign: positive, init: 1.0, doc: 'SAAV -> SMBV electrical gain; 2 cell pairs, mean count 16.5'}
  SAAV_SAAV_gap: {sign: positive, init: 1.0, doc: 'SAAV -> SAAV electrical gain; 1 cell pairs, mean count 1'}
  RMDV_SAAV_gap: {sign: positive, init: 1.0, doc: 'RMDV -> SAAV electrical gain; 2 cell pairs, mean count 6'}
  AIN_RIA_gap: {sign: positive, init: 1.0, doc: 'AIN -> RIA electrical gain; 1 cell pairs, mean count 2'}
  RIA_SMDV_gap: {sign: positive, init: 1.0, doc: 'RIA -> SMDV electrical gain; 2 cell pairs, mean count 2.5'}
  RIG_RMF_gap: {sign: positive, init: 1.0, doc: 'RIG -> RMF electrical gain; 2 cell pairs, mean count 1'}
  RIM_RMF_gap: {sign: positive, init: 1.0, doc: 'RIM -> RMF electrical gain; 1 cell pairs, mean count 3'}
  RMF_SAAV_gap: {sign: positive, init: 1.0, doc: 'RMF -> SAAV electrical gain; 1 cell pairs, mean count 1'}
  RMF_SAAD_gap: {sign: positive, init: 1.0, doc: 'RMF -> SAAD electrical gain; 1 cell pairs, mean count 1'}
  ASG_ASI_gap: {sign: positive, init: 1.0, doc: 'ASG -> ASI electrical gain; 1 cell pairs, mean count 4'}
  ADL_ASG_gap: {sign: positive, init: 1.0, doc: 'ADL -> ASG electrical gain; 1 cell pairs, mean count 1'}
  AIA_ASG_gap: {sign: positive, init: 1.0, doc: 'AIA -> ASG electrical gain; 1 cell pairs, mean count 3'}
  ADF_ASG_gap: {sign: positive, init: 1.0, doc: 'ADF -> ASG electrical gain; 1 cell pairs, mean count 1'}
  AIA_ASH_gap: {sign: positive, init: 1.0, doc: 'AIA -> ASH electrical gain; 1 cell pairs, mean count 1'}
  ASH_ASH_gap: {sign: positive, init: 1.0, doc: 'ASH -> ASH electrical gain; 1 cell pairs, mean count 7'}
  AFD_ASH_gap: {sign: positive, init: 1.0, doc: 'AFD -> ASH electrical gain; 1 cell pairs, mean count 4'}
  ADA_ASH_gap: {sign: positive, init: 1.0, doc: 'ADA -> ASH electrical gain; 2 cell pairs, mean count 2.5'}
  ASH_AVH_gap: {sign: positive, init: 1.0, doc: 'ASH -> AVH electrical gain; 1 cell pairs, mean count 2'}
  ASH_AVA_gap: {sign: positive, init: 1.0, doc: 'ASH -> AVA electrical gain; 1 cell pairs, mean count 2'}
  ASH_RMG_gap: {sign: positive, init: 1.0, doc: 'ASH -> RMG electrical gain; 2 cell pairs, mean count 3'}
  ASH_AVE_gap: {sign: positive, init: 1.0, doc: 'ASH -> AVE electrical gain; 1 cell pairs, mean count 1'}
  ASH_RIC_gap: {sign: positive, init: 1.0, doc: 'ASH -> RIC electrical gain; 2 cell pairs, mean count 4.5'}
  ADL_ASK_gap: {sign: positive, init: 1.0, doc: 'ADL -> ASK electrical gain; 1 cell pairs, mean count 1'}
  ADL_ADL_gap: {sign: positive, init: 1.0, doc: 'ADL -> ADL electrical gain; 1 cell pairs, mean count 6'}
  ADF_AIA_gap: {sign: positive, init: 1.0, doc: 'ADF -> AIA electrical gain; 1 cell pairs, mean count 4'}
  AIB_RIC_gap: {sign: positive, init: 1.0, doc: 'AIB -> RIC electrical gain; 1 cell pairs, mean count 1'}
  AIB_SIAV_gap: {sign: positive, init: 1.0, doc: 'AIB -> SIAV electrical gain; 1 cell pairs, mean count 1'}
  AIB_PVP_gap: {sign: positive, init: 1.0, doc: 'AIB -> PVP electrical gain; 1 cell pairs, mean count 2'}
  AIB_PVT_gap: {sign: positive, init: 1.0, doc: 'AIB -> PVT electrical gain; 1 cell pairs, mean count 1'}
  ALA_ASJ_gap: {sign: positive, init: 1.0, doc: 'ALA -> ASJ electrical gain; 1 cell pairs, mean count 2'}
  ASJ_PVQ_gap: {sign: positive, init: 1.0, doc: 'ASJ -> PVQ electrical gain; 2 cell pairs, mean count 3'}
  ASJ_ASJ_gap: {sign: positive, init: 1.0, doc: 'ASJ -> ASJ electrical gain; 1 cell pairs, mean count 7'}
  ASJ_IL2_gap: {sign: positive, init: 1.0, doc: 'ASJ -> IL2 electrical gain; 1 cell pairs, mean count 1'}
  ASJ_SMDD_gap: {sign: positive, init: 1.0, doc: 'ASJ -> SMDD electrical gain; 1 cell pairs, mean count 1'}
  ALA_ASK_gap: {sign: positive, init: 1.0, doc: 'ALA -> ASK electrical gain; 1 cell pairs, mean count 1'}
  ASK_RMG_gap: {sign: positive, init: 1.0, doc: 'ASK -> RMG electrical gain; 1 cell pairs, mean count 1'}
  CEPD_OLQD_gap: {sign: positive, init: 1.0, doc: 'CEPD -> OLQD electrical gain; 2 cell pairs, mean count 5'}
  ALA_HSN_gap: {sign: positive, init: 1.0, doc: 'ALA -> HSN electrical gain; 2 cell pairs, mean count 1'}
  ALA_AVE_gap: {sign: positive, init: 1.0, doc: 'ALA -> AVE electrical gain; 1 cell pairs, mean count 3'}
  ALA_RID_gap: {sign: positive, init: 1.0, doc: 'ALA -> RID electrical gain; 1 cell pairs, mean count 4'}
  ALA_PVD_gap: {sign: positive, init: 1.0, doc: 'ALA -> PVD electrical gain; 2 cell pairs, mean count 250'}
  ALA_CAN_gap: {sign: positive, init: 1.0, doc: 'ALA -> CAN electrical gain; 2 cell pairs, mean count 401'}
  PVQ_PVQ_gap: {sign: positive, init: 1.0, doc: 'PVQ -> PVQ electrical gain; 1 cell pairs, mean count 46'}
  ADA_PVQ_gap: {sign: positive, init: 1.0, doc: 'ADA -> PVQ electrical gain; 2 cell pairs, mean count 3'}
  AVH_PVQ_gap: {sign: positive, init: 1.0, doc: 'AVH -> PVQ electrical gain; 2 cell pairs, mean count 2.5'}
  PVP_PVQ_gap: {sign: positive, init: 1.0, doc: 'PVP -> PVQ electrical gain; 1 cell pairs, mean count 8'}
  PHB_PVQ_gap: {sign: positive, init: 1.0, doc: 'PHB -> PVQ electrical gain; 1 cell pairs, mean count 3'}
  DA_PVQ_gap: {sign: positive, init: 1.0, doc: 'DA -> PVQ electrical gain; 1 cell pairs, mean count 1'}
  AVF_PVQ_gap: {sign: positive, init: 1.0, doc: 'AVF -> PVQ electrical gain; 2 cell pairs, mean count 3.5'}
  AVK_PVQ_gap: {sign: positive, init: 1.0, doc: 'AVK -> PVQ electrical gain; 1 cell pairs, mean count 2'}
  HSN_HSN_gap: {sign: positive, init: 1.0, doc: 'HSN -> HSN electrical gain; 1 cell pairs, mean count 1'}
  HSN_PVP_gap: {sign: positive, init: 1.0, doc: 'HSN -> PVP electrical gain; 2 cell pairs, mean count 1'}
  HSN_RIF_gap: {sign: positive, init: 1.0, doc: 'HSN -> RIF electrical gain; 1 cell pairs, mean count 1'}
  BDU_HSN_gap: {sign: positive, init: 1.0, doc: 'BDU -> HSN electrical gain; 2 cell pairs, mean count 1'}
  HSN_PVN_gap: {sign: positive, init: 1.0, doc: 'HSN -> PVN electrical gain; 2 cell pairs, mean count 2'}
  DD_HSN_gap: {sign: positive, init: 1.0, doc: 'DD -> HSN electrical gain; 1 cell pairs, mean count 1'}
  AIM_ASJ_gap: {sign: positive, init: 1.0, doc: 'AIM -> ASJ electrical gain; 1 cell pairs, mean count 1'}
  ADE_PVQ_gap: {sign: positive, init: 1.0, doc: 'ADE -> PVQ electrical gain; 1 cell pairs, mean count 2'}
  PVQ_PVT_gap: {sign: positive, init: 1.0, doc: 'PVQ -> PVT electrical gain; 1 cell pairs, mean count 1'}
  DVC_PVQ_gap: {sign: positive, init: 1.0, doc: 'DVC -> PVQ electrical gain; 1 cell pairs, mean count 7'}
  DVB_PVQ_gap: {sign: positive, init: 1.0, doc: 'DVB -> PVQ electrical gain; 1 cell pairs, mean count 1'}
  PVQ_PVW_gap: {sign: positive, init: 1.0, doc: 'PVQ -> PVW electrical gain; 1 cell pairs, mean count 1'}
  PDA_PVQ_gap: {sign: positive, init: 1.0, doc: 'PDA -> PVQ electrical gain; 1 cell pairs, mean count 1'}
  ADL_AWA_gap: {sign: positive, init: 1.0, doc: 'ADL -> AWA electrical gain; 1 cell pairs, mean count 1'}
  AWB_AWB_gap: {sign: positive, init: 1.0, doc: 'AWB -> AWB electrical gain; 1 cell pairs, mean count 3'}
  AUA_AWB_gap: {sign: positive, init: 1.0, doc: 'AUA -> AWB electrical gain; 2 cell pairs, mean count 3.5'}
  AWB_RMG_gap: {sign: positive, init: 1.0, doc: 'AWB -> RMG electrical gain; 2 cell pairs, mean count 1'}
  AFD_AFD_gap: {sign: positive, init: 1.0, doc: 'AFD -> AFD electrical gain; 1 cell pairs, mean count 1'}
  AFD_AVE_gap: {sign: positive, init: 1.0, doc: 'AFD -> AVE electrical gain; 1 cell pairs, mean count 1'}
  AFD_URB_gap: {sign: positive, init: 1.0, doc: 'AFD -> URB electrical gain; 2 cell pairs, mean count 5.5'}
  ADA_ADA_gap: {sign: positive, init: 1.0, doc: 'ADA -> ADA electrical gain; 1 cell pairs, mean count 3'}
  ADA_AVD_gap: {sign: positive, init: 1.0, doc: 'ADA -> AVD electrical gain; 2 cell pairs, mean count 2.5'}
  ADA_OLQV_gap: {sign: positive, init: 1.0, doc: 'ADA -> OLQV electrical gain; 1 cell pairs, mean count 4'}
  ADF_AWB_gap: {sign: positive, init: 1.0, doc: 'ADF -> AWB electrical gain; 1 cell pairs, mean count 1'}
  AWB_RIC_gap: {sign: positive, init: 1.0, doc: 'AWB -> RIC electrical gain; 1 cell pairs, mean count 4'}
  ADF_RIH_gap: {sign: positive, init: 1.0, doc: 'ADF -> RIH electrical gain; 1 cell pairs, mean count 1'}
  ADF_SMBV_gap: {sign: positive, init: 1.0, doc: 'ADF -> SMBV electrical gain; 1 cell pairs, mean count 1'}
  ADF_SMDV_gap: {sign: positive, init: 1.0, doc: 'ADF -> SMDV electrical gain; 1 cell pairs, mean count 2'}
  AFD_RMDV_gap: {sign: positive, init: 1.0, doc: 'AFD -> RMDV electrical gain; 1 cell pairs, mean count 1'}
  BAG_RIR_gap: {sign: positive, init: 1.0, doc: 'BAG -> RIR electrical gain; 2 cell pairs, mean count 4.5'}
  AUA_AUA_gap: {sign: positive, init: 1.0, doc: 'AUA -> AUA electrical gain; 1 cell pairs, mean count 2'}
  AUA_URX_gap: {sign: positive, init: 1.0, doc: 'AUA -> URX electrical gain; 1 cell pairs, mean count 3'}
  AIN_AUA_gap: {sign: positive, init: 1.0, doc: 'AIN -> AUA electrical gain; 2 cell pairs, mean count 2'}
  RIF_RMG_gap: {sign: positive, init: 1.0, doc: 'RIF -> RMG electrical gain; 1 cell pairs, mean count 1'}
  AVJ_RIF_gap: {sign: positive, init: 1.0, doc: 'AVJ -> RIF electrical gain; 1 cell pairs, mean count 1'}
  AVG_RIF_gap: {sign: positive, init: 1.0, doc: 'AVG -> RIF electrical gain; 1 cell pairs, mean count 3'}
  DD_RIF_gap: {sign: positive, init: 1.0, doc: 'DD -> RIF electrical gain; 1 cell pairs, mean count 2'}
  RIG_RIG_gap: {sign: positive, init: 1.0, doc: 'RIG -> RIG electrical gain; 1 cell pairs, mean count 81'}
  OLQV_RIG_gap: {sign: positive, init: 1.0, doc: 'OLQV -> RIG electrical gain; 2 cell pairs, mean count 4'}
  OLL_RIG_gap: {sign: positive, init: 1.0, doc: 'OLL -> RIG electrical gain; 2 cell pairs, mean count 4'}
  BAG_RIG_gap: {sign: positive, init: 1.0, doc: 'BAG -> RIG electrical gain; 2 cell pairs, mean count 1.5'}
  AQR_RIG_gap: {sign: positive, init: 1.0, doc: 'AQR -> RIG electrical gain; 1 cell pairs, mean count 3'}
  AVK_RIG_gap: {sign: positive, init: 1.0, doc: 'AVK -> RIG electrical gain; 3 cell pairs, mean count 1.67'}
  ADE_RIG_gap: {sign: positive, init: 1.0, doc: 'ADE -> RIG electrical gain; 1 cell pairs, mean count 1'}
  OLQD_RIG_gap: {sign: positive, init: 1.0, doc: 'OLQD -> RIG electrical gain; 2 cell pairs, mean count 3.5'}
  RIG_URYD_gap: {sign: positive, init: 1.0, doc: 'RIG -> URYD electrical gain; 2 cell pairs, mean count 3.5'}
  RIG_VD_gap: {sign: positive, init: 1.0, doc: 'RIG -> VD electrical gain; 2 cell pairs, mean count 2.5'}
  AIN_BAG_gap: {sign: positive, init: 1.0, doc: 'AIN -> BAG electrical gain; 1 cell pairs, mean count 3'}
  AIN_AIN_gap: {sign: positive, init: 1.0, doc: 'AIN -> AIN electrical gain; 1 cell pairs, mean count 1'}
  ADE_AIN_gap: {sign: positive, init: 1.0, doc: 'ADE -> AIN electrical gain; 2 cell pairs, mean count 3'}
  AVH_AVH_gap: {sign: positive, init: 1.0, doc: 'AVH -> AVH electrical gain; 1 cell pairs, mean count 15'}
  AVH_PVP_gap: {sign: positive, init: 1.0, doc: 'AVH -> PVP electrical gain; 3 cell pairs, mean count 4.33'}
  AVF_AVH_gap: {sign: positive, init: 1.0, doc: 'AVF -> AVH electrical gain; 4 cell pairs, mean count 6.75'}
  AVH_AVJ_gap: {sign: positive, init: 1.0, doc: 'AVH -> AVJ electrical gain; 3 cell pairs, mean count 3.67'}
  AVH_SIAV_gap: {sign: positive, init: 1.0, doc: 'AVH -> SIAV electrical gain; 1 cell pairs, mean count 1'}
  AVH_PHB_gap: {sign: positive, init: 1.0, doc: 'AVH -> PHB electrical gain; 4 cell pairs, mean count 3.75'}
  AVG_AVH_gap: {sign: positive, init: 1.0, doc: 'AVG -> AVH electrical gain; 1 cell pairs, mean count 4'}
  AVH_DA_gap: {sign: positive, init: 1.0, doc: 'AVH -> DA electrical gain; 1 cell pairs, mean count 5'}
  AS_AVH_gap: {sign: positive, init: 1.0, doc: 'AS -> AVH electrical gain; 3 cell pairs, mean count 7'}
  AVH_PHA_gap: {sign: positive, init: 1.0, doc: 'AVH -> PHA electrical gain; 2 cell pairs, mean count 1.5'}
  AVH_DVC_gap: {sign: positive, init: 1.0, doc: 'AVH -> DVC electrical gain; 1 cell pairs, mean count 4'}
  AVH_DD_gap: {sign: positive, init: 1.0, doc: 'AVH -> DD electrical gain; 1 cell pairs, mean count 1'}
  AVH_VD_gap: {sign: positive, init: 1.0, doc: 'AVH -> VD electrical gain; 2 cell pairs, mean count 10.5'}
  PVP_RIG_gap: {sign: positive, init: 1.0, doc: 'PVP -> RIG electrical gain; 1 cell pairs, mean count 2'}
  RIG_RME_gap: {sign: positive, init: 1.0, doc: 'RIG -> RME electrical gain; 1 cell pairs, mean count 2'}
  RIG_URYV_gap: {sign: positive, init: 1.0, doc: 'RIG -> URYV electrical gain; 1 cell pairs, mean count 3'}
  AVB_AVB_gap: {sign: positive, init: 1.0, doc: 'AVB -> AVB electrical gain; 1 cell pairs, mean count 18'}
  AVA_AVB_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVB electrical gain; 1 cell pairs, mean count 3'}
  AVB_SIBV_gap: {sign: positive, init: 1.0, doc: 'AVB -> SIBV electrical gain; 3 cell pairs, mean count 2.33'}
  AVB_RID_gap: {sign: positive, init: 1.0, doc: 'AVB -> RID electrical gain; 2 cell pairs, mean count 4.5'}
  AQR_AVB_gap: {sign: positive, init: 1.0, doc: 'AQR -> AVB electrical gain; 1 cell pairs, mean count 3'}
  AVB_DVA_gap: {sign: positive, init: 1.0, doc: 'AVB -> DVA electrical gain; 2 cell pairs, mean count 7'}
  AVB_SDQ_gap: {sign: positive, init: 1.0, doc: 'AVB -> SDQ electrical gain; 1 cell pairs, mean count 1'}
  AVB_DB_gap: {sign: positive, init: 1.0, doc: 'AVB -> DB electrical gain; 12 cell pairs, mean count 5.75'}
  AVB_PVN_gap: {sign: positive, init: 1.0, doc: 'AVB -> PVN electrical gain; 3 cell pairs, mean count 4.67'}
  AVB_VB_gap: {sign: positive, init: 1.0, doc: 'AVB -> VB electrical gain; 19 cell pairs, mean count 4.58'}
  AS_AVB_gap: {sign: positive, init: 1.0, doc: 'AS -> AVB electrical gain; 3 cell pairs, mean count 1.33'}
  SIAD_SMBD_gap: {sign: positive, init: 1.0, doc: 'SIAD -> SMBD electrical gain; 2 cell pairs, mean count 2.5'}
  SAAD_SMBD_gap: {sign: positive, init: 1.0, doc: 'SAAD -> SMBD electrical gain; 1 cell pairs, mean count 3'}
  AVK_SMBD_gap: {sign: positive, init: 1.0, doc: 'AVK -> SMBD electrical gain; 4 cell pairs, mean count 3.5'}
  SIBV_SMBD_gap: {sign: positive, init: 1.0, doc: 'SIBV -> SMBD electrical gain; 1 cell pairs, mean count 1'}
  SIBD_SMBD_gap: {sign: positive, init: 1.0, doc: 'SIBD -> SMBD electrical gain; 1 cell pairs, mean count 1'}
  SIBV_SMBV_gap: {sign: positive, init: 1.0, doc: 'SIBV -> SMBV electrical gain; 1 cell pairs, mean count 2'}
  AVK_SMBV_gap: {sign: positive, init: 1.0, doc: 'AVK -> SMBV electrical gain; 3 cell pairs, mean count 4.67'}
  SIBD_SMBV_gap: {sign: positive, init: 1.0, doc: 'SIBD -> SMBV electrical gain; 2 cell pairs, mean count 2'}
  AVA_URYV_gap: {sign: positive, init: 1.0, doc: 'AVA -> URYV electrical gain; 2 cell pairs, mean count 1.5'}
  OLQV_URB_gap: {sign: positive, init: 1.0, doc: 'OLQV -> URB electrical gain; 1 cell pairs, mean count 5'}
  OLQV_RMDD_gap: {sign: positive, init: 1.0, doc: 'OLQV -> RMDD electrical gain; 2 cell pairs, mean count 2'}
  OLQV_RMDV_gap: {sign: positive, init: 1.0, doc: 'OLQV -> RMDV electrical gain; 1 cell pairs, mean count 2'}
  OLQV_RMH_gap: {sign: positive, init: 1.0, doc: 'OLQV -> RMH electrical gain; 1 cell pairs, mean count 1'}
  AIM_SMBV_gap: {sign: positive, init: 1.0, doc: 'AIM -> SMBV electrical gain; 1 cell pairs, mean count 1'}
  AIM_AVK_gap: {sign: positive, init: 1.0, doc: 'AIM -> AVK electrical gain; 1 cell pairs, mean count 3'}
  RIA_RMDD_gap: {sign: positive, init: 1.0, doc: 'RIA -> RMDD electrical gain; 2 cell pairs, mean count 1'}
  RIA_SIAV_gap: {sign: positive, init: 1.0, doc: 'RIA -> SIAV electrical gain; 2 cell pairs, mean count 1'}
  RIA_SAAV_gap: {sign: positive, init: 1.0, doc: 'RIA -> SAAV electrical gain; 1 cell pairs, mean count 1'}
  RIA_SMDD_gap: {sign: positive, init: 1.0, doc: 'RIA -> SMDD electrical gain; 1 cell pairs, mean count 1'}
  IL2_URX_gap: {sign: positive, init: 1.0, doc: 'IL2 -> URX electrical gain; 2 cell pairs, mean count 2.5'}
  IL2_RMG_gap: {sign: positive, init: 1.0, doc: 'IL2 -> RMG electrical gain; 2 cell pairs, mean count 3'}
  IL2_URB_gap: {sign: positive, init: 1.0, doc: 'IL2 -> URB electrical gain; 2 cell pairs, mean count 4'}
  OLL_OLL_gap: {sign: positive, init: 1.0, doc: 'OLL -> OLL electrical gain; 1 cell pairs, mean count 11'}
  ADL_AVD_gap: {sign: positive, init: 1.0, doc: 'ADL -> AVD electrical gain; 1 cell pairs, mean count 2'}
  ADL_RMG_gap: {sign: positive, init: 1.0, doc: 'ADL -> RMG electrical gain; 1 cell pairs, mean count 3'}
  RMG_URX_gap: {sign: positive, init: 1.0, doc: 'RMG -> URX electrical gain; 2 cell pairs, mean count 4'}
  AUA_RMDV_gap: {sign: positive, init: 1.0, doc: 'AUA -> RMDV electrical gain; 1 cell pairs, mean count 2'}
  RIV_SMDV_gap: {sign: positive, init: 1.0, doc: 'RIV -> SMDV electrical gain; 2 cell pairs, mean count 5'}
  RIV_RIV_gap: {sign: positive, init: 1.0, doc: 'RIV -> RIV electrical gain; 1 cell pairs, mean count 28'}
  RIV_SAAD_gap: {sign: positive, init: 1.0, doc: 'RIV -> SAAD electrical gain; 2 cell pairs, mean count 1.5'}
  RIV_SDQ_gap: {sign: positive, init: 1.0, doc: 'RIV -> SDQ electrical gain; 2 cell pairs, mean count 4'}
  RIV_SIBD_gap: {sign: positive, init: 1.0, doc: 'RIV -> SIBD electrical gain; 1 cell pairs, mean count 1'}
  ALN_SMDV_gap: {sign: positive, init: 1.0, doc: 'ALN -> SMDV electrical gain; 1 cell pairs, mean count 1'}
  SMDD_SMDV_gap: {sign: positive, init: 1.0, doc: 'SMDD -> SMDV electrical gain; 1 cell pairs, mean count 1'}
  RMDV_SMDV_gap: {sign: positive, init: 1.0, doc: 'RMDV -> SMDV electrical gain; 2 cell pairs, mean count 6.5'}
  RIS_SMDV_gap: {sign: positive, init: 1.0, doc: 'RIS -> SMDV electrical gain; 1 cell pairs, mean count 2'}
  SMDV_VB_gap: {sign: positive, init: 1.0, doc: 'SMDV -> VB electrical gain; 1 cell pairs, mean count 6'}
  RMEV_SMDV_gap: {sign: positive, init: 1.0, doc: 'RMEV -> SMDV electrical gain; 1 cell pairs, mean count 1'}
  BAG_BAG_gap: {sign: positive, init: 1.0, doc: 'BAG -> BAG electrical gain; 1 cell pairs, mean count 1'}
  RIC_URX_gap: {sign: positive, init: 1.0, doc: 'RIC -> URX electrical gain; 1 cell pairs, mean count 1'}
  FLP_RIH_gap: {sign: positive, init: 1.0, doc: 'FLP -> RIH electrical gain; 1 cell pairs, mean count 1'}
  CEPV_RIH_gap: {sign: positive, init: 1.0, doc: 'CEPV -> RIH electrical gain; 1 cell pairs, mean count 1'}
  OLQD_RIH_gap: {sign: positive, init: 1.0, doc: 'OLQD -> RIH electrical gain; 1 cell pairs, mean count 2'}
  AVD_AVH_gap: {sign: positive, init: 1.0, doc: 'AVD -> AVH electrical gain; 1 cell pairs, mean count 2'}
  AVH_PVN_gap: {sign: positive, init: 1.0, doc: 'AVH -> PVN electrical gain; 1 cell pairs, mean count 1'}
  AVH_DB_gap: {sign: positive, init: 1.0, doc: 'AVH -> DB electrical gain; 1 cell pairs, mean count 3'}
  AVH_LUA_gap: {sign: positive, init: 1.0, doc: 'AVH -> LUA electrical gain; 1 cell pairs, mean count 1'}
  AVA_PVP_gap: {sign: positive, init: 1.0, doc: 'AVA -> PVP electrical gain; 2 cell pairs, mean count 1.5'}
  PVP_RMG_gap: {sign: positive, init: 1.0, doc: 'PVP -> RMG electrical gain; 1 cell pairs, mean count 3'}
  AVJ_PVP_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PVP electrical gain; 1 cell pairs, mean count 1'}
  AVE_PVP_gap: {sign: positive, init: 1.0, doc: 'AVE -> PVP electrical gain; 1 cell pairs, mean count 1'}
  AQR_PVP_gap: {sign: positive, init: 1.0, doc: 'AQR -> PVP electrical gain; 2 cell pairs, mean count 51'}
  PVP_PVP_gap: {sign: positive, init: 1.0, doc: 'PVP -> PVP electrical gain; 1 cell pairs, mean count 2'}
  PQR_PVP_gap: {sign: positive, init: 1.0, doc: 'PQR -> PVP electrical gain; 2 cell pairs, mean count 13'}
  PVN_PVP_gap: {sign: positive, init: 1.0, doc: 'PVN -> PVP electrical gain; 2 cell pairs, mean count 2'}
  AVK_PVP_gap: {sign: positive, init: 1.0, doc: 'AVK -> PVP electrical gain; 3 cell pairs, mean count 10.3'}
  AVL_PVP_gap: {sign: positive, init: 1.0, doc: 'AVL -> PVP electrical gain; 2 cell pairs, mean count 4.5'}
  PHA_PVP_gap: {sign: positive, init: 1.0, doc: 'PHA -> PVP electrical gain; 2 cell pairs, mean count 11'}
  PVP_PVT_gap: {sign: positive, init: 1.0, doc: 'PVP -> PVT electrical gain; 2 cell pairs, mean count 15.5'}
  DVC_PVP_gap: {sign: positive, init: 1.0, doc: 'DVC -> PVP electrical gain; 2 cell pairs, mean count 27'}
  DD_PVP_gap: {sign: positive, init: 1.0, doc: 'DD -> PVP electrical gain; 2 cell pairs, mean count 5.5'}
  DVB_PVP_gap: {sign: positive, init: 1.0, doc: 'DVB -> PVP electrical gain; 2 cell pairs, mean count 4'}
  PVP_VC_gap: {sign: positive, init: 1.0, doc: 'PVP -> VC electrical gain; 1 cell pairs, mean count 1'}
  PVP_PVW_gap: {sign: positive, init: 1.0, doc: 'PVP -> PVW electrical gain; 1 cell pairs, mean count 1'}
  PVP_VD_gap: {sign: positive, init: 1.0, doc: 'PVP -> VD electrical gain; 2 cell pairs, mean count 23'}
  SMBD_SMBV_gap: {sign: positive, init: 1.0, doc: 'SMBD -> SMBV electrical gain; 1 cell pairs, mean count 2'}
  RIB_SMBD_gap: {sign: positive, init: 1.0, doc: 'RIB -> SMBD electrical gain; 1 cell pairs, mean count 2'}
  ALN_SMBD_gap: {sign: positive, init: 1.0, doc: 'ALN -> SMBD electrical gain; 1 cell pairs, mean count 3'}
  SMBD_SMDD_gap: {sign: positive, init: 1.0, doc: 'SMBD -> SMDD electrical gain; 1 cell pairs, mean count 1'}
  ALM_SMBD_gap: {sign: positive, init: 1.0, doc: 'ALM -> SMBD electrical gain; 1 cell pairs, mean count 1'}
  RMG_SMBV_gap: {sign: positive, init: 1.0, doc: 'RMG -> SMBV electrical gain; 1 cell pairs, mean count 3'}
  SMBV_URB_gap: {sign: positive, init: 1.0, doc: 'SMBV -> URB electrical gain; 1 cell pairs, mean count 1'}
  AVA_AVD_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVD electrical gain; 4 cell pairs, mean count 8.25'}
  AVA_AVA_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVA electrical gain; 1 cell pairs, mean count 18'}
  AVA_PVC_gap: {sign: positive, init: 1.0, doc: 'AVA -> PVC electrical gain; 4 cell pairs, mean count 13'}
  AVA_AVJ_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVJ electrical gain; 3 cell pairs, mean count 4.67'}
  AVA_AVE_gap: {sign: positive, init: 1.0, doc: 'AVA -> AVE electrical gain; 2 cell pairs, mean count 2'}
  AVA_LUA_gap: {sign: positive, init: 1.0, doc: 'AVA -> LUA electrical gain; 3 cell pairs, mean count 2.67'}
  AVA_PVN_gap: {sign: positive, init: 1.0, doc: 'AVA -> PVN electrical gain; 1 cell pairs, mean count 1'}
  AVA_DA_gap: {sign: positive, init: 1.0, doc: 'AVA -> DA electrical gain; 17 cell pairs, mean count 4.76'}
  AVA_VA_gap: {sign: positive, init: 1.0, doc: 'AVA -> VA electrical gain; 20 cell pairs, mean count 5.65'}
  AVA_PLM_gap: {sign: positive, init: 1.0, doc: 'AVA -> PLM electrical gain; 3 cell pairs, mean count 2'}
  AVA_URYD_gap: {sign: positive, init: 1.0, doc: 'AVA -> URYD electrical gain; 2 cell pairs, mean count 3.5'}
  AVA_RIM_gap: {sign: positive, init: 1.0, doc: 'AVA -> RIM electrical gain; 3 cell pairs, mean count 7'}
  AVA_SABD_gap: {sign: positive, init: 1.0, doc: 'AVA -> SABD electrical gain; 1 cell pairs, mean count 7'}
  AVA_VB_gap: {sign: positive, init: 1.0, doc: 'AVA -> VB electrical gain; 1 cell pairs, mean count 2'}
  AVA_PVD_gap: {sign: positive, init: 1.0, doc: 'AVA -> PVD electrical gain; 2 cell pairs, mean count 5'}
  AVA_PHC_gap: {sign: positive, init: 1.0, doc: 'AVA -> PHC electrical gain; 3 cell pairs, mean count 1.67'}
  AS_AVA_gap: {sign: positive, init: 1.0, doc: 'AS -> AVA electrical gain; 5 cell pairs, mean count 2.6'}
  AVA_SABV_gap: {sign: positive, init: 1.0, doc: 'AVA -> SABV electrical gain; 3 cell pairs, mean count 8.33'}
  ADE_IL2_gap: {sign: positive, init: 1.0, doc: 'ADE -> IL2 electrical gain; 1 cell pairs, mean count 2'}
  IL2_OLL_gap: {sign: positive, init: 1.0, doc: 'IL2 -> OLL electrical gain; 1 cell pairs, mean count 2'}
  IL2_RME_gap: {sign: positive, init: 1.0, doc: 'IL2 -> RME electrical gain; 1 cell pairs, mean count 2'}
  IL2_RMD_gap: {sign: positive, init: 1.0, doc: 'IL2 -> RMD electrical gain; 1 cell pairs, mean count 2'}
  IL2_URAV_gap: {sign: positive, init: 1.0, doc: 'IL2 -> URAV electrical gain; 1 cell pairs, mean count 1'}
  AIM_SIBD_gap: {sign: positive, init: 1.0, doc: 'AIM -> SIBD electrical gain; 1 cell pairs, mean count 2'}
  AVF_PVC_gap: {sign: positive, init: 1.0, doc: 'AVF -> PVC electrical gain; 1 cell pairs, mean count 1'}
  AVF_PVP_gap: {sign: positive, init: 1.0, doc: 'AVF -> PVP electrical gain; 2 cell pairs, mean count 2.5'}
  AVF_AVG_gap: {sign: positive, init: 1.0, doc: 'AVF -> AVG electrical gain; 1 cell pairs, mean count 1'}
  AS_AVF_gap: {sign: positive, init: 1.0, doc: 'AS -> AVF electrical gain; 1 cell pairs, mean count 2'}
  AVF_PVN_gap: {sign: positive, init: 1.0, doc: 'AVF -> PVN electrical gain; 1 cell pairs, mean count 1'}
  AVF_AVF_gap: {sign: positive, init: 1.0, doc: 'AVF -> AVF electrical gain; 1 cell pairs, mean count 31'}
  AVF_VD_gap: {sign: positive, init: 1.0, doc: 'AVF -> VD electrical gain; 1 cell pairs, mean count 3'}
  AVF_VC_gap: {sign: positive, init: 1.0, doc: 'AVF -> VC electrical gain; 4 cell pairs, mean count 1'}
  AVD_AVD_gap: {sign: positive, init: 1.0, doc: 'AVD -> AVD electrical gain; 1 cell pairs, mean count 6'}
  AVD_AVJ_gap: {sign: positive, init: 1.0, doc: 'AVD -> AVJ electrical gain; 2 cell pairs, mean count 3.5'}
  AVD_FLP_gap: {sign: positive, init: 1.0, doc: 'AVD -> FLP electrical gain; 3 cell pairs, mean count 5.33'}
  AVD_PQR_gap: {sign: positive, init: 1.0, doc: 'AVD -> PQR electrical gain; 2 cell pairs, mean count 2.5'}
  AVD_RIF_gap: {sign: positive, init: 1.0, doc: 'AVD -> RIF electrical gain; 1 cell pairs, mean count 1'}
  AVD_AVM_gap: {sign: positive, init: 1.0, doc: 'AVD -> AVM electrical gain; 1 cell pairs, mean count 8'}
  AVD_PVN_gap: {sign: positive, init: 1.0, doc: 'AVD -> PVN electrical gain; 3 cell pairs, mean count 1'}
  AVD_PLM_gap: {sign: positive, init: 1.0, doc: 'AVD -> PLM electrical gain; 2 cell pairs, mean count 2.5'}
  AVD_PVT_gap: {sign: positive, init: 1.0, doc: 'AVD -> PVT electrical gain; 1 cell pairs, mean count 1'}
  AVD_VA_gap: {sign: positive, init: 1.0, doc: 'AVD -> VA electrical gain; 1 cell pairs, mean count 1'}
  ALM_AVD_gap: {sign: positive, init: 1.0, doc: 'ALM -> AVD electrical gain; 1 cell pairs, mean count 2'}
  AVD_SIAD_gap: {sign: positive, init: 1.0, doc: 'AVD -> SIAD electrical gain; 1 cell pairs, mean count 1'}
  AVD_PVC_gap: {sign: positive, init: 1.0, doc: 'AVD -> PVC electrical gain; 1 cell pairs, mean count 2'}
  AVD_SIBD_gap: {sign: positive, init: 1.0, doc: 'AVD -> SIBD electrical gain; 1 cell pairs, mean count 1'}
  AVD_PVW_gap: {sign: positive, init: 1.0, doc: 'AVD -> PVW electrical gain; 1 cell pairs, mean count 1'}
  AVE_RIM_gap: {sign: positive, init: 1.0, doc: 'AVE -> RIM electrical gain; 4 cell pairs, mean count 9.25'}
  RIM_SIAD_gap: {sign: positive, init: 1.0, doc: 'RIM -> SIAD electrical gain; 2 cell pairs, mean count 1'}
  RIM_RIS_gap: {sign: positive, init: 1.0, doc: 'RIM -> RIS electrical gain; 2 cell pairs, mean count 2'}
  RIM_RMD_gap: {sign: positive, init: 1.0, doc: 'RIM -> RMD electrical gain; 1 cell pairs, mean count 1'}
  AVA_RMD_gap: {sign: positive, init: 1.0, doc: 'AVA -> RMD electrical gain; 1 cell pairs, mean count 2'}
  AVA_SAAV_gap: {sign: positive, init: 1.0, doc: 'AVA -> SAAV electrical gain; 1 cell pairs, mean count 1'}
  AVA_PQR_gap: {sign: positive, init: 1.0, doc: 'AVA -> PQR electrical gain; 1 cell pairs, mean count 17'}
  AVA_PHB_gap: {sign: positive, init: 1.0, doc: 'AVA -> PHB electrical gain; 1 cell pairs, mean count 1'}
  AVA_PVT_gap: {sign: positive, init: 1.0, doc: 'AVA -> PVT electrical gain; 1 cell pairs, mean count 2'}
  AVA_RMDV_gap: {sign: positive, init: 1.0, doc: 'AVA -> RMDV electrical gain; 1 cell pairs, mean count 1'}
  AVA_SIBD_gap: {sign: positive, init: 1.0, doc: 'AVA -> SIBD electrical gain; 1 cell pairs, mean count 1'}
  AVA_VD_gap: {sign: positive, init: 1.0, doc: 'AVA -> VD electrical gain; 1 cell pairs, mean count 1'}
  AVA_PVW_gap: {sign: positive, init: 1.0, doc: 'AVA -> PVW electrical gain; 1 cell pairs, mean count 2'}
  RMG_RMH_gap: {sign: positive, init: 1.0, doc: 'RMG -> RMH electrical gain; 3 cell pairs, mean count 3.67'}
  ALN_RMG_gap: {sign: positive, init: 1.0, doc: 'ALN -> RMG electrical gain; 1 cell pairs, mean count 1'}
  AVE_AVE_gap: {sign: positive, init: 1.0, doc: 'AVE -> AVE electrical gain; 1 cell pairs, mean count 5'}
  AVE_RMDD_gap: {sign: positive, init: 1.0, doc: 'AVE -> RMDD electrical gain; 1 cell pairs, mean count 2'}
  AVE_RMD_gap: {sign: positive, init: 1.0, doc: 'AVE -> RMD electrical gain; 1 cell pairs, mean count 5'}
  AVE_SMDD_gap: {sign: positive, init: 1.0, doc: 'AVE -> SMDD electrical gain; 1 cell pairs, mean count 1'}
  AVE_RMDV_gap: {sign: positive, init: 1.0, doc: 'AVE -> RMDV electrical gain; 3 cell pairs, mean count 3.33'}
  AVE_RIF_gap: {sign: positive, init: 1.0, doc: 'AVE -> RIF electrical gain; 1 cell pairs, mean count 1'}
  AVE_DA_gap: {sign: positive, init: 1.0, doc: 'AVE -> DA electrical gain; 1 cell pairs, mean count 1'}
  AVE_RMEV_gap: {sign: positive, init: 1.0, doc: 'AVE -> RMEV electrical gain; 2 cell pairs, mean count 1'}
  AVE_AVK_gap: {sign: positive, init: 1.0, doc: 'AVE -> AVK electrical gain; 1 cell pairs, mean count 1'}
  AS_AVE_gap: {sign: positive, init: 1.0, doc: 'AS -> AVE electrical gain; 2 cell pairs, mean count 1.5'}
  AVJ_PVC_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PVC electrical gain; 4 cell pairs, mean count 6.5'}
  DVA_PVC_gap: {sign: positive, init: 1.0, doc: 'DVA -> PVC electrical gain; 2 cell pairs, mean count 2'}
  PVC_PVC_gap: {sign: positive, init: 1.0, doc: 'PVC -> PVC electrical gain; 1 cell pairs, mean count 67'}
  PQR_PVC_gap: {sign: positive, init: 1.0, doc: 'PQR -> PVC electrical gain; 1 cell pairs, mean count 2'}
  PHB_PVC_gap: {sign: positive, init: 1.0, doc: 'PHB -> PVC electrical gain; 1 cell pairs, mean count 3'}
  PVC_PVN_gap: {sign: positive, init: 1.0, doc: 'PVC -> PVN electrical gain; 1 cell pairs, mean count 2'}
  DA_PVC_gap: {sign: positive, init: 1.0, doc: 'DA -> PVC electrical gain; 5 cell pairs, mean count 5'}
  DB_PVC_gap: {sign: positive, init: 1.0, doc: 'DB -> PVC electrical gain; 2 cell pairs, mean count 5'}
  PDE_PVC_gap: {sign: positive, init: 1.0, doc: 'PDE -> PVC electrical gain; 3 cell pairs, mean count 1.67'}
  PLM_PVC_gap: {sign: positive, init: 1.0, doc: 'PLM -> PVC electrical gain; 2 cell pairs, mean count 6'}
  PVC_VA_gap: {sign: positive, init: 1.0, doc: 'PVC -> VA electrical gain; 4 cell pairs, mean count 8'}
  PVC_VB_gap: {sign: positive, init: 1.0, doc: 'PVC -> VB electrical gain; 4 cell pairs, mean count 2.25'}
  LUA_PVC_gap: {sign: positive, init: 1.0, doc: 'LUA -> PVC electrical gain; 1 cell pairs, mean count 1'}
  DD_PVC_gap: {sign: positive, init: 1.0, doc: 'DD -> PVC electrical gain; 1 cell pairs, mean count 1'}
  PVC_PVW_gap: {sign: positive, init: 1.0, doc: 'PVC -> PVW electrical gain; 3 cell pairs, mean count 8'}
  PVC_VD_gap: {sign: positive, init: 1.0, doc: 'PVC -> VD electrical gain; 1 cell pairs, mean count 1'}
  AVJ_AVJ_gap: {sign: positive, init: 1.0, doc: 'AVJ -> AVJ electrical gain; 1 cell pairs, mean count 10'}
  AVJ_RIS_gap: {sign: positive, init: 1.0, doc: 'AVJ -> RIS electrical gain; 1 cell pairs, mean count 15'}
  AVJ_PQR_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PQR electrical gain; 2 cell pairs, mean count 3.5'}
  AVJ_LUA_gap: {sign: positive, init: 1.0, doc: 'AVJ -> LUA electrical gain; 3 cell pairs, mean count 2.33'}
  AVJ_PVN_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PVN electrical gain; 3 cell pairs, mean count 3.67'}
  AVJ_PVT_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PVT electrical gain; 1 cell pairs, mean count 1'}
  AVJ_PVW_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PVW electrical gain; 2 cell pairs, mean count 4'}
  AVJ_PDB_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PDB electrical gain; 1 cell pairs, mean count 2'}
  ADE_AVJ_gap: {sign: positive, init: 1.0, doc: 'ADE -> AVJ electrical gain; 1 cell pairs, mean count 1'}
  AVJ_PHB_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PHB electrical gain; 1 cell pairs, mean count 1'}
  AVG_AVJ_gap: {sign: positive, init: 1.0, doc: 'AVG -> AVJ electrical gain; 1 cell pairs, mean count 1'}
  AVJ_PHC_gap: {sign: positive, init: 1.0, doc: 'AVJ -> PHC electrical gain; 1 cell pairs, mean count 1'}
  OLQD_URB_gap: {sign: positive, init: 1.0, doc: 'OLQD -> URB electrical gain; 2 cell pairs, mean count 5'}
  AVK_RIC_gap: {sign: positive, init: 1.0, doc: 'AVK -> RIC electrical gain; 2 cell pairs, mean count 3'}
  RIC_RMH_gap: {sign: positive, init: 1.0, doc: 'RIC -> RMH electrical gain; 1 cell pairs, mean count 1'}
  SIAV_SIBV_gap: {sign: positive, init: 1.0, doc: 'SIAV -> SIBV electrical gain; 1 cell pairs, mean count 2'}
  SDQ_SIBV_gap: {sign: positive, init: 1.0, doc: 'SDQ -> SIBV electrical gain; 1 cell pairs, mean count 2'}
  PVC_SIBV_gap: {sign: positive, init: 1.0, doc: 'PVC -> SIBV electrical gain; 2 cell pairs, mean count 1'}
  ADE_SIBV_gap: {sign: positive, init: 1.0, doc: 'ADE -> SIBV electrical gain; 1 cell pairs, mean count 1'}
  RMD_SIBV_gap: {sign: positive, init: 1.0, doc: 'RMD -> SIBV electrical gain; 1 cell pairs, mean count 2'}
  SIBV_SIBV_gap: {sign: positive, init: 1.0, doc: 'SIBV -> SIBV electrical gain; 1 cell pairs, mean count 1'}
  SIBD_SIBV_gap: {sign: positive, init: 1.0, doc: 'SIBD -> SIBV electrical gain; 2 cell pairs, mean count 9'}
  AVE_BAG_gap: {sign: positive, init: 1.0, doc: 'AVE -> BAG electrical gain; 1 cell pairs, mean count 1'}
  AVE_RMG_gap: {sign: positive, init: 1.0, doc: 'AVE -> RMG electrical gain; 1 cell pairs, mean count 2'}
  AVE_RIS_gap: {sign: positive, init: 1.0, doc: 'AVE -> RIS electrical gain; 1 cell pairs, mean count 3'}
  AVE_AVL_gap: {sign: positive, init: 1.0, doc: 'AVE -> AVL electrical gain; 1 cell pairs, mean count 1'}
  AVE_SMDV_gap: {sign: positive, init: 1.0, doc: 'AVE -> SMDV electrical gain; 1 cell pairs, mean count 1'}
  AS_RID_gap: {sign: positive, init: 1.0, doc: 'AS -> RID electrical gain; 1 cell pairs, mean count 1'}
  DB_RID_gap: {sign: positive, init: 1.0, doc: 'DB -> RID electrical gain; 2 cell pairs, mean count 1.5'}
  DA_RID_gap: {sign: positive, init: 1.0, doc: 'DA -> RID electrical gain; 1 cell pairs, mean count 1'}
  PDB_RID_gap: {sign: positive, init: 1.0, doc: 'PDB -> RID electrical gain; 1 cell pairs, mean count 2'}
  IL1V_URAV_gap: {sign: positive, init: 1.0, doc: 'IL1V -> URAV electrical gain; 1 cell pairs, mean count 4'}
  AQR_AVK_gap: {sign: positive, init: 1.0, doc: 'AQR -> AVK electrical gain; 2 cell pairs, mean count 4.5'}
  IL1_IL1D_gap: {sign: positive, init: 1.0, doc: 'IL1 -> IL1D electrical gain; 2 cell pairs, mean count 5'}
  IL1D_RMEV_gap: {sign: positive, init: 1.0, doc: 'IL1D -> RMEV electrical gain; 2 cell pairs, mean count 2.5'}
  IL1D_IL1D_gap: {sign: positive, init: 1.0, doc: 'IL1D -> IL1D electrical gain; 1 cell pairs, mean count 3'}
  RMDD_RMG_gap: {sign: positive, init: 1.0, doc: 'RMDD -> RMG electrical gain; 1 cell pairs, mean count 1'}
  ALM_RMG_gap: {sign: positive, init: 1.0, doc: 'ALM -> RMG electrical gain; 1 cell pairs, mean count 3'}
  AVF_RMG_gap: {sign: positive, init: 1.0, doc: 'AVF -> RMG electrical gain; 1 cell pairs, mean count 1'}
  ALM_PVR_gap: {sign: positive, init: 1.0, doc: 'ALM -> PVR electrical gain; 2 cell pairs, mean count 3'}
  ALM_SDQ_gap: {sign: positive, init: 1.0, doc: 'ALM -> SDQ electrical gain; 1 cell pairs, mean count 2'}
  ALM_AVM_gap: {sign: positive, init: 1.0, doc: 'ALM -> AVM electrical gain; 2 cell pairs, mean count 11.5'}
  RMDD_RMDV_gap: {sign: positive, init: 1.0, doc: 'RMDD -> RMDV electrical gain; 2 cell pairs, mean count 3.5'}
  RMDD_SMDD_gap: {sign: positive, init: 1.0, doc: 'RMDD -> SMDD electrical gain; 2 cell pairs, mean count 2'}
  RMD_RMDD_gap: {sign: positive, init: 1.0, doc: 'RMD -> RMDD electrical gain; 2 cell pairs, mean count 1'}
  IL1V_RMDD_gap: {sign: positive, init: 1.0, doc: 'IL1V -> RMDD electrical gain; 1 cell pairs, mean count 1'}
  RMDD_SIBV_gap: {sign: positive, init: 1.0, doc: 'RMDD -> SIBV electrical gain; 1 cell pairs, mean count 2'}
  RIS_RMD_gap: {sign: positive, init: 1.0, doc: 'RIS -> RMD electrical gain; 1 cell pairs, mean count 1'}
  RMD_RMDV_gap: {sign: positive, init: 1.0, doc: 'RMD -> RMDV electrical gain; 2 cell pairs, mean count 1'}
  RMDD_SIAD_gap: {sign: positive, init: 1.0, doc: 'RMDD -> SIAD electrical gain; 1 cell pairs, mean count 1'}
  RMDV_SIAV_gap: {sign: positive, init: 1.0, doc: 'RMDV -> SIAV electrical gain; 2 cell pairs, mean count 1'}
  DVA_SIAV_gap: {sign: positive, init: 1.0, doc: 'DVA -> SIAV electrical gain; 1 cell pairs, mean count 1'}
  SDQ_SIAV_gap: {sign: positive, init: 1.0, doc: 'SDQ -> SIAV electrical gain; 1 cell pairs, mean count 1'}
  RMD_SIAV_gap: {sign: positive, init: 1.0, doc: 'RMD -> SIAV electrical gain; 1 cell pairs, mean count 1'}
  ALN_SMDD_gap: {sign: positive, init: 1.0, doc: 'ALN -> SMDD electrical gain; 2 cell pairs, mean count 1.5'}
  RMDD_SAAD_gap: {sign: positive, init: 1.0, doc: 'RMDD -> SAAD electrical gain; 1 cell pairs, mean count 1'}
  ALM_RMDD_gap: {sign: positive, init: 1.0, doc: 'ALM -> RMDD electrical gain; 1 cell pairs, mean count 2'}
  ADE_RMDD_gap: {sign: positive, init: 1.0, doc: 'ADE -> RMDD electrical gain; 1 cell pairs, mean count 1'}
  RMH_SMDD_gap: {sign: positive, init: 1.0, doc: 'RMH -> SMDD electrical gain; 1 cell pairs, mean count 1'}
  RMH_SIBV_gap: {sign: positive, init: 1.0, doc: 'RMH -> SIBV electrical gain; 1 cell pairs, mean count 3'}
  SIAD_SMDD_gap: {sign: positive, init: 1.0, doc: 'SIAD -> SMDD electrical gain; 1 cell pairs, mean count 1'}
  SDQ_SIAD_gap: {sign: positive, init: 1.0, doc: 'SDQ -> SIAD electrical gain; 1 cell pairs, mean count 1'}
  FLP_SIAD_gap: {sign: positive, init: 1.0, doc: 'FLP -> SIAD electrical gain; 1 cell pairs, mean count 1'}
  DVA_SIAD_gap: {sign: positive, init: 1.0, doc: 'DVA -> SIAD electrical gain; 1 cell pairs, mean count 1'}
  ADE_ALN_gap: {sign: positive, init: 1.0, doc: 'ADE -> ALN electrical gain; 1 cell pairs, mean count 2'}
  ALN_PVR_gap: {sign: positive, init: 1.0, doc: 'ALN -> PVR electrical gain; 1 cell pairs, mean count 16'}
  ADE_AVK_gap: {sign: positive, init: 1.0, doc: 'ADE -> AVK electrical gain; 1 cell pairs, mean count 4'}
  ADE_PVM_gap: {sign: positive, init: 1.0, doc: 'ADE -> PVM electrical gain; 1 cell pairs, mean count 1'}
  ADE_FLP_gap: {sign: positive, init: 1.0, doc: 'ADE -> FLP electrical gain; 1 cell pairs, mean count 4'}
  DVA_SAAV_gap: {sign: positive, init: 1.0, doc: 'DVA -> SAAV electrical gain; 1 cell pairs, mean count 1'}
  SAAV_SMDD_gap: {sign: positive, init: 1.0, doc: 'SAAV -> SMDD electrical gain; 1 cell pairs, mean count 4'}
  SAAV_VB_gap: {sign: positive, init: 1.0, doc: 'SAAV -> VB electrical gain; 1 cell pairs, mean count 1'}
  RIS_SMDD_gap: {sign: positive, init: 1.0, doc: 'RIS -> SMDD electrical gain; 2 cell pairs, mean count 3.5'}
  SMDD_VD_gap: {sign: positive, init: 1.0, doc: 'SMDD -> VD electrical gain; 1 cell pairs, mean count 5'}
  PHB_PLN_gap: {sign: positive, init: 1.0, doc: 'PHB -> PLN electrical gain; 1 cell pairs, mean count 1'}
  PHA_PLN_gap: {sign: positive, init: 1.0, doc: 'PHA -> PLN electrical gain; 2 cell pairs, mean count 3.5'}
  PHC_PLN_gap: {sign: positive, init: 1.0, doc: 'PHC -> PLN electrical gain; 1 cell pairs, mean count 2'}
  SAAD_SDQ_gap: {sign: positive, init: 1.0, doc: 'SAAD -> SDQ electrical gain; 1 cell pairs, mean count 1'}
  RMDV_SAAD_gap: {sign: positive, init: 1.0, doc: 'RMDV -> SAAD electrical gain; 1 cell pairs, mean count 1'}
  SIAV_SIBD_gap: {sign: positive, init: 1.0, doc: 'SIAV -> SIBD electrical gain; 1 cell pairs, mean count 2'}
  PLN_VA_gap: {sign: positive, init: 1.0, doc: 'PLN -> VA electrical gain; 1 cell pairs, mean count 2'}
  PLM_PLN_gap: {sign: positive, init: 1.0, doc: 'PLM -> PLN electrical gain; 1 cell pairs, mean count 1'}
  OLQD_RMDV_gap: {sign: positive, init: 1.0, doc: 'OLQD -> RMDV electrical gain; 2 cell pairs, mean count 1'}
  RMDV_SIBV_gap: {sign: positive, init: 1.0, doc: 'RMDV -> SIBV electrical gain; 1 cell pairs, mean count 1'}
  FLP_SDQ_gap: {sign: positive, init: 1.0, doc: 'FLP -> SDQ electrical gain; 1 cell pairs, mean count 1'}
  DVA_SDQ_gap: {sign: positive, init: 1.0, doc: 'DVA -> SDQ electrical gain; 2 cell pairs, mean count 1'}
  SDQ_SDQ_gap: {sign: positive, init: 1.0, doc: 'SDQ -> SDQ electrical gain; 1 cell pairs, mean count 2'}
  FLP_FLP_gap: {sign: positive, init: 1.0, doc: 'FLP -> FLP electrical gain; 1 cell pairs, mean count 6'}
  DD_FLP_gap: {sign: positive, init: 1.0, doc: 'DD -> FLP electrical gain; 1 cell pairs, mean count 1'}
  DVA_PVR_gap: {sign: positive, init: 1.0, doc: 'DVA -> PVR electrical gain; 1 cell pairs, mean count 15'}
  DVA_PVP_gap: {sign: positive, init: 1.0, doc: 'DVA -> PVP electrical gain; 1 cell pairs, mean count 1'}
  DB_DVA_gap: {sign: positive, init: 1.0, doc: 'DB -> DVA electrical gain; 2 cell pairs, mean count 3'}
  AS_DVA_gap: {sign: positive, init: 1.0, doc: 'AS -> DVA electrical gain; 1 cell pairs, mean count 1'}
  AVK_DVA_gap: {sign: positive, init: 1.0, doc: 'AVK -> DVA electrical gain; 1 cell pairs, mean count 18'}
  DVA_PVM_gap: {sign: positive, init: 1.0, doc: 'DVA -> PVM electrical gain; 1 cell pairs, mean count 1'}
  DVA_PDE_gap: {sign: positive, init: 1.0, doc: 'DVA -> PDE electrical gain; 2 cell pairs, mean count 4.5'}
  DVA_PVT_gap: {sign: positive, init: 1.0, doc: 'DVA -> PVT electrical gain; 1 cell pairs, mean count 8'}
  DA_DVA_gap: {sign: positive, init: 1.0, doc: 'DA -> DVA electrical gain; 1 cell pairs, mean count 3'}
  DVA_DVC_gap: {sign: positive, init: 1.0, doc: 'DVA -> DVC electrical gain; 1 cell pairs, mean count 1'}
  DVA_VA_gap: {sign: positive, init: 1.0, doc: 'DVA -> VA electrical gain; 1 cell pairs, mean count 1'}
  DVA_PDA_gap: {sign: positive, init: 1.0, doc: 'DVA -> PDA electrical gain; 1 cell pairs, mean count 1'}
  RIS_RMEV_gap: {sign: positive, init: 1.0, doc: 'RIS -> RMEV electrical gain; 1 cell pairs, mean count 1'}
  PVC_PVR_gap: {sign: positive, init: 1.0, doc: 'PVC -> PVR electrical gain; 1 cell pairs, mean count 19'}
  LUA_PVR_gap: {sign: positive, init: 1.0, doc: 'LUA -> PVR electrical gain; 2 cell pairs, mean count 7.5'}
  DB_PVR_gap: {sign: positive, init: 1.0, doc: 'DB -> PVR electrical gain; 1 cell pairs, mean count 4'}
  BDU_PVR_gap: {sign: positive, init: 1.0, doc: 'BDU -> PVR electrical gain; 1 cell pairs, mean count 3'}
  AVM_PVR_gap: {sign: positive, init: 1.0, doc: 'AVM -> PVR electrical gain; 1 cell pairs, mean count 4'}
  PVN_PVR_gap: {sign: positive, init: 1.0, doc: 'PVN -> PVR electrical gain; 1 cell pairs, mean count 5'}
  PVM_PVR_gap: {sign: positive, init: 1.0, doc: 'PVM -> PVR electrical gain; 1 cell pairs, mean count 1'}
  PDE_PVR_gap: {sign: positive, init: 1.0, doc: 'PDE -> PVR electrical gain; 2 cell pairs, mean count 8.5'}
  PLM_PVR_gap: {sign: positive, init: 1.0, doc: 'PLM -> PVR electrical gain; 2 cell pairs, mean count 9'}
  PHA_PVR_gap: {sign: positive, init: 1.0, doc: 'PHA -> PVR electrical gain; 1 cell pairs, mean count 2'}
  DA_PVR_gap: {sign: positive, init: 1.0, doc: 'DA -> PVR electrical gain; 1 cell pairs, mean count 15'}
  PVR_PVW_gap: {sign: positive, init: 1.0, doc: 'PVR -> PVW electrical gain; 1 cell pairs, mean count 2'}
  PDB_PVR_gap: {sign: positive, init: 1.0, doc: 'PDB -> PVR electrical gain; 1 cell pairs, mean count 13'}
  PVR_VD_gap: {sign: positive, init: 1.0, doc: 'PVR -> VD electrical gain; 1 cell pairs, mean count 1'}
  AVG_PVP_gap: {sign: positive, init: 1.0, doc: 'AVG -> PVP electrical gain; 1 cell pairs, mean count 3'}
  AS_PVP_gap: {sign: positive, init: 1.0, doc: 'AS -> PVP electrical gain; 1 cell pairs, mean count 6'}
  PVP_VA_gap: {sign: positive, init: 1.0, doc: 'PVP -> VA electrical gain; 1 cell pairs, mean count 1'}
  PHB_PVP_gap: {sign: positive, init: 1.0, doc: 'PHB -> PVP electrical gain; 1 cell pairs, mean count 1'}
  PDB_PVP_gap: {sign: positive, init: 1.0, doc: 'PDB -> PVP electrical gain; 1 cell pairs, mean count 1'}
  PVC_PVD_gap: {sign: positive, init: 1.0, doc: 'PVC -> PVD electrical gain; 2 cell pairs, mean count 1.5'}
  PVC_SIBD_gap: {sign: positive, init: 1.0, doc: 'PVC -> SIBD electrical gain; 1 cell pairs, mean count 1'}
  PVC_PVT_gap: {sign: positive, init: 1.0, doc: 'PVC -> PVT electrical gain; 1 cell pairs, mean count 4'}
  PHC_PVC_gap: {sign: positive, init: 1.0, doc: 'PHC -> PVC electrical gain; 1 cell pairs, mean count 5'}
  PQR_PVN_gap: {sign: positive, init: 1.0, doc: 'PQR -> PVN electrical gain; 2 cell pairs, mean count 2.5'}
  PHB_PHB_gap: {sign: positive, init: 1.0, doc: 'PHB -> PHB electrical gain; 1 cell pairs, mean count 17'}
  LUA_PVN_gap: {sign: positive, init: 1.0, doc: 'LUA -> PVN electrical gain; 2 cell pairs, mean count 2.5'}
  LUA_PLM_gap: {sign: positive, init: 1.0, doc: 'LUA -> PLM electrical gain; 2 cell pairs, mean count 8.5'}
  LUA_PVT_gap: {sign: positive, init: 1.0, doc: 'LUA -> PVT electrical gain; 1 cell pairs, mean count 4'}
  LUA_PVW_gap: {sign: positive, init: 1.0, doc: 'LUA -> PVW electrical gain; 2 cell pairs, mean count 3'}
  BDU_PVN_gap: {sign: positive, init: 1.0, doc: 'BDU -> PVN electrical gain; 1 cell pairs, mean count 1'}
  PVN_PVN_gap: {sign: positive, init: 1.0, doc: 'PVN -> PVN electrical gain; 1 cell pairs, mean count 2'}
  PVN_PVT_gap: {sign: positive, init: 1.0, doc: 'PVN -> PVT electrical gain; 2 cell pairs, mean count 2.5'}
  AS_AVG_gap: {sign: positive, init: 1.0, doc: 'AS -> AVG electrical gain; 1 cell pairs, mean count 1'}
  AVG_PVD_gap: {sign: positive, init: 1.0, doc: 'AVG -> PVD electrical gain; 1 cell pairs, mean count 1'}
  AVG_PHA_gap: {sign: positive, init: 1.0, doc: 'AVG -> PHA electrical gain; 2 cell pairs, mean count 2.5'}
  AVG_PVT_gap: {sign: positive, init: 1.0, doc: 'AVG -> PVT electrical gain; 1 cell pairs, mean count 4'}
  AVG_PHC_gap: {sign: positive, init: 1.0, doc: 'AVG -> PHC electrical gain; 1 cell pairs, mean count 1'}
  AVG_DVC_gap: {sign: positive, init: 1.0, doc: 'AVG -> DVC electrical gain; 1 cell pairs, mean count 12'}
  AVG_DD_gap: {sign: positive, init: 1.0, doc: 'AVG -> DD electrical gain; 1 cell pairs, mean count 1'}
  AS_DA_gap: {sign: positive, init: 1.0, doc: 'AS -> DA electrical gain; 6 cell pairs, mean count 2.33'}
  DA_VA_gap: {sign: positive, init: 1.0, doc: 'DA -> VA electrical gain; 9 cell pairs, mean count 3'}
  DA_DA_gap: {sign: positive, init: 1.0, doc: 'DA -> DA electrical gain; 6 cell pairs, mean count 3.33'}
  DA_DD_gap: {sign: positive, init: 1.0, doc: 'DA -> DD electrical gain; 1 cell pairs, mean count 2'}
  DA_DVB_gap: {sign: positive, init: 1.0, doc: 'DA -> DVB electrical gain; 1 cell pairs, mean count 5'}
  DA_PDA_gap: {sign: positive, init: 1.0, doc: 'DA -> PDA electrical gain; 2 cell pairs, mean count 5'}
  AS_DB_gap: {sign: positive, init: 1.0, doc: 'AS -> DB electrical gain; 1 cell pairs, mean count 1'}
  DB_PDB_gap: {sign: positive, init: 1.0, doc: 'DB -> PDB electrical gain; 1 cell pairs, mean count 2'}
  DB_VA_gap: {sign: positive, init: 1.0, doc: 'DB -> VA electrical gain; 1 cell pairs, mean count 1'}
  DB_DB_gap: {sign: positive, init: 1.0, doc: 'DB -> DB electrical gain; 6 cell pairs, mean count 5.83'}
  AS_AVK_gap: {sign: positive, init: 1.0, doc: 'AS -> AVK electrical gain; 2 cell pairs, mean count 1'}
  AS_VB_gap: {sign: positive, init: 1.0, doc: 'AS -> VB electrical gain; 1 cell pairs, mean count 1'}
  AS_DVB_gap: {sign: positive, init: 1.0, doc: 'AS -> DVB electrical gain; 1 cell pairs, mean count 4'}
  AS_PDB_gap: {sign: positive, init: 1.0, doc: 'AS -> PDB electrical gain; 1 cell pairs, mean count 4'}
  CEPV_URAV_gap: {sign: positive, init: 1.0, doc: 'CEPV -> URAV electrical gain; 1 cell pairs, mean count 3'}
  RIF_VD_gap: {sign: positive, init: 1.0, doc: 'RIF -> VD electrical gain; 1 cell pairs, mean count 1'}
  RMD_SMDD_gap: {sign: positive, init: 1.0, doc: 'RMD -> SMDD electrical gain; 1 cell pairs, mean count 2'}
  SIBD_SMDD_gap: {sign: positive, init: 1.0, doc: 'SIBD -> SMDD electrical gain; 1 cell pairs, mean count 3'}
  DVC_PVN_gap: {sign: positive, init: 1.0, doc: 'DVC -> PVN electrical gain; 1 cell pairs, mean count 1'}
  PVN_PVW_gap: {sign: positive, init: 1.0, doc: 'PVN -> PVW electrical gain; 1 cell pairs, mean count 6'}
  PVN_VD_gap: {sign: positive, init: 1.0, doc: 'PVN -> VD electrical gain; 1 cell pairs, mean count 1'}
  AVK_PVM_gap: {sign: positive, init: 1.0, doc: 'AVK -> PVM electrical gain; 1 cell pairs, mean count 1'}
  AVK_PDE_gap: {sign: positive, init: 1.0, doc: 'AVK -> PDE electrical gain; 2 cell pairs, mean count 1'}
  AVK_VB_gap: {sign: positive, init: 1.0, doc: 'AVK -> VB electrical gain; 2 cell pairs, mean count 1'}
  AVK_AVL_gap: {sign: positive, init: 1.0, doc: 'AVK -> AVL electrical gain; 1 cell pairs, mean count 3'}
  AVK_PVT_gap: {sign: positive, init: 1.0, doc: 'AVK -> PVT electrical gain; 2 cell pairs, mean count 3'}
  AVK_AVK_gap: {sign: positive, init: 1.0, doc: 'AVK -> AVK electrical gain; 1 cell pairs, mean count 9'}
  DA_FLP_gap: {sign: positive, init: 1.0, doc: 'DA -> FLP electrical gain; 3 cell pairs, mean count 9'}
  DA_SABV_gap: {sign: positive, init: 1.0, doc: 'DA -> SABV electrical gain; 1 cell pairs, mean count 1'}
  SABD_VA_gap: {sign: positive, init: 1.0, doc: 'SABD -> VA electrical gain; 2 cell pairs, mean count 7'}
  VA_VA_gap: {sign: positive, init: 1.0, doc: 'VA -> VA electrical gain; 3 cell pairs, mean count 1'}
  VA_VD_gap: {sign: positive, init: 1.0, doc: 'VA -> VD electrical gain; 4 cell pairs, mean count 4'}
  VB_VB_gap: {sign: positive, init: 1.0, doc: 'VB -> VB electrical gain; 11 cell pairs, mean count 3.73'}
  DB_VB_gap: {sign: positive, init: 1.0, doc: 'DB -> VB electrical gain; 5 cell pairs, mean count 1.8'}
  VA_VB_gap: {sign: positive, init: 1.0, doc: 'VA -> VB electrical gain; 4 cell pairs, mean count 3.5'}
  PDE_PVM_gap: {sign: positive, init: 1.0, doc: 'PDE -> PVM electrical gain; 2 cell pairs, mean count 9.5'}
  DB_PVM_gap: {sign: positive, init: 1.0, doc: 'DB -> PVM electrical gain; 1 cell pairs, mean count 2'}
  PVM_VD_gap: {sign: positive, init: 1.0, doc: 'PVM -> VD electrical gain; 1 cell pairs, mean count 1'}
  PDE_PDE_gap: {sign: positive, init: 1.0, doc: 'PDE -> PDE electrical gain; 1 cell pairs, mean count 25'}
  PDE_PLM_gap: {sign: positive, init: 1.0, doc: 'PDE -> PLM electrical gain; 4 cell pairs, mean count 2.75'}
  PDE_VD_gap: {sign: positive, init: 1.0, doc: 'PDE -> VD electrical gain; 2 cell pairs, mean count 3.5'}
  PDE_VB_gap: {sign: positive, init: 1.0, doc: 'PDE -> VB electrical gain; 3 cell pairs, mean count 4'}
  PDE_PVD_gap: {sign: positive, init: 1.0, doc: 'PDE -> PVD electrical gain; 1 cell pairs, mean count 1'}
  AS_FLP_gap: {sign: positive, init: 1.0, doc: 'AS -> FLP electrical gain; 1 cell pairs, mean count 1'}
  ADE_RME_gap: {sign: positive, init: 1.0, doc: 'ADE -> RME electrical gain; 1 cell pairs, mean count 1'}
  ADE_SIBD_gap: {sign: positive, init: 1.0, doc: 'ADE -> SIBD electrical gain; 1 cell pairs, mean count 1'}
  DD_VD_gap: {sign: positive, init: 1.0, doc: 'DD -> VD electrical gain; 18 cell pairs, mean count 2.39'}
  DD_VC_gap: {sign: positive, init: 1.0, doc: 'DD -> VC electrical gain; 3 cell pairs, mean count 1.67'}
  DD_DD_gap: {sign: positive, init: 1.0, doc: 'DD -> DD electrical gain; 5 cell pairs, mean count 3.4'}
  DD_SABV_gap: {sign: positive, init: 1.0, doc: 'DD -> SABV electrical gain; 1 cell pairs, mean count 1'}
  SABD_VB_gap: {sign: positive, init: 1.0, doc: 'SABD -> VB electrical gain; 1 cell pairs, mean count 3'}
  AVF_VB_gap: {sign: positive, init: 1.0, doc: 'AVF -> VB electrical gain; 1 cell pairs, mean count 1'}
  AVK_RIM_gap: {sign: positive, init: 1.0, doc: 'AVK -> RIM electrical gain; 1 cell pairs, mean count 1'}
  DB_DD_gap: {sign: positive, init: 1.0, doc: 'DB -> DD electrical gain; 2 cell pairs, mean count 1'}
  PHC_VA_gap: {sign: positive, init: 1.0, doc: 'PHC -> VA electrical gain; 1 cell pairs, mean count 1'}
  DD_VA_gap: {sign: positive, init: 1.0, doc: 'DD -> VA electrical gain; 1 cell pairs, mean count 7'}
  AS_VA_gap: {sign: positive, init: 1.0, doc: 'AS -> VA electrical gain; 5 cell pairs, mean count 4'}
  DA_VB_gap: {sign: positive, init: 1.0, doc: 'DA -> VB electrical gain; 1 cell pairs, mean count 1'}
  VB_VD_gap: {sign: positive, init: 1.0, doc: 'VB -> VD electrical gain; 3 cell pairs, mean count 1'}
  PVD_PVD_gap: {sign: positive, init: 1.0, doc: 'PVD -> PVD electrical gain; 1 cell pairs, mean count 3'}
  CAN_PVD_gap: {sign: positive, init: 1.0, doc: 'CAN -> PVD electrical gain; 2 cell pairs, mean count 100'}
  DA_PVD_gap: {sign: positive, init: 1.0, doc: 'DA -> PVD electrical gain; 2 cell pairs, mean count 1'}
  PVD_VA_gap: {sign: positive, init: 1.0, doc: 'PVD -> VA electrical gain; 1 cell pairs, mean count 1'}
  DB_PVD_gap: {sign: positive, init: 1.0, doc: 'DB -> PVD electrical gain; 1 cell pairs, mean count 1'}
  DVC_PVD_gap: {sign: positive, init: 1.0, doc: 'DVC -> PVD electrical gain; 1 cell pairs, mean count 1'}
  PVD_VD_gap: {sign: positive, init: 1.0, doc: 'PVD -> VD electrical gain; 1 cell pairs, mean count 1'}
  AS_PVD_gap: {sign: positive, init: 1.0, doc: 'AS -> PVD electrical gain; 1 cell pairs, mean count 1'}
  VD_VD_gap: {sign: positive, init: 1.0, doc: 'VD -> VD electrical gain; 12 cell pairs, mean count 6.58'}
  IL1_URB_gap: {sign: positive, init: 1.0, doc: 'IL1 -> URB electrical gain; 1 cell pairs, mean count 2'}
  IL1_RME_gap: {sign: positive, init: 1.0, doc: 'IL1 -> RME electrical gain; 1 cell pairs, mean count 1'}
  IL1_IL1V_gap: {sign: positive, init: 1.0, doc: 'IL1 -> IL1V electrical gain; 2 cell pairs, mean count 8'}
  AVL_PVT_gap: {sign: positive, init: 1.0, doc: 'AVL -> PVT electrical gain; 1 cell pairs, mean count 6'}
  AVL_DA_gap: {sign: positive, init: 1.0, doc: 'AVL -> DA electrical gain; 1 cell pairs, mean count 4'}
  AVL_DVC_gap: {sign: positive, init: 1.0, doc: 'AVL -> DVC electrical gain; 1 cell pairs, mean count 22'}
  AVL_DD_gap: {sign: positive, init: 1.0, doc: 'AVL -> DD electrical gain; 1 cell pairs, mean count 28'}
  AVL_DVB_gap: {sign: positive, init: 1.0, doc: 'AVL -> DVB electrical gain; 1 cell pairs, mean count 14'}
  AVL_VD_gap: {sign: positive, init: 1.0, doc: 'AVL -> VD electrical gain; 3 cell pairs, mean count 2.67'}
  AVL_PVW_gap: {sign: positive, init: 1.0, doc: 'AVL -> PVW electrical gain; 1 cell pairs, mean count 3'}
  AVL_PDA_gap: {sign: positive, init: 1.0, doc: 'AVL -> PDA electrical gain; 1 cell pairs, mean count 3'}
  RMD_RME_gap: {sign: positive, init: 1.0, doc: 'RMD -> RME electrical gain; 1 cell pairs, mean count 1'}
  RME_RMEV_gap: {sign: positive, init: 1.0, doc: 'RME -> RMEV electrical gain; 2 cell pairs, mean count 2.5'}
  PHA_PHA_gap: {sign: positive, init: 1.0, doc: 'PHA -> PHA electrical gain; 1 cell pairs, mean count 7'}
  PHA_PHC_gap: {sign: positive, init: 1.0, doc: 'PHA -> PHC electrical gain; 2 cell pairs, mean count 1'}
  PDA_PHA_gap: {sign: positive, init: 1.0, doc: 'PDA -> PHA electrical gain; 1 cell pairs, mean count 1'}
  PHB_PVT_gap: {sign: positive, init: 1.0, doc: 'PHB -> PVT electrical gain; 1 cell pairs, mean count 1'}
  PHB_PHC_gap: {sign: positive, init: 1.0, doc: 'PHB -> PHC electrical gain; 1 cell pairs, mean count 1'}
  PVT_RMEV_gap: {sign: positive, init: 1.0, doc: 'PVT -> RMEV electrical gain; 1 cell pairs, mean count 1'}
  PVT_URAV_gap: {sign: positive, init: 1.0, doc: 'PVT -> URAV electrical gain; 1 cell pairs, mean count 1'}
  DVC_PVT_gap: {sign: positive, init: 1.0, doc: 'DVC -> PVT electrical gain; 1 cell pairs, mean count 11'}
  DD_PVT_gap: {sign: positive, init: 1.0, doc: 'DD -> PVT electrical gain; 1 cell pairs, mean count 3'}
  PVT_VC_gap: {sign: positive, init: 1.0, doc: 'PVT -> VC electrical gain; 4 cell pairs, mean count 1.5'}
  DVB_PVT_gap: {sign: positive, init: 1.0, doc: 'DVB -> PVT electrical gain; 1 cell pairs, mean count 3'}
  PVT_VD_gap: {sign: positive, init: 1.0, doc: 'PVT -> VD electrical gain; 3 cell pairs, mean count 8'}
  PVT_PVW_gap: {sign: positive, init: 1.0, doc: 'PVT -> PVW electrical gain; 1 cell pairs, mean count 2'}
  PHC_PHC_gap: {sign: positive, init: 1.0, doc: 'PHC -> PHC electrical gain; 1 cell pairs, mean count 2'}
  DA_PHC_gap: {sign: positive, init: 1.0, doc: 'DA -> PHC electrical gain; 1 cell pairs, mean count 7'}
  DA_VD_gap: {sign: positive, init: 1.0, doc: 'DA -> VD electrical gain; 1 cell pairs, mean count 2'}
  IL2D_URAD_gap: {sign: positive, init: 1.0, doc: 'IL2D -> URAD electrical gain; 2 cell pairs, mean count 1'}
  RMED_RMEV_gap: {sign: positive, init: 1.0, doc: 'RMED -> RMEV electrical gain; 1 cell pairs, mean count 6'}
  IL2D_RMED_gap: {sign: positive, init: 1.0, doc: 'IL2D -> RMED electrical gain; 1 cell pairs, mean count 1'}
  IL1V_RMED_gap: {sign: positive, init: 1.0, doc: 'IL1V -> RMED electrical gain; 1 cell pairs, mean count 3'}
  IL1D_RMDV_gap: {sign: positive, init: 1.0, doc: 'IL1D -> RMDV electrical gain; 1 cell pairs, mean count 1'}
  URAD_URYD_gap: {sign: positive, init: 1.0, doc: 'URAD -> URYD electrical gain; 1 cell pairs, mean count 1'}
  IL2V_URAV_gap: {sign: positive, init: 1.0, doc: 'IL2V -> URAV electrical gain; 1 cell pairs, mean count 3'}
  IL1V_IL1V_gap: {sign: positive, init: 1.0, doc: 'IL1V -> IL1V electrical gain; 1 cell pairs, mean count 11'}
  DD_DVC_gap: {sign: positive, init: 1.0, doc: 'DD -> DVC electrical gain; 1 cell pairs, mean count 1'}
  DVC_VD_gap: {sign: positive, init: 1.0, doc: 'DVC -> VD electrical gain; 3 cell pairs, mean count 1.33'}
  DVB_DVC_gap: {sign: positive, init: 1.0, doc: 'DVB -> DVC electrical gain; 1 cell pairs, mean count 15'}
  DVC_VC_gap: {sign: positive, init: 1.0, doc: 'DVC -> VC electrical gain; 2 cell pairs, mean count 1'}
  IL1V_IL2V_gap: {sign: positive, init: 1.0, doc: 'IL1V -> IL2V electrical gain; 1 cell pairs, mean count 1'}
  DD_DVB_gap: {sign: positive, init: 1.0, doc: 'DD -> DVB electrical gain; 1 cell pairs, mean count 3'}
  DD_PDB_gap: {sign: positive, init: 1.0, doc: 'DD -> PDB electrical gain; 1 cell pairs, mean count 2'}
  DD_PDA_gap: {sign: positive, init: 1.0, doc: 'DD -> PDA electrical gain; 1 cell pairs, mean count 1'}
  VC_VD_gap: {sign: positive, init: 1.0, doc: 'VC -> VD electrical gain; 2 cell pairs, mean count 1'}
  VC_VC_gap: {sign: positive, init: 1.0, doc: 'VC -> VC electrical gain; 6 cell pairs, mean count 5.67'}
  DVB_VD_gap: {sign: positive, init: 1.0, doc: 'DVB -> VD electrical gain; 1 cell pairs, mean count 5'}
  PVW_PVW_gap: {sign: positive, init: 1.0, doc: 'PVW -> PVW electrical gain; 1 cell pairs, mean count 2'}
  PVW_VD_gap: {sign: positive, init: 1.0, doc: 'PVW -> VD electrical gain; 2 cell pairs, mean count 1.5'}
  PDB_VD_gap: {sign: positive, init: 1.0, doc: 'PDB -> VD electrical gain; 1 cell pairs, mean count 4'}
  PDA_PDB_gap: {sign: positive, init: 1.0, doc: 'PDA -> PDB electrical gain; 1 cell pairs, mean count 5'}
  DA_DB_gap: {sign: positive, init: 1.0, doc: 'DA -> DB electrical gain; 1 cell pairs, mean count 1'}
  prop_DB: {sign: excitatory, init: 1.0, doc: the previous joint's dorsal stretch onto DB}
  osc_DB: {sign: excitatory, init: 1.0, doc: the head oscillator onto DB}
  prop_VB: {sign: excitatory, init: 1.0, doc: the previous joint's ventral stretch onto VB}
  osc_VB: {sign: excitatory, init: 1.0, doc: the head oscillator onto VB}
synapses:
- from: I1
  to: I2
  map:
    contacts:
    - [I1L, I2L, 10]
    - [I1R, I2R, 6]
    normalize: true
  group: I1_I2
  scale: 0.01762
- from: I1
  to: I3
  map:
    contacts:
    - [I1L, I3, 3]
    - [I1R, I3, 1]
    normalize: true
  group: I1_I3
  scale: 0.01762
- from: I1
  to: I5
  map:
    contacts:
    - [I1L, I5, 2]
    - [I1R, I5, 2]
    normalize: true
  group: I1_I5
  scale: 0.01762
- from: I1
  to: I6
  map:
    contacts:
    - [I1L, I6, 1]
    normalize: true
  group: I1_I6
  scale: 0.01762
- from: I1
  to: M2
  map:
    contacts:
    - [I1L, M2L, 3]
    - [I1R, M2L, 1]
    - [I1R, M2R, 3]
    normalize: true
  group: I1_M2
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
  group: I1_M3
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
  group: I1_MC
  scale: 0.01762
- from: I1
  to: MI
  map:
    contacts:
    - [I1L, MI, 2]
    - [I1R, MI, 1]
    normalize: true
  group: I1_MI
  scale: 0.01762
- from: I1
  to: NSM
  map:
    contacts:
    - [I1L, NSML, 3]
    - [I1R, NSML, 1]
    - [I1R, NSMR, 2]
    normalize: true
  group: I1_NSM
  scale: 0.01762
- from: I2
  to: I1
  map:
    contacts:
    - [I2L, I1L, 2]
    - [I2R, I1R, 1]
    normalize: true
  group: I2_I1
  scale: 0.01762
- from: I2
  to: I5
  map:
    contacts:
    - [I2L, I5, 2]
    - [I2R, I5, 2]
    normalize: true
  group: I2_I5
  scale: 0.01762
- from: I2
  to: I6
  map:
    contacts:
    - [I2L, I6, 2]
    - [I2R, I6, 3]
    normalize: true
  group: I2_I6
  scale: 0.01762
- from: I2
  to: M3
  map:
    contacts:
    - [I2L, M3R, 3]
    - [I2R, M3R, 2]
    normalize: true
  group: I2_M3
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
  group: I2_NSM
  scale: 0.01762
- from: I2
  to: I2
  map:
    contacts:
    - [I2L, I2R, 3]
    - [I2R, I2L, 3]
    normalize: true
  group: I2_I2
  scale: 0.01762
- from: I2
  to: M1
  map:
    contacts:
    - [I2L, M1, 1]
    - [I2R, M1, 3]
    normalize: true
  group: I2_M1
  scale: 0.01762
- from: I2
  to: I4
  map:
    contacts:
    - [I2L, I4, 13]
    - [I2R, I4, 20]
    normalize: true
  group: I2_I4
  scale: 0.01762
- from: I2
  to: M4
  map:
    contacts:
    - [I2L, M4, 4]
    - [I2R, M4, 3]
    normalize: true
  group: I2_M4
  scale: 0.01762
- from: I3
  to: I1
  map:
    contacts:
    - [I3, I1L, 1]
    - [I3, I1R, 1]
    normalize: true
  group: I3_I1
  scale: 0.01762
- from: I3
  to: I5
  map:
    contacts:
    - [I3, I5, 2]
    normalize: true
  group: I3_I5
  scale: 0.01762
- from: I3
  to: I6
  map:
    contacts:
    - [I3, I6, 1]
    normalize: true
  group: I3_I6
  scale: 0.01762
- from: I3
  to: M2
  map:
    contacts:
    - [I3, M2L, 2]
    normalize: true
  group: I3_M2
  scale: 0.01762
- from: I3
  to: M3
  map:
    contacts:
    - [I3, M3L, 2]
    - [I3, M3R, 2]
    normalize: true
  group: I3_M3
  scale: 0.01762
- from: I3
  to: MC
  map:
    contacts:
    - [I3, MCL, 1]
    - [I3, MCR, 2]
    normalize: true
  group: I3_MC
  scale: 0.01762
- from: I3
  to: MI
  map:
    contacts:
    - [I3, MI, 1]
    normalize: true
  group: I3_MI
  scale: 0.01762
- from: I3
  to: M1
  map:
    contacts:
    - [I3, M1, 2]
    normalize: true
  group: I3_M1
  scale: 0.01762
- from: I3
  to: NSM
  map:
    contacts:
    - [I3, NSMR, 2]
    normalize: true
  group: I3_NSM
  scale: 0.01762
- from: I3
  to: M4
  map:
    contacts:
    - [I3, M4, 2]
    normalize: true
  group: I3_M4
  scale: 0.01762
- from: I5
  to: I1
  map:
    contacts:
    - [I5, I1L, 2]
    normalize: true
  group: I5_I1
  scale: 0.01762
- from: I5
  to: I2
  map:
    contacts:
    - [I5, I2L, 3]
    - [I5, I2R, 1]
    normalize: true
  group: I5_I2
  scale: 0.01762
- from: I5
  to: I3
  map:
    contacts:
    - [I5, I3, 1]
    normalize: true
  group: I5_I3
  scale: 0.01762
- from: I5
  to: M2
  map:
    contacts:
    - [I5, M2L, 4]
    normalize: true
  group: I5_M2
  scale: 0.01762
- from: I5
  to: M3
  map:
    contacts:
    - [I5, M3L, 4]
    - [I5, M3R, 2]
    normalize: true
  group: I5_M3
  scale: 0.01762
- from: I5
  to: MI
  map:
    contacts:
    - [I5, MI, 4]
    normalize: true
  group: I5_MI
  scale: 0.01762
- from: I5
  to: NSM
  map:
    contacts:
    - [I5, NSML, 1]
    - [I5, NSMR, 5]
    normalize: true
  group: I5_NSM
  scale: 0.01762
- from: I5
  to: M1
  map:
    contacts:
    - [I5, M1, 3]
    normalize: true
  group: I5_M1
  scale: 0.01762
- from: I5
  to: I4
  map:
    contacts:
    - [I5, I4, 7]
    normalize: true
  group: I5_I4
  scale: 0.01762
- from: I5
  to: M4
  map:
    contacts:
    - [I5, M4, 19]
    normalize: true
  group: I5_M4
  scale: 0.01762
- from: I5
  to: M5
  map:
    contacts:
    - [I5, M5, 2]
    normalize: true
  group: I5_M5
  scale: 0.01762
- from: I6
  to: I2
  map:
    contacts:
    - [I6, I2L, 1]
    - [I6, I2R, 4]
    normalize: true
  group: I6_I2
  scale: 0.01762
- from: I6
  to: I3
  map:
    contacts:
    - [I6, I3, 12]
    normalize: true
  group: I6_I3
  scale: 0.01762
- from: I6
  to: M3
  map:
    contacts:
    - [I6, M3L, 10]
    normalize: true
  group: I6_M3
  scale: 0.01762
- from: I6
  to: NSM
  map:
    contacts:
    - [I6, NSML, 24]
    - [I6, NSMR, 23]
    normalize: true
  group: I6_NSM
  scale: 0.01762
- from: I6
  to: I1
  map:
    contacts:
    - [I6, I1R, 1]
    normalize: true
  group: I6_I1
  scale: 0.01762
- from: I6
  to: M4
  map:
    contacts:
    - [I6, M4, 15]
    normalize: true
  group: I6_M4
  scale: 0.01762
- from: M2
  to: I3
  map:
    contacts:
    - [M2L, I3, 2]
    normalize: true
  group: M2_I3
  scale: 0.01762
- from: M2
  to: I5
  map:
    contacts:
    - [M2L, I5, 2]
    - [M2R, I5, 3]
    normalize: true
  group: M2_I5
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
  group: M2_M3
  scale: 0.01762
- from: M2
  to: I4
  map:
    contacts:
    - [M2L, I4, 8]
    - [M2R, I4, 1]
    normalize: true
  group: M2_I4
  scale: 0.01762
- from: M3
  to: NSM
  map:
    contacts:
    - [M3L, NSML, 1]
    normalize: true
  group: M3_NSM
  scale: 0.01762
- from: M3
  to: M4
  map:
    contacts:
    - [M3R, M4, 2]
    normalize: true
  group: M3_M4
  scale: 0.01762
- from: MI
  to: I1
  map:
    contacts:
    - [MI, I1L, 1]
    normalize: true
  group: MI_I1
  scale: 0.01762
- from: MI
  to: I3
  map:
    contacts:
    - [MI, I3, 2]
    normalize: true
  group: MI_I3
  scale: 0.01762
- from: MI
  to: M2
  map:
    contacts:
    - [MI, M2L, 3]
    - [MI, M2R, 2]
    normalize: true
  group: MI_M2
  scale: 0.01762
- from: MI
  to: M3
  map:
    contacts:
    - [MI, M3L, 2]
    - [MI, M3R, 2]
    normalize: true
  group: MI_M3
  scale: 0.01762
- from: MI
  to: MC
  map:
    contacts:
    - [MI, MCL, 3]
    normalize: true
  group: MI_MC
  scale: 0.01762
- from: MI
  to: NSM
  map:
    contacts:
    - [MI, NSML, 1]
    - [MI, NSMR, 2]
    normalize: true
  group: MI_NSM
  scale: 0.01762
- from: MI
  to: M1
  map:
    contacts:
    - [MI, M1, 7]
    normalize: true
  group: MI_M1
  scale: 0.01762
- from: MI
  to: I4
  map:
    contacts:
    - [MI, I4, 1]
    normalize: true
  group: MI_I4
  scale: 0.01762
- from: NSM
  to: I6
  map:
    contacts:
    - [NSML, I6, 1]
    - [NSMR, I6, 4]
    normalize: true
  group: NSM_I6
  scale: 0.01762
- from: NSM
  to: M3
  map:
    contacts:
    - [NSML, M3L, 21]
    - [NSML, M3R, 1]
    - [NSMR, M3R, 24]
    normalize: true
  group: NSM_M3
  scale: 0.01762
- from: NSM
  to: NSM
  map:
    contacts:
    - [NSML, NSMR, 7]
    normalize: true
  group: NSM_NSM
  scale: 0.01762
- from: NSM
  to: I4
  map:
    contacts:
    - [NSML, I4, 1]
    - [NSMR, I4, 3]
    normalize: true
  group: NSM_I4
  scale: 0.01762
- from: NSM
  to: M4
  map:
    contacts:
    - [NSML, M4, 13]
    normalize: true
  group: NSM_M4
  scale: 0.01762
- from: I1
  to: M1
  map:
    contacts:
    - [I1R, M1, 1]
    normalize: true
  group: I1_M1
  scale: 0.01762
- from: I2
  to: MC
  map:
    contacts:
    - [I2R, MCL, 1]
    normalize: true
  group: I2_MC
  scale: 0.01762
- from: I2
  to: M2
  map:
    contacts:
    - [I2R, M2R, 2]
    normalize: true
  group: I2_M2
  scale: 0.01762
- from: M1
  to: I2
  map:
    contacts:
    - [M1, I2L, 3]
    - [M1, I2R, 2]
    normalize: true
  group: M1_I2
  scale: 0.01762
- from: M1
  to: I3
  map:
    contacts:
    - [M1, I3, 8]
    normalize: true
  group: M1_I3
  scale: 0.01762
- from: M1
  to: I5
  map:
    contacts:
    - [M1, I5, 2]
    normalize: true
  group: M1_I5
  scale: 0.01762
- from: M1
  to: MI
  map:
    contacts:
    - [M1, MI, 6]
    normalize: true
  group: M1_MI
  scale: 0.01762
- from: M1
  to: NSM
  map:
    contacts:
    - [M1, NSML, 2]
    normalize: true
  group: M1_NSM
  scale: 0.01762
- from: M1
  to: I1
  map:
    contacts:
    - [M1, I1R, 1]
    normalize: true
  group: M1_I1
  scale: 0.01762
- from: M1
  to: I4
  map:
    contacts:
    - [M1, I4, 1]
    normalize: true
  group: M1_I4
  scale: 0.01762
- from: M1
  to: M4
  map:
    contacts:
    - [M1, M4, 1]
    normalize: true
  group: M1_M4
  scale: 0.01762
- from: M1
  to: M5
  map:
    contacts:
    - [M1, M5, 1]
    normalize: true
  group: M1_M5
  scale: 0.01762
- from: M1
  to: RIP
  map:
    contacts:
    - [M1, RIPL, 1]
    normalize: true
  group: M1_RIP
  scale: 0.01762
- from: M2
  to: NSM
  map:
    contacts:
    - [M2R, NSMR, 1]
    normalize: true
  group: M2_NSM
  scale: 0.01762
- from: NSM
  to: I2
  map:
    contacts:
    - [NSMR, I2L, 1]
    - [NSMR, I2R, 1]
    normalize: true
  group: NSM_I2
  scale: 0.01762
- from: I4
  to: I5
  map:
    contacts:
    - [I4, I5, 2]
    normalize: true
  group: I4_I5
  scale: 0.01762
- from: I4
  to: M2
  map:
    contacts:
    - [I4, M2L, 5]
    normalize: true
  group: I4_M2
  scale: 0.01762
- from: I4
  to: M3
  map:
    contacts:
    - [I4, M3L, 6]
    - [I4, M3R, 22]
    normalize: true
  group: I4_M3
  scale: 0.01762
- from: I4
  to: MI
  map:
    contacts:
    - [I4, MI, 1]
    normalize: true
  group: I4_MI
  scale: 0.01762
- from: I4
  to: NSM
  map:
    contacts:
    - [I4, NSML, 8]
    - [I4, NSMR, 15]
    normalize: true
  group: I4_NSM
  scale: 0.01762
- from: I4
  to: I2
  map:
    contacts:
    - [I4, I2R, 7]
    normalize: true
  group: I4_I2
  scale: 0.01762
- from: M4
  to: I5
  map:
    contacts:
    - [M4, I5, 1]
    normalize: true
  group: M4_I5
  scale: 0.01762
- from: M4
  to: M2
  map:
    contacts:
    - [M4, M2L, 1]
    normalize: true
  group: M4_M2
  scale: 0.01762
- from: M4
  to: M3
  map:
    contacts:
    - [M4, M3L, 1]
    normalize: true
  group: M4_M3
  scale: 0.01762
- from: M4
  to: MC
  map:
    contacts:
    - [M4, MCL, 1]
    normalize: true
  group: M4_MC
  scale: 0.01762
- from: M4
  to: I4
  map:
    contacts:
    - [M4, I4, 5]
    normalize: true
  group: M4_I4
  scale: 0.01762
- from: M4
  to: M4
  map:
    contacts:
    - [M4, M4, 15]
    normalize: true
  group: M4_M4
  scale: 0.01762
- from: M5
  to: I5
  map:
    contacts:
    - [M5, I5, 1]
    normalize: true
  group: M5_I5
  scale: 0.01762
- from: M5
  to: M1
  map:
    contacts:
    - [M5, M1, 1]
    normalize: true
  group: M5_M1
  scale: 0.01762
- from: RIP
  to: RIP
  map:
    contacts:
    - [RIPL, RIPL, 3]
    normalize: true
  group: RIP_RIP
  scale: 0.01762
- from: RIP
  to: ADF
  map:
    contacts:
    - [RIPL, ADFL, 3]
    - [RIPR, ADFR, 1]
    normalize: true
  group: RIP_ADF
  scale: 0.01762
- from: RIP
  to: BAG
  map:
    contacts:
    - [RIPL, BAGL, 7]
    - [RIPR, BAGR, 2]
    normalize: true
  group: RIP_BAG
  scale: 0.01762
- from: RIP
  to: RIH
  map:
    contacts:
    - [RIPL, RIH, 2]
    - [RIPR, RIH, 1]
    normalize: true
  group: RIP_RIH
  scale: 0.01762
- from: RIP
  to: OLQV
  map:
    contacts:
    - [RIPL, OLQVL, 1]
    - [RIPR, OLQVR, 2]
    normalize: true
  group: RIP_OLQV
  scale: 0.01762
- from: RIP
  to: OLL
  map:
    contacts:
    - [RIPL, OLLL, 4]
    normalize: true
  group: RIP_OLL
  scale: 0.01762
- from: RIP
  to: OLQD
  map:
    contacts:
    - [RIPL, OLQDR, 2]
    - [RIPR, OLQDR, 3]
    normalize: true
  group: RIP_OLQD
  scale: 0.01762
- from: ASI
  to: AWA
  map:
    contacts:
    - [ASIL, AWAR, 2]
    - [ASIR, AWAR, 1]
    normalize: true
  group: ASI_AWA
  scale: 0.01762
- from: ASI
  to: ASG
  map:
    contacts:
    - [ASIL, ASGL, 3]
    - [ASIR, ASGR, 3]
    normalize: true
  group: ASI_ASG
  scale: 0.01762
- from: ASI
  to: ASE
  map:
    contacts:
    - [ASIL, ASER, 8]
    - [ASIR, ASER, 2]
    - [ASIR, ASEL, 2]
    normalize: true
  group: ASI_ASE
  scale: 0.01762
- from: ASI
  to: ADF
  map:
    contacts:
    - [ASIL, ADFL, 1]
    normalize: true
  group: ASI_ADF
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
  group: ASI_AWC
  scale: 0.01762
- from: ASI
  to: ASK
  map:
    contacts:
    - [ASIL, ASKL, 3]
    normalize: true
  group: ASI_ASK
  scale: 0.01762
- from: ASI
  to: CEPV
  map:
    contacts:
    - [ASIL, CEPVR, 1]
    - [ASIR, CEPVR, 1]
    normalize: true
  group: ASI_CEPV
  scale: 0.01762
- from: ASI
  to: AIY
  map:
    contacts:
    - [ASIL, AIYL, 3]
    - [ASIL, AIYR, 2]
    normalize: true
  group: ASI_AIY
  scale: 0.01762
- from: ASI
  to: AIA
  map:
    contacts:
    - [ASIL, AIAL, 2]
    - [ASIR, AIAL, 1]
    - [ASIR, AIAR, 4]
    normalize: true
  group: ASI_AIA
  scale: 0.01762
- from: ASI
  to: AIZ
  map:
    contacts:
    - [ASIL, AIZL, 1]
    normalize: true
  group: ASI_AIZ
  scale: 0.01762
- from: ASI
  to: RIB
  map:
    contacts:
    - [ASIL, RIBL, 1]
    normalize: true
  group: ASI_RIB
  scale: 0.01762
- from: ASI
  to: AIB
  map:
    contacts:
    - [ASIL, AIBL, 3]
    - [ASIR, AIBR, 3]
    normalize: true
  group: ASI_AIB
  scale: 0.01762
- from: ASI
  to: SAAV
  map:
    contacts:
    - [ASIL, SAAVL, 2]
    normalize: true
  group: ASI_SAAV
  scale: 0.01762
- from: ASI
  to: RIA
  map:
    contacts:
    - [ASIL, RIAL, 3]
    normalize: true
  group: ASI_RIA
  scale: 0.01762
- from: ASI
  to: RMF
  map:
    contacts:
    - [ASIL, RMFL, 1]
    normalize: true
  group: ASI_RMF
  scale: 0.01762
- from: AWA
  to: ASI
  map:
    contacts:
    - [AWAR, ASIL, 2]
    normalize: true
  group: AWA_ASI
  scale: 0.01762
- from: AWA
  to: ASE
  map:
    contacts:
    - [AWAR, ASER, 5]
    - [AWAL, ASEL, 7]
    normalize: true
  group: AWA_ASE
  scale: 0.01762
- from: AWA
  to: AIY
  map:
    contacts:
    - [AWAR, AIYR, 8]
    - [AWAL, AIYL, 3]
    normalize: true
  group: AWA_AIY
  scale: 0.01762
- from: AWA
  to: ASG
  map:
    contacts:
    - [AWAR, ASGR, 1]
    - [AWAL, ASGL, 1]
    normalize: true
  group: AWA_ASG
  scale: 0.01762
- from: AWA
  to: AIA
  map:
    contacts:
    - [AWAR, AIAR, 3]
    normalize: true
  group: AWA_AIA
  scale: 0.01762
- from: AWA
  to: AWB
  map:
    contacts:
    - [AWAR, AWBR, 3]
    - [AWAL, AWBL, 9]
    normalize: true
  group: AWA_AWB
  scale: 0.01762
- from: AWA
  to: ADF
  map:
    contacts:
    - [AWAR, ADFR, 9]
    normalize: true
  group: AWA_ADF
  scale: 0.01762
- from: AWA
  to: AFD
  map:
    contacts:
    - [AWAR, AFDR, 23]
    - [AWAL, AFDL, 7]
    normalize: true
  group: AWA_AFD
  scale: 0.01762
- from: AWA
  to: RIR
  map:
    contacts:
    - [AWAR, RIR, 2]
    normalize: true
  group: AWA_RIR
  scale: 0.01762
- from: AWA
  to: AUA
  map:
    contacts:
    - [AWAR, AUAR, 1]
    normalize: true
  group: AWA_AUA
  scale: 0.01762
- from: AWA
  to: AIZ
  map:
    contacts:
    - [AWAR, AIZR, 25]
    - [AWAL, AIZL, 23]
    normalize: true
  group: AWA_AIZ
  scale: 0.01762
- from: AWA
  to: RIF
  map:
    contacts:
    - [AWAR, RIFR, 5]
    normalize: true
  group: AWA_RIF
  scale: 0.01762
- from: AWA
  to: RIG
  map:
    contacts:
    - [AWAR, RIGR, 6]
    normalize: true
  group: AWA_RIG
  scale: 0.01762
- from: ASG
  to: ASK
  map:
    contacts:
    - [ASGL, ASKL, 2]
    normalize: true
  group: ASG_ASK
  scale: 0.01762
- from: ASG
  to: AIA
  map:
    contacts:
    - [ASGL, AIAL, 46]
    - [ASGR, AIAR, 51]
    normalize: true
  group: ASG_AIA
  scale: 0.01762
- from: ASG
  to: AIB
  map:
    contacts:
    - [ASGL, AIBL, 17]
    - [ASGR, AIBR, 20]
    normalize: true
  group: ASG_AIB
  scale: 0.01762
- from: ASG
  to: AIN
  map:
    contacts:
    - [ASGL, AINR, 2]
    normalize: true
  group: ASG_AIN
  scale: 0.01762
- from: ASE
  to: AWA
  map:
    contacts:
    - [ASER, AWAR, 1]
    normalize: true
  group: ASE_AWA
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
  group: ASE_AWC
  scale: 0.01762
- from: ASE
  to: ASK
  map:
    contacts:
    - [ASER, ASKL, 1]
    normalize: true
  group: ASE_ASK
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
  group: ASE_AIY
  scale: 0.01762
- from: ASE
  to: AIA
  map:
    contacts:
    - [ASER, AIAL, 8]
    - [ASER, AIAR, 4]
    - [ASEL, AIAL, 6]
    normalize: true
  group: ASE_AIA
  scale: 0.01762
- from: ASE
  to: AIZ
  map:
    contacts:
    - [ASER, AIZL, 1]
    - [ASEL, AIZL, 1]
    normalize: true
  group: ASE_AIZ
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
  group: ASE_AIB
  scale: 0.01762
- from: ASE
  to: ASE
  map:
    contacts:
    - [ASER, ASEL, 3]
    - [ASEL, ASER, 2]
    normalize: true
  group: ASE_ASE
  scale: 0.01762
- from: ASE
  to: ASH
  map:
    contacts:
    - [ASER, ASHR, 2]
    normalize: true
  group: ASE_ASH
  scale: 0.01762
- from: ASE
  to: ADL
  map:
    contacts:
    - [ASER, ADLR, 1]
    - [ASER, ADLL, 4]
    normalize: true
  group: ASE_ADL
  scale: 0.01762
- from: ASE
  to: AFD
  map:
    contacts:
    - [ASER, AFDL, 2]
    - [ASER, AFDR, 3]
    - [ASEL, AFDR, 3]
    normalize: true
  group: ASE_AFD
  scale: 0.01762
- from: ADF
  to: AWC
  map:
    contacts:
    - [ADFL, AWCR, 2]
    - [ADFR, AWCR, 1]
    normalize: true
  group: ADF_AWC
  scale: 0.01762
- from: ADF
  to: AIA
  map:
    contacts:
    - [ADFL, AIAL, 2]
    normalize: true
  group: ADF_AIA
  scale: 0.01762
- from: ADF
  to: AIZ
  map:
    contacts:
    - [ADFL, AIZL, 39]
    - [ADFR, AIZR, 37]
    normalize: true
  group: ADF_AIZ
  scale: 0.01762
- from: ADF
  to: RIB
  map:
    contacts:
    - [ADFL, RIBL, 4]
    normalize: true
  group: ADF_RIB
  scale: 0.01762
- from: ADF
  to: AIB
  map:
    contacts:
    - [ADFL, AIBL, 2]
    - [ADFL, AIBR, 1]
    normalize: true
  group: ADF_AIB
  scale: 0.01762
- from: ADF
  to: RIA
  map:
    contacts:
    - [ADFL, RIAL, 46]
    - [ADFR, RIAR, 61]
    normalize: true
  group: ADF_RIA
  scale: 0.01762
- from: ADF
  to: AWB
  map:
    contacts:
    - [ADFL, AWBL, 2]
    - [ADFR, AWBR, 4]
    normalize: true
  group: ADF_AWB
  scale: 0.01762
- from: ADF
  to: AFD
  map:
    contacts:
    - [ADFL, AFDL, 1]
    - [ADFR, AFDR, 1]
    normalize: true
  group: ADF_AFD
  scale: 0.01762
- from: ADF
  to: ADA
  map:
    contacts:
    - [ADFL, ADAL, 2]
    - [ADFR, ADAR, 4]
    normalize: true
  group: ADF_ADA
  scale: 0.01762
- from: ADF
  to: RIR
  map:
    contacts:
    - [ADFL, RIR, 4]
    - [ADFR, RIR, 7]
    normalize: true
  group: ADF_RIR
  scale: 0.01762
- from: ADF
  to: RIG
  map:
    contacts:
    - [ADFL, RIGR, 1]
    - [ADFL, RIGL, 4]
    - [ADFR, RIGR, 24]
    normalize: true
  group: ADF_RIG
  scale: 0.01762
- from: ADF
  to: SMBD
  map:
    contacts:
    - [ADFL, SMBDL, 1]
    - [ADFR, SMBDR, 2]
    normalize: true
  group: ADF_SMBD
  scale: 0.01762
- from: ADF
  to: SMBV
  map:
    contacts:
    - [ADFL, SMBVL, 9]
    - [ADFR, SMBVR, 19]
    normalize: true
  group: ADF_SMBV
  scale: 0.01762
- from: ADF
  to: ADL
  map:
    contacts:
    - [ADFL, ADLL, 1]
    normalize: true
  group: ADF_ADL
  scale: 0.01762
- from: ADF
  to: URX
  map:
    contacts:
    - [ADFL, URXL, 1]
    - [ADFR, URXR, 10]
    normalize: true
  group: ADF_URX
  scale: 0.01762
- from: ADF
  to: AUA
  map:
    contacts:
    - [ADFL, AUAL, 12]
    - [ADFR, AUAR, 9]
    normalize: true
  group: ADF_AUA
  scale: 0.01762
- from: ADF
  to: RIV
  map:
    contacts:
    - [ADFL, RIVL, 1]
    normalize: true
  group: ADF_RIV
  scale: 0.01762
- from: ADF
  to: SMDV
  map:
    contacts:
    - [ADFL, SMDVL, 1]
    normalize: true
  group: ADF_SMDV
  scale: 0.01762
- from: AWC
  to: ASI
  map:
    contacts:
    - [AWCL, ASIL, 1]
    - [AWCR, ASIL, 2]
    - [AWCR, ASIR, 2]
    normalize: true
  group: AWC_ASI
  scale: 0.01762
- from: AWC
  to: ASE
  map:
    contacts:
    - [AWCL, ASER, 1]
    - [AWCR, ASER, 5]
    - [AWCR, ASEL, 8]
    normalize: true
  group: AWC_ASE
  scale: 0.01762
- from: AWC
  to: AWC
  map:
    contacts:
    - [AWCL, AWCR, 11]
    - [AWCR, AWCL, 17]
    normalize: true
  group: AWC_AWC
  scale: 0.01762
- from: AWC
  to: AIY
  map:
    contacts:
    - [AWCL, AIYL, 22]
    - [AWCR, AIYL, 12]
    - [AWCR, AIYR, 22]
    normalize: true
  group: AWC_AIY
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
  group: AWC_AIA
  scale: 0.01762
- from: AWC
  to: AIZ
  map:
    contacts:
    - [AWCL, AIZL, 1]
    normalize: true
  group: AWC_AIZ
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
  group: AWC_AIB
  scale: 0.01762
- from: AWC
  to: RIA
  map:
    contacts:
    - [AWCL, RIAL, 6]
    - [AWCR, RIAL, 3]
    normalize: true
  group: AWC_RIA
  scale: 0.01762
- from: AWC
  to: ASG
  map:
    contacts:
    - [AWCL, ASGR, 1]
    - [AWCR, ASGR, 3]
    normalize: true
  group: AWC_ASG
  scale: 0.01762
- from: AWC
  to: AFD
  map:
    contacts:
    - [AWCL, AFDL, 2]
    normalize: true
  group: AWC_AFD
  scale: 0.01762
- from: AWC
  to: SMDV
  map:
    contacts:
    - [AWCL, SMDVL, 1]
    normalize: true
  group: AWC_SMDV
  scale: 0.01762
- from: AWC
  to: AVA
  map:
    contacts:
    - [AWCL, AVAL, 1]
    normalize: true
  group: AWC_AVA
  scale: 0.01762
- from: AWC
  to: ASH
  map:
    contacts:
    - [AWCR, ASHR, 1]
    normalize: true
  group: AWC_ASH
  scale: 0.01762
- from: AWC
  to: ADF
  map:
    contacts:
    - [AWCR, ADFR, 1]
    normalize: true
  group: AWC_ADF
  scale: 0.01762
- from: AWC
  to: RIV
  map:
    contacts:
    - [AWCR, RIVL, 3]
    normalize: true
  group: AWC_RIV
  scale: 0.01762
- from: AWC
  to: IL2
  map:
    contacts:
    - [AWCR, IL2L, 2]
    normalize: true
  group: AWC_IL2
  scale: 0.01762
- from: ASK
  to: ASE
  map:
    contacts:
    - [ASKL, ASER, 4]
    - [ASKR, ASER, 1]
    normalize: true
  group: ASK_ASE
  scale: 0.01762
- from: ASK
  to: AIA
  map:
    contacts:
    - [ASKL, AIAL, 29]
    - [ASKR, AIAL, 1]
    - [ASKR, AIAR, 35]
    normalize: true
  group: ASK_AIA
  scale: 0.01762
- from: ASK
  to: AIB
  map:
    contacts:
    - [ASKL, AIBL, 9]
    - [ASKR, AIBR, 2]
    normalize: true
  group: ASK_AIB
  scale: 0.01762
- from: ASK
  to: ASJ
  map:
    contacts:
    - [ASKL, ASJL, 1]
    normalize: true
  group: ASK_ASJ
  scale: 0.01762
- from: ASK
  to: AIM
  map:
    contacts:
    - [ASKL, AIML, 5]
    - [ASKR, AIMR, 5]
    normalize: true
  group: ASK_AIM
  scale: 0.01762
- from: CEPV
  to: RIA
  map:
    contacts:
    - [CEPVR, RIAL, 1]
    - [CEPVR, RIAR, 1]
    - [CEPVL, RIAL, 1]
    normalize: true
  group: CEPV_RIA
  scale: 0.01762
- from: CEPV
  to: ASG
  map:
    contacts:
    - [CEPVR, ASGR, 2]
    normalize: true
  group: CEPV_ASG
  scale: 0.01762
- from: CEPV
  to: ADL
  map:
    contacts:
    - [CEPVR, ADLR, 3]
    normalize: true
  group: CEPV_ADL
  scale: 0.01762
- from: CEPV
  to: URYV
  map:
    contacts:
    - [CEPVR, URYVR, 2]
    - [CEPVL, URYVL, 5]
    normalize: true
  group: CEPV_URYV
  scale: 0.01762
- from: CEPV
  to: OLQV
  map:
    contacts:
    - [CEPVR, OLQVR, 11]
    - [CEPVL, OLQVL, 19]
    normalize: true
  group: CEPV_OLQV
  scale: 0.01762
- from: CEPV
  to: OLL
  map:
    contacts:
    - [CEPVR, OLLR, 14]
    - [CEPVL, OLLL, 4]
    normalize: true
  group: CEPV_OLL
  scale: 0.01762
- from: CEPV
  to: RIV
  map:
    contacts:
    - [CEPVR, RIVL, 2]
    normalize: true
  group: CEPV_RIV
  scale: 0.01762
- from: CEPV
  to: SMBV
  map:
    contacts:
    - [CEPVR, SMBVR, 2]
    - [CEPVL, SMBVL, 1]
    normalize: true
  group: CEPV_SMBV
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
  group: CEPV_RIC
  scale: 0.01762
- from: CEPV
  to: RIP
  map:
    contacts:
    - [CEPVR, RIPR, 3]
    - [CEPVL, RIPL, 4]
    normalize: true
  group: CEPV_RIP
  scale: 0.01762
- from: CEPV
  to: AVE
  map:
    contacts:
    - [CEPVR, AVEL, 13]
    - [CEPVL, AVER, 5]
    normalize: true
  group: CEPV_AVE
  scale: 0.01762
- from: CEPV
  to: URAV
  map:
    contacts:
    - [CEPVR, URAVR, 3]
    - [CEPVL, URAVL, 6]
    normalize: true
  group: CEPV_URAV
  scale: 0.01762
- from: CEPV
  to: CEPD
  map:
    contacts:
    - [CEPVR, CEPDR, 1]
    normalize: true
  group: CEPV_CEPD
  scale: 0.01762
- from: CEPV
  to: SIAV
  map:
    contacts:
    - [CEPVR, SIAVR, 7]
    - [CEPVL, SIAVL, 6]
    normalize: true
  group: CEPV_SIAV
  scale: 0.01762
- from: CEPV
  to: RMDD
  map:
    contacts:
    - [CEPVR, RMDDR, 4]
    - [CEPVL, RMDDL, 7]
    normalize: true
  group: CEPV_RMDD
  scale: 0.01762
- from: CEPV
  to: SMDD
  map:
    contacts:
    - [CEPVR, SMDDR, 2]
    normalize: true
  group: CEPV_SMDD
  scale: 0.01762
- from: CEPV
  to: RMH
  map:
    contacts:
    - [CEPVR, RMHR, 15]
    - [CEPVL, RMHL, 10]
    - [CEPVL, RMHR, 5]
    normalize: true
  group: CEPV_RMH
  scale: 0.01762
- from: CEPV
  to: IL2V
  map:
    contacts:
    - [CEPVR, IL2VR, 3]
    normalize: true
  group: CEPV_IL2V
  scale: 0.01762
- from: CEPV
  to: IL1V
  map:
    contacts:
    - [CEPVR, IL1VR, 8]
    - [CEPVL, IL1VL, 9]
    normalize: true
  group: CEPV_IL1V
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
  group: CEPV_MV
  scale: 0.5285
- from: AIY
  to: ASE
  map:
    contacts:
    - [AIYL, ASER, 1]
    - [AIYR, ASER, 4]
    - [AIYR, ASEL, 2]
    normalize: true
  group: AIY_ASE
  scale: 0.01762
- from: AIY
  to: AWC
  map:
    contacts:
    - [AIYL, AWCL, 5]
    - [AIYL, AWCR, 3]
    normalize: true
  group: AIY_AWC
  scale: 0.01762
- from: AIY
  to: AIZ
  map:
    contacts:
    - [AIYL, AIZL, 67]
    - [AIYR, AIZR, 70]
    normalize: true
  group: AIY_AIZ
  scale: 0.01762
- from: AIY
  to: RIB
  map:
    contacts:
    - [AIYL, RIBL, 42]
    - [AIYR, RIBR, 60]
    normalize: true
  group: AIY_RIB
  scale: 0.01762
- from: AIY
  to: AIB
  map:
    contacts:
    - [AIYL, AIBL, 3]
    normalize: true
  group: AIY_AIB
  scale: 0.01762
- from: AIY
  to: RIA
  map:
    contacts:
    - [AIYL, RIAL, 51]
    - [AIYR, RIAR, 50]
    normalize: true
  group: AIY_RIA
  scale: 0.01762
- from: AIY
  to: HSN
  map:
    contacts:
    - [AIYL, HSNR, 1]
    normalize: true
  group: AIY_HSN
  scale: 0.01762
- from: AIY
  to: AWA
  map:
    contacts:
    - [AIYL, AWAL, 14]
    - [AIYR, AWAR, 1]
    normalize: true
  group: AIY_AWA
  scale: 0.01762
- from: AIY
  to: AFD
  map:
    contacts:
    - [AIYL, AFDL, 2]
    - [AIYR, AFDR, 1]
    normalize: true
  group: AIY_AFD
  scale: 0.01762
- from: AIY
  to: RIR
  map:
    contacts:
    - [AIYL, RIR, 1]
    normalize: true
  group: AIY_RIR
  scale: 0.01762
- from: AIY
  to: RIH
  map:
    contacts:
    - [AIYL, RIH, 1]
    normalize: true
  group: AIY_RIH
  scale: 0.01762
- from: AIY
  to: AIY
  map:
    contacts:
    - [AIYR, AIYL, 7]
    normalize: true
  group: AIY_AIY
  scale: 0.01762
- from: AIY
  to: ASG
  map:
    contacts:
    - [AIYR, ASGR, 2]
    normalize: true
  group: AIY_ASG
  scale: 0.01762
- from: AIY
  to: AWB
  map:
    contacts:
    - [AIYR, AWBR, 1]
    normalize: true
  group: AIY_AWB
  scale: 0.01762
- from: AIY
  to: ADF
  map:
    contacts:
    - [AIYR, ADFR, 1]
    normalize: true
  group: AIY_ADF
  scale: 0.01762
- from: AIY
  to: BAG
  map:
    contacts:
    - [AIYR, BAGR, 1]
    normalize: true
  group: AIY_BAG
  scale: 0.01762
- from: AIY
  to: AIN
  map:
    contacts:
    - [AIYR, AINL, 1]
    normalize: true
  group: AIY_AIN
  scale: 0.01762
- from: AIY
  to: RIV
  map:
    contacts:
    - [AIYR, RIVR, 1]
    normalize: true
  group: AIY_RIV
  scale: 0.01762
- from: AIA
  to: ASG
  map:
    contacts:
    - [AIAL, ASGL, 1]
    - [AIAR, ASGR, 5]
    normalize: true
  group: AIA_ASG
  scale: 0.01762
- from: AIA
  to: ASE
  map:
    contacts:
    - [AIAL, ASER, 10]
    - [AIAL, ASEL, 5]
    - [AIAR, ASER, 5]
    normalize: true
  group: AIA_ASE
  scale: 0.01762
- from: AIA
  to: ADF
  map:
    contacts:
    - [AIAL, ADFL, 2]
    normalize: true
  group: AIA_ADF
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
  group: AIA_AWC
  scale: 0.01762
- from: AIA
  to: ASK
  map:
    contacts:
    - [AIAL, ASKL, 9]
    - [AIAR, ASKR, 1]
    normalize: true
  group: AIA_ASK
  scale: 0.01762
- from: AIA
  to: AIZ
  map:
    contacts:
    - [AIAL, AIZL, 4]
    - [AIAR, AIZR, 2]
    normalize: true
  group: AIA_AIZ
  scale: 0.01762
- from: AIA
  to: AIB
  map:
    contacts:
    - [AIAL, AIBL, 35]
    - [AIAR, AIBR, 33]
    normalize: true
  group: AIA_AIB
  scale: 0.01762
- from: AIA
  to: ASJ
  map:
    contacts:
    - [AIAL, ASJL, 4]
    normalize: true
  group: AIA_ASJ
  scale: 0.01762
- from: AIA
  to: PVQ
  map:
    contacts:
    - [AIAL, PVQL, 1]
    normalize: true
  group: AIA_PVQ
  scale: 0.01762
- from: AIA
  to: ASH
  map:
    contacts:
    - [AIAL, ASHL, 1]
    normalize: true
  group: AIA_ASH
  scale: 0.01762
- from: AIA
  to: ADA
  map:
    contacts:
    - [AIAL, ADAL, 1]
    - [AIAR, ADAR, 4]
    normalize: true
  group: AIA_ADA
  scale: 0.01762
- from: AIA
  to: RIR
  map:
    contacts:
    - [AIAL, RIR, 2]
    normalize: true
  group: AIA_RIR
  scale: 0.01762
- from: AIA
  to: ADL
  map:
    contacts:
    - [AIAL, ADLL, 1]
    - [AIAR, ADLR, 10]
    normalize: true
  group: AIA_ADL
  scale: 0.01762
- from: AIA
  to: AIM
  map:
    contacts:
    - [AIAL, AIML, 6]
    normalize: true
  group: AIA_AIM
  scale: 0.01762
- from: AIA
  to: RMG
  map:
    contacts:
    - [AIAL, RMGL, 2]
    normalize: true
  group: AIA_RMG
  scale: 0.01762
- from: AIA
  to: RIF
  map:
    contacts:
    - [AIAL, RIFL, 10]
    - [AIAR, RIFR, 10]
    normalize: true
  group: AIA_RIF
  scale: 0.01762
- from: AIZ
  to: ADF
  map:
    contacts:
    - [AIZL, ADFL, 1]
    - [AIZR, ADFR, 1]
    normalize: true
  group: AIZ_ADF
  scale: 0.01762
- from: AIZ
  to: AWC
  map:
    contacts:
    - [AIZL, AWCR, 2]
    - [AIZR, AWCR, 2]
    normalize: true
  group: AIZ_AWC
  scale: 0.01762
- from: AIZ
  to: AIA
  map:
    contacts:
    - [AIZL, AIAL, 12]
    - [AIZR, AIAR, 5]
    normalize: true
  group: AIZ_AIA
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
  group: AIZ_AIB
  scale: 0.01762
- from: AIZ
  to: RIA
  map:
    contacts:
    - [AIZL, RIAL, 29]
    - [AIZR, RIAR, 25]
    normalize: true
  group: AIZ_RIA
  scale: 0.01762
- from: AIZ
  to: ASE
  map:
    contacts:
    - [AIZL, ASEL, 4]
    - [AIZR, ASER, 2]
    normalize: true
  group: AIZ_ASE
  scale: 0.01762
- from: AIZ
  to: AFD
  map:
    contacts:
    - [AIZL, AFDL, 1]
    normalize: true
  group: AIZ_AFD
  scale: 0.01762
- from: AIZ
  to: RIG
  map:
    contacts:
    - [AIZL, RIGL, 4]
    normalize: true
  group: AIZ_RIG
  scale: 0.01762
- from: AIZ
  to: SMBD
  map:
    contacts:
    - [AIZL, SMBDL, 24]
    - [AIZR, SMBDR, 17]
    normalize: true
  group: AIZ_SMBD
  scale: 0.01762
- from: AIZ
  to: SMBV
  map:
    contacts:
    - [AIZL, SMBVL, 21]
    - [AIZR, SMBVR, 10]
    normalize: true
  group: AIZ_SMBV
  scale: 0.01762
- from: AIZ
  to: SMDV
  map:
    contacts:
    - [AIZL, SMDVL, 3]
    normalize: true
  group: AIZ_SMDV
  scale: 0.01762
- from: AIZ
  to: RIM
  map:
    contacts:
    - [AIZL, RIML, 35]
    - [AIZR, RIMR, 34]
    normalize: true
  group: AIZ_RIM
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
  group: AIZ_AVE
  scale: 0.01762
- from: AIZ
  to: RIC
  map:
    contacts:
    - [AIZL, RICR, 11]
    normalize: true
  group: AIZ_RIC
  scale: 0.01762
- from: AIZ
  to: DVA
  map:
    contacts:
    - [AIZL, DVA, 1]
    - [AIZR, DVA, 3]
    normalize: true
  group: AIZ_DVA
  scale: 0.01762
- from: AIZ
  to: URYD
  map:
    contacts:
    - [AIZL, URYDL, 3]
    normalize: true
  group: AIZ_URYD
  scale: 0.01762
- from: AIZ
  to: VB
  map:
    contacts:
    - [AIZL, VB2, 1]
    normalize: true
  group: AIZ_VB
  scale: 0.01762
- from: AIZ
  to: MV
  map:
    contacts:
    - [AIZL, MVL07, 1]
    normalize: true
  group: AIZ_MV
  scale: 0.5285
- from: AIZ
  to: AVK
  map:
    contacts:
    - [AIZL, AVKR, 4]
    normalize: true
  group: AIZ_AVK
  scale: 0.01762
- from: RIB
  to: RIA
  map:
    contacts:
    - [RIBL, RIAL, 6]
    - [RIBR, RIAR, 8]
    normalize: true
  group: RIB_RIA
  scale: 0.01762
- from: RIB
  to: AIB
  map:
    contacts:
    - [RIBL, AIBR, 8]
    - [RIBR, AIBL, 3]
    normalize: true
  group: RIB_AIB
  scale: 0.01762
- from: RIB
  to: RIG
  map:
    contacts:
    - [RIBL, RIGL, 1]
    - [RIBR, RIGR, 5]
    normalize: true
  group: RIB_RIG
  scale: 0.01762
- from: RIB
  to: AVB
  map:
    contacts:
    - [RIBL, AVBR, 1]
    - [RIBR, AVBL, 2]
    normalize: true
  group: RIB_AVB
  scale: 0.01762
- from: RIB
  to: AUA
  map:
    contacts:
    - [RIBL, AUAL, 9]
    - [RIBR, AUAR, 2]
    normalize: true
  group: RIB_AUA
  scale: 0.01762
- from: RIB
  to: AVA
  map:
    contacts:
    - [RIBL, AVAL, 5]
    - [RIBR, AVAR, 6]
    normalize: true
  group: RIB_AVA
  scale: 0.01762
- from: RIB
  to: AVD
  map:
    contacts:
    - [RIBL, AVDR, 4]
    normalize: true
  group: RIB_AVD
  scale: 0.01762
- from: RIB
  to: RIM
  map:
    contacts:
    - [RIBL, RIML, 1]
    normalize: true
  group: RIB_RIM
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
  group: RIB_AVE
  scale: 0.01762
- from: RIB
  to: BAG
  map:
    contacts:
    - [RIBL, BAGR, 3]
    - [RIBR, BAGL, 8]
    normalize: true
  group: RIB_BAG
  scale: 0.01762
- from: RIB
  to: RMD
  map:
    contacts:
    - [RIBL, RMDR, 1]
    normalize: true
  group: RIB_RMD
  scale: 0.01762
- from: RIB
  to: RIS
  map:
    contacts:
    - [RIBL, RIS, 5]
    - [RIBR, RIS, 1]
    normalize: true
  group: RIB_RIS
  scale: 0.01762
- from: RIB
  to: CEPV
  map:
    contacts:
    - [RIBL, CEPVL, 5]
    normalize: true
  group: RIB_CEPV
  scale: 0.01762
- from: RIB
  to: URYD
  map:
    contacts:
    - [RIBL, URYDL, 3]
    normalize: true
  group: RIB_URYD
  scale: 0.01762
- from: RIB
  to: SMDV
  map:
    contacts:
    - [RIBL, SMDVR, 6]
    - [RIBR, SMDVL, 2]
    - [RIBR, SMDVR, 2]
    normalize: true
  group: RIB_SMDV
  scale: 0.01762
- from: RIB
  to: DVC
  map:
    contacts:
    - [RIBL, DVC, 1]
    normalize: true
  group: RIB_DVC
  scale: 0.01762
- from: AIB
  to: AIB
  map:
    contacts:
    - [AIBL, AIBL, 2]
    normalize: true
  group: AIB_AIB
  scale: 0.01762
- from: AIB
  to: SAAV
  map:
    contacts:
    - [AIBL, SAAVL, 3]
    - [AIBL, SAAVR, 1]
    - [AIBR, SAAVR, 1]
    normalize: true
  group: AIB_SAAV
  scale: 0.01762
- from: AIB
  to: ASH
  map:
    contacts:
    - [AIBL, ASHR, 3]
    - [AIBL, ASHL, 1]
    normalize: true
  group: AIB_ASH
  scale: 0.01762
- from: AIB
  to: AIZ
  map:
    contacts:
    - [AIBL, AIZR, 7]
    normalize: true
  group: AIB_AIZ
  scale: 0.01762
- from: AIB
  to: RIG
  map:
    contacts:
    - [AIBL, RIGR, 5]
    - [AIBR, RIGL, 1]
    normalize: true
  group: AIB_RIG
  scale: 0.01762
- from: AIB
  to: AVB
  map:
    contacts:
    - [AIBL, AVBL, 21]
    - [AIBR, AVBR, 13]
    normalize: true
  group: AIB_AVB
  scale: 0.01762
- from: AIB
  to: AVA
  map:
    contacts:
    - [AIBL, AVAL, 5]
    - [AIBR, AVAR, 2]
    normalize: true
  group: AIB_AVA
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
  group: AIB_RIM
  scale: 0.01762
- from: AIB
  to: RIB
  map:
    contacts:
    - [AIBL, RIBR, 16]
    - [AIBR, RIBL, 11]
    normalize: true
  group: AIB_RIB
  scale: 0.01762
- from: AIB
  to: AVE
  map:
    contacts:
    - [AIBL, AVEL, 1]
    - [AIBR, AVEL, 4]
    normalize: true
  group: AIB_AVE
  scale: 0.01762
- from: AIB
  to: SIAV
  map:
    contacts:
    - [AIBL, SIAVR, 2]
    normalize: true
  group: AIB_SIAV
  scale: 0.01762
- from: AIB
  to: SIAD
  map:
    contacts:
    - [AIBL, SIADR, 2]
    - [AIBR, SIADL, 1]
    normalize: true
  group: AIB_SIAD
  scale: 0.01762
- from: AIB
  to: SMDD
  map:
    contacts:
    - [AIBL, SMDDR, 16]
    - [AIBR, SMDDL, 17]
    normalize: true
  group: AIB_SMDD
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
  group: AIB_SAAD
  scale: 0.01762
- from: AIB
  to: FLP
  map:
    contacts:
    - [AIBL, FLPL, 1]
    normalize: true
  group: AIB_FLP
  scale: 0.01762
- from: AIB
  to: RIF
  map:
    contacts:
    - [AIBL, RIFL, 1]
    normalize: true
  group: AIB_RIF
  scale: 0.01762
- from: AIB
  to: SMDV
  map:
    contacts:
    - [AIBL, SMDVR, 4]
    - [AIBR, SMDVL, 7]
    normalize: true
  group: AIB_SMDV
  scale: 0.01762
- from: AIB
  to: SIBV
  map:
    contacts:
    - [AIBL, SIBVR, 2]
    normalize: true
  group: AIB_SIBV
  scale: 0.01762
- from: AIB
  to: RMF
  map:
    contacts:
    - [AIBL, RMFR, 6]
    - [AIBR, RMFL, 1]
    normalize: true
  group: AIB_RMF
  scale: 0.01762
- from: SAAV
  to: AIB
  map:
    contacts:
    - [SAAVL, AIBL, 1]
    - [SAAVR, AIBR, 1]
    normalize: true
  group: SAAV_AIB
  scale: 0.01762
- from: SAAV
  to: OLL
  map:
    contacts:
    - [SAAVL, OLLR, 1]
    normalize: true
  group: SAAV_OLL
  scale: 0.01762
- from: SAAV
  to: SMDV
  map:
    contacts:
    - [SAAVL, SMDVL, 1]
    normalize: true
  group: SAAV_SMDV
  scale: 0.01762
- from: SAAV
  to: SMBD
  map:
    contacts:
    - [SAAVL, SMBDR, 2]
    - [SAAVR, SMBDL, 1]
    normalize: true
  group: SAAV_SMBD
  scale: 0.01762
- from: SAAV
  to: AVA
  map:
    contacts:
    - [SAAVL, AVAL, 56]
    - [SAAVR, AVAR, 39]
    normalize: true
  group: SAAV_AVA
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
  group: SAAV_RIM
  scale: 0.01762
- from: SAAV
  to: SMDD
  map:
    contacts:
    - [SAAVL, SMDDR, 18]
    - [SAAVR, SMDDL, 17]
    normalize: true
  group: SAAV_SMDD
  scale: 0.01762
- from: SAAV
  to: SABD
  map:
    contacts:
    - [SAAVL, SABD, 1]
    normalize: true
  group: SAAV_SABD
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
  group: SAAV_MV
  scale: 0.5285
- from: SAAV
  to: RMF
  map:
    contacts:
    - [SAAVL, RMFR, 11]
    normalize: true
  group: SAAV_RMF
  scale: 0.01762
- from: RIA
  to: AIZ
  map:
    contacts:
    - [RIAL, AIZL, 1]
    normalize: true
  group: RIA_AIZ
  scale: 0.01762
- from: RIA
  to: RIB
  map:
    contacts:
    - [RIAL, RIBL, 2]
    - [RIAR, RIBR, 1]
    normalize: true
  group: RIA_RIB
  scale: 0.01762
- from: RIA
  to: CEPD
  map:
    contacts:
    - [RIAL, CEPDL, 1]
    normalize: true
  group: RIA_CEPD
  scale: 0.01762
- from: RIA
  to: RIR
  map:
    contacts:
    - [RIAL, RIR, 3]
    normalize: true
  group: RIA_RIR
  scale: 0.01762
- from: RIA
  to: RIA
  map:
    contacts:
    - [RIAL, RIAR, 23]
    - [RIAR, RIAL, 38]
    - [RIAR, RIAR, 3]
    normalize: true
  group: RIA_RIA
  scale: 0.01762
- from: RIA
  to: URX
  map:
    contacts:
    - [RIAL, URXL, 2]
    normalize: true
  group: RIA_URX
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
  group: RIA_RIV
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
  group: RIA_SMDV
  scale: 0.01762
- from: RIA
  to: SMBD
  map:
    contacts:
    - [RIAL, SMBDR, 7]
    - [RIAR, SMBDR, 2]
    normalize: true
  group: RIA_SMBD
  scale: 0.01762
- from: RIA
  to: AVA
  map:
    contacts:
    - [RIAL, AVAL, 2]
    - [RIAR, AVAR, 2]
    normalize: true
  group: RIA_AVA
  scale: 0.01762
- from: RIA
  to: RIM
  map:
    contacts:
    - [RIAL, RIML, 2]
    - [RIAL, RIMR, 2]
    normalize: true
  group: RIA_RIM
  scale: 0.01762
- from: RIA
  to: BAG
  map:
    contacts:
    - [RIAL, BAGR, 2]
    normalize: true
  group: RIA_BAG
  scale: 0.01762
- from: RIA
  to: AQR
  map:
    contacts:
    - [RIAL, AQR, 4]
    normalize: true
  group: RIA_AQR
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
  group: RIA_RMDD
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
  group: RIA_RMD
  scale: 0.01762
- from: RIA
  to: SIAD
  map:
    contacts:
    - [RIAL, SIADL, 3]
    - [RIAR, SIADR, 4]
    normalize: true
  group: RIA_SIAD
  scale: 0.01762
- from: RIA
  to: SIAV
  map:
    contacts:
    - [RIAL, SIAVR, 2]
    - [RIAR, SIAVL, 7]
    normalize: true
  group: RIA_SIAV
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
  group: RIA_SMDD
  scale: 0.01762
- from: RIA
  to: SAAD
  map:
    contacts:
    - [RIAL, SAADL, 1]
    - [RIAR, SAADR, 1]
    normalize: true
  group: RIA_SAAD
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
  group: RIA_RMDV
  scale: 0.01762
- from: RMF
  to: SMDV
  map:
    contacts:
    - [RMFL, SMDVL, 1]
    normalize: true
  group: RMF_SMDV
  scale: 0.01762
- from: RMF
  to: BAG
  map:
    contacts:
    - [RMFL, BAGL, 1]
    normalize: true
  group: RMF_BAG
  scale: 0.01762
- from: RMF
  to: RIB
  map:
    contacts:
    - [RMFL, RIBR, 1]
    normalize: true
  group: RMF_RIB
  scale: 0.01762
- from: RMF
  to: RMD
  map:
    contacts:
    - [RMFL, RMDR, 13]
    - [RMFR, RMDR, 1]
    - [RMFR, RMDL, 6]
    normalize: true
  group: RMF_RMD
  scale: 0.01762
- from: RMF
  to: RMH
  map:
    contacts:
    - [RMFL, RMHL, 2]
    normalize: true
  group: RMF_RMH
  scale: 0.01762
- from: RMF
  to: SAAV
  map:
    contacts:
    - [RMFL, SAAVR, 1]
    normalize: true
  group: RMF_SAAV
  scale: 0.01762
- from: RMF
  to: RIS
  map:
    contacts:
    - [RMFL, RIS, 1]
    normalize: true
  group: RMF_RIS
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
  group: RMF_AVK
  scale: 0.01762
- from: RMF
  to: RIM
  map:
    contacts:
    - [RMFL, RIMR, 2]
    normalize: true
  group: RMF_RIM
  scale: 0.01762
- from: RMF
  to: PVT
  map:
    contacts:
    - [RMFL, PVT, 3]
    normalize: true
  group: RMF_PVT
  scale: 0.01762
- from: RMF
  to: DVC
  map:
    contacts:
    - [RMFL, DVC, 1]
    - [RMFR, DVC, 2]
    normalize: true
  group: RMF_DVC
  scale: 0.01762
- from: ASI
  to: ASH
  map:
    contacts:
    - [ASIR, ASHR, 2]
    normalize: true
  group: ASI_ASH
  scale: 0.01762
- from: ASI
  to: ADL
  map:
    contacts:
    - [ASIR, ADLR, 1]
    normalize: true
  group: ASI_ADL
  scale: 0.01762
- from: ASG
  to: ASE
  map:
    contacts:
    - [ASGR, ASER, 3]
    normalize: true
  group: ASG_ASE
  scale: 0.01762
- from: ASG
  to: AIY
  map:
    contacts:
    - [ASGR, AIYR, 1]
    normalize: true
  group: ASG_AIY
  scale: 0.01762
- from: ASE
  to: ASJ
  map:
    contacts:
    - [ASEL, ASJL, 1]
    normalize: true
  group: ASE_ASJ
  scale: 0.01762
- from: ASE
  to: AWB
  map:
    contacts:
    - [ASEL, AWBL, 1]
    normalize: true
  group: ASE_AWB
  scale: 0.01762
- from: ASE
  to: ADF
  map:
    contacts:
    - [ASEL, ADFR, 1]
    normalize: true
  group: ASE_ADF
  scale: 0.01762
- from: ASE
  to: RIR
  map:
    contacts:
    - [ASEL, RIR, 1]
    normalize: true
  group: ASE_RIR
  scale: 0.01762
- from: ASE
  to: RIA
  map:
    contacts:
    - [ASEL, RIAR, 2]
    normalize: true
  group: ASE_RIA
  scale: 0.01762
- from: ASE
  to: IL2
  map:
    contacts:
    - [ASEL, IL2R, 1]
    normalize: true
  group: ASE_IL2
  scale: 0.01762
- from: ASE
  to: OLL
  map:
    contacts:
    - [ASEL, OLLR, 1]
    normalize: true
  group: ASE_OLL
  scale: 0.01762
- from: ASH
  to: AWA
  map:
    contacts:
    - [ASHR, AWAR, 1]
    normalize: true
  group: ASH_AWA
  scale: 0.01762
- from: ASH
  to: ASH
  map:
    contacts:
    - [ASHR, ASHR, 2]
    normalize: true
  group: ASH_ASH
  scale: 0.01762
- from: ASH
  to: ADL
  map:
    contacts:
    - [ASHR, ADLR, 13]
    - [ASHL, ADLL, 6]
    normalize: true
  group: ASH_ADL
  scale: 0.01762
- from: ASH
  to: AIA
  map:
    contacts:
    - [ASHR, AIAR, 28]
    - [ASHL, AIAL, 24]
    normalize: true
  group: ASH_AIA
  scale: 0.01762
- from: ASH
  to: AIB
  map:
    contacts:
    - [ASHR, AIBR, 7]
    - [ASHL, AIBL, 13]
    normalize: true
  group: ASH_AIB
  scale: 0.01762
- from: ASH
  to: HSN
  map:
    contacts:
    - [ASHR, HSNL, 4]
    - [ASHR, HSNR, 5]
    - [ASHL, HSNL, 2]
    normalize: true
  group: ASH_HSN
  scale: 0.01762
- from: ASH
  to: AWB
  map:
    contacts:
    - [ASHR, AWBL, 1]
    normalize: true
  group: ASH_AWB
  scale: 0.01762
- from: ASH
  to: ADF
  map:
    contacts:
    - [ASHR, ADFR, 3]
    - [ASHL, ADFL, 6]
    normalize: true
  group: ASH_ADF
  scale: 0.01762
- from: ASH
  to: RIA
  map:
    contacts:
    - [ASHR, RIAR, 3]
    - [ASHL, RIAL, 9]
    normalize: true
  group: ASH_RIA
  scale: 0.01762
- from: ASH
  to: AVB
  map:
    contacts:
    - [ASHR, AVBR, 6]
    - [ASHL, AVBL, 14]
    normalize: true
  group: ASH_AVB
  scale: 0.01762
- from: ASH
  to: ADA
  map:
    contacts:
    - [ASHR, ADAR, 5]
    - [ASHL, ADAL, 2]
    normalize: true
  group: ASH_ADA
  scale: 0.01762
- from: ASH
  to: AVH
  map:
    contacts:
    - [ASHR, AVHL, 1]
    - [ASHL, AVHR, 2]
    normalize: true
  group: ASH_AVH
  scale: 0.01762
- from: ASH
  to: PVP
  map:
    contacts:
    - [ASHR, PVPR, 1]
    normalize: true
  group: ASH_PVP
  scale: 0.01762
- from: ASH
  to: SMBV
  map:
    contacts:
    - [ASHR, SMBVR, 7]
    normalize: true
  group: ASH_SMBV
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
  group: ASH_AVD
  scale: 0.01762
- from: ASH
  to: AVA
  map:
    contacts:
    - [ASHR, AVAR, 10]
    - [ASHL, AVAL, 15]
    - [ASHL, AVAR, 1]
    normalize: true
  group: ASH_AVA
  scale: 0.01762
- from: ASH
  to: RMG
  map:
    contacts:
    - [ASHR, RMGR, 6]
    normalize: true
  group: ASH_RMG
  scale: 0.01762
- from: ASH
  to: AVE
  map:
    contacts:
    - [ASHR, AVER, 7]
    normalize: true
  group: ASH_AVE
  scale: 0.01762
- from: ASH
  to: PVC
  map:
    contacts:
    - [ASHR, PVCL, 3]
    normalize: true
  group: ASH_PVC
  scale: 0.01762
- from: ADL
  to: ASE
  map:
    contacts:
    - [ADLR, ASER, 2]
    - [ADLL, ASER, 12]
    - [ADLL, ASEL, 1]
    normalize: true
  group: ADL_ASE
  scale: 0.01762
- from: ADL
  to: AWC
  map:
    contacts:
    - [ADLR, AWCR, 7]
    - [ADLL, AWCL, 2]
    normalize: true
  group: ADL_AWC
  scale: 0.01762
- from: ADL
  to: CEPV
  map:
    contacts:
    - [ADLR, CEPVR, 1]
    normalize: true
  group: ADL_CEPV
  scale: 0.01762
- from: ADL
  to: ASH
  map:
    contacts:
    - [ADLR, ASHR, 4]
    - [ADLL, ASHL, 6]
    normalize: true
  group: ADL_ASH
  scale: 0.01762
- from: ADL
  to: ADL
  map:
    contacts:
    - [ADLR, ADLR, 3]
    normalize: true
  group: ADL_ADL
  scale: 0.01762
- from: ADL
  to: AIA
  map:
    contacts:
    - [ADLR, AIAR, 22]
    - [ADLL, AIAL, 19]
    normalize: true
  group: ADL_AIA
  scale: 0.01762
- from: ADL
  to: AIB
  map:
    contacts:
    - [ADLR, AIBR, 27]
    - [ADLL, AIBL, 26]
    normalize: true
  group: ADL_AIB
  scale: 0.01762
- from: ADL
  to: RIF
  map:
    contacts:
    - [ADLR, RIFR, 2]
    normalize: true
  group: ADL_RIF
  scale: 0.01762
- from: ADL
  to: AVB
  map:
    contacts:
    - [ADLR, AVBL, 3]
    - [ADLR, AVBR, 7]
    - [ADLL, AVBL, 12]
    normalize: true
  group: ADL_AVB
  scale: 0.01762
- from: ADL
  to: OLQV
  map:
    contacts:
    - [ADLR, OLQVR, 1]
    - [ADLL, OLQVL, 2]
    normalize: true
  group: ADL_OLQV
  scale: 0.01762
- from: ADL
  to: OLL
  map:
    contacts:
    - [ADLR, OLLR, 1]
    normalize: true
  group: ADL_OLL
  scale: 0.01762
- from: ADL
  to: URX
  map:
    contacts:
    - [ADLR, URXR, 8]
    normalize: true
  group: ADL_URX
  scale: 0.01762
- from: ADL
  to: ADA
  map:
    contacts:
    - [ADLR, ADAR, 1]
    - [ADLL, ADAL, 1]
    normalize: true
  group: ADL_ADA
  scale: 0.01762
- from: ADL
  to: SMBV
  map:
    contacts:
    - [ADLR, SMBVR, 5]
    - [ADLL, SMBVL, 5]
    normalize: true
  group: ADL_SMBV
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
  group: ADL_AVD
  scale: 0.01762
- from: ADL
  to: AVA
  map:
    contacts:
    - [ADLR, AVAR, 8]
    - [ADLL, AVAL, 9]
    - [ADLL, AVAR, 5]
    normalize: true
  group: ADL_AVA
  scale: 0.01762
- from: ADL
  to: PVC
  map:
    contacts:
    - [ADLR, PVCL, 3]
    normalize: true
  group: ADL_PVC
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
  group: ADL_AVJ
  scale: 0.01762
- from: ADL
  to: URB
  map:
    contacts:
    - [ADLR, URBR, 6]
    normalize: true
  group: ADL_URB
  scale: 0.01762
- from: ADL
  to: RIC
  map:
    contacts:
    - [ADLR, RICL, 1]
    - [ADLR, RICR, 5]
    normalize: true
  group: ADL_RIC
  scale: 0.01762
- from: ADL
  to: RIP
  map:
    contacts:
    - [ADLR, RIPR, 2]
    - [ADLL, RIPL, 3]
    normalize: true
  group: ADL_RIP
  scale: 0.01762
- from: ADL
  to: SIBV
  map:
    contacts:
    - [ADLR, SIBVL, 2]
    normalize: true
  group: ADL_SIBV
  scale: 0.01762
- from: AIA
  to: AWA
  map:
    contacts:
    - [AIAR, AWAR, 4]
    normalize: true
  group: AIA_AWA
  scale: 0.01762
- from: AIA
  to: ASI
  map:
    contacts:
    - [AIAR, ASIR, 2]
    normalize: true
  group: AIA_ASI
  scale: 0.01762
- from: AIA
  to: AIA
  map:
    contacts:
    - [AIAR, AIAR, 1]
    normalize: true
  group: AIA_AIA
  scale: 0.01762
- from: AIB
  to: AWC
  map:
    contacts:
    - [AIBR, AWCR, 1]
    normalize: true
  group: AIB_AWC
  scale: 0.01762
- from: AIB
  to: AIY
  map:
    contacts:
    - [AIBR, AIYR, 1]
    normalize: true
  group: AIB_AIY
  scale: 0.01762
- from: AIB
  to: RIA
  map:
    contacts:
    - [AIBR, RIAL, 2]
    normalize: true
  group: AIB_RIA
  scale: 0.01762
- from: AIB
  to: ADL
  map:
    contacts:
    - [AIBR, ADLR, 1]
    normalize: true
  group: AIB_ADL
  scale: 0.01762
- from: AIB
  to: AIA
  map:
    contacts:
    - [AIBR, AIAR, 1]
    normalize: true
  group: AIB_AIA
  scale: 0.01762
- from: AIB
  to: AUA
  map:
    contacts:
    - [AIBR, AUAL, 1]
    normalize: true
  group: AIB_AUA
  scale: 0.01762
- from: AIB
  to: RIC
  map:
    contacts:
    - [AIBR, RICR, 1]
    normalize: true
  group: AIB_RIC
  scale: 0.01762
- from: AIB
  to: AQR
  map:
    contacts:
    - [AIBR, AQR, 1]
    normalize: true
  group: AIB_AQR
  scale: 0.01762
- from: AIB
  to: DVA
  map:
    contacts:
    - [AIBR, DVA, 1]
    normalize: true
  group: AIB_DVA
  scale: 0.01762
- from: AIB
  to: VB
  map:
    contacts:
    - [AIBR, VB1, 3]
    normalize: true
  group: AIB_VB
  scale: 0.01762
- from: AIB
  to: SIBD
  map:
    contacts:
    - [AIBR, SIBDR, 1]
    - [AIBR, SIBDL, 1]
    normalize: true
  group: AIB_SIBD
  scale: 0.01762
- from: ASJ
  to: ASK
  map:
    contacts:
    - [ASJL, ASKL, 12]
    - [ASJL, ASKR, 1]
    - [ASJR, ASKR, 12]
    normalize: true
  group: ASJ_ASK
  scale: 0.01762
- from: ASJ
  to: CEPD
  map:
    contacts:
    - [ASJL, CEPDL, 1]
    normalize: true
  group: ASJ_CEPD
  scale: 0.01762
- from: ASJ
  to: ALA
  map:
    contacts:
    - [ASJL, ALA, 3]
    normalize: true
  group: ASJ_ALA
  scale: 0.01762
- from: ASJ
  to: PVQ
  map:
    contacts:
    - [ASJL, PVQL, 34]
    - [ASJR, PVQR, 19]
    normalize: true
  group: ASJ_PVQ
  scale: 0.01762
- from: ASJ
  to: HSN
  map:
    contacts:
    - [ASJL, HSNL, 1]
    - [ASJL, HSNR, 1]
    - [ASJR, HSNR, 1]
    normalize: true
  group: ASJ_HSN
  scale: 0.01762
- from: ASK
  to: AWA
  map:
    contacts:
    - [ASKR, AWAR, 2]
    normalize: true
  group: ASK_AWA
  scale: 0.01762
- from: ASK
  to: CEPV
  map:
    contacts:
    - [ASKR, CEPVR, 2]
    normalize: true
  group: ASK_CEPV
  scale: 0.01762
- from: ASK
  to: ASG
  map:
    contacts:
    - [ASKR, ASGR, 1]
    normalize: true
  group: ASK_ASG
  scale: 0.01762
- from: ASK
  to: ADL
  map:
    contacts:
    - [ASKR, ADLR, 3]
    normalize: true
  group: ASK_ADL
  scale: 0.01762
- from: ASK
  to: ALA
  map:
    contacts:
    - [ASKR, ALA, 1]
    normalize: true
  group: ASK_ALA
  scale: 0.01762
- from: ASK
  to: HSN
  map:
    contacts:
    - [ASKR, HSNL, 1]
    normalize: true
  group: ASK_HSN
  scale: 0.01762
- from: ASK
  to: RIF
  map:
    contacts:
    - [ASKR, RIFR, 1]
    normalize: true
  group: ASK_RIF
  scale: 0.01762
- from: CEPD
  to: RIP
  map:
    contacts:
    - [CEPDL, RIPL, 8]
    normalize: true
  group: CEPD_RIP
  scale: 0.01762
- from: CEPD
  to: RIB
  map:
    contacts:
    - [CEPDL, RIBL, 3]
    - [CEPDR, RIBR, 3]
    normalize: true
  group: CEPD_RIB
  scale: 0.01762
- from: CEPD
  to: AFD
  map:
    contacts:
    - [CEPDL, AFDL, 2]
    normalize: true
  group: CEPD_AFD
  scale: 0.01762
- from: CEPD
  to: RIH
  map:
    contacts:
    - [CEPDL, RIH, 1]
    - [CEPDR, RIH, 4]
    normalize: true
  group: CEPD_RIH
  scale: 0.01762
- from: CEPD
  to: SMBD
  map:
    contacts:
    - [CEPDL, SMBDR, 5]
    - [CEPDR, SMBDL, 1]
    normalize: true
  group: CEPD_SMBD
  scale: 0.01762
- from: CEPD
  to: AVE
  map:
    contacts:
    - [CEPDL, AVER, 13]
    - [CEPDR, AVEL, 9]
    normalize: true
  group: CEPD_AVE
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
  group: CEPD_RIC
  scale: 0.01762
- from: CEPD
  to: AIN
  map:
    contacts:
    - [CEPDL, AINL, 2]
    normalize: true
  group: CEPD_AIN
  scale: 0.01762
- from: CEPD
  to: IL1D
  map:
    contacts:
    - [CEPDL, IL1DL, 18]
    - [CEPDR, IL1DR, 15]
    normalize: true
  group: CEPD_IL1D
  scale: 0.01762
- from: CEPD
  to: RMG
  map:
    contacts:
    - [CEPDL, RMGL, 6]
    - [CEPDR, RMGR, 1]
    normalize: true
  group: CEPD_RMG
  scale: 0.01762
- from: CEPD
  to: CEPD
  map:
    contacts:
    - [CEPDL, CEPDR, 1]
    - [CEPDR, CEPDR, 6]
    normalize: true
  group: CEPD_CEPD
  scale: 0.01762
- from: CEPD
  to: RMDD
  map:
    contacts:
    - [CEPDL, RMDDL, 2]
    normalize: true
  group: CEPD_RMDD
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
  group: CEPD_RMH
  scale: 0.01762
- from: CEPD
  to: SIAD
  map:
    contacts:
    - [CEPDL, SIADR, 4]
    normalize: true
  group: CEPD_SIAD
  scale: 0.01762
- from: CEPD
  to: RMDV
  map:
    contacts:
    - [CEPDL, RMDVL, 13]
    - [CEPDR, RMDVR, 3]
    normalize: true
  group: CEPD_RMDV
  scale: 0.01762
- from: CEPD
  to: ALM
  map:
    contacts:
    - [CEPDL, ALML, 2]
    normalize: true
  group: CEPD_ALM
  scale: 0.01762
- from: CEPD
  to: RIS
  map:
    contacts:
    - [CEPDL, RIS, 3]
    normalize: true
  group: CEPD_RIS
  scale: 0.01762
- from: CEPD
  to: URYD
  map:
    contacts:
    - [CEPDL, URYDL, 7]
    - [CEPDR, URYDR, 3]
    normalize: true
  group: CEPD_URYD
  scale: 0.01762
- from: CEPD
  to: OLL
  map:
    contacts:
    - [CEPDL, OLLL, 8]
    - [CEPDR, OLLR, 13]
    normalize: true
  group: CEPD_OLL
  scale: 0.01762
- from: CEPD
  to: URB
  map:
    contacts:
    - [CEPDL, URBL, 11]
    - [CEPDR, URBR, 14]
    normalize: true
  group: CEPD_URB
  scale: 0.01762
- from: CEPD
  to: SIBD
  map:
    contacts:
    - [CEPDL, SIBDR, 2]
    normalize: true
  group: CEPD_SIBD
  scale: 0.01762
- from: CEPD
  to: MD
  map:
    contacts:
    - [CEPDL, MDL05, 2]
    - [CEPDR, MDR03, 5]
    - [CEPDR, MDR05, 2]
    normalize: true
  group: CEPD_MD
  scale: 0.5285
- from: CEPD
  to: IL2D
  map:
    contacts:
    - [CEPDL, IL2DL, 1]
    normalize: true
  group: CEPD_IL2D
  scale: 0.01762
- from: CEPD
  to: OLQD
  map:
    contacts:
    - [CEPDL, OLQDL, 27]
    - [CEPDR, OLQDR, 20]
    normalize: true
  group: CEPD_OLQD
  scale: 0.01762
- from: CEPD
  to: URAD
  map:
    contacts:
    - [CEPDL, URADL, 8]
    - [CEPDR, URADR, 3]
    normalize: true
  group: CEPD_URAD
  scale: 0.01762
- from: ALA
  to: ASJ
  map:
    contacts:
    - [ALA, ASJR, 4]
    normalize: true
  group: ALA_ASJ
  scale: 0.01762
- from: ALA
  to: RIA
  map:
    contacts:
    - [ALA, RIAR, 2]
    normalize: true
  group: ALA_RIA
  scale: 0.01762
- from: ALA
  to: AVD
  map:
    contacts:
    - [ALA, AVDR, 1]
    normalize: true
  group: ALA_AVD
  scale: 0.01762
- from: ALA
  to: AVE
  map:
    contacts:
    - [ALA, AVER, 4]
    - [ALA, AVEL, 8]
    normalize: true
  group: ALA_AVE
  scale: 0.01762
- from: ALA
  to: RMD
  map:
    contacts:
    - [ALA, RMDR, 3]
    normalize: true
  group: ALA_RMD
  scale: 0.01762
- from: ALA
  to: PVD
  map:
    contacts:
    - [ALA, PVDL, 75]
    - [ALA, PVDR, 75]
    normalize: true
  group: ALA_PVD
  scale: 0.01762
- from: ALA
  to: CAN
  map:
    contacts:
    - [ALA, CANL, 30]
    - [ALA, CANR, 30]
    normalize: true
  group: ALA_CAN
  scale: 0.01762
- from: PVQ
  to: ASK
  map:
    contacts:
    - [PVQL, ASKL, 12]
    - [PVQR, ASKR, 6]
    normalize: true
  group: PVQ_ASK
  scale: 0.01762
- from: PVQ
  to: AIA
  map:
    contacts:
    - [PVQL, AIAL, 10]
    - [PVQR, AIAL, 1]
    - [PVQR, AIAR, 12]
    normalize: true
  group: PVQ_AIA
  scale: 0.01762
- from: PVQ
  to: ASJ
  map:
    contacts:
    - [PVQL, ASJL, 3]
    - [PVQR, ASJL, 1]
    normalize: true
  group: PVQ_ASJ
  scale: 0.01762
- from: PVQ
  to: HSN
  map:
    contacts:
    - [PVQL, HSNL, 3]
    - [PVQL, HSNR, 6]
    normalize: true
  group: PVQ_HSN
  scale: 0.01762
- from: PVQ
  to: AWA
  map:
    contacts:
    - [PVQL, AWAL, 1]
    - [PVQR, AWAR, 4]
    normalize: true
  group: PVQ_AWA
  scale: 0.01762
- from: PVQ
  to: AVH
  map:
    contacts:
    - [PVQL, AVHR, 1]
    normalize: true
  group: PVQ_AVH
  scale: 0.01762
- from: PVQ
  to: RMG
  map:
    contacts:
    - [PVQL, RMGL, 1]
    - [PVQR, RMGR, 1]
    normalize: true
  group: PVQ_RMG
  scale: 0.01762
- from: PVQ
  to: PVP
  map:
    contacts:
    - [PVQL, PVPL, 1]
    normalize: true
  group: PVQ_PVP
  scale: 0.01762
- from: PVQ
  to: DA
  map:
    contacts:
    - [PVQL, DA8, 1]
    normalize: true
  group: PVQ_DA
  scale: 0.01762
- from: PVQ
  to: MV
  map:
    contacts:
    - [PVQL, MVR10, 1]
    normalize: true
  group: PVQ_MV
  scale: 0.5285
- from: PVQ
  to: DD
  map:
    contacts:
    - [PVQL, DD6, 1]
    - [PVQR, DD1, 1]
    - [PVQR, DD6, 2]
    normalize: true
  group: PVQ_DD
  scale: 0.01762
- from: HSN
  to: AWA
  map:
    contacts:
    - [HSNL, AWAR, 3]
    normalize: true
  group: HSN_AWA
  scale: 0.01762
- from: HSN
  to: ASK
  map:
    contacts:
    - [HSNL, ASKL, 3]
    - [HSNL, ASKR, 2]
    normalize: true
  group: HSN_ASK
  scale: 0.01762
- from: HSN
  to: AIA
  map:
    contacts:
    - [HSNL, AIAL, 8]
    - [HSNR, AIAL, 3]
    normalize: true
  group: HSN_AIA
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
  group: HSN_AIZ
  scale: 0.01762
- from: HSN
  to: ASH
  map:
    contacts:
    - [HSNL, ASHR, 1]
    - [HSNL, ASHL, 3]
    - [HSNR, ASHL, 4]
    normalize: true
  group: HSN_ASH
  scale: 0.01762
- from: HSN
  to: ADL
  map:
    contacts:
    - [HSNL, ADLR, 1]
    - [HSNL, ADLL, 1]
    normalize: true
  group: HSN_ADL
  scale: 0.01762
- from: HSN
  to: PVQ
  map:
    contacts:
    - [HSNL, PVQL, 1]
    - [HSNR, PVQR, 1]
    normalize: true
  group: HSN_PVQ
  scale: 0.01762
- from: HSN
  to: HSN
  map:
    contacts:
    - [HSNL, HSNL, 1]
    - [HSNL, HSNR, 5]
    - [HSNR, HSNL, 1]
    normalize: true
  group: HSN_HSN
  scale: 0.01762
- from: HSN
  to: ASJ
  map:
    contacts:
    - [HSNL, ASJR, 2]
    normalize: true
  group: HSN_ASJ
  scale: 0.01762
- from: HSN
  to: AWB
  map:
    contacts:
    - [HSNL, AWBL, 5]
    - [HSNL, AWBR, 3]
    - [HSNR, AWBL, 2]
    normalize: true
  group: HSN_AWB
  scale: 0.01762
- from: HSN
  to: RIR
  map:
    contacts:
    - [HSNL, RIR, 3]
    normalize: true
  group: HSN_RIR
  scale: 0.01762
- from: HSN
  to: AIM
  map:
    contacts:
    - [HSNL, AIMR, 2]
    normalize: true
  group: HSN_AIM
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
  group: HSN_AVF
  scale: 0.01762
- from: HSN
  to: RIM
  map:
    contacts:
    - [HSNL, RIML, 4]
    - [HSNR, RIML, 1]
    - [HSNR, RIMR, 1]
    normalize: true
  group: HSN_RIM
  scale: 0.01762
- from: HSN
  to: RMG
  map:
    contacts:
    - [HSNL, RMGR, 1]
    - [HSNR, RMGR, 1]
    normalize: true
  group: HSN_RMG
  scale: 0.01762
- from: HSN
  to: AVJ
  map:
    contacts:
    - [HSNL, AVJL, 3]
    - [HSNR, AVJL, 3]
    normalize: true
  group: HSN_AVJ
  scale: 0.01762
- from: HSN
  to: RIF
  map:
    contacts:
    - [HSNL, RIFL, 9]
    - [HSNR, RIFR, 6]
    normalize: true
  group: HSN_RIF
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
  group: HSN_MV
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
  group: HSN_VC
  scale: 0.01762
- from: HSN
  to: AIB
  map:
    contacts:
    - [HSNR, AIBL, 2]
    normalize: true
  group: HSN_AIB
  scale: 0.01762
- from: HSN
  to: AVH
  map:
    contacts:
    - [HSNR, AVHR, 2]
    - [HSNR, AVHL, 2]
    normalize: true
  group: HSN_AVH
  scale: 0.01762
- from: HSN
  to: PVP
  map:
    contacts:
    - [HSNR, PVPR, 1]
    normalize: true
  group: HSN_PVP
  scale: 0.01762
- from: HSN
  to: AVD
  map:
    contacts:
    - [HSNR, AVDR, 1]
    normalize: true
  group: HSN_AVD
  scale: 0.01762
- from: HSN
  to: AVE
  map:
    contacts:
    - [HSNR, AVER, 1]
    - [HSNR, AVEL, 1]
    normalize: true
  group: HSN_AVE
  scale: 0.01762
- from: HSN
  to: RMDD
  map:
    contacts:
    - [HSNR, RMDDR, 1]
    normalize: true
  group: HSN_RMDD
  scale: 0.01762
- from: HSN
  to: BDU
  map:
    contacts:
    - [HSNR, BDUR, 2]
    normalize: true
  group: HSN_BDU
  scale: 0.01762
- from: HSN
  to: PVN
  map:
    contacts:
    - [HSNR, PVNR, 2]
    normalize: true
  group: HSN_PVN
  scale: 0.01762
- from: HSN
  to: SABD
  map:
    contacts:
    - [HSNR, SABD, 1]
    normalize: true
  group: HSN_SABD
  scale: 0.01762
- from: HSN
  to: VA
  map:
    contacts:
    - [HSNR, VA6, 2]
    normalize: true
  group: HSN_VA
  scale: 0.01762
- from: HSN
  to: PVT
  map:
    contacts:
    - [HSNR, PVT, 1]
    normalize: true
  group: HSN_PVT
  scale: 0.01762
- from: HSN
  to: DA
  map:
    contacts:
    - [HSNR, DA5, 2]
    - [HSNR, DA6, 1]
    normalize: true
  group: HSN_DA
  scale: 0.01762
- from: HSN
  to: SABV
  map:
    contacts:
    - [HSNR, SABVR, 1]
    normalize: true
  group: HSN_SABV
  scale: 0.01762
- from: HSN
  to: AS
  map:
    contacts:
    - [HSNR, AS5, 2]
    normalize: true
  group: HSN_AS
  scale: 0.01762
- from: HSN
  to: DB
  map:
    contacts:
    - [HSNR, DB5, 1]
    normalize: true
  group: HSN_DB
  scale: 0.01762
- from: PVQ
  to: ASE
  map:
    contacts:
    - [PVQR, ASER, 2]
    normalize: true
  group: PVQ_ASE
  scale: 0.01762
- from: PVQ
  to: RIF
  map:
    contacts:
    - [PVQR, RIFR, 4]
    normalize: true
  group: PVQ_RIF
  scale: 0.01762
- from: PVQ
  to: AIM
  map:
    contacts:
    - [PVQR, AIMR, 2]
    normalize: true
  group: PVQ_AIM
  scale: 0.01762
- from: PVQ
  to: AVB
  map:
    contacts:
    - [PVQR, AVBR, 1]
    normalize: true
  group: PVQ_AVB
  scale: 0.01762
- from: PVQ
  to: AVL
  map:
    contacts:
    - [PVQR, AVL, 2]
    normalize: true
  group: PVQ_AVL
  scale: 0.01762
- from: PVQ
  to: PVT
  map:
    contacts:
    - [PVQR, PVT, 1]
    normalize: true
  group: PVQ_PVT
  scale: 0.01762
- from: PVQ
  to: DVC
  map:
    contacts:
    - [PVQR, DVC, 1]
    normalize: true
  group: PVQ_DVC
  scale: 0.01762
- from: PVQ
  to: AVF
  map:
    contacts:
    - [PVQR, AVFR, 1]
    normalize: true
  group: PVQ_AVF
  scale: 0.01762
- from: PVQ
  to: VD
  map:
    contacts:
    - [PVQR, VD1, 1]
    normalize: true
  group: PVQ_VD
  scale: 0.01762
- from: PVQ
  to: VC
  map:
    contacts:
    - [PVQR, VC2, 1]
    normalize: true
  group: PVQ_VC
  scale: 0.01762
- from: AWA
  to: ASH
  map:
    contacts:
    - [AWAL, ASHL, 2]
    normalize: true
  group: AWA_ASH
  scale: 0.01762
- from: AWA
  to: ADA
  map:
    contacts:
    - [AWAL, ADAL, 2]
    normalize: true
  group: AWA_ADA
  scale: 0.01762
- from: AWB
  to: ADF
  map:
    contacts:
    - [AWBL, ADFL, 25]
    - [AWBR, ADFR, 7]
    normalize: true
  group: AWB_ADF
  scale: 0.01762
- from: AWB
  to: AWC
  map:
    contacts:
    - [AWBL, AWCL, 1]
    normalize: true
  group: AWB_AWC
  scale: 0.01762
- from: AWB
  to: AIY
  map:
    contacts:
    - [AWBL, AIYL, 1]
    - [AWBR, AIYR, 1]
    normalize: true
  group: AWB_AIY
  scale: 0.01762
- from: AWB
  to: AIA
  map:
    contacts:
    - [AWBL, AIAL, 4]
    normalize: true
  group: AWB_AIA
  scale: 0.01762
- from: AWB
  to: AIZ
  map:
    contacts:
    - [AWBL, AIZL, 15]
    - [AWBR, AIZR, 8]
    normalize: true
  group: AWB_AIZ
  scale: 0.01762
- from: AWB
  to: RIA
  map:
    contacts:
    - [AWBL, RIAL, 10]
    - [AWBR, RIAR, 3]
    normalize: true
  group: AWB_RIA
  scale: 0.01762
- from: AWB
  to: ASE
  map:
    contacts:
    - [AWBL, ASEL, 1]
    - [AWBR, ASER, 1]
    normalize: true
  group: AWB_ASE
  scale: 0.01762
- from: AWB
  to: AIB
  map:
    contacts:
    - [AWBL, AIBR, 1]
    normalize: true
  group: AWB_AIB
  scale: 0.01762
- from: AWB
  to: HSN
  map:
    contacts:
    - [AWBL, HSNL, 1]
    - [AWBR, HSNL, 2]
    - [AWBR, HSNR, 2]
    normalize: true
  group: AWB_HSN
  scale: 0.01762
- from: AWB
  to: AWA
  map:
    contacts:
    - [AWBL, AWAL, 2]
    normalize: true
  group: AWB_AWA
  scale: 0.01762
- from: AWB
  to: ASH
  map:
    contacts:
    - [AWBL, ASHL, 2]
    - [AWBR, ASHR, 2]
    normalize: true
  group: AWB_ASH
  scale: 0.01762
- from: AWB
  to: AVH
  map:
    contacts:
    - [AWBL, AVHR, 2]
    normalize: true
  group: AWB_AVH
  scale: 0.01762
- from: AWB
  to: RIG
  map:
    contacts:
    - [AWBL, RIGL, 2]
    normalize: true
  group: AWB_RIG
  scale: 0.01762
- from: AWB
  to: AVB
  map:
    contacts:
    - [AWBL, AVBL, 2]
    - [AWBR, AVBR, 2]
    normalize: true
  group: AWB_AVB
  scale: 0.01762
- from: AWB
  to: SMBD
  map:
    contacts:
    - [AWBL, SMBDL, 2]
    normalize: true
  group: AWB_SMBD
  scale: 0.01762
- from: AWB
  to: SMBV
  map:
    contacts:
    - [AWBL, SMBVL, 3]
    normalize: true
  group: AWB_SMBV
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
  group: AFD_ASE
  scale: 0.01762
- from: AFD
  to: AIY
  map:
    contacts:
    - [AFDL, AIYL, 25]
    - [AFDR, AIYR, 29]
    normalize: true
  group: AFD_AIY
  scale: 0.01762
- from: AFD
  to: AIB
  map:
    contacts:
    - [AFDL, AIBL, 1]
    normalize: true
  group: AFD_AIB
  scale: 0.01762
- from: AFD
  to: AWB
  map:
    contacts:
    - [AFDL, AWBL, 4]
    normalize: true
  group: AFD_AWB
  scale: 0.01762
- from: AFD
  to: AFD
  map:
    contacts:
    - [AFDL, AFDL, 1]
    - [AFDR, AFDL, 1]
    normalize: true
  group: AFD_AFD
  scale: 0.01762
- from: AFD
  to: AIN
  map:
    contacts:
    - [AFDL, AINR, 3]
    normalize: true
  group: AFD_AIN
  scale: 0.01762
- from: ASH
  to: RIP
  map:
    contacts:
    - [ASHL, RIPL, 4]
    normalize: true
  group: ASH_RIP
  scale: 0.01762
- from: ASH
  to: ASK
  map:
    contacts:
    - [ASHL, ASKL, 1]
    normalize: true
  group: ASH_ASK
  scale: 0.01762
- from: ASH
  to: AIZ
  map:
    contacts:
    - [ASHL, AIZL, 3]
    normalize: true
  group: ASH_AIZ
  scale: 0.01762
- from: ASH
  to: RIR
  map:
    contacts:
    - [ASHL, RIR, 4]
    normalize: true
  group: ASH_RIR
  scale: 0.01762
- from: ASH
  to: URX
  map:
    contacts:
    - [ASHL, URXL, 2]
    normalize: true
  group: ASH_URX
  scale: 0.01762
- from: ASH
  to: AVF
  map:
    contacts:
    - [ASHL, AVFL, 2]
    normalize: true
  group: ASH_AVF
  scale: 0.01762
- from: ASH
  to: RIM
  map:
    contacts:
    - [ASHL, RIML, 4]
    normalize: true
  group: ASH_RIM
  scale: 0.01762
- from: ADA
  to: RIP
  map:
    contacts:
    - [ADAL, RIPL, 4]
    - [ADAR, RIPR, 9]
    normalize: true
  group: ADA_RIP
  scale: 0.01762
- from: ADA
  to: AIA
  map:
    contacts:
    - [ADAL, AIAL, 2]
    normalize: true
  group: ADA_AIA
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
  group: ADA_AIB
  scale: 0.01762
- from: ADA
  to: ADA
  map:
    contacts:
    - [ADAL, ADAL, 6]
    normalize: true
  group: ADA_ADA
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
  group: ADA_AVB
  scale: 0.01762
- from: ADA
  to: ADL
  map:
    contacts:
    - [ADAL, ADLL, 2]
    normalize: true
  group: ADA_ADL
  scale: 0.01762
- from: ADA
  to: URX
  map:
    contacts:
    - [ADAL, URXL, 2]
    - [ADAR, URXR, 2]
    normalize: true
  group: ADA_URX
  scale: 0.01762
- from: ADA
  to: AVA
  map:
    contacts:
    - [ADAL, AVAL, 3]
    - [ADAL, AVAR, 7]
    - [ADAR, AVAR, 8]
    normalize: true
  group: ADA_AVA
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
  group: ADA_AVD
  scale: 0.01762
- from: ADA
  to: RIM
  map:
    contacts:
    - [ADAL, RIML, 9]
    - [ADAR, RIMR, 15]
    normalize: true
  group: ADA_RIM
  scale: 0.01762
- from: ADA
  to: AVJ
  map:
    contacts:
    - [ADAL, AVJR, 11]
    - [ADAR, AVJL, 13]
    normalize: true
  group: ADA_AVJ
  scale: 0.01762
- from: ADA
  to: RIC
  map:
    contacts:
    - [ADAL, RICL, 3]
    - [ADAL, RICR, 1]
    normalize: true
  group: ADA_RIC
  scale: 0.01762
- from: ADA
  to: AVE
  map:
    contacts:
    - [ADAL, AVEL, 3]
    - [ADAR, AVEL, 1]
    normalize: true
  group: ADA_AVE
  scale: 0.01762
- from: ADA
  to: PVP
  map:
    contacts:
    - [ADAL, PVPL, 1]
    normalize: true
  group: ADA_PVP
  scale: 0.01762
- from: ADA
  to: SMDV
  map:
    contacts:
    - [ADAL, SMDVR, 3]
    - [ADAR, SMDVL, 1]
    normalize: true
  group: ADA_SMDV
  scale: 0.01762
- from: ADA
  to: URAV
  map:
    contacts:
    - [ADAL, URAVL, 1]
    normalize: true
  group: ADA_URAV
  scale: 0.01762
- from: AWB
  to: ASG
  map:
    contacts:
    - [AWBR, ASGR, 1]
    normalize: true
  group: AWB_ASG
  scale: 0.01762
- from: AWB
  to: RIR
  map:
    contacts:
    - [AWBR, RIR, 7]
    normalize: true
  group: AWB_RIR
  scale: 0.01762
- from: AWB
  to: RIF
  map:
    contacts:
    - [AWBR, RIFR, 1]
    normalize: true
  group: AWB_RIF
  scale: 0.01762
- from: AWB
  to: URYV
  map:
    contacts:
    - [AWBR, URYVR, 1]
    normalize: true
  group: AWB_URYV
  scale: 0.01762
- from: AWB
  to: OLQV
  map:
    contacts:
    - [AWBR, OLQVR, 1]
    normalize: true
  group: AWB_OLQV
  scale: 0.01762
- from: AWB
  to: AIM
  map:
    contacts:
    - [AWBR, AIMR, 1]
    normalize: true
  group: AWB_AIM
  scale: 0.01762
- from: ADF
  to: AWA
  map:
    contacts:
    - [ADFR, AWAR, 1]
    normalize: true
  group: ADF_AWA
  scale: 0.01762
- from: ADF
  to: AIY
  map:
    contacts:
    - [ADFR, AIYR, 2]
    normalize: true
  group: ADF_AIY
  scale: 0.01762
- from: ADF
  to: ASH
  map:
    contacts:
    - [ADFR, ASHR, 6]
    normalize: true
  group: ADF_ASH
  scale: 0.01762
- from: ADF
  to: ADF
  map:
    contacts:
    - [ADFR, ADFR, 1]
    normalize: true
  group: ADF_ADF
  scale: 0.01762
- from: ADF
  to: URYV
  map:
    contacts:
    - [ADFR, URYVR, 2]
    normalize: true
  group: ADF_URYV
  scale: 0.01762
- from: ADF
  to: OLQV
  map:
    contacts:
    - [ADFR, OLQVR, 1]
    normalize: true
  group: ADF_OLQV
  scale: 0.01762
- from: ADF
  to: BAG
  map:
    contacts:
    - [ADFR, BAGL, 6]
    normalize: true
  group: ADF_BAG
  scale: 0.01762
- from: ADF
  to: RIH
  map:
    contacts:
    - [ADFR, RIH, 2]
    normalize: true
  group: ADF_RIH
  scale: 0.01762
- from: ADF
  to: AVH
  map:
    contacts:
    - [ADFR, AVHL, 1]
    normalize: true
  group: ADF_AVH
  scale: 0.01762
- from: ADF
  to: PVP
  map:
    contacts:
    - [ADFR, PVPR, 1]
    normalize: true
  group: ADF_PVP
  scale: 0.01762
- from: RIR
  to: ADF
  map:
    contacts:
    - [RIR, ADFL, 1]
    - [RIR, ADFR, 4]
    normalize: true
  group: RIR_ADF
  scale: 0.01762
- from: RIR
  to: AIZ
  map:
    contacts:
    - [RIR, AIZL, 12]
    - [RIR, AIZR, 15]
    normalize: true
  group: RIR_AIZ
  scale: 0.01762
- from: RIR
  to: RIA
  map:
    contacts:
    - [RIR, RIAL, 11]
    - [RIR, RIAR, 4]
    normalize: true
  group: RIR_RIA
  scale: 0.01762
- from: RIR
  to: ASH
  map:
    contacts:
    - [RIR, ASHR, 1]
    - [RIR, ASHL, 1]
    normalize: true
  group: RIR_ASH
  scale: 0.01762
- from: RIR
  to: HSN
  map:
    contacts:
    - [RIR, HSNL, 1]
    normalize: true
  group: RIR_HSN
  scale: 0.01762
- from: RIR
  to: AWB
  map:
    contacts:
    - [RIR, AWBR, 1]
    normalize: true
  group: RIR_AWB
  scale: 0.01762
- from: RIR
  to: AFD
  map:
    contacts:
    - [RIR, AFDR, 1]
    normalize: true
  group: RIR_AFD
  scale: 0.01762
- from: RIR
  to: RIG
  map:
    contacts:
    - [RIR, RIGR, 4]
    - [RIR, RIGL, 2]
    normalize: true
  group: RIR_RIG
  scale: 0.01762
- from: RIR
  to: AIM
  map:
    contacts:
    - [RIR, AIMR, 1]
    normalize: true
  group: RIR_AIM
  scale: 0.01762
- from: RIR
  to: URX
  map:
    contacts:
    - [RIR, URXL, 9]
    - [RIR, URXR, 6]
    normalize: true
  group: RIR_URX
  scale: 0.01762
- from: RIR
  to: AUA
  map:
    contacts:
    - [RIR, AUAL, 7]
    normalize: true
  group: RIR_AUA
  scale: 0.01762
- from: RIR
  to: ADA
  map:
    contacts:
    - [RIR, ADAR, 1]
    normalize: true
  group: RIR_ADA
  scale: 0.01762
- from: RIR
  to: PVP
  map:
    contacts:
    - [RIR, PVPR, 1]
    - [RIR, PVPL, 2]
    normalize: true
  group: RIR_PVP
  scale: 0.01762
- from: RIR
  to: RMG
  map:
    contacts:
    - [RIR, RMGR, 1]
    - [RIR, RMGL, 1]
    normalize: true
  group: RIR_RMG
  scale: 0.01762
- from: RIR
  to: BAG
  map:
    contacts:
    - [RIR, BAGR, 1]
    normalize: true
  group: RIR_BAG
  scale: 0.01762
- from: RIR
  to: AVE
  map:
    contacts:
    - [RIR, AVEL, 4]
    normalize: true
  group: RIR_AVE
  scale: 0.01762
- from: RIR
  to: AQR
  map:
    contacts:
    - [RIR, AQR, 2]
    normalize: true
  group: RIR_AQR
  scale: 0.01762
- from: RIR
  to: DVA
  map:
    contacts:
    - [RIR, DVA, 9]
    normalize: true
  group: RIR_DVA
  scale: 0.01762
- from: AUA
  to: AIY
  map:
    contacts:
    - [AUAR, AIYR, 1]
    - [AUAL, AIYL, 1]
    normalize: true
  group: AUA_AIY
  scale: 0.01762
- from: AUA
  to: AIZ
  map:
    contacts:
    - [AUAR, AIZR, 2]
    - [AUAL, AIZL, 2]
    normalize: true
  group: AUA_AIZ
  scale: 0.01762
- from: AUA
  to: AIN
  map:
    contacts:
    - [AUAR, AINR, 1]
    - [AUAR, AINL, 1]
    normalize: true
  group: AUA_AIN
  scale: 0.01762
- from: AUA
  to: RIA
  map:
    contacts:
    - [AUAR, RIAR, 22]
    - [AUAL, RIAL, 21]
    normalize: true
  group: AUA_RIA
  scale: 0.01762
- from: AUA
  to: BAG
  map:
    contacts:
    - [AUAR, BAGL, 1]
    - [AUAL, BAGR, 3]
    normalize: true
  group: AUA_BAG
  scale: 0.01762
- from: AUA
  to: URX
  map:
    contacts:
    - [AUAR, URXR, 5]
    - [AUAL, URXL, 1]
    normalize: true
  group: AUA_URX
  scale: 0.01762
- from: AUA
  to: AVA
  map:
    contacts:
    - [AUAR, AVAR, 3]
    - [AUAL, AVAL, 11]
    normalize: true
  group: AUA_AVA
  scale: 0.01762
- from: AUA
  to: AVE
  map:
    contacts:
    - [AUAR, AVER, 13]
    - [AUAL, AVEL, 9]
    normalize: true
  group: AUA_AVE
  scale: 0.01762
- from: AUA
  to: RIB
  map:
    contacts:
    - [AUAR, RIBR, 31]
    - [AUAL, RIBL, 35]
    normalize: true
  group: AUA_RIB
  scale: 0.01762
- from: AIZ
  to: AWA
  map:
    contacts:
    - [AIZR, AWAR, 1]
    normalize: true
  group: AIZ_AWA
  scale: 0.01762
- from: AIZ
  to: SIAD
  map:
    contacts:
    - [AIZR, SIADR, 1]
    normalize: true
  group: AIZ_SIAD
  scale: 0.01762
- from: AIZ
  to: SMDD
  map:
    contacts:
    - [AIZR, SMDDR, 4]
    normalize: true
  group: AIZ_SMDD
  scale: 0.01762
- from: RIF
  to: CEPV
  map:
    contacts:
    - [RIFR, CEPVR, 2]
    normalize: true
  group: RIF_CEPV
  scale: 0.01762
- from: RIF
  to: AIZ
  map:
    contacts:
    - [RIFR, AIZL, 1]
    normalize: true
  group: RIF_AIZ
  scale: 0.01762
- from: RIF
  to: ASH
  map:
    contacts:
    - [RIFR, ASHR, 6]
    normalize: true
  group: RIF_ASH
  scale: 0.01762
- from: RIF
  to: ADL
  map:
    contacts:
    - [RIFR, ADLR, 1]
    normalize: true
  group: RIF_ADL
  scale: 0.01762
- from: RIF
  to: HSN
  map:
    contacts:
    - [RIFR, HSNL, 2]
    - [RIFR, HSNR, 3]
    normalize: true
  group: RIF_HSN
  scale: 0.01762
- from: RIF
  to: AWB
  map:
    contacts:
    - [RIFR, AWBR, 2]
    normalize: true
  group: RIF_AWB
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
  group: RIF_AVB
  scale: 0.01762
- from: RIF
  to: RIA
  map:
    contacts:
    - [RIFR, RIAR, 1]
    normalize: true
  group: RIF_RIA
  scale: 0.01762
- from: RIF
  to: URX
  map:
    contacts:
    - [RIFR, URXR, 3]
    normalize: true
  group: RIF_URX
  scale: 0.01762
- from: RIF
  to: PVP
  map:
    contacts:
    - [RIFR, PVPR, 6]
    - [RIFL, PVPL, 8]
    normalize: true
  group: RIF_PVP
  scale: 0.01762
- from: RIF
  to: AVF
  map:
    contacts:
    - [RIFR, AVFL, 1]
    normalize: true
  group: RIF_AVF
  scale: 0.01762
- from: RIF
  to: PVC
  map:
    contacts:
    - [RIFR, PVCL, 1]
    - [RIFR, PVCR, 1]
    normalize: true
  group: RIF_PVC
  scale: 0.01762
- from: RIF
  to: AVJ
  map:
    contacts:
    - [RIFR, AVJL, 2]
    - [RIFR, AVJR, 2]
    - [RIFL, AVJR, 8]
    normalize: true
  group: RIF_AVJ
  scale: 0.01762
- from: RIF
  to: RIP
  map:
    contacts:
    - [RIFR, RIPR, 2]
    normalize: true
  group: RIF_RIP
  scale: 0.01762
- from: RIF
  to: RIF
  map:
    contacts:
    - [RIFR, RIFL, 1]
    normalize: true
  group: RIF_RIF
  scale: 0.01762
- from: RIF
  to: RIM
  map:
    contacts:
    - [RIFR, RIMR, 10]
    - [RIFL, RIML, 7]
    normalize: true
  group: RIF_RIM
  scale: 0.01762
- from: RIG
  to: AIB
  map:
    contacts:
    - [RIGR, AIBL, 2]
    - [RIGL, AIBR, 4]
    normalize: true
  group: RIG_AIB
  scale: 0.01762
- from: RIG
  to: AFD
  map:
    contacts:
    - [RIGR, AFDR, 1]
    normalize: true
  group: RIG_AFD
  scale: 0.01762
- from: RIG
  to: RIR
  map:
    contacts:
    - [RIGR, RIR, 5]
    - [RIGL, RIR, 8]
    normalize: true
  group: RIG_RIR
  scale: 0.01762
- from: RIG
  to: AIZ
  map:
    contacts:
    - [RIGR, AIZR, 5]
    - [RIGL, AIZL, 10]
    - [RIGL, AIZR, 2]
    normalize: true
  group: RIG_AIZ
  scale: 0.01762
- from: RIG
  to: URYV
  map:
    contacts:
    - [RIGR, URYVR, 2]
    normalize: true
  group: RIG_URYV
  scale: 0.01762
- from: RIG
  to: OLQV
  map:
    contacts:
    - [RIGR, OLQVR, 2]
    - [RIGL, OLQVL, 2]
    normalize: true
  group: RIG_OLQV
  scale: 0.01762
- from: RIG
  to: RIA
  map:
    contacts:
    - [RIGR, RIAR, 3]
    normalize: true
  group: RIG_RIA
  scale: 0.01762
- from: RIG
  to: BAG
  map:
    contacts:
    - [RIGR, BAGL, 2]
    - [RIGL, BAGR, 3]
    normalize: true
  group: RIG_BAG
  scale: 0.01762
- from: RIG
  to: URX
  map:
    contacts:
    - [RIGR, URXR, 3]
    - [RIGL, URXL, 6]
    normalize: true
  group: RIG_URX
  scale: 0.01762
- from: RIG
  to: AVD
  map:
    contacts:
    - [RIGR, AVDL, 1]
    normalize: true
  group: RIG_AVD
  scale: 0.01762
- from: RIG
  to: AVE
  map:
    contacts:
    - [RIGR, AVER, 4]
    - [RIGL, AVER, 1]
    - [RIGL, AVEL, 7]
    normalize: true
  group: RIG_AVE
  scale: 0.01762
- from: RIG
  to: RIB
  map:
    contacts:
    - [RIGR, RIBR, 2]
    - [RIGL, RIBL, 3]
    normalize: true
  group: RIG_RIB
  scale: 0.01762
- from: RIG
  to: RMH
  map:
    contacts:
    - [RIGR, RMHL, 17]
    - [RIGL, RMHR, 23]
    normalize: true
  group: RIG_RMH
  scale: 0.01762
- from: RIG
  to: ALN
  map:
    contacts:
    - [RIGR, ALNR, 3]
    - [RIGL, ALNL, 6]
    normalize: true
  group: RIG_ALN
  scale: 0.01762
- from: RIG
  to: DVA
  map:
    contacts:
    - [RIGR, DVA, 4]
    - [RIGL, DVA, 1]
    normalize: true
  group: RIG_DVA
  scale: 0.01762
- from: RIG
  to: AVK
  map:
    contacts:
    - [RIGR, AVKL, 21]
    - [RIGR, AVKR, 5]
    - [RIGL, AVKR, 17]
    normalize: true
  group: RIG_AVK
  scale: 0.01762
- from: RIG
  to: PVT
  map:
    contacts:
    - [RIGR, PVT, 5]
    normalize: true
  group: RIG_PVT
  scale: 0.01762
- from: RIG
  to: DVC
  map:
    contacts:
    - [RIGR, DVC, 2]
    normalize: true
  group: RIG_DVC
  scale: 0.01762
- from: AIN
  to: ASG
  map:
    contacts:
    - [AINR, ASGL, 1]
    - [AINL, ASGR, 1]
    normalize: true
  group: AIN_ASG
  scale: 0.01762
- from: AIN
  to: ASE
  map:
    contacts:
    - [AINR, ASER, 3]
    - [AINR, ASEL, 1]
    - [AINL, ASEL, 1]
    normalize: true
  group: AIN_ASE
  scale: 0.01762
- from: AIN
  to: AWC
  map:
    contacts:
    - [AINR, AWCL, 2]
    normalize: true
  group: AIN_AWC
  scale: 0.01762
- from: AIN
  to: AIA
  map:
    contacts:
    - [AINR, AIAL, 2]
    - [AINL, AIAR, 1]
    normalize: true
  group: AIN_AIA
  scale: 0.01762
- from: AIN
  to: RIB
  map:
    contacts:
    - [AINR, RIBL, 8]
    - [AINL, RIBL, 2]
    - [AINL, RIBR, 3]
    normalize: true
  group: AIN_RIB
  scale: 0.01762
- from: AIN
  to: AIB
  map:
    contacts:
    - [AINR, AIBL, 2]
    normalize: true
  group: AIN_AIB
  scale: 0.01762
- from: AIN
  to: CEPD
  map:
    contacts:
    - [AINR, CEPDL, 2]
    normalize: true
  group: AIN_CEPD
  scale: 0.01762
- from: AIN
  to: AFD
  map:
    contacts:
    - [AINR, AFDL, 9]
    - [AINR, AFDR, 3]
    - [AINL, AFDR, 10]
    normalize: true
  group: AIN_AFD
  scale: 0.01762
- from: AIN
  to: AUA
  map:
    contacts:
    - [AINR, AUAR, 2]
    - [AINR, AUAL, 1]
    - [AINL, AUAR, 2]
    normalize: true
  group: AIN_AUA
  scale: 0.01762
- from: AIN
  to: AIN
  map:
    contacts:
    - [AINR, AINR, 1]
    - [AINR, AINL, 1]
    normalize: true
  group: AIN_AIN
  scale: 0.01762
- from: AIN
  to: URX
  map:
    contacts:
    - [AINR, URXL, 2]
    - [AINR, URXR, 2]
    normalize: true
  group: AIN_URX
  scale: 0.01762
- from: AIN
  to: BAG
  map:
    contacts:
    - [AINR, BAGR, 9]
    - [AINL, BAGL, 5]
    normalize: true
  group: AIN_BAG
  scale: 0.01762
- from: AIN
  to: RID
  map:
    contacts:
    - [AINR, RID, 2]
    - [AINL, RID, 2]
    normalize: true
  group: AIN_RID
  scale: 0.01762
- from: AVH
  to: ADL
  map:
    contacts:
    - [AVHR, ADLR, 3]
    normalize: true
  group: AVH_ADL
  scale: 0.01762
- from: AVH
  to: ASK
  map:
    contacts:
    - [AVHR, ASKR, 1]
    normalize: true
  group: AVH_ASK
  scale: 0.01762
- from: AVH
  to: AWB
  map:
    contacts:
    - [AVHR, AWBL, 1]
    - [AVHL, AWBR, 3]
    normalize: true
  group: AVH_AWB
  scale: 0.01762
- from: AVH
  to: RIR
  map:
    contacts:
    - [AVHR, RIR, 8]
    - [AVHL, RIR, 2]
    normalize: true
  group: AVH_RIR
  scale: 0.01762
- from: AVH
  to: RIG
  map:
    contacts:
    - [AVHR, RIGL, 1]
    normalize: true
  group: AVH_RIG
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
  group: AVH_AVB
  scale: 0.01762
- from: AVH
  to: SMBD
  map:
    contacts:
    - [AVHR, SMBDL, 3]
    - [AVHL, SMBDR, 4]
    normalize: true
  group: AVH_SMBD
  scale: 0.01762
- from: AVH
  to: SMBV
  map:
    contacts:
    - [AVHR, SMBVL, 1]
    - [AVHL, SMBVR, 4]
    normalize: true
  group: AVH_SMBV
  scale: 0.01762
- from: AVH
  to: AVH
  map:
    contacts:
    - [AVHR, AVHL, 1]
    - [AVHL, AVHR, 1]
    normalize: true
  group: AVH_AVH
  scale: 0.01762
- from: AVH
  to: AVA
  map:
    contacts:
    - [AVHR, AVAL, 1]
    - [AVHL, AVAR, 1]
    normalize: true
  group: AVH_AVA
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
  group: AVH_AVF
  scale: 0.01762
- from: AVH
  to: AVD
  map:
    contacts:
    - [AVHR, AVDR, 1]
    - [AVHL, AVDL, 1]
    normalize: true
  group: AVH_AVD
  scale: 0.01762
- from: AVH
  to: AVJ
  map:
    contacts:
    - [AVHR, AVJR, 5]
    - [AVHL, AVJL, 4]
    - [AVHL, AVJR, 1]
    normalize: true
  group: AVH_AVJ
  scale: 0.01762
- from: AVH
  to: AQR
  map:
    contacts:
    - [AVHR, AQR, 1]
    normalize: true
  group: AVH_AQR
  scale: 0.01762
- from: AVH
  to: DVA
  map:
    contacts:
    - [AVHR, DVA, 1]
    normalize: true
  group: AVH_DVA
  scale: 0.01762
- from: AVH
  to: PVP
  map:
    contacts:
    - [AVHR, PVPL, 9]
    - [AVHL, PVPR, 2]
    - [AVHL, PVPL, 1]
    normalize: true
  group: AVH_PVP
  scale: 0.01762
- from: AVH
  to: AVG
  map:
    contacts:
    - [AVHR, AVG, 1]
    normalize: true
  group: AVH_AVG
  scale: 0.01762
- from: AVH
  to: MV
  map:
    contacts:
    - [AVHR, MVR09, 1]
    normalize: true
  group: AVH_MV
  scale: 0.5285
- from: RIG
  to: ADF
  map:
    contacts:
    - [RIGL, ADFL, 1]
    normalize: true
  group: RIG_ADF
  scale: 0.01762
- from: RIG
  to: ADL
  map:
    contacts:
    - [RIGL, ADLL, 2]
    normalize: true
  group: RIG_ADL
  scale: 0.01762
- from: RIG
  to: RIH
  map:
    contacts:
    - [RIGL, RIH, 2]
    normalize: true
  group: RIG_RIH
  scale: 0.01762
- from: RIG
  to: RMG
  map:
    contacts:
    - [RIGL, RMGL, 6]
    normalize: true
  group: RIG_RMG
  scale: 0.01762
- from: RIG
  to: PVP
  map:
    contacts:
    - [RIGL, PVPL, 2]
    normalize: true
  group: RIG_PVP
  scale: 0.01762
- from: AVB
  to: AVB
  map:
    contacts:
    - [AVBL, AVBR, 6]
    - [AVBR, AVBL, 2]
    normalize: true
  group: AVB_AVB
  scale: 0.01762
- from: AVB
  to: PVP
  map:
    contacts:
    - [AVBL, PVPR, 3]
    normalize: true
  group: AVB_PVP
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
  group: AVB_AVA
  scale: 0.01762
- from: AVB
  to: AVD
  map:
    contacts:
    - [AVBL, AVDR, 3]
    - [AVBR, AVDL, 4]
    normalize: true
  group: AVB_AVD
  scale: 0.01762
- from: AVB
  to: AVE
  map:
    contacts:
    - [AVBL, AVER, 1]
    - [AVBL, AVEL, 1]
    - [AVBR, AVER, 2]
    normalize: true
  group: AVB_AVE
  scale: 0.01762
- from: AVB
  to: AVJ
  map:
    contacts:
    - [AVBL, AVJR, 1]
    - [AVBR, AVJL, 2]
    normalize: true
  group: AVB_AVJ
  scale: 0.01762
- from: AVB
  to: SDQ
  map:
    contacts:
    - [AVBL, SDQL, 1]
    normalize: true
  group: AVB_SDQ
  scale: 0.01762
- from: AVB
  to: DVA
  map:
    contacts:
    - [AVBL, DVA, 2]
    normalize: true
  group: AVB_DVA
  scale: 0.01762
- from: AVB
  to: PVC
  map:
    contacts:
    - [AVBL, PVCR, 2]
    normalize: true
  group: AVB_PVC
  scale: 0.01762
- from: AVB
  to: PVN
  map:
    contacts:
    - [AVBL, PVNR, 3]
    normalize: true
  group: AVB_PVN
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
  group: AVB_VA
  scale: 0.01762
- from: AVB
  to: AVL
  map:
    contacts:
    - [AVBL, AVL, 1]
    normalize: true
  group: AVB_AVL
  scale: 0.01762
- from: AVB
  to: VB
  map:
    contacts:
    - [AVBL, VB2, 3]
    normalize: true
  group: AVB_VB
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
  group: AVB_DA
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
  group: AVB_AS
  scale: 0.01762
- from: AVB
  to: VC
  map:
    contacts:
    - [AVBL, VC3, 3]
    normalize: true
  group: AVB_VC
  scale: 0.01762
- from: SMBD
  to: AIZ
  map:
    contacts:
    - [SMBDL, AIZL, 1]
    normalize: true
  group: SMBD_AIZ
  scale: 0.01762
- from: SMBD
  to: SMBV
  map:
    contacts:
    - [SMBDL, SMBVL, 2]
    normalize: true
  group: SMBD_SMBV
  scale: 0.01762
- from: SMBD
  to: RIH
  map:
    contacts:
    - [SMBDL, RIH, 2]
    normalize: true
  group: SMBD_RIH
  scale: 0.01762
- from: SMBD
  to: SIAD
  map:
    contacts:
    - [SMBDL, SIADL, 19]
    - [SMBDR, SIADR, 20]
    normalize: true
  group: SMBD_SIAD
  scale: 0.01762
- from: SMBD
  to: ALN
  map:
    contacts:
    - [SMBDL, ALNR, 1]
    - [SMBDR, ALNL, 5]
    normalize: true
  group: SMBD_ALN
  scale: 0.01762
- from: SMBD
  to: SAAV
  map:
    contacts:
    - [SMBDL, SAAVR, 9]
    - [SMBDR, SAAVL, 8]
    normalize: true
  group: SMBD_SAAV
  scale: 0.01762
- from: SMBD
  to: SIAV
  map:
    contacts:
    - [SMBDL, SIAVL, 3]
    - [SMBDR, SIAVR, 1]
    normalize: true
  group: SMBD_SIAV
  scale: 0.01762
- from: SMBD
  to: SDQ
  map:
    contacts:
    - [SMBDL, SDQR, 18]
    - [SMBDR, SDQL, 18]
    normalize: true
  group: SMBD_SDQ
  scale: 0.01762
- from: SMBD
  to: SMDD
  map:
    contacts:
    - [SMBDL, SMDDL, 7]
    - [SMBDR, SMDDR, 4]
    normalize: true
  group: SMBD_SMDD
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
  group: SMBD_MD
  scale: 0.5285
- from: SMBD
  to: RMED
  map:
    contacts:
    - [SMBDL, RMED, 4]
    - [SMBDR, RMED, 25]
    normalize: true
  group: SMBD_RMED
  scale: 0.01762
- from: SMBV
  to: AVH
  map:
    contacts:
    - [SMBVL, AVHR, 1]
    - [SMBVR, AVHL, 2]
    normalize: true
  group: SMBV_AVH
  scale: 0.01762
- from: SMBV
  to: SMBD
  map:
    contacts:
    - [SMBVL, SMBDL, 2]
    - [SMBVR, SMBDR, 2]
    normalize: true
  group: SMBV_SMBD
  scale: 0.01762
- from: SMBV
  to: AVB
  map:
    contacts:
    - [SMBVL, AVBR, 1]
    normalize: true
  group: SMBV_AVB
  scale: 0.01762
- from: SMBV
  to: AIM
  map:
    contacts:
    - [SMBVL, AIML, 1]
    normalize: true
  group: SMBV_AIM
  scale: 0.01762
- from: SMBV
  to: AVF
  map:
    contacts:
    - [SMBVL, AVFL, 1]
    normalize: true
  group: SMBV_AVF
  scale: 0.01762
- from: SMBV
  to: AVJ
  map:
    contacts:
    - [SMBVL, AVJR, 1]
    normalize: true
  group: SMBV_AVJ
  scale: 0.01762
- from: SMBV
  to: PLN
  map:
    contacts:
    - [SMBVL, PLNL, 5]
    - [SMBVR, PLNR, 5]
    normalize: true
  group: SMBV_PLN
  scale: 0.01762
- from: SMBV
  to: SAAD
  map:
    contacts:
    - [SMBVL, SAADL, 16]
    - [SMBVR, SAADR, 12]
    normalize: true
  group: SMBV_SAAD
  scale: 0.01762
- from: SMBV
  to: SIAV
  map:
    contacts:
    - [SMBVL, SIAVL, 1]
    - [SMBVR, SIAVR, 1]
    normalize: true
  group: SMBV_SIAV
  scale: 0.01762
- from: SMBV
  to: PVP
  map:
    contacts:
    - [SMBVL, PVPL, 1]
    normalize: true
  group: SMBV_PVP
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
  group: SMBV_MV
  scale: 0.5285
- from: SMBV
  to: RMEV
  map:
    contacts:
    - [SMBVL, RMEV, 20]
    - [SMBVR, RMEV, 8]
    normalize: true
  group: SMBV_RMEV
  scale: 0.01762
- from: SMBV
  to: RMDV
  map:
    contacts:
    - [SMBVL, RMDVR, 1]
    normalize: true
  group: SMBV_RMDV
  scale: 0.01762
- from: URYV
  to: CEPV
  map:
    contacts:
    - [URYVR, CEPVR, 1]
    - [URYVL, CEPVL, 3]
    normalize: true
  group: URYV_CEPV
  scale: 0.01762
- from: URYV
  to: AVB
  map:
    contacts:
    - [URYVR, AVBL, 5]
    - [URYVL, AVBR, 1]
    normalize: true
  group: URYV_AVB
  scale: 0.01762
- from: URYV
  to: RIA
  map:
    contacts:
    - [URYVR, RIAR, 2]
    - [URYVL, RIAL, 2]
    normalize: true
  group: URYV_RIA
  scale: 0.01762
- from: URYV
  to: SMDV
  map:
    contacts:
    - [URYVR, SMDVL, 11]
    - [URYVL, SMDVR, 13]
    normalize: true
  group: URYV_SMDV
  scale: 0.01762
- from: URYV
  to: ADA
  map:
    contacts:
    - [URYVR, ADAR, 1]
    - [URYVL, ADAL, 1]
    normalize: true
  group: URYV_ADA
  scale: 0.01762
- from: URYV
  to: SMBD
  map:
    contacts:
    - [URYVR, SMBDR, 1]
    normalize: true
  group: URYV_SMBD
  scale: 0.01762
- from: URYV
  to: AVA
  map:
    contacts:
    - [URYVR, AVAL, 2]
    normalize: true
  group: URYV_AVA
  scale: 0.01762
- from: URYV
  to: SIBV
  map:
    contacts:
    - [URYVR, SIBVL, 5]
    - [URYVL, SIBVL, 1]
    - [URYVL, SIBVR, 4]
    normalize: true
  group: URYV_SIBV
  scale: 0.01762
- from: URYV
  to: RIB
  map:
    contacts:
    - [URYVR, RIBR, 19]
    - [URYVL, RIBL, 9]
    normalize: true
  group: URYV_RIB
  scale: 0.01762
- from: URYV
  to: AVE
  map:
    contacts:
    - [URYVR, AVEL, 26]
    - [URYVL, AVER, 23]
    normalize: true
  group: URYV_AVE
  scale: 0.01762
- from: URYV
  to: RMDD
  map:
    contacts:
    - [URYVR, RMDDR, 32]
    - [URYVL, RMDDL, 23]
    normalize: true
  group: URYV_RMDD
  scale: 0.01762
- from: URYV
  to: RMDV
  map:
    contacts:
    - [URYVR, RMDVL, 19]
    - [URYVL, RMDVR, 17]
    normalize: true
  group: URYV_RMDV
  scale: 0.01762
- from: URYV
  to: AVL
  map:
    contacts:
    - [URYVR, AVL, 5]
    normalize: true
  group: URYV_AVL
  scale: 0.01762
- from: URYV
  to: RMD
  map:
    contacts:
    - [URYVR, RMDL, 2]
    normalize: true
  group: URYV_RMD
  scale: 0.01762
- from: URYV
  to: SIBD
  map:
    contacts:
    - [URYVR, SIBDR, 4]
    normalize: true
  group: URYV_SIBD
  scale: 0.01762
- from: URYV
  to: IL1V
  map:
    contacts:
    - [URYVR, IL1VR, 3]
    - [URYVL, IL1VL, 1]
    normalize: true
  group: URYV_IL1V
  scale: 0.01762
- from: OLQV
  to: RIH
  map:
    contacts:
    - [OLQVR, RIH, 18]
    normalize: true
  group: OLQV_RIH
  scale: 0.01762
- from: OLQV
  to: RIC
  map:
    contacts:
    - [OLQVR, RICR, 3]
    - [OLQVL, RICL, 4]
    normalize: true
  group: OLQV_RIC
  scale: 0.01762
- from: OLQV
  to: RIP
  map:
    contacts:
    - [OLQVR, RIPR, 18]
    normalize: true
  group: OLQV_RIP
  scale: 0.01762
- from: OLQV
  to: RMDV
  map:
    contacts:
    - [OLQVR, RMDVL, 18]
    - [OLQVL, RMDVR, 14]
    normalize: true
  group: OLQV_RMDV
  scale: 0.01762
- from: OLQV
  to: RMH
  map:
    contacts:
    - [OLQVR, RMHR, 1]
    - [OLQVL, RMHL, 2]
    normalize: true
  group: OLQV_RMH
  scale: 0.01762
- from: OLQV
  to: RME
  map:
    contacts:
    - [OLQVR, RMER, 2]
    normalize: true
  group: OLQV_RME
  scale: 0.01762
- from: OLQV
  to: SIBD
  map:
    contacts:
    - [OLQVR, SIBDR, 18]
    - [OLQVL, SIBDL, 13]
    normalize: true
  group: OLQV_SIBD
  scale: 0.01762
- from: OLQV
  to: IL1V
  map:
    contacts:
    - [OLQVR, IL1VR, 2]
    normalize: true
  group: OLQV_IL1V
  scale: 0.01762
- from: AIM
  to: CEPV
  map:
    contacts:
    - [AIMR, CEPVR, 1]
    normalize: true
  group: AIM_CEPV
  scale: 0.01762
- from: AIM
  to: ASG
  map:
    contacts:
    - [AIMR, ASGR, 6]
    - [AIML, ASGL, 8]
    normalize: true
  group: AIM_ASG
  scale: 0.01762
- from: AIM
  to: AIA
  map:
    contacts:
    - [AIMR, AIAR, 10]
    - [AIML, AIAL, 11]
    normalize: true
  group: AIM_AIA
  scale: 0.01762
- from: AIM
  to: ASK
  map:
    contacts:
    - [AIMR, ASKR, 4]
    - [AIML, ASKL, 7]
    normalize: true
  group: AIM_ASK
  scale: 0.01762
- from: AIM
  to: ALA
  map:
    contacts:
    - [AIMR, ALA, 2]
    normalize: true
  group: AIM_ALA
  scale: 0.01762
- from: AIM
  to: HSN
  map:
    contacts:
    - [AIMR, HSNL, 3]
    - [AIMR, HSNR, 3]
    normalize: true
  group: AIM_HSN
  scale: 0.01762
- from: AIM
  to: ASJ
  map:
    contacts:
    - [AIMR, ASJR, 4]
    - [AIML, ASJL, 2]
    normalize: true
  group: AIM_ASJ
  scale: 0.01762
- from: AIM
  to: ADF
  map:
    contacts:
    - [AIMR, ADFR, 2]
    normalize: true
  group: AIM_ADF
  scale: 0.01762
- from: AIM
  to: RIF
  map:
    contacts:
    - [AIMR, RIFR, 3]
    - [AIML, RIFL, 2]
    normalize: true
  group: AIM_RIF
  scale: 0.01762
- from: AIM
  to: AVH
  map:
    contacts:
    - [AIMR, AVHR, 2]
    - [AIML, AVHR, 1]
    - [AIML, AVHL, 2]
    normalize: true
  group: AIM_AVH
  scale: 0.01762
- from: AIM
  to: AIM
  map:
    contacts:
    - [AIMR, AIMR, 1]
    normalize: true
  group: AIM_AIM
  scale: 0.01762
- from: AIM
  to: URX
  map:
    contacts:
    - [AIMR, URXR, 5]
    - [AIML, URXL, 1]
    normalize: true
  group: AIM_URX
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
  group: AIM_AVF
  scale: 0.01762
- from: AIM
  to: AVD
  map:
    contacts:
    - [AIMR, AVDR, 2]
    - [AIML, AVDL, 1]
    normalize: true
  group: AIM_AVD
  scale: 0.01762
- from: AIM
  to: AVA
  map:
    contacts:
    - [AIMR, AVAR, 1]
    normalize: true
  group: AIM_AVA
  scale: 0.01762
- from: AIM
  to: RMG
  map:
    contacts:
    - [AIMR, RMGR, 4]
    - [AIML, RMGL, 3]
    normalize: true
  group: AIM_RMG
  scale: 0.01762
- from: AIM
  to: AVJ
  map:
    contacts:
    - [AIMR, AVJR, 1]
    - [AIML, AVJL, 1]
    normalize: true
  group: AIM_AVJ
  scale: 0.01762
- from: AIM
  to: RMD
  map:
    contacts:
    - [AIMR, RMDR, 1]
    normalize: true
  group: AIM_RMD
  scale: 0.01762
- from: AIM
  to: BDU
  map:
    contacts:
    - [AIMR, BDUR, 2]
    normalize: true
  group: AIM_BDU
  scale: 0.01762
- from: AIM
  to: PVN
  map:
    contacts:
    - [AIMR, PVNR, 1]
    normalize: true
  group: AIM_PVN
  scale: 0.01762
- from: AIM
  to: OLQD
  map:
    contacts:
    - [AIMR, OLQDR, 1]
    normalize: true
  group: AIM_OLQD
  scale: 0.01762
- from: RIA
  to: CEPV
  map:
    contacts:
    - [RIAR, CEPVR, 1]
    - [RIAR, CEPVL, 1]
    normalize: true
  group: RIA_CEPV
  scale: 0.01762
- from: RIA
  to: ADF
  map:
    contacts:
    - [RIAR, ADFR, 2]
    normalize: true
  group: RIA_ADF
  scale: 0.01762
- from: RIA
  to: AUA
  map:
    contacts:
    - [RIAR, AUAR, 2]
    normalize: true
  group: RIA_AUA
  scale: 0.01762
- from: RIA
  to: SMBV
  map:
    contacts:
    - [RIAR, SMBVR, 2]
    normalize: true
  group: RIA_SMBV
  scale: 0.01762
- from: RIA
  to: IL1
  map:
    contacts:
    - [RIAR, IL1R, 2]
    normalize: true
  group: RIA_IL1
  scale: 0.01762
- from: RIA
  to: MV
  map:
    contacts:
    - [RIAR, MVL06, 2]
    normalize: true
  group: RIA_MV
  scale: 0.5285
- from: AVB
  to: AIB
  map:
    contacts:
    - [AVBR, AIBR, 1]
    normalize: true
  group: AVB_AIB
  scale: 0.01762
- from: AVB
  to: HSN
  map:
    contacts:
    - [AVBR, HSNR, 1]
    normalize: true
  group: AVB_HSN
  scale: 0.01762
- from: AVB
  to: VD
  map:
    contacts:
    - [AVBR, VD3, 2]
    normalize: true
  group: AVB_VD
  scale: 0.01762
- from: AVB
  to: MV
  map:
    contacts:
    - [AVBR, MVL16, 1]
    - [AVBR, MVR16, 1]
    normalize: true
  group: AVB_MV
  scale: 0.5285
- from: IL2
  to: OLQV
  map:
    contacts:
    - [IL2R, OLQVR, 26]
    - [IL2L, OLQVL, 19]
    normalize: true
  group: IL2_OLQV
  scale: 0.01762
- from: IL2
  to: OLL
  map:
    contacts:
    - [IL2R, OLLR, 5]
    normalize: true
  group: IL2_OLL
  scale: 0.01762
- from: IL2
  to: URX
  map:
    contacts:
    - [IL2R, URXR, 1]
    - [IL2L, URXL, 3]
    normalize: true
  group: IL2_URX
  scale: 0.01762
- from: IL2
  to: RIH
  map:
    contacts:
    - [IL2R, RIH, 19]
    - [IL2L, RIH, 25]
    normalize: true
  group: IL2_RIH
  scale: 0.01762
- from: IL2
  to: RMG
  map:
    contacts:
    - [IL2R, RMGR, 1]
    normalize: true
  group: IL2_RMG
  scale: 0.01762
- from: IL2
  to: AVE
  map:
    contacts:
    - [IL2R, AVER, 2]
    - [IL2L, AVEL, 2]
    normalize: true
  group: IL2_AVE
  scale: 0.01762
- from: IL2
  to: URB
  map:
    contacts:
    - [IL2R, URBR, 3]
    normalize: true
  group: IL2_URB
  scale: 0.01762
- from: IL2
  to: URAV
  map:
    contacts:
    - [IL2R, URAVR, 1]
    - [IL2L, URAVL, 2]
    normalize: true
  group: IL2_URAV
  scale: 0.01762
- from: IL2
  to: ADE
  map:
    contacts:
    - [IL2R, ADER, 5]
    - [IL2L, ADEL, 6]
    normalize: true
  group: IL2_ADE
  scale: 0.01762
- from: IL2
  to: RMD
  map:
    contacts:
    - [IL2R, RMDL, 3]
    - [IL2L, RMDR, 3]
    normalize: true
  group: IL2_RMD
  scale: 0.01762
- from: IL2
  to: IL1
  map:
    contacts:
    - [IL2R, IL1R, 2]
    - [IL2L, IL1L, 6]
    normalize: true
  group: IL2_IL1
  scale: 0.01762
- from: IL2
  to: RME
  map:
    contacts:
    - [IL2R, RMEL, 5]
    - [IL2L, RMER, 10]
    normalize: true
  group: IL2_RME
  scale: 0.01762
- from: IL2
  to: RMEV
  map:
    contacts:
    - [IL2R, RMEV, 2]
    - [IL2L, RMEV, 5]
    normalize: true
  group: IL2_RMEV
  scale: 0.01762
- from: IL2
  to: OLQD
  map:
    contacts:
    - [IL2R, OLQDR, 10]
    - [IL2L, OLQDL, 20]
    normalize: true
  group: IL2_OLQD
  scale: 0.01762
- from: IL2
  to: URAD
  map:
    contacts:
    - [IL2R, URADR, 2]
    normalize: true
  group: IL2_URAD
  scale: 0.01762
- from: OLL
  to: CEPV
  map:
    contacts:
    - [OLLR, CEPVR, 16]
    - [OLLL, CEPVL, 14]
    normalize: true
  group: OLL_CEPV
  scale: 0.01762
- from: OLL
  to: IL2
  map:
    contacts:
    - [OLLR, IL2R, 1]
    normalize: true
  group: OLL_IL2
  scale: 0.01762
- from: OLL
  to: OLL
  map:
    contacts:
    - [OLLR, OLLR, 4]
    - [OLLL, OLLL, 4]
    normalize: true
  group: OLL_OLL
  scale: 0.01762
- from: OLL
  to: SMDV
  map:
    contacts:
    - [OLLR, SMDVL, 11]
    - [OLLR, SMDVR, 4]
    - [OLLL, SMDVR, 10]
    normalize: true
  group: OLL_SMDV
  scale: 0.01762
- from: OLL
  to: RIB
  map:
    contacts:
    - [OLLR, RIBR, 21]
    - [OLLL, RIBL, 24]
    normalize: true
  group: OLL_RIB
  scale: 0.01762
- from: OLL
  to: AVE
  map:
    contacts:
    - [OLLR, AVEL, 39]
    - [OLLL, AVER, 53]
    normalize: true
  group: OLL_AVE
  scale: 0.01762
- from: OLL
  to: CEPD
  map:
    contacts:
    - [OLLR, CEPDR, 4]
    - [OLLL, CEPDL, 5]
    normalize: true
  group: OLL_CEPD
  scale: 0.01762
- from: OLL
  to: RMD
  map:
    contacts:
    - [OLLR, RMDR, 2]
    - [OLLR, RMDL, 9]
    - [OLLL, RMDL, 6]
    normalize: true
  group: OLL_RMD
  scale: 0.01762
- from: OLL
  to: RMDD
  map:
    contacts:
    - [OLLR, RMDDR, 26]
    - [OLLL, RMDDL, 22]
    normalize: true
  group: OLL_RMDD
  scale: 0.01762
- from: OLL
  to: ADE
  map:
    contacts:
    - [OLLR, ADER, 2]
    - [OLLL, ADEL, 5]
    normalize: true
  group: OLL_ADE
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
  group: OLL_SMDD
  scale: 0.01762
- from: OLL
  to: RIS
  map:
    contacts:
    - [OLLR, RIS, 2]
    normalize: true
  group: OLL_RIS
  scale: 0.01762
- from: OLL
  to: RME
  map:
    contacts:
    - [OLLR, RMER, 3]
    - [OLLL, RMEL, 5]
    normalize: true
  group: OLL_RME
  scale: 0.01762
- from: OLL
  to: RMED
  map:
    contacts:
    - [OLLR, RMED, 1]
    normalize: true
  group: OLL_RMED
  scale: 0.01762
- from: OLL
  to: OLQD
  map:
    contacts:
    - [OLLR, OLQDR, 1]
    normalize: true
  group: OLL_OLQD
  scale: 0.01762
- from: OLL
  to: IL1D
  map:
    contacts:
    - [OLLR, IL1DR, 1]
    normalize: true
  group: OLL_IL1D
  scale: 0.01762
- from: OLL
  to: IL1V
  map:
    contacts:
    - [OLLR, IL1VR, 2]
    - [OLLL, IL1VL, 3]
    normalize: true
  group: OLL_IL1V
  scale: 0.01762
- from: OLL
  to: RMDV
  map:
    contacts:
    - [OLLR, RMDVR, 6]
    - [OLLL, RMDVL, 3]
    normalize: true
  group: OLL_RMDV
  scale: 0.01762
- from: ADL
  to: ASG
  map:
    contacts:
    - [ADLL, ASGL, 2]
    normalize: true
  group: ADL_ASG
  scale: 0.01762
- from: ADL
  to: RIA
  map:
    contacts:
    - [ADLL, RIAL, 1]
    normalize: true
  group: ADL_RIA
  scale: 0.01762
- from: ADL
  to: ALA
  map:
    contacts:
    - [ADLL, ALA, 5]
    normalize: true
  group: ADL_ALA
  scale: 0.01762
- from: ADL
  to: AWA
  map:
    contacts:
    - [ADLL, AWAL, 1]
    normalize: true
  group: ADL_AWA
  scale: 0.01762
- from: ADL
  to: AWB
  map:
    contacts:
    - [ADLL, AWBL, 3]
    normalize: true
  group: ADL_AWB
  scale: 0.01762
- from: ADL
  to: RIR
  map:
    contacts:
    - [ADLL, RIR, 1]
    normalize: true
  group: ADL_RIR
  scale: 0.01762
- from: ADL
  to: RIG
  map:
    contacts:
    - [ADLL, RIGL, 1]
    normalize: true
  group: ADL_RIG
  scale: 0.01762
- from: URX
  to: ASI
  map:
    contacts:
    - [URXL, ASIL, 1]
    normalize: true
  group: URX_ASI
  scale: 0.01762
- from: URX
  to: ADF
  map:
    contacts:
    - [URXL, ADFL, 1]
    - [URXR, ADFR, 4]
    normalize: true
  group: URX_ADF
  scale: 0.01762
- from: URX
  to: AIZ
  map:
    contacts:
    - [URXL, AIZL, 1]
    normalize: true
  group: URX_AIZ
  scale: 0.01762
- from: URX
  to: RIA
  map:
    contacts:
    - [URXL, RIAL, 15]
    - [URXR, RIAR, 20]
    normalize: true
  group: URX_RIA
  scale: 0.01762
- from: URX
  to: CEPD
  map:
    contacts:
    - [URXL, CEPDL, 1]
    - [URXR, CEPDR, 1]
    normalize: true
  group: URX_CEPD
  scale: 0.01762
- from: URX
  to: HSN
  map:
    contacts:
    - [URXL, HSNR, 1]
    normalize: true
  group: URX_HSN
  scale: 0.01762
- from: URX
  to: ASH
  map:
    contacts:
    - [URXL, ASHL, 1]
    normalize: true
  group: URX_ASH
  scale: 0.01762
- from: URX
  to: ADA
  map:
    contacts:
    - [URXL, ADAL, 6]
    - [URXR, ADAR, 1]
    normalize: true
  group: URX_ADA
  scale: 0.01762
- from: URX
  to: RIR
  map:
    contacts:
    - [URXL, RIR, 1]
    - [URXR, RIR, 4]
    normalize: true
  group: URX_RIR
  scale: 0.01762
- from: URX
  to: RIG
  map:
    contacts:
    - [URXL, RIGL, 6]
    - [URXR, RIGR, 7]
    normalize: true
  group: URX_RIG
  scale: 0.01762
- from: URX
  to: AVB
  map:
    contacts:
    - [URXL, AVBL, 4]
    - [URXR, AVBL, 2]
    - [URXR, AVBR, 3]
    normalize: true
  group: URX_AVB
  scale: 0.01762
- from: URX
  to: URX
  map:
    contacts:
    - [URXL, URXL, 3]
    normalize: true
  group: URX_URX
  scale: 0.01762
- from: URX
  to: AUA
  map:
    contacts:
    - [URXL, AUAL, 14]
    - [URXR, AUAR, 21]
    normalize: true
  group: URX_AUA
  scale: 0.01762
- from: URX
  to: AVA
  map:
    contacts:
    - [URXL, AVAL, 1]
    - [URXR, AVAR, 2]
    normalize: true
  group: URX_AVA
  scale: 0.01762
- from: URX
  to: IL2
  map:
    contacts:
    - [URXL, IL2L, 1]
    normalize: true
  group: URX_IL2
  scale: 0.01762
- from: URX
  to: AIM
  map:
    contacts:
    - [URXL, AIML, 2]
    - [URXR, AIMR, 3]
    normalize: true
  group: URX_AIM
  scale: 0.01762
- from: URX
  to: AVD
  map:
    contacts:
    - [URXL, AVDR, 1]
    normalize: true
  group: URX_AVD
  scale: 0.01762
- from: URX
  to: OLQV
  map:
    contacts:
    - [URXL, OLQVL, 2]
    - [URXR, OLQVR, 2]
    normalize: true
  group: URX_OLQV
  scale: 0.01762
- from: URX
  to: AVJ
  map:
    contacts:
    - [URXL, AVJR, 4]
    normalize: true
  group: URX_AVJ
  scale: 0.01762
- from: URX
  to: RIC
  map:
    contacts:
    - [URXL, RICL, 8]
    - [URXR, RICR, 3]
    normalize: true
  group: URX_RIC
  scale: 0.01762
- from: URX
  to: BAG
  map:
    contacts:
    - [URXL, BAGR, 2]
    normalize: true
  group: URX_BAG
  scale: 0.01762
- from: URX
  to: AVE
  map:
    contacts:
    - [URXL, AVEL, 9]
    - [URXR, AVER, 2]
    normalize: true
  group: URX_AVE
  scale: 0.01762
- from: URX
  to: RID
  map:
    contacts:
    - [URXL, RID, 1]
    normalize: true
  group: URX_RID
  scale: 0.01762
- from: URX
  to: IL1D
  map:
    contacts:
    - [URXL, IL1DL, 2]
    normalize: true
  group: URX_IL1D
  scale: 0.01762
- from: URX
  to: RMG
  map:
    contacts:
    - [URXL, RMGL, 5]
    - [URXR, RMGR, 6]
    normalize: true
  group: URX_RMG
  scale: 0.01762
- from: AUA
  to: ADF
  map:
    contacts:
    - [AUAL, ADFL, 1]
    normalize: true
  group: AUA_ADF
  scale: 0.01762
- from: AUA
  to: AIB
  map:
    contacts:
    - [AUAL, AIBR, 1]
    normalize: true
  group: AUA_AIB
  scale: 0.01762
- from: AUA
  to: AVD
  map:
    contacts:
    - [AUAL, AVDR, 2]
    normalize: true
  group: AUA_AVD
  scale: 0.01762
- from: AUA
  to: DVA
  map:
    contacts:
    - [AUAL, DVA, 2]
    normalize: true
  group: AUA_DVA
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
  group: RIV_RIA
  scale: 0.01762
- from: RIV
  to: SMDV
  map:
    contacts:
    - [RIVL, SMDVL, 2]
    - [RIVR, SMDVR, 3]
    normalize: true
  group: RIV_SMDV
  scale: 0.01762
- from: RIV
  to: RIV
  map:
    contacts:
    - [RIVL, RIVR, 1]
    - [RIVR, RIVL, 8]
    normalize: true
  group: RIV_RIV
  scale: 0.01762
- from: RIV
  to: SIAV
  map:
    contacts:
    - [RIVL, SIAVR, 5]
    - [RIVR, SIAVL, 5]
    normalize: true
  group: RIV_SIAV
  scale: 0.01762
- from: RIV
  to: SMDD
  map:
    contacts:
    - [RIVL, SMDDR, 8]
    - [RIVR, SMDDL, 6]
    normalize: true
  group: RIV_SMDD
  scale: 0.01762
- from: RIV
  to: SAAD
  map:
    contacts:
    - [RIVL, SAADR, 11]
    - [RIVR, SAADL, 12]
    normalize: true
  group: RIV_SAAD
  scale: 0.01762
- from: RIV
  to: RMDV
  map:
    contacts:
    - [RIVL, RMDVL, 5]
    - [RIVR, RMDVR, 1]
    normalize: true
  group: RIV_RMDV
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
  group: RIV_MV
  scale: 0.5285
- from: RIV
  to: RMD
  map:
    contacts:
    - [RIVL, RMDL, 4]
    - [RIVR, RMDR, 4]
    normalize: true
  group: RIV_RMD
  scale: 0.01762
- from: SMDV
  to: CEPV
  map:
    contacts:
    - [SMDVL, CEPVR, 1]
    - [SMDVR, CEPVL, 1]
    normalize: true
  group: SMDV_CEPV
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
  group: SMDV_RIA
  scale: 0.01762
- from: SMDV
  to: RIV
  map:
    contacts:
    - [SMDVL, RIVL, 6]
    - [SMDVR, RIVR, 1]
    normalize: true
  group: SMDV_RIV
  scale: 0.01762
- from: SMDV
  to: IL2
  map:
    contacts:
    - [SMDVL, IL2L, 1]
    normalize: true
  group: SMDV_IL2
  scale: 0.01762
- from: SMDV
  to: SIBV
  map:
    contacts:
    - [SMDVL, SIBVL, 30]
    - [SMDVR, SIBVR, 30]
    normalize: true
  group: SMDV_SIBV
  scale: 0.01762
- from: SMDV
  to: RIB
  map:
    contacts:
    - [SMDVL, RIBR, 1]
    normalize: true
  group: SMDV_RIB
  scale: 0.01762
- from: SMDV
  to: SIAV
  map:
    contacts:
    - [SMDVL, SIAVR, 30]
    - [SMDVR, SIAVL, 30]
    normalize: true
  group: SMDV_SIAV
  scale: 0.01762
- from: SMDV
  to: ALN
  map:
    contacts:
    - [SMDVL, ALNL, 2]
    - [SMDVL, ALNR, 6]
    normalize: true
  group: SMDV_ALN
  scale: 0.01762
- from: SMDV
  to: RMDD
  map:
    contacts:
    - [SMDVL, RMDDR, 3]
    - [SMDVR, RMDDL, 3]
    normalize: true
  group: SMDV_RMDD
  scale: 0.01762
- from: SMDV
  to: SIAD
  map:
    contacts:
    - [SMDVL, SIADR, 1]
    normalize: true
  group: SMDV_SIAD
  scale: 0.01762
- from: SMDV
  to: SMDD
  map:
    contacts:
    - [SMDVL, SMDDR, 22]
    - [SMDVR, SMDDL, 14]
    normalize: true
  group: SMDV_SMDD
  scale: 0.01762
- from: SMDV
  to: PLN
  map:
    contacts:
    - [SMDVL, PLNL, 6]
    - [SMDVR, PLNL, 6]
    normalize: true
  group: SMDV_PLN
  scale: 0.01762
- from: SMDV
  to: PVR
  map:
    contacts:
    - [SMDVL, PVR, 1]
    normalize: true
  group: SMDV_PVR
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
  group: SMDV_MV
  scale: 0.5285
- from: SMDV
  to: SMDV
  map:
    contacts:
    - [SMDVL, SMDVR, 2]
    - [SMDVR, SMDVL, 1]
    normalize: true
  group: SMDV_SMDV
  scale: 0.01762
- from: SMDV
  to: MD
  map:
    contacts:
    - [SMDVL, MDL01, 3]
    - [SMDVL, MDL02, 3]
    normalize: true
  group: SMDV_MD
  scale: 0.5285
- from: BAG
  to: CEPV
  map:
    contacts:
    - [BAGL, CEPVR, 2]
    normalize: true
  group: BAG_CEPV
  scale: 0.01762
- from: BAG
  to: AIB
  map:
    contacts:
    - [BAGL, AIBL, 2]
    normalize: true
  group: BAG_AIB
  scale: 0.01762
- from: BAG
  to: ADF
  map:
    contacts:
    - [BAGL, ADFR, 1]
    normalize: true
  group: BAG_ADF
  scale: 0.01762
- from: BAG
  to: AUA
  map:
    contacts:
    - [BAGL, AUAR, 2]
    normalize: true
  group: BAG_AUA
  scale: 0.01762
- from: BAG
  to: AIZ
  map:
    contacts:
    - [BAGL, AIZR, 2]
    normalize: true
  group: BAG_AIZ
  scale: 0.01762
- from: BAG
  to: RIG
  map:
    contacts:
    - [BAGL, RIGR, 7]
    - [BAGL, RIGL, 3]
    - [BAGR, RIGL, 10]
    normalize: true
  group: BAG_RIG
  scale: 0.01762
- from: BAG
  to: RIA
  map:
    contacts:
    - [BAGL, RIAR, 18]
    - [BAGR, RIAL, 18]
    normalize: true
  group: BAG_RIA
  scale: 0.01762
- from: BAG
  to: URX
  map:
    contacts:
    - [BAGL, URXR, 1]
    normalize: true
  group: BAG_URX
  scale: 0.01762
- from: BAG
  to: AVA
  map:
    contacts:
    - [BAGL, AVAR, 3]
    - [BAGR, AVAL, 4]
    normalize: true
  group: BAG_AVA
  scale: 0.01762
- from: BAG
  to: AVE
  map:
    contacts:
    - [BAGL, AVER, 7]
    - [BAGL, AVEL, 2]
    - [BAGR, AVEL, 8]
    normalize: true
  group: BAG_AVE
  scale: 0.01762
- from: BAG
  to: RIP
  map:
    contacts:
    - [BAGL, RIPR, 1]
    normalize: true
  group: BAG_RIP
  scale: 0.01762
- from: BAG
  to: BAG
  map:
    contacts:
    - [BAGL, BAGR, 1]
    - [BAGR, BAGL, 3]
    normalize: true
  group: BAG_BAG
  scale: 0.01762
- from: BAG
  to: AIN
  map:
    contacts:
    - [BAGL, AINL, 1]
    normalize: true
  group: BAG_AIN
  scale: 0.01762
- from: BAG
  to: RIB
  map:
    contacts:
    - [BAGL, RIBR, 19]
    - [BAGR, RIBL, 22]
    - [BAGR, RIBR, 1]
    normalize: true
  group: BAG_RIB
  scale: 0.01762
- from: BAG
  to: RID
  map:
    contacts:
    - [BAGL, RID, 3]
    normalize: true
  group: BAG_RID
  scale: 0.01762
- from: BAG
  to: URAV
  map:
    contacts:
    - [BAGL, URAVR, 1]
    normalize: true
  group: BAG_URAV
  scale: 0.01762
- from: BAG
  to: RIV
  map:
    contacts:
    - [BAGL, RIVR, 2]
    normalize: true
  group: BAG_RIV
  scale: 0.01762
- from: URX
  to: ADL
  map:
    contacts:
    - [URXR, ADLR, 3]
    normalize: true
  group: URX_ADL
  scale: 0.01762
- from: URX
  to: AWB
  map:
    contacts:
    - [URXR, AWBR, 2]
    normalize: true
  group: URX_AWB
  scale: 0.01762
- from: URX
  to: RIF
  map:
    contacts:
    - [URXR, RIFR, 3]
    normalize: true
  group: URX_RIF
  scale: 0.01762
- from: URX
  to: SMBV
  map:
    contacts:
    - [URXR, SMBVR, 7]
    normalize: true
  group: URX_SMBV
  scale: 0.01762
- from: URX
  to: URB
  map:
    contacts:
    - [URXR, URBR, 8]
    normalize: true
  group: URX_URB
  scale: 0.01762
- from: URX
  to: RIP
  map:
    contacts:
    - [URXR, RIPR, 10]
    normalize: true
  group: URX_RIP
  scale: 0.01762
- from: URX
  to: ALM
  map:
    contacts:
    - [URXR, ALMR, 1]
    normalize: true
  group: URX_ALM
  scale: 0.01762
- from: URX
  to: RMDD
  map:
    contacts:
    - [URXR, RMDDL, 2]
    normalize: true
  group: URX_RMDD
  scale: 0.01762
- from: URX
  to: RMD
  map:
    contacts:
    - [URXR, RMDR, 8]
    normalize: true
  group: URX_RMD
  scale: 0.01762
- from: URX
  to: SIAD
  map:
    contacts:
    - [URXR, SIADL, 2]
    normalize: true
  group: URX_SIAD
  scale: 0.01762
- from: URX
  to: SIAV
  map:
    contacts:
    - [URXR, SIAVR, 4]
    normalize: true
  group: URX_SIAV
  scale: 0.01762
- from: RIH
  to: RIP
  map:
    contacts:
    - [RIH, RIPL, 18]
    - [RIH, RIPR, 7]
    normalize: true
  group: RIH_RIP
  scale: 0.01762
- from: RIH
  to: CEPV
  map:
    contacts:
    - [RIH, CEPVR, 6]
    - [RIH, CEPVL, 3]
    normalize: true
  group: RIH_CEPV
  scale: 0.01762
- from: RIH
  to: AIY
  map:
    contacts:
    - [RIH, AIYL, 3]
    - [RIH, AIYR, 4]
    normalize: true
  group: RIH_AIY
  scale: 0.01762
- from: RIH
  to: AIZ
  map:
    contacts:
    - [RIH, AIZL, 12]
    - [RIH, AIZR, 19]
    normalize: true
  group: RIH_AIZ
  scale: 0.01762
- from: RIH
  to: RIB
  map:
    contacts:
    - [RIH, RIBL, 18]
    - [RIH, RIBR, 15]
    normalize: true
  group: RIH_RIB
  scale: 0.01762
- from: RIH
  to: RIA
  map:
    contacts:
    - [RIH, RIAL, 34]
    - [RIH, RIAR, 36]
    normalize: true
  group: RIH_RIA
  scale: 0.01762
- from: RIH
  to: CEPD
  map:
    contacts:
    - [RIH, CEPDL, 6]
    normalize: true
  group: RIH_CEPD
  scale: 0.01762
- from: RIH
  to: ADF
  map:
    contacts:
    - [RIH, ADFR, 3]
    normalize: true
  group: RIH_ADF
  scale: 0.01762
- from: RIH
  to: AUA
  map:
    contacts:
    - [RIH, AUAR, 2]
    normalize: true
  group: RIH_AUA
  scale: 0.01762
- from: RIH
  to: URYV
  map:
    contacts:
    - [RIH, URYVR, 4]
    normalize: true
  group: RIH_URYV
  scale: 0.01762
- from: RIH
  to: OLQV
  map:
    contacts:
    - [RIH, OLQVR, 7]
    - [RIH, OLQVL, 13]
    normalize: true
  group: RIH_OLQV
  scale: 0.01762
- from: RIH
  to: IL2
  map:
    contacts:
    - [RIH, IL2R, 3]
    - [RIH, IL2L, 2]
    normalize: true
  group: RIH_IL2
  scale: 0.01762
- from: RIH
  to: BAG
  map:
    contacts:
    - [RIH, BAGL, 2]
    - [RIH, BAGR, 5]
    normalize: true
  group: RIH_BAG
  scale: 0.01762
- from: RIH
  to: URAV
  map:
    contacts:
    - [RIH, URAVR, 1]
    normalize: true
  group: RIH_URAV
  scale: 0.01762
- from: RIH
  to: RME
  map:
    contacts:
    - [RIH, RMER, 6]
    normalize: true
  group: RIH_RME
  scale: 0.01762
- from: RIH
  to: OLQD
  map:
    contacts:
    - [RIH, OLQDL, 11]
    - [RIH, OLQDR, 7]
    normalize: true
  group: RIH_OLQD
  scale: 0.01762
- from: RIH
  to: RMEV
  map:
    contacts:
    - [RIH, RMEV, 10]
    normalize: true
  group: RIH_RMEV
  scale: 0.01762
- from: RIH
  to: IL2V
  map:
    contacts:
    - [RIH, IL2VL, 4]
    - [RIH, IL2VR, 5]
    normalize: true
  group: RIH_IL2V
  scale: 0.01762
- from: ADA
  to: ASH
  map:
    contacts:
    - [ADAR, ASHR, 2]
    normalize: true
  group: ADA_ASH
  scale: 0.01762
- from: ADA
  to: RIF
  map:
    contacts:
    - [ADAR, RIFR, 1]
    normalize: true
  group: ADA_RIF
  scale: 0.01762
- from: ADA
  to: RIV
  map:
    contacts:
    - [ADAR, RIVR, 5]
    normalize: true
  group: ADA_RIV
  scale: 0.01762
- from: ADA
  to: PVR
  map:
    contacts:
    - [ADAR, PVR, 6]
    normalize: true
  group: ADA_PVR
  scale: 0.01762
- from: ADA
  to: URYD
  map:
    contacts:
    - [ADAR, URYDR, 2]
    normalize: true
  group: ADA_URYD
  scale: 0.01762
- from: AVH
  to: ASH
  map:
    contacts:
    - [AVHL, ASHR, 1]
    normalize: true
  group: AVH_ASH
  scale: 0.01762
- from: AVH
  to: PVQ
  map:
    contacts:
    - [AVHL, PVQR, 3]
    normalize: true
  group: AVH_PVQ
  scale: 0.01762
- from: AVH
  to: ADF
  map:
    contacts:
    - [AVHL, ADFR, 5]
    normalize: true
  group: AVH_ADF
  scale: 0.01762
- from: AVH
  to: RIF
  map:
    contacts:
    - [AVHL, RIFR, 1]
    normalize: true
  group: AVH_RIF
  scale: 0.01762
- from: AVH
  to: BDU
  map:
    contacts:
    - [AVHL, BDUR, 1]
    normalize: true
  group: AVH_BDU
  scale: 0.01762
- from: AVH
  to: DD
  map:
    contacts:
    - [AVHL, DD1, 1]
    normalize: true
  group: AVH_DD
  scale: 0.01762
- from: AVH
  to: RIM
  map:
    contacts:
    - [AVHL, RIMR, 1]
    normalize: true
  group: AVH_RIM
  scale: 0.01762
- from: AVH
  to: SABD
  map:
    contacts:
    - [AVHL, SABD, 1]
    normalize: true
  group: AVH_SABD
  scale: 0.01762
- from: AVH
  to: VD
  map:
    contacts:
    - [AVHL, VD1, 1]
    normalize: true
  group: AVH_VD
  scale: 0.01762
- from: PVP
  to: ASH
  map:
    contacts:
    - [PVPR, ASHR, 2]
    normalize: true
  group: PVP_ASH
  scale: 0.01762
- from: PVP
  to: HSN
  map:
    contacts:
    - [PVPR, HSNR, 2]
    normalize: true
  group: PVP_HSN
  scale: 0.01762
- from: PVP
  to: PVQ
  map:
    contacts:
    - [PVPR, PVQR, 1]
    normalize: true
  group: PVP_PVQ
  scale: 0.01762
- from: PVP
  to: ADF
  map:
    contacts:
    - [PVPR, ADFR, 2]
    normalize: true
  group: PVP_ADF
  scale: 0.01762
- from: PVP
  to: RIG
  map:
    contacts:
    - [PVPR, RIGR, 2]
    - [PVPL, RIGL, 3]
    normalize: true
  group: PVP_RIG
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
  group: PVP_AVB
  scale: 0.01762
- from: PVP
  to: RIA
  map:
    contacts:
    - [PVPR, RIAR, 2]
    normalize: true
  group: PVP_RIA
  scale: 0.01762
- from: PVP
  to: URX
  map:
    contacts:
    - [PVPR, URXR, 1]
    normalize: true
  group: PVP_URX
  scale: 0.01762
- from: PVP
  to: AVH
  map:
    contacts:
    - [PVPR, AVHL, 3]
    - [PVPL, AVHR, 3]
    normalize: true
  group: PVP_AVH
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
  group: PVP_AVA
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
  group: PVP_PVC
  scale: 0.01762
- from: PVP
  to: AVJ
  map:
    contacts:
    - [PVPR, AVJL, 2]
    normalize: true
  group: PVP_AVJ
  scale: 0.01762
- from: PVP
  to: AQR
  map:
    contacts:
    - [PVPR, AQR, 5]
    - [PVPL, AQR, 8]
    normalize: true
  group: PVP_AQR
  scale: 0.01762
- from: PVP
  to: AVG
  map:
    contacts:
    - [PVPR, AVG, 1]
    normalize: true
  group: PVP_AVG
  scale: 0.01762
- from: PVP
  to: MV
  map:
    contacts:
    - [PVPR, MVR10, 1]
    - [PVPR, MVR11, 1]
    - [PVPL, MVL10, 2]
    normalize: true
  group: PVP_MV
  scale: 0.5285
- from: PVP
  to: RIM
  map:
    contacts:
    - [PVPR, RIMR, 1]
    normalize: true
  group: PVP_RIM
  scale: 0.01762
- from: PVP
  to: AVL
  map:
    contacts:
    - [PVPR, AVL, 4]
    normalize: true
  group: PVP_AVL
  scale: 0.01762
- from: PVP
  to: DVC
  map:
    contacts:
    - [PVPR, DVC, 3]
    normalize: true
  group: PVP_DVC
  scale: 0.01762
- from: PVP
  to: DD
  map:
    contacts:
    - [PVPR, DD2, 1]
    normalize: true
  group: PVP_DD
  scale: 0.01762
- from: SMBD
  to: SMBD
  map:
    contacts:
    - [SMBDR, SMBDL, 3]
    normalize: true
  group: SMBD_SMBD
  scale: 0.01762
- from: SMBD
  to: RIV
  map:
    contacts:
    - [SMBDR, RIVL, 1]
    normalize: true
  group: SMBD_RIV
  scale: 0.01762
- from: SMBD
  to: AVA
  map:
    contacts:
    - [SMBDR, AVAL, 1]
    normalize: true
  group: SMBD_AVA
  scale: 0.01762
- from: SMBV
  to: CEPV
  map:
    contacts:
    - [SMBVR, CEPVR, 8]
    normalize: true
  group: SMBV_CEPV
  scale: 0.01762
- from: SMBV
  to: ADL
  map:
    contacts:
    - [SMBVR, ADLR, 2]
    normalize: true
  group: SMBV_ADL
  scale: 0.01762
- from: SMBV
  to: RIA
  map:
    contacts:
    - [SMBVR, RIAR, 1]
    normalize: true
  group: SMBV_RIA
  scale: 0.01762
- from: SMBV
  to: RMG
  map:
    contacts:
    - [SMBVR, RMGR, 3]
    normalize: true
  group: SMBV_RMG
  scale: 0.01762
- from: SMBV
  to: RMD
  map:
    contacts:
    - [SMBVR, RMDR, 3]
    - [SMBVR, RMDL, 2]
    normalize: true
  group: SMBV_RMD
  scale: 0.01762
- from: SMBV
  to: PVR
  map:
    contacts:
    - [SMBVR, PVR, 2]
    normalize: true
  group: SMBV_PVR
  scale: 0.01762
- from: SMBV
  to: MD
  map:
    contacts:
    - [SMBVR, MDR04, 1]
    normalize: true
  group: SMBV_MD
  scale: 0.5285
- from: AVA
  to: RIA
  map:
    contacts:
    - [AVAL, RIAL, 3]
    normalize: true
  group: AVA_RIA
  scale: 0.01762
- from: AVA
  to: AVB
  map:
    contacts:
    - [AVAL, AVBL, 2]
    - [AVAR, AVBL, 3]
    - [AVAR, AVBR, 4]
    normalize: true
  group: AVA_AVB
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
  group: AVA_AVD
  scale: 0.01762
- from: AVA
  to: AVA
  map:
    contacts:
    - [AVAL, AVAR, 12]
    - [AVAR, AVAL, 7]
    normalize: true
  group: AVA_AVA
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
  group: AVA_AVE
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
  group: AVA_PVC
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
  group: AVA_LUA
  scale: 0.01762
- from: AVA
  to: PVN
  map:
    contacts:
    - [AVAL, PVNL, 1]
    normalize: true
  group: AVA_PVN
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
  group: AVA_DA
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
  group: AVA_DB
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
  group: AVA_AS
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
  group: AVA_VA
  scale: 0.01762
- from: AVA
  to: SABV
  map:
    contacts:
    - [AVAL, SABVL, 2]
    - [AVAR, SABVR, 2]
    normalize: true
  group: AVA_SABV
  scale: 0.01762
- from: IL2
  to: RIC
  map:
    contacts:
    - [IL2L, RICL, 1]
    normalize: true
  group: IL2_RIC
  scale: 0.01762
- from: AIM
  to: CEPD
  map:
    contacts:
    - [AIML, CEPDL, 3]
    normalize: true
  group: AIM_CEPD
  scale: 0.01762
- from: AIM
  to: PVQ
  map:
    contacts:
    - [AIML, PVQL, 1]
    normalize: true
  group: AIM_PVQ
  scale: 0.01762
- from: AIM
  to: SMBV
  map:
    contacts:
    - [AIML, SMBVL, 4]
    normalize: true
  group: AIM_SMBV
  scale: 0.01762
- from: AIM
  to: RID
  map:
    contacts:
    - [AIML, RID, 2]
    normalize: true
  group: AIM_RID
  scale: 0.01762
- from: AIM
  to: ALM
  map:
    contacts:
    - [AIML, ALML, 1]
    normalize: true
  group: AIM_ALM
  scale: 0.01762
- from: AVF
  to: PVQ
  map:
    contacts:
    - [AVFL, PVQL, 1]
    - [AVFL, PVQR, 1]
    - [AVFR, PVQL, 2]
    normalize: true
  group: AVF_PVQ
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
  group: AVF_HSN
  scale: 0.01762
- from: AVF
  to: RIF
  map:
    contacts:
    - [AVFL, RIFR, 1]
    - [AVFL, RIFL, 1]
    normalize: true
  group: AVF_RIF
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
  group: AVF_AVH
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
  group: AVF_AVB
  scale: 0.01762
- from: AVF
  to: SMBV
  map:
    contacts:
    - [AVFL, SMBVL, 1]
    normalize: true
  group: AVF_SMBV
  scale: 0.01762
- from: AVF
  to: AIM
  map:
    contacts:
    - [AVFL, AIML, 1]
    - [AVFR, AIML, 1]
    normalize: true
  group: AVF_AIM
  scale: 0.01762
- from: AVF
  to: AVJ
  map:
    contacts:
    - [AVFL, AVJL, 2]
    - [AVFR, AVJL, 5]
    - [AVFR, AVJR, 1]
    normalize: true
  group: AVF_AVJ
  scale: 0.01762
- from: AVF
  to: PVN
  map:
    contacts:
    - [AVFL, PVNL, 1]
    normalize: true
  group: AVF_PVN
  scale: 0.01762
- from: AVF
  to: AVG
  map:
    contacts:
    - [AVFL, AVG, 5]
    - [AVFR, AVG, 1]
    normalize: true
  group: AVF_AVG
  scale: 0.01762
- from: AVF
  to: PDE
  map:
    contacts:
    - [AVFL, PDER, 1]
    normalize: true
  group: AVF_PDE
  scale: 0.01762
- from: AVF
  to: VB
  map:
    contacts:
    - [AVFL, VB1, 2]
    - [AVFL, VB2, 2]
    normalize: true
  group: AVF_VB
  scale: 0.01762
- from: AVF
  to: AVL
  map:
    contacts:
    - [AVFL, AVL, 5]
    normalize: true
  group: AVF_AVL
  scale: 0.01762
- from: AVF
  to: AVF
  map:
    contacts:
    - [AVFL, AVFR, 12]
    - [AVFR, AVFL, 7]
    normalize: true
  group: AVF_AVF
  scale: 0.01762
- from: AVF
  to: DVB
  map:
    contacts:
    - [AVFL, DVB, 1]
    normalize: true
  group: AVF_DVB
  scale: 0.01762
- from: AVF
  to: AS
  map:
    contacts:
    - [AVFL, AS10, 1]
    normalize: true
  group: AVF_AS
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
  group: AVF_MV
  scale: 0.5285
- from: AVF
  to: VC
  map:
    contacts:
    - [AVFL, VC1, 1]
    normalize: true
  group: AVF_VC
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
  group: AVD_AVA
  scale: 0.01762
- from: AVD
  to: AVD
  map:
    contacts:
    - [AVDL, AVDR, 5]
    - [AVDR, AVDL, 3]
    normalize: true
  group: AVD_AVD
  scale: 0.01762
- from: AVD
  to: PVC
  map:
    contacts:
    - [AVDL, PVCL, 1]
    - [AVDR, PVCR, 2]
    normalize: true
  group: AVD_PVC
  scale: 0.01762
- from: AVD
  to: AVJ
  map:
    contacts:
    - [AVDL, AVJL, 1]
    - [AVDR, AVJR, 1]
    normalize: true
  group: AVD_AVJ
  scale: 0.01762
- from: AVD
  to: AVE
  map:
    contacts:
    - [AVDL, AVEL, 5]
    - [AVDR, AVER, 2]
    normalize: true
  group: AVD_AVE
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
  group: AVD_DA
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
  group: AVD_AS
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
  group: AVD_VA
  scale: 0.01762
- from: AVD
  to: SABD
  map:
    contacts:
    - [AVDL, SABD, 5]
    - [AVDR, SABD, 1]
    normalize: true
  group: AVD_SABD
  scale: 0.01762
- from: AVD
  to: LUA
  map:
    contacts:
    - [AVDL, LUAL, 2]
    - [AVDR, LUAL, 3]
    normalize: true
  group: AVD_LUA
  scale: 0.01762
- from: AVD
  to: DVC
  map:
    contacts:
    - [AVDL, DVC, 2]
    - [AVDR, DVC, 4]
    normalize: true
  group: AVD_DVC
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
  group: AVD_SABV
  scale: 0.01762
- from: AVD
  to: ALA
  map:
    contacts:
    - [AVDR, ALA, 1]
    normalize: true
  group: AVD_ALA
  scale: 0.01762
- from: AVD
  to: AVB
  map:
    contacts:
    - [AVDR, AVBL, 1]
    normalize: true
  group: AVD_AVB
  scale: 0.01762
- from: AVD
  to: PQR
  map:
    contacts:
    - [AVDR, PQR, 3]
    normalize: true
  group: AVD_PQR
  scale: 0.01762
- from: AVD
  to: DB
  map:
    contacts:
    - [AVDR, DB4, 1]
    - [AVDR, DB1, 1]
    normalize: true
  group: AVD_DB
  scale: 0.01762
- from: RIM
  to: RIB
  map:
    contacts:
    - [RIML, RIBL, 9]
    - [RIMR, RIBR, 4]
    normalize: true
  group: RIM_RIB
  scale: 0.01762
- from: RIM
  to: AIB
  map:
    contacts:
    - [RIML, AIBL, 1]
    - [RIML, AIBR, 22]
    - [RIMR, AIBL, 15]
    normalize: true
  group: RIM_AIB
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
  group: RIM_SAAV
  scale: 0.01762
- from: RIM
  to: RIA
  map:
    contacts:
    - [RIML, RIAL, 3]
    normalize: true
  group: RIM_RIA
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
  group: RIM_RMF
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
  group: RIM_AVB
  scale: 0.01762
- from: RIM
  to: SMDV
  map:
    contacts:
    - [RIML, SMDVL, 11]
    - [RIMR, SMDVL, 2]
    - [RIMR, SMDVR, 3]
    normalize: true
  group: RIM_SMDV
  scale: 0.01762
- from: RIM
  to: AVA
  map:
    contacts:
    - [RIML, AVAL, 5]
    - [RIML, AVAR, 2]
    - [RIMR, AVAL, 9]
    normalize: true
  group: RIM_AVA
  scale: 0.01762
- from: RIM
  to: RIM
  map:
    contacts:
    - [RIML, RIML, 11]
    - [RIML, RIMR, 2]
    - [RIMR, RIML, 4]
    normalize: true
  group: RIM_RIM
  scale: 0.01762
- from: RIM
  to: AVE
  map:
    contacts:
    - [RIML, AVER, 5]
    normalize: true
  group: RIM_AVE
  scale: 0.01762
- from: RIM
  to: RIC
  map:
    contacts:
    - [RIML, RICR, 1]
    normalize: true
  group: RIM_RIC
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
  group: RIM_RMD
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
  group: RIM_SMDD
  scale: 0.01762
- from: RIM
  to: SAAD
  map:
    contacts:
    - [RIML, SAADL, 1]
    - [RIML, SAADR, 4]
    normalize: true
  group: RIM_SAAD
  scale: 0.01762
- from: RIM
  to: VB
  map:
    contacts:
    - [RIML, VB1, 8]
    - [RIMR, VB1, 2]
    normalize: true
  group: RIM_VB
  scale: 0.01762
- from: RIM
  to: MD
  map:
    contacts:
    - [RIML, MDR05, 6]
    - [RIMR, MDL05, 15]
    normalize: true
  group: RIM_MD
  scale: 0.5285
- from: RIM
  to: MV
  map:
    contacts:
    - [RIML, MVR04, 2]
    - [RIMR, MVL04, 5]
    normalize: true
  group: RIM_MV
  scale: 0.5285
- from: RIM
  to: AVK
  map:
    contacts:
    - [RIML, AVKR, 1]
    - [RIMR, AVKL, 1]
    normalize: true
  group: RIM_AVK
  scale: 0.01762
- from: AVA
  to: RIG
  map:
    contacts:
    - [AVAR, RIGL, 1]
    normalize: true
  group: AVA_RIG
  scale: 0.01762
- from: AVA
  to: SAAV
  map:
    contacts:
    - [AVAR, SAAVR, 6]
    normalize: true
  group: AVA_SAAV
  scale: 0.01762
- from: AVA
  to: PDE
  map:
    contacts:
    - [AVAR, PDEL, 3]
    - [AVAR, PDER, 3]
    normalize: true
  group: AVA_PDE
  scale: 0.01762
- from: AVA
  to: SMDV
  map:
    contacts:
    - [AVAR, SMDVR, 1]
    normalize: true
  group: AVA_SMDV
  scale: 0.01762
- from: RMG
  to: ASH
  map:
    contacts:
    - [RMGR, ASHR, 1]
    - [RMGL, ASHL, 1]
    normalize: true
  group: RMG_ASH
  scale: 0.01762
- from: RMG
  to: RIR
  map:
    contacts:
    - [RMGR, RIR, 1]
    normalize: true
  group: RMG_RIR
  scale: 0.01762
- from: RMG
  to: RIG
  map:
    contacts:
    - [RMGR, RIGR, 2]
    normalize: true
  group: RMG_RIG
  scale: 0.01762
- from: RMG
  to: AVB
  map:
    contacts:
    - [RMGR, AVBL, 2]
    - [RMGR, AVBR, 3]
    - [RMGL, AVBR, 3]
    normalize: true
  group: RMG_AVB
  scale: 0.01762
- from: RMG
  to: AIM
  map:
    contacts:
    - [RMGR, AIMR, 2]
    - [RMGL, AIML, 3]
    normalize: true
  group: RMG_AIM
  scale: 0.01762
- from: RMG
  to: IL2
  map:
    contacts:
    - [RMGR, IL2R, 2]
    normalize: true
  group: RMG_IL2
  scale: 0.01762
- from: RMG
  to: OLL
  map:
    contacts:
    - [RMGR, OLLR, 1]
    normalize: true
  group: RMG_OLL
  scale: 0.01762
- from: RMG
  to: URX
  map:
    contacts:
    - [RMGR, URXR, 3]
    - [RMGL, URXL, 3]
    normalize: true
  group: RMG_URX
  scale: 0.01762
- from: RMG
  to: ADA
  map:
    contacts:
    - [RMGR, ADAR, 2]
    - [RMGL, ADAL, 4]
    normalize: true
  group: RMG_ADA
  scale: 0.01762
- from: RMG
  to: SMBV
  map:
    contacts:
    - [RMGR, SMBVR, 1]
    - [RMGL, SMBVL, 2]
    normalize: true
  group: RMG_SMBV
  scale: 0.01762
- from: RMG
  to: AVA
  map:
    contacts:
    - [RMGR, AVAL, 1]
    - [RMGL, AVAL, 3]
    normalize: true
  group: RMG_AVA
  scale: 0.01762
- from: RMG
  to: AVD
  map:
    contacts:
    - [RMGR, AVDL, 2]
    normalize: true
  group: RMG_AVD
  scale: 0.01762
- from: RMG
  to: AVE
  map:
    contacts:
    - [RMGR, AVER, 6]
    - [RMGL, AVEL, 2]
    normalize: true
  group: RMG_AVE
  scale: 0.01762
- from: RMG
  to: AVJ
  map:
    contacts:
    - [RMGR, AVJL, 4]
    normalize: true
  group: RMG_AVJ
  scale: 0.01762
- from: RMG
  to: ALM
  map:
    contacts:
    - [RMGR, ALMR, 1]
    normalize: true
  group: RMG_ALM
  scale: 0.01762
- from: RMG
  to: RMDD
  map:
    contacts:
    - [RMGR, RMDDL, 1]
    - [RMGL, RMDDR, 1]
    normalize: true
  group: RMG_RMDD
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
  group: RMG_RMD
  scale: 0.01762
- from: RMG
  to: SIAD
  map:
    contacts:
    - [RMGR, SIADL, 1]
    - [RMGL, SIADL, 2]
    - [RMGL, SIADR, 2]
    normalize: true
  group: RMG_SIAD
  scale: 0.01762
- from: RMG
  to: SIAV
  map:
    contacts:
    - [RMGR, SIAVR, 2]
    - [RMGL, SIAVL, 4]
    normalize: true
  group: RMG_SIAV
  scale: 0.01762
- from: RMG
  to: ALN
  map:
    contacts:
    - [RMGR, ALNR, 4]
    normalize: true
  group: RMG_ALN
  scale: 0.01762
- from: RMG
  to: ADE
  map:
    contacts:
    - [RMGR, ADER, 2]
    normalize: true
  group: RMG_ADE
  scale: 0.01762
- from: RMG
  to: SAAV
  map:
    contacts:
    - [RMGR, SAAVR, 1]
    normalize: true
  group: RMG_SAAV
  scale: 0.01762
- from: RMG
  to: SAAD
  map:
    contacts:
    - [RMGR, SAADL, 3]
    - [RMGL, SAADL, 1]
    normalize: true
  group: RMG_SAAD
  scale: 0.01762
- from: RMG
  to: RMDV
  map:
    contacts:
    - [RMGR, RMDVR, 23]
    - [RMGL, RMDVL, 15]
    normalize: true
  group: RMG_RMDV
  scale: 0.01762
- from: RMG
  to: MD
  map:
    contacts:
    - [RMGR, MDR05, 3]
    - [RMGL, MDL05, 1]
    - [RMGL, MDL04, 7]
    normalize: true
  group: RMG_MD
  scale: 0.5285
- from: RMG
  to: MV
  map:
    contacts:
    - [RMGR, MVR08, 2]
    - [RMGL, MVL05, 2]
    normalize: true
  group: RMG_MV
  scale: 0.5285
- from: RMG
  to: SIBD
  map:
    contacts:
    - [RMGR, SIBDL, 2]
    - [RMGL, SIBDR, 1]
    normalize: true
  group: RMG_SIBD
  scale: 0.01762
- from: AVE
  to: CEPD
  map:
    contacts:
    - [AVER, CEPDL, 1]
    normalize: true
  group: AVE_CEPD
  scale: 0.01762
- from: AVE
  to: AIZ
  map:
    contacts:
    - [AVER, AIZR, 1]
    normalize: true
  group: AVE_AIZ
  scale: 0.01762
- from: AVE
  to: URX
  map:
    contacts:
    - [AVER, URXR, 1]
    normalize: true
  group: AVE_URX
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
  group: AVE_AVA
  scale: 0.01762
- from: AVE
  to: AVD
  map:
    contacts:
    - [AVER, AVDL, 4]
    - [AVER, AVDR, 4]
    - [AVEL, AVDL, 5]
    normalize: true
  group: AVE_AVD
  scale: 0.01762
- from: AVE
  to: RMG
  map:
    contacts:
    - [AVER, RMGR, 1]
    - [AVEL, RMGL, 2]
    normalize: true
  group: AVE_RMG
  scale: 0.01762
- from: AVE
  to: AVE
  map:
    contacts:
    - [AVER, AVEL, 3]
    normalize: true
  group: AVE_AVE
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
  group: AVE_DA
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
  group: AVE_VA
  scale: 0.01762
- from: AVE
  to: RIM
  map:
    contacts:
    - [AVER, RIMR, 1]
    normalize: true
  group: AVE_RIM
  scale: 0.01762
- from: AVE
  to: SABD
  map:
    contacts:
    - [AVER, SABD, 1]
    - [AVEL, SABD, 18]
    normalize: true
  group: AVE_SABD
  scale: 0.01762
- from: AVE
  to: DB
  map:
    contacts:
    - [AVER, DB3, 1]
    - [AVEL, DB3, 1]
    - [AVEL, DB4, 1]
    normalize: true
  group: AVE_DB
  scale: 0.01762
- from: AVE
  to: OLL
  map:
    contacts:
    - [AVER, OLLL, 1]
    normalize: true
  group: AVE_OLL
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
  group: AVE_SABV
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
  group: AVE_AS
  scale: 0.01762
- from: PVC
  to: ASH
  map:
    contacts:
    - [PVCL, ASHR, 2]
    normalize: true
  group: PVC_ASH
  scale: 0.01762
- from: PVC
  to: ADL
  map:
    contacts:
    - [PVCL, ADLR, 2]
    normalize: true
  group: PVC_ADL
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
  group: PVC_AVB
  scale: 0.01762
- from: PVC
  to: SMBV
  map:
    contacts:
    - [PVCL, SMBVR, 3]
    normalize: true
  group: PVC_SMBV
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
  group: PVC_AVA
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
  group: PVC_AVD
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
  group: PVC_AVE
  scale: 0.01762
- from: PVC
  to: PVC
  map:
    contacts:
    - [PVCL, PVCL, 1]
    - [PVCL, PVCR, 10]
    - [PVCR, PVCL, 5]
    normalize: true
  group: PVC_PVC
  scale: 0.01762
- from: PVC
  to: AVJ
  map:
    contacts:
    - [PVCL, AVJL, 3]
    - [PVCL, AVJR, 2]
    normalize: true
  group: PVC_AVJ
  scale: 0.01762
- from: PVC
  to: SIBV
  map:
    contacts:
    - [PVCL, SIBVL, 7]
    - [PVCR, SIBVR, 10]
    normalize: true
  group: PVC_SIBV
  scale: 0.01762
- from: PVC
  to: RID
  map:
    contacts:
    - [PVCL, RID, 12]
    - [PVCR, RID, 19]
    normalize: true
  group: PVC_RID
  scale: 0.01762
- from: PVC
  to: DVA
  map:
    contacts:
    - [PVCL, DVA, 4]
    - [PVCR, DVA, 3]
    normalize: true
  group: PVC_DVA
  scale: 0.01762
- from: PVC
  to: RIS
  map:
    contacts:
    - [PVCL, RIS, 2]
    normalize: true
  group: PVC_RIS
  scale: 0.01762
- from: PVC
  to: AVG
  map:
    contacts:
    - [PVCL, AVG, 2]
    normalize: true
  group: PVC_AVG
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
  group: PVC_DA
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
  group: PVC_DB
  scale: 0.01762
- from: PVC
  to: PDE
  map:
    contacts:
    - [PVCL, PDEL, 1]
    - [PVCR, PDEL, 1]
    normalize: true
  group: PVC_PDE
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
  group: PVC_VB
  scale: 0.01762
- from: PVC
  to: SIBD
  map:
    contacts:
    - [PVCL, SIBDL, 2]
    normalize: true
  group: PVC_SIBD
  scale: 0.01762
- from: PVC
  to: AS
  map:
    contacts:
    - [PVCL, AS1, 1]
    - [PVCL, AS2, 1]
    normalize: true
  group: PVC_AS
  scale: 0.01762
- from: OLQV
  to: AVA
  map:
    contacts:
    - [OLQVL, AVAL, 1]
    normalize: true
  group: OLQV_AVA
  scale: 0.01762
- from: OLQV
  to: IL2
  map:
    contacts:
    - [OLQVL, IL2L, 1]
    normalize: true
  group: OLQV_IL2
  scale: 0.01762
- from: OLQV
  to: AVD
  map:
    contacts:
    - [OLQVL, AVDR, 1]
    normalize: true
  group: OLQV_AVD
  scale: 0.01762
- from: OLQV
  to: SIAV
  map:
    contacts:
    - [OLQVL, SIAVL, 9]
    normalize: true
  group: OLQV_SIAV
  scale: 0.01762
- from: AVJ
  to: ASH
  map:
    contacts:
    - [AVJL, ASHR, 1]
    normalize: true
  group: AVJ_ASH
  scale: 0.01762
- from: AVJ
  to: RIF
  map:
    contacts:
    - [AVJL, RIFR, 1]
    normalize: true
  group: AVJ_RIF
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
  group: AVJ_AVB
  scale: 0.01762
- from: AVJ
  to: AVH
  map:
    contacts:
    - [AVJL, AVHL, 3]
    normalize: true
  group: AVJ_AVH
  scale: 0.01762
- from: AVJ
  to: AVD
  map:
    contacts:
    - [AVJL, AVDL, 1]
    - [AVJR, AVDL, 1]
    - [AVJR, AVDR, 7]
    normalize: true
  group: AVJ_AVD
  scale: 0.01762
- from: AVJ
  to: AVA
  map:
    contacts:
    - [AVJL, AVAR, 1]
    - [AVJR, AVAL, 4]
    - [AVJR, AVAR, 5]
    normalize: true
  group: AVJ_AVA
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
  group: AVJ_PVC
  scale: 0.01762
- from: AVJ
  to: AVJ
  map:
    contacts:
    - [AVJL, AVJR, 1]
    - [AVJR, AVJL, 1]
    normalize: true
  group: AVJ_AVJ
  scale: 0.01762
- from: AVJ
  to: AIN
  map:
    contacts:
    - [AVJL, AINL, 1]
    normalize: true
  group: AVJ_AIN
  scale: 0.01762
- from: AVJ
  to: AVE
  map:
    contacts:
    - [AVJL, AVEL, 1]
    - [AVJR, AVER, 3]
    normalize: true
  group: AVJ_AVE
  scale: 0.01762
- from: AVJ
  to: RIS
  map:
    contacts:
    - [AVJL, RIS, 1]
    normalize: true
  group: AVJ_RIS
  scale: 0.01762
- from: AVJ
  to: PVN
  map:
    contacts:
    - [AVJL, PVNR, 4]
    normalize: true
  group: AVJ_PVN
  scale: 0.01762
- from: AVJ
  to: SABD
  map:
    contacts:
    - [AVJL, SABD, 1]
    normalize: true
  group: AVJ_SABD
  scale: 0.01762
- from: AVJ
  to: PVQ
  map:
    contacts:
    - [AVJR, PVQR, 1]
    normalize: true
  group: AVJ_PVQ
  scale: 0.01762
- from: AVJ
  to: RID
  map:
    contacts:
    - [AVJR, RID, 2]
    normalize: true
  group: AVJ_RID
  scale: 0.01762
- from: AVJ
  to: ALM
  map:
    contacts:
    - [AVJR, ALML, 3]
    normalize: true
  group: AVJ_ALM
  scale: 0.01762
- from: AVJ
  to: AVM
  map:
    contacts:
    - [AVJR, AVM, 1]
    normalize: true
  group: AVJ_AVM
  scale: 0.01762
- from: AVJ
  to: FLP
  map:
    contacts:
    - [AVJR, FLPR, 2]
    normalize: true
  group: AVJ_FLP
  scale: 0.01762
- from: AVJ
  to: AVF
  map:
    contacts:
    - [AVJR, AVFR, 1]
    normalize: true
  group: AVJ_AVF
  scale: 0.01762
- from: AVJ
  to: SABV
  map:
    contacts:
    - [AVJR, SABVL, 3]
    normalize: true
  group: AVJ_SABV
  scale: 0.01762
- from: URB
  to: CEPV
  map:
    contacts:
    - [URBR, CEPVR, 4]
    normalize: true
  group: URB_CEPV
  scale: 0.01762
- from: URB
  to: ADL
  map:
    contacts:
    - [URBR, ADLR, 2]
    normalize: true
  group: URB_ADL
  scale: 0.01762
- from: URB
  to: SMBD
  map:
    contacts:
    - [URBR, SMBDL, 4]
    - [URBL, SMBDR, 3]
    normalize: true
  group: URB_SMBD
  scale: 0.01762
- from: URB
  to: AVB
  map:
    contacts:
    - [URBR, AVBR, 1]
    - [URBL, AVBL, 1]
    normalize: true
  group: URB_AVB
  scale: 0.01762
- from: URB
  to: IL2
  map:
    contacts:
    - [URBR, IL2R, 3]
    normalize: true
  group: URB_IL2
  scale: 0.01762
- from: URB
  to: OLL
  map:
    contacts:
    - [URBR, OLLR, 1]
    - [URBL, OLLL, 1]
    normalize: true
  group: URB_OLL
  scale: 0.01762
- from: URB
  to: URX
  map:
    contacts:
    - [URBR, URXR, 16]
    - [URBL, URXL, 26]
    normalize: true
  group: URB_URX
  scale: 0.01762
- from: URB
  to: ADA
  map:
    contacts:
    - [URBR, ADAR, 5]
    - [URBL, ADAL, 3]
    normalize: true
  group: URB_ADA
  scale: 0.01762
- from: URB
  to: SMBV
  map:
    contacts:
    - [URBR, SMBVR, 1]
    normalize: true
  group: URB_SMBV
  scale: 0.01762
- from: URB
  to: AVD
  map:
    contacts:
    - [URBR, AVDL, 1]
    normalize: true
  group: URB_AVD
  scale: 0.01762
- from: URB
  to: RMG
  map:
    contacts:
    - [URBR, RMGR, 8]
    normalize: true
  group: URB_RMG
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
  group: URB_RIC
  scale: 0.01762
- from: URB
  to: CEPD
  map:
    contacts:
    - [URBR, CEPDR, 1]
    - [URBL, CEPDL, 2]
    normalize: true
  group: URB_CEPD
  scale: 0.01762
- from: URB
  to: RMD
  map:
    contacts:
    - [URBR, RMDR, 1]
    - [URBR, RMDL, 1]
    normalize: true
  group: URB_RMD
  scale: 0.01762
- from: URB
  to: SIAD
  map:
    contacts:
    - [URBR, SIADL, 3]
    - [URBL, SIADR, 2]
    normalize: true
  group: URB_SIAD
  scale: 0.01762
- from: URB
  to: SIAV
  map:
    contacts:
    - [URBR, SIAVR, 3]
    - [URBL, SIAVL, 2]
    normalize: true
  group: URB_SIAV
  scale: 0.01762
- from: URB
  to: ADE
  map:
    contacts:
    - [URBR, ADER, 1]
    normalize: true
  group: URB_ADE
  scale: 0.01762
- from: URB
  to: SIBD
  map:
    contacts:
    - [URBR, SIBDR, 2]
    normalize: true
  group: URB_SIBD
  scale: 0.01762
- from: URB
  to: IL1
  map:
    contacts:
    - [URBR, IL1R, 5]
    - [URBL, IL1L, 10]
    normalize: true
  group: URB_IL1
  scale: 0.01762
- from: URB
  to: OLQD
  map:
    contacts:
    - [URBR, OLQDR, 2]
    normalize: true
  group: URB_OLQD
  scale: 0.01762
- from: URB
  to: IL1D
  map:
    contacts:
    - [URBR, IL1DR, 2]
    normalize: true
  group: URB_IL1D
  scale: 0.01762
- from: URB
  to: SIBV
  map:
    contacts:
    - [URBR, SIBVR, 2]
    normalize: true
  group: URB_SIBV
  scale: 0.01762
- from: RIC
  to: SAAV
  map:
    contacts:
    - [RICL, SAAVL, 2]
    normalize: true
  group: RIC_SAAV
  scale: 0.01762
- from: RIC
  to: ADL
  map:
    contacts:
    - [RICL, ADLR, 2]
    normalize: true
  group: RIC_ADL
  scale: 0.01762
- from: RIC
  to: CEPD
  map:
    contacts:
    - [RICL, CEPDL, 1]
    - [RICR, CEPDL, 1]
    - [RICR, CEPDR, 1]
    normalize: true
  group: RIC_CEPD
  scale: 0.01762
- from: RIC
  to: ADA
  map:
    contacts:
    - [RICL, ADAL, 1]
    - [RICL, ADAR, 7]
    - [RICR, ADAR, 2]
    normalize: true
  group: RIC_ADA
  scale: 0.01762
- from: RIC
  to: SMBD
  map:
    contacts:
    - [RICL, SMBDL, 5]
    - [RICL, SMBDR, 1]
    - [RICR, SMBDR, 3]
    normalize: true
  group: RIC_SMBD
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
  group: RIC_AVA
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
  group: RIC_RIM
  scale: 0.01762
- from: RIC
  to: OLQV
  map:
    contacts:
    - [RICL, OLQVL, 1]
    normalize: true
  group: RIC_OLQV
  scale: 0.01762
- from: RIC
  to: URB
  map:
    contacts:
    - [RICL, URBR, 2]
    - [RICR, URBR, 2]
    normalize: true
  group: RIC_URB
  scale: 0.01762
- from: RIC
  to: RIC
  map:
    contacts:
    - [RICL, RICR, 2]
    - [RICR, RICL, 3]
    normalize: true
  group: RIC_RIC
  scale: 0.01762
- from: RIC
  to: RIV
  map:
    contacts:
    - [RICL, RIVR, 4]
    - [RICR, RIVL, 1]
    normalize: true
  group: RIC_RIV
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
  group: RIC_SMDD
  scale: 0.01762
- from: RIC
  to: CEPV
  map:
    contacts:
    - [RICL, CEPVL, 2]
    normalize: true
  group: RIC_CEPV
  scale: 0.01762
- from: RIC
  to: SMDV
  map:
    contacts:
    - [RICL, SMDVR, 1]
    - [RICR, SMDVL, 6]
    - [RICR, SMDVR, 3]
    normalize: true
  group: RIC_SMDV
  scale: 0.01762
- from: RIC
  to: RMF
  map:
    contacts:
    - [RICL, RMFR, 2]
    - [RICR, RMFL, 1]
    normalize: true
  group: RIC_RMF
  scale: 0.01762
- from: RIC
  to: AIZ
  map:
    contacts:
    - [RICR, AIZL, 6]
    normalize: true
  group: RIC_AIZ
  scale: 0.01762
- from: RIC
  to: AIB
  map:
    contacts:
    - [RICR, AIBL, 2]
    - [RICR, AIBR, 2]
    normalize: true
  group: RIC_AIB
  scale: 0.01762
- from: RIC
  to: RMG
  map:
    contacts:
    - [RICR, RMGL, 1]
    normalize: true
  group: RIC_RMG
  scale: 0.01762
- from: RIC
  to: VB
  map:
    contacts:
    - [RICR, VB1, 7]
    normalize: true
  group: RIC_VB
  scale: 0.01762
- from: RIC
  to: AVK
  map:
    contacts:
    - [RICR, AVKR, 1]
    normalize: true
  group: RIC_AVK
  scale: 0.01762
- from: RIP
  to: AVB
  map:
    contacts:
    - [RIPR, AVBR, 2]
    normalize: true
  group: RIP_AVB
  scale: 0.01762
- from: RIP
  to: URB
  map:
    contacts:
    - [RIPR, URBR, 1]
    normalize: true
  group: RIP_URB
  scale: 0.01762
- from: RIP
  to: URAV
  map:
    contacts:
    - [RIPR, URAVR, 1]
    normalize: true
  group: RIP_URAV
  scale: 0.01762
- from: RIP
  to: IL1
  map:
    contacts:
    - [RIPR, IL1R, 1]
    normalize: true
  group: RIP_IL1
  scale: 0.01762
- from: SIBV
  to: SMBD
  map:
    contacts:
    - [SIBVL, SMBDR, 1]
    normalize: true
  group: SIBV_SMBD
  scale: 0.01762
- from: SIBV
  to: SIAV
  map:
    contacts:
    - [SIBVL, SIAVR, 5]
    - [SIBVR, SIAVL, 5]
    normalize: true
  group: SIBV_SIAV
  scale: 0.01762
- from: SIBV
  to: ALN
  map:
    contacts:
    - [SIBVL, ALNR, 1]
    normalize: true
  group: SIBV_ALN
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
  group: SIBV_MV
  scale: 0.5285
- from: SIBV
  to: PVP
  map:
    contacts:
    - [SIBVL, PVPL, 1]
    normalize: true
  group: SIBV_PVP
  scale: 0.01762
- from: BAG
  to: AIY
  map:
    contacts:
    - [BAGR, AIYL, 3]
    normalize: true
  group: BAG_AIY
  scale: 0.01762
- from: BAG
  to: SMDV
  map:
    contacts:
    - [BAGR, SMDVL, 1]
    normalize: true
  group: BAG_SMDV
  scale: 0.01762
- from: BAG
  to: OLQV
  map:
    contacts:
    - [BAGR, OLQVL, 2]
    normalize: true
  group: BAG_OLQV
  scale: 0.01762
- from: BAG
  to: AQR
  map:
    contacts:
    - [BAGR, AQR, 3]
    normalize: true
  group: BAG_AQR
  scale: 0.01762
- from: AIN
  to: ASI
  map:
    contacts:
    - [AINL, ASIL, 11]
    normalize: true
  group: AIN_ASI
  scale: 0.01762
- from: AIN
  to: SAAV
  map:
    contacts:
    - [AINL, SAAVL, 3]
    normalize: true
  group: AIN_SAAV
  scale: 0.01762
- from: AIN
  to: RMF
  map:
    contacts:
    - [AINL, RMFL, 1]
    normalize: true
  group: AIN_RMF
  scale: 0.01762
- from: AIN
  to: RMDV
  map:
    contacts:
    - [AINL, RMDVL, 3]
    normalize: true
  group: AIN_RMDV
  scale: 0.01762
- from: RIB
  to: AIZ
  map:
    contacts:
    - [RIBR, AIZR, 2]
    normalize: true
  group: RIB_AIZ
  scale: 0.01762
- from: RIB
  to: URYV
  map:
    contacts:
    - [RIBR, URYVR, 2]
    normalize: true
  group: RIB_URYV
  scale: 0.01762
- from: RIB
  to: OLL
  map:
    contacts:
    - [RIBR, OLLR, 1]
    normalize: true
  group: RIB_OLL
  scale: 0.01762
- from: RIB
  to: RIH
  map:
    contacts:
    - [RIBR, RIH, 2]
    normalize: true
  group: RIB_RIH
  scale: 0.01762
- from: RIB
  to: AIN
  map:
    contacts:
    - [RIBR, AINL, 1]
    normalize: true
  group: RIB_AIN
  scale: 0.01762
- from: RIB
  to: SMDD
  map:
    contacts:
    - [RIBR, SMDDL, 2]
    normalize: true
  group: RIB_SMDD
  scale: 0.01762
- from: RIB
  to: RMED
  map:
    contacts:
    - [RIBR, RMED, 1]
    normalize: true
  group: RIB_RMED
  scale: 0.01762
- from: RIB
  to: RMDV
  map:
    contacts:
    - [RIBR, RMDVR, 1]
    normalize: true
  group: RIB_RMDV
  scale: 0.01762
- from: AVE
  to: PVC
  map:
    contacts:
    - [AVEL, PVCL, 1]
    - [AVEL, PVCR, 2]
    normalize: true
  group: AVE_PVC
  scale: 0.01762
- from: AVE
  to: ALM
  map:
    contacts:
    - [AVEL, ALML, 1]
    normalize: true
  group: AVE_ALM
  scale: 0.01762
- from: AVE
  to: PVT
  map:
    contacts:
    - [AVEL, PVT, 1]
    normalize: true
  group: AVE_PVT
  scale: 0.01762
- from: AVE
  to: VD
  map:
    contacts:
    - [AVEL, VD3, 1]
    - [AVEL, VD2, 1]
    normalize: true
  group: AVE_VD
  scale: 0.01762
- from: RID
  to: FLP
  map:
    contacts:
    - [RID, FLPL, 1]
    normalize: true
  group: RID_FLP
  scale: 0.01762
- from: RID
  to: AS
  map:
    contacts:
    - [RID, AS11, 1]
    normalize: true
  group: RID_AS
  scale: 0.01762
- from: RID
  to: DD
  map:
    contacts:
    - [RID, DD1, 3]
    - [RID, DD2, 2]
    - [RID, DD3, 2]
    normalize: true
  group: RID_DD
  scale: 0.01762
- from: RID
  to: DA
  map:
    contacts:
    - [RID, DA2, 1]
    - [RID, DA6, 2]
    normalize: true
  group: RID_DA
  scale: 0.01762
- from: RID
  to: RMED
  map:
    contacts:
    - [RID, RMED, 5]
    normalize: true
  group: RID_RMED
  scale: 0.01762
- from: RID
  to: VD
  map:
    contacts:
    - [RID, VD13, 2]
    - [RID, VD5, 1]
    normalize: true
  group: RID_VD
  scale: 0.01762
- from: RID
  to: DB
  map:
    contacts:
    - [RID, DB1, 1]
    normalize: true
  group: RID_DB
  scale: 0.01762
- from: RID
  to: MD
  map:
    contacts:
    - [RID, MDL13, 1]
    - [RID, MDL14, 1]
    - [RID, MDR10, 1]
    normalize: true
  group: RID_MD
  scale: 0.5285
- from: URAV
  to: URYV
  map:
    contacts:
    - [URAVR, URYVR, 1]
    normalize: true
  group: URAV_URYV
  scale: 0.01762
- from: URAV
  to: RIH
  map:
    contacts:
    - [URAVR, RIH, 1]
    normalize: true
  group: URAV_RIH
  scale: 0.01762
- from: URAV
  to: ADA
  map:
    contacts:
    - [URAVR, ADAR, 1]
    normalize: true
  group: URAV_ADA
  scale: 0.01762
- from: URAV
  to: RIP
  map:
    contacts:
    - [URAVR, RIPR, 13]
    - [URAVL, RIPL, 15]
    normalize: true
  group: URAV_RIP
  scale: 0.01762
- from: URAV
  to: RMDD
  map:
    contacts:
    - [URAVR, RMDDR, 1]
    - [URAVL, RMDDL, 7]
    normalize: true
  group: URAV_RMDD
  scale: 0.01762
- from: URAV
  to: RMDV
  map:
    contacts:
    - [URAVR, RMDVL, 1]
    - [URAVL, RMDVR, 1]
    normalize: true
  group: URAV_RMDV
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
  group: URAV_RME
  scale: 0.01762
- from: URAV
  to: IL1
  map:
    contacts:
    - [URAVR, IL1R, 2]
    - [URAVL, IL1L, 3]
    normalize: true
  group: URAV_IL1
  scale: 0.01762
- from: URAV
  to: PVT
  map:
    contacts:
    - [URAVR, PVT, 3]
    normalize: true
  group: URAV_PVT
  scale: 0.01762
- from: URAV
  to: RMEV
  map:
    contacts:
    - [URAVR, RMEV, 2]
    - [URAVL, RMEV, 10]
    normalize: true
  group: URAV_RMEV
  scale: 0.01762
- from: URAV
  to: IL2V
  map:
    contacts:
    - [URAVR, IL2VR, 3]
    normalize: true
  group: URAV_IL2V
  scale: 0.01762
- from: URAV
  to: IL1V
  map:
    contacts:
    - [URAVR, IL1VR, 9]
    - [URAVL, IL1VL, 6]
    normalize: true
  group: URAV_IL1V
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
  group: URAV_MV
  scale: 0.5285
- from: RIV
  to: SMBV
  map:
    contacts:
    - [RIVR, SMBVL, 1]
    normalize: true
  group: RIV_SMBV
  scale: 0.01762
- from: RIV
  to: RMDD
  map:
    contacts:
    - [RIVR, RMDDL, 1]
    normalize: true
  group: RIV_RMDD
  scale: 0.01762
- from: RIV
  to: RMH
  map:
    contacts:
    - [RIVR, RMHR, 2]
    normalize: true
  group: RIV_RMH
  scale: 0.01762
- from: RIV
  to: MD
  map:
    contacts:
    - [RIVR, MDR07, 1]
    normalize: true
  group: RIV_MD
  scale: 0.5285
- from: AQR
  to: RIA
  map:
    contacts:
    - [AQR, RIAL, 8]
    - [AQR, RIAR, 4]
    normalize: true
  group: AQR_RIA
  scale: 0.01762
- from: AQR
  to: RIR
  map:
    contacts:
    - [AQR, RIR, 1]
    normalize: true
  group: AQR_RIR
  scale: 0.01762
- from: AQR
  to: RIG
  map:
    contacts:
    - [AQR, RIGL, 1]
    normalize: true
  group: AQR_RIG
  scale: 0.01762
- from: AQR
  to: AVB
  map:
    contacts:
    - [AQR, AVBL, 7]
    - [AQR, AVBR, 12]
    normalize: true
  group: AQR_AVB
  scale: 0.01762
- from: AQR
  to: URX
  map:
    contacts:
    - [AQR, URXL, 5]
    normalize: true
  group: AQR_URX
  scale: 0.01762
- from: AQR
  to: BAG
  map:
    contacts:
    - [AQR, BAGL, 8]
    - [AQR, BAGR, 5]
    normalize: true
  group: AQR_BAG
  scale: 0.01762
- from: AQR
  to: PVP
  map:
    contacts:
    - [AQR, PVPR, 1]
    - [AQR, PVPL, 3]
    normalize: true
  group: AQR_PVP
  scale: 0.01762
- from: AQR
  to: AVA
  map:
    contacts:
    - [AQR, AVAL, 4]
    - [AQR, AVAR, 6]
    normalize: true
  group: AQR_AVA
  scale: 0.01762
- from: AQR
  to: AVD
  map:
    contacts:
    - [AQR, AVDL, 3]
    - [AQR, AVDR, 2]
    normalize: true
  group: AQR_AVD
  scale: 0.01762
- from: AQR
  to: PVC
  map:
    contacts:
    - [AQR, PVCL, 1]
    - [AQR, PVCR, 4]
    normalize: true
  group: AQR_PVC
  scale: 0.01762
- from: AQR
  to: AVJ
  map:
    contacts:
    - [AQR, AVJL, 3]
    normalize: true
  group: AQR_AVJ
  scale: 0.01762
- from: AQR
  to: DVA
  map:
    contacts:
    - [AQR, DVA, 6]
    normalize: true
  group: AQR_DVA
  scale: 0.01762
- from: IL1D
  to: RIP
  map:
    contacts:
    - [IL1DL, RIPL, 11]
    - [IL1DR, RIPR, 28]
    normalize: true
  group: IL1D_RIP
  scale: 0.01762
- from: IL1D
  to: RMDD
  map:
    contacts:
    - [IL1DL, RMDDR, 3]
    - [IL1DR, RMDDL, 11]
    normalize: true
  group: IL1D_RMDD
  scale: 0.01762
- from: IL1D
  to: RMDV
  map:
    contacts:
    - [IL1DL, RMDVL, 3]
    - [IL1DR, RMDVR, 32]
    normalize: true
  group: IL1D_RMDV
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
  group: IL1D_MD
  scale: 0.5285
- from: IL1D
  to: IL2D
  map:
    contacts:
    - [IL1DL, IL2DL, 1]
    - [IL1DR, IL2DR, 5]
    normalize: true
  group: IL1D_IL2D
  scale: 0.01762
- from: IL1D
  to: URAD
  map:
    contacts:
    - [IL1DL, URADL, 10]
    - [IL1DR, URADR, 8]
    normalize: true
  group: IL1D_URAD
  scale: 0.01762
- from: IL1D
  to: RME
  map:
    contacts:
    - [IL1DL, RMEL, 1]
    normalize: true
  group: IL1D_RME
  scale: 0.01762
- from: RMG
  to: AIB
  map:
    contacts:
    - [RMGL, AIBR, 2]
    normalize: true
  group: RMG_AIB
  scale: 0.01762
- from: RMG
  to: CEPD
  map:
    contacts:
    - [RMGL, CEPDL, 1]
    normalize: true
  group: RMG_CEPD
  scale: 0.01762
- from: RMG
  to: ADL
  map:
    contacts:
    - [RMGL, ADLL, 1]
    normalize: true
  group: RMG_ADL
  scale: 0.01762
- from: RMG
  to: SIBV
  map:
    contacts:
    - [RMGL, SIBVL, 4]
    - [RMGL, SIBVR, 4]
    normalize: true
  group: RMG_SIBV
  scale: 0.01762
- from: RMG
  to: RID
  map:
    contacts:
    - [RMGL, RID, 2]
    normalize: true
  group: RMG_RID
  scale: 0.01762
- from: RMG
  to: RMH
  map:
    contacts:
    - [RMGL, RMHL, 1]
    - [RMGL, RMHR, 4]
    normalize: true
  group: RMG_RMH
  scale: 0.01762
- from: RMG
  to: SMDD
  map:
    contacts:
    - [RMGL, SMDDR, 2]
    - [RMGL, SMDDL, 1]
    normalize: true
  group: RMG_SMDD
  scale: 0.01762
- from: RMG
  to: PVP
  map:
    contacts:
    - [RMGL, PVPL, 1]
    normalize: true
  group: RMG_PVP
  scale: 0.01762
- from: RMG
  to: RIF
  map:
    contacts:
    - [RMGL, RIFL, 1]
    normalize: true
  group: RMG_RIF
  scale: 0.01762
- from: RMG
  to: AVF
  map:
    contacts:
    - [RMGL, AVFR, 1]
    normalize: true
  group: RMG_AVF
  scale: 0.01762
- from: ALM
  to: CEPV
  map:
    contacts:
    - [ALMR, CEPVR, 3]
    - [ALML, CEPVL, 3]
    normalize: true
  group: ALM_CEPV
  scale: 0.01762
- from: ALM
  to: URB
  map:
    contacts:
    - [ALMR, URBR, 1]
    normalize: true
  group: ALM_URB
  scale: 0.01762
- from: ALM
  to: CEPD
  map:
    contacts:
    - [ALMR, CEPDR, 1]
    - [ALML, CEPDL, 2]
    normalize: true
  group: ALM_CEPD
  scale: 0.01762
- from: ALM
  to: RMDD
  map:
    contacts:
    - [ALMR, RMDDL, 1]
    - [ALML, RMDDR, 1]
    normalize: true
  group: ALM_RMDD
  scale: 0.01762
- from: ALM
  to: SIAD
  map:
    contacts:
    - [ALMR, SIADL, 1]
    normalize: true
  group: ALM_SIAD
  scale: 0.01762
- from: ALM
  to: PVC
  map:
    contacts:
    - [ALMR, PVCR, 10]
    - [ALML, PVCL, 11]
    - [ALML, PVCR, 4]
    normalize: true
  group: ALM_PVC
  scale: 0.01762
- from: ALM
  to: BDU
  map:
    contacts:
    - [ALMR, BDUR, 14]
    - [ALML, BDUL, 15]
    normalize: true
  group: ALM_BDU
  scale: 0.01762
- from: ALM
  to: SMDD
  map:
    contacts:
    - [ALMR, SMDDL, 1]
    normalize: true
  group: ALM_SMDD
  scale: 0.01762
- from: CEPD
  to: RIF
  map:
    contacts:
    - [CEPDR, RIFR, 2]
    normalize: true
  group: CEPD_RIF
  scale: 0.01762
- from: CEPD
  to: URX
  map:
    contacts:
    - [CEPDR, URXR, 2]
    normalize: true
  group: CEPD_URX
  scale: 0.01762
- from: CEPD
  to: RMD
  map:
    contacts:
    - [CEPDR, RMDR, 1]
    normalize: true
  group: CEPD_RMD
  scale: 0.01762
- from: CEPD
  to: BDU
  map:
    contacts:
    - [CEPDR, BDUR, 5]
    normalize: true
  group: CEPD_BDU
  scale: 0.01762
- from: CEPD
  to: IL1
  map:
    contacts:
    - [CEPDR, IL1R, 1]
    normalize: true
  group: CEPD_IL1
  scale: 0.01762
- from: CEPD
  to: SIBV
  map:
    contacts:
    - [CEPDR, SIBVR, 1]
    normalize: true
  group: CEPD_SIBV
  scale: 0.01762
- from: RMDD
  to: RIA
  map:
    contacts:
    - [RMDDL, RIAL, 1]
    normalize: true
  group: RMDD_RIA
  scale: 0.01762
- from: RMDD
  to: AVE
  map:
    contacts:
    - [RMDDL, AVER, 1]
    normalize: true
  group: RMDD_AVE
  scale: 0.01762
- from: RMDD
  to: RMH
  map:
    contacts:
    - [RMDDL, RMHL, 1]
    normalize: true
  group: RMDD_RMH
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
  group: RMDD_RMDV
  scale: 0.01762
- from: RMDD
  to: CEPV
  map:
    contacts:
    - [RMDDL, CEPVL, 2]
    normalize: true
  group: RMDD_CEPV
  scale: 0.01762
- from: RMDD
  to: MV
  map:
    contacts:
    - [RMDDL, MVL01, 1]
    - [RMDDR, MVL01, 2]
    normalize: true
  group: RMDD_MV
  scale: 0.5285
- from: RMDD
  to: IL1
  map:
    contacts:
    - [RMDDL, IL1R, 9]
    normalize: true
  group: RMDD_IL1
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
  group: RMDD_MD
  scale: 0.5285
- from: RMDD
  to: RMEV
  map:
    contacts:
    - [RMDDL, RMEV, 2]
    normalize: true
  group: RMDD_RMEV
  scale: 0.01762
- from: RMDD
  to: IL1D
  map:
    contacts:
    - [RMDDL, IL1DR, 2]
    normalize: true
  group: RMDD_IL1D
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
  group: RMD_RIA
  scale: 0.01762
- from: RMD
  to: OLL
  map:
    contacts:
    - [RMDR, OLLR, 2]
    - [RMDL, OLLR, 3]
    normalize: true
  group: RMD_OLL
  scale: 0.01762
- from: RMD
  to: RMG
  map:
    contacts:
    - [RMDR, RMGL, 1]
    normalize: true
  group: RMD_RMG
  scale: 0.01762
- from: RMD
  to: RMDD
  map:
    contacts:
    - [RMDR, RMDDL, 6]
    - [RMDL, RMDDR, 7]
    normalize: true
  group: RMD_RMDD
  scale: 0.01762
- from: RMD
  to: SMDD
  map:
    contacts:
    - [RMDR, SMDDR, 1]
    - [RMDL, SMDDR, 1]
    normalize: true
  group: RMD_SMDD
  scale: 0.01762
- from: RMD
  to: SIAV
  map:
    contacts:
    - [RMDR, SIAVL, 1]
    normalize: true
  group: RMD_SIAV
  scale: 0.01762
- from: RMD
  to: RMDV
  map:
    contacts:
    - [RMDR, RMDVL, 9]
    - [RMDL, RMDVL, 2]
    - [RMDL, RMDVR, 3]
    normalize: true
  group: RMD_RMDV
  scale: 0.01762
- from: RMD
  to: RIS
  map:
    contacts:
    - [RMDR, RIS, 1]
    - [RMDL, RIS, 1]
    normalize: true
  group: RMD_RIS
  scale: 0.01762
- from: RMD
  to: RIM
  map:
    contacts:
    - [RMDR, RIMR, 1]
    - [RMDL, RIML, 3]
    normalize: true
  group: RMD_RIM
  scale: 0.01762
- from: RMD
  to: IL1
  map:
    contacts:
    - [RMDR, IL1L, 2]
    - [RMDL, IL1L, 1]
    - [RMDL, IL1R, 1]
    normalize: true
  group: RMD_IL1
  scale: 0.01762
- from: RMD
  to: RMD
  map:
    contacts:
    - [RMDR, RMDL, 11]
    - [RMDL, RMDR, 8]
    normalize: true
  group: RMD_RMD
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
  group: RMD_MD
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
  group: RMD_MV
  scale: 0.5285
- from: RMD
  to: AVK
  map:
    contacts:
    - [RMDR, AVKR, 1]
    - [RMDL, AVKR, 1]
    normalize: true
  group: RMD_AVK
  scale: 0.01762
- from: SIAD
  to: SMBD
  map:
    contacts:
    - [SIADL, SMBDL, 18]
    - [SIADR, SMBDR, 17]
    normalize: true
  group: SIAD_SMBD
  scale: 0.01762
- from: SIAD
  to: ALN
  map:
    contacts:
    - [SIADL, ALNR, 4]
    normalize: true
  group: SIAD_ALN
  scale: 0.01762
- from: SIAD
  to: SDQ
  map:
    contacts:
    - [SIADL, SDQR, 4]
    - [SIADR, SDQL, 4]
    normalize: true
  group: SIAD_SDQ
  scale: 0.01762
- from: SIAD
  to: SMDD
  map:
    contacts:
    - [SIADL, SMDDL, 17]
    - [SIADR, SMDDR, 17]
    normalize: true
  group: SIAD_SMDD
  scale: 0.01762
- from: SIAD
  to: RMD
  map:
    contacts:
    - [SIADL, RMDL, 4]
    normalize: true
  group: SIAD_RMD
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
  group: SIAD_MD
  scale: 0.5285
- from: SIAD
  to: SIBD
  map:
    contacts:
    - [SIADL, SIBDL, 4]
    - [SIADR, SIBDR, 4]
    normalize: true
  group: SIAD_SIBD
  scale: 0.01762
- from: SIAD
  to: AVF
  map:
    contacts:
    - [SIADL, AVFR, 1]
    normalize: true
  group: SIAD_AVF
  scale: 0.01762
- from: SIAV
  to: SIBV
  map:
    contacts:
    - [SIAVR, SIBVL, 2]
    - [SIAVL, SIBVR, 2]
    normalize: true
  group: SIAV_SIBV
  scale: 0.01762
- from: SIAV
  to: PLN
  map:
    contacts:
    - [SIAVR, PLNR, 10]
    - [SIAVL, PLNL, 10]
    normalize: true
  group: SIAV_PLN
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
  group: SIAV_MV
  scale: 0.5285
- from: SIAV
  to: RMD
  map:
    contacts:
    - [SIAVR, RMDL, 1]
    normalize: true
  group: SIAV_RMD
  scale: 0.01762
- from: ALN
  to: SAAV
  map:
    contacts:
    - [ALNL, SAAVL, 8]
    - [ALNR, SAAVR, 6]
    normalize: true
  group: ALN_SAAV
  scale: 0.01762
- from: ALN
  to: RIA
  map:
    contacts:
    - [ALNL, RIAL, 1]
    normalize: true
  group: ALN_RIA
  scale: 0.01762
- from: ALN
  to: SMDV
  map:
    contacts:
    - [ALNL, SMDVL, 1]
    - [ALNR, SMDVL, 2]
    normalize: true
  group: ALN_SMDV
  scale: 0.01762
- from: ALN
  to: SMBD
  map:
    contacts:
    - [ALNL, SMBDR, 7]
    - [ALNR, SMBDL, 4]
    normalize: true
  group: ALN_SMBD
  scale: 0.01762
- from: ALN
  to: RMG
  map:
    contacts:
    - [ALNL, RMGL, 1]
    normalize: true
  group: ALN_RMG
  scale: 0.01762
- from: ALN
  to: RMDD
  map:
    contacts:
    - [ALNL, RMDDR, 1]
    normalize: true
  group: ALN_RMDD
  scale: 0.01762
- from: ALN
  to: RMH
  map:
    contacts:
    - [ALNL, RMHL, 1]
    normalize: true
  group: ALN_RMH
  scale: 0.01762
- from: ALN
  to: SIAD
  map:
    contacts:
    - [ALNL, SIADR, 1]
    normalize: true
  group: ALN_SIAD
  scale: 0.01762
- from: RMDD
  to: RMDD
  map:
    contacts:
    - [RMDDR, RMDDL, 1]
    normalize: true
  group: RMDD_RMDD
  scale: 0.01762
- from: RMH
  to: SAAV
  map:
    contacts:
    - [RMHL, SAAVL, 1]
    normalize: true
  group: RMH_SAAV
  scale: 0.01762
- from: RMH
  to: URX
  map:
    contacts:
    - [RMHL, URXR, 1]
    normalize: true
  group: RMH_URX
  scale: 0.01762
- from: RMH
  to: AVA
  map:
    contacts:
    - [RMHL, AVAR, 1]
    normalize: true
  group: RMH_AVA
  scale: 0.01762
- from: RMH
  to: RIC
  map:
    contacts:
    - [RMHL, RICL, 1]
    - [RMHL, RICR, 1]
    normalize: true
  group: RMH_RIC
  scale: 0.01762
- from: RMH
  to: RID
  map:
    contacts:
    - [RMHL, RID, 1]
    normalize: true
  group: RMH_RID
  scale: 0.01762
- from: RMH
  to: RMDD
  map:
    contacts:
    - [RMHL, RMDDL, 2]
    normalize: true
  group: RMH_RMDD
  scale: 0.01762
- from: RMH
  to: RMD
  map:
    contacts:
    - [RMHL, RMDR, 1]
    - [RMHR, RMDR, 1]
    - [RMHR, RMDL, 4]
    normalize: true
  group: RMH_RMD
  scale: 0.01762
- from: RMH
  to: IL1
  map:
    contacts:
    - [RMHL, IL1R, 2]
    normalize: true
  group: RMH_IL1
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
  group: RMH_MD
  scale: 0.5285
- from: SIAD
  to: CEPD
  map:
    contacts:
    - [SIADR, CEPDL, 1]
    normalize: true
  group: SIAD_CEPD
  scale: 0.01762
- from: SIAD
  to: AVA
  map:
    contacts:
    - [SIADR, AVAL, 1]
    normalize: true
  group: SIAD_AVA
  scale: 0.01762
- from: SIAD
  to: ALM
  map:
    contacts:
    - [SIADR, ALML, 1]
    normalize: true
  group: SIAD_ALM
  scale: 0.01762
- from: SIAD
  to: IL1V
  map:
    contacts:
    - [SIADR, IL1VR, 1]
    normalize: true
  group: SIAD_IL1V
  scale: 0.01762
- from: ALN
  to: AVA
  map:
    contacts:
    - [ALNR, AVAL, 6]
    normalize: true
  group: ALN_AVA
  scale: 0.01762
- from: ALN
  to: RIM
  map:
    contacts:
    - [ALNR, RIML, 5]
    normalize: true
  group: ALN_RIM
  scale: 0.01762
- from: ALN
  to: ADE
  map:
    contacts:
    - [ALNR, ADER, 1]
    normalize: true
  group: ALN_ADE
  scale: 0.01762
- from: ALN
  to: SMDD
  map:
    contacts:
    - [ALNR, SMDDR, 1]
    normalize: true
  group: ALN_SMDD
  scale: 0.01762
- from: ADE
  to: CEPV
  map:
    contacts:
    - [ADER, CEPVR, 1]
    - [ADEL, CEPVL, 1]
    normalize: true
  group: ADE_CEPV
  scale: 0.01762
- from: ADE
  to: ASI
  map:
    contacts:
    - [ADER, ASIR, 1]
    normalize: true
  group: ADE_ASI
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
  group: ADE_RIG
  scale: 0.01762
- from: ADE
  to: RIA
  map:
    contacts:
    - [ADER, RIAR, 1]
    - [ADEL, RIAL, 2]
    normalize: true
  group: ADE_RIA
  scale: 0.01762
- from: ADE
  to: IL2
  map:
    contacts:
    - [ADER, IL2R, 1]
    - [ADEL, IL2L, 5]
    normalize: true
  group: ADE_IL2
  scale: 0.01762
- from: ADE
  to: OLL
  map:
    contacts:
    - [ADER, OLLR, 3]
    - [ADEL, OLLL, 6]
    normalize: true
  group: ADE_OLL
  scale: 0.01762
- from: ADE
  to: URX
  map:
    contacts:
    - [ADER, URXR, 2]
    normalize: true
  group: ADE_URX
  scale: 0.01762
- from: ADE
  to: ADA
  map:
    contacts:
    - [ADER, ADAR, 1]
    - [ADEL, ADAL, 1]
    normalize: true
  group: ADE_ADA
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
  group: ADE_AVA
  scale: 0.01762
- from: ADE
  to: AVD
  map:
    contacts:
    - [ADER, AVDR, 5]
    - [ADEL, AVDL, 2]
    normalize: true
  group: ADE_AVD
  scale: 0.01762
- from: ADE
  to: RMG
  map:
    contacts:
    - [ADER, RMGR, 5]
    - [ADEL, RMGL, 7]
    normalize: true
  group: ADE_RMG
  scale: 0.01762
- from: ADE
  to: AVE
  map:
    contacts:
    - [ADER, AVER, 4]
    - [ADEL, AVEL, 3]
    normalize: true
  group: ADE_AVE
  scale: 0.01762
- from: ADE
  to: AVJ
  map:
    contacts:
    - [ADER, AVJR, 1]
    normalize: true
  group: ADE_AVJ
  scale: 0.01762
- from: ADE
  to: URB
  map:
    contacts:
    - [ADER, URBR, 1]
    - [ADEL, URBL, 2]
    normalize: true
  group: ADE_URB
  scale: 0.01762
- from: ADE
  to: CEPD
  map:
    contacts:
    - [ADER, CEPDR, 5]
    - [ADEL, CEPDL, 1]
    normalize: true
  group: ADE_CEPD
  scale: 0.01762
- from: ADE
  to: RMD
  map:
    contacts:
    - [ADER, RMDR, 6]
    - [ADER, RMDL, 1]
    - [ADEL, RMDL, 11]
    normalize: true
  group: ADE_RMD
  scale: 0.01762
- from: ADE
  to: ALN
  map:
    contacts:
    - [ADER, ALNR, 1]
    normalize: true
  group: ADE_ALN
  scale: 0.01762
- from: ADE
  to: FLP
  map:
    contacts:
    - [ADER, FLPL, 1]
    - [ADER, FLPR, 4]
    - [ADEL, FLPL, 4]
    normalize: true
  group: ADE_FLP
  scale: 0.01762
- from: ADE
  to: ADE
  map:
    contacts:
    - [ADER, ADEL, 3]
    - [ADEL, ADER, 5]
    - [ADEL, ADEL, 2]
    normalize: true
  group: ADE_ADE
  scale: 0.01762
- from: ADE
  to: IL1
  map:
    contacts:
    - [ADER, IL1R, 1]
    - [ADEL, IL1L, 3]
    normalize: true
  group: ADE_IL1
  scale: 0.01762
- from: ADE
  to: SMDV
  map:
    contacts:
    - [ADER, SMDVR, 1]
    normalize: true
  group: ADE_SMDV
  scale: 0.01762
- from: ADE
  to: MD
  map:
    contacts:
    - [ADER, MDR04, 1]
    - [ADEL, MDL03, 1]
    - [ADEL, MDL05, 1]
    normalize: true
  group: ADE_MD
  scale: 0.5285
- from: SAAV
  to: RIP
  map:
    contacts:
    - [SAAVR, RIPL, 12]
    normalize: true
  group: SAAV_RIP
  scale: 0.01762
- from: SAAV
  to: ASI
  map:
    contacts:
    - [SAAVR, ASIR, 1]
    normalize: true
  group: SAAV_ASI
  scale: 0.01762
- from: SAAV
  to: AVB
  map:
    contacts:
    - [SAAVR, AVBL, 1]
    normalize: true
  group: SAAV_AVB
  scale: 0.01762
- from: SAAV
  to: RIA
  map:
    contacts:
    - [SAAVR, RIAR, 1]
    normalize: true
  group: SAAV_RIA
  scale: 0.01762
- from: SAAV
  to: IL1D
  map:
    contacts:
    - [SAAVR, IL1DL, 12]
    normalize: true
  group: SAAV_IL1D
  scale: 0.01762
- from: SAAV
  to: ALN
  map:
    contacts:
    - [SAAVR, ALNR, 1]
    normalize: true
  group: SAAV_ALN
  scale: 0.01762
- from: SAAV
  to: SAAV
  map:
    contacts:
    - [SAAVR, SAAVR, 1]
    normalize: true
  group: SAAV_SAAV
  scale: 0.01762
- from: SAAV
  to: RMEV
  map:
    contacts:
    - [SAAVR, RMEV, 1]
    normalize: true
  group: SAAV_RMEV
  scale: 0.01762
- from: SMDD
  to: ASG
  map:
    contacts:
    - [SMDDR, ASGL, 1]
    normalize: true
  group: SMDD_ASG
  scale: 0.01762
- from: SMDD
  to: RIB
  map:
    contacts:
    - [SMDDR, RIBL, 1]
    normalize: true
  group: SMDD_RIB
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
  group: SMDD_RIA
  scale: 0.01762
- from: SMDD
  to: ASJ
  map:
    contacts:
    - [SMDDR, ASJL, 1]
    normalize: true
  group: SMDD_ASJ
  scale: 0.01762
- from: SMDD
  to: AIZ
  map:
    contacts:
    - [SMDDR, AIZR, 2]
    normalize: true
  group: SMDD_AIZ
  scale: 0.01762
- from: SMDD
  to: RIV
  map:
    contacts:
    - [SMDDR, RIVL, 1]
    - [SMDDL, RIVR, 1]
    normalize: true
  group: SMDD_RIV
  scale: 0.01762
- from: SMDD
  to: SMDV
  map:
    contacts:
    - [SMDDR, SMDVL, 5]
    - [SMDDL, SMDVL, 2]
    - [SMDDL, SMDVR, 17]
    normalize: true
  group: SMDD_SMDV
  scale: 0.01762
- from: SMDD
  to: SMBD
  map:
    contacts:
    - [SMDDR, SMBDR, 3]
    - [SMDDL, SMBDL, 3]
    normalize: true
  group: SMDD_SMBD
  scale: 0.01762
- from: SMDD
  to: AVE
  map:
    contacts:
    - [SMDDR, AVER, 1]
    - [SMDDL, AVER, 1]
    - [SMDDL, AVEL, 1]
    normalize: true
  group: SMDD_AVE
  scale: 0.01762
- from: SMDD
  to: RMD
  map:
    contacts:
    - [SMDDR, RMDR, 1]
    - [SMDDL, RMDR, 1]
    - [SMDDL, RMDL, 3]
    normalize: true
  group: SMDD_RMD
  scale: 0.01762
- from: SMDD
  to: ALN
  map:
    contacts:
    - [SMDDR, ALNL, 1]
    - [SMDDR, ALNR, 2]
    normalize: true
  group: SMDD_ALN
  scale: 0.01762
- from: SMDD
  to: SIAD
  map:
    contacts:
    - [SMDDR, SIADR, 14]
    - [SMDDL, SIADL, 14]
    normalize: true
  group: SMDD_SIAD
  scale: 0.01762
- from: SMDD
  to: RIS
  map:
    contacts:
    - [SMDDR, RIS, 3]
    - [SMDDL, RIS, 2]
    normalize: true
  group: SMDD_RIS
  scale: 0.01762
- from: SMDD
  to: SMDD
  map:
    contacts:
    - [SMDDR, SMDDL, 4]
    - [SMDDL, SMDDR, 1]
    normalize: true
  group: SMDD_SMDD
  scale: 0.01762
- from: SMDD
  to: RIM
  map:
    contacts:
    - [SMDDR, RIMR, 3]
    - [SMDDL, RIML, 2]
    - [SMDDL, RIMR, 1]
    normalize: true
  group: SMDD_RIM
  scale: 0.01762
- from: SMDD
  to: SIBD
  map:
    contacts:
    - [SMDDR, SIBDR, 14]
    - [SMDDL, SIBDL, 14]
    normalize: true
  group: SMDD_SIBD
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
  group: SMDD_MD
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
  group: SMDD_MV
  scale: 0.5285
- from: PLN
  to: SMBV
  map:
    contacts:
    - [PLNL, SMBVL, 10]
    - [PLNR, SMBVR, 10]
    normalize: true
  group: PLN_SMBV
  scale: 0.01762
- from: PLN
  to: SAAD
  map:
    contacts:
    - [PLNL, SAADL, 5]
    - [PLNR, SAADR, 8]
    normalize: true
  group: PLN_SAAD
  scale: 0.01762
- from: PLN
  to: SIAV
  map:
    contacts:
    - [PLNL, SIAVL, 10]
    - [PLNR, SIAVR, 10]
    normalize: true
  group: PLN_SIAV
  scale: 0.01762
- from: SAAD
  to: AIB
  map:
    contacts:
    - [SAADL, AIBL, 1]
    - [SAADR, AIBL, 1]
    - [SAADR, AIBR, 1]
    normalize: true
  group: SAAD_AIB
  scale: 0.01762
- from: SAAD
  to: RIG
  map:
    contacts:
    - [SAADL, RIGL, 1]
    normalize: true
  group: SAAD_RIG
  scale: 0.01762
- from: SAAD
  to: OLL
  map:
    contacts:
    - [SAADL, OLLR, 4]
    - [SAADR, OLLL, 3]
    normalize: true
  group: SAAD_OLL
  scale: 0.01762
- from: SAAD
  to: AVA
  map:
    contacts:
    - [SAADL, AVAL, 17]
    - [SAADR, AVAL, 1]
    - [SAADR, AVAR, 26]
    normalize: true
  group: SAAD_AVA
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
  group: SAAD_RIM
  scale: 0.01762
- from: SAAD
  to: RIV
  map:
    contacts:
    - [SAADL, RIVR, 1]
    normalize: true
  group: SAAD_RIV
  scale: 0.01762
- from: SAAD
  to: SABD
  map:
    contacts:
    - [SAADL, SABD, 2]
    - [SAADR, SABD, 2]
    normalize: true
  group: SAAD_SABD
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
  group: SAAD_MD
  scale: 0.5285
- from: SAAD
  to: RMDV
  map:
    contacts:
    - [SAADL, RMDVR, 1]
    normalize: true
  group: SAAD_RMDV
  scale: 0.01762
- from: SAAD
  to: SIBV
  map:
    contacts:
    - [SAADL, SIBVR, 1]
    normalize: true
  group: SAAD_SIBV
  scale: 0.01762
- from: SAAD
  to: RMF
  map:
    contacts:
    - [SAADL, RMFR, 1]
    - [SAADR, RMFL, 5]
    - [SAADR, RMFR, 1]
    normalize: true
  group: SAAD_RMF
  scale: 0.01762
- from: SIAV
  to: SMBV
  map:
    contacts:
    - [SIAVL, SMBVL, 2]
    normalize: true
  group: SIAV_SMBV
  scale: 0.01762
- from: SIAV
  to: IL2
  map:
    contacts:
    - [SIAVL, IL2L, 1]
    normalize: true
  group: SIAV_IL2
  scale: 0.01762
- from: SIAV
  to: ADE
  map:
    contacts:
    - [SIAVL, ADEL, 1]
    normalize: true
  group: SIAV_ADE
  scale: 0.01762
- from: SIAV
  to: SMDV
  map:
    contacts:
    - [SIAVL, SMDVR, 10]
    normalize: true
  group: SIAV_SMDV
  scale: 0.01762
- from: PLN
  to: SAAV
  map:
    contacts:
    - [PLNR, SAAVL, 1]
    normalize: true
  group: PLN_SAAV
  scale: 0.01762
- from: PLN
  to: SMDV
  map:
    contacts:
    - [PLNR, SMDVL, 2]
    normalize: true
  group: PLN_SMDV
  scale: 0.01762
- from: PLN
  to: RMDV
  map:
    contacts:
    - [PLNR, RMDVL, 1]
    normalize: true
  group: PLN_RMDV
  scale: 0.01762
- from: SAAD
  to: SMDV
  map:
    contacts:
    - [SAADR, SMDVL, 5]
    normalize: true
  group: SAAD_SMDV
  scale: 0.01762
- from: SAAD
  to: SMBD
  map:
    contacts:
    - [SAADR, SMBDR, 2]
    normalize: true
  group: SAAD_SMBD
  scale: 0.01762
- from: SAAD
  to: SMBV
  map:
    contacts:
    - [SAADR, SMBVR, 1]
    normalize: true
  group: SAAD_SMBV
  scale: 0.01762
- from: SAAD
  to: RMG
  map:
    contacts:
    - [SAADR, RMGL, 1]
    normalize: true
  group: SAAD_RMG
  scale: 0.01762
- from: SAAD
  to: PLN
  map:
    contacts:
    - [SAADR, PLNR, 1]
    normalize: true
  group: SAAD_PLN
  scale: 0.01762
- from: RMDV
  to: CEPD
  map:
    contacts:
    - [RMDVL, CEPDL, 2]
    - [RMDVR, CEPDR, 2]
    normalize: true
  group: RMDV_CEPD
  scale: 0.01762
- from: RMDV
  to: URYV
  map:
    contacts:
    - [RMDVL, URYVR, 1]
    normalize: true
  group: RMDV_URYV
  scale: 0.01762
- from: RMDV
  to: OLQV
  map:
    contacts:
    - [RMDVL, OLQVR, 3]
    - [RMDVR, OLQVL, 2]
    normalize: true
  group: RMDV_OLQV
  scale: 0.01762
- from: RMDV
  to: AVE
  map:
    contacts:
    - [RMDVL, AVER, 2]
    normalize: true
  group: RMDV_AVE
  scale: 0.01762
- from: RMDV
  to: RMD
  map:
    contacts:
    - [RMDVL, RMDR, 2]
    normalize: true
  group: RMDV_RMD
  scale: 0.01762
- from: RMDV
  to: SIAV
  map:
    contacts:
    - [RMDVL, SIAVR, 2]
    - [RMDVR, SIAVL, 2]
    normalize: true
  group: RMDV_SIAV
  scale: 0.01762
- from: RMDV
  to: RMDD
  map:
    contacts:
    - [RMDVL, RMDDR, 41]
    - [RMDVR, RMDDL, 43]
    normalize: true
  group: RMDV_RMDD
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
  group: RMDV_MV
  scale: 0.5285
- from: RMDV
  to: SIBD
  map:
    contacts:
    - [RMDVL, SIBDR, 1]
    normalize: true
  group: RMDV_SIBD
  scale: 0.01762
- from: RMDV
  to: IL1
  map:
    contacts:
    - [RMDVL, IL1R, 2]
    - [RMDVR, IL1L, 1]
    normalize: true
  group: RMDV_IL1
  scale: 0.01762
- from: RMDV
  to: IL2V
  map:
    contacts:
    - [RMDVL, IL2VR, 1]
    normalize: true
  group: RMDV_IL2V
  scale: 0.01762
- from: RMDV
  to: RMDV
  map:
    contacts:
    - [RMDVL, RMDVR, 1]
    - [RMDVR, RMDVR, 2]
    normalize: true
  group: RMDV_RMDV
  scale: 0.01762
- from: SDQ
  to: RMF
  map:
    contacts:
    - [SDQL, RMFL, 3]
    normalize: true
  group: SDQ_RMF
  scale: 0.01762
- from: SDQ
  to: AIB
  map:
    contacts:
    - [SDQL, AIBR, 2]
    - [SDQR, AIBL, 8]
    normalize: true
  group: SDQ_AIB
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
  group: SDQ_AVB
  scale: 0.01762
- from: SDQ
  to: SMBD
  map:
    contacts:
    - [SDQL, SMBDR, 11]
    normalize: true
  group: SDQ_SMBD
  scale: 0.01762
- from: SDQ
  to: AVA
  map:
    contacts:
    - [SDQL, AVAL, 6]
    - [SDQL, AVAR, 8]
    - [SDQR, AVAL, 8]
    normalize: true
  group: SDQ_AVA
  scale: 0.01762
- from: SDQ
  to: AVD
  map:
    contacts:
    - [SDQL, AVDL, 3]
    normalize: true
  group: SDQ_AVD
  scale: 0.01762
- from: SDQ
  to: PVC
  map:
    contacts:
    - [SDQL, PVCL, 1]
    normalize: true
  group: SDQ_PVC
  scale: 0.01762
- from: SDQ
  to: RIC
  map:
    contacts:
    - [SDQL, RICR, 3]
    - [SDQR, RICL, 1]
    - [SDQR, RICR, 3]
    normalize: true
  group: SDQ_RIC
  scale: 0.01762
- from: SDQ
  to: RIP
  map:
    contacts:
    - [SDQL, RIPR, 1]
    normalize: true
  group: SDQ_RIP
  scale: 0.01762
- from: SDQ
  to: SIBV
  map:
    contacts:
    - [SDQL, SIBVL, 1]
    normalize: true
  group: SDQ_SIBV
  scale: 0.01762
- from: SDQ
  to: AVE
  map:
    contacts:
    - [SDQL, AVEL, 1]
    normalize: true
  group: SDQ_AVE
  scale: 0.01762
- from: SDQ
  to: SIAD
  map:
    contacts:
    - [SDQL, SIADR, 2]
    - [SDQR, SIADL, 2]
    normalize: true
  group: SDQ_SIAD
  scale: 0.01762
- from: SDQ
  to: SAAD
  map:
    contacts:
    - [SDQL, SAADR, 2]
    normalize: true
  group: SDQ_SAAD
  scale: 0.01762
- from: SDQ
  to: ALM
  map:
    contacts:
    - [SDQL, ALML, 1]
    - [SDQR, ALML, 1]
    normalize: true
  group: SDQ_ALM
  scale: 0.01762
- from: SDQ
  to: FLP
  map:
    contacts:
    - [SDQL, FLPL, 2]
    normalize: true
  group: SDQ_FLP
  scale: 0.01762
- from: SDQ
  to: DVA
  map:
    contacts:
    - [SDQL, DVA, 1]
    - [SDQR, DVA, 10]
    normalize: true
  group: SDQ_DVA
  scale: 0.01762
- from: SDQ
  to: RIS
  map:
    contacts:
    - [SDQL, RIS, 8]
    normalize: true
  group: SDQ_RIS
  scale: 0.01762
- from: SDQ
  to: PVR
  map:
    contacts:
    - [SDQL, PVR, 1]
    normalize: true
  group: SDQ_PVR
  scale: 0.01762
- from: ALM
  to: SMBD
  map:
    contacts:
    - [ALML, SMBDR, 2]
    normalize: true
  group: ALM_SMBD
  scale: 0.01762
- from: ALM
  to: AIM
  map:
    contacts:
    - [ALML, AIML, 1]
    normalize: true
  group: ALM_AIM
  scale: 0.01762
- from: ALM
  to: AVD
  map:
    contacts:
    - [ALML, AVDR, 3]
    normalize: true
  group: ALM_AVD
  scale: 0.01762
- from: ALM
  to: RIC
  map:
    contacts:
    - [ALML, RICL, 2]
    - [ALML, RICR, 3]
    normalize: true
  group: ALM_RIC
  scale: 0.01762
- from: ALM
  to: AVE
  map:
    contacts:
    - [ALML, AVEL, 3]
    normalize: true
  group: ALM_AVE
  scale: 0.01762
- from: ALM
  to: RMG
  map:
    contacts:
    - [ALML, RMGL, 3]
    normalize: true
  group: ALM_RMG
  scale: 0.01762
- from: ALM
  to: SDQ
  map:
    contacts:
    - [ALML, SDQL, 2]
    normalize: true
  group: ALM_SDQ
  scale: 0.01762
- from: ALM
  to: ALM
  map:
    contacts:
    - [ALML, ALML, 1]
    normalize: true
  group: ALM_ALM
  scale: 0.01762
- from: ALM
  to: RIF
  map:
    contacts:
    - [ALML, RIFL, 2]
    normalize: true
  group: ALM_RIF
  scale: 0.01762
- from: FLP
  to: AIB
  map:
    contacts:
    - [FLPL, AIBL, 3]
    - [FLPL, AIBR, 3]
    normalize: true
  group: FLP_AIB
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
  group: FLP_AVB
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
  group: FLP_AVA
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
  group: FLP_AVD
  scale: 0.01762
- from: FLP
  to: ADE
  map:
    contacts:
    - [FLPL, ADER, 3]
    - [FLPL, ADEL, 22]
    - [FLPR, ADER, 6]
    normalize: true
  group: FLP_ADE
  scale: 0.01762
- from: FLP
  to: DVA
  map:
    contacts:
    - [FLPL, DVA, 1]
    - [FLPR, DVA, 6]
    normalize: true
  group: FLP_DVA
  scale: 0.01762
- from: FLP
  to: RIS
  map:
    contacts:
    - [FLPL, RIS, 1]
    normalize: true
  group: FLP_RIS
  scale: 0.01762
- from: FLP
  to: PVC
  map:
    contacts:
    - [FLPL, PVCR, 6]
    - [FLPR, PVCL, 2]
    normalize: true
  group: FLP_PVC
  scale: 0.01762
- from: FLP
  to: FLP
  map:
    contacts:
    - [FLPL, FLPR, 2]
    - [FLPR, FLPL, 14]
    normalize: true
  group: FLP_FLP
  scale: 0.01762
- from: FLP
  to: DD
  map:
    contacts:
    - [FLPL, DD1, 6]
    normalize: true
  group: FLP_DD
  scale: 0.01762
- from: FLP
  to: VA
  map:
    contacts:
    - [FLPL, VA1, 5]
    normalize: true
  group: FLP_VA
  scale: 0.01762
- from: DVA
  to: AIZ
  map:
    contacts:
    - [DVA, AIZL, 5]
    - [DVA, AIZR, 3]
    normalize: true
  group: DVA_AIZ
  scale: 0.01762
- from: DVA
  to: SAAV
  map:
    contacts:
    - [DVA, SAAVL, 3]
    - [DVA, SAAVR, 1]
    normalize: true
  group: DVA_SAAV
  scale: 0.01762
- from: DVA
  to: RIA
  map:
    contacts:
    - [DVA, RIAL, 3]
    - [DVA, RIAR, 4]
    normalize: true
  group: DVA_RIA
  scale: 0.01762
- from: DVA
  to: RIR
  map:
    contacts:
    - [DVA, RIR, 4]
    normalize: true
  group: DVA_RIR
  scale: 0.01762
- from: DVA
  to: AUA
  map:
    contacts:
    - [DVA, AUAR, 8]
    - [DVA, AUAL, 4]
    normalize: true
  group: DVA_AUA
  scale: 0.01762
- from: DVA
  to: AVB
  map:
    contacts:
    - [DVA, AVBL, 1]
    - [DVA, AVBR, 1]
    normalize: true
  group: DVA_AVB
  scale: 0.01762
- from: DVA
  to: SMBD
  map:
    contacts:
    - [DVA, SMBDL, 6]
    - [DVA, SMBDR, 6]
    normalize: true
  group: DVA_SMBD
  scale: 0.01762
- from: DVA
  to: SMBV
  map:
    contacts:
    - [DVA, SMBVL, 5]
    - [DVA, SMBVR, 6]
    normalize: true
  group: DVA_SMBV
  scale: 0.01762
- from: DVA
  to: URX
  map:
    contacts:
    - [DVA, URXL, 1]
    normalize: true
  group: DVA_URX
  scale: 0.01762
- from: DVA
  to: SMDV
  map:
    contacts:
    - [DVA, SMDVL, 1]
    normalize: true
  group: DVA_SMDV
  scale: 0.01762
- from: DVA
  to: PVP
  map:
    contacts:
    - [DVA, PVPR, 3]
    normalize: true
  group: DVA_PVP
  scale: 0.01762
- from: DVA
  to: AVA
  map:
    contacts:
    - [DVA, AVAL, 6]
    - [DVA, AVAR, 2]
    normalize: true
  group: DVA_AVA
  scale: 0.01762
- from: DVA
  to: AVD
  map:
    contacts:
    - [DVA, AVDR, 2]
    normalize: true
  group: DVA_AVD
  scale: 0.01762
- from: DVA
  to: AVE
  map:
    contacts:
    - [DVA, AVER, 17]
    - [DVA, AVEL, 19]
    normalize: true
  group: DVA_AVE
  scale: 0.01762
- from: DVA
  to: PVC
  map:
    contacts:
    - [DVA, PVCL, 4]
    - [DVA, PVCR, 1]
    normalize: true
  group: DVA_PVC
  scale: 0.01762
- from: DVA
  to: AQR
  map:
    contacts:
    - [DVA, AQR, 6]
    normalize: true
  group: DVA_AQR
  scale: 0.01762
- from: DVA
  to: SAAD
  map:
    contacts:
    - [DVA, SAADR, 5]
    normalize: true
  group: DVA_SAAD
  scale: 0.01762
- from: DVA
  to: PVR
  map:
    contacts:
    - [DVA, PVR, 2]
    normalize: true
  group: DVA_PVR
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
  group: DVA_DB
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
  group: DVA_VA
  scale: 0.01762
- from: DVA
  to: PDE
  map:
    contacts:
    - [DVA, PDEL, 2]
    normalize: true
  group: DVA_PDE
  scale: 0.01762
- from: DVA
  to: VB
  map:
    contacts:
    - [DVA, VB1, 1]
    - [DVA, VB7, 1]
    - [DVA, VB11, 2]
    normalize: true
  group: DVA_VB
  scale: 0.01762
- from: DVA
  to: URYD
  map:
    contacts:
    - [DVA, URYDL, 3]
    normalize: true
  group: DVA_URYD
  scale: 0.01762
- from: DVA
  to: RIM
  map:
    contacts:
    - [DVA, RIMR, 5]
    normalize: true
  group: DVA_RIM
  scale: 0.01762
- from: DVA
  to: SABD
  map:
    contacts:
    - [DVA, SABD, 2]
    normalize: true
  group: DVA_SABD
  scale: 0.01762
- from: DVA
  to: DA
  map:
    contacts:
    - [DVA, DA2, 1]
    normalize: true
  group: DVA_DA
  scale: 0.01762
- from: DVA
  to: MV
  map:
    contacts:
    - [DVA, MVL22, 2]
    normalize: true
  group: DVA_MV
  scale: 0.5285
- from: RIS
  to: CEPV
  map:
    contacts:
    - [RIS, CEPVR, 4]
    - [RIS, CEPVL, 7]
    normalize: true
  group: RIS_CEPV
  scale: 0.01762
- from: RIS
  to: RIB
  map:
    contacts:
    - [RIS, RIBL, 8]
    - [RIS, RIBR, 18]
    normalize: true
  group: RIS_RIB
  scale: 0.01762
- from: RIS
  to: CEPD
  map:
    contacts:
    - [RIS, CEPDL, 4]
    - [RIS, CEPDR, 1]
    normalize: true
  group: RIS_CEPD
  scale: 0.01762
- from: RIS
  to: URYV
  map:
    contacts:
    - [RIS, URYVR, 5]
    normalize: true
  group: RIS_URYV
  scale: 0.01762
- from: RIS
  to: OLL
  map:
    contacts:
    - [RIS, OLLR, 5]
    normalize: true
  group: RIS_OLL
  scale: 0.01762
- from: RIS
  to: SMDV
  map:
    contacts:
    - [RIS, SMDVL, 1]
    - [RIS, SMDVR, 1]
    normalize: true
  group: RIS_SMDV
  scale: 0.01762
- from: RIS
  to: RIM
  map:
    contacts:
    - [RIS, RIML, 10]
    - [RIS, RIMR, 15]
    normalize: true
  group: RIS_RIM
  scale: 0.01762
- from: RIS
  to: AVE
  map:
    contacts:
    - [RIS, AVER, 18]
    - [RIS, AVEL, 17]
    normalize: true
  group: RIS_AVE
  scale: 0.01762
- from: RIS
  to: RMDD
  map:
    contacts:
    - [RIS, RMDDL, 1]
    - [RIS, RMDDR, 1]
    normalize: true
  group: RIS_RMDD
  scale: 0.01762
- from: RIS
  to: RMD
  map:
    contacts:
    - [RIS, RMDR, 16]
    - [RIS, RMDL, 10]
    normalize: true
  group: RIS_RMD
  scale: 0.01762
- from: RIS
  to: SMDD
  map:
    contacts:
    - [RIS, SMDDR, 6]
    - [RIS, SMDDL, 1]
    normalize: true
  group: RIS_SMDD
  scale: 0.01762
- from: RIS
  to: RIS
  map:
    contacts:
    - [RIS, RIS, 3]
    normalize: true
  group: RIS_RIS
  scale: 0.01762
- from: RIS
  to: AVK
  map:
    contacts:
    - [RIS, AVKL, 6]
    - [RIS, AVKR, 13]
    normalize: true
  group: RIS_AVK
  scale: 0.01762
- from: RIS
  to: AVL
  map:
    contacts:
    - [RIS, AVL, 9]
    normalize: true
  group: RIS_AVL
  scale: 0.01762
- from: RIS
  to: RMEV
  map:
    contacts:
    - [RIS, RMEV, 3]
    normalize: true
  group: RIS_RMEV
  scale: 0.01762
- from: RIS
  to: URYD
  map:
    contacts:
    - [RIS, URYDR, 1]
    normalize: true
  group: RIS_URYD
  scale: 0.01762
- from: PVR
  to: RIP
  map:
    contacts:
    - [PVR, RIPL, 16]
    - [PVR, RIPR, 19]
    normalize: true
  group: PVR_RIP
  scale: 0.01762
- from: PVR
  to: CEPV
  map:
    contacts:
    - [PVR, CEPVR, 2]
    normalize: true
  group: PVR_CEPV
  scale: 0.01762
- from: PVR
  to: AVB
  map:
    contacts:
    - [PVR, AVBL, 17]
    - [PVR, AVBR, 17]
    normalize: true
  group: PVR_AVB
  scale: 0.01762
- from: PVR
  to: ADA
  map:
    contacts:
    - [PVR, ADAR, 1]
    normalize: true
  group: PVR_ADA
  scale: 0.01762
- from: PVR
  to: PVC
  map:
    contacts:
    - [PVR, PVCL, 4]
    normalize: true
  group: PVR_PVC
  scale: 0.01762
- from: PVR
  to: AVJ
  map:
    contacts:
    - [PVR, AVJL, 11]
    - [PVR, AVJR, 5]
    normalize: true
  group: PVR_AVJ
  scale: 0.01762
- from: PVR
  to: ALM
  map:
    contacts:
    - [PVR, ALMR, 2]
    normalize: true
  group: PVR_ALM
  scale: 0.01762
- from: PVR
  to: DVA
  map:
    contacts:
    - [PVR, DVA, 2]
    normalize: true
  group: PVR_DVA
  scale: 0.01762
- from: PVR
  to: PVR
  map:
    contacts:
    - [PVR, PVR, 1]
    normalize: true
  group: PVR_PVR
  scale: 0.01762
- from: PVR
  to: SDQ
  map:
    contacts:
    - [PVR, SDQR, 5]
    normalize: true
  group: PVR_SDQ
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
  group: PVR_DB
  scale: 0.01762
- from: PVR
  to: AVK
  map:
    contacts:
    - [PVR, AVKL, 1]
    normalize: true
  group: PVR_AVK
  scale: 0.01762
- from: PVR
  to: VB
  map:
    contacts:
    - [PVR, VB3, 2]
    - [PVR, VB7, 1]
    normalize: true
  group: PVR_VB
  scale: 0.01762
- from: PVR
  to: PVM
  map:
    contacts:
    - [PVR, PVM, 1]
    normalize: true
  group: PVR_PVM
  scale: 0.01762
- from: PVR
  to: PDE
  map:
    contacts:
    - [PVR, PDER, 1]
    normalize: true
  group: PVR_PDE
  scale: 0.01762
- from: PVR
  to: SABD
  map:
    contacts:
    - [PVR, SABD, 2]
    normalize: true
  group: PVR_SABD
  scale: 0.01762
- from: PVR
  to: DA
  map:
    contacts:
    - [PVR, DA9, 2]
    - [PVR, DA5, 1]
    normalize: true
  group: PVR_DA
  scale: 0.01762
- from: PVR
  to: URAD
  map:
    contacts:
    - [PVR, URADL, 3]
    normalize: true
  group: PVR_URAD
  scale: 0.01762
- from: PVR
  to: IL1D
  map:
    contacts:
    - [PVR, IL1DR, 5]
    normalize: true
  group: PVR_IL1D
  scale: 0.01762
- from: PVR
  to: IL1V
  map:
    contacts:
    - [PVR, IL1VL, 9]
    - [PVR, IL1VR, 9]
    normalize: true
  group: PVR_IL1V
  scale: 0.01762
- from: PVR
  to: MV
  map:
    contacts:
    - [PVR, MVR11, 1]
    normalize: true
  group: PVR_MV
  scale: 0.5285
- from: SDQ
  to: ADL
  map:
    contacts:
    - [SDQR, ADLL, 1]
    normalize: true
  group: SDQ_ADL
  scale: 0.01762
- from: SDQ
  to: RMH
  map:
    contacts:
    - [SDQR, RMHL, 15]
    - [SDQR, RMHR, 7]
    normalize: true
  group: SDQ_RMH
  scale: 0.01762
- from: SDQ
  to: SDQ
  map:
    contacts:
    - [SDQR, SDQL, 4]
    normalize: true
  group: SDQ_SDQ
  scale: 0.01762
- from: SDQ
  to: MV
  map:
    contacts:
    - [SDQR, MVR07, 1]
    normalize: true
  group: SDQ_MV
  scale: 0.5285
- from: RMH
  to: AIB
  map:
    contacts:
    - [RMHR, AIBR, 3]
    normalize: true
  group: RMH_AIB
  scale: 0.01762
- from: RMH
  to: RMG
  map:
    contacts:
    - [RMHR, RMGL, 8]
    normalize: true
  group: RMH_RMG
  scale: 0.01762
- from: RMH
  to: RMH
  map:
    contacts:
    - [RMHR, RMHL, 3]
    normalize: true
  group: RMH_RMH
  scale: 0.01762
- from: RMH
  to: CEPV
  map:
    contacts:
    - [RMHR, CEPVL, 1]
    normalize: true
  group: RMH_CEPV
  scale: 0.01762
- from: RMH
  to: SMDD
  map:
    contacts:
    - [RMHR, SMDDL, 3]
    normalize: true
  group: RMH_SMDD
  scale: 0.01762
- from: RMH
  to: RME
  map:
    contacts:
    - [RMHR, RMER, 4]
    normalize: true
  group: RMH_RME
  scale: 0.01762
- from: RMH
  to: MV
  map:
    contacts:
    - [RMHR, MVL01, 3]
    normalize: true
  group: RMH_MV
  scale: 0.5285
- from: PVP
  to: ADA
  map:
    contacts:
    - [PVPL, ADAL, 1]
    normalize: true
  group: PVP_ADA
  scale: 0.01762
- from: PVP
  to: RIR
  map:
    contacts:
    - [PVPL, RIR, 1]
    normalize: true
  group: PVP_RIR
  scale: 0.01762
- from: PVP
  to: AVD
  map:
    contacts:
    - [PVPL, AVDR, 3]
    normalize: true
  group: PVP_AVD
  scale: 0.01762
- from: PVP
  to: PVD
  map:
    contacts:
    - [PVPL, PVDL, 1]
    normalize: true
  group: PVP_PVD
  scale: 0.01762
- from: PVC
  to: AVH
  map:
    contacts:
    - [PVCR, AVHL, 1]
    normalize: true
  group: PVC_AVH
  scale: 0.01762
- from: PVC
  to: PVP
  map:
    contacts:
    - [PVCR, PVPR, 1]
    normalize: true
  group: PVC_PVP
  scale: 0.01762
- from: PVC
  to: AQR
  map:
    contacts:
    - [PVCR, AQR, 2]
    normalize: true
  group: PVC_AQR
  scale: 0.01762
- from: PVC
  to: FLP
  map:
    contacts:
    - [PVCR, FLPL, 2]
    normalize: true
  group: PVC_FLP
  scale: 0.01762
- from: PVC
  to: PVR
  map:
    contacts:
    - [PVCR, PVR, 1]
    normalize: true
  group: PVC_PVR
  scale: 0.01762
- from: PVC
  to: LUA
  map:
    contacts:
    - [PVCR, LUAR, 1]
    normalize: true
  group: PVC_LUA
  scale: 0.01762
- from: PVC
  to: PVD
  map:
    contacts:
    - [PVCR, PVDL, 2]
    - [PVCR, PVDR, 1]
    normalize: true
  group: PVC_PVD
  scale: 0.01762
- from: PVC
  to: AVL
  map:
    contacts:
    - [PVCR, AVL, 1]
    normalize: true
  group: PVC_AVL
  scale: 0.01762
- from: PVC
  to: PVW
  map:
    contacts:
    - [PVCR, PVWR, 1]
    normalize: true
  group: PVC_PVW
  scale: 0.01762
- from: PQR
  to: AVH
  map:
    contacts:
    - [PQR, AVHL, 1]
    normalize: true
  group: PQR_AVH
  scale: 0.01762
- from: PQR
  to: PVP
  map:
    contacts:
    - [PQR, PVPR, 1]
    normalize: true
  group: PQR_PVP
  scale: 0.01762
- from: PQR
  to: AVA
  map:
    contacts:
    - [PQR, AVAL, 23]
    - [PQR, AVAR, 26]
    normalize: true
  group: PQR_AVA
  scale: 0.01762
- from: PQR
  to: AVD
  map:
    contacts:
    - [PQR, AVDL, 15]
    - [PQR, AVDR, 20]
    normalize: true
  group: PQR_AVD
  scale: 0.01762
- from: PQR
  to: PVC
  map:
    contacts:
    - [PQR, PVCL, 1]
    - [PQR, PVCR, 1]
    normalize: true
  group: PQR_PVC
  scale: 0.01762
- from: PQR
  to: AVJ
  map:
    contacts:
    - [PQR, AVJR, 1]
    normalize: true
  group: PQR_AVJ
  scale: 0.01762
- from: PQR
  to: PHB
  map:
    contacts:
    - [PQR, PHBL, 2]
    normalize: true
  group: PQR_PHB
  scale: 0.01762
- from: PQR
  to: LUA
  map:
    contacts:
    - [PQR, LUAR, 3]
    normalize: true
  group: PQR_LUA
  scale: 0.01762
- from: PQR
  to: PVN
  map:
    contacts:
    - [PQR, PVNL, 2]
    normalize: true
  group: PQR_PVN
  scale: 0.01762
- from: PQR
  to: AVG
  map:
    contacts:
    - [PQR, AVG, 1]
    normalize: true
  group: PQR_AVG
  scale: 0.01762
- from: PQR
  to: DA
  map:
    contacts:
    - [PQR, DA8, 1]
    normalize: true
  group: PQR_DA
  scale: 0.01762
- from: PQR
  to: DB
  map:
    contacts:
    - [PQR, DB7, 2]
    normalize: true
  group: PQR_DB
  scale: 0.01762
- from: PQR
  to: AS
  map:
    contacts:
    - [PQR, AS11, 2]
    normalize: true
  group: PQR_AS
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
  group: PHB_AVA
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
  group: PHB_AVD
  scale: 0.01762
- from: PHB
  to: PVC
  map:
    contacts:
    - [PHBL, PVCL, 71]
    - [PHBR, PVCL, 39]
    - [PHBR, PVCR, 21]
    normalize: true
  group: PHB_PVC
  scale: 0.01762
- from: PHB
  to: PVN
  map:
    contacts:
    - [PHBL, PVNL, 1]
    normalize: true
  group: PHB_PVN
  scale: 0.01762
- from: PHB
  to: AVG
  map:
    contacts:
    - [PHBL, AVG, 1]
    normalize: true
  group: PHB_AVG
  scale: 0.01762
- from: PHB
  to: DA
  map:
    contacts:
    - [PHBL, DA8, 1]
    normalize: true
  group: PHB_DA
  scale: 0.01762
- from: PHB
  to: AS
  map:
    contacts:
    - [PHBL, AS11, 1]
    normalize: true
  group: PHB_AS
  scale: 0.01762
- from: PHB
  to: VA
  map:
    contacts:
    - [PHBL, VA12, 5]
    - [PHBR, VA12, 1]
    normalize: true
  group: PHB_VA
  scale: 0.01762
- from: PHB
  to: PHB
  map:
    contacts:
    - [PHBL, PHBR, 4]
    - [PHBR, PHBL, 3]
    normalize: true
  group: PHB_PHB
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
  group: LUA_AVA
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
  group: LUA_AVD
  scale: 0.01762
- from: LUA
  to: AVJ
  map:
    contacts:
    - [LUAR, AVJR, 4]
    - [LUAL, AVJL, 4]
    - [LUAL, AVJR, 1]
    normalize: true
  group: LUA_AVJ
  scale: 0.01762
- from: LUA
  to: PVR
  map:
    contacts:
    - [LUAR, PVR, 2]
    normalize: true
  group: LUA_PVR
  scale: 0.01762
- from: LUA
  to: PVC
  map:
    contacts:
    - [LUAR, PVCR, 9]
    normalize: true
  group: LUA_PVC
  scale: 0.01762
- from: LUA
  to: PQR
  map:
    contacts:
    - [LUAR, PQR, 7]
    normalize: true
  group: LUA_PQR
  scale: 0.01762
- from: LUA
  to: PVN
  map:
    contacts:
    - [LUAR, PVNL, 1]
    - [LUAL, PVNL, 1]
    normalize: true
  group: LUA_PVN
  scale: 0.01762
- from: LUA
  to: PVW
  map:
    contacts:
    - [LUAR, PVWL, 3]
    - [LUAR, PVWR, 2]
    - [LUAL, PVWL, 1]
    normalize: true
  group: LUA_PVW
  scale: 0.01762
- from: LUA
  to: PDB
  map:
    contacts:
    - [LUAR, PDB, 2]
    normalize: true
  group: LUA_PDB
  scale: 0.01762
- from: PVN
  to: AVB
  map:
    contacts:
    - [PVNL, AVBR, 2]
    - [PVNR, AVBR, 1]
    normalize: true
  group: PVN_AVB
  scale: 0.01762
- from: PVN
  to: PVP
  map:
    contacts:
    - [PVNL, PVPR, 1]
    normalize: true
  group: PVN_PVP
  scale: 0.01762
- from: PVN
  to: AVA
  map:
    contacts:
    - [PVNL, AVAL, 6]
    - [PVNR, AVAL, 5]
    normalize: true
  group: PVN_AVA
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
  group: PVN_AVD
  scale: 0.01762
- from: PVN
  to: PVC
  map:
    contacts:
    - [PVNL, PVCL, 5]
    - [PVNR, PVCR, 2]
    normalize: true
  group: PVN_PVC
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
  group: PVN_AVJ
  scale: 0.01762
- from: PVN
  to: PQR
  map:
    contacts:
    - [PVNL, PQR, 5]
    - [PVNR, PQR, 4]
    normalize: true
  group: PVN_PQR
  scale: 0.01762
- from: PVN
  to: AVG
  map:
    contacts:
    - [PVNL, AVG, 2]
    normalize: true
  group: PVN_AVG
  scale: 0.01762
- from: PVN
  to: BDU
  map:
    contacts:
    - [PVNL, BDUL, 5]
    - [PVNL, BDUR, 2]
    - [PVNR, BDUL, 1]
    normalize: true
  group: PVN_BDU
  scale: 0.01762
- from: PVN
  to: PVN
  map:
    contacts:
    - [PVNL, PVNR, 9]
    - [PVNR, PVNR, 1]
    normalize: true
  group: PVN_PVN
  scale: 0.01762
- from: PVN
  to: DD
  map:
    contacts:
    - [PVNL, DD1, 5]
    - [PVNR, DD2, 1]
    normalize: true
  group: PVN_DD
  scale: 0.01762
- from: PVN
  to: VA
  map:
    contacts:
    - [PVNL, VA12, 1]
    - [PVNR, VA5, 1]
    - [PVNR, VA11, 1]
    normalize: true
  group: PVN_VA
  scale: 0.01762
- from: PVN
  to: PVD
  map:
    contacts:
    - [PVNL, PVDL, 3]
    - [PVNR, PVDR, 5]
    normalize: true
  group: PVN_PVD
  scale: 0.01762
- from: PVN
  to: AVL
  map:
    contacts:
    - [PVNL, AVL, 1]
    - [PVNR, AVL, 3]
    normalize: true
  group: PVN_AVL
  scale: 0.01762
- from: PVN
  to: PVT
  map:
    contacts:
    - [PVNL, PVT, 6]
    - [PVNR, PVT, 3]
    normalize: true
  group: PVN_PVT
  scale: 0.01762
- from: PVN
  to: LUA
  map:
    contacts:
    - [PVNL, LUAL, 3]
    normalize: true
  group: PVN_LUA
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
  group: PVN_MV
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
  group: PVN_PVW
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
  group: PVN_VD
  scale: 0.01762
- from: AVG
  to: PVQ
  map:
    contacts:
    - [AVG, PVQR, 2]
    normalize: true
  group: AVG_PVQ
  scale: 0.01762
- from: AVG
  to: AVB
  map:
    contacts:
    - [AVG, AVBL, 5]
    - [AVG, AVBR, 3]
    normalize: true
  group: AVG_AVB
  scale: 0.01762
- from: AVG
  to: AVA
  map:
    contacts:
    - [AVG, AVAL, 3]
    - [AVG, AVAR, 3]
    normalize: true
  group: AVG_AVA
  scale: 0.01762
- from: AVG
  to: AVF
  map:
    contacts:
    - [AVG, AVFL, 3]
    normalize: true
  group: AVG_AVF
  scale: 0.01762
- from: AVG
  to: AVD
  map:
    contacts:
    - [AVG, AVDL, 1]
    - [AVG, AVDR, 3]
    normalize: true
  group: AVG_AVD
  scale: 0.01762
- from: AVG
  to: AVE
  map:
    contacts:
    - [AVG, AVER, 1]
    - [AVG, AVEL, 2]
    normalize: true
  group: AVG_AVE
  scale: 0.01762
- from: AVG
  to: PVC
  map:
    contacts:
    - [AVG, PVCL, 1]
    - [AVG, PVCR, 2]
    normalize: true
  group: AVG_PVC
  scale: 0.01762
- from: AVG
  to: AVJ
  map:
    contacts:
    - [AVG, AVJL, 7]
    - [AVG, AVJR, 3]
    normalize: true
  group: AVG_AVJ
  scale: 0.01762
- from: AVG
  to: PVN
  map:
    contacts:
    - [AVG, PVNL, 2]
    - [AVG, PVNR, 4]
    normalize: true
  group: AVG_PVN
  scale: 0.01762
- from: AVG
  to: AVG
  map:
    contacts:
    - [AVG, AVG, 2]
    normalize: true
  group: AVG_AVG
  scale: 0.01762
- from: AVG
  to: DA
  map:
    contacts:
    - [AVG, DA8, 1]
    normalize: true
  group: AVG_DA
  scale: 0.01762
- from: AVG
  to: VA
  map:
    contacts:
    - [AVG, VA6, 1]
    normalize: true
  group: AVG_VA
  scale: 0.01762
- from: AVG
  to: PHA
  map:
    contacts:
    - [AVG, PHAL, 3]
    normalize: true
  group: AVG_PHA
  scale: 0.01762
- from: AVG
  to: PVT
  map:
    contacts:
    - [AVG, PVT, 2]
    normalize: true
  group: AVG_PVT
  scale: 0.01762
- from: AVG
  to: DVC
  map:
    contacts:
    - [AVG, DVC, 2]
    normalize: true
  group: AVG_DVC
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
  group: AVG_MV
  scale: 0.5285
- from: AVG
  to: VC
  map:
    contacts:
    - [AVG, VC1, 2]
    normalize: true
  group: AVG_VC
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
  group: DA_DB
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
  group: DA_DD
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
  group: DA_VD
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
  group: DA_DA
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
  group: DA_MD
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
  group: DB_AS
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
  group: DB_VD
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
  group: DB_DA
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
  group: DB_DD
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
  group: DB_MD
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
  group: AS_DB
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
  group: AS_DD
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
  group: AS_VD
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
  group: AS_MD
  scale: 0.5285
- from: CEPV
  to: RIB
  map:
    contacts:
    - [CEPVL, RIBL, 3]
    normalize: true
  group: CEPV_RIB
  scale: 0.01762
- from: CEPV
  to: URX
  map:
    contacts:
    - [CEPVL, URXL, 2]
    normalize: true
  group: CEPV_URX
  scale: 0.01762
- from: CEPV
  to: RMG
  map:
    contacts:
    - [CEPVL, RMGL, 2]
    normalize: true
  group: CEPV_RMG
  scale: 0.01762
- from: CEPV
  to: PVR
  map:
    contacts:
    - [CEPVL, PVR, 3]
    normalize: true
  group: CEPV_PVR
  scale: 0.01762
- from: CEPV
  to: SMDV
  map:
    contacts:
    - [CEPVL, SMDVR, 1]
    normalize: true
  group: CEPV_SMDV
  scale: 0.01762
- from: CEPV
  to: RMDV
  map:
    contacts:
    - [CEPVL, RMDVR, 8]
    normalize: true
  group: CEPV_RMDV
  scale: 0.01762
- from: RIF
  to: AVH
  map:
    contacts:
    - [RIFL, AVHR, 1]
    normalize: true
  group: RIF_AVH
  scale: 0.01762
- from: RIF
  to: ALM
  map:
    contacts:
    - [RIFL, ALML, 5]
    normalize: true
  group: RIF_ALM
  scale: 0.01762
- from: RIF
  to: MD
  map:
    contacts:
    - [RIFL, MDL05, 2]
    normalize: true
  group: RIF_MD
  scale: 0.5285
- from: BDU
  to: HSN
  map:
    contacts:
    - [BDUL, HSNL, 3]
    - [BDUR, HSNR, 8]
    normalize: true
  group: BDU_HSN
  scale: 0.01762
- from: BDU
  to: ADA
  map:
    contacts:
    - [BDUL, ADAL, 2]
    normalize: true
  group: BDU_ADA
  scale: 0.01762
- from: BDU
  to: AVH
  map:
    contacts:
    - [BDUL, AVHL, 2]
    - [BDUR, AVHL, 2]
    normalize: true
  group: BDU_AVH
  scale: 0.01762
- from: BDU
  to: AVJ
  map:
    contacts:
    - [BDUL, AVJR, 2]
    - [BDUR, AVJL, 5]
    normalize: true
  group: BDU_AVJ
  scale: 0.01762
- from: BDU
  to: RMG
  map:
    contacts:
    - [BDUL, RMGL, 3]
    normalize: true
  group: BDU_RMG
  scale: 0.01762
- from: BDU
  to: SAAD
  map:
    contacts:
    - [BDUL, SAADL, 3]
    normalize: true
  group: BDU_SAAD
  scale: 0.01762
- from: BDU
  to: ALM
  map:
    contacts:
    - [BDUL, ALML, 1]
    - [BDUR, ALMR, 4]
    normalize: true
  group: BDU_ALM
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
  group: BDU_PVN
  scale: 0.01762
- from: BDU
  to: RIF
  map:
    contacts:
    - [BDUL, RIFL, 2]
    normalize: true
  group: BDU_RIF
  scale: 0.01762
- from: BDU
  to: ADE
  map:
    contacts:
    - [BDUL, ADEL, 6]
    - [BDUR, ADER, 4]
    normalize: true
  group: BDU_ADE
  scale: 0.01762
- from: BDU
  to: MD
  map:
    contacts:
    - [BDUL, MDL05, 3]
    - [BDUR, MDR06, 1]
    normalize: true
  group: BDU_MD
  scale: 0.5285
- from: BDU
  to: URAD
  map:
    contacts:
    - [BDUL, URADL, 3]
    - [BDUR, URADR, 3]
    normalize: true
  group: BDU_URAD
  scale: 0.01762
- from: BDU
  to: CEPV
  map:
    contacts:
    - [BDUR, CEPVR, 1]
    normalize: true
  group: BDU_CEPV
  scale: 0.01762
- from: BDU
  to: AVB
  map:
    contacts:
    - [BDUR, AVBR, 1]
    normalize: true
  group: BDU_AVB
  scale: 0.01762
- from: BDU
  to: AVA
  map:
    contacts:
    - [BDUR, AVAL, 7]
    normalize: true
  group: BDU_AVA
  scale: 0.01762
- from: BDU
  to: PVC
  map:
    contacts:
    - [BDUR, PVCL, 3]
    normalize: true
  group: BDU_PVC
  scale: 0.01762
- from: BDU
  to: SDQ
  map:
    contacts:
    - [BDUR, SDQL, 2]
    normalize: true
  group: BDU_SDQ
  scale: 0.01762
- from: SMDD
  to: SAAV
  map:
    contacts:
    - [SMDDL, SAAVR, 1]
    normalize: true
  group: SMDD_SAAV
  scale: 0.01762
- from: SMDD
  to: URYD
  map:
    contacts:
    - [SMDDL, URYDL, 1]
    normalize: true
  group: SMDD_URYD
  scale: 0.01762
- from: AVM
  to: AVB
  map:
    contacts:
    - [AVM, AVBL, 13]
    - [AVM, AVBR, 9]
    normalize: true
  group: AVM_AVB
  scale: 0.01762
- from: AVM
  to: AVH
  map:
    contacts:
    - [AVM, AVHL, 3]
    normalize: true
  group: AVM_AVH
  scale: 0.01762
- from: AVM
  to: AVD
  map:
    contacts:
    - [AVM, AVDL, 1]
    - [AVM, AVDR, 1]
    normalize: true
  group: AVM_AVD
  scale: 0.01762
- from: AVM
  to: PVC
  map:
    contacts:
    - [AVM, PVCL, 10]
    - [AVM, PVCR, 17]
    normalize: true
  group: AVM_PVC
  scale: 0.01762
- from: AVM
  to: AVJ
  map:
    contacts:
    - [AVM, AVJR, 1]
    normalize: true
  group: AVM_AVJ
  scale: 0.01762
- from: AVM
  to: SIBV
  map:
    contacts:
    - [AVM, SIBVL, 4]
    normalize: true
  group: AVM_SIBV
  scale: 0.01762
- from: AVM
  to: RID
  map:
    contacts:
    - [AVM, RID, 2]
    normalize: true
  group: AVM_RID
  scale: 0.01762
- from: AVM
  to: ADE
  map:
    contacts:
    - [AVM, ADER, 4]
    normalize: true
  group: AVM_ADE
  scale: 0.01762
- from: AVM
  to: PVR
  map:
    contacts:
    - [AVM, PVR, 6]
    normalize: true
  group: AVM_PVR
  scale: 0.01762
- from: AVM
  to: PVN
  map:
    contacts:
    - [AVM, PVNL, 4]
    - [AVM, PVNR, 3]
    normalize: true
  group: AVM_PVN
  scale: 0.01762
- from: AVM
  to: BDU
  map:
    contacts:
    - [AVM, BDUL, 3]
    - [AVM, BDUR, 5]
    normalize: true
  group: AVM_BDU
  scale: 0.01762
- from: AVM
  to: AVK
  map:
    contacts:
    - [AVM, AVKL, 1]
    normalize: true
  group: AVM_AVK
  scale: 0.01762
- from: AVM
  to: DA
  map:
    contacts:
    - [AVM, DA1, 2]
    normalize: true
  group: AVM_DA
  scale: 0.01762
- from: AVM
  to: VA
  map:
    contacts:
    - [AVM, VA2, 1]
    normalize: true
  group: AVM_VA
  scale: 0.01762
- from: AVM
  to: VB
  map:
    contacts:
    - [AVM, VB3, 1]
    normalize: true
  group: AVM_VB
  scale: 0.01762
- from: PVN
  to: CEPD
  map:
    contacts:
    - [PVNR, CEPDL, 2]
    normalize: true
  group: PVN_CEPD
  scale: 0.01762
- from: PVN
  to: HSN
  map:
    contacts:
    - [PVNR, HSNR, 1]
    normalize: true
  group: PVN_HSN
  scale: 0.01762
- from: PVN
  to: URX
  map:
    contacts:
    - [PVNR, URXL, 2]
    normalize: true
  group: PVN_URX
  scale: 0.01762
- from: PVN
  to: AVE
  map:
    contacts:
    - [PVNR, AVEL, 5]
    normalize: true
  group: PVN_AVE
  scale: 0.01762
- from: PVN
  to: ALM
  map:
    contacts:
    - [PVNR, ALML, 2]
    normalize: true
  group: PVN_ALM
  scale: 0.01762
- from: PVN
  to: PVR
  map:
    contacts:
    - [PVNR, PVR, 1]
    normalize: true
  group: PVN_PVR
  scale: 0.01762
- from: PVN
  to: DB
  map:
    contacts:
    - [PVNR, DB3, 1]
    normalize: true
  group: PVN_DB
  scale: 0.01762
- from: PVN
  to: URB
  map:
    contacts:
    - [PVNR, URBL, 2]
    normalize: true
  group: PVN_URB
  scale: 0.01762
- from: PVN
  to: VC
  map:
    contacts:
    - [PVNR, VC2, 1]
    normalize: true
  group: PVN_VC
  scale: 0.01762
- from: AVK
  to: RMF
  map:
    contacts:
    - [AVKL, RMFL, 2]
    - [AVKR, RMFL, 2]
    normalize: true
  group: AVK_RMF
  scale: 0.01762
- from: AVK
  to: AVB
  map:
    contacts:
    - [AVKL, AVBL, 2]
    normalize: true
  group: AVK_AVB
  scale: 0.01762
- from: AVK
  to: RIV
  map:
    contacts:
    - [AVKL, RIVL, 5]
    normalize: true
  group: AVK_RIV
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
  group: AVK_RIM
  scale: 0.01762
- from: AVK
  to: AVE
  map:
    contacts:
    - [AVKL, AVER, 2]
    - [AVKL, AVEL, 4]
    normalize: true
  group: AVK_AVE
  scale: 0.01762
- from: AVK
  to: SIAV
  map:
    contacts:
    - [AVKL, SIAVR, 2]
    normalize: true
  group: AVK_SIAV
  scale: 0.01762
- from: AVK
  to: SAAD
  map:
    contacts:
    - [AVKL, SAADL, 1]
    - [AVKL, SAADR, 3]
    - [AVKR, SAADL, 2]
    normalize: true
  group: AVK_SAAD
  scale: 0.01762
- from: AVK
  to: DVA
  map:
    contacts:
    - [AVKL, DVA, 1]
    normalize: true
  group: AVK_DVA
  scale: 0.01762
- from: AVK
  to: AVM
  map:
    contacts:
    - [AVKL, AVM, 2]
    normalize: true
  group: AVK_AVM
  scale: 0.01762
- from: AVK
  to: PDE
  map:
    contacts:
    - [AVKL, PDEL, 2]
    - [AVKL, PDER, 1]
    normalize: true
  group: AVK_PDE
  scale: 0.01762
- from: AVK
  to: VB
  map:
    contacts:
    - [AVKL, VB1, 3]
    normalize: true
  group: AVK_VB
  scale: 0.01762
- from: AVK
  to: RMD
  map:
    contacts:
    - [AVKL, RMDL, 1]
    - [AVKR, RMDR, 2]
    - [AVKR, RMDL, 1]
    normalize: true
  group: AVK_RMD
  scale: 0.01762
- from: AVK
  to: SIBD
  map:
    contacts:
    - [AVKL, SIBDR, 2]
    normalize: true
  group: AVK_SIBD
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
  group: AVK_MV
  scale: 0.5285
- from: DA
  to: FLP
  map:
    contacts:
    - [DA1, FLPR, 2]
    normalize: true
  group: DA_FLP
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
  group: DA_AS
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
  group: VA_AVA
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
  group: VA_MV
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
  group: VA_DD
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
  group: VA_VA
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
  group: VA_VB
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
  group: VA_VD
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
  group: VB_MV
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
  group: VB_DD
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
  group: VB_VA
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
  group: VB_VD
  scale: 0.01762
- from: PVM
  to: PVC
  map:
    contacts:
    - [PVM, PVCL, 1]
    - [PVM, PVCR, 2]
    normalize: true
  group: PVM_PVC
  scale: 0.01762
- from: PVM
  to: DVA
  map:
    contacts:
    - [PVM, DVA, 3]
    normalize: true
  group: PVM_DVA
  scale: 0.01762
- from: PVM
  to: PVR
  map:
    contacts:
    - [PVM, PVR, 3]
    normalize: true
  group: PVM_PVR
  scale: 0.01762
- from: PVM
  to: AVM
  map:
    contacts:
    - [PVM, AVM, 2]
    normalize: true
  group: PVM_AVM
  scale: 0.01762
- from: PVM
  to: AVK
  map:
    contacts:
    - [PVM, AVKL, 15]
    normalize: true
  group: PVM_AVK
  scale: 0.01762
- from: PVM
  to: PVM
  map:
    contacts:
    - [PVM, PVM, 6]
    normalize: true
  group: PVM_PVM
  scale: 0.01762
- from: PVM
  to: PDE
  map:
    contacts:
    - [PVM, PDEL, 10]
    - [PVM, PDER, 7]
    normalize: true
  group: PVM_PDE
  scale: 0.01762
- from: PVM
  to: MV
  map:
    contacts:
    - [PVM, MVR10, 2]
    normalize: true
  group: PVM_MV
  scale: 0.5285
- from: PDE
  to: DVA
  map:
    contacts:
    - [PDEL, DVA, 7]
    - [PDER, DVA, 1]
    normalize: true
  group: PDE_DVA
  scale: 0.01762
- from: PDE
  to: PVR
  map:
    contacts:
    - [PDEL, PVR, 2]
    normalize: true
  group: PDE_PVR
  scale: 0.01762
- from: PDE
  to: AVK
  map:
    contacts:
    - [PDEL, AVKL, 5]
    - [PDER, AVKL, 16]
    normalize: true
  group: PDE_AVK
  scale: 0.01762
- from: PDE
  to: PVM
  map:
    contacts:
    - [PDEL, PVM, 3]
    - [PDER, PVM, 1]
    normalize: true
  group: PDE_PVM
  scale: 0.01762
- from: PDE
  to: PDE
  map:
    contacts:
    - [PDEL, PDER, 4]
    normalize: true
  group: PDE_PDE
  scale: 0.01762
- from: PDE
  to: PVC
  map:
    contacts:
    - [PDER, PVCL, 1]
    - [PDER, PVCR, 1]
    normalize: true
  group: PDE_PVC
  scale: 0.01762
- from: PDE
  to: VB
  map:
    contacts:
    - [PDER, VB2, 1]
    normalize: true
  group: PDE_VB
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
  group: PLM_AVA
  scale: 0.01762
- from: PLM
  to: AVD
  map:
    contacts:
    - [PLML, AVDR, 5]
    - [PLMR, AVDL, 8]
    - [PLMR, AVDR, 5]
    normalize: true
  group: PLM_AVD
  scale: 0.01762
- from: PLM
  to: DVA
  map:
    contacts:
    - [PLML, DVA, 9]
    - [PLMR, DVA, 19]
    normalize: true
  group: PLM_DVA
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
  group: PLM_PDE
  scale: 0.01762
- from: PLM
  to: VA
  map:
    contacts:
    - [PLML, VA9, 6]
    normalize: true
  group: PLM_VA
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
  group: VA_AS
  scale: 0.01762
- from: FLP
  to: ADA
  map:
    contacts:
    - [FLPR, ADAL, 1]
    - [FLPR, ADAR, 1]
    normalize: true
  group: FLP_ADA
  scale: 0.01762
- from: FLP
  to: AVE
  map:
    contacts:
    - [FLPR, AVER, 7]
    - [FLPR, AVEL, 21]
    normalize: true
  group: FLP_AVE
  scale: 0.01762
- from: FLP
  to: AVJ
  map:
    contacts:
    - [FLPR, AVJL, 2]
    - [FLPR, AVJR, 2]
    normalize: true
  group: FLP_AVJ
  scale: 0.01762
- from: FLP
  to: VB
  map:
    contacts:
    - [FLPR, VB1, 1]
    normalize: true
  group: FLP_VB
  scale: 0.01762
- from: ADE
  to: SMBV
  map:
    contacts:
    - [ADEL, SMBVL, 2]
    normalize: true
  group: ADE_SMBV
  scale: 0.01762
- from: ADE
  to: RIV
  map:
    contacts:
    - [ADEL, RIVL, 2]
    - [ADEL, RIVR, 2]
    normalize: true
  group: ADE_RIV
  scale: 0.01762
- from: ADE
  to: RIH
  map:
    contacts:
    - [ADEL, RIH, 3]
    normalize: true
  group: ADE_RIH
  scale: 0.01762
- from: ADE
  to: AVH
  map:
    contacts:
    - [ADEL, AVHL, 2]
    normalize: true
  group: ADE_AVH
  scale: 0.01762
- from: ADE
  to: SMBD
  map:
    contacts:
    - [ADEL, SMBDR, 1]
    normalize: true
  group: ADE_SMBD
  scale: 0.01762
- from: ADE
  to: RMH
  map:
    contacts:
    - [ADEL, RMHL, 1]
    - [ADEL, RMHR, 2]
    normalize: true
  group: ADE_RMH
  scale: 0.01762
- from: ADE
  to: SIAD
  map:
    contacts:
    - [ADEL, SIADR, 2]
    normalize: true
  group: ADE_SIAD
  scale: 0.01762
- from: ADE
  to: SAAD
  map:
    contacts:
    - [ADEL, SAADR, 1]
    normalize: true
  group: ADE_SAAD
  scale: 0.01762
- from: ADE
  to: ALM
  map:
    contacts:
    - [ADEL, ALML, 1]
    normalize: true
  group: ADE_ALM
  scale: 0.01762
- from: ADE
  to: RIF
  map:
    contacts:
    - [ADEL, RIFL, 1]
    normalize: true
  group: ADE_RIF
  scale: 0.01762
- from: ADE
  to: BDU
  map:
    contacts:
    - [ADEL, BDUL, 1]
    normalize: true
  group: ADE_BDU
  scale: 0.01762
- from: ADE
  to: VB
  map:
    contacts:
    - [ADEL, VB1, 2]
    normalize: true
  group: ADE_VB
  scale: 0.01762
- from: ADE
  to: AVL
  map:
    contacts:
    - [ADEL, AVL, 1]
    normalize: true
  group: ADE_AVL
  scale: 0.01762
- from: ADE
  to: RME
  map:
    contacts:
    - [ADEL, RMER, 1]
    normalize: true
  group: ADE_RME
  scale: 0.01762
- from: ADE
  to: SIBD
  map:
    contacts:
    - [ADEL, SIBDR, 2]
    normalize: true
  group: ADE_SIBD
  scale: 0.01762
- from: ADE
  to: MV
  map:
    contacts:
    - [ADEL, MVL01, 4]
    normalize: true
  group: ADE_MV
  scale: 0.5285
- from: DD
  to: DA
  map:
    contacts:
    - [DD1, DA2, 3]
    - [DD2, DA3, 2]
    - [DD3, DA5, 1]
    normalize: true
  group: DD_DA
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
  group: DD_MD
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
  group: DD_VD
  scale: 0.01762
- from: VA
  to: DA
  map:
    contacts:
    - [VA1, DA2, 1]
    - [VA12, DA8, 9]
    - [VA12, DA9, 17]
    normalize: true
  group: VA_DA
  scale: 0.01762
- from: VB
  to: RMF
  map:
    contacts:
    - [VB1, RMFL, 10]
    normalize: true
  group: VB_RMF
  scale: 0.01762
- from: VB
  to: AIB
  map:
    contacts:
    - [VB1, AIBR, 2]
    normalize: true
  group: VB_AIB
  scale: 0.01762
- from: VB
  to: ADA
  map:
    contacts:
    - [VB1, ADAL, 5]
    normalize: true
  group: VB_ADA
  scale: 0.01762
- from: VB
  to: SMBV
  map:
    contacts:
    - [VB1, SMBVL, 3]
    normalize: true
  group: VB_SMBV
  scale: 0.01762
- from: VB
  to: RIM
  map:
    contacts:
    - [VB1, RIML, 10]
    normalize: true
  group: VB_RIM
  scale: 0.01762
- from: VB
  to: SAAD
  map:
    contacts:
    - [VB1, SAADL, 18]
    - [VB1, SAADR, 5]
    normalize: true
  group: VB_SAAD
  scale: 0.01762
- from: VB
  to: SABD
  map:
    contacts:
    - [VB1, SABD, 1]
    normalize: true
  group: VB_SABD
  scale: 0.01762
- from: VB
  to: VB
  map:
    contacts:
    - [VB1, VB2, 1]
    - [VB6, VB7, 1]
    - [VB4, VB5, 1]
    normalize: true
  group: VB_VB
  scale: 0.01762
- from: URYD
  to: AIZ
  map:
    contacts:
    - [URYDL, AIZL, 1]
    normalize: true
  group: URYD_AIZ
  scale: 0.01762
- from: URYD
  to: RIB
  map:
    contacts:
    - [URYDL, RIBL, 8]
    - [URYDR, RIBR, 1]
    normalize: true
  group: URYD_RIB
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
  group: URYD_AVE
  scale: 0.01762
- from: URYD
  to: IL1D
  map:
    contacts:
    - [URYDL, IL1DL, 3]
    - [URYDR, IL1DR, 5]
    normalize: true
  group: URYD_IL1D
  scale: 0.01762
- from: URYD
  to: RMDD
  map:
    contacts:
    - [URYDL, RMDDR, 15]
    - [URYDR, RMDDL, 9]
    normalize: true
  group: URYD_RMDD
  scale: 0.01762
- from: URYD
  to: SMDD
  map:
    contacts:
    - [URYDL, SMDDR, 3]
    - [URYDL, SMDDL, 2]
    - [URYDR, SMDDL, 11]
    normalize: true
  group: URYD_SMDD
  scale: 0.01762
- from: URYD
  to: RMDV
  map:
    contacts:
    - [URYDL, RMDVL, 18]
    - [URYDR, RMDVR, 12]
    normalize: true
  group: URYD_RMDV
  scale: 0.01762
- from: URYD
  to: OLL
  map:
    contacts:
    - [URYDL, OLLL, 3]
    normalize: true
  group: URYD_OLL
  scale: 0.01762
- from: URYD
  to: OLQD
  map:
    contacts:
    - [URYDL, OLQDL, 2]
    - [URYDR, OLQDR, 1]
    normalize: true
  group: URYD_OLQD
  scale: 0.01762
- from: RIM
  to: ADA
  map:
    contacts:
    - [RIMR, ADAR, 9]
    normalize: true
  group: RIM_ADA
  scale: 0.01762
- from: RIM
  to: AVJ
  map:
    contacts:
    - [RIMR, AVJL, 4]
    normalize: true
  group: RIM_AVJ
  scale: 0.01762
- from: RIM
  to: RIS
  map:
    contacts:
    - [RIMR, RIS, 2]
    normalize: true
  group: RIM_RIS
  scale: 0.01762
- from: SABD
  to: SAAD
  map:
    contacts:
    - [SABD, SAADL, 4]
    - [SABD, SAADR, 4]
    normalize: true
  group: SABD_SAAD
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
  group: SABD_MD
  scale: 0.5285
- from: VA
  to: PVC
  map:
    contacts:
    - [VA12, PVCL, 3]
    - [VA12, PVCR, 4]
    normalize: true
  group: VA_PVC
  scale: 0.01762
- from: VA
  to: DB
  map:
    contacts:
    - [VA12, DB7, 10]
    normalize: true
  group: VA_DB
  scale: 0.01762
- from: VA
  to: PHC
  map:
    contacts:
    - [VA12, PHCR, 1]
    normalize: true
  group: VA_PHC
  scale: 0.01762
- from: VA
  to: LUA
  map:
    contacts:
    - [VA12, LUAL, 2]
    normalize: true
  group: VA_LUA
  scale: 0.01762
- from: VB
  to: PVC
  map:
    contacts:
    - [VB11, PVCR, 1]
    normalize: true
  group: VB_PVC
  scale: 0.01762
- from: VB
  to: PVW
  map:
    contacts:
    - [VB11, PVWL, 1]
    - [VB11, PVWR, 1]
    normalize: true
  group: VB_PVW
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
  group: PVD_AVA
  scale: 0.01762
- from: PVD
  to: AVF
  map:
    contacts:
    - [PVDL, AVFL, 1]
    normalize: true
  group: PVD_AVF
  scale: 0.01762
- from: PVD
  to: AVD
  map:
    contacts:
    - [PVDL, AVDL, 1]
    - [PVDL, AVDR, 1]
    - [PVDR, AVDL, 1]
    normalize: true
  group: PVD_AVD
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
  group: PVD_PVC
  scale: 0.01762
- from: PVD
  to: PVP
  map:
    contacts:
    - [PVDL, PVPL, 1]
    normalize: true
  group: PVD_PVP
  scale: 0.01762
- from: PVD
  to: AVG
  map:
    contacts:
    - [PVDL, AVG, 8]
    normalize: true
  group: PVD_AVG
  scale: 0.01762
- from: PVD
  to: PVD
  map:
    contacts:
    - [PVDL, PVDR, 10]
    - [PVDR, PVDL, 2]
    normalize: true
  group: PVD_PVD
  scale: 0.01762
- from: PVD
  to: DD
  map:
    contacts:
    - [PVDL, DD5, 3]
    normalize: true
  group: PVD_DD
  scale: 0.01762
- from: PVD
  to: VD
  map:
    contacts:
    - [PVDL, VD10, 3]
    normalize: true
  group: PVD_VD
  scale: 0.01762
- from: PVD
  to: DVA
  map:
    contacts:
    - [PVDR, DVA, 5]
    normalize: true
  group: PVD_DVA
  scale: 0.01762
- from: PVD
  to: PVR
  map:
    contacts:
    - [PVDR, PVR, 4]
    normalize: true
  group: PVD_PVR
  scale: 0.01762
- from: PVD
  to: VA
  map:
    contacts:
    - [PVDR, VA9, 2]
    - [PVDR, VA12, 3]
    normalize: true
  group: PVD_VA
  scale: 0.01762
- from: PVD
  to: VB
  map:
    contacts:
    - [PVDR, VB5, 2]
    - [PVDR, VB6, 4]
    normalize: true
  group: PVD_VB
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
  group: VD_MV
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
  group: VD_VA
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
  group: VD_VB
  scale: 0.01762
- from: VB
  to: DVA
  map:
    contacts:
    - [VB6, DVA, 1]
    normalize: true
  group: VB_DVA
  scale: 0.01762
- from: VB
  to: PVN
  map:
    contacts:
    - [VB6, PVNR, 1]
    normalize: true
  group: VB_PVN
  scale: 0.01762
- from: OLL
  to: URYD
  map:
    contacts:
    - [OLLL, URYDL, 2]
    normalize: true
  group: OLL_URYD
  scale: 0.01762
- from: OLL
  to: URYV
  map:
    contacts:
    - [OLLL, URYVL, 1]
    normalize: true
  group: OLL_URYV
  scale: 0.01762
- from: IL1
  to: IL2
  map:
    contacts:
    - [IL1L, IL2L, 1]
    normalize: true
  group: IL1_IL2
  scale: 0.01762
- from: IL1
  to: AVE
  map:
    contacts:
    - [IL1L, AVER, 5]
    - [IL1R, AVER, 5]
    - [IL1R, AVEL, 2]
    normalize: true
  group: IL1_AVE
  scale: 0.01762
- from: IL1
  to: RMG
  map:
    contacts:
    - [IL1L, RMGL, 1]
    normalize: true
  group: IL1_RMG
  scale: 0.01762
- from: IL1
  to: RMDD
  map:
    contacts:
    - [IL1L, RMDDL, 20]
    - [IL1R, RMDDL, 8]
    - [IL1R, RMDDR, 12]
    normalize: true
  group: IL1_RMDD
  scale: 0.01762
- from: IL1
  to: RMD
  map:
    contacts:
    - [IL1L, RMDR, 9]
    - [IL1R, RMDR, 4]
    - [IL1R, RMDL, 11]
    normalize: true
  group: IL1_RMD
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
  group: IL1_RMDV
  scale: 0.01762
- from: IL1
  to: ADE
  map:
    contacts:
    - [IL1L, ADEL, 3]
    normalize: true
  group: IL1_ADE
  scale: 0.01762
- from: IL1
  to: OLL
  map:
    contacts:
    - [IL1L, OLLL, 1]
    - [IL1R, OLLR, 1]
    normalize: true
  group: IL1_OLL
  scale: 0.01762
- from: IL1
  to: URB
  map:
    contacts:
    - [IL1L, URBL, 1]
    normalize: true
  group: IL1_URB
  scale: 0.01762
- from: IL1
  to: RME
  map:
    contacts:
    - [IL1L, RMER, 4]
    - [IL1R, RMEL, 5]
    normalize: true
  group: IL1_RME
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
  group: IL1_MD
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
  group: IL1_MV
  scale: 0.5285
- from: IL1
  to: URAV
  map:
    contacts:
    - [IL1L, URAVL, 4]
    normalize: true
  group: IL1_URAV
  scale: 0.01762
- from: URB
  to: RMDD
  map:
    contacts:
    - [URBL, RMDDR, 2]
    normalize: true
  group: URB_RMDD
  scale: 0.01762
- from: URB
  to: PVR
  map:
    contacts:
    - [URBL, PVR, 1]
    normalize: true
  group: URB_PVR
  scale: 0.01762
- from: URB
  to: RMH
  map:
    contacts:
    - [URBL, RMHR, 5]
    normalize: true
  group: URB_RMH
  scale: 0.01762
- from: URB
  to: URYD
  map:
    contacts:
    - [URBL, URYDL, 1]
    normalize: true
  group: URB_URYD
  scale: 0.01762
- from: URB
  to: URB
  map:
    contacts:
    - [URBL, URBL, 1]
    normalize: true
  group: URB_URB
  scale: 0.01762
- from: AVL
  to: HSN
  map:
    contacts:
    - [AVL, HSNR, 2]
    normalize: true
  group: AVL_HSN
  scale: 0.01762
- from: AVL
  to: PVP
  map:
    contacts:
    - [AVL, PVPR, 2]
    normalize: true
  group: AVL_PVP
  scale: 0.01762
- from: AVL
  to: AVE
  map:
    contacts:
    - [AVL, AVEL, 3]
    normalize: true
  group: AVL_AVE
  scale: 0.01762
- from: AVL
  to: RIS
  map:
    contacts:
    - [AVL, RIS, 1]
    normalize: true
  group: AVL_RIS
  scale: 0.01762
- from: AVL
  to: DD
  map:
    contacts:
    - [AVL, DD1, 4]
    - [AVL, DD6, 1]
    normalize: true
  group: AVL_DD
  scale: 0.01762
- from: AVL
  to: RIM
  map:
    contacts:
    - [AVL, RIMR, 2]
    normalize: true
  group: AVL_RIM
  scale: 0.01762
- from: AVL
  to: SABD
  map:
    contacts:
    - [AVL, SABD, 9]
    normalize: true
  group: AVL_SABD
  scale: 0.01762
- from: AVL
  to: DVC
  map:
    contacts:
    - [AVL, DVC, 2]
    normalize: true
  group: AVL_DVC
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
  group: AVL_MV
  scale: 0.5285
- from: AVL
  to: AVK
  map:
    contacts:
    - [AVL, AVKR, 2]
    normalize: true
  group: AVL_AVK
  scale: 0.01762
- from: AVL
  to: VC
  map:
    contacts:
    - [AVL, VC2, 2]
    - [AVL, VC1, 2]
    - [AVL, VC6, 1]
    normalize: true
  group: AVL_VC
  scale: 0.01762
- from: AVL
  to: DVB
  map:
    contacts:
    - [AVL, DVB, 1]
    normalize: true
  group: AVL_DVB
  scale: 0.01762
- from: AVL
  to: PVW
  map:
    contacts:
    - [AVL, PVWL, 1]
    normalize: true
  group: AVL_PVW
  scale: 0.01762
- from: AVL
  to: VD
  map:
    contacts:
    - [AVL, VD12, 3]
    normalize: true
  group: AVL_VD
  scale: 0.01762
- from: AVL
  to: SABV
  map:
    contacts:
    - [AVL, SABVL, 9]
    - [AVL, SABVR, 6]
    normalize: true
  group: AVL_SABV
  scale: 0.01762
- from: RME
  to: RMH
  map:
    contacts:
    - [RMER, RMHR, 3]
    normalize: true
  group: RME_RMH
  scale: 0.01762
- from: RME
  to: IL1
  map:
    contacts:
    - [RMER, IL1L, 4]
    - [RMEL, IL1R, 2]
    normalize: true
  group: RME_IL1
  scale: 0.01762
- from: RME
  to: RME
  map:
    contacts:
    - [RMER, RMER, 5]
    normalize: true
  group: RME_RME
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
  group: RME_MD
  scale: 0.5285
- from: RME
  to: MV
  map:
    contacts:
    - [RMER, MVL01, 14]
    - [RMER, MVL04, 7]
    - [RMEL, MVR04, 9]
    normalize: true
  group: RME_MV
  scale: 0.5285
- from: RMD
  to: RIV
  map:
    contacts:
    - [RMDL, RIVL, 1]
    normalize: true
  group: RMD_RIV
  scale: 0.01762
- from: RMD
  to: URX
  map:
    contacts:
    - [RMDL, URXR, 1]
    normalize: true
  group: RMD_URX
  scale: 0.01762
- from: RMD
  to: SMBV
  map:
    contacts:
    - [RMDL, SMBVR, 2]
    normalize: true
  group: RMD_SMBV
  scale: 0.01762
- from: RMD
  to: RIB
  map:
    contacts:
    - [RMDL, RIBR, 1]
    normalize: true
  group: RMD_RIB
  scale: 0.01762
- from: RMD
  to: RMH
  map:
    contacts:
    - [RMDL, RMHL, 3]
    normalize: true
  group: RMD_RMH
  scale: 0.01762
- from: RMD
  to: ADE
  map:
    contacts:
    - [RMDL, ADER, 3]
    normalize: true
  group: RMD_ADE
  scale: 0.01762
- from: RMD
  to: SIBV
  map:
    contacts:
    - [RMDL, SIBVR, 3]
    normalize: true
  group: RMD_SIBV
  scale: 0.01762
- from: RMD
  to: RMF
  map:
    contacts:
    - [RMDL, RMFR, 1]
    normalize: true
  group: RMD_RMF
  scale: 0.01762
- from: SIBD
  to: SIAD
  map:
    contacts:
    - [SIBDR, SIADR, 2]
    - [SIBDL, SIADL, 2]
    normalize: true
  group: SIBD_SIAD
  scale: 0.01762
- from: SIBD
  to: SMDD
  map:
    contacts:
    - [SIBDR, SMDDR, 10]
    normalize: true
  group: SIBD_SMDD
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
  group: SIBD_MD
  scale: 0.5285
- from: IL1
  to: URX
  map:
    contacts:
    - [IL1R, URXR, 1]
    normalize: true
  group: IL1_URX
  scale: 0.01762
- from: IL1
  to: RMH
  map:
    contacts:
    - [IL1R, RMHL, 3]
    normalize: true
  group: IL1_RMH
  scale: 0.01762
- from: SMDV
  to: AIB
  map:
    contacts:
    - [SMDVR, AIBR, 1]
    normalize: true
  group: SMDV_AIB
  scale: 0.01762
- from: SMDV
  to: RIM
  map:
    contacts:
    - [SMDVR, RIML, 1]
    normalize: true
  group: SMDV_RIM
  scale: 0.01762
- from: SMDV
  to: AVA
  map:
    contacts:
    - [SMDVR, AVAR, 1]
    normalize: true
  group: SMDV_AVA
  scale: 0.01762
- from: SMDV
  to: AVE
  map:
    contacts:
    - [SMDVR, AVER, 1]
    normalize: true
  group: SMDV_AVE
  scale: 0.01762
- from: SMDV
  to: VB
  map:
    contacts:
    - [SMDVR, VB1, 1]
    normalize: true
  group: SMDV_VB
  scale: 0.01762
- from: SMDV
  to: RMED
  map:
    contacts:
    - [SMDVR, RMED, 9]
    normalize: true
  group: SMDV_RMED
  scale: 0.01762
- from: VB
  to: AVE
  map:
    contacts:
    - [VB2, AVEL, 1]
    normalize: true
  group: VB_AVE
  scale: 0.01762
- from: VB
  to: VC
  map:
    contacts:
    - [VB2, VC2, 1]
    normalize: true
  group: VB_VC
  scale: 0.01762
- from: PHA
  to: PVQ
  map:
    contacts:
    - [PHAL, PVQL, 3]
    - [PHAR, PVQL, 4]
    - [PHAR, PVQR, 1]
    normalize: true
  group: PHA_PVQ
  scale: 0.01762
- from: PHA
  to: AVH
  map:
    contacts:
    - [PHAL, AVHR, 1]
    - [PHAL, AVHL, 4]
    - [PHAR, AVHR, 1]
    normalize: true
  group: PHA_AVH
  scale: 0.01762
- from: PHA
  to: AVF
  map:
    contacts:
    - [PHAL, AVFL, 4]
    normalize: true
  group: PHA_AVF
  scale: 0.01762
- from: PHA
  to: AVD
  map:
    contacts:
    - [PHAL, AVDR, 2]
    - [PHAR, AVDR, 2]
    normalize: true
  group: PHA_AVD
  scale: 0.01762
- from: PHA
  to: DVA
  map:
    contacts:
    - [PHAL, DVA, 2]
    - [PHAR, DVA, 6]
    normalize: true
  group: PHA_DVA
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
  group: PHA_PHB
  scale: 0.01762
- from: PHA
  to: AVG
  map:
    contacts:
    - [PHAL, AVG, 11]
    - [PHAR, AVG, 9]
    normalize: true
  group: PHA_AVG
  scale: 0.01762
- from: PHA
  to: DA
  map:
    contacts:
    - [PHAL, DA8, 3]
    - [PHAR, DA8, 2]
    normalize: true
  group: PHA_DA
  scale: 0.01762
- from: PHA
  to: PHA
  map:
    contacts:
    - [PHAL, PHAR, 13]
    - [PHAR, PHAL, 11]
    normalize: true
  group: PHA_PHA
  scale: 0.01762
- from: PHA
  to: PVP
  map:
    contacts:
    - [PHAR, PVPL, 3]
    normalize: true
  group: PHA_PVP
  scale: 0.01762
- from: PHA
  to: PVT
  map:
    contacts:
    - [PHAR, PVT, 2]
    normalize: true
  group: PHA_PVT
  scale: 0.01762
- from: PHB
  to: PHC
  map:
    contacts:
    - [PHBR, PHCL, 1]
    - [PHBR, PHCR, 3]
    normalize: true
  group: PHB_PHC
  scale: 0.01762
- from: PVT
  to: AIB
  map:
    contacts:
    - [PVT, AIBL, 5]
    - [PVT, AIBR, 10]
    normalize: true
  group: PVT_AIB
  scale: 0.01762
- from: PVT
  to: RMF
  map:
    contacts:
    - [PVT, RMFL, 3]
    - [PVT, RMFR, 7]
    normalize: true
  group: PVT_RMF
  scale: 0.01762
- from: PVT
  to: RIG
  map:
    contacts:
    - [PVT, RIGR, 6]
    - [PVT, RIGL, 1]
    normalize: true
  group: PVT_RIG
  scale: 0.01762
- from: PVT
  to: RIH
  map:
    contacts:
    - [PVT, RIH, 2]
    normalize: true
  group: PVT_RIH
  scale: 0.01762
- from: PVT
  to: RIS
  map:
    contacts:
    - [PVT, RIS, 1]
    normalize: true
  group: PVT_RIS
  scale: 0.01762
- from: PVT
  to: AVK
  map:
    contacts:
    - [PVT, AVKL, 7]
    - [PVT, AVKR, 8]
    normalize: true
  group: PVT_AVK
  scale: 0.01762
- from: PVT
  to: AVL
  map:
    contacts:
    - [PVT, AVL, 3]
    normalize: true
  group: PVT_AVL
  scale: 0.01762
- from: PVT
  to: RMEV
  map:
    contacts:
    - [PVT, RMEV, 4]
    normalize: true
  group: PVT_RMEV
  scale: 0.01762
- from: PVT
  to: DVC
  map:
    contacts:
    - [PVT, DVC, 3]
    normalize: true
  group: PVT_DVC
  scale: 0.01762
- from: PHC
  to: PVQ
  map:
    contacts:
    - [PHCL, PVQR, 2]
    - [PHCR, PVQR, 4]
    normalize: true
  group: PHC_PVQ
  scale: 0.01762
- from: PHC
  to: AVH
  map:
    contacts:
    - [PHCL, AVHR, 1]
    - [PHCR, AVHR, 2]
    normalize: true
  group: PHC_AVH
  scale: 0.01762
- from: PHC
  to: AVA
  map:
    contacts:
    - [PHCL, AVAL, 5]
    normalize: true
  group: PHC_AVA
  scale: 0.01762
- from: PHC
  to: PVC
  map:
    contacts:
    - [PHCL, PVCL, 7]
    - [PHCR, PVCR, 25]
    normalize: true
  group: PHC_PVC
  scale: 0.01762
- from: PHC
  to: DVA
  map:
    contacts:
    - [PHCL, DVA, 12]
    - [PHCR, DVA, 22]
    normalize: true
  group: PHC_DVA
  scale: 0.01762
- from: PHC
  to: VA
  map:
    contacts:
    - [PHCL, VA12, 6]
    - [PHCR, VA12, 8]
    normalize: true
  group: PHC_VA
  scale: 0.01762
- from: PHC
  to: PHA
  map:
    contacts:
    - [PHCL, PHAR, 1]
    - [PHCR, PHAR, 2]
    normalize: true
  group: PHC_PHA
  scale: 0.01762
- from: PHC
  to: PHC
  map:
    contacts:
    - [PHCL, PHCR, 2]
    - [PHCR, PHCL, 4]
    normalize: true
  group: PHC_PHC
  scale: 0.01762
- from: PHC
  to: LUA
  map:
    contacts:
    - [PHCL, LUAL, 2]
    - [PHCR, LUAR, 6]
    normalize: true
  group: PHC_LUA
  scale: 0.01762
- from: PHC
  to: DA
  map:
    contacts:
    - [PHCL, DA9, 1]
    - [PHCR, DA9, 23]
    normalize: true
  group: PHC_DA
  scale: 0.01762
- from: LUA
  to: PHB
  map:
    contacts:
    - [LUAL, PHBL, 2]
    normalize: true
  group: LUA_PHB
  scale: 0.01762
- from: DA
  to: DVA
  map:
    contacts:
    - [DA9, DVA, 1]
    normalize: true
  group: DA_DVA
  scale: 0.01762
- from: DA
  to: VA
  map:
    contacts:
    - [DA9, VA12, 1]
    - [DA9, VA11, 1]
    normalize: true
  group: DA_VA
  scale: 0.01762
- from: IL2D
  to: RIP
  map:
    contacts:
    - [IL2DL, RIPL, 28]
    - [IL2DR, RIPL, 1]
    - [IL2DR, RIPR, 43]
    normalize: true
  group: IL2D_RIP
  scale: 0.01762
- from: IL2D
  to: RIB
  map:
    contacts:
    - [IL2DL, RIBL, 1]
    normalize: true
  group: IL2D_RIB
  scale: 0.01762
- from: IL2D
  to: AVB
  map:
    contacts:
    - [IL2DL, AVBR, 2]
    normalize: true
  group: IL2D_AVB
  scale: 0.01762
- from: IL2D
  to: AUA
  map:
    contacts:
    - [IL2DL, AUAL, 2]
    normalize: true
  group: IL2D_AUA
  scale: 0.01762
- from: IL2D
  to: RIH
  map:
    contacts:
    - [IL2DL, RIH, 2]
    normalize: true
  group: IL2D_RIH
  scale: 0.01762
- from: IL2D
  to: IL1D
  map:
    contacts:
    - [IL2DL, IL1DL, 17]
    - [IL2DR, IL1DR, 28]
    normalize: true
  group: IL2D_IL1D
  scale: 0.01762
- from: IL2D
  to: RMH
  map:
    contacts:
    - [IL2DL, RMHL, 1]
    normalize: true
  group: IL2D_RMH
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
  group: IL2D_RME
  scale: 0.01762
- from: IL2D
  to: IL2D
  map:
    contacts:
    - [IL2DL, IL2DL, 2]
    normalize: true
  group: IL2D_IL2D
  scale: 0.01762
- from: IL2D
  to: OLQD
  map:
    contacts:
    - [IL2DL, OLQDL, 2]
    - [IL2DR, OLQDR, 2]
    normalize: true
  group: IL2D_OLQD
  scale: 0.01762
- from: IL2D
  to: URAD
  map:
    contacts:
    - [IL2DL, URADL, 8]
    - [IL2DR, URADR, 5]
    normalize: true
  group: IL2D_URAD
  scale: 0.01762
- from: IL2D
  to: RMED
  map:
    contacts:
    - [IL2DL, RMED, 2]
    - [IL2DR, RMED, 3]
    normalize: true
  group: IL2D_RMED
  scale: 0.01762
- from: IL2D
  to: RMEV
  map:
    contacts:
    - [IL2DL, RMEV, 1]
    - [IL2DR, RMEV, 5]
    normalize: true
  group: IL2D_RMEV
  scale: 0.01762
- from: OLQD
  to: CEPD
  map:
    contacts:
    - [OLQDL, CEPDL, 3]
    normalize: true
  group: OLQD_CEPD
  scale: 0.01762
- from: OLQD
  to: RIH
  map:
    contacts:
    - [OLQDL, RIH, 3]
    - [OLQDR, RIH, 2]
    normalize: true
  group: OLQD_RIH
  scale: 0.01762
- from: OLQD
  to: RIC
  map:
    contacts:
    - [OLQDL, RICR, 6]
    - [OLQDR, RICL, 2]
    - [OLQDR, RICR, 2]
    normalize: true
  group: OLQD_RIC
  scale: 0.01762
- from: OLQD
  to: SIBV
  map:
    contacts:
    - [OLQDL, SIBVL, 10]
    - [OLQDR, SIBVR, 6]
    normalize: true
  group: OLQD_SIBV
  scale: 0.01762
- from: OLQD
  to: RMDD
  map:
    contacts:
    - [OLQDL, RMDDL, 1]
    - [OLQDL, RMDDR, 10]
    - [OLQDR, RMDDL, 11]
    normalize: true
  group: OLQD_RMDD
  scale: 0.01762
- from: OLQD
  to: RMH
  map:
    contacts:
    - [OLQDL, RMHL, 1]
    - [OLQDR, RMHR, 3]
    normalize: true
  group: OLQD_RMH
  scale: 0.01762
- from: OLQD
  to: URYD
  map:
    contacts:
    - [OLQDL, URYDL, 3]
    normalize: true
  group: OLQD_URYD
  scale: 0.01762
- from: OLQD
  to: RME
  map:
    contacts:
    - [OLQDL, RMEL, 2]
    - [OLQDR, RMER, 1]
    normalize: true
  group: OLQD_RME
  scale: 0.01762
- from: OLQD
  to: RMED
  map:
    contacts:
    - [OLQDL, RMED, 1]
    normalize: true
  group: OLQD_RMED
  scale: 0.01762
- from: OLQD
  to: MD
  map:
    contacts:
    - [OLQDL, MDL06, 1]
    normalize: true
  group: OLQD_MD
  scale: 0.5285
- from: URAD
  to: RIP
  map:
    contacts:
    - [URADL, RIPL, 12]
    - [URADR, RIPR, 16]
    normalize: true
  group: URAD_RIP
  scale: 0.01762
- from: URAD
  to: RIH
  map:
    contacts:
    - [URADL, RIH, 3]
    normalize: true
  group: URAD_RIH
  scale: 0.01762
- from: URAD
  to: IL1D
  map:
    contacts:
    - [URADL, IL1DL, 4]
    - [URADR, IL1DR, 3]
    normalize: true
  group: URAD_IL1D
  scale: 0.01762
- from: URAD
  to: RME
  map:
    contacts:
    - [URADL, RMEL, 8]
    - [URADR, RMER, 1]
    normalize: true
  group: URAD_RME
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
  group: URAD_MD
  scale: 0.5285
- from: RME
  to: OLL
  map:
    contacts:
    - [RMEL, OLLR, 1]
    normalize: true
  group: RME_OLL
  scale: 0.01762
- from: RME
  to: RIP
  map:
    contacts:
    - [RMEL, RIPR, 1]
    normalize: true
  group: RME_RIP
  scale: 0.01762
- from: RME
  to: RMEV
  map:
    contacts:
    - [RMEL, RMEV, 1]
    normalize: true
  group: RME_RMEV
  scale: 0.01762
- from: RMED
  to: RIB
  map:
    contacts:
    - [RMED, RIBL, 1]
    - [RMED, RIBR, 1]
    normalize: true
  group: RMED_RIB
  scale: 0.01762
- from: RMED
  to: SMDD
  map:
    contacts:
    - [RMED, SMDDR, 4]
    - [RMED, SMDDL, 1]
    normalize: true
  group: RMED_SMDD
  scale: 0.01762
- from: RMED
  to: RMED
  map:
    contacts:
    - [RMED, RMED, 1]
    normalize: true
  group: RMED_RMED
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
  group: RMED_MV
  scale: 0.5285
- from: RMEV
  to: SMDV
  map:
    contacts:
    - [RMEV, SMDVL, 1]
    normalize: true
  group: RMEV_SMDV
  scale: 0.01762
- from: RMEV
  to: RIH
  map:
    contacts:
    - [RMEV, RIH, 2]
    normalize: true
  group: RMEV_RIH
  scale: 0.01762
- from: RMEV
  to: RIB
  map:
    contacts:
    - [RMEV, RIBR, 2]
    normalize: true
  group: RMEV_RIB
  scale: 0.01762
- from: RMEV
  to: RMDD
  map:
    contacts:
    - [RMEV, RMDDL, 1]
    - [RMEV, RMDDR, 1]
    normalize: true
  group: RMEV_RMDD
  scale: 0.01762
- from: RMEV
  to: SMDD
  map:
    contacts:
    - [RMEV, SMDDR, 1]
    normalize: true
  group: RMEV_SMDD
  scale: 0.01762
- from: RMEV
  to: RIS
  map:
    contacts:
    - [RMEV, RIS, 1]
    normalize: true
  group: RMEV_RIS
  scale: 0.01762
- from: RMEV
  to: RMED
  map:
    contacts:
    - [RMEV, RMED, 1]
    normalize: true
  group: RMEV_RMED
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
  group: RMEV_MD
  scale: 0.5285
- from: IL2D
  to: RIC
  map:
    contacts:
    - [IL2DR, RICL, 1]
    - [IL2DR, RICR, 2]
    normalize: true
  group: IL2D_RIC
  scale: 0.01762
- from: IL2D
  to: CEPD
  map:
    contacts:
    - [IL2DR, CEPDR, 2]
    normalize: true
  group: IL2D_CEPD
  scale: 0.01762
- from: OLQD
  to: IL1D
  map:
    contacts:
    - [OLQDR, IL1DR, 1]
    normalize: true
  group: OLQD_IL1D
  scale: 0.01762
- from: IL1D
  to: OLL
  map:
    contacts:
    - [IL1DR, OLLR, 1]
    normalize: true
  group: IL1D_OLL
  scale: 0.01762
- from: IL1D
  to: PVR
  map:
    contacts:
    - [IL1DR, PVR, 5]
    normalize: true
  group: IL1D_PVR
  scale: 0.01762
- from: IL1D
  to: IL1
  map:
    contacts:
    - [IL1DR, IL1R, 2]
    normalize: true
  group: IL1D_IL1
  scale: 0.01762
- from: IL1D
  to: IL1D
  map:
    contacts:
    - [IL1DR, IL1DR, 1]
    normalize: true
  group: IL1D_IL1D
  scale: 0.01762
- from: IL1D
  to: URYD
  map:
    contacts:
    - [IL1DR, URYDR, 2]
    normalize: true
  group: IL1D_URYD
  scale: 0.01762
- from: URAD
  to: URYD
  map:
    contacts:
    - [URADR, URYDR, 1]
    normalize: true
  group: URAD_URYD
  scale: 0.01762
- from: URAV
  to: RIB
  map:
    contacts:
    - [URAVL, RIBL, 1]
    normalize: true
  group: URAV_RIB
  scale: 0.01762
- from: URAV
  to: AVE
  map:
    contacts:
    - [URAVL, AVER, 1]
    normalize: true
  group: URAV_AVE
  scale: 0.01762
- from: URAV
  to: CEPV
  map:
    contacts:
    - [URAVL, CEPVL, 1]
    normalize: true
  group: URAV_CEPV
  scale: 0.01762
- from: URAV
  to: DVC
  map:
    contacts:
    - [URAVL, DVC, 1]
    normalize: true
  group: URAV_DVC
  scale: 0.01762
- from: IL2V
  to: RIP
  map:
    contacts:
    - [IL2VL, RIPL, 36]
    - [IL2VR, RIPR, 43]
    normalize: true
  group: IL2V_RIP
  scale: 0.01762
- from: IL2V
  to: RIA
  map:
    contacts:
    - [IL2VL, RIAL, 4]
    - [IL2VR, RIAR, 2]
    normalize: true
  group: IL2V_RIA
  scale: 0.01762
- from: IL2V
  to: RIH
  map:
    contacts:
    - [IL2VL, RIH, 5]
    - [IL2VR, RIH, 5]
    normalize: true
  group: IL2V_RIH
  scale: 0.01762
- from: IL2V
  to: IL2
  map:
    contacts:
    - [IL2VL, IL2L, 1]
    normalize: true
  group: IL2V_IL2
  scale: 0.01762
- from: IL2V
  to: OLQV
  map:
    contacts:
    - [IL2VL, OLQVL, 6]
    - [IL2VR, OLQVR, 9]
    normalize: true
  group: IL2V_OLQV
  scale: 0.01762
- from: IL2V
  to: BAG
  map:
    contacts:
    - [IL2VL, BAGR, 1]
    normalize: true
  group: IL2V_BAG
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
  group: IL2V_RME
  scale: 0.01762
- from: IL2V
  to: RMEV
  map:
    contacts:
    - [IL2VL, RMEV, 2]
    - [IL2VR, RMEV, 15]
    normalize: true
  group: IL2V_RMEV
  scale: 0.01762
- from: IL2V
  to: URAV
  map:
    contacts:
    - [IL2VL, URAVL, 7]
    - [IL2VR, URAVR, 16]
    normalize: true
  group: IL2V_URAV
  scale: 0.01762
- from: IL2V
  to: IL1V
  map:
    contacts:
    - [IL2VL, IL1VL, 27]
    - [IL2VR, IL1VR, 29]
    normalize: true
  group: IL2V_IL1V
  scale: 0.01762
- from: IL2V
  to: DVC
  map:
    contacts:
    - [IL2VL, DVC, 1]
    normalize: true
  group: IL2V_DVC
  scale: 0.01762
- from: IL1V
  to: RIP
  map:
    contacts:
    - [IL1VL, RIPL, 13]
    - [IL1VR, RIPR, 16]
    normalize: true
  group: IL1V_RIP
  scale: 0.01762
- from: IL1V
  to: OLQV
  map:
    contacts:
    - [IL1VL, OLQVL, 2]
    - [IL1VR, OLQVR, 5]
    normalize: true
  group: IL1V_OLQV
  scale: 0.01762
- from: IL1V
  to: RMDD
  map:
    contacts:
    - [IL1VL, RMDDL, 30]
    - [IL1VR, RMDDR, 40]
    normalize: true
  group: IL1V_RMDD
  scale: 0.01762
- from: IL1V
  to: RMH
  map:
    contacts:
    - [IL1VL, RMHL, 1]
    normalize: true
  group: IL1V_RMH
  scale: 0.01762
- from: IL1V
  to: IL1
  map:
    contacts:
    - [IL1VL, IL1L, 3]
    - [IL1VR, IL1R, 4]
    normalize: true
  group: IL1V_IL1
  scale: 0.01762
- from: IL1V
  to: AVL
  map:
    contacts:
    - [IL1VL, AVL, 1]
    normalize: true
  group: IL1V_AVL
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
  group: IL1V_MV
  scale: 0.5285
- from: IL1V
  to: URAV
  map:
    contacts:
    - [IL1VL, URAVL, 4]
    - [IL1VR, URAVR, 4]
    normalize: true
  group: IL1V_URAV
  scale: 0.01762
- from: IL1V
  to: IL1V
  map:
    contacts:
    - [IL1VL, IL1VL, 5]
    normalize: true
  group: IL1V_IL1V
  scale: 0.01762
- from: IL1V
  to: RMDV
  map:
    contacts:
    - [IL1VL, RMDVR, 3]
    - [IL1VR, RMDVL, 5]
    normalize: true
  group: IL1V_RMDV
  scale: 0.01762
- from: IL1V
  to: URYV
  map:
    contacts:
    - [IL1VL, URYVL, 4]
    normalize: true
  group: IL1V_URYV
  scale: 0.01762
- from: DVC
  to: RIB
  map:
    contacts:
    - [DVC, RIBL, 2]
    - [DVC, RIBR, 6]
    normalize: true
  group: DVC_RIB
  scale: 0.01762
- from: DVC
  to: AIB
  map:
    contacts:
    - [DVC, AIBL, 3]
    - [DVC, AIBR, 3]
    normalize: true
  group: DVC_AIB
  scale: 0.01762
- from: DVC
  to: RMF
  map:
    contacts:
    - [DVC, RMFL, 14]
    - [DVC, RMFR, 9]
    normalize: true
  group: DVC_RMF
  scale: 0.01762
- from: DVC
  to: RIG
  map:
    contacts:
    - [DVC, RIGR, 13]
    - [DVC, RIGL, 16]
    normalize: true
  group: DVC_RIG
  scale: 0.01762
- from: DVC
  to: AVB
  map:
    contacts:
    - [DVC, AVBL, 1]
    normalize: true
  group: DVC_AVB
  scale: 0.01762
- from: DVC
  to: AVA
  map:
    contacts:
    - [DVC, AVAL, 14]
    - [DVC, AVAR, 16]
    normalize: true
  group: DVC_AVA
  scale: 0.01762
- from: DVC
  to: RIV
  map:
    contacts:
    - [DVC, RIVR, 2]
    normalize: true
  group: DVC_RIV
  scale: 0.01762
- from: DVC
  to: AVK
  map:
    contacts:
    - [DVC, AVKL, 2]
    normalize: true
  group: DVC_AVK
  scale: 0.01762
- from: DVC
  to: PVD
  map:
    contacts:
    - [DVC, PVDR, 1]
    normalize: true
  group: DVC_PVD
  scale: 0.01762
- from: DVC
  to: PVT
  map:
    contacts:
    - [DVC, PVT, 1]
    normalize: true
  group: DVC_PVT
  scale: 0.01762
- from: DVC
  to: URAV
  map:
    contacts:
    - [DVC, URAVL, 1]
    normalize: true
  group: DVC_URAV
  scale: 0.01762
- from: DVC
  to: MV
  map:
    contacts:
    - [DVC, MVR20, 2]
    normalize: true
  group: DVC_MV
  scale: 0.5285
- from: DVC
  to: VD
  map:
    contacts:
    - [DVC, VD9, 2]
    normalize: true
  group: DVC_VD
  scale: 0.01762
- from: IL2V
  to: ADL
  map:
    contacts:
    - [IL2VR, ADLR, 1]
    normalize: true
  group: IL2V_ADL
  scale: 0.01762
- from: IL2V
  to: URX
  map:
    contacts:
    - [IL2VR, URXR, 1]
    normalize: true
  group: IL2V_URX
  scale: 0.01762
- from: IL2V
  to: AVA
  map:
    contacts:
    - [IL2VR, AVAL, 1]
    normalize: true
  group: IL2V_AVA
  scale: 0.01762
- from: IL2V
  to: SIAD
  map:
    contacts:
    - [IL2VR, SIADR, 1]
    normalize: true
  group: IL2V_SIAD
  scale: 0.01762
- from: IL2V
  to: RMED
  map:
    contacts:
    - [IL2VR, RMED, 2]
    normalize: true
  group: IL2V_RMED
  scale: 0.01762
- from: IL1V
  to: OLL
  map:
    contacts:
    - [IL1VR, OLLR, 1]
    normalize: true
  group: IL1V_OLL
  scale: 0.01762
- from: IL1V
  to: IL2V
  map:
    contacts:
    - [IL1VR, IL2VR, 2]
    normalize: true
  group: IL1V_IL2V
  scale: 0.01762
- from: URYD
  to: AWC
  map:
    contacts:
    - [URYDR, AWCL, 1]
    normalize: true
  group: URYD_AWC
  scale: 0.01762
- from: URYD
  to: AVB
  map:
    contacts:
    - [URYDR, AVBL, 1]
    normalize: true
  group: URYD_AVB
  scale: 0.01762
- from: URYD
  to: URX
  map:
    contacts:
    - [URYDR, URXR, 1]
    normalize: true
  group: URYD_URX
  scale: 0.01762
- from: URYD
  to: CEPD
  map:
    contacts:
    - [URYDR, CEPDR, 3]
    normalize: true
  group: URYD_CEPD
  scale: 0.01762
- from: URYD
  to: SMDV
  map:
    contacts:
    - [URYDR, SMDVR, 3]
    normalize: true
  group: URYD_SMDV
  scale: 0.01762
- from: URYD
  to: RMED
  map:
    contacts:
    - [URYDR, RMED, 7]
    normalize: true
  group: URYD_RMED
  scale: 0.01762
- from: URYD
  to: MD
  map:
    contacts:
    - [URYDR, MDR02, 2]
    normalize: true
  group: URYD_MD
  scale: 0.5285
- from: RMDV
  to: RIA
  map:
    contacts:
    - [RMDVR, RIAR, 1]
    normalize: true
  group: RMDV_RIA
  scale: 0.01762
- from: RMDV
  to: SMBD
  map:
    contacts:
    - [RMDVR, SMBDR, 1]
    normalize: true
  group: RMDV_SMBD
  scale: 0.01762
- from: RMDV
  to: AVA
  map:
    contacts:
    - [RMDVR, AVAR, 1]
    normalize: true
  group: RMDV_AVA
  scale: 0.01762
- from: RMDV
  to: MD
  map:
    contacts:
    - [RMDVR, MDL03, 5]
    normalize: true
  group: RMDV_MD
  scale: 0.5285
- from: RMDV
  to: IL1D
  map:
    contacts:
    - [RMDVR, IL1DR, 1]
    normalize: true
  group: RMDV_IL1D
  scale: 0.01762
- from: RMDV
  to: URAV
  map:
    contacts:
    - [RMDVR, URAVL, 8]
    normalize: true
  group: RMDV_URAV
  scale: 0.01762
- from: RMDV
  to: SIBV
  map:
    contacts:
    - [RMDVR, SIBVR, 1]
    normalize: true
  group: RMDV_SIBV
  scale: 0.01762
- from: SIBV
  to: AVD
  map:
    contacts:
    - [SIBVR, AVDR, 1]
    normalize: true
  group: SIBV_AVD
  scale: 0.01762
- from: SIBV
  to: RID
  map:
    contacts:
    - [SIBVR, RID, 1]
    normalize: true
  group: SIBV_RID
  scale: 0.01762
- from: SIBV
  to: MD
  map:
    contacts:
    - [SIBVR, MDR04, 1]
    normalize: true
  group: SIBV_MD
  scale: 0.5285
- from: URYV
  to: URX
  map:
    contacts:
    - [URYVL, URXL, 2]
    normalize: true
  group: URYV_URX
  scale: 0.01762
- from: URYV
  to: RIH
  map:
    contacts:
    - [URYVL, RIH, 2]
    normalize: true
  group: URYV_RIH
  scale: 0.01762
- from: URYV
  to: AVD
  map:
    contacts:
    - [URYVL, AVDR, 2]
    normalize: true
  group: URYV_AVD
  scale: 0.01762
- from: URYV
  to: OLQV
  map:
    contacts:
    - [URYVL, OLQVL, 9]
    normalize: true
  group: URYV_OLQV
  scale: 0.01762
- from: URYV
  to: AVJ
  map:
    contacts:
    - [URYVL, AVJR, 1]
    normalize: true
  group: URYV_AVJ
  scale: 0.01762
- from: URYV
  to: RID
  map:
    contacts:
    - [URYVL, RID, 4]
    normalize: true
  group: URYV_RID
  scale: 0.01762
- from: URYV
  to: RIS
  map:
    contacts:
    - [URYVL, RIS, 1]
    normalize: true
  group: URYV_RIS
  scale: 0.01762
- from: URYV
  to: OLL
  map:
    contacts:
    - [URYVL, OLLL, 9]
    normalize: true
  group: URYV_OLL
  scale: 0.01762
- from: AVF
  to: AIA
  map:
    contacts:
    - [AVFR, AIAL, 1]
    normalize: true
  group: AVF_AIA
  scale: 0.01762
- from: AVF
  to: ASH
  map:
    contacts:
    - [AVFR, ASHR, 1]
    normalize: true
  group: AVF_ASH
  scale: 0.01762
- from: AVF
  to: PVP
  map:
    contacts:
    - [AVFR, PVPR, 1]
    normalize: true
  group: AVF_PVP
  scale: 0.01762
- from: AVF
  to: AVA
  map:
    contacts:
    - [AVFR, AVAL, 1]
    normalize: true
  group: AVF_AVA
  scale: 0.01762
- from: AVF
  to: RMG
  map:
    contacts:
    - [AVFR, RMGL, 1]
    normalize: true
  group: AVF_RMG
  scale: 0.01762
- from: AVF
  to: RMDD
  map:
    contacts:
    - [AVFR, RMDDL, 1]
    normalize: true
  group: AVF_RMDD
  scale: 0.01762
- from: AVF
  to: PVC
  map:
    contacts:
    - [AVFR, PVCR, 1]
    normalize: true
  group: AVF_PVC
  scale: 0.01762
- from: AVF
  to: VA
  map:
    contacts:
    - [AVFR, VA2, 1]
    normalize: true
  group: AVF_VA
  scale: 0.01762
- from: AVF
  to: PVD
  map:
    contacts:
    - [AVFR, PVDL, 1]
    normalize: true
  group: AVF_PVD
  scale: 0.01762
- from: AVF
  to: VD
  map:
    contacts:
    - [AVFR, VD11, 1]
    normalize: true
  group: AVF_VD
  scale: 0.01762
- from: AVK
  to: PVQ
  map:
    contacts:
    - [AVKR, PVQL, 1]
    normalize: true
  group: AVK_PVQ
  scale: 0.01762
- from: AVK
  to: RIG
  map:
    contacts:
    - [AVKR, RIGL, 1]
    normalize: true
  group: AVK_RIG
  scale: 0.01762
- from: AVK
  to: SMBD
  map:
    contacts:
    - [AVKR, SMBDL, 3]
    normalize: true
  group: AVK_SMBD
  scale: 0.01762
- from: AVK
  to: RMG
  map:
    contacts:
    - [AVKR, RMGL, 2]
    normalize: true
  group: AVK_RMG
  scale: 0.01762
- from: AVK
  to: SIAD
  map:
    contacts:
    - [AVKR, SIADL, 3]
    normalize: true
  group: AVK_SIAD
  scale: 0.01762
- from: AVK
  to: SMDD
  map:
    contacts:
    - [AVKR, SMDDR, 3]
    normalize: true
  group: AVK_SMDD
  scale: 0.01762
- from: AVK
  to: RMH
  map:
    contacts:
    - [AVKR, RMHR, 1]
    normalize: true
  group: AVK_RMH
  scale: 0.01762
- from: AVK
  to: PVP
  map:
    contacts:
    - [AVKR, PVPL, 1]
    normalize: true
  group: AVK_PVP
  scale: 0.01762
- from: AVK
  to: BDU
  map:
    contacts:
    - [AVKR, BDUL, 3]
    normalize: true
  group: AVK_BDU
  scale: 0.01762
- from: AVK
  to: AVK
  map:
    contacts:
    - [AVKR, AVKL, 3]
    normalize: true
  group: AVK_AVK
  scale: 0.01762
- from: AVK
  to: PVM
  map:
    contacts:
    - [AVKR, PVM, 2]
    normalize: true
  group: AVK_PVM
  scale: 0.01762
- from: AVK
  to: SMDV
  map:
    contacts:
    - [AVKR, SMDVR, 1]
    normalize: true
  group: AVK_SMDV
  scale: 0.01762
- from: DD
  to: DB
  map:
    contacts:
    - [DD6, DB7, 1]
    normalize: true
  group: DD_DB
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
  group: VD_DD
  scale: 0.01762
- from: VC
  to: PVQ
  map:
    contacts:
    - [VC2, PVQR, 1]
    - [VC3, PVQR, 2]
    normalize: true
  group: VC_PVQ
  scale: 0.01762
- from: VC
  to: PVP
  map:
    contacts:
    - [VC2, PVPR, 1]
    - [VC1, PVPR, 1]
    - [VC3, PVPR, 2]
    normalize: true
  group: VC_PVP
  scale: 0.01762
- from: VC
  to: PVC
  map:
    contacts:
    - [VC2, PVCL, 1]
    normalize: true
  group: VC_PVC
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
  group: VC_DD
  scale: 0.01762
- from: VC
  to: DB
  map:
    contacts:
    - [VC2, DB4, 1]
    normalize: true
  group: VC_DB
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
  group: VC_PVT
  scale: 0.01762
- from: VC
  to: DVC
  map:
    contacts:
    - [VC2, DVC, 3]
    - [VC1, DVC, 1]
    - [VC5, DVC, 3]
    normalize: true
  group: VC_DVC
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
  group: VC_MV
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
  group: VC_VD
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
  group: VC_VC
  scale: 0.01762
- from: DVB
  to: PVP
  map:
    contacts:
    - [DVB, PVPL, 10]
    normalize: true
  group: DVB_PVP
  scale: 0.01762
- from: DVB
  to: DA
  map:
    contacts:
    - [DVB, DA8, 10]
    normalize: true
  group: DVB_DA
  scale: 0.01762
- from: DVB
  to: AVL
  map:
    contacts:
    - [DVB, AVL, 21]
    normalize: true
  group: DVB_AVL
  scale: 0.01762
- from: DVB
  to: PHC
  map:
    contacts:
    - [DVB, PHCL, 2]
    normalize: true
  group: DVB_PHC
  scale: 0.01762
- from: DVB
  to: DVC
  map:
    contacts:
    - [DVB, DVC, 5]
    normalize: true
  group: DVB_DVC
  scale: 0.01762
- from: DVB
  to: DD
  map:
    contacts:
    - [DVB, DD6, 10]
    normalize: true
  group: DVB_DD
  scale: 0.01762
- from: DVB
  to: VD
  map:
    contacts:
    - [DVB, VD13, 1]
    normalize: true
  group: DVB_VD
  scale: 0.01762
- from: DVB
  to: PDA
  map:
    contacts:
    - [DVB, PDA, 2]
    normalize: true
  group: DVB_PDA
  scale: 0.01762
- from: VC
  to: AVF
  map:
    contacts:
    - [VC1, AVFL, 1]
    - [VC5, AVFL, 2]
    - [VC5, AVFR, 1]
    normalize: true
  group: VC_AVF
  scale: 0.01762
- from: VC
  to: AVL
  map:
    contacts:
    - [VC1, AVL, 2]
    - [VC6, AVL, 4]
    - [VC3, AVL, 1]
    normalize: true
  group: VC_AVL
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
  group: VD_AVA
  scale: 0.01762
- from: VD
  to: PVT
  map:
    contacts:
    - [VD11, PVT, 1]
    - [VD8, PVT, 1]
    normalize: true
  group: VD_PVT
  scale: 0.01762
- from: PVW
  to: PVC
  map:
    contacts:
    - [PVWL, PVCL, 1]
    - [PVWL, PVCR, 1]
    - [PVWR, PVCR, 1]
    normalize: true
  group: PVW_PVC
  scale: 0.01762
- from: PVW
  to: AVJ
  map:
    contacts:
    - [PVWL, AVJL, 1]
    normalize: true
  group: PVW_AVJ
  scale: 0.01762
- from: PVW
  to: PVT
  map:
    contacts:
    - [PVWL, PVT, 1]
    - [PVWR, PVT, 2]
    normalize: true
  group: PVW_PVT
  scale: 0.01762
- from: PVW
  to: PVW
  map:
    contacts:
    - [PVWL, PVWR, 1]
    normalize: true
  group: PVW_PVW
  scale: 0.01762
- from: PVW
  to: VD
  map:
    contacts:
    - [PVWL, VD12, 1]
    normalize: true
  group: PVW_VD
  scale: 0.01762
- from: PVW
  to: AVD
  map:
    contacts:
    - [PVWR, AVDR, 2]
    normalize: true
  group: PVW_AVD
  scale: 0.01762
- from: PVW
  to: AVA
  map:
    contacts:
    - [PVWR, AVAR, 1]
    normalize: true
  group: PVW_AVA
  scale: 0.01762
- from: PVW
  to: LUA
  map:
    contacts:
    - [PVWR, LUAR, 1]
    normalize: true
  group: PVW_LUA
  scale: 0.01762
- from: PVW
  to: VA
  map:
    contacts:
    - [PVWR, VA12, 1]
    normalize: true
  group: PVW_VA
  scale: 0.01762
- from: PVW
  to: AVL
  map:
    contacts:
    - [PVWR, AVL, 1]
    normalize: true
  group: PVW_AVL
  scale: 0.01762
- from: PDB
  to: DD
  map:
    contacts:
    - [PDB, DD6, 2]
    normalize: true
  group: PDB_DD
  scale: 0.01762
- from: PDB
  to: VD
  map:
    contacts:
    - [PDB, VD12, 10]
    - [PDB, VD13, 2]
    normalize: true
  group: PDB_VD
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
  group: PDB_MD
  scale: 0.5285
- from: VD
  to: VC
  map:
    contacts:
    - [VD12, VC6, 1]
    normalize: true
  group: VD_VC
  scale: 0.01762
- from: VA
  to: PVN
  map:
    contacts:
    - [VA11, PVNR, 1]
    normalize: true
  group: VA_PVN
  scale: 0.01762
- from: VD
  to: PVN
  map:
    contacts:
    - [VD6, PVNR, 1]
    normalize: true
  group: VD_PVN
  scale: 0.01762
- from: VD
  to: PVC
  map:
    contacts:
    - [VD13, PVCR, 1]
    normalize: true
  group: VD_PVC
  scale: 0.01762
- from: VD
  to: PVW
  map:
    contacts:
    - [VD13, PVWL, 1]
    normalize: true
  group: VD_PVW
  scale: 0.01762
- from: VD
  to: VD
  map:
    contacts:
    - [VD13, VD12, 1]
    - [VD13, VD13, 2]
    normalize: true
  group: VD_VD
  scale: 0.01762
- from: VD
  to: MD
  map:
    contacts:
    - [VD13, MD, 3]
    normalize: true
  group: VD_MD
  scale: 0.5285
- from: PDA
  to: PVN
  map:
    contacts:
    - [PDA, PVNR, 1]
    normalize: true
  group: PDA_PVN
  scale: 0.01762
- from: PDA
  to: DA
  map:
    contacts:
    - [PDA, DA9, 1]
    normalize: true
  group: PDA_DA
  scale: 0.01762
- from: PDA
  to: DD
  map:
    contacts:
    - [PDA, DD6, 3]
    normalize: true
  group: PDA_DD
  scale: 0.01762
- from: PDA
  to: VD
  map:
    contacts:
    - [PDA, VD11, 10]
    - [PDA, VD12, 12]
    - [PDA, VD13, 3]
    normalize: true
  group: PDA_VD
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
  group: PDA_MD
  scale: 0.5285
- from: RMF
  to: RIH
  map:
    contacts:
    - [RMFR, RIH, 1]
    normalize: true
  group: RMF_RIH
  scale: 0.01762
- from: SABV
  to: RIG
  map:
    contacts:
    - [SABVL, RIGR, 1]
    normalize: true
  group: SABV_RIG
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
  group: SABV_MV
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
  group: AS_DA
  scale: 0.01762
- from: DB
  to: RID
  map:
    contacts:
    - [DB1, RID, 1]
    normalize: true
  group: DB_RID
  scale: 0.01762
- from: DB
  to: FLP
  map:
    contacts:
    - [DB1, FLPR, 1]
    normalize: true
  group: DB_FLP
  scale: 0.01762
- from: VC
  to: AVG
  map:
    contacts:
    - [VC6, AVG, 2]
    normalize: true
  group: VC_AVG
  scale: 0.01762
- from: VC
  to: PVN
  map:
    contacts:
    - [VC6, PVNR, 4]
    - [VC3, PVNR, 1]
    normalize: true
  group: VC_PVN
  scale: 0.01762
- from: AS
  to: AS
  map:
    contacts:
    - [AS1, AS1, 3]
    - [AS5, AS5, 3]
    normalize: true
  group: AS_AS
  scale: 0.01762
- from: VA
  to: AVD
  map:
    contacts:
    - [VA4, AVDL, 1]
    normalize: true
  group: VA_AVD
  scale: 0.01762
- from: VA
  to: AVE
  map:
    contacts:
    - [VA4, AVER, 1]
    normalize: true
  group: VA_AVE
  scale: 0.01762
- from: VD
  to: AVE
  map:
    contacts:
    - [VD2, AVEL, 1]
    normalize: true
  group: VD_AVE
  scale: 0.01762
- from: VD
  to: AS
  map:
    contacts:
    - [VD2, AS1, 1]
    normalize: true
  group: VD_AS
  scale: 0.01762
- from: AS
  to: RID
  map:
    contacts:
    - [AS2, RID, 2]
    normalize: true
  group: AS_RID
  scale: 0.01762
- from: DD
  to: MV
  map:
    contacts:
    - [DD3, MV, 1]
    normalize: true
  group: DD_MV
  scale: 0.5285
- from: AS
  to: PVD
  map:
    contacts:
    - [AS5, PVDL, 1]
    normalize: true
  group: AS_PVD
  scale: 0.01762
- from: VC
  to: HSN
  map:
    contacts:
    - [VC3, HSNR, 1]
    - [VC5, HSNL, 1]
    - [VC5, HSNR, 3]
    normalize: true
  group: VC_HSN
  scale: 0.01762
- from: VC
  to: AVB
  map:
    contacts:
    - [VC3, AVBL, 1]
    - [VC4, AVBR, 1]
    normalize: true
  group: VC_AVB
  scale: 0.01762
- from: VC
  to: AVJ
  map:
    contacts:
    - [VC3, AVJL, 1]
    normalize: true
  group: VC_AVJ
  scale: 0.01762
- from: VC
  to: VB
  map:
    contacts:
    - [VC3, VB2, 1]
    - [VC3, VB4, 1]
    normalize: true
  group: VC_VB
  scale: 0.01762
- from: VC
  to: SABV
  map:
    contacts:
    - [VC3, SABVL, 1]
    normalize: true
  group: VC_SABV
  scale: 0.01762
- from: VB
  to: AVG
  map:
    contacts:
    - [VB4, AVG, 1]
    normalize: true
  group: VB_AVG
  scale: 0.01762
- from: VB
  to: PVT
  map:
    contacts:
    - [VB10, PVT, 1]
    normalize: true
  group: VB_PVT
  scale: 0.01762
- from: VC
  to: PVR
  map:
    contacts:
    - [VC5, PVR, 1]
    normalize: true
  group: VC_PVR
  scale: 0.01762
- from: VC
  to: AVH
  map:
    contacts:
    - [VC4, AVHR, 1]
    normalize: true
  group: VC_AVH
  scale: 0.01762
- from: I1
  to: I2
  kind: electrical
  map:
    contacts:
    - [I1L, I2L, 2]
    - [I1R, I2R, 1]
  group: I1_I2_gap
  scale: 0.00166
- from: I1
  to: M3
  kind: electrical
  map:
    contacts:
    - [I1L, M3L, 2]
  group: I1_M3_gap
  scale: 0.00166
- from: I1
  to: MC
  kind: electrical
  map:
    contacts:
    - [I1L, MCR, 1]
    - [I1R, MCR, 4]
  group: I1_MC_gap
  scale: 0.00166
- from: I1
  to: NSM
  kind: electrical
  map:
    contacts:
    - [I1L, NSML, 3]
    - [I1R, NSMR, 2]
  group: I1_NSM_gap
  scale: 0.00166
- from: I1
  to: RIP
  kind: electrical
  map:
    contacts:
    - [I1L, RIPL, 2]
    - [I1R, RIPR, 2]
  group: I1_RIP_gap
  scale: 0.00166
- from: I2
  to: M2
  kind: electrical
  map:
    contacts:
    - [I2L, M2L, 1]
    - [I2R, M2R, 1]
  group: I2_M2_gap
  scale: 0.00166
- from: I2
  to: I4
  kind: electrical
  map:
    contacts:
    - [I2L, I4, 1]
  group: I2_I4_gap
  scale: 0.00166
- from: I3
  to: MI
  kind: electrical
  map:
    contacts:
    - [I3, MI, 1]
  group: I3_MI_gap
  scale: 0.00166
- from: I1
  to: I3
  kind: electrical
  map:
    contacts:
    - [I1R, I3, 1]
  group: I1_I3_gap
  scale: 0.00166
- from: I3
  to: M1
  kind: electrical
  map:
    contacts:
    - [I3, M1, 1]
  group: I3_M1_gap
  scale: 0.00166
- from: I3
  to: M2
  kind: electrical
  map:
    contacts:
    - [I3, M2R, 1]
  group: I3_M2_gap
  scale: 0.00166
- from: I5
  to: M2
  kind: electrical
  map:
    contacts:
    - [I5, M2L, 1]
    - [I5, M2R, 1]
  group: I5_M2_gap
  scale: 0.00166
- from: I5
  to: M5
  kind: electrical
  map:
    contacts:
    - [I5, M5, 1]
  group: I5_M5_gap
  scale: 0.00166
- from: I6
  to: M4
  kind: electrical
  map:
    contacts:
    - [I6, M4, 5]
  group: I6_M4_gap
  scale: 0.00166
- from: M2
  to: MC
  kind: electrical
  map:
    contacts:
    - [M2L, MCL, 1]
    - [M2R, MCR, 11]
  group: M2_MC_gap
  scale: 0.00166
- from: M2
  to: M4
  kind: electrical
  map:
    contacts:
    - [M2L, M4, 1]
  group: M2_M4_gap
  scale: 0.00166
- from: M3
  to: NSM
  kind: electrical
  map:
    contacts:
    - [M3L, NSMR, 1]
    - [M3R, NSMR, 2]
  group: M3_NSM_gap
  scale: 0.00166
- from: M2
  to: M3
  kind: electrical
  map:
    contacts:
    - [M2R, M3R, 1]
  group: M2_M3_gap
  scale: 0.00166
- from: I2
  to: MC
  kind: electrical
  map:
    contacts:
    - [I2R, MCR, 1]
  group: I2_MC_gap
  scale: 0.00166
- from: M2
  to: MI
  kind: electrical
  map:
    contacts:
    - [M2R, MI, 5]
  group: M2_MI_gap
  scale: 0.00166
- from: NSM
  to: NSM
  kind: electrical
  map:
    contacts:
    - [NSML, NSMR, 2]
  group: NSM_NSM_gap
  scale: 0.00166
- from: I2
  to: M1
  kind: electrical
  map:
    contacts:
    - [I2R, M1, 1]
  group: I2_M1_gap
  scale: 0.00166
- from: I2
  to: NSM
  kind: electrical
  map:
    contacts:
    - [I2R, NSMR, 2]
  group: I2_NSM_gap
  scale: 0.00166
- from: I4
  to: M2
  kind: electrical
  map:
    contacts:
    - [I4, M2R, 2]
  group: I4_M2_gap
  scale: 0.00166
- from: I4
  to: M4
  kind: electrical
  map:
    contacts:
    - [I4, M4, 1]
  group: I4_M4_gap
  scale: 0.00166
- from: M4
  to: M5
  kind: electrical
  map:
    contacts:
    - [M4, M5, 2]
  group: M4_M5_gap
  scale: 0.00166
- from: ADF
  to: RIP
  kind: electrical
  map:
    contacts:
    - [ADFL, RIPL, 2]
  group: ADF_RIP_gap
  scale: 0.00166
- from: RIP
  to: RIP
  kind: electrical
  map:
    contacts:
    - [RIPL, RIPR, 2]
  group: RIP_RIP_gap
  scale: 0.00166
- from: IL1
  to: RIP
  kind: electrical
  map:
    contacts:
    - [IL1L, RIPL, 1]
  group: IL1_RIP_gap
  scale: 0.00166
- from: RIP
  to: RMED
  kind: electrical
  map:
    contacts:
    - [RIPL, RMED, 2]
    - [RIPR, RMED, 4]
  group: RIP_RMED_gap
  scale: 0.00166
- from: RIP
  to: URAV
  kind: electrical
  map:
    contacts:
    - [RIPL, URAVL, 1]
  group: RIP_URAV_gap
  scale: 0.00166
- from: AIA
  to: ASI
  kind: electrical
  map:
    contacts:
    - [AIAL, ASIL, 1]
    - [AIAL, ASIR, 2]
    - [AIAR, ASIR, 3]
  group: AIA_ASI_gap
  scale: 0.00166
- from: ASI
  to: ASI
  kind: electrical
  map:
    contacts:
    - [ASIL, ASIR, 3]
  group: ASI_ASI_gap
  scale: 0.00166
- from: AIN
  to: ASI
  kind: electrical
  map:
    contacts:
    - [AINR, ASIL, 1]
  group: AIN_ASI_gap
  scale: 0.00166
- from: AIA
  to: AWA
  kind: electrical
  map:
    contacts:
    - [AIAR, AWAR, 3]
    - [AIAL, AWAL, 1]
  group: AIA_AWA_gap
  scale: 0.00166
- from: AWA
  to: AWA
  kind: electrical
  map:
    contacts:
    - [AWAL, AWAR, 2]
  group: AWA_AWA_gap
  scale: 0.00166
- from: ADF
  to: AWA
  kind: electrical
  map:
    contacts:
    - [ADFR, AWAR, 3]
  group: ADF_AWA_gap
  scale: 0.00166
- from: AIZ
  to: AWA
  kind: electrical
  map:
    contacts:
    - [AIZR, AWAR, 3]
    - [AIZL, AWAL, 3]
  group: AIZ_AWA_gap
  scale: 0.00166
- from: AIZ
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AIZL, ASGL, 3]
    - [AIZR, ASGR, 1]
  group: AIZ_ASG_gap
  scale: 0.00166
- from: ASE
  to: ASG
  kind: electrical
  map:
    contacts:
    - [ASEL, ASGL, 3]
    - [ASER, ASGR, 3]
  group: ASE_ASG_gap
  scale: 0.00166
- from: ASG
  to: AWB
  kind: electrical
  map:
    contacts:
    - [ASGL, AWBL, 1]
  group: ASG_AWB_gap
  scale: 0.00166
- from: AIN
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AINR, ASGL, 1]
    - [AINL, ASGR, 1]
  group: AIN_ASG_gap
  scale: 0.00166
- from: AIM
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AIML, ASGL, 1]
  group: AIM_ASG_gap
  scale: 0.00166
- from: ASG
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [ASGL, SMDDR, 2]
  group: ASG_SMDD_gap
  scale: 0.00166
- from: ASE
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ASER, PVQR, 1]
  group: ASE_PVQ_gap
  scale: 0.00166
- from: ASE
  to: AWB
  kind: electrical
  map:
    contacts:
    - [ASER, AWBR, 1]
  group: ASE_AWB_gap
  scale: 0.00166
- from: AFD
  to: ASE
  kind: electrical
  map:
    contacts:
    - [AFDR, ASER, 1]
    - [AFDL, ASEL, 6]
    - [AFDR, ASEL, 2]
  group: AFD_ASE_gap
  scale: 0.00166
- from: ADF
  to: AWC
  kind: electrical
  map:
    contacts:
    - [ADFL, AWCL, 1]
  group: ADF_AWC_gap
  scale: 0.00166
- from: ADF
  to: AIZ
  kind: electrical
  map:
    contacts:
    - [ADFL, AIZL, 1]
  group: ADF_AIZ_gap
  scale: 0.00166
- from: ADF
  to: RIA
  kind: electrical
  map:
    contacts:
    - [ADFL, RIAL, 1]
  group: ADF_RIA_gap
  scale: 0.00166
- from: ADF
  to: AFD
  kind: electrical
  map:
    contacts:
    - [ADFL, AFDL, 3]
    - [ADFR, AFDR, 5]
  group: ADF_AFD_gap
  scale: 0.00166
- from: ADF
  to: ASH
  kind: electrical
  map:
    contacts:
    - [ADFL, ASHL, 1]
  group: ADF_ASH_gap
  scale: 0.00166
- from: ADA
  to: ADF
  kind: electrical
  map:
    contacts:
    - [ADAL, ADFL, 5]
    - [ADAR, ADFR, 4]
  group: ADA_ADF_gap
  scale: 0.00166
- from: ADF
  to: URB
  kind: electrical
  map:
    contacts:
    - [ADFL, URBL, 1]
  group: ADF_URB_gap
  scale: 0.00166
- from: ASE
  to: AWC
  kind: electrical
  map:
    contacts:
    - [ASEL, AWCL, 1]
    - [ASEL, AWCR, 2]
  group: ASE_AWC_gap
  scale: 0.00166
- from: AUA
  to: AWC
  kind: electrical
  map:
    contacts:
    - [AUAL, AWCL, 1]
  group: AUA_AWC_gap
  scale: 0.00166
- from: AIA
  to: AWC
  kind: electrical
  map:
    contacts:
    - [AIAL, AWCR, 1]
    - [AIAR, AWCR, 1]
  group: AIA_AWC_gap
  scale: 0.00166
- from: ASG
  to: AWC
  kind: electrical
  map:
    contacts:
    - [ASGR, AWCR, 2]
  group: ASG_AWC_gap
  scale: 0.00166
- from: AFD
  to: AWC
  kind: electrical
  map:
    contacts:
    - [AFDR, AWCR, 3]
  group: AFD_AWC_gap
  scale: 0.00166
- from: AIA
  to: ASK
  kind: electrical
  map:
    contacts:
    - [AIAL, ASKL, 2]
    - [AIAR, ASKR, 1]
  group: AIA_ASK_gap
  scale: 0.00166
- from: AIB
  to: ASK
  kind: electrical
  map:
    contacts:
    - [AIBL, ASKL, 1]
    - [AIBR, ASKR, 3]
  group: AIB_ASK_gap
  scale: 0.00166
- from: ASK
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ASKL, ASKR, 9]
  group: ASK_ASK_gap
  scale: 0.00166
- from: ASK
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ASKL, PVQL, 8]
    - [ASKR, PVQR, 25]
  group: ASK_PVQ_gap
  scale: 0.00166
- from: ASK
  to: HSN
  kind: electrical
  map:
    contacts:
    - [ASKL, HSNL, 1]
    - [ASKR, HSNL, 3]
    - [ASKR, HSNR, 3]
  group: ASK_HSN_gap
  scale: 0.00166
- from: ASH
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ASHL, ASKL, 18]
    - [ASHR, ASKR, 2]
  group: ASH_ASK_gap
  scale: 0.00166
- from: ASK
  to: AVH
  kind: electrical
  map:
    contacts:
    - [ASKL, AVHL, 8]
    - [ASKR, AVHR, 10]
  group: ASK_AVH_gap
  scale: 0.00166
- from: CEPV
  to: OLQV
  kind: electrical
  map:
    contacts:
    - [CEPVR, OLQVR, 1]
    - [CEPVL, OLQVL, 4]
  group: CEPV_OLQV_gap
  scale: 0.00166
- from: AIM
  to: CEPV
  kind: electrical
  map:
    contacts:
    - [AIMR, CEPVR, 1]
  group: AIM_CEPV_gap
  scale: 0.00166
- from: CEPV
  to: IL2V
  kind: electrical
  map:
    contacts:
    - [CEPVR, IL2VR, 1]
  group: CEPV_IL2V_gap
  scale: 0.00166
- from: AIY
  to: AIY
  kind: electrical
  map:
    contacts:
    - [AIYL, AIYR, 4]
  group: AIY_AIY_gap
  scale: 0.00166
- from: AFD
  to: AIY
  kind: electrical
  map:
    contacts:
    - [AFDL, AIYL, 2]
  group: AFD_AIY_gap
  scale: 0.00166
- from: AIY
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AIYL, RIML, 5]
    - [AIYR, RIMR, 3]
  group: AIY_RIM_gap
  scale: 0.00166
- from: AIY
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AIYL, AVKL, 1]
  group: AIY_AVK_gap
  scale: 0.00166
- from: AIY
  to: ASI
  kind: electrical
  map:
    contacts:
    - [AIYR, ASIR, 1]
  group: AIY_ASI_gap
  scale: 0.00166
- from: AIY
  to: AUA
  kind: electrical
  map:
    contacts:
    - [AIYR, AUAR, 1]
  group: AIY_AUA_gap
  scale: 0.00166
- from: AIA
  to: AIB
  kind: electrical
  map:
    contacts:
    - [AIAL, AIBL, 5]
  group: AIA_AIB_gap
  scale: 0.00166
- from: AIA
  to: AIA
  kind: electrical
  map:
    contacts:
    - [AIAL, AIAR, 7]
  group: AIA_AIA_gap
  scale: 0.00166
- from: AIA
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [AIAL, ASJL, 1]
  group: AIA_ASJ_gap
  scale: 0.00166
- from: AIA
  to: AWB
  kind: electrical
  map:
    contacts:
    - [AIAL, AWBL, 1]
  group: AIA_AWB_gap
  scale: 0.00166
- from: AIB
  to: AIZ
  kind: electrical
  map:
    contacts:
    - [AIBR, AIZL, 3]
    - [AIBL, AIZR, 4]
  group: AIB_AIZ_gap
  scale: 0.00166
- from: AIZ
  to: ASH
  kind: electrical
  map:
    contacts:
    - [AIZL, ASHL, 2]
    - [AIZR, ASHR, 6]
  group: AIZ_ASH_gap
  scale: 0.00166
- from: AIZ
  to: AIZ
  kind: electrical
  map:
    contacts:
    - [AIZL, AIZR, 18]
  group: AIZ_AIZ_gap
  scale: 0.00166
- from: AIZ
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AIZL, RIGL, 1]
  group: AIZ_RIG_gap
  scale: 0.00166
- from: AIZ
  to: RIH
  kind: electrical
  map:
    contacts:
    - [AIZL, RIH, 1]
  group: AIZ_RIH_gap
  scale: 0.00166
- from: RIA
  to: RIB
  kind: electrical
  map:
    contacts:
    - [RIAL, RIBL, 1]
  group: RIA_RIB_gap
  scale: 0.00166
- from: RIB
  to: RIG
  kind: electrical
  map:
    contacts:
    - [RIBL, RIGL, 3]
    - [RIBR, RIGR, 2]
  group: RIB_RIG_gap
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
  group: AVB_RIB_gap
  scale: 0.00166
- from: OLQV
  to: RIB
  kind: electrical
  map:
    contacts:
    - [OLQVL, RIBL, 2]
    - [OLQVR, RIBR, 6]
  group: OLQV_RIB_gap
  scale: 0.00166
- from: RIB
  to: RIB
  kind: electrical
  map:
    contacts:
    - [RIBL, RIBR, 15]
  group: RIB_RIB_gap
  scale: 0.00166
- from: RIB
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [RIBL, SIADL, 2]
    - [RIBR, SIADR, 3]
  group: RIB_SIAD_gap
  scale: 0.00166
- from: RIB
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RIBL, SIAVL, 1]
    - [RIBR, SIAVR, 2]
  group: RIB_SIAV_gap
  scale: 0.00166
- from: RIB
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RIBL, SMDDL, 3]
    - [RIBR, SMDDR, 2]
    - [RIBR, SMDDL, 4]
  group: RIB_SMDD_gap
  scale: 0.00166
- from: OLQD
  to: RIB
  kind: electrical
  map:
    contacts:
    - [OLQDL, RIBL, 5]
    - [OLQDR, RIBR, 5]
  group: OLQD_RIB_gap
  scale: 0.00166
- from: RIB
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RIBL, RMEV, 2]
  group: RIB_RMEV_gap
  scale: 0.00166
- from: RIB
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RIBL, SIBVR, 2]
    - [RIBR, SIBVR, 6]
  group: RIB_SIBV_gap
  scale: 0.00166
- from: RIB
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [RIBL, SIBDL, 5]
    - [RIBR, SIBDR, 2]
  group: RIB_SIBD_gap
  scale: 0.00166
- from: AFD
  to: AIB
  kind: electrical
  map:
    contacts:
    - [AFDL, AIBL, 2]
    - [AFDR, AIBR, 2]
  group: AFD_AIB_gap
  scale: 0.00166
- from: AIB
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AIBL, RIGR, 3]
    - [AIBR, RIGL, 3]
  group: AIB_RIG_gap
  scale: 0.00166
- from: AIB
  to: RIV
  kind: electrical
  map:
    contacts:
    - [AIBL, RIVL, 1]
    - [AIBR, RIVR, 3]
  group: AIB_RIV_gap
  scale: 0.00166
- from: AIB
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [AIBL, SIADR, 1]
  group: AIB_SIAD_gap
  scale: 0.00166
- from: AIB
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [AIBL, SMDDR, 1]
    - [AIBR, SMDDL, 2]
  group: AIB_SMDD_gap
  scale: 0.00166
- from: AIB
  to: FLP
  kind: electrical
  map:
    contacts:
    - [AIBL, FLPL, 1]
  group: AIB_FLP_gap
  scale: 0.00166
- from: AIB
  to: RIS
  kind: electrical
  map:
    contacts:
    - [AIBL, RIS, 1]
    - [AIBR, RIS, 3]
  group: AIB_RIS_gap
  scale: 0.00166
- from: AIB
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [AIBL, SDQR, 1]
  group: AIB_SDQ_gap
  scale: 0.00166
- from: AIB
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AIBL, RIMR, 1]
    - [AIBR, RIML, 2]
  group: AIB_RIM_gap
  scale: 0.00166
- from: AIB
  to: RMED
  kind: electrical
  map:
    contacts:
    - [AIBL, RMED, 2]
  group: AIB_RMED_gap
  scale: 0.00166
- from: AIB
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AIBL, DVC, 2]
    - [AIBR, DVC, 9]
  group: AIB_DVC_gap
  scale: 0.00166
- from: SAAV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [SAAVL, SMDVL, 8]
  group: SAAV_SMDV_gap
  scale: 0.00166
- from: SAAV
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SAAVL, SMBDR, 2]
    - [SAAVR, SMBDL, 1]
  group: SAAV_SMBD_gap
  scale: 0.00166
- from: SAAV
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SAAVL, SMBVR, 17]
    - [SAAVR, SMBVL, 16]
  group: SAAV_SMBV_gap
  scale: 0.00166
- from: SAAV
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [SAAVL, SAAVR, 1]
  group: SAAV_SAAV_gap
  scale: 0.00166
- from: RMDV
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SAAVL, 3]
    - [RMDVR, SAAVR, 9]
  group: RMDV_SAAV_gap
  scale: 0.00166
- from: AIN
  to: RIA
  kind: electrical
  map:
    contacts:
    - [AINR, RIAL, 2]
  group: AIN_RIA_gap
  scale: 0.00166
- from: RIA
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RIAL, SMDVL, 4]
    - [RIAR, SMDVR, 1]
  group: RIA_SMDV_gap
  scale: 0.00166
- from: RIG
  to: RMF
  kind: electrical
  map:
    contacts:
    - [RIGR, RMFL, 1]
    - [RIGL, RMFL, 1]
  group: RIG_RMF_gap
  scale: 0.00166
- from: RIM
  to: RMF
  kind: electrical
  map:
    contacts:
    - [RIML, RMFL, 3]
  group: RIM_RMF_gap
  scale: 0.00166
- from: RMF
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [RMFL, SAAVR, 1]
  group: RMF_SAAV_gap
  scale: 0.00166
- from: RMF
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RMFL, SAADR, 1]
  group: RMF_SAAD_gap
  scale: 0.00166
- from: ASG
  to: ASI
  kind: electrical
  map:
    contacts:
    - [ASGR, ASIR, 4]
  group: ASG_ASI_gap
  scale: 0.00166
- from: ADL
  to: ASG
  kind: electrical
  map:
    contacts:
    - [ADLR, ASGR, 1]
  group: ADL_ASG_gap
  scale: 0.00166
- from: AIA
  to: ASG
  kind: electrical
  map:
    contacts:
    - [AIAR, ASGR, 3]
  group: AIA_ASG_gap
  scale: 0.00166
- from: ADF
  to: ASG
  kind: electrical
  map:
    contacts:
    - [ADFR, ASGR, 1]
  group: ADF_ASG_gap
  scale: 0.00166
- from: AIA
  to: ASH
  kind: electrical
  map:
    contacts:
    - [AIAR, ASHR, 1]
  group: AIA_ASH_gap
  scale: 0.00166
- from: ASH
  to: ASH
  kind: electrical
  map:
    contacts:
    - [ASHL, ASHR, 7]
  group: ASH_ASH_gap
  scale: 0.00166
- from: AFD
  to: ASH
  kind: electrical
  map:
    contacts:
    - [AFDR, ASHR, 4]
  group: AFD_ASH_gap
  scale: 0.00166
- from: ADA
  to: ASH
  kind: electrical
  map:
    contacts:
    - [ADAR, ASHR, 3]
    - [ADAL, ASHL, 2]
  group: ADA_ASH_gap
  scale: 0.00166
- from: ASH
  to: AVH
  kind: electrical
  map:
    contacts:
    - [ASHR, AVHL, 2]
  group: ASH_AVH_gap
  scale: 0.00166
- from: ASH
  to: AVA
  kind: electrical
  map:
    contacts:
    - [ASHR, AVAR, 2]
  group: ASH_AVA_gap
  scale: 0.00166
- from: ASH
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ASHR, RMGR, 3]
    - [ASHL, RMGL, 3]
  group: ASH_RMG_gap
  scale: 0.00166
- from: ASH
  to: AVE
  kind: electrical
  map:
    contacts:
    - [ASHR, AVER, 1]
  group: ASH_AVE_gap
  scale: 0.00166
- from: ASH
  to: RIC
  kind: electrical
  map:
    contacts:
    - [ASHR, RICR, 4]
    - [ASHL, RICL, 5]
  group: ASH_RIC_gap
  scale: 0.00166
- from: ADL
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ADLR, ASKR, 1]
  group: ADL_ASK_gap
  scale: 0.00166
- from: ADL
  to: ADL
  kind: electrical
  map:
    contacts:
    - [ADLL, ADLR, 6]
  group: ADL_ADL_gap
  scale: 0.00166
- from: ADF
  to: AIA
  kind: electrical
  map:
    contacts:
    - [ADFR, AIAR, 4]
  group: ADF_AIA_gap
  scale: 0.00166
- from: AIB
  to: RIC
  kind: electrical
  map:
    contacts:
    - [AIBR, RICR, 1]
  group: AIB_RIC_gap
  scale: 0.00166
- from: AIB
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [AIBR, SIAVL, 1]
  group: AIB_SIAV_gap
  scale: 0.00166
- from: AIB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AIBR, PVPL, 2]
  group: AIB_PVP_gap
  scale: 0.00166
- from: AIB
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AIBR, PVT, 1]
  group: AIB_PVT_gap
  scale: 0.00166
- from: ALA
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [ALA, ASJL, 2]
  group: ALA_ASJ_gap
  scale: 0.00166
- from: ASJ
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ASJL, PVQL, 1]
    - [ASJR, PVQR, 5]
  group: ASJ_PVQ_gap
  scale: 0.00166
- from: ASJ
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [ASJL, ASJR, 7]
  group: ASJ_ASJ_gap
  scale: 0.00166
- from: ASJ
  to: IL2
  kind: electrical
  map:
    contacts:
    - [ASJL, IL2L, 1]
  group: ASJ_IL2_gap
  scale: 0.00166
- from: ASJ
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [ASJL, SMDDR, 1]
  group: ASJ_SMDD_gap
  scale: 0.00166
- from: ALA
  to: ASK
  kind: electrical
  map:
    contacts:
    - [ALA, ASKR, 1]
  group: ALA_ASK_gap
  scale: 0.00166
- from: ASK
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ASKR, RMGR, 1]
  group: ASK_RMG_gap
  scale: 0.00166
- from: CEPD
  to: OLQD
  kind: electrical
  map:
    contacts:
    - [CEPDL, OLQDL, 2]
    - [CEPDR, OLQDR, 8]
  group: CEPD_OLQD_gap
  scale: 0.00166
- from: ALA
  to: HSN
  kind: electrical
  map:
    contacts:
    - [ALA, HSNL, 1]
    - [ALA, HSNR, 1]
  group: ALA_HSN_gap
  scale: 0.00166
- from: ALA
  to: AVE
  kind: electrical
  map:
    contacts:
    - [ALA, AVER, 3]
  group: ALA_AVE_gap
  scale: 0.00166
- from: ALA
  to: RID
  kind: electrical
  map:
    contacts:
    - [ALA, RID, 4]
  group: ALA_RID_gap
  scale: 0.00166
- from: ALA
  to: PVD
  kind: electrical
  map:
    contacts:
    - [ALA, PVDL, 250]
    - [ALA, PVDR, 250]
  group: ALA_PVD_gap
  scale: 0.00166
- from: ALA
  to: CAN
  kind: electrical
  map:
    contacts:
    - [ALA, CANL, 401]
    - [ALA, CANR, 401]
  group: ALA_CAN_gap
  scale: 0.00166
- from: PVQ
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PVQL, PVQR, 46]
  group: PVQ_PVQ_gap
  scale: 0.00166
- from: ADA
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ADAL, PVQL, 4]
    - [ADAR, PVQR, 2]
  group: ADA_PVQ_gap
  scale: 0.00166
- from: AVH
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [AVHR, PVQL, 3]
    - [AVHR, PVQR, 2]
  group: AVH_PVQ_gap
  scale: 0.00166
- from: PVP
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PVPL, PVQL, 8]
  group: PVP_PVQ_gap
  scale: 0.00166
- from: PHB
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PHBL, PVQL, 3]
  group: PHB_PVQ_gap
  scale: 0.00166
- from: DA
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [DA8, PVQL, 1]
  group: DA_PVQ_gap
  scale: 0.00166
- from: AVF
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [AVFR, PVQL, 2]
    - [AVFL, PVQR, 5]
  group: AVF_PVQ_gap
  scale: 0.00166
- from: AVK
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [AVKR, PVQL, 2]
  group: AVK_PVQ_gap
  scale: 0.00166
- from: HSN
  to: HSN
  kind: electrical
  map:
    contacts:
    - [HSNL, HSNR, 1]
  group: HSN_HSN_gap
  scale: 0.00166
- from: HSN
  to: PVP
  kind: electrical
  map:
    contacts:
    - [HSNL, PVPL, 1]
    - [HSNR, PVPR, 1]
  group: HSN_PVP_gap
  scale: 0.00166
- from: HSN
  to: RIF
  kind: electrical
  map:
    contacts:
    - [HSNL, RIFL, 1]
  group: HSN_RIF_gap
  scale: 0.00166
- from: BDU
  to: HSN
  kind: electrical
  map:
    contacts:
    - [BDUR, HSNL, 1]
    - [BDUR, HSNR, 1]
  group: BDU_HSN_gap
  scale: 0.00166
- from: HSN
  to: PVN
  kind: electrical
  map:
    contacts:
    - [HSNL, PVNR, 2]
    - [HSNR, PVNR, 2]
  group: HSN_PVN_gap
  scale: 0.00166
- from: DD
  to: HSN
  kind: electrical
  map:
    contacts:
    - [DD1, HSNR, 1]
  group: DD_HSN_gap
  scale: 0.00166
- from: AIM
  to: ASJ
  kind: electrical
  map:
    contacts:
    - [AIMR, ASJR, 1]
  group: AIM_ASJ_gap
  scale: 0.00166
- from: ADE
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [ADER, PVQR, 2]
  group: ADE_PVQ_gap
  scale: 0.00166
- from: PVQ
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVQR, PVT, 1]
  group: PVQ_PVT_gap
  scale: 0.00166
- from: DVC
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [DVC, PVQR, 7]
  group: DVC_PVQ_gap
  scale: 0.00166
- from: DVB
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [DVB, PVQR, 1]
  group: DVB_PVQ_gap
  scale: 0.00166
- from: PVQ
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVQR, PVWR, 1]
  group: PVQ_PVW_gap
  scale: 0.00166
- from: PDA
  to: PVQ
  kind: electrical
  map:
    contacts:
    - [PDA, PVQR, 1]
  group: PDA_PVQ_gap
  scale: 0.00166
- from: ADL
  to: AWA
  kind: electrical
  map:
    contacts:
    - [ADLL, AWAL, 1]
  group: ADL_AWA_gap
  scale: 0.00166
- from: AWB
  to: AWB
  kind: electrical
  map:
    contacts:
    - [AWBL, AWBR, 3]
  group: AWB_AWB_gap
  scale: 0.00166
- from: AUA
  to: AWB
  kind: electrical
  map:
    contacts:
    - [AUAL, AWBL, 4]
    - [AUAR, AWBR, 3]
  group: AUA_AWB_gap
  scale: 0.00166
- from: AWB
  to: RMG
  kind: electrical
  map:
    contacts:
    - [AWBL, RMGL, 1]
    - [AWBR, RMGR, 1]
  group: AWB_RMG_gap
  scale: 0.00166
- from: AFD
  to: AFD
  kind: electrical
  map:
    contacts:
    - [AFDL, AFDR, 1]
  group: AFD_AFD_gap
  scale: 0.00166
- from: AFD
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AFDL, AVEL, 1]
  group: AFD_AVE_gap
  scale: 0.00166
- from: AFD
  to: URB
  kind: electrical
  map:
    contacts:
    - [AFDL, URBL, 9]
    - [AFDR, URBR, 2]
  group: AFD_URB_gap
  scale: 0.00166
- from: ADA
  to: ADA
  kind: electrical
  map:
    contacts:
    - [ADAL, ADAR, 3]
  group: ADA_ADA_gap
  scale: 0.00166
- from: ADA
  to: AVD
  kind: electrical
  map:
    contacts:
    - [ADAL, AVDR, 2]
    - [ADAR, AVDL, 3]
  group: ADA_AVD_gap
  scale: 0.00166
- from: ADA
  to: OLQV
  kind: electrical
  map:
    contacts:
    - [ADAL, OLQVL, 4]
  group: ADA_OLQV_gap
  scale: 0.00166
- from: ADF
  to: AWB
  kind: electrical
  map:
    contacts:
    - [ADFR, AWBR, 1]
  group: ADF_AWB_gap
  scale: 0.00166
- from: AWB
  to: RIC
  kind: electrical
  map:
    contacts:
    - [AWBR, RICL, 4]
  group: AWB_RIC_gap
  scale: 0.00166
- from: ADF
  to: RIH
  kind: electrical
  map:
    contacts:
    - [ADFR, RIH, 1]
  group: ADF_RIH_gap
  scale: 0.00166
- from: ADF
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [ADFR, SMBVR, 1]
  group: ADF_SMBV_gap
  scale: 0.00166
- from: ADF
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [ADFR, SMDVR, 2]
  group: ADF_SMDV_gap
  scale: 0.00166
- from: AFD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AFDR, RMDVR, 1]
  group: AFD_RMDV_gap
  scale: 0.00166
- from: BAG
  to: RIR
  kind: electrical
  map:
    contacts:
    - [BAGL, RIR, 4]
    - [BAGR, RIR, 5]
  group: BAG_RIR_gap
  scale: 0.00166
- from: AUA
  to: AUA
  kind: electrical
  map:
    contacts:
    - [AUAL, AUAR, 2]
  group: AUA_AUA_gap
  scale: 0.00166
- from: AUA
  to: URX
  kind: electrical
  map:
    contacts:
    - [AUAR, URXR, 3]
  group: AUA_URX_gap
  scale: 0.00166
- from: AIN
  to: AUA
  kind: electrical
  map:
    contacts:
    - [AINL, AUAR, 1]
    - [AINR, AUAL, 3]
  group: AIN_AUA_gap
  scale: 0.00166
- from: RIF
  to: RMG
  kind: electrical
  map:
    contacts:
    - [RIFR, RMGR, 1]
  group: RIF_RMG_gap
  scale: 0.00166
- from: AVJ
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVJL, RIFR, 1]
  group: AVJ_RIF_gap
  scale: 0.00166
- from: AVG
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVG, RIFR, 3]
  group: AVG_RIF_gap
  scale: 0.00166
- from: DD
  to: RIF
  kind: electrical
  map:
    contacts:
    - [DD1, RIFR, 2]
  group: DD_RIF_gap
  scale: 0.00166
- from: RIG
  to: RIG
  kind: electrical
  map:
    contacts:
    - [RIGL, RIGR, 81]
  group: RIG_RIG_gap
  scale: 0.00166
- from: OLQV
  to: RIG
  kind: electrical
  map:
    contacts:
    - [OLQVR, RIGR, 6]
    - [OLQVL, RIGL, 2]
  group: OLQV_RIG_gap
  scale: 0.00166
- from: OLL
  to: RIG
  kind: electrical
  map:
    contacts:
    - [OLLR, RIGR, 5]
    - [OLLL, RIGL, 3]
  group: OLL_RIG_gap
  scale: 0.00166
- from: BAG
  to: RIG
  kind: electrical
  map:
    contacts:
    - [BAGL, RIGR, 2]
    - [BAGL, RIGL, 1]
  group: BAG_RIG_gap
  scale: 0.00166
- from: AQR
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AQR, RIGR, 3]
  group: AQR_RIG_gap
  scale: 0.00166
- from: AVK
  to: RIG
  kind: electrical
  map:
    contacts:
    - [AVKL, RIGR, 1]
    - [AVKR, RIGR, 2]
    - [AVKL, RIGL, 2]
  group: AVK_RIG_gap
  scale: 0.00166
- from: ADE
  to: RIG
  kind: electrical
  map:
    contacts:
    - [ADEL, RIGR, 1]
  group: ADE_RIG_gap
  scale: 0.00166
- from: OLQD
  to: RIG
  kind: electrical
  map:
    contacts:
    - [OLQDR, RIGR, 4]
    - [OLQDL, RIGL, 3]
  group: OLQD_RIG_gap
  scale: 0.00166
- from: RIG
  to: URYD
  kind: electrical
  map:
    contacts:
    - [RIGR, URYDR, 3]
    - [RIGL, URYDL, 4]
  group: RIG_URYD_gap
  scale: 0.00166
- from: RIG
  to: VD
  kind: electrical
  map:
    contacts:
    - [RIGR, VD1, 2]
    - [RIGL, VD1, 3]
  group: RIG_VD_gap
  scale: 0.00166
- from: AIN
  to: BAG
  kind: electrical
  map:
    contacts:
    - [AINR, BAGL, 3]
  group: AIN_BAG_gap
  scale: 0.00166
- from: AIN
  to: AIN
  kind: electrical
  map:
    contacts:
    - [AINL, AINR, 1]
  group: AIN_AIN_gap
  scale: 0.00166
- from: ADE
  to: AIN
  kind: electrical
  map:
    contacts:
    - [ADER, AINR, 4]
    - [ADEL, AINL, 2]
  group: ADE_AIN_gap
  scale: 0.00166
- from: AVH
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVHL, AVHR, 15]
  group: AVH_AVH_gap
  scale: 0.00166
- from: AVH
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVHR, PVPR, 3]
    - [AVHR, PVPL, 4]
    - [AVHL, PVPR, 6]
  group: AVH_PVP_gap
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
  group: AVF_AVH_gap
  scale: 0.00166
- from: AVH
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVHR, AVJL, 3]
    - [AVHR, AVJR, 2]
    - [AVHL, AVJR, 6]
  group: AVH_AVJ_gap
  scale: 0.00166
- from: AVH
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [AVHR, SIAVL, 1]
  group: AVH_SIAV_gap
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
  group: AVH_PHB_gap
  scale: 0.00166
- from: AVG
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVG, AVHR, 4]
  group: AVG_AVH_gap
  scale: 0.00166
- from: AVH
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVHR, DA8, 5]
  group: AVH_DA_gap
  scale: 0.00166
- from: AS
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AS11, AVHR, 17]
    - [AS11, AVHL, 3]
    - [AS10, AVHL, 1]
  group: AS_AVH_gap
  scale: 0.00166
- from: AVH
  to: PHA
  kind: electrical
  map:
    contacts:
    - [AVHR, PHAR, 2]
    - [AVHL, PHAL, 1]
  group: AVH_PHA_gap
  scale: 0.00166
- from: AVH
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AVHR, DVC, 4]
  group: AVH_DVC_gap
  scale: 0.00166
- from: AVH
  to: DD
  kind: electrical
  map:
    contacts:
    - [AVHR, DD6, 1]
  group: AVH_DD_gap
  scale: 0.00166
- from: AVH
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVHR, VD12, 13]
    - [AVHL, VD12, 8]
  group: AVH_VD_gap
  scale: 0.00166
- from: PVP
  to: RIG
  kind: electrical
  map:
    contacts:
    - [PVPL, RIGL, 2]
  group: PVP_RIG_gap
  scale: 0.00166
- from: RIG
  to: RME
  kind: electrical
  map:
    contacts:
    - [RIGL, RMEL, 2]
  group: RIG_RME_gap
  scale: 0.00166
- from: RIG
  to: URYV
  kind: electrical
  map:
    contacts:
    - [RIGL, URYVL, 3]
  group: RIG_URYV_gap
  scale: 0.00166
- from: AVB
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AVBL, AVBR, 18]
  group: AVB_AVB_gap
  scale: 0.00166
- from: AVA
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AVAR, AVBL, 3]
  group: AVA_AVB_gap
  scale: 0.00166
- from: AVB
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [AVBL, SIBVL, 2]
    - [AVBR, SIBVL, 4]
    - [AVBR, SIBVR, 1]
  group: AVB_SIBV_gap
  scale: 0.00166
- from: AVB
  to: RID
  kind: electrical
  map:
    contacts:
    - [AVBL, RID, 2]
    - [AVBR, RID, 7]
  group: AVB_RID_gap
  scale: 0.00166
- from: AQR
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AQR, AVBL, 3]
  group: AQR_AVB_gap
  scale: 0.00166
- from: AVB
  to: DVA
  kind: electrical
  map:
    contacts:
    - [AVBL, DVA, 11]
    - [AVBR, DVA, 3]
  group: AVB_DVA_gap
  scale: 0.00166
- from: AVB
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [AVBL, SDQR, 1]
  group: AVB_SDQ_gap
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
  group: AVB_DB_gap
  scale: 0.00166
- from: AVB
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVBL, PVNR, 5]
    - [AVBR, PVNL, 7]
    - [AVBR, PVNR, 2]
  group: AVB_PVN_gap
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
  group: AVB_VB_gap
  scale: 0.00166
- from: AS
  to: AVB
  kind: electrical
  map:
    contacts:
    - [AS6, AVBL, 1]
    - [AS5, AVBR, 2]
    - [AS6, AVBR, 1]
  group: AS_AVB_gap
  scale: 0.00166
- from: SIAD
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SIADL, SMBDL, 2]
    - [SIADR, SMBDR, 3]
  group: SIAD_SMBD_gap
  scale: 0.00166
- from: SAAD
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SAADL, SMBDL, 3]
  group: SAAD_SMBD_gap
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
  group: AVK_SMBD_gap
  scale: 0.00166
- from: SIBV
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SIBVR, SMBDL, 1]
  group: SIBV_SMBD_gap
  scale: 0.00166
- from: SIBD
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [SIBDL, SMBDL, 1]
  group: SIBD_SMBD_gap
  scale: 0.00166
- from: SIBV
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SIBVL, SMBVL, 2]
  group: SIBV_SMBV_gap
  scale: 0.00166
- from: AVK
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [AVKL, SMBVL, 6]
    - [AVKL, SMBVR, 2]
    - [AVKR, SMBVR, 6]
  group: AVK_SMBV_gap
  scale: 0.00166
- from: SIBD
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SIBDL, SMBVL, 3]
    - [SIBDR, SMBVR, 1]
  group: SIBD_SMBV_gap
  scale: 0.00166
- from: AVA
  to: URYV
  kind: electrical
  map:
    contacts:
    - [AVAL, URYVR, 2]
    - [AVAR, URYVL, 1]
  group: AVA_URYV_gap
  scale: 0.00166
- from: OLQV
  to: URB
  kind: electrical
  map:
    contacts:
    - [OLQVR, URBR, 5]
  group: OLQV_URB_gap
  scale: 0.00166
- from: OLQV
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [OLQVR, RMDDR, 1]
    - [OLQVL, RMDDL, 3]
  group: OLQV_RMDD_gap
  scale: 0.00166
- from: OLQV
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [OLQVR, RMDVL, 2]
  group: OLQV_RMDV_gap
  scale: 0.00166
- from: OLQV
  to: RMH
  kind: electrical
  map:
    contacts:
    - [OLQVR, RMHR, 1]
  group: OLQV_RMH_gap
  scale: 0.00166
- from: AIM
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [AIMR, SMBVR, 1]
  group: AIM_SMBV_gap
  scale: 0.00166
- from: AIM
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AIMR, AVKR, 3]
  group: AIM_AVK_gap
  scale: 0.00166
- from: RIA
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [RIAR, RMDDL, 1]
    - [RIAR, RMDDR, 1]
  group: RIA_RMDD_gap
  scale: 0.00166
- from: RIA
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RIAR, SIAVR, 1]
    - [RIAR, SIAVL, 1]
  group: RIA_SIAV_gap
  scale: 0.00166
- from: RIA
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [RIAR, SAAVR, 1]
  group: RIA_SAAV_gap
  scale: 0.00166
- from: RIA
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RIAR, SMDDL, 1]
  group: RIA_SMDD_gap
  scale: 0.00166
- from: IL2
  to: URX
  kind: electrical
  map:
    contacts:
    - [IL2R, URXR, 4]
    - [IL2L, URXL, 1]
  group: IL2_URX_gap
  scale: 0.00166
- from: IL2
  to: RMG
  kind: electrical
  map:
    contacts:
    - [IL2R, RMGR, 1]
    - [IL2L, RMGL, 5]
  group: IL2_RMG_gap
  scale: 0.00166
- from: IL2
  to: URB
  kind: electrical
  map:
    contacts:
    - [IL2R, URBR, 4]
    - [IL2L, URBL, 4]
  group: IL2_URB_gap
  scale: 0.00166
- from: OLL
  to: OLL
  kind: electrical
  map:
    contacts:
    - [OLLL, OLLR, 11]
  group: OLL_OLL_gap
  scale: 0.00166
- from: ADL
  to: AVD
  kind: electrical
  map:
    contacts:
    - [ADLL, AVDR, 2]
  group: ADL_AVD_gap
  scale: 0.00166
- from: ADL
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ADLL, RMGL, 3]
  group: ADL_RMG_gap
  scale: 0.00166
- from: RMG
  to: URX
  kind: electrical
  map:
    contacts:
    - [RMGL, URXL, 3]
    - [RMGR, URXR, 5]
  group: RMG_URX_gap
  scale: 0.00166
- from: AUA
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AUAL, RMDVL, 2]
  group: AUA_RMDV_gap
  scale: 0.00166
- from: RIV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RIVL, SMDVL, 2]
    - [RIVR, SMDVR, 8]
  group: RIV_SMDV_gap
  scale: 0.00166
- from: RIV
  to: RIV
  kind: electrical
  map:
    contacts:
    - [RIVL, RIVR, 28]
  group: RIV_RIV_gap
  scale: 0.00166
- from: RIV
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RIVL, SAADR, 2]
    - [RIVR, SAADL, 1]
  group: RIV_SAAD_gap
  scale: 0.00166
- from: RIV
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [RIVL, SDQR, 5]
    - [RIVR, SDQR, 3]
  group: RIV_SDQ_gap
  scale: 0.00166
- from: RIV
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [RIVL, SIBDR, 1]
  group: RIV_SIBD_gap
  scale: 0.00166
- from: ALN
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [ALNL, SMDVL, 1]
  group: ALN_SMDV_gap
  scale: 0.00166
- from: SMDD
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [SMDDR, SMDVL, 1]
  group: SMDD_SMDV_gap
  scale: 0.00166
- from: RMDV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SMDVL, 5]
    - [RMDVR, SMDVR, 8]
  group: RMDV_SMDV_gap
  scale: 0.00166
- from: RIS
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RIS, SMDVL, 2]
  group: RIS_SMDV_gap
  scale: 0.00166
- from: SMDV
  to: VB
  kind: electrical
  map:
    contacts:
    - [SMDVL, VB1, 6]
  group: SMDV_VB_gap
  scale: 0.00166
- from: RMEV
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [RMEV, SMDVL, 1]
  group: RMEV_SMDV_gap
  scale: 0.00166
- from: BAG
  to: BAG
  kind: electrical
  map:
    contacts:
    - [BAGL, BAGR, 1]
  group: BAG_BAG_gap
  scale: 0.00166
- from: RIC
  to: URX
  kind: electrical
  map:
    contacts:
    - [RICR, URXR, 1]
  group: RIC_URX_gap
  scale: 0.00166
- from: FLP
  to: RIH
  kind: electrical
  map:
    contacts:
    - [FLPL, RIH, 1]
  group: FLP_RIH_gap
  scale: 0.00166
- from: CEPV
  to: RIH
  kind: electrical
  map:
    contacts:
    - [CEPVL, RIH, 1]
  group: CEPV_RIH_gap
  scale: 0.00166
- from: OLQD
  to: RIH
  kind: electrical
  map:
    contacts:
    - [OLQDR, RIH, 2]
  group: OLQD_RIH_gap
  scale: 0.00166
- from: AVD
  to: AVH
  kind: electrical
  map:
    contacts:
    - [AVDL, AVHL, 2]
  group: AVD_AVH_gap
  scale: 0.00166
- from: AVH
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVHL, PVNL, 1]
  group: AVH_PVN_gap
  scale: 0.00166
- from: AVH
  to: DB
  kind: electrical
  map:
    contacts:
    - [AVHL, DB7, 3]
  group: AVH_DB_gap
  scale: 0.00166
- from: AVH
  to: LUA
  kind: electrical
  map:
    contacts:
    - [AVHL, LUAL, 1]
  group: AVH_LUA_gap
  scale: 0.00166
- from: AVA
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVAL, PVPR, 2]
    - [AVAL, PVPL, 1]
  group: AVA_PVP_gap
  scale: 0.00166
- from: PVP
  to: RMG
  kind: electrical
  map:
    contacts:
    - [PVPR, RMGR, 3]
  group: PVP_RMG_gap
  scale: 0.00166
- from: AVJ
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVJL, PVPR, 1]
  group: AVJ_PVP_gap
  scale: 0.00166
- from: AVE
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVEL, PVPR, 1]
  group: AVE_PVP_gap
  scale: 0.00166
- from: AQR
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AQR, PVPR, 61]
    - [AQR, PVPL, 41]
  group: AQR_PVP_gap
  scale: 0.00166
- from: PVP
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PVPL, PVPR, 2]
  group: PVP_PVP_gap
  scale: 0.00166
- from: PQR
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PQR, PVPR, 10]
    - [PQR, PVPL, 16]
  group: PQR_PVP_gap
  scale: 0.00166
- from: PVN
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PVNR, PVPR, 2]
    - [PVNL, PVPL, 2]
  group: PVN_PVP_gap
  scale: 0.00166
- from: AVK
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVKL, PVPR, 6]
    - [AVKL, PVPL, 3]
    - [AVKR, PVPL, 22]
  group: AVK_PVP_gap
  scale: 0.00166
- from: AVL
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVL, PVPR, 8]
    - [AVL, PVPL, 1]
  group: AVL_PVP_gap
  scale: 0.00166
- from: PHA
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PHAL, PVPR, 7]
    - [PHAR, PVPL, 15]
  group: PHA_PVP_gap
  scale: 0.00166
- from: PVP
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVPR, PVT, 17]
    - [PVPL, PVT, 14]
  group: PVP_PVT_gap
  scale: 0.00166
- from: DVC
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DVC, PVPR, 34]
    - [DVC, PVPL, 20]
  group: DVC_PVP_gap
  scale: 0.00166
- from: DD
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DD6, PVPR, 9]
    - [DD6, PVPL, 2]
  group: DD_PVP_gap
  scale: 0.00166
- from: DVB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DVB, PVPR, 4]
    - [DVB, PVPL, 4]
  group: DVB_PVP_gap
  scale: 0.00166
- from: PVP
  to: VC
  kind: electrical
  map:
    contacts:
    - [PVPR, VC1, 1]
  group: PVP_VC_gap
  scale: 0.00166
- from: PVP
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVPR, PVWL, 1]
  group: PVP_PVW_gap
  scale: 0.00166
- from: PVP
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVPR, VD12, 35]
    - [PVPL, VD13, 11]
  group: PVP_VD_gap
  scale: 0.00166
- from: SMBD
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [SMBDR, SMBVR, 2]
  group: SMBD_SMBV_gap
  scale: 0.00166
- from: RIB
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [RIBR, SMBDR, 2]
  group: RIB_SMBD_gap
  scale: 0.00166
- from: ALN
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [ALNL, SMBDR, 3]
  group: ALN_SMBD_gap
  scale: 0.00166
- from: SMBD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SMBDR, SMDDR, 1]
  group: SMBD_SMDD_gap
  scale: 0.00166
- from: ALM
  to: SMBD
  kind: electrical
  map:
    contacts:
    - [ALML, SMBDR, 1]
  group: ALM_SMBD_gap
  scale: 0.00166
- from: RMG
  to: SMBV
  kind: electrical
  map:
    contacts:
    - [RMGR, SMBVR, 3]
  group: RMG_SMBV_gap
  scale: 0.00166
- from: SMBV
  to: URB
  kind: electrical
  map:
    contacts:
    - [SMBVR, URBR, 1]
  group: SMBV_URB_gap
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
  group: AVA_AVD_gap
  scale: 0.00166
- from: AVA
  to: AVA
  kind: electrical
  map:
    contacts:
    - [AVAL, AVAR, 18]
  group: AVA_AVA_gap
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
  group: AVA_PVC_gap
  scale: 0.00166
- from: AVA
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVAL, AVJL, 7]
    - [AVAL, AVJR, 4]
    - [AVAR, AVJR, 3]
  group: AVA_AVJ_gap
  scale: 0.00166
- from: AVA
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AVAL, AVEL, 2]
    - [AVAR, AVER, 2]
  group: AVA_AVE_gap
  scale: 0.00166
- from: AVA
  to: LUA
  kind: electrical
  map:
    contacts:
    - [AVAL, LUAR, 2]
    - [AVAL, LUAL, 2]
    - [AVAR, LUAR, 4]
  group: AVA_LUA_gap
  scale: 0.00166
- from: AVA
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVAL, PVNL, 1]
  group: AVA_PVN_gap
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
  group: AVA_DA_gap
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
  group: AVA_VA_gap
  scale: 0.00166
- from: AVA
  to: PLM
  kind: electrical
  map:
    contacts:
    - [AVAL, PLML, 2]
    - [AVAL, PLMR, 1]
    - [AVAR, PLML, 3]
  group: AVA_PLM_gap
  scale: 0.00166
- from: AVA
  to: URYD
  kind: electrical
  map:
    contacts:
    - [AVAL, URYDL, 2]
    - [AVAR, URYDR, 5]
  group: AVA_URYD_gap
  scale: 0.00166
- from: AVA
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AVAL, RIMR, 11]
    - [AVAR, RIML, 8]
    - [AVAR, RIMR, 2]
  group: AVA_RIM_gap
  scale: 0.00166
- from: AVA
  to: SABD
  kind: electrical
  map:
    contacts:
    - [AVAL, SABD, 7]
  group: AVA_SABD_gap
  scale: 0.00166
- from: AVA
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVAL, VB11, 2]
  group: AVA_VB_gap
  scale: 0.00166
- from: AVA
  to: PVD
  kind: electrical
  map:
    contacts:
    - [AVAL, PVDR, 6]
    - [AVAR, PVDL, 4]
  group: AVA_PVD_gap
  scale: 0.00166
- from: AVA
  to: PHC
  kind: electrical
  map:
    contacts:
    - [AVAL, PHCL, 1]
    - [AVAL, PHCR, 3]
    - [AVAR, PHCR, 1]
  group: AVA_PHC_gap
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
  group: AS_AVA_gap
  scale: 0.00166
- from: AVA
  to: SABV
  kind: electrical
  map:
    contacts:
    - [AVAL, SABVR, 8]
    - [AVAR, SABVL, 15]
    - [AVAR, SABVR, 2]
  group: AVA_SABV_gap
  scale: 0.00166
- from: ADE
  to: IL2
  kind: electrical
  map:
    contacts:
    - [ADEL, IL2L, 2]
  group: ADE_IL2_gap
  scale: 0.00166
- from: IL2
  to: OLL
  kind: electrical
  map:
    contacts:
    - [IL2L, OLLL, 2]
  group: IL2_OLL_gap
  scale: 0.00166
- from: IL2
  to: RME
  kind: electrical
  map:
    contacts:
    - [IL2L, RMER, 2]
  group: IL2_RME_gap
  scale: 0.00166
- from: IL2
  to: RMD
  kind: electrical
  map:
    contacts:
    - [IL2L, RMDL, 2]
  group: IL2_RMD_gap
  scale: 0.00166
- from: IL2
  to: URAV
  kind: electrical
  map:
    contacts:
    - [IL2L, URAVL, 1]
  group: IL2_URAV_gap
  scale: 0.00166
- from: AIM
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [AIML, SIBDR, 2]
  group: AIM_SIBD_gap
  scale: 0.00166
- from: AVF
  to: PVC
  kind: electrical
  map:
    contacts:
    - [AVFL, PVCL, 1]
  group: AVF_PVC_gap
  scale: 0.00166
- from: AVF
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVFL, PVPL, 2]
    - [AVFR, PVPL, 3]
  group: AVF_PVP_gap
  scale: 0.00166
- from: AVF
  to: AVG
  kind: electrical
  map:
    contacts:
    - [AVFL, AVG, 1]
  group: AVF_AVG_gap
  scale: 0.00166
- from: AS
  to: AVF
  kind: electrical
  map:
    contacts:
    - [AS11, AVFL, 2]
  group: AS_AVF_gap
  scale: 0.00166
- from: AVF
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVFL, PVNR, 1]
  group: AVF_PVN_gap
  scale: 0.00166
- from: AVF
  to: AVF
  kind: electrical
  map:
    contacts:
    - [AVFL, AVFR, 31]
  group: AVF_AVF_gap
  scale: 0.00166
- from: AVF
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVFL, VD12, 3]
  group: AVF_VD_gap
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
  group: AVF_VC_gap
  scale: 0.00166
- from: AVD
  to: AVD
  kind: electrical
  map:
    contacts:
    - [AVDL, AVDR, 6]
  group: AVD_AVD_gap
  scale: 0.00166
- from: AVD
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVDL, AVJR, 1]
    - [AVDR, AVJL, 6]
  group: AVD_AVJ_gap
  scale: 0.00166
- from: AVD
  to: FLP
  kind: electrical
  map:
    contacts:
    - [AVDL, FLPL, 5]
    - [AVDL, FLPR, 9]
    - [AVDR, FLPR, 2]
  group: AVD_FLP_gap
  scale: 0.00166
- from: AVD
  to: PQR
  kind: electrical
  map:
    contacts:
    - [AVDL, PQR, 2]
    - [AVDR, PQR, 3]
  group: AVD_PQR_gap
  scale: 0.00166
- from: AVD
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVDL, RIFL, 1]
  group: AVD_RIF_gap
  scale: 0.00166
- from: AVD
  to: AVM
  kind: electrical
  map:
    contacts:
    - [AVDL, AVM, 8]
  group: AVD_AVM_gap
  scale: 0.00166
- from: AVD
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVDL, PVNR, 1]
    - [AVDR, PVNL, 1]
    - [AVDR, PVNR, 1]
  group: AVD_PVN_gap
  scale: 0.00166
- from: AVD
  to: PLM
  kind: electrical
  map:
    contacts:
    - [AVDL, PLML, 3]
    - [AVDR, PLML, 2]
  group: AVD_PLM_gap
  scale: 0.00166
- from: AVD
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVDL, PVT, 1]
  group: AVD_PVT_gap
  scale: 0.00166
- from: AVD
  to: VA
  kind: electrical
  map:
    contacts:
    - [AVDL, VA10, 1]
  group: AVD_VA_gap
  scale: 0.00166
- from: ALM
  to: AVD
  kind: electrical
  map:
    contacts:
    - [ALMR, AVDR, 2]
  group: ALM_AVD_gap
  scale: 0.00166
- from: AVD
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [AVDR, SIADL, 1]
  group: AVD_SIAD_gap
  scale: 0.00166
- from: AVD
  to: PVC
  kind: electrical
  map:
    contacts:
    - [AVDR, PVCR, 2]
  group: AVD_PVC_gap
  scale: 0.00166
- from: AVD
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [AVDR, SIBDL, 1]
  group: AVD_SIBD_gap
  scale: 0.00166
- from: AVD
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVDR, PVWR, 1]
  group: AVD_PVW_gap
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
  group: AVE_RIM_gap
  scale: 0.00166
- from: RIM
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [RIML, SIADL, 1]
    - [RIMR, SIADR, 1]
  group: RIM_SIAD_gap
  scale: 0.00166
- from: RIM
  to: RIS
  kind: electrical
  map:
    contacts:
    - [RIML, RIS, 2]
    - [RIMR, RIS, 2]
  group: RIM_RIS_gap
  scale: 0.00166
- from: RIM
  to: RMD
  kind: electrical
  map:
    contacts:
    - [RIML, RMDL, 1]
  group: RIM_RMD_gap
  scale: 0.00166
- from: AVA
  to: RMD
  kind: electrical
  map:
    contacts:
    - [AVAR, RMDR, 2]
  group: AVA_RMD_gap
  scale: 0.00166
- from: AVA
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [AVAR, SAAVR, 1]
  group: AVA_SAAV_gap
  scale: 0.00166
- from: AVA
  to: PQR
  kind: electrical
  map:
    contacts:
    - [AVAR, PQR, 17]
  group: AVA_PQR_gap
  scale: 0.00166
- from: AVA
  to: PHB
  kind: electrical
  map:
    contacts:
    - [AVAR, PHBL, 1]
  group: AVA_PHB_gap
  scale: 0.00166
- from: AVA
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVAR, PVT, 2]
  group: AVA_PVT_gap
  scale: 0.00166
- from: AVA
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AVAR, RMDVR, 1]
  group: AVA_RMDV_gap
  scale: 0.00166
- from: AVA
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [AVAR, SIBDL, 1]
  group: AVA_SIBD_gap
  scale: 0.00166
- from: AVA
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVAR, VD11, 1]
  group: AVA_VD_gap
  scale: 0.00166
- from: AVA
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVAR, PVWR, 2]
  group: AVA_PVW_gap
  scale: 0.00166
- from: RMG
  to: RMH
  kind: electrical
  map:
    contacts:
    - [RMGR, RMHL, 1]
    - [RMGR, RMHR, 4]
    - [RMGL, RMHL, 6]
  group: RMG_RMH_gap
  scale: 0.00166
- from: ALN
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ALNR, RMGR, 1]
  group: ALN_RMG_gap
  scale: 0.00166
- from: AVE
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AVEL, AVER, 5]
  group: AVE_AVE_gap
  scale: 0.00166
- from: AVE
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [AVER, RMDDL, 2]
  group: AVE_RMDD_gap
  scale: 0.00166
- from: AVE
  to: RMD
  kind: electrical
  map:
    contacts:
    - [AVER, RMDR, 5]
  group: AVE_RMD_gap
  scale: 0.00166
- from: AVE
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [AVER, SMDDR, 1]
  group: AVE_SMDD_gap
  scale: 0.00166
- from: AVE
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [AVER, RMDVL, 1]
    - [AVER, RMDVR, 7]
    - [AVEL, RMDVR, 2]
  group: AVE_RMDV_gap
  scale: 0.00166
- from: AVE
  to: RIF
  kind: electrical
  map:
    contacts:
    - [AVER, RIFL, 1]
  group: AVE_RIF_gap
  scale: 0.00166
- from: AVE
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVER, DA1, 1]
  group: AVE_DA_gap
  scale: 0.00166
- from: AVE
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [AVER, RMEV, 1]
    - [AVEL, RMEV, 1]
  group: AVE_RMEV_gap
  scale: 0.00166
- from: AVE
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AVER, AVKR, 1]
  group: AVE_AVK_gap
  scale: 0.00166
- from: AS
  to: AVE
  kind: electrical
  map:
    contacts:
    - [AS1, AVER, 1]
    - [AS1, AVEL, 2]
  group: AS_AVE_gap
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
  group: AVJ_PVC_gap
  scale: 0.00166
- from: DVA
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DVA, PVCL, 3]
    - [DVA, PVCR, 1]
  group: DVA_PVC_gap
  scale: 0.00166
- from: PVC
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PVCL, PVCR, 67]
  group: PVC_PVC_gap
  scale: 0.00166
- from: PQR
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PQR, PVCL, 2]
  group: PQR_PVC_gap
  scale: 0.00166
- from: PHB
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PHBL, PVCL, 3]
  group: PHB_PVC_gap
  scale: 0.00166
- from: PVC
  to: PVN
  kind: electrical
  map:
    contacts:
    - [PVCL, PVNL, 2]
  group: PVC_PVN_gap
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
  group: DA_PVC_gap
  scale: 0.00166
- from: DB
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DB7, PVCL, 8]
    - [DB7, PVCR, 2]
  group: DB_PVC_gap
  scale: 0.00166
- from: PDE
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PDEL, PVCL, 2]
    - [PDER, PVCL, 1]
    - [PDER, PVCR, 2]
  group: PDE_PVC_gap
  scale: 0.00166
- from: PLM
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PLML, PVCL, 4]
    - [PLMR, PVCR, 8]
  group: PLM_PVC_gap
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
  group: PVC_VA_gap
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
  group: PVC_VB_gap
  scale: 0.00166
- from: LUA
  to: PVC
  kind: electrical
  map:
    contacts:
    - [LUAL, PVCL, 1]
  group: LUA_PVC_gap
  scale: 0.00166
- from: DD
  to: PVC
  kind: electrical
  map:
    contacts:
    - [DD6, PVCL, 1]
  group: DD_PVC_gap
  scale: 0.00166
- from: PVC
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVCL, PVWL, 4]
    - [PVCR, PVWL, 10]
    - [PVCR, PVWR, 10]
  group: PVC_PVW_gap
  scale: 0.00166
- from: PVC
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVCL, VD13, 1]
  group: PVC_VD_gap
  scale: 0.00166
- from: AVJ
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVJL, AVJR, 10]
  group: AVJ_AVJ_gap
  scale: 0.00166
- from: AVJ
  to: RIS
  kind: electrical
  map:
    contacts:
    - [AVJL, RIS, 15]
  group: AVJ_RIS_gap
  scale: 0.00166
- from: AVJ
  to: PQR
  kind: electrical
  map:
    contacts:
    - [AVJL, PQR, 5]
    - [AVJR, PQR, 2]
  group: AVJ_PQR_gap
  scale: 0.00166
- from: AVJ
  to: LUA
  kind: electrical
  map:
    contacts:
    - [AVJL, LUAR, 1]
    - [AVJL, LUAL, 5]
    - [AVJR, LUAR, 1]
  group: AVJ_LUA_gap
  scale: 0.00166
- from: AVJ
  to: PVN
  kind: electrical
  map:
    contacts:
    - [AVJL, PVNL, 5]
    - [AVJR, PVNL, 1]
    - [AVJR, PVNR, 5]
  group: AVJ_PVN_gap
  scale: 0.00166
- from: AVJ
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVJL, PVT, 1]
  group: AVJ_PVT_gap
  scale: 0.00166
- from: AVJ
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVJL, PVWL, 3]
    - [AVJL, PVWR, 5]
  group: AVJ_PVW_gap
  scale: 0.00166
- from: AVJ
  to: PDB
  kind: electrical
  map:
    contacts:
    - [AVJL, PDB, 2]
  group: AVJ_PDB_gap
  scale: 0.00166
- from: ADE
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [ADER, AVJR, 1]
  group: ADE_AVJ_gap
  scale: 0.00166
- from: AVJ
  to: PHB
  kind: electrical
  map:
    contacts:
    - [AVJR, PHBL, 1]
  group: AVJ_PHB_gap
  scale: 0.00166
- from: AVG
  to: AVJ
  kind: electrical
  map:
    contacts:
    - [AVG, AVJR, 1]
  group: AVG_AVJ_gap
  scale: 0.00166
- from: AVJ
  to: PHC
  kind: electrical
  map:
    contacts:
    - [AVJR, PHCR, 1]
  group: AVJ_PHC_gap
  scale: 0.00166
- from: OLQD
  to: URB
  kind: electrical
  map:
    contacts:
    - [OLQDR, URBR, 7]
    - [OLQDL, URBL, 3]
  group: OLQD_URB_gap
  scale: 0.00166
- from: AVK
  to: RIC
  kind: electrical
  map:
    contacts:
    - [AVKR, RICL, 4]
    - [AVKL, RICR, 2]
  group: AVK_RIC_gap
  scale: 0.00166
- from: RIC
  to: RMH
  kind: electrical
  map:
    contacts:
    - [RICR, RMHR, 1]
  group: RIC_RMH_gap
  scale: 0.00166
- from: SIAV
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SIAVL, SIBVL, 2]
  group: SIAV_SIBV_gap
  scale: 0.00166
- from: SDQ
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SDQR, SIBVL, 2]
  group: SDQ_SIBV_gap
  scale: 0.00166
- from: PVC
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [PVCR, SIBVL, 1]
    - [PVCR, SIBVR, 1]
  group: PVC_SIBV_gap
  scale: 0.00166
- from: ADE
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [ADEL, SIBVL, 1]
  group: ADE_SIBV_gap
  scale: 0.00166
- from: RMD
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMDL, SIBVL, 2]
  group: RMD_SIBV_gap
  scale: 0.00166
- from: SIBV
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SIBVL, SIBVR, 1]
  group: SIBV_SIBV_gap
  scale: 0.00166
- from: SIBD
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [SIBDL, SIBVL, 8]
    - [SIBDR, SIBVR, 10]
  group: SIBD_SIBV_gap
  scale: 0.00166
- from: AVE
  to: BAG
  kind: electrical
  map:
    contacts:
    - [AVEL, BAGR, 1]
  group: AVE_BAG_gap
  scale: 0.00166
- from: AVE
  to: RMG
  kind: electrical
  map:
    contacts:
    - [AVEL, RMGL, 2]
  group: AVE_RMG_gap
  scale: 0.00166
- from: AVE
  to: RIS
  kind: electrical
  map:
    contacts:
    - [AVEL, RIS, 3]
  group: AVE_RIS_gap
  scale: 0.00166
- from: AVE
  to: AVL
  kind: electrical
  map:
    contacts:
    - [AVEL, AVL, 1]
  group: AVE_AVL_gap
  scale: 0.00166
- from: AVE
  to: SMDV
  kind: electrical
  map:
    contacts:
    - [AVEL, SMDVR, 1]
  group: AVE_SMDV_gap
  scale: 0.00166
- from: AS
  to: RID
  kind: electrical
  map:
    contacts:
    - [AS11, RID, 1]
  group: AS_RID_gap
  scale: 0.00166
- from: DB
  to: RID
  kind: electrical
  map:
    contacts:
    - [DB3, RID, 1]
    - [DB1, RID, 2]
  group: DB_RID_gap
  scale: 0.00166
- from: DA
  to: RID
  kind: electrical
  map:
    contacts:
    - [DA9, RID, 1]
  group: DA_RID_gap
  scale: 0.00166
- from: PDB
  to: RID
  kind: electrical
  map:
    contacts:
    - [PDB, RID, 2]
  group: PDB_RID_gap
  scale: 0.00166
- from: IL1V
  to: URAV
  kind: electrical
  map:
    contacts:
    - [IL1VR, URAVR, 4]
  group: IL1V_URAV_gap
  scale: 0.00166
- from: AQR
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AQR, AVKL, 7]
    - [AQR, AVKR, 2]
  group: AQR_AVK_gap
  scale: 0.00166
- from: IL1
  to: IL1D
  kind: electrical
  map:
    contacts:
    - [IL1L, IL1DL, 2]
    - [IL1R, IL1DR, 8]
  group: IL1_IL1D_gap
  scale: 0.00166
- from: IL1D
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [IL1DL, RMEV, 1]
    - [IL1DR, RMEV, 4]
  group: IL1D_RMEV_gap
  scale: 0.00166
- from: IL1D
  to: IL1D
  kind: electrical
  map:
    contacts:
    - [IL1DL, IL1DR, 3]
  group: IL1D_IL1D_gap
  scale: 0.00166
- from: RMDD
  to: RMG
  kind: electrical
  map:
    contacts:
    - [RMDDR, RMGL, 1]
  group: RMDD_RMG_gap
  scale: 0.00166
- from: ALM
  to: RMG
  kind: electrical
  map:
    contacts:
    - [ALML, RMGL, 3]
  group: ALM_RMG_gap
  scale: 0.00166
- from: AVF
  to: RMG
  kind: electrical
  map:
    contacts:
    - [AVFR, RMGL, 1]
  group: AVF_RMG_gap
  scale: 0.00166
- from: ALM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [ALMR, PVR, 3]
    - [ALML, PVR, 3]
  group: ALM_PVR_gap
  scale: 0.00166
- from: ALM
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [ALMR, SDQR, 2]
  group: ALM_SDQ_gap
  scale: 0.00166
- from: ALM
  to: AVM
  kind: electrical
  map:
    contacts:
    - [ALMR, AVM, 16]
    - [ALML, AVM, 7]
  group: ALM_AVM_gap
  scale: 0.00166
- from: RMDD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [RMDDL, RMDVL, 2]
    - [RMDDR, RMDVR, 5]
  group: RMDD_RMDV_gap
  scale: 0.00166
- from: RMDD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RMDDL, SMDDL, 3]
    - [RMDDR, SMDDR, 1]
  group: RMDD_SMDD_gap
  scale: 0.00166
- from: RMD
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [RMDL, RMDDL, 1]
    - [RMDL, RMDDR, 1]
  group: RMD_RMDD_gap
  scale: 0.00166
- from: IL1V
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [IL1VL, RMDDL, 1]
  group: IL1V_RMDD_gap
  scale: 0.00166
- from: RMDD
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMDDL, SIBVR, 2]
  group: RMDD_SIBV_gap
  scale: 0.00166
- from: RIS
  to: RMD
  kind: electrical
  map:
    contacts:
    - [RIS, RMDR, 1]
  group: RIS_RMD_gap
  scale: 0.00166
- from: RMD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [RMDR, RMDVR, 1]
    - [RMDL, RMDVL, 1]
  group: RMD_RMDV_gap
  scale: 0.00166
- from: RMDD
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [RMDDR, SIADL, 1]
  group: RMDD_SIAD_gap
  scale: 0.00166
- from: RMDV
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SIAVR, 1]
    - [RMDVR, SIAVL, 1]
  group: RMDV_SIAV_gap
  scale: 0.00166
- from: DVA
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [DVA, SIAVR, 1]
  group: DVA_SIAV_gap
  scale: 0.00166
- from: SDQ
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [SDQR, SIAVR, 1]
  group: SDQ_SIAV_gap
  scale: 0.00166
- from: RMD
  to: SIAV
  kind: electrical
  map:
    contacts:
    - [RMDL, SIAVR, 1]
  group: RMD_SIAV_gap
  scale: 0.00166
- from: ALN
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [ALNL, SMDDR, 2]
    - [ALNR, SMDDL, 1]
  group: ALN_SMDD_gap
  scale: 0.00166
- from: RMDD
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RMDDR, SAADR, 1]
  group: RMDD_SAAD_gap
  scale: 0.00166
- from: ALM
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [ALML, RMDDR, 2]
  group: ALM_RMDD_gap
  scale: 0.00166
- from: ADE
  to: RMDD
  kind: electrical
  map:
    contacts:
    - [ADEL, RMDDR, 1]
  group: ADE_RMDD_gap
  scale: 0.00166
- from: RMH
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RMHL, SMDDL, 1]
  group: RMH_SMDD_gap
  scale: 0.00166
- from: RMH
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMHL, SIBVR, 3]
  group: RMH_SIBV_gap
  scale: 0.00166
- from: SIAD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SIADR, SMDDR, 1]
  group: SIAD_SMDD_gap
  scale: 0.00166
- from: SDQ
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [SDQL, SIADR, 1]
  group: SDQ_SIAD_gap
  scale: 0.00166
- from: FLP
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [FLPL, SIADR, 1]
  group: FLP_SIAD_gap
  scale: 0.00166
- from: DVA
  to: SIAD
  kind: electrical
  map:
    contacts:
    - [DVA, SIADR, 1]
  group: DVA_SIAD_gap
  scale: 0.00166
- from: ADE
  to: ALN
  kind: electrical
  map:
    contacts:
    - [ADER, ALNR, 2]
  group: ADE_ALN_gap
  scale: 0.00166
- from: ALN
  to: PVR
  kind: electrical
  map:
    contacts:
    - [ALNR, PVR, 16]
  group: ALN_PVR_gap
  scale: 0.00166
- from: ADE
  to: AVK
  kind: electrical
  map:
    contacts:
    - [ADER, AVKL, 4]
  group: ADE_AVK_gap
  scale: 0.00166
- from: ADE
  to: PVM
  kind: electrical
  map:
    contacts:
    - [ADER, PVM, 1]
  group: ADE_PVM_gap
  scale: 0.00166
- from: ADE
  to: FLP
  kind: electrical
  map:
    contacts:
    - [ADER, FLPR, 4]
  group: ADE_FLP_gap
  scale: 0.00166
- from: DVA
  to: SAAV
  kind: electrical
  map:
    contacts:
    - [DVA, SAAVR, 1]
  group: DVA_SAAV_gap
  scale: 0.00166
- from: SAAV
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SAAVR, SMDDL, 4]
  group: SAAV_SMDD_gap
  scale: 0.00166
- from: SAAV
  to: VB
  kind: electrical
  map:
    contacts:
    - [SAAVR, VB1, 1]
  group: SAAV_VB_gap
  scale: 0.00166
- from: RIS
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RIS, SMDDR, 5]
    - [RIS, SMDDL, 2]
  group: RIS_SMDD_gap
  scale: 0.00166
- from: SMDD
  to: VD
  kind: electrical
  map:
    contacts:
    - [SMDDR, VD1, 5]
  group: SMDD_VD_gap
  scale: 0.00166
- from: PHB
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PHBL, PLNL, 1]
  group: PHB_PLN_gap
  scale: 0.00166
- from: PHA
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PHAL, PLNL, 1]
    - [PHAR, PLNR, 6]
  group: PHA_PLN_gap
  scale: 0.00166
- from: PHC
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PHCL, PLNL, 2]
  group: PHC_PLN_gap
  scale: 0.00166
- from: SAAD
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [SAADL, SDQR, 1]
  group: SAAD_SDQ_gap
  scale: 0.00166
- from: RMDV
  to: SAAD
  kind: electrical
  map:
    contacts:
    - [RMDVR, SAADL, 1]
  group: RMDV_SAAD_gap
  scale: 0.00166
- from: SIAV
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [SIAVL, SIBDL, 2]
  group: SIAV_SIBD_gap
  scale: 0.00166
- from: PLN
  to: VA
  kind: electrical
  map:
    contacts:
    - [PLNR, VA2, 2]
  group: PLN_VA_gap
  scale: 0.00166
- from: PLM
  to: PLN
  kind: electrical
  map:
    contacts:
    - [PLMR, PLNR, 1]
  group: PLM_PLN_gap
  scale: 0.00166
- from: OLQD
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [OLQDL, RMDVL, 1]
    - [OLQDR, RMDVR, 1]
  group: OLQD_RMDV_gap
  scale: 0.00166
- from: RMDV
  to: SIBV
  kind: electrical
  map:
    contacts:
    - [RMDVL, SIBVR, 1]
  group: RMDV_SIBV_gap
  scale: 0.00166
- from: FLP
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [FLPL, SDQL, 1]
  group: FLP_SDQ_gap
  scale: 0.00166
- from: DVA
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [DVA, SDQL, 1]
    - [DVA, SDQR, 1]
  group: DVA_SDQ_gap
  scale: 0.00166
- from: SDQ
  to: SDQ
  kind: electrical
  map:
    contacts:
    - [SDQL, SDQR, 2]
  group: SDQ_SDQ_gap
  scale: 0.00166
- from: FLP
  to: FLP
  kind: electrical
  map:
    contacts:
    - [FLPL, FLPR, 6]
  group: FLP_FLP_gap
  scale: 0.00166
- from: DD
  to: FLP
  kind: electrical
  map:
    contacts:
    - [DD1, FLPL, 1]
  group: DD_FLP_gap
  scale: 0.00166
- from: DVA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [DVA, PVR, 15]
  group: DVA_PVR_gap
  scale: 0.00166
- from: DVA
  to: PVP
  kind: electrical
  map:
    contacts:
    - [DVA, PVPL, 1]
  group: DVA_PVP_gap
  scale: 0.00166
- from: DB
  to: DVA
  kind: electrical
  map:
    contacts:
    - [DB7, DVA, 3]
    - [DB1, DVA, 3]
  group: DB_DVA_gap
  scale: 0.00166
- from: AS
  to: DVA
  kind: electrical
  map:
    contacts:
    - [AS11, DVA, 1]
  group: AS_DVA_gap
  scale: 0.00166
- from: AVK
  to: DVA
  kind: electrical
  map:
    contacts:
    - [AVKL, DVA, 18]
  group: AVK_DVA_gap
  scale: 0.00166
- from: DVA
  to: PVM
  kind: electrical
  map:
    contacts:
    - [DVA, PVM, 1]
  group: DVA_PVM_gap
  scale: 0.00166
- from: DVA
  to: PDE
  kind: electrical
  map:
    contacts:
    - [DVA, PDEL, 3]
    - [DVA, PDER, 6]
  group: DVA_PDE_gap
  scale: 0.00166
- from: DVA
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DVA, PVT, 8]
  group: DVA_PVT_gap
  scale: 0.00166
- from: DA
  to: DVA
  kind: electrical
  map:
    contacts:
    - [DA9, DVA, 3]
  group: DA_DVA_gap
  scale: 0.00166
- from: DVA
  to: DVC
  kind: electrical
  map:
    contacts:
    - [DVA, DVC, 1]
  group: DVA_DVC_gap
  scale: 0.00166
- from: DVA
  to: VA
  kind: electrical
  map:
    contacts:
    - [DVA, VA11, 1]
  group: DVA_VA_gap
  scale: 0.00166
- from: DVA
  to: PDA
  kind: electrical
  map:
    contacts:
    - [DVA, PDA, 1]
  group: DVA_PDA_gap
  scale: 0.00166
- from: RIS
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RIS, RMEV, 1]
  group: RIS_RMEV_gap
  scale: 0.00166
- from: PVC
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PVCR, PVR, 19]
  group: PVC_PVR_gap
  scale: 0.00166
- from: LUA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [LUAR, PVR, 9]
    - [LUAL, PVR, 6]
  group: LUA_PVR_gap
  scale: 0.00166
- from: DB
  to: PVR
  kind: electrical
  map:
    contacts:
    - [DB7, PVR, 4]
  group: DB_PVR_gap
  scale: 0.00166
- from: BDU
  to: PVR
  kind: electrical
  map:
    contacts:
    - [BDUR, PVR, 3]
  group: BDU_PVR_gap
  scale: 0.00166
- from: AVM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [AVM, PVR, 4]
  group: AVM_PVR_gap
  scale: 0.00166
- from: PVN
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PVNR, PVR, 5]
  group: PVN_PVR_gap
  scale: 0.00166
- from: PVM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PVM, PVR, 1]
  group: PVM_PVR_gap
  scale: 0.00166
- from: PDE
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PDEL, PVR, 8]
    - [PDER, PVR, 9]
  group: PDE_PVR_gap
  scale: 0.00166
- from: PLM
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PLML, PVR, 15]
    - [PLMR, PVR, 3]
  group: PLM_PVR_gap
  scale: 0.00166
- from: PHA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PHAR, PVR, 2]
  group: PHA_PVR_gap
  scale: 0.00166
- from: DA
  to: PVR
  kind: electrical
  map:
    contacts:
    - [DA9, PVR, 15]
  group: DA_PVR_gap
  scale: 0.00166
- from: PVR
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVR, PVWR, 2]
  group: PVR_PVW_gap
  scale: 0.00166
- from: PDB
  to: PVR
  kind: electrical
  map:
    contacts:
    - [PDB, PVR, 13]
  group: PDB_PVR_gap
  scale: 0.00166
- from: PVR
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVR, VD13, 1]
  group: PVR_VD_gap
  scale: 0.00166
- from: AVG
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AVG, PVPL, 3]
  group: AVG_PVP_gap
  scale: 0.00166
- from: AS
  to: PVP
  kind: electrical
  map:
    contacts:
    - [AS11, PVPL, 6]
  group: AS_PVP_gap
  scale: 0.00166
- from: PVP
  to: VA
  kind: electrical
  map:
    contacts:
    - [PVPL, VA12, 1]
  group: PVP_VA_gap
  scale: 0.00166
- from: PHB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PHBR, PVPL, 1]
  group: PHB_PVP_gap
  scale: 0.00166
- from: PDB
  to: PVP
  kind: electrical
  map:
    contacts:
    - [PDB, PVPL, 1]
  group: PDB_PVP_gap
  scale: 0.00166
- from: PVC
  to: PVD
  kind: electrical
  map:
    contacts:
    - [PVCR, PVDL, 1]
    - [PVCR, PVDR, 2]
  group: PVC_PVD_gap
  scale: 0.00166
- from: PVC
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [PVCR, SIBDR, 1]
  group: PVC_SIBD_gap
  scale: 0.00166
- from: PVC
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVCR, PVT, 4]
  group: PVC_PVT_gap
  scale: 0.00166
- from: PHC
  to: PVC
  kind: electrical
  map:
    contacts:
    - [PHCR, PVCR, 5]
  group: PHC_PVC_gap
  scale: 0.00166
- from: PQR
  to: PVN
  kind: electrical
  map:
    contacts:
    - [PQR, PVNL, 3]
    - [PQR, PVNR, 2]
  group: PQR_PVN_gap
  scale: 0.00166
- from: PHB
  to: PHB
  kind: electrical
  map:
    contacts:
    - [PHBL, PHBR, 17]
  group: PHB_PHB_gap
  scale: 0.00166
- from: LUA
  to: PVN
  kind: electrical
  map:
    contacts:
    - [LUAR, PVNR, 2]
    - [LUAL, PVNL, 3]
  group: LUA_PVN_gap
  scale: 0.00166
- from: LUA
  to: PLM
  kind: electrical
  map:
    contacts:
    - [LUAR, PLMR, 9]
    - [LUAL, PLML, 8]
  group: LUA_PLM_gap
  scale: 0.00166
- from: LUA
  to: PVT
  kind: electrical
  map:
    contacts:
    - [LUAR, PVT, 4]
  group: LUA_PVT_gap
  scale: 0.00166
- from: LUA
  to: PVW
  kind: electrical
  map:
    contacts:
    - [LUAR, PVWL, 3]
    - [LUAR, PVWR, 3]
  group: LUA_PVW_gap
  scale: 0.00166
- from: BDU
  to: PVN
  kind: electrical
  map:
    contacts:
    - [BDUL, PVNL, 1]
  group: BDU_PVN_gap
  scale: 0.00166
- from: PVN
  to: PVN
  kind: electrical
  map:
    contacts:
    - [PVNL, PVNR, 2]
  group: PVN_PVN_gap
  scale: 0.00166
- from: PVN
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PVNL, PVT, 2]
    - [PVNR, PVT, 3]
  group: PVN_PVT_gap
  scale: 0.00166
- from: AS
  to: AVG
  kind: electrical
  map:
    contacts:
    - [AS11, AVG, 1]
  group: AS_AVG_gap
  scale: 0.00166
- from: AVG
  to: PVD
  kind: electrical
  map:
    contacts:
    - [AVG, PVDL, 1]
  group: AVG_PVD_gap
  scale: 0.00166
- from: AVG
  to: PHA
  kind: electrical
  map:
    contacts:
    - [AVG, PHAL, 3]
    - [AVG, PHAR, 2]
  group: AVG_PHA_gap
  scale: 0.00166
- from: AVG
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVG, PVT, 4]
  group: AVG_PVT_gap
  scale: 0.00166
- from: AVG
  to: PHC
  kind: electrical
  map:
    contacts:
    - [AVG, PHCR, 1]
  group: AVG_PHC_gap
  scale: 0.00166
- from: AVG
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AVG, DVC, 12]
  group: AVG_DVC_gap
  scale: 0.00166
- from: AVG
  to: DD
  kind: electrical
  map:
    contacts:
    - [AVG, DD6, 1]
  group: AVG_DD_gap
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
  group: AS_DA_gap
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
  group: DA_VA_gap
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
  group: DA_DA_gap
  scale: 0.00166
- from: DA
  to: DD
  kind: electrical
  map:
    contacts:
    - [DA8, DD6, 2]
  group: DA_DD_gap
  scale: 0.00166
- from: DA
  to: DVB
  kind: electrical
  map:
    contacts:
    - [DA8, DVB, 5]
  group: DA_DVB_gap
  scale: 0.00166
- from: DA
  to: PDA
  kind: electrical
  map:
    contacts:
    - [DA8, PDA, 1]
    - [DA9, PDA, 9]
  group: DA_PDA_gap
  scale: 0.00166
- from: AS
  to: DB
  kind: electrical
  map:
    contacts:
    - [AS10, DB7, 1]
  group: AS_DB_gap
  scale: 0.00166
- from: DB
  to: PDB
  kind: electrical
  map:
    contacts:
    - [DB7, PDB, 2]
  group: DB_PDB_gap
  scale: 0.00166
- from: DB
  to: VA
  kind: electrical
  map:
    contacts:
    - [DB7, VA10, 1]
  group: DB_VA_gap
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
  group: DB_DB_gap
  scale: 0.00166
- from: AS
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AS11, AVKL, 1]
    - [AS10, AVKL, 1]
  group: AS_AVK_gap
  scale: 0.00166
- from: AS
  to: VB
  kind: electrical
  map:
    contacts:
    - [AS11, VB11, 1]
  group: AS_VB_gap
  scale: 0.00166
- from: AS
  to: DVB
  kind: electrical
  map:
    contacts:
    - [AS11, DVB, 4]
  group: AS_DVB_gap
  scale: 0.00166
- from: AS
  to: PDB
  kind: electrical
  map:
    contacts:
    - [AS11, PDB, 4]
  group: AS_PDB_gap
  scale: 0.00166
- from: CEPV
  to: URAV
  kind: electrical
  map:
    contacts:
    - [CEPVL, URAVL, 3]
  group: CEPV_URAV_gap
  scale: 0.00166
- from: RIF
  to: VD
  kind: electrical
  map:
    contacts:
    - [RIFL, VD1, 1]
  group: RIF_VD_gap
  scale: 0.00166
- from: RMD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [RMDL, SMDDL, 2]
  group: RMD_SMDD_gap
  scale: 0.00166
- from: SIBD
  to: SMDD
  kind: electrical
  map:
    contacts:
    - [SIBDL, SMDDL, 3]
  group: SIBD_SMDD_gap
  scale: 0.00166
- from: DVC
  to: PVN
  kind: electrical
  map:
    contacts:
    - [DVC, PVNR, 1]
  group: DVC_PVN_gap
  scale: 0.00166
- from: PVN
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVNR, PVWR, 6]
  group: PVN_PVW_gap
  scale: 0.00166
- from: PVN
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVNR, VD13, 1]
  group: PVN_VD_gap
  scale: 0.00166
- from: AVK
  to: PVM
  kind: electrical
  map:
    contacts:
    - [AVKL, PVM, 1]
  group: AVK_PVM_gap
  scale: 0.00166
- from: AVK
  to: PDE
  kind: electrical
  map:
    contacts:
    - [AVKL, PDER, 1]
    - [AVKR, PDEL, 1]
  group: AVK_PDE_gap
  scale: 0.00166
- from: AVK
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVKL, VB11, 1]
    - [AVKL, VB10, 1]
  group: AVK_VB_gap
  scale: 0.00166
- from: AVK
  to: AVL
  kind: electrical
  map:
    contacts:
    - [AVKL, AVL, 3]
  group: AVK_AVL_gap
  scale: 0.00166
- from: AVK
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVKL, PVT, 5]
    - [AVKR, PVT, 1]
  group: AVK_PVT_gap
  scale: 0.00166
- from: AVK
  to: AVK
  kind: electrical
  map:
    contacts:
    - [AVKL, AVKR, 9]
  group: AVK_AVK_gap
  scale: 0.00166
- from: DA
  to: FLP
  kind: electrical
  map:
    contacts:
    - [DA1, FLPR, 5]
    - [DA2, FLPR, 6]
    - [DA3, FLPR, 16]
  group: DA_FLP_gap
  scale: 0.00166
- from: DA
  to: SABV
  kind: electrical
  map:
    contacts:
    - [DA1, SABVR, 1]
  group: DA_SABV_gap
  scale: 0.00166
- from: SABD
  to: VA
  kind: electrical
  map:
    contacts:
    - [SABD, VA2, 12]
    - [SABD, VA3, 2]
  group: SABD_VA_gap
  scale: 0.00166
- from: VA
  to: VA
  kind: electrical
  map:
    contacts:
    - [VA2, VA6, 1]
    - [VA11, VA12, 1]
    - [VA4, VA7, 1]
  group: VA_VA_gap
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
  group: VA_VD_gap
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
  group: VB_VB_gap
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
  group: DB_VB_gap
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
  group: VA_VB_gap
  scale: 0.00166
- from: PDE
  to: PVM
  kind: electrical
  map:
    contacts:
    - [PDEL, PVM, 11]
    - [PDER, PVM, 8]
  group: PDE_PVM_gap
  scale: 0.00166
- from: DB
  to: PVM
  kind: electrical
  map:
    contacts:
    - [DB3, PVM, 2]
  group: DB_PVM_gap
  scale: 0.00166
- from: PVM
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVM, VD9, 1]
  group: PVM_VD_gap
  scale: 0.00166
- from: PDE
  to: PDE
  kind: electrical
  map:
    contacts:
    - [PDEL, PDER, 25]
  group: PDE_PDE_gap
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
  group: PDE_PLM_gap
  scale: 0.00166
- from: PDE
  to: VD
  kind: electrical
  map:
    contacts:
    - [PDEL, VD6, 2]
    - [PDER, VD9, 5]
  group: PDE_VD_gap
  scale: 0.00166
- from: PDE
  to: VB
  kind: electrical
  map:
    contacts:
    - [PDEL, VB10, 1]
    - [PDER, VB9, 7]
    - [PDER, VB10, 4]
  group: PDE_VB_gap
  scale: 0.00166
- from: PDE
  to: PVD
  kind: electrical
  map:
    contacts:
    - [PDER, PVDR, 1]
  group: PDE_PVD_gap
  scale: 0.00166
- from: AS
  to: FLP
  kind: electrical
  map:
    contacts:
    - [AS1, FLPR, 1]
  group: AS_FLP_gap
  scale: 0.00166
- from: ADE
  to: RME
  kind: electrical
  map:
    contacts:
    - [ADEL, RMER, 1]
  group: ADE_RME_gap
  scale: 0.00166
- from: ADE
  to: SIBD
  kind: electrical
  map:
    contacts:
    - [ADEL, SIBDL, 1]
  group: ADE_SIBD_gap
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
  group: DD_VD_gap
  scale: 0.00166
- from: DD
  to: VC
  kind: electrical
  map:
    contacts:
    - [DD1, VC1, 1]
    - [DD4, VC2, 2]
    - [DD4, VC3, 2]
  group: DD_VC_gap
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
  group: DD_DD_gap
  scale: 0.00166
- from: DD
  to: SABV
  kind: electrical
  map:
    contacts:
    - [DD1, SABVR, 1]
  group: DD_SABV_gap
  scale: 0.00166
- from: SABD
  to: VB
  kind: electrical
  map:
    contacts:
    - [SABD, VB1, 3]
  group: SABD_VB_gap
  scale: 0.00166
- from: AVF
  to: VB
  kind: electrical
  map:
    contacts:
    - [AVFR, VB1, 1]
  group: AVF_VB_gap
  scale: 0.00166
- from: AVK
  to: RIM
  kind: electrical
  map:
    contacts:
    - [AVKR, RIMR, 1]
  group: AVK_RIM_gap
  scale: 0.00166
- from: DB
  to: DD
  kind: electrical
  map:
    contacts:
    - [DB3, DD3, 1]
    - [DB4, DD3, 1]
  group: DB_DD_gap
  scale: 0.00166
- from: PHC
  to: VA
  kind: electrical
  map:
    contacts:
    - [PHCL, VA12, 1]
  group: PHC_VA_gap
  scale: 0.00166
- from: DD
  to: VA
  kind: electrical
  map:
    contacts:
    - [DD6, VA12, 7]
  group: DD_VA_gap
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
  group: AS_VA_gap
  scale: 0.00166
- from: DA
  to: VB
  kind: electrical
  map:
    contacts:
    - [DA9, VB11, 1]
  group: DA_VB_gap
  scale: 0.00166
- from: VB
  to: VD
  kind: electrical
  map:
    contacts:
    - [VB11, VD12, 1]
    - [VB10, VD11, 1]
    - [VB10, VD12, 1]
  group: VB_VD_gap
  scale: 0.00166
- from: PVD
  to: PVD
  kind: electrical
  map:
    contacts:
    - [PVDL, PVDR, 3]
  group: PVD_PVD_gap
  scale: 0.00166
- from: CAN
  to: PVD
  kind: electrical
  map:
    contacts:
    - [CANL, PVDL, 100]
    - [CANR, PVDR, 100]
  group: CAN_PVD_gap
  scale: 0.00166
- from: DA
  to: PVD
  kind: electrical
  map:
    contacts:
    - [DA5, PVDL, 1]
    - [DA3, PVDL, 1]
  group: DA_PVD_gap
  scale: 0.00166
- from: PVD
  to: VA
  kind: electrical
  map:
    contacts:
    - [PVDL, VA10, 1]
  group: PVD_VA_gap
  scale: 0.00166
- from: DB
  to: PVD
  kind: electrical
  map:
    contacts:
    - [DB1, PVDL, 1]
  group: DB_PVD_gap
  scale: 0.00166
- from: DVC
  to: PVD
  kind: electrical
  map:
    contacts:
    - [DVC, PVDR, 1]
  group: DVC_PVD_gap
  scale: 0.00166
- from: PVD
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVDR, VD9, 1]
  group: PVD_VD_gap
  scale: 0.00166
- from: AS
  to: PVD
  kind: electrical
  map:
    contacts:
    - [AS3, PVDR, 1]
  group: AS_PVD_gap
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
  group: VD_VD_gap
  scale: 0.00166
- from: IL1
  to: URB
  kind: electrical
  map:
    contacts:
    - [IL1L, URBL, 2]
  group: IL1_URB_gap
  scale: 0.00166
- from: IL1
  to: RME
  kind: electrical
  map:
    contacts:
    - [IL1L, RMER, 1]
  group: IL1_RME_gap
  scale: 0.00166
- from: IL1
  to: IL1V
  kind: electrical
  map:
    contacts:
    - [IL1L, IL1VL, 8]
    - [IL1R, IL1VR, 8]
  group: IL1_IL1V_gap
  scale: 0.00166
- from: AVL
  to: PVT
  kind: electrical
  map:
    contacts:
    - [AVL, PVT, 6]
  group: AVL_PVT_gap
  scale: 0.00166
- from: AVL
  to: DA
  kind: electrical
  map:
    contacts:
    - [AVL, DA9, 4]
  group: AVL_DA_gap
  scale: 0.00166
- from: AVL
  to: DVC
  kind: electrical
  map:
    contacts:
    - [AVL, DVC, 22]
  group: AVL_DVC_gap
  scale: 0.00166
- from: AVL
  to: DD
  kind: electrical
  map:
    contacts:
    - [AVL, DD6, 28]
  group: AVL_DD_gap
  scale: 0.00166
- from: AVL
  to: DVB
  kind: electrical
  map:
    contacts:
    - [AVL, DVB, 14]
  group: AVL_DVB_gap
  scale: 0.00166
- from: AVL
  to: VD
  kind: electrical
  map:
    contacts:
    - [AVL, VD11, 1]
    - [AVL, VD12, 2]
    - [AVL, VD13, 5]
  group: AVL_VD_gap
  scale: 0.00166
- from: AVL
  to: PVW
  kind: electrical
  map:
    contacts:
    - [AVL, PVWR, 3]
  group: AVL_PVW_gap
  scale: 0.00166
- from: AVL
  to: PDA
  kind: electrical
  map:
    contacts:
    - [AVL, PDA, 3]
  group: AVL_PDA_gap
  scale: 0.00166
- from: RMD
  to: RME
  kind: electrical
  map:
    contacts:
    - [RMDL, RMER, 1]
  group: RMD_RME_gap
  scale: 0.00166
- from: RME
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RMER, RMEV, 1]
    - [RMEL, RMEV, 4]
  group: RME_RMEV_gap
  scale: 0.00166
- from: PHA
  to: PHA
  kind: electrical
  map:
    contacts:
    - [PHAL, PHAR, 7]
  group: PHA_PHA_gap
  scale: 0.00166
- from: PHA
  to: PHC
  kind: electrical
  map:
    contacts:
    - [PHAL, PHCL, 1]
    - [PHAR, PHCR, 1]
  group: PHA_PHC_gap
  scale: 0.00166
- from: PDA
  to: PHA
  kind: electrical
  map:
    contacts:
    - [PDA, PHAR, 1]
  group: PDA_PHA_gap
  scale: 0.00166
- from: PHB
  to: PVT
  kind: electrical
  map:
    contacts:
    - [PHBR, PVT, 1]
  group: PHB_PVT_gap
  scale: 0.00166
- from: PHB
  to: PHC
  kind: electrical
  map:
    contacts:
    - [PHBR, PHCR, 1]
  group: PHB_PHC_gap
  scale: 0.00166
- from: PVT
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [PVT, RMEV, 1]
  group: PVT_RMEV_gap
  scale: 0.00166
- from: PVT
  to: URAV
  kind: electrical
  map:
    contacts:
    - [PVT, URAVL, 1]
  group: PVT_URAV_gap
  scale: 0.00166
- from: DVC
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DVC, PVT, 11]
  group: DVC_PVT_gap
  scale: 0.00166
- from: DD
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DD6, PVT, 3]
  group: DD_PVT_gap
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
  group: PVT_VC_gap
  scale: 0.00166
- from: DVB
  to: PVT
  kind: electrical
  map:
    contacts:
    - [DVB, PVT, 3]
  group: DVB_PVT_gap
  scale: 0.00166
- from: PVT
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVT, VD11, 3]
    - [PVT, VD12, 4]
    - [PVT, VD13, 17]
  group: PVT_VD_gap
  scale: 0.00166
- from: PVT
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVT, PVWR, 2]
  group: PVT_PVW_gap
  scale: 0.00166
- from: PHC
  to: PHC
  kind: electrical
  map:
    contacts:
    - [PHCL, PHCR, 2]
  group: PHC_PHC_gap
  scale: 0.00166
- from: DA
  to: PHC
  kind: electrical
  map:
    contacts:
    - [DA9, PHCR, 7]
  group: DA_PHC_gap
  scale: 0.00166
- from: DA
  to: VD
  kind: electrical
  map:
    contacts:
    - [DA9, VD13, 2]
  group: DA_VD_gap
  scale: 0.00166
- from: IL2D
  to: URAD
  kind: electrical
  map:
    contacts:
    - [IL2DL, URADL, 1]
    - [IL2DR, URADR, 1]
  group: IL2D_URAD_gap
  scale: 0.00166
- from: RMED
  to: RMEV
  kind: electrical
  map:
    contacts:
    - [RMED, RMEV, 6]
  group: RMED_RMEV_gap
  scale: 0.00166
- from: IL2D
  to: RMED
  kind: electrical
  map:
    contacts:
    - [IL2DR, RMED, 1]
  group: IL2D_RMED_gap
  scale: 0.00166
- from: IL1V
  to: RMED
  kind: electrical
  map:
    contacts:
    - [IL1VL, RMED, 3]
  group: IL1V_RMED_gap
  scale: 0.00166
- from: IL1D
  to: RMDV
  kind: electrical
  map:
    contacts:
    - [IL1DR, RMDVR, 1]
  group: IL1D_RMDV_gap
  scale: 0.00166
- from: URAD
  to: URYD
  kind: electrical
  map:
    contacts:
    - [URADR, URYDR, 1]
  group: URAD_URYD_gap
  scale: 0.00166
- from: IL2V
  to: URAV
  kind: electrical
  map:
    contacts:
    - [IL2VL, URAVL, 3]
  group: IL2V_URAV_gap
  scale: 0.00166
- from: IL1V
  to: IL1V
  kind: electrical
  map:
    contacts:
    - [IL1VL, IL1VR, 11]
  group: IL1V_IL1V_gap
  scale: 0.00166
- from: DD
  to: DVC
  kind: electrical
  map:
    contacts:
    - [DD6, DVC, 1]
  group: DD_DVC_gap
  scale: 0.00166
- from: DVC
  to: VD
  kind: electrical
  map:
    contacts:
    - [DVC, VD1, 2]
    - [DVC, VD11, 1]
    - [DVC, VD13, 1]
  group: DVC_VD_gap
  scale: 0.00166
- from: DVB
  to: DVC
  kind: electrical
  map:
    contacts:
    - [DVB, DVC, 15]
  group: DVB_DVC_gap
  scale: 0.00166
- from: DVC
  to: VC
  kind: electrical
  map:
    contacts:
    - [DVC, VC6, 1]
    - [DVC, VC5, 1]
  group: DVC_VC_gap
  scale: 0.00166
- from: IL1V
  to: IL2V
  kind: electrical
  map:
    contacts:
    - [IL1VR, IL2VR, 1]
  group: IL1V_IL2V_gap
  scale: 0.00166
- from: DD
  to: DVB
  kind: electrical
  map:
    contacts:
    - [DD6, DVB, 3]
  group: DD_DVB_gap
  scale: 0.00166
- from: DD
  to: PDB
  kind: electrical
  map:
    contacts:
    - [DD6, PDB, 2]
  group: DD_PDB_gap
  scale: 0.00166
- from: DD
  to: PDA
  kind: electrical
  map:
    contacts:
    - [DD6, PDA, 1]
  group: DD_PDA_gap
  scale: 0.00166
- from: VC
  to: VD
  kind: electrical
  map:
    contacts:
    - [VC2, VD1, 1]
    - [VC1, VD1, 1]
  group: VC_VD_gap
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
  group: VC_VC_gap
  scale: 0.00166
- from: DVB
  to: VD
  kind: electrical
  map:
    contacts:
    - [DVB, VD13, 5]
  group: DVB_VD_gap
  scale: 0.00166
- from: PVW
  to: PVW
  kind: electrical
  map:
    contacts:
    - [PVWL, PVWR, 2]
  group: PVW_PVW_gap
  scale: 0.00166
- from: PVW
  to: VD
  kind: electrical
  map:
    contacts:
    - [PVWL, VD13, 1]
    - [PVWR, VD13, 2]
  group: PVW_VD_gap
  scale: 0.00166
- from: PDB
  to: VD
  kind: electrical
  map:
    contacts:
    - [PDB, VD13, 4]
  group: PDB_VD_gap
  scale: 0.00166
- from: PDA
  to: PDB
  kind: electrical
  map:
    contacts:
    - [PDA, PDB, 5]
  group: PDA_PDB_gap
  scale: 0.00166
- from: DA
  to: DB
  kind: electrical
  map:
    contacts:
    - [DA6, DB1, 1]
  group: DA_DB_gap
  scale: 0.00166
- {from: q, to: q_d, weight: 1, note: 'dorsal stretch = clamp(q, 0, 1)'}
- {from: q, to: q_v, weight: -1, note: 'ventral stretch = clamp(-q, 0, 1)'}
- {from: q_d, to: DB, map: previous, group: prop_DB, note: 'NCAP proprioception: a bend travels down the body'}
- {from: osc_d, to: DB, map: head, group: osc_DB, module: head_oscillators, note: starts the wave at the head}
- {from: q_v, to: VB, map: previous, group: prop_VB, note: 'NCAP proprioception: a bend travels down the body'}
- {from: osc_v, to: VB, map: head, group: osc_VB, module: head_oscillators, note: starts the wave at the head}
- {from: MD, to: torque, weight: 1}
- {from: MV, to: torque, weight: -1}
