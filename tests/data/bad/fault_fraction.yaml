duration_s: 1
faults:
  - {kind: rotor_thrust_loss, rotor: 2, fraction: 1.5}
