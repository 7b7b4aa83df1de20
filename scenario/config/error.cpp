#include "quadsim/scenario/config/error.hpp"

namespace quadsim {

std::string Diagnostic::format() const {
  if (line <= 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

ScenarioError::ScenarioError(Diagnostic diagnostic)
    : std::runtime_error(diagnostic.format()), diagnostic_(std::move(diagnostic)) {}

}  // namespace quadsim
