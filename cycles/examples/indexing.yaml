# Manifest of the example cycle indexing.csv (docs/formats.md). Loading indexing.csv reads this
# file too, because it names the CSV in data:.
name: indexing table
description: 36° index in 0.2 s at up to 60 rpm, dwell to 0.5 s; table 0.45 kg*m**2, 2 N*m friction
source: written by hand for docs/formats.md (J alpha + 2 N*m sgn omega)
data: indexing.csv             # required: the CSV, relative to this file
period: "0.5 s"                # optional; longer than the CSV's span: the last interval wraps
units:                         # optional: the unit of each column that is not SI
  table.omega: rpm
  table.dtau_dpayload: "mN*m/kg"   # an extra column: converted to SI base units (N*m/kg)
operator: docs example         # any other field is kept as metadata
