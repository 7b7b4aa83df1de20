#include "quadsim/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <optional>
#include <string>
#include <vector>

#include "quadsim/render/detail/gl_context.hpp"
#include "quadsim/render/detail/gl_objects.hpp"
#include "quadsim/render/detail/hud.hpp"
#include "quadsim/render/detail/primitives.hpp"
#include "quadsim/render/detail/shaders.hpp"
#include "quadsim/render/render_error.hpp"

namespace quadsim {
namespace {

// Surface shader modes (u_mode).
constexpr int kLit = 0;
constexpr int kUnlit = 1;
constexpr int kGround = 2;

constexpr GLint kShadowUnit = 0;
constexpr GLint kGlyphUnit = 1;

// Light "camera" distance from the shadowed centre; the map covers depths [0, 2 D] [m].
constexpr double kLightDistance_m = 60.0;
// Propeller blade drawn over each rotor disc so the visual spin can be seen: length as a
// fraction of the disc diameter, chord and thickness [m], and its height above the disc [m].
constexpr float kBladeSpan = 0.92f;
constexpr float kBladeChord_m = 0.022f;
constexpr float kBladeThickness_m = 0.003f;
constexpr float kBladeLift_m = 0.0005f;
// The set-point ring's width as a fraction of its radius, and how far marks on the ground
// are lifted off it so that they do not flicker against it [m].
constexpr float kRingWidth = 0.12f;
constexpr float kGroundMarkLift_m = 0.004f;

void set(GLint location, const Eigen::Matrix4f& m) { glUniformMatrix4fv(location, 1, GL_FALSE, m.data()); }
void set(GLint location, const Eigen::Vector3f& v) { glUniform3fv(location, 1, v.data()); }
void set(GLint location, const Eigen::Vector3d& v) { set(location, Eigen::Vector3f(v.cast<float>())); }

Eigen::Matrix4d view_matrix(const CameraPose& pose) {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = pose.R_WC.transpose();
  view.topRightCorner<3, 1>() = -pose.R_WC.transpose() * pose.p_WC;
  return view;
}

// Where the visible vehicles are in the image [px].
HudAvoid vehicles_on_screen_px(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose) {
  HudAvoid out;
  for (std::size_t v = 0; v < snapshot.vehicles.size(); ++v) {
    if (!snapshot.vehicles[v].visible) continue;
    if (const std::optional<Eigen::Vector2d> px = project_px(intrinsics, pose, snapshot.vehicles[v].p_W)) {
      (static_cast<int>(v) == snapshot.focus ? out.followed_px : out.others_px).push_back(*px);
    }
  }
  return out;
}

// Perspective projection of camera frame C (x right, y down, z forward). NDC y = -1 is
// image row 0, so glReadPixels returns rows top first with no flip; the price is a
// mirrored winding, handled by glFrontFace(GL_CW).
Eigen::Matrix4d projection_matrix(const CameraIntrinsics& intrinsics) {
  const double f_px = intrinsics.focal_px(), n = intrinsics.near_m, f = intrinsics.far_m;
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = 2.0 * f_px / intrinsics.width_px;
  projection(1, 1) = 2.0 * f_px / intrinsics.height_px;
  projection(2, 2) = (f + n) / (f - n);
  projection(2, 3) = -2.0 * f * n / (f - n);
  projection(3, 2) = 1.0;
  return projection;
}

Eigen::Matrix4f rigid(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_W) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = q_W.toRotationMatrix();
  T.topRightCorner<3, 1>() = p_W;
  return T.cast<float>();
}

// A unit mesh scaled along W's axes and moved to centre_W.
Eigen::Matrix4f placed(const Eigen::Vector3f& centre_W, const Eigen::Vector3f& scale) {
  return (Eigen::Translation3f(centre_W) * Eigen::Scaling(scale)).matrix();
}

Eigen::Matrix4f spin_about_z(const Eigen::Vector3f& hub_B, float angle_rad) {
  Eigen::Affine3f T = Eigen::Translation3f(hub_B) * Eigen::AngleAxisf(angle_rad, Eigen::Vector3f::UnitZ());
  return T.matrix();
}

int rotor_index(const std::string& part_name) {
  const std::string prefix = "rotor_";
  if (part_name.rfind(prefix, 0) != 0 || part_name.size() <= prefix.size()) return -1;
  const int number = part_name[prefix.size()] - '0';
  return number >= 1 && number <= 4 ? number - 1 : -1;
}

MeshPart ground_quad(float half_size_m) {
  MeshPart quad;
  quad.name = "ground";
  for (const auto& [x, y] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}}) {
    quad.positions_m.emplace_back(x * half_size_m, y * half_size_m, 0.0f);
    quad.normals.emplace_back(Eigen::Vector3f::UnitZ());
  }
  quad.indices = {0, 1, 2, 0, 2, 3};
  return quad;
}

