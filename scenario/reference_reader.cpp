// References (docs/scenarios.md, `reference`), read through the schema reader.

#include "quadsim/scenario/config_files.hpp"
#include "quadsim/scenario/detail/readers.hpp"

namespace quadsim::schema {

namespace {

const Keys kReferenceTypes{"axes", "waypoints", "circle", "helix", "figure_eight"};
const Keys kSignalTypes{"step", "sine", "ramp"};

Keys reference_keys(std::string_view type) {
  if (type == "axes") return {"type", "x", "y", "z", "psi", "phi", "theta", "attitude_direct"};
  if (type == "waypoints") return {"type", "waypoints", "travel_speed_m_s", "t_start_s"};
  if (type == "figure_eight") return {"type", "center_W", "half_width_m", "angular_rate_rad_s", "t_start_s", "psi_rad"};
  Keys keys{"type", "center_W", "radius_m", "angular_rate_rad_s", "phase_rad", "t_start_s", "psi_rad"};
  if (type == "helix") keys.push_back("climb_rate_m_s");
  return keys;
}

Keys signal_keys(std::string_view type) {
  if (type == "step") return {"type", "t_s", "initial", "final"};
  if (type == "sine") return {"type", "amplitude", "frequency_rad_s", "phase_rad", "offset"};
  return {"type", "t_start_s", "t_end_s", "initial", "final"};
}

ScalarSignal read_signal(const Value& v) {
  if (!v.is_map()) return v.number();
  std::string type;
  const Map m = tagged_map(v, "type", kSignalTypes, signal_keys, type);
  if (type == "step") return StepSignal{m.required_number("t_s"), m.number("initial", 0.0), m.required_number("final")};
  if (type == "sine") {
    return SineSignal{m.required_number("amplitude"), m.required_number("frequency_rad_s"), m.number("phase_rad", 0.0),
                      m.number("offset", 0.0)};
  }
  const double t_start_s = m.required_number("t_start_s");
  return RampSignal{t_start_s, m.required_number("t_end_s", Range{t_start_s, kInf, true}), m.number("initial", 0.0),
                    m.required_number("final")};
}

AxisReference read_axes(const Map& m) {
  AxisReference a;
  const auto signal = [&](std::string_view key, ScalarSignal& out) {
    if (m.has(key)) out = read_signal(m.at(key));
  };
  signal("x", a.x);
  signal("y", a.y);
  signal("z", a.z);
  signal("psi", a.psi);
  signal("phi", a.phi);
  signal("theta", a.theta);
  a.attitude_direct = m.boolean("attitude_direct", false);
  return a;
}

WaypointReference read_waypoints(const Map& m) {
  WaypointReference w;
  w.travel_speed_m_s = m.number("travel_speed_m_s", 0.0, kNonNegative);
  w.t_start_s = m.number("t_start_s", 0.0);
  const Value list = m.require("waypoints");
  if (!list.is_sequence() || list.size() == 0) list.fail(in_quotes(list.path()) + " must be a list of waypoints");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Map p = list.element(i).map({"p_W", "psi_rad", "dwell_s"});
    w.waypoints.push_back(
        {p.require("p_W").vector3(), p.number("psi_rad", 0.0), p.required_number("dwell_s", kNonNegative)});
  }
  return w;
}

HelixReference read_helix(const Map& m, bool climbs) {
  HelixReference h;
  h.center_W = m.require("center_W").vector3();
  h.radius_m = m.required_number("radius_m", kPositive);
  h.angular_rate_rad_s = m.required_number("angular_rate_rad_s");
  h.phase_rad = m.number("phase_rad", 0.0);
  h.climb_rate_m_s = climbs ? m.required_number("climb_rate_m_s") : 0.0;
  h.t_start_s = m.number("t_start_s", 0.0);
  h.psi_rad = m.number("psi_rad", 0.0);
  return h;
}

FigureEightReference read_figure_eight(const Map& m) {
  FigureEightReference f;
  f.center_W = m.require("center_W").vector3();
  f.half_width_m = m.required_number("half_width_m", kPositive);
  f.angular_rate_rad_s = m.required_number("angular_rate_rad_s");
  f.t_start_s = m.number("t_start_s", 0.0);
  f.psi_rad = m.number("psi_rad", 0.0);
  return f;
}

}  // namespace

ReferenceSpec read_reference(const Value& v) {
  std::string type;
  const Map m = tagged_map(v, "type", kReferenceTypes, reference_keys, type);
  if (type == "axes") return read_axes(m);
  if (type == "waypoints") return read_waypoints(m);
  if (type == "figure_eight") return read_figure_eight(m);
  return read_helix(m, type == "helix");
}

}  // namespace quadsim::schema

namespace quadsim {

ReferenceSpec load_reference(const std::filesystem::path& file) {
  return parse_reference(schema::Document::read(file, "reference file"), file);
}

ReferenceSpec parse_reference(const std::string& yaml, const std::filesystem::path& source) {
  const schema::Document doc(source, yaml, "reference");
  return schema::read_reference(doc.root());
}

}  // namespace quadsim
