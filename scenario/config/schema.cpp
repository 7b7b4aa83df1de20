#include "quadsim/scenario/config/detail/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "quadsim/scenario/config/spec.hpp"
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

}  // namespace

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

Document::Document(fs::path file, const std::string& text, std::string_view noun, const std::string& root_key)
    : file_(std::move(file)), anchor_(file_), noun_(noun) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    fail(e.mark, "", "YAML syntax error: " + e.msg);
  }
  if (!root_key.empty()) root_ = YAML::Node(root_[root_key]);
}

Document::Document(const Given& given)
    : file_(given.origin), anchor_(given.anchor), noun_("value"), root_path_(given.path), positions_(false) {
  try {
    root_ = YAML::Load(given.yaml);
  } catch (const YAML::ParserException& e) {
    fail(YAML::Mark::null_mark(), given.path,
         "the value " + in_quotes(given.yaml) + " of " + in_quotes(given.path) + " is not YAML: " + e.msg);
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

Value Document::root() const {
  return Value(this, root_, root_path_, positions_ ? root_.Mark() : YAML::Mark::null_mark());
}

void Document::fail(const YAML::Mark& at, const std::string& field, const std::string& message) const {
  if (!positions_ || at.is_null()) throw ScenarioError({file_.string(), 0, 0, field, message});
  throw ScenarioError({file_.string(), at.line + 1, at.column + 1, field, message});
}

FoundFile Document::resolve(const fs::path& path) const { return find_file(path, anchor_.parent_path()); }

fs::path Document::locate(const fs::path& file, std::string_view noun) {
  const FoundFile found = find_file(file);
  if (found.found) return found.file;
  const std::string where = found.looked.size() > 1 ? " (" + found.places() + ")" : "";  // an absolute path: itself
  throw ScenarioError({file.string(), 0, 0, "", std::string(noun) + " not found" + where});
}

// --- Value ---------------------------------------------------------------------------------

void Value::fail(const std::string& message) const { doc_->fail(mark_, path_, message); }

Value Value::element(std::size_t i) const {
  const std::string path = element_path(path_, i);
  if (i < size()) return Value(doc_, node_[i], path, doc_->positions_ ? node_[i].Mark() : mark_);
  return Value(doc_, YAML::Node(YAML::NodeType::Undefined), path, mark_);
}

Value Value::child(std::string_view key) const {
  const std::string path = child_path(path_, key);
  if (is_map()) {
    const YAML::Node node = node_[std::string(key)];
    if (node) return Value(doc_, node, path, doc_->positions_ ? node.Mark() : mark_);
  }
  return Value(doc_, YAML::Node(YAML::NodeType::Undefined), path, mark_);
}

std::vector<std::string> Value::keys() const {
  std::vector<std::string> out;
  if (!is_map()) return out;
  for (const auto& kv : node_) {
    if (kv.first.IsScalar()) out.push_back(kv.first.Scalar());
  }
  return out;
}

std::string Value::scalar(const char* expected) const {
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
  if (!present()) fail(in_quotes(path_) + " has no value");
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return out.c_str();
}

SourcePosition Value::source() const {
  if (!doc_->positions_ || mark_.is_null()) return {doc_->file_.string(), 0, 0};
  return {doc_->file_.string(), mark_.line + 1, mark_.column + 1};
}

std::string Value::position() const {
  const SourcePosition at = source();
  if (at.line == 0) return at.file;
  return at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
}

std::string Value::choice(const Keys& choices) const {
  const std::string s = text();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    fail(in_quotes(path_) + " must be one of " + join(choices) + ", got " + in_quotes(s) + "; did you mean " +
         in_quotes(closest(s, choices)) + "?");
  }
  return s;
}

std::vector<double> Value::numbers(std::size_t count, Range range) const {
  const std::string what = count == 0 ? "a list of numbers" : "a list of " + std::to_string(count) + " numbers";
  if (!present()) fail(in_quotes(path_) + " has no value; expected " + what);
  if (!node_.IsSequence() || (count != 0 && node_.size() != count)) fail(in_quotes(path_) + " must be " + what);
  std::vector<double> v;
  for (std::size_t i = 0; i < size(); ++i) v.push_back(element(i).number(range));
  return v;
}

std::vector<std::string> Value::names() const {
  if (!is_sequence()) fail(in_quotes(path_) + " must be a list of names");
  std::vector<std::string> v;
  for (std::size_t i = 0; i < size(); ++i) v.push_back(element(i).text());
  return v;
}

fs::path Value::existing_file() const {
  const std::string name = text();
  const FoundFile found = doc_->resolve(name);
  std::error_code ec;
  if (!fs::is_regular_file(found.file, ec)) fail("file not found: " + in_quotes(name) + " (" + found.places() + ")");
  return found.file;
}

Map Value::map(Keys keys) const { return Map(*this, std::move(keys)); }

// --- Map -----------------------------------------------------------------------------------

Map::Map(const Value& value, Keys keys, const std::function<std::string(std::string_view)>& misplaced)
    : value_(value), keys_(std::move(keys)) {
  const Document& doc = value_.document();
  if (!value_.present()) return;
  const std::string what = doc.describe_map(value_.path());
  if (!value_.is_map()) value_.fail(what + " must be a mapping with keys " + join(keys_));
  std::vector<std::string> seen;
  for (const auto& kv : value_.node_) {
    const Value key(&doc, kv.first, value_.path(), doc.positions_ ? kv.first.Mark() : value_.mark_);
    if (!kv.first.IsScalar()) key.fail("keys in " + what + " must be plain names");
    const std::string& name = kv.first.Scalar();
    if (std::find(keys_.begin(), keys_.end(), name) == keys_.end()) {
      const std::string elsewhere = misplaced ? misplaced(name) : "";
      if (!elsewhere.empty()) value_.child(name).fail(elsewhere);
      key.fail("unknown key " + in_quotes(name) + " in " + what + "; did you mean " + in_quotes(closest(name, keys_)) +
               "?");
    }
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      key.fail("duplicate key " + in_quotes(name) + " in " + what);
    seen.push_back(name);
  }
}

std::string Map::path(std::string_view key) const { return child_path(value_.path(), key); }

bool Map::has(std::string_view key) const { return at(key).present(); }

Value Map::at(std::string_view key) const { return value_.child(key); }

Value Map::require(std::string_view key) const {
  Value v = at(key);
  if (!v.present()) value_.fail("missing key " + in_quotes(path(key)));
  return v;
}

double Map::number(std::string_view key, double fallback, Range range) const {
  const Value v = at(key);
  return v.present() ? v.number(range) : fallback;
}

std::string Map::choice(std::string_view key, std::string fallback, const Keys& choices) const {
  const Value v = at(key);
  return v.present() ? v.choice(choices) : fallback;
}

Eigen::Vector3d Map::vector3(std::string_view key, const Eigen::Vector3d& fallback, Range range) const {
  if (!has(key)) return fallback;
  const std::vector<double> v = at(key).numbers(3, range);
  return {v[0], v[1], v[2]};
}

}  // namespace quadsim::schema