// The triangles of an obstacle in its frame O: a loaded mesh keeps its parts and colours,
// a primitive becomes one part in the obstacle's colour.
std::vector<MeshPart> obstacle_parts(const SceneObstacle& obstacle) {
  struct Visitor {
    const Eigen::Vector3f& rgb;
    std::vector<MeshPart> one(MeshPart part) const {
      part.rgb = rgb;
      return {std::move(part)};
    }
    std::vector<MeshPart> operator()(const BoxShape& s) const { return one(box_mesh(s.half_extents_m.cast<float>())); }
    std::vector<MeshPart> operator()(const SphereShape& s) const {
      return one(sphere_mesh(static_cast<float>(s.radius_m)));
    }
    std::vector<MeshPart> operator()(const CylinderShape& s) const {
      return one(cylinder_mesh(static_cast<float>(s.radius_m), static_cast<float>(s.half_height_m)));
    }
    std::vector<MeshPart> operator()(const CapsuleShape& s) const {
      return one(capsule_mesh(static_cast<float>(s.radius_m), static_cast<float>(s.half_height_m)));
    }
    std::vector<MeshPart> operator()(const MeshShape& s) const {
      return load_mesh(find_file(s.file).file, static_cast<float>(s.scale)).parts;
    }
  };
  return std::visit(Visitor{obstacle.rgb}, obstacle.obstacle.shape);
}

// Shadow map side: the image's longer side rounded down to a power of two (1024 at 720p:
// 2.3 cm texels over the 24 m square), and small for tiny sensor images, where clearing a
// large map would cost more than the rest of the frame [px].
int shadow_map_size(int width_px, int height_px) {
  return std::clamp(static_cast<int>(std::bit_floor(static_cast<unsigned>(std::max(width_px, height_px)))), 256, 2048);
}

GlRenderbuffer make_renderbuffer(GLenum format, int width_px, int height_px) {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  glBindRenderbuffer(GL_RENDERBUFFER, id);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width_px, height_px);
  return GlRenderbuffer(id);
}

GlFramebuffer make_framebuffer() {
  GLuint id = 0;
  glGenFramebuffers(1, &id);
  glBindFramebuffer(GL_FRAMEBUFFER, id);
  return GlFramebuffer(id);
}

void require_complete(const char* what) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string("GL: incomplete framebuffer for ") + what);
  }
}

}  // namespace

// What a Renderer owns, and the work behind its calls (renderer.hpp documents them).
class Renderer::Impl {
 public:
  Impl(const SceneDescription& scene, Palette palette);
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void draw(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose);
  void finish();
  void read_rgb(RgbImage& image);
  RgbImage read_rgb();
  void read_depth(DepthImage& image);
  DepthImage read_depth();

 private:
  struct VehiclePart {
    GpuMesh mesh;
    int rotor = -1;  // 0..3 for rotor_1..rotor_4
  };
  // One vehicle mesh on the GPU, with where its propeller blades spin.
  struct VehicleModel {
    const MeshAsset* source = nullptr;
    std::vector<VehiclePart> parts;
    std::array<Eigen::Vector3f, 4> rotor_hub_B{};  // blade centres; spin axes pass through them along z_B [m]
    std::array<float, 4> blade_span_m{};           // tip to tip [m]
    std::array<Eigen::Vector3f, 4> blade_rgb{};
    std::array<bool, 4> has_rotor{};
    float footprint_radius_m = 0.0f;  // farthest vertex from the z_B axis [m]
  };
  struct PlacedMesh {
    GpuMesh mesh;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // object to world
  };
  struct VehicleDraw {
    const GpuMesh* mesh;
    Eigen::Matrix4f model;  // object to world
    Eigen::Vector3f rgb;
    float alpha;
  };
  struct Targets;

