// Cost of 3-D network frequencies and their exact gradients (issue 3, "Speed").
//
//   BM_MiniMast3D               every mode of the 3-D Mini-MAST below 100 Hz (21 roots incl.
//                               6 rigid), shapes and kinds
//   BM_MiniMast3DGradients      the same plus derivatives of every root in 10 parameters
//                               (repeated roots: directional derivatives)
//   BM_SensitivityReport        issue 14's whole report of the 3-D Mini-MAST: every mode below
//                               100 Hz and all 81 parameters, five-point differences re-solved
//                               (132 solves), the tip's two receptances, the HTML, JSON, CSV
//                               and VTK text built in memory (the study's options; goal: under
//                               2 s)
//   BM_ClampedMiniMast3D        the clamped Mini-MAST's modes below 100 Hz (undamped)
//   BM_DampedMiniMast3D         the same with Rayleigh damping and damped absorbers (the study
//                               damped_minimast): every complex root below 100 Hz, certified
//                               (issue 15's goal: within 3 x the undamped solve)
//   BM_DampedMiniMast3DGradients  the same plus ds/dp of every simple root for all 111
//                               parameters (goal: <= 2 x the roots alone)
//   BM_TrussFrequencies/BAYS    first 10 roots of SpaceTrussTower(BAYS) (12 members per bay);
//                               counter per_root (CPU seconds per root)
//   BM_TrussGradients/BAYS      the same with modes and gradients in 10 parameters
//   BM_EstimationResiduals/I    the residuals of minimast_estimation's problem at the prior
//                               (I = 0: Euler, 9 unknowns; 1: Timoshenko + appendage, 12
//                               unknowns, two windows around the absorber frequency)
//   BM_EstimationJacobian/I     the same with the exact Jacobian
//   BM_TrussResponse/BAYS       harmonic response of SpaceTrussTower(BAYS) at half its first
//                               root to a force and moment at the top (every node's six DOFs)
//   BM_TrussResponseGradients/BAYS  three of those displacements with their derivatives in 10
//                               parameters and omega (one adjoint solve each)
// main prints the gradient-to-value ratios after the runs.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "ad/network_response_gradients.hpp"
#include "core/network/reference_networks.hpp"
#include "optim/network_estimation.hpp"
#include "studies/damped_minimast.hpp"
#include "studies/minimast_estimation.hpp"
#include "studies/network_vtk.hpp"
#include "studies/sensitivity_report.hpp"

namespace holzer {
namespace {

std::map<std::string, double>& Times() {
  static std::map<std::string, double> times;
  return times;
}

const std::vector<std::string> kMiniMastParameters = {
    "beam1.EIx", "beam1.EIy", "beam1.GJ", "beam1.EA", "beam1.m",
    "beam2.EIx", "beam2.GJ",  "beam2.m",  "body3.m",  "body3.Jzz"};

FrequencyRequest Below100Hz() {
  FrequencyRequest r;
  r.max_omega = 2.0 * M_PI * 100.0;
  return r;
}

void BM_MiniMast3D(benchmark::State& state) {
  const Network<double> net = MiniMastNetwork();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeNetworkModes(net, Below100Hz()));
}
BENCHMARK(BM_MiniMast3D)->Unit(benchmark::kMillisecond);

void BM_MiniMast3DGradients(benchmark::State& state) {
  const Network<double> net = MiniMastNetwork();
  for (auto _ : state) {
    const NetworkModes modes = ComputeNetworkModes(net, Below100Hz());
    benchmark::DoNotOptimize(NetworkFrequencyDerivatives(net, modes, kMiniMastParameters));
  }
}
BENCHMARK(BM_MiniMast3DGradients)->Unit(benchmark::kMillisecond);

void BM_SensitivityReport(benchmark::State& state) {
  const LoadedModel model(MiniMastNetwork());
  const SensitivityReportOptions options = MiniMastReportOptions(MiniMastNetwork());
  for (auto _ : state) {
    const SensitivityReport report = BuildSensitivityReport(model, options);
    std::ostringstream text;
    WriteSensitivityHtml(report, text);
    WriteSensitivityJson(report, text);
    WriteSensitivityCsv(report, text);
    WriteTransferCsv(report, text);
    for (const NetworkMode& mode : report.s.modes.modes)
      WriteNetworkVtk(text, report.network, "mode", &mode);
    benchmark::DoNotOptimize(text.str().size());
    state.counters["bytes"] = static_cast<double>(text.str().size());
  }
}
BENCHMARK(BM_SensitivityReport)->Unit(benchmark::kMillisecond);

void BM_ClampedMiniMast3D(benchmark::State& state) {
  const Network<double> net = ClampedMiniMastNetwork();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeNetworkModes(net, Below100Hz()));
}
BENCHMARK(BM_ClampedMiniMast3D)->Unit(benchmark::kMillisecond);

void BM_DampedMiniMast3D(benchmark::State& state) {
  const Network<double> net = studies::DampedMiniMast({});
  for (auto _ : state)
    benchmark::DoNotOptimize(DampedNetworkRoots(net, DefaultDampedRegion(2.0 * M_PI * 100.0)));
}
BENCHMARK(BM_DampedMiniMast3D)->Unit(benchmark::kMillisecond);

void BM_DampedMiniMast3DGradients(benchmark::State& state) {
  const Network<double> net = studies::DampedMiniMast({});
  const std::vector<std::string> names = net.ParameterNames();
  for (auto _ : state) {
    const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(2.0 * M_PI * 100.0));
    benchmark::DoNotOptimize(DampedRootDerivatives(net, r, names));
  }
  state.counters["parameters"] = static_cast<double>(names.size());
}
BENCHMARK(BM_DampedMiniMast3DGradients)->Unit(benchmark::kMillisecond);

