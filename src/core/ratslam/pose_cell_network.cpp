// Pose cell network step: a sparse, separable re-derivation of the CAN dynamics. Only boxes around
// the active cells are convolved, and the 3-D Gaussians are applied as three 1-D passes.
#include "ratslam/pose_cell_network.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lodestone {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A 1-D Gaussian of `dim` taps (odd) and standard deviation `sd`, summing to 1. The isotropic 3-D
// kernel normalised to unit sum is exactly the outer product of three of these.
std::vector<double> gaussian_taps(int dim, double sd) {
  std::vector<double> g(static_cast<size_t>(dim));
  const int r = dim / 2;
  double sum = 0;
  for (int i = 0; i < dim; ++i) {
    const double d = i - r;
    g[static_cast<size_t>(i)] = std::exp(-d * d / (2.0 * sd * sd));
    sum += g[static_cast<size_t>(i)];
  }
  for (double& v : g) v /= sum;
  return g;
}

// Full 1-D convolution: the kernel of applying a then b.
std::vector<double> compose(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

int wrap_index(long long i, int dim) {
  long long m = i % dim;
  if (m < 0) m += dim;
  return static_cast<int>(m);
}

// Signed shortest difference a - b on a ring of `dim` cells, in [-dim/2, dim/2].
double ring_diff(double a, double b, int dim) {
  double d = std::fmod(a - b, static_cast<double>(dim));
  if (d > dim / 2.0) d -= dim;
  if (d < -dim / 2.0) d += dim;
  return d;
}

double wrap_coord(double v, int dim) {
  double m = std::fmod(v, static_cast<double>(dim));
  if (m < 0) m += dim;
  if (m >= dim) m -= dim;  // fmod of a tiny negative can round up to dim
  return m;
}

// The circular mean of a marginal over a ring, in cell units; `fallback` when it is undefined.
double circular_mean(const std::vector<double>& m, const std::vector<double>& s, const std::vector<double>& c,
                     double fallback) {
  double ss = 0, cc = 0;
  for (size_t i = 0; i < m.size(); ++i) {
    ss += s[i] * m[i];
    cc += c[i] * m[i];
  }
  if (ss == 0 && cc == 0) return fallback;
  const int dim = static_cast<int>(m.size());
  return wrap_coord(std::atan2(ss, cc) * dim / kTwoPi, dim);
}

}  // namespace

PoseCellNetwork::PoseCellNetwork(const PoseCellParams& params) : p_(params) {
  RatSlamParams all;
  all.pose_cells = params;
  validate(all);
  dxy_ = p_.dim_xy;
  dth_ = p_.dim_th;
  ge_ = gaussian_taps(p_.exc_dim, p_.exc_sd);
  gc_ = compose(gaussian_taps(p_.inh_dim, p_.inh_sd), ge_);
  pad_ = static_cast<int>(gc_.size()) / 2;
  auto ring = [](int dim, std::vector<double>& s, std::vector<double>& c) {
    s.resize(static_cast<size_t>(dim));
    c.resize(static_cast<size_t>(dim));
    for (int i = 0; i < dim; ++i) {
      s[static_cast<size_t>(i)] = std::sin(kTwoPi * i / dim);
      c[static_cast<size_t>(i)] = std::cos(kTwoPi * i / dim);
    }
  };
  ring(dxy_, sin_xy_, cos_xy_);
  ring(dth_, sin_th_, cos_th_);
  const size_t n = static_cast<size_t>(dxy_) * dxy_ * dth_;
  for (Buffer& b : bufs_) {
    b.v.assign(n, 0.0);
    b.stamp.assign(n, 0);
    b.list.reserve(1024);
  }
  occ_x_.assign(static_cast<size_t>(dxy_), 0);
  occ_y_.assign(static_cast<size_t>(dxy_), 0);
  occ_t_.assign(static_cast<size_t>(dth_), 0);
  ivx_.assign(static_cast<size_t>(dxy_), -1);
  ivy_.assign(static_cast<size_t>(dxy_), -1);
  ivt_.assign(static_cast<size_t>(dth_), -1);
  mx_.assign(static_cast<size_t>(dxy_), 0.0);
  my_.assign(static_cast<size_t>(dxy_), 0.0);
  mt_.assign(static_cast<size_t>(dth_), 0.0);
  reset();
}

