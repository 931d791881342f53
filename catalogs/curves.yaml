# Servo motors with their published S1 (continuous duty) torque-speed points and thermal time
# constant, and the gearboxes their maker offers with them; figures as printed.
#
# Every number below is printed in the table its entry's `source` names. Nothing was
# interpolated, estimated, derived or read off a graph. The values were read in SI from the
# extraction named in `source` and are written here in the datasheets' units (rpm, kg*cm**2,
# min): 837.758 rad/s is written 8000 rpm, 540 s 9 min, 1.6e-5 kg*m**2 0.16 kg*cm**2.
#
# Mapping of datasheet figures to fields (the same for every entry):
#   torque_speed_continuous: the S1 curve as the table prints it, two points: the continuous
#     torque at standstill (M0, "stall" or "static" torque) at 0 rpm and the rated torque at the
#     rated speed, both for a winding rise of 100 K. The tables print no other S1 point (the rest
#     of the curve is a graph), so kaplane interpolates linearly between the two and makes no S1
#     check for a cycle whose mean speed is above the rated speed (docs/catalogs.md).
#   tau_rated: M0, the S1 curve at standstill: the RMS check (3) of the K-A plane and E8 use it,
#     and the S1 check (E3) lowers it with speed. (datasheets.yaml takes the rated torque at the
#     rated speed instead, the safe choice without a curve.)
#   tau_max: the maximum (peak) torque; omega_max: the maximum speed the table gives (for
#     Siemens 1FT2 the one with the converter); J_m: without brake; thermal_time_constant as
#     printed (of the winding for Siemens, of the motor for Rexroth, under I0 for Kollmorgen and
#     Beckhoff: each entry's comment says which).
#   frame: the frame size code of the article number, so that a gearbox's `fits` can name it.
#
# WHAT IS NOT HERE (searched for, not found in a copy that prints it as a number):
#   - A peak-torque curve (torque_speed, E3): no table read prints the speed where the maximum
#     torque starts to fall (Siemens 1FW6 torque motors print it as n_MAX,MMAX, but only the
#     definition pages of that manual were found, not its data sheets), so no entry has one.
#     Searched again (2026-12): the tables of every source above print, of the peak curve, only
#     the maximum torque and the maximum speed (Kollmorgen AKM and AKM2G, Siemens 1FT2 and 1FT7,
#     Rexroth MS2N, Beckhoff AM8000; as the same extraction holds them, the SEW CMP, Lenze MCS,
#     B&R 8LS and Mitsubishi J5 tables too, SEW adding an Mpk per inverter at each speed class,
#     not a speed where it falls). Siemens prints the corner as n_MAX,MMAX for 1FW6 torque motors and
#     v_MAX,FMAX for 1FN3 linear motors (neither a motor here; no 1FW6 data sheet found). The
#     D 32 graphs draw where Mmax falls, but only as a line (graph-read, not used). Beckhoff
#     drives take a "max. motor speed with max. torque" (AX5000 P-0-0056) from the motor's
#     electronic data sheet, which no document read prints.
#   - peak_time_limit (the drive's I2t time): printed for no motor-drive pair read.
#   - Gearboxes for the Kollmorgen, Rexroth and Beckhoff motors: no document read says which
#     gearbox the maker offers with which motor; those motors get only the direct coupling.
#   - Multi-point S1 curves of the Siemens 1FK2/1FT2 on SINAMICS S210 (5 to 12 points each) exist
#     in the same extraction, read off the vector graphs of catalogue D 32 by a script: not used,
#     because they are not printed as numbers.
#   - Earlier searches (Yaskawa Sigma-7 and Sigma-II, Mitsubishi HG-KN/HG-KR, Siemens 1FK7/1FW6,
#     WITTENSTEIN alpha premo): curves only as graphs, or no thermal time constant or maximum
#     speed printed.
#
# The direct coupling (ratio 1, no inertia, no loss) is a modelling choice, not a product.
name: curves
description: >-
  Siemens, Kollmorgen, Bosch Rexroth and Beckhoff servo motors with the S1 torque-speed points
  and thermal time constant their datasheets print, and the Siemens SP+ gearboxes offered with
  the 1FT2 (figures as printed; see the comment at the top of the file)
