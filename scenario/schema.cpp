#include "quadsim/scenario/detail/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "quadsim/world/assets.hpp"

namespace quadsim::schema {

namespace fs = std::filesystem;

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
    }
  }
  return row[b.size()];
}

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string element_path(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }

// The parent of a key path ("a.b[2].c" -> "a.b[2]", "a.b[2]" -> "a.b", "a" -> ""), and the
// component after it.
std::pair<std::string, std::string> split_last(const std::string& path) {
  const std::size_t cut = path.find_last_of(".[");
  if (cut == std::string::npos) return {"", path};
  return {path.substr(0, cut), path.substr(cut + 1)};
}

}  // namespace

std::string Range::describe() const {
  const std::string low = (lo_open ? "> " : ">= ") + format_number(lo);
  if (hi == kInf) return low;
  if (lo == -kInf) return "<= " + format_number(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]";
}

std::string in_quotes(std::string_view s) {
  std::string out(1, '\'');  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "'" + string
  out.append(s).push_back('\'');
  return out;
}

std::string join(const Keys& words) {
  std::string s;
  for (std::string_view w : words) s += (s.empty() ? "" : ", ") + in_quotes(w);
  return s;
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::string_view closest(std::string_view word, const Keys& candidates) {
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best = c, best_distance = d;
  }
  return best;
}

// --- Document ------------------------------------------------------------------------------

Document::Document(fs::path file, const std::string& text, std::string_view noun, std::vector<Override> overrides,
                   const std::string& root_key)
    : file_(std::move(file)), noun_(noun), overrides_(std::move(overrides)), used_(overrides_.size(), false) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    fail(Origin{e.mark, -1}, "", "YAML syntax error: " + e.msg);
  }
  if (!root_key.empty()) root_ = YAML::Node(root_[root_key]);
  for (std::size_t i = 0; i < overrides_.size(); ++i) {
    const Override& o = overrides_[i];
    try {
      override_nodes_.push_back(YAML::Load(o.yaml));
    } catch (const YAML::ParserException& e) {
      fail(Origin{YAML::Mark::null_mark(), static_cast<int>(i)}, o.key_path,
           "the value " + in_quotes(o.yaml) + " of " + in_quotes(o.key_path) + " is not YAML: " + e.msg);
    }
  }
}

