// Cost of the transition_zone study's objective (issue 5, studies/transition_zone.hpp) on the
// default track (EI = 6.4e6, k 2e7 -> 2e8, spacing 0.2 m), 4 segments, linear grading:
//
//   BM_TransitionValue/LT       the p-mean objective over every load position, no gradient
//   BM_TransitionGradient/LT    the same with the exact gradient in the 4 moduli
//   BM_ResponseStateGradient    one ResponseStateGradient under the load (5 names), the
//                               objective's unit of work
//   BM_SolveResponse            one SolveResponse of the same model and load
//
// LT = transition length in m. main keeps freed memory in the process as the study's main does
// (glibc mallopt; HOLZER_BENCH_DEFAULT_MALLOC=1 in the environment keeps glibc's defaults, under
// which each load position's sparse LU workspace goes back to the kernel).
#include <benchmark/benchmark.h>

#include <cstdlib>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <string>
#include <vector>

#include "ad/response_gradients.hpp"
#include "studies/transition_zone.hpp"

namespace holzer::studies {
namespace {

TransitionDesign Linear(double length) {
  const TransitionTrack t;
  TransitionDesign d;
  d.length = length;
  for (int i = 0; i < 4; ++i) d.k.push_back(t.k_soft + (t.k_stiff - t.k_soft) * (i + 0.5) / 4);
  return d;
}

void BM_TransitionValue(benchmark::State& state) {
  const TransitionTrack track;
  const TransitionDesign d = Linear(static_cast<double>(state.range(0)));
  const int per = PositionsPerSegment(track, 4, d.length);
  for (auto _ : state)
    benchmark::DoNotOptimize(EvaluateTransition(track, d, TransitionVariables{}, per, false));
}
BENCHMARK(BM_TransitionValue)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

void BM_TransitionGradient(benchmark::State& state) {
  const TransitionTrack track;
  const TransitionDesign d = Linear(static_cast<double>(state.range(0)));
  const int per = PositionsPerSegment(track, 4, d.length);
  for (auto _ : state)
    benchmark::DoNotOptimize(EvaluateTransition(track, d, TransitionVariables{}, per, true));
}
BENCHMARK(BM_TransitionGradient)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

void BM_ResponseStateGradient(benchmark::State& state) {
  const Model<double> model = TransitionModel(TransitionTrack{}, Linear(10.0));
  LoadSet loads;
  loads.points.push_back({2, 0.7, -1e5, 0.0});
  const std::vector<std::string> names = {"load0.x", "t1.k", "t2.k", "t3.k", "t4.k"};
  for (auto _ : state)
    benchmark::DoNotOptimize(ResponseStateGradient(model, loads, 0.0, 2, 0.7, names, 0));
}
BENCHMARK(BM_ResponseStateGradient)->Unit(benchmark::kMicrosecond);

void BM_SolveResponse(benchmark::State& state) {
  const Model<double> model = TransitionModel(TransitionTrack{}, Linear(10.0));
  LoadSet loads;
  loads.points.push_back({2, 0.7, -1e5, 0.0});
  for (auto _ : state) benchmark::DoNotOptimize(SolveResponse(model, loads, 0.0));
}
BENCHMARK(BM_SolveResponse)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace holzer::studies

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  if (std::getenv("HOLZER_BENCH_DEFAULT_MALLOC") == nullptr) {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
  }
#endif
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
