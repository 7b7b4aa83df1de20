#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "quadsim/render/detail/hud.hpp"
#include "quadsim/render/render_error.hpp"
#include "render_fixture.hpp"

namespace quadsim {
namespace {

using test::kSmallCamera;

struct PrimitiveCase {
  const char* name;
  ObstacleShape shape;
  double surface_offset_m;  // from the centre to the surface facing -x [m]
};

// Each primitive stands 3 m along +x from a camera looking straight at its centre; the
// centre pixel shows its colour at the range to its near surface.
TEST(Scene, ObstaclePrimitivesAppearAtTheirPosesAndRanges) {
  const PrimitiveCase cases[] = {
      {"box", BoxShape{{0.4, 0.6, 0.5}}, 0.4},
      {"sphere", SphereShape{0.5}, 0.5},
      {"cylinder", CylinderShape{0.3, 0.8}, 0.3},
      {"capsule", CapsuleShape{0.35, 0.4}, 0.35},
  };
  SceneDescription scene;
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    scene.obstacles.push_back(scene_obstacle(cases[i].name, cases[i].shape, Eigen::Vector3d(3.0, 10.0 * i, 1.5),
                                             Eigen::Vector3f(0.15f, 0.25f, 0.9f)));
  }
  Renderer renderer(scene);
  SceneSnapshot snapshot;
  snapshot.hud.enabled = false;
  snapshot.show_vehicle = false;
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    const Eigen::Vector3d centre_W(3.0, 10.0 * i, 1.5);
    renderer.draw(snapshot, kSmallCamera, look_at(centre_W - Eigen::Vector3d(3.0, 0.0, 0.0), centre_W));
    const RgbImage rgb = renderer.read_rgb();
    const DepthImage range = renderer.read_depth();
    const std::uint8_t* pixel = rgb.pixel(80, 60);
    EXPECT_GT(pixel[2], pixel[0] + 40) << cases[i].name << " shows its blue";
    // Tessellated curves sit inside the true surface by at most r (1 - cos(pi / 32)).
    EXPECT_NEAR(range.at(80, 60), 3.0 - cases[i].surface_offset_m, 0.01) << cases[i].name;
  }
}

TEST(Scene, HiddenVehicleLeavesTheGroundVisible) {
  Renderer& renderer = test::shared_renderer();
  SceneSnapshot snapshot = test::vehicle_at_known_pose();
  const CameraPose pose = test::overhead_camera();
  const Eigen::Vector2d com_px = *project_px(kSmallCamera, pose, snapshot.p_W);
  const int u = static_cast<int>(com_px.x()), v = static_cast<int>(com_px.y());
  renderer.draw(snapshot, kSmallCamera, pose);
  const float shown_m = renderer.read_depth().at(u, v);
  snapshot.show_vehicle = false;
  renderer.draw(snapshot, kSmallCamera, pose);
  EXPECT_GT(renderer.read_depth().at(u, v), shown_m + 0.9) << "the ray now reaches the ground";
}

TEST(Scene, HudShowsTimePositionAttitudeAndNames) {
  SceneSnapshot snapshot = test::vehicle_at_known_pose();
  snapshot.hud.scenario = "altitude_step";
  snapshot.hud.controller = "pd";
  const std::vector<std::string> lines = hud_lines(snapshot);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find("2.500 s"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("altitude_step"), std::string::npos);
  EXPECT_NE(lines[0].find("pd"), std::string::npos);
  EXPECT_NE(lines[1].find("+0.300"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("roll   +5.73"), std::string::npos) << lines[2];  // 0.1 rad
  EXPECT_NE(lines[2].find("yaw  +28.65"), std::string::npos) << lines[2];   // 0.5 rad

  // Drawn: white glyph pixels appear in the top-left box.
  snapshot.hud.enabled = true;
  Renderer& renderer = test::shared_renderer();
  const CameraIntrinsics camera{320, 240, 50.0, 0.02, 400.0};
  renderer.draw(snapshot, camera, test::horizon_camera());
  const RgbImage with_hud = renderer.read_rgb();
  int white = 0;
  for (int v = 0; v < 40; ++v) {
    for (int u = 0; u < 200; ++u) white += with_hud.pixel(u, v)[0] > 230 && with_hud.pixel(u, v)[2] > 230 ? 1 : 0;
  }
  EXPECT_GT(white, 50);
}

TEST(Scene, MeshObstaclesLoadThroughTheEngineLoader) {
  SceneDescription scene;
  scene.obstacles.push_back(scene_obstacle("pillar", MeshShape{"meshes/pillar.glb"}, Eigen::Vector3d(2, 0, 0)));
  EXPECT_NO_THROW(Renderer{scene});
  scene.obstacles.push_back(scene_obstacle("missing", MeshShape{"meshes/no_such_mesh.obj"}, Eigen::Vector3d::Zero()));
  EXPECT_THROW(Renderer{scene}, MeshError);
}

TEST(Scene, ADivergedStateStillRendersAFrame) {
  // A run that blows up must still be able to render (and so finalise) its last frames.
  Renderer renderer(SceneDescription{});
  EXPECT_THROW(renderer.read_rgb(), RenderError);
  SceneSnapshot snapshot;
  snapshot.p_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  snapshot.trail_W = {Eigen::Vector3d::Zero(), snapshot.p_W};
  CameraDirector camera(CameraSpec{kSmallCamera, ChaseRig{}});
  EXPECT_NO_THROW(renderer.draw(snapshot, kSmallCamera, camera.next(snapshot.p_W, snapshot.q_WB, 0.0)));
  EXPECT_EQ(renderer.read_rgb().rgb.size(), 3u * kSmallCamera.width_px * kSmallCamera.height_px);
}

}  // namespace
}  // namespace quadsim
