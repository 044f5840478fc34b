// Starts the GUI in Dutch, as a surveyor with a Dutch desktop would (app/language: embedded .qm,
// default locale), and checks every page: each visible text (labels, buttons, group titles, tabs,
// combo-box items, placeholders, tooltips, table headers and cells, chart and axis titles, menus) must differ
// from the same text of the English GUI built beside it, unless it is data (site and room names,
// numbers, units, component symbols, product names) or a term the Dutch translation itself writes
// the same way. Numbers must follow the Dutch locale (decimal comma).
#include <algorithm>

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QRegularExpression>
#include <QStackedWidget>
#include <QTableView>
#include <QTabWidget>
#include <QTextDocumentFragment>
#include <QTextStream>
#include <QXmlStreamReader>
#include <QtCharts/QAbstractAxis>
#include <QtCharts/QAbstractSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtTest>

#include "language.h"
#include "main_window.h"
#include "project_model.h"

using namespace lodestone;

namespace {

struct Shown {
  QString where;  // page and widget, for the failure message
  QString text;
};

QString plain(const QString& s) {
  const QString t = Qt::mightBeRichText(s) ? QTextDocumentFragment::fromHtml(s).toPlainText() : s;
  return QString(t).remove(QLatin1Char('&')).simplified();
}

void add(QList<Shown>& out, const QString& where, const QString& text) {
  const QString t = plain(text);
  if (!t.isEmpty()) out.push_back({where, t});
}

void addView(QList<Shown>& out, const QString& where, const QAbstractItemView* view) {
  const QAbstractItemModel* m = view->model();
  if (!m) return;
  for (int c = 0; c < m->columnCount(); ++c) add(out, where + QStringLiteral(" header"), m->headerData(c, Qt::Horizontal).toString());
  const auto* table = qobject_cast<const QTableView*>(view);
  if (table && table->verticalHeader()->isVisible())
    for (int r = 0; r < m->rowCount() && r < 40; ++r)
      add(out, where + QStringLiteral(" row header"), m->headerData(r, Qt::Vertical).toString());
  for (int r = 0; r < m->rowCount() && r < 40; ++r)
    for (int c = 0; c < m->columnCount(); ++c)
      add(out, where + QStringLiteral(" cell"), m->index(r, c).data().toString());
}

void addChart(QList<Shown>& out, const QString& where, const QChart* chart) {
  add(out, where + QStringLiteral(" chart title"), chart->title());
  for (const QAbstractAxis* a : chart->axes()) add(out, where + QStringLiteral(" axis"), a->titleText());
  for (const QAbstractSeries* s : chart->series()) add(out, where + QStringLiteral(" series"), s->name());
}

// Every text a surveyor can read on `page` (widgets shown on it; combo items count as shown).
void collect(QList<Shown>& out, const QString& name, QWidget* page) {
  for (QWidget* w : page->findChildren<QWidget*>()) {
    if (!w->isVisibleTo(page)) continue;
    const QString where = name + QStringLiteral(": ") + QString::fromLatin1(w->metaObject()->className()) +
                          (w->objectName().isEmpty() ? QString() : QLatin1Char(' ') + w->objectName());
    if (auto* l = qobject_cast<QLabel*>(w)) add(out, where, l->text());
    else if (auto* b = qobject_cast<QAbstractButton*>(w)) add(out, where, b->text());
    else if (auto* c = qobject_cast<QComboBox*>(w)) {
      for (int i = 0; i < c->count(); ++i) add(out, where, c->itemText(i));
    } else if (auto* e = qobject_cast<QLineEdit*>(w)) add(out, where + QStringLiteral(" placeholder"), e->placeholderText());
    else if (auto* v = qobject_cast<QAbstractItemView*>(w)) addView(out, where, v);
    else if (auto* cv = qobject_cast<QChartView*>(w)) addChart(out, where, cv->chart());
    add(out, where + QStringLiteral(" tooltip"), w->toolTip());
    if (auto* g = qobject_cast<QGroupBox*>(w)) add(out, where + QStringLiteral(" title"), g->title());
    if (auto* t = qobject_cast<QTabWidget*>(w))
      for (int i = 0; i < t->count(); ++i) add(out, where + QStringLiteral(" tab"), t->tabText(i));
  }
}

struct Window {
  std::unique_ptr<models::ProjectModel> project = std::make_unique<models::ProjectModel>();
  std::unique_ptr<app::MainWindow> window;
  QList<QList<Shown>> pages;  // one list per page, then the menus last
  QStringList pageNames;
};

void build(Window& w) {
  w.project->loadDemo();
  w.window = std::make_unique<app::MainWindow>(w.project.get());
  w.window->resize(1280, 800);
  w.window->show();
  QVERIFY(QTest::qWaitForWindowExposed(w.window.get()));
  auto* nav = w.window->findChild<QListWidget*>(QStringLiteral("pageList"));
  auto* stack = w.window->findChild<QStackedWidget*>();
  QVERIFY(nav && stack);
  for (int i = 0; i < nav->count(); ++i) {
    nav->setCurrentRow(i);
    QTest::qWait(30);  // pages refresh on show
    QList<Shown> shown;
    add(shown, QStringLiteral("navigation"), nav->item(i)->text());
    collect(shown, nav->item(i)->text(), stack->currentWidget());
    w.pages << shown;
    w.pageNames << nav->item(i)->text();
  }
  QList<Shown> menus;
  for (QAction* a : w.window->menuBar()->actions()) {
    add(menus, QStringLiteral("menu"), a->text());
    if (a->menu())
      for (QAction* item : a->menu()->actions()) add(menus, QStringLiteral("menu ") + plain(a->text()), item->text());
  }
  w.pages << menus;
  w.pageNames << QStringLiteral("menus");
}

// Sources the Dutch translators kept as they are ("Heatmap", "Ref. σ (%1)"), from the shipped .ts
// file, as patterns: a placeholder matches whatever the program put in its place.
QList<QRegularExpression> keptAsIs() {
  QList<QRegularExpression> out;
  QFile f(QStringLiteral(LODESTONE_SOURCE_DIR "/translations/lodestone_nl.ts"));
  if (!f.open(QIODevice::ReadOnly)) return out;
  QXmlStreamReader xml(&f);
  QString source;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) continue;
    if (xml.name() == QLatin1String("source")) source = xml.readElementText();
    else if (xml.name() == QLatin1String("translation") && xml.attributes().value(QLatin1String("type")).isEmpty()) {
      const QString t = xml.readElementText(QXmlStreamReader::IncludeChildElements);
      if (plain(t) != plain(source)) continue;
      QStringList parts = plain(source).split(QRegularExpression(QStringLiteral("%(L?[1-9]|n)")));
      // "%1" or "%1: %2" would match anything: only sources with words of their own count.
      if (!parts.join(QLatin1Char(' ')).contains(QRegularExpression(QStringLiteral("\\p{L}{2,}")))) continue;
      for (QString& part : parts) part = QRegularExpression::escape(part);
      out << QRegularExpression(QStringLiteral("^") + parts.join(QStringLiteral(".+")) + QStringLiteral("$"));
    }
  }
  return out;
}

