// The dense pose-cell step, written for clarity rather than speed: 3-D kernels built from the
// Gaussian formula, circular convolution by index arithmetic, path integration cell by cell.
#include "ratslam/naive_pose_cells.h"

#include <cmath>
#include <numbers>

namespace lodestone {

namespace {

std::vector<double> kernel3(int dim, double sd) {
  std::vector<double> k(static_cast<size_t>(dim) * dim * dim);
  const int r = dim / 2;
  double sum = 0;
  for (int a = 0; a < dim; ++a)
    for (int b = 0; b < dim; ++b)
      for (int c = 0; c < dim; ++c) {
        const double d2 = double((a - r) * (a - r) + (b - r) * (b - r) + (c - r) * (c - r));
        const double v = std::exp(-d2 / (2 * sd * sd));
        k[(static_cast<size_t>(a) * dim + b) * dim + c] = v;
        sum += v;
      }
  for (double& v : k) v /= sum;
  return k;
}

int wrap(int i, int dim) { return ((i % dim) + dim) % dim; }

}  // namespace

NaivePoseCells::NaivePoseCells(const PoseCellParams& params, Mode mode)
    : params_(params), mode_(mode), dxy_(params.dim_xy), dth_(params.dim_th) {
  p_.assign(static_cast<size_t>(dxy_) * dxy_ * dth_, 0.0);
  p_[idx(dxy_ / 2, dxy_ / 2, dth_ / 2)] = 1.0;
  we_ = kernel3(params.exc_dim, params.exc_sd);
  wi_ = kernel3(params.inh_dim, params.inh_sd);
}

std::size_t NaivePoseCells::idx(int x, int y, int th) const {
  return (static_cast<size_t>(wrap(th, dth_)) * dxy_ + wrap(y, dxy_)) * dxy_ + wrap(x, dxy_);
}

// Circular convolution with a dim^3 kernel indexed [th][y][x] offsets.
std::vector<double> NaivePoseCells::convolve(const std::vector<double>& in, const std::vector<double>& k, int dim) const {
  std::vector<double> out(in.size(), 0.0);
  const int r = dim / 2;
  for (int t = 0; t < dth_; ++t)
    for (int y = 0; y < dxy_; ++y)
      for (int x = 0; x < dxy_; ++x) {
        if (mode_ == Mode::DenseGather) {
          double s = 0;
          for (int a = 0; a < dim; ++a)
            for (int b = 0; b < dim; ++b)
              for (int c = 0; c < dim; ++c)
                s += k[(static_cast<size_t>(a) * dim + b) * dim + c] * in[idx(x - (c - r), y - (b - r), t - (a - r))];
          out[idx(x, y, t)] = s;
        } else {
          const double v = in[idx(x, y, t)];
          if (v == 0.0) continue;
          for (int a = 0; a < dim; ++a)
            for (int b = 0; b < dim; ++b)
              for (int c = 0; c < dim; ++c)
                out[idx(x + c - r, y + b - r, t + a - r)] += k[(static_cast<size_t>(a) * dim + b) * dim + c] * v;
        }
      }
  return out;
}

void NaivePoseCells::attractor() {
  const std::vector<double> e = convolve(p_, we_, params_.exc_dim);
  const std::vector<double> i = convolve(e, wi_, params_.inh_dim);
  double sum = 0;
  for (size_t c = 0; c < p_.size(); ++c) {
    const double v = e[c] - i[c] - params_.global_inhib;
    p_[c] = v > 0 ? v : 0.0;
    sum += p_[c];
  }
  if (sum > 0)
    for (double& v : p_) v /= sum;
}

void NaivePoseCells::step(double forward_m, double lateral_m, double dtheta_rad) {
  attractor();
  const double cth = 2 * std::numbers::pi / dth_;
  // Translation: each layer's cells move by (dx, dy) cells, split bilinearly.
  std::vector<double> moved(p_.size(), 0.0);
  for (int t = 0; t < dth_; ++t) {
    const double a = t * cth;
    const double dx = (forward_m * std::cos(a) - lateral_m * std::sin(a)) / params_.cell_size_m;
    const double dy = (forward_m * std::sin(a) + lateral_m * std::cos(a)) / params_.cell_size_m;
    const int ix = static_cast<int>(std::floor(dx)), iy = static_cast<int>(std::floor(dy));
    const double fx = dx - ix, fy = dy - iy;
    for (int y = 0; y < dxy_; ++y)
      for (int x = 0; x < dxy_; ++x) {
        const double v = p_[idx(x, y, t)];
        if (v == 0.0) continue;
        moved[idx(x + ix, y + iy, t)] += v * (1 - fx) * (1 - fy);
        moved[idx(x + ix + 1, y + iy, t)] += v * fx * (1 - fy);
        moved[idx(x + ix, y + iy + 1, t)] += v * (1 - fx) * fy;
        moved[idx(x + ix + 1, y + iy + 1, t)] += v * fx * fy;
      }
  }
  // Rotation: every column shifts by r theta cells, split between floor(r) and floor(r) + 1.
  const double r = dtheta_rad / cth;
  const int ir = static_cast<int>(std::floor(r));
  const double fr = r - ir;
  std::fill(p_.begin(), p_.end(), 0.0);
  for (int t = 0; t < dth_; ++t)
    for (int y = 0; y < dxy_; ++y)
      for (int x = 0; x < dxy_; ++x) {
        const double v = moved[idx(x, y, t)];
        if (v == 0.0) continue;
        p_[idx(x, y, t + ir)] += v * (1 - fr);
        p_[idx(x, y, t + ir + 1)] += v * fr;
      }
}

void NaivePoseCells::inject(const PoseCellPose& at, double energy) {
  const int x0 = static_cast<int>(std::floor(at.x)), y0 = static_cast<int>(std::floor(at.y));
  const int t0 = static_cast<int>(std::floor(at.th));
  const double fx = at.x - x0, fy = at.y - y0, ft = at.th - t0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        p_[idx(x0 + i, y0 + j, t0 + k)] += energy * (i ? fx : 1 - fx) * (j ? fy : 1 - fy) * (k ? ft : 1 - ft);
}

}  // namespace lodestone
