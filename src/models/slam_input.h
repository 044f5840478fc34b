// What the SLAM page can run RatSLAM on, prepared in full before the run: a replayed walk with
// odometry from its v, w columns, pedestrian dead reckoning or ground truth plus noise (the CLI's
// --odometry options), or the demo robot run. Times, odometry, readings and truth per step.
#pragma once

#include <optional>
#include <vector>

#include <QString>

#include "motion/odometry.h"
#include "ratslam/ratslam_export.h"
#include "sim/robot_run.h"
#include "survey/walk.h"

namespace lodestone::models {

struct SlamInput {
  QString name;
  std::vector<double> t;
  lodestone::Odometry odometry;
  std::vector<lodestone::RawSample> samples;              // one per step
  std::vector<std::optional<lodestone::Point2>> truth;    // empty, or one per step
  lodestone::RunProvenance provenance;                     // view name filled in by the model
  bool hasTruth() const;
  std::size_t size() const { return t.size(); }
};

// The demo robot run (always has ground truth).
SlamInput robotRunInput(const lodestone::RobotRun& run);

// A walk with odometry from `source`. Columns reads v, w from `csvPath` (the walk's CSV file; an
// empty path is an error). Truth-noise keeps only the samples inside the ground-truth span (as
// the CLI does) and says so in the note. Returns nullopt and sets *error on failure.
std::optional<SlamInput> walkInput(const lodestone::Walk& walk, lodestone::OdometrySource source,
                                   const lodestone::OdometryParams& params, const QString& csvPath, QString* error);

// A walk CSV read from disk (the Kok-Solin layout is recognised). Without a source: wheel
// odometry when the file has v and w columns, else odometry from ground truth plus noise (as the
// CLI defaults). *usedSource (if given) says which was used.
std::optional<SlamInput> walkFileInput(const QString& csvPath, std::optional<lodestone::OdometrySource> source,
                                       const lodestone::OdometryParams& params, QString* error,
                                       lodestone::OdometrySource* usedSource = nullptr);

}  // namespace lodestone::models