std::string Document::read(const fs::path& file, std::string_view noun) {
  const auto fail_with = [&](const std::string& what) { throw ScenarioError({file.string(), 0, 0, "", what}); };
  std::error_code ec;
  if (!fs::exists(file, ec)) fail_with(std::string(noun) + " not found");
  if (!fs::is_regular_file(file, ec)) fail_with("not a regular file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) fail_with("cannot read the " + std::string(noun));
  return text.str();
}

// How a mapping is named in messages: the root by the file's noun, the rest by path.
std::string Document::describe_map(const std::string& path) const {
  return path.empty() ? "the " + noun_ : in_quotes(path);
}

std::optional<double> Document::number_read(const std::string& path) const {
  const auto it = numbers_.find(path);
  if (it == numbers_.end()) return std::nullopt;
  return it->second;
}

Value Document::root() const { return Value(this, root_, "", Origin{root_.Mark(), -1}); }

void Document::fail(const Origin& at, const std::string& field, const std::string& message) const {
  if (at.override_index >= 0) {
    throw ScenarioError({overrides_[static_cast<std::size_t>(at.override_index)].origin, 0, 0, field, message});
  }
  std::string note;
  for (const Override& o : overrides_) note += (note.empty() ? " (with " : ", ") + o.origin;
  if (!note.empty()) note += ")";
  if (at.mark.is_null()) throw ScenarioError({file_.string(), 0, 0, field, message + note});
  throw ScenarioError({file_.string(), at.mark.line + 1, at.mark.column + 1, field, message + note});
}

void Document::fail_at(const std::vector<std::string>& fields, const std::string& message) const {
  for (const std::string& field : fields) {
    for (std::string path = field; !path.empty(); path = split_last(path).first) {
      if (const auto it = seen_.find(path); it != seen_.end()) fail(it->second, field, message);
    }
  }
  fail(Origin{}, fields.empty() ? "" : fields.front(), message);
}

std::optional<Value> Document::override_at(const std::string& path) const {
  std::optional<Value> last;  // the last one given for the path wins; all of them are used
  for (std::size_t i = 0; i < overrides_.size(); ++i) {
    if (overrides_[i].key_path != path) continue;
    used_[i] = true;
    last = Value(this, override_nodes_[i], path, Origin{YAML::Mark::null_mark(), static_cast<int>(i)});
  }
  return last;
}

bool Document::has_override_below(const std::string& path) const {
  return std::any_of(overrides_.begin(), overrides_.end(), [&](const Override& o) {
    const std::string& k = o.key_path;
    if (path.empty()) return true;
    return k.size() > path.size() && k.compare(0, path.size(), path) == 0 &&
           (k[path.size()] == '.' || k[path.size()] == '[');
  });
}

void Document::check_overrides_used() const {
  for (std::size_t i = 0; i < overrides_.size(); ++i) {
    if (used_[i]) continue;
    const std::string& path = overrides_[i].key_path;
    // The deepest mapping read above the path, and the key of it that the path names.
    std::string parent = split_last(path).first;
    while (!parent.empty() && !maps_.contains(parent)) parent = split_last(parent).first;
    const std::string rest = parent.empty() ? path : path.substr(parent.size() + 1);
    const std::string key = rest.substr(0, rest.find_first_of(".["));
    std::string message = "unknown key path " + in_quotes(path);
    const auto it = maps_.find(parent);
    // A suggestion for a misspelt key; none if the key is right and what follows it is not.
    if (it != maps_.end() && !it->second.empty() && closest(key, it->second) != key) {
      message += "; did you mean " + in_quotes(child_path(parent, closest(key, it->second))) + "?";
    }
    fail(Origin{YAML::Mark::null_mark(), static_cast<int>(i)}, path, message);
  }
}

namespace {

// Where `path` ("a.b[2].c") leads in `root`, creating mappings on the way.
YAML::Node node_at(YAML::Node root, const std::string& path) {
  YAML::Node node = root;
  std::size_t at = 0;
  while (at < path.size()) {
    if (path[at] == '.') ++at;
    if (path[at] == '[') {
      const std::size_t close = path.find(']', at);
      const std::size_t index = std::stoul(path.substr(at + 1, close - at - 1));
      YAML::Node next = node[index];
      node.reset(next);
      at = close + 1;
    } else {
      const std::size_t end = path.find_first_of(".[", at);
      const std::string key = path.substr(at, end == std::string::npos ? std::string::npos : end - at);
      YAML::Node next = node[key];
      node.reset(next);
      at = end == std::string::npos ? path.size() : end;
    }
  }
  return node;
}

}  // namespace

std::string Document::resolved_yaml() const {
  YAML::Node root = YAML::Clone(root_);
  // Outer paths first, so that an override below one ("a.b" below "a") still applies, as
  // it does when read (Value::child looks for an override of its own path first).
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < overrides_.size(); ++i) {
    if (used_[i]) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return overrides_[a].key_path.size() < overrides_[b].key_path.size();
  });
  for (std::size_t i : order) {
    YAML::Node target = node_at(root, overrides_[i].key_path);
    target = YAML::Clone(override_nodes_[i]);
  }
  for (const auto& [path, values] : filled_lists_) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.SetStyle(YAML::EmitterStyle::Flow);
    for (double x : values) list.push_back(x);
    YAML::Node target = node_at(root, path);
    target = list;
  }
  for (const auto& [path, file] : files_) {
    YAML::Node target = node_at(root, path);
    target = fs::absolute(file).lexically_normal().string();
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

fs::path Document::resolve(const fs::path& path) const {
  if (path.is_absolute()) return path;
  const fs::path beside = file_.parent_path() / path;
  std::error_code ec;
  return fs::exists(beside, ec) ? beside : asset_path(path.string());
}

// --- Value ---------------------------------------------------------------------------------

void Value::fail(const std::string& message) const { doc_->fail(origin_, path_, message); }

Value Value::element(std::size_t i) const {
  const std::string path = element_path(path_, i);
  if (std::optional<Value> o = doc_->override_at(path)) return *o;
  if (i < size()) return Value(doc_, node_[i], path, Document::Origin{node_[i].Mark(), origin_.override_index});
  return Value(doc_, YAML::Node(YAML::NodeType::Undefined), path, origin_);
}

Value Value::child(std::string_view key) const {
  const std::string path = child_path(path_, key);
  if (std::optional<Value> o = doc_->override_at(path)) return *o;
  if (is_map()) {
    const YAML::Node node = node_[std::string(key)];
    if (node) return Value(doc_, node, path, Document::Origin{node.Mark(), origin_.override_index});
  }
  return Value(doc_, YAML::Node(YAML::NodeType::Undefined), path, origin_);
}

std::string Value::scalar(const char* expected) const {
  doc_->remember(path_, origin_);
  if (!present() || node_.IsNull()) fail(in_quotes(path_) + " has no value; expected " + expected);
  if (!node_.IsScalar())
    fail(in_quotes(path_) + " must be " + expected + ", got a " + (node_.IsMap() ? "mapping" : "list"));
  return node_.Scalar();
}

void Value::check_range(double v, Range range) const {
  if (!range.contains(v)) fail(in_quotes(path_) + " must be " + range.describe() + " (got " + format_number(v) + ")");
}

double Value::number(Range range) const {
  const std::string s = scalar("a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(node_, v) || !std::isfinite(v)) {
    fail(in_quotes(path_) + " must be a finite number, got " + in_quotes(s));
  }
  check_range(v, range);
  doc_->remember_number(path_, v);
  return v;
}

long long Value::integer(Range range) const {
  const std::string s = scalar("an integer");
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size())
    fail(in_quotes(path_) + " must be an integer, got " + in_quotes(s));
  check_range(static_cast<double>(v), range);
  return v;
}

