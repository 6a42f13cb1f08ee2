#pragma once
/// \file
/// A 64-bit finaliser (MurmurHash3's fmix64): scatters keys over a table.
/// Used to hash CMAC tiles into memory_size weights and grid cells into slots.

#include <cstdint>

namespace rli {

/// MurmurHash3's fmix64: a bijection on 64-bit keys that spreads every input
/// bit over the whole output.
inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xFF51AFD7ED558CCDULL;
  x ^= x >> 33;
  x *= 0xC4CEB9FE1A85EC53ULL;
  x ^= x >> 33;
  return x;
}

}  // namespace rli
