#include "quadsim/scenario/config/key_tables.hpp"

#include <charconv>
#include <functional>
#include <map>
#include <stdexcept>

#include "quadsim/scenario/config/spec.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// A section: the mapping at `path` of a default spec that `prepare` has given the
// alternative and the elements to show; `flatten` lists the keys of the mappings below it
// as dotted keys (else each is one row).
struct Section {
  std::string name;
  std::string path;
  std::function<void(ScenarioSpec&)> prepare;
  bool flatten = true;
};

std::string number(double v) {
  if (v == kInf) return "infinity";
  if (v == -kInf) return "-infinity";
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

std::string numbers(const double* x, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? ", " : "") + number(x[i]);
  return out + "]";
}

// appended piecewise: GCC 12 warns falsely (-Wrestrict) on "`" + string
std::string code(std::string_view s) { return std::string(1, '`').append(s).append(1, '`'); }

// A table cell: what would end it or break its line, escaped.
std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string choices(const ChoiceRef& c) {
  std::string out;
  for (std::string_view n : c.names) {
    if (!n.empty()) out += (out.empty() ? "" : ", ") + code(n);
  }
  return out;
}

std::string range_of(const Field& f) {
  const Range& r = f.info.range;
  const std::string each = r.describe() == "finite" ? "" : ", each " + r.describe();
  return std::visit(
      Overloaded{[&](const NumberRef&) { return r.describe(); },
                 [&](const IntegerRef&) { return "integer " + r.describe(); },
                 [](const NaturalRef&) { return std::string("integer in [0, 2^64)"); },
                 [](const BooleanRef&) { return std::string("true/false"); },
                 [](const TextRef&) { return std::string("string"); },
                 [](const FileRef&) { return std::string("an existing file"); },
                 [](const NamesRef&) { return std::string("a list of names"); },
                 [&](const VectorRef&) { return "a list of numbers" + each; },
                 [&](const NumbersRef& n) {
                   std::string out = std::to_string(n.count) + " numbers" + each;
                   if (n.broadcast) out += ", or one for all";
                   if (n.derived) out = code(n.derived_word) + ", or " + out;
                   return out;
                 },
                 [](const ChoiceRef& c) { return choices(c); },
                 [](const TableRef& t) {
                   std::string header(t.csv_header);
                   return "rows [" + header + "] or {file: CSV}";
                 },
                 [](const std::shared_ptr<GroupRef>& g) {
                   if (g->file) return std::string("a file, or the mapping inline");
                   if (g->scalar_form) return std::string("a value, or a mapping");
                   return std::string("mapping");
                 },
                 [](const std::shared_ptr<ListRef>&) { return std::string("list"); }},
      f.ref);
}

// A file under the assets as the files name it (relative), else as it is.
std::string file_name(const fs::path& file) {
  if (file.empty()) return "none";
  const fs::path relative = file.lexically_relative(asset_root());
  return relative.empty() || relative.native().starts_with("..") ? file.string() : relative.string();
}

std::string default_of(const Field& f) {
  if (f.info.presence == Presence::required) return "**required**";
  return std::visit(Overloaded{[](const NumberRef& n) {
                                 if (n.value) return number(*n.value);
                                 return *n.optional ? number(**n.optional) : std::string("none");
                               },
                               [](const IntegerRef& n) { return std::to_string(*n.value); },
                               [](const NaturalRef& n) { return std::to_string(*n.value); },
                               [](const BooleanRef& b) { return std::string(*b.value ? "true" : "false"); },
                               [](const TextRef& t) { return t.value->empty() ? std::string("-") : code(*t.value); },
                               [](const FileRef& p) { return code(file_name(*p.value)); },
                               [](const NamesRef& n) { return n.value->empty() ? std::string("none") : std::string("-"); },
                               [](const VectorRef& n) {
                                 return n.value->empty() ? std::string("none") : numbers(n.value->data(), n.value->size());
                               },
                               [](const NumbersRef& n) {
                                 return n.derived && *n.derived ? code(n.derived_word) : numbers(n.data, n.count);
                               },
                               [](const ChoiceRef& c) {
                                 const std::optional<std::size_t> i = c.get();
                                 return i ? code(c.names[*i]) : std::string("none");
                               },
                               [](const TableRef&) { return std::string("none"); },
                               [](const std::shared_ptr<GroupRef>& g) {
                                 if (g->file && !g->file->empty()) return code(file_name(*g->file));
                                 return std::string("");
                               },
                               [](const std::shared_ptr<ListRef>&) { return std::string("none"); }},
                    f.ref);
}

