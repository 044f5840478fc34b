// A calibrator result as the project's CalibrationRecord (every metric, the model and why it was
// chosen, acceptance, which offset components are known) and back to the Calibration it stands for.
#pragma once

#include <string>

#include "calibration/apply_calibration.h"
#include "calibration/calibrator.h"
#include "survey/project.h"

namespace lodestone {

// The full record of `result` for `sensor_id`; `heading_only` is the user's consent to use the
// soft-iron matrix for compass headings (it is stored, never applied to localization data).
CalibrationRecord make_calibration_record(const CalibrationResult& result, std::string sensor_id,
                                          double date_unix_s, bool heading_only = false);

// The calibration a record stands for, with the exact model when the record carries its key and
// the known offset components. Throws CalibrationError like from_record() for a bad record.
Calibration record_calibration(const CalibrationRecord& record);

// How a stored calibration corrects later samples: hard iron always; soft iron only for heading
// use, and only when the record has a soft-iron matrix and the user allowed it.
Correction heading_correction(const CalibrationRecord& record);

}  // namespace lodestone
