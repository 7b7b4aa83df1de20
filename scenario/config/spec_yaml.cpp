// A scenario spec as YAML (docs/scenarios.md), read and written through its fields: the
// one reader of every key of a scenario, its controller configs and its tables, and the
// one writer. Values are read as their types; ranges are checked once the spec is whole
// (compile), wherever a value came from, and reported at the position read here.

#include <algorithm>
#include <charconv>

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"
#include "quadsim/scenario/config/detail/spec_io.hpp"
#include "quadsim/scenario/config/spec.hpp"

namespace quadsim {

namespace {

namespace fs = std::filesystem;
using namespace schema;

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

bool is_tag(const Field& f) {
  const auto* c = std::get_if<ChoiceRef>(&f.ref);
  return c && c->tag;
}

Keys keys_of(const Fields& fields) {
  Keys keys;
  for (const Field& f : fields) keys.push_back(f.info.key);
  return keys;
}

Keys named(std::span<const std::string_view> names) {
  Keys out;
  for (std::string_view n : names) {
    if (!n.empty()) out.push_back(n);
  }
  return out;
}

// "t,wx,wy,wz" -> "[t_s, wx, wy, wz]"
std::string row_shape(std::string_view csv_header) {
  std::string shape = "[t_s";
  for (std::size_t at = csv_header.find(','); at != std::string_view::npos; at = csv_header.find(',', at + 1)) {
    const std::size_t end = csv_header.find(',', at + 1);
    shape += ", " + std::string(csv_header.substr(at + 1, end == std::string_view::npos ? end : end - at - 1));
  }
  return shape + "]";
}

// Reads values into the fields they are bound to, keeping each one's position.
class Reader {
 public:
  // positions: where each value read is, by path; null for a value given apart from a
  // file (an override), whose origin names all of it.
  explicit Reader(std::map<FieldPath, SourcePosition>* positions) : positions_(positions) {}

  void field(const Value& v, const Field& f, const FieldPath& at) {
    record(at, v);
    std::visit(Overloaded{[&](const NumberRef& n) { n.value ? void(*n.value = v.number()) : void(*n.optional = v.number()); },
                          [&](const IntegerRef& n) { *n.value = v.integer(kAny); },
                          [&](const NaturalRef& n) { *n.value = v.unsigned_integer(); },
                          [&](const BooleanRef& b) { *b.value = v.boolean(); },
                          [&](const TextRef& t) { *t.value = v.text(); },
                          [&](const FileRef& p) { *p.value = v.existing_file(); },
                          [&](const NamesRef& n) {
                            *n.value = v.names();
                            for (std::size_t i = 0; i < n.value->size(); ++i) record(at[i], v.element(i));
                          },
                          [&](const VectorRef& n) { *n.value = elements(v, 0, at); },
                          [&](const NumbersRef& n) { numbers(v, n, at); },
                          [&](const ChoiceRef& c) {
                            const std::string name = v.choice(named(c.names));
                            c.set(static_cast<std::size_t>(std::find(c.names.begin(), c.names.end(), name) -
                                                           c.names.begin()));
                          },
                          [&](const TableRef& t) { table(v, t, at); },
                          [&](const std::shared_ptr<GroupRef>& g) { group(v, *g, at); },
                          [&](const std::shared_ptr<ListRef>& l) { list(v, *l, at); }},
               f.ref);
  }

  void group(const Value& v, const GroupRef& g, const FieldPath& at) {
    if (!v.present()) return;
    record(at, v);
    if (!g.keyed.empty()) return keyed(v, g, at);
    if (g.scalar_form && v.is_scalar()) return field(v, g.scalar_form(), at);
    if (g.file && v.is_scalar()) return from_file(v, g, at);
    if (g.file) {  // written inline: the whole mapping, not a change to the file's
      g.reset();
      g.file->clear();
    }
    if (g.set_present) g.set_present(true);
    if (g.prepare) g.prepare(v.keys());
    // A tag's alternative may have tags of its own (a sitl controller's stack): read until
    // the fields hold no tag not yet read.
    Fields fields = g.fields();
    std::vector<std::string> tags_read;
    while (read_tags(v, fields, at, tags_read)) fields = g.fields();
    const Map m(v, keys_of(fields), g.misplaced);  // unknown and duplicate keys
    for (const Field& f : fields) {
      if (is_tag(f)) continue;
      const Value child = v.child(f.info.key);
      if (child.present()) {
        field(child, f, at / f.info.key);
      } else if (f.info.presence == Presence::required) {
        m.require(f.info.key);
      }
    }
  }

