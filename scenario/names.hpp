#pragma once
// The names of the scenario layer's enums (fields/fields.hpp EnumNames: each enum's table
// sits beside it), and every table's check that it lists its enum in order.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "quadsim/controllers/fuzzy.hpp"
#include "quadsim/engine/contact.hpp"
#include "quadsim/engine/sensors.hpp"
#include "quadsim/engine/sim.hpp"
#include "quadsim/scenario/kinds.hpp"

namespace quadsim {

template <>
struct EnumNames<TrackedSignal> {
  static constexpr std::array<std::string_view, 6> names{"x", "y", "z", "phi", "theta", "psi"};
};
template <>
struct EnumNames<MetricKind> {
  static constexpr std::array<std::string_view, 6> names{"overshoot_percent",  "settling_time_s", "rise_time_s",
                                                         "steady_state_error", "rms_error",       "max_error"};
};
template <>
struct EnumNames<Outcome> {
  static constexpr std::array<std::string_view, 4> names{"ok", "failed_expectations", "diverged", "interrupted"};
};

template <>
struct EnumNames<Distribution> {
  static constexpr std::array<std::string_view, 5> names{"normal", "uniform", "choice", "list", "grid"};
};
template <>
struct EnumNames<VaryMode> {
  static constexpr std::array<std::string_view, 3> names{"set", "scale", "offset"};
};

template <>
struct EnumNames<ActionMode> {
  static constexpr std::array<std::string_view, 4> names{"rotor_speeds", "thrust_rates", "control", "pilot"};
};

static_assert(name_of(Backend::analytical) == "analytical" &&
                  name_of(MeasurementSource::sensors) == "sensors" && name_of(TrackedSignal::psi) == "psi" &&
                  name_of(MetricKind::max_error) == "max_error" && name_of(TNorm::min) == "min" &&
                  name_of(ContactPhase::end) == "end" && name_of(StopReason::diverged) == "diverged" &&
                  name_of(Outcome::interrupted) == "interrupted" && name_of(Distribution::grid) == "grid" &&
                  name_of(VaryMode::offset) == "offset" && name_of(ActionMode::pilot) == "pilot",
              "each table lists its enum's enumerators in order");

}  // namespace quadsim
