// Semi-infinite members (tails): end stiffness signs against a long finite member, infinite
// rails of two tails against Hetenyi (static, harmonic below the cut-off) and against the
// complex harmonic closed form above it, finite segments between tails, equilibrium with the
// tails' share, power balance of the radiation condition, the seed-002 joint of two rails,
// gradients against central differences, model checks and the YAML key `tails`.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "ad/response_gradients.hpp"
#include "core/foundation/dynamic_closed_forms.hpp"
#include "core/foundation/joined_rails.hpp"
#include "core/foundation/winkler_closed_forms.hpp"
#include "core/frequencies.hpp"
#include "core/io/model_file.hpp"
#include "core/quadrature.hpp"
#include "core/response.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

// The issue's rail: EI = 6.4e6 N m^2, k = 4e7 N/m^2, m = 60 kg/m; cut-off sqrt(k/m) = 816 rad/s.
constexpr double kEI = 6.4e6, kK = 4e7, kM = 60.0, kP = 1e5;

Tail<double> MakeTail(const std::string& name, int node, int direction, double EI = kEI,
                      double k = kK, double m = kM) {
  Tail<double> t;
  t.name = name;
  t.node = node;
  t.direction = direction;
  t.EI = EI;
  t.m = m;
  t.k = k;
  return t;
}

/// Two tails at one node: an infinite rail with no members.
Model<double> InfiniteRail(double EI = kEI, double k = kK) {
  Model<double> model;
  model.name = "infinite_rail";
  const int node = model.AddNode("o");
  model.tails.push_back(MakeTail("left", node, -1, EI, k));
  model.tails.push_back(MakeTail("right", node, +1, EI, k));
  return model;
}

/// A free segment a -- b -- c (members of 1.3 m and 0.7 m) between a tail to -inf at a and a
/// tail to +inf at c: the same infinite rail with x = 0 at a.
Model<double> SegmentBetweenTails() {
  Model<double> model;
  model.name = "segment";
  const int a = model.AddNode("a"), b = model.AddNode("b"), c = model.AddNode("c");
  model.members.push_back({"s1", a, b, {1.3, kEI, kM, kK}});
  model.members.push_back({"s2", b, c, {0.7, kEI, kM, kK}});
  model.tails.push_back(MakeTail("left", a, -1));
  model.tails.push_back(MakeTail("right", c, +1));
  return model;
}

/// Hetenyi's beam at omega below the cut-off: k - m omega^2 in the equation, k in p.
RailResponse<double> Hetenyi(double omega, double x) {
  const WinklerBeam<double> beam{kEI, kK - kM * omega * omega};
  RailResponse<double> r = InfiniteBeamPointLoad(beam, kP, x);
  r.pressure = kK * r.w;
  return r;
}

/// Compares a core state (w, theta, M = EI w'', V = EI w''') with a closed form in the
/// foundation convention (M = -EI w'', V = -EI w''') to `tol` of each quantity's scale.
void ExpectState(const Vector4<double>& z, const RailResponse<double>& ref, double beta, double tol,
                 const std::string& where) {
  EXPECT_NEAR(z(0), ref.w, tol * kP * beta / (2 * kK)) << where;
  EXPECT_NEAR(z(1), ref.slope, tol * kP * beta * beta / kK) << where;
  EXPECT_NEAR(z(2), -ref.moment, tol * kP / (4 * beta)) << where;
  EXPECT_NEAR(z(3), -ref.shear, tol * kP / 2) << where;
}

TEST(Tails, EndStiffnessIsTheLimitOfALongMemberOnTheFoundation) {
  // A member of length 40 / beta: its end blocks are the tails' to e^-40. End a (the member
  // extends to +x) is the tail to +inf, end b the tail to -inf: the off-diagonal signs.
  for (double omega : {0.0, 500.0}) {
    const double beta = std::pow((kK - kM * omega * omega) / (4 * kEI), 0.25);
    const BeamProperties<double> beam{40.0 / beta, kEI, kM, kK};
    const Matrix4<double> K = DynamicStiffness(beam, omega);
    const TailMatrix<double> plus = TailStiffness(MakeTail("t", 0, +1), omega);
    const TailMatrix<double> minus = TailStiffness(MakeTail("t", 0, -1), omega);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) {
        EXPECT_NEAR(plus(r, c), K(r, c), 1e-12 * std::abs(K(r, c))) << omega << r << c;
        EXPECT_NEAR(minus(r, c), K(2 + r, 2 + c), 1e-12 * std::abs(K(r, c))) << omega << r << c;
      }
    EXPECT_GT(plus(0, 1), 0.0);
    EXPECT_LT(minus(0, 1), 0.0);
    // The complex branch is the same number below the cut-off.
    const TailMatrixC kc = TailStiffnessComplex(MakeTail("t", 0, -1), omega);
    EXPECT_NEAR((kc - minus.cast<std::complex<double>>()).norm(), 0.0, 1e-14 * minus.norm());
  }
}

