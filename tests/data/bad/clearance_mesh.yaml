world:
  obstacles:
    - {name: arch, shape: mesh, file: meshes/arch.stl}
expectations:
  - min_clearance: {obstacles: [arch], min_m: 0.2}
