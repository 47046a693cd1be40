// FNV-1a, 64 bit: the one hash formsim uses wherever a stable fingerprint is needed (stream
// seeds, the run hash, experiment hashes, journal line checksums). Its values are part of the
// file formats and of the golden hash, so the constants and the byte order must never change.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace formsim {

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;

/// FNV-1a of `bytes`, continuing from `h` (chain calls to hash several pieces as one).
constexpr std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = kFnv1aOffset) {
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnv1aPrime;
  }
  return h;
}

/// FNV-1a of `n` raw bytes (the object representation of doubles, in memory order).
inline std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= kFnv1aPrime;
  }
  return h;
}

}  // namespace formsim
