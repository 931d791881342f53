# A vertical pick-and-insert axis: high-lead ball screw (lead 40 mm) carrying a 6 kg gripper head
# (a high lead keeps the screw slow and asks for a planetary stage of ratio 3 or 4 on a small servo motor).
# It goes down 150 mm, presses a part in against 120 N for 0.10 s, comes back up and waits.
# Regenerate the cycle: kaplane cycle axis cycles/specs/vertical-pick.yaml -o cycles/vertical-pick.csv
name: vertical-pick
description: Vertical pick-and-insert axis, ball screw 40 mm lead, 6 kg head, 120 N insertion
axis: z
mechanism:
  kind: ball-screw
  orientation: vertical
  lead: "40 mm"
  moving_mass: "6 kg"
  shaft_inertia: "0.9 kg*cm**2"     # screw 20x40, 0.6 m (0.74 kg*cm**2), plus coupling
  coulomb: "15 N"                   # guides and seals
  viscous: "40 N*s/m"
motion:
  - {move: "-150 mm", time: "0.25 s", law: s-curve, accel_fraction: 0.3, jerk_fraction: 0.3}
  - {dwell: "0.10 s"}
  - {move: "150 mm", time: "0.25 s", law: s-curve, accel_fraction: 0.3, jerk_fraction: 0.3}
  - {dwell: "0.40 s"}
process:
  - {from: "0.25 s", to: "0.35 s", force: "-120 N"}   # the part pushes back up while pressed in
sample_rate: "2 kHz"
