# tests/world: meshes through assimp, the mesh cache, analytic geometry, the asset root, output files.
quadsim_unit_tests(world quadsim_world)
