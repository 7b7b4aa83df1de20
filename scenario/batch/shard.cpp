#include "quadsim/scenario/batch/shard.hpp"

#include <charconv>
#include <stdexcept>
#include <string_view>

namespace quadsim {

namespace {

std::optional<std::uint64_t> number(std::string_view text) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

}  // namespace

Shard checked_shard(Shard s, const std::string& origin) {
  if (s.count == 0 || s.index >= s.count) {
    throw std::invalid_argument(origin + ": shard " + s.describe() + " is not one of 0/N to (N-1)/N with N >= 1");
  }
  return s;
}

std::string Shard::describe() const { return std::to_string(index) + "/" + std::to_string(count); }

std::string Shard::title() const {
  if (count == 1) return "";
  std::string out = "shard " + std::to_string(index) + " of " + std::to_string(count);
  return source.empty() ? out : out.append(" (").append(source).append(")");
}

Shard parse_shard(const std::string& text, const std::string& origin) {
  const std::size_t slash = text.find('/');
  const std::optional<std::uint64_t> i = number(std::string_view(text).substr(0, slash));
  const std::optional<std::uint64_t> n =
      slash == std::string::npos ? std::nullopt : number(std::string_view(text).substr(slash + 1));
  if (!i || !n) throw std::invalid_argument(origin + ": expected I/N, e.g. 0/4 (the first of four shards)");
  return checked_shard({*i, *n}, origin);
}

}  // namespace quadsim