void PoseCellNetwork::reset() {
  clear(cur());
  clear(nxt());
  seed(dxy_ / 2, dxy_ / 2, dth_ / 2);
  best_ = {static_cast<double>(dxy_ / 2), static_cast<double>(dxy_ / 2), static_cast<double>(dth_ / 2)};
  templates_.clear();
  vt_msgs_ = 0;
  created_ = 0;
  prev_vt_.reset();
  counters_ = {};
  last_fast_ = last_recovered_ = false;
}

void PoseCellNetwork::new_generation(Buffer& b) {
  if (++b.gen == 0) {  // wrapped after 2^32 stages: forget all stamps once
    std::fill(b.stamp.begin(), b.stamp.end(), 0);
    b.gen = 1;
  }
}

void PoseCellNetwork::add_to(Buffer& b, std::uint32_t cell, double value) {
  if (b.stamp[cell] != b.gen) {
    b.stamp[cell] = b.gen;
    b.list.push_back(cell);
    b.v[cell] = value;
  } else {
    b.v[cell] += value;
  }
}

void PoseCellNetwork::clear(Buffer& b) {
  for (std::uint32_t c : b.list) b.v[c] = 0.0;
  b.list.clear();
  new_generation(b);
}

void PoseCellNetwork::seed(int x, int y, int th) {
  clear(cur());
  add_to(cur(), index(wrap_index(x, dxy_), wrap_index(y, dxy_), wrap_index(th, dth_)), 1.0);
}

void PoseCellNetwork::step(double forward_m, double lateral_m, double dtheta_rad) {
  if (!std::isfinite(forward_m) || !std::isfinite(lateral_m) || !std::isfinite(dtheta_rad))
    throw std::invalid_argument("pose cell step: odometry must be finite");
  ++counters_.steps;
  excite_and_inhibit();
  path_integrate(forward_m, lateral_m, dtheta_rad);
  find_best();
}

// Splits the circle of `dim` coordinates into intervals covering every occupied one; occupied
// runs closer than 2 * pad are merged, because their convolution boxes would overlap anyway.
void PoseCellNetwork::intervals(const std::vector<char>& occupied, int dim, std::vector<Interval>& out) const {
  out.clear();
  const int merge_gap = 2 * pad_;
  int i = 0;
  while (i < dim) {
    if (!occupied[static_cast<size_t>(i)]) {
      ++i;
      continue;
    }
    int e = i;
    while (e + 1 < dim && occupied[static_cast<size_t>(e + 1)]) ++e;
    if (!out.empty() && i - (out.back().start + out.back().len) < merge_gap) {
      out.back().len = e - out.back().start + 1;
    } else {
      out.push_back({i, e - i + 1});
    }
    i = e + 1;
  }
  if (out.size() >= 2) {
    // The gap across the wrap, from the end of the last interval to the start of the first.
    const Interval& last = out.back();
    const int wrap_gap = dim - (last.start + last.len) + out.front().start;
    if (wrap_gap < merge_gap) {
      const int len = dim - last.start + out.front().start + out.front().len;
      out.front() = {last.start, std::min(len, dim)};
      out.pop_back();
    }
  }
}

