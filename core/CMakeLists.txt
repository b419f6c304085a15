add_library(holzer_core STATIC
  euler_beam.cpp euler_beam_dual.cpp axial_beam.cpp timoshenko_beam.cpp timoshenko_beam_dual.cpp
  model.cpp reference_models.cpp frequencies.cpp response.cpp
  foundation/dynamic_closed_forms.cpp)
add_library(holzer::core ALIAS holzer_core)
set_target_properties(holzer_core PROPERTIES EXPORT_NAME core)
target_include_directories(holzer_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/holzer>)
target_link_libraries(holzer_core PUBLIC Eigen3::Eigen PRIVATE holzer_warnings)
install(TARGETS holzer_core EXPORT holzerTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holzer/core
        FILES_MATCHING PATTERN "*.hpp")
add_subdirectory(io)
add_subdirectory(network)
