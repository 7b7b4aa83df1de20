# bench/bench_sweep: 1000 samples of a 10 s hover (../../scenarios/hover.yaml) with the
# start dispersed, for the wall time, samples per second and the scaling with threads.
name: bench_hover
scenario: ../../scenarios/hover.yaml
samples: 1000
seed: 2026
vary:
  - {key: "initial.p_W_m[0]", mode: offset, normal: {mean: 0, std: 0.1}}
  - {key: "initial.p_W_m[1]", mode: offset, normal: {mean: 0, std: 0.1}}
