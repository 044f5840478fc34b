// Template creation and matching for the geomagnetic local view, in the log domain: a weight below
// 0.5 is a squared distance above 2 sigma^2 ln 2, so the search can stop a template early.
#include "ratslam/magnetic_local_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lodestone {

MagneticLocalView::MagneticLocalView(const LocalViewParams& params) : p_(params) {
  RatSlamParams all;
  all.local_view = params;
  validate(all);
  width_ = view_components_size(p_.components) * p_.sequence_length;
  inv_two_sigma2_ = 1.0 / (2.0 * p_.sigma_ut * p_.sigma_ut);
  log_threshold_ = std::log(p_.match_threshold);
  scratch_.resize(static_cast<size_t>(width_));
}

std::string MagneticLocalView::name() const {
  std::string n = "magnetic-" + std::string(view_components_key(p_.components));
  if (p_.sequence_length > 1) n += "-seq" + std::to_string(p_.sequence_length);
  return n;
}

std::vector<double> MagneticLocalView::reading_values(const RawSample& s) const {
  switch (p_.components) {
    case ViewComponents::SensorXyz: return {s.mag.x(), s.mag.y(), s.mag.z()};
    case ViewComponents::F: return {s.mag.norm()};
    case ViewComponents::TiltHz: {
      const ComponentValues c = s.components();
      return {value(c, Component::H), value(c, Component::V)};
    }
    case ViewComponents::TiltFhz: {
      const ComponentValues c = s.components();
      return {value(c, Component::F), value(c, Component::H), value(c, Component::V)};
    }
  }
  return {};
}

double MagneticLocalView::log_weight(std::span<const double> a, std::span<const double> b) const {
  double d2 = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]);
  return -d2 * inv_two_sigma2_ / p_.sequence_length;
}

std::span<const double> MagneticLocalView::template_values(std::size_t id) const {
  if (id >= created_at_.size()) throw std::out_of_range("no view template " + std::to_string(id));
  return {values_.data() + id * static_cast<size_t>(width_), static_cast<size_t>(width_)};
}

// The reading now and the ones sequence_spacing_m, 2 * spacing, ... metres of odometric path
// earlier, interpolated linearly in distance; newest first. False until that much path exists.
bool MagneticLocalView::sequence_values(const ViewInput& in, const std::vector<double>& now, std::vector<double>& out) {
  const size_t nc = now.size();
  history_.push_back({in.distance_m, now});
  const int L = p_.sequence_length;
  const double oldest = in.distance_m - (L - 1) * p_.sequence_spacing_m;
  // Keep one sample at or before the oldest point needed, for interpolation.
  while (history_.size() >= 2 && history_[1].distance_m <= oldest) history_.pop_front();
  if (history_.front().distance_m > oldest) return false;
  std::copy(now.begin(), now.end(), out.begin());
  size_t hi = history_.size() - 1;  // walks back as j grows
  for (int j = 1; j < L; ++j) {
    const double s = in.distance_m - j * p_.sequence_spacing_m;
    while (hi > 0 && history_[hi - 1].distance_m >= s) --hi;
    // history_[hi - 1].distance_m < s <= history_[hi].distance_m (or hi == 0 and s is the front).
    const Past& b = history_[hi];
    const Past& a = hi > 0 ? history_[hi - 1] : b;
    const double span = b.distance_m - a.distance_m;
    const double f = span > 0 ? (s - a.distance_m) / span : 1.0;
    for (size_t c = 0; c < nc; ++c)
      out[static_cast<size_t>(j) * nc + c] = a.values[c] + f * (b.values[c] - a.values[c]);
  }
  return true;
}

std::optional<ViewOutput> MagneticLocalView::on_sample(const ViewInput& in) {
  if (!in.sample) return std::nullopt;
  const std::vector<double> now = reading_values(*in.sample);
  for (double v : now)
    if (!std::isfinite(v)) {
      ++rejected_;
      return std::nullopt;
    }
  if (p_.sequence_length > 1) {
    if (!sequence_values(in, now, scratch_)) return std::nullopt;
  } else {
    std::copy(now.begin(), now.end(), scratch_.begin());
  }
  // Candidates: templates created more than recency_samples steps ago, a prefix of the list
  // because creation steps increase.
  size_t candidates = 0;
  if (in.index > static_cast<size_t>(p_.recency_samples)) {
    const size_t newest_allowed = in.index - static_cast<size_t>(p_.recency_samples) - 1;
    candidates = static_cast<size_t>(
        std::upper_bound(created_at_.begin(), created_at_.end(), newest_allowed) - created_at_.begin());
  }
  // Squared-distance search with early exit; ties keep the oldest template.
  const double scale = inv_two_sigma2_ / p_.sequence_length;
  double best_d2 = std::numeric_limits<double>::infinity();
  size_t best = 0;
  const size_t w = static_cast<size_t>(width_);
  for (size_t k = 0; k < candidates; ++k) {
    const double* t = values_.data() + k * w;
    double d2 = 0;
    for (size_t i = 0; i < w && d2 < best_d2; ++i) d2 += (scratch_[i] - t[i]) * (scratch_[i] - t[i]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = k;
    }
  }
  ViewOutput out;
  const double best_log = candidates ? -best_d2 * scale : -std::numeric_limits<double>::infinity();
  out.best_weight = std::exp(best_log);
  if (candidates && best_log >= log_threshold_) {
    out.template_id = best;
    return out;
  }
  out.template_id = created_at_.size();
  out.created = true;
  values_.insert(values_.end(), scratch_.begin(), scratch_.end());
  created_at_.push_back(in.index);
  return out;
}

}  // namespace lodestone
