// SensorPage: the first step of the workflow: connect a magnetometer, see it stream,
// and check it as the paper's Sec. II-A does. Left: the connect panel, the state (always visible,
// coloured) with the last error in words, and the statistics (rate, gaps, parse errors by reason).
// Right: the live view (time series, current values, X'-Y' scatter) over the diagnostics
// (static and interference tests). The sensor it connects is the application's one SourceManager,
// which the calibration, survey and localize pages then borrow.
#pragma once

#include <QWidget>

class QLabel;
class QTableView;

namespace lodestone::models {
class DiagnosticsInterferenceModel;
class DiagnosticsStaticTestModel;
class SensorMonitorModel;
class SensorStatisticsModel;
class SourceManager;
}  // namespace lodestone::models

namespace lodestone::app {

class SensorConnectPanel;
class SensorDiagnosticsPanel;
class SensorLiveView;

class SensorPage : public QWidget {
  Q_OBJECT

 public:
  explicit SensorPage(models::SourceManager* sources, QWidget* parent = nullptr);

  // Opens the source a URI names (sensors/source_uri.h) as the active sensor and starts it. False
  // with the reason shown on the page (and in *error) when the URI or the device is bad; the
  // previous sensor is kept then.
  bool connectUri(const QString& uri, QString* error = nullptr);
  void disconnectSource();

  models::SourceManager* sources() const { return sources_; }
  models::SensorMonitorModel* monitor() const { return monitor_; }
  models::SensorStatisticsModel* statistics() const { return stats_; }
  models::DiagnosticsStaticTestModel* staticTest() const { return static_; }
  models::DiagnosticsInterferenceModel* interference() const { return interference_; }
  SensorConnectPanel* connectPanel() const { return connect_; }
  SensorLiveView* liveView() const { return live_; }
  SensorDiagnosticsPanel* diagnostics() const { return diagnostics_; }
  QString stateText() const;
  QString messageText() const;

 private:
  void updateState();
  void showMessage(const QString& text, bool error);

  models::SourceManager* sources_;
  models::SensorMonitorModel* monitor_;
  models::SensorStatisticsModel* stats_;
  models::DiagnosticsStaticTestModel* static_;
  models::DiagnosticsInterferenceModel* interference_;
  SensorConnectPanel* connect_;
  SensorLiveView* live_;
  SensorDiagnosticsPanel* diagnostics_;
  QLabel* state_;
  QLabel* message_;
  QTableView* statsView_;
};

}  // namespace lodestone::app
