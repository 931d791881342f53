name: vertical-pick
description: Vertical pick-and-insert axis, ball screw 40 mm lead, 6 kg head, 120
  N insertion
source: kaplane cycle axis cycles/specs/vertical-pick.yaml -o cycles/vertical-pick.csv
data: vertical-pick.csv
mechanism:
  kind: ball-screw
  ratio_m_per_rad: 0.006366197723675814
  shaft_inertia: 9.0e-05
  moving_mass_or_inertia: 6.0
  lifted_mass: 6.0
  coulomb: 15.0
  viscous: 40.0
spec: cycles/specs/vertical-pick.yaml
sample_rate: 2000 Hz
model: tau = J_s alpha + r (m_a x'' + m_g g + F_c sgn x' + c x' + F_p); tau_static
  drops the inertia terms (app/mechanics/axes.py)
