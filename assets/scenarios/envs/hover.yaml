# quadsim.envs.HoverEnv: hold (0, 0, 1) for 5 s, from a start dispersed about it
# (EnvOptions start_dispersion_m). The PD flies it when run as a scenario.
name: env_hover
duration_s: 5
initial:
  p_W_m: [0, 0, 1]
reference:
  type: axes
  x: 0
  y: 0
  z: 1
expectations:
  - no_collision: true
  - final_position: {p_W_m: [0, 0, 1], tolerance_m: 0.02}
