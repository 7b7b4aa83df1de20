# Betaflight's SITL (docs/sitl.md) in angle mode, from the ground: armed on AUX1 at 8 s
# (after the firmware's boot grace), the throttle stick climbs at 1700 us for 0.5 s, holds
# the hover throttle (1620 us: the default airframe hovers at 62.0 % of w_max, and the
# motors' throttle follows the stick) while the drag stops the climb, lets it down at
# 1600 us and disarms on the ground at 25 s. quadsim is the clock: one
# exchange per control tick, 500 Hz (Betaflight's gyro and PID loop run at 1 kHz of its
# own clock, which follows the packets' timestamps), each waiting for the motors, paced at
# 4 times real time at most (the firmware's clock is its wall clock, scaled: docs/sitl.md).
# Start betaflight_SITL (docs/sitl.md gives its build and its configuration), then run
# this file. CI flies it against the stand-in (tests/sitl), on ports of its own.
name: betaflight_takeoff_hover_land
duration_s: 26
control_rate_hz: 500
initial:
  p_W_m: [0, 0, 0.081]
  rotor_speeds_rad_s: 0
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
    - [10.0,   1500, 1500, 1700, 1500, 2000, 1000, 1000, 1000]
    - [10.0001, 1500, 1500, 1620, 1500, 2000, 1000, 1000, 1000]
    - [17.0,   1500, 1500, 1620, 1500, 2000, 1000, 1000, 1000]
    - [17.0001, 1500, 1500, 1600, 1500, 2000, 1000, 1000, 1000]
    - [25.0,   1500, 1500, 1600, 1500, 2000, 1000, 1000, 1000]
    - [25.0001, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 10, before_s: 17}
  - max_tilt: 5
  # With no reference the set point is the start, so the error in z is the height flown.
  - metric: {signal: z, name: max_error, min: 2.0, max: 4.0, after_s: 14, before_s: 17}
  # Angle mode holds the tilt, not the position: Betaflight drifts 0.7 to 0.9 m (its attitude
  # estimate's bias), the stand-in 3 mm.
  - final_position: {p_W_m: [0, 0, 0.08], tolerance_m: 1.5}
