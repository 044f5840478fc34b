// The shared text machinery: reason names, number scanning (signs, nan, "ovf", locale), field
// splitting, and the bounded line framer (CR/LF/CRLF, overlong lines, resync, split invariance).
#include <gtest/gtest.h>

#include <clocale>
#include <set>
#include <string>
#include <vector>

#include "protocols/line_framer.h"
#include "protocols/line_parser.h"
#include "protocols/number_scan.h"
#include "protocols/parse_stats.h"

namespace lodestone {
namespace {

std::span<const std::uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(ParseStats, EveryReasonHasADistinctName) {
  std::set<std::string_view> names;
  for (size_t i = 0; i < kRejectReasonCount; ++i) {
    const std::string_view n = reject_reason_name(static_cast<RejectReason>(i));
    EXPECT_NE(n, "unknown");
    names.insert(n);
  }
  EXPECT_EQ(names.size(), kRejectReasonCount);
  EXPECT_EQ(reject_reason_name(RejectReason::Checksum), "checksum");
  EXPECT_EQ(reject_reason_name(RejectReason::GarbageBytes), "garbage_bytes");
}

TEST(ParseStats, SummaryListsNonZeroCountersAndSums) {
  ParseStats a;
  a.accepted = 12;
  a.banner = 2;
  a.reject(RejectReason::Checksum, 2);
  a.reject(RejectReason::BadNumber);
  EXPECT_EQ(a.summary(), "accepted 12, banner 2, checksum 2, bad_number 1");
  EXPECT_EQ(a.total_rejected(), 3u);
  ParseStats b = a;
  b += a;
  EXPECT_EQ(b.accepted, 24u);
  EXPECT_EQ(b.count(RejectReason::Checksum), 4u);
}

TEST(NumberScan, AcceptsSignsExponentsAndReportsIntegers) {
  auto ok = [](std::string_view s, double v, bool integer) {
    const ScannedNumber n = scan_number(s);
    EXPECT_EQ(n.status, NumberStatus::Ok) << s;
    EXPECT_DOUBLE_EQ(n.value, v) << s;
    EXPECT_EQ(n.integer, integer) << s;
  };
  ok("42", 42, true);
  ok("-32768", -32768, true);
  ok("+010.071", 10.071, false);  // VectorNav writes the plus sign
  ok("  -4.49E-4\t", -4.49e-4, false);  // HyperIMU's Java exponent, padded
  ok(".5", 0.5, false);
  ok("-0", 0, true);
}

TEST(NumberScan, ClassifiesFailures) {
  EXPECT_EQ(scan_number("").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("  ").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("12a").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("+-1").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("++1").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("0x10").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("1,5").status, NumberStatus::Bad);
  EXPECT_EQ(scan_number("nan").status, NumberStatus::NanOrInf);
  EXPECT_EQ(scan_number("-inf").status, NumberStatus::NanOrInf);
  EXPECT_EQ(scan_number("infinity").status, NumberStatus::NanOrInf);
  EXPECT_EQ(scan_number("ovf").status, NumberStatus::OutOfRange);  // Arduino Print overflow
  EXPECT_EQ(scan_number("1e400").status, NumberStatus::OutOfRange);
}

TEST(NumberScan, IgnoresTheCLocale) {
  // from_chars never consults the locale; a decimal-comma locale must not change "1.5".
  const char* old = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = old ? old : "C";
  if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) GTEST_SKIP() << "de_DE.UTF-8 locale not installed";
  EXPECT_DOUBLE_EQ(scan_number("1.5").value, 1.5);
  std::setlocale(LC_NUMERIC, saved.c_str());
}

TEST(FieldSplit, SplitsTrimsAndCountsBeyondCapacity) {
  std::array<std::string_view, 3> f;
  EXPECT_EQ(split_fields(" 1, 2 ,3", ',', f), 3u);
  EXPECT_EQ(f[1], "2");
  EXPECT_EQ(split_fields("1,2,3,4,5", ',', f), 5u);
  EXPECT_EQ(f[2], "3");
  EXPECT_EQ(split_fields("a,,b", ',', f), 3u);
  EXPECT_EQ(f[1], "");
  EXPECT_EQ(split_whitespace("  1 \t 2   3  ", f), 3u);
  EXPECT_EQ(f[2], "3");
  EXPECT_EQ(split_whitespace("   ", f), 0u);
  EXPECT_EQ(detect_separator("1;2;3"), ';');
  EXPECT_EQ(detect_separator("1,2;3"), ',');
  EXPECT_EQ(detect_separator("1\t2 3"), ' ');
}

std::vector<std::string> frame(LineFramer& f, const std::vector<std::string>& chunks, size_t& overlong) {
  std::vector<std::string> lines;
  overlong = 0;
  for (const std::string& c : chunks) overlong += f.feed(as_bytes(c), [&](std::string_view l) { lines.emplace_back(l); });
  return lines;
}

TEST(LineFramer, SplitsAtCrLfAndCrLfAndSkipsEmptyLines) {
  LineFramer f(64);
  size_t overlong = 0;
  const auto lines = frame(f, {"a\rb\nc\r\nd\n\n\re"}, overlong);
  EXPECT_EQ(lines, (std::vector<std::string>{"a", "b", "c", "d"}));
  EXPECT_EQ(f.pending_bytes(), 1u);  // "e" waits for its line end
  EXPECT_EQ(overlong, 0u);
}

TEST(LineFramer, DiscardsOverlongLinesAndResyncsAtTheNextLineEnd) {
  const std::string text = "ok1\n" + std::string(20, 'x') + "\nok2\r\n" + std::string(10, 'y') + "\nok3\n";
  // The same lines and the same count whatever the split, including byte by byte.
  for (size_t k = 0; k <= text.size(); ++k) {
    LineFramer f(10);  // exactly 10 bytes is still a line
    size_t overlong = 0;
    const auto lines = frame(f, {text.substr(0, k), text.substr(k)}, overlong);
    EXPECT_EQ(lines, (std::vector<std::string>{"ok1", "ok2", std::string(10, 'y'), "ok3"})) << k;
    EXPECT_EQ(overlong, 1u) << k;
    EXPECT_LE(f.pending_bytes(), 10u);
  }
  LineFramer f(10);
  std::vector<std::string> singles;
  for (char c : text) singles.emplace_back(1, c);
  size_t overlong = 0;
  EXPECT_EQ(frame(f, singles, overlong).size(), 4u);
  EXPECT_EQ(overlong, 1u);
}

TEST(LineFramer, NeverHoldsMoreThanTheLimitOfAnEndlessLine) {
  LineFramer f(100);
  const std::string junk(1000, 'z');
  size_t overlong = 0;
  for (int i = 0; i < 100; ++i) overlong += f.feed(as_bytes(junk), [](std::string_view) { FAIL(); });
  EXPECT_EQ(overlong, 1u);  // one line, counted once
  EXPECT_LE(f.pending_bytes(), 100u);
}

TEST(TextClassification, FlagsControlBytesAndBrokenUtf8ButNotMicroSigns) {
  EXPECT_FALSE(has_non_text_bytes("X: 1.0\tY: 2.0 Z: 3.0 \xC2\xB5T"));
  EXPECT_FALSE(has_non_text_bytes("\xE2\x82\xAC"));  // a 3-byte UTF-8 character
  EXPECT_TRUE(has_non_text_bytes(std::string("Raw:1\0,2", 8)));
  EXPECT_TRUE(has_non_text_bytes("\x1b[0m"));
  EXPECT_TRUE(has_non_text_bytes("\xC2"));        // cut sequence
  EXPECT_TRUE(has_non_text_bytes("\xFF\xFE"));
}

}  // namespace
}  // namespace lodestone
