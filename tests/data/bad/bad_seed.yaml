seed: -4
