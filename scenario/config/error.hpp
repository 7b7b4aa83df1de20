#pragma once
// Problems with the files a run reads (scenarios, controller configs, rule tables,
// references, camera presets, command-line overrides), as data: where, which field, what.

#include <stdexcept>
#include <string>
#include <vector>

namespace quadsim {

struct Diagnostic {
  std::string file;     // the file, or an override's origin ("command line --seed 5")
  int line = 0;         // 1-based; 0 when unknown
  int column = 0;       // 1-based; 0 when unknown
  std::string field;    // dotted key path, e.g. "airframe.mass_kg"; empty when none
  std::string message;  // what is wrong, e.g. "'airframe.mass_kg' must be > 0 (got -1)"

  // "<file>:<line>:<column>: <message>", or "<file>: <message>" without a position.
  std::string format() const;
};

// Every problem with an input file; what() is the diagnostic's format().
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(Diagnostic diagnostic);
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

// One value of a scenario replaced before it is read, from the command line or a sweep.
struct Override {
  std::string key_path;  // e.g. "airframe.mass_kg", "initial.p_W_m[0]", "controller"
  std::string yaml;      // the new value as YAML: "0.5", "[1, 2, 3]", "{type: fuzzy}"
  std::string origin;    // where it comes from, for messages: "command line --seed 5", "sweep.yaml:12:7"
};

}  // namespace quadsim
