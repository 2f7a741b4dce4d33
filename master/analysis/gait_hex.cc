#include "master/analysis/gait_hex.h"

#include <stdexcept>

namespace evosig::analysis {
namespace {

int HexDigitValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string HexFromPacked(std::string_view packed) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(packed.size() * 2);
  for (char byte : packed) {
    const auto u = static_cast<unsigned char>(byte);
    hex.push_back(kDigits[u >> 4]);
    hex.push_back(kDigits[u & 0xf]);
  }
  return hex;
}

std::string PackedFromHex(std::string_view hex) {
  if (hex.size() % 2 != 0)
    throw std::invalid_argument("gait hex has an odd number of digits (" + std::to_string(hex.size()) + ")");
  std::string packed(hex.size() / 2, '\0');
  for (std::size_t i = 0; i < hex.size(); i += 2) {
    const int high = HexDigitValue(hex[i]);
    const int low = HexDigitValue(hex[i + 1]);
    if (high < 0 || low < 0)
      throw std::invalid_argument("gait hex has a non-hex character at digit " + std::to_string(high < 0 ? i : i + 1));
    packed[i / 2] = static_cast<char>(high * 16 + low);
  }
  return packed;
}

}  // namespace evosig::analysis
