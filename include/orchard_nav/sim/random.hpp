// Seeding helpers: every random component of the simulator owns its own std::mt19937_64,
// seeded from the user's seed and a fixed stream number, so that adding draws to one
// component (say, more LiDAR columns) never changes another's noise (say, the GNSS error).
#pragma once

#include <cstdint>

namespace orchard_nav::sim {

/// Fixed stream numbers; never renumber (it would change every recorded result).
enum class RandomStream : std::uint64_t {
  kGround = 1,
  kTrees = 2,
  kVehicle = 3,
  kLocalisation = 4,
  kLidar = 5,
};

/// A well-mixed 64-bit seed for one stream: SplitMix64 (Steele et al., 2014) applied to
/// seed + golden-ratio·(stream + 1), so nearby seeds and streams give unrelated generators.
constexpr std::uint64_t deriveSeed(std::uint64_t seed, RandomStream stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(stream) + 1ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace orchard_nav::sim
