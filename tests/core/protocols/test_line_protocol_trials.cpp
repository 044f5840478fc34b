// The detector keeps its candidate parsers between lines and rebuilds a candidate only when the
// lines change its options (the numeric column map and unit, the labelled unitless rule). These
// tests hold that to a fresh parser run over the same lines, on streams that change those options
// midway, and check that blank lines and the split of the stream do not change the decision.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocols/protocol_detector.h"
#include "protocols/protocol_registry.h"

namespace lodestone {
namespace {

// Streams whose best guess changes as lines arrive.
const std::vector<std::vector<std::string>>& changing_streams() {
  static const std::vector<std::vector<std::string>> streams{
      // Three columns in uT, then four columns (a time stamp first) take over, then nanotesla.
      {"20.4,-5.1,44.3", "20.5,-5.0,44.2", "1,20.4,-5.1,44.3", "2,20.5,-5.0,44.2", "3,20.3,-5.2,44.4",
       "4,20400,-5100,44300", "5,20500,-5000,44200", "6,20300,-5200,44400", "7,20400,-5100,44300"},
      // Unitless labelled lines, then calibrated ones: the unitless ones become ignored.
      {"X: 615 Y: -153 Z: 1329", "X: 612 Y: -150 Z: 1331", "X: 20.45 Y: -5.17 Z: 44.30 uTesla",
       "X: 617 Y: -155 Z: 1327", "X: 20.49 Y: -5.12 Z: 44.24 uTesla"},
      // A banner, garbage and mixed formats.
      {"Sketch v2", "\x01\x02\x7f", "Raw:100,-284,8200,9,-18,4,-284,176,-398", "0.20,0.05", "12 13 14",
       "Uni:0.12,-0.34,9.81,0.0100,-0.0200,0.0050,-28.40,17.60,-39.80", "0.204 -0.051 0.443 1.0 2.0",
       "0.205 -0.050 0.442 1.0 2.0", "X: 1 Y: 2"},
  };
  return streams;
}

TEST(LineProtocolTrials, ScoresMatchAFreshParserOverEveryPrefix) {
  for (const auto& lines : changing_streams()) {
    for (std::size_t k = 1; k <= lines.size(); ++k) {
      const std::vector<std::string> prefix(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(k));
      const Detection d = detect_line_protocol(prefix);
      if (!d.protocol) continue;
      auto fresh = make_parser(*d.protocol);
      ParseOutput out;
      for (const std::string& l : prefix) fresh->feed(l + "\n", 0.0, out);
      const ParseStats& s = fresh->stats();
      const std::uint64_t used = s.accepted + s.records + (s.accepted + s.records > 0 ? s.ignored : 0);
      EXPECT_EQ(d.matched_lines, used) << "prefix of " << k << " lines, " << d.reason;
      EXPECT_EQ(d.rejected_lines, s.total_rejected()) << "prefix of " << k << " lines, " << d.reason;
    }
  }
}

TEST(LineProtocolTrials, OptionsFollowTheLinesAsTheyChange) {
  const auto& numeric = changing_streams()[0];
  const Detection two = detect_line_protocol(std::vector<std::string>(numeric.begin(), numeric.begin() + 2));
  ASSERT_TRUE(two.protocol.has_value());
  EXPECT_EQ(two.protocol->numeric.mag_columns, (std::array<int, 3>{0, 1, 2}));
  const Detection all = detect_line_protocol(numeric);
  ASSERT_TRUE(all.protocol.has_value());
  EXPECT_EQ(all.protocol->numeric.mag_columns, (std::array<int, 3>{1, 2, 3}));
  EXPECT_EQ(all.protocol->numeric.mag_scale.unit, MagUnit::Nanotesla);

  const auto& labelled = changing_streams()[1];
  EXPECT_FALSE(detect_line_protocol(std::vector<std::string>(labelled.begin(), labelled.begin() + 2))
                   .protocol->labelled.ignore_unitless);
  EXPECT_TRUE(detect_line_protocol(labelled).protocol->labelled.ignore_unitless);
}

std::string joined(const std::vector<std::string>& lines, const std::string& eol) {
  std::string s;
  for (const std::string& l : lines) s += l + eol;
  return s;
}

struct Fed {
  std::size_t taken = 0;
  Detection result;
};

Fed feed_in_pieces(const std::string& stream, std::size_t piece) {
  ProtocolDetector d;
  Fed f;
  for (std::size_t i = 0; i < stream.size() && !d.done();) {
    const std::size_t t = d.feed(std::string_view(stream).substr(i, piece));
    f.taken += t;
    i += t;
    if (t == 0) break;
  }
  f.result = d.result();
  return f;
}

TEST(LineProtocolTrials, DecisionIgnoresBlankLinesAndTheSplit) {
  for (const auto& lines : changing_streams()) {
    const Fed plain = feed_in_pieces(joined(lines, "\n"), std::string::npos);
    const Fed blank = feed_in_pieces(joined(lines, "\r\n\r\n\n"), std::string::npos);
    for (const std::size_t piece : {std::size_t{1}, std::size_t{7}, std::string::npos}) {
      const Fed split = feed_in_pieces(joined(lines, "\r\n\r\n\n"), piece);
      EXPECT_EQ(split.taken, blank.taken);
      EXPECT_EQ(split.result.reason, blank.result.reason);
    }
    EXPECT_EQ(blank.result.reason, plain.result.reason);
    EXPECT_EQ(blank.result.lines, plain.result.lines);
    EXPECT_EQ(blank.result.confidence, plain.result.confidence);
  }
}

}  // namespace
}  // namespace lodestone
