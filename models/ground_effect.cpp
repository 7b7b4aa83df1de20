#include "quadsim/models/ground_effect.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "quadsim/models/config_error.hpp"

namespace quadsim {

double ground_effect_ratio(const GroundEffectParams& p, double R_m, double z_m) {
  if (!(z_m < p.max_height_ratio * R_m)) return 1.0;
  const double z_over_R = std::max(z_m / R_m, p.min_height_ratio);
  const double near = 1.0 / (4.0 * z_over_R);
  const double far = 1.0 / (4.0 * p.max_height_ratio);
  return 1.0 / (1.0 - near * near + far * far);
}

void validate(const GroundEffectParams& p) {
  const auto fail = [](const char* field, const char* rule, double got) {
    std::ostringstream why;
    why << rule << " (got " << got << ")";
    throw ConfigError(std::string("world.ground_effect.") + field, why.str());
  };
  // Above z / R = 1/4 the ratio is finite; 0.3 keeps the cap at 3.3.
  if (!(std::isfinite(p.min_height_ratio) && p.min_height_ratio >= 0.3)) {
    fail("min_height_ratio", "must be >= 0.3", p.min_height_ratio);
  }
  if (!(std::isfinite(p.max_height_ratio) && p.max_height_ratio > p.min_height_ratio)) {
    fail("max_height_ratio", "must be finite and above min_height_ratio", p.max_height_ratio);
  }
}

}  // namespace quadsim
