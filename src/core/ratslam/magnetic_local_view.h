// The geomagnetic local view (paper Sec. III-B): a template is a magnetometer reading (or, beyond
// the paper, heading-invariant components or a short distance-resampled sequence of readings).
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "ratslam/local_view.h"
#include "ratslam/ratslam_params.h"

namespace lodestone {

class MagneticLocalView : public LocalView {
 public:
  // Throws std::invalid_argument for invalid parameters.
  explicit MagneticLocalView(const LocalViewParams& params);

  // Compares the reading with every template created more than recency_samples steps ago; the
  // best one is matched when its weight (the product of the per-component Gaussian kernels, the
  // paper's eq. (6) corrected; geometric mean over a sequence) reaches match_threshold, otherwise
  // the reading becomes a new template. nullopt without a reading, when a component cannot be
  // computed (tilt-compensated components need an orientation or accelerometer; counted in
  // rejected()), or while a sequence template does not yet have its length of path behind it.
  std::optional<ViewOutput> on_sample(const ViewInput& in) override;
  std::size_t template_count() const override { return created_at_.size(); }
  std::string name() const override;

  // log of the match weight between two value vectors of one template's size.
  double log_weight(std::span<const double> a, std::span<const double> b) const;
  // The values a reading gives for the configured components (NaN where one is unknown).
  std::vector<double> reading_values(const RawSample& s) const;
  std::span<const double> template_values(std::size_t id) const;
  std::size_t created_at(std::size_t id) const { return created_at_.at(id); }
  std::uint64_t rejected() const { return rejected_; }
  const LocalViewParams& params() const { return p_; }

 private:
  struct Past {
    double distance_m;
    std::vector<double> values;
  };
  bool sequence_values(const ViewInput& in, const std::vector<double>& now, std::vector<double>& out);

  LocalViewParams p_;
  int width_ = 0;                     // values per template: components x sequence length
  double inv_two_sigma2_ = 0.0;
  double log_threshold_ = 0.0;
  std::vector<double> values_;        // all templates, width_ values each
  std::vector<std::size_t> created_at_;  // step index of creation, increasing
  std::deque<Past> history_;
  std::vector<double> scratch_;
  std::uint64_t rejected_ = 0;
};

}  // namespace lodestone
