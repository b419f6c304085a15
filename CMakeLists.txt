cmake_minimum_required(VERSION 3.22)
project(holzer VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact distributed-parameter structural dynamics with exact derivatives")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOLZER_BUILD_TESTS "Build the test suite" ON)
option(HOLZER_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(HOLZER_BUILD_STUDIES "Build the driver and the studies" ON)
option(HOLZER_WERROR "Treat warnings as errors" OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# Warnings for every target of the project (not for imported ones).
add_library(holzer_warnings INTERFACE)
target_compile_options(holzer_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${HOLZER_WERROR}>:-Werror>)
set_target_properties(holzer_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS holzer_warnings EXPORT holzerTargets)  # link-only: flags do not reach users

add_subdirectory(core)
add_subdirectory(ad)
add_subdirectory(optim)
if(HOLZER_BUILD_STUDIES)
  find_package(CLI11 CONFIG REQUIRED)
  find_package(nlohmann_json 3.2 REQUIRED)
  find_package(fmt REQUIRED)
  add_subdirectory(studies)
endif()

if(HOLZER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

# Package config so that a user's project can find_package(holzer).
include(CMakePackageConfigHelpers)
install(EXPORT holzerTargets NAMESPACE holzer:: FILE holzerTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/holzer)
configure_package_config_file(cmake/holzerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/holzerConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/holzer)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/holzerConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/holzerConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/holzerConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/holzer)
