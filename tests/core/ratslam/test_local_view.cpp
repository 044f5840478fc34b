// Local views: the magnetic view's thresholds, recency and log-domain weight; heading-invariant
// components; distance-resampled sequence templates; the replayed template stream.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ratslam/local_view.h"
#include "ratslam/magnetic_local_view.h"

using namespace lodestone;

namespace {

RawSample reading(double x, double y, double z) {
  RawSample s;
  s.mag = Vec3(x, y, z);
  return s;
}

ViewOutput see(MagneticLocalView& lv, std::size_t index, const RawSample& s, double distance = 0) {
  const auto out = lv.on_sample({index, 0.1 * double(index), &s, distance});
  EXPECT_TRUE(out.has_value());
  return out.value_or(ViewOutput{});
}

}  // namespace

TEST(MagneticLocalView, WeightIsTheProductOfGaussianKernels) {
  MagneticLocalView lv(LocalViewParams{});
  const double a[3] = {10, 20, -40}, b[3] = {10.5, 19.0, -40.2};
  const double s2 = 0.67 * 0.67;
  const double expected = std::exp(-0.25 / (2 * s2)) * std::exp(-1.0 / (2 * s2)) * std::exp(-0.04 / (2 * s2));
  EXPECT_NEAR(std::exp(lv.log_weight(a, b)), expected, 1e-12);
  EXPECT_DOUBLE_EQ(lv.log_weight(a, a), 0.0);
}

TEST(MagneticLocalView, CreatesAndMatchesAtTheThreshold) {
  LocalViewParams p;
  p.recency_samples = 0;
  MagneticLocalView lv(p);
  // Weight 0.5 is a Euclidean distance of sigma * sqrt(2 ln 2) = 0.789 uT.
  const double limit = 0.67 * std::sqrt(2 * std::log(2.0));
  ViewOutput o = see(lv, 0, reading(10, 20, -40));
  EXPECT_TRUE(o.created);
  EXPECT_EQ(o.template_id, 0u);
  o = see(lv, 2, reading(10 + 0.98 * limit, 20, -40));
  EXPECT_FALSE(o.created);
  EXPECT_EQ(o.template_id, 0u);
  EXPECT_GT(o.best_weight, 0.5);
  o = see(lv, 4, reading(10, 20 + 0.6 * limit, -40 - 0.81 * limit));  // 1.008 limit, split over two axes
  EXPECT_TRUE(o.created);
  EXPECT_EQ(o.template_id, 1u);
  EXPECT_LT(o.best_weight, 0.5);
  EXPECT_EQ(lv.template_count(), 2u);
}

TEST(MagneticLocalView, PicksTheBestTemplate) {
  LocalViewParams p;
  p.recency_samples = 0;
  MagneticLocalView lv(p);
  see(lv, 0, reading(0, 0, 0));
  see(lv, 1, reading(1, 0, 0));
  see(lv, 2, reading(2, 0, 0));
  EXPECT_EQ(lv.template_count(), 3u);
  EXPECT_EQ(see(lv, 3, reading(1.1, 0, 0)).template_id, 1u);
  EXPECT_EQ(see(lv, 4, reading(1.9, 0.1, 0)).template_id, 2u);
}

// Templates created within the last recency_samples steps are not candidates: standing still,
// each reading makes a new template until the first one is old enough, then matches it.
TEST(MagneticLocalView, RecentTemplatesAreNotCandidates) {
  LocalViewParams p;  // recency 40 (Table XII)
  MagneticLocalView lv(p);
  const RawSample r = reading(5, 5, 5);
  for (std::size_t k = 0; k <= 40; ++k) {
    const ViewOutput o = see(lv, k, r);
    EXPECT_TRUE(o.created) << k;
    EXPECT_EQ(o.template_id, k);
  }
  const ViewOutput o = see(lv, 41, r);
  EXPECT_FALSE(o.created);
  EXPECT_EQ(o.template_id, 0u);  // ties keep the oldest template
  EXPECT_EQ(lv.created_at(40), 40u);
}