const Field* named(const Fields& fields, std::string_view key) {
  for (const Field& f : fields) {
    if (f.info.key == key) return &f;
  }
  return nullptr;
}

// A default instance's tags set as the shown mapping's (an inline variant's `stack`), so
// that each row's default is its own alternative's, not the first alternative's.
void align_tags(const Fields& shown, const GroupRef& defaults) {
  for (const Field& f : shown) {
    const auto* choice = std::get_if<ChoiceRef>(&f.ref);
    if (!choice || !choice->tag) continue;
    const Fields now = defaults.fields();
    const Field* same = named(now, f.info.key);
    const auto* other = same ? std::get_if<ChoiceRef>(&same->ref) : nullptr;
    if (other && other->get() != choice->get()) other->set(choice->get());
  }
}

// The rows of a mapping: its fields as shown, their defaults from its default instance.
void rows(const GroupRef& g, const std::string& prefix, bool flatten, std::vector<KeyRow>& out) {
  const DefaultGroup d = g.defaults ? g.defaults() : DefaultGroup{};
  std::map<std::string_view, std::string> tag_defaults;  // before align_tags sets them
  for (const Field& f : d.group.fields ? d.group.fields() : Fields{}) {
    if (const auto* c = std::get_if<ChoiceRef>(&f.ref); c && c->tag) tag_defaults[f.info.key] = default_of(f);
  }
  if (d.group.fields) align_tags(g.fields(), d.group);
  const Fields defaults = d.group.fields ? d.group.fields() : Fields{};
  for (const Field& f : g.fields()) {
    const std::string key = prefix + std::string(f.info.key);
    const auto* sub = std::get_if<std::shared_ptr<GroupRef>>(&f.ref);
    if (flatten && sub && !((*sub)->file) && (*sub)->keyed.empty()) {
      rows(**sub, key + ".", true, out);
      continue;
    }
    const Field* shown = named(defaults, f.info.key);
    const auto tag = tag_defaults.find(f.info.key);
    const std::string default_text = tag != tag_defaults.end() ? tag->second : default_of(shown ? *shown : f);
    out.push_back({key, std::string(f.info.unit), default_text, range_of(f), std::string(f.info.doc)});
  }
}

std::vector<KeyRow> table(const Section& s) {
  ScenarioSpec spec;
  spec.file = asset_path("scenarios/keys.yaml");
  if (s.prepare) s.prepare(spec);
  std::vector<KeyRow> out;
  GroupRef root = scenario_group(spec);
  if (s.path.empty()) {
    rows(root, "", s.flatten, out);
    return out;
  }
  const FieldLookup found = find_field(root, FieldPath::parse(s.path), true);
  const auto* g = found.field ? std::get_if<std::shared_ptr<GroupRef>>(&found.field->ref) : nullptr;
  if (!g) throw std::logic_error("key table " + s.name + ": no mapping at " + s.path);
  rows(**g, "", s.flatten, out);
  return out;
}

// Typed edits that give a default spec the alternative or element a section shows.
std::function<void(ScenarioSpec&)> set(std::vector<std::pair<std::string, FieldValue>> values) {
  return [values](ScenarioSpec& s) {
    for (const auto& [key, value] : values) set_value(s, key, value, "key tables");
  };
}
std::function<void(ScenarioSpec&)> given(std::string key, std::string yaml) {
  return [key, yaml](ScenarioSpec& s) { apply_override(s, {key, yaml, "key tables"}); };
}

