# The paper's PD hovering at 2 m loses rotor 3 (its motor stops) at 3 s. The PD's
# attitude loops need four rotors: with rotor 3 spinning down the pitch torque
# l k (w3^2 - w1^2) can only be negative and the yaw torque has lost a CCW rotor. The
# vehicle rolls and pitches over, spins up in yaw, strikes the ground with rotor 3 at
# 3.79 s from 2 m, and bounces back up spinning: what a controller that knows nothing of
# faults does (docs/faults.md).
name: rotor_out_hover_pd
duration_s: 6
initial:
  p_W_m: [0, 0, 2]
controller:
  type: pd
reference:
  type: axes
  x: 0
  y: 0
  z: 2
  psi: 0
faults:
  - kind: rotor_stop
    rotor: 3
    at_s: 3
expectations:
  - min_altitude: {min_m: 1.98, before_s: 3}
  - max_tilt: {max_deg: 1, before_s: 3}
  - collides_with: {name: ground, after_s: 3}
