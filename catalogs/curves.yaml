# Servo motors with a published torque-speed curve and thermal time constant, figures as printed.
# Every number below was read from the table its entry's `source` names. Nothing was
# interpolated, estimated or derived, and a curve point that could not be read is left out.
#
# WHAT IS HERE: one motor. Its table prints the S1 curve's two ends and the thermal time
# constant. It prints no point where the peak torque starts to fall, so `torque_speed` (E3) is
# absent, and so is `peak_time_limit` (no I²t time is printed).
#
# WHAT IS MISSING (searched for in the stored copies of vendors' documentation, not found):
#   - Yaskawa Sigma-7 (SGM7J/SGM7A/SGM7G) and Sigma-II SGMSH: the torque-motor speed
#     characteristics are printed only as graphs (the text copies keep the axis ticks, not the
#     curves), and no thermal time constant is printed.
#   - Mitsubishi HG-KN/HG-KR: the specification tables give rated and maximum torque, rated and
#     maximum speed, but no curve points and no thermal time constant.
#   - Siemens 1FK7, 1FK2, 1FW6: only the definition pages of the configuration manuals were found
#     (1FW6 defines n_MAX,MMAX, the speed up to which M_MAX is available: the figure E3 needs),
#     not the data sheets that print them.
#   - Kollmorgen AKM, Beckhoff AM8000 (infosys data pages), Bosch Rexroth MSK/MKE, Allen-Bradley
#     MP: only term definitions and tables of contents were found.
#   - WITTENSTEIN alpha premo 320 V (operating manual, Tbl-16) prints thermal time constants
#     (12.0 to 33.2 min), maximum and stall torques, no-load speeds and inertias for six stators,
#     but no maximum permissible speed, so no entry can be made without an estimate.
#   - No gearbox is documented as offered with the motor below, so the only transmission is a
#     direct coupling (ratio 1, no inertia, no loss): a modelling choice, not a product.
name: curves
description: >-
  Servo motors with their published S1 torque-speed curve and thermal time constant (figures as
  printed); one motor found so far, see the comment at the top of the file
pds:
  - id: 1FT7044-AK7
    name: "Siemens 1FT7044-AK7 (SIMOTICS S-1FT7 compact) with its recommended Motor Module"
    J_m: "5.43e-4 kg*m**2"            # moment of inertia without brake, 5.43 x 10^-4 kg m^2
    omega_max: "9000 rpm"             # max. permissible speed (mech.); 10,100 rpm for the inverter
    tau_rated: "2 N*m"                # rated torque (100 K) at the rated speed of 6,000 rpm
    tau_max: "15 N*m"                 # max. torque at I_max Inv (18 A) of the recommended module
    torque_speed_continuous:          # the S1 (100 K) curve's printed ends
      - ["0 rpm", "5 N*m"]            # static torque M0 (100 K), "for an unlimited time when n = 0"
      - ["6000 rpm", "2 N*m"]         # rated torque M_r (100 K) at the rated speed n_r
    thermal_time_constant: "35 min"   # thermal time constant T_th
    notes: >-
      Static torque (60 K) 4.4 N*m; max. torque of the motor alone 23 N*m at I_max 30 A; the
      recommended Motor Module (printed "6SL112-TE21-0AA" in the copy) gives 9 A rated and 18 A maximum, hence tau_max
      15 N*m; torque constant 0.88 N*m/A (100 K); optimum speed 4,500 rpm at 1.41 kW (the copy does
      not say that point is on the S1 curve, so it is not one of the curve's points). No curve of
      the peak torque against speed is printed in the table.
    source: >-
      Siemens SINAMICS S120 1FT7 Synchronous Motors Configuration Manual (PFT7S) 01/2009,
      6SN1197-0AD13-0BP2, Table 4-8 1FT7044-AK7 (p. 90); copy read at
      https://www.easymanua.ls/siemens/1ft7/manual/704590?p=90 ; terms (static torque, thermal
      time constant) defined on p. 244 of the same manual
transmissions:
  - id: direct
    name: direct coupling (no gearbox)
    ratio: 1
    J_t: 0
    efficiency: 1
    notes: a modelling choice so that the catalogue is complete, not a product