std::vector<Section> sections() {
  std::vector<Section> out{
      {"top", "", nullptr, false},
      {"vehicles entry", "vehicles[0]", [](ScenarioSpec& s) { s.listed = true; }, false},
      {"airframe", "airframe",
       set({{"airframe.motor.electric.kv_rad_s_V", 100.0}, {"airframe.battery.capacity_mAh", 2200.0}})},
      {"vehicle", "vehicle", nullptr},
      {"initial", "initial", nullptr},
      {"world", "world", set({{"world.wind.turbulence.airspeed_floor_m_s", 1.0}})},
      {"wind shear power", "world.wind.shear", set({{"world.wind.shear.law", std::string("power")}})},
      {"wind shear log", "world.wind.shear", set({{"world.wind.shear.law", std::string("log")}})},
      {"wind gust", "world.wind.gusts[0]",
       given("world.wind.gusts", "[{amplitude_m_s: [0, 0, 0], length_m: [1, 1, 1], speed_m_s: 1}]")}};
  for (const char* shape : {"box", "sphere", "cylinder", "capsule", "mesh"}) {
    const std::string mesh = std::string(shape) == "mesh" ? ", file: meshes/arch.stl" : "";
    out.push_back({std::string("obstacle ") + shape, "world.obstacles[0]",
                   given("world.obstacles", "[{name: o, shape: " + std::string(shape) + mesh + "}]")});
  }
  out.push_back({"sensors", "sensors", nullptr});
  out.push_back({"limits", "limits", nullptr});
  out.push_back({"outputs", "outputs", nullptr});
  for (std::string_view type : default_controllers()->names()) {
    out.push_back({"controller " + std::string(type), "controller", set({{"controller.type", std::string(type)}}), false});
  }
  out.push_back({"pd design", "controller.config", nullptr, false});
  out.push_back({"pd loop", "controller.config.loops.z", nullptr});
  const auto fuzzy = set({{"controller.type", std::string("fuzzy")}});
  out.push_back({"fuzzy config", "controller.config", fuzzy, false});
  out.push_back({"fuzzy channel", "controller.config.channels.z", fuzzy, false});
  out.push_back({"fuzzy input", "controller.config.channels.z.error", fuzzy, false});
  out.push_back({"fuzzy term", "controller.config.channels.z.error.terms[0]",
                 [](ScenarioSpec& s) {
                   set_value(s, "controller.type", std::string("fuzzy"), "key tables");
                   apply_override(s, {"controller.config.channels.z.error.terms", "[{name: Z, triangular: [-1, 0, 1]}]",
                                      "key tables"});
                 },
                 false});
  for (const char* type : {"cascaded_pid", "se3"}) {
    const auto typed = set({{"controller.type", std::string(type)}});
    out.push_back({std::string(type) + " gains", "controller.gains", typed, false});
    out.push_back({std::string(type) + " limits", "controller.limits", typed, false});
  }
  out.push_back({"sitl timeout", "controller.timeout", set({{"controller.type", std::string("sitl")}}), false});
  for (const char* stack : {"ardupilot", "px4"}) {
    out.push_back({std::string("sitl ") + stack, "controller",
                   set({{"controller.type", std::string("sitl")}, {"controller.stack", std::string(stack)}}), false});
  }
  for (const char* type : {"axes", "waypoints", "circle", "helix", "figure_eight", "min_snap"}) {
    out.push_back({std::string("reference ") + type, "reference", set({{"reference.type", std::string(type)}}), false});
  }
  out.push_back({"min_snap point", "reference.points[0]",
                 given("reference", "{type: min_snap, points: [{p_W_m: [0, 0, 0]}, {p_W_m: [1, 0, 0]}]}")});
  out.push_back({"waypoint", "reference.waypoints[0]",
                 given("reference", "{type: waypoints, waypoints: [{p_W_m: [0, 0, 0], dwell_s: 0}]}")});
  for (const char* signal : {"step", "sine", "ramp"}) {
    out.push_back({std::string("signal ") + signal, "reference.z",
                   set({{"reference.type", std::string("axes")}, {"reference.z.type", std::string(signal)}})});
  }
  const std::pair<const char*, const char*> expectations[] = {
      {"no_collision", "{}"},
      {"collides_with", "{name: ground}"},
      {"final_position", "{p_W_m: [0, 0, 0]}"},
      {"max_tilt", "{max_deg: 10}"},
      {"min_clearance", "{min_m: 0.2}"},
      {"metric", "{signal: z, name: rms_error, max: 1}"},
      {"min_separation", "{min_m: 1}"},
      {"min_battery_voltage", "{min_V: 10.5}"},
      {"landed", "{within_m: 3, p_W_m: [0, 0, 0]}"},
      {"no_fly_away", "{max_m: 5}"},
      {"min_altitude", "{min_m: 1}"}};
  for (const auto& [kind, body] : expectations) {
    out.push_back({std::string("expectation ") + kind, std::string("expectations[0].") + kind,
                   given("expectations", std::string("[{") + kind + ": " + body + "}]")});
  }
  const std::pair<const char*, const char*> faults[] = {
      {"rotor_stop", ", rotor: 1"},
      {"rotor_thrust_loss", ", rotor: 1, fraction: 0.5"},
      {"rotor_stuck", ", rotor: 1"},
      {"imu_stuck", ""},
      {"imu_bias_step", ""},
      {"imu_scale", ""},
      {"imu_saturation", ""},
      {"imu_vibration", ""},
      {"baro_stuck", ""},
      {"baro_drift", ", rate_Pa_s: 0"},
      {"mag_interference", ", field_B_uT: [0, 0, 0]"},
      {"gps_loss", ""},
      {"gps_jump", ", offset_W_m: [0, 0, 0]"},
      {"gps_drift", ", rate_W_m_s: [0, 0, 0]"},
      {"gps_degraded", ""},
      {"rangefinder_dropout", ""},
      {"rangefinder_stuck_max", ""},
      {"battery_cell_failure", ""},
      {"battery_capacity_loss", ", fraction: 0.5"}};
  for (const auto& [kind, body] : faults) {
    out.push_back({std::string("fault ") + kind, "faults[0]",
                   given("faults", std::string("[{kind: ") + kind + body + "}]")});
  }
  return out;
}

}  // namespace