TEST(Tails, RadiatingStiffnessHasPositiveDampingAndIsTheLimitOfSmallDamping) {
  // Above the cut-off: EI [[kappa^3 (i - 1), d i kappa^2], [d i kappa^2, kappa (1 + i)]]; the
  // decaying solution of a foundation with a little damping (b4 -> b4 - i eta) tends to it.
  const Tail<double> t = MakeTail("t", 0, +1);
  const double omega = 1500.0, kappa = std::pow((kM * omega * omega - kK) / kEI, 0.25);
  const TailMatrixC K = TailStiffnessComplex(t, omega);
  EXPECT_NEAR(K(0, 0).real(), -kEI * std::pow(kappa, 3), 1e-12 * kEI * std::pow(kappa, 3));
  EXPECT_NEAR(K(0, 0).imag(), kEI * std::pow(kappa, 3), 1e-12 * kEI * std::pow(kappa, 3));
  EXPECT_NEAR(K(1, 1).imag(), kEI * kappa, 1e-12 * kEI * kappa);
  EXPECT_NEAR(K(0, 1).imag(), kEI * kappa * kappa, 1e-12 * kEI * kappa * kappa);
  // Small damping: the two roots of r^4 = b4 - i eta with Re r < 0, and eq. (4) from them.
  const double b4 = std::pow(kappa, 4);
  const std::complex<double> z = std::pow(std::complex<double>(b4, -1e-9 * b4), 0.25);
  std::complex<double> kept[2];
  int n = 0;
  for (std::complex<double> r :
       {z, std::complex<double>(0, 1) * z, -z, std::complex<double>(0, -1) * z})
    if (r.real() < 0.0) kept[n++] = r;
  ASSERT_EQ(n, 2);
  const std::complex<double> sigma = kept[0] + kept[1], p = kept[0] * kept[1];
  EXPECT_NEAR(std::abs(-kEI * p * sigma - K(0, 0)), 0.0, 1e-8 * std::abs(K(0, 0)));
  EXPECT_NEAR(std::abs(kEI * p - K(0, 1)), 0.0, 1e-8 * std::abs(K(0, 1)));
  EXPECT_NEAR(std::abs(-kEI * sigma - K(1, 1)), 0.0, 1e-8 * std::abs(K(1, 1)));
}

TEST(Tails, InfiniteRailOfTwoTailsIsHetenyisBeamStaticAndHarmonic) {
  const Model<double> model = InfiniteRail();
  for (double omega : {0.0, 300.0, 700.0}) {
    const double beta = std::pow((kK - kM * omega * omega) / (4 * kEI), 0.25);
    PointLoad load;
    load.tail = 1;
    load.x = 0.0;
    load.force = kP;
    const Response r = SolveResponse(model, {load}, omega);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    EXPECT_FALSE(r.IsComplex());
    for (double s : {0.0, 0.2, 1.0, 2.5, 6.0}) {
      const double x = s / beta;
      const std::string where = "omega " + std::to_string(omega) + " s " + std::to_string(s);
      // x > 0 on the right tail; at the load the right-hand limit (Hetenyi's default).
      ExpectState(r.TailStateAt(1, x), Hetenyi(omega, x), beta, 1e-12, where + " right");
      if (s > 0.0)
        ExpectState(r.TailStateAt(0, x), Hetenyi(omega, -x), beta, 1e-12, where + " left");
      EXPECT_NEAR(kK * r.TailStateAt(1, x)(0), Hetenyi(omega, x).pressure, 1e-12 * kP * beta / 2);
    }
  }
}

