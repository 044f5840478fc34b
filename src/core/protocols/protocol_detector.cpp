// Protocol detection by trial parsing (protocols/line_protocol_trials.h), decided line by line on a
// byte stream with a byte budget, so a binary stream without line ends is given up on in time.
#include "protocols/protocol_detector.h"

#include <algorithm>

namespace lodestone {

Detection detect_line_protocol(std::span<const std::string> lines) {
  LineProtocolTrials trials;
  for (const std::string& l : lines) trials.add_line(l);
  return trials.detect();
}

ProtocolDetector::ProtocolDetector(DetectorOptions options) : options_(options), framer_(512) {
  bytes_.reserve(options_.max_bytes);
}

void ProtocolDetector::reset() {
  framer_.reset();
  bytes_.clear();
  trials_.reset();
  decided_lines_ = 0;
  done_ = false;
}

std::size_t ProtocolDetector::feed(std::span<const std::uint8_t> bytes) {
  std::size_t taken = 0;
  // Line by line, so the decision falls exactly after the line that settles it.
  while (taken < bytes.size() && !done_) {
    // Up to and including the next line end, within the byte budget.
    const std::size_t room = options_.max_bytes - bytes_.size();
    const auto* first = reinterpret_cast<const char*>(bytes.data() + taken);
    const auto* last = first + std::min(room, bytes.size() - taken);
    const char* eol = LineFramer::find_line_end(first, last);
    const std::size_t n = static_cast<std::size_t>(eol - first) + (eol < last ? 1 : 0);
    const auto chunk = bytes.subspan(taken, n);
    bytes_.insert(bytes_.end(), chunk.begin(), chunk.end());
    framer_.feed(chunk, [&](std::string_view l) {
      if (trials_.lines() < options_.max_lines) trials_.add_line(l);
    });
    taken += n;
    update_done();
    if (n == 0) break;
  }
  return taken;
}

void ProtocolDetector::update_done() {
  const std::size_t lines = trials_.lines();
  if (bytes_.size() >= options_.max_bytes || lines >= options_.max_lines) {
    done_ = true;
    return;
  }
  // The verdict depends on the lines only: after a blank line or a partial one it is the one
  // already given (not done), so detection runs once per line, not once per line end.
  if (lines < options_.min_lines || lines == decided_lines_) return;
  decided_lines_ = lines;
  const auto winner = trials_.winner_score();
  // Enough lines agree, and none disagrees but possibly a cut first one.
  done_ = winner && winner->matched >= options_.min_lines && winner->rejected <= 1;
}

Detection ProtocolDetector::result() const {
  Detection d = trials_.detect();
  if (bytes_.size() >= options_.max_bytes && trials_.lines() < options_.min_lines && !d.protocol)
    d.reason = "binary data or no line ends in " + std::to_string(bytes_.size()) +
               " bytes: a binary protocol (Shimmer3) or a wrong baud rate";
  return d;
}

}  // namespace lodestone
