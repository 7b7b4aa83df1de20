// A scenario's `expectations:` (docs/scenarios.md), read through the schema reader.

#include <sstream>

#include "quadsim/scenario/detail/readers.hpp"

namespace quadsim::schema {

namespace {

const Keys kExpectations{"no_collision", "collides_with", "final_position", "max_tilt", "min_clearance", "metric"};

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

// A body a vehicle can touch: an obstacle or the ground.
void check_body_name(const Value& v, const std::string& name, const WorldDesc& world) {
  Keys names{kGroundName};
  for (const Obstacle& o : world.obstacles) names.push_back(o.name);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    v.fail("no obstacle named " + in_quotes(name) + "; did you mean " + in_quotes(closest(name, names)) + "?");
  }
}

Expectation read_no_collision(const Value& v, const WorldDesc& world) {
  NoCollision e;
  if (v.is_scalar()) {
    if (!v.boolean()) v.fail(in_quotes(v.path()) + " must be true or a mapping (leave it out to allow contacts)");
  } else {
    const Map m(v, {"ignore", "after_s", "before_s"});
    if (m.has("ignore")) {
      const Value list = m.at("ignore");
      e.ignore = list.names();
      for (std::size_t i = 0; i < e.ignore.size(); ++i) check_body_name(list.element(i), e.ignore[i], world);
    }
    e.window = read_window(m);
  }
  std::string label = "no_collision" + describe(e.window);
  if (!e.ignore.empty()) label += " (ignoring " + join(Keys(e.ignore.begin(), e.ignore.end())) + ")";
  return {e, label};
}

Expectation read_collides_with(const Value& v, const WorldDesc& world) {
  CollidesWith e;
  if (v.is_scalar()) {
    e.name = v.text();
    check_body_name(v, e.name, world);
  } else {
    const Map m(v, {"name", "part", "after_s", "before_s"});
    e.name = m.text("name");
    check_body_name(m.at("name"), e.name, world);
    if (m.has("part")) e.part = m.text("part");
    e.window = read_window(m);
  }
  return {e, "collides_with " + e.name + (e.part.empty() ? "" : " (" + e.part + ")") + describe(e.window)};
}

Expectation read_final_position(const Value& v) {
  const Map m(v, {"p_W_m", "tolerance_m"});
  FinalPosition e;
  e.p_W_m = m.require("p_W_m").vector3();
  e.tolerance_m = m.number("tolerance_m", e.tolerance_m, kPositive);
  std::ostringstream label;
  label << "final_position (" << e.p_W_m.x() << ", " << e.p_W_m.y() << ", " << e.p_W_m.z() << ") +- " << e.tolerance_m
        << " m";
  return {e, label.str()};
}

Expectation read_max_tilt(const Value& v) {
  MaxTilt e;
  const Range range{0.0, 180.0, true};
  if (v.is_scalar()) {
    e.max_deg = v.number(range);
  } else {
    const Map m(v, {"max_deg", "after_s", "before_s"});
    e.max_deg = m.required_number("max_deg", range);
    e.window = read_window(m);
  }
  return {e, "max_tilt " + format_number(e.max_deg) + " deg" + describe(e.window)};
}

// Clearance is analytic, so only primitive obstacles qualify.
Expectation read_min_clearance(const Value& v, const WorldDesc& world) {
  const Map m(v, {"obstacles", "min_m"});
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
  return {e, "min_clearance " + format_number(e.min_m) + " m to " + join(Keys(e.obstacles.begin(), e.obstacles.end()))};
}

Expectation read_metric(const Value& v) {
  const Map m(v, {"signal", "name", "max", "settling_band", "window_s", "after_s", "before_s"});
  MetricBound e;
  e.signal = read_enum<TrackedSignal>(m.require("signal"));
  e.metric = read_enum<MetricKind>(m.require("name"));
  e.max = m.required_number("max", kNonNegative);
  e.settling_band = m.number("settling_band", e.settling_band, Range{0.0, 1.0, true});
  e.window_s = m.number("window_s", e.window_s, kPositive);
  e.window = read_window(m);
  return {e, std::string(name_of(e.signal)) + "." + std::string(name_of(e.metric)) + " <= " + format_number(e.max) +
                 describe(e.window)};
}

}  // namespace

std::vector<Expectation> read_expectations(const Map& root, const WorldDesc& world) {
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
    if (kind == "no_collision") out.push_back(read_no_collision(v, world));
    if (kind == "collides_with") out.push_back(read_collides_with(v, world));
    if (kind == "final_position") out.push_back(read_final_position(v));
    if (kind == "max_tilt") out.push_back(read_max_tilt(v));
    if (kind == "min_clearance") out.push_back(read_min_clearance(v, world));
    if (kind == "metric") out.push_back(read_metric(v));
  }
  return out;
}

}  // namespace quadsim::schema