 private:
  void record(const FieldPath& at, const Value& v) {
    if (positions_ && !at.empty()) positions_->insert_or_assign(at, v.source());
  }

  // The tags first: they choose the mapping's other keys. Whether any not in `read_already`
  // was read (it is added there).
  bool read_tags(const Value& v, const Fields& fields, const FieldPath& at, std::vector<std::string>& read_already) {
    bool read = false;
    for (const Field& f : fields) {
      if (!is_tag(f)) continue;
      const std::string key(f.info.key);
      if (std::find(read_already.begin(), read_already.end(), key) != read_already.end()) continue;
      read_already.push_back(key);
      const Value tag = v.child(f.info.key);
      if (tag.present()) {
        field(tag, f, at / f.info.key);
        read = true;
      } else if (f.info.presence == Presence::required) {
        v.fail(v.document().describe_map(v.path()) + " must be a mapping with " + in_quotes(f.info.key) + " (" +
               join(named(std::get<ChoiceRef>(f.ref).names)) + ")");
      }
    }
    return read;
  }

  // A mapping with one key, which names the alternative (an expectation).
  void keyed(const Value& v, const GroupRef& g, const FieldPath& at) {
    const Keys names = named(g.keyed);
    const std::string one_key = in_quotes(v.path()) + " must be a mapping with one key (" + join(names) + ")";
    if (!v.is_map()) v.fail(one_key);
    const Map m(v, names);
    const std::vector<std::string> keys = v.keys();
    if (keys.size() != 1) v.fail(one_key);
    g.select(static_cast<std::size_t>(std::find(g.keyed.begin(), g.keyed.end(), keys.front()) - g.keyed.begin()));
    field(v.child(keys.front()), g.fields().front(), at / keys.front());
  }

  // A mapping kept in a file of its own (a controller config): its values at that file's
  // lines, its relative names beside it.
  void from_file(const Value& v, const GroupRef& g, const FieldPath& at) {
    const fs::path file = v.existing_file();
    const Document doc(file, Document::read(file, "controller config"), "controller config");
    if (g.reset) g.reset();
    group(doc.root(), g, at);
    *g.file = file;
    g.mark_read();
  }

  std::vector<double> elements(const Value& v, std::size_t count, const FieldPath& at) {
    const std::vector<double> x = v.numbers(count);
    for (std::size_t i = 0; i < x.size(); ++i) record(at[i], v.element(i));
    return x;
  }

  void numbers(const Value& v, const NumbersRef& n, const FieldPath& at) {
    if (n.derived && v.is_scalar() && v.text() == n.derived_word) {
      *n.derived = true;
      return;
    }
    if (v.is_scalar() && (n.broadcast || n.count == 1)) {  // all of them, or one element
      std::fill(n.data, n.data + n.count, v.number());
    } else {
      const std::vector<double> x = elements(v, n.count, at);
      std::copy(x.begin(), x.end(), n.data);
    }
    if (n.derived) *n.derived = false;
  }

  // Inline rows, or {file: CSV}.
  void table(const Value& v, const TableRef& t, const FieldPath& at) {
    if (v.is_map()) {
      const fs::path file = Map(v, {"file"}).require("file").existing_file();
      *t.value = load_timed_table(file, t.csv_header, t.values);
      return;
    }
    if (!v.is_sequence() || v.size() == 0) {
      v.fail(in_quotes(v.path()) + " must be a list of " + row_shape(t.csv_header) + " rows or {file: CSV}");
    }
    t.value->file.clear();
    t.value->rows.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      record(at[i], v.element(i));
      t.value->rows.push_back(elements(v.element(i), t.width, at[i]));
    }
  }

  void list(const Value& v, const ListRef& l, const FieldPath& at) {
    if (!v.is_sequence()) v.fail(in_quotes(v.path()) + " must be a list");
    l.resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) group(v.element(i), l.element(i), at[i]);
  }

  std::map<FieldPath, SourcePosition>* positions_;
};

// --- the writer --------------------------------------------------------------------------

YAML::Node scalar(std::string text) { return YAML::Node(std::move(text)); }

