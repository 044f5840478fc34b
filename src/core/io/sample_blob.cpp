// Encoding and decoding of the sample and point BLOBs. Byte order is fixed (little-endian) so a
// project written on one machine opens on any other; every read is bounds-checked.
#include "io/sample_blob.h"

#include <bit>
#include <cstring>
#include <string>

#include "io/io_error.h"

namespace lodestone {

namespace {

constexpr std::uint8_t kAccel = 1, kGyro = 2, kOrientation = 4;

class ByteWriter {
 public:
  explicit ByteWriter(std::size_t reserve) { out_.reserve(reserve); }
  void bytes(std::string_view s) { out_.insert(out_.end(), s.begin(), s.end()); }
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double d) {
    const auto v = std::bit_cast<std::uint64_t>(d);
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void vec3(const Vec3& v) { f64(v.x()); f64(v.y()); f64(v.z()); }
  std::vector<std::uint8_t> take() { return std::move(out_); }

 private:
  std::vector<std::uint8_t> out_;
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size, std::string_view what)
      : p_(data), n_(data ? size : 0), what_(what) {}
  [[noreturn]] void fail(const std::string& why) const {
    throw IoError(IoError::Kind::Corrupt, std::string(what_) + ": stored data is damaged (" + why + ")");
  }
  void need(std::size_t k) const {
    if (n_ - pos_ < k) fail("ends early");
  }
  void magic(std::string_view m) {
    need(m.size());
    if (std::memcmp(p_ + pos_, m.data(), m.size()) != 0) fail("unknown encoding");
    pos_ += m.size();
  }
  std::uint8_t u8() { need(1); return p_[pos_++]; }
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p_[pos_++]) << (8 * i);
    return v;
  }
  double f64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p_[pos_++]) << (8 * i);
    return std::bit_cast<double>(v);
  }
  Vec3 vec3() {
    const double x = f64(), y = f64(), z = f64();
    return {x, y, z};
  }
  std::size_t remaining() const { return n_ - pos_; }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  std::string_view what_;
};

}  // namespace

std::vector<std::uint8_t> encode_samples(const std::vector<RawSample>& samples) {
  ByteWriter w(8 + samples.size() * (1 + 8 * 14));
  w.bytes("LSS1");
  w.u32(static_cast<std::uint32_t>(samples.size()));
  for (const RawSample& s : samples) {
    const std::uint8_t flags = static_cast<std::uint8_t>((s.accel ? kAccel : 0) | (s.gyro ? kGyro : 0) |
                                                         (s.orientation ? kOrientation : 0));
    w.u8(flags);
    w.f64(s.t);
    w.vec3(s.mag);
    if (s.accel) w.vec3(*s.accel);
    if (s.gyro) w.vec3(*s.gyro);
    if (s.orientation) {
      w.f64(s.orientation->w());
      w.f64(s.orientation->x());
      w.f64(s.orientation->y());
      w.f64(s.orientation->z());
    }
  }
  return w.take();
}

std::vector<RawSample> decode_samples(const std::uint8_t* data, std::size_t size, std::string_view what) {
  ByteReader r(data, size, what);
  r.magic("LSS1");
  const std::uint32_t count = r.u32();
  // Each sample takes at least 33 bytes: reject an absurd count before reserving memory for it.
  if (count > r.remaining() / 33) r.fail("sample count does not match the data size");
  std::vector<RawSample> out;
  out.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    RawSample s;
    const std::uint8_t flags = r.u8();
    if (flags & ~(kAccel | kGyro | kOrientation)) r.fail("unknown sample flags");
    s.t = r.f64();
    s.mag = r.vec3();
    if (flags & kAccel) s.accel = r.vec3();
    if (flags & kGyro) s.gyro = r.vec3();
    if (flags & kOrientation) {
      const double w = r.f64(), x = r.f64(), y = r.f64(), z = r.f64();
      s.orientation = Eigen::Quaterniond(w, x, y, z);
    }
    out.push_back(std::move(s));
  }
  if (r.remaining() != 0) r.fail("extra bytes after the last sample");
  return out;
}

std::vector<std::uint8_t> encode_points(const std::vector<Point2>& points) {
  ByteWriter w(8 + points.size() * 16);
  w.bytes("LSP1");
  w.u32(static_cast<std::uint32_t>(points.size()));
  for (const Point2& p : points) {
    w.f64(p.x);
    w.f64(p.y);
  }
  return w.take();
}

std::vector<Point2> decode_points(const std::uint8_t* data, std::size_t size, std::string_view what) {
  ByteReader r(data, size, what);
  r.magic("LSP1");
  const std::uint32_t count = r.u32();
  if (r.remaining() != static_cast<std::size_t>(count) * 16) r.fail("point count does not match the data size");
  std::vector<Point2> out(count);
  for (Point2& p : out) {
    p.x = r.f64();
    p.y = r.f64();
  }
  return out;
}

}  // namespace lodestone
