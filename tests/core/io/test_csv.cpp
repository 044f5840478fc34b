// CSV reader (quoting, line ends, delimiter detection, errors with line numbers) and the
// fingerprint CSV round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "io/csv_reader.h"
#include "io/csv_writer.h"
#include "io/fingerprint_csv.h"
#include "io_test_util.h"

namespace lodestone {
namespace {

using test::expect_io_error;

TEST(CsvReader, QuotedFieldsWithDelimitersQuotesAndNewlines) {
  const CsvTable t = parse_csv("a,b,c\n1,\"x, y\",\"say \"\"hi\"\"\"\n2,\"two\nlines\",3\n4,5,6\n", "t.csv");
  EXPECT_EQ(t.delimiter, ',');
  ASSERT_EQ(t.header, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].fields[1], "x, y");
  EXPECT_EQ(t.rows[0].fields[2], "say \"hi\"");
  EXPECT_EQ(t.rows[1].fields[1], "two\nlines");
  EXPECT_EQ(t.rows[0].line, 2u);
  EXPECT_EQ(t.rows[1].line, 3u);
  EXPECT_EQ(t.rows[2].line, 5u);  // the quoted newline took a physical line
}

TEST(CsvReader, HandlesCrLfCrAndBomAndBlankLines) {
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    const std::string text = "\xEF\xBB\xBFx,y" + eol + "1,2" + eol + eol + "  " + eol + "3,4" + eol;
    const CsvTable t = parse_csv(text, "t.csv");
    ASSERT_EQ(t.header.size(), 2u);
    EXPECT_EQ(t.header[0], "x");  // BOM stripped
    ASSERT_EQ(t.rows.size(), 2u) << "eol size " << eol.size();
    EXPECT_EQ(t.rows[1].fields[1], "4");
    EXPECT_EQ(t.rows[1].line, 5u);
  }
  // No final line end.
  EXPECT_EQ(parse_csv("a\n1", "t.csv").rows.size(), 1u);
}

TEST(CsvReader, DetectsTabAndSemicolon) {
  EXPECT_EQ(detect_delimiter("a\tb\tc"), '\t');
  EXPECT_EQ(detect_delimiter("a;b;c"), ';');
  EXPECT_EQ(detect_delimiter("a,b;c,d"), ',');
  EXPECT_EQ(detect_delimiter("\"a;b\",c"), ',');  // delimiters inside quotes do not count
  const CsvTable t = parse_csv("t\tmx\n0.5\t-3\n", "t.tsv");
  EXPECT_EQ(t.delimiter, '\t');
  EXPECT_EQ(t.number(t.rows[0], *t.column("mx")), -3.0);
  const CsvTable s = parse_csv("x;y\n1,5;2\n", "t.csv");  // European: decimal comma stays in the field
  EXPECT_EQ(s.rows[0].fields[0], "1,5");
}

TEST(CsvReader, TrimsUnquotedButKeepsQuotedWhitespace) {
  const CsvTable t = parse_csv(" a , b \n  1 ,\"  2 \"\n", "t.csv");
  EXPECT_EQ(t.header[0], "a");
  EXPECT_EQ(t.header[1], "b");
  EXPECT_EQ(t.rows[0].fields[0], "1");
  EXPECT_EQ(t.rows[0].fields[1], "  2 ");
}

TEST(CsvReader, ErrorsNameTheLine) {
  expect_io_error([] { parse_csv("a,b\n1,2\n3\n", "w.csv"); }, IoError::Kind::BadFormat, "w.csv:3: 1 fields");
  expect_io_error([] { parse_csv("a,b\n1,\"open\n2,3\n", "w.csv"); }, IoError::Kind::BadFormat, "w.csv:2: quoted field");
  expect_io_error([] { parse_csv("a,b\n\"x\"y,2\n", "w.csv"); }, IoError::Kind::BadFormat, "w.csv:2: unexpected");
  expect_io_error([] { parse_csv("", "w.csv"); }, IoError::Kind::BadFormat, "empty");
  expect_io_error([] { parse_csv("a,a\n", "w.csv"); }, IoError::Kind::BadFormat, "twice");
  expect_io_error([] { parse_csv("a,,b\n", "w.csv"); }, IoError::Kind::BadFormat, "empty column name");
  const CsvTable t = parse_csv("a,b\n1,x\n", "w.csv");
  expect_io_error([&] { t.number(t.rows[0], 1); }, IoError::Kind::BadFormat, "w.csv:2: column 'b': 'x' is not a number");
  expect_io_error([] { read_csv("/nonexistent/dir/file.csv"); }, IoError::Kind::NotFound, "file.csv");
}

