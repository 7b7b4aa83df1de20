#pragma once
// `quadsim gallery DIR`: DIR/gallery.md and its images in DIR/gallery/, every kind of
// figure quadsim draws and a frame of every camera preset, made from short runs of the
// shipped scenarios. The repository keeps docs/gallery.md so that a change to the plot or
// video style shows in review; `quadsim gallery docs` regenerates it.

#include <filesystem>
#include <ostream>

#include "quadsim/engine/input.hpp"

namespace quadsim {

// Writes the gallery (replacing DIR/gallery/'s images); `log` gets one line per image.
// Returns the exit code: 0, or interrupted's if the stop flag was raised. Throws
// ScenarioError, OutputError, PlotError or RenderError for what cannot be read or written.
int write_gallery(const std::filesystem::path& dir, const StopFlag* stop_flag, std::ostream& log);

}  // namespace quadsim
