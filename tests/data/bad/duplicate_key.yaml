duration_s: 5
seed: 3
duration_s: 6
