# A heavily commented catalogue for the round-trip save tests (tests/model/test_catalog_edit.py):
# a save with no edit must give these bytes back, and one edit change one line.
#
#   - comments above, beside and below entries, and blank lines between them
#   - "double", 'single' and plain quoting; 1.50, 5.0e-6 and 0.80 number formats kept
#   - keys in an order of our own, folded text, flow and block lists

name: commented        # the catalogue's name
description: >-
  Two motors and three gearboxes, invented, with every kind of comment a person keeps in a
  catalogue under version control

pds:
  # --- motors ------------------------------------------------------------------
  - id: 'M-100'              # single-quoted id
    tau_max: "2.4 N*m"       # peak torque
    tau_rated: 0.80          # N*m, printed with two decimals
    J_m: "0.27 kg*cm**2"
    omega_max: '6000 rpm'
    torque_speed:            # the S1 curve, as printed
      - ["0 rpm", "2.4 N*m"]
      - ["3000 rpm", "2.4 N*m"]   # knee
      - ["6000 rpm", "1.2 N*m"]
    frame: "60"
    price: 410               # EUR

  # a second motor, bare SI numbers
  - id: M-200
    J_m: 5.0e-5
    omega_max: 628.30
    tau_rated: 1.50
    tau_max: 4.75
    notes: >-
      A long note that folds over two lines in the file, kept as it is written, with its
      indentation and its line break.
    source: invented   # nothing real

transmissions:
  # --- gearboxes ---------------------------------------------------------------
  - id: G5
    ratio: 5
    J_t: "0.07e-4 kg*m**2"
    efficiency: "90 %"       # forward
    efficiency_reverse: 0.85 # backward
    fits: ["60", "80"]

  - id: G7
    ratio: 7.0
    J_t: 0
    efficiency: 0.9
    fits:
      - "60"

  # the last one, on its own
  - {id: G9, ratio: 9, J_t: 0, efficiency: 0.88}

# end of the catalogue: nothing below this comment