TEST(Tails, AboveTheCutoffTheInfiniteRailRadiatesAsTheComplexClosedForm) {
  const Model<double> model = InfiniteRail();
  const double omega = 1500.0, kappa = std::pow((kM * omega * omega - kK) / kEI, 0.25);
  PointLoad load;
  load.tail = 0;
  load.force = kP;
  const Response r = SolveResponse(model, {load}, omega);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  ASSERT_TRUE(r.IsComplex());
  const double w_scale = kP / (4 * kEI * std::pow(kappa, 3));
  for (double s : {0.0, 0.3, 1.0, 4.0, 20.0}) {
    for (int t : {0, 1}) {
      const double x = (t == 0 ? -1.0 : 1.0) * s / kappa;
      const Vector4C z = r.ComplexTailStateAt(t, s / kappa);
      const RailResponse<std::complex<double>> ref =
          InfiniteBeamHarmonicPointLoad(kEI, kM, kK, omega, kP, x == 0.0 ? 0.0 : x);
      const std::string where = "tail " + std::to_string(t) + " s " + std::to_string(s);
      EXPECT_NEAR(std::abs(z(0) - ref.w), 0.0, 1e-12 * w_scale) << where;
      if (s > 0.0 || t == 1) {
        EXPECT_NEAR(std::abs(z(1) - ref.slope), 0.0, 1e-12 * w_scale * kappa) << where;
        EXPECT_NEAR(std::abs(z(3) + ref.shear), 0.0, 1e-12 * kP) << where;
      }
      EXPECT_NEAR(std::abs(z(2) + ref.moment), 0.0, 1e-12 * kP / kappa) << where;
    }
  }
  // Far out only the outgoing wave remains: |w| = w_scale, the phase falls by kappa per metre.
  const std::complex<double> far = r.ComplexTailStateAt(1, 40.0 / kappa)(0);
  EXPECT_NEAR(std::abs(far), w_scale, 1e-12 * w_scale);
  // Amplitude and phase at the load: w0 = -P (1 + i) / (4 EI kappa^3): |w0| = sqrt(2) w_scale,
  // phase -3 pi / 4 (behind the force: the radiated power is positive).
  const std::complex<double> w0 = r.ComplexTailStateAt(1, 0.0)(0);
  EXPECT_NEAR(std::abs(w0), std::sqrt(2.0) * w_scale, 1e-12 * w_scale);
  EXPECT_NEAR(std::arg(w0), -0.75 * M_PI, 1e-12);
}

/// Time-averaged power through the section at s along tail t toward infinity:
/// 1/2 Re(F conj(i omega u)) with the forces the inner part applies to the outer one.
double PowerOut(const Response& r, int t, double s) {
  const Vector4C z = r.ComplexTailStateAt(t, s);
  const std::complex<double> iw(0.0, r.omega);
  const double d = r.model.tails[t].direction;
  // Outer part to +x starts at the section: forces (V, -M); to -x it ends there: (-V, M).
  return 0.5 * d * std::real(z(3) * std::conj(iw * z(0)) - z(2) * std::conj(iw * z(1)));
}

TEST(Tails, RadiationConditionCarriesTheInputPowerToInfinity) {
  // Input power of F cos(omega t) at x = 0.4 on the segment model = the power leaving through
  // both tails, at any section along them (no dissipation anywhere else).
  const Model<double> model = SegmentBetweenTails();
  const double omega = 1200.0;
  const Response r = SolveResponse(model, {{0, 0.4, kP, 0.0}}, omega);
  ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
  const std::complex<double> w = r.ComplexStateAt(0, 0.4)(0);
  const double input = -0.5 * kP * omega * w.imag();
  EXPECT_GT(input, 0.0);
  for (double s : {0.0, 0.5, 3.0}) {
    const double out = PowerOut(r, 0, s) + PowerOut(r, 1, s);
    EXPECT_NEAR(out, input, 1e-10 * input) << s;
  }
}

