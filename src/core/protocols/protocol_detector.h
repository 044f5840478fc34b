// Picks the line protocol of a text stream from its first lines, with a confidence and a reason a
// surveyor can read, so a serial (or Nordic UART) source can auto-detect with a manual override.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/line_framer.h"
#include "protocols/line_protocol_trials.h"
#include "protocols/protocol_registry.h"

namespace lodestone {

struct DetectorOptions {
  std::size_t min_lines = 3;     // decide as soon as this many lines agree on one protocol
  std::size_t max_lines = 20;    // otherwise decide with what there is after this many lines
  std::size_t max_bytes = 4096;  // or after this many bytes (a binary stream has no lines)
};

// Candidates are tried by running their parsers over the lines; the protocol accepting the most
// wins, ties going to the stricter format (VectorNav's checksum, then MotionCal's prefixes, then
// labelled axes, then bare numbers). For numeric columns the unit is guessed from the field
// magnitude (the Earth's field is 25-65 uT, 0.25-0.65 G, ...).
Detection detect_line_protocol(std::span<const std::string> lines);

class ProtocolDetector {
 public:
  explicit ProtocolDetector(DetectorOptions options = {});

  // Takes bytes until a decision is possible or max_bytes are held; returns how many it took.
  // Bytes not taken belong to the chosen parser, after buffered().
  std::size_t feed(std::span<const std::uint8_t> bytes);
  std::size_t feed(std::string_view text) {
    return feed(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  }
  bool done() const { return done_; }
  Detection result() const;  // the best guess so far; final once done()
  // Every byte taken so far: replay them into the chosen parser so no sample is lost.
  std::span<const std::uint8_t> buffered() const { return bytes_; }
  void reset();

 private:
  void update_done();

  DetectorOptions options_;
  LineFramer framer_;
  std::vector<std::uint8_t> bytes_;
  LineProtocolTrials trials_;     // the lines so far, each already run through every candidate
  std::size_t decided_lines_ = 0;  // lines when update_done() last ran the detection
  bool done_ = false;
};

}  // namespace lodestone
