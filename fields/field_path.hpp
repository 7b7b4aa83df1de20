#pragma once
// A field's path in a scenario's tree, as the files and --set name it:
// "vehicles[1].airframe.mass_kg", "initial.p_W_m[2]". Paths are built by parts (a key, an
// element) and compared and prefixed as paths, never as text glued together.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace quadsim {

class FieldPath {
 public:
  struct Part {
    std::string key;         // a mapping's key; empty for an element
    std::size_t index = 0;   // a list's element
    bool is_index() const { return key.empty(); }
  };

  FieldPath() = default;
  // "a.b[2].c"; throws std::invalid_argument("malformed key path '...'") for anything else.
  static FieldPath parse(std::string_view text);

  FieldPath operator/(std::string_view key) const;   // a key below this one
  FieldPath operator[](std::size_t index) const;     // an element of this list
  FieldPath operator/(const FieldPath& rest) const;  // `rest` below this one

  bool empty() const { return text_.empty(); }
  const std::string& str() const { return text_; }
  std::vector<Part> parts() const;
  FieldPath parent() const;  // "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a" -> ""
  bool starts_with(const FieldPath& prefix) const;  // part by part: "a.b" starts "a.b[1]", not "a.bc"

  friend bool operator==(const FieldPath&, const FieldPath&) = default;
  friend auto operator<=>(const FieldPath&, const FieldPath&) = default;

 private:
  explicit FieldPath(std::string text) : text_(std::move(text)) {}
  std::string text_;
};

}  // namespace quadsim
