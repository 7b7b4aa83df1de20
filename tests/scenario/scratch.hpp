#pragma once
// Files for the scenario tests: a scratch folder per test process, reading a file whole,
// and the message a bad scenario gives.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "quadsim/scenario/config/scenario.hpp"

namespace quadsim::test {

// The message of the ScenarioError that loading `yaml` (named `file`) throws, or "no error".
inline std::string scenario_error(const std::string& yaml, const std::filesystem::path& file) {
  try {
    parse_scenario(yaml, file);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ostringstream out;
  out << std::ifstream(file).rdbuf();
  return out.str();
}

// A fresh folder under the temporary directory, unique to this process and `name`.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("quadsim_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// A file with `text` in the temporary folder, removed with the object.
struct TempFile {
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "_" + name)) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  std::filesystem::path path;
};

}  // namespace quadsim::test
