// Cost of natural frequencies, of their exact gradients and of one member evaluation.
//
//   BM_Frequencies/CASE               first 10 roots, operator built once outside the loop
//   BM_FrequenciesBuildOperator/CASE  the same with the operator built in every iteration
//   BM_FrequenciesAndGradients/CASE   first 10 roots, their modes and their gradients in 6
//                                     parameters (the planar model's names)
//   BM_Gradients/CASE                 the gradients alone (modes computed outside the loop)
//   BM_Hetenyi{Response,AtPoints}/OMEGA  the infinite rail of rail_tails.yaml (one member, two
//                                     tails), a force at rail@1, w, theta, M, V at 5 points on
//                                     the member and the tails: SolveResponse and its states
//                                     against PlanarResponseOnNetwork (the points on the tails
//                                     as members), static (0) and radiating (1500 rad/s)
//   BM_TimePerRoot/members:N/distinct:D  uniform cantilever of N members, first 10 roots;
//                                     D = 1 keeps the members distinct (EI 1 and 1 + 1e-9);
//                                     counters per_root and per_root_per_member (CPU seconds),
//                                     evals (determinant evaluations per solve), rel_err
//                                     (worst relative error against the exact cantilever)
//   BM_Stiffness{Double,Dual,CentralDifference}/BRANCH[/n]
//                                     one 4x4 DynamicStiffness in double, in Dual with n
//                                     derivative directions, and by central differences in n
//                                     directions (1 + 2n double evaluations; n = 3 is the
//                                     7-point equivalent of DEPENDENCIES.md); BRANCH is
//                                     series (q = 2 < 5.06) or scaled (q = 1e4, lambda = 10).
// Every case is a planar model solved as its plane network (PlanarModelNetwork), the one engine.
// CASE: minimast (the planar Mini-MAST of studies/models/minimast_planar.yaml), chain1000
// (UniformCantilever(1000, 1, 1, 1)) and chain1000_nonuniform (EI alternating 1 and 3, a body
// every 10th node, so that no symmetry helps the root finder).
//
// After the runs, main prints ratios of CPU time per iteration between benchmarks of this
// binary (the minimum over repetitions with --benchmark_repetitions); ratios whose benchmarks
// were filtered out are left out. The console reporter is always used (--benchmark_format is
// ignored; --benchmark_out still writes a file in --benchmark_out_format).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/euler_beam.hpp"
#include "core/frequencies.hpp"
#include "core/model.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"
#include "core/response.hpp"
#include "core/scalars.hpp"
#include "tests/support/planar_gradients.hpp"

