// The RatSLAM loop: determinism, parameters as JSON, the stream format, evaluation, and the real
// Kok-Solin walks (RatSLAM must beat odometry alone on `square` with truth-noise odometry).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "io/io_error.h"
#include "io/walk_csv.h"
#include "ratslam/magnetic_local_view.h"
#include "ratslam/ratslam.h"
#include "ratslam/ratslam_stream.h"
#include "ratslam/ratslam_tuning.h"

using namespace lodestone;

namespace {

constexpr double kPi = std::numbers::pi;

// The benchmark's square loop as a stream: per lap 4 x [200 straight steps at 0.5 m/s, 10
// turning steps of 90 deg in total at 0.25 m/s], dt 0.2 s, the gyro scaled by 1.05, one
// template id per metre of arc length within the lap.
RatSlamStream square_loop_stream(int laps) {
  std::string text = "t,v,w,template_id,rel_rad\n";
  double t = 0, arc = 0;
  const double dt = 0.2, lap_length = 4 * (200 * 0.5 * dt + 10 * 0.25 * dt);
  char line[128];
  for (int lap = 0; lap < laps; ++lap)
    for (int side = 0; side < 4; ++side)
      for (int i = 0; i < 210; ++i) {
        const bool turning = i >= 200;
        const double v = turning ? 0.25 : 0.5, w = turning ? 1.05 * (kPi / 2) / (10 * dt) : 0.0;
        const long id = static_cast<long>(std::floor(std::fmod(arc, lap_length)));
        std::snprintf(line, sizeof line, "%.6f,%.6f,%.9f,%ld,0\n", t, v, w, id);
        text += line;
        t += dt;
        arc += v * dt;
      }
  return parse_ratslam_stream(text, "square-loop");
}

RatSlam run_stream(const RatSlamStream& s, const RatSlamParams& p) {
  RatSlam slam(p, std::make_unique<TemplateStreamLocalView>(s.views));
  run_ratslam(slam, s.t, s.odometry.steps, nullptr);
  return slam;
}

std::filesystem::path dataset(const std::string& name) {
  return std::filesystem::path(LODESTONE_DATASETS) / "kok-solin-1d-magslam" / (name + ".csv");
}

std::vector<std::optional<Point2>> truth_of(const Walk& w) {
  std::vector<std::optional<Point2>> t;
  for (size_t i = 0; i < w.samples.size(); ++i) t.push_back(w.position_of_sample(i));
  return t;
}

}  // namespace

TEST(RatSlamParams, DefaultsAreThePapersTableXII) {
  const RatSlamParams p;
  EXPECT_EQ(p.local_view.match_threshold, 0.5);
  EXPECT_EQ(p.local_view.recency_samples, 40);
  EXPECT_EQ(p.pose_cells.dim_xy, 37);
  EXPECT_EQ(p.pose_cells.vt_inject_energy, 0.03);
  EXPECT_EQ(p.local_view.sigma_ut, 0.67);
  EXPECT_EQ(p.local_view.components, ViewComponents::SensorXyz);
  EXPECT_EQ(p.pose_cells.dim_th, 36);
  EXPECT_EQ(p.pose_cells.global_inhib, 2e-5);
  EXPECT_EQ(p.experience_map.delta_pc_threshold, 2.0);
  EXPECT_EQ(p.experience_map.loops, 10);
}

TEST(RatSlamParams, JsonRoundTripAndPartialFiles) {
  RatSlamParams p;
  p.pose_cells.cell_size_m = 0.3;
  p.local_view.components = ViewComponents::TiltHz;
  p.local_view.sequence_length = 6;
  p.odometry.seed = 123456789;
  const RatSlamParams q = params_from_json(params_to_json(p), "round-trip");
  EXPECT_EQ(params_to_json(q), params_to_json(p));
  EXPECT_EQ(q.local_view.components, ViewComponents::TiltHz);
  EXPECT_EQ(q.odometry.seed, 123456789u);
  const RatSlamParams r = params_from_json(R"({"pose_cells":{"cell_size_m":0.75}})", "partial");
  EXPECT_EQ(r.pose_cells.cell_size_m, 0.75);
  EXPECT_EQ(r.pose_cells.dim_xy, 37);
}

TEST(RatSlamParams, RejectsTyposWrongTypesAndBadValues) {
  EXPECT_THROW(params_from_json(R"({"pose_cells":{"cel_size_m":0.5}})", "f"), IoError);
  EXPECT_THROW(params_from_json(R"({"posecells":{}})", "f"), IoError);
  EXPECT_THROW(params_from_json(R"({"pose_cells":{"dim_xy":3.5}})", "f"), IoError);
  EXPECT_THROW(params_from_json(R"({"local_view":{"components":"xy"}})", "f"), IoError);
  EXPECT_THROW(params_from_json(R"({"pose_cells":{"exc_dim":6}})", "f"), IoError);
  EXPECT_THROW(params_from_json(R"({"local_view":{"match_threshold":0}})", "f"), IoError);
  EXPECT_THROW(params_from_json("[1,2", "f"), IoError);
}