std::uint64_t Value::unsigned_integer() const {
  const std::string s = scalar("an integer");
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc() && end == s.data() + s.size()) return v;
  integer(kNonNegative);  // a negative number gets the range's message
  fail(in_quotes(path_) + " must be an integer in [0, 2^64), got " + in_quotes(s));
}

bool Value::boolean() const {
  const std::string s = scalar("true or false");
  bool v = false;
  if (!YAML::convert<bool>::decode(node_, v)) fail(in_quotes(path_) + " must be true or false, got " + in_quotes(s));
  return v;
}

std::string Value::text() const { return scalar("a string"); }

std::string Value::yaml() const {
  doc_->remember(path_, origin_);
  if (!present()) fail(in_quotes(path_) + " has no value");
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return out.c_str();
}

std::string Value::position() const {
  if (from_override()) return doc_->overrides_[static_cast<std::size_t>(origin_.override_index)].origin;
  const YAML::Mark& m = origin_.mark;
  if (m.is_null()) return doc_->file_.string();
  return doc_->file_.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string Value::choice(const Keys& choices) const {
  const std::string s = text();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    fail(in_quotes(path_) + " must be one of " + join(choices) + ", got " + in_quotes(s) + "; did you mean " +
         in_quotes(closest(s, choices)) + "?");
  }
  return s;
}

std::vector<double> Value::numbers(std::size_t count, Range range, const std::vector<double>* fallback) const {
  if (present()) {
    doc_->remember(path_, origin_);
    if (!node_.IsSequence() || node_.size() != count) {
      fail(in_quotes(path_) + " must be a list of " + std::to_string(count) + " numbers");
    }
  } else if (!fallback) {
    fail(in_quotes(path_) + " has no value; expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i) {
    const Value e = element(i);
    v.push_back(e.present() ? e.number(range) : (*fallback)[i]);
    doc_->remember_number(e.path(), v.back());
  }
  // Overrides of single elements of a list the file leaves out: the whole list, for
  // resolved_yaml.
  if (!present() && doc_->has_override_below(path_)) doc_->filled_lists_[path_] = v;
  return v;
}

Eigen::Vector3d Value::vector3(Range range) const {
  const std::vector<double> v = numbers(3, range);
  return {v[0], v[1], v[2]};
}

std::vector<std::string> Value::names() const {
  doc_->remember(path_, origin_);
  if (!is_sequence()) fail(in_quotes(path_) + " must be a list of names");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < size(); ++i) v.push_back(element(i).text());
  return v;
}

