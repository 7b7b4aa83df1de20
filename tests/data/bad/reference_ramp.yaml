# parse_reference (controllers/) rejects this; the line and column are the file's.
duration_s: 5
reference:
  type: axes
  z:
    type: ramp
    t_start_s: 2
    t_end_s: 1
    final: 3
expectations: []
