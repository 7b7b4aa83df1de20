#pragma once
// Scenario-layer internal: a file of its own read through a struct's fields, as a
// scenario's are (scenario/config/spec_yaml.cpp): a controller config, a reference. `check`
// runs on the value read (its ranges, its validate()); a ConfigError it throws is reported
// at the field's line, as a ScenarioError.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "quadsim/fields/fields.hpp"

namespace quadsim::detail {

void read_fields_file(const std::filesystem::path& file, std::string_view noun, const GroupRef& group,
                      const std::function<void()>& check);
// The same from YAML text that `source` names in messages.
void read_fields_text(const std::string& yaml, const std::filesystem::path& source, std::string_view noun,
                      const GroupRef& group, const std::function<void()>& check);

}  // namespace quadsim::detail
