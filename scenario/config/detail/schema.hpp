#pragma once
// Scenario-layer internal: the one reader of YAML documents. Scenarios (through the spec's
// fields, scenario/config/spec.hpp), controller configs, sweep specs and camera presets are all
// read through it, so that every file has the same rules and the same messages:
//   - a mapping names its keys; unknown and duplicate keys are errors, with the nearest
//     key suggested;
//   - every value is read through its dotted key path ("world.obstacles[1].p_W_m"), and
//     every error is a Diagnostic at the value's file, line and column;
//   - a value given apart from any file (an override) is a document of its own, whose
//     messages name its origin and whose paths start at its key path.
// yaml-cpp types appear only in this header and the readers' .cpp files.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "quadsim/fields/fields.hpp"
#include "quadsim/scenario/config/detail/text.hpp"
#include "quadsim/scenario/config/error.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/world/assets.hpp"

namespace quadsim {
struct SourcePosition;
}

namespace quadsim::schema {

class Value;
class Map;

class Document {
 public:
  // Parses `text`, the contents of `file` (a YAML syntax error is a ScenarioError at its
  // position). `noun` names the file's root in messages ("unknown key 'x' in the scenario").
  // `root_key`, if not empty, makes the value at that key of the file's top mapping the
  // root (a sweep's inline scenario), its positions still the file's.
  Document(std::filesystem::path file, const std::string& text, std::string_view noun, const std::string& root_key = "");
  // A value given apart from any file: `yaml`, from `origin` ("command line --set a=1"),
  // for the key path `path`; its relative file names resolve beside `anchor`.
  struct Given {
    std::string yaml;
    std::string origin;
    std::string path;
    std::filesystem::path anchor;
  };
  explicit Document(const Given& given);
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  // Reads `file`: "<file>: <noun> not found" and the like if it cannot.
  static std::string read(const std::filesystem::path& file, std::string_view noun);

  const std::filesystem::path& file() const { return file_; }
  Value root() const;
  // A mapping as messages name it: the root by the file's noun ("the scenario"), the
  // others by their path.
  std::string describe_map(const std::string& path) const;

  // A path in the file, by the one rule (world/assets.hpp find_file): absolute as is;
  // relative, beside the file if it exists there, else under the asset root.
  FoundFile resolve(const std::filesystem::path& path) const;

  // A file given on the command line or in Python, by the same rule anchored at the
  // current directory; "<file>: <noun> not found (looked for A, then B)" if neither has it.
  static std::filesystem::path locate(const std::filesystem::path& file, std::string_view noun);

 private:
  friend class Value;
  friend class Map;
  [[noreturn]] void fail(const YAML::Mark& at, const std::string& field, const std::string& message) const;

  std::filesystem::path file_;    // for messages: the file, or a given value's origin
  std::filesystem::path anchor_;  // relative names resolve beside it
  std::string noun_;
  std::string root_path_;
  bool positions_ = true;
  YAML::Node root_;
};

// A value at a key path, or absent.
class Value {
 public:
  const std::string& path() const { return path_; }
  const Document& document() const { return *doc_; }
  bool present() const { return static_cast<bool>(node_); }
  bool is_map() const { return present() && node_.IsMap(); }
  bool is_sequence() const { return present() && node_.IsSequence(); }
  bool is_scalar() const { return present() && node_.IsScalar(); }

  // A list's length, and its element i.
  std::size_t size() const { return is_sequence() ? node_.size() : 0; }
  Value element(std::size_t i) const;
  // A mapping's value at `key`, without checking the mapping's other keys; absent if there
  // is none.
  Value child(std::string_view key) const;
  // A mapping's keys, in the file's order.
  std::vector<std::string> keys() const;

  double number(Range range = kAny) const;
  long long integer(Range range) const;
  std::uint64_t unsigned_integer() const;
  bool boolean() const;
  std::string text() const;
  std::string choice(const Keys& choices) const;  // one of them, with a suggestion otherwise
  // A list of `count` numbers (any count: 0).
  std::vector<double> numbers(std::size_t count, Range range = kAny) const;
  std::vector<std::string> names() const;  // a list of strings
  // A file named by this value (Document::resolve) that must exist.
  std::filesystem::path existing_file() const;
  Map map(Keys keys) const;
  // The value as flow-style YAML text ("0.5", "[1, 2]", "{type: pd}"), as an override's.
  std::string yaml() const;
  // Where it is, for messages: "file:line:column", or a given value's origin.
  std::string position() const;
  SourcePosition source() const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  friend class Document;
  friend class Map;
  Value(const Document* doc, YAML::Node node, std::string path, YAML::Mark mark)
      : doc_(doc), node_(std::move(node)), path_(std::move(path)), mark_(mark) {}
  std::string scalar(const char* expected) const;
  void check_range(double v, Range range) const;

  const Document* doc_;
  YAML::Node node_;  // invalid when absent
  std::string path_;
  YAML::Mark mark_;  // where it is; an absent value: where its mapping is
};

// A mapping with a fixed set of keys. Construction rejects anything else, and duplicates;
// `misplaced` may say why a key belongs elsewhere. An absent value reads as an empty
// mapping, so that its keys take their defaults.
class Map {
 public:
  Map(const Value& value, Keys keys, const std::function<std::string(std::string_view)>& misplaced = {});

  const std::string& path() const { return value_.path(); }
  const Value& value() const { return value_; }
  std::string path(std::string_view key) const;
  bool has(std::string_view key) const;
  Value at(std::string_view key) const;  // present or absent
  Value require(std::string_view key) const;
  Map map(std::string_view key, Keys keys) const { return Map(at(key), std::move(keys)); }
  Map required_map(std::string_view key, Keys keys) const { return Map(require(key), std::move(keys)); }

  double number(std::string_view key, double fallback, Range range = kAny) const;
  double required_number(std::string_view key, Range range = kAny) const { return require(key).number(range); }
  std::string text(std::string_view key) const { return require(key).text(); }
  std::string choice(std::string_view key, std::string fallback, const Keys& choices) const;
  Eigen::Vector3d vector3(std::string_view key, const Eigen::Vector3d& fallback, Range range = kAny) const;

 private:
  Value value_;
  Keys keys_;
};

// One of the enum's names (EnumNames, declared beside each enum), with a suggestion otherwise.
template <class Enum>
Enum read_enum(const Value& value) {
  const auto& names = EnumNames<Enum>::names;
  return enum_named<Enum>(value.choice(Keys(names.begin(), names.end())));
}

}  // namespace quadsim::schema
