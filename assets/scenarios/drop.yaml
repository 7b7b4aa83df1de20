# Open loop, rotors stopped: a drop from 1 m onto the ground. The legs (0.08 m below the
# centre of mass, plus the 1 mm collision margin) touch when the centre has fallen
# 0.919 m: with the linear drag k = D/m, z0 - z = (g/k) (t - (1 - exp(-k t))/k) gives
# t = 0.450 s (0.433 s without drag). Then the vehicle rests on its legs.
name: drop
duration_s: 2
initial:
  p_W_m: [0, 0, 1]
  rotor_speeds_rad_s: 0
controller:
  type: open_loop
  rotor_speeds_rad_s:
    - [0, 0, 0, 0, 0]
expectations:
  - collides_with: {name: ground, after_s: 0.445, before_s: 0.455}
  - max_tilt: 1
  - final_position: {p_W_m: [0, 0, 0.08], tolerance_m: 0.005}