TEST(Tails, FiniteSegmentBetweenTailsIsTheInfiniteRail) {
  const Model<double> model = SegmentBetweenTails();
  // Loads inside the segment, on the middle node, on either tail (x from node a = 0).
  struct Case {
    PointLoad load;
    double x_load;
  };
  std::vector<Case> cases;
  cases.push_back({{0, 0.4, kP, 0.0}, 0.4});
  cases.push_back({{1, 0.0, kP, 0.0}, 1.3});
  PointLoad on_left;
  on_left.tail = 0;
  on_left.x = 0.8;
  on_left.force = kP;
  cases.push_back({on_left, -0.8});
  PointLoad on_right;
  on_right.tail = 1;
  on_right.x = 1.1;
  on_right.force = kP;
  cases.push_back({on_right, 3.1});
  for (double omega : {0.0, 600.0}) {
    const double beta = std::pow((kK - kM * omega * omega) / (4 * kEI), 0.25);
    for (const Case& c : cases) {
      const Response r = SolveResponse(model, {c.load}, omega);
      ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
      // Points off the load: on both members and along both tails.
      for (double x : {-3.0, -0.8 + 0.05, -0.2, 0.1, 0.9, 1.5, 2.0, 2.4, 3.1 + 0.05, 5.0}) {
        const std::string where = "load x " + std::to_string(c.x_load) + " at " +
                                  std::to_string(x) + " omega " + std::to_string(omega);
        Vector4<double> z;
        if (x < 0)
          z = r.TailStateAt(0, -x);
        else if (x < 1.3)
          z = r.StateAt(0, x);
        else if (x <= 2.0)
          z = r.StateAt(1, x - 1.3);
        else
          z = r.TailStateAt(1, x - 2.0);
        ExpectState(z, Hetenyi(omega, x - c.x_load), beta, 1e-11, where);
      }
      EXPECT_NEAR(r.FoundationPressure(0, 0.9), Hetenyi(omega, 0.9 - c.x_load).pressure,
                  1e-11 * kP * beta);
    }
  }
}

TEST(Tails, AboveTheCutoffTheSegmentModelIsTheRadiatingInfiniteRail) {
  const Model<double> model = SegmentBetweenTails();
  const double omega = 1100.0, kappa = std::pow((kM * omega * omega - kK) / kEI, 0.25);
  const double w_scale = kP / (4 * kEI * std::pow(kappa, 3));
  PointLoad on_right;
  on_right.tail = 1;
  on_right.x = 0.9;
  on_right.force = kP;
  for (const auto& [load, x_load] :
       std::vector<std::pair<PointLoad, double>>{{{0, 0.4, kP, 0.0}, 0.4}, {on_right, 2.9}}) {
    const Response r = SolveResponse(model, {load}, omega);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    for (double x : {-2.0, 0.2, 1.0, 1.7, 2.5, 6.0}) {
      const Vector4C z = x < 0      ? r.ComplexTailStateAt(0, -x)
                         : x < 1.3  ? r.ComplexStateAt(0, x)
                         : x <= 2.0 ? r.ComplexStateAt(1, x - 1.3)
                                    : r.ComplexTailStateAt(1, x - 2.0);
      const auto ref = InfiniteBeamHarmonicPointLoad(kEI, kM, kK, omega, kP, x - x_load);
      EXPECT_NEAR(std::abs(z(0) - ref.w), 0.0, 1e-11 * w_scale) << x;
      EXPECT_NEAR(std::abs(z(1) - ref.slope), 0.0, 1e-11 * w_scale * kappa) << x;
      EXPECT_NEAR(std::abs(z(2) + ref.moment), 0.0, 1e-11 * kP / kappa) << x;
      EXPECT_NEAR(std::abs(z(3) + ref.shear), 0.0, 1e-11 * kP) << x;
    }
  }
}

TEST(Tails, FoundationCarriesTheLoadWithTheTailsShare) {
  // int k w over the members (Gauss) + the tails' share k (2 beta w0 + d theta0) / (2 beta^2)
  // = P; harmonic below the cut-off: int (k - m omega^2) w = P.
  const Model<double> model = SegmentBetweenTails();
  for (double omega : {0.0, 500.0}) {
    const Response r = SolveResponse(model, {{0, 0.4, kP, 0.0}}, omega);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const double k_eff = kK - kM * omega * omega;
    double total = 0.0;
    for (int member = 0; member < 2; ++member) {
      const double L = model.members[member].beam.L;
      const int n = 40;
      for (int i = 0; i < n; ++i)
        for (int g = 0; g < kGaussPoints; ++g) {
          const double x = (i + 0.5 * (1.0 + kGaussX[g])) * L / n;
          total += 0.5 * L / n * kGaussW[g] * k_eff * r.StateAt(member, x)(0);
        }
    }
    double tails = 0.0;
    for (int t = 0; t < 2; ++t) {
      const Vector4<double> z0 = r.TailStateAt(t, 0.0);
      // The tail's int k w, scaled to int (k - m omega^2) w.
      tails += k_eff / kK * TailFoundationResultant(model.tails[t], omega, z0(0), z0(1));
    }
    EXPECT_GT(tails, 0.1 * kP);
    EXPECT_NEAR(total + tails, kP, 1e-10 * kP) << omega;
  }
}

