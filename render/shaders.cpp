#include "quadsim/render/detail/shaders.hpp"

namespace quadsim::shaders {

const char* const kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;        // object to world; rotation and uniform scale only
uniform mat4 u_view_proj;
uniform mat4 u_light_view_proj;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_light_clip;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_light_clip = u_light_view_proj * world;
  gl_Position = u_view_proj * world;
}
)";

const char* const kSurfaceFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec4 v_light_clip;
uniform vec3 u_albedo;
uniform float u_alpha;
uniform int u_mode;          // 0 lit, 1 unlit (trail, markers), 2 lit checkered ground
uniform float u_checker_m;
uniform vec3 u_camera_W;
uniform vec3 u_to_light_W;   // unit, towards the sun
uniform vec3 u_horizon;
uniform float u_fog_m;       // distance at which fog reaches 63 %
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_bias;   // in light depth units, against self-shadowing acne
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_range_m;

// Box-filtered checker (exact integral of the square wave over the pixel footprint), so
// the far ground fades to mid-grey instead of aliasing into moire.
float checker(vec2 p) {
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}

float sunlit() {
  vec3 ndc = v_light_clip.xyz / v_light_clip.w * 0.5 + 0.5;
  if (any(lessThan(ndc.xy, vec2(0.0))) || any(greaterThan(ndc.xy, vec2(1.0)))) return 1.0;
  // One linearly filtered comparison: 2x2 percentage-closer filtering. More taps look
  // softer but cost most of the frame on llvmpipe, where the ground fills the screen.
  return texture(u_shadow_map, vec3(ndc.xy, ndc.z - u_shadow_bias));
}

void main() {
  float range_m = length(v_world - u_camera_W);
  o_range_m = range_m;
  if (u_mode == 1) {
    o_colour = vec4(u_albedo, u_alpha);
    return;
  }
  vec3 albedo = u_albedo;
  if (u_mode == 2) {
    albedo = mix(vec3(0.34, 0.44, 0.28), vec3(0.45, 0.55, 0.36), checker(v_world.xy / u_checker_m));
  }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float ambient = 0.40 + 0.10 * n.z;  // hemisphere: brighter from the sky
  float diffuse = max(dot(n, u_to_light_W), 0.0) * sunlit();
  vec3 lit = albedo * (ambient + 0.65 * diffuse);
  float fog = 1.0 - exp(-range_m / u_fog_m);
  o_colour = vec4(mix(lit, u_horizon, fog), u_alpha);
}
)";

const char* const kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * u_model * vec4(a_position, 1.0); }
)";

const char* const kShadowFragment = R"(#version 330 core
void main() {}
)";

const char* const kSkyVertex = R"(#version 330 core
uniform mat4 u_inverse_view_proj;
out vec3 v_ray_W;
void main() {
  // One triangle covering the screen, no vertex buffer needed.
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  // For a pinhole camera the unnormalised ray is linear in NDC, so it can be interpolated
  // and only normalised per fragment.
  vec4 near_W = u_inverse_view_proj * vec4(ndc, -1.0, 1.0);
  vec4 far_W = u_inverse_view_proj * vec4(ndc, 1.0, 1.0);
  v_ray_W = far_W.xyz / far_W.w - near_W.xyz / near_W.w;
  gl_Position = vec4(ndc, 1.0, 1.0);
}
)";

const char* const kSkyFragment = R"(#version 330 core
in vec3 v_ray_W;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out float o_range_m;
void main() {
  float elevation = clamp(normalize(v_ray_W).z, 0.0, 1.0);
  o_colour = vec4(mix(u_horizon, u_zenith, sqrt(elevation)), 1.0);
  o_range_m = uintBitsToFloat(0x7F800000u);  // +infinity
}
)";

const char* const kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;  // x right, y down, from the top-left corner
layout(location = 1) in vec2 a_uv;
uniform vec2 u_viewport_px;
out vec2 v_uv;
void main() {
  v_uv = a_uv;
  // Image rows are stored top first (see Renderer), so NDC y = -1 is the top row.
  gl_Position = vec4(2.0 * a_pixel / u_viewport_px - 1.0, 0.0, 1.0);
}
)";

const char* const kOverlayFragment = R"(#version 330 core
in vec2 v_uv;
uniform vec4 u_colour;
uniform int u_textured;
uniform sampler2D u_glyphs;
layout(location = 0) out vec4 o_colour;
void main() {
  float coverage = u_textured == 1 ? texture(u_glyphs, v_uv).r : 1.0;
  o_colour = vec4(u_colour.rgb, u_colour.a * coverage);
}
)";

}  // namespace quadsim::shaders
