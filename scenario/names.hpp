#pragma once
// One table of names per enum: what the files, the command line, telemetry and
// summary.json call each enumerator. Every reader and writer goes through these.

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

// names[i] is the name of the enumerator with value i.
template <class Enum>
struct EnumNames;

template <>
struct EnumNames<Backend> {
  static constexpr std::array<std::string_view, 2> names{"bullet", "analytical"};
};
template <>
struct EnumNames<ControllerKind> {
  static constexpr std::array<std::string_view, 3> names{"pd", "fuzzy", "open_loop"};
};
template <>
struct EnumNames<MeasurementSource> {
  static constexpr std::array<std::string_view, 2> names{"truth", "sensors"};
};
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
struct EnumNames<TNorm> {
  static constexpr std::array<std::string_view, 2> names{"product", "min"};
};
template <>
struct EnumNames<ContactPhase> {
  static constexpr std::array<std::string_view, 3> names{"begin", "persist", "end"};
};
template <>
struct EnumNames<StopReason> {
  static constexpr std::array<std::string_view, 5> names{"none", "duration", "stop_requested", "contact", "diverged"};
};
template <>
struct EnumNames<ShearLaw> {
  static constexpr std::array<std::string_view, 3> names{"none", "power", "log"};
};
template <>
struct EnumNames<TurbulenceIntensity> {
  static constexpr std::array<std::string_view, 3> names{"light", "moderate", "severe"};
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

template <class Enum>
constexpr std::string_view name_of(Enum e) {
  return EnumNames<Enum>::names[static_cast<std::size_t>(e)];
}

// The enumerator called `name`, if any.
template <class Enum>
constexpr std::optional<Enum> parse_name(std::string_view name) {
  const auto& names = EnumNames<Enum>::names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

// The enumerator called `name`, which must be one of the names.
template <class Enum>
constexpr Enum enum_named(std::string_view name) {
  return *parse_name<Enum>(name);
}

static_assert(name_of(Backend::analytical) == "analytical" && name_of(ControllerKind::open_loop) == "open_loop" &&
                  name_of(MeasurementSource::sensors) == "sensors" && name_of(TrackedSignal::psi) == "psi" &&
                  name_of(MetricKind::max_error) == "max_error" && name_of(TNorm::min) == "min" &&
                  name_of(ContactPhase::end) == "end" && name_of(StopReason::diverged) == "diverged" &&
                  name_of(Outcome::interrupted) == "interrupted" && name_of(Distribution::grid) == "grid" &&
                  name_of(VaryMode::offset) == "offset" && name_of(ActionMode::pilot) == "pilot",
              "each table lists its enum's enumerators in order");

}  // namespace quadsim
