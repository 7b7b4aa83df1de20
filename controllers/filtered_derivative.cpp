#include "quadsim/controllers/filtered_derivative.hpp"

namespace quadsim {

double filtered_derivative(FilteredDerivative& s, double x, double N, double dt) {
  if (!s.initialised) {
    s = {true, x, 0.0};
    return 0.0;
  }
  s.output = (s.output + N * (x - s.previous_input)) / (1.0 + N * dt);
  s.previous_input = x;
  return s.output;
}

}  // namespace quadsim
