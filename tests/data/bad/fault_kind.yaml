duration_s: 1
faults:
  - {kind: rotor_stopped, rotor: 2}
