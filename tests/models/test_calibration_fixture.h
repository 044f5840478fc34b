// Shared by the calibration tests: a rotation log with the paper's Table II Shimmer offsets
// (15.00, 7.25, -11.25 uT, 0.5 uT noise) preceded by the sensor held still, as a replayable walk,
// and a temporary QSettings scope and project folder.
#pragma once

#include <QCoreApplication>
#include <QSettings>
#include <QTemporaryDir>

#include "calibration/synthetic_rotation.h"
#include "survey/walk.h"

namespace calib_test {

inline constexpr int kStillSamples = 100;
inline constexpr int kRotationSamples = 1000;

// kStillSamples level and still, then kRotationSamples over the whole sphere, at 50 Hz.
inline lodestone::Walk rotationWalk(const lodestone::Vec3& offset = lodestone::kShimmerOffsetUt,
                                    std::uint64_t seed = 11) {
  lodestone::SyntheticSensor sensor;
  sensor.offset = offset;
  sensor.noise_ut = 0.5;
  lodestone::RotationOptions options;
  options.samples = kRotationSamples;
  options.seed = seed;
  lodestone::Walk walk;
  walk.name = "shimmer rotation";
  walk.sensor_id = "shimmer";
  walk.samples = lodestone::synthetic_static(sensor, Eigen::Quaterniond::Identity(), options.field_world,
                                             kStillSamples, seed + 1);
  const double t_still = walk.samples.back().t + 1.0 / options.rate_hz;
  for (lodestone::RawSample s : lodestone::synthetic_rotation(sensor, options)) {
    s.t += t_still;
    walk.samples.push_back(s);
  }
  return walk;
}

// Points the default QSettings() at an INI file inside `dir` for the rest of the test program.
inline void useTemporarySettings(const QTemporaryDir& dir) {
  QCoreApplication::setOrganizationName(QStringLiteral("LodestoneTest"));
  QCoreApplication::setApplicationName(QStringLiteral("calibration"));
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
  QSettings().clear();
}

}  // namespace calib_test
