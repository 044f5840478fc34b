// The Routes and Report pages in the main window on the demo project, offscreen: Table XI shows
// core's numbers, the true and estimated routes are drawn where the model says, the Figure 15 chart
// holds the route profile; the report document carries core's Table IX numbers and exports PDF and
// CSV. Both pages are grabbed to PNG for a human look.
#include <QComboBox>
#include <QDir>
#include <QGraphicsPathItem>
#include <QPainterPath>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTextDocument>
#include <QtCharts/QLineSeries>
#include <QtTest>

#include "error_cdf_chart.h"
#include "fingerprint/evaluation.h"
#include "floor_plan_view.h"
#include "main_window.h"
#include "project_model.h"
#include "report_model.h"
#include "report_page.h"
#include "route_model.h"
#include "routes_page.h"

using namespace lodestone;
using app::FloorPlanView;

namespace {
bool near(const QPointF& a, const QPointF& b) { return QLineF(a, b).length() <= 1e-9; }

// The polyline a QPainterPath keeps of site points: scene coordinates, consecutive repeats dropped
// (lineTo the current point adds no element; an estimate can stay on one cell).
QList<QPointF> drawn(const std::vector<Point2>& site) {
  QList<QPointF> out;
  for (const Point2& p : site) {
    const QPointF s = FloorPlanView::toScene(QPointF(p.x, p.y));
    if (out.isEmpty() || out.last() != s) out << s;
  }
  return out;
}

void expectPath(const QPainterPath& path, const std::vector<Point2>& site) {
  const QList<QPointF> want = drawn(site);
  QCOMPARE(path.elementCount(), static_cast<int>(want.size()));
  for (int i = 0; i < path.elementCount(); ++i) QVERIFY2(near(path.elementAt(i), want[i]), qPrintable(QString::number(i)));
}
}  // namespace

