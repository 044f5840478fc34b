// StaticTest: per-component running statistics of a still sensor.
#include "diagnostics/static_test.h"

#include <algorithm>
#include <cmath>

namespace lodestone::diagnostics {

double StaticTestResult::rate_hz() const {
  const double d = duration_s();
  return d > 0.0 ? static_cast<double>(samples - 1) / d : 0.0;
}

bool StaticTest::add(const RawSample& sample) {
  if (complete()) return false;
  if (!sample.mag.allFinite()) {
    ++rejected_;
    return false;
  }
  const ComponentValues v = sample.components();
  if (used_ == 0) t_first_ = sample.t;
  t_last_ = sample.t;
  ++used_;
  for (int i = 0; i < kComponentCount; ++i)
    if (std::isfinite(v[static_cast<std::size_t>(i)])) stats_[static_cast<std::size_t>(i)].add(v[static_cast<std::size_t>(i)]);
  return true;
}

void StaticTest::reset() {
  used_ = 0;
  rejected_ = 0;
  t_first_ = t_last_ = 0.0;
  for (auto& s : stats_) s.clear();
}

double StaticTest::progress() const {
  if (target_ == 0) return 0.0;
  return std::min(1.0, static_cast<double>(used_) / static_cast<double>(target_));
}

StaticTestResult StaticTest::result() const {
  StaticTestResult r;
  r.samples = used_;
  r.rejected = rejected_;
  r.t_first = t_first_;
  r.t_last = t_last_;
  for (std::size_t i = 0; i < stats_.size(); ++i) {
    const RunningStats& s = stats_[i];
    ComponentSummary& c = r.components[i];
    c.n = s.count();
    if (c.n == 0) continue;
    c.mean_ut = s.mean();
    c.sd_ut = s.sd();
    c.min_ut = s.min();
    c.max_ut = s.max();
  }
  return r;
}

}  // namespace lodestone::diagnostics
