#pragma once
// Ground effect: a rotor near a surface below it makes more thrust at the same speed.
// Cheeseman and Bennett (1955, ARC R&M 3021), from the method of images:
//   T_IGE / T_OGE = 1 / (1 - (R / 4z)^2)
// at height z of the rotor above the surface, R the rotor radius (docs/model.md).
// It diverges at z = R / 4, so z is clipped at min_height_ratio R (a cap of 4/3 at the
// default 0.5), and the correction is shifted to reach exactly 1 at max_height_ratio R,
// where the surface is no longer looked for (1.0001 unshifted at the default 25):
//   ratio(z) = 1 / (1 - (R / 4z)^2 + (R / 4 z_max)^2),  z in [z_min, z_max]; 1 beyond.

#include "quadsim/fields/fields.hpp"

namespace quadsim {

struct GroundEffectParams {
  bool enabled = false;           // off by default: the paper's model has no ground effect
  double min_height_ratio = 0.5;  // z / R below which the ratio is held [-]
  double max_height_ratio = 25.0; // z / R from which there is no effect [-]
};

// The thrust ratio of a rotor of radius R [m] at height z_m [m] above the surface below
// it; no surface within max_height_ratio R: pass z_m = infinity.
double ground_effect_ratio(const GroundEffectParams& params, double rotor_radius_m, double z_m);

void describe(Binder& b, GroundEffectParams& g);

// Throws ConfigError naming the field (relative to the ground effect) for a non-physical value.
void validate(const GroundEffectParams& params);

}  // namespace quadsim
