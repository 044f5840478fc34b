// Plain numeric columns (CSV/TSV/space, column map, units) and the labelled Arduino formats
// (HMC5883 "uT", LIS3MDL "uTesla" with raw lines between, QMC5883L raw counts).
#include <gtest/gtest.h>

#include <stdexcept>

#include "protocol_test_util.h"
#include "protocols/labelled_xyz_parser.h"
#include "protocols/numeric_line_parser.h"

namespace lodestone {
namespace {

using test::expect_vec_near;
using test::feed_whole;

TEST(NumericLineParser, ReadsCsvTsvAndSpaceSeparatedLines) {
  const auto make = test::factory<NumericLineParser>(NumericLineOptions{});
  const std::string text = "12.5,-3.25,40\r\n12.5\t-3.25\t40\n  12.5   -3.25 \t 40  \n12.5; -3.25; 40\r";
  const auto r = feed_whole(make, text);
  ASSERT_EQ(r.out.samples.size(), 4u);
  for (const RawSample& s : r.out.samples) expect_vec_near(s.mag, 12.5, -3.25, 40);
  EXPECT_EQ(r.stats.total_rejected(), 0u);
  test::expect_split_invariant(make, text);
}

TEST(NumericLineParser, MapsColumnsAndConvertsUnits) {
  // A logger line: time ms, temperature, ax ay az (g), gx gy gz (deg/s), mx my mz (gauss).
  NumericLineOptions o;
  o.mag_columns = {8, 9, 10};
  o.mag_scale.unit = MagUnit::Gauss;
  o.accel_columns = {std::array<int, 3>{2, 3, 4}};
  o.accel_to_ms2 = kStandardGravity;
  o.gyro_columns = {std::array<int, 3>{5, 6, 7}};
  o.gyro_to_rads = kRadPerDeg;
  const auto r = feed_whole(test::factory<NumericLineParser>(o),
                            "1017,23.5,0.01,-0.02,1.00,1.5,-3.0,0.0,0.205,-0.051,0.443\n");
  ASSERT_EQ(r.out.samples.size(), 1u);
  const RawSample& s = r.out.samples[0];
  expect_vec_near(s.mag, 20.5, -5.1, 44.3);
  expect_vec_near(*s.accel, 0.01 * kStandardGravity, -0.02 * kStandardGravity, kStandardGravity);
  expect_vec_near(*s.gyro, 1.5 * kRadPerDeg, -3.0 * kRadPerDeg, 0.0);
}

TEST(NumericLineParser, ConvertsEveryMagnetometerUnit) {
  auto mag_of = [](MagScale scale, std::string_view line) {
    NumericLineOptions o;
    o.mag_scale = scale;
    const auto r = feed_whole(test::factory<NumericLineParser>(o), std::string(line) + "\n");
    EXPECT_EQ(r.out.samples.size(), 1u);
    return r.out.samples.empty() ? Vec3::Zero().eval() : r.out.samples[0].mag;
  };
  expect_vec_near(mag_of({MagUnit::Nanotesla, 1}, "20500 -5100 44300"), 20.5, -5.1, 44.3, 1e-9);
  expect_vec_near(mag_of({MagUnit::Milligauss, 1}, "205 -51 443"), 20.5, -5.1, 44.3, 1e-9);
  expect_vec_near(mag_of({MagUnit::Tesla, 1}, "2.05e-5 -5.1e-6 4.43e-5"), 20.5, -5.1, 44.3, 1e-9);
  expect_vec_near(mag_of({MagUnit::Counts, 6.842}, "140 -35 303"), 140 / 6.842, -35 / 6.842, 303 / 6.842);
}

TEST(NumericLineParser, SkipsCommentsAndHeadersAndCountsRejects) {
  const auto make = test::factory<NumericLineParser>(NumericLineOptions{});
  const std::string text =
      "@ HyperIMU file header\n"      // comment: ignored
      "# x,y,z\n"                     // comment: ignored
      "Magnetic Field in uT\n"        // before the first sample: banner
      "X\tY\tZ\n"                     // a header before the first sample: banner
      "20.5\t-5.1\t44.3\n"            // ok
      "20.5\t-5.1\n"                  // field_count
      "20.5\tabc\t44.3\n"             // bad_number
      "nan\tnan\tnan\n"               // nan_or_inf
      "20.5\t-5.1\t99999\n"           // out_of_range
      "mx my mz\n"                    // a header after samples: unknown_line
      "20.6\t-5.0\t44.2\n";           // ok
  const auto r = feed_whole(make, text);
  EXPECT_EQ(r.stats.accepted, 2u);
  EXPECT_EQ(r.stats.ignored, 2u);
  EXPECT_EQ(r.stats.banner, 2u);
  EXPECT_EQ(r.stats.count(RejectReason::FieldCount), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::BadNumber), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::NanOrInf), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::OutOfRange), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::UnknownLine), 1u);
  EXPECT_EQ(r.stats.total_rejected(), 5u);
  test::expect_split_invariant(make, text);
}

