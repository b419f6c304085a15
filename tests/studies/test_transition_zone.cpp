// Transition-zone design (issue 5): the objective's exact gradient against central differences
// (moduli, transition EI and length), the wheel-path identity w_P' = 2 theta, Ipopt and NLopt
// agreeing on the optimum, the optimum no worse than a brute-force grid, the uniform-track
// limit (Hetenyi), the end check, the study's JSON and bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ad/response_gradients.hpp"
#include "optim/minimize.hpp"
#include "studies/transition_zone.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer::studies {
namespace {

constexpr double kGradientRelative = 1e-5;  // exact vs central differences, relative part
// The responses carry rounding of ~1e-11 relative (dense LU of K with entries from EI / l^3 to
// k l), so central differences with step h = 1e-4 z have a noise floor of ~1e-7 f / z.
constexpr double kGradientStep = 1e-4;
constexpr double kGradientNoise = 2e-7;    // absolute part, in units of f (scaled variables)
constexpr double kSolverAgreement = 1e-6;  // |f_ipopt - f_nlopt| / f
constexpr double kModuliAgreement = 1e-3;  // |k_ipopt - k_nlopt| / k_stiff
constexpr double kUniformSlope = 1e-9;     // |theta| / (w beta) on uniform track
constexpr double kHetenyi = 1e-9;          // w under the load on uniform track, relative
constexpr double kEndEffect = 1e-8;        // objective change for 1.5x longer sections

TransitionTrack SmallTrack() {
  TransitionTrack t;
  t.spacing = 0.25;
  return t;
}

TEST(TransitionZone, ObjectiveGradientMatchesCentralDifferences) {
  const TransitionTrack track = SmallTrack();
  TransitionDesign d;
  d.length = 6.0;
  d.k = {4e7, 9e7, 1.6e8};
  d.EI = 8e6;
  TransitionVariables v;
  v.EI = v.length = true;
  const int per = PositionsPerSegment(track, 3, v.length_upper);
  const Eigen::VectorXd scale = (Eigen::VectorXd(5) << 1e8, 1e8, 1e8, 1e7, 10.0).finished();
  const Eigen::VectorXd z = (Eigen::VectorXd(5) << 0.4, 0.9, 1.6, 0.8, 0.6).finished();
  auto design = [&](const Eigen::VectorXd& zz) {
    TransitionDesign out = d;
    for (int i = 0; i < 3; ++i) out.k[i] = zz(i) * scale(i);
    out.EI = zz(3) * scale(3);
    out.length = zz(4) * scale(4);
    return out;
  };
  const TransitionEvaluation e = EvaluateTransition(track, design(z), v, per, true);
  ASSERT_EQ(e.status, ComputationStatus::kSuccess) << e.message;
  ASSERT_EQ(e.gradient.size(), 5);
  const Eigen::VectorXd exact = e.gradient.cwiseProduct(scale);
  const GradientCheck check = CheckGradient(
      [&](const Eigen::VectorXd& zz) {
        return EvaluateTransition(track, design(zz), v, per, false).objective;
      },
      z, exact, kGradientRelative, kGradientNoise * e.objective, kGradientStep);
  EXPECT_TRUE(check.ok) << check.report;
  // The first segment's modulus, the rail EI and the length matter at this design.
  for (int k : {0, 3, 4}) EXPECT_GT(std::abs(exact(k)), 1e-2 * e.objective) << k;
  // The p-mean lies between max / N^(1/2p) and the max.
  EXPECT_LE(e.objective, e.max_slope);
  EXPECT_GE(e.objective, e.max_slope / std::pow(double(e.theta.size()), 1.0 / 32.0));
}

TEST(TransitionZone, WheelPathSlopeIsTwiceTheRailSlopeUnderTheWheel) {
  // Maxwell: w_P(s) = G(s, s) with G symmetric, so d w_P / ds = 2 theta(s; s).
  TransitionDesign d;
  d.length = 5.0;
  d.k = {5e7, 1.2e8};
  const Model<double> model = TransitionModel(TransitionTrack(), d);
  for (const auto& [member, x] : {std::pair{1, 0.7}, {2, 2.1}, {0, 20.0}, {3, 0.4}}) {
    LoadSet loads;
    loads.points.push_back({member, x, -1e5, 0.0});
    const StateGradient g = ResponseStateGradient(model, loads, 0.0, member, x, {"load0.x"}, 0);
    ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
    EXPECT_NEAR(g.d_state(0, 0), 2.0 * g.state(1), 1e-9 * std::abs(g.state(1)) + 1e-15)
        << "member " << member << " x " << x;
  }
}

TEST(TransitionZone, IpoptAndNloptAgreeOnTheOptimum) {
  const TransitionTrack track = SmallTrack();
  TransitionDesign start;
  start.length = 5.0;
  start.k = {5e7, 1.1e8, 1.7e8};
  const TransitionZoneProblem problem(track, start, TransitionVariables{});
  optim::MinimizeOptions o;
  o.tolerance = 1e-6;
  o.projected_gradient_tolerance = 1e-5;
  const optim::Minimum a = optim::MinimizeIpopt(problem, o);
  const optim::Minimum b = optim::MinimizeNlopt(problem, o);
  ASSERT_TRUE(a.report.Converged()) << a.report.message;
  ASSERT_TRUE(b.report.Converged()) << b.report.message;
  EXPECT_LT(std::abs(a.f - b.f) / a.f, kSolverAgreement) << a.f << " vs " << b.f;
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(a.x(i) - b.x(i)) / track.k_stiff, kModuliAgreement) << i;
  EXPECT_LT(a.f, 0.9 * a.report.initial_cost);  // the design improves on the linear grading
}

