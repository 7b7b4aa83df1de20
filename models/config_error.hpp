#pragma once
// A parameter that is non-physical or inconsistent, as data: the field it names (a dotted
// path in the terms of the scenario files, e.g. "airframe.mass_kg") and why. A reader of
// a file maps the field to the line that set it; nobody parses the message for positions.

#include <stdexcept>
#include <string>
#include <vector>

namespace quadsim {

class ConfigError : public std::invalid_argument {
 public:
  // what() is "<field> <reason>", e.g. "airframe.mass_kg must be > 0 (got -1)". `also`
  // names other fields the problem involves, in the order to look for them when a file
  // leaves `field` at its default (a ground too small for the position limit names the
  // limit).
  ConfigError(std::string field, std::string reason, std::vector<std::string> also = {});

  const std::string& field() const { return fields_.front(); }
  const std::vector<std::string>& fields() const { return fields_; }  // field, then `also`
  const std::string& reason() const { return reason_; }

  // The same problem with `prefix` before every field ("vehicles[2]." "airframe.mass_kg").
  ConfigError prefixed(const std::string& prefix) const;

 private:
  std::vector<std::string> fields_;
  std::string reason_;
};

}  // namespace quadsim
