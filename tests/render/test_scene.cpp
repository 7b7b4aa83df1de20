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
  snapshot.vehicles.clear();  // a scene of obstacles only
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
  const Eigen::Vector2d com_px = *project_px(kSmallCamera, pose, snapshot.focused().p_W);
  const int u = static_cast<int>(com_px.x()), v = static_cast<int>(com_px.y());
  renderer.draw(snapshot, kSmallCamera, pose);
  const float shown_m = renderer.read_depth().at(u, v);
  snapshot.focused().visible = false;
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
  snapshot.focused().wind_W_m_s = Eigen::Vector3d(3.0, -4.0, 0.0);
  const std::vector<std::string> windy = hud_lines(snapshot);
  ASSERT_EQ(windy.size(), 4u) << "a wind line in moving air";
  EXPECT_EQ(windy[3], "wind  +3.00  -4.00  +0.00 m/s  |w|  5.00 m/s");
  snapshot.focused().wind_W_m_s.reset();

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

// Several vehicles: each drawn at its own pose with its own trail colour; the snapshot
// must describe as many vehicles as the scene has.
TEST(Scene, EveryVehicleIsDrawnWithItsOwnTrailColour) {
  SceneDescription scene = default_scene();
  scene.vehicles.push_back(scene.vehicles.front());  // the same mesh: one GPU copy
  Palette palette;
  palette.trail_width_m = 0.3f;  // several pixels wide from 5 m
  Renderer renderer(scene, palette);
  SceneSnapshot snapshot;
  snapshot.hud.enabled = false;
  snapshot.vehicles.resize(2);
  snapshot.vehicles[0].p_W = {0.0, -1.0, 1.0};
  snapshot.vehicles[1].p_W = {0.0, 1.0, 1.0};
  snapshot.vehicles[0].trail_W = {{-3, -1, 1.0}, {-0.5, -1, 1.0}};
  snapshot.vehicles[1].trail_W = {{-3, 1, 1.0}, {-0.5, 1, 1.0}};
  const CameraPose pose = look_at({0.0, 0.0, 6.0}, {0.0, 0.0, 1.0});
  renderer.draw(snapshot, kSmallCamera, pose);
  const RgbImage rgb = renderer.read_rgb();
  const DepthImage range = renderer.read_depth();
  for (const VehicleSnapshot& v : snapshot.vehicles) {
    const Eigen::Vector2d px = *project_px(kSmallCamera, pose, v.p_W);
    EXPECT_LT(range.at(static_cast<int>(px.x()), static_cast<int>(px.y())), 5.2) << "a vehicle, not the ground";
  }
  const auto trail_pixel = [&](int vehicle) -> Eigen::Vector3f {
    const Eigen::Vector2d px = *project_px(kSmallCamera, pose, {-2.0, vehicle == 0 ? -1.0 : 1.0, 1.0});
    const std::uint8_t* p = rgb.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
    return Eigen::Vector3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])) / 255.0f;
  };
  EXPECT_LT((trail_pixel(0) - palette.trails[0]).norm(), 0.1f) << "orange";
  EXPECT_LT((trail_pixel(1) - palette.trails[1]).norm(), 0.1f) << "cyan";
  snapshot.vehicles.pop_back();
  try {
    renderer.draw(snapshot, kSmallCamera, pose);
    FAIL() << "drew a snapshot of one vehicle in a scene of two";
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "Renderer::draw: the snapshot has 1 vehicles, the scene 2");
  }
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
  SceneDescription scene;
  scene.vehicles = default_scene().vehicles;
  Renderer renderer(scene);
  EXPECT_THROW(renderer.read_rgb(), RenderError);
  SceneSnapshot snapshot;
  snapshot.focused().p_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  snapshot.focused().trail_W = {Eigen::Vector3d::Zero(), snapshot.focused().p_W};
  CameraDirector camera(CameraSpec{kSmallCamera, ChaseRig{}});
  EXPECT_NO_THROW(renderer.draw(snapshot, kSmallCamera, camera.next(snapshot.focused().p_W, snapshot.focused().q_WB, 0.0)));
  EXPECT_EQ(renderer.read_rgb().rgb.size(), 3u * kSmallCamera.width_px * kSmallCamera.height_px);
}

bool magenta(const std::uint8_t* p) { return p[0] > 170 && p[1] < 110 && p[2] > 150; }

