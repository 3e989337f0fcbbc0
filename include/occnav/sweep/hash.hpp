// Stable 64-bit content hashes for case ids, scenario contents and suite identities. FNV-1a over
// bytes, finished with SplitMix64 so that near-identical texts land far apart. Platform
// independent: the same text gives the same id everywhere, forever.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "occnav/core/rng.hpp"

namespace occnav {

// FNV-1a (64-bit) of `text`, mixed with SplitMix64.
constexpr std::uint64_t content_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return mix64(h);
}

// Sixteen lower-case hex digits.
std::string hash_hex(std::uint64_t h);

}  // namespace occnav