pds:
  - id: 1FT7044-AK7
    name: "Siemens 1FT7044-AK7 (SIMOTICS S-1FT7 compact) with its recommended Motor Module"
    J_m: "5.43e-4 kg*m**2"            # moment of inertia without brake, 5.43 x 10^-4 kg m^2
    omega_max: "9000 rpm"             # max. permissible speed (mech.); 10,100 rpm for the inverter
    tau_rated: "5 N*m"                # static torque M0 (100 K): the S1 curve at standstill
    tau_max: "15 N*m"                 # max. torque at I_max Inv (18 A) of the recommended module
    frame: "1FT7-04"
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
  - id: AKM22C
    name: "Kollmorgen AKM22C (AKM servo motor)"
    J_m: "0.16 kg*cm**2"                # rotor inertia, with resolver
    omega_max: "8000 rpm"               # max. mechanical speed
    tau_rated: "0.84 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "2.73 N*m"                 # peak torque
    voltage: "400 V"
    frame: "AKM2"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "0.84 N*m"]           # continuous (stall) torque, 100 K
      - ["8000 rpm", "0.68 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "9 min"      # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM2x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM2x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM23D
    name: "Kollmorgen AKM23D (AKM servo motor)"
    J_m: "0.22 kg*cm**2"                # rotor inertia, with resolver
    omega_max: "8000 rpm"               # max. mechanical speed
    tau_rated: "1.16 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "3.84 N*m"                 # peak torque
    voltage: "400 V"
    frame: "AKM2"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "1.16 N*m"]           # continuous (stall) torque, 100 K
      - ["8000 rpm", "0.92 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "10 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM2x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM2x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM24D
    name: "Kollmorgen AKM24D (AKM servo motor)"
    J_m: "0.27 kg*cm**2"                # rotor inertia, with resolver
    omega_max: "8000 rpm"               # max. mechanical speed
    tau_rated: "1.41 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "4.76 N*m"                 # peak torque
    voltage: "400 V"
    frame: "AKM2"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "1.41 N*m"]           # continuous (stall) torque, 100 K
      - ["8000 rpm", "1.11 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "11 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM2x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM2x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM32D
    name: "Kollmorgen AKM32D (AKM servo motor)"
    J_m: "0.59 kg*cm**2"                # rotor inertia, with resolver
    omega_max: "8000 rpm"               # max. mechanical speed
    tau_rated: "2.04 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "7.1 N*m"                  # peak torque
    voltage: "400 V"
    frame: "AKM3"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "2.04 N*m"]           # continuous (stall) torque, 100 K
      - ["5500 rpm", "1.65 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "17 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM3x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM3x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM33E
    name: "Kollmorgen AKM33E (AKM servo motor)"
    J_m: "0.85 kg*cm**2"                # rotor inertia, with resolver
    omega_max: "8000 rpm"               # max. mechanical speed
    tau_rated: "2.79 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "10 N*m"                   # peak torque
    voltage: "400 V"
    frame: "AKM3"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "2.79 N*m"]           # continuous (stall) torque, 100 K
      - ["4500 rpm", "2.34 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "20 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM3x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM3x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM42E
    name: "Kollmorgen AKM42E (AKM servo motor)"
    J_m: "1.5 kg*cm**2"                 # rotor inertia, with resolver
    omega_max: "6000 rpm"               # max. mechanical speed
    tau_rated: "3.42 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "11.3 N*m"                 # peak torque
    voltage: "400 V"
    frame: "AKM4"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "3.42 N*m"]           # continuous (stall) torque, 100 K
      - ["3500 rpm", "2.81 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "17 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM4x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM4x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM43G
    name: "Kollmorgen AKM43G (AKM servo motor)"
    J_m: "2.1 kg*cm**2"                 # rotor inertia, with resolver
    omega_max: "6000 rpm"               # max. mechanical speed
    tau_rated: "4.8 N*m"                # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "16.1 N*m"                 # peak torque
    voltage: "400 V"
    frame: "AKM4"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "4.8 N*m"]            # continuous (stall) torque, 100 K
      - ["5000 rpm", "3.01 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "20 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM4x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM4x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM52G
    name: "Kollmorgen AKM52G (AKM servo motor)"
    J_m: "6.2 kg*cm**2"                 # rotor inertia, with resolver
    omega_max: "6000 rpm"               # max. mechanical speed
    tau_rated: "8.43 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "21.4 N*m"                 # peak torque
    voltage: "400 V"
    frame: "AKM5"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "8.43 N*m"]           # continuous (stall) torque, 100 K
      - ["2500 rpm", "7.06 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "24 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM5x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM5x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: AKM53H
    name: "Kollmorgen AKM53H (AKM servo motor)"
    J_m: "9.1 kg*cm**2"                 # rotor inertia, with resolver
    omega_max: "6000 rpm"               # max. mechanical speed
    tau_rated: "11.5 N*m"               # continuous (stall) torque, 100 K: the S1 curve at 0 rpm
    tau_max: "30 N*m"                   # peak torque
    voltage: "400 V"
    frame: "AKM5"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "11.5 N*m"]           # continuous (stall) torque, 100 K
      - ["3000 rpm", "8.83 N*m"]        # rated torque at the rated speed
    thermal_time_constant: "28 min"     # thermal time constant
    notes: >-
      The id is the model up to the winding letter (AKM22C of AKM22C-ANCNDA-00); 400 Vac (560 Vdc)
      block of the guide; winding rise 100 K at 40 degC ambient, motor on the guide's standard
      heat sink, resolver feedback; brake and other feedback options derate the continuous torque
      (not applied). Drive: the guide's data were measured with Kollmorgen AKD drives; it pairs no
      drive with a motor. The S1 curve is the two points the table prints (the continuous torque
      (stall) at a winding rise of 100 K at 0 rpm, the rated torque at the rated speed); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Kollmorgen AKM Servo Motor Selection Guide KM_SG_000077 Rev F (EN, 2025), AKM5x Series Motor
      Specifications: the Performance Data and Motor Parameters tables of the AKM5x frame (the
      AKM1x to AKM8x tables are printed pages 16 to 51),
      https://www.kollmorgen.com/sites/default/files/2025-04/AKM-KM_SG_000077_RevF_EN_0.pdf ;
      figures read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/kollmorgen/motors_akm.csv and its
      .meta.toml, commit 174bc0035d19), not from the PDF itself
  - id: 1FT2103-4AH
    name: "Siemens 1FT2103-4AH (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "0.139 kg*cm**2"               # inertia without brake
    omega_max: "8000 rpm"               # max. speed with the converter
    tau_rated: "1.27 N*m"               # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "4.05 N*m"                 # maximum torque M_max
    frame: "1FT2-03"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "1.27 N*m"]           # static torque M0 (100 K)
      - ["4500 rpm", "1.01 N*m"]        # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "21 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2103-4AH,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2104-5AF
    name: "Siemens 1FT2104-5AF (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "0.56 kg*cm**2"                # inertia without brake
    omega_max: "6700 rpm"               # max. speed with the converter
    tau_rated: "2.4 N*m"                # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "7.5 N*m"                  # maximum torque M_max
    frame: "1FT2-04"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "2.4 N*m"]            # static torque M0 (100 K)
      - ["3000 rpm", "2.4 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "35 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2104-5AF,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2104-5AK
    name: "Siemens 1FT2104-5AK (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "0.56 kg*cm**2"                # inertia without brake
    omega_max: "8000 rpm"               # max. speed with the converter
    tau_rated: "2.4 N*m"                # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "7.6 N*m"                  # maximum torque M_max
    frame: "1FT2-04"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "2.4 N*m"]            # static torque M0 (100 K)
      - ["6000 rpm", "1.7 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "35 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2104-5AK,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2104-6AF
    name: "Siemens 1FT2104-6AF (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "0.76 kg*cm**2"                # inertia without brake
    omega_max: "7200 rpm"               # max. speed with the converter
    tau_rated: "3.2 N*m"                # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "10 N*m"                   # maximum torque M_max
    frame: "1FT2-04"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "3.2 N*m"]            # static torque M0 (100 K)
      - ["3000 rpm", "3.2 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "38 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2104-6AF,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2105-4AF
    name: "Siemens 1FT2105-4AF (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "1.71 kg*cm**2"                # inertia without brake
    omega_max: "7400 rpm"               # max. speed with the converter
    tau_rated: "5 N*m"                  # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "15 N*m"                   # maximum torque M_max
    frame: "1FT2-05"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "5 N*m"]              # static torque M0 (100 K)
      - ["3000 rpm", "4.6 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "37 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2105-4AF,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2105-6AF
    name: "Siemens 1FT2105-6AF (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "2.65 kg*cm**2"                # inertia without brake
    omega_max: "6600 rpm"               # max. speed with the converter
    tau_rated: "8 N*m"                  # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "24 N*m"                   # maximum torque M_max
    frame: "1FT2-05"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "8 N*m"]              # static torque M0 (100 K)
      - ["3000 rpm", "6.6 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "40 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2105-6AF,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2203-4AK
    name: "Siemens 1FT2203-4AK (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "0.35 kg*cm**2"                # inertia without brake
    omega_max: "8000 rpm"               # max. speed with the converter
    tau_rated: "1.27 N*m"               # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "3.75 N*m"                 # maximum torque M_max
    frame: "1FT2-03"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "1.27 N*m"]           # static torque M0 (100 K)
      - ["6000 rpm", "0.68 N*m"]        # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "28 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2203-4AK,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2204-5AK
    name: "Siemens 1FT2204-5AK (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "1.23 kg*cm**2"                # inertia without brake
    omega_max: "8000 rpm"               # max. speed with the converter
    tau_rated: "2.4 N*m"                # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "7.1 N*m"                  # maximum torque M_max
    frame: "1FT2-04"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "2.4 N*m"]            # static torque M0 (100 K)
      - ["6000 rpm", "0.9 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "29 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2204-5AK,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: 1FT2205-4AF
    name: "Siemens 1FT2205-4AF (SIMOTICS S-1FT2 on SINAMICS S120)"
    J_m: "5.1 kg*cm**2"                 # inertia without brake
    omega_max: "6200 rpm"               # max. speed with the converter
    tau_rated: "6 N*m"                  # static torque M0 (100 K): the S1 curve at 0 rpm
    tau_max: "18 N*m"                   # maximum torque M_max
    frame: "1FT2-05"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "6 N*m"]              # static torque M0 (100 K)
      - ["3000 rpm", "4.6 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "31 min"     # thermal time constant, winding
    notes: >-
      The id is the article number up to the speed letter; line voltage 380 ... 480 V 3 AC (S120);
      currents RMS; winding rise 100 K. Drive: SINAMICS S120 Motor Module (the manual recommends
      one per motor; not read here). The S1 curve is the two points the table prints (the static
      torque M0 (100 K) at 0 rpm, the rated torque M_N (100 K) at the rated speed n_N); kaplane
      interpolates linearly between them and makes no S1 check above the rated speed. No point of
      the peak-torque curve besides the maximum torque is printed, so there is no torque_speed.
      The frame is the size code of the article number, for the gearboxes' fits.
    source: >-
      Siemens 1FT2 synchronous motors for SINAMICS S120, Configuration Manual 02/2022,
      A5E50645584B AC, chapter "Data sheets and characteristics", the data sheet of 1FT2205-4AF,
      https://cache.industry.siemens.com/dl/files/387/109794387/att_1102452/v1/1FT2_S120_config_man_0222_en-US.pdf
      ; figures read from the extraction of these data sheets in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/siemens/motors_1ft2_s120.csv and
      its .meta.toml, commit 7cf547a4fbe8), not from the PDF itself
  - id: MS2N03-B0BYN
    name: "Bosch Rexroth MS2N03-B0BYN (MS2N synchronous servo motor)"
    J_m: "0.23 kg*cm**2"                # rotor inertia without brake
    omega_max: "9000 rpm"               # max. speed (electr./mech.)
    tau_rated: "0.9 N*m"                # M0 at standstill (100 K): the S1 curve at 0 rpm
    tau_max: "3.46 N*m"                 # M_max (100 K, warm)
    voltage: "400 V"
    frame: "MS2N03"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "0.9 N*m"]            # M0 at standstill (100 K)
      - ["6470 rpm", "0.54 N*m"]        # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "11.3 min"   # thermal time constant, motor
    notes: >-
      The id is the type code up to the cooling letter; self-cooled (N); rated data for ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (uncontrolled DC bus); temperature rise 100 K. Drive: ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (the manual pairs no drive device). The S1 curve is the two
      points the table prints (the continuous torque at standstill M0 (100 K) at 0 rpm, the rated
      torque M_N (100 K) at the rated speed n_N); kaplane interpolates linearly between them and
      makes no S1 check above the rated speed. No point of the peak-torque curve besides the
      maximum torque is printed, so there is no torque_speed. The frame is the size code of the
      article number, for the gearboxes' fits.
    source: >-
      Bosch Rexroth MS2N Synchronous Servo Motors, project planning manual R911347583
      (DOK-MOTOR*-MS2N*******-PR11-EN-P, edition 11, 2026-03), chapter 6 "Technical data", the
      table of MS2N03-B0BYN (one table per motor, pages 76 to 337),
      https://www.boschrexroth.com/media/df1540c6-849e-4d7f-a609-6916c08eb78c ; figures read from
      the extraction of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/rexroth/motors_ms2n.csv and its .meta.toml, commit fa845870c343), not from the PDF
      itself
  - id: MS2N04-C0BNN
    name: "Bosch Rexroth MS2N04-C0BNN (MS2N synchronous servo motor)"
    J_m: "1.1 kg*cm**2"                 # rotor inertia without brake
    omega_max: "6000 rpm"               # max. speed (electr./mech.)
    tau_rated: "3.5 N*m"                # M0 at standstill (100 K): the S1 curve at 0 rpm
    tau_max: "12 N*m"                   # M_max (100 K, warm)
    voltage: "400 V"
    frame: "MS2N04"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "3.5 N*m"]            # M0 at standstill (100 K)
      - ["3230 rpm", "2.39 N*m"]        # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "16 min"     # thermal time constant, motor
    notes: >-
      The id is the type code up to the cooling letter; self-cooled (N); rated data for ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (uncontrolled DC bus); temperature rise 100 K. Drive: ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (the manual pairs no drive device). The S1 curve is the two
      points the table prints (the continuous torque at standstill M0 (100 K) at 0 rpm, the rated
      torque M_N (100 K) at the rated speed n_N); kaplane interpolates linearly between them and
      makes no S1 check above the rated speed. No point of the peak-torque curve besides the
      maximum torque is printed, so there is no torque_speed. The frame is the size code of the
      article number, for the gearboxes' fits.
    source: >-
      Bosch Rexroth MS2N Synchronous Servo Motors, project planning manual R911347583
      (DOK-MOTOR*-MS2N*******-PR11-EN-P, edition 11, 2026-03), chapter 6 "Technical data", the
      table of MS2N04-C0BNN (one table per motor, pages 76 to 337),
      https://www.boschrexroth.com/media/df1540c6-849e-4d7f-a609-6916c08eb78c ; figures read from
      the extraction of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/rexroth/motors_ms2n.csv and its .meta.toml, commit fa845870c343), not from the PDF
      itself
  - id: MS2N05-C0BNN
    name: "Bosch Rexroth MS2N05-C0BNN (MS2N synchronous servo motor)"
    J_m: "2.9 kg*cm**2"                 # rotor inertia without brake
    omega_max: "6000 rpm"               # max. speed (electr./mech.)
    tau_rated: "7.15 N*m"               # M0 at standstill (100 K): the S1 curve at 0 rpm
    tau_max: "20.8 N*m"                 # M_max (100 K, warm)
    voltage: "400 V"
    frame: "MS2N05"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "7.15 N*m"]           # M0 at standstill (100 K)
      - ["2990 rpm", "5.45 N*m"]        # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "16 min"     # thermal time constant, motor
    notes: >-
      The id is the type code up to the cooling letter; self-cooled (N); rated data for ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (uncontrolled DC bus); temperature rise 100 K. Drive: ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (the manual pairs no drive device). The S1 curve is the two
      points the table prints (the continuous torque at standstill M0 (100 K) at 0 rpm, the rated
      torque M_N (100 K) at the rated speed n_N); kaplane interpolates linearly between them and
      makes no S1 check above the rated speed. No point of the peak-torque curve besides the
      maximum torque is printed, so there is no torque_speed. The frame is the size code of the
      article number, for the gearboxes' fits.
    source: >-
      Bosch Rexroth MS2N Synchronous Servo Motors, project planning manual R911347583
      (DOK-MOTOR*-MS2N*******-PR11-EN-P, edition 11, 2026-03), chapter 6 "Technical data", the
      table of MS2N05-C0BNN (one table per motor, pages 76 to 337),
      https://www.boschrexroth.com/media/df1540c6-849e-4d7f-a609-6916c08eb78c ; figures read from
      the extraction of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/rexroth/motors_ms2n.csv and its .meta.toml, commit fa845870c343), not from the PDF
      itself
  - id: MS2N06-D0BNN
    name: "Bosch Rexroth MS2N06-D0BNN (MS2N synchronous servo motor)"
    J_m: "6.5 kg*cm**2"                 # rotor inertia without brake
    omega_max: "6000 rpm"               # max. speed (electr./mech.)
    tau_rated: "11.9 N*m"               # M0 at standstill (100 K): the S1 curve at 0 rpm
    tau_max: "32 N*m"                   # M_max (100 K, warm)
    voltage: "400 V"
    frame: "MS2N06"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "11.9 N*m"]           # M0 at standstill (100 K)
      - ["2960 rpm", "8.5 N*m"]         # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "17.4 min"   # thermal time constant, motor
    notes: >-
      The id is the type code up to the cooling letter; self-cooled (N); rated data for ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (uncontrolled DC bus); temperature rise 100 K. Drive: ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (the manual pairs no drive device). The S1 curve is the two
      points the table prints (the continuous torque at standstill M0 (100 K) at 0 rpm, the rated
      torque M_N (100 K) at the rated speed n_N); kaplane interpolates linearly between them and
      makes no S1 check above the rated speed. No point of the peak-torque curve besides the
      maximum torque is printed, so there is no torque_speed. The frame is the size code of the
      article number, for the gearboxes' fits.
    source: >-
      Bosch Rexroth MS2N Synchronous Servo Motors, project planning manual R911347583
      (DOK-MOTOR*-MS2N*******-PR11-EN-P, edition 11, 2026-03), chapter 6 "Technical data", the
      table of MS2N06-D0BNN (one table per motor, pages 76 to 337),
      https://www.boschrexroth.com/media/df1540c6-849e-4d7f-a609-6916c08eb78c ; figures read from
      the extraction of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/rexroth/motors_ms2n.csv and its .meta.toml, commit fa845870c343), not from the PDF
      itself
  - id: MS2N07-C0BNN
    name: "Bosch Rexroth MS2N07-C0BNN (MS2N synchronous servo motor)"
    J_m: "12 kg*cm**2"                  # rotor inertia without brake
    omega_max: "6000 rpm"               # max. speed (electr./mech.)
    tau_rated: "16 N*m"                 # M0 at standstill (100 K): the S1 curve at 0 rpm
    tau_max: "35.7 N*m"                 # M_max (100 K, warm)
    voltage: "400 V"
    frame: "MS2N07"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "16 N*m"]             # M0 at standstill (100 K)
      - ["2650 rpm", "12.65 N*m"]       # rated torque M_N (100 K) at the rated speed n_N
    thermal_time_constant: "14.8 min"   # thermal time constant, motor
    notes: >-
      The id is the type code up to the cooling letter; self-cooled (N); rated data for ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (uncontrolled DC bus); temperature rise 100 K. Drive: ctrlX
      DRIVE / IndraDrive at 3 AC 400 V (the manual pairs no drive device). The S1 curve is the two
      points the table prints (the continuous torque at standstill M0 (100 K) at 0 rpm, the rated
      torque M_N (100 K) at the rated speed n_N); kaplane interpolates linearly between them and
      makes no S1 check above the rated speed. No point of the peak-torque curve besides the
      maximum torque is printed, so there is no torque_speed. The frame is the size code of the
      article number, for the gearboxes' fits.
    source: >-
      Bosch Rexroth MS2N Synchronous Servo Motors, project planning manual R911347583
      (DOK-MOTOR*-MS2N*******-PR11-EN-P, edition 11, 2026-03), chapter 6 "Technical data", the
      table of MS2N07-C0BNN (one table per motor, pages 76 to 337),
      https://www.boschrexroth.com/media/df1540c6-849e-4d7f-a609-6916c08eb78c ; figures read from
      the extraction of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/rexroth/motors_ms2n.csv and its .meta.toml, commit fa845870c343), not from the PDF
      itself
  - id: AM8021-0D
    name: "Beckhoff AM8021-0D (AM8000 synchronous servomotor)"
    J_m: "0.14 kg*cm**2"                # inertia without brake
    omega_max: "12000 rpm"              # max. mechanical speed N_max
    tau_rated: "0.5 N*m"                # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "2.67 N*m"                 # peak torque M0max
    voltage: "400 V"
    frame: "AM802"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "0.5 N*m"]            # standstill torque M0
      - ["9000 rpm", "0.5 N*m"]         # rated torque M_n at the rated speed n_n
    thermal_time_constant: "10 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM802x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
  - id: AM8022-0D
    name: "Beckhoff AM8022-0D (AM8000 synchronous servomotor)"
    J_m: "0.26 kg*cm**2"                # inertia without brake
    omega_max: "12000 rpm"              # max. mechanical speed N_max
    tau_rated: "0.8 N*m"                # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "4.18 N*m"                 # peak torque M0max
    voltage: "400 V"
    frame: "AM802"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "0.8 N*m"]            # standstill torque M0
      - ["8000 rpm", "0.7 N*m"]         # rated torque M_n at the rated speed n_n
    thermal_time_constant: "13 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM802x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
  - id: AM8031-0D
    name: "Beckhoff AM8031-0D (AM8000 synchronous servomotor)"
    J_m: "0.47 kg*cm**2"                # inertia without brake
    omega_max: "10000 rpm"              # max. mechanical speed N_max
    tau_rated: "1.38 N*m"               # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "6.07 N*m"                 # peak torque M0max
    voltage: "400 V"
    frame: "AM803"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "1.38 N*m"]           # standstill torque M0
      - ["6000 rpm", "1.33 N*m"]        # rated torque M_n at the rated speed n_n
    thermal_time_constant: "24 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM803x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
  - id: AM8032-0E
    name: "Beckhoff AM8032-0E (AM8000 synchronous servomotor)"
    J_m: "0.85 kg*cm**2"                # inertia without brake
    omega_max: "10000 rpm"              # max. mechanical speed N_max
    tau_rated: "2.37 N*m"               # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "11.66 N*m"                # peak torque M0max
    voltage: "400 V"
    frame: "AM803"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "2.37 N*m"]           # standstill torque M0
      - ["6000 rpm", "2.2 N*m"]         # rated torque M_n at the rated speed n_n
    thermal_time_constant: "26 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM803x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
  - id: AM8042-0F
    name: "Beckhoff AM8042-0F (AM8000 synchronous servomotor)"
    J_m: "1.98 kg*cm**2"                # inertia without brake
    omega_max: "9000 rpm"               # max. mechanical speed N_max
    tau_rated: "4.1 N*m"                # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "18.9 N*m"                 # peak torque M0max
    voltage: "400 V"
    frame: "AM804"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "4.1 N*m"]            # standstill torque M0
      - ["5000 rpm", "3.7 N*m"]         # rated torque M_n at the rated speed n_n
    thermal_time_constant: "33 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM804x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
  - id: AM8043-0H
    name: "Beckhoff AM8043-0H (AM8000 synchronous servomotor)"
    J_m: "2.87 kg*cm**2"                # inertia without brake
    omega_max: "9000 rpm"               # max. mechanical speed N_max
    tau_rated: "5.65 N*m"               # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "29.25 N*m"                # peak torque M0max
    voltage: "400 V"
    frame: "AM804"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "5.65 N*m"]           # standstill torque M0
      - ["5000 rpm", "4.9 N*m"]         # rated torque M_n at the rated speed n_n
    thermal_time_constant: "36 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM804x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
  - id: AM8051-0E
    name: "Beckhoff AM8051-0E (AM8000 synchronous servomotor)"
    J_m: "2.25 kg*cm**2"                # inertia without brake
    omega_max: "9000 rpm"               # max. mechanical speed N_max
    tau_rated: "4.8 N*m"                # standstill torque M0: the S1 curve at 0 rpm
    tau_max: "17.74 N*m"                # peak torque M0max
    voltage: "400 V"
    frame: "AM805"
    torque_speed_continuous:            # the S1 curve's printed points
      - ["0 rpm", "4.8 N*m"]            # standstill torque M0
      - ["2500 rpm", "4.6 N*m"]         # rated torque M_n at the rated speed n_n
    thermal_time_constant: "31 min"     # thermal time constant t_TH
    notes: >-
      The id stands for every AM80tu-wxyz of that winding (shaft digit w written 0); rated values
      for a supply of U_N = 400 V; 40 degC ambient, 100 K winding overtemperature, tolerance +/-
      10 %. Drive: AX5000 / AX8000 servo drive (the document pairs no drive with a motor). The S1
      curve is the two points the table prints (the standstill torque M0 at 0 rpm, the rated
      torque M_n at the rated speed n_n); kaplane interpolates linearly between them and makes no
      S1 check above the rated speed. No point of the peak-torque curve besides the maximum torque
      is printed, so there is no torque_speed. The frame is the size code of the article number,
      for the gearboxes' fits.
    source: >-
      Beckhoff AM8000 and AM8500 Synchronous Servomotors, operating instructions version 4.9.1
      (2023-09), chapter 4 "Technical data", tables "Electrical data" and "Mechanical data" of the
      AM805x (sections 4.4 to 4.9, pages 33 to 77),
      https://download.beckhoff.com/download/document/motion/am8000_am8500_ba_en.pdf ; figures
      read from the extraction of these tables in
      https://github.com/Sparkz400/KinematicsSimulation (catalog/beckhoff/motors_am8000.csv and
      its .meta.toml, commit fa845870c343), not from the PDF itself