// Shortest text that reads back as the same double.
YAML::Node number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return scalar(std::string(buf, end));
}

YAML::Node flow(const std::vector<YAML::Node>& items) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const YAML::Node& n : items) list.push_back(n);
  return list;
}

YAML::Node numbers(const double* x, std::size_t n) {
  std::vector<YAML::Node> items;
  for (std::size_t i = 0; i < n; ++i) items.push_back(number(x[i]));
  return flow(items);
}

std::string absolute_name(const fs::path& file) { return fs::absolute(file).lexically_normal().string(); }

const Field* field_named(const Fields& fields, std::string_view key) {
  const auto it = std::find_if(fields.begin(), fields.end(), [&](const Field& f) { return f.info.key == key; });
  return it == fields.end() ? nullptr : &*it;
}

// A mapping as written: what differs from its defaults, and whether anything does (else
// a parent leaves it out).
struct Written {
  YAML::Node node;
  bool differs = false;
};
std::optional<Written> write_group(const GroupRef& g, bool force);

// A field's value as YAML; nothing for an absent optional mapping.
std::optional<YAML::Node> write_leaf(const Field& f) {
  using Out = std::optional<YAML::Node>;
  return std::visit(
      Overloaded{[](const NumberRef& n) -> Out { return number(n.value ? *n.value : **n.optional); },
                 [](const IntegerRef& n) -> Out { return scalar(std::to_string(*n.value)); },
                 [](const NaturalRef& n) -> Out { return scalar(std::to_string(*n.value)); },
                 [](const BooleanRef& b) -> Out { return scalar(*b.value ? "true" : "false"); },
                 [](const TextRef& t) -> Out { return scalar(*t.value); },
                 [](const FileRef& p) -> Out { return scalar(absolute_name(*p.value)); },
                 [](const NamesRef& n) -> Out {
                   std::vector<YAML::Node> items;
                   for (const std::string& s : *n.value) items.push_back(scalar(s));
                   return flow(items);
                 },
                 [](const VectorRef& n) -> Out { return numbers(n.value->data(), n.value->size()); },
                 [](const NumbersRef& n) -> Out {
                   return n.derived && *n.derived ? scalar(std::string(n.derived_word)) : numbers(n.data, n.count);
                 },
                 [](const ChoiceRef& c) -> Out { return scalar(std::string(c.names[*c.get()])); },
                 [](const TableRef& t) -> Out {
                   if (!t.value->file.empty()) {
                     YAML::Node file;
                     file["file"] = absolute_name(t.value->file);
                     file.SetStyle(YAML::EmitterStyle::Flow);
                     return file;
                   }
                   YAML::Node rows(YAML::NodeType::Sequence);
                   for (const std::vector<double>& r : t.value->rows) rows.push_back(numbers(r.data(), r.size()));
                   return rows;
                 },
                 [](const std::shared_ptr<GroupRef>& g) -> Out {
                   const std::optional<Written> w = write_group(*g, true);
                   return w ? Out(w->node) : std::nullopt;
                 },
                 [](const std::shared_ptr<ListRef>& l) -> Out {
                   YAML::Node list(YAML::NodeType::Sequence);
                   for (std::size_t i = 0; i < l->size(); ++i) {
                     list.push_back(write_group(l->element(i), true)->node);
                   }
                   return list;
                 }},
      f.ref);
}

bool holds_value(const Field& f) {
  const auto* g = std::get_if<std::shared_ptr<GroupRef>>(&f.ref);
  const auto* l = std::get_if<std::shared_ptr<ListRef>>(&f.ref);
  return !g && !l;
}

// Whether the field holds what the default instance's field of its key holds.
bool as_default(const Field& f, const Fields& defaults) {
  const Field* d = field_named(defaults, f.info.key);
  if (!d || !holds_value(f)) return false;
  if (const auto* t = std::get_if<TableRef>(&f.ref)) return *t->value == *std::get<TableRef>(d->ref).value;
  return value_of(f) == value_of(*d);
}