// Excitation minus inhibition of the current activity, as E - C with E = gE^3 * P and
// C = (gI * gE)^3 * P (the reference's inhibition acts on the excited activity, and Gaussian
// convolutions compose), then global inhibition with clipping and normalisation.
void PoseCellNetwork::excite_and_inhibit() {
  Buffer& in = cur();
  Buffer& out = nxt();
  clear(out);
  for (std::uint32_t c : in.list) {
    occ_x_[c % dxy_] = 1;
    occ_y_[(c / dxy_) % dxy_] = 1;
    occ_t_[c / (dxy_ * dxy_)] = 1;
  }
  intervals(occ_x_, dxy_, ix_);
  intervals(occ_y_, dxy_, iy_);
  intervals(occ_t_, dth_, it_);
  std::fill(occ_x_.begin(), occ_x_.end(), 0);
  std::fill(occ_y_.begin(), occ_y_.end(), 0);
  std::fill(occ_t_.begin(), occ_t_.end(), 0);
  auto label = [](const std::vector<Interval>& iv, int dim, std::vector<int>& lab) {
    for (size_t k = 0; k < iv.size(); ++k)
      for (int j = 0; j < iv[k].len; ++j) lab[static_cast<size_t>(wrap_index(iv[k].start + j, dim))] = static_cast<int>(k);
  };
  label(ix_, dxy_, ivx_);
  label(iy_, dxy_, ivy_);
  label(it_, dth_, ivt_);
  const size_t nbox = ix_.size() * iy_.size() * it_.size();
  if (box_cells_.size() < nbox) box_cells_.resize(nbox);
  for (size_t k = 0; k < nbox; ++k) box_cells_[k].clear();
  for (std::uint32_t c : in.list) {
    const size_t bx = static_cast<size_t>(ivx_[c % dxy_]);
    const size_t by = static_cast<size_t>(ivy_[(c / dxy_) % dxy_]);
    const size_t bt = static_cast<size_t>(ivt_[c / (dxy_ * dxy_)]);
    box_cells_[bx + ix_.size() * (by + iy_.size() * bt)].push_back(c);
  }
  size_t boxes = 0;
  for (size_t k = 0; k < nbox; ++k) boxes += box_cells_[k].empty() ? 0 : 1;
  // One box that does not fold onto itself writes every cell once, so global inhibition and
  // clipping can be applied as it is written (the common case: a single packet).
  const bool direct = boxes == 1 && ix_[0].len + 2 * pad_ <= dxy_ && iy_[0].len + 2 * pad_ <= dxy_ &&
                      it_[0].len + 2 * pad_ <= dth_;
  double mass = 0;
  for (size_t bt = 0; bt < it_.size(); ++bt)
    for (size_t by = 0; by < iy_.size(); ++by)
      for (size_t bx = 0; bx < ix_.size(); ++bx) {
        const auto& cells = box_cells_[bx + ix_.size() * (by + iy_.size() * bt)];
        if (cells.empty()) continue;
        const int nx = ix_[bx].len, ny = iy_[by].len, nt = it_[bt].len;
        const int sx = ix_[bx].start, sy = iy_[by].start, st = it_[bt].start;
        box_in_.assign(static_cast<size_t>(nx) * ny * nt, 0.0);
        row_used_.assign(static_cast<size_t>(ny) * nt, 0);
        for (std::uint32_t c : cells) {
          const int ux = wrap_index(static_cast<int>(c % dxy_) - sx, dxy_);
          const int uy = wrap_index(static_cast<int>((c / dxy_) % dxy_) - sy, dxy_);
          const int ut = wrap_index(static_cast<int>(c / (dxy_ * dxy_)) - st, dth_);
          box_in_[(static_cast<size_t>(ut) * ny + uy) * nx + ux] = in.v[c];
          row_used_[static_cast<size_t>(ut) * ny + uy] = 1;
        }
        convolve_box(nx, ny, nt, sx, sy, st, direct, mass);
      }
  // The input is consumed: clear it now so its cells can be reused below.
  clear(in);
  if (!direct) {
    // Global inhibition, clipping at zero, and the mass for normalisation.
    size_t kept = 0;
    for (std::uint32_t c : out.list) {
      const double v = out.v[c] - p_.global_inhib;
      if (v > 0) {
        out.v[c] = v;
        out.list[kept++] = c;
        mass += v;
      } else {
        out.v[c] = 0.0;
        out.stamp[c] = 0;
      }
    }
    out.list.resize(kept);
  }
  cur_ = 1 - cur_;
  last_recovered_ = false;
  if (!(mass > 0) || !std::isfinite(mass)) {
    // All activity fell below the global inhibition (or overflowed): restart from the last
    // estimate rather than stop; the caller sees it in counters().recoveries.
    ++counters_.recoveries;
    last_recovered_ = true;
    seed(static_cast<int>(std::lround(best_.x)), static_cast<int>(std::lround(best_.y)),
         static_cast<int>(std::lround(best_.th)));
    return;
  }
  const double inv = 1.0 / mass;
  for (std::uint32_t c : cur().list) cur().v[c] *= inv;
}

