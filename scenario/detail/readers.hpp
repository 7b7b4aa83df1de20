#pragma once
// Scenario-layer internal: the readers of the schemas inside a document (a reference is a
// file of its own or the `reference:` node of a scenario; a camera preset likewise).

#include <filesystem>

#include "quadsim/controllers/fuzzy_controller.hpp"
#include "quadsim/controllers/pd.hpp"
#include "quadsim/controllers/reference.hpp"
#include "quadsim/render/camera.hpp"
#include "quadsim/scenario/detail/schema.hpp"
#include "quadsim/scenario/expectations.hpp"
#include "quadsim/world/scene.hpp"

namespace quadsim::schema {

ReferenceSpec read_reference(const Value& value);
CameraSpec read_camera(const Value& value);
PdDesign read_pd_design(const Value& root);
// Rule tables are named relative to the config file.
FuzzyConfig read_fuzzy_config(const Value& root, const AirframeParams& believed, double gravity_m_s2);
// A scenario's `expectations:`, whose body names are checked against the world's and the
// vehicles' (in SimConfig::vehicles order).
std::vector<Expectation> read_expectations(const Map& root, const WorldDesc& world,
                                           const std::vector<std::string>& vehicles);

// Reads `file` as a document and `read` its root; checks that the document's overrides
// were all used.
template <class Read>
auto read_file(const std::filesystem::path& file, std::string_view noun, Read&& read) {
  const Document doc(file, Document::read(file, noun), noun);
  auto result = read(doc.root());
  doc.check_overrides_used();
  return result;
}

}  // namespace quadsim::schema
