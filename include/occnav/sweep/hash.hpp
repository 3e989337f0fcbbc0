// Stable 64-bit content hashes for case ids, scenario contents and suite identities. FNV-1a over
// bytes, finished with SplitMix64 so that near-identical texts land far apart. Platform
// independent: the same text gives the same id everywhere, forever.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "occnav/core/rng.hpp"

namespace occnav {

// FNV-1a (64-bit) fed piece by piece, mixed with SplitMix64 at the end: value() after add(a),
// add(b) is content_hash of a + b, without building the concatenation.
class ContentHasher {
 public:
  constexpr void add(std::string_view text) {
    for (char c : text) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= 0x100000001b3ull;
    }
  }
  constexpr std::uint64_t value() const { return mix64(h_); }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

// FNV-1a (64-bit) of `text`, mixed with SplitMix64.
constexpr std::uint64_t content_hash(std::string_view text) {
  ContentHasher h;
  h.add(text);
  return h.value();
}

// Sixteen lower-case hex digits.
std::string hash_hex(std::uint64_t h);

}  // namespace occnav
