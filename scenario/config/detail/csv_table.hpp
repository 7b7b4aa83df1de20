#pragma once
// Scenario-layer internal: the one reader of the CSV tables a scenario refers to (rule
// tables, wind tables, a sweep's samples.csv). Lines starting with '#' and blank lines are
// skipped; fields are split at commas and trimmed, a field in double quotes may hold
// commas ("" is a quote); every error is a ScenarioError at the file's line and the
// field's column.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace quadsim::csv {

struct Field {
  std::string text;
  int column;  // 1-based, of the field's first character
};

struct Line {
  int number;  // 1-based
  std::vector<Field> fields;
};

// One line's fields (a line without its newline).
std::vector<Field> split_row(std::string_view row);

class Table {
 public:
  // Reads `file` ("<file>: <noun> not found" if it cannot; "empty <noun>" without lines).
  Table(std::filesystem::path file, std::string noun);

  const std::vector<Line>& lines() const { return lines_; }
  [[noreturn]] void fail(int line, int column, const std::string& what) const;
  // The field as a finite number, else an error at it.
  double number(const Line& line, const Field& field) const;
  // Every line has `count` fields, else an error at the first that has not.
  void require_fields(std::size_t count) const;

 private:
  std::filesystem::path file_;
  std::vector<Line> lines_;
};

}  // namespace quadsim::csv
