// summary.json (the format is in docs/scenarios.md).

#include "quadsim/scenario/run/json_output.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/world/output_file.hpp"

#ifndef QUADSIM_BUILD_ID
#error "QUADSIM_BUILD_ID is defined by scenario/CMakeLists.txt"
#endif

namespace quadsim {

namespace {

Json vector3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json contact(const ContactEvent& c) {
  return {{"t_s", c.t_s},
          {"phase", name_of(c.phase)},
          {"other", c.other},
          {"part", c.part},
          {"p_W_m", vector3(c.p_W_m)},
          {"normal_impulse_N_s", c.normal_impulse_N_s},
          {"relative_speed_m_s", c.relative_speed_m_s}};
}

// Vehicle v's contacts with the ground and the obstacles (every vehicle's with one vehicle).
Json contacts(const std::vector<ContactEvent>& events, int v) {
  Json out = Json::array();
  for (const ContactEvent& c : events) {
    if (c.vehicle == v && c.other_vehicle < 0) out.push_back(contact(c));
  }
  return out;
}

// Contacts between two vehicles: both named, with both parts.
Json inter_vehicle_contacts(const RunReport& r) {
  Json out = Json::array();
  for (const ContactEvent& c : r.contacts) {
    if (c.other_vehicle < 0) continue;
    Json j = contact(c);
    j["vehicle"] = r.vehicles[static_cast<std::size_t>(c.vehicle)].name;
    j["other_part"] = c.other_part;
    out.push_back(std::move(j));
  }
  return out;
}

Json metrics(const std::vector<SignalMetrics>& signals) {
  Json out = Json::object();
  for (const SignalMetrics& m : signals) {
    Json& j = out[std::string(name_of(m.signal))];
    for (const auto& [name, value] : metric_fields(m)) j[std::string(name)] = value;
  }
  return out;
}

Json expectations(const std::vector<ExpectationResult>& results) {
  Json out = Json::array();
  for (const ExpectationResult& r : results) {
    out.push_back({{"label", r.label}, {"passed", r.passed}, {"measured", r.measured}, {"detail", r.detail}});
  }
  return out;
}

Json optional_time(const std::optional<double>& t_s) { return t_s ? Json(*t_s) : Json(nullptr); }

// Each fault with its telemetry column and when it began and ended (null: it did not).
Json faults(const RunReport& r) {
  Json out = Json::array();
  for (std::size_t i = 0; i < r.faults.size(); ++i) {
    const FaultReport& f = r.faults[i];
    out.push_back({{"column", "fault_" + std::to_string(i)},
                   {"kind", f.kind},
                   {"label", f.label},
                   {"vehicle", f.vehicle},
                   {"began_s", optional_time(f.state.began_s)},
                   {"ended_s", optional_time(f.state.ended_s)}});
  }
  return out;
}

// {"exchanges": 5000, ...}: what the vehicle's controller counted of itself (ClosedLoop::counters).
Json counters(const ControllerCounters& counted) {
  Json out = Json::object();
  for (const auto& [name, count] : counted) out[name] = count;
  return out;
}

// With several vehicles, "vehicles" holds what one vehicle's summary has at its top level.
Json vehicles(const RunReport& r) {
  Json out = Json::array();
  for (std::size_t v = 0; v < r.vehicles.size(); ++v) {
    const VehicleReport& vehicle = r.vehicles[v];
    out.push_back({{"name", vehicle.name},
                   {"telemetry", vehicle.telemetry_file},
                   {"controller", vehicle.controller},
                   {"vehicle_radius_m", vehicle.radius_m},
                   {"collisions", contacts(r.contacts, static_cast<int>(v))},
                   {"metrics", metrics(vehicle.metrics)}});
    if (!vehicle.controller_counters.empty()) out.back()["controller_counters"] = counters(vehicle.controller_counters);
  }
  return out;
}

// One vehicle's summary has its vehicle's fields at the top level, where they have always
// been; several vehicles' have them in "vehicles".
Json summary(const RunReport& r) {
  const VehicleReport* only = r.vehicles.size() == 1 ? &r.vehicles.front() : nullptr;
  Json j = {{"name", r.name},
            {"scenario", r.file.string()},
            {"status", name_of(r.outcome)},
            {"exit_code", exit_code(r.outcome, r.stop_signal)},
            {"stop_reason", name_of(r.status.reason)},
            {"stop_detail", r.status.detail},
            {"backend", name_of(r.backend)},
            {"quadsim", build_id()}};
  if (only) j["controller"] = only->controller;
  if (only && !only->controller_counters.empty()) j["controller_counters"] = counters(only->controller_counters);
  j["seed"] = r.seed;
  j["duration_s"] = r.duration_s;
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.real_time_factor;
  if (only) j["vehicle_radius_m"] = only->radius_m;
  j["expectations"] = expectations(r.expectations);
  if (only) {
    j["collisions"] = contacts(r.contacts, 0);
  } else {
    j["vehicles"] = vehicles(r);
    j["inter_vehicle_contacts"] = inter_vehicle_contacts(r);
  }
  j["collisions_not_listed"] = r.contacts_dropped;
  if (!r.faults.empty()) j["faults"] = faults(r);
  if (only) j["metrics"] = metrics(only->metrics);
  return j;
}

}  // namespace

const char* build_id() { return QUADSIM_BUILD_ID; }

std::string summary_json(const RunReport& r) { return summary(r).dump(2) + "\n"; }

void write_summary_json(const RunReport& r, const std::filesystem::path& file) { write_text_file(file, summary_json(r)); }

}  // namespace quadsim