TEST(NumericLineParser, ExplicitSeparatorsKeepEmptyFields) {
  NumericLineOptions o;
  o.separator = FieldSeparator::Tab;
  o.mag_columns = {0, 2, 3};
  const auto r = feed_whole(test::factory<NumericLineParser>(o), "1\t\t2\t3\n1\t\t\t3\n");
  ASSERT_EQ(r.out.samples.size(), 1u);  // column 1 is empty but unused
  expect_vec_near(r.out.samples[0].mag, 1, 2, 3);
  EXPECT_EQ(r.stats.count(RejectReason::BadNumber), 1u);  // column 2 empty
}

TEST(NumericLineParser, RejectsImpossibleOptions) {
  NumericLineOptions o;
  o.mag_columns = {0, 1, NumericLineParser::kMaxColumns};
  EXPECT_THROW(NumericLineParser{o}, std::invalid_argument);
  o.mag_columns = {0, 1, -1};
  EXPECT_THROW(NumericLineParser{o}, std::invalid_argument);
  NumericLineOptions c;
  c.mag_scale = {MagUnit::Counts, 0.0};
  EXPECT_THROW(NumericLineParser{c}, std::invalid_argument);
}

TEST(LabelledXyzParser, ReadsTheHmc5883MagsensorSketch) {
  const auto make = test::factory<LabelledXyzParser>(LabelledXyzOptions{});
  // Adafruit_HMC5883_Unified magsensor.ino: a sensor details banner, then readings.
  const std::string text =
      "------------------------------------\r\n"
      "Sensor:       HMC5883\r\n"
      "Max Value:    800.00 uT\r\n"
      "------------------------------------\r\n"
      "X: 20.45  Y: -5.18  Z: 44.29  uT\r\n"
      "X: 20.55  Y: -5.09  Z: 44.39  uT\r\n";
  const auto r = feed_whole(make, text);
  ASSERT_EQ(r.out.samples.size(), 2u);
  expect_vec_near(r.out.samples[0].mag, 20.45, -5.18, 44.29);
  EXPECT_EQ(r.stats.banner, 4u);
  EXPECT_EQ(r.stats.total_rejected(), 0u);
  test::expect_split_invariant(make, text);
}

TEST(LabelledXyzParser, ReadsTheLis3mdlDemoKeepingOnlyTheUteslaLines) {
  LabelledXyzOptions o;
  o.ignore_unitless = true;
  const auto make = test::factory<LabelledXyzParser>(o);
  const std::string text =
      "\nX:  1399  \tY:  -354  \tZ:  3031\r\n"
      "\tX: 20.45 \tY: -5.17 \tZ: 44.30 uTesla \r\n"
      "\nX:  1402  \tY:  -350  \tZ:  3027\r\n"
      "\tX: 20.49 \tY: -5.12 \tZ: 44.24 uTesla \r\n";
  const auto r = feed_whole(make, text);
  ASSERT_EQ(r.out.samples.size(), 2u);
  expect_vec_near(r.out.samples[1].mag, 20.49, -5.12, 44.24);
  EXPECT_EQ(r.stats.ignored, 2u);
  test::expect_split_invariant(make, text);
}