TEST(Tails, JointOfTwoRailsWithDifferentEIIsTheExactJoinedRails) {
  // Seed 002: EI1 = 6.4e6 on x < 0 joined to EI2 = 4.5e6 on x > 0, k = 4e7; loads at 0, +1, -1.
  const double EI2 = 4.5e6;
  Model<double> model;
  const int o = model.AddNode("joint");
  model.tails.push_back(MakeTail("heavy", o, -1, kEI));
  model.tails.push_back(MakeTail("light", o, +1, EI2));
  const JoinedRails<double> rails{{kEI, kK}, {EI2, kK}};
  const double beta = std::pow(kK / (4 * kEI), 0.25);
  for (double x_load : {0.0, 1.0, -1.0}) {
    PointLoad load;
    load.tail = x_load < 0 ? 0 : 1;
    load.x = std::abs(x_load);
    load.force = kP;
    const Response r = SolveResponse(model, {load}, 0.0);
    ASSERT_EQ(r.status, ComputationStatus::kSuccess) << r.message;
    const JoinedRailsSolution<double> exact = SolveJoinedRails(rails, {{x_load, kP}});
    for (double x : {-4.0, -1.5, -0.5, 0.0, 0.5, 1.5, 4.0}) {
      const Vector4<double> z = x < 0 ? r.TailStateAt(0, -x) : r.TailStateAt(1, x);
      ExpectState(z, JoinedRailsResponse(exact, x), beta, 1e-12,
                  "load " + std::to_string(x_load) + " x " + std::to_string(x));
    }
  }
}

TEST(Tails, GradientsWithRespectToTheTailsEIAndKAreCentralDifferences) {
  const Model<double> model = SegmentBetweenTails();
  const std::vector<std::string> names = {"left.EI", "left.k", "right.EI",
                                          "right.k", "s1.EI",  "load0.x"};
  PointLoad on_right;
  on_right.tail = 1;
  on_right.x = 0.6;
  on_right.force = kP;
  const std::vector<LoadSet> load_sets = {LoadSet{{{0, 0.4, kP, 0.0}}, {}},
                                          LoadSet{{on_right}, {}}};
  for (double omega : {0.0, 400.0})
    for (const LoadSet& loads : load_sets) {
      // On a member, and along a tail (both sides of the expanded stretch).
      for (int where = 0; where < 3; ++where) {
        auto state = [&](const Model<double>& m, const LoadSet& l) -> StateGradient {
          if (where == 0) return ResponseStateGradient(m, l, omega, 1, 0.3, names);
          return TailStateGradient(m, l, omega, where == 1 ? 0 : 1, where == 1 ? 0.7 : 2.0, names);
        };
        const StateGradient g = state(model, loads);
        ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
        Eigen::VectorXd x0(names.size());
        for (size_t k = 0; k + 1 < names.size(); ++k) x0(k) = model.Parameter(names[k]);
        x0(names.size() - 1) = loads.points[0].x;
        for (int i = 0; i < 4; ++i) {
          auto f = [&](const Eigen::VectorXd& x) {
            Model<double> m = model;
            for (size_t k = 0; k + 1 < names.size(); ++k) m.Parameter(names[k]) = x(k);
            LoadSet l = loads;
            l.points[0].x = x(names.size() - 1);
            return state(m, l).state(i);
          };
          const Eigen::VectorXd exact = g.d_state.row(i).transpose();
          const double floor = 1e-7 * exact.cwiseAbs().maxCoeff();
          const GradientCheck check = CheckGradient(f, x0, exact, 1e-6, floor);
          EXPECT_TRUE(check.ok) << "omega " << omega << " where " << where << " state " << i << "\n"
                                << check.report;
        }
      }
    }
}

