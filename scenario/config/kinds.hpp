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

// The signal's unit: positions in metres, Euler angles in radians.
constexpr std::string_view unit_of(TrackedSignal s) { return s < TrackedSignal::phi ? "m" : "rad"; }

enum class MetricKind { overshoot_percent, settling_time_s, rise_time_s, steady_state_error, rms_error, max_error };
template <>
struct EnumNames<MetricKind> {
  static constexpr std::array<std::string_view, 6> names{"overshoot_percent",  "settling_time_s", "rise_time_s",
                                                         "steady_state_error", "rms_error",       "max_error"};
};

// A metric's unit: an error's is its signal's; the others' names end in theirs.
constexpr std::string_view unit_of(MetricKind m, TrackedSignal s) {
  switch (m) {
    case MetricKind::overshoot_percent: return "%";
    case MetricKind::settling_time_s:
    case MetricKind::rise_time_s: return "s";
    case MetricKind::steady_state_error:
    case MetricKind::rms_error:
    case MetricKind::max_error: break;
  }
  return unit_of(s);
}

static_assert(name_of(TrackedSignal::psi) == "psi" && name_of(MetricKind::max_error) == "max_error",
              "each table lists its enum's enumerators in order");

}  // namespace quadsim