TEST(TransitionZone, OptimumIsNoWorseThanTheBestPointOfABruteForceGrid) {
  TransitionTrack track = SmallTrack();
  TransitionDesign start;
  start.length = 4.0;
  start.k = {6e7, 1.4e8};
  const TransitionVariables v;
  const TransitionZoneProblem problem(track, start, v);
  optim::MinimizeOptions o;
  o.tolerance = 1e-6;
  o.projected_gradient_tolerance = 1e-5;
  const optim::Minimum a = optim::MinimizeIpopt(problem, o);
  ASSERT_TRUE(a.report.Converged()) << a.report.message;
  const int n = 9;
  double best = INFINITY;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      TransitionDesign d = start;
      d.k = {v.k_lower + (v.k_upper - v.k_lower) * i / (n - 1),
             v.k_lower + (v.k_upper - v.k_lower) * j / (n - 1)};
      best = std::min(
          best, EvaluateTransition(track, d, v, problem.positions_per_segment(), false).objective);
    }
  EXPECT_LE(a.f, best) << "optimum " << a.f << " grid " << best;
}

TEST(TransitionZone, EqualFoundationsAreUniformTrack) {
  TransitionTrack track;
  track.k_soft = track.k_stiff = 5e7;
  TransitionDesign d;
  d.length = 8.0;
  d.k = {5e7, 5e7, 5e7};
  const TransitionEvaluation e =
      EvaluateTransition(track, d, TransitionVariables{}, PositionsPerSegment(track, 3, 8.0), true);
  ASSERT_EQ(e.status, ComputationStatus::kSuccess) << e.message;
  const double beta = TrackBeta(5e7, track.EI), w = track.load * beta / (2 * 5e7);
  EXPECT_LT(e.max_slope / (w * beta), kUniformSlope);
  EXPECT_LT(e.objective / (w * beta), kUniformSlope);
  for (double wp : e.w) EXPECT_NEAR(wp, w, kHetenyi * w);
}

TEST(TransitionZone, SectionsAreLongEnoughThatTheEndsDoNotMatter) {
  TransitionTrack track = SmallTrack(), longer = SmallTrack();
  longer.reach *= 1.5;
  TransitionDesign d;
  d.length = 3.0;
  d.k = {8e7, 1.5e8};
  const int per = PositionsPerSegment(track, 2, 3.0);
  const double f = EvaluateTransition(track, d, {}, per, false).objective;
  const double g = EvaluateTransition(longer, d, {}, per, false).objective;
  EXPECT_LT(std::abs(f - g) / f, kEndEffect);
}