namespace holzer {
namespace {

constexpr int kRoots = 10;  // roots per solve in every frequency benchmark
constexpr int kChainMembers = 1000;
constexpr double kSeriesQ = 2.0;  // q = lambda^4 below kKrylovSeriesLimit^4 = 5.06
constexpr double kScaledQ = 1e4;  // lambda = 10: the exponentially scaled closed form

// ---------------------------------------------------------------------------------------------
// Models

/// A cantilever of length 1, m = 1, with EI alternating 1, 3 and a body (ten members' mass,
/// J = mass (L/n)^2) at every 10th node, the tip included.
Model<double> NonUniformCantilever(int n_members) {
  Model<double> model = UniformCantilever(n_members, 1.0, 1.0, 1.0);
  model.name = "non-uniform chain";
  for (int i = 0; i < n_members; ++i) model.members[i].beam.EI = i % 2 == 0 ? 1.0 : 3.0;
  const double piece = 1.0 / n_members;
  for (int node = 10; node <= n_members; node += 10) {
    const double mass = 10.0 * piece;
    model.bodies.push_back(
        {"b" + std::to_string(node), node, {mass, mass * piece * piece, 0.0, 0.0}});
  }
  return model;
}

enum class Case { kMinimast, kChain, kChainNonUniform };

const Model<double>& CaseModel(Case c) {
  static const Model<double> minimast = MiniMastPlanar();
  static const Model<double> chain = UniformCantilever(kChainMembers, 1.0, 1.0, 1.0);
  static const Model<double> nonuniform = NonUniformCantilever(kChainMembers);
  switch (c) {
    case Case::kMinimast:
      return minimast;
    case Case::kChain:
      return chain;
    case Case::kChainNonUniform:
      return nonuniform;
  }
  return minimast;
}

/// The 6 gradient parameters of each case.
const std::vector<std::string>& CaseParameters(Case c) {
  static const std::vector<std::string> minimast = {"beam1.EI", "beam1.m", "beam2.EI",
                                                    "beam2.m",  "bay10.m", "tip.m"};
  static const std::vector<std::string> chain = {"m0.EI",  "m0.m",    "m499.EI",
                                                 "m499.m", "m999.EI", "m999.m"};
  return c == Case::kMinimast ? minimast : chain;
}

const FrequencyRequest kRequest{kRoots};

/// Skips the benchmark unless the solve found kRoots roots; returns whether it did. A root
/// located only to a precision coarser than kRootTolerance (status kNumericalIssue: many
/// short unequal members) is still timed; counter "precision" shows the worst one.
bool CheckSolve(benchmark::State& state, const FrequencyResult& r) {
  const bool usable =
      r.status == ComputationStatus::kSuccess || r.status == ComputationStatus::kNumericalIssue;
  if (usable && static_cast<int>(r.omega.size()) == kRoots) {
    double worst = 0.0;
    for (double p : r.relative_precision) worst = std::max(worst, p);
    state.counters["precision"] = worst;
    return true;
  }
  state.SkipWithError(("frequency solve failed: " + r.message).c_str());
  return false;
}

// ---------------------------------------------------------------------------------------------
// (a) frequencies, (b) frequencies + gradients

/// The planar model's plane network and the planar names' seeder.
NetworkSeeder PlanarSeeder(const Model<double>& model) {
  return [model](const std::vector<std::string>& names, int n, int first) {
    return PlanarModelNetwork(SeedParameters(model, names, n, first));
  };
}

void BM_Frequencies(benchmark::State& state, Case c) {
  const Network<double> net = PlanarModelNetwork(CaseModel(c));
  NetworkOperator op(net);
  if (!CheckSolve(state, NetworkNaturalFrequencies(op, kRequest))) return;
  int evaluations = 0;
  for (auto _ : state) {
    FrequencyResult r = NetworkNaturalFrequencies(op, kRequest);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.omega.data());
  }
  state.counters["evals"] = evaluations;
}

void BM_FrequenciesBuildOperator(benchmark::State& state, Case c) {
  const Network<double> net = PlanarModelNetwork(CaseModel(c));
  if (!CheckSolve(state, NetworkNaturalFrequencies(net, kRequest))) return;
  for (auto _ : state) {
    NetworkOperator op(net);
    FrequencyResult r = NetworkNaturalFrequencies(op, kRequest);
    benchmark::DoNotOptimize(r.omega.data());
  }
}

void BM_FrequenciesAndGradients(benchmark::State& state, Case c) {
  const Network<double> net = PlanarModelNetwork(CaseModel(c));
  const NetworkSeeder seed = PlanarSeeder(CaseModel(c));
  NetworkOperator op(net);
  if (!CheckSolve(state, NetworkNaturalFrequencies(op, kRequest))) return;
  for (auto _ : state) {
    const NetworkModes modes = ComputeNetworkModes(op, kRequest);
    NetworkFrequencyGradients g = NetworkFrequencyDerivatives(net, modes, CaseParameters(c), seed);
    benchmark::DoNotOptimize(g.d_omega.data());
  }
}

void BM_Gradients(benchmark::State& state, Case c) {
  const Network<double> net = PlanarModelNetwork(CaseModel(c));
  const NetworkSeeder seed = PlanarSeeder(CaseModel(c));
  NetworkOperator op(net);
  const NetworkModes modes = ComputeNetworkModes(op, kRequest);
  if (!CheckSolve(state, modes.frequencies)) return;
  for (auto _ : state) {
    NetworkFrequencyGradients g = NetworkFrequencyDerivatives(net, modes, CaseParameters(c), seed);
    benchmark::DoNotOptimize(g.d_omega.data());
  }
}

/// The infinite rail of studies/models/rail_tails.yaml.
Model<double> InfiniteRail() {
  Model<double> rail;
  rail.name = "rail_tails";
  rail.members.push_back({"rail", rail.AddNode("a"), rail.AddNode("b"), {2.0, 6.4e6, 60.0, 4e7}});
  rail.tails.push_back({"left", 0, -1, 6.4e6, 60.0, 4e7});
  rail.tails.push_back({"right", 1, 1, 6.4e6, 60.0, 4e7});
  return rail;
}

const std::vector<PlanarPoint> kRailPoints = {
    {0, -1, 0.5}, {0, -1, 1.5}, {-1, 0, 2.0}, {-1, 1, 0.4}, {-1, 1, 3.0}};

LoadSet RailLoad() {
  LoadSet loads;
  loads.points.push_back({0, 1.0, 1e5, 0.0});
  return loads;
}

void BM_HetenyiResponse(benchmark::State& state) {
  const Model<double> rail = InfiniteRail();
  const LoadSet loads = RailLoad();
  const double omega = static_cast<double>(state.range(0));
  for (auto _ : state) {
    const Response r = SolveResponse(rail, loads, omega);
    for (const PlanarPoint& p : kRailPoints) {
      const Vector4C z =
          p.tail >= 0 ? r.ComplexTailStateAt(p.tail, p.x) : r.ComplexStateAt(p.member, p.x);
      benchmark::DoNotOptimize(z.data());
    }
  }
}
BENCHMARK(BM_HetenyiResponse)->Arg(0)->Arg(1500)->Unit(benchmark::kMicrosecond);

void BM_HetenyiAtPoints(benchmark::State& state) {
  const Model<double> rail = InfiniteRail();
  const LoadSet loads = RailLoad();
  const double omega = static_cast<double>(state.range(0));
  for (auto _ : state) {
    const PlanarResponse r = PlanarResponseOnNetwork(rail, loads, omega, kRailPoints);
    benchmark::DoNotOptimize(r.states.data());
  }
}
BENCHMARK(BM_HetenyiAtPoints)->Arg(0)->Arg(1500)->Unit(benchmark::kMicrosecond);

#define HOLZER_BENCH_CASES(FN, UNIT)                                               \
  BENCHMARK_CAPTURE(FN, minimast, Case::kMinimast)->Unit(benchmark::kMicrosecond); \
  BENCHMARK_CAPTURE(FN, chain1000, Case::kChain)->Unit(UNIT);                      \
  BENCHMARK_CAPTURE(FN, chain1000_nonuniform, Case::kChainNonUniform)->Unit(UNIT)

HOLZER_BENCH_CASES(BM_Frequencies, benchmark::kMillisecond);
HOLZER_BENCH_CASES(BM_FrequenciesBuildOperator, benchmark::kMillisecond);
HOLZER_BENCH_CASES(BM_FrequenciesAndGradients, benchmark::kMillisecond);
HOLZER_BENCH_CASES(BM_Gradients, benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------
// (c) time per root against the member count

/// Natural frequencies of the uniform cantilever L = EI = m = 1: omega = x^2 with
/// 1 + cos x cosh x = 0, by bisection in long double (x_k within 0.3 of (k - 1/2) pi for k >= 2).
std::vector<double> ExactCantileverFrequencies(int count) {
  std::vector<double> omega;
  for (int k = 1; k <= count; ++k) {
    long double lo = k == 1 ? 1.5L : (k - 0.5L) * M_PI - 0.3L;
    long double hi = k == 1 ? 2.2L : (k - 0.5L) * M_PI + 0.3L;
    auto f = [](long double x) { return 1.0L + std::cos(x) * std::cosh(x); };
    for (int i = 0; i < 100; ++i) {
      const long double mid = 0.5L * (lo + hi);
      (f(lo) * f(mid) <= 0 ? hi : lo) = mid;
    }
    const long double x = 0.5L * (lo + hi);
    omega.push_back(static_cast<double>(x * x));
  }
  return omega;
}

void BM_TimePerRoot(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  // range(1) = 1: EI alternates 1 and 1 + 1e-9, so that the solver cannot merge the members
  // into one beam (the cost of n distinct members; the roots move by < 1e-9).
  Model<double> model = UniformCantilever(n, 1.0, 1.0, 1.0);
  if (state.range(1) == 1)
    for (int i = 1; i < n; i += 2) model.members[i].beam.EI = 1.0 + 1e-9;
  const FrequencyResult check = NaturalFrequencies(model, kRequest);
  if (!CheckSolve(state, check)) return;
  int evaluations = 0;
  for (auto _ : state) {
    FrequencyResult r = NaturalFrequencies(model, kRequest);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.omega.data());
  }
  // kIsIterationInvariantRate | kInvert: CPU seconds / (iterations * value).
  const benchmark::Counter::Flags kPerUnit =
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert;
  state.counters["per_root"] = benchmark::Counter(kRoots, kPerUnit);
  state.counters["per_root_per_member"] = benchmark::Counter(double(kRoots) * n, kPerUnit);
  state.counters["evals"] = evaluations;
  // Worst relative error of the roots against the exact cantilever (accuracy bought per time).
  const std::vector<double> exact = ExactCantileverFrequencies(kRoots);
  double worst = 0.0;
  for (int k = 0; k < kRoots; ++k)
    worst = std::max(worst, std::abs(check.omega[k] - exact[k]) / exact[k]);
  state.counters["rel_err"] = worst;
}
BENCHMARK(BM_TimePerRoot)
    ->ArgsProduct({{10, 100, 1000, 10000}, {0, 1}})
    ->ArgNames({"members", "distinct"})
    ->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------
// (d) one member: double, Dual with n directions, central differences in n directions

/// Beam and omega with q = m omega^2 L^4 / EI = target (L = 1.3, EI = 2, m = 0.7).
BeamProperties<double> BeamAt(double q, double* omega) {
  const BeamProperties<double> p{1.3, 2.0, 0.7};
  *omega = std::sqrt(q * p.EI / (p.m * std::pow(p.L, 4)));
  return p;
}

void BM_StiffnessDouble(benchmark::State& state, double q) {
  double omega = 0;
  BeamProperties<double> p = BeamAt(q, &omega);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(omega);
    Matrix4<double> K = DynamicStiffness(p, omega);
    benchmark::DoNotOptimize(K);
  }
}