std::string KeyTable::markdown() const {
  std::string out = "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const KeyRow& r : rows) {
    out += "| " + code(r.key) + " | " + cell(r.unit) + " | " + cell(r.default_value) + " | " + cell(r.range) + " | " +
           cell(r.meaning) + " |\n";
  }
  return out;
}

std::vector<KeyTable> key_tables() {
  std::vector<KeyTable> out;
  for (const Section& s : sections()) out.push_back({s.name, table(s)});
  return out;
}

std::string with_key_tables(const std::string& text, const std::vector<KeyTable>& tables) {
  const std::string open = "<!-- keys: ", close = "<!-- /keys -->";
  std::string out;
  std::size_t at = 0;
  for (std::size_t begin = text.find(open); begin != std::string::npos; begin = text.find(open, at)) {
    const std::size_t name_end = text.find(" -->", begin);
    const std::size_t end = text.find(close, begin);
    if (name_end == std::string::npos || end == std::string::npos) {
      throw std::invalid_argument("a '" + open + "...' marker without its '" + close + "'");
    }
    const std::string name = text.substr(begin + open.size(), name_end - begin - open.size());
    const auto table = std::find_if(tables.begin(), tables.end(), [&](const KeyTable& t) { return t.name == name; });
    if (table == tables.end()) throw std::invalid_argument("no key table named '" + name + "'");
    out += text.substr(at, name_end + 4 - at) + "\n" + table->markdown();
    at = end;
  }
  return out + text.substr(at);
}

}  // namespace quadsim
