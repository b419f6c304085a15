# holzer::optim - solver-independent least squares, Levenberg-Marquardt, Ipopt and NLopt adapters.
# Ipopt and NLopt are private: their headers never appear in the public optim headers.
add_library(holzer_optim STATIC
  problem.cpp
  report.cpp
  levenberg_marquardt.cpp
  ipopt_solver.cpp
  nlopt_solver.cpp
  minimize.cpp
  network_estimation.cpp
  multistart.cpp
  detail/evaluation.cpp)
add_library(holzer::optim ALIAS holzer_optim)
set_target_properties(holzer_optim PROPERTIES EXPORT_NAME optim)
target_include_directories(holzer_optim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/holzer>)
target_link_libraries(holzer_optim
  PUBLIC holzer::ad Eigen3::Eigen
  PRIVATE NLopt::nlopt PkgConfig::IPOPT holzer_warnings)

# Estimation files (YAML) -> NetworkEstimationData; yaml-cpp stays private.
add_library(holzer_estimation_file STATIC estimation_file.cpp)
add_library(holzer::estimation_file ALIAS holzer_estimation_file)
set_target_properties(holzer_estimation_file PROPERTIES EXPORT_NAME estimation_file)
target_include_directories(holzer_estimation_file PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/holzer>)
target_link_libraries(holzer_estimation_file
  PUBLIC holzer::optim holzer::io PRIVATE yaml-cpp holzer_warnings)

install(TARGETS holzer_optim holzer_estimation_file EXPORT holzerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES problem.hpp report.hpp levenberg_marquardt.hpp ipopt_solver.hpp nlopt_solver.hpp
        minimize.hpp network_estimation.hpp multistart.hpp estimation_file.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holzer/optim)
