#include "quadsim/world/assets.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace quadsim {

namespace {

namespace fs = std::filesystem;

bool is_asset_root(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "meshes" / "quadcopter.glb", ec);
}

// The folder of the file that holds this function: the program, or the shared object
// (such as the Python module) that it was linked into.
std::optional<fs::path> code_folder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&code_folder), &info) == 0 || info.dli_fname == nullptr) return std::nullopt;
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  if (ec) return std::nullopt;
  return file.parent_path();
}

std::optional<fs::path> program_folder() {
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  return exe.parent_path();
}

struct Search {
  std::vector<fs::path> tried;

  std::optional<fs::path> check(const fs::path& dir) {
    if (std::find(tried.begin(), tried.end(), dir) == tried.end()) tried.push_back(dir);
    if (is_asset_root(dir)) return dir;
    return std::nullopt;
  }

  std::optional<fs::path> above(const std::optional<fs::path>& start) {
    if (!start) return std::nullopt;
    for (fs::path dir = *start;; dir = dir.parent_path()) {
      if (auto found = check(dir / "assets")) return found;
      if (auto found = check(dir / "share" / "quadsim" / "assets")) return found;
      if (dir == dir.parent_path()) return std::nullopt;
    }
  }

  [[noreturn]] void fail() const {
    std::string places;
    for (const fs::path& p : tried) places += (places.empty() ? "" : ", ") + p.string();
    throw AssetError("cannot find quadsim's assets (a folder with meshes/quadcopter.glb); looked in " + places +
                     "; set QUADSIM_ASSETS or pass --assets DIR");
  }
};

// Function-local, so that a consumer's static initializer (world/assets.hpp) may add to it.
struct Registry {
  std::mutex mutex;
  std::optional<fs::path> root;
  std::vector<fs::path> search_paths;
};

Registry& registry() {
  static Registry r;
  return r;
}

fs::path search_asset_root() {
  Search search;
  if (const char* env = std::getenv("QUADSIM_ASSETS"); env != nullptr && *env != '\0') {
    if (auto found = search.check(env)) return *found;
    search.fail();
  }
  if (auto found = search.above(code_folder())) return *found;
  if (auto found = search.above(program_folder())) return *found;
  for (const fs::path& dir : registry().search_paths) {
    if (auto found = search.check(dir)) return *found;
  }
  if (auto found = search.check(QUADSIM_INSTALLED_ASSET_DIR)) return *found;
  search.fail();
}

}  // namespace

void set_asset_root(const fs::path& dir) {
  if (!is_asset_root(dir)) {
    throw AssetError("not a quadsim asset folder (no meshes/quadcopter.glb): " + dir.string());
  }
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.root = fs::absolute(dir);
}

fs::path asset_root() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (!r.root) r.root = search_asset_root();
  return *r.root;
}

fs::path asset_path(std::string_view relative) { return asset_root() / relative; }

std::string FoundFile::places() const {
  std::string out = "looked for ";
  for (std::size_t i = 0; i < looked.size(); ++i) out.append(i == 0 ? "" : ", then ").append(looked[i].string());
  return out;
}

FoundFile find_file(const fs::path& path, const fs::path& anchor) {
  FoundFile f;
  f.looked.push_back(path.is_absolute() ? path : anchor / path);  // as given: messages name it so
  if (!path.is_absolute()) {
    try {
      f.looked.push_back((asset_root() / path).lexically_normal());
    } catch (const AssetError&) {
      // No asset root: the anchor is the only place.
    }
  }
  for (const fs::path& place : f.looked) {
    std::error_code ec;
    if (!fs::exists(place, ec)) continue;
    f.file = place;
    f.found = true;
    return f;
  }
  f.file = f.looked.front();
  return f;
}

void add_asset_search_path(const fs::path& dir) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.search_paths.push_back(dir);
}

}  // namespace quadsim
