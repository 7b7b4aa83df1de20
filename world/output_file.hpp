#pragma once
// An output file written under a temporary name next to its final path and renamed into
// place only when complete, so the final path never holds a partial file. Destroying an
// uncommitted PendingFile removes the temporary.

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>

namespace quadsim {

// An output file or folder that cannot be written; the message names it.
class OutputError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

// Creates `dir` and its parents if missing; throws OutputError naming it if it cannot.
void create_output_directory(const std::filesystem::path& dir);

class PendingFile {
 public:
  // Throws OutputError naming final_path if its directory does not exist or final_path
  // is a directory.
  explicit PendingFile(std::filesystem::path final_path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_path_; }
  const std::filesystem::path& final_path() const { return final_path_; }

  // Renames the temporary to the final path; throws OutputError naming it on failure
  // (and removes the temporary).
  void commit();
  // Removes the temporary (no-op once committed).
  void discard() noexcept;

 private:
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  bool done_ = false;
};

// One file a run will stream, and its estimated size, so that a run that would fill the
// disk is refused before it starts rather than failing hours in.
struct PlannedOutput {
  std::filesystem::path file;  // where it will be written (the first, with several copies)
  std::uintmax_t bytes = 0;    // its estimated size [B]
  std::string basis;           // how the estimate was made: "2000001 rows of ~680 B"
  std::uintmax_t copies = 1;   // files like it beside it (a sweep's samples' telemetry)
};

// Throws OutputError, naming the estimate, when the outputs would not fit: their sum
// beyond the space free to this user on the file system of each file's folder (of its
// nearest existing ancestor, as the folder may not exist yet), or one file beyond the
// process's file-size limit (RLIMIT_FSIZE, `ulimit -f`), which would kill it part way.
void require_output_space(std::span<const PlannedOutput> outputs);

// "1.4 GB": bytes in decimal units with three significant digits.
std::string format_bytes(std::uintmax_t bytes);

// Writes `text` to `file` under a temporary name and renames it into place, so that the
// file is whole or absent. Throws OutputError naming the file.
void write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace quadsim
