#include "quadsim/engine/random.hpp"

#include <cmath>

namespace quadsim {

std::uint64_t splitmix64(std::uint64_t seed, std::uint64_t n) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (n + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Xoshiro256pp::Xoshiro256pp(std::uint64_t seed) {
  for (std::size_t i = 0; i < s_.size(); ++i) s_[i] = splitmix64(seed, i);
}

Xoshiro256pp Xoshiro256pp::from_state(const std::array<std::uint64_t, 4>& state) {
  Xoshiro256pp g;
  g.s_ = state;
  return g;
}

double NormalRng::uniform_open0() {
  // 53 random mantissa bits, shifted by one so that log() never sees 0.
  return static_cast<double>((engine_() >> 11) + 1) * kTwoPowMinus53;
}

namespace {

constexpr int kLayers = Ziggurat::kLayers;
constexpr double kTailStart = 3.6541528853610088;  // x[1]
constexpr double kLayerArea = 0.00492867323399;    // of every layer, base and tail included

double density(double x) { return std::exp(-0.5 * x * x); }

const Ziggurat& ziggurat() {
  static const Ziggurat z = [] {
    Ziggurat t;
    t.x[0] = kLayerArea / density(kTailStart);
    t.x[1] = kTailStart;
    // Layer i has area x[i] (f(x[i + 1]) - f(x[i])) = kLayerArea.
    for (int i = 1; i + 1 < kLayers; ++i) {
      t.x[i + 1] = std::sqrt(-2.0 * std::log(kLayerArea / t.x[i] + density(t.x[i])));
    }
    t.x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) t.f[i] = density(t.x[i]);
    return t;
  }();
  return z;
}

}  // namespace

NormalRng::NormalRng(std::uint64_t seed) : engine_(seed), z_(&ziggurat()) {}

double NormalRng::outside_box(Draw d) {
  for (;;) {
    if (d.layer == 0) return tail(kTailStart, d.u < 0.0);
    // In the wedge between the layer's rectangle and the curve: accept under the curve.
    const double f_low = z_->f[d.layer], f_high = z_->f[d.layer + 1];
    if (f_high + (f_low - f_high) * uniform_open0() < density(d.x)) return d.x;
    d = draw();
    if (inside_box(d)) return d.x;
  }
}

double NormalRng::tail(double tail_start, bool negative) {
  // Marsaglia (1964): |x| = tail_start + e1, e1 exponential of rate tail_start, accepted
  // with probability exp(-e1^2 / 2), that is when an exponential e2 exceeds e1^2 / 2.
  double e1 = 0.0, e2 = 0.0;
  do {
    e1 = -std::log(uniform_open0()) / tail_start;
    e2 = -std::log(uniform_open0());
  } while (2.0 * e2 < e1 * e1);
  return negative ? -(tail_start + e1) : tail_start + e1;
}

}  // namespace quadsim
