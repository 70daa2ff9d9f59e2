#pragma once
// Portable random numbers for the calibration designs.
//
// std::mt19937_64's output sequence is fixed by the C++ standard, but std::uniform_real_distribution,
// std::uniform_int_distribution, std::normal_distribution and std::shuffle are not: libstdc++ and
// libc++ give different designs for the same seed. A design that is written into a run plan must be
// reproducible from its seed everywhere, so every mapping from raw 64-bit words is done here.
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace regolith::calibration {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t next() { return engine_(); }

  // Uniform on [0, 1): the top 53 bits of one word, so every double is a multiple of 2^-53.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), unbiased by rejection of the incomplete top block of 2^64.
  std::uint64_t below(std::uint64_t n) {
    if (n == 0) throw std::invalid_argument("Rng::below: n must be positive");
    const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % n + 1) % n;  // largest multiple of n, minus 1
    std::uint64_t v;
    do {
      v = engine_();
    } while (v > limit);
    return v % n;
  }

  // Standard normal by Box-Muller (one value per call; the twin is dropped to keep the stream simple).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1], so log is finite
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586476925 * u2);
  }

  // Fisher-Yates with below(): the same permutation on every standard library.
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(below(i));
      std::swap(v[i - 1], v[j]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace regolith::calibration