  void upload_scene(const SceneDescription& scene);
  VehicleModel upload_vehicle(const MeshAsset& mesh) const;
  void ensure_targets(int width_px, int height_px);
  Eigen::Matrix4f light_view_proj(const Eigen::Vector3d& centre_W) const;
  // Every part and propeller blade of every visible vehicle, posed for this snapshot.
  std::vector<VehicleDraw> vehicle_draws(const SceneSnapshot& snapshot) const;
  void add_vehicle_draws(const VehicleModel& model, const VehicleSnapshot& vehicle,
                         std::vector<VehicleDraw>& draws) const;
  void draw_shadow_casters(const std::vector<VehicleDraw>& vehicle, const Eigen::Matrix4f& light_vp);
  void draw_surfaces(const SceneSnapshot& snapshot, const std::vector<VehicleDraw>& vehicle, const CameraPose& pose);
  void draw_sky(const Eigen::Matrix4f& view_proj);
  void draw_translucent(const std::vector<VehicleDraw>& vehicle);
  void draw_trail(const std::vector<Eigen::Vector3d>& trail_W, const Eigen::Vector3f& rgb,
                  const Eigen::Vector3d& camera_W);
  void draw_set_points(const SceneSnapshot& snapshot);
  void draw_ground_markers(const SceneSnapshot& snapshot);
  void draw_overlay(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose);
  void draw_overlay_triangles(const std::vector<float>& xyuv, const Eigen::Vector4f& rgba, bool textured);
  void set_surface(const Eigen::Matrix4f& model, const Eigen::Vector3f& rgb, float alpha, int mode);

  OsMesaContext context_;  // first member: destroyed last, after every GL object
  Palette palette_;
  Eigen::Vector3d to_light_W_;
  double shadow_extent_m_;
  float checker_m_;
  GlProgram surface_, shadow_, sky_, overlay_;
  std::vector<VehicleModel> vehicle_models_;  // one per distinct mesh
  std::vector<std::size_t> model_of_vehicle_;  // per vehicle of the scene
  GpuMesh blade_;
  std::vector<PlacedMesh> obstacles_;
  GpuMesh ground_, ring_, disc_, unit_box_;
  GlVertexArray trail_vao_, overlay_vao_, empty_vao_;
  GlBuffer trail_vbo_, overlay_vbo_;
  std::unique_ptr<Targets> targets_;
  std::optional<GlyphAtlas> hud_font_;
  std::vector<float> scratch_;
};

// Off-screen colour + range + depth at the image size, and the shadow map.
struct Renderer::Impl::Targets {
  int width_px = 0, height_px = 0, shadow_px = 0;
  GlFramebuffer framebuffer;
  GlRenderbuffer colour, range, depth;
  GlFramebuffer shadow_framebuffer;
  GlTexture shadow_map;
};

Renderer::Impl::Impl(const SceneDescription& scene, Palette palette)
    : palette_(std::move(palette)),
      to_light_W_(-scene.light_dir_W.normalized()),
      shadow_extent_m_(scene.shadow_extent_m),
      checker_m_(static_cast<float>(scene.checker_size_m)),
      surface_("surface", shaders::kSurfaceVertex, shaders::kSurfaceFragment),
      shadow_("shadow", shaders::kShadowVertex, shaders::kShadowFragment),
      sky_("sky", shaders::kSkyVertex, shaders::kSkyFragment),
      overlay_("overlay", shaders::kOverlayVertex, shaders::kOverlayFragment),
      blade_(upload(box_mesh({0.5f, 0.5f * kBladeChord_m, 0.5f * kBladeThickness_m}))),
      ground_(upload(ground_quad(static_cast<float>(scene.ground_half_size_m)))),
      ring_(upload(annulus_mesh(1.0f - kRingWidth, 1.0f))),
      disc_(upload(annulus_mesh(0.0f, 1.0f))),
      unit_box_(upload(box_mesh(Eigen::Vector3f::Ones()))),
      trail_vao_(make_vertex_array()),
      overlay_vao_(make_vertex_array()),
      empty_vao_(make_vertex_array()),
      trail_vbo_(make_buffer()),
      overlay_vbo_(make_buffer()) {
  upload_scene(scene);
  glBindVertexArray(trail_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, trail_vbo_.id());
  declare_position_normal_layout();
  glBindVertexArray(overlay_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo_.id());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 4 * sizeof(float), reinterpret_cast<const void*>(2 * sizeof(float)));
  glBindVertexArray(0);
  check_gl("Renderer set-up");
}

Renderer::Impl::~Impl() {
  // Members release GL names after this body; they need the context current.
  try {
    context_.make_current();
  } catch (const RenderError&) {
    // Nothing left to do: the context is going away with everything in it.
  }
}

