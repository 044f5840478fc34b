// Line framing and reject classification shared by the MotionCal, numeric, labelled-XYZ and
// VectorNav parsers.
#include "protocols/line_parser.h"

namespace lodestone {

bool has_non_text_bytes(std::string_view line) {
  const auto* p = reinterpret_cast<const unsigned char*>(line.data());
  const std::size_t n = line.size();
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = p[i];
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t') || c == 0x7F) return true;
      continue;
    }
    // A sketch may print "µT" in UTF-8; random bytes from a wrong baud rate rarely form UTF-8.
    std::size_t cont = 0;
    if (c >= 0xC2 && c <= 0xDF) cont = 1;
    else if (c >= 0xE0 && c <= 0xEF) cont = 2;
    else if (c >= 0xF0 && c <= 0xF4) cont = 3;
    else return true;
    if (i + cont >= n) return true;
    for (std::size_t k = 1; k <= cont; ++k)
      if ((p[i + k] & 0xC0) != 0x80) return true;
    i += cont;
  }
  return false;
}

void LineParser::feed(std::span<const std::uint8_t> bytes, double t, ParseOutput& out) {
  const std::size_t overlong =
      framer_.feed(bytes, [&](std::string_view line) { parse_line(line, t, out); });
  if (overlong) stats_.reject(RejectReason::OverlongLine, overlong);
}

void LineParser::reset() {
  framer_.reset();
  seen_sample_ = false;
  banner_left_ = kMaxBannerLines;
}

void LineParser::reject_line(std::string_view line, RejectReason reason) {
  if (has_non_text_bytes(line)) {
    stats_.reject(RejectReason::NonTextLine);
    return;
  }
  if (reason == RejectReason::UnknownLine && !seen_sample_ && banner_left_ > 0) {
    --banner_left_;
    ++stats_.banner;
    return;
  }
  stats_.reject(reason);
}

bool LineParser::emit(const RawSample& s, const PlausibilityLimits& limits, std::string_view line,
                      ParseOutput& out) {
  if (const auto bad = limits.check(s)) {
    reject_line(line, *bad);
    return false;
  }
  out.samples.push_back(s);
  ++stats_.accepted;
  seen_sample_ = true;
  return true;
}

}  // namespace lodestone
