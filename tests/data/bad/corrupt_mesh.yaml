vehicle:
  mesh: ../meshes/corrupt.stl