transmissions:
  - id: direct
    name: direct coupling (no gearbox)
    ratio: 1
    J_t: 0
    efficiency: 1
    notes: a modelling choice so that the catalogue is complete, not a product
  - id: SP100-2-i16-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 16, for 1FT2 frame 03"
    ratio: 16
    J_t: "0.64 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "232 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "232 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i20-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 20, for 1FT2 frame 03"
    ratio: 20
    J_t: "0.54 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "232 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "232 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i25-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 25, for 1FT2 frame 03"
    ratio: 25
    J_t: "0.52 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "290 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read. As printed, the rated torque (290 N*m) is
      above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i28-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 28, for 1FT2 frame 03"
    ratio: 28
    J_t: "0.43 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "232 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "232 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i35-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 35, for 1FT2 frame 03"
    ratio: 35
    J_t: "0.43 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "290 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read. As printed, the rated torque (290 N*m) is
      above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i40-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 40, for 1FT2 frame 03"
    ratio: 40
    J_t: "0.38 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "232 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "232 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i50-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 50, for 1FT2 frame 03"
    ratio: 50
    J_t: "0.38 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "290 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read. As printed, the rated torque (290 N*m) is
      above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i70-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 70, for 1FT2 frame 03"
    ratio: 70
    J_t: "0.37 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "181 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "181 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i100-03
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 100, for 1FT2 frame 03"
    ratio: 100
    J_t: "0.37 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "193 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "193 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-03"]
    notes: >-
      The manual's motor-frame column 03; Siemens offers the SP+ with 1FT2 motors only ("Coaxial
      precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of that
      column; the copy read does not say whether every 1FT2 of a frame size takes it. No reverse
      efficiency and no input speed limit were read.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i16-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 16, for 1FT2 frame 04 and 05"
    ratio: 16
    J_t: "0.81 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i20-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 20, for 1FT2 frame 04 and 05"
    ratio: 20
    J_t: "0.7 kg*cm**2"                 # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i25-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 25, for 1FT2 frame 04 and 05"
    ratio: 25
    J_t: "0.68 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i28-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 28, for 1FT2 frame 04 and 05"
    ratio: 28
    J_t: "0.6 kg*cm**2"                 # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i35-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 35, for 1FT2 frame 04 and 05"
    ratio: 35
    J_t: "0.59 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i40-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 40, for 1FT2 frame 04 and 05"
    ratio: 40
    J_t: "0.55 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i50-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 50, for 1FT2 frame 04 and 05"
    ratio: 50
    J_t: "0.54 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i70-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 70, for 1FT2 frame 04 and 05"
    ratio: 70
    J_t: "0.54 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "278 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "347 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (347
      N*m) is above the maximum torque (278 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
  - id: SP100-2-i100-04-05
    name: "Siemens SP+ SP100 2-stage planetary gearbox, i = 100, for 1FT2 frame 04 and 05"
    ratio: 100
    J_t: "0.54 kg*cm**2"                # moment of inertia at the input
    efficiency: 0.94                    # at full load, two stages
    T2max: "207 N*m"                    # maximum output torque, for at most 30,000 output revs
    T2N: "259 N*m"                      # rated output torque, standard lubrication
    fits: ["1FT2-04", "1FT2-05"]
    notes: >-
      The manual's motor-frame column 04 and 05; Siemens offers the SP+ with 1FT2 motors only
      ("Coaxial precision gearbox only for 1FT2", chapter 3.1). fits names the 1FT2 frame sizes of
      that column; the copy read does not say whether every 1FT2 of a frame size takes it. No
      reverse efficiency and no input speed limit were read. As printed, the rated torque (259
      N*m) is above the maximum torque (207 N*m); both are kept.
    source: >-
      Siemens Planetary gearboxes for 1FK2 and 1FT2 servomotors, Equipment Manual 04/2025,
      A5E54515894B AA, chapter 6.5 (SP+ precision planetary gearboxes by WITTENSTEIN alpha): rated
      torque Table 6-61, maximum torque chapter 6.5.2, efficiency Table 6-66, inertia Tables 6-70
      (pages 140 to 148), https://docs.rs-online.com/f6f5/A700000014746827.pdf ; figures read from
      the transcription of these tables in https://github.com/Sparkz400/KinematicsSimulation
      (catalog/siemens/gearbox_sp.csv and its .meta.toml, commit 1cd0a4e31779), not from the PDF
      itself