// The mapping's fields that differ from the defaults; with `force` (a key its parent must
// write, a list's element), the tags and required keys too even when nothing differs.
// Nothing for an absent optional mapping, or when nothing differs and nothing forces it.
std::optional<Written> write_group(const GroupRef& g, bool force) {
  if (g.present && !g.present()) return std::nullopt;
  const DefaultGroup d = g.defaults ? g.defaults() : DefaultGroup{};
  if (g.written_as_scalar && g.written_as_scalar()) {
    const Field mine = g.scalar_form();
    const bool differs = !(d.group.written_as_scalar && d.group.written_as_scalar() &&
                           value_of(mine) == value_of(d.group.scalar_form()));
    if (!differs && !force) return std::nullopt;
    return Written{*write_leaf(mine), differs};
  }
  if (g.file && !g.file->empty() && g.unchanged_since_read()) return Written{scalar(absolute_name(*g.file)), true};
  const Fields defaults = d.group.fields ? d.group.fields() : Fields{};
  // A tag that is not the untagged default's differs, though the type's own default holds it.
  const DefaultGroup untagged = g.untagged_defaults ? g.untagged_defaults() : DefaultGroup{};
  const Fields untagged_fields = untagged.group.fields ? untagged.group.fields() : Fields{};
  Written out{YAML::Node(YAML::NodeType::Map), !g.keyed.empty()};
  for (const Field& f : g.fields()) {
    const bool always = is_tag(f) || f.info.presence == Presence::required || !g.keyed.empty();
    std::optional<YAML::Node> value;
    if (const auto* sub = std::get_if<std::shared_ptr<GroupRef>>(&f.ref)) {
      const bool present = (*sub)->present && (*sub)->present();  // an optional mapping the defaults leave out
      const std::optional<Written> w = write_group(**sub, always || present);
      if (w) value = w->node;
      out.differs = out.differs || present || (w && w->differs);
    } else if (const auto* list = std::get_if<std::shared_ptr<ListRef>>(&f.ref)) {
      if ((*list)->size() > 0) value = write_leaf(f);
      out.differs = out.differs || (*list)->size() > 0;
    } else {
      const bool differs =
          !as_default(f, defaults) || (is_tag(f) && g.untagged_defaults && !as_default(f, untagged_fields));
      if (differs || always) value = write_leaf(f);
      out.differs = out.differs || differs;
    }
    if (value) out.node[std::string(f.info.key)] = *value;
  }
  if (!out.differs && !force) return std::nullopt;
  return out;
}

ScenarioSpec read_spec(const Document& doc, const LoadOptions& options) {
  ScenarioSpec s;
  s.file = doc.file();
  s.name = doc.file().stem().string();
  if (options.controllers) s.controllers = options.controllers;
  std::map<FieldPath, SourcePosition> positions;
  Reader(&positions).group(doc.root(), scenario_group(s), FieldPath());
  s.sources.set_read(std::move(positions));
  // A mapping before the keys below it, as a file would give them.
  std::vector<const Override*> order;
  for (const Override& o : options.overrides) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const Override* a, const Override* b) {
    return std::count_if(a->key_path.begin(), a->key_path.end(), [](char c) { return c == '.' || c == '['; }) <
           std::count_if(b->key_path.begin(), b->key_path.end(), [](char c) { return c == '.' || c == '['; });
  });
  for (const Override* o : order) apply_override(s, *o);
  return s;
}

// The field at a key path, or a ScenarioError at `origin` naming the nearest key.
Field field_at(ScenarioSpec& spec, const std::string& key_path, const std::string& origin, bool make_present) {
  FieldPath path;
  try {
    path = FieldPath::parse(key_path);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError({origin, 0, 0, key_path, e.what()});
  }
  const FieldLookup found = find_field(scenario_group(spec), path, make_present);
  if (found.field) return *found.field;
  std::string message = "unknown key path " + in_quotes(key_path);
  // A suggestion for a misspelt key; none if the key is right and what follows it is not.
  const std::string_view nearest = found.keys.empty() ? std::string_view() : closest(found.missing, found.keys);
  if (!nearest.empty() && nearest != found.missing) {
    message += "; did you mean " + in_quotes((found.reached / nearest).str()) + "?";
  }
  throw ScenarioError({origin, 0, 0, key_path, message});
}

// Reads `doc` into `group`, then `check`s it, a ConfigError at its field's position.
void read_checked(const Document& doc, const GroupRef& group, const std::function<void()>& check) {
  std::map<FieldPath, SourcePosition> positions;
  Reader(&positions).group(doc.root(), group, FieldPath());
  try {
    check();
  } catch (const ConfigError& e) {
    SourceMap sources;
    sources.set_read(std::move(positions));
    fail_at(sources, doc.file(), e.fields(), in_quotes(e.field().str()) + " " + e.reason());
  }
}

}  // namespace

