# The example catalogue of docs/formats.md: every field a catalogue may hold, in several unit
# spellings. The figures are ILLUSTRATIVE, chosen for the examples in cycles/examples/ (the SCARA
# and the indexing table size with feasible pairs), not read from any datasheet: for real
# figures see catalogs/datasheets.yaml and catalogs/curves.yaml.
#   kaplane size --cycle cycles/examples/scara.yaml --catalog catalogs/examples/catalog.yaml
name: example
description: three illustrative servo motors with their drives and four gearboxes, every field used
pds:
  - id: M400
    name: "400 W motor, 60 mm flange"
    J_m: "0.49 kg*cm**2"            # rotor inertia (an inertia unit, or a bare number in kg*m**2)
    omega_max: "6000 rpm"           # maximum speed of motor and drive
    tau_rated: "1.27 N*m"           # rated (continuous, RMS) torque
    tau_max: "4.46 N*m"             # peak torque of motor with drive, at least tau_rated
    voltage: "230 V"
    frame: "60"                     # matched against a transmission's fits
    torque_speed:                   # E3: the peak torque the PDS gives at each speed
      - ["0 rpm", "4.46 N*m"]
      - ["3500 rpm", "4.46 N*m"]    # the corner: above it the peak torque falls
      - ["6000 rpm", "2.0 N*m"]
    torque_speed_continuous:        # the S1 (continuous duty) curve, recorded with the peak one
      - ["0 rpm", "1.4 N*m"]        # standstill torque
      - ["3000 rpm", "1.27 N*m"]    # the rated point
      - ["6000 rpm", "1.0 N*m"]
    thermal_time_constant: "18 min" # E8: the winding's heating time constant
    peak_time_limit: "3 s"          # E8: how long the drive gives tau_max (its I²t limit)
    price: 380
    notes: illustrative figures
    source: "illustrative figures for docs/formats.md, not a datasheet"
  - id: M750
    name: "750 W motor, 80 mm flange"
    J_m: 1.6e-4                     # bare numbers are SI: kg*m**2
    omega_max: "100 rev/s"
    tau_rated: "2390 mN*m"
    tau_max: "8.36 N*m"
    voltage: "230 V"
    frame: "80"
    torque_speed: [["0 rpm", "8.36 N*m"], ["3000 rpm", "8.36 N*m"], ["6000 rpm", "3.5 N*m"]]
    thermal_time_constant: "25 min"
    peak_time_limit: "3 s"
    price: 520
    source: "illustrative figures for docs/formats.md, not a datasheet"
  - id: M200                        # only the required fields
    J_m: "0.26 kg*cm**2"
    omega_max: 628.3                # rad/s
    tau_rated: 0.64                 # N*m
    tau_max: 2.23
transmissions:
  - id: P10
    name: "planetary i=10, 60 mm"
    ratio: 10                       # i_t: motor speed = i_t x load speed
    J_t: "0.12 kg*cm**2"            # inertia at the input (motor side)
    efficiency: "95 %"              # while the motor drives the load
    efficiency_reverse: "92 %"      # while the load drives the motor (default: efficiency)
    fits: ["60", "80"]              # motor frames it mates with (absent: every motor)
    T2max: "60 N*m"                 # E4: peak (acceleration) output torque
    T2N: "30 N*m"                   # E4: nominal (mean) output torque
    n1max: "6000 rpm"               # E4: peak input speed
    n1N: "3000 rpm"                 # E4: nominal (mean) input speed
    price: 290
    notes: one stage
    source: "illustrative figures for docs/formats.md, not a datasheet"
  - id: P20
    name: "planetary i=20, 60 mm"
    ratio: 20
    J_t: "0.10 kg*cm**2"
    efficiency: 0.93
    efficiency_reverse: 0.9
    fits: "60"                      # one frame may be written without the list
    T2max: "80 N*m"
    T2N: "40 N*m"
    n1max: "6000 rpm"
    n1N: "3000 rpm"
    price: 330
    source: "illustrative figures for docs/formats.md, not a datasheet"
  - id: P40
    ratio: 40
    J_t: "0.09 kg*cm**2"
    efficiency: 0.9
    T2max: "80 N*m"
    n1max: "6000 rpm"
    source: "illustrative figures for docs/formats.md, not a datasheet"
  - id: B3                          # only the required fields: a belt stage
    ratio: 3
    J_t: 3.0e-5
    efficiency: 0.9
