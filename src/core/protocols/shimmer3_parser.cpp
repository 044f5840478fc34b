// The Shimmer3 parser: a bounded byte buffer scanned frame by frame. Only frame type bytes are
// examined for resynchronisation; data packets carry no checksum, so a confirmed next frame start
// is the only evidence of alignment after corruption.
#include "protocols/shimmer3_parser.h"

#include <algorithm>
#include <bit>

#include "protocols/mag_scale.h"
#include "protocols/shimmer3_commands.h"

namespace lodestone {

namespace {

constexpr std::size_t kInquiryHeaderBytes = 9;

double be_int16(const std::uint8_t* p) { return static_cast<std::int16_t>((p[0] << 8) | p[1]); }

bool same_bits(const InertialCalibration& a, const InertialCalibration& b) {
  const auto same = [](const double* x, const double* y, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (std::bit_cast<std::uint64_t>(x[i]) != std::bit_cast<std::uint64_t>(y[i])) return false;
    return true;
  };
  return same(a.offset.data(), b.offset.data(), 3) && same(a.sensitivity.data(), b.sensitivity.data(), 3) &&
         same(a.alignment.data(), b.alignment.data(), 9);
}

}  // namespace

Shimmer3Parser::Shimmer3Parser(Shimmer3Options options)
    : options_(std::move(options)),
      clock_(8 * std::clamp(options_.timestamp_bytes, 1, 4), shimmer3::kClockHz) {
  options_.timestamp_bytes = std::clamp(options_.timestamp_bytes, 1, 4);
  buf_.reserve(kBufferBytes);
  set_layout(options_.known_layout ? &*options_.known_layout : nullptr);
}

void Shimmer3Parser::reset() {
  buf_.clear();
  synced_ = true;
  calibration_.reset();
  clock_.reset();
  set_layout(options_.known_layout ? &*options_.known_layout : nullptr);
}

void Shimmer3Parser::set_layout(const Shimmer3Inquiry* inquiry) {
  packet_bytes_ = 0;
  mag_offset_ = {-1, -1, -1};
  bool known = false;
  if (inquiry && inquiry->channels.size() <= static_cast<std::size_t>(Shimmer3Options::kMaxChannels)) {
    std::size_t offset = 1 + static_cast<std::size_t>(options_.timestamp_bytes);
    std::array<int, 3> mag{-1, -1, -1};
    known = true;
    for (std::uint8_t id : inquiry->channels) {
      const int size = shimmer3::channel_bytes(id);
      if (size == 0) known = false;
      if (id >= shimmer3::kChannelMagX && id <= shimmer3::kChannelMagZ)
        mag[static_cast<std::size_t>(id - shimmer3::kChannelMagX)] = static_cast<int>(offset);
      offset += static_cast<std::size_t>(size);
    }
    if (known) {
      packet_bytes_ = offset;
      mag_offset_ = mag;
    }
  }
  // Assigned, not reset first: the held layout's channel list is reused for the new one.
  if (known) inquiry_ = *inquiry;
  else inquiry_.reset();
  update_mag_calibration();
}

void Shimmer3Parser::update_mag_calibration() {
  // Every inquiry response and reset() lands here, almost always with the calibration already in
  // force; then the inverse below would come out the same (same bits in, same bits out), so the
  // transform is kept. The datasheet gain is known by its setting alone, the others by value.
  const bool datasheet = !options_.mag_calibration && !(options_.use_device_calibration && calibration_ &&
                                                        calibration_->blocks[Shimmer3Calibration::Magnetometer]);
  const int gain_setting = inquiry_ ? inquiry_->mag_gain_setting() : 1;
  if (datasheet && mag_transform_ready_ && mag_cal_gain_setting_ == gain_setting) return;
  InertialCalibration cal;
  if (options_.mag_calibration) {
    cal = *options_.mag_calibration;
  } else if (!datasheet) {
    cal = *calibration_->blocks[Shimmer3Calibration::Magnetometer];
  } else {
    const auto gain = shimmer3::lsm303dlhc_mag_gain(gain_setting);
    const shimmer3::MagGain g = gain.value_or(shimmer3::MagGain{});
    cal.sensitivity = Vec3(g.xy, g.xy, g.z);
  }
  mag_cal_gain_setting_ = datasheet ? gain_setting : -1;
  if (mag_transform_ready_ && same_bits(cal, mag_cal_)) return;
  mag_cal_ = cal;
  mag_cal_usable_ = mag_cal_.usable();
  mag_transform_ = mag_cal_usable_ ? Eigen::Matrix3d(mag_cal_.transform() * kUtPerGauss)
                                   : Eigen::Matrix3d(Eigen::Matrix3d::Zero());
  mag_transform_ready_ = true;
}

void Shimmer3Parser::feed(std::span<const std::uint8_t> bytes, double t, ParseOutput& out) {
  std::size_t i = 0;
  while (i < bytes.size()) {
    // process() leaves less than two frames (< kBufferBytes), so every round takes some bytes.
    const std::size_t take = std::min(bytes.size() - i, kBufferBytes - buf_.size());
    buf_.insert(buf_.end(), bytes.begin() + static_cast<std::ptrdiff_t>(i),
                bytes.begin() + static_cast<std::ptrdiff_t>(i + take));
    i += take;
    const std::size_t used = process(t, out);
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(used));
  }
}

