#include "quadsim/scenario/json_output.hpp"

#include <fstream>

#include "quadsim/world/output_file.hpp"

namespace quadsim {

void write_json_file(const Json& json, const std::filesystem::path& file) {
  PendingFile pending(file);
  {
    std::ofstream out(pending.temp_path(), std::ios::binary | std::ios::trunc);
    out << json.dump(2) << '\n';
    if (!out.flush()) throw OutputError("cannot write " + file.string());
  }
  pending.commit();
}

}  // namespace quadsim