TEST(RatSlamStream, ParsesLinesAndRejectsBadOnes) {
  const RatSlamStream s = parse_ratslam_stream("# comment\nt,v,w,template_id,rel_rad\n0,0.5,0,0,0\n0.2,0.5,0.1,1,0.3\n0.4,0.5,0.1,,\n", "s");
  ASSERT_EQ(s.t.size(), 3u);
  EXPECT_DOUBLE_EQ(s.odometry.steps[1].forward_m, 0.1);
  EXPECT_DOUBLE_EQ(s.odometry.steps[2].dtheta_rad, 0.2 * 0.1);
  ASSERT_TRUE(s.views[1]);
  EXPECT_EQ(s.views[1]->template_id, 1u);
  EXPECT_DOUBLE_EQ(s.views[1]->rel_rad, 0.3);
  EXPECT_FALSE(s.views[2]);
  EXPECT_THROW(parse_ratslam_stream("0,1,0,0\n", "s"), IoError);
  EXPECT_THROW(parse_ratslam_stream("0,1,0,-1,0\n", "s"), IoError);
  EXPECT_THROW(parse_ratslam_stream("1,1,0,0,0\n0,1,0,0,0\n", "s"), IoError);
  EXPECT_THROW(parse_ratslam_stream("0,x,0,0,0\n", "s"), IoError);
  EXPECT_THROW(parse_ratslam_stream("", "s"), IoError);
}

// The back end on its own: the square loop with a 5 % gyro error drifts under dead reckoning,
// and the repeated template ids pull every later lap back onto the first.
TEST(RatSlam, SquareLoopStreamClosesLoops) {
  const RatSlamStream s = square_loop_stream(4);
  RatSlamParams p;
  const RatSlam slam = run_stream(s, p);
  const RatSlamReport r = make_report(slam, {});
  EXPECT_EQ(r.templates, 82u);  // 82 m per lap
  EXPECT_GT(r.loop_closures, 0u);
  EXPECT_GT(r.revisits, 100u);
  EXPECT_TRUE(std::isnan(r.ate_ratslam_m));  // no ground truth
  // Ground truth of the stream: the same loop with the true gyro.
  std::vector<std::optional<Point2>> truth;
  {
    std::vector<OdometryStep> clean = s.odometry.steps;
    for (auto& st : clean) st.dtheta_rad /= 1.05;
    for (const auto& q : integrate_odometry(clean)) truth.push_back(Point2{q.x, q.y});
  }
  const RatSlamReport rt = make_report(slam, truth);
  EXPECT_GT(rt.ate_odometry_m, 3.0);
  EXPECT_LT(rt.ate_ratslam_m, 0.5 * rt.ate_odometry_m) << rt.ate_ratslam_m << " vs " << rt.ate_odometry_m;
}

TEST(RatSlam, SameInputGivesIdenticalOutput) {
  const RatSlamStream s = square_loop_stream(2);
  const RatSlam a = run_stream(s, RatSlamParams{}), b = run_stream(s, RatSlamParams{});
  ASSERT_EQ(a.trace().size(), b.trace().size());
  for (size_t k = 0; k < a.trace().size(); ++k) {
    ASSERT_EQ(a.trace()[k].experience_id, b.trace()[k].experience_id);
    ASSERT_EQ(a.trace()[k].pose_cells, b.trace()[k].pose_cells);
    ASSERT_EQ(a.trace()[k].ratslam.x, b.trace()[k].ratslam.x);
  }
  ASSERT_EQ(a.experience_map().experiences().size(), b.experience_map().experiences().size());
  for (size_t i = 0; i < a.experience_map().experiences().size(); ++i)
    ASSERT_EQ(a.experience_map().experiences()[i].map.y, b.experience_map().experiences()[i].map.y);
}

TEST(RatSlam, FalseMatchesAreMatchedPlacesMoreThanAMetreApart) {
  // Template 0 is created at x = 0 and matched again at x = 5 m and at x = 0.5 m.
  std::vector<std::optional<StreamView>> views = {StreamView{0, 0}, StreamView{1, 0}, StreamView{0, 0}, StreamView{0, 0}};
  RatSlamParams p;
  RatSlam slam(p, std::make_unique<TemplateStreamLocalView>(views));
  for (int k = 0; k < 4; ++k) slam.step({0.1, 0, 0, 0}, nullptr, 0.1 * k);
  const std::vector<std::optional<Point2>> truth = {Point2{0, 0}, Point2{2, 0}, Point2{5, 0}, Point2{0.5, 0}};
  const FalseMatchMarks m = false_matches(slam, truth);
  EXPECT_EQ(m.template_false, (std::vector<char>{0, 0, 1, 0}));
  const RatSlamReport r = make_report(slam, truth);
  EXPECT_EQ(r.template_matches, 2u);
  EXPECT_DOUBLE_EQ(r.false_match_pct, 50.0);
}

