// DiagnosticsStaticTestModel: the static test driven by the shared sensor.
#include "diagnostics_static_test_model.h"

#include <cmath>
#include <exception>
#include <filesystem>

#include <QDateTime>
#include <QFileInfo>
#include <QLocale>

#include "component_names.h"
#include "diagnostics/static_test_json.h"
#include "source_manager.h"

namespace lodestone::models {

using lodestone::Component;
namespace diag = lodestone::diagnostics;

namespace {

QString number(double v, int decimals) {
  return std::isfinite(v) ? QLocale().toString(v, 'f', decimals) : QStringLiteral("\u2014");
}

std::filesystem::path toPath(const QString& p) { return std::filesystem::path(p.toStdU16String()); }

}  // namespace

DiagnosticsStaticTestModel::DiagnosticsStaticTestModel(SourceManager* sources, QObject* parent)
    : QAbstractTableModel(parent), sources_(sources) {
  connect(sources_, &SourceManager::sampleReceived, this, &DiagnosticsStaticTestModel::onSample);
  connect(sources_, &SourceManager::sourceChanged, this, [this] {
    if (!running_) return;
    running_ = false;
    emit failed(tr("The sensor was changed during the static test; the test was stopped after %1 samples.")
                    .arg(done()));
  });
  connect(sources_, &SourceManager::stateChanged, this, [this](sensors::SampleSource::State s) {
    if (!running_ || s != sensors::SampleSource::State::Error) return;
    running_ = false;
    emit failed(tr("The sensor failed during the static test; the test was stopped after %1 samples.").arg(done()));
  });
}

int DiagnosticsStaticTestModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int DiagnosticsStaticTestModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant DiagnosticsStaticTestModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rows_.size() || index.column() >= ColumnCount) return {};
  const Component c = rows_[index.row()];
  if (role == Qt::TextAlignmentRole)
    return index.column() == ComponentCol ? QVariant(int(Qt::AlignLeft | Qt::AlignVCenter))
                                          : QVariant(int(Qt::AlignRight | Qt::AlignVCenter));
  if (role == Qt::ToolTipRole && index.column() == ComponentCol) return componentDescription(c);
  if (role == Qt::ToolTipRole && index.column() == ShiftCol) {
    const diag::ComponentComparison* cmp = comparison_.find(c);
    if (cmp && std::isfinite(cmp->z))
      return tr("%1 standard errors: above about 3 the shift is more than sensor noise.")
          .arg(QLocale().toString(cmp->z, 'f', 1));
    return {};
  }
  if (role != Qt::DisplayRole) return {};
  const diag::ComponentSummary* run = has_result_ && result_[c].valid() ? &result_[c] : nullptr;
  const diag::ComponentSummary* ref = reference_ && (*reference_)[c].valid() ? &(*reference_)[c] : nullptr;
  const diag::ComponentComparison* cmp = comparison_.find(c);
  switch (index.column()) {
    case ComponentCol: return componentLabel(c);
    case MeanCol: return run ? number(run->mean_ut, 2) : QString();
    case SdCol: return run ? number(run->sd_ut, 2) : QString();
    case RefMeanCol: return ref ? number(ref->mean_ut, 2) : QString();
    case RefSdCol: return ref ? number(ref->sd_ut, 2) : QString();
    case MeanRatioCol: return cmp ? number(cmp->mean_ratio_pct, 2) : QString();
    case SdRatioCol: return cmp ? number(cmp->sd_ratio_pct, 2) : QString();
    case ShiftCol: return cmp ? number(cmp->mean_diff_ut, 2) : QString();
    default: return {};
  }
}

QVariant DiagnosticsStaticTestModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole && (section == MeanRatioCol || section == SdRatioCol))
    return tr("As the paper's Table V: reference \u00f7 this run \u00d7 100 %; 100 % means equal.");
  if (role != Qt::DisplayRole) return {};
  const QString u = fieldUnit();
  switch (section) {
    case ComponentCol: return tr("Component");
    case MeanCol: return tr("\u03bc (%1)").arg(u);
    case SdCol: return tr("\u03c3 (%1)").arg(u);
    case RefMeanCol: return tr("Ref. \u03bc (%1)").arg(u);
    case RefSdCol: return tr("Ref. \u03c3 (%1)").arg(u);
    case MeanRatioCol: return tr("\u0394\u03bc (%)");
    case SdRatioCol: return tr("\u0394\u03c3 (%)");
    case ShiftCol: return tr("Shift (%1)").arg(u);
    default: return {};
  }
}

