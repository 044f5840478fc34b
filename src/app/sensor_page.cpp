// SensorPage: assembles the connect panel, state, statistics, live view and diagnostics.
#include "sensor_page.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "diagnostics_interference_model.h"
#include "diagnostics_static_test_model.h"
#include "sample_source.h"
#include "sensor_connect_panel.h"
#include "sensor_diagnostics_panel.h"
#include "sensor_live_view.h"
#include "sensor_monitor_model.h"
#include "sensor_statistics_model.h"
#include "source_manager.h"
#include "source_uri.h"

namespace lodestone::app {

using sensors::SampleSource;

SensorPage::SensorPage(models::SourceManager* sources, QWidget* parent)
    : QWidget(parent),
      sources_(sources),
      monitor_(new models::SensorMonitorModel(sources, this)),
      stats_(new models::SensorStatisticsModel(monitor_, this)),
      static_(new models::DiagnosticsStaticTestModel(sources, this)),
      interference_(new models::DiagnosticsInterferenceModel(sources, this)) {
  setObjectName(QStringLiteral("sensorPage"));

  auto* connectBox = new QGroupBox(tr("Sensor"), this);
  connect_ = new SensorConnectPanel(connectBox);
  state_ = new QLabel(connectBox);
  state_->setObjectName(QStringLiteral("sensorState"));
  QFont big = state_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.25);
  state_->setFont(big);
  message_ = new QLabel(connectBox);
  message_->setObjectName(QStringLiteral("sensorMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* connectLayout = new QVBoxLayout(connectBox);
  connectLayout->addWidget(connect_);
  connectLayout->addWidget(state_);
  connectLayout->addWidget(message_);

  auto* statsBox = new QGroupBox(tr("Statistics"), this);
  statsView_ = new QTableView(statsBox);
  statsView_->setObjectName(QStringLiteral("sensorStatistics"));
  statsView_->setModel(stats_);
  statsView_->verticalHeader()->hide();
  statsView_->horizontalHeader()->hide();
  statsView_->setSelectionMode(QAbstractItemView::NoSelection);
  statsView_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  statsView_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  statsView_->verticalHeader()->setDefaultSectionSize(statsView_->fontMetrics().height() + 4);
  statsView_->setShowGrid(false);
  auto* statsLayout = new QVBoxLayout(statsBox);
  statsLayout->addWidget(statsView_);

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(connectBox);
  leftLayout->addWidget(statsBox, 1);
  left->setMinimumWidth(300);
  left->setMaximumWidth(380);

  auto* liveBox = new QGroupBox(tr("Live"), this);
  live_ = new SensorLiveView(monitor_, liveBox);
  auto* liveLayout = new QVBoxLayout(liveBox);
  liveLayout->addWidget(live_);
  auto* diagBox = new QGroupBox(tr("Diagnostics (paper, Sec. II-A)"), this);
  diagnostics_ = new SensorDiagnosticsPanel(static_, interference_, diagBox);
  auto* diagLayout = new QVBoxLayout(diagBox);
  diagLayout->addWidget(diagnostics_);
  auto* right = new QSplitter(Qt::Vertical, this);
  right->addWidget(liveBox);
  right->addWidget(diagBox);
  right->setStretchFactor(0, 3);
  right->setStretchFactor(1, 2);
  right->setChildrenCollapsible(false);

  auto* layout = new QHBoxLayout(this);
  layout->addWidget(left);
  layout->addWidget(right, 1);

  connect(connect_, &SensorConnectPanel::connectRequested, this, [this](const QString& uri) { connectUri(uri); });
  connect(connect_, &SensorConnectPanel::disconnectRequested, this, &SensorPage::disconnectSource);
  connect(connect_, &SensorConnectPanel::message, this, &SensorPage::showMessage);
  connect(sources_, &models::SourceManager::stateChanged, this, &SensorPage::updateState);
  connect(sources_, &models::SourceManager::sourceChanged, this, &SensorPage::updateState);
  connect(sources_, &models::SourceManager::errorOccurred, this, [this](const QString& m) { showMessage(m, true); });
  updateState();
}

bool SensorPage::connectUri(const QString& uri, QString* error) {
  QString why;
  const auto parsed = sensors::parseSourceUri(uri, &why);
  std::unique_ptr<SampleSource> source = parsed ? sensors::makeSource(*parsed, &why) : nullptr;
  if (!source) {
    showMessage(tr("Cannot open %1: %2").arg(uri, why), true);
    if (error) *error = why;
    return false;
  }
  showMessage(tr("Opening %1\u2026").arg(source->id()), false);
  sources_->setSource(std::move(source));
  sources_->start();
  if (sources_->state() == SampleSource::State::Streaming) showMessage(tr("Streaming from %1.").arg(sources_->sourceId()), false);
  return true;
}

void SensorPage::disconnectSource() {
  sources_->stop();
  sources_->setSource(nullptr);
  showMessage(tr("Disconnected."), false);
}

QString SensorPage::stateText() const { return state_->text(); }
QString SensorPage::messageText() const { return message_->text(); }

void SensorPage::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b03020") : QString());
}

void SensorPage::updateState() {
  const SampleSource::State s = sources_->state();
  const bool has = sources_->hasSource();
  QString colour = QStringLiteral("#606060");
  QString text = tr("No sensor connected");
  if (has) {
    switch (s) {
      case SampleSource::State::Streaming:
        text = tr("Streaming");
        colour = QStringLiteral("#00795a");
        break;
      case SampleSource::State::Connecting:
        text = tr("Connecting\u2026");
        colour = QStringLiteral("#a06000");
        break;
      case SampleSource::State::Disconnected:
        text = tr("Disconnected");
        break;
      case SampleSource::State::Error:
        text = tr("Error");
        colour = QStringLiteral("#b03020");
        break;
    }
    text = tr("%1 \u2014 %2").arg(text, sources_->sourceId());
  }
  state_->setText(text);
  state_->setStyleSheet(QStringLiteral("color: %1").arg(colour));
  // While a source exists (even reconnecting), the panel offers Disconnect.
  connect_->setConnected(has && s != SampleSource::State::Error);
  if (has && s == SampleSource::State::Streaming && message_->text().startsWith(tr("Opening")))
    showMessage(tr("Streaming from %1.").arg(sources_->sourceId()), false);
}

}  // namespace lodestone::app