// Dense separable convolution of one box (box_in_, nx * ny * nt at global start sx, sy, st) with
// both kernels; the difference is added into the next buffer with wrap-around. The output box is
// the input grown by pad_ on every side.
void PoseCellNetwork::convolve_box(int nx, int ny, int nt, int sx, int sy, int st, bool direct, double& mass) {
  const int p = pad_;
  const int NX = nx + 2 * p, NY = ny + 2 * p, NT = nt + 2 * p;
  const size_t plane = static_cast<size_t>(NX) * NY;
  box_out_.assign(plane * NT, 0.0);
  auto run = [&](const std::vector<double>& g, double sign, std::vector<double>& t1, std::vector<double>& t2) {
    const int r = static_cast<int>(g.size()) / 2;
    const int o = p - r;
    const int taps = static_cast<int>(g.size());
    t1.assign(static_cast<size_t>(NX) * ny * nt, 0.0);
    t2.assign(plane * nt, 0.0);
    // x pass: rows of the input into rows of t1 (x grown by p on each side).
    for (int t = 0; t < nt; ++t)
      for (int y = 0; y < ny; ++y) {
        const size_t row = static_cast<size_t>(t) * ny + y;
        if (!row_used_[row]) continue;
        const double* src = &box_in_[row * nx];
        double* dst = &t1[row * NX + o];
        for (int j = 0; j < taps; ++j) {
          const double gj = g[static_cast<size_t>(j)];
          double* d = dst + j;
          for (int x = 0; x < nx; ++x) d[x] += gj * src[x];
        }
      }
    // y pass: whole rows of t1 into rows of t2.
    for (int t = 0; t < nt; ++t)
      for (int y = 0; y < ny; ++y) {
        if (!row_used_[static_cast<size_t>(t) * ny + y]) continue;
        const double* src = &t1[(static_cast<size_t>(t) * ny + y) * NX];
        for (int j = 0; j < taps; ++j) {
          const double gj = g[static_cast<size_t>(j)];
          double* d = &t2[(static_cast<size_t>(t) * NY + y + o + j) * NX];
          for (int x = 0; x < NX; ++x) d[x] += gj * src[x];
        }
      }
    // theta pass: whole planes of t2 into planes of the output, with the kernel's sign.
    for (int t = 0; t < nt; ++t) {
      bool used = false;
      for (int y = 0; y < ny && !used; ++y) used = row_used_[static_cast<size_t>(t) * ny + y] != 0;
      if (!used) continue;
      const double* src = &t2[static_cast<size_t>(t) * plane];
      for (int j = 0; j < taps; ++j) {
        const double gj = sign * g[static_cast<size_t>(j)];
        double* d = &box_out_[static_cast<size_t>(t + o + j) * plane];
        for (size_t k = 0; k < plane; ++k) d[k] += gj * src[k];
      }
    }
  };
  run(ge_, 1.0, t1e_, t2e_);
  run(gc_, -1.0, t1c_, t2c_);
  // Add the box into the next buffer; coordinates wrap (a box wider than the network folds onto itself).
  Buffer& out = nxt();
  gx_.resize(static_cast<size_t>(NX));
  for (int u = 0; u < NX; ++u) gx_[static_cast<size_t>(u)] = static_cast<std::uint32_t>(wrap_index(sx - p + u, dxy_));
  const double phi = p_.global_inhib;
  for (int w = 0; w < NT; ++w) {
    const int gt = wrap_index(st - p + w, dth_);
    for (int v = 0; v < NY; ++v) {
      const int gy = wrap_index(sy - p + v, dxy_);
      const double* row = &box_out_[(static_cast<size_t>(w) * NY + v) * NX];
      const std::uint32_t base = index(0, gy, gt);
      if (direct) {
        for (int u = 0; u < NX; ++u) {
          const double val = row[u] - phi;
          if (val > 0) {
            add_to(out, base + gx_[static_cast<size_t>(u)], val);
            mass += val;
          }
        }
      } else {
        for (int u = 0; u < NX; ++u)
          if (row[u] != 0.0) add_to(out, base + gx_[static_cast<size_t>(u)], row[u]);
      }
    }
  }
}

