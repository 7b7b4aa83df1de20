duration_s: 1
vehicles:
  - {name: alpha, initial: {p_W_m: [0, 0, 1]}}
  - {name: bravo, initial: {p_W_m: [2, 0, 1]}}
faults:
  - {kind: imu_stuck, vehicle: alpah}
