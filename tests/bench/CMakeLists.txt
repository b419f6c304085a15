# Google Benchmark executables: built by default (HOLZER_BUILD_BENCHMARKS), never registered
# with ctest (timings are not pass/fail). Measure in a Release tree (the project default), e.g.
#   ./build/tests/bench/bench_frequencies --benchmark_min_time=0.2

# holzer_add_benchmark(NAME SOURCES a.cpp ... LIBS lib ...): a benchmark executable built with
# warnings as errors.
function(holzer_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark holzer_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Werror)
endfunction()

holzer_add_benchmark(bench_frequencies SOURCES bench_frequencies.cpp LIBS holzer::ad)
holzer_add_benchmark(bench_network SOURCES bench_network.cpp
  LIBS holzer::ad holzer::optim holzer_minimast_estimation holzer_sensitivity_report
  holzer_damped_minimast)
holzer_add_benchmark(bench_transition_zone SOURCES bench_transition_zone.cpp
  LIBS holzer_transition_zone)
