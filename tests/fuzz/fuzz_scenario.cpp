// libFuzzer target on the scenario loader: any bytes are either a scenario or one
// ScenarioError. Anything else that escapes (another exception, a crash, a sanitizer
// report) is a bug; each one found becomes a file in tests/data/bad/ with its message.
//
//   build: cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DQUADSIM_FUZZ=ON
//   run:   build-fuzz/tests/fuzz/fuzz_scenario corpus/ tests/data/bad assets/scenarios -max_total_time=60
// The loader resolves relative paths beside the file it is told it reads: the shipped
// scenarios' folder, so that the corpus's meshes and controller configs are found.

#include <cstddef>
#include <cstdint>
#include <string>

#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/world/assets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = quadsim::asset_path("scenarios/fuzz.yaml");
  try {
    quadsim::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), file);
  } catch (const quadsim::ScenarioError&) {
    // The one way a bad scenario may fail.
  }
  return 0;
}
