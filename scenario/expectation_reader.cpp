// A scenario's `expectations:` (docs/scenarios.md), read through the schema reader.

#include <sstream>

#include "quadsim/scenario/detail/readers.hpp"

namespace quadsim::schema {

namespace {

const Keys kExpectations{"no_collision", "collides_with", "final_position", "max_tilt",
                         "min_clearance", "metric",        "min_separation"};

// What an expectation may name: the world's bodies and the vehicles.
struct Names {
  const WorldDesc& world;
  const std::vector<std::string>& vehicles;
  bool several() const { return vehicles.size() > 1; }
};

// The expectation's own keys, and 'vehicle' with several vehicles.
Keys with_vehicle(Keys keys, const Names& names) {
  if (names.several()) keys.push_back("vehicle");
  return keys;
}

// The vehicle a mapping names, else every vehicle (or the only one); `required` with
// several vehicles when judging all of them has no meaning.
int read_vehicle(const Value& v, const Names& names, bool required) {
  if (!names.several()) return 0;
  if (!v.is_map()) {
    if (required) v.fail(in_quotes(v.path()) + " needs a 'vehicle' with several vehicles");
    return kAllVehicles;
  }
  const Value name_value = v.child("vehicle");
  if (!name_value.present()) {
    if (required) v.fail(in_quotes(v.path()) + " needs a 'vehicle' with several vehicles");
    return kAllVehicles;
  }
  const std::string name = name_value.text();
  const auto& list = names.vehicles;
  const auto it = std::find(list.begin(), list.end(), name);
  if (it == list.end()) {
    name_value.fail("no vehicle named " + in_quotes(name) + "; did you mean " +
                    in_quotes(closest(name, Keys(list.begin(), list.end()))) + "?");
  }
  return static_cast<int>(it - list.begin());
}

std::string describe(const TimeWindow& w) {
  if (w.after_s == 0.0 && w.before_s == kInf) return "";
  if (w.before_s == kInf) return " after " + format_number(w.after_s) + " s";
  return " in [" + format_number(w.after_s) + ", " + format_number(w.before_s) + "] s";
}

TimeWindow read_window(const Map& m) {
  TimeWindow w;
  w.after_s = m.number("after_s", w.after_s, kNonNegative);
  w.before_s = m.number("before_s", w.before_s, Range{w.after_s, kInf, false});
  return w;
}

// A body a vehicle can touch: an obstacle, the ground, or another vehicle.
void check_body_name(const Value& v, const std::string& name, const Names& names) {
  Keys bodies{kGroundName};
  for (const Obstacle& o : names.world.obstacles) bodies.push_back(o.name);
  if (names.several()) bodies.insert(bodies.end(), names.vehicles.begin(), names.vehicles.end());
  if (std::find(bodies.begin(), bodies.end(), name) == bodies.end()) {
    const char* what = names.several() ? "no obstacle or vehicle named " : "no obstacle named ";
    v.fail(what + in_quotes(name) + "; did you mean " + in_quotes(closest(name, bodies)) + "?");
  }
}

Expectation read_no_collision(const Value& v, const Names& names) {
  NoCollision e;
  if (v.is_scalar()) {
    if (!v.boolean()) v.fail(in_quotes(v.path()) + " must be true or a mapping (leave it out to allow contacts)");
  } else {
    const Map m(v, with_vehicle({"ignore", "after_s", "before_s"}, names));
    if (m.has("ignore")) {
      const Value list = m.at("ignore");
      e.ignore = list.names();
      for (std::size_t i = 0; i < e.ignore.size(); ++i) check_body_name(list.element(i), e.ignore[i], names);
    }
    e.window = read_window(m);
  }
  std::string label = "no_collision" + describe(e.window);
  if (!e.ignore.empty()) label += " (ignoring " + join(Keys(e.ignore.begin(), e.ignore.end())) + ")";
  return {e, label, read_vehicle(v, names, false)};
}

Expectation read_collides_with(const Value& v, const Names& names) {
  CollidesWith e;
  if (v.is_scalar()) {
    e.name = v.text();
    check_body_name(v, e.name, names);
  } else {
    const Map m(v, with_vehicle({"name", "part", "after_s", "before_s"}, names));
    e.name = m.text("name");
    check_body_name(m.at("name"), e.name, names);
    if (m.has("part")) e.part = m.text("part");
    e.window = read_window(m);
  }
  const int vehicle = read_vehicle(v, names, false);
  if (vehicle >= 0 && names.vehicles[static_cast<std::size_t>(vehicle)] == e.name) {
    v.child("name").fail("a vehicle cannot collide with itself");
  }
  return {e, "collides_with " + e.name + (e.part.empty() ? "" : " (" + e.part + ")") + describe(e.window), vehicle};
}

Expectation read_final_position(const Value& v, const Names& names) {
  const Map m(v, with_vehicle({"p_W_m", "tolerance_m"}, names));
  FinalPosition e;
  e.p_W_m = m.require("p_W_m").vector3();
  e.tolerance_m = m.number("tolerance_m", e.tolerance_m, kPositive);
  std::ostringstream label;
  label << "final_position (" << e.p_W_m.x() << ", " << e.p_W_m.y() << ", " << e.p_W_m.z() << ") +- " << e.tolerance_m
        << " m";
  return {e, label.str(), read_vehicle(v, names, true)};
}

Expectation read_max_tilt(const Value& v, const Names& names) {
  MaxTilt e;
  const Range range{0.0, 180.0, true};
  if (v.is_scalar()) {
    e.max_deg = v.number(range);
  } else {
    const Map m(v, with_vehicle({"max_deg", "after_s", "before_s"}, names));
    e.max_deg = m.required_number("max_deg", range);
    e.window = read_window(m);
  }
  return {e, "max_tilt " + format_number(e.max_deg) + " deg" + describe(e.window), read_vehicle(v, names, false)};
}

// Clearance is analytic, so only primitive obstacles qualify.
Expectation read_min_clearance(const Value& v, const Names& names) {
  const WorldDesc& world = names.world;
  const Map m(v, with_vehicle({"obstacles", "min_m"}, names));
  MinClearance e;
  e.min_m = m.required_number("min_m");
  Keys primitives;
  for (const Obstacle& o : world.obstacles) {
    if (!std::holds_alternative<MeshShape>(o.shape)) primitives.push_back(o.name);
  }
  if (m.has("obstacles")) {
    const Value list = m.at("obstacles");
    e.obstacles = list.names();
    for (std::size_t i = 0; i < e.obstacles.size(); ++i) {
      if (std::find(primitives.begin(), primitives.end(), e.obstacles[i]) != primitives.end()) continue;
      const Value at = list.element(i);
      if (primitives.empty())
        at.fail("min_clearance needs primitive obstacles (mesh obstacles have no analytic distance)");
      at.fail("no primitive obstacle named " + in_quotes(e.obstacles[i]) +
              " (mesh obstacles have no analytic distance); did you mean " +
              in_quotes(closest(e.obstacles[i], primitives)) + "?");
    }
  }
  if (e.obstacles.empty()) e.obstacles.assign(primitives.begin(), primitives.end());
  if (e.obstacles.empty()) v.fail("min_clearance: the world has no primitive obstacles");
  return {e, "min_clearance " + format_number(e.min_m) + " m to " + join(Keys(e.obstacles.begin(), e.obstacles.end())),
          read_vehicle(v, names, false)};
}

Expectation read_metric(const Value& v, const Names& names) {
  const Map m(v, with_vehicle({"signal", "name", "max", "min", "settling_band", "window_s", "after_s", "before_s"}, names));
  MetricBound e;
  e.signal = read_enum<TrackedSignal>(m.require("signal"));
  e.metric = read_enum<MetricKind>(m.require("name"));
  if (!m.has("max") && !m.has("min")) v.fail(in_quotes(v.path()) + " needs 'max', 'min' or both");
  e.max = m.number("max", e.max, kNonNegative);
  e.min = m.number("min", e.min, Range{0.0, e.max, false});
  e.settling_band = m.number("settling_band", e.settling_band, Range{0.0, 1.0, true});
  e.window_s = m.number("window_s", e.window_s, kPositive);
  e.window = read_window(m);
  const std::string metric = std::string(name_of(e.signal)) + "." + std::string(name_of(e.metric));
  std::string label = metric + " <= " + format_number(e.max);
  if (!m.has("max")) label = metric + " >= " + format_number(e.min);
  if (m.has("max") && m.has("min")) label = format_number(e.min) + " <= " + label;
  return {e, label + describe(e.window), read_vehicle(v, names, true)};
}

// Between the listed vehicles, else between every pair.
Expectation read_min_separation(const Value& v, const Names& names) {
  if (!names.several()) v.fail("min_separation needs at least two vehicles");
  const Map m(v, {"min_m", "vehicles"});
  MinSeparation e;
  e.min_m = m.required_number("min_m", kPositive);
  std::string which = "all pairs";
  if (m.has("vehicles")) {
    const Value list = m.at("vehicles");
    const std::vector<std::string> listed = list.names();
    if (listed.size() < 2) list.fail(in_quotes(list.path()) + " must name at least two vehicles");
    for (std::size_t i = 0; i < listed.size(); ++i) {
      const auto it = std::find(names.vehicles.begin(), names.vehicles.end(), listed[i]);
      if (it == names.vehicles.end()) {
        list.element(i).fail("no vehicle named " + in_quotes(listed[i]) + "; did you mean " +
                             in_quotes(closest(listed[i], Keys(names.vehicles.begin(), names.vehicles.end()))) + "?");
      }
      e.vehicles.push_back(static_cast<int>(it - names.vehicles.begin()));
    }
    which = join(Keys(listed.begin(), listed.end()));
  } else {
    for (std::size_t i = 0; i < names.vehicles.size(); ++i) e.vehicles.push_back(static_cast<int>(i));
  }
  return {e, "min_separation " + format_number(e.min_m) + " m (" + which + ")", kAllVehicles};
}

}  // namespace

std::vector<Expectation> read_expectations(const Map& root, const WorldDesc& world,
                                           const std::vector<std::string>& vehicles) {
  const Names names{world, vehicles};
  std::vector<Expectation> out;
  if (!root.has("expectations")) return out;
  const Value list = root.at("expectations");
  if (!list.is_sequence()) list.fail(in_quotes(list.path()) + " must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value item = list.element(i);
    const std::string one_key =
        in_quotes(item.path()) + " must be a mapping with one key (" + join(kExpectations) + ")";
    if (!item.is_map()) item.fail(one_key);
    const Map one(item, kExpectations);
    std::string kind;
    for (std::string_view k : kExpectations) {
      if (!one.has(k)) continue;
      if (!kind.empty()) item.fail(one_key);
      kind = k;
    }
    if (kind.empty()) item.fail(one_key);
    const Value v = one.at(kind);
    if (kind == "no_collision") out.push_back(read_no_collision(v, names));
    if (kind == "collides_with") out.push_back(read_collides_with(v, names));
    if (kind == "final_position") out.push_back(read_final_position(v, names));
    if (kind == "max_tilt") out.push_back(read_max_tilt(v, names));
    if (kind == "min_clearance") out.push_back(read_min_clearance(v, names));
    if (kind == "metric") out.push_back(read_metric(v, names));
    if (kind == "min_separation") out.push_back(read_min_separation(v, names));
    Expectation& e = out.back();
    if (names.several() && e.vehicle >= 0) e.label = vehicles[static_cast<std::size_t>(e.vehicle)] + ": " + e.label;
  }
  return out;
}

}  // namespace quadsim::schema
