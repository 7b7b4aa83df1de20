world:
  obstacles:
    - {name: crate, shape: cube, half_extents_m: [1, 1, 1]}