// Translation of every theta layer along its own direction, then rotation in theta, as one
// scatter of each active cell into at most 8 cells. Bilinear splitting with floor() keeps all
// weights non-negative for any shift, so negative speeds and fast steps stay mass-conserving.
void PoseCellNetwork::path_integrate(double forward_m, double lateral_m, double dtheta_rad) {
  const double cth = kTwoPi / dth_;
  const double r_cells = dtheta_rad / cth;
  const double s_cells = std::hypot(forward_m, lateral_m) / p_.cell_size_m;
  last_fast_ = s_cells > 1.0 || std::abs(r_cells) > 1.0;
  if (last_fast_) ++counters_.fast_steps;
  if (forward_m == 0.0 && lateral_m == 0.0 && dtheta_rad == 0.0) return;

  struct Shift {
    int ox[2], oy[2];
    double w[4];  // (0,0), (1,0), (0,1), (1,1)
  };
  std::vector<Shift> shifts(static_cast<size_t>(dth_));
  for (int k = 0; k < dth_; ++k) {
    const double a = k * cth;
    const double dx = std::fmod((forward_m * std::cos(a) - lateral_m * std::sin(a)) / p_.cell_size_m, double(dxy_));
    const double dy = std::fmod((forward_m * std::sin(a) + lateral_m * std::cos(a)) / p_.cell_size_m, double(dxy_));
    const double fx = std::floor(dx), fy = std::floor(dy);
    const double ax = dx - fx, ay = dy - fy;
    Shift& s = shifts[static_cast<size_t>(k)];
    s.ox[0] = wrap_index(static_cast<long long>(fx), dxy_);
    s.ox[1] = wrap_index(static_cast<long long>(fx) + 1, dxy_);
    s.oy[0] = wrap_index(static_cast<long long>(fy), dxy_);
    s.oy[1] = wrap_index(static_cast<long long>(fy) + 1, dxy_);
    s.w[0] = (1 - ax) * (1 - ay);
    s.w[1] = ax * (1 - ay);
    s.w[2] = (1 - ax) * ay;
    s.w[3] = ax * ay;
  }
  const double r = std::fmod(r_cells, double(dth_));
  const double fr = std::floor(r);
  const double ar = r - fr;
  const int ot[2] = {wrap_index(static_cast<long long>(fr), dth_), wrap_index(static_cast<long long>(fr) + 1, dth_)};
  const double wt[2] = {1 - ar, ar};

  Buffer& in = cur();
  Buffer& out = nxt();
  clear(out);
  for (std::uint32_t c : in.list) {
    const double v = in.v[c];
    const int x = static_cast<int>(c % dxy_);
    const int y = static_cast<int>((c / dxy_) % dxy_);
    const int t = static_cast<int>(c / (dxy_ * dxy_));
    const Shift& s = shifts[static_cast<size_t>(t)];
    for (int b = 0; b < 2; ++b) {
      int yy = y + s.oy[b];
      if (yy >= dxy_) yy -= dxy_;
      for (int a = 0; a < 2; ++a) {
        const double wxy = s.w[a + 2 * b];
        if (wxy == 0.0) continue;
        int xx = x + s.ox[a];
        if (xx >= dxy_) xx -= dxy_;
        for (int k = 0; k < 2; ++k) {
          if (wt[k] == 0.0) continue;
          int tt = t + ot[k];
          if (tt >= dth_) tt -= dth_;
          add_to(out, index(xx, yy, tt), v * wxy * wt[k]);
        }
      }
    }
  }
  clear(in);
  cur_ = 1 - cur_;
}

void PoseCellNetwork::find_best() {
  const Buffer& b = cur();
  if (b.list.empty()) return;
  std::uint32_t arg = b.list.front();
  double vmax = b.v[arg];
  for (std::uint32_t c : b.list) {
    const double v = b.v[c];
    if (v > vmax || (v == vmax && c < arg)) {
      vmax = v;
      arg = c;
    }
  }
  const int bx = static_cast<int>(arg % dxy_), by = static_cast<int>((arg / dxy_) % dxy_);
  const int bt = static_cast<int>(arg / (dxy_ * dxy_));
  const int w = p_.cells_to_avg;
  auto within = [w](int a, int centre, int dim) {
    int d = a - centre;
    if (d > dim / 2) d -= dim;
    if (d < -(dim / 2)) d += dim;
    return std::abs(d) <= w;
  };
  for (std::uint32_t c : b.list) {
    const int x = static_cast<int>(c % dxy_), y = static_cast<int>((c / dxy_) % dxy_);
    const int t = static_cast<int>(c / (dxy_ * dxy_));
    if (!within(x, bx, dxy_) || !within(y, by, dxy_) || !within(t, bt, dth_)) continue;
    mx_[static_cast<size_t>(x)] += b.v[c];
    my_[static_cast<size_t>(y)] += b.v[c];
    mt_[static_cast<size_t>(t)] += b.v[c];
  }
  best_.x = circular_mean(mx_, sin_xy_, cos_xy_, bx);
  best_.y = circular_mean(my_, sin_xy_, cos_xy_, by);
  best_.th = circular_mean(mt_, sin_th_, cos_th_, bt);
  std::fill(mx_.begin(), mx_.end(), 0.0);
  std::fill(my_.begin(), my_.end(), 0.0);
  std::fill(mt_.begin(), mt_.end(), 0.0);
}

