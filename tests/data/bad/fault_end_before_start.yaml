duration_s: 1
faults:
  - kind: gps_loss
    at_s: 6
    end_s: 5
