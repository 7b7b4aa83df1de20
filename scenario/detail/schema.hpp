#pragma once
// Scenario-layer internal: the one reader of YAML schemas. Scenarios, controller configs,
// references and camera presets are all read through it, so that every file has the same
// rules and the same messages:
//   - a mapping names its keys; unknown and duplicate keys are errors, with the nearest
//     key suggested;
//   - every value is read through its dotted key path ("world.obstacles[1].p_W_m"), and
//     every error is a Diagnostic at the value's file, line and column;
//   - overrides (scenario/error.hpp) replace values by key path before they are read; an
//     error in an overridden value points at the override's origin, and an override that
//     names no key is an error;
//   - the position of every value read is kept, so that a problem found later (by the
//     engine's validation, models/config_error.hpp) points at the field's line.
// yaml-cpp types appear only in this header and the readers' .cpp files.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadsim/scenario/error.hpp"
#include "quadsim/scenario/names.hpp"

namespace quadsim::schema {

using Keys = std::vector<std::string_view>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Allowed values: lo (<, or <= when lo_open is false) value <= hi.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && v <= hi; }
  std::string describe() const;
};
inline constexpr Range kAny{};
inline constexpr Range kPositive{0.0, kInf, true};
inline constexpr Range kNonNegative{0.0, kInf, false};

std::string in_quotes(std::string_view s);  // 's'
std::string join(const Keys& words);        // 'a', 'b', 'c'
std::string format_number(double v);
// The candidate nearest to `word` by edit distance (the first of equals).
std::string_view closest(std::string_view word, const Keys& candidates);

class Value;
class Map;

class Document {
 public:
  // Parses `text`, the contents of `file` (a YAML syntax error is a ScenarioError at its
  // position). `overrides` replace values by key path as they are read.
  // `noun` names the file's root in messages ("unknown key 'x' in the scenario").
  // `root_key`, if not empty, makes the value at that key of the file's top mapping the
  // root (a sweep's inline scenario), its positions still the file's.
  Document(std::filesystem::path file, const std::string& text, std::string_view noun,
           std::vector<Override> overrides = {}, const std::string& root_key = "");
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // Reads `file`: "<file>: <noun> not found" and the like if it cannot.
  static std::string read(const std::filesystem::path& file, std::string_view noun);

  const std::filesystem::path& file() const { return file_; }
  Value root() const;
  // A mapping as messages name it: the root by the file's noun ("the scenario"), the
  // others by their path.
  std::string describe_map(const std::string& path) const;

  // A problem found after reading, about these fields (dotted key paths, first the main
  // one): at the first one's position, else at the nearest enclosing value read, trying
  // each field in turn; else at the file.
  [[noreturn]] void fail_at(const std::vector<std::string>& fields, const std::string& message) const;
  // Every override named a key the readers read; else a ScenarioError at its origin.
  void check_overrides_used() const;

  // A path in the file: absolute as is; relative, beside the file if it exists there,
  // else under the asset root.
  std::filesystem::path resolve(const std::filesystem::path& path) const;

  // The document as read: the file with every override used applied at its key path and
  // every file named by a value read (Value::existing_file) made absolute, as YAML that
  // reads the same from any folder (a list the file leaves out, with single elements
  // overridden, is written whole). Comments are not kept.
  std::string resolved_yaml() const;

  // The number read at a key path ("airframe.mass_kg", "initial.p_W_m[0]"): the file's,
  // an override's, or the default the reader used for a key the file leaves out.
  std::optional<double> number_read(const std::string& path) const;

 private:
  friend class Value;
  friend class Map;
  // Where a value came from: a position in the file, or an override.
  struct Origin {
    YAML::Mark mark = YAML::Mark::null_mark();
    int override_index = -1;
  };
  [[noreturn]] void fail(const Origin& at, const std::string& field, const std::string& message) const;
  std::optional<Value> override_at(const std::string& path) const;
  bool has_override_below(const std::string& path) const;
  void remember(const std::string& path, const Origin& at) const { seen_.emplace(path, at); }
  void remember_map(const std::string& path, const Keys& keys) const { maps_.emplace(path, keys); }
  void remember_number(const std::string& path, double v) const { numbers_[path] = v; }

