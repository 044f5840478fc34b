// The candidate parsers of line-protocol detection, run incrementally: each line is fed to every
// candidate once, when it arrives, instead of the whole prefix again at every line end. A parser
// is deterministic, so one kept across add_line() calls has exactly the statistics of a fresh one
// fed every line so far; a candidate whose options depend on all the lines (the numeric column map
// and unit, the labelled unitless rule) is rebuilt over the stored lines when they change.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocols/protocol_registry.h"

namespace lodestone {

struct Detection {
  std::optional<ProtocolOptions> protocol;  // nullopt: nothing recognised
  double confidence = 0.0;                  // 0..1
  std::string reason;                       // one sentence for the GUI
  std::size_t lines = 0;                    // lines examined
  std::size_t matched_lines = 0;            // lines the chosen protocol used
  std::size_t rejected_lines = 0;           // lines it rejected (banner lines are neither)
};

class LineProtocolTrials {
 public:
  LineProtocolTrials();

  // One complete line without its terminator (as LineFramer gives it).
  void add_line(std::string_view line);
  std::size_t lines() const { return lines_.size(); }
  // What detect_line_protocol() says about every line added so far.
  Detection detect() const;
  // The winner's matched and rejected lines as detect() counts them (nullopt: nothing
  // recognised), without building the Detection and its text: the detector asks at every line.
  struct Score {
    std::uint64_t matched = 0, rejected = 0;
  };
  std::optional<Score> winner_score() const;
  void reset();

 private:
  // The numeric candidate's guess from the all-numeric lines: column count, map and unit.
  struct NumericPlan {
    std::size_t columns = 0;  // most common count of numbers per line; < 3: no candidate
    int first = 0;            // column of mag x
    double median = 0.0;      // median field magnitude in the file's unit
    const char* unit_name = nullptr;
    double weight = 1.0;
    ProtocolOptions options;
  };
  struct Candidate {
    ProtocolOptions options;
    std::unique_ptr<StreamParser> parser;  // null: not run (no numeric plan yet)
  };
  struct Verdict {
    const Candidate* winner = nullptr;
    double weight = 1.0;
    Score score;
  };
  Verdict verdict() const;
  void feed(Candidate& c, std::string_view terminated_line);
  void rebuild(Candidate& c, const ProtocolOptions& options);  // fresh parser over every line
  NumericPlan plan_numeric() const;

  std::vector<std::string> lines_;  // each with its '\n'
  ParseOutput scratch_;             // what the candidates emit, dropped after every line
  std::size_t binary_lines_ = 0;
  std::size_t with_unit_ = 0, without_unit_ = 0;  // complete X: Y: Z: lines
  std::array<int, NumericLineParser::kMaxColumns + 1> numeric_counts_{};
  std::vector<std::vector<double>> numeric_rows_;  // the values of every all-numeric line
  NumericPlan numeric_plan_;
  Candidate vectornav_, motioncal_, labelled_, numeric_;
};

}  // namespace lodestone