TEST(MagneticLocalView, SensorFrameViewIsHeadingDependentInvariantViewIsNot) {
  // The same field seen by a level device facing two ways: X', Y' swap, H and Z do not change.
  const Vec3 field_world(20, 0, -40);
  auto device = [&](double yaw) {
    RawSample s;
    s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
    s.mag = s.orientation->conjugate() * field_world;
    return s;
  };
  const RawSample a = device(0.0), b = device(std::numbers::pi / 2);
  LocalViewParams p;
  p.recency_samples = 0;
  MagneticLocalView xyz(p);
  see(xyz, 0, a);
  EXPECT_TRUE(see(xyz, 1, b).created);
  p.components = ViewComponents::TiltHz;
  MagneticLocalView hz(p);
  see(hz, 0, a);
  const ViewOutput o = see(hz, 1, b);
  EXPECT_FALSE(o.created);
  EXPECT_NEAR(o.best_weight, 1.0, 1e-9);
  const std::vector<double> v = hz.reading_values(a);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0], 20.0, 1e-9);  // H
  EXPECT_NEAR(v[1], 40.0, 1e-9);  // Z, positive down
}

TEST(MagneticLocalView, InvariantViewNeedsGravity) {
  LocalViewParams p;
  p.components = ViewComponents::TiltFhz;
  MagneticLocalView lv(p);
  const RawSample r = reading(1, 2, 3);  // no orientation, no accelerometer
  EXPECT_FALSE(lv.on_sample({0, 0, &r, 0}).has_value());
  EXPECT_EQ(lv.rejected(), 1u);
  EXPECT_FALSE(lv.on_sample({1, 0, nullptr, 0}).has_value());
}

// A sequence template is resampled by distance, so the same stretch of field walked at two
// speeds gives the same template; it needs (length - 1) * spacing of path before its first output.
TEST(MagneticLocalView, SequenceTemplatesAreResampledByDistance) {
  LocalViewParams p;
  p.sequence_length = 5;
  p.sequence_spacing_m = 0.5;
  p.recency_samples = 0;
  p.sigma_ut = 0.1;  // a sequence shifted by one 0.1 m step must not match
  p.components = ViewComponents::F;
  MagneticLocalView lv(p);
  auto field = [](double s) { return 45 + 5 * std::sin(1.3 * s); };
  std::size_t k = 0;
  std::optional<ViewOutput> at_6m;
  // First pass: 0.1 m per step.
  for (int i = 0; i <= 60; ++i, ++k) {
    const double s = i / 10.0;
    const RawSample r = reading(field(s), 0, 0);
    const auto out = lv.on_sample({k, 0, &r, s});
    EXPECT_EQ(out.has_value(), i >= 20) << s;
    if (out) at_6m = out;
  }
  ASSERT_TRUE(at_6m && at_6m->created);
  const std::size_t id_6m = at_6m->template_id;
  // Second pass over the same field at 0.25 m per step, after 20 m of other path.
  std::optional<ViewOutput> again;
  for (int j = 0; j <= 24; ++j, ++k) {
    const double s = j / 4.0;
    const RawSample r = reading(field(s), 0, 0);
    again = lv.on_sample({k, 0, &r, 20.0 + s});
  }
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->created);
  EXPECT_EQ(again->template_id, id_6m);
  EXPECT_GT(again->best_weight, 0.99);
  EXPECT_EQ(lv.template_values(id_6m).size(), 5u);
}

TEST(TemplateStreamLocalView, ReplaysIdsAndMarksFirstSightings) {
  std::vector<std::optional<StreamView>> views = {StreamView{0, 0.0}, StreamView{0, 0.0}, std::nullopt,
                                                  StreamView{3, 0.25}, StreamView{0, 0.0}};
  TemplateStreamLocalView lv(views);
  auto a = lv.on_sample({0, 0, nullptr, 0});
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->created);
  EXPECT_FALSE(lv.on_sample({1, 0, nullptr, 0})->created);
  EXPECT_FALSE(lv.on_sample({2, 0, nullptr, 0}).has_value());
  auto d = lv.on_sample({3, 0, nullptr, 0});
  EXPECT_TRUE(d->created);
  EXPECT_EQ(d->template_id, 3u);
  EXPECT_DOUBLE_EQ(d->rel_rad, 0.25);
  EXPECT_FALSE(lv.on_sample({4, 0, nullptr, 0})->created);
  EXPECT_FALSE(lv.on_sample({9, 0, nullptr, 0}).has_value());
  EXPECT_EQ(lv.template_count(), 2u);
}
