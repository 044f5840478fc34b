// Map images a user can read: site names in any script render as glyphs (a font with CJK and one
// with Arabic are installed and reached through fontconfig, so no character is the missing-glyph
// box), and a heatmap's text, legend and scale bar grow with the image (--width) so a large
// floor's map stays legible when shown whole; --native keeps the plan's own resolution.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include <QGuiApplication>
#include <QImage>
#include <QTextLayout>

#include "cli_run.h"

namespace fs = std::filesystem;
using lodestone::test::cli_work_dir;
using lodestone::test::run_cli;

namespace {

QGuiApplication& app() {
  static int argc = 1;
  static char name[] = "test_cli_images";
  static char* argv[] = {name, nullptr};
  static std::unique_ptr<QGuiApplication> a = [] {
    setenv("QT_QPA_PLATFORM", "offscreen", 0);
    return std::make_unique<QGuiApplication>(argc, argv);
  }();
  return *a;
}

// Glyph index 0 is a font's .notdef, the box drawn for a character no font has.
int missing_glyphs(const QString& text) {
  app();
  QTextLayout layout(text, QGuiApplication::font());
  layout.beginLayout();
  layout.createLine();
  layout.endLayout();
  int missing = 0, glyphs = 0;
  for (const QGlyphRun& run : layout.glyphRuns())
    for (quint32 g : run.glyphIndexes()) {
      ++glyphs;
      missing += g == 0 ? 1 : 0;
    }
  return glyphs == 0 ? -1 : missing;
}

const fs::path& demo_project() {
  static const fs::path p = [] {
    const fs::path d = cli_work_dir() / "demo";
    const auto r = run_cli("demo --out " + d.string());
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return d / "demo.lodestone";
  }();
  return p;
}

// Rows of the band [top, bottom) holding a dark pixel: the height of the text's ink there.
int ink_rows(const QImage& img, int top, int bottom) {
  int rows = 0;
  for (int y = top; y < std::min(bottom, img.height()); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (qGray(img.pixel(x, y)) < 100) {
        ++rows;
        break;
      }
  return rows;
}

}  // namespace

TEST(CliImages, SiteNamesInChineseAndArabicHaveGlyphs) {
  // The Indoor Location Competition names its floors in Chinese; Arabic is shaped right to left.
  for (const QString& name : {QStringLiteral("杭州大悦城 F8"), QStringLiteral("الطابق الأول"),
                              QStringLiteral("Hall d'entrée")})
    EXPECT_EQ(missing_glyphs(name), 0) << name.toStdString();
  // The check can fail: a character no font covers is the box.
  EXPECT_GT(missing_glyphs(QString(QChar(0xE000))), 0) << "a private-use character should have no glyph";
}

TEST(CliImages, HeatmapTextGrowsWithTheImage) {
  const fs::path small = cli_work_dir() / "w1000.png", large = cli_work_dir() / "w3000.png";
  auto r = run_cli("heatmap " + demo_project().string() + " --width 1000 -o " + small.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = run_cli("heatmap " + demo_project().string() + " --width 3000 -o " + large.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  app();
  const QImage a(QString::fromStdString(small.string())), b(QString::fromStdString(large.string()));
  ASSERT_FALSE(a.isNull());
  ASSERT_FALSE(b.isNull());
  EXPECT_NEAR(a.width(), 1000, 3);
  EXPECT_NEAR(b.width(), 3000, 3);
  // The title band is 8 + 36 px at 1000 px wide: its ink is about three times as tall at 3000.
  const int ta = ink_rows(a, 0, 44), tb = ink_rows(b, 0, 132);
  ASSERT_GT(ta, 5);
  EXPECT_GT(tb, 2.3 * ta) << ta << " vs " << tb << " rows of title ink";
  EXPECT_LT(tb, 3.7 * ta) << ta << " vs " << tb << " rows of title ink";

  const auto bad = run_cli("heatmap " + demo_project().string() + " --width 12 -o " + small.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_NE(bad.out.find("--width"), std::string::npos) << bad.out;
}

TEST(CliImages, NativeKeepsThePlansResolution) {
  // The demo plan is 0.02 m per pixel: its 14 m wide house is 700 plan pixels wide.
  const fs::path out = cli_work_dir() / "native.png";
  const auto r = run_cli("heatmap " + demo_project().string() + " --native -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  app();
  const QImage img(QString::fromStdString(out.string()));
  ASSERT_FALSE(img.isNull());
  EXPECT_GT(img.width(), 700);
  EXPECT_LT(img.width(), 700 + 300);
  const auto both = run_cli("heatmap " + demo_project().string() + " --native --width 900 -o " + out.string());
  EXPECT_EQ(both.exit_code, 2) << both.out;
}
