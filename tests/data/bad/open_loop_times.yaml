controller:
  type: open_loop
  rotor_speeds_rad_s:
    - [0.0, 620, 620, 620, 620]
    - [1.0, 700, 700, 700, 700]
    - [0.5, 600, 600, 600, 600]
