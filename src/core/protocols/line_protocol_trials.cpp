// Trial parsing for protocol detection: scores every candidate by what its parser accepted, which
// keeps detection and parsing from ever disagreeing, and keeps the parsers between lines so the
// detector costs one parse per line and candidate however often it re-decides.
#include "protocols/line_protocol_trials.h"

#include <algorithm>
#include <cmath>

#include "protocols/line_parser.h"
#include "protocols/number_scan.h"

namespace lodestone {

namespace {

// Splits as the numeric parser's Auto mode does; returns the values if every field is a number.
std::optional<std::vector<double>> numeric_fields(std::string_view line) {
  std::array<std::string_view, NumericLineParser::kMaxColumns> f;
  const std::string_view s = trim(line);
  const char sep = detect_separator(s);
  const std::size_t n = sep == ' ' ? split_whitespace(s, f) : split_fields(s, sep, f);
  if (n == 0 || n > f.size()) return std::nullopt;
  std::vector<double> v(n);
  if (scan_numbers(std::span(f).first(n), v)) return std::nullopt;
  return v;
}

// Lines that gave a record or were understood and skipped (comments, raw-count lines next to
// calibrated ones); banner lines count for nobody.
std::uint64_t score_of(const ParseStats& s) {
  return s.accepted + s.records + (s.accepted + s.records > 0 ? s.ignored : 0);
}

bool same_numeric_options(const ProtocolOptions& a, const ProtocolOptions& b) {
  return a.numeric.mag_columns == b.numeric.mag_columns && a.numeric.mag_scale.unit == b.numeric.mag_scale.unit &&
         a.numeric.mag_scale.counts_per_ut == b.numeric.mag_scale.counts_per_ut;
}

}  // namespace

LineProtocolTrials::LineProtocolTrials() { reset(); }

void LineProtocolTrials::reset() {
  lines_.clear();
  binary_lines_ = 0;
  with_unit_ = without_unit_ = 0;
  numeric_counts_.fill(0);
  numeric_rows_.clear();
  numeric_plan_ = NumericPlan{};
  vectornav_ = {};
  vectornav_.options.kind = ProtocolKind::VectorNav;
  rebuild(vectornav_, vectornav_.options);
  motioncal_ = {};
  motioncal_.options.kind = ProtocolKind::MotionCal;
  rebuild(motioncal_, motioncal_.options);
  labelled_ = {};
  labelled_.options.kind = ProtocolKind::LabelledXyz;
  rebuild(labelled_, labelled_.options);
  numeric_ = {};  // no parser until some lines hold three or more numbers
}

void LineProtocolTrials::feed(Candidate& c, std::string_view terminated_line) {
  // One call with the line end: the framer hands the line over without copying it (split calls
  // give the same lines and counts, LineFramer's contract). Only the statistics are looked at.
  c.parser->feed(terminated_line, 0.0, scratch_);
  scratch_.clear();
}

void LineProtocolTrials::rebuild(Candidate& c, const ProtocolOptions& options) {
  c.options = options;
  c.parser = make_parser(options);
  for (const std::string& l : lines_) feed(c, l);
}

LineProtocolTrials::NumericPlan LineProtocolTrials::plan_numeric() const {
  NumericPlan plan;
  plan.options.kind = ProtocolKind::NumericLines;
  const auto best = std::max_element(numeric_counts_.begin(), numeric_counts_.end());
  plan.columns = static_cast<std::size_t>(best - numeric_counts_.begin());
  if (plan.columns < 3) return plan;
  // Three columns are x, y, z; four are most often an index or time stamp followed by x, y, z.
  plan.first = plan.columns == 4 ? 1 : 0;
  plan.options.numeric.mag_columns = {plan.first, plan.first + 1, plan.first + 2};
  if (plan.columns > 4) plan.weight = 0.5;
  std::vector<double> norms;
  for (const auto& r : numeric_rows_)
    if (r.size() == plan.columns) {
      const auto i = static_cast<std::size_t>(plan.first);
      norms.push_back(std::sqrt(r[i] * r[i] + r[i + 1] * r[i + 1] + r[i + 2] * r[i + 2]));
    }
  std::nth_element(norms.begin(), norms.begin() + static_cast<std::ptrdiff_t>(norms.size() / 2), norms.end());
  plan.median = norms.empty() ? 0.0 : norms[norms.size() / 2];
  struct Band {
    double lo, hi;
    MagUnit unit;
    const char* name;
  };
  // The Earth's field (25-65 uT) with room for indoor disturbance, in each unit.
  static constexpr std::array<Band, 4> kBands{{{10, 200, MagUnit::Microtesla, "uT"},
                                               {0.1, 2, MagUnit::Gauss, "gauss"},
                                               {100, 2000, MagUnit::Milligauss, "mG"},
                                               {1e4, 2e5, MagUnit::Nanotesla, "nT"}}};
  for (const Band& b : kBands)
    if (plan.median >= b.lo && plan.median <= b.hi && !plan.unit_name) {
      plan.options.numeric.mag_scale.unit = b.unit;
      plan.unit_name = b.name;
    }
  if (!plan.unit_name) {
    plan.options.numeric.mag_scale = {MagUnit::Counts, 1.0};
    plan.weight *= 0.5;
  }
  return plan;
}

void LineProtocolTrials::add_line(std::string_view line) {
  std::string& stored = lines_.emplace_back(line);
  stored += '\n';
  binary_lines_ += has_non_text_bytes(line) ? 1 : 0;
  feed(vectornav_, stored);
  feed(motioncal_, stored);

  std::string_view num[3], unit;
  bool complete = false;
  if (split_labelled_xyz(line, num, unit, complete) && complete) (unit.empty() ? without_unit_ : with_unit_)++;
  // The LIS3MDL demo alternates raw-count and uTesla lines: keep the calibrated ones.
  const bool ignore_unitless = with_unit_ > 0 && without_unit_ > 0;
  if (ignore_unitless != labelled_.options.labelled.ignore_unitless) {
    ProtocolOptions o = labelled_.options;
    o.labelled.ignore_unitless = ignore_unitless;
    rebuild(labelled_, o);  // every line again, the new one included
  } else {
    feed(labelled_, stored);
  }

  // The plan depends on the all-numeric lines only: another line leaves it as it is.
  if (auto v = numeric_fields(line)) {
    ++numeric_counts_[v->size()];
    numeric_rows_.push_back(std::move(*v));
    numeric_plan_ = plan_numeric();
  }
  if (numeric_plan_.columns < 3) {
    numeric_.parser.reset();
  } else if (!numeric_.parser || !same_numeric_options(numeric_.options, numeric_plan_.options)) {
    rebuild(numeric_, numeric_plan_.options);
  } else {
    feed(numeric_, stored);
  }
}

LineProtocolTrials::Verdict LineProtocolTrials::verdict() const {
  struct Scored {
    const Candidate* candidate;
    double weight;
  };
  const double labelled_weight = with_unit_ > 0 ? 1.0 : 0.8;
  // In order of strictness (VectorNav's checksum, MotionCal's prefixes, labelled axes, bare
  // numbers): ties keep the earlier one.
  const std::array<Scored, 4> candidates{{{&vectornav_, 1.0},
                                          {&motioncal_, 1.0},
                                          {&labelled_, labelled_weight},
                                          {&numeric_, numeric_plan_.weight}}};
  Verdict v;
  double best_value = 0.0;
  for (const Scored& c : candidates) {
    if (!c.candidate->parser) continue;
    const std::uint64_t score = score_of(c.candidate->parser->stats());
    const double value = static_cast<double>(score) * c.weight;
    if (score > 0 && value > best_value) {
      v.winner = c.candidate;
      v.weight = c.weight;
      v.score = {score, c.candidate->parser->stats().total_rejected()};
      best_value = value;
    }
  }
  return v;
}

std::optional<LineProtocolTrials::Score> LineProtocolTrials::winner_score() const {
  const Verdict v = verdict();
  if (!v.winner) return std::nullopt;
  return v.score;
}

Detection LineProtocolTrials::detect() const {
  Detection d;
  d.lines = lines_.size();
  if (lines_.empty()) {
    d.reason = "no complete line yet";
    return d;
  }
  const Verdict v = verdict();
  if (!v.winner) {
    d.reason = binary_lines_ * 2 >= lines_.size() ? "binary data: a binary protocol (Shimmer3) or a wrong baud rate"
                                                  : "no known line format";
    return d;
  }
  const Candidate& c = *v.winner;
  std::string reason;
  if (&c == &vectornav_) {
    reason = "$VN sentences with valid checksums";
  } else if (&c == &motioncal_) {
    reason = "MotionCal Raw:/Uni:/Cal lines";
  } else if (&c == &labelled_) {
    reason = c.options.labelled.ignore_unitless ? "X: Y: Z: lines with a unit (raw-count lines in between are ignored)"
             : with_unit_ > 0 ? "X: Y: Z: lines with a unit"
                              : "X: Y: Z: lines without a unit: raw counts at 30 LSB/uT (QMC5883L at 8 G); set the "
                                "scale for other chips";
  } else {
    const NumericPlan& p = numeric_plan_;
    reason = std::to_string(p.columns) + " numeric columns, magnetometer in columns " + std::to_string(p.first + 1) +
             "-" + std::to_string(p.first + 3) + "; field " +
             std::to_string(static_cast<long long>(std::lround(p.median))) +
             (p.unit_name ? std::string(" suggests ") + p.unit_name
                          : std::string(" fits no unit: raw counts, set the scale"));
    if (p.columns > 4) reason += "; check the column map";
  }
  // A stream opened mid-line has a cut first line; one reject does not count against the winner.
  const Score& score = v.score;
  const double used = static_cast<double>(score.matched);
  const double against = static_cast<double>(score.rejected > 0 ? score.rejected - 1 : 0);
  d.protocol = c.options;
  d.matched_lines = score.matched;
  d.rejected_lines = score.rejected;
  d.confidence = used / (used + against) * v.weight;
  d.reason = reason + " (" + std::to_string(score.matched) + " of " + std::to_string(lines_.size()) + " lines)";
  return d;
}

}  // namespace lodestone