void BM_StiffnessDual(benchmark::State& state, double q) {
  const int n = static_cast<int>(state.range(0));
  double w = 0;
  const BeamProperties<double> p = BeamAt(q, &w);
  // omega, L, EI, m seeded in directions 0..3 (mod n); the other directions stay zero but are
  // carried through every operation, as in a gradient with n parameters.
  BeamProperties<Dual> pd{MakeVariable(p.L, n, 1 % n), MakeVariable(p.EI, n, 2 % n),
                          MakeVariable(p.m, n, 3 % n)};
  Dual omega = MakeVariable(w, n, 0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pd);
    benchmark::DoNotOptimize(omega);
    Matrix4<Dual> K = DynamicStiffness(pd, omega);
    benchmark::DoNotOptimize(K);
  }
}

void BM_StiffnessCentralDifference(benchmark::State& state, double q) {
  const int n = static_cast<int>(state.range(0));
  double omega0 = 0;
  const BeamProperties<double> p0 = BeamAt(q, &omega0);
  // Direction k perturbs (omega, L, EI, m)[k % 4] by the relative step cbrt(eps).
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());
  std::vector<Matrix4<double>> dK(n);
  for (auto _ : state) {
    BeamProperties<double> p = p0;
    double omega = omega0;
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(omega);
    Matrix4<double> K = DynamicStiffness(p, omega);
    benchmark::DoNotOptimize(K);
    for (int k = 0; k < n; ++k) {
      double* x = k % 4 == 0 ? &omega : k % 4 == 1 ? &p.L : k % 4 == 2 ? &p.EI : &p.m;
      const double x0 = *x, step = h * x0;
      *x = x0 + step;
      const Matrix4<double> Kp = DynamicStiffness(p, omega);
      *x = x0 - step;
      const Matrix4<double> Km = DynamicStiffness(p, omega);
      *x = x0;
      dK[k] = (Kp - Km) / (2.0 * step);
    }
    benchmark::DoNotOptimize(dK.data());
  }
}

