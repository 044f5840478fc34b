// LocalizeReadout: the Localize page's side panel: the estimate, the current reading beside the
// database at the best cell, the error to the truth, the off-map warning, the processing rate.
#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;

namespace lodestone::models {
class LiveLocalizationModel;
}

namespace lodestone::app {

class LocalizeReadout : public QWidget {
  Q_OBJECT

 public:
  explicit LocalizeReadout(models::LiveLocalizationModel* model, QWidget* parent = nullptr);

  const QTableWidget* comparisonTable() const { return table_; }
  QString warningText() const;   // empty when the reading fits the map
  QString errorText() const;     // the error-to-truth line as shown
  // The plan's symbols in one row with their meaning, for under the plan.
  static QWidget* symbolLegend(QWidget* parent);

 public slots:
  void refresh();  // snapshot -> labels; formatting only

 private:
  models::LiveLocalizationModel* model_;
  QLabel* position_;
  QLabel* bestCell_;
  QLabel* ellipse_;
  QLabel* database_;
  QTableWidget* table_;
  QLabel* error_;
  QLabel* meanError_;
  QLabel* fit_;
  QLabel* samples_;
  QLabel* rate_;
  QLabel* cost_;
};

}  // namespace lodestone::app
