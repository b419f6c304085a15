# holzer_add_test(NAME SOURCES a.cpp ... LIBS lib ...): a GoogleTest executable built with
# warnings as errors and registered with ctest through gtest_discover_tests.
#
# Test units are compiled with -O1 in optimised builds: they compile 10-20 % faster than at -O3
# and the library they test keeps its own flags. Their own arithmetic gives the same numbers
# (x86-64 SSE2 is IEEE at every -O level; GCC neither contracts to FMA without -mfma nor
# reorders floating-point sums without -ffast-math); only the test-local code runs slower.
# A test of several files is one unity unit: GoogleTest, Eigen and the library headers are
# parsed once (test_optim: six units 38.3 s, one unit 18.0 s), so the files' file-local names
# must differ.
function(holzer_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main holzer_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Werror $<$<NOT:$<CONFIG:Debug>>:-O1>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(ad)
add_subdirectory(optim)
if(HOLZER_BUILD_STUDIES)
  add_subdirectory(studies)
endif()
if(HOLZER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
