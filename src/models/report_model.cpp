// ReportModel: core report -> QTextDocument (src/report) -> PDF / CSV files.
#include "report_model.h"

#include <fstream>

#include <QTextDocument>

#include "project_model.h"
#include "report/report_csv.h"
#include "report_document.h"

namespace lodestone::models {

namespace {
QList<QPointF> steps(const lodestone::EvaluationResult& r) {
  QList<QPointF> pts;
  const std::vector<double> e = r.sorted_errors();
  pts << QPointF(0.0, 0.0);
  for (size_t i = 0; i < e.size(); ++i) {
    const double before = 100.0 * static_cast<double>(i) / static_cast<double>(e.size());
    pts << QPointF(e[i], before) << QPointF(e[i], 100.0 * static_cast<double>(i + 1) / static_cast<double>(e.size()));
  }
  return pts;
}
}  // namespace

ReportModel::ReportModel(ProjectModel* project, QObject* parent)
    : QObject(parent), project_(project), doc_(std::make_unique<QTextDocument>()) {
  connect(project_, &ProjectModel::projectChanged, this, &ReportModel::markOutdated);
  connect(project_, &ProjectModel::fingerprintsChanged, this, &ReportModel::markOutdated);
  connect(project_, &ProjectModel::walksChanged, this, &ReportModel::markOutdated);
}

ReportModel::~ReportModel() = default;

void ReportModel::markOutdated() {
  if (outdated_) return;
  outdated_ = true;
  emit outdatedChanged(true);
}

void ReportModel::setSigma(double ut) {
  if (!(ut > 0) || ut == settings_.sigma_ut) return;
  settings_.sigma_ut = ut;
  markOutdated();
}

void ReportModel::setProtocol(lodestone::Protocol p) {
  if (p == settings_.protocol) return;
  settings_.protocol = p;
  markOutdated();
}

void ReportModel::setEvery(double seconds) {
  if (seconds < 0 || seconds == settings_.route_every_s) return;
  settings_.route_every_s = seconds;
  markOutdated();
}

bool ReportModel::build() {
  error_.clear();
  try {
    report_ = lodestone::build_evaluation_report(project_->project(), settings_,
                                                 [this](size_t done, size_t total, const std::string& what) {
                                                   emit progress(static_cast<int>(done), static_cast<int>(total),
                                                                 QString::fromStdString(what));
                                                 });
  } catch (const std::exception& e) {
    report_.reset();
    doc_->clear();
    error_ = tr("No report: %1.").arg(QString::fromStdString(e.what()));
    emit built();
    return false;
  }
  report::build_report_document(*doc_, *report_, project_->project());
  outdated_ = false;
  emit outdatedChanged(false);
  emit built();
  return true;
}

std::vector<ReportModel::CdfRef> ReportModel::cdfRefs() const {
  std::vector<CdfRef> refs;
  if (!report_) return refs;
  for (size_t s = 0; s < report_->sites.size(); ++s) {
    const auto& site = report_->sites[s];
    refs.push_back({static_cast<int>(s), -1, false});
    if (site.table_x) refs.push_back({static_cast<int>(s), -1, true});
    for (size_t r = 0; r < site.routes.size(); ++r) refs.push_back({static_cast<int>(s), static_cast<int>(r), false});
  }
  return refs;
}

QStringList ReportModel::cdfNames() const {
  QStringList names;
  for (const CdfRef& ref : cdfRefs()) {
    const auto& site = report_->sites[static_cast<size_t>(ref.site)];
    const QString s = QString::fromStdString(site.name);
    if (ref.route >= 0)
      names << tr("%1, route %2 (Table XI)").arg(s, QString::fromStdString(site.routes[static_cast<size_t>(ref.route)].table.walk_name));
    else
      names << (ref.roomKnown ? tr("%1, room known (Table X)") : tr("%1, room unknown (Table IX)")).arg(s);
  }
  return names;
}

QList<QList<QPointF>> ReportModel::cdfCurves(int i, QStringList* names) const {
  QList<QList<QPointF>> curves;
  if (names) names->clear();
  const auto refs = cdfRefs();
  if (i < 0 || i >= static_cast<int>(refs.size())) return curves;
  const CdfRef& ref = refs[static_cast<size_t>(i)];
  const auto& site = report_->sites[static_cast<size_t>(ref.site)];
  auto add = [&](const std::optional<lodestone::EvaluationResult>& r, const QString& name) {
    curves << (r ? steps(*r) : QList<QPointF>());
    if (names) *names << name;
  };
  if (ref.route < 0) {
    const auto& t = ref.roomKnown ? *site.table_x : site.table_ix;
    for (auto set : lodestone::kAllComponentSets)
      add(t.columns[static_cast<size_t>(lodestone::component_set_index(set))], report::set_label(set, site.tilt));
  } else {
    const auto& rt = site.routes[static_cast<size_t>(ref.route)].table;
    for (bool room : {false, true})
      for (auto set : lodestone::kAllComponentSets) {
        const auto& c = (room ? rt.room_known : rt.global)[static_cast<size_t>(lodestone::component_set_index(set))];
        add(c.result, room ? tr("%1, room known").arg(report::set_label(set, site.tilt)) : report::set_label(set, site.tilt));
      }
  }
  return curves;
}

bool ReportModel::exportPdf(const QString& path, QString* error) const {
  if (!report_) {
    if (error) *error = tr("Build the report first.");
    return false;
  }
  return report::write_report_pdf(*report_, project_->project(), path, error);
}

bool ReportModel::exportCsv(const QString& path, const QString& cdfPath, QString* error) const {
  if (!report_) {
    if (error) *error = tr("Build the report first.");
    return false;
  }
  auto write = [&](const QString& p, void (*w)(std::ostream&, const lodestone::EvaluationReport&)) {
    std::ofstream out(p.toStdString(), std::ios::binary);
    if (out) w(out, *report_);
    if (!out) {
      if (error) *error = tr("Cannot write %1.").arg(p);
      return false;
    }
    return true;
  };
  if (!write(path, lodestone::write_report_csv)) return false;
  return cdfPath.isEmpty() || write(cdfPath, lodestone::write_report_cdf_csv);
}

}  // namespace lodestone::models
