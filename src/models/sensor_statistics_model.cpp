// SensorStatisticsModel: SourceStatistics as rows.
#include "sensor_statistics_model.h"

#include <QBrush>
#include <QColor>
#include <QLocale>

#include "protocols/parse_stats.h"
#include "sensor_monitor_model.h"
#include "source_manager.h"

namespace lodestone::models {

namespace {
constexpr qint64 kMinUpdateMs = 250;
constexpr double kStaleS = 2.0;  // no sample for this long while streaming: say so
}  // namespace

SensorStatisticsModel::SensorStatisticsModel(SensorMonitorModel* monitor, QObject* parent)
    : QAbstractTableModel(parent), monitor_(monitor) {
  connect(monitor_, &SensorMonitorModel::refreshed, this, [this] {
    if (!since_update_.isValid() || since_update_.elapsed() >= kMinUpdateMs) update();
  });
  connect(monitor_->sources(), &SourceManager::stateChanged, this, &SensorStatisticsModel::update);
  connect(monitor_->sources(), &SourceManager::sourceChanged, this, &SensorStatisticsModel::update);
  update();
}

int SensorStatisticsModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(names_.size());
}

int SensorStatisticsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : 2; }

QVariant SensorStatisticsModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= names_.size() || index.column() > 1) return {};
  const int r = index.row();
  switch (role) {
    case Qt::DisplayRole: return index.column() == 0 ? names_[r] : values_[r];
    case Qt::TextAlignmentRole:
      return index.column() == 1 ? QVariant(int(Qt::AlignRight | Qt::AlignVCenter)) : QVariant(int(Qt::AlignLeft | Qt::AlignVCenter));
    case Qt::ForegroundRole:
      return warn_[r] ? QVariant(QBrush(QColor(0xb0, 0x30, 0x20))) : QVariant();
    default: return {};
  }
}

QVariant SensorStatisticsModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return section == 0 ? tr("Quantity") : section == 1 ? tr("Value") : QVariant();
}

QString SensorStatisticsModel::value(const QString& quantity) const {
  const qsizetype i = names_.indexOf(quantity);
  return i < 0 ? QString() : values_[i];
}

void SensorStatisticsModel::update() {
  since_update_.start();
  const SourceManager* sm = monitor_->sources();
  // Read from the source, not the monitor's copy, so update() is current whenever it is called.
  const auto st = sm->source() ? sm->source()->statistics() : sensors::SourceStatistics{};
  QStringList names, values;
  QList<bool> warn;
  auto row = [&](const QString& n, const QString& v, bool w = false) {
    names << n;
    values << v;
    warn << w;
  };
  using State = sensors::SampleSource::State;
  const State state = sm->state();
  row(tr("State"), sm->hasSource() ? sensors::SampleSource::stateName(state) : tr("No sensor"), state == State::Error);
  row(tr("Source"), sm->hasSource() ? sm->sourceId() : QStringLiteral("\u2014"));
  row(tr("Protocol"), st.protocol.isEmpty() ? QStringLiteral("\u2014") : st.protocol);
  row(tr("Samples"), QString::number(st.samples));
  row(tr("Rate (Hz)"), QLocale().toString(st.rate_hz, 'f', 1));
  const bool stale = state == State::Streaming && st.last_sample_age_s > kStaleS;
  row(tr("Last sample (s ago)"),
      st.last_sample_age_s < 0.0 ? QStringLiteral("\u2014") : QLocale().toString(st.last_sample_age_s, 'f', 1), stale);
  row(tr("Gaps"), QString::number(st.gaps), st.gaps > 0);
  row(tr("Dropped (estimated)"), QString::number(st.dropped), st.dropped > 0);
  if (st.bytes > 0) row(tr("Bytes received"), QString::number(st.bytes));
  if (st.reconnects > 0) row(tr("Reconnects"), QString::number(st.reconnects));
  parse_errors_ = st.parse_errors();
  row(tr("Parse errors"), QString::number(parse_errors_), parse_errors_ > 0);
  for (size_t i = 0; i < lodestone::kRejectReasonCount; ++i) {
    const auto reason = static_cast<lodestone::RejectReason>(i);
    if (const auto n = st.parse.count(reason); n > 0) {
      const std::string_view key = lodestone::reject_reason_name(reason);
      QString name = QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()));
      row(tr("  %1").arg(name.replace(QLatin1Char('_'), QLatin1Char(' '))), QString::number(n), true);
    }
  }
  if (st.parse.banner > 0) row(tr("Start-up lines skipped"), QString::number(st.parse.banner));

  if (names != names_) {
    beginResetModel();
    names_ = names;
    values_ = values;
    warn_ = warn;
    endResetModel();
  } else if (values != values_ || warn != warn_) {
    values_ = values;
    warn_ = warn;
    emit dataChanged(index(0, 1), index(static_cast<int>(names_.size()) - 1, 1));
  }
}

}  // namespace lodestone::models
