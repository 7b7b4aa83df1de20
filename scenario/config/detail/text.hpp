#pragma once
// Scenario-layer internal: the wording of every message about a file, a key or a value
// (no YAML here, so that the layers above the reader use it too).

#include <string>
#include <string_view>
#include <vector>

namespace quadsim::schema {

using Keys = std::vector<std::string_view>;

std::string in_quotes(std::string_view s);  // 's'
std::string join(const Keys& words);        // 'a', 'b', 'c'
std::string format_number(double v);
// The candidate nearest to `word` by edit distance (the first of equals).
std::string_view closest(std::string_view word, const Keys& candidates);

}  // namespace quadsim::schema
