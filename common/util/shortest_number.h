// The shortest decimal form of a double that reads back to the same double (std::to_chars), for
// every number evosig writes as text: a reader of beneficial.csv sees 0.39, not 0.39000000000000001,
// and strtod gives back the exact value.
#pragma once

#include <charconv>
#include <string>

namespace evosig::util {

inline std::string ShortestNumber(double value) {
  char buffer[32];  // the longest shortest form of a double is 24 characters
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::string("nan");
}

}  // namespace evosig::util
