#pragma once
// The one exception type render/ throws: OSMesa/GL failures, font and mesh problems,
// and output files that cannot be written. Messages name the path or GL call.

#include <stdexcept>

namespace quadsim {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quadsim
