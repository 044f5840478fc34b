// EvaluationModel: the paper's Tables IX (room unknown) and X (room known) for the current site:
// rows mean, median, 90th percentile, min, max, < 1 m and room-correct percentages; one column per
// component set (F, HZ, XYZ). Recomputes with core evaluate_fingerprints when a setting changes.
#pragma once

#include <array>
#include <optional>

#include <QAbstractTableModel>
#include <QList>
#include <QPointF>
#include <QTimer>

#include "fingerprint/evaluation.h"

namespace lodestone::models {

class ProjectModel;

class EvaluationModel : public QAbstractTableModel {
  Q_OBJECT
  Q_PROPERTY(Protocol protocol READ protocol WRITE setProtocol NOTIFY settingsChanged)
  Q_PROPERTY(bool roomKnown READ roomKnown WRITE setRoomKnown NOTIFY settingsChanged)
  Q_PROPERTY(double sigma READ sigma WRITE setSigma NOTIFY settingsChanged)

 public:
  enum Row { Mean, Median, P90, Min, Max, Within1m, RoomCorrect, RowCount };
  Q_ENUM(Row)
  // Whether a test fingerprint stays in the database it is located against. Leave-one-out is the
  // honest default; include-self reproduces the paper's protocol (seed/README.md).
  enum class Protocol { LeaveOneOut, IncludeSelf };
  Q_ENUM(Protocol)
  enum Role { RawValueRole = Qt::UserRole + 1 };  // double, NaN when not available

  explicit EvaluationModel(ProjectModel* project, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  Protocol protocol() const { return protocol_; }
  void setProtocol(Protocol p);
  bool roomKnown() const { return roomKnown_; }
  void setRoomKnown(bool on);  // only takes effect when roomsAvailable()
  double sigma() const { return sigma_; }
  void setSigma(double ut);    // ignored unless > 0
  bool roomsAvailable() const { return roomsAvailable_; }

  static lodestone::ComponentSet componentSet(int column);  // F, HZ, XYZ
  QString columnLabel(int column) const;                     // "F", "H, Z", "X', Y', Z'"
  // The full result of a column, or nullptr when it could not be computed (errorString()).
  const lodestone::EvaluationResult* result(int column) const;
  // Empirical CDF of a column's errors as a step curve: (error [m], share of test positions [%]).
  QList<QPointF> cdf(int column) const;
  QString errorString() const { return error_; }

  // Runs the evaluation now (setters schedule it on a short coalescing timer instead).
  void recompute();

 signals:
  void settingsChanged();
  void resultsChanged();

 private:
  void scheduleRecompute();

  ProjectModel* project_;
  Protocol protocol_ = Protocol::LeaveOneOut;
  bool roomKnown_ = false;
  double sigma_ = 2.0;  // paper, Sec. III-A
  bool roomsAvailable_ = false;
  bool tilt_ = false;
  std::array<std::optional<lodestone::EvaluationResult>, 3> results_;
  QString error_;
  QTimer debounce_;
};

}  // namespace lodestone::models