class TestRoutesReportPages : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    project_.loadDemo();
    window_ = std::make_unique<app::MainWindow>(&project_);
    window_->resize(1400, 860);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
    routes_ = window_->findChild<app::RoutesPage*>();
    report_ = window_->findChild<app::ReportPage*>();
    QVERIFY(routes_ && report_);
  }

  void routesPageShowsTableXiAndTheRoutes() {
    window_->showPage(routes_);
    QTest::qWait(50);
    models::RouteModel* m = routes_->model();
    const SiteData* sd = project_.currentSite();
    QVERIFY(sd && !sd->walks.empty());
    QCOMPARE(m->walkIndex(), 0);
    // Table XI's global X'Y'Z' mean is core's evaluate_route of the first walk.
    const FingerprintDb db(sd->fingerprints, sd->site);
    LocalizerParams p;
    p.model.components = ComponentSet::XYZ;
    const EvaluationResult direct = evaluate_route(db, p, sd->walks[0], sd->site, {});
    const QString shown = routes_->table()->model()->index(models::RouteModel::Mean, 2).data().toString();
    QCOMPARE(shown, QString::number(direct.summary.mean_m, 'f', 2));
    QCOMPARE(routes_->table()->model()->index(models::RouteModel::RoomCorrect, 5).data().toString(), routeTr("N/A"));
    // The map shows the global column with most components, point by point.
    QCOMPARE(routes_->shownColumn(), 2);
    const QPainterPath truth = routes_->truthItem()->path();
    expectPath(truth, direct.truth);
    expectPath(routes_->estimateItem()->path(), direct.estimates);
    QVERIFY(truth.elementCount() > 100);
    // The routes lie inside the visible viewport.
    QVERIFY(routes_->view()->viewport()->rect().contains(routes_->view()->mapFromScene(truth.elementAt(0))));
    // Room known: the map follows the chosen column.
    routes_->showColumn(5);
    expectPath(routes_->estimateItem()->path(), m->result(5)->estimates);
    routes_->showColumn(2);
    // Figure 15: one chart point per matched route point, and the correlation in the label.
    routes_->showComponent(static_cast<int>(Component::F));
    QCOMPARE(routes_->routeSeries()->count(), m->profilePoints());
    QCOMPARE(routes_->fingerprintSeries()->count(), m->profilePoints());
    QVERIFY(m->profilePoints() > 20);
    QVERIFY(m->correlation(Component::F).has_value());
    QVERIFY2(routes_->correlationText().contains(QString::number(*m->correlation(Component::F), 'f', 2)),
             qPrintable(routes_->correlationText()));
    qInfo("demo route 1: X'Y'Z' global mean %.2f m; correlation F %.2f, mean X'Y'Z' %.2f", direct.summary.mean_m,
          *m->correlation(Component::F), m->meanXyzCorrelation().value_or(-2));
    // F along the route follows the map (same synthetic field, 0.5 uT noise).
    QVERIFY(*m->correlation(Component::F) > 0.8);
    grab(routes_, "routes.png");
    routes_->showComponent(static_cast<int>(Component::Xs));
    QVERIFY(routes_->routeSeries()->count() > 20);
  }

  void anotherWalkRecomputes() {
    models::RouteModel* m = routes_->model();
    const SiteData* sd = project_.currentSite();
    if (sd->walks.size() < 2) QSKIP("the demo has one walk");
    auto* combo = routes_->findChild<QComboBox*>(QStringLiteral("routeWalk"));
    QVERIFY(combo);
    combo->setCurrentIndex(1);
    QCOMPARE(m->walkIndex(), 1);
    const FingerprintDb db(sd->fingerprints, sd->site);
    LocalizerParams p;
    p.model.components = ComponentSet::F;
    const EvaluationResult direct = evaluate_route(db, p, sd->walks[1], sd->site, {});
    QCOMPARE(m->result(0)->summary.n, direct.summary.n);
    expectPath(routes_->truthItem()->path(), m->result(2)->truth);
    combo->setCurrentIndex(0);
  }

  void reportPageShowsAndExportsTheReport() {
    window_->showPage(report_);  // builds on first show
    QTest::qWait(50);
    const models::ReportModel* m = report_->model();
    QVERIFY2(m->report(), qPrintable(m->errorString()));
    const QString text = report_->browser()->document()->toPlainText();
    QVERIFY(text.contains(QStringLiteral("Table IX. House")));
    QVERIFY(text.contains(QStringLiteral("Table X. House")));
    QVERIFY(text.contains(QStringLiteral("Table XI. Route estimation, route Demo walk 1")));
    const SiteData* sd = project_.currentSite();
    const FingerprintDb db(sd->fingerprints, sd->site);
    LocalizerParams p;
    p.model.components = ComponentSet::XYZ;
    const auto ix = evaluate_fingerprints(db, p, Protocol::LeaveOneOut, false);
    QVERIFY2(text.contains(QString::number(ix.summary.mean_m, 'f', 2)), "Table IX X'Y'Z' mean");
    // One CDF figure per table; the chart shows the chosen one.
    QCOMPARE(report_->figureSelector()->count(), m->cdfNames().size());
    QVERIFY(report_->figureSelector()->count() >= 3);
    QCOMPARE(report_->chart()->series(2)->count(), 1 + 2 * static_cast<int>(ix.summary.n));
    grab(report_, "report.png");
    QTemporaryDir tmp;
    QVERIFY(report_->exportPdfTo(tmp.filePath(QStringLiteral("r.pdf"))));
    QVERIFY(QFileInfo(tmp.filePath(QStringLiteral("r.pdf"))).size() > 10000);
    QVERIFY(report_->exportCsvTo(tmp.filePath(QStringLiteral("r.csv"))));
    QVERIFY(QFileInfo(tmp.filePath(QStringLiteral("r-cdf.csv"))).size() > 1000);
    QVERIFY(!report_->exportPdfTo(QStringLiteral("/nonexistent-dir/r.pdf")));
    QVERIFY(report_->statusText().contains(QStringLiteral("cannot write")));
  }

  void cleanupTestCase() { window_.reset(); }

 private:
  static void grab(QWidget* w, const char* name) {
    const QString path = QDir(QStringLiteral(LODESTONE_SCREENSHOT_DIR)).filePath(QString::fromLatin1(name));
    QVERIFY2(w->grab().save(path), qPrintable(path));
  }
  static QString routeTr(const char* s) { return QCoreApplication::translate("lodestone::models::RouteModel", s); }

  models::ProjectModel project_;
  std::unique_ptr<app::MainWindow> window_;
  app::RoutesPage* routes_ = nullptr;
  app::ReportPage* report_ = nullptr;
};

QTEST_MAIN(TestRoutesReportPages)
#include "test_routes_report_pages.moc"
