# Open loop with rotors 1 and 3 (both CCW) fast and 2 and 4 stopped: the yaw torque spins
# the vehicle up until the body rate passes the 30 rad/s limit. Expect exit code 3.
name: diverge
duration_s: 10
initial:
  p_W_m: [0, 0, 5]
world:
  ground: {enabled: false}
limits:
  max_body_rate_rad_s: 30
controller:
  type: open_loop
  rotor_speeds_rad_s:
    - [0.0, 900, 0, 900, 0]
