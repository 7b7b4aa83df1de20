#pragma once
// A small streaming JSON writer for summary.json: two-space indentation, commas handled,
// strings escaped, and non-finite numbers (an unreached metric is +inf) written as null,
// since JSON has no infinity.

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace quadsim {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  JsonWriter& key(std::string_view name);  // the next value is this member's

  JsonWriter& value(double v);
  JsonWriter& value(std::int64_t v);
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }

  // key(name).value(v)
  template <class T>
  JsonWriter& member(std::string_view name, const T& v) {
    return key(name).value(v);
  }

 private:
  JsonWriter& open(char bracket);
  JsonWriter& close(char bracket);
  void before_value();  // comma and newline unless first, or nothing after a key
  void newline();

  std::ostream& out_;
  std::vector<bool> has_items_;  // per open container
  bool after_key_ = false;
};

// s with JSON string escapes, quotes included.
std::string json_quoted(std::string_view s);

}  // namespace quadsim
