// LiveLocalizationModel: localizes every sample of any SampleSource against the current site's
// fingerprints (Algorithm 1, core Localizer) and publishes a coalesced snapshot (<= 25 Hz) to views.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <QElapsedTimer>
#include <QImage>
#include <QList>
#include <QObject>
#include <QPointF>
#include <QPointer>
#include <QStringList>
#include <QTimer>

#include "component_choice.h"
#include "fingerprint/localizer.h"
#include "point_ring.h"
#include "posterior_image.h"
#include "sample_source.h"
#include "uncertainty_ellipse.h"

namespace lodestone::models {

class ProjectModel;
struct SiteMap;

// What the views draw; refreshed on updated(). Positions in site metres (y up), fields in uT.
struct LiveSnapshot {
  bool valid = false;                  // a sample was localized since reset()
  double time = 0.0;                   // of the last localized sample, s
  QPointF position;                    // estimate by method() (default: the weighted mean, eq. (8))
  QPointF mapPosition;                 // best fingerprint
  int mapIndex = -1;
  QString mapRoom;
  double covXX = 0, covXY = 0, covYY = 0;  // m^2, weighted covariance plus the within-cell spread
  UncertaintyEllipse ellipse;          // 95 %
  QList<int> kBest;                    // fingerprint indices, best first
  QList<QPointF> kBestPositions;
  lodestone::ComponentValues reading{};   // last localized sample (NaN where unavailable)
  lodestone::ComponentValues database{};  // the MAP fingerprint
  double bestLogLikelihood = 0.0;
  double worstDeviation = 0.0;         // max over used components of |reading - MAP| / sigma
  bool offMap = false;
  // The reading's F against the site's Gaussian-process map at the best match: (F - mean) / sd of a
  // new reading there (NaN without a map). outOfBand: |bandZ| above kBandZ, with the same
  // hysteresis as offMap: the readings have left the map's band (a changed room, a sensor offset).
  double bandZ = std::numeric_limits<double>::quiet_NaN();
  bool outOfBand = false;
  std::optional<QPointF> truth;        // the device's true position, when the source knows it
  double error = 0.0, meanError = 0.0; // m, valid when errorCount > 0
  qint64 errorCount = 0;
  qint64 samples = 0, rejected = 0;    // since reset(); rejected: no estimate (reason in lastError)
  QString lastError;
  double rateHz = 0.0;                 // from the sample timestamps
  double costMicros = 0.0;             // mean processing time per sample
};

class LiveLocalizationModel : public QObject {
  Q_OBJECT

 public:
  enum class Choice { Automatic, F, HZ, XYZ };
  Q_ENUM(Choice)
  using TruthFunction = std::function<std::optional<lodestone::Point2>(const lodestone::RawSample&)>;

  static constexpr double kOffMapSigmas = 4.0;    // per-component |deviation| of the best match
  static constexpr double kOffMapHoldS = 0.5;     // the rule must hold (or fail) this long
  static constexpr double kBandZ = 3.0;           // as lodestone-cli changes' default threshold
  static constexpr int kPublishIntervalMs = 40;   // 25 Hz, DESIGN "Decisions"
  static constexpr double kTrailSpacingS = 0.1;   // trail points at most 10 per second of samples

  explicit LiveLocalizationModel(ProjectModel* project, QObject* parent = nullptr);
  ~LiveLocalizationModel() override;

  // Borrows the source (nullptr detaches). Simulated and replayed sources bring their ground truth.
  void setSource(sensors::SampleSource* source);
  sensors::SampleSource* source() const { return source_; }
  void setTruthFunction(TruthFunction f) { truth_ = std::move(f); }

  Choice choice() const { return choice_; }
  void setChoice(Choice c);
  void setOrientationFixed(bool fixed, const QString& why = {});
  bool orientationFixed() const { return caps_.orientationFixed; }
  lodestone::ComponentSet activeSet() const { return active_.set; }
  QString activeLabel() const;        // "H, Z"
  QString componentReason() const;    // why automatic chose it, or "chosen by hand"
  double sigma() const { return params_.model.sigma_ut; }
  void setSigma(double ut);           // ignored unless > 0
  int room() const { return room_; }  // -1: any room
  void setRoom(int room);
  QStringList roomNames() const;
  // Weighted mean (paper, equation (8)), the best cell, or the mean of the k best.
  lodestone::EstimateMethod method() const { return params_.method; }
  void setMethod(lodestone::EstimateMethod m);
  int k() const { return params_.k; }
  void setK(int k);
  int trailCapacity() const { return trailCapacity_; }
  void setTrailCapacity(int n);
  static QString offMapRule();        // the warning's rule in words, for a tooltip
  static QString bandRule();

  const LiveSnapshot& snapshot() const { return snap_; }
  QList<QPointF> trail() const { return trail_.toList(); }  // oldest first
  QList<QPointF> truthTrail() const { return truthTrail_.toList(); }
  const QImage& posteriorImage() const { return image_; }
  QRectF posteriorRect() const { return posterior_.siteRect(); }
  static double posteriorLog10Min() { return -10.0; }
  static double posteriorLog10Max() { return 0.0; }
  // Normalised posterior of the last localized sample, per fingerprint (the database order).
  const std::vector<double>& weights() const;
  int fingerprintCount() const { return static_cast<int>(db_.size()); }
  double cellSize() const { return cell_; }
  QString databaseName() const { return siteName_; }

 public slots:
  void processSample(const lodestone::RawSample& sample);
  void reset();  // clears the estimate, trail and error statistics (not the settings)
  void flush();  // publishes now, without waiting for the coalescing timer

 signals:
  void updated();          // at most every kPublishIntervalMs
  void settingsChanged();  // components, reason, sigma, room, database

 private:
  void rebuildDatabase();
  void rebuildLocalizer();  // after a settings change; resets the statistics
  ComponentDecision decide() const;
  void updateDecision();
  // Hysteresis of a live warning: the state flips only after every sample of kOffMapHoldS (and at
  // least three) disagreed with it.
  struct Hold {
    std::optional<double> runStart;
    int runCount = 0;
    void reset() { runStart.reset(), runCount = 0; }
    void update(double t, bool condition, bool& state);
  };
  void schedule();
  void publish();

  ProjectModel* project_;
  QPointer<sensors::SampleSource> source_;
  TruthFunction truth_;
  lodestone::FingerprintDb db_;
  std::unique_ptr<lodestone::Localizer> localizer_;
  lodestone::LocalizerParams params_;
  PosteriorImage posterior_;
  QImage image_;
  QString siteName_;
  double cell_ = 1.0;
  Choice choice_ = Choice::Automatic;
  SourceCapabilities caps_;
  ComponentDecision active_;
  int room_ = -1;
  int trailCapacity_ = 300;  // 30 s at the trail spacing: older estimates only clutter
  PointRing trail_{trailCapacity_}, truthTrail_{trailCapacity_};
  double lastTrailT_ = 0.0;
  LiveSnapshot snap_;
  lodestone::Estimate estimate_;
  bool weightsValid_ = false;
  double errorSum_ = 0.0, firstT_ = 0.0;
  qint64 costNs_ = 0, costCount_ = 0;
  Hold offMapHold_, bandHold_;
  std::shared_ptr<const SiteMap> bandMap_;  // the site's map of F, or null
  QTimer publish_;
};

}  // namespace lodestone::models
