// Applying a calibration: hard iron by default, soft iron only on request ("heading only"), and
// the round trip through the project's CalibrationRecord.
#include <gtest/gtest.h>

#include "calibration/apply_calibration.h"
#include "calibration/calibration_error.h"

using namespace lodestone;

namespace {

Calibration soft_calibration() {
  Calibration c;
  c.model = CalibrationModel::Ellipsoid;
  c.offset = Vec3(15.0, 7.25, -11.25);
  c.matrix << 1.05, 0.02, 0.0, 0.02, 0.97, 0.01, 0.0, 0.01, 0.98;
  c.field_ut = 48.7;
  return c;
}

}  // namespace

TEST(ApplyCalibration, HardIronIsTheDefaultAndSoftIronIsHeadingOnly) {
  const Calibration c = soft_calibration();
  const Vec3 raw(10.0, 30.0, -50.0);
  EXPECT_TRUE(apply_calibration(c, raw).isApprox(raw - c.offset));
  EXPECT_TRUE(apply_calibration(c, raw, Correction::HeadingOnly).isApprox(c.matrix * (raw - c.offset)));
  EXPECT_FALSE(apply_calibration(c, raw, Correction::HeadingOnly).isApprox(raw - c.offset, 1e-3));
  EXPECT_EQ(correction_label(Correction::HardIron), "hard iron");
  EXPECT_NE(correction_label(Correction::HeadingOnly).find("heading only"), std::string_view::npos);

  RawSample s;
  s.t = 3.0;
  s.mag = raw;
  s.accel = Vec3(0, 0, 9.81);
  const RawSample out = apply_calibration(c, s);
  EXPECT_TRUE(out.mag.isApprox(raw - c.offset));
  EXPECT_EQ(out.t, 3.0);
  ASSERT_TRUE(out.accel);
  EXPECT_TRUE(out.accel->isApprox(Vec3(0, 0, 9.81)));
}

TEST(ApplyCalibration, RecordRoundTrip) {
  const Calibration c = soft_calibration();
  QualityMetrics q;
  q.fit_error_pct = 1.2;
  const CalibrationRecord r = to_record(c, q, "shimmer-A", 1.7e9, 800);
  EXPECT_EQ(r.model, "hard+soft");
  EXPECT_EQ(r.sensor_id, "shimmer-A");
  EXPECT_DOUBLE_EQ(r.matrix[1], 0.02);  // row-major
  EXPECT_DOUBLE_EQ(r.fit_error_pct, 1.2);
  EXPECT_EQ(r.sample_count, 800);
  const Calibration back = from_record(r);
  EXPECT_EQ(back.model, CalibrationModel::Ellipsoid);
  EXPECT_TRUE(back.offset.isApprox(c.offset));
  EXPECT_TRUE(back.matrix.isApprox(c.matrix));
  EXPECT_DOUBLE_EQ(back.field_ut, 48.7);

  Calibration hard;
  hard.offset = Vec3(3.67, 0.16, 4.52);
  EXPECT_EQ(to_record(hard, q, "phone", 0, 100).model, "hard-iron");

  CalibrationRecord bad = r;
  bad.model = "magic";
  EXPECT_THROW(from_record(bad), CalibrationError);
  bad = r;
  bad.offset.x() = std::nan("");
  EXPECT_THROW(from_record(bad), CalibrationError);
}
