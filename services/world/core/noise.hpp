#pragma once
// Counter-based noise (DESIGN §4): every random number is a pure function of (seed, sc_id, step, channel,
// index), so a run is reproducible whatever the order in which processes or threads draw, and no state is
// carried between steps. Uniforms come from the SplitMix64 finaliser (Steele, Lea, Flood 2014) chained over
// the key words; Gaussians from the project's own Box–Muller transform (no <random> distributions, whose
// output differs between standard libraries).
#include <cmath>
#include <cstdint>
#include <numbers>

namespace ffsim::world {

// What a draw is for; each sensor error has its own stream.
enum class NoiseChannel : std::uint32_t {
  gnss_pos = 1,
  gnss_vel = 2,
  gnss_common = 3,  // the error common to all receivers (drawn with sc_id = 0)
  range = 4,
  range_rate = 5,
  dropout = 6,
  thrust_magnitude = 7,
  thrust_pointing = 8,
};

class CounterNoise {
 public:
  explicit CounterNoise(std::uint64_t seed) : seed_(seed) {}

  // Uniform in (0, 1): never 0, so log() in the Gaussian transform is finite.
  double uniform(std::uint32_t sc_id, std::uint64_t step, NoiseChannel channel,
                 std::uint32_t index = 0) const {
    const std::uint64_t bits = key(sc_id, step, channel, index);
    return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53;
  }

  // Standard normal draw (Box–Muller, first output).
  double gaussian(std::uint32_t sc_id, std::uint64_t step, NoiseChannel channel,
                  std::uint32_t index = 0) const {
    const double u1 = uniform(sc_id, step, channel, 2 * index);
    const double u2 = uniform(sc_id, step, channel, 2 * index + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

  std::uint64_t seed() const { return seed_; }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t key(std::uint32_t sc_id, std::uint64_t step, NoiseChannel channel,
                    std::uint32_t index) const {
    constexpr std::uint64_t golden = 0x9e3779b97f4a7c15ull;
    std::uint64_t h = mix(seed_ + golden);
    h = mix(h ^ (static_cast<std::uint64_t>(sc_id) + golden));
    h = mix(h ^ (step + 2 * golden));
    h = mix(h ^ ((static_cast<std::uint64_t>(channel) << 32 | index) + 3 * golden));
    return h;
  }
  std::uint64_t seed_;
};

}  // namespace ffsim::world
