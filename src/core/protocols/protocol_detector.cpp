// Protocol detection by trial parsing: each candidate parser is run over the collected lines and
// scored by what it accepted, which keeps detection and parsing from ever disagreeing.
#include "protocols/protocol_detector.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "protocols/number_scan.h"

namespace lodestone {

namespace {

struct Trial {
  ProtocolOptions options;
  std::uint64_t score = 0;     // lines the parser used
  std::uint64_t rejected = 0;  // lines it rejected
  double weight = 1.0;      // < 1 when the options are a guess (columns, unit)
  std::string reason;
};

// Scores a candidate: lines that gave a record or were understood and skipped (comments, raw-count
// lines next to calibrated ones); banner lines count for nobody.
void run(Trial& t, std::span<const std::string> lines) {
  auto p = make_parser(t.options);
  ParseOutput out;
  for (const std::string& l : lines) {
    p->feed(l, 0.0, out);
    p->feed(std::string_view("\n"), 0.0, out);
  }
  const ParseStats& s = p->stats();
  t.score = s.accepted + s.records + (s.accepted + s.records > 0 ? s.ignored : 0);
  t.rejected = s.total_rejected();
}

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

Trial numeric_trial(std::span<const std::string> lines) {
  Trial t;
  t.options.kind = ProtocolKind::NumericLines;
  // The most common column count among all-numeric lines.
  std::array<int, NumericLineParser::kMaxColumns + 1> counts{};
  std::vector<std::vector<double>> rows;
  for (const std::string& l : lines)
    if (auto v = numeric_fields(l)) {
      ++counts[v->size()];
      rows.push_back(std::move(*v));
    }
  const auto best = std::max_element(counts.begin(), counts.end());
  const auto columns = static_cast<std::size_t>(best - counts.begin());
  if (columns < 3) {
    t.reason = "no lines of three or more numbers";
    return t;
  }
  // Three columns are x, y, z; four are most often an index or time stamp followed by x, y, z.
  const int first = columns == 4 ? 1 : 0;
  t.options.numeric.mag_columns = {first, first + 1, first + 2};
  if (columns > 4) t.weight = 0.5;
  std::vector<double> norms;
  for (const auto& r : rows)
    if (r.size() == columns) {
      const auto i = static_cast<std::size_t>(first);
      norms.push_back(std::sqrt(r[i] * r[i] + r[i + 1] * r[i + 1] + r[i + 2] * r[i + 2]));
    }
  std::nth_element(norms.begin(), norms.begin() + static_cast<std::ptrdiff_t>(norms.size() / 2), norms.end());
  const double median = norms.empty() ? 0.0 : norms[norms.size() / 2];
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
  const char* unit_name = nullptr;
  for (const Band& b : kBands)
    if (median >= b.lo && median <= b.hi && !unit_name) {
      t.options.numeric.mag_scale.unit = b.unit;
      unit_name = b.name;
    }
  if (!unit_name) {
    t.options.numeric.mag_scale = {MagUnit::Counts, 1.0};
    t.weight *= 0.5;
  }
  t.reason = std::to_string(columns) + " numeric columns, magnetometer in columns " + std::to_string(first + 1) +
             "-" + std::to_string(first + 3) + "; field " + std::to_string(static_cast<long long>(std::lround(median))) +
             (unit_name ? std::string(" suggests ") + unit_name : std::string(" fits no unit: raw counts, set the scale"));
  if (columns > 4) t.reason += "; check the column map";
  run(t, lines);
  return t;
}

Trial labelled_trial(std::span<const std::string> lines) {
  Trial t;
  t.options.kind = ProtocolKind::LabelledXyz;
  std::size_t with_unit = 0, without_unit = 0;
  for (const std::string& l : lines) {
    std::string_view num[3], unit;
    bool complete = false;
    if (split_labelled_xyz(l, num, unit, complete) && complete) (unit.empty() ? without_unit : with_unit)++;
  }
  // The LIS3MDL demo alternates raw-count and uTesla lines: keep the calibrated ones.
  t.options.labelled.ignore_unitless = with_unit > 0 && without_unit > 0;
  run(t, lines);
  if (t.options.labelled.ignore_unitless) {
    t.reason = "X: Y: Z: lines with a unit (raw-count lines in between are ignored)";
  } else if (with_unit > 0) {
    t.reason = "X: Y: Z: lines with a unit";
  } else {
    t.reason = "X: Y: Z: lines without a unit: raw counts at 30 LSB/uT (QMC5883L at 8 G); set the scale for other chips";
    t.weight = 0.8;
  }
  return t;
}

}  // namespace

Detection detect_line_protocol(std::span<const std::string> lines) {
  Detection d;
  d.lines = lines.size();
  if (lines.empty()) {
    d.reason = "no complete line yet";
    return d;
  }
  std::size_t binary = 0;
  for (const std::string& l : lines) binary += has_non_text_bytes(l) ? 1 : 0;

  std::vector<Trial> trials;
  Trial vn;
  vn.options.kind = ProtocolKind::VectorNav;
  vn.reason = "$VN sentences with valid checksums";
  run(vn, lines);
  trials.push_back(vn);
  Trial mc;
  mc.options.kind = ProtocolKind::MotionCal;
  mc.reason = "MotionCal Raw:/Uni:/Cal lines";
  run(mc, lines);
  trials.push_back(mc);
  trials.push_back(labelled_trial(lines));
  trials.push_back(numeric_trial(lines));

  const Trial* best = nullptr;
  double best_value = 0.0;
  for (const Trial& t : trials) {
    const double value = static_cast<double>(t.score) * t.weight;
    if (t.score > 0 && value > best_value) {  // strict: ties keep the earlier, stricter protocol
      best = &t;
      best_value = value;
    }
  }
  if (!best) {
    d.reason = binary * 2 >= lines.size() ? "binary data: a binary protocol (Shimmer3) or a wrong baud rate"
                                          : "no known line format";
    return d;
  }
  // A stream opened mid-line has a cut first line; one reject does not count against the winner.
  const double used = static_cast<double>(best->score);
  const double against = static_cast<double>(best->rejected > 0 ? best->rejected - 1 : 0);
  d.protocol = best->options;
  d.matched_lines = best->score;
  d.rejected_lines = best->rejected;
  d.confidence = used / (used + against) * best->weight;
  d.reason = best->reason + " (" + std::to_string(best->score) + " of " + std::to_string(lines.size()) + " lines)";
  return d;
}

ProtocolDetector::ProtocolDetector(DetectorOptions options) : options_(options), framer_(512) {
  bytes_.reserve(options_.max_bytes);
}

void ProtocolDetector::reset() {
  framer_.reset();
  bytes_.clear();
  lines_.clear();
  done_ = false;
}

std::size_t ProtocolDetector::feed(std::span<const std::uint8_t> bytes) {
  std::size_t taken = 0;
  // Line by line, so the decision falls exactly after the line that settles it.
  while (taken < bytes.size() && !done_) {
    const std::size_t room = options_.max_bytes - bytes_.size();
    std::size_t n = 0;
    while (n < room && taken + n < bytes.size()) {
      const std::uint8_t c = bytes[taken + n++];
      if (c == '\n' || c == '\r') break;
    }
    const auto chunk = bytes.subspan(taken, n);
    bytes_.insert(bytes_.end(), chunk.begin(), chunk.end());
    framer_.feed(chunk, [&](std::string_view l) {
      if (lines_.size() < options_.max_lines) lines_.emplace_back(l);
    });
    taken += n;
    update_done();
    if (n == 0) break;
  }
  return taken;
}

void ProtocolDetector::update_done() {
  if (bytes_.size() >= options_.max_bytes || lines_.size() >= options_.max_lines) {
    done_ = true;
    return;
  }
  if (lines_.size() < options_.min_lines) return;
  const Detection d = detect_line_protocol(lines_);
  // Enough lines agree, and none disagrees but possibly a cut first one.
  done_ = d.protocol && d.matched_lines >= options_.min_lines && d.rejected_lines <= 1;
}

Detection ProtocolDetector::result() const {
  Detection d = detect_line_protocol(lines_);
  if (bytes_.size() >= options_.max_bytes && lines_.size() < options_.min_lines && !d.protocol)
    d.reason = "binary data or no line ends in " + std::to_string(bytes_.size()) +
               " bytes: a binary protocol (Shimmer3) or a wrong baud rate";
  return d;
}

}  // namespace lodestone