BENCHMARK_CAPTURE(BM_StiffnessDouble, series, kSeriesQ)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_StiffnessDouble, scaled, kScaledQ)->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_StiffnessDual, series, kSeriesQ)
    ->Arg(1)
    ->Arg(3)
    ->Arg(6)
    ->Arg(16)
    ->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_StiffnessDual, scaled, kScaledQ)
    ->Arg(1)
    ->Arg(3)
    ->Arg(6)
    ->Arg(16)
    ->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_StiffnessCentralDifference, series, kSeriesQ)
    ->Arg(3)
    ->Arg(6)
    ->Unit(benchmark::kNanosecond);
BENCHMARK_CAPTURE(BM_StiffnessCentralDifference, scaled, kScaledQ)
    ->Arg(3)
    ->Arg(6)
    ->Unit(benchmark::kNanosecond);

// ---------------------------------------------------------------------------------------------
// Ratios after the run

/// Console output as usual, plus the CPU seconds per iteration of every run by name.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : benchmark::ConsoleReporter(OO_None) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred || run.run_type != Run::RT_Iteration || run.iterations == 0) continue;
      const double t = run.cpu_accumulated_time / static_cast<double>(run.iterations);
      const std::string name = run.benchmark_name();
      auto it = seconds_.find(name);
      if (it == seconds_.end())
        seconds_[name] = t;
      else
        it->second = std::min(it->second, t);
    }
  }

  /// CPU seconds per iteration of the run called name, or NaN if it did not run.
  double Seconds(const std::string& name) const {
    auto it = seconds_.find(name);
    return it == seconds_.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  }

 private:
  std::map<std::string, double> seconds_;
};

