# Two vehicles, each flown by its own stand-in firmware on ports of its own, in lockstep
# with one world (tests/cli/sitl.sh starts both): red on Betaflight's climbs at 1700 us for
# 0.5 s, then holds the hover throttle; blue on ArduPilot's climbs at 1.25 m/s for 2 s
# (AltHold's 1800 us), then holds its height, 2 m from red.
name: sitl_two_vehicles
duration_s: 8
control_rate_hz: 500
vehicles:
  - name: red
    initial: {p_W_m: [0, 1, 0.081], rotor_speeds_rad_s: 0}
    controller:
      type: sitl
      stack: betaflight
      state_port: 19431
      rc_port: 19432
      motor_port: 19430
      rc_us:
        - [0.0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
        - [1.0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
        - [1.5, 1500, 1500, 1700, 1500, 2000, 1000, 1000, 1000]
        - [2.0, 1500, 1500, 1700, 1500, 2000, 1000, 1000, 1000]
        - [2.0001, 1500, 1500, 1620, 1500, 2000, 1000, 1000, 1000]
  - name: blue
    initial: {p_W_m: [0, -1, 0.081], rotor_speeds_rad_s: 0}
    controller:
      type: sitl
      stack: ardupilot
      physics_port: 19440
      rc_port: 19441
      rc_us:
        #  t_s   roll  pitch thr   yaw   mode  ch6   arm   ch8
        - [0.0,  1500, 1500, 1000, 1500, 1000, 1000, 2000, 1000]
        - [1.0,  1500, 1500, 1000, 1500, 1000, 1000, 2000, 1000]
        - [1.0001, 1500, 1500, 1800, 1500, 1000, 1000, 2000, 1000]
        - [3.0,  1500, 1500, 1800, 1500, 1000, 1000, 2000, 1000]
        - [3.0001, 1500, 1500, 1500, 1500, 1000, 1000, 2000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 2}
  - min_separation: {min_m: 1.9}
  - max_tilt: 2
  # Each at the height its own firmware's sticks gave: no crosstalk between the links.
  - final_position: {vehicle: red, p_W_m: [0, 1, 2.46], tolerance_m: 0.05}
  - final_position: {vehicle: blue, p_W_m: [0, -1, 2.58], tolerance_m: 0.05}
