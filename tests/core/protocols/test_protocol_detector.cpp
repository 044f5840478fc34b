// Protocol auto-detection from the first lines of real-looking streams (including a stream joined
// mid-line), the replay of buffered bytes into the chosen parser, and the protocol keys.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol_test_util.h"
#include "protocols/protocol_detector.h"
#include "protocols/protocol_registry.h"

namespace lodestone {
namespace {

Detection detect(const std::string& stream, DetectorOptions o = {}) {
  ProtocolDetector d(o);
  d.feed(stream);
  return d.result();
}

TEST(ProtocolDetector, RecognisesMotionCalFromAStreamJoinedMidLine) {
  const std::string stream =
      "84,8200,9,-18,4,-284,176,-398\r\n"  // the tail of a line cut by opening the port
      "Raw:100,-284,8200,9,-18,4,-284,176,-398\r\n"
      "Uni:0.12,-0.34,9.81,0.0100,-0.0200,0.0050,-28.40,17.60,-39.80\r\n"
      "Raw:102,-280,8199,8,-17,5,-283,177,-399\r\n"
      "Uni:0.13,-0.33,9.80,0.0090,-0.0190,0.0060,-28.30,17.70,-39.90\r\n";
  ProtocolDetector d;
  // Decided at the CR after Raw, Uni and the Raw that Auto mode skips: the LF and the second Uni
  // line are left for the parser.
  EXPECT_EQ(d.feed(stream), stream.rfind("Uni:") - 1);
  EXPECT_TRUE(d.done());
  const Detection r = d.result();
  ASSERT_TRUE(r.protocol.has_value());
  EXPECT_EQ(r.protocol->kind, ProtocolKind::MotionCal);
  EXPECT_GE(r.confidence, 0.74);
  EXPECT_NE(r.reason.find("MotionCal"), std::string::npos) << r.reason;
}

TEST(ProtocolDetector, StopsAtTheDecidingLineAndReplaysEverything) {
  std::string stream;
  for (int i = 0; i < 10; ++i) stream += "Raw:100,-284,8200,9,-18,4,-284," + std::to_string(170 + i) + ",-398\n";
  ProtocolDetector d;
  const size_t taken = d.feed(stream);
  ASSERT_TRUE(d.done());
  EXPECT_LT(taken, stream.size());  // decided after 3 lines, the rest is left for the parser
  auto parser = make_parser(*d.result().protocol);
  ParseOutput out;
  parser->feed(d.buffered(), 0.0, out);
  parser->feed(std::string_view(stream).substr(taken), 0.0, out);
  EXPECT_EQ(out.samples.size(), 10u);  // nothing lost at the hand-over
  EXPECT_EQ(parser->stats().total_rejected(), 0u);
}

TEST(ProtocolDetector, RecognisesVectorNav) {
  const std::string ymr =
      "$VNYMR,+010.071,-000.278,-002.026,+01.0465,-00.2433,+02.7253,-00.464,+00.038,-09.791,-00.005,+00.001,-00.002*58\r\n";
  const Detection r = detect(ymr + ymr + ymr + ymr);
  ASSERT_TRUE(r.protocol.has_value());
  EXPECT_EQ(r.protocol->kind, ProtocolKind::VectorNav);
  EXPECT_DOUBLE_EQ(r.confidence, 1.0);
}

TEST(ProtocolDetector, RecognisesLabelledFormatsAndTheirUnits) {
  const Detection hmc = detect("X: 20.45  Y: -5.18  Z: 44.29  uT\r\nX: 20.55  Y: -5.09  Z: 44.39  uT\r\n"
                               "X: 20.50  Y: -5.10  Z: 44.30  uT\r\n");
  ASSERT_TRUE(hmc.protocol.has_value());
  EXPECT_EQ(hmc.protocol->kind, ProtocolKind::LabelledXyz);
  EXPECT_FALSE(hmc.protocol->labelled.ignore_unitless);

  const Detection lis = detect("X:  1399  \tY:  -354  \tZ:  3031\r\n\tX: 20.45 \tY: -5.17 \tZ: 44.30 uTesla \r\n"
                               "X:  1402  \tY:  -350  \tZ:  3027\r\n\tX: 20.49 \tY: -5.12 \tZ: 44.24 uTesla \r\n"
                               "X:  1400  \tY:  -352  \tZ:  3029\r\n\tX: 20.47 \tY: -5.14 \tZ: 44.27 uTesla \r\n");
  ASSERT_TRUE(lis.protocol.has_value());
  EXPECT_EQ(lis.protocol->kind, ProtocolKind::LabelledXyz);
  EXPECT_TRUE(lis.protocol->labelled.ignore_unitless);

  const Detection qmc = detect("X: 615 Y: -153 Z: 1329\r\nX: 612 Y: -150 Z: 1331\r\nX: 617 Y: -155 Z: 1327\r\n");
  ASSERT_TRUE(qmc.protocol.has_value());
  EXPECT_EQ(qmc.protocol->kind, ProtocolKind::LabelledXyz);
  EXPECT_LT(qmc.confidence, 1.0);  // the count scale is an assumption
  EXPECT_NE(qmc.reason.find("30 LSB/uT"), std::string::npos) << qmc.reason;
}

TEST(ProtocolDetector, GuessesNumericColumnsAndUnit) {
  const Detection ut = detect("Magnetic field in uT\nX\tY\tZ\n20.4\t-5.1\t44.3\n20.5\t-5.0\t44.2\n20.3\t-5.2\t44.4\n"
                              "20.4\t-5.1\t44.3\n");
  ASSERT_TRUE(ut.protocol.has_value());
  EXPECT_EQ(ut.protocol->kind, ProtocolKind::NumericLines);
  EXPECT_EQ(ut.protocol->numeric.mag_scale.unit, MagUnit::Microtesla);
  EXPECT_EQ(ut.protocol->numeric.mag_columns, (std::array<int, 3>{0, 1, 2}));

  const Detection gauss = detect("1017,0.204,-0.051,0.443\n1037,0.205,-0.050,0.442\n1057,0.203,-0.052,0.444\n");
  ASSERT_TRUE(gauss.protocol.has_value());
  EXPECT_EQ(gauss.protocol->numeric.mag_scale.unit, MagUnit::Gauss);
  EXPECT_EQ(gauss.protocol->numeric.mag_columns, (std::array<int, 3>{1, 2, 3}));  // a time column first

  const Detection nt = detect("20400 -5100 44300\n20500 -5000 44200\n20300 -5200 44400\n");
  ASSERT_TRUE(nt.protocol.has_value());
  EXPECT_EQ(nt.protocol->numeric.mag_scale.unit, MagUnit::Nanotesla);
}

TEST(ProtocolDetector, ReportsBinaryDataAndUnknownText) {
  std::string binary;
  for (int i = 0; i < 5000; ++i) binary += static_cast<char>((i * 37 + 11) & 0xFF);
  ProtocolDetector d;
  d.feed(binary);
  EXPECT_TRUE(d.done());
  EXPECT_LE(d.buffered().size(), DetectorOptions{}.max_bytes);
  const Detection r = d.result();
  EXPECT_FALSE(r.protocol.has_value());
  EXPECT_NE(r.reason.find("baud"), std::string::npos) << r.reason;

  std::string prose;
  for (int i = 0; i < 25; ++i) prose += "Hello from the sketch, nothing to see\n";
  const Detection p = detect(prose);
  EXPECT_FALSE(p.protocol.has_value());
  EXPECT_EQ(p.reason, "no known line format");
}

TEST(ProtocolRegistry, KeysRoundTripAndAliasesResolve) {
  for (ProtocolKind k : {ProtocolKind::MotionCal, ProtocolKind::VectorNav, ProtocolKind::LabelledXyz,
                         ProtocolKind::NumericLines, ProtocolKind::Shimmer3, ProtocolKind::Thingy52,
                         ProtocolKind::GattValues}) {
    EXPECT_EQ(protocol_kind_from_key(protocol_kind_key(k)), k);
    ProtocolOptions o;
    o.kind = k;
    EXPECT_EQ(make_parser(o)->protocol_name(), protocol_kind_key(k));
  }
  EXPECT_EQ(protocol_kind_from_key("NMEA"), ProtocolKind::VectorNav);
  EXPECT_EQ(protocol_kind_from_key("csv"), ProtocolKind::NumericLines);
  EXPECT_FALSE(protocol_kind_from_key("morse"));
  EXPECT_TRUE(is_line_protocol(ProtocolKind::LabelledXyz));
  EXPECT_FALSE(is_line_protocol(ProtocolKind::Shimmer3));
}

}  // namespace
}  // namespace lodestone
