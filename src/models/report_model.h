// ReportModel: the evaluation report of the whole project (core report/evaluation_report: Tables
// IX and X per site, Table XI per walk, the route profiles) under chosen settings, its rendered
// QTextDocument (src/report, the same document the PDF prints) and its exports as PDF and CSV.
// The error CDFs are offered per figure for a Qt Charts view.
#pragma once

#include <memory>
#include <optional>

#include <QList>
#include <QObject>
#include <QPointF>
#include <QStringList>

#include "report/evaluation_report.h"

class QTextDocument;

namespace lodestone::models {

class ProjectModel;

class ReportModel : public QObject {
  Q_OBJECT

 public:
  explicit ReportModel(ProjectModel* project, QObject* parent = nullptr);
  ~ReportModel() override;

  const lodestone::ReportSettings& settings() const { return settings_; }
  void setSigma(double ut);                   // ignored unless > 0
  void setProtocol(lodestone::Protocol p);
  void setEvery(double seconds);              // ignored when negative
  // True when the project or a setting changed since the last build().
  bool outdated() const { return outdated_; }

  // Computes the report and its document; progress() is emitted per evaluation. Returns false with
  // errorString() when the project has nothing to report.
  bool build();
  const lodestone::EvaluationReport* report() const { return report_ ? &*report_ : nullptr; }
  QTextDocument* document() const { return doc_.get(); }
  QString errorString() const { return error_; }

  // One entry per CDF figure of the report ("House, Table IX", "House, Demo walk 1 (Table XI)").
  QStringList cdfNames() const;
  // The curves of figure i as (error [m], share [%]) steps, with their legend names.
  QList<QList<QPointF>> cdfCurves(int i, QStringList* names) const;

  bool exportPdf(const QString& path, QString* error) const;
  // The tables (one row per column) to path; the CDFs in long form to cdfPath when not empty.
  bool exportCsv(const QString& path, const QString& cdfPath, QString* error) const;

 signals:
  void progress(int done, int total, const QString& what);
  void built();
  void outdatedChanged(bool outdated);

 private:
  struct CdfRef {
    int site;
    int route;      // -1: a feasibility table
    bool roomKnown; // for feasibility tables
  };
  void markOutdated();
  std::vector<CdfRef> cdfRefs() const;

  ProjectModel* project_;
  lodestone::ReportSettings settings_;
  std::optional<lodestone::EvaluationReport> report_;
  std::unique_ptr<QTextDocument> doc_;
  QString error_;
  bool outdated_ = true;
};

}  // namespace lodestone::models