Renderer::Impl::VehicleModel Renderer::Impl::upload_vehicle(const MeshAsset& mesh) const {
  VehicleModel model;
  model.source = &mesh;
  for (const MeshPart& part : mesh.parts) {
    const int rotor = rotor_index(part.name);
    if (rotor >= 0) {
      Eigen::AlignedBox3f bounds;
      for (const Eigen::Vector3f& p : part.positions_m) bounds.extend(p);
      model.rotor_hub_B[rotor] = {bounds.center().x(), bounds.center().y(),
                                  bounds.max().z() + 0.5f * kBladeThickness_m + kBladeLift_m};
      model.blade_span_m[rotor] = kBladeSpan * bounds.sizes().x();
      model.blade_rgb[rotor] = 0.45f * part.rgb;
      model.has_rotor[rotor] = true;
    }
    for (const Eigen::Vector3f& p : part.positions_m) {
      model.footprint_radius_m = std::max(model.footprint_radius_m, p.head<2>().norm());
    }
    model.parts.push_back({upload(part), rotor});
  }
  return model;
}

void Renderer::Impl::upload_scene(const SceneDescription& scene) {
  for (const std::shared_ptr<const MeshAsset>& mesh : scene.vehicles) {
    const auto same = std::find_if(vehicle_models_.begin(), vehicle_models_.end(),
                                   [&](const VehicleModel& m) { return m.source == mesh.get(); });
    model_of_vehicle_.push_back(static_cast<std::size_t>(same - vehicle_models_.begin()));
    if (same == vehicle_models_.end()) vehicle_models_.push_back(upload_vehicle(*mesh));
  }
  for (const SceneObstacle& obstacle : scene.obstacles) {
    const Eigen::Matrix4f model = rigid(obstacle.obstacle.p_W_m, obstacle.obstacle.q_WO);
    for (const MeshPart& part : obstacle_parts(obstacle)) obstacles_.push_back({upload(part), model});
  }
}

