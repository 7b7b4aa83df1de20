world:
  obstacles:
    - name: trampoline
      shape: box
      material: {friction: 0.5, restitution: 1.5}
