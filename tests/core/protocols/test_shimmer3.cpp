// Shimmer3 BtStream: command bytes (as the firmware's python scripts send them), a recorded-style
// session (acks, inquiry, data, stop), device clock unwrapping, the calibration read-out, and
// resynchronisation after garbage.
#include <gtest/gtest.h>

#include <stdexcept>

#include "protocol_test_util.h"
#include "protocols/device_clock.h"
#include "protocols/shimmer3_commands.h"
#include "protocols/shimmer3_parser.h"

namespace lodestone {
namespace {

namespace s3 = shimmer3;
using test::expect_vec_near;

void be16(std::string& s, int v) {
  s += static_cast<char>((v >> 8) & 0xFF);
  s += static_cast<char>(v & 0xFF);
}

// 0x02, divisor 640 (51.2 Hz), config (byte 2 = 0x20: mag gain 1, +-1.3 G), 6 channels, buffer
// size 1, then gyro X Y Z and the LSM303DLHC mag as BtStream lists it: X, Z, Y.
const std::string kInquiry = test::bytes({0x02, 0x80, 0x02, 0x00, 0x00, 0x20, 0x00, 6, 1, 0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08});

// A data packet: 0x00, 2-byte LE timestamp, gyro 3 x int16 BE, mag X, Z, Y as int16 BE.
std::string packet(int ticks, int mx, int my, int mz) {
  std::string s = test::bytes({0x00, ticks & 0xFF, (ticks >> 8) & 0xFF});
  be16(s, 12);
  be16(s, -7);
  be16(s, 3);
  be16(s, mx);
  be16(s, mz);
  be16(s, my);
  return s;
}

const std::string kAck = test::bytes({0xFF});

// The session of gyroMag5Hz.py plus an inquiry: set sensors, set rate, inquiry, start, 3 packets,
// stop. Raw (330, -110, -441) is (30, -10, -45) uT at 1100/1100/980 LSB/G.
const std::string kSession = kAck + kAck + kAck + kInquiry + kAck + packet(1000, 330, -110, -441) +
                             packet(1640, 341, -99, -431) + packet(2280, 319, -121, -451) + kAck;

const test::ParserFactory kShimmer = test::factory<Shimmer3Parser>(Shimmer3Options{});

TEST(Shimmer3Commands, AreTheFirmwareBytes) {
  EXPECT_EQ(s3::inquiry_command(), (s3::Command{0x01}));
  EXPECT_EQ(s3::set_sensors_command(s3::kSensorGyro | s3::kSensorLsm303dlhcMag), (s3::Command{0x08, 0x60, 0x00, 0x00}));
  EXPECT_EQ(s3::set_sensors_command(s3::kSensorLsm303dlhcAccel | s3::kSensorMpu9150Mag), (s3::Command{0x08, 0x00, 0x10, 0x20}));
  EXPECT_EQ(s3::set_sampling_rate_command(5.12), (s3::Command{0x05, 0x00, 0x19}));  // 6400, as gyroMag5Hz.py
  EXPECT_EQ(s3::set_sampling_rate_command(51.2), (s3::Command{0x05, 0x80, 0x02}));  // 640
  EXPECT_EQ(s3::set_sampling_rate_command(1e6), (s3::Command{0x05, 0x01, 0x00}));   // clamped to 1
  EXPECT_EQ(s3::set_sampling_rate_command(0.1), (s3::Command{0x05, 0xFF, 0xFF}));   // clamped to 65535
  EXPECT_THROW(s3::set_sampling_rate_command(0.0), std::invalid_argument);
  EXPECT_EQ(s3::start_streaming_command(), (s3::Command{0x07}));
  EXPECT_EQ(s3::stop_streaming_command(), (s3::Command{0x20}));
  EXPECT_EQ(s3::get_all_calibration_command(), (s3::Command{0x2C}));
  EXPECT_EQ(s3::set_mag_gain_command(1), (s3::Command{0x37, 0x01}));
  EXPECT_THROW(s3::set_mag_gain_command(0), std::invalid_argument);
  EXPECT_EQ(s3::set_mag_sampling_rate_command(6), (s3::Command{0x3A, 0x06}));
  EXPECT_THROW(s3::set_mag_sampling_rate_command(8), std::invalid_argument);
  EXPECT_EQ(s3::channel_bytes(0x07), 2);
  EXPECT_EQ(s3::channel_bytes(0x1B), 3);  // BMP180 pressure
  EXPECT_EQ(s3::channel_bytes(0x1D), 1);  // ExG status
  EXPECT_EQ(s3::channel_bytes(0x1E), 3);  // ExG 24-bit
  EXPECT_EQ(s3::channel_bytes(0x29), 0);
  EXPECT_DOUBLE_EQ(s3::lsm303dlhc_mag_gain(7)->z, 205);
}

TEST(Shimmer3Parser, DecodesARecordedSession) {
  Shimmer3Parser p;
  ParseOutput out;
  p.feed(kSession, 10.0, out);
  ASSERT_TRUE(p.inquiry().has_value());
  EXPECT_DOUBLE_EQ(p.inquiry()->sampling_rate_hz(), 51.2);
  EXPECT_EQ(p.inquiry()->mag_gain_setting(), 1);
  EXPECT_EQ(p.data_packet_bytes(), 15u);  // gyroMag5Hz.py's framesize
  ASSERT_EQ(out.samples.size(), 3u);
  expect_vec_near(out.samples[0].mag, 30, -10, -45);
  expect_vec_near(out.samples[1].mag, 31, -9, -431 / 9.8, 1e-9);
  EXPECT_DOUBLE_EQ(out.samples[0].t, 10.0);
  EXPECT_DOUBLE_EQ(out.samples[1].t, 10.0 + 640 / 32768.0);
  EXPECT_DOUBLE_EQ(out.samples[2].t, 10.0 + 1280 / 32768.0);
  std::vector<DeviceEventKind> kinds;
  for (const DeviceEvent& e : out.events) kinds.push_back(e.kind);
  EXPECT_EQ(kinds, (std::vector<DeviceEventKind>{DeviceEventKind::Ack, DeviceEventKind::Ack, DeviceEventKind::Ack,
                                                 DeviceEventKind::InquiryResponse, DeviceEventKind::Ack,
                                                 DeviceEventKind::Ack}));
  EXPECT_EQ(p.stats().accepted, 3u);
  EXPECT_EQ(p.stats().records, 6u);
  EXPECT_EQ(p.stats().total_rejected(), 0u);
}

TEST(Shimmer3Parser, IsSplitInvariant) { test::expect_split_invariant(kShimmer, kSession); }

TEST(Shimmer3Parser, UnwrapsTheSixteenBitClock) {
  Shimmer3Parser p;
  ParseOutput out;
  p.feed(kInquiry, 0.0, out);
  p.feed(packet(65000, 330, -110, -441), 100.0, out);
  p.feed(packet(104, 330, -110, -441), 100.02, out);   // wrapped: 640 ticks later
  // 5 s of silence (a Bluetooth stall): the modular step says 1 s, the host clock says 2 more wraps.
  p.feed(packet((104 + 5 * 32768) & 0xFFFF, 330, -110, -441), 105.0, out);
  ASSERT_EQ(out.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(out.samples[1].t, 100.0 + 640 / 32768.0);
  EXPECT_DOUBLE_EQ(out.samples[2].t, 100.0 + (640 + 5 * 32768) / 32768.0);
}

TEST(DeviceClock, ReanchorsAfterADeviceReset) {
  // LogAndStream's 24-bit counter: a restarted device jumps hundreds of seconds ahead of the host.
  DeviceClock c(24, 32768.0);
  EXPECT_DOUBLE_EQ(c.to_host_seconds(1000000, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(c.to_host_seconds(1000640, 10.02), 10.0 + 640 / 32768.0);
  EXPECT_DOUBLE_EQ(c.to_host_seconds(5, 10.04), 10.04);  // would be +481 s: re-anchored
  EXPECT_NEAR(c.to_host_seconds(645, 10.06), 10.04 + 640 / 32768.0, 1e-9);
  DeviceClock w(24, 32768.0);  // and it wraps every 512 s
  w.to_host_seconds(0xFFFF00, 0.0);
  EXPECT_DOUBLE_EQ(w.to_host_seconds(0x000100, 0.02), 0x200 / 32768.0);
}

std::string calibration_readout() {
  std::string s = test::bytes({0x2D});
  auto block = [&](std::array<int, 3> off, std::array<int, 3> sens, std::array<int, 9> align) {
    for (int v : off) be16(s, v);
    for (int v : sens) be16(s, v);
    for (int v : align) s += static_cast<char>(static_cast<std::int8_t>(v));
  };
  block({2047, 2047, 2047}, {83, 83, 83}, {0, -100, 0, -100, 0, 0, 0, 0, -100});   // analog accel
  block({0, 0, 0}, {6550, 6550, 6550}, {0, -100, 0, -100, 0, 0, 0, 0, -100});       // gyro
  block({10, -20, 30}, {1100, 1100, 980}, {-100, 0, 0, 0, 100, 0, 0, 0, -100});     // magnetometer
  s += std::string(21, static_cast<char>(0xFF));                                   // erased block
  return s;
}

TEST(Shimmer3Parser, AppliesTheCalibrationReadout) {
  Shimmer3Parser p;
  ParseOutput out;
  p.feed(kAck + kInquiry + kAck + calibration_readout() + kAck + packet(0, 330, -110, -441), 1.0, out);
  ASSERT_TRUE(p.calibration().has_value());
  EXPECT_TRUE(p.calibration()->blocks[Shimmer3Calibration::Magnetometer].has_value());
  EXPECT_FALSE(p.calibration()->blocks[Shimmer3Calibration::WideRangeAccel].has_value());  // all 0xFF
  ASSERT_EQ(out.samples.size(), 1u);
  // (raw - offset) = (320, -90, -471); / sensitivity; alignment diag(-1, 1, -1) inverted; G -> uT.
  expect_vec_near(out.samples[0].mag, -320 / 11.0, -90 / 11.0, 471 / 9.8, 1e-9);
  EXPECT_EQ(out.events.back().kind, DeviceEventKind::Ack);
  EXPECT_EQ(out.events[3].kind, DeviceEventKind::CalibrationReadout);

  Shimmer3Options raw;
  raw.use_device_calibration = false;
  Shimmer3Parser q(raw);
  ParseOutput out2;
  q.feed(kInquiry + calibration_readout() + packet(0, 330, -110, -441), 1.0, out2);
  expect_vec_near(out2.samples[0].mag, 30, -10, -45);
}

TEST(Shimmer3Parser, UsesTheGainOfTheInquiry) {
  std::string inquiry = kInquiry;
  inquiry[5] = static_cast<char>(7 << 5);  // +-8.1 G: 230 / 205 LSB/G
  Shimmer3Parser p;
  ParseOutput out;
  p.feed(inquiry + packet(0, 230, -23, 205), 1.0, out);
  ASSERT_EQ(out.samples.size(), 1u);
  expect_vec_near(out.samples[0].mag, 100, -10, 100);
}

TEST(Shimmer3Parser, ResynchronisesAfterGarbage) {
  // 0x55 0x00 0x66 before the stream: the 0x00 is not a packet (the packet it would frame is not
  // followed by another one a sampling period later), so three garbage bytes, then every packet.
  const std::string stream = test::bytes({0x55, 0x00, 0x66}) + packet(1000, 330, -110, -441) +
                             packet(1640, 330, -110, -441) + packet(2280, 330, -110, -441) +
                             test::bytes({0x13}) + packet(2920, 330, -110, -441) + packet(3560, 330, -110, -441);
  const auto make = test::factory<Shimmer3Parser>([] {
    Shimmer3Options o;
    o.known_layout = Shimmer3Inquiry{640, {0, 0, 0x20, 0}, 1, {0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08}};
    return o;
  }());
  const auto r = test::feed_whole(make, stream);
  EXPECT_EQ(r.stats.count(RejectReason::GarbageBytes), 4u);
  EXPECT_EQ(r.stats.accepted, 5u);
  EXPECT_EQ(r.stats.total_rejected(), 4u);
  for (const RawSample& s : r.out.samples) expect_vec_near(s.mag, 30, -10, -45);
  test::expect_split_invariant(make, stream);
}

TEST(Shimmer3Parser, CountsDataWithoutALayoutAndUnknownChannels) {
  // A stream joined while the device was already streaming: no inquiry yet. The packet below holds
  // no byte that is a frame type, so: one no_channel_map, fourteen garbage bytes.
  std::string joined = test::bytes({0x00, 0x34, 0x12});
  for (int i = 0; i < 6; ++i) be16(joined, 0x1111 * (i + 1));
  const auto r = test::feed_whole(kShimmer, joined);
  EXPECT_EQ(r.stats.count(RejectReason::NoChannelMap), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::GarbageBytes), 14u);
  EXPECT_EQ(r.stats.total_rejected(), 15u);

  // An inquiry listing a channel id BtStream does not define: packets cannot be framed.
  Shimmer3Parser p;
  ParseOutput out;
  p.feed(test::bytes({0x02, 0x80, 0x02, 0, 0, 0x20, 0, 2, 1, 0x07, 0x55}), 0.0, out);
  EXPECT_EQ(p.stats().count(RejectReason::UnknownChannel), 1u);
  EXPECT_FALSE(p.inquiry().has_value());
  EXPECT_EQ(p.data_packet_bytes(), 0u);
  p.feed(packet(0, 1, 2, 3), 0.0, out);
  EXPECT_EQ(out.samples.size(), 0u);
  EXPECT_GE(p.stats().count(RejectReason::NoChannelMap), 1u);
}

TEST(Shimmer3Parser, NeverHoldsMoreThanItsBuffer) {
  Shimmer3Parser p;
  ParseOutput out;
  const std::string zeros(100000, '\0');  // a flood of packet starts with no layout
  p.feed(zeros, 0.0, out);
  EXPECT_EQ(p.stats().count(RejectReason::NoChannelMap), 100000u);
  p.feed(kInquiry, 0.0, out);
  const std::string junk(100000, '\x42');
  p.feed(junk, 0.0, out);
  EXPECT_EQ(p.stats().count(RejectReason::GarbageBytes), 100000u);
}

}  // namespace
}  // namespace lodestone
