#pragma once
// GLSL 3.30 core sources. All colours are display values (0..1, written as-is).

namespace quadsim::shaders {

// Lit surfaces: vehicle, obstacles, markers, trail and the checkered ground. Writes
// colour to attachment 0 and the metric range to attachment 1.
extern const char* const kSurfaceVertex;
extern const char* const kSurfaceFragment;

// Depth only, from the light, for the shadow map.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;

// Sky gradient on a full-screen triangle; range +infinity.
extern const char* const kSkyVertex;
extern const char* const kSkyFragment;

// Screen-space overlay in pixel coordinates: HUD glyphs and boxes, contact flash.
extern const char* const kOverlayVertex;
extern const char* const kOverlayFragment;

}  // namespace quadsim::shaders
