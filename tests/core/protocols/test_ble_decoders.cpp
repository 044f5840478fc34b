// BLE payloads: Thingy:52 raw motion (Q formats from the firmware), the generic N-value GATT mode,
// and the Nordic UART Service carrying line protocols in 20-byte notifications.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "protocol_test_util.h"
#include "protocols/ble_uuids.h"
#include "protocols/gatt_values_decoder.h"
#include "protocols/motioncal_parser.h"
#include "protocols/thingy52_decoder.h"
#include "protocols/vectornav_parser.h"

namespace lodestone {
namespace {

using test::expect_vec_near;

void le16(std::string& s, int v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>((v >> 8) & 0xFF);
}

void lef32(std::string& s, float f) {
  const auto b = std::bit_cast<std::uint32_t>(f);
  for (int i = 0; i < 4; ++i) s += static_cast<char>((b >> (8 * i)) & 0xFF);
}

// One raw-data notification: accel (0, 0, 1 g), gyro (1, -2, 0) deg/s, compass (20, -10, -45) uT.
std::string thingy_notification() {
  std::string s;
  for (int v : {0, 0, 1024, 32, -64, 0, 320, -160, -720}) le16(s, v);
  return s;
}

TEST(Thingy52RawDecoder, DecodesTheFirmwareQFormats) {
  Thingy52RawDecoder d;
  ParseOutput out;
  d.feed(thingy_notification(), 4.0, out);
  ASSERT_EQ(out.samples.size(), 1u);
  const RawSample& s = out.samples[0];
  EXPECT_EQ(s.t, 4.0);
  expect_vec_near(s.mag, 20, -10, -45);
  expect_vec_near(*s.accel, 0, 0, kStandardGravity);
  expect_vec_near(*s.gyro, kRadPerDeg, -2 * kRadPerDeg, 0);  // /32, not the /256 of one decoder
  EXPECT_EQ(d.stats().accepted, 1u);
}

TEST(Thingy52RawDecoder, RejectsWrongLengthsByReason) {
  Thingy52RawDecoder d;
  ParseOutput out;
  const std::string n = thingy_notification();
  d.feed(std::string_view(n).substr(0, 17), 0.0, out);
  d.feed(std::string_view(), 0.0, out);
  d.feed(n + "x", 0.0, out);
  d.feed(n, 0.0, out);
  EXPECT_EQ(d.stats().count(RejectReason::TruncatedPacket), 2u);
  EXPECT_EQ(d.stats().count(RejectReason::OversizedPacket), 1u);
  EXPECT_EQ(out.samples.size(), 1u);
}

TEST(Thingy52MotionConfig, PacksNineBytesAndRefusesOutOfRangeValues) {
  Thingy52MotionConfig c;
  c.compass_interval_ms = 100;
  c.motion_frequency_hz = 200;
  EXPECT_EQ(thingy52_motion_config_bytes(c),
            (std::array<std::uint8_t, 9>{0xE8, 0x03, 0xE8, 0x03, 0x64, 0x00, 0xC8, 0x00, 0x00}));
  c.motion_frequency_hz = 201;
  EXPECT_THROW(thingy52_motion_config_bytes(c), std::invalid_argument);
}

TEST(GattValuesDecoder, DecodesScienceJournalFloats) {
  GattValuesDecoder d(science_journal_magnetometer_options());
  EXPECT_EQ(d.options().characteristic_uuid, ble::kScienceJournalMagnetometer);
  std::string n;
  for (float f : {20.5f, -5.25f, 44.125f}) lef32(n, f);
  ParseOutput out;
  d.feed(n, 1.0, out);
  ASSERT_EQ(out.samples.size(), 1u);
  expect_vec_near(out.samples[0].mag, 20.5, -5.25, 44.125);
  n.pop_back();
  d.feed(n, 1.0, out);
  EXPECT_EQ(d.stats().count(RejectReason::TruncatedPacket), 1u);
}

TEST(GattValuesDecoder, MapsIndicesScalesAndRejectsNan) {
  // A custom sketch: int16 x 9, accel in mg, gyro in 0.1 deg/s, mag in counts of 0.15 uT.
  GattValuesOptions o;
  o.type = GattValueType::Int16;
  o.count = 9;
  o.accel_index = {std::array<int, 3>{0, 1, 2}};
  o.accel_to_ms2 = kStandardGravity / 1000;
  o.gyro_index = {std::array<int, 3>{3, 4, 5}};
  o.gyro_to_rads = 0.1 * kRadPerDeg;
  o.mag_index = {8, 7, 6};  // the sketch sends z, y, x
  o.mag_scale = {MagUnit::Counts, 1 / 0.15};
  GattValuesDecoder d(o);
  std::string n;
  for (int v : {0, 0, 1000, 10, 0, -10, -300, -34, 137}) le16(n, v);
  ParseOutput out;
  d.feed(n, 0.0, out);
  ASSERT_EQ(out.samples.size(), 1u);
  expect_vec_near(out.samples[0].mag, 137 * 0.15, -34 * 0.15, -300 * 0.15, 1e-9);
  expect_vec_near(*out.samples[0].accel, 0, 0, kStandardGravity);
  expect_vec_near(*out.samples[0].gyro, kRadPerDeg, 0, -kRadPerDeg);

  GattValuesDecoder f(GattValuesOptions{});
  std::string bad;
  for (float v : {1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f}) lef32(bad, v);
  f.feed(bad, 0.0, out);
  std::string huge;
  for (float v : {1e9f, 1.0f, 2.0f}) lef32(huge, v);
  f.feed(huge, 0.0, out);
  EXPECT_EQ(f.stats().count(RejectReason::NanOrInf), 1u);
  EXPECT_EQ(f.stats().count(RejectReason::OutOfRange), 1u);
}

TEST(GattValuesDecoder, RefusesImpossibleOptions) {
  GattValuesOptions o;
  o.count = 2;  // mag index 2 outside
  EXPECT_THROW(GattValuesDecoder{o}, std::invalid_argument);
  o.count = 0;
  EXPECT_THROW(GattValuesDecoder{o}, std::invalid_argument);
  GattValuesOptions c;
  c.mag_scale = {MagUnit::Counts, -1};
  EXPECT_THROW(GattValuesDecoder{c}, std::invalid_argument);
}

// The Nordic UART Service delivers text in ATT-payload chunks; a line parser behind it sees
// exactly the samples of the unchunked stream.
void expect_nus_chunks_reassemble(const test::ParserFactory& make, const std::string& stream, size_t expected) {
  const auto whole = test::feed_whole(make, stream);
  ASSERT_EQ(whole.out.samples.size(), expected);
  for (size_t mtu : {20u, 23u, 1u, 244u}) {
    std::vector<std::string_view> chunks;
    for (size_t i = 0; i < stream.size(); i += mtu) chunks.push_back(std::string_view(stream).substr(i, mtu));
    EXPECT_TRUE(test::same_output(whole, test::feed_chunks(make, chunks))) << mtu;
  }
}

TEST(NordicUart, ReassemblesMotionCalAndVectorNavLines) {
  EXPECT_EQ(ble::kNordicUartTx, "6e400003-b5a3-f393-e0a9-e50e24dcca9e");
  std::string mc;
  for (int i = 0; i < 10; ++i) mc += "Raw:100,-284,8200,9,-18,4,-284," + std::to_string(170 + i) + ",-398\r\n";
  expect_nus_chunks_reassemble(test::factory<MotionCalParser>(MotionCalOptions{}), mc, 10);
  const std::string vn =
      "$VNYMR,+010.071,-000.278,-002.026,+01.0465,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001,-00.002*58\r\n"
      "$VNYMR,+010.112,-000.301,-002.011,+01.0470,-00.2441,+02.7249,-00.459,+00.041,-09.789,-00.004,+00.002,-00.001*55\r\n";
  expect_nus_chunks_reassemble(test::factory<VectorNavParser>(VectorNavOptions{}), vn, 2);
}

}  // namespace
}  // namespace lodestone
