# Column mapping of export.csv onto a cycle (docs/formats.md), for
#   kaplane cycle import cycles/examples/export.csv --map cycles/examples/export-map.yaml -o CSV
# Each target is {column: source header, unit: its unit (default SI), scale: a factor (default 1)}
# or just the source header when the column is already SI.
time: {column: "Time [ms]", unit: ms}     # required; shifted to start at 0
period: "0.5 s"                           # optional; default the span of the samples
resample: "5 ms"                          # optional: a uniform grid, as a step or a rate in Hz (200)
axes:
  table:                                  # the axis name (no dots)
    omega: {column: "Table speed [rpm]", unit: rpm}
    tau: {column: "Drive torque [Nm]", unit: "N*m", scale: -1}   # "Nm" would be nanometres
    # alpha: ...  optional; derived from omega when absent (noted in the manifest)
