// SampleRing keeps the newest `capacity` items, oldest first, in constant memory.
#include <gtest/gtest.h>

#include "field/sample_ring.h"

namespace lodestone {
namespace {

TEST(SampleRing, FillsThenOverwritesTheOldest) {
  RingBuffer<int> ring(3);
  EXPECT_TRUE(ring.empty());
  ring.push(1);
  ring.push(2);
  EXPECT_EQ(ring.size(), 2u);
  EXPECT_EQ(ring.oldest(), 1);
  EXPECT_EQ(ring.newest(), 2);
  for (int i = 3; i <= 7; ++i) ring.push(i);
  EXPECT_TRUE(ring.full());
  EXPECT_EQ(ring.size(), 3u);
  EXPECT_EQ(ring.pushed(), 7u);
  EXPECT_EQ(ring[0], 5);
  EXPECT_EQ(ring[1], 6);
  EXPECT_EQ(ring[2], 7);
  EXPECT_THROW(ring.at(3), std::out_of_range);
  ring.clear();
  EXPECT_TRUE(ring.empty());
  EXPECT_EQ(ring.pushed(), 7u);
  EXPECT_THROW(ring.newest(), std::out_of_range);
}

TEST(SampleRing, HoldsRawSamples) {
  SampleRing ring(100);
  for (int i = 0; i < 250; ++i) {
    RawSample s;
    s.t = i * 0.005;
    s.mag = Vec3(i, 0, 0);
    ring.push(s);
  }
  EXPECT_EQ(ring.size(), 100u);
  EXPECT_DOUBLE_EQ(ring.oldest().mag.x(), 150.0);
  EXPECT_DOUBLE_EQ(ring.newest().t, 249 * 0.005);
  RingBuffer<int> zero(0);  // a zero capacity is taken as 1, never a division by zero
  zero.push(4);
  zero.push(5);
  EXPECT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero.newest(), 5);
}

}  // namespace
}  // namespace lodestone
