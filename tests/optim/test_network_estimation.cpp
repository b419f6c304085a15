// Bayesian updating of networks (optim/network_estimation.hpp): the exact Jacobian against
// central differences (simple and repeated roots, both sides of an appendage, a static
// deflection), the static deflection against the cantilever closed form, the three solvers on
// one problem, and a Monte Carlo check that the posterior standard deviations are honest.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/network/network_response.hpp"
#include "core/network/reference_networks.hpp"
#include "optim/ipopt_solver.hpp"
#include "optim/levenberg_marquardt.hpp"
#include "optim/network_estimation.hpp"
#include "optim/nlopt_solver.hpp"

namespace holzer::optim {
namespace {

/// Mini-MAST clamped at the base, with an appendage and Timoshenko shear on both beams.
Network<double> ImprovedMiniMast() {
  Network<double> net = ClampedMiniMastNetwork();
  for (NetworkMember<double>& m : net.members) {
    m.section.kGAx = m.section.kGAy = 5e6;
    m.section.rIx = m.section.rIy = 0.135;
    m.section.phi_a = 0.375;
    m.section.omega_a = 2.0 * M_PI * 15.0;
  }
  return net;
}

/// Unknowns shared by both beams (one monomial each) and the tip body's mass and radius.
NetworkEstimationData MiniMastData(const Network<double>& net) {
  NetworkEstimationData d;
  d.base = net;
  auto beams = [&](const std::string& name, double prior, std::vector<std::string> fields,
                   double coefficient = 1.0) {
    const int j = static_cast<int>(d.parameters.size());
    d.parameters.push_back({name, prior, 0.02 * prior});
    for (const char* beam : {"beam1", "beam2"})
      for (const std::string& f : fields)
        d.map.push_back({std::string(beam) + "." + f, coefficient, {{j, 1.0}}});
  };
  beams("EI", 27565000.0, {"EIx", "EIy"});
  beams("GJ", 2163465.0, {"GJ"});
  beams("m", 0.1075, {"m"});
  beams("GA", 5e6, {"kGAx", "kGAy"});
  beams("phi", 0.375, {"phi_a"});
  beams("fa", 15.0, {"omega_a"}, 2.0 * M_PI);
  d.parameters.push_back({"m18", 10.36, 0.1});
  d.parameters.push_back({"r18", 1.5, 0.06});
  d.map.push_back({"body3.m", 1.0, {{6, 1.0}}});
  for (auto [f, c] : {std::pair{"Jxx", 1.0}, std::pair{"Jyy", 1.0}, std::pair{"Jzz", 2.0}})
    d.map.push_back({std::string("body3.") + f, c, {{6, 1.0}, {7, 2.0}}});
  // Both branches: bending 1, 2 and torsion 1 below 15 Hz; bending 1, torsion 1, 2 above.
  d.frequencies = {
      {ModeFamily::kBending, 1, 0.8, 0.01, {}},  {ModeFamily::kBending, 2, 6.2, 0.06, {}},
      {ModeFamily::kTorsion, 1, 4.2, 0.04, {}},  {ModeFamily::kBending, 1, 30.0, 0.3, {}},
      {ModeFamily::kTorsion, 1, 23.0, 0.23, {}}, {ModeFamily::kTorsion, 2, 38.0, 0.4, {}}};
  StaticObservation s;
  s.label = "tip";
  NodeLoad load;
  load.node = 2;
  load.load(0) = 100.0;
  load.load(4) = 50.0;  // and a moment about y
  s.loads = {load};
  s.node = 2;
  s.dof = 0;
  s.measured = 0.35;
  s.sigma = 0.01;
  d.statics = {s};
  return d;
}

TEST(optim_NetworkEstimation, JacobianAgreesWithCentralDifferences) {
  const NetworkEstimationProblem problem(MiniMastData(ImprovedMiniMast()));
  const int n = problem.NumParameters();
  Eigen::VectorXd x(n);
  for (int j = 0; j < n; ++j) x(j) = problem.parameters()[j].initial * (1.0 + 0.01 * (j % 3));
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  std::string error;
  ASSERT_TRUE(problem.Jacobian(x, r, J, &error)) << error;
  // Roots are located to about 1e-10 relative, so a residual (f - f_meas) / (1 % f) is known
  // to about 1e-8: steps of 1e-4 keep that noise (1e-8 / h) below the check, truncation
  // (h^2) too.
  for (int j = 0; j < n; ++j) {
    const double h = 1e-4 * std::abs(x(j));
    Eigen::VectorXd xp = x, xm = x, rp, rm;
    xp(j) += h, xm(j) -= h;
    ASSERT_TRUE(problem.Residuals(xp, rp, &error)) << error;
    ASSERT_TRUE(problem.Residuals(xm, rm, &error)) << error;
    const Eigen::VectorXd fd = (rp - rm) / (2.0 * h);
    for (int i = 0; i < problem.NumResiduals(); ++i)
      EXPECT_NEAR(J(i, j), fd(i), 2e-5 * std::abs(fd(i)) + 1e-7 / h)
          << "residual " << i << ", parameter " << problem.parameters()[j].name;
  }
}

TEST(optim_NetworkEstimation, StaticTipDeflectionIsTheTimoshenkoCantilever) {
  // Tip force P and moment M on a cantilever of length L: u = P L^3 / 3EI + P L / kGA +
  // M L^2 / 2EI (bodies do not matter at omega = 0).
  const Network<double> net = ImprovedMiniMast();
  const Section<double>& s = net.members[0].section;
  const double L = 66.24, P = 100.0, M = 50.0;
  NodeLoad load;
  load.node = 2;
  load.load(0) = P;
  load.load(4) = M;
  const NetworkResponse st = NetworkStaticDeflection(net, {load});
  ASSERT_EQ(st.status, ComputationStatus::kSuccess) << st.message;
  const double expected =
      P * L * L * L / (3.0 * s.EIx) + P * L / s.kGAx + M * L * L / (2.0 * s.EIx);
  EXPECT_NEAR(st.node_displacements(2, 0) / expected, 1.0, 1e-12);
  // The rotation: P L^2 / 2EI + M L / EI about y.
  EXPECT_NEAR(st.node_displacements(2, 4) / (P * L * L / (2.0 * s.EIx) + M * L / s.EIx), 1.0,
              1e-12);
  EXPECT_THROW(NetworkStaticDeflection(MiniMastNetwork(), {load}), std::invalid_argument);
}

TEST(optim_NetworkEstimation, BadDataIsRejected) {
  NetworkEstimationData d = MiniMastData(ImprovedMiniMast());
  d.parameters[0].sigma = 0.0;
  EXPECT_THROW(NetworkEstimationProblem{d}, std::invalid_argument);
  d = MiniMastData(ImprovedMiniMast());
  d.map[0].target = "beam9.EIx";
  EXPECT_THROW(NetworkEstimationProblem{d}, std::invalid_argument);
  d = MiniMastData(ImprovedMiniMast());
  d.frequencies[0].order = 0;
  EXPECT_THROW(NetworkEstimationProblem{d}, std::invalid_argument);
  // A family the model does not have enough of comes back as a failed evaluation, not a throw.
  d = MiniMastData(ImprovedMiniMast());
  d.frequencies[0].order = 400;
  const NetworkEstimationProblem problem(d);
  Eigen::VectorXd r;
  std::string error;
  EXPECT_FALSE(problem.Residuals(InitialPoint(problem), r, &error));
  EXPECT_NE(error.find("too few modes"), std::string::npos) << error;
}

/// A cantilever with a tip body: unknowns EI, m (per length) and the tip mass; data its first
/// three bending and two torsion frequencies.
NetworkEstimationData Cantilever() {
  NetworkEstimationData d;
  Network<double>& net = d.base;
  net.name = "cantilever";
  net.nodes = {{"root", Eigen::Vector3d::Zero()}, {"tip", Eigen::Vector3d(0.0, 0.0, 3.0)}};
  const Section<double> s{1e5, 40.0, 100.0, 100.0, 2.0, 0.1};
  net.members.push_back({"beam", 0, 1, s, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(),
                         Eigen::Vector3d::Zero()});
  NetworkBody<double> tip;
  tip.name = "tip";
  tip.node = 1;
  tip.m = 1.0;
  tip.Jxx = tip.Jyy = 0.01;
  tip.Jzz = 0.02;
  tip.c = Eigen::Vector3d::Zero();
  net.bodies = {tip};
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports = {clamp};
  d.parameters = {
      {"EI", 100.0, 5.0, 50.0, 200.0}, {"m", 2.0, 0.1, 1.0, 4.0}, {"tip", 1.0, 0.05, 0.5, 2.0}};
  d.map = {{"beam.EIx", 1.0, {{0, 1.0}}},
           {"beam.EIy", 1.0, {{0, 1.0}}},
           {"beam.m", 1.0, {{1, 1.0}}},
           {"tip.m", 1.0, {{2, 1.0}}}};
  for (int order : {1, 2, 3}) d.frequencies.push_back({ModeFamily::kBending, order, 1.0, 1.0, {}});
  for (int order : {1, 2}) d.frequencies.push_back({ModeFamily::kTorsion, order, 1.0, 1.0, {}});
  return d;
}

/// Synthetic measurement: truth drawn from the prior, frequencies of the true model plus
/// Gaussian noise of the stated sigma (1 %).
NetworkEstimationData Synthetic(std::mt19937& rng, Eigen::VectorXd* truth) {
  NetworkEstimationData d = Cantilever();
  std::normal_distribution<double> unit(0.0, 1.0);
  truth->resize(3);
  for (int j = 0; j < 3; ++j)
    (*truth)(j) = d.parameters[j].prior + d.parameters[j].sigma * unit(rng);
  NetworkPrediction p;
  std::string error;
  if (!PredictObservations(d, *truth, false, &p, &error)) throw std::runtime_error(error);
  for (size_t k = 0; k < d.frequencies.size(); ++k) {
    d.frequencies[k].sigma = 0.01 * p.hz[k];
    d.frequencies[k].hz = p.hz[k] + d.frequencies[k].sigma * unit(rng);
  }
  return d;
}

TEST(optim_NetworkEstimation, SolversAgreeOnOneProblem) {
  std::mt19937 rng(7);
  Eigen::VectorXd truth;
  const NetworkEstimationProblem problem(Synthetic(rng, &truth));
  const Estimate lm = SolveLevenbergMarquardt(problem);
  ASSERT_TRUE(lm.report.Converged()) << lm.report.message;
  const Estimate ip = SolveIpopt(problem);
  ASSERT_TRUE(ip.report.Converged()) << ip.report.message;
  NloptOptions options;
  options.algorithm = NloptAlgorithm::kSlsqp;
  const Estimate nl = SolveNlopt(problem, options);
  ASSERT_TRUE(nl.report.Converged()) << nl.report.message;
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(ip.x(j) / lm.x(j), 1.0, 1e-6) << j;
    EXPECT_NEAR(nl.x(j) / lm.x(j), 1.0, 1e-5) << j;
    EXPECT_NEAR(ip.standard_deviation(j) / lm.standard_deviation(j), 1.0, 1e-4) << j;
  }
  EXPECT_NEAR(ip.report.final_cost / lm.report.final_cost, 1.0, 1e-8);
}

TEST(optim_NetworkEstimation, MeasuredShapeChoosesTheModeByMac) {
  // The measured shape is the model's second bending pair at the tip (ux, uy, rx, ry); the
  // observation says order 1, but the shape wins: it matches the second bending root, MAC 1,
  // with the derivatives of that root; without the shape, order 1 is the first root.
  NetworkEstimationData d = Cantilever();
  d.frequencies = {{ModeFamily::kBending, 1, 1.0, 1.0, {}},
                   {ModeFamily::kBending, 2, 1.0, 1.0, {}}};
  Eigen::VectorXd c(3);
  for (int j = 0; j < 3; ++j) c(j) = d.parameters[j].prior;
  NetworkPrediction by_order;
  std::string error;
  ASSERT_TRUE(PredictObservations(d, c, true, &by_order, &error)) << error;
  EXPECT_TRUE(std::isnan(by_order.mac[0]));
  FrequencyRequest request;
  request.max_omega = 2.0 * M_PI * by_order.hz[1] * 1.01;
  const NetworkModes modes = ComputeNetworkModes(MapNetwork(d, c), request);
  ASSERT_EQ(modes.status, ComputationStatus::kSuccess) << modes.message;
  const NetworkMode* second = nullptr;  // the first mode of the second bending pair
  for (const NetworkMode& m : modes.modes)
    if (std::abs(m.omega / (2.0 * M_PI) / by_order.hz[1] - 1.0) < 1e-9 && !second) second = &m;
  ASSERT_NE(second, nullptr) << by_order.hz[1] << " " << modes.modes.size() << " "
                             << modes.modes.back().omega / (2.0 * M_PI);
  for (int dof : {0, 1, 3, 4})
    d.frequencies[0].shape.push_back({1, dof, 3.0 * second->node_displacements(1, dof)});
  NetworkPrediction by_shape;
  ASSERT_TRUE(PredictObservations(d, c, true, &by_shape, &error)) << error;
  EXPECT_NEAR(by_shape.hz[0] / by_order.hz[1], 1.0, 1e-14);
  EXPECT_NEAR(by_shape.mac[0], 1.0, 1e-10);
  EXPECT_LT((by_shape.d_hz.row(0) - by_order.d_hz.row(1)).norm(),
            1e-10 * by_order.d_hz.row(1).norm());
  // A shape component at a node the network does not have is refused.
  d.frequencies[0].shape.push_back({7, 0, 1.0});
  EXPECT_THROW(NetworkEstimationProblem{d}, std::invalid_argument);
}

TEST(optim_NetworkEstimation, MaximumLikelihoodWithoutPriorsRecoversNoiseFreeTruth) {
  // priors_in_cost = false: the residuals are the data alone (5 frequencies, 3 unknowns), so
  // noise-free data of a model inside the bounds give back that model with zero cost, even
  // when it lies 4 prior sigmas away (a prior term would pull the estimate back).
  NetworkEstimationData d = Cantilever();
  d.priors_in_cost = false;
  Eigen::VectorXd truth(3);
  for (int j = 0; j < 3; ++j) truth(j) = d.parameters[j].prior + 4.0 * d.parameters[j].sigma;
  NetworkPrediction p;
  std::string error;
  ASSERT_TRUE(PredictObservations(d, truth, false, &p, &error)) << error;
  for (size_t k = 0; k < d.frequencies.size(); ++k) {
    d.frequencies[k].hz = p.hz[k];
    d.frequencies[k].sigma = 0.01 * p.hz[k];
  }
  const NetworkEstimationProblem problem(d);
  EXPECT_EQ(problem.NumResiduals(), 5);
  const Estimate e = SolveLevenbergMarquardt(problem);
  ASSERT_TRUE(e.report.Converged()) << e.report.message;
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(e.x(j) / truth(j), 1.0, 1e-8) << j;
  EXPECT_LT(e.report.final_cost, 1e-16);
  // With the priors the same data give a compromise: the truth costs 0.5 * 3 * 4^2 = 24 (prior
  // terms alone), the a-posteriori estimate less but not zero, and away from the truth.
  d.priors_in_cost = true;
  const Estimate bayes = SolveLevenbergMarquardt(NetworkEstimationProblem(d));
  ASSERT_TRUE(bayes.report.Converged()) << bayes.report.message;
  EXPECT_GT(bayes.report.final_cost, 1e-3);
  EXPECT_LT(bayes.report.final_cost, 24.0);
  EXPECT_GT((bayes.x - truth).cwiseQuotient(truth).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(optim_NetworkEstimation, MonteCarloCoverageOfTheOneSigmaIntervalIsNear68Percent) {
  // Truth from the prior, data with the stated noise: for a near-linear model the posterior
  // covariance (J^T J)^-1 makes |estimate - truth| <= std hold 68.3 % of the time. 150 trials x
  // 3 parameters: binomial standard error 2.2 %, so 61.7 .. 74.9 % is a 3-sigma band.
  std::mt19937 rng(2026);
  const int trials = 150;
  int inside = 0, total = 0;
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd truth;
    const NetworkEstimationProblem problem(Synthetic(rng, &truth));
    const Estimate e = SolveLevenbergMarquardt(problem);
    ASSERT_TRUE(e.report.Converged()) << "trial " << t << ": " << e.report.message;
    for (int j = 0; j < 3; ++j, ++total)
      inside += std::abs(e.x(j) - truth(j)) <= e.standard_deviation(j);
  }
  const double coverage = double(inside) / total;
  RecordProperty("coverage_percent", std::to_string(100.0 * coverage));
  EXPECT_GT(coverage, 0.617);
  EXPECT_LT(coverage, 0.749);
}

}  // namespace
}  // namespace holzer::optim
