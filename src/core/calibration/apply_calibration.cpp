// Correction of samples with a calibration (hard iron unless heading-only soft iron is asked for)
// and the conversion to and from the project's CalibrationRecord.
#include "calibration/apply_calibration.h"

#include "calibration/calibration_error.h"

namespace lodestone {

std::string_view correction_label(Correction c) {
  return c == Correction::HardIron ? "hard iron" : "hard + soft iron (heading only)";
}

Vec3 apply_calibration(const Calibration& calibration, const Vec3& raw, Correction correction) {
  const Vec3 centred = raw - calibration.offset;
  return correction == Correction::HeadingOnly ? Vec3(calibration.matrix * centred) : centred;
}

RawSample apply_calibration(const Calibration& calibration, RawSample sample, Correction correction) {
  sample.mag = apply_calibration(calibration, sample.mag, correction);
  return sample;
}

CalibrationRecord to_record(const Calibration& calibration, const QualityMetrics& quality, std::string sensor_id,
                            double date_unix_s, int sample_count) {
  CalibrationRecord r;
  r.sensor_id = std::move(sensor_id);
  r.model = has_soft_iron(calibration.model) ? "hard+soft" : "hard-iron";
  r.offset = calibration.offset;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.matrix[static_cast<std::size_t>(3 * i + j)] = calibration.matrix(i, j);
  r.field_strength_ut = calibration.field_ut;
  r.fit_error_pct = quality.fit_error_pct;
  r.date = date_unix_s;
  r.sample_count = sample_count;
  return r;
}

Calibration from_record(const CalibrationRecord& record) {
  Calibration c;
  if (record.model == "hard-iron") c.model = CalibrationModel::Sphere;
  else if (record.model == "hard+soft") c.model = CalibrationModel::Ellipsoid;
  else
    throw CalibrationError(CalibrationError::Code::BadModel,
                           "calibration record for '" + record.sensor_id + "': unknown model '" + record.model +
                               "' (expected hard-iron or hard+soft)");
  c.offset = record.offset;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c.matrix(i, j) = record.matrix[static_cast<std::size_t>(3 * i + j)];
  c.field_ut = record.field_strength_ut;
  if (!c.offset.allFinite() || !c.matrix.allFinite())
    throw CalibrationError(CalibrationError::Code::NonFinite,
                           "calibration record for '" + record.sensor_id + "' holds a non-finite offset or matrix");
  return c;
}

}  // namespace lodestone
