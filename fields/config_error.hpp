#pragma once
// A parameter that is non-physical or inconsistent, as data: the field it names (a path
// in the terms of the scenario files, relative to the struct that was checked) and why.
// Whoever checked a part of a bigger struct prefixes the path with where that part sits
// ("vehicles[2].airframe" / "mass_kg"); a reader of a file maps the path to the line that
// set it. Nobody parses the message for positions.

#include <stdexcept>
#include <string>
#include <vector>

#include "quadsim/fields/field_path.hpp"

namespace quadsim {

class ConfigError : public std::invalid_argument {
 public:
  // what() is "<field> <reason>", e.g. "mass_kg must be > 0 (got -1)". `also` names
  // other fields the problem involves, in the order to look for them when a file leaves
  // `field` at its default (a ground too small for the position limit names the limit).
  ConfigError(FieldPath field, std::string reason, std::vector<FieldPath> also = {});

  const FieldPath& field() const { return fields_.front(); }
  const std::vector<FieldPath>& fields() const { return fields_; }  // field, then `also`
  const std::string& reason() const { return reason_; }

  // The same problem with every field below `prefix`.
  ConfigError prefixed(const FieldPath& prefix) const;

 private:
  std::vector<FieldPath> fields_;
  std::string reason_;
};

}  // namespace quadsim
