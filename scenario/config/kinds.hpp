#pragma once
// What an expectation judges: which signal and which metric of it (docs/scenarios.md),
// with their names, the files' words (fields/fields.hpp EnumNames).

#include <array>
#include <string_view>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

enum class TrackedSignal { x, y, z, phi, theta, psi };
template <>
struct EnumNames<TrackedSignal> {
  static constexpr std::array<std::string_view, 6> names{"x", "y", "z", "phi", "theta", "psi"};
};

enum class MetricKind { overshoot_percent, settling_time_s, rise_time_s, steady_state_error, rms_error, max_error };
template <>
struct EnumNames<MetricKind> {
  static constexpr std::array<std::string_view, 6> names{"overshoot_percent",  "settling_time_s", "rise_time_s",
                                                         "steady_state_error", "rms_error",       "max_error"};
};

static_assert(name_of(TrackedSignal::psi) == "psi" && name_of(MetricKind::max_error) == "max_error",
              "each table lists its enum's enumerators in order");

}  // namespace quadsim