fs::path Value::existing_file() const {
  const std::string name = text();
  const fs::path file = doc_->resolve(name);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    fail("file not found: " + in_quotes(name) + " (looked for " + file.string() + ")");
  doc_->files_[path_] = file;
  return file;
}

Map Value::map(Keys keys) const { return Map(*this, std::move(keys)); }

// --- Map -----------------------------------------------------------------------------------

Map::Map(const Value& value, Keys keys) : value_(value), keys_(std::move(keys)) {
  const Document& doc = value_.document();
  doc.remember_map(value_.path(), keys_);
  if (!value_.present()) return;
  doc.remember(value_.path(), value_.origin_);
  const std::string what = doc.describe_map(value_.path());
  if (!value_.is_map()) value_.fail(what + " must be a mapping with keys " + join(keys_));
  std::vector<std::string> seen;
  for (const auto& kv : value_.node_) {
    const Value key(&doc, kv.first, value_.path(), Document::Origin{kv.first.Mark(), value_.origin_.override_index});
    if (!kv.first.IsScalar()) key.fail("keys in " + what + " must be plain names");
    const std::string& name = kv.first.Scalar();
    if (std::find(keys_.begin(), keys_.end(), name) == keys_.end()) {
      key.fail("unknown key " + in_quotes(name) + " in " + what + "; did you mean " + in_quotes(closest(name, keys_)) +
               "?");
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      key.fail("duplicate key " + in_quotes(name) + " in " + what);
    seen.push_back(name);
  }
}

std::string Map::path(std::string_view key) const { return child_path(value_.path(), key); }

bool Map::has(std::string_view key) const {
  const std::string p = path(key);
  return at(key).present() || value_.document().has_override_below(p);
}

Value Map::at(std::string_view key) const { return value_.child(key); }

Value Map::require(std::string_view key) const {
  Value v = at(key);
  if (!v.present()) value_.fail("missing key " + in_quotes(path(key)));
  return v;
}

double Map::number(std::string_view key, double fallback, Range range) const {
  const Value v = at(key);
  if (v.present()) return v.number(range);
  value_.document().remember_number(v.path(), fallback);
  return fallback;
}

bool Map::boolean(std::string_view key, bool fallback) const {
  const Value v = at(key);
  return v.present() ? v.boolean() : fallback;
}

std::string Map::choice(std::string_view key, std::string fallback, const Keys& choices) const {
  const Value v = at(key);
  return v.present() ? v.choice(choices) : fallback;
}

Eigen::Vector3d Map::vector3(std::string_view key, const Eigen::Vector3d& fallback, Range range) const {
  if (!has(key)) {
    for (Eigen::Index i = 0; i < 3; ++i) {
      value_.document().remember_number(element_path(path(key), static_cast<std::size_t>(i)), fallback[i]);
    }
    return fallback;
  }
  const std::vector<double> defaults{fallback.x(), fallback.y(), fallback.z()};
  const std::vector<double> v = at(key).numbers(3, range, &defaults);
  return {v[0], v[1], v[2]};
}

Map tagged_map(const Value& value, std::string_view tag, const Keys& tags, Keys (*keys_of)(std::string_view),
               std::string& tag_value) {
  const Value t = value.child(tag);
  // Absent with the tag overridden (--set controller.type=fuzzy): a mapping of overrides.
  if ((value.present() && !value.is_map()) || !t.present()) {
    value.fail(value.document().describe_map(value.path()) + " must be a mapping with " + in_quotes(tag) + " (" +
               join(tags) + ")");
  }
  tag_value = t.choice(tags);
  return Map(value, keys_of(tag_value));
}

}  // namespace quadsim::schema
