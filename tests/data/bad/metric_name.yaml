reference: {type: axes, z: {type: step, t_s: 1, final: 2}}
expectations:
  - metric: {signal: z, name: overshoot, max: 5}
