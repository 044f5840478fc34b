// Shared libFuzzer harness for the protocol parsers: feeds the input whole and in chunks the input
// itself chooses, and traps unless both agree exactly and every sample is finite and plausible.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <span>

#include "protocols/plausibility_limits.h"
#include "protocols/stream_parser.h"

namespace lodestone::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
  __builtin_trap();
}

inline void check(bool ok, const char* what) {
  if (!ok) fail(what);
}

inline bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// What any parser may emit: finite, plausible samples; one counted record per record emitted.
inline void check_output(const StreamParser& p, const ParseOutput& out) {
  const PlausibilityLimits limits;
  check(p.stats().accepted == out.samples.size(), "accepted == samples");
  check(p.stats().records == out.calibration_echoes.size() + out.events.size(), "records == echoes + events");
  for (const RawSample& s : out.samples) {
    check(std::isfinite(s.t), "finite t");
    check(finite(s.mag) && !limits.check(s), "plausible sample");
    if (s.orientation) check(std::abs(s.orientation->norm() - 1.0) < 1e-9, "unit quaternion");
  }
}

inline bool same_samples(const ParseOutput& a, const ParseOutput& b) {
  if (a.samples.size() != b.samples.size() || a.events.size() != b.events.size() ||
      a.calibration_echoes.size() != b.calibration_echoes.size())
    return false;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const RawSample &x = a.samples[i], &y = b.samples[i];
    if (x.t != y.t || x.mag != y.mag || x.accel.has_value() != y.accel.has_value() ||
        x.gyro.has_value() != y.gyro.has_value() || (x.accel && *x.accel != *y.accel) ||
        (x.gyro && *x.gyro != *y.gyro))
      return false;
  }
  for (std::size_t i = 0; i < a.events.size(); ++i)
    if (a.events[i].kind != b.events[i].kind) return false;
  return true;
}

// Byte-stream parsers: the first input byte seeds the chunk sizes, the rest is the stream. The
// stream is fed whole and in chunks; both must give the same samples and the same statistics.
template <class Make>
int fuzz_stream(const std::uint8_t* data, std::size_t size, Make make) {
  if (size == 0) return 0;
  std::uint32_t seed = data[0] * 2654435761u + 1;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  std::unique_ptr<StreamParser> whole = make();
  ParseOutput a;
  whole->feed(stream, 5.0, a);
  check_output(*whole, a);

  std::unique_ptr<StreamParser> chunked = make();
  ParseOutput b;
  for (std::size_t i = 0; i < stream.size();) {
    seed = seed * 1103515245u + 12345u;
    const std::size_t n = 1 + (seed >> 16) % 64;
    const std::size_t take = n < stream.size() - i ? n : stream.size() - i;
    chunked->feed(stream.subspan(i, take), 5.0, b);
    i += take;
  }
  check(whole->stats() == chunked->stats(), "split-invariant statistics");
  check(same_samples(a, b), "split-invariant samples");

  // reset() must leave a usable parser.
  chunked->reset();
  ParseOutput c;
  chunked->feed(stream, 6.0, c);
  return 0;
}

// Packet decoders (BLE notifications): the input is a sequence of [length][payload] notifications.
template <class Make>
int fuzz_packets(const std::uint8_t* data, std::size_t size, Make make) {
  std::unique_ptr<StreamParser> p = make();
  ParseOutput out;
  for (std::size_t i = 0; i < size;) {
    const std::size_t n = data[i++] % 48;
    const std::size_t take = n < size - i ? n : size - i;
    p->feed(std::span(data + i, take), 1.0, out);
    i += take;
  }
  check_output(*p, out);
  return 0;
}

}  // namespace lodestone::fuzz
