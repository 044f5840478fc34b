// Conversions between CalibrationResult, CalibrationRecord and Calibration.
#include "calibration/calibration_record.h"

namespace lodestone {

CalibrationRecord make_calibration_record(const CalibrationResult& result, std::string sensor_id,
                                          double date_unix_s, bool heading_only) {
  CalibrationRecord r = to_record(result.calibration, result.quality, std::move(sensor_id), date_unix_s,
                                  static_cast<int>(result.samples));
  r.model_key = std::string(model_key(result.calibration.model));
  r.model_reason = result.reason;
  r.gaps_pct = result.quality.gaps_pct;
  r.variance_pct = result.quality.variance_pct;
  r.wobble_pct = result.quality.wobble_pct;
  r.residual_rms_ut = result.quality.residual_rms_ut;
  r.accepted = result.accepted;
  r.offset_known = result.calibration.offset_known;
  r.soft_iron_heading_only = heading_only && has_soft_iron(result.calibration.model);
  return r;
}

Calibration record_calibration(const CalibrationRecord& record) {
  Calibration c = from_record(record);
  if (const auto m = model_from_key(record.model_key)) {
    // The key is only trusted when it agrees with the coarse model string.
    if (has_soft_iron(*m) == has_soft_iron(c.model)) c.model = *m;
  }
  c.offset_known = record.offset_known;
  return c;
}

Correction heading_correction(const CalibrationRecord& record) {
  return record.soft_iron_heading_only && record.model == "hard+soft" ? Correction::HeadingOnly
                                                                      : Correction::HardIron;
}

}  // namespace lodestone
