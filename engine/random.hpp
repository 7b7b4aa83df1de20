#pragma once
// Seeded random numbers for sensor noise, bit-reproducible across compilers and standard
// libraries: the generator is xoshiro256++ and the normal deviates come from our own
// ziggurat, not a <random> distribution (whose algorithms differ between libraries).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace quadsim {

// xoshiro256++ (Blackman and Vigna 2019): 256 bits of state, period 2^256 - 1, and a
// handful of adds, shifts and xors per 64-bit draw. It replaced std::mt19937_64, whose
// draws were about half of the IMU's cost at 12 deviates per 1 kHz sample. The state is
// seeded from one 64-bit seed by SplitMix64, as the authors recommend.
class Xoshiro256pp {
 public:
  explicit Xoshiro256pp(std::uint64_t seed);
  std::uint64_t operator()() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Sets the raw state, for checking against the reference implementation's outputs.
  static Xoshiro256pp from_state(const std::array<std::uint64_t, 4>& state);

 private:
  Xoshiro256pp() = default;
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_{};
};

// SplitMix64 (Steele, Lea and Flood 2014): the n-th output from a seed. It seeds the
// generator's state and decorrelates the per-sensor streams derived from one seed.
std::uint64_t splitmix64(std::uint64_t seed, std::uint64_t n);

// The ziggurat: kLayers layers of equal area under f(x) = exp(-x^2 / 2) (the unnormalised
// density), x = 0 to the right. Layer i > 0 is the rectangle of half-width x[i] between
// heights f(x[i]) and f(x[i + 1]); the base layer 0 is the rectangle of half-width x[0]
// under f(x[1]), plus the tail beyond x[1]. Marsaglia and Tsang's 256 layers.
struct Ziggurat {
  static constexpr int kLayers = 256;
  std::array<double, kLayers + 1> x;  // layer half-widths, decreasing to x[kLayers] = 0
  std::array<double, kLayers + 1> f;  // f(x[i]), increasing to f[kLayers] = 1
};

// Standard normal deviates by the ziggurat method (Marsaglia and Tsang 2000, with
// Doornik's 2005 fix: the layer and the abscissa come from disjoint bits). About 99 % of
// deviates take the inline path: one draw, a table look-up and a comparison. Box-Muller's
// log, sqrt, sin and cos per pair were most of a noisy tick.
class NormalRng {
 public:
  explicit NormalRng(std::uint64_t seed);
  double operator()() {
    const Draw d = draw();
    return inside_box(d) ? d.x : outside_box(d);
  }
  Eigen::Vector3d vector3() {
    const double x = (*this)(), y = (*this)(), z = (*this)();
    return {x, y, z};
  }

 private:
  struct Draw {
    std::size_t layer;  // low 8 bits
    double u;           // top 53 bits, uniform in [-1, 1)
    double x;           // u x[layer]
  };
  static constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  Draw draw() {
    const std::uint64_t bits = engine_();
    const auto layer = static_cast<std::size_t>(bits & (Ziggurat::kLayers - 1));
    // Through int64, which converts to double in one instruction.
    const double u = 2.0 * static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * kTwoPowMinus53 - 1.0;
    return {layer, u, u * z_->x[layer]};
  }
  // Within the layer's inner rectangle, so under the curve for sure (the common case).
  bool inside_box(const Draw& d) const { return std::abs(d.x) < z_->x[d.layer + 1]; }
  double outside_box(Draw d);                     // the tail, the wedges, and redraws
  double uniform_open0();                         // uniform in (0, 1]
  double tail(double tail_start, bool negative);  // beyond the base layer, |x| > tail_start
  Xoshiro256pp engine_;
  const Ziggurat* z_;  // the one shared table
};

}  // namespace quadsim
