#include "master/analysis/gait_hex.h"

#include <gtest/gtest.h>

#include "master/analysis/signature_metrics.h"

namespace evosig::analysis {
namespace {

TEST(GaitHex, RoundTripLowercaseByteZeroFirst) {
  const std::string packed("\x01\xf0\x00\xab", 4);
  EXPECT_EQ(HexFromPacked(packed), "01f000ab");
  EXPECT_EQ(PackedFromHex("01f000ab"), packed);
  EXPECT_EQ(PackedFromHex("01F000AB"), packed);
}

TEST(GaitHex, BitKIsLsbFirstInByteKDiv8) {
  // "0100" = bytes 0x01, 0x00: only entry 0 set; "0001": only entry 8 set. Both have one set bit
  // of 16, so they are different gaits: f2 > 0.
  EXPECT_GT(GaitDiversity(PackedFromHex("0100"), PackedFromHex("0001"), 16), 0.0);
  EXPECT_EQ(GaitDiversity(PackedFromHex("0100"), PackedFromHex("0100"), 16), 0.0);
}

TEST(GaitHex, RejectsMalformedHex) {
  EXPECT_THROW(PackedFromHex("abc"), std::invalid_argument);
  EXPECT_THROW(PackedFromHex("0g"), std::invalid_argument);
}

}  // namespace
}  // namespace evosig::analysis
