#pragma once
// A generic zero-order Takagi-Sugeno inference engine (paper, Section 2.3): any number
// of inputs, terms and rules; triangular, trapezoidal and Gaussian membership
// functions; product or min t-norm; weighted-average output
//   y = sum_r w_r c_r / sum_r w_r,   w_r = T(mu_{r,1}(x_1 / s_1), ..., mu_{r,n}(x_n / s_n)).

#include <cstddef>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

// Feet a, c and peak b, a <= b <= c.
struct Triangular {
  double a, b, c;
};
// Feet a, d and plateau [b, c], a <= b <= c <= d. a = b = -inf (or c = d = +inf) makes a
// shoulder that stays 1 beyond the plateau.
struct Trapezoidal {
  double a, b, c, d;
};
// exp(-(x - mean)^2 / (2 sigma^2)), sigma > 0.
struct Gaussian {
  double mean, sigma;
};
using MembershipFunction = std::variant<Triangular, Trapezoidal, Gaussian>;

// Degree of membership in [0, 1].
double membership(const MembershipFunction& mf, double x);

struct FuzzyTerm {
  std::string name;  // e.g. "NB"
  MembershipFunction mf;
};

// One input variable. The membership functions live on the normalised universe
// x / scale, so the same term set can serve inputs of any unit.
struct FuzzyInput {
  double scale = 1.0;  // input normalisation, in the input's unit
  std::vector<FuzzyTerm> terms;
};

// Index of the term called name, or terms.size() if none.
std::size_t find_term(const FuzzyInput& input, const std::string& name);

// Seven-term partition of unity NB, NM, NS, Z, PS, PM, PB on the normalised universe:
// triangles between increasing peaks, with shoulders (trapezoids open to -inf and +inf)
// for NB and PB, so that every input has total membership exactly 1.
FuzzyInput seven_term_partition(double scale, const std::vector<double>& peaks);

enum class TNorm { product, min };
template <>
struct EnumNames<TNorm> {
  static constexpr std::array<std::string_view, 2> names{"product", "min"};
};

struct FuzzyRule {
  std::vector<std::size_t> antecedent;  // one term index per input
  double consequent = 0.0;              // zero-order output
};

struct TsSystem {
  std::vector<FuzzyInput> inputs;
  std::vector<FuzzyRule> rules;
  TNorm t_norm = TNorm::product;
  double fallback_output = 0.0;  // returned when no rule fires (sum of weights is 0)
};

// Throws std::invalid_argument if a rule has the wrong arity or names a missing term.
void validate(const TsSystem& system);

// Weighted-average output for inputs x (one per input variable, in input units).
double evaluate(const TsSystem& system, std::span<const double> x);

}  // namespace quadsim
