// The CSV form of a packed gait: lowercase hex, two digits per byte, byte 0 first (so bit k of the
// behaviour vector is bit k&7 of the byte written at hex digits 2(k>>3), 2(k>>3)+1).
#pragma once

#include <string>
#include <string_view>

namespace evosig::analysis {

std::string HexFromPacked(std::string_view packed);

// Accepts upper- or lowercase digits; throws std::invalid_argument on an odd length or a non-hex
// character (the message names the offending position).
std::string PackedFromHex(std::string_view hex);

}  // namespace evosig::analysis