  std::filesystem::path file_;
  std::string noun_;
  YAML::Node root_;
  std::vector<Override> overrides_;
  std::vector<YAML::Node> override_nodes_;
  mutable std::vector<bool> used_;              // per override
  mutable std::map<std::string, Origin> seen_;  // every value read, by path
  mutable std::map<std::string, Keys> maps_;    // every mapping opened, with its keys
  mutable std::map<std::string, std::filesystem::path> files_;  // every file read, by path, resolved
  mutable std::map<std::string, std::vector<double>> filled_lists_;  // absent lists with elements overridden
  mutable std::map<std::string, double> numbers_;                    // every number read or defaulted, by path
};

// A value at a key path: from the file, from an override, or absent (neither).
class Value {
 public:
  const std::string& path() const { return path_; }
  const Document& document() const { return *doc_; }
  bool present() const { return static_cast<bool>(node_); }
  bool from_override() const { return origin_.override_index >= 0; }
  bool is_map() const { return present() && node_.IsMap(); }
  bool is_sequence() const { return present() && node_.IsSequence(); }
  bool is_scalar() const { return present() && node_.IsScalar(); }

  // A list's length, and its element i: an override of path[i], else the list's own.
  std::size_t size() const { return is_sequence() ? node_.size() : 0; }
  Value element(std::size_t i) const;
  // A mapping's value at `key` (an override of path.key, else the mapping's own), without
  // checking the mapping's other keys; absent if there is none.
  Value child(std::string_view key) const;

  double number(Range range = kAny) const;
  long long integer(Range range) const;
  std::uint64_t unsigned_integer() const;
  bool boolean() const;
  std::string text() const;
  std::string choice(const Keys& choices) const;  // one of them, with a suggestion otherwise
  // A list of `count` numbers; absent, `fallback` (then overrides of single elements
  // still apply), or an error without one.
  std::vector<double> numbers(std::size_t count, Range range = kAny,
                              const std::vector<double>* fallback = nullptr) const;
  Eigen::Vector3d vector3(Range range = kAny) const;
  std::vector<std::string> names() const;  // a list of strings
  // A file named by this value (Document::resolve) that must exist.
  std::filesystem::path existing_file() const;
  Map map(Keys keys) const;
  // The value as flow-style YAML text ("0.5", "[1, 2]", "{type: pd}"), as an override's.
  std::string yaml() const;
  // Where it is, for messages: "file:line:column", or the override's origin.
  std::string position() const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  friend class Document;
  friend class Map;
  Value(const Document* doc, YAML::Node node, std::string path, Document::Origin origin)
      : doc_(doc), node_(std::move(node)), path_(std::move(path)), origin_(origin) {}
  std::string scalar(const char* expected) const;
  void check_range(double v, Range range) const;

  const Document* doc_;
  YAML::Node node_;  // invalid when absent
  std::string path_;
  Document::Origin origin_;
};

// A mapping with a fixed set of keys. Construction rejects anything else, and duplicates.
// An absent value reads as an empty mapping, so that its keys take their defaults (and
// overrides of its keys still apply).
class Map {
 public:
  Map(const Value& value, Keys keys);

  const std::string& path() const { return value_.path(); }
  const Value& value() const { return value_; }
  std::string path(std::string_view key) const;
  bool has(std::string_view key) const;  // in the file, or overridden (itself or below it)
  Value at(std::string_view key) const;  // present or absent
  Value require(std::string_view key) const;
  Map map(std::string_view key, Keys keys) const { return Map(at(key), std::move(keys)); }
  Map required_map(std::string_view key, Keys keys) const { return Map(require(key), std::move(keys)); }

  double number(std::string_view key, double fallback, Range range = kAny) const;
  double required_number(std::string_view key, Range range = kAny) const { return require(key).number(range); }
  bool boolean(std::string_view key, bool fallback) const;
  std::string text(std::string_view key) const { return require(key).text(); }
  std::string choice(std::string_view key, std::string fallback, const Keys& choices) const;
  Eigen::Vector3d vector3(std::string_view key, const Eigen::Vector3d& fallback, Range range = kAny) const;

 private:
  Value value_;
  Keys keys_;
};

// A mapping whose allowed keys depend on its `tag` key (a reference's 'type', an
// obstacle's 'shape'): reads the tag (one of `tags`) into `tag_value`, then the mapping
// with keys_of(tag_value).
Map tagged_map(const Value& value, std::string_view tag, const Keys& tags, Keys (*keys_of)(std::string_view),
               std::string& tag_value);

// One of the enum's names (scenario/names.hpp), with a suggestion otherwise.
template <class Enum>
Enum read_enum(const Value& value) {
  const auto& names = EnumNames<Enum>::names;
  return enum_named<Enum>(value.choice(Keys(names.begin(), names.end())));
}

}  // namespace quadsim::schema
