world:
  obstacles:
    - {name: wall, shape: box, p_W_m: [2, 0, 1]}
    - {name: wall, shape: box, p_W_m: [-2, 0, 1]}
