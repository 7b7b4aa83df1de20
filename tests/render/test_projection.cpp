#include <gtest/gtest.h>

#include <cmath>

#include "render_fixture.hpp"

namespace quadsim {
namespace {

using test::horizon_camera;
using test::kSmallCamera;
using test::overhead_camera;

struct Frame {
  RgbImage rgb;
  DepthImage depth;
};

Frame render_known_pose(const CameraPose& pose) {
  Renderer& renderer = test::shared_renderer();
  renderer.draw(test::vehicle_at_known_pose(), kSmallCamera, pose);
  return {renderer.read_rgb(), renderer.read_depth()};
}

Eigen::Vector3d ray_W(const CameraPose& pose, const Eigen::Vector2d& uv_px) {
  const double f_px = kSmallCamera.focal_px();
  const Eigen::Vector3d ray_C((uv_px.x() - 0.5 * kSmallCamera.width_px) / f_px,
                              (uv_px.y() - 0.5 * kSmallCamera.height_px) / f_px, 1.0);
  return pose.R_WC * ray_C.normalized();
}

// Centre of the pixel containing a projected point.
Eigen::Vector2i pixel_of(const Eigen::Vector2d& uv_px) {
  return {static_cast<int>(std::floor(uv_px.x())), static_cast<int>(std::floor(uv_px.y()))};
}

Eigen::Vector3d rgb_at(const RgbImage& image, const Eigen::Vector2i& px) {
  const std::uint8_t* p = image.pixel(px.x(), px.y());
  return {double(p[0]), double(p[1]), double(p[2])};
}

// Rotor centres in B from the mesh description: arm length 0.225 m, discs 0.032..0.038 m.
Eigen::Vector3d rotor_centre_B(int rotor) {
  const Eigen::Vector3d arms[4] = {{0.225, 0, 0}, {0, -0.225, 0}, {-0.225, 0, 0}, {0, 0.225, 0}};
  return arms[rotor] + Eigen::Vector3d(0, 0, 0.035);
}

// Distance along a ray to the hub box (half extents 0.05, 0.05, 0.02 m in B), slab method.
double ray_hits_hub_m(const Eigen::Vector3d& origin_W, const Eigen::Vector3d& ray_W, const SceneSnapshot& s) {
  const Eigen::Matrix3d R_BW = s.focused().q_WB.toRotationMatrix().transpose();
  const Eigen::Vector3d o_B = R_BW * (origin_W - s.focused().p_W), d_B = R_BW * ray_W;
  const Eigen::Vector3d half(0.05, 0.05, 0.02);
  double t_near = -1e9, t_far = 1e9;
  for (int i = 0; i < 3; ++i) {
    const double t0 = (-half[i] - o_B[i]) / d_B[i], t1 = (half[i] - o_B[i]) / d_B[i];
    t_near = std::max(t_near, std::min(t0, t1));
    t_far = std::min(t_far, std::max(t0, t1));
  }
  EXPECT_LT(t_near, t_far) << "the ray misses the hub";
  return t_near;
}

TEST(Projection, CentreOfMassPixelShowsTheHubAtTheRightRange) {
  const CameraPose pose = overhead_camera();
  const Frame frame = render_known_pose(pose);
  const SceneSnapshot snapshot = test::vehicle_at_known_pose();
  const Eigen::Vector2d com_px = *project_px(kSmallCamera, pose, snapshot.focused().p_W);
  const Eigen::Vector2i px = pixel_of(com_px);
  // The hub's diffuse colour (0.25, 0.25, 0.27) is a neutral dark grey; shading scales it.
  const Eigen::Vector3d rgb = rgb_at(frame.rgb, px);
  EXPECT_LT(rgb.maxCoeff() - rgb.minCoeff(), 12.0) << rgb.transpose();
  EXPECT_LT(rgb.maxCoeff(), 0.27 * 255 * 1.2) << rgb.transpose();
  EXPECT_GT(rgb.minCoeff(), 0.25 * 255 * 0.3) << rgb.transpose();
  // Depth: the range along the pixel-centre ray to the hub surface, +-2 cm.
  const Eigen::Vector2d centre_px = px.cast<double>() + Eigen::Vector2d(0.5, 0.5);
  const double expected_m = ray_hits_hub_m(pose.p_WC, ray_W(pose, centre_px), snapshot);
  EXPECT_NEAR(frame.depth.at(px.x(), px.y()), expected_m, 0.02);
}

TEST(Projection, RotorCentresLandWhereThePinholeModelSays) {
  const CameraPose pose = overhead_camera();
  const Frame frame = render_known_pose(pose);
  const SceneSnapshot snapshot = test::vehicle_at_known_pose();
  const double f_px = kSmallCamera.focal_px();
  for (int rotor = 0; rotor < 4; ++rotor) {
    const Eigen::Vector3d centre_W = snapshot.focused().p_W + snapshot.focused().q_WB * rotor_centre_B(rotor);
    const Eigen::Vector2d expected_px = *project_px(kSmallCamera, pose, centre_W);
    // Back-project the rendered surface at the expected pixel: it must be the rotor hub,
    // within 3 px measured in the image plane (the blade and disc add < 1 cm of height).
    const Eigen::Vector2i px = pixel_of(expected_px);
    const double range_m = frame.depth.at(px.x(), px.y());
    const Eigen::Vector3d hit_W = pose.p_WC + range_m * ray_W(pose, px.cast<double>() + Eigen::Vector2d(0.5, 0.5));
    const Eigen::Vector3d offset_W = hit_W - centre_W;
    const Eigen::Vector3d offset_C = pose.R_WC.transpose() * offset_W;
    const double lateral_px = std::hypot(offset_C.x(), offset_C.y()) * f_px / range_m;
    EXPECT_LT(lateral_px, 3.0) << "rotor " << rotor + 1;
    EXPECT_LT(offset_W.norm(), 0.02) << "rotor " << rotor + 1;
  }
  // Rotor 1 is the red one: the centroid of its red silhouette is its projected centre.
  const Eigen::Vector3d centre_W = snapshot.focused().p_W + snapshot.focused().q_WB * rotor_centre_B(0);
  const Eigen::Vector2d expected_px = *project_px(kSmallCamera, pose, centre_W);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int v = 0; v < kSmallCamera.height_px; ++v) {
    for (int u = 0; u < kSmallCamera.width_px; ++u) {
      const Eigen::Vector3d rgb = rgb_at(frame.rgb, {u, v});
      if (rgb.x() > rgb.y() + 40 && rgb.x() > rgb.z() + 40) {
        sum += Eigen::Vector2d(u + 0.5, v + 0.5);
        ++count;
      }
    }
  }
  ASSERT_GT(count, 20);
  EXPECT_LT((sum / count - expected_px).norm(), 3.0) << (sum / count).transpose() << " vs " << expected_px.transpose();
}

TEST(Projection, SkyAndGroundHaveTheirColoursAndRanges) {
  const CameraPose pose = horizon_camera();
  const Frame frame = render_known_pose(pose);
  // The vehicle's drop line runs down the image from it to its ground marker.
  const double drop_line_u = project_px(kSmallCamera, pose, {0.3, 0.2, 0.0})->x();
  for (int u = 0; u < kSmallCamera.width_px; u += 20) {
    const Eigen::Vector3d sky = rgb_at(frame.rgb, {u, 1});
    EXPECT_GT(sky.z(), sky.x() + 15) << "sky is blue at u=" << u;
    EXPECT_TRUE(std::isinf(frame.depth.at(u, 1)));
    if (std::abs(u + 0.5 - drop_line_u) < 8.0) continue;
    const int v = kSmallCamera.height_px - 2;
    const Eigen::Vector3d ground = rgb_at(frame.rgb, {u, v});
    EXPECT_GT(ground.y(), ground.x() + 10) << "ground is green at u=" << u;
    EXPECT_GT(ground.y(), ground.z() + 10) << "ground is green at u=" << u;
    // Range to the plane z = 0 along the pixel ray.
    const Eigen::Vector3d ray = ray_W(pose, {u + 0.5, v + 0.5});
    EXPECT_NEAR(frame.depth.at(u, v), -pose.p_WC.z() / ray.z(), 0.02);
  }
}

TEST(Determinism, SameFrameTwiceGivesIdenticalBytes) {
  SceneSnapshot snapshot = test::vehicle_at_known_pose();
  snapshot.hud.enabled = true;
  snapshot.hud.scenario = "determinism";
  snapshot.focused().trail_W = {{-1, 0, 1}, {0, 0.1, 1}, {0.3, 0.2, 1}};
  snapshot.markers_W = {{1, 1, 1}};
  Renderer& renderer = test::shared_renderer();
  renderer.draw(snapshot, kSmallCamera, overhead_camera());
  const RgbImage first = renderer.read_rgb();
  const DepthImage first_depth = renderer.read_depth();
  // Something else in between, then the same frame again, and from a second context.
  renderer.draw(test::vehicle_at_known_pose(), kSmallCamera, look_at({3, 3, 3}, {0, 0, 0}));
  renderer.draw(snapshot, kSmallCamera, overhead_camera());
  EXPECT_EQ(renderer.read_rgb().rgb, first.rgb);
  EXPECT_EQ(renderer.read_depth().range_m, first_depth.range_m);
  Renderer other(default_scene());
  other.draw(snapshot, kSmallCamera, overhead_camera());
  EXPECT_EQ(other.read_rgb().rgb, first.rgb);
}

TEST(ContactFlash, TintsTheFrameRed) {
  Renderer& renderer = test::shared_renderer();
  SceneSnapshot snapshot = test::vehicle_at_known_pose();
  renderer.draw(snapshot, kSmallCamera, overhead_camera());
  const Eigen::Vector3d calm = rgb_at(renderer.read_rgb(), {5, 100});
  snapshot.contact_flash = true;
  renderer.draw(snapshot, kSmallCamera, overhead_camera());
  const Eigen::Vector3d flash = rgb_at(renderer.read_rgb(), {5, 100});
  EXPECT_GT(flash.x() - flash.y(), calm.x() - calm.y() + 30);
}

}  // namespace
}  // namespace quadsim
