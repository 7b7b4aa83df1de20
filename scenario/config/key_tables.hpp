#pragma once
// The key tables of docs/scenarios.md and docs/controllers.md, made from the fields
// (fields/fields.hpp): each section a mapping of the spec (a controller type's, an
// obstacle shape's, an expectation's...), its keys flattened through the mappings below
// it, with the unit, the default, the range and the doc line of each. `quadsim keys`
// prints them and keeps the docs' marked tables equal to them:
//
//   <!-- keys: airframe -->
//   | key | unit | default | range | meaning |
//   ...
//   <!-- /keys -->

#include <string>
#include <vector>

namespace quadsim {

struct KeyRow {
  std::string key;  // dotted below the section's mapping: "motor.w_max_rad_s"
  std::string unit, default_value, range, meaning;
};

struct KeyTable {
  std::string name;  // the marker's name: "airframe", "controller pd", "expectation metric"
  std::vector<KeyRow> rows;
  std::string markdown() const;  // the table, a line per key, ending in a newline
};

// Every section, in the docs' order (the controller types of the default registry).
std::vector<KeyTable> key_tables();

// `text` with the table of every marked section replaced by the generated one. Throws
// std::invalid_argument naming a marker that names no section, or that is not closed.
std::string with_key_tables(const std::string& text, const std::vector<KeyTable>& tables);

}  // namespace quadsim
