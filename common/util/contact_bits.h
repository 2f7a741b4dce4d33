// The gait contact matrix C[t][leg] packed as bits: bit k = entry k of the row-major matrix,
// least significant bit first within each byte (the wire and CSV format).
#pragma once

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>

namespace evosig::util {

inline std::size_t PackedBytes(std::size_t entries) { return (entries + 7) / 8; }

inline void SetBit(std::string& packed, std::size_t k) {
  packed[k >> 3] = static_cast<char>(static_cast<unsigned char>(packed[k >> 3]) | (1u << (k & 7)));
}

inline bool GetBit(std::string_view packed, std::size_t k) {
  return (static_cast<unsigned char>(packed[k >> 3]) >> (k & 7)) & 1u;
}

// Number of differing bits; both sides must have the same length.
inline std::uint32_t HammingDistance(std::string_view a, std::string_view b) {
  std::uint32_t d = 0;
  std::size_t i = 0;
  for (; i + 8 <= a.size(); i += 8) {
    std::uint64_t x, y;
    __builtin_memcpy(&x, a.data() + i, 8);
    __builtin_memcpy(&y, b.data() + i, 8);
    d += static_cast<std::uint32_t>(std::popcount(x ^ y));
  }
  for (; i < a.size(); ++i)
    d += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(static_cast<unsigned char>(a[i] ^ b[i]))));
  return d;
}

}  // namespace evosig::util