void Renderer::Impl::ensure_targets(int width_px, int height_px) {
  if (width_px < 1 || height_px < 1) throw RenderError("Renderer: image size must be at least 1x1");
  if (targets_ && targets_->width_px == width_px && targets_->height_px == height_px) return;
  auto targets = std::make_unique<Targets>();
  targets->width_px = width_px;
  targets->height_px = height_px;
  targets->framebuffer = make_framebuffer();
  targets->colour = make_renderbuffer(GL_RGBA8, width_px, height_px);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, targets->colour.id());
  targets->range = make_renderbuffer(GL_R32F, width_px, height_px);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, targets->range.id());
  targets->depth = make_renderbuffer(GL_DEPTH_COMPONENT24, width_px, height_px);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, targets->depth.id());
  const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, draw_buffers);
  require_complete("the image");

  targets->shadow_px = shadow_map_size(width_px, height_px);
  targets->shadow_map = make_texture();
  glBindTexture(GL_TEXTURE_2D, targets->shadow_map.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, targets->shadow_px, targets->shadow_px, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  targets->shadow_framebuffer = make_framebuffer();
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, targets->shadow_map.id(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  require_complete("the shadow map");
  targets_ = std::move(targets);
}

Eigen::Matrix4f Renderer::Impl::light_view_proj(const Eigen::Vector3d& centre_W) const {
  const CameraPose light = look_at(centre_W + kLightDistance_m * to_light_W_, centre_W);
  // Snap the centre to whole texels in the light's image plane, so the shadow edges do
  // not crawl as the vehicle moves.
  const double texel_m = 2.0 * shadow_extent_m_ / targets_->shadow_px;
  Eigen::Vector3d centre_L = light.R_WC.transpose() * centre_W;
  centre_L.x() = std::round(centre_L.x() / texel_m) * texel_m;
  centre_L.y() = std::round(centre_L.y() / texel_m) * texel_m;
  const Eigen::Vector3d snapped_W = light.R_WC * centre_L;
  const CameraPose snapped{snapped_W + kLightDistance_m * to_light_W_, light.R_WC};
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / shadow_extent_m_;
  ortho(1, 1) = 1.0 / shadow_extent_m_;
  ortho(2, 2) = 1.0 / kLightDistance_m;
  ortho(2, 3) = -1.0;
  return (ortho * view_matrix(snapped)).cast<float>();
}

std::vector<Renderer::Impl::VehicleDraw> Renderer::Impl::vehicle_draws(const SceneSnapshot& snapshot) const {
  if (snapshot.vehicles.size() != model_of_vehicle_.size()) {
    throw RenderError("Renderer::draw: the snapshot has " + std::to_string(snapshot.vehicles.size()) +
                      " vehicles, the scene " + std::to_string(model_of_vehicle_.size()));
  }
  std::vector<VehicleDraw> draws;
  for (std::size_t v = 0; v < snapshot.vehicles.size(); ++v) {
    if (snapshot.vehicles[v].visible) add_vehicle_draws(vehicle_models_[model_of_vehicle_[v]], snapshot.vehicles[v], draws);
  }
  return draws;
}

void Renderer::Impl::add_vehicle_draws(const VehicleModel& vehicle_model, const VehicleSnapshot& vehicle,
                                       std::vector<VehicleDraw>& draws) const {
  const Eigen::Matrix4f T_WB = rigid(vehicle.p_W, vehicle.q_WB);
  std::array<Eigen::Matrix4f, 4> spin_B;
  for (int i = 0; i < 4; ++i) {
    spin_B[i] = spin_about_z(vehicle_model.rotor_hub_B[i], static_cast<float>(vehicle.rotor_angle_rad[i]));
  }
  for (const VehiclePart& part : vehicle_model.parts) {
    Eigen::Matrix4f model = T_WB;
    if (part.rotor >= 0) {
      model *= spin_B[part.rotor] *
               Eigen::Affine3f(Eigen::Translation3f(-vehicle_model.rotor_hub_B[part.rotor])).matrix();
    }
    draws.push_back({&part.mesh, model, part.mesh.rgb, part.mesh.alpha});
  }
  for (int i = 0; i < 4; ++i) {
    if (!vehicle_model.has_rotor[i]) continue;
    const Eigen::Matrix4f span = Eigen::Affine3f(Eigen::Scaling(vehicle_model.blade_span_m[i], 1.0f, 1.0f)).matrix();
    draws.push_back({&blade_, T_WB * spin_B[i] * span, vehicle_model.blade_rgb[i], 1.0f});
  }
}

void Renderer::Impl::draw(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose) {
  context_.make_current();
  ensure_targets(intrinsics.width_px, intrinsics.height_px);
  const std::vector<VehicleDraw> vehicle = vehicle_draws(snapshot);
  // The shadow map follows the focused vehicle (the origin in a scene without vehicles).
  const Eigen::Vector3d shadow_centre_W = snapshot.vehicles.empty() ? Eigen::Vector3d::Zero() : snapshot.focused().p_W;
  const Eigen::Matrix4f light_vp = light_view_proj(shadow_centre_W);
  draw_shadow_casters(vehicle, light_vp);

  glBindFramebuffer(GL_FRAMEBUFFER, targets_->framebuffer.id());
  glViewport(0, 0, targets_->width_px, targets_->height_px);
  glFrontFace(GL_CW);
  glDisable(GL_CULL_FACE);  // thin discs and meshes of unknown winding are seen from both sides
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);

  const Eigen::Matrix4f view_proj = (projection_matrix(intrinsics) * view_matrix(pose)).cast<float>();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  surface_.use();
  set(surface_.uniform("u_view_proj"), view_proj);
  set(surface_.uniform("u_light_view_proj"), light_vp);
  set(surface_.uniform("u_camera_W"), pose.p_WC);
  set(surface_.uniform("u_to_light_W"), to_light_W_);
  set(surface_.uniform("u_horizon"), palette_.sky_horizon);
  glUniform1f(surface_.uniform("u_fog_m"), palette_.fog_distance_m);
  glUniform1f(surface_.uniform("u_checker_m"), checker_m_);
  // 1.5 texels of depth in light units (the map spans 2 D metres of depth).
  glUniform1f(surface_.uniform("u_shadow_bias"),
              static_cast<float>(1.5 * 2.0 * shadow_extent_m_ / targets_->shadow_px / (2.0 * kLightDistance_m)));
  glActiveTexture(GL_TEXTURE0 + kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, targets_->shadow_map.id());
  glUniform1i(surface_.uniform("u_shadow_map"), kShadowUnit);
  draw_surfaces(snapshot, vehicle, pose);
  draw_sky(view_proj);
  draw_ground_markers(snapshot);
  draw_translucent(vehicle);
  draw_overlay(snapshot, intrinsics, pose);
  check_gl("Renderer::draw");
}

