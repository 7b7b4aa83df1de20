# make_model would reject it too; the loader names the key itself.
world:
  obstacles:
    - {name: ball, shape: sphere, radius_m: -0.3}
