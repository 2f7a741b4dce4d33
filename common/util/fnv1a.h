// FNV-1a (64 bit): the one stable, platform-independent digest used for settings hashes, job-key
// seeds and checkpoint checksums. Not cryptographic.
#pragma once

#include <cstdint>
#include <string_view>

namespace evosig::util {

inline constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ULL;

// Continues the digest `h` over `n` bytes at `data`.
inline std::uint64_t Fnv1a(const void* data, std::size_t n, std::uint64_t h = kFnv1aOffset) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

inline std::uint64_t Fnv1a(std::string_view text, std::uint64_t h = kFnv1aOffset) {
  return Fnv1a(text.data(), text.size(), h);
}

}  // namespace evosig::util
