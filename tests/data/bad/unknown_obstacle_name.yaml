world:
  obstacles:
    - {name: wall, shape: box, p_W_m: [2, 0, 1]}
expectations:
  - collides_with: wal
