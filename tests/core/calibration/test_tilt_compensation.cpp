// Tilt compensation: roll and pitch from gravity, heading from the levelled field, the vertical and
// horizontal components agreeing with compute_components, and the gate for a moving device.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "calibration/tilt_compensation.h"
#include "sim/demo_site.h"

using namespace lodestone;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A device (Android frame) facing `heading` clockwise from north, pitched up and rolled right:
// device -> world (x east, y north, z up) rotation.
Eigen::Matrix3d android_pose(double heading, double pitch, double roll) {
  // Heading clockwise from north is a negative turn about world up; pitching the nose up is a
  // positive turn about device x (right); rolling the right side down a positive turn about y (forward).
  return (Eigen::AngleAxisd(-heading, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitX()) *
          Eigen::AngleAxisd(roll, Vec3::UnitY()))
      .toRotationMatrix();
}

}  // namespace

TEST(TiltCompensation, FlatDeviceFacingNorthAndEast) {
  const Vec3 field = DemoField::earth_field();
  const Vec3 up(0, 0, 9.80665);
  for (double heading : {0.0, 90.0, 200.0, 359.0}) {
    const Eigen::Matrix3d r = android_pose(heading * kDeg, 0, 0);
    const auto t = tilt_compensate(r.transpose() * field, r.transpose() * up);
    ASSERT_TRUE(t);
    EXPECT_NEAR(t->attitude.roll_rad, 0.0, 1e-12);
    EXPECT_NEAR(t->attitude.pitch_rad, 0.0, 1e-12);
    // Magnetic heading: the demo field has 0 deg 19' declination, so heading is off true by that much.
    const double magnetic = heading - 19.0 / 60.0;
    EXPECT_NEAR(std::remainder(t->heading_rad / kDeg - magnetic, 360.0), 0.0, 1e-6) << heading;
  }
}

TEST(TiltCompensation, RollPitchAndHeadingOfATiltedDevice) {
  const Vec3 field = DemoField::earth_field();
  for (double pitch : {-40.0, -10.0, 0.0, 25.0, 60.0})
    for (double roll : {-50.0, 0.0, 15.0, 70.0}) {
      const Eigen::Matrix3d r = android_pose(123.0 * kDeg, pitch * kDeg, roll * kDeg);
      const Vec3 accel = r.transpose() * Vec3(0, 0, 9.80665);
      const auto t = tilt_compensate(r.transpose() * field, accel);
      ASSERT_TRUE(t);
      EXPECT_NEAR(t->attitude.pitch_rad / kDeg, pitch, 1e-6) << pitch << " " << roll;
      EXPECT_NEAR(t->attitude.roll_rad / kDeg, roll, 1e-6) << pitch << " " << roll;
      EXPECT_NEAR(std::remainder(t->heading_rad / kDeg - (123.0 - 19.0 / 60.0), 360.0), 0.0, 1e-6);
      // V (positive down) and H are those of the world field whatever the tilt.
      EXPECT_NEAR(value(t->components, Component::V), -field.z(), 1e-9);
      EXPECT_NEAR(value(t->components, Component::H), std::hypot(field.x(), field.y()), 1e-9);
    }
}

TEST(TiltCompensation, NedFrameGivesTheSameAngles) {
  // The same physical pose expressed in NED body axes: x forward = Android y, y right = Android x, z down.
  const Vec3 field = DemoField::earth_field();
  const Eigen::Matrix3d r = android_pose(300.0 * kDeg, 20.0 * kDeg, -30.0 * kDeg);
  const auto to_ned = [](const Vec3& v) { return Vec3(v.y(), v.x(), -v.z()); };
  const Vec3 a = r.transpose() * Vec3(0, 0, 9.80665), m = r.transpose() * field;
  TiltParams ned;
  ned.frame = DeviceFrame::Ned;
  const auto t1 = tilt_compensate(m, a);
  const auto t2 = tilt_compensate(to_ned(m), to_ned(a), ned);
  ASSERT_TRUE(t1 && t2);
  EXPECT_NEAR(t1->heading_rad, t2->heading_rad, 1e-9);
  EXPECT_NEAR(t1->attitude.roll_rad, t2->attitude.roll_rad, 1e-9);
  EXPECT_NEAR(t1->attitude.pitch_rad, t2->attitude.pitch_rad, 1e-9);
}

TEST(TiltCompensation, GatedWhenTheDeviceAccelerates) {
  const Vec3 m(0, 19.5, -44.6);
  EXPECT_EQ(tilt_status(Vec3(0, 0, 9.8)), TiltStatus::Ok);
  EXPECT_EQ(tilt_status(Vec3(0, 0.4, 9.8)), TiltStatus::Ok);         // |a| = 9.808
  EXPECT_EQ(tilt_status(Vec3(0, 3.0, 9.8)), TiltStatus::Ok);         // |a| = 10.249, 0.44 over g
  EXPECT_EQ(tilt_status(Vec3(0, 4.0, 9.8)), TiltStatus::Moving);     // |a| = 10.585
  EXPECT_EQ(tilt_status(Vec3(0, 0, 8.0)), TiltStatus::Moving);       // free-falling a little
  EXPECT_EQ(tilt_status(Vec3::Zero()), TiltStatus::NoGravity);
  EXPECT_EQ(tilt_status(Vec3(std::nan(""), 0, 9.8)), TiltStatus::NoGravity);
  EXPECT_FALSE(tilt_compensate(m, Vec3(0, 4.0, 9.8)));
  EXPECT_TRUE(attitude_from_accel(Vec3(0, 4.0, 9.8)));  // the raw angles are still available
  TiltParams loose;
  loose.max_accel_deviation_ms2 = 1.0;
  EXPECT_TRUE(tilt_compensate(m, Vec3(0, 4.0, 9.8), loose));
}
