// Response derivatives (implicit differentiation of K u = f) against closed forms and central
// differences of re-solved responses, for model parameters, load values and load positions.
#include <gtest/gtest.h>

#include <cmath>

#include "ad/response_gradients.hpp"
#include "core/reference_models.hpp"
#include "tests/support/finite_difference.hpp"

namespace holzer {
namespace {

TEST(ResponseGradients, CantileverTipForceClosedForm) {
  // w(L) = P L^3 / (3 EI): dw/dEI = -w / EI, dw/dP = w / P; w(x) = P x^2 (3L - x) / (6 EI) (the end
  // load stays at the end; the point x = L does not), so dw(x)/dL = P x^2 / (2 EI); M(0) = P L.
  const double L = 2.0, EI = 3.0, P = 0.7;
  const Model<double> model = UniformCantilever(1, L, EI, 1.0);
  const LoadSet loads{{{0, L, P, 0.0}}, {}};
  const StateGradient g =
      ResponseStateGradient(model, loads, 0.0, 0, L, {"m0.EI", "load0.force", "m0.L"});
  ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
  const double w = P * L * L * L / (3 * EI);
  EXPECT_NEAR(g.state(0), w, 1e-13);
  EXPECT_NEAR(g.d_state(0, 0), -w / EI, 1e-12);
  EXPECT_NEAR(g.d_state(0, 1), w / P, 1e-12);
  EXPECT_NEAR(g.d_state(0, 2), P * L * L / (2 * EI), 1e-12);  // at fixed x = L: dw/dL there
  const StateGradient root = ResponseStateGradient(model, loads, 0.0, 0, 0.0, {"m0.L"});
  EXPECT_NEAR(root.d_state(2, 0), P, 1e-12);
}

TEST(ResponseGradients, HetenyiUnderTheMovingLoad) {
  // Under the load of an (effectively) infinite beam: w = P beta / (2k), M = -P / (4 beta)
  // (upward P), beta = (k / 4EI)^(1/4); dw/dk = -3w / (4k), dw/dEI = -w / (4 EI), and the
  // position of the load does not matter (d/dx = 0).
  const double EI = 6.4e6, k = 4e7, P = 1e5, beta = std::pow(k / (4 * EI), 0.25), L = 60.0 / beta;
  Model<double> model = UniformCantilever(1, L, EI, 60.0);
  model.members[0].beam.k = k;
  model.supports.clear();
  const LoadSet loads{{{0, L / 2, P, 0.0}}, {}};
  const StateGradient g =
      ResponseStateGradient(model, loads, 0.0, 0, 0.0, {"m0.k", "m0.EI", "load0.x"}, 0);
  ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
  const double w = P * beta / (2 * k), M = -P / (4 * beta);
  EXPECT_NEAR(g.state(0), w, 1e-10 * w);
  EXPECT_NEAR(g.state(2), M, 1e-9 * std::abs(M));
  EXPECT_NEAR(g.d_state(0, 0), -3 * w / (4 * k), 1e-9 * 3 * w / (4 * k));
  EXPECT_NEAR(g.d_state(0, 1), -w / (4 * EI), 1e-9 * w / (4 * EI));
  EXPECT_NEAR(g.d_state(0, 2), 0.0, 1e-9 * w * beta);
}

TEST(ResponseGradients, MatchCentralDifferencesForEveryKindOfParameter) {
  // Mini-MAST planar with an offset body, a grounding spring, a foundation on beam2, a point
  // load, a point moment and a distributed load; static and harmonic.
  Model<double> model = MiniMastPlanar();
  model.bodies[0].body.rL = 0.4;
  model.bodies[0].body.kw = 2e4;
  model.members[1].beam.k = 50.0;
  const LoadSet loads{{{0, 12.0, 3.0, 0.0}, {1, 20.0, 0.0, 5.0}}, {{1, -0.2}}};
  const std::vector<std::string> names = {"beam1.EI",     "beam2.m",  "beam2.k",     "beam1.L",
                                          "bay10.kw",     "bay10.rL", "load0.force", "load0.x",
                                          "load1.moment", "load1.x",  "dload0.q"};
  for (double omega : {0.0, 3.0}) {
    for (int at : {-1, 0}) {
      const StateGradient g = ResponseStateGradient(model, loads, omega, 1, 25.0, names, at);
      ASSERT_EQ(g.status, ComputationStatus::kSuccess) << g.message;
      Eigen::VectorXd p0(names.size());
      const std::vector<double> load_values = {3.0, 12.0, 5.0, 20.0, -0.2};
      for (size_t k = 0; k < 6; ++k) p0(k) = model.Parameter(names[k]);
      for (size_t k = 6; k < names.size(); ++k) p0(k) = load_values[k - 6];
      for (int component : {0, 2}) {
        auto state = [&](const Eigen::VectorXd& p) {
          Model<double> m = model;
          for (size_t k = 0; k < 6; ++k) m.Parameter(names[k]) = p(k);
          const LoadSet l{{{0, p(7), p(6), 0.0}, {1, p(9), 0.0, p(8)}}, {{1, p(10)}}};
          const int member = at >= 0 ? 0 : 1;
          const double x = at >= 0 ? p(7) : 25.0;
          return SolveResponse(m, l, omega).StateAt(member, x)(component);
        };
        // M = EI w'' comes from nodal displacements whose own scale EI w / l^2 is ~1e3 x |M|
        // here: its rounding over the default step 6e-6 would swamp the difference. Measured
        // on the one engine, M rounds to ~2e-13 |M|, which a step of 1e-4 (h = 4e-5 on
        // bay10.rL = 0.4) still turns into 5e-6 of dM/drL; the differences with relative steps
        // 1e-2 .. 3e-4 agree with the exact value to 6 digits, so M is differenced with 1e-3.
        // Exactness itself is checked against closed forms above.
        const double scale = std::abs(g.state(component));
        const double step = component == 2 ? 1e-3 : kDefaultRelativeStep;
        const GradientCheck check = CheckGradient(state, p0, g.d_state.row(component).transpose(),
                                                  1e-6, 1e-9 * scale, step);
        EXPECT_TRUE(check.ok) << "omega " << omega << " at " << at << " component " << component
                              << "\n"
                              << check.report;
      }
    }
  }
}

TEST(ResponseGradients, UnknownNamesThrow) {
  const Model<double> model = UniformCantilever(1, 1.0, 1.0, 1.0);
  const LoadSet loads{{{0, 1.0, 1.0, 0.0}}, {}};
  EXPECT_THROW(ResponseStateGradient(model, loads, 0.0, 0, 0.5, {"load3.force"}),
               std::invalid_argument);
  EXPECT_THROW(ResponseStateGradient(model, loads, 0.0, 0, 0.5, {"m0.GJ"}), std::invalid_argument);
}

}  // namespace
}  // namespace holzer
