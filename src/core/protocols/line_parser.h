// The common base of the text-line protocols: frames lines with a bounded buffer, classifies rejects
// (a line of binary junk is a baud-rate problem, not a protocol one) and emits checked samples.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "protocols/line_framer.h"
#include "protocols/plausibility_limits.h"
#include "protocols/stream_parser.h"

namespace lodestone {

// True when the line holds control bytes (other than tab) or bytes that are not valid UTF-8.
bool has_non_text_bytes(std::string_view line);

class LineParser : public StreamParser {
 public:
  // Sketches print a banner before their data; this many unknown lines before the first sample are
  // counted as banner instead of rejected, so a healthy start shows no errors.
  static constexpr int kMaxBannerLines = 32;

  using StreamParser::feed;
  void feed(std::span<const std::uint8_t> bytes, double t, ParseOutput& out) final;
  void reset() override;

  std::size_t max_line_bytes() const { return framer_.max_line_bytes(); }

 protected:
  explicit LineParser(std::size_t max_line_bytes) : framer_(max_line_bytes) {}

  // One complete, non-empty line without its terminator.
  virtual void parse_line(std::string_view line, double t, ParseOutput& out) = 0;

  // Counts a line that could not be used: as NonTextLine when it holds binary bytes, as banner
  // when it is an unknown line before the first sample, else as `reason`.
  void reject_line(std::string_view line, RejectReason reason);
  void ignore_line() { ++stats_.ignored; }
  // Appends the sample if it passes the limits (else rejects the line as out of range).
  bool emit(const RawSample& s, const PlausibilityLimits& limits, std::string_view line, ParseOutput& out);

 private:
  LineFramer framer_;
  bool seen_sample_ = false;
  int banner_left_ = kMaxBannerLines;
};

}  // namespace lodestone
