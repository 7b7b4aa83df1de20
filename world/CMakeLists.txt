# world: what is in the world as plain data (gravity, ground, obstacles, a vehicle's
# collision geometry), the meshes behind it (assimp), the analytic geometry for clearance,
# and the asset root. No Bullet, no YAML: the engine and the renderer both build on it.
quadsim_add_library(world assets.cpp geometry.cpp mesh.cpp output_file.cpp scene.cpp)
target_link_libraries(quadsim_world PUBLIC quadsim_fields Eigen3::Eigen PRIVATE PkgConfig::ASSIMP)
# The last place the asset root is looked for (world/assets.hpp): the installed assets.
target_compile_definitions(quadsim_world PRIVATE
  QUADSIM_INSTALLED_ASSET_DIR="${CMAKE_INSTALL_PREFIX}/${QUADSIM_INSTALL_ASSETDIR}")
