#pragma once
// The asset root: the meshes, rule tables, controller configs, camera presets and
// scenarios that ship with quadsim (assets/ in the source tree, share/quadsim/assets once
// installed). It is found at run time, never compiled in from the source tree, in this
// order:
//   1. set_asset_root(dir), e.g. from `quadsim --assets DIR` or a library user;
//   2. the environment variable QUADSIM_ASSETS, if set and not empty;
//   3. beside the running program, or the shared object that holds this code (the Python
//      module): the nearest folder above it with assets/ (a source or build tree) or
//      share/quadsim/assets (an installed tree);
//   4. the installed package's assets, for a program built against it wherever it was
//      installed (its CMake config defines QUADSIM_PACKAGE_ASSET_DIR for consumers);
//   5. the install prefix's share/quadsim/assets.
// A folder counts as an asset root when it holds meshes/quadcopter.glb.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace quadsim {

// No asset root could be found; the message lists every place searched.
class AssetError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// Throws AssetError if `dir` is not an asset root.
void set_asset_root(const std::filesystem::path& dir);

// The root, searched for once (thread-safe). Throws AssetError.
std::filesystem::path asset_root();

// `relative` under the asset root.
std::filesystem::path asset_path(std::string_view relative);

// Where a path given relative was looked for, and what was found.
struct FoundFile {
  std::filesystem::path file;                 // the first place that exists, else the first looked
                                              // (anchor / path as given, or under the asset root)
  std::vector<std::filesystem::path> looked;  // every place, in order
  bool found = false;
  // "looked for A, then B", for a message that the file is missing.
  std::string places() const;
};

// The one rule for every relative path, a scenario, sweep spec, camera preset, mesh,
// controller config, rule or CSV table, whether given on the command line, in Python or
// in a file: an absolute path is itself; a relative one is looked for relative to
// `anchor` first (the current directory, "", for a path given on the command line or in
// Python; the folder of the file that names it, for a path written in a file), then
// under the asset root (asset_root(); skipped if none can be found).
FoundFile find_file(const std::filesystem::path& path, const std::filesystem::path& anchor = {});

// A place to look for the asset root after the program's own folders (step 4 above).
void add_asset_search_path(const std::filesystem::path& dir);

#ifdef QUADSIM_PACKAGE_ASSET_DIR
namespace detail {
inline const bool package_assets_known = (add_asset_search_path(QUADSIM_PACKAGE_ASSET_DIR), true);
}  // namespace detail
#endif

}  // namespace quadsim
