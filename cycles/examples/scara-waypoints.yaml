# Waypoints of the example SCARA (scara.urdf), for
#   kaplane cycle urdf cycles/examples/scara.urdf --waypoints cycles/examples/scara-waypoints.yaml -o CSV
# A pick, a place and a wait position; each move stops at its waypoint (interpolation: rest).
units: deg                  # rad (default) or deg, for every joint (prismatic joints: rad, i.e. m)
interpolation: rest         # rest: 3-4-5 moves stopping at each waypoint; spline (default): through them
joints: [shoulder, elbow]   # the order of q below (default: the URDF's joint order)
waypoints:
  - {q: [-40, 70], time: "0.35 s"}   # pick; time = the move to the next waypoint
  - {q: [40, -70], time: "0.30 s"}   # place
  - {q: [0, 90], time: "0.25 s"}     # wait; the last move closes the loop back to the first
