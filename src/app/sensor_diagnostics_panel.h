// SensorDiagnosticsPanel: the Sensor page's diagnostics as the paper's Sec. II-A: a static test
// (N samples, mean and standard deviation per component) with save, load-as-reference and Table V's
// comparison, and an interference test (baseline, threshold, hysteresis, events, Table VI's range).
// A view over DiagnosticsStaticTestModel and DiagnosticsInterferenceModel.
#pragma once

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableView;
class QTabWidget;

namespace lodestone::models {
class DiagnosticsInterferenceModel;
class DiagnosticsStaticTestModel;
}  // namespace lodestone::models

namespace lodestone::app {

class SensorDiagnosticsPanel : public QWidget {
  Q_OBJECT

 public:
  SensorDiagnosticsPanel(models::DiagnosticsStaticTestModel* staticTest,
                         models::DiagnosticsInterferenceModel* interference, QWidget* parent = nullptr);

  // Actions the buttons run; public so tests (and a file dialog-free flow) can drive them.
  bool startStaticTest();
  bool saveStaticResult(const QString& path);
  bool loadStaticReference(const QString& path);
  bool startInterferenceTest();
  void setStaticSamples(int n);
  QString message() const;  // the last status or error line shown under the tabs

 private:
  QWidget* buildStaticTab();
  QWidget* buildInterferenceTab();
  void updateStatic();
  void updateInterference();
  void updateRange();
  void showMessage(const QString& text, bool error);

  models::DiagnosticsStaticTestModel* static_;
  models::DiagnosticsInterferenceModel* interference_;
  QTabWidget* tabs_ = nullptr;
  QLabel* message_ = nullptr;
  // Static test.
  QSpinBox* samples_ = nullptr;
  QLineEdit* label_ = nullptr;
  QPushButton* staticStart_ = nullptr;
  QPushButton* staticCancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QTableView* staticTable_ = nullptr;
  QLabel* reference_ = nullptr;
  QPushButton* useAsRef_ = nullptr;
  QPushButton* loadRef_ = nullptr;
  QPushButton* clearRef_ = nullptr;
  QPushButton* save_ = nullptr;
  // Interference test.
  QSpinBox* baseline_ = nullptr;
  QDoubleSpinBox* threshold_ = nullptr;
  QDoubleSpinBox* hysteresis_ = nullptr;
  QComboBox* measure_ = nullptr;
  QPushButton* intStart_ = nullptr;
  QPushButton* intStop_ = nullptr;
  QPushButton* intSave_ = nullptr;
  QLabel* phase_ = nullptr;
  QLabel* deviation_ = nullptr;
  QTableView* events_ = nullptr;
  QDoubleSpinBox* speed_ = nullptr;
  QDoubleSpinBox* contact_ = nullptr;
  QLabel* range_ = nullptr;
};

}  // namespace lodestone::app
