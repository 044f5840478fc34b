// A recorded RatSLAM input stream: one "t,v,w,template_id,rel_rad" line per step (odometry speeds
// and a precomputed view template), to drive the back end without a local view of its own.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ratslam/local_view.h"
#include "motion/odometry.h"

namespace lodestone {

struct RatSlamStream {
  std::vector<double> t;
  Odometry odometry;                          // from v, w as wheel odometry
  std::vector<std::optional<StreamView>> views;  // an empty template_id field: no view that step
};

// Lines "t,v,w,template_id,rel_rad" (comma, tab or semicolon separated). An optional header line
// naming exactly these five columns, blank lines and '#' comments are skipped. Times must not
// decrease; ids are non-negative integers. Anything else: IoError BadFormat "<source>:<line>: ...".
RatSlamStream parse_ratslam_stream(std::string_view text, const std::string& source);
RatSlamStream read_ratslam_stream(const std::filesystem::path& path);

}  // namespace lodestone
