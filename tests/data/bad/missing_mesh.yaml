world:
  obstacles:
    - name: statue
      shape: mesh
      file: meshes/no_such_statue.stl