std::size_t Shimmer3Parser::process(double t, ParseOutput& out) {
  std::size_t pos = 0;
  const std::size_t n = buf_.size();
  const std::size_t ts_bytes = static_cast<std::size_t>(options_.timestamp_bytes);
  auto garbage = [&] {
    stats_.reject(RejectReason::GarbageBytes);
    synced_ = false;
    ++pos;
  };
  auto ticks_at = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < ts_bytes; ++i) v |= static_cast<std::uint32_t>(buf_[at + 1 + i]) << (8 * i);
    return v;
  };
  while (pos < n) {
    const std::uint8_t type = buf_[pos];
    const std::size_t avail = n - pos;
    if (type == shimmer3::kAck) {
      out.events.push_back({t, DeviceEventKind::Ack});
      ++stats_.records;
      ++pos;
    } else if (type == shimmer3::kDataPacket) {
      if (packet_bytes_ == 0) {
        stats_.reject(RejectReason::NoChannelMap);
        synced_ = false;
        ++pos;
        continue;
      }
      if (!synced_) {
        // Confirm alignment: the next packet must start right after this one, stamped a whole
        // number of sampling periods later (a misaligned guess almost never is).
        if (avail < 2 * packet_bytes_) break;
        const std::size_t next = pos + packet_bytes_;
        if (buf_[next] != shimmer3::kDataPacket || !plausible_tick_step(ticks_at(next) - ticks_at(pos))) {
          garbage();
          continue;
        }
        synced_ = true;
      }
      if (avail < packet_bytes_) break;
      decode_data(&buf_[pos], t, out);
      pos += packet_bytes_;
    } else if (type == shimmer3::kInquiryResponse) {
      if (avail < kInquiryHeaderBytes) break;
      const std::size_t channels = buf_[pos + 7];
      if (channels > static_cast<std::size_t>(Shimmer3Options::kMaxChannels) || (!synced_ && channels == 0)) {
        garbage();
        continue;
      }
      if (avail < kInquiryHeaderBytes + channels) break;
      const std::uint8_t* p = &buf_[pos];
      const auto divisor = static_cast<std::uint16_t>(p[1] | (p[2] << 8));
      const std::span<const std::uint8_t> ids(p + kInquiryHeaderBytes, channels);
      // Checked on the bytes: junk that merely looks like a response costs no allocation.
      if (!synced_ && !credible_inquiry(divisor, ids)) {
        garbage();
        continue;
      }
      Shimmer3Inquiry q;
      q.sampling_divisor = divisor;
      q.config = {p[3], p[4], p[5], p[6]};
      q.buffer_size = p[8];
      q.channels.assign(ids.begin(), ids.end());
      set_layout(&q);
      if (inquiry_) {
        out.events.push_back({t, DeviceEventKind::InquiryResponse});
        ++stats_.records;
      } else {
        stats_.reject(RejectReason::UnknownChannel);
      }
      clock_.reset();  // a new configuration restarts the stream
      synced_ = true;
      pos += kInquiryHeaderBytes + channels;
    } else if (type == shimmer3::kAllCalibrationResponse && synced_) {
      // 84 arbitrary bytes cannot be validated, so a read-out is only taken at a trusted boundary.
      if (avail < 1 + Shimmer3Calibration::kBytes) break;
      calibration_ = Shimmer3Calibration::decode(std::span(&buf_[pos + 1], Shimmer3Calibration::kBytes));
      update_mag_calibration();
      out.events.push_back({t, DeviceEventKind::CalibrationReadout});
      ++stats_.records;
      pos += 1 + Shimmer3Calibration::kBytes;
    } else {
      garbage();
    }
  }
  return pos;
}

bool Shimmer3Parser::plausible_tick_step(std::uint32_t step) const {
  const std::uint32_t mask = options_.timestamp_bytes >= 4 ? 0xFFFFFFFFu : (1u << (8 * options_.timestamp_bytes)) - 1;
  step &= mask;
  const std::uint32_t d = inquiry_ ? inquiry_->sampling_divisor : 0;
  if (d < 8) return true;  // too fine to tell; the type byte check alone has to do
  for (std::uint32_t k = 1; k <= kMaxSkippedPackets + 1; ++k) {
    const std::uint32_t expected = (k * d) & mask;
    const std::uint32_t diff = (step - expected) & mask;
    if (diff <= kTickTolerance || mask - diff < kTickTolerance) return true;
  }
  return false;
}

bool Shimmer3Parser::credible_inquiry(std::uint16_t sampling_divisor, std::span<const std::uint8_t> channels) {
  // What BtStream sends: a non-zero divisor and distinct, defined channel ids.
  if (sampling_divisor == 0 || channels.empty()) return false;
  std::array<bool, 256> seen{};
  for (std::uint8_t id : channels) {
    if (shimmer3::channel_bytes(id) == 0 || seen[id]) return false;
    seen[id] = true;
  }
  return true;
}

void Shimmer3Parser::decode_data(const std::uint8_t* p, double t, ParseOutput& out) {
  std::uint32_t ticks = 0;
  for (int i = 0; i < options_.timestamp_bytes; ++i) ticks |= static_cast<std::uint32_t>(p[1 + i]) << (8 * i);
  const double ts = clock_.to_host_seconds(ticks, t);
  if (mag_offset_[0] < 0 || mag_offset_[1] < 0 || mag_offset_[2] < 0) {
    ++stats_.ignored;  // a packet of other sensors only
    return;
  }
  const Vec3 raw(be_int16(p + mag_offset_[0]), be_int16(p + mag_offset_[1]), be_int16(p + mag_offset_[2]));
  RawSample s;
  s.t = ts;
  s.mag = mag_transform_ * (raw - mag_cal_.offset);
  if (!mag_cal_usable_) {
    stats_.reject(RejectReason::OutOfRange);  // an override calibration that cannot be applied
    return;
  }
  if (const auto bad = options_.limits.check(s)) {
    stats_.reject(*bad);
    return;
  }
  out.samples.push_back(s);
  ++stats_.accepted;
}

}  // namespace lodestone