// Real data: the Kok-Solin `square` walk (84 m, 7.6 x 4.0 m, several laps) with truth-noise
// odometry and a fixed seed, the paper's local view and parameters (cell size 0.5 m).
TEST(RatSlamRealData, SquareWalkBeatsOdometryAlone) {
  const Walk walk = read_walk_csv(dataset("square"));
  RatSlamParams p;
  const Odometry odo = truth_noise_odometry(walk, p.odometry);
  RatSlam slam(p, make_magnetic_local_view(p.local_view));
  std::vector<double> t;
  for (const auto& s : walk.samples) t.push_back(s.t);
  run_ratslam(slam, t, odo.steps, &walk.samples);
  const RatSlamReport r = make_report(slam, truth_of(walk));
  ASSERT_TRUE(r.has_truth);
  EXPECT_GT(r.loop_closures, 10u);
  EXPECT_GT(r.ate_odometry_m, 0.8);  // the drift of this seed
  EXPECT_LT(r.ate_ratslam_m, 0.7 * r.ate_odometry_m);
  EXPECT_LT(r.false_match_pct, 10.0);
}

TEST(RatSlamTuning, GridExpandsThroughTheParameterLoader) {
  const std::vector<GridAxis> grid =
      parse_grid_json(R"({"local_view.components":["xyz","hz"],"pose_cells.cell_size_m":[0.25,0.5,1]})", "grid");
  std::vector<std::string> labels;
  const std::vector<RatSlamParams> c = expand_grid(RatSlamParams{}, grid, &labels);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(labels[0], "components=xyz cell_size_m=0.25");
  EXPECT_EQ(labels[5], "components=hz cell_size_m=1");
  EXPECT_EQ(c[4].local_view.components, ViewComponents::TiltHz);
  EXPECT_EQ(c[4].pose_cells.cell_size_m, 0.5);
  EXPECT_THROW(parse_grid_json(R"({"cell_size_m":[1]})", "g"), IoError);
  EXPECT_THROW(parse_grid_json(R"({"pose_cells.cell_size_m":[]})", "g"), IoError);
  EXPECT_THROW(parse_grid_json(R"({"pose_cells.cell_size_m":[-1]})", "g"), IoError);
}

// Leave-one-walk-out: every fold chooses on the other walk only and is checked on its own. The
// two candidates: the paper's match threshold, and one so low that nearly every reading matches.
TEST(RatSlamTuning, LeaveOneWalkOutProtocol) {
  const Walk square = read_walk_csv(dataset("square")), eight = read_walk_csv(dataset("eight"));
  const std::vector<GridAxis> grid = parse_grid_json(R"({"local_view.match_threshold":[0.5,1e-300]})", "grid");
  const OdometryFactory odo = [](const Walk& w, const RatSlamParams& p, std::uint64_t seed) {
    OdometryParams o = p.odometry;
    o.seed = seed;
    return truth_noise_odometry(w, o);
  };
  const TuningResult r = tune_ratslam(RatSlamParams{}, grid, {{"square", &square}, {"eight", &eight}}, odo, 1);
  ASSERT_EQ(r.folds.size(), 2u);
  ASSERT_EQ(r.score.size(), 2u);
  // A threshold of 1e-300 matches almost anything: many false matches, a worse map than 0.5.
  EXPECT_LT(r.score[0][0], 0.7);
  for (const auto& f : r.folds) {
    const std::size_t train = 1 - f.held_out;
    EXPECT_DOUBLE_EQ(f.train_score, std::min(r.score[0][train], r.score[1][train]));
    EXPECT_DOUBLE_EQ(f.check_score, r.score[f.chosen][f.held_out]);
  }
  EXPECT_NEAR(r.cross_validated_score, (r.folds[0].check_score + r.folds[1].check_score) / 2, 1e-12);
}

// The hand-held configuration measured in the report: heading-invariant H, Z (tilt-compensated with
// the ARKit orientation) in sequence templates of 8 readings 0.25 m apart. It must beat odometry
// alone on every one of three noise realisations, not only on a lucky seed.
TEST(RatSlamRealData, SquareWalkHandHeldViewBeatsOdometryForEverySeed) {
  const Walk walk = read_walk_csv(dataset("square"));
  RatSlamParams p;
  p.local_view.components = ViewComponents::TiltHz;
  p.local_view.sequence_length = 8;
  std::vector<double> t;
  for (const auto& s : walk.samples) t.push_back(s.t);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    p.odometry.seed = seed;
    const Odometry odo = truth_noise_odometry(walk, p.odometry);
    RatSlam slam(p, make_magnetic_local_view(p.local_view));
    run_ratslam(slam, t, odo.steps, &walk.samples);
    const RatSlamReport r = make_report(slam, truth_of(walk));
    EXPECT_LT(r.ate_ratslam_m, 0.8 * r.ate_odometry_m) << "seed " << seed;
    EXPECT_LT(r.false_match_pct, 2.0) << "seed " << seed;
  }
}
