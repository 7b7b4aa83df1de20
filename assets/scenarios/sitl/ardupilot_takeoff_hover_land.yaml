# ArduCopter's SITL (docs/sitl.md) in AltHold, from the ground: armed on the ch7 switch at
# 20 s (after the EKF has aligned), the throttle stick at 1800 us for 3 s asks for 1.25 m/s
# of climb (PILOT_SPEED_UP 2.5 m/s at full stick, outside THR_DZ's 1400..1600 us), the
# stick centred holds the height for 7 s, 1250 us lets it down at 0.94 m/s, and the switch
# disarms it on the ground at 38 s. ArduCopter spends about a second of the climb spooling
# up and taking off (it held 2.1 m); the stand-in climbs at once (3.75 m). quadsim is the clock: one exchange per control tick at 1 kHz, each waiting for
# the firmware's next frame, and ArduPilot's clock follows the states' timestamps exactly
# (lockstep, no pace needed). Start arducopter with assets/sitl/ardupilot_plus.parm
# (docs/sitl.md gives the command), then run this file. CI flies it against the stand-in
# (tests/sitl), on ports of its own.
name: ardupilot_takeoff_hover_land
duration_s: 40
control_rate_hz: 1000
initial:
  p_W_m: [0, 0, 0.081]
  rotor_speeds_rad_s: 0
controller:
  type: sitl
  stack: ardupilot
  rc_us:
    #  t_s     roll  pitch thr   yaw   mode  ch6   arm   ch8
    - [0.0,    1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
    - [20.0,   1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
    - [20.0001, 1500, 1500, 1000, 1500, 1000, 1000, 2000, 1000]
    - [22.0,   1500, 1500, 1000, 1500, 1000, 1000, 2000, 1000]
    - [22.0001, 1500, 1500, 1800, 1500, 1000, 1000, 2000, 1000]
    - [25.0,   1500, 1500, 1800, 1500, 1000, 1000, 2000, 1000]
    - [25.0001, 1500, 1500, 1500, 1500, 1000, 1000, 2000, 1000]
    - [32.0,   1500, 1500, 1500, 1500, 1000, 1000, 2000, 1000]
    - [32.0001, 1500, 1500, 1250, 1500, 1000, 1000, 2000, 1000]
    - [38.0,   1500, 1500, 1250, 1500, 1000, 1000, 2000, 1000]
    - [38.0001, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 25, before_s: 32}
  - max_tilt: 5
  # With no reference the set point is the start, so the error in z is the height flown.
  - metric: {signal: z, name: max_error, min: 1.5, max: 4.5, after_s: 27, before_s: 32}
  - final_position: {p_W_m: [0, 0, 0.08], tolerance_m: 1.0}