void Renderer::Impl::draw_shadow_casters(const std::vector<VehicleDraw>& vehicle, const Eigen::Matrix4f& light_vp) {
  glBindFramebuffer(GL_FRAMEBUFFER, targets_->shadow_framebuffer.id());
  glViewport(0, 0, targets_->shadow_px, targets_->shadow_px);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClear(GL_DEPTH_BUFFER_BIT);
  // Slope-scaled offset against acne on surfaces lit at grazing angles; the constant
  // u_shadow_bias handles the rest.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 2.0f);
  shadow_.use();
  set(shadow_.uniform("u_light_view_proj"), light_vp);
  const GLint model = shadow_.uniform("u_model");
  for (const VehicleDraw& part : vehicle) {
    set(model, part.model);
    part.mesh->draw();
  }
  for (const PlacedMesh& obstacle : obstacles_) {
    set(model, obstacle.model);
    obstacle.mesh.draw();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::set_surface(const Eigen::Matrix4f& model, const Eigen::Vector3f& rgb, float alpha, int mode) {
  set(surface_.uniform("u_model"), model);
  set(surface_.uniform("u_albedo"), rgb);
  glUniform1f(surface_.uniform("u_alpha"), alpha);
  glUniform1i(surface_.uniform("u_mode"), mode);
}

void Renderer::Impl::draw_surfaces(const SceneSnapshot& snapshot, const std::vector<VehicleDraw>& vehicle,
                                   const CameraPose& pose) {
  // Roughly front to back (vehicle, obstacles, ground), so early depth testing skips
  // shading the ground behind them.
  for (const VehicleDraw& part : vehicle) {
    if (part.alpha < 1.0f) continue;
    set_surface(part.model, part.rgb, part.alpha, kLit);
    part.mesh->draw();
  }
  for (const PlacedMesh& obstacle : obstacles_) {
    set_surface(obstacle.model, obstacle.mesh.rgb, 1.0f, kLit);
    obstacle.mesh.draw();
  }
  set_surface(Eigen::Matrix4f::Identity(), Eigen::Vector3f::Ones(), 1.0f, kGround);
  ground_.draw();

  draw_set_points(snapshot);
  for (std::size_t v = 0; v < snapshot.vehicles.size() && !palette_.trails.empty(); ++v) {
    draw_trail(snapshot.vehicles[v].trail_W, palette_.trails[v % palette_.trails.size()], pose.p_WC);
  }
}

void Renderer::Impl::draw_set_points(const SceneSnapshot& snapshot) {
  const float footprint_m = snapshot.vehicles.empty()
                                ? 0.25f
                                : vehicle_models_[model_of_vehicle_[static_cast<std::size_t>(snapshot.focus)]].footprint_radius_m;
  const float ring_m = palette_.marker_ring_scale * footprint_m, half_width_m = 0.5f * palette_.marker_line_width_m;
  const auto bar = [&](const Eigen::Vector3f& centre_W, const Eigen::Vector3f& half_extents_m) {
    set_surface(placed(centre_W, half_extents_m), palette_.marker, 1.0f, kUnlit);
    unit_box_.draw();
  };
  for (const Eigen::Vector3d& marker_W : snapshot.markers_W) {
    const Eigen::Vector3f p = marker_W.cast<float>();
    set_surface(placed(p, {ring_m, ring_m, 1.0f}), palette_.marker, 1.0f, kUnlit);
    ring_.draw();
    // A reticle on the ground below: four bars from half the ring's radius to all of it.
    for (const Eigen::Vector2f& along : {Eigen::Vector2f(1, 0), Eigen::Vector2f(-1, 0), Eigen::Vector2f(0, 1), Eigen::Vector2f(0, -1)}) {
      const Eigen::Vector2f centre = p.head<2>() + 0.75f * ring_m * along;
      const Eigen::Vector2f half = 0.25f * ring_m * along.cwiseAbs() + half_width_m * along.reverse().cwiseAbs();
      bar({centre.x(), centre.y(), kGroundMarkLift_m}, {half.x(), half.y(), 0.5f * kGroundMarkLift_m});
    }
    // The pole stops a footprint below the set point, short of a vehicle holding it.
    const float pole_top_m = p.z() - footprint_m;
    if (pole_top_m > 0.0f) bar({p.x(), p.y(), 0.5f * pole_top_m}, {0.5f * half_width_m, 0.5f * half_width_m, 0.5f * pole_top_m});
  }
}

void Renderer::Impl::draw_ground_markers(const SceneSnapshot& snapshot) {
  surface_.use();  // after the sky's program
  glEnablei(GL_BLEND, 0);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (std::size_t v = 0; v < snapshot.vehicles.size(); ++v) {
    const VehicleSnapshot& vehicle = snapshot.vehicles[v];
    if (!vehicle.visible || vehicle.p_W.z() < 0.0) continue;
    const float r_m = vehicle_models_[model_of_vehicle_[v]].footprint_radius_m;
    const Eigen::Vector3f p = vehicle.p_W.cast<float>();
    set_surface(placed({p.x(), p.y(), kGroundMarkLift_m}, {r_m, r_m, 1.0f}), Eigen::Vector3f::Zero(),
                palette_.ground_marker_alpha, kUnlit);
    disc_.draw();
    // The drop line, up to the hub: where the ground below is out of the picture (a chase
    // view at 5 m), it still shows how high the vehicle flies.
    const float half_width_m = 0.5f * palette_.marker_line_width_m;
    set_surface(placed({p.x(), p.y(), 0.5f * p.z()}, {half_width_m, half_width_m, 0.5f * p.z()}), Eigen::Vector3f::Zero(),
                palette_.ground_marker_alpha, kUnlit);
    unit_box_.draw();
  }
  glDisablei(GL_BLEND, 0);
}

void Renderer::Impl::draw_sky(const Eigen::Matrix4f& view_proj) {
  // After the opaque surfaces, at the far plane: early depth testing shades only the
  // pixels nothing else covered (most of the screen is ground in a chase view).
  glDepthMask(GL_FALSE);
  sky_.use();
  set(sky_.uniform("u_inverse_view_proj"), Eigen::Matrix4f(view_proj.inverse()));
  set(sky_.uniform("u_zenith"), palette_.sky_zenith);
  set(sky_.uniform("u_horizon"), palette_.sky_horizon);
  glBindVertexArray(empty_vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

void Renderer::Impl::draw_translucent(const std::vector<VehicleDraw>& vehicle) {
  // Rotor discs last, blended over everything behind them. Only the colour attachment
  // blends: the range attachment keeps the nearest surface's range.
  surface_.use();
  glEnablei(GL_BLEND, 0);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (const VehicleDraw& part : vehicle) {
    if (part.alpha >= 1.0f) continue;
    set_surface(part.model, part.rgb, part.alpha, kLit);
    part.mesh->draw();
  }
  glDisablei(GL_BLEND, 0);
}

void Renderer::Impl::draw_trail(const std::vector<Eigen::Vector3d>& trail_W, const Eigen::Vector3f& rgb,
                                const Eigen::Vector3d& camera_W) {
  if (trail_W.size() < 2) return;
  // A camera-facing ribbon of constant width in metres, as a triangle strip.
  scratch_.clear();
  Eigen::Vector3d side_W = Eigen::Vector3d::UnitZ();
  for (std::size_t i = 0; i < trail_W.size(); ++i) {
    const Eigen::Vector3d tangent_W = trail_W[std::min(i + 1, trail_W.size() - 1)] - trail_W[i == 0 ? 0 : i - 1];
    const Eigen::Vector3d across_W = tangent_W.cross(trail_W[i] - camera_W);
    if (across_W.norm() > 1e-9) side_W = across_W.normalized();
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3f p = (trail_W[i] + sign * 0.5 * palette_.trail_width_m * side_W).cast<float>();
      scratch_.insert(scratch_.end(), {p.x(), p.y(), p.z(), 0.0f, 0.0f, 1.0f});
    }
  }
  set_surface(Eigen::Matrix4f::Identity(), rgb, 1.0f, kUnlit);
  glBindVertexArray(trail_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, trail_vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scratch_.size() * sizeof(float)), scratch_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(scratch_.size() / 6));
}

void Renderer::Impl::draw_overlay_triangles(const std::vector<float>& xyuv, const Eigen::Vector4f& rgba,
                                            bool textured) {
  glUniform4fv(overlay_.uniform("u_colour"), 1, rgba.data());
  glUniform1i(overlay_.uniform("u_textured"), textured ? 1 : 0);
  glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xyuv.size() * sizeof(float)), xyuv.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(xyuv.size() / 4));
}

