name: scara
description: scara_two_axis along scara-trajectory.csv
source: kaplane cycle urdf cycles/examples/scara.urdf --trajectory cycles/examples/scara-trajectory.csv
  --rate 250 -o cycles/examples/scara.csv
data: scara.csv
robot: scara_two_axis
axes:
  shoulder: revolute (rad/s, rad/s^2, N m)
  elbow: revolute (rad/s, rad/s^2, N m)
model: Pinocchio RNEA + URDF damping and Coulomb friction; tau_static = gravity +
  damping + friction
