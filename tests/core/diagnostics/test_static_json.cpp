// Static test results survive a save and load, and bad files give clear errors.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "diagnostics/static_test_json.h"
#include "io/io_error.h"
#include "io/json_reader.h"

namespace lodestone::diagnostics {
namespace {

StaticTestResult sample_result() {
  StaticTest test(50);
  for (int i = 0; i < 50; ++i) {
    RawSample s;
    s.t = 10.0 + i * 0.01;
    s.mag = Vec3(-0.33 + 0.01 * (i % 7), 17.12 - 0.02 * (i % 5), -45.97 + 0.03 * (i % 3));
    test.add(s);
  }
  StaticTestResult r = test.result();
  r.label = "Shimmer \"desk\"";
  r.source_id = "serial:/dev/ttyACM0";
  r.created_utc = "2026-12-13T04:00:00Z";
  r.parse_errors = 3;
  return r;
}

TEST(StaticTestJson, RoundTripsEveryNumber) {
  const StaticTestResult a = sample_result();
  const StaticTestResult b = static_test_from_json(static_test_to_json(a), "mem");
  EXPECT_EQ(b.label, a.label);
  EXPECT_EQ(b.source_id, a.source_id);
  EXPECT_EQ(b.created_utc, a.created_utc);
  EXPECT_EQ(b.samples, 50u);
  ASSERT_TRUE(b.parse_errors.has_value());
  EXPECT_EQ(*b.parse_errors, 3u);
  EXPECT_DOUBLE_EQ(b.t_first, a.t_first);
  EXPECT_DOUBLE_EQ(b.t_last, a.t_last);
  for (int i = 0; i < kComponentCount; ++i) {
    const auto& x = a.components[i];
    const auto& y = b.components[i];
    EXPECT_EQ(x.n, y.n);
    if (!x.valid()) continue;
    EXPECT_DOUBLE_EQ(x.mean_ut, y.mean_ut);
    EXPECT_DOUBLE_EQ(x.sd_ut, y.sd_ut);
    EXPECT_DOUBLE_EQ(x.min_ut, y.min_ut);
    EXPECT_DOUBLE_EQ(x.max_ut, y.max_ut);
  }
}

TEST(StaticTestJson, CarriesTheSensorTestKeys) {
  const StaticTestResult a = sample_result();
  const JsonValue doc = parse_json(static_test_to_json(a, 0), "mem");
  for (const char* k : {"samples", "rate_hz", "mean_ut", "sd_ut", "f_mean_ut", "f_sd_ut", "parse_errors"})
    EXPECT_NE(doc.find(k), nullptr) << k;
  ASSERT_NE(doc.find("mean_ut")->array(), nullptr);
  ASSERT_EQ(doc.find("mean_ut")->array()->size(), 3u);
  EXPECT_DOUBLE_EQ(*(*doc.find("mean_ut")->array())[1].number(), a[Component::Ys].mean_ut);
  EXPECT_NEAR(*doc.find("rate_hz")->number(), 100.0, 1e-6);
  EXPECT_EQ(doc.find("components")->find("v"), nullptr);  // no gravity: no Z written
}

TEST(StaticTestJson, SavesAndLoadsAFile) {
  const auto dir = std::filesystem::temp_directory_path() / "lodestone-static-json";
  std::filesystem::create_directories(dir);
  const auto path = dir / "run-a.json";
  save_static_test(path, sample_result());
  const StaticTestResult b = load_static_test(path);
  EXPECT_NEAR(b[Component::F].mean_ut, sample_result()[Component::F].mean_ut, 1e-12);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(load_static_test(dir / "missing.json"), IoError);
}

TEST(StaticTestJson, RejectsForeignBrokenAndNewerFiles) {
  auto kind_of = [](const std::string& text) {
    try {
      static_test_from_json(text, "t.json");
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("t.json"), std::string::npos) << e.what();
      return e.kind();
    }
    ADD_FAILURE() << "accepted: " << text;
    return IoError::Kind::Write;
  };
  EXPECT_EQ(kind_of("{"), IoError::Kind::BadFormat);
  EXPECT_EQ(kind_of("[1,2]"), IoError::Kind::BadFormat);
  EXPECT_EQ(kind_of(R"({"format":"geojson"})"), IoError::Kind::BadFormat);
  EXPECT_EQ(kind_of(R"({"format":"lodestone-static-test","version":9})"), IoError::Kind::NewerVersion);
  EXPECT_EQ(kind_of(R"({"format":"lodestone-static-test","version":1,"samples":-1})"), IoError::Kind::BadFormat);
  std::string good = static_test_to_json(sample_result());
  std::string no_f = good;
  const auto pos = no_f.find("\"f\":");
  ASSERT_NE(pos, std::string::npos);
  no_f.replace(pos, 3, "\"q\"");
  EXPECT_EQ(kind_of(no_f), IoError::Kind::BadFormat);  // unknown component
}

}  // namespace
}  // namespace lodestone::diagnostics