quint64 DiagnosticsStaticTestModel::parseErrorsNow() const {
  const auto* src = sources_->source();
  return src ? src->statistics().parse_errors() : 0;
}

bool DiagnosticsStaticTestModel::start(int samples, const QString& label, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (samples < 2) return fail(tr("A static test needs at least 2 samples."));
  if (!sources_->hasSource() || sources_->state() != sensors::SampleSource::State::Streaming)
    return fail(tr("Connect a sensor first: the static test reads the streaming sensor."));
  test_ = diag::StaticTest(static_cast<size_t>(samples));
  label_ = label;
  parse_errors_at_start_ = parseErrorsNow();
  running_ = true;
  has_result_ = true;
  last_percent_ = -1;
  publish();
  emit progressChanged(0, samples);
  return true;
}

void DiagnosticsStaticTestModel::cancel() {
  if (!running_) return;
  running_ = false;
  emit failed(tr("Static test cancelled after %1 samples.").arg(done()));
}

void DiagnosticsStaticTestModel::onSample(const lodestone::RawSample& s) {
  if (!running_) return;
  test_.add(s);
  const int percent = static_cast<int>(test_.progress() * 100.0);
  const bool complete = test_.complete();
  if (percent == last_percent_ && !complete) return;  // the table refreshes 100 times a test at most
  last_percent_ = percent;
  if (complete) running_ = false;
  publish();
  emit progressChanged(done(), target());
  if (complete) emit finished();
}

void DiagnosticsStaticTestModel::publish() {
  if (has_result_) {
    result_ = test_.result();
    result_.label = label_.toStdString();
    result_.source_id = sources_->sourceId().toStdString();
    result_.created_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    const quint64 now = parseErrorsNow();
    result_.parse_errors = now >= parse_errors_at_start_ ? now - parse_errors_at_start_ : now;
  }
  comparison_ = has_result_ && reference_ ? diag::compare_static_tests(*reference_, result_) : diag::StaticComparison{};
  QList<Component> rows;
  for (Component c : {Component::Xs, Component::Ys, Component::Zs, Component::F, Component::Hs, Component::V,
                      Component::H}) {
    const bool inRun = has_result_ && result_[c].valid();
    const bool inRef = reference_ && (*reference_)[c].valid();
    // Before the first reading the run has no rows yet: show the components it will have.
    const bool pending = has_result_ && result_.samples == 0 && c <= Component::Hs;
    if (inRun || inRef || pending) rows << c;
  }
  if (rows != rows_) {
    beginResetModel();
    rows_ = rows;
    endResetModel();
  } else if (!rows_.isEmpty()) {
    emit dataChanged(index(0, 0), index(static_cast<int>(rows_.size()) - 1, ColumnCount - 1));
  }
}

bool DiagnosticsStaticTestModel::useResultAsReference() {
  if (!has_result_ || running_ || result_.samples == 0) return false;
  setReference(result_, result_.label.empty() ? tr("previous run") : QString::fromStdString(result_.label));
  return true;
}

void DiagnosticsStaticTestModel::setReference(const diag::StaticTestResult& r, const QString& name) {
  reference_ = r;
  reference_name_ = name;
  publish();
  emit referenceChanged();
}

void DiagnosticsStaticTestModel::clearReference() {
  reference_.reset();
  reference_name_.clear();
  publish();
  emit referenceChanged();
}

bool DiagnosticsStaticTestModel::saveResult(const QString& path, QString* error) const {
  if (!has_result_ || result_.samples == 0) {
    if (error) *error = tr("There is no static test result to save yet.");
    return false;
  }
  try {
    diag::save_static_test(toPath(path), result_);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

bool DiagnosticsStaticTestModel::loadReference(const QString& path, QString* error) {
  try {
    diag::StaticTestResult r = diag::load_static_test(toPath(path));
    const QString name = r.label.empty() ? QFileInfo(path).fileName() : QString::fromStdString(r.label);
    setReference(r, name);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace lodestone::models
