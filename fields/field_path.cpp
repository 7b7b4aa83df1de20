#include "quadsim/fields/field_path.hpp"

#include <cctype>
#include <charconv>
#include <stdexcept>

namespace quadsim {

namespace {

bool key_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

[[noreturn]] void malformed(std::string_view text) {
  throw std::invalid_argument("malformed key path '" + std::string(text) + "'");
}

}  // namespace

FieldPath FieldPath::parse(std::string_view text) {
  FieldPath path;
  std::size_t at = 0;
  while (at < text.size()) {
    if (text[at] == '[') {
      const std::size_t close = text.find(']', at);
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(text.data() + at + 1, text.data() + close, index);
      if (path.empty() || close == std::string_view::npos || ec != std::errc() || end != text.data() + close) {
        malformed(text);
      }
      path = path[index];
      at = close + 1;
      continue;
    }
    if (!path.empty()) {
      if (text[at] != '.') malformed(text);
      ++at;
    }
    std::size_t end = at;
    while (end < text.size() && key_char(text[end])) ++end;
    if (end == at) malformed(text);
    path = path / text.substr(at, end - at);
    at = end;
  }
  return path;
}

FieldPath FieldPath::operator/(std::string_view key) const {
  return FieldPath(text_.empty() ? std::string(key) : text_ + "." + std::string(key));
}

FieldPath FieldPath::operator[](std::size_t index) const {
  return FieldPath(text_ + "[" + std::to_string(index) + "]");
}

FieldPath FieldPath::operator/(const FieldPath& rest) const {
  if (rest.empty()) return *this;
  if (empty()) return rest;
  return FieldPath(text_ + (rest.text_.front() == '[' ? "" : ".") + rest.text_);
}

std::vector<FieldPath::Part> FieldPath::parts() const {
  std::vector<Part> out;
  std::size_t at = 0;
  while (at < text_.size()) {
    if (text_[at] == '.') ++at;
    if (text_[at] == '[') {
      const std::size_t close = text_.find(']', at);
      Part p;
      std::from_chars(text_.data() + at + 1, text_.data() + close, p.index);
      out.push_back(p);
      at = close + 1;
    } else {
      const std::size_t end = text_.find_first_of(".[", at);
      out.push_back({text_.substr(at, end == std::string::npos ? std::string::npos : end - at)});
      at = end == std::string::npos ? text_.size() : end;
    }
  }
  return out;
}

FieldPath FieldPath::parent() const {
  const std::size_t cut = text_.find_last_of(".[");
  return FieldPath(cut == std::string::npos ? std::string() : text_.substr(0, cut));
}

bool FieldPath::starts_with(const FieldPath& prefix) const {
  if (prefix.empty()) return true;
  if (text_.compare(0, prefix.text_.size(), prefix.text_) != 0) return false;
  return text_.size() == prefix.text_.size() || text_[prefix.text_.size()] == '.' || text_[prefix.text_.size()] == '[';
}

}  // namespace quadsim
