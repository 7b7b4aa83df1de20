#include "apps/output_space.hpp"

#include <string>

namespace quadsim {

void add_allow_large_output(CLI::App& command, bool& allow) {
  command.add_flag("--allow-large-output", allow,
                   "Run even if the streamed outputs' estimated size exceeds the free space of their file system");
}

void require_space(std::span<const PlannedOutput> planned, bool allowed) {
  if (allowed) return;
  try {
    require_output_space(planned);
  } catch (const OutputError& e) {
    throw OutputError(std::string(e.what()) + "; --allow-large-output runs it anyway");
  }
}

}  // namespace quadsim
