#pragma once
// An output file written under a temporary name next to its final path and renamed into
// place only when complete, so the final path never holds a partial file. Destroying an
// uncommitted PendingFile removes the temporary.

#include <filesystem>
#include <string>
#include <stdexcept>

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

// Writes `text` to `file` under a temporary name and renames it into place, so that the
// file is whole or absent. Throws OutputError naming the file.
void write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace quadsim