// From 6 m straight above a vehicle holding its set point at 2 m: the ring lies around
// the vehicle, clear of it (0.47..0.53 m out: 1.6 footprints of the 0.33 m default mesh),
// and nothing of the marker shows at the vehicle's hub (the ground reticle starts at half
// the ring's radius, 0.2 m out as seen at 2 m).
TEST(Scene, TheSetPointIsARingAroundTheVehicleNotAPartOfIt) {
  Renderer& renderer = test::shared_renderer();
  SceneSnapshot snapshot;
  snapshot.hud.enabled = false;
  snapshot.focused().p_W = {0.0, 0.0, 2.0};
  snapshot.markers_W = {{0.0, 0.0, 2.0}};
  const CameraIntrinsics camera{200, 200, 40.0, 0.02, 400.0};
  const CameraPose pose = look_at({0.0, 0.001, 8.0}, {0.0, 0.0, 2.0});
  renderer.draw(snapshot, camera, pose);
  const RgbImage rgb = renderer.read_rgb();
  // How far from the vehicle's axis pixel (u, v)'s ray crosses the plane z = 2 m [m].
  const auto off_axis_m = [&](int u, int v) {
    const Eigen::Vector3d ray_C((u + 0.5 - 0.5 * camera.width_px) / camera.focal_px(),
                                (v + 0.5 - 0.5 * camera.height_px) / camera.focal_px(), 1.0);
    const Eigen::Vector3d ray = pose.R_WC * ray_C;
    return (pose.p_WC + ray * (-6.0 / ray.z())).head<2>().norm();
  };
  int inside = 0, ring = 0;
  for (int v = 0; v < camera.height_px; ++v) {
    for (int u = 0; u < camera.width_px; ++u) {
      const double r_m = off_axis_m(u, v);
      if (!magenta(rgb.pixel(u, v))) continue;
      inside += r_m < 0.15 ? 1 : 0;
      ring += r_m > 0.42 && r_m < 0.6 ? 1 : 0;
    }
  }
  EXPECT_EQ(inside, 0) << "nothing of the marker at the hub";
  EXPECT_GT(ring, 100);
}

// At 5 m the sun's shadow falls 2 m aside; the ground marker stays under the vehicle.
TEST(Scene, AGroundMarkerDarkensTheGroundUnderAVehicleAtAnyHeight) {
  Renderer& renderer = test::shared_renderer();
  SceneSnapshot snapshot;
  snapshot.hud.enabled = false;
  const CameraPose pose = look_at({6.0, 0.5, 2.0}, {0.0, 0.0, 0.0});
  const auto ground_under = [&](const Eigen::Vector3d& vehicle_W) {
    snapshot.focused().p_W = vehicle_W;
    renderer.draw(snapshot, kSmallCamera, pose);
    const Eigen::Vector2d px = *project_px(kSmallCamera, pose, {0.0, 0.0, 0.0});
    const RgbImage rgb = renderer.read_rgb();
    const std::uint8_t* p = rgb.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
    return p[0] + p[1] + p[2];
  };
  const int away = ground_under({40.0, 40.0, 5.0}), over = ground_under({0.0, 0.0, 5.0});
  EXPECT_LT(over, 0.7 * away) << "over " << over << ", away " << away;
}

TEST(Hud, GoesToTheFirstCornerClearOfTheFollowedVehicleAndTheFewestOthers) {
  const Eigen::Vector2f box(200, 60), viewport(1280, 720);
  const float margin = 8;
  const Eigen::Vector2f top_left(8, 8), top_right(1072, 8), bottom_left(8, 652), bottom_right(1072, 652);
  EXPECT_EQ(hud_corner_px({}, box, viewport, margin), top_left);
  EXPECT_EQ(hud_corner_px({{{100, 40}}, {}}, box, viewport, margin), top_right) << "the followed vehicle in the box";
  EXPECT_EQ(hud_corner_px({{{215, 40}}, {}}, box, viewport, margin), top_right)
      << "within the clearance (5 % of 720 px) of the box";
  EXPECT_EQ(hud_corner_px({{{640, 360}}, {{100, 40}, {1100, 30}}}, box, viewport, margin), bottom_left);
  EXPECT_EQ(hud_corner_px({{{100, 40}}, {{1100, 30}, {100, 700}, {1100, 700}, {1200, 690}}}, box, viewport, margin),
            top_right)
      << "the fewest others, the followed one never if avoidable";
  EXPECT_EQ(hud_corner_px({{{100, 40}}, {{1100, 30}, {1150, 40}, {100, 700}, {1100, 700}}}, box, viewport, margin),
            bottom_left);
}

}  // namespace
}  // namespace quadsim