namespace detail {

void read_fields_file(const fs::path& given, std::string_view noun, const GroupRef& group,
                      const std::function<void()>& check) {
  const fs::path file = Document::locate(given, noun);
  const Document doc(file, Document::read(file, noun), noun);
  read_checked(doc, group, check);
}

void read_fields_text(const std::string& yaml, const fs::path& source, std::string_view noun, const GroupRef& group,
                      const std::function<void()>& check) {
  const Document doc(source, yaml, noun);
  read_checked(doc, group, check);
}

}  // namespace detail

ScenarioSpec read_scenario_spec(const fs::path& given, const LoadOptions& options) {
  const fs::path file = Document::locate(given, "scenario file");
  return parse_scenario_spec(Document::read(file, "scenario file"), file, options);
}

ScenarioSpec parse_scenario_spec(const std::string& yaml, const fs::path& file, const LoadOptions& options) {
  const Document doc(file, yaml, "scenario", options.root_key);
  return read_spec(doc, options);
}

void apply_override(ScenarioSpec& spec, const Override& o) {
  const Field f = field_at(spec, o.key_path, o.origin, true);
  const Document doc(Document::Given{o.yaml, o.origin, o.key_path, spec.file});
  // A whole mapping is replaced, as a file's would be: what the override leaves out is
  // the default.
  if (const auto* g = std::get_if<std::shared_ptr<GroupRef>>(&f.ref); g && (*g)->reset) (*g)->reset();
  Reader(nullptr).field(doc.root(), f, FieldPath::parse(o.key_path));
  spec.sources.set_by(FieldPath::parse(o.key_path), o.origin);
}

void set_value(ScenarioSpec& spec, const std::string& key_path, const FieldValue& value, const std::string& origin) {
  const Field f = field_at(spec, key_path, origin, true);
  try {
    set_field(f, value);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError({origin, 0, 0, key_path, in_quotes(key_path) + " " + e.what()});
  }
  spec.sources.set_by(FieldPath::parse(key_path), origin);
}

std::optional<FieldValue> value_at(ScenarioSpec& spec, const std::string& key_path) {
  return value_of(field_at(spec, key_path, spec.file.string(), false));
}

std::vector<double> numbers_at(const ScenarioSpec& spec, const std::string& key_path) {
  // A read-only view: a lookup without make_present writes nothing.
  ScenarioSpec& view = const_cast<ScenarioSpec&>(spec);
  try {
    const FieldLookup found = find_field(scenario_group(view), FieldPath::parse(key_path));
    return found.field ? numbers_of(*found.field) : std::vector<double>{};
  } catch (const std::invalid_argument&) {
    return {};
  }
}

std::string scenario_yaml(const ScenarioSpec& spec) {
  // A read-only view: the writer reads the fields and writes nothing through them.
  ScenarioSpec& view = const_cast<ScenarioSpec&>(spec);
  YAML::Emitter out;
  out << write_group(scenario_group(view), true)->node;
  return std::string(out.c_str()) + "\n";
}

std::string airframe_yaml(const AirframeSpec& airframe) {
  AirframeSpec& view = const_cast<AirframeSpec&>(airframe);  // read-only, as scenario_yaml's
  YAML::Node root(YAML::NodeType::Map);
  root["airframe"] = write_group(make_group(view), true)->node;
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

void fail_at(const SourceMap& sources, const fs::path& file, const std::vector<FieldPath>& fields,
             const std::string& message) {
  const std::string field = fields.empty() ? "" : fields.front().str();
  std::string note;
  for (const std::string& origin : sources.origins()) note += (note.empty() ? " (with " : ", ") + origin;
  if (!note.empty()) note += ")";
  for (const FieldPath& f : fields) {
    if (const std::optional<SourcePosition> at = sources.nearest(f)) {
      throw ScenarioError({at->file, at->line, at->column, field, message + (at->line > 0 ? note : "")});
    }
  }
  throw ScenarioError({file.string(), 0, 0, field, message + note});
}

void fail_at(const ScenarioSpec& spec, const std::vector<FieldPath>& fields, const std::string& message) {
  fail_at(spec.sources, spec.file, fields, message);
}

}  // namespace quadsim