TEST(Tails, ModelChecksAndFrequenciesAreRejected) {
  Model<double> model = InfiniteRail();
  EXPECT_NO_THROW(model.Validate());
  EXPECT_EQ(model.Parameter("left.EI"), kEI);
  EXPECT_EQ(model.ParameterNames().size(), 6u);
  Model<double> bad = model;
  bad.tails[1].direction = -1;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);  // two tails to -inf at one node
  bad = model;
  bad.tails[0].direction = 2;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad = model;
  bad.tails[0].k = -1.0;
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  bad = model;
  bad.tails[0].name = "right";
  EXPECT_THROW(bad.Validate(), std::invalid_argument);
  FrequencyRequest request;
  request.count = 3;
  try {
    NaturalFrequencies(SegmentBetweenTails(), request);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("continuous"), std::string::npos) << e.what();
  }
  // At the cut-off exactly there is no bounded response; a load off the tail throws.
  PointLoad load;
  load.tail = 0;
  load.force = kP;
  Model<double> unit = model;
  for (Tail<double>& t : unit.tails) t.m = 1.0, t.k = 4.0;  // cut-off exactly 2 rad/s
  EXPECT_EQ(SolveResponse(unit, {load}, 2.0).status, ComputationStatus::kNumericalIssue);
  load.x = -1.0;
  EXPECT_THROW(SolveResponse(model, {load}, 0.0), std::invalid_argument);
  load.x = 0.0;
  load.tail = 5;
  EXPECT_THROW(SolveResponse(model, {load}, 0.0), std::invalid_argument);
  // Derivatives at the cut-off exactly are reported, not computed.
  load.tail = 0;
  load.x = 0.0;
  EXPECT_EQ(TailStateGradient(unit, {{load}, {}}, 2.0, 1, 0.5, {"left.EI"}).status,
            ComputationStatus::kNumericalIssue);
}

/// d w / d p of the radiating infinite rail's closed form w = A g(kappa s), A = -P / (4 EI
/// kappa^3) = -(P / 4) EI^(-1/4) b^(-3/4), g = e^(-kappa s) + i e^(-i kappa s), kappa^4 = b / EI,
/// b = m omega^2 - k (own derivation from core/foundation/dynamic_closed_forms.hpp, eq. (1)):
///   dw/dEI = -A (g + kappa g_kappa) / (4 EI),  dw/db = A (kappa g_kappa - 3 g) / (4 b),
///   g_kappa = s (e^(-i kappa s) - e^(-kappa s)),  dw/dk = -dw/db,  dw/dm = omega^2 dw/db,
///   dw/dP = w / P.
struct RadiatingRailDerivatives {
  std::complex<double> w, d_EI, d_k, d_m, d_P;
};
RadiatingRailDerivatives RadiatingRailClosedForm(double omega, double s) {
  using C = std::complex<double>;
  const double b = kM * omega * omega - kK, kappa = std::pow(b / kEI, 0.25);
  const C A = -kP / (4 * kEI * kappa * kappa * kappa);
  const C i(0.0, 1.0);
  const C g = std::exp(-kappa * s) + i * std::exp(-i * kappa * s);
  const C g_kappa = s * (std::exp(-i * kappa * s) - std::exp(-kappa * s));
  RadiatingRailDerivatives d;
  d.w = A * g;
  d.d_EI = -A * (g + kappa * g_kappa) / (4 * kEI);
  const C d_b = A * (kappa * g_kappa - 3.0 * g) / (4 * b);
  d.d_k = -d_b;
  d.d_m = omega * omega * d_b;
  d.d_P = d.w / kP;
  return d;
}

