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

install(TARGETS holzer_optim EXPORT holzerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES problem.hpp report.hpp levenberg_marquardt.hpp ipopt_solver.hpp nlopt_solver.hpp
        minimize.hpp network_estimation.hpp multistart.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holzer/optim)