void PrintRatio(const char* what, double numerator, double denominator) {
  const double r = numerator / denominator;
  if (std::isfinite(r)) std::printf("  %-58s %8.3f\n", what, r);
}

void PrintSummary(const RatioReporter& rep) {
  std::printf("\nRatios of CPU time per iteration\n");
  for (const char* c : {"minimast", "chain1000", "chain1000_nonuniform"}) {
    const std::string s(c);
    const double f = rep.Seconds("BM_Frequencies/" + s);
    if (!std::isfinite(f)) continue;
    std::printf(" %s\n", c);
    PrintRatio("(frequencies + gradients) / frequencies",
               rep.Seconds("BM_FrequenciesAndGradients/" + s), f);
    const double g = rep.Seconds("BM_Gradients/" + s);
    PrintRatio("gradients alone / frequencies", g, f);
    // The same ratio from the separate gradient run: steadier when the 1000-member solves
    // run a single iteration each.
    PrintRatio("1 + gradients alone / frequencies", f + g, f);
    PrintRatio("operator built inside / outside the loop",
               rep.Seconds("BM_FrequenciesBuildOperator/" + s), f);
  }
  for (const char* omega : {"0", "1500"}) {
    const double response = rep.Seconds(std::string("BM_HetenyiResponse/") + omega);
    if (!std::isfinite(response)) continue;
    std::printf(" Hetenyi's rail, omega = %s rad/s\n", omega);
    PrintRatio("states at points / SolveResponse and its states",
               rep.Seconds(std::string("BM_HetenyiAtPoints/") + omega), response);
  }
  for (int distinct : {0, 1}) {
    const std::string suffix = "/distinct:" + std::to_string(distinct);
    if (std::isfinite(rep.Seconds("BM_TimePerRoot/members:10" + suffix)))
      std::printf(" time per root, uniform cantilever (%d roots), %s\n", kRoots,
                  distinct ? "members kept distinct" : "members merged by the solver");
    double previous = std::numeric_limits<double>::quiet_NaN();
    for (int n : {10, 100, 1000}) {
      const double per_root =
          rep.Seconds("BM_TimePerRoot/members:" + std::to_string(n) + suffix) / kRoots;
      if (!std::isfinite(per_root)) continue;
      std::printf("  %5d members: %10.2f us per root, %8.3f us per root per member", n,
                  1e6 * per_root, 1e6 * per_root / n);
      if (std::isfinite(previous))
        std::printf(", growth exponent vs previous %.2f", std::log10(per_root / previous));
      std::printf("\n");
      previous = per_root;
    }
  }
  for (const char* b : {"series", "scaled"}) {
    const std::string s(b);
    const double d = rep.Seconds("BM_StiffnessDouble/" + s);
    if (!std::isfinite(d)) continue;
    std::printf(" one DynamicStiffness, %s branch (double = %.1f ns)\n", b, 1e9 * d);
    for (int n : {1, 3, 6, 16})
      PrintRatio(("Dual, " + std::to_string(n) + " directions / double").c_str(),
                 rep.Seconds("BM_StiffnessDual/" + s + "/" + std::to_string(n)), d);
    for (int n : {3, 6})
      PrintRatio(("central differences, " + std::to_string(n) + " directions (" +
                  std::to_string(1 + 2 * n) + " evaluations) / double")
                     .c_str(),
                 rep.Seconds("BM_StiffnessCentralDifference/" + s + "/" + std::to_string(n)), d);
  }
}

}  // namespace
}  // namespace holzer

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
#ifndef NDEBUG
  std::printf("warning: assertions are enabled; measure in a Release build\n");
#endif
  holzer::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  holzer::PrintSummary(reporter);
  benchmark::Shutdown();
  return 0;
}