TEST(Tails, RadiatingInfiniteRailDerivativesAreTheClosedForms) {
  // Two tails at one node above the cut-off, P at the node: the derivative with respect to
  // the common EI (k, m) is the sum over the two tails' EI (k, m).
  const Model<double> model = InfiniteRail();
  const std::vector<std::string> names = {"left.EI", "right.EI", "left.k",     "right.k",
                                          "left.m",  "right.m",  "load0.force"};
  PointLoad load;
  load.tail = 0;
  load.force = kP;
  for (double omega : {1000.0, 1500.0, 3000.0}) {
    const double kappa = std::pow((kM * omega * omega - kK) / kEI, 0.25);
    const double w_scale = kP / (4 * kEI * std::pow(kappa, 3));
    for (double s : {0.0, 0.4, 1.5, 5.0}) {
      const StateGradient g = TailStateGradient(model, {{load}, {}}, omega, 1, s / kappa, names);
      ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
      ASSERT_TRUE(g.IsComplex());
      const RadiatingRailDerivatives ref = RadiatingRailClosedForm(omega, s / kappa);
      auto at = [&](int k) { return std::complex<double>(g.d_state(0, k), g.d_state_imag(0, k)); };
      const std::string where = "omega " + std::to_string(omega) + " s " + std::to_string(s);
      const std::complex<double> w(g.state(0), g.state_imag(0));
      EXPECT_NEAR(std::abs(w - ref.w), 0.0, 1e-12 * w_scale) << where;
      EXPECT_NEAR(std::abs(at(0) + at(1) - ref.d_EI), 0.0, 1e-11 * w_scale / kEI) << where;
      EXPECT_NEAR(std::abs(at(2) + at(3) - ref.d_k), 0.0, 1e-11 * w_scale / kK) << where;
      EXPECT_NEAR(std::abs(at(4) + at(5) - ref.d_m), 0.0, 1e-11 * w_scale / kM) << where;
      EXPECT_NEAR(std::abs(at(6) - ref.d_P), 0.0, 1e-12 * w_scale / kP) << where;
      // Symmetry: at the node both tails carry the same share.
      if (s == 0.0) {
        EXPECT_NEAR(std::abs(at(0) - at(1)), 0.0, 1e-11 * w_scale / kEI) << where;
      }
      // Amplitude: |w| = w_scale |g|; d|w|/dP = |w| / P.
      EXPECT_NEAR(g.Amplitude()(0), std::abs(ref.w), 1e-12 * w_scale) << where;
      EXPECT_NEAR(g.DAmplitude()(0, 6), std::abs(ref.w) / kP, 1e-12 * w_scale / kP) << where;
      EXPECT_NEAR(g.DPhase()(0, 6), 0.0, 1e-12 / kP) << where;
    }
  }
}

TEST(Tails, RadiatingGradientsAreCentralDifferencesOfRealImaginaryAndAmplitude) {
  // The segment between tails above their cut-offs (816 rad/s), with a point load on a member
  // or on a tail and a uniform load on s2; states on a member, on the loaded stretch of a tail
  // and beyond it.
  const Model<double> model = SegmentBetweenTails();
  const std::vector<std::string> names = {
      "left.EI", "left.k", "left.m", "right.EI", "right.k",     "right.m", "s1.EI",
      "s1.m",    "s2.k",   "s1.L",   "load0.x",  "load0.force", "dload0.q"};
  const int n_model = 10;
  constexpr double kRelative = 1e-6, kFloor = 1e-7, kAmplitudeStep = 1e-4;
  PointLoad on_right;
  on_right.tail = 1;
  on_right.x = 0.6;
  on_right.force = kP;
  const std::vector<LoadSet> load_sets = {LoadSet{{{0, 0.4, kP, 0.0}}, {{1, 2e4}}},
                                          LoadSet{{on_right}, {{1, 2e4}}}};
  for (double omega : {1100.0, 2500.0})
    for (size_t set = 0; set < load_sets.size(); ++set) {
      const LoadSet& loads = load_sets[set];
      for (int where = 0; where < 4; ++where) {
        auto state = [&](const Model<double>& m, const LoadSet& l) -> StateGradient {
          if (where == 0) return ResponseStateGradient(m, l, omega, 1, 0.3, names);
          if (where == 1) return TailStateGradient(m, l, omega, 0, 0.7, names);
          return TailStateGradient(m, l, omega, 1, where == 2 ? 0.5 : 3.0, names);
        };
        const StateGradient g = state(model, loads);
        ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
        ASSERT_TRUE(g.IsComplex());
        // The Dual value is the double response.
        const Response r = SolveResponse(model, loads, omega);
        const Vector4C z = where == 0   ? r.ComplexStateAt(1, 0.3)
                           : where == 1 ? r.ComplexTailStateAt(0, 0.7)
                                        : r.ComplexTailStateAt(1, where == 2 ? 0.5 : 3.0);
        for (int i = 0; i < 4; ++i)
          EXPECT_NEAR(std::abs(std::complex<double>(g.state(i), g.state_imag(i)) - z(i)), 0.0,
                      1e-12 * std::abs(z(i)))
              << where << " " << i;
        Eigen::VectorXd x0(names.size());
        for (int k = 0; k < n_model; ++k) x0(k) = model.Parameter(names[k]);
        x0(n_model) = loads.points[0].x;
        x0(n_model + 1) = loads.points[0].force;
        x0(n_model + 2) = loads.distributed[0].q;
        // Each perturbed solve serves every state and part (a cache over the perturbed x).
        std::vector<std::pair<Eigen::VectorXd, StateGradient>> solved;
        auto perturbed = [&](const Eigen::VectorXd& x) -> const StateGradient& {
          for (const auto& [xs, gs] : solved)
            if (xs == x) return gs;
          Model<double> m = model;
          for (int k = 0; k < n_model; ++k) m.Parameter(names[k]) = x(k);
          LoadSet l = loads;
          l.points[0].x = x(n_model);
          l.points[0].force = x(n_model + 1);
          l.distributed[0].q = x(n_model + 2);
          solved.emplace_back(x, state(m, l));
          return solved.back().second;
        };
        const Eigen::Matrix<double, 4, Eigen::Dynamic> d_amplitude = g.DAmplitude();
        for (int i = 0; i < 4; ++i)
          for (int part = 0; part < 3; ++part) {
            auto f = [&](const Eigen::VectorXd& x) {
              const StateGradient& p = perturbed(x);
              return part == 0 ? p.state(i) : part == 1 ? p.state_imag(i) : p.Amplitude()(i);
            };
            const Eigen::VectorXd exact = part == 0   ? g.d_state.row(i).transpose()
                                          : part == 1 ? g.d_state_imag.row(i).transpose()
                                                      : d_amplitude.row(i).transpose();
            // The amplitude's gradient (Re z d Re z + Im z d Im z) / |z| can cancel (here down
            // to 1 % of its terms): its noise floor is the parts' floors propagated, and it is
            // differenced with the larger relative step kAmplitudeStep (truncation ~1e-8).
            const double floor = part < 2 ? kFloor * exact.cwiseAbs().maxCoeff()
                                          : kFloor * (g.d_state.row(i).cwiseAbs().maxCoeff() +
                                                      g.d_state_imag.row(i).cwiseAbs().maxCoeff());
            const GradientCheck check = CheckGradient(
                f, x0, exact, kRelative, floor, part < 2 ? kDefaultRelativeStep : kAmplitudeStep);
            EXPECT_TRUE(check.ok) << "omega " << omega << " set " << set << " where " << where
                                  << " state " << i << " part " << part << "\n"
                                  << check.report;
          }
      }
    }
}

