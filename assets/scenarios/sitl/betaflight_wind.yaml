# Betaflight's SITL in a steady 4 m/s wind along x (docs/sitl.md): armed at 8 s as in
# betaflight_takeoff_hover_land, the pilot climbs, then holds the vehicle against the wind
# with the pitch stick, leans 2 deg further to fly home against it (14.5 to 16.5 s), and holds
# there. Angle mode holds the tilt the stick
# asks for (30 deg at full), not a position: the drag's balance, tan(theta) = D v / (m g)
# = 0.25 * 4 / (0.468 * 9.81), asks for 12.3 deg, 0.41 of full (1295 us), and the
# thrust's vertical share for 1627 us of throttle instead of 1620. The vehicle is yawed
# -45 deg so that the flight controller's nose (45 deg left of quadsim's x_B on the "+"
# airframe, docs/sitl.md) faces +x, downwind: stick back is nose up, into the wind.
name: betaflight_wind
duration_s: 20
control_rate_hz: 500
initial:
  p_W_m: [0, 0, 0.081]
  euler_deg: [0, 0, -45]
  rotor_speeds_rad_s: 0
world:
  wind: {mean_W_m_s: [4, 0, 0]}
controller:
  type: sitl
  stack: betaflight
  real_time_factor: 4
  rc_us:
    #  t_s     roll  pitch thr   yaw   aux1  aux2  aux3  aux4
    - [0.0,    1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
    - [8.0,    1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
    - [8.0001, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
    - [9.0,    1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
    - [9.5,    1500, 1500, 1700, 1500, 2000, 1000, 1000, 1000]
    - [10.0,   1500, 1295, 1700, 1500, 2000, 1000, 1000, 1000]
    - [10.0001, 1500, 1295, 1627, 1500, 2000, 1000, 1000, 1000]
    - [14.0,   1500, 1295, 1627, 1500, 2000, 1000, 1000, 1000]
    - [14.5,   1500, 1260, 1630, 1500, 2000, 1000, 1000, 1000]
    - [16.5,   1500, 1260, 1630, 1500, 2000, 1000, 1000, 1000]
    - [17.0,   1500, 1295, 1627, 1500, 2000, 1000, 1000, 1000]
    - [20.0,   1500, 1295, 1627, 1500, 2000, 1000, 1000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 10}
  # The stand-in leans 14.4 deg on the way home, Betaflight 16.9 (its angle mode shapes the stick).
  - max_tilt: 20
  # The stand-in ends 0.06 m short of the start, 2.28 m up; Betaflight's estimate drifts.
  - final_position: {p_W_m: [0, 0, 2.3], tolerance_m: 1.0}