void Renderer::Impl::draw_overlay(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics,
                                  const CameraPose& pose) {
  if (!snapshot.contact_flash && !snapshot.hud.enabled) return;
  const auto w = static_cast<float>(targets_->width_px), h = static_cast<float>(targets_->height_px);
  const auto rectangle = [](float x0, float y0, float x1, float y1) {
    return std::vector<float>{x0, y0, 0, 0, x1, y0, 0, 0, x1, y1, 0, 0, x0, y0, 0, 0, x1, y1, 0, 0, x0, y1, 0, 0};
  };
  glDisable(GL_DEPTH_TEST);
  glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // the overlay has no range
  glEnablei(GL_BLEND, 0);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  overlay_.use();
  glUniform2f(overlay_.uniform("u_viewport_px"), w, h);
  glBindVertexArray(overlay_vao_.id());
  if (snapshot.contact_flash) {
    draw_overlay_triangles(rectangle(0, 0, w, h),
                           Eigen::Vector4f(palette_.contact_flash.x(), palette_.contact_flash.y(),
                                           palette_.contact_flash.z(), palette_.contact_flash_alpha),
                           false);
  }
  if (snapshot.hud.enabled) {
    const int pixel_size = std::max(10, targets_->height_px / 40);
    if (!hud_font_ || hud_font_->pixel_size() != pixel_size) hud_font_.emplace(kHudFontPath, pixel_size);
    const std::vector<std::string> lines = hud_lines(snapshot);
    float width_px = 0.0f;
    for (const std::string& line : lines) width_px = std::max(width_px, hud_font_->text_width_px(line));
    const float margin_px = 0.5f * pixel_size;
    const Eigen::Vector2f box_px(2 * margin_px + width_px, 2 * margin_px + hud_font_->line_height_px() * lines.size());
    const Eigen::Vector2f at = hud_corner_px(vehicles_on_screen_px(snapshot, intrinsics, pose), box_px, {w, h}, margin_px);
    draw_overlay_triangles(rectangle(at.x(), at.y(), at.x() + box_px.x(), at.y() + box_px.y()),
                           Eigen::Vector4f(0, 0, 0, 0.45f), false);
    scratch_.clear();
    hud_font_->layout(lines, at.x() + margin_px, at.y() + margin_px, scratch_);
    glActiveTexture(GL_TEXTURE0 + kGlyphUnit);
    glBindTexture(GL_TEXTURE_2D, hud_font_->texture());
    glUniform1i(overlay_.uniform("u_glyphs"), kGlyphUnit);
    draw_overlay_triangles(scratch_, Eigen::Vector4f(1, 1, 1, 1), true);
  }
  glDisablei(GL_BLEND, 0);
  glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
}

