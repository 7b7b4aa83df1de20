# Two vehicles, each flown by its own stand-in firmware on ports of its own, in lockstep
# with one world (tests/cli/sitl.sh starts both): red climbs at 1700 us for 0.5 s, blue
# for 1 s, then both hold the hover throttle, 2 m apart.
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
      stack: betaflight
      state_port: 19441
      rc_port: 19442
      motor_port: 19440
      rc_us:
        - [0.0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
        - [1.0, 1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000]
        - [1.5, 1500, 1500, 1700, 1500, 2000, 1000, 1000, 1000]
        - [2.5, 1500, 1500, 1700, 1500, 2000, 1000, 1000, 1000]
        - [2.5001, 1500, 1500, 1620, 1500, 2000, 1000, 1000, 1000]
expectations:
  - no_collision: {ignore: [ground], after_s: 2}
  - min_separation: {min_m: 1.9}
  - max_tilt: 2
  # Each at the height its own firmware's sticks gave: no crosstalk between the links.
  - final_position: {vehicle: red, p_W_m: [0, 1, 2.46], tolerance_m: 0.05}
  - final_position: {vehicle: blue, p_W_m: [0, -1, 4.86], tolerance_m: 0.05}