// True when `text` has words left after removing data and language-neutral tokens.
bool hasWords(QString text, const QStringList& data) {
  for (const QString& d : data)
    if (!d.isEmpty()) text.replace(d, QStringLiteral(" "));
  static const QStringList neutral = {
      QStringLiteral("Lodestone"), QStringLiteral("RatSLAM"), QStringLiteral("SLAM"), QStringLiteral("Shimmer3"),
      QStringLiteral("Thingy:52"), QStringLiteral("MotionCal"), QStringLiteral("Bluetooth"), QStringLiteral("BLE"),
      QStringLiteral("RFCOMM"), QStringLiteral("SPP"), QStringLiteral("GeoJSON"), QStringLiteral("JSON"),
      QStringLiteral("CSV"), QStringLiteral("PNG"), QStringLiteral("PDF"), QStringLiteral("viridis"),
      QStringLiteral("IDW"), QStringLiteral("ATE"), QStringLiteral("CDF"), QStringLiteral("NUS"),
      QStringLiteral("VectorNav"), QStringLiteral("demo"), QStringLiteral("sim:"), QStringLiteral("µT"),
      QStringLiteral("uT"), QStringLiteral("Hz")};
  for (const QString& n : neutral) text.replace(n, QStringLiteral(" "));
  // What is left must hold a word of three letters or more (symbols like X', H', dB, px are data).
  static const QRegularExpression word(QStringLiteral("\\p{L}{3,}"));
  return word.match(text).hasMatch();
}

}  // namespace

class TestTranslationsGui : public QObject {
  Q_OBJECT

