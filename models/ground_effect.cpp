#include "quadsim/models/ground_effect.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>


namespace quadsim {

double ground_effect_ratio(const GroundEffectParams& p, double R_m, double z_m) {
  if (!(z_m < p.max_height_ratio * R_m)) return 1.0;
  const double z_over_R = std::max(z_m / R_m, p.min_height_ratio);
  const double near = 1.0 / (4.0 * z_over_R);
  const double far = 1.0 / (4.0 * p.max_height_ratio);
  return 1.0 / (1.0 - near * near + far * far);
}

void describe(Binder& b, GroundEffectParams& g) {
  b(g.enabled, {"enabled", "-", kAny,
                "Cheeseman-Bennett ground effect per rotor, above the ground and the obstacles (the flat ground only on "
                "the analytical backend)"});
  // Above z / R = 1/4 the ratio is finite; 0.3 keeps the cap at 3.3.
  b(g.min_height_ratio, {"min_height_ratio", "-", {0.3, kInf}, "z / R below which the ratio is held (a cap of 4/3 at 0.5)"});
  b(g.max_height_ratio, {"max_height_ratio", "-", kPositive, "z / R from which there is no effect; > min_height_ratio"});
}

void validate(const GroundEffectParams& p) {
  check_fields(p);
  if (!(p.max_height_ratio > p.min_height_ratio)) {
    std::ostringstream why;
    why << "must be above min_height_ratio (got " << p.max_height_ratio << ")";
    throw ConfigError(FieldPath() / "max_height_ratio", why.str());
  }
}

}  // namespace quadsim