TEST(LabelledXyzParser, ScalesQmc5883lRawCounts) {
  const auto make = test::factory<LabelledXyzParser>(LabelledXyzOptions{});  // 30 LSB/uT
  const auto r = feed_whole(make, "X: 615 Y: -153 Z: 1329\r\n");
  ASSERT_EQ(r.out.samples.size(), 1u);
  expect_vec_near(r.out.samples[0].mag, 20.5, -5.1, 44.3);
  LabelledXyzOptions o;
  o.unitless = {MagUnit::Counts, 12.0};  // the same chip at +-2 G
  const auto r2 = feed_whole(test::factory<LabelledXyzParser>(o), "X: 246 Y: -61 Z: 531\n");
  expect_vec_near(r2.out.samples[0].mag, 20.5, -61 / 12.0, 44.25);
}

TEST(LabelledXyzParser, AcceptsUnitSpellingsAndSeparators) {
  const auto make = test::factory<LabelledXyzParser>(LabelledXyzOptions{});
  const auto r = feed_whole(make,
                            "x=0.2050, y=-0.0510, z=0.4430 gauss\n"
                            "X: 205 Y: -51 Z: 443 mG\n"
                            "X: 20.5; Y: -5.1; Z: 44.3 \xC2\xB5T\n"
                            "X: 20500 Y: -5100 Z: 44300 nT\n");
  ASSERT_EQ(r.out.samples.size(), 4u);
  for (const RawSample& s : r.out.samples) expect_vec_near(s.mag, 20.5, -5.1, 44.3, 1e-9);
}

TEST(LabelledXyzParser, CountsRejectsByReason) {
  const auto make = test::factory<LabelledXyzParser>(LabelledXyzOptions{});
  const std::string text =
      "X: 20.4 Y: -5.1 Z: 44.3 uT\n"      // ok
      "X: 20.4 Y: -5.1\n"                 // field_count
      "X: 20.4 Y: abc Z: 44.3 uT\n"       // bad_number
      "X: nan Y: nan Z: nan uT\n"         // nan_or_inf
      "X: ovf Y: 1 Z: 1 uT\n"             // out_of_range
      "X: 1 Y: 1 Z: 1 furlongs\n"         // unknown unit: unknown_line
      "Heading: 181.3\n"                  // unknown_line
      "X: 9e9 Y: 1 Z: 1 uT\n";            // out_of_range (absurd)
  const auto r = feed_whole(make, text);
  EXPECT_EQ(r.stats.accepted, 1u);
  EXPECT_EQ(r.stats.count(RejectReason::FieldCount), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::BadNumber), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::NanOrInf), 1u);
  EXPECT_EQ(r.stats.count(RejectReason::OutOfRange), 2u);
  EXPECT_EQ(r.stats.count(RejectReason::UnknownLine), 2u);
  EXPECT_EQ(r.stats.total_rejected(), 7u);
  test::expect_split_invariant(make, text);
}

TEST(MagUnits, ParseEverySpelling) {
  EXPECT_EQ(mag_unit_from_key("uT"), MagUnit::Microtesla);
  EXPECT_EQ(mag_unit_from_key("uTesla"), MagUnit::Microtesla);
  EXPECT_EQ(mag_unit_from_key("\xCE\xBCT"), MagUnit::Microtesla);  // Greek mu
  EXPECT_EQ(mag_unit_from_key("Gauss"), MagUnit::Gauss);
  EXPECT_EQ(mag_unit_from_key("mG"), MagUnit::Milligauss);
  EXPECT_EQ(mag_unit_from_key("nT"), MagUnit::Nanotesla);
  EXPECT_EQ(mag_unit_from_key("counts"), MagUnit::Counts);
  EXPECT_FALSE(mag_unit_from_key("furlongs"));
  for (MagUnit u : {MagUnit::Microtesla, MagUnit::Nanotesla, MagUnit::Tesla, MagUnit::Gauss, MagUnit::Milligauss,
                    MagUnit::Counts})
    EXPECT_EQ(mag_unit_from_key(mag_unit_key(u)), u);
}

}  // namespace
}  // namespace lodestone