void PoseCellNetwork::inject(const PoseCellPose& at, double energy) {
  if (!(energy > 0) || !std::isfinite(energy)) return;
  const double x = wrap_coord(at.x, dxy_), y = wrap_coord(at.y, dxy_), t = wrap_coord(at.th, dth_);
  const double fx = std::floor(x), fy = std::floor(y), ft = std::floor(t);
  const double ax = x - fx, ay = y - fy, at_ = t - ft;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const double w = (i ? ax : 1 - ax) * (j ? ay : 1 - ay) * (k ? at_ : 1 - at_);
        if (w == 0.0) continue;
        add_to(cur(), index(wrap_index(static_cast<long long>(fx) + i, dxy_), wrap_index(static_cast<long long>(fy) + j, dxy_),
                            wrap_index(static_cast<long long>(ft) + k, dth_)),
               energy * w);
      }
}

double PoseCellNetwork::decay_at(const Template& t, std::uint64_t msg) const {
  const double restored = t.decay - p_.vt_restore * static_cast<double>(msg - t.decay_msg);
  return std::max(restored, p_.vt_active_decay);
}

bool PoseCellNetwork::on_view_template(std::size_t id, double rel_rad) {
  if (!std::isfinite(rel_rad)) throw std::invalid_argument("view template: relative angle must be finite");
  const std::uint64_t msg = ++vt_msgs_;
  if (id >= templates_.size()) templates_.resize(id + 1);
  Template& t = templates_[id];
  bool injected = false;
  if (!t.known) {
    t.known = true;
    t.pose = best_;
    t.decay = p_.vt_active_decay;
    t.decay_msg = msg;
    t.order = created_++;
    ++counters_.templates;
  } else {
    // Restores of the messages since its last update are applied lazily: max(d - n r, floor) is
    // what n single restores give.
    double d = decay_at(t, msg - 1);
    if (prev_vt_ && *prev_vt_ == id) d += p_.vt_active_decay;
    const std::uint64_t younger = created_ - 1 - t.order;  // templates created after this one
    if (younger >= static_cast<std::uint64_t>(p_.vt_inject_min_age)) {
      const double energy = p_.vt_inject_energy * (p_.vt_decay_ceiling - std::exp(p_.vt_decay_gain * d)) /
                            p_.vt_decay_ceiling;
      if (energy > 0) {
        PoseCellPose at = t.pose;
        at.th += rel_rad * dth_ / kTwoPi;
        inject(at, energy);
        ++counters_.injections;
        injected = true;
      }
    }
    t.decay = std::max(d - p_.vt_restore, p_.vt_active_decay);
    t.decay_msg = msg;
  }
  prev_vt_ = id;
  return injected;
}

double PoseCellNetwork::best_heading_rad() const { return best_.th * kTwoPi / dth_; }

double pose_cell_distance(const PoseCellPose& a, const PoseCellPose& b, int dim_xy, int dim_th) {
  const double dx = ring_diff(a.x, b.x, dim_xy), dy = ring_diff(a.y, b.y, dim_xy), dt = ring_diff(a.th, b.th, dim_th);
  return std::sqrt(dx * dx + dy * dy + dt * dt);
}

double PoseCellNetwork::activity(int x, int y, int th) const {
  return cur().v[index(wrap_index(x, dxy_), wrap_index(y, dxy_), wrap_index(th, dth_))];
}

double PoseCellNetwork::total_mass() const {
  double s = 0;
  for (std::uint32_t c : cur().list) s += cur().v[c];
  return s;
}

std::vector<double> PoseCellNetwork::xy_projection() const {
  std::vector<double> m(static_cast<size_t>(dxy_) * dxy_, 0.0);
  for (std::uint32_t c : cur().list) m[c % (static_cast<std::uint32_t>(dxy_) * dxy_)] += cur().v[c];
  return m;
}

std::optional<PoseCellPose> PoseCellNetwork::template_pose(std::size_t id) const {
  if (id >= templates_.size() || !templates_[id].known) return std::nullopt;
  return templates_[id].pose;
}

}  // namespace lodestone
