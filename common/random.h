#pragma once
/// @file
/// Seed mixing. Every random choice in vantage takes an explicitly seeded generator; when one
/// seed must give several independent streams (per sweep, per draw, per object count), the
/// stream's seed is SplitMix64 of the parent seed combined with the stream's index: fixed,
/// portable arithmetic, so results never depend on a library's generator or distribution.

#include <cstdint>

namespace vantage::common {

/// The SplitMix64 finaliser (Steele, Lea and Flood 2014): a bijection of 64-bit words that
/// spreads nearby inputs far apart.
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace vantage::common
