// Applying a calibration to later samples, and converting to and from the project's record.
// Soft-iron correction is "heading only": localization needs the building's soft-iron distortions.
#pragma once

#include <string>
#include <string_view>

#include "calibration/calibration.h"
#include "calibration/quality_metrics.h"
#include "field/raw_sample.h"
#include "survey/project.h"

namespace lodestone {

enum class Correction {
  // raw - V. The default for survey and localization data: the paper (Sec. II-A2 and V) removes only
  // the sensor's own hard iron, because the soft iron of the building is the fingerprint.
  HardIron,
  // matrix * (raw - V): also removes soft iron, which a compass heading needs. Never mix such data
  // with hard-iron-only fingerprints.
  HeadingOnly,
};
std::string_view correction_label(Correction c);  // "hard iron", "hard + soft iron (heading only)"

Vec3 apply_calibration(const Calibration& calibration, const Vec3& raw, Correction correction = Correction::HardIron);
// The magnetometer of `sample` corrected; the other sensors pass through unchanged.
RawSample apply_calibration(const Calibration& calibration, RawSample sample,
                            Correction correction = Correction::HardIron);

// model "hard-iron" for circle and sphere fits, "hard+soft" for the ellipsoids (the record cannot
// tell a circle from a sphere, nor an axis-aligned ellipsoid from a full one).
CalibrationRecord to_record(const Calibration& calibration, const QualityMetrics& quality, std::string sensor_id,
                            double date_unix_s, int sample_count);
// Throws CalibrationError BadModel for a model string other than "hard-iron" or "hard+soft".
Calibration from_record(const CalibrationRecord& record);

}  // namespace lodestone
