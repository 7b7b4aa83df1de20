#include "quadsim/fields/config_error.hpp"

namespace quadsim {

ConfigError::ConfigError(FieldPath field, std::string reason, std::vector<FieldPath> also)
    : std::invalid_argument(field.str() + " " + reason), reason_(std::move(reason)) {
  fields_.push_back(std::move(field));
  fields_.insert(fields_.end(), std::make_move_iterator(also.begin()), std::make_move_iterator(also.end()));
}

ConfigError ConfigError::prefixed(const FieldPath& prefix) const {
  std::vector<FieldPath> also;
  for (std::size_t i = 1; i < fields_.size(); ++i) also.push_back(prefix / fields_[i]);
  return ConfigError(prefix / fields_.front(), reason_, std::move(also));
}

}  // namespace quadsim
