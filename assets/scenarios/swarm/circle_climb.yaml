# Ten vehicles on a circle of radius 3 m (1.85 m apart) climb together from 1 m to 4 m
# at 0.5 m/s, holding the formation: side by side, no vehicle is in another's wake.
name: swarm_circle_climb
duration_s: 10
vehicles:
  - name: v0
    initial: {p_W_m: [3.000000, 0.000000, 1.0]}
    reference: {type: axes, x: 3.000000, y: 0.000000, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v1
    initial: {p_W_m: [2.427051, 1.763356, 1.0]}
    reference: {type: axes, x: 2.427051, y: 1.763356, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v2
    initial: {p_W_m: [0.927051, 2.853170, 1.0]}
    reference: {type: axes, x: 0.927051, y: 2.853170, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v3
    initial: {p_W_m: [-0.927051, 2.853170, 1.0]}
    reference: {type: axes, x: -0.927051, y: 2.853170, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v4
    initial: {p_W_m: [-2.427051, 1.763356, 1.0]}
    reference: {type: axes, x: -2.427051, y: 1.763356, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v5
    initial: {p_W_m: [-3.000000, 0.000000, 1.0]}
    reference: {type: axes, x: -3.000000, y: 0.000000, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v6
    initial: {p_W_m: [-2.427051, -1.763356, 1.0]}
    reference: {type: axes, x: -2.427051, y: -1.763356, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v7
    initial: {p_W_m: [-0.927051, -2.853170, 1.0]}
    reference: {type: axes, x: -0.927051, y: -2.853170, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v8
    initial: {p_W_m: [0.927051, -2.853170, 1.0]}
    reference: {type: axes, x: 0.927051, y: -2.853170, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
  - name: v9
    initial: {p_W_m: [2.427051, -1.763356, 1.0]}
    reference: {type: axes, x: 2.427051, y: -1.763356, z: {type: ramp, t_start_s: 1.0, t_end_s: 7.0, initial: 1.0, final: 4.0}}
expectations:
  - no_collision: true
  - min_separation: {min_m: 1.8}
  - max_tilt: 2
  - metric: {vehicle: v3, signal: z, name: max_error, max: 0.05}
  - final_position: {vehicle: v0, p_W_m: [3, 0, 4], tolerance_m: 0.02}
  - final_position: {vehicle: v5, p_W_m: [-3, 0, 4], tolerance_m: 0.02}
