# PX4's SITL (docs/sitl.md) in Altitude mode, from the ground: armed on the ch7 switch at
# 15 s (after EKF2 has aligned on quadsim's IMU, magnetometer, barometer and GPS), the
# throttle stick at 1700 us for 8 s asks for 0.47 m/s of climb (MPC_Z_VEL_MAX_UP 3 m/s at
# full stick, outside MPC_HOLD_DZ's 1450..1550 us, through MPC_Z_MAN_EXPO 0.6), centred it
# holds the height for 5 s, 1300 us lets it down, and the switch disarms it on the ground
# at 40 s. PX4 spends 3.5 s of the climb ramping up its take-off (MPC_TKO_RAMP_T) and held
# 1.48 m; the stand-in climbs at once (3.7 m). quadsim is the
# clock: one exchange per control tick at 250 Hz (PX4's simulated IMU rate,
# IMU_INTEG_RATE), HIL_SENSOR's time_usec is PX4's lockstep clock, and each exchange waits
# for the HIL_ACTUATOR_CONTROLS of that sample. Start px4 with assets/sitl/px4_plus.params
# (docs/sitl.md gives the command), then run this file. CI flies it against the stand-in
# (tests/sitl), on a port of its own.
name: px4_takeoff_hover_land
duration_s: 42
control_rate_hz: 250
initial:
  p_W_m: [0, 0, 0.081]
  rotor_speeds_rad_s: 0
controller:
  type: sitl
  stack: px4
  rc_us:
    #  t_s     roll  pitch thr   yaw   mode  ch6   arm   ch8
    - [0.0,    1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
    - [15.0,   1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
    - [15.0001, 1500, 1500, 1000, 1500, 1000, 1000, 2000, 1000]
    - [17.0,   1500, 1500, 1000, 1500, 1000, 1000, 2000, 1000]
    - [17.0001, 1500, 1500, 1700, 1500, 1000, 1000, 2000, 1000]
    - [25.0,   1500, 1500, 1700, 1500, 1000, 1000, 2000, 1000]
    - [25.0001, 1500, 1500, 1500, 1500, 1000, 1000, 2000, 1000]
    - [30.0,   1500, 1500, 1500, 1500, 1000, 1000, 2000, 1000]
    - [30.0001, 1500, 1500, 1300, 1500, 1000, 1000, 2000, 1000]
    - [40.0,   1500, 1500, 1300, 1500, 1000, 1000, 2000, 1000]
    - [40.0001, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 25, before_s: 30}
  - max_tilt: 5
  - metric: {signal: z, name: max_error, min: 1.0, max: 4.5, after_s: 26, before_s: 30}
  - final_position: {p_W_m: [0, 0, 0.08], tolerance_m: 1.5}