void Renderer::Impl::finish() {
  context_.make_current();
  glFinish();
}

void Renderer::Impl::read_rgb(RgbImage& image) {
  context_.make_current();
  if (!targets_) throw RenderError("Renderer: read back before the first draw");
  image.width_px = targets_->width_px;
  image.height_px = targets_->height_px;
  image.rgb.resize(static_cast<std::size_t>(3) * image.width_px * image.height_px);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets_->framebuffer.id());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width_px, image.height_px, GL_RGB, GL_UNSIGNED_BYTE, image.rgb.data());
  check_gl("Renderer::read_rgb");
}

RgbImage Renderer::Impl::read_rgb() {
  RgbImage image;
  read_rgb(image);
  return image;
}

DepthImage Renderer::Impl::read_depth() {
  DepthImage image;
  read_depth(image);
  return image;
}

void Renderer::Impl::read_depth(DepthImage& image) {
  context_.make_current();
  if (!targets_) throw RenderError("Renderer: read back before the first draw");
  image.width_px = targets_->width_px;
  image.height_px = targets_->height_px;
  image.range_m.resize(static_cast<std::size_t>(image.width_px) * image.height_px);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, targets_->framebuffer.id());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width_px, image.height_px, GL_RED, GL_FLOAT, image.range_m.data());
  check_gl("Renderer::read_depth");
}

// --- The public face: every call goes to the implementation -------------------------------

Renderer::Renderer(const SceneDescription& scene, Palette palette)
    : impl_(std::make_unique<Impl>(scene, std::move(palette))) {}
Renderer::~Renderer() = default;
void Renderer::draw(const SceneSnapshot& snapshot, const CameraIntrinsics& intrinsics, const CameraPose& pose) {
  impl_->draw(snapshot, intrinsics, pose);
}
void Renderer::finish() { impl_->finish(); }
void Renderer::read_rgb(RgbImage& image) { impl_->read_rgb(image); }
RgbImage Renderer::read_rgb() { return impl_->read_rgb(); }
void Renderer::read_depth(DepthImage& image) { impl_->read_depth(image); }
DepthImage Renderer::read_depth() { return impl_->read_depth(); }

}  // namespace quadsim
