// The run's own random generator: xoshiro256** seeded through splitmix64.
// Its output, and every distribution below, is defined here bit for bit (no
// std:: distributions, whose results differ between standard libraries), so a
// seed gives the same run on every platform and build.
//
// Thread safety: an instance is not shared between threads; distinct
// instances may be used concurrently.
#pragma once

#include <array>
#include <cstdint>

namespace rbfnav {

class Rng {
 public:
  /// Seeds from (seed, stream): distinct streams of one seed are independent.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);

  /// The next 64 random bits.
  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// true with probability 1/2.
  bool coin() { return (next() >> 63) != 0; }

  /// The generator's whole state (checkpoints), and back.
  std::array<std::uint64_t, 4> state() const { return {s_[0], s_[1], s_[2], s_[3]}; }
  void set_state(const std::array<std::uint64_t, 4>& s) {
    for (int i = 0; i < 4; ++i) s_[i] = s[i];
  }

 private:
  std::uint64_t s_[4];
};

}  // namespace rbfnav