TEST(CsvReader, ParseNumberIsStrict) {
  EXPECT_EQ(*parse_number(" +1.5 "), 1.5);
  EXPECT_EQ(*parse_number("-2e-3"), -2e-3);
  EXPECT_TRUE(std::isnan(*parse_number("NaN")));
  EXPECT_EQ(*parse_number("-inf"), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(*parse_number("1e-400"), 0.0);  // underflow is zero, not an error
  EXPECT_FALSE(parse_number("1e400"));      // overflow is an error
  EXPECT_FALSE(parse_number("1.5x"));
  EXPECT_FALSE(parse_number("1,5"));
  EXPECT_FALSE(parse_number(""));
  EXPECT_FALSE(parse_number("+-1"));
}

TEST(CsvWriter, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
  EXPECT_EQ(csv_field(" pad"), "\" pad\"");
  EXPECT_EQ(csv_field("a;b"), "a;b");
  EXPECT_EQ(csv_field("a;b", ';'), "\"a;b\"");
  EXPECT_EQ(csv_number(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_EQ(csv_number(0.1 + 0.2), "0.30000000000000004");
}

Fingerprint sample_fingerprint(double x, double y, const std::string& room, bool tilt) {
  Fingerprint fp;
  fp.position = {x, y};
  fp.room = room;
  for (int k = 0; k < kComponentCount; ++k) {
    fp.mean[static_cast<std::size_t>(k)] = 10.0 * k + x / 7.0 - 45.123456789012345;
    fp.stddev[static_cast<std::size_t>(k)] = 0.1 * (k + 1) / 3.0;
  }
  if (!tilt) {
    fp.mean[5] = fp.mean[6] = std::numeric_limits<double>::quiet_NaN();
    fp.stddev[5] = fp.stddev[6] = std::numeric_limits<double>::quiet_NaN();
  }
  fp.sample_count = 50;
  fp.timestamp = 1700000000.123456;
  fp.sensor_id = "pixel-7, left";
  fp.note = "near \"door\"\nsecond line";
  return fp;
}

void expect_same_value(double a, double b) {
  if (std::isnan(a)) {
    EXPECT_TRUE(std::isnan(b));
  } else {
    EXPECT_EQ(a, b);  // exact: the CSV must round trip bit for bit
  }
}

TEST(FingerprintCsv, HeaderIsTheDocumentedOne) {
  std::ostringstream out;
  write_fingerprint_csv(out, "Flat", {});
  EXPECT_EQ(out.str(),
            "site,x_m,y_m,room,n,X_uT,Y_uT,Z_uT,F_uT,Hp_uT,V_uT,H_uT,sd_X_uT,sd_Y_uT,sd_Z_uT,sd_F_uT,sd_Hp_uT,"
            "sd_V_uT,sd_H_uT,timestamp,sensor_id,note\n");
  EXPECT_EQ(component_column(Component::Hs), "Hp_uT");
  EXPECT_EQ(component_column(Component::V), "V_uT");
}

TEST(FingerprintCsv, RoundTripIsExactIncludingNaN) {
  Project p;
  p.sites.resize(2);
  p.sites[0].site.name = "Flat, 2nd floor";
  p.sites[0].fingerprints = {sample_fingerprint(1.0 / 3.0, 2.5, "Kitchen", true),
                             sample_fingerprint(-0.75, 1e-9, "", false)};
  p.sites[1].site.name = "Office";
  p.sites[1].fingerprints = {sample_fingerprint(12.0, 3.0, "Room \"A\"", true)};

  test::TempDir dir;
  const auto file = dir / "fp.csv";
  write_fingerprint_csv(file, p);
  const std::vector<SiteFingerprints> back = read_fingerprint_csv(file);
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(back[s].site, p.sites[s].site.name);
    ASSERT_EQ(back[s].fingerprints.size(), p.sites[s].fingerprints.size());
    for (std::size_t i = 0; i < back[s].fingerprints.size(); ++i) {
      const Fingerprint& a = p.sites[s].fingerprints[i];
      const Fingerprint& b = back[s].fingerprints[i];
      EXPECT_EQ(a.position, b.position);
      EXPECT_EQ(a.room, b.room);
      EXPECT_EQ(a.sample_count, b.sample_count);
      EXPECT_EQ(a.timestamp, b.timestamp);
      EXPECT_EQ(a.sensor_id, b.sensor_id);
      EXPECT_EQ(a.note, b.note);
      for (std::size_t k = 0; k < 7; ++k) {
        expect_same_value(a.mean[k], b.mean[k]);
        expect_same_value(a.stddev[k], b.stddev[k]);
      }
    }
  }
  // NaN is written as an empty field.
  const std::string text = test::read_file(file);
  EXPECT_NE(text.find(",,,"), std::string::npos);
}

TEST(FingerprintCsv, ReadsMinimalAndTabSeparatedFiles) {
  const auto groups = parse_fingerprint_csv("x_m\ty_m\tF_uT\n1\t2\t48.5\n3\t4\t\n", "min.tsv");
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].site, "");
  ASSERT_EQ(groups[0].fingerprints.size(), 2u);
  EXPECT_EQ(groups[0].fingerprints[0].mean[3], 48.5);
  EXPECT_TRUE(std::isnan(groups[0].fingerprints[1].mean[3]));
  EXPECT_TRUE(std::isnan(groups[0].fingerprints[0].mean[0]));  // column absent
}

TEST(FingerprintCsv, RejectsBadRows) {
  expect_io_error([] { parse_fingerprint_csv("x,y\n1,2\n", "a.csv"); }, IoError::Kind::BadFormat, "no 'x_m' column");
  expect_io_error([] { parse_fingerprint_csv("x_m,y_m,F_uT\n1,2,abc\n", "a.csv"); }, IoError::Kind::BadFormat,
                  "a.csv:2: column 'F_uT'");
  expect_io_error([] { parse_fingerprint_csv("x_m,y_m\n1,inf\n", "a.csv"); }, IoError::Kind::BadFormat, "a.csv:2");
  expect_io_error([] { parse_fingerprint_csv("x_m,y_m,n\n1,2,3.5\n", "a.csv"); }, IoError::Kind::BadFormat, "'n'");
  expect_io_error([] { parse_fingerprint_csv("x_m,y_m,n\n1,2,-1\n", "a.csv"); }, IoError::Kind::BadFormat, "'n'");
}

}  // namespace
}  // namespace lodestone
