# ArduCopter's SITL (docs/sitl.md) in Loiter, in a steady 3 m/s wind along x: the firmware
# holds the position from its own GPS and EKF while the wind pushes. ch5 at 2000 us
# selects Loiter (FLTMODE6 in assets/sitl/ardupilot_plus.parm); the ch7 switch arms at
# 55 s, once the EKF is using the GPS (it sets its origin at about 21 s and takes the GPS
# after 10 s of good fixes, at about 45 s; Loiter will not arm without a position);
# the throttle stick at 1800 us for 3 s climbs, centred it holds the height, 1250 us lets
# it down, and the switch disarms it on the ground at 71 s. The drag's balance, tan(theta)
# = D v / (m g) = 0.25 * 3 / (0.468 * 9.81), is a 9.3 deg lean into the wind, and Loiter
# holds it there: quadsim's x is east, so the firmware's roll (its nose points north,
# quadsim's y_B) leans west.
name: ardupilot_loiter_wind
duration_s: 73
control_rate_hz: 1000
initial:
  p_W_m: [0, 0, 0.081]
  rotor_speeds_rad_s: 0
world:
  wind: {mean_W_m_s: [3, 0, 0]}
controller:
  type: sitl
  stack: ardupilot
  rc_us:
    #  t_s     roll  pitch thr   yaw   mode  ch6   arm   ch8
    - [0.0,    1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
    - [55.0,   1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
    - [55.0001, 1500, 1500, 1000, 1500, 2000, 1000, 2000, 1000]
    - [57.0,   1500, 1500, 1000, 1500, 2000, 1000, 2000, 1000]
    - [57.0001, 1500, 1500, 1800, 1500, 2000, 1000, 2000, 1000]
    - [60.0,   1500, 1500, 1800, 1500, 2000, 1000, 2000, 1000]
    - [60.0001, 1500, 1500, 1500, 1500, 2000, 1000, 2000, 1000]
    - [66.0,   1500, 1500, 1500, 1500, 2000, 1000, 2000, 1000]
    - [66.0001, 1500, 1500, 1250, 1500, 2000, 1000, 2000, 1000]
    - [71.0,   1500, 1500, 1250, 1500, 2000, 1000, 2000, 1000]
    - [71.0001, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 60, before_s: 66}
  - max_tilt: 15
  - metric: {signal: z, name: max_error, min: 1.5, max: 4.5, after_s: 62, before_s: 66}
  # Held against the wind: the set point is the start.
  - metric: {signal: x, name: max_error, max: 1.5, after_s: 62, before_s: 66}
  - final_position: {p_W_m: [0, 0, 0.08], tolerance_m: 1.5}
