reference:
  type: axes
  z: {type: step, t: 1, final: 2}
