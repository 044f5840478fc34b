// Strict parsing of RatSLAM streams: every rejected line names its line number and the reason,
// because a silently skipped line would shift every later template against its odometry.
#include "ratslam/ratslam_stream.h"

#include <cmath>

#include "io/csv_reader.h"
#include "io/file_access.h"
#include "io/io_error.h"

namespace lodestone {

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> f;
  size_t start = 0;
  for (size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',' || line[i] == '\t' || line[i] == ';') {
      std::string_view s = line.substr(start, i - start);
      while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
      while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
      f.push_back(s);
      start = i + 1;
    }
  return f;
}

}  // namespace

RatSlamStream parse_ratslam_stream(std::string_view text, const std::string& source) {
  RatSlamStream out;
  std::vector<double> v, w;
  size_t line_no = 0, pos = 0;
  bool first_content = true;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line_no == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
    const auto fields = split(line);
    if (fields.size() == 1 && fields[0].empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (!fields[0].empty() && fields[0][0] == '#') continue;
    auto bad = [&](const std::string& what) {
      throw IoError(IoError::Kind::BadFormat, source + ":" + std::to_string(line_no) + ": " + what);
    };
    if (fields.size() != 5) bad("expected 5 fields t,v,w,template_id,rel_rad, found " + std::to_string(fields.size()));
    if (first_content) {
      first_content = false;
      if (fields[0] == "t" && fields[1] == "v" && fields[2] == "w" && fields[3] == "template_id" && fields[4] == "rel_rad")
        continue;
    }
    double num[3];
    for (int i = 0; i < 3; ++i) {
      const auto n = parse_number(fields[static_cast<size_t>(i)]);
      if (!n || !std::isfinite(*n)) bad("field " + std::to_string(i + 1) + " is not a finite number");
      num[i] = *n;
    }
    if (!out.t.empty() && num[0] < out.t.back()) bad("time goes backwards");
    std::optional<StreamView> view;
    if (!fields[3].empty()) {
      const auto id = parse_number(fields[3]);
      if (!id || *id < 0 || *id != std::floor(*id) || *id > 1e15) bad("template_id must be a non-negative integer");
      const auto rel = fields[4].empty() ? std::optional<double>(0.0) : parse_number(fields[4]);
      if (!rel || !std::isfinite(*rel)) bad("rel_rad is not a finite number");
      view = StreamView{static_cast<std::size_t>(*id), *rel};
    }
    out.t.push_back(num[0]);
    v.push_back(num[1]);
    w.push_back(num[2]);
    out.views.push_back(view);
    if (end == text.size()) break;
  }
  if (out.t.empty()) throw IoError(IoError::Kind::BadFormat, source + ": no stream lines");
  out.odometry = velocity_odometry(out.t, v, w);
  out.odometry.note = "stream: wheel odometry v, w and precomputed template ids";
  return out;
}

RatSlamStream read_ratslam_stream(const std::filesystem::path& path) {
  return parse_ratslam_stream(read_text_file(path), display_path(path));
}

}  // namespace lodestone
