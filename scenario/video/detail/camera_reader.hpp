#pragma once
// Scenario-layer internal: the reader of a camera preset through the schema reader (a
// preset is a file of its own, or a node of another).

#include <filesystem>

#include "quadsim/render/camera.hpp"
#include "quadsim/scenario/config/detail/schema.hpp"

namespace quadsim::schema {

CameraSpec read_camera(const Value& value);

// Reads `file` as a document and `read` its root.
template <class Read>
auto read_file(const std::filesystem::path& given, std::string_view noun, Read&& read) {
  const std::filesystem::path file = Document::locate(given, noun);
  const Document doc(file, Document::read(file, noun), noun);
  return read(doc.root());
}

}  // namespace quadsim::schema