TEST(Tails, YamlKeyTails) {
  const std::string base = R"(members:
  - {name: seg, from: a, to: b, L: 2.0, EI: 6.4e6, m: 60, k: 4e7}
tails:
  - {name: left, at: a, direction: -1, EI: 6.4e6, m: 60, k: 4e7}
  - {name: right, at: b, direction: 1, EI: 4.5e6, m: 60}
)";
  const Model<double> model = ParseModel(base, "rail.yaml");
  ASSERT_EQ(model.tails.size(), 2u);
  EXPECT_EQ(model.tails[0].direction, -1);
  EXPECT_EQ(model.tails[0].node, 0);
  EXPECT_EQ(model.tails[1].node, 1);
  EXPECT_EQ(model.tails[1].EI, 4.5e6);
  EXPECT_EQ(model.tails[1].k, 0.0);
  auto error = [&](const std::string& text) -> std::string {
    try {
      ParseModel(text, "rail.yaml");
    } catch (const ModelFileError& e) {
      return e.what();
    }
    return "no error";
  };
  auto with = [&](const std::string& line) {
    return std::string(R"(members:
  - {name: seg, from: a, to: b, L: 2.0, EI: 6.4e6, m: 60}
tails:
  - )") + line +
           "\n";
  };
  EXPECT_NE(error(with("{name: t, at: a, direction: 2, EI: 1, m: 1}")).find("expected +1"),
            std::string::npos);
  EXPECT_NE(error(with("{name: t, at: a, EI: 1, m: 1}")).find("direction"), std::string::npos);
  EXPECT_NE(error(with("{name: t, at: a, direction: 1, EI: 1, m: 1, L: 3}")).find("L"),
            std::string::npos);
  EXPECT_NE(error(with("{name: t, at: z, direction: 1, EI: 1, m: 1}")).find("z"),
            std::string::npos);
  const std::string negative = error(with("{name: t, at: a, direction: 1, EI: -1, m: 1}"));
  EXPECT_NE(negative.find("t.EI"), std::string::npos) << negative;
  EXPECT_NE(negative.find(":4:"), std::string::npos) << negative;
  EXPECT_NE(error(with("{name: seg, at: a, direction: 1, EI: 1, m: 1}")).find("unique"),
            std::string::npos);
}

}  // namespace
}  // namespace holzer
