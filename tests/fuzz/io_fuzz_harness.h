// Shared helpers for the importer fuzzers (core/io): the input as text, bit-exact comparisons for
// round trips, and the rule every reader must keep: bad input is an IoError with a message, and
// anything else that escapes (another exception type, a crash, a sanitizer report) is a finding.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>

#include "fuzz_harness.h"
#include "io/io_error.h"

namespace lodestone::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read` and returns what it read, or nullopt when it threw an IoError, which must say what
// is wrong. Other exceptions propagate to libFuzzer, which reports them as a crash with the input;
// so does anything thrown after this, e.g. when what was read does not read back.
template <class Read>
auto read_or_reject(Read read) -> std::optional<decltype(read())> {
  try {
    return read();
  } catch (const IoError& e) {
    check(std::strlen(e.what()) > 0, "IoError with a message");
    return std::nullopt;
  }
}

// The same double, bit for bit (so NaN == NaN and -0 != +0): what "reads back unchanged" means.
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool same_value(double a, double b) { return same_bits(a, b) || (std::isnan(a) && std::isnan(b)); }
inline bool same_vec(const Vec3& a, const Vec3& b) {
  return same_value(a.x(), b.x()) && same_value(a.y(), b.y()) && same_value(a.z(), b.z());
}
inline bool same_vec(const std::optional<Vec3>& a, const std::optional<Vec3>& b) {
  return a.has_value() == b.has_value() && (!a || same_vec(*a, *b));
}

inline bool finite_quaternion(const Eigen::Quaterniond& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z());
}
inline bool unit_quaternion(const Eigen::Quaterniond& q) {
  return finite_quaternion(q) && std::abs(q.norm() - 1.0) < 1e-9;
}

}  // namespace lodestone::fuzz
