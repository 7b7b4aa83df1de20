#include "quadsim/render/scene.hpp"

namespace quadsim {

SceneObstacle scene_obstacle(std::string name, ObstacleShape shape, const Eigen::Vector3d& p_W_m,
                             const Eigen::Vector3f& rgb) {
  SceneObstacle o;
  o.obstacle.name = std::move(name);
  o.obstacle.shape = std::move(shape);
  o.obstacle.p_W_m = p_W_m;
  o.rgb = rgb;
  return o;
}

SceneDescription default_scene() {
  SceneDescription scene;
  scene.vehicles = {load_mesh_shared(VehicleDesc{}.mesh_file, 1.0f)};
  return scene;
}

}  // namespace quadsim
