#include "quadsim/world/output_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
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

}  // namespace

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
