# The gap scenario (assets/scenarios/collision/gap.yaml: through a 1.3 m gap between two
# walls) from a dispersed start: the initial position off by sigma = 0.2 m on each axis and
# the yaw by sigma = 10 deg. The no_collision expectation's failure rate is the collision
# probability; report.md gives it with its 95 % interval.
name: gap_dispersion
scenario: ../scenarios/collision/gap.yaml
samples: 500
seed: 2026
vary:
  - {key: "initial.p_W_m[0]", mode: offset, normal: {mean: 0, std: 0.2}}
  - {key: "initial.p_W_m[1]", mode: offset, normal: {mean: 0, std: 0.2}}
  - {key: "initial.p_W_m[2]", mode: offset, normal: {mean: 0, std: 0.2}}
  - {key: "initial.euler_deg[2]", mode: offset, normal: {mean: 0, std: 10}}
