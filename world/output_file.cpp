#include "quadsim/world/output_file.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <system_error>

namespace quadsim {
namespace {

// ".<name>.<pid>.<n>.partial": hidden, and unique across processes (pid) and threads (n).
// Built by appending, which also sidesteps GCC 12's false -Wrestrict on "." + string.
std::string temp_name(const std::filesystem::path& final_path) {
  static std::atomic<unsigned> counter{0};
  std::string name(1, '.');
  name.append(final_path.filename().string());
  name.append(1, '.').append(std::to_string(::getpid()));
  name.append(1, '.').append(std::to_string(counter++));
  name.append(".partial");
  return name;
}

// The nearest ancestor of `path` (itself included) that exists, whose file system the
// path will be on once its folders are made.
std::filesystem::path existing_ancestor(const std::filesystem::path& path) {
  std::filesystem::path at = std::filesystem::absolute(path);
  std::error_code error;
  while (!std::filesystem::exists(at, error) && at.has_relative_path()) at = at.parent_path();
  return at;
}

// The process's limit on the size of one file [B], or none.
std::uintmax_t file_size_limit() {
  rlimit limit{};
  if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return UINTMAX_MAX;
  return static_cast<std::uintmax_t>(limit.rlim_cur);
}

// Saturating, as an estimate of a run of 1e9 s may overflow.
std::uintmax_t total_bytes(const PlannedOutput& o) {
  return o.copies != 0 && o.bytes > UINTMAX_MAX / o.copies ? UINTMAX_MAX : o.bytes * o.copies;
}

std::string estimate_text(const PlannedOutput& o) {
  const std::string copies = o.copies == 1 ? "" : std::to_string(o.copies) + " files like ";
  return copies + o.file.string() + ": " + format_bytes(total_bytes(o)) + " (" + o.basis + ")";
}

}  // namespace

std::string format_bytes(std::uintmax_t bytes) {
  static constexpr const char* kUnits[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  double value = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (value >= 1000.0 && unit + 1 < std::size(kUnits)) {
    value /= 1000.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.3g %s", value, kUnits[unit]);
  return text;
}

void require_output_space(std::span<const PlannedOutput> outputs) {
  const std::uintmax_t per_file = file_size_limit();
  for (const PlannedOutput& o : outputs) {
    if (o.bytes > per_file) {
      throw OutputError("cannot write " + estimate_text(o) + ": beyond this process's file-size limit of " +
                        format_bytes(per_file) + " (ulimit -f)");
    }
  }
  // Outputs on one file system share its free space.
  struct Use {
    std::uintmax_t bytes = 0;
    std::filesystem::path where;
    std::string list;
  };
  std::map<std::uintmax_t, Use> by_device;  // keyed by the free space's identity: its folder's device
  for (const PlannedOutput& o : outputs) {
    const std::filesystem::path folder = existing_ancestor(o.file.has_parent_path() ? o.file.parent_path() : ".");
    struct stat info {};
    const std::uintmax_t device = ::stat(folder.c_str(), &info) == 0 ? static_cast<std::uintmax_t>(info.st_dev) : 0;
    Use& use = by_device[device];
    use.bytes = use.bytes > UINTMAX_MAX - total_bytes(o) ? UINTMAX_MAX : use.bytes + total_bytes(o);
    if (use.where.empty()) use.where = folder;
    use.list += (use.list.empty() ? "" : ", ") + estimate_text(o);
  }
  for (const auto& [device, use] : by_device) {
    std::error_code error;
    const std::filesystem::space_info space = std::filesystem::space(use.where, error);
    if (error || use.bytes <= space.available) continue;
    throw OutputError("the outputs would take about " + format_bytes(use.bytes) + " (" + use.list + "), but " +
                      use.where.string() + " has " + format_bytes(space.available) + " free");
  }
}

void create_output_directory(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw OutputError("cannot create output directory " + dir.string() + ": " + error.message());
}

PendingFile::PendingFile(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  const std::filesystem::path directory =
      final_path_.has_parent_path() ? final_path_.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) {
    throw OutputError("cannot write " + final_path_.string() + ": directory " + directory.string() + " does not exist");
  }
  if (std::filesystem::is_directory(final_path_, error)) {
    throw OutputError("cannot write " + final_path_.string() + ": it is a directory");
  }
  temp_path_ = directory / temp_name(final_path_);
}

PendingFile::~PendingFile() { discard(); }

void PendingFile::commit() {
  std::error_code error;
  std::filesystem::rename(temp_path_, final_path_, error);
  if (error) {
    discard();
    throw OutputError("cannot write " + final_path_.string() + ": " + error.message());
  }
  done_ = true;
}

void PendingFile::discard() noexcept {
  if (done_) return;
  std::error_code ignored;
  std::filesystem::remove(temp_path_, ignored);
  done_ = true;
}

void write_text_file(const std::filesystem::path& file, const std::string& text) {
  PendingFile pending(file);
  {
    std::ofstream out(pending.temp_path(), std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw OutputError("cannot write " + file.string());
  }
  pending.commit();
}

}  // namespace quadsim
