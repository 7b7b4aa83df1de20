// References on their own (docs/scenarios.md, `reference`), read through their fields.

#include "quadsim/scenario/config/config_files.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"
#include "quadsim/scenario/config/detail/spec_io.hpp"

namespace quadsim {

ReferenceSpec load_reference(const std::filesystem::path& file) {
  return parse_reference(schema::Document::read(file, "reference file"), file);
}

ReferenceSpec parse_reference(const std::string& yaml, const std::filesystem::path& source) {
  ReferenceSpec r;
  detail::read_fields_text(yaml, source, "reference", group_of(r), [&] { validate(r); });
  return r;
}

}  // namespace quadsim
