// Components from a magnetometer vector, with and without gravity.
#include <gtest/gtest.h>

#include <cmath>

#include "field/field_components.h"
#include "field/raw_sample.h"

using namespace lodestone;

TEST(FieldComponents, LevelDeviceGivesVerticalAndHorizontal) {
  const Vec3 m(3.0, 4.0, -12.0);
  const ComponentValues v = compute_components(m, Vec3(0, 0, 9.81));
  EXPECT_DOUBLE_EQ(value(v, Component::F), 13.0);
  EXPECT_DOUBLE_EQ(value(v, Component::Hs), 5.0);
  EXPECT_NEAR(value(v, Component::V), 12.0, 1e-12);  // positive down
  EXPECT_NEAR(value(v, Component::H), 5.0, 1e-12);
}

TEST(FieldComponents, TiltCompensationIsInvariantToDeviceRotation) {
  const Vec3 world_field(0.0, 19.5, -44.6);  // y north, z up
  const ComponentValues level = compute_components(world_field, Vec3(0, 0, 9.81));
  // Rotate the device 30 deg about x and 50 deg about z: both field and gravity rotate together.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.5236, Vec3::UnitX()) * Eigen::AngleAxisd(0.8727, Vec3::UnitZ()))
                                .toRotationMatrix();
  const ComponentValues tilted = compute_components(r * world_field, r * Vec3(0, 0, 9.81));
  EXPECT_NEAR(value(tilted, Component::V), value(level, Component::V), 1e-9);
  EXPECT_NEAR(value(tilted, Component::H), value(level, Component::H), 1e-9);
  EXPECT_GT(std::abs(value(tilted, Component::Hs) - value(level, Component::Hs)), 1.0);  // H' is not
}

TEST(FieldComponents, NoGravityLeavesTiltComponentsNaN) {
  const ComponentValues v = compute_components(Vec3(1, 2, 3));
  EXPECT_FALSE(has_tilt(v));
  EXPECT_TRUE(std::isnan(value(v, Component::H)));
}

TEST(FieldComponents, OrientationWinsOverAccelerometer) {
  RawSample s;
  s.mag = Vec3(0, 20, -40);
  s.accel = Vec3(9.81, 0, 0);  // bogus while moving
  s.orientation = Eigen::Quaterniond::Identity();
  EXPECT_NEAR(value(s.components(), Component::V), 40.0, 1e-12);
}

TEST(FieldComponents, KeysRoundTrip) {
  for (int i = 0; i < kComponentCount; ++i) {
    const auto c = static_cast<Component>(i);
    EXPECT_EQ(component_from_key(component_key(c)), c);
  }
  EXPECT_EQ(component_set_from_key("hz"), ComponentSet::HZ);
  EXPECT_FALSE(component_set_from_key("abc").has_value());
}
