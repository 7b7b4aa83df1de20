#include "quadsim/controllers/fuzzy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace quadsim {

namespace {

double trapezoid(double a, double b, double c, double d, double x) {
  if (x < a || x > d) return 0.0;
  if (x < b) return (x - a) / (b - a);
  if (x > c) return (d - x) / (d - c);
  return 1.0;
}

struct MembershipVisitor {
  double x;
  double operator()(const Triangular& t) const { return trapezoid(t.a, t.b, t.b, t.c, x); }
  double operator()(const Trapezoidal& t) const { return trapezoid(t.a, t.b, t.c, t.d, x); }
  double operator()(const Gaussian& g) const {
    const double z = (x - g.mean) / g.sigma;
    return std::exp(-0.5 * z * z);
  }
};

}  // namespace

double membership(const MembershipFunction& mf, double x) { return std::visit(MembershipVisitor{x}, mf); }

std::size_t find_term(const FuzzyInput& input, const std::string& name) {
  const auto it =
      std::find_if(input.terms.begin(), input.terms.end(), [&](const FuzzyTerm& t) { return t.name == name; });
  return static_cast<std::size_t>(it - input.terms.begin());
}

FuzzyInput seven_term_partition(double scale, const std::vector<double>& p) {
  static const char* const kNames[] = {"NB", "NM", "NS", "Z", "PS", "PM", "PB"};
  if (p.size() != 7)
    throw std::invalid_argument("a seven-term partition needs 7 peaks, got " + std::to_string(p.size()));
  if (!std::is_sorted(p.begin(), p.end()) || std::adjacent_find(p.begin(), p.end()) != p.end())
    throw std::invalid_argument("partition peaks must be strictly increasing");
  const double inf = std::numeric_limits<double>::infinity();
  FuzzyInput in;
  in.scale = scale;
  in.terms.push_back({kNames[0], Trapezoidal{-inf, -inf, p[0], p[1]}});
  for (std::size_t i = 1; i < 6; ++i) in.terms.push_back({kNames[i], Triangular{p[i - 1], p[i], p[i + 1]}});
  in.terms.push_back({kNames[6], Trapezoidal{p[5], p[6], inf, inf}});
  return in;
}

void validate(const TsSystem& s) {
  for (std::size_t r = 0; r < s.rules.size(); ++r) {
    const FuzzyRule& rule = s.rules[r];
    if (rule.antecedent.size() != s.inputs.size())
      throw std::invalid_argument("rule " + std::to_string(r) + " has " + std::to_string(rule.antecedent.size()) +
                                  " antecedents for " + std::to_string(s.inputs.size()) + " inputs");
    for (std::size_t i = 0; i < s.inputs.size(); ++i)
      if (rule.antecedent[i] >= s.inputs[i].terms.size())
        throw std::invalid_argument("rule " + std::to_string(r) + " names term " + std::to_string(rule.antecedent[i]) +
                                    " of input " + std::to_string(i) + ", which has " +
                                    std::to_string(s.inputs[i].terms.size()) + " terms");
  }
}

double evaluate(const TsSystem& s, std::span<const double> x) {
  if (x.size() != s.inputs.size())
    throw std::invalid_argument("fuzzy system has " + std::to_string(s.inputs.size()) + " inputs, got " +
                                std::to_string(x.size()));
  // Memberships once per (input, term), then one t-norm per rule.
  std::vector<std::vector<double>> mu(s.inputs.size());
  for (std::size_t i = 0; i < s.inputs.size(); ++i) {
    const double xn = x[i] / s.inputs[i].scale;
    for (const FuzzyTerm& t : s.inputs[i].terms) mu[i].push_back(membership(t.mf, xn));
  }
  double weight_sum = 0.0, weighted = 0.0;
  for (const FuzzyRule& rule : s.rules) {
    double w = 1.0;
    for (std::size_t i = 0; i < rule.antecedent.size(); ++i) {
      const double m = mu[i][rule.antecedent[i]];
      w = s.t_norm == TNorm::product ? w * m : std::min(w, m);
    }
    weight_sum += w;
    weighted += w * rule.consequent;
  }
  return weight_sum > 0.0 ? weighted / weight_sum : s.fallback_output;
}

}  // namespace quadsim