 private slots:
  void everyPageIsDutch() {
    Window english;
    QCOMPARE(app::installLanguage(qApp, QStringLiteral("en")), QStringLiteral("en"));
    build(english);
    if (QTest::currentTestFailed()) return;

    QCOMPARE(app::installLanguage(qApp, QStringLiteral("nl")), QStringLiteral("nl"));
    QCOMPARE(QLocale().decimalPoint(), QStringLiteral(","));
    Window dutch;
    build(dutch);
    if (QTest::currentTestFailed()) return;
    QCOMPARE(dutch.pages.size(), english.pages.size());

    // Data shown by both windows: the demo project's names.
    QStringList data = english.project->siteNames();
    data << english.project->projectName();
    for (int s = 0; s < english.project->siteCount(); ++s) {
      english.project->setCurrentSiteIndex(s);
      if (const auto* sd = english.project->currentSite()) {
        for (const auto& room : sd->site.rooms) data << QString::fromStdString(room.name);
        for (const auto& walk : sd->walks) data << QString::fromStdString(walk.name);
      }
    }
    std::sort(data.begin(), data.end(), [](const QString& a, const QString& b) { return a.size() > b.size(); });
    const QList<QRegularExpression> kept = keptAsIs();
    const auto isKept = [&](const QString& text) {
      return std::any_of(kept.begin(), kept.end(), [&](const QRegularExpression& re) { return re.match(text).hasMatch(); });
    };
    QVERIFY2(kept.size() < 200, "the Dutch file must exist and translate most strings");

    QStringList untranslated;
    int compared = 0;
    for (int p = 0; p < english.pages.size(); ++p) {
      const QList<Shown>& en = english.pages[p];
      const QList<Shown>& nl = dutch.pages[p];
      QVERIFY2(en.size() >= 2, qPrintable(english.pageNames[p] + QStringLiteral(": no texts found")));
      QCOMPARE(nl.size(), en.size());
      for (int i = 0; i < en.size(); ++i) {
        ++compared;
        if (en[i].text != nl[i].text || isKept(en[i].text) || !hasWords(en[i].text, data)) continue;
        untranslated << QStringLiteral("%1: \"%2\"").arg(en[i].where, en[i].text);
      }
    }
    qInfo("%d visible texts compared on %d pages", compared, int(english.pages.size()) - 1);
    // Both lists side by side, for a translator's review (and the user guide's wording).
    QDir().mkpath(QStringLiteral(LODESTONE_SCREENSHOT_DIR));
    QFile review(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/ui-texts-en-nl.txt"));
    if (review.open(QIODevice::WriteOnly | QIODevice::Text)) {
      QTextStream ts(&review);
      for (int p = 0; p < english.pages.size(); ++p)
        for (int i = 0; i < english.pages[p].size(); ++i)
          ts << english.pages[p][i].where << '\t' << english.pages[p][i].text << '\t' << dutch.pages[p][i].text << '\n';
    }
    for (const char* page : {"Survey", "Floor plan"}) {
      const int p = english.pageNames.indexOf(QLatin1String(page));
      if (p < 0) continue;
      dutch.window->findChild<QListWidget*>(QStringLiteral("pageList"))->setCurrentRow(p);
      QTest::qWait(50);
      dutch.window->grab().save(QStringLiteral(LODESTONE_SCREENSHOT_DIR "/dutch_%1.png")
                                    .arg(QString::fromLatin1(page).toLower().replace(QLatin1Char(' '), QLatin1Char('_'))));
    }
    QVERIFY2(untranslated.isEmpty(), qPrintable(QStringLiteral("%1 texts are still English in Dutch:\n  %2")
                                                    .arg(untranslated.size())
                                                    .arg(untranslated.join(QStringLiteral("\n  ")))));
  }

  void numbersFollowTheLocale() {
    QCOMPARE(app::installLanguage(qApp, QStringLiteral("nl")), QStringLiteral("nl"));
    QCOMPARE(QLocale().toString(3.25, 'f', 2), QStringLiteral("3,25"));
    QCOMPARE(app::installLanguage(qApp, QStringLiteral("en")), QStringLiteral("en"));
    QCOMPARE(QLocale().toString(3.25, 'f', 2), QStringLiteral("3.25"));
  }

  void unknownLanguageFallsBackToEnglish() {
    QCOMPARE(app::resolveLanguage(QStringLiteral("xx")), QStringLiteral("en"));
    for (const char* lang : {"nl", "fr", "de"})
      QVERIFY2(QFile::exists(QStringLiteral(":/i18n/lodestone_%1.qm").arg(QLatin1String(lang))), lang);
  }

  void cleanupTestCase() { app::installLanguage(qApp, QStringLiteral("en")); }
};

QTEST_MAIN(TestTranslationsGui)
#include "test_translations_gui.moc"