std::vector<std::string> TrussParameters(const Network<double>& net) {
  std::vector<std::string> names;
  for (int i = 0; i < 5; ++i) {
    names.push_back(net.members[i].name + ".EIx");
    names.push_back(net.members[i].name + ".m");
  }
  return names;
}

void BM_TrussFrequencies(benchmark::State& state) {
  const Network<double> net = SpaceTrussTower(static_cast<int>(state.range(0)));
  FrequencyRequest r;
  r.count = 10;
  for (auto _ : state) benchmark::DoNotOptimize(NetworkNaturalFrequencies(net, r));
  state.counters["members"] = static_cast<double>(net.members.size());
  state.counters["per_root"] =
      benchmark::Counter(10.0 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrussFrequencies)->Arg(5)->Arg(25)->Unit(benchmark::kMillisecond);

void BM_TrussGradients(benchmark::State& state) {
  const Network<double> net = SpaceTrussTower(static_cast<int>(state.range(0)));
  FrequencyRequest r;
  r.count = 10;
  const std::vector<std::string> names = TrussParameters(net);
  for (auto _ : state) {
    const NetworkModes modes = ComputeNetworkModes(net, r);
    benchmark::DoNotOptimize(NetworkFrequencyDerivatives(net, modes, names));
  }
}
BENCHMARK(BM_TrussGradients)->Arg(5)->Arg(25)->Unit(benchmark::kMillisecond);

void BM_EstimationResiduals(benchmark::State& state) {
  const optim::NetworkEstimationProblem problem(
      studies::MinimastEstimationData(state.range(0) == 1));
  const Eigen::VectorXd x = optim::InitialPoint(problem);
  Eigen::VectorXd r;
  std::string error;
  for (auto _ : state)
    if (!problem.Residuals(x, r, &error)) state.SkipWithError(error.c_str());
}
BENCHMARK(BM_EstimationResiduals)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_EstimationJacobian(benchmark::State& state) {
  const optim::NetworkEstimationProblem problem(
      studies::MinimastEstimationData(state.range(0) == 1));
  const Eigen::VectorXd x = optim::InitialPoint(problem);
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  std::string error;
  for (auto _ : state)
    if (!problem.Jacobian(x, r, J, &error)) state.SkipWithError(error.c_str());
}
BENCHMARK(BM_EstimationJacobian)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The tower's top load and the first root's half, for the response benchmarks.
struct TrussHarmonicCase {
  Network<double> net;
  double omega;
  NodeLoad load;
  std::vector<NodeDof> outputs;
};

TrussHarmonicCase TrussHarmonic(int bays) {
  TrussHarmonicCase c{SpaceTrussTower(bays), 0.0, {}, {}};
  FrequencyRequest r;
  r.count = 1;
  c.omega = 0.5 * NetworkNaturalFrequencies(c.net, r).omega[0];
  c.load.node = static_cast<int>(c.net.nodes.size()) - 1;
  c.load.load << 1.0, 0.5, -0.3, 0.0, 0.2, 0.1;
  c.outputs = {{c.load.node, 0}, {c.load.node, 5}, {c.load.node - 2, 2}};
  return c;
}

void BM_TrussResponse(benchmark::State& state) {
  const TrussHarmonicCase c = TrussHarmonic(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(NetworkHarmonicResponse(c.net, c.omega, {c.load}));
  state.counters["members"] = static_cast<double>(c.net.members.size());
}
BENCHMARK(BM_TrussResponse)->Arg(5)->Arg(25)->Unit(benchmark::kMillisecond);

void BM_TrussResponseGradients(benchmark::State& state) {
  const TrussHarmonicCase c = TrussHarmonic(static_cast<int>(state.range(0)));
  const std::vector<std::string> names = TrussParameters(c.net);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        NetworkResponseDerivatives(c.net, c.omega, {c.load}, c.outputs, names));
}
BENCHMARK(BM_TrussResponseGradients)->Arg(5)->Arg(25)->Unit(benchmark::kMillisecond);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Iteration) {
        const std::string name = run.benchmark_name();
        const double t = run.GetAdjustedCPUTime();
        auto it = Times().find(name);
        if (it == Times().end() || t < it->second) Times()[name] = t;
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace
}  // namespace holzer

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  holzer::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = holzer::Times();
  auto ratio = [&](const char* a, const char* b) {
    if (t.count(a) && t.count(b)) std::printf("%-34s / %-28s = %.2f\n", a, b, t.at(a) / t.at(b));
  };
  std::printf("\ngradient-to-value ratios (CPU time):\n");
  ratio("BM_MiniMast3DGradients", "BM_MiniMast3D");
  ratio("BM_DampedMiniMast3D", "BM_ClampedMiniMast3D");
  ratio("BM_DampedMiniMast3DGradients", "BM_DampedMiniMast3D");
  ratio("BM_TrussGradients/5", "BM_TrussFrequencies/5");
  ratio("BM_TrussGradients/25", "BM_TrussFrequencies/25");
  ratio("BM_EstimationJacobian/0", "BM_EstimationResiduals/0");
  ratio("BM_EstimationJacobian/1", "BM_EstimationResiduals/1");
  ratio("BM_TrussResponseGradients/5", "BM_TrussResponse/5");
  ratio("BM_TrussResponseGradients/25", "BM_TrussResponse/25");
  benchmark::Shutdown();
  return 0;
}
