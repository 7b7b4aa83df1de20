# A soft-iron matrix that flattens the field onto a plane: no calibration can undo it.
duration_s: 1
sensors:
  magnetometer: {soft_iron: [1, 0, 0, 0, 1, 0, 0, 0, 0]}
