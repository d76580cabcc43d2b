#include "vision/core/byte_masks.h"

#include <random>

#include <gtest/gtest.h>

namespace sv::vision {
namespace {

// Every byte value in every lane, and random blocks against the byte-by-byte answer.
TEST(ByteMasksTest, EachBitSaysWhetherItsByteIsNonZero) {
  for (int lane = 0; lane < 16; ++lane)
    for (int value = 0; value < 256; ++value) {
      uint8_t block[16] = {};
      block[lane] = static_cast<uint8_t>(value);
      EXPECT_EQ(NonZeroBytes16(block), value != 0 ? 1u << lane : 0u) << "lane " << lane << " value " << value;
    }
  std::mt19937 rng(3);
  for (int trial = 0; trial < 1000; ++trial) {
    uint8_t block[17];
    unsigned expected = 0;
    for (int k = 0; k < 17; ++k) block[k] = rng() % 3 == 0 ? static_cast<uint8_t>(rng()) : 0;
    for (int k = 0; k < 16; ++k) expected |= (block[k + 1] != 0 ? 1u : 0u) << k;
    EXPECT_EQ(NonZeroBytes16(block + 1), expected) << "trial " << trial;  // unaligned
  }
}

}  // namespace
}  // namespace sv::vision
