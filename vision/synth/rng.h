#pragma once
// Deterministic random numbers for the renderer. The stream is std::mt19937_64 (its output is fixed
// by the standard); the conversions to uniform and normal variates are our own, because the std::
// distributions are implementation-defined. Same seed, same numbers, on every standard library.
#include <cmath>
#include <cstdint>
#include <random>

namespace sv::vision {

// SplitMix64's finaliser: a bijective, well-mixed 64-bit hash (seeds per segment, texel noise).
constexpr uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
constexpr uint64_t HashCombine(uint64_t a, uint64_t b) { return Mix64(a ^ (Mix64(b) + 0x632be59bd9b4e019ULL)); }
// A hash in [0, 1) (53 bits).
constexpr double HashUnit(uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}

  uint64_t Next() { return engine_(); }
  // [0, 1), 53 random bits.
  double Uniform() { return HashUnit(Next()); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Integer in [lo, hi] (inclusive).
  int UniformInt(int lo, int hi) {
    const int n = hi - lo + 1;
    int k = static_cast<int>(Uniform() * n);
    return lo + (k >= n ? n - 1 : k);
  }
  bool Chance(double p) { return Uniform() < p; }
  // Standard normal by Box-Muller (one variate per call, no cached state).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sv::vision
