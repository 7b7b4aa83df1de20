#include "quadsim/scenario/run/json_output.hpp"

#include "quadsim/world/output_file.hpp"

namespace quadsim {

void write_json_file(const Json& json, const std::filesystem::path& file) {
  write_text_file(file, json.dump(2) + "\n");
}

}  // namespace quadsim
