duration_s: 1
faults:
  - {kind: rotor_stop, rotor: 5, at_s: 0.5}
