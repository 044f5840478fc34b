// A direct transcription of the pose-cell equations on a dense grid: full 3-D kernels, every cell.
// It is the oracle the tests compare PoseCellNetwork with, and the benchmarks' baseline.
#pragma once

#include <vector>

#include "ratslam/pose_cell_network.h"

namespace lodestone {

class NaivePoseCells {
 public:
  // DenseGather: every cell sums its 7^3 and 5^3 neighbourhoods (the textbook convolution).
  // SparseScatter: every non-zero cell scatters its full 3-D kernels (OpenRatSLAM's method).
  enum class Mode { DenseGather, SparseScatter };
  NaivePoseCells(const PoseCellParams& params, Mode mode);

  // Same order and meaning as PoseCellNetwork::step (without the recovery and best pose).
  void step(double forward_m, double lateral_m, double dtheta_rad);
  // Excitation, inhibition, global inhibition and normalisation only.
  void attractor();
  void inject(const PoseCellPose& at, double energy);
  double at(int x, int y, int th) const { return p_[idx(x, y, th)]; }
  const std::vector<double>& cells() const { return p_; }

 private:
  std::size_t idx(int x, int y, int th) const;
  std::vector<double> convolve(const std::vector<double>& in, const std::vector<double>& kernel, int dim) const;

  PoseCellParams params_;
  Mode mode_;
  int dxy_, dth_;
  std::vector<double> p_;
  std::vector<double> we_, wi_;  // full 3-D kernels, normalised to sum 1
};

}  // namespace lodestone