TEST(TransitionZone, ProblemRemembersItsLastPointsAndTakesAGivenScale) {
  // Value at the start is the constructor's evaluation, Value after Gradient at the same x is
  // the gradient's f, and both equal a fresh evaluation; a given objective scale is used as is.
  const TransitionTrack track = SmallTrack();
  TransitionDesign start;
  start.length = 4.0;
  start.k = {6e7, 1.4e8};
  const TransitionZoneProblem problem(track, start, TransitionVariables{});
  const Eigen::Vector2d x0(6e7, 1.4e8), x1(7e7, 1.3e8);
  const int per = problem.positions_per_segment();
  double f = 0.0;
  ASSERT_TRUE(problem.Value(x0, &f, nullptr));
  EXPECT_EQ(f, EvaluateTransition(track, start, {}, per, false).objective);
  EXPECT_EQ(problem.ObjectiveScale(), f);
  Eigen::VectorXd g;
  double fg = 0.0;
  ASSERT_TRUE(problem.Gradient(x1, &fg, &g, nullptr));
  const TransitionEvaluation fresh = EvaluateTransition(track, problem.Design(x1), {}, per, true);
  EXPECT_EQ(fg, fresh.objective);
  EXPECT_EQ((g - fresh.gradient).norm(), 0.0);
  ASSERT_TRUE(problem.Value(x1, &f, nullptr));
  EXPECT_EQ(f, fg);
  EXPECT_NEAR(f, EvaluateTransition(track, problem.Design(x1), {}, per, false).objective,
              1e-14 * f);
  const TransitionZoneProblem scaled(track, start, TransitionVariables{}, 2.5e-4);
  EXPECT_EQ(scaled.ObjectiveScale(), 2.5e-4);
}

TEST(TransitionZone, BadInputIsRejected) {
  TransitionDesign d;
  d.length = 3.0;
  EXPECT_THROW(TransitionModel(TransitionTrack(), d), std::invalid_argument);  // no segments
  d.k = {1e8};
  d.length = -1.0;
  EXPECT_THROW(TransitionModel(TransitionTrack(), d), std::invalid_argument);
  d.length = 3.0;
  TransitionVariables none;
  none.k = false;
  EXPECT_THROW(TransitionZoneProblem(TransitionTrack(), d, none), std::invalid_argument);
}

int RunStudy(std::vector<std::string> args, std::string* out_text, std::string* err_text) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "holzer_transition_zone_test").string();
  args.insert(args.begin(), "transition_zone");
  args.insert(args.end(), {"--output-dir", dir});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = RunTransitionZone(static_cast<int>(argv.size()), argv.data(), out, err);
  *out_text = out.str();
  *err_text = err.str();
  return code;
}

TEST(TransitionZone, StudyJsonHasTheSweepAndAgreeingSolvers) {
  std::string out, err;
  const int code = RunStudy({"--lengths", "3,6", "--segments", "2", "--spacing", "0.4",
                             "--no-free-length", "--format", "json"},
                            &out, &err);
  ASSERT_EQ(code, 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j["sweep"].size(), 2u);
  double previous = INFINITY;
  for (const auto& row : j["sweep"]) {
    ASSERT_EQ(row["runs"].size(), 2u);
    EXPECT_LT(row["objective_agreement"].get<double>(), kSolverAgreement);
    const double opt = row["runs"][0]["max_slope"];
    EXPECT_LT(opt, row["linear_max_slope"].get<double>());
    EXPECT_LT(opt, row["step_max_slope"].get<double>());
    EXPECT_LT(opt, previous);  // a longer transition does better
    previous = opt;
    EXPECT_EQ(row["runs"][0]["k"].size(), 2u);
  }
  EXPECT_LT(j["end_effect"].get<double>(), kEndEffect);
  const std::string dir =
      (std::filesystem::temp_directory_path() / "holzer_transition_zone_test").string();
  EXPECT_TRUE(std::filesystem::exists(dir + "/transition_zone.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/transition_zone.svg"));
}

TEST(TransitionZone, StudyBadOptionsExitTwo) {
  std::string out, err;
  EXPECT_EQ(RunStudy({"--segments", "0"}, &out, &err), 2);
  EXPECT_EQ(RunStudy({"--k-soft", "-1"}, &out, &err), 2);
  EXPECT_EQ(RunStudy({"--format", "xml"}, &out, &err), 2);
}

}  // namespace
}  // namespace holzer::studies
