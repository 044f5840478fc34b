// Helpers for the protocol tests: feeding a byte string whole, split at every boundary and byte
// by byte, and comparing what came out exactly (same samples, same records, same statistics).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/stream_parser.h"

namespace lodestone::test {

using ParserFactory = std::function<std::unique_ptr<StreamParser>()>;

struct FeedResult {
  ParseOutput out;
  ParseStats stats;
};

inline std::string bytes(std::initializer_list<int> b) {
  std::string s;
  for (int x : b) s += static_cast<char>(static_cast<std::uint8_t>(x));
  return s;
}

inline FeedResult feed_chunks(const ParserFactory& make, const std::vector<std::string_view>& chunks, double t = 1.0) {
  auto p = make();
  FeedResult r;
  for (std::string_view c : chunks) p->feed(c, t, r.out);
  r.stats = p->stats();
  return r;
}

inline FeedResult feed_whole(const ParserFactory& make, std::string_view data, double t = 1.0) {
  return feed_chunks(make, {data}, t);
}

inline bool same_vec(const std::optional<Vec3>& a, const std::optional<Vec3>& b) {
  return a.has_value() == b.has_value() && (!a || *a == *b);
}

inline ::testing::AssertionResult same_output(const FeedResult& a, const FeedResult& b) {
  if (!(a.stats == b.stats)) return ::testing::AssertionFailure() << a.stats.summary() << " vs " << b.stats.summary();
  if (a.out.samples.size() != b.out.samples.size()) return ::testing::AssertionFailure() << "sample counts differ";
  for (size_t i = 0; i < a.out.samples.size(); ++i) {
    const RawSample &x = a.out.samples[i], &y = b.out.samples[i];
    const bool orient = x.orientation.has_value() == y.orientation.has_value() &&
                        (!x.orientation || x.orientation->coeffs() == y.orientation->coeffs());
    if (x.t != y.t || x.mag != y.mag || !same_vec(x.accel, y.accel) || !same_vec(x.gyro, y.gyro) || !orient)
      return ::testing::AssertionFailure() << "sample " << i << " differs";
  }
  if (a.out.calibration_echoes.size() != b.out.calibration_echoes.size())
    return ::testing::AssertionFailure() << "echo counts differ";
  if (a.out.events.size() != b.out.events.size()) return ::testing::AssertionFailure() << "event counts differ";
  for (size_t i = 0; i < a.out.events.size(); ++i)
    if (a.out.events[i].kind != b.out.events[i].kind) return ::testing::AssertionFailure() << "event " << i << " differs";
  return ::testing::AssertionSuccess();
}

// The stream split into two feeds at every position, and fed one byte at a time, gives exactly
// what feeding it whole gives.
inline void expect_split_invariant(const ParserFactory& make, std::string_view data) {
  const FeedResult whole = feed_whole(make, data);
  for (size_t k = 0; k <= data.size(); ++k)
    EXPECT_TRUE(same_output(whole, feed_chunks(make, {data.substr(0, k), data.substr(k)}))) << "split at " << k;
  std::vector<std::string_view> singles;
  for (size_t k = 0; k < data.size(); ++k) singles.push_back(data.substr(k, 1));
  EXPECT_TRUE(same_output(whole, feed_chunks(make, singles))) << "byte by byte";
}

inline void expect_vec_near(const Vec3& v, double x, double y, double z, double tol = 1e-12) {
  EXPECT_NEAR(v.x(), x, tol);
  EXPECT_NEAR(v.y(), y, tol);
  EXPECT_NEAR(v.z(), z, tol);
}

template <class P, class... Args>
ParserFactory factory(Args... args) {
  return [=] { return std::unique_ptr<StreamParser>(std::make_unique<P>(args...)); };
}

}  // namespace lodestone::test
