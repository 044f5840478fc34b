// Preparing SLAM inputs: the core odometry functions on a walk or the robot run; failures become
// messages for the page instead of exceptions.
#include "slam_input.h"

#include <exception>

#include <QCoreApplication>
#include <QFileInfo>

#include "io/csv_reader.h"
#include "io/walk_csv.h"

namespace lodestone::models {

namespace {

QString tr(const char* s) {
  return QCoreApplication::translate("lodestone::models", s);
}

// Ground-truth-derived odometry needs truth at every step: keep the span that has it (recordings
// often start before the first and end after the last waypoint). nullopt for a gap inside it.
std::optional<Walk> trimmedToTruth(const Walk& w, std::size_t* dropped) {
  std::size_t first = 0, last = w.samples.size();
  while (first < last && !w.position_of_sample(first)) ++first;
  while (last > first && !w.position_of_sample(last - 1)) --last;
  if (first == last) return std::nullopt;
  Walk out = w;
  out.samples.assign(w.samples.begin() + std::ptrdiff_t(first), w.samples.begin() + std::ptrdiff_t(last));
  out.rooms.clear();
  out.poses.clear();
  for (std::size_t i = first; i < last; ++i) {
    const auto p = w.position_of_sample(i);
    if (!p) return std::nullopt;
    out.poses.push_back(*p);
  }
  *dropped = w.samples.size() - (last - first);
  return out;
}

}  // namespace

bool SlamInput::hasTruth() const {
  if (truth.size() != t.size() || t.empty()) return false;
  for (const auto& p : truth)
    if (!p) return false;
  return true;
}

SlamInput robotRunInput(const RobotRun& run) {
  SlamInput in;
  in.name = QString::fromStdString(run.name);
  in.t = run.t;
  in.odometry = run.odometry;
  in.samples = run.samples;
  for (const Pose2& p : run.truth) in.truth.push_back(Point2{p.x, p.y});
  in.provenance = {run.name, "columns", run.odometry.note, {}};
  return in;
}

std::optional<SlamInput> walkInput(const Walk& walkIn, OdometrySource source, const OdometryParams& params,
                                   const QString& csvPath, QString* error) {
  auto fail = [&](const QString& why) -> std::optional<SlamInput> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (walkIn.samples.size() < 2) return fail(tr("The walk '%1' has fewer than two samples.").arg(QString::fromStdString(walkIn.name)));
  Walk walk = walkIn;
  SlamInput in;
  try {
    switch (source) {
      case OdometrySource::TruthNoise: {
        std::size_t dropped = 0;
        auto trimmed = trimmedToTruth(walk, &dropped);
        if (!trimmed)
          return fail(tr("Odometry from ground truth needs a position for every sample; '%1' has none or a gap.")
                          .arg(QString::fromStdString(walk.name)));
        walk = std::move(*trimmed);
        in.odometry = truth_noise_odometry(walk, params);
        if (dropped) in.odometry.note += "; " + std::to_string(dropped) + " samples outside the ground-truth span dropped";
        break;
      }
      case OdometrySource::Pdr: in.odometry = pdr_odometry(walk, params); break;
      case OdometrySource::Columns:
        if (csvPath.isEmpty())
          return fail(tr("Wheel odometry reads the v and w columns of a walk CSV; open the walk from its CSV file."));
        in.odometry = column_odometry(csvPath.toStdString(), walk);
        break;
    }
  } catch (const std::exception& e) {
    return fail(tr("No odometry for '%1': %2").arg(QString::fromStdString(walk.name), QString::fromUtf8(e.what())));
  }
  in.name = QString::fromStdString(walk.name);
  for (const auto& s : walk.samples) in.t.push_back(s.t);
  for (std::size_t i = 0; i < walk.samples.size(); ++i) in.truth.push_back(walk.position_of_sample(i));
  in.samples = std::move(walk.samples);
  in.provenance = {walkIn.name, std::string(odometry_source_key(source)), in.odometry.note, {}};
  return in;
}

std::optional<SlamInput> walkFileInput(const QString& csvPath, std::optional<OdometrySource> source,
                                       const OdometryParams& params, QString* error, OdometrySource* usedSource) {
  Walk walk;
  OdometrySource chosen = OdometrySource::TruthNoise;
  try {
    walk = read_walk_csv(csvPath.toStdString());
    if (source) {
      chosen = *source;
    } else {
      const CsvTable table = read_csv(csvPath.toStdString());
      if (table.has_column("v") && table.has_column("w")) chosen = OdometrySource::Columns;
    }
  } catch (const std::exception& e) {
    if (error) *error = tr("Cannot read the walk %1: %2").arg(csvPath, QString::fromUtf8(e.what()));
    return std::nullopt;
  }
  if (walk.name.empty()) walk.name = QFileInfo(csvPath).completeBaseName().toStdString();
  if (usedSource) *usedSource = chosen;
  return walkInput(walk, chosen, params, csvPath, error);
}

}  // namespace lodestone::models
