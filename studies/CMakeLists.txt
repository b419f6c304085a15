# studies: the general driver `holzer` and one executable per seed study.

# The sensitivity report (HTML, JSON, CSV) of `holzer sensitivity` and the study.
add_library(holzer_sensitivity_report STATIC sensitivity_report.cpp network_vtk.cpp)
target_include_directories(holzer_sensitivity_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_sensitivity_report
  PUBLIC holzer::io holzer::ad
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)

# The driver's logic as a library (tested through RunHolzer in tests/studies).
add_library(holzer_driver STATIC driver.cpp estimate_command.cpp)
target_include_directories(holzer_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_driver
  PUBLIC holzer::io holzer::ad holzer::estimation_file holzer_sensitivity_report
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)

# holzer SUBCOMMAND MODEL.yaml [options]
add_executable(holzer holzer_main.cpp)
target_link_libraries(holzer PRIVATE holzer_driver holzer_warnings)
install(TARGETS holzer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/holzer/models
        FILES_MATCHING PATTERN "*.yaml")

# The studies' command lines (CLI11 compiled once, studies/command_line.hpp).
add_library(holzer_command_line STATIC command_line.cpp)
target_include_directories(holzer_command_line PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_command_line PRIVATE CLI11::CLI11 holzer_warnings)

# Seed studies: one add_executable per study, each runnable with no arguments.
add_library(holzer_studies STATIC minimast_tmm.cpp svg_plot.cpp)
target_include_directories(holzer_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_studies
  PUBLIC holzer::io holzer::ad holzer::optim holzer_command_line
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)

# minimast_tmm: seed 000's planar Mini-MAST study (Table 5.1, time-domain MLE).
add_executable(minimast_tmm minimast_tmm_main.cpp)
target_link_libraries(minimast_tmm PRIVATE holzer_studies holzer_warnings)
install(TARGETS minimast_tmm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# rail_joint: seed 002's rail joint (exact joined rails, network cross-check, small parameter).
add_library(holzer_rail_joint STATIC rail_joint.cpp)
target_include_directories(holzer_rail_joint PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_rail_joint
  PUBLIC holzer_studies
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)
add_executable(rail_joint rail_joint_main.cpp)
target_link_libraries(rail_joint PRIVATE holzer_rail_joint holzer_warnings)
install(TARGETS rail_joint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# transition_zone: issue 5's transition-zone design (Ipopt and NLopt on exact gradients, sweep).
add_library(holzer_transition_zone STATIC transition_zone.cpp transition_zone_study.cpp)
target_include_directories(holzer_transition_zone PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_transition_zone
  PUBLIC holzer_studies
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)
add_executable(transition_zone transition_zone_main.cpp)
target_link_libraries(transition_zone PRIVATE holzer_transition_zone holzer_warnings)
install(TARGETS transition_zone RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# minimast_pdemod: seed 001's a-priori 3-D Mini-MAST beside Table 1 (issue 3).
add_library(holzer_minimast_pdemod STATIC minimast_pdemod.cpp)
target_include_directories(holzer_minimast_pdemod PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_minimast_pdemod
  PUBLIC holzer::io holzer::core holzer_command_line
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)
add_executable(minimast_pdemod minimast_pdemod_main.cpp)
target_link_libraries(minimast_pdemod PRIVATE holzer_minimast_pdemod holzer_warnings)
install(TARGETS minimast_pdemod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# rail_moving_load: a moving load on an infinite rail (critical speed, amplification vs speed).
add_library(holzer_rail_moving_load STATIC rail_moving_load.cpp)
target_include_directories(holzer_rail_moving_load PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_rail_moving_load
  PUBLIC holzer_studies
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)
add_executable(rail_moving_load rail_moving_load_main.cpp)
target_link_libraries(rail_moving_load PRIVATE holzer_rail_moving_load holzer_warnings)
install(TARGETS rail_moving_load RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# minimast_estimation: seed 001's Bayesian updating of the 3-D Mini-MAST (issue 4).
add_library(holzer_minimast_estimation STATIC minimast_estimation.cpp)
target_include_directories(holzer_minimast_estimation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_minimast_estimation
  PUBLIC holzer::optim holzer::core holzer_studies
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt holzer_warnings)
add_executable(minimast_estimation minimast_estimation_main.cpp)
target_link_libraries(minimast_estimation PRIVATE holzer_minimast_estimation holzer_warnings)
install(TARGETS minimast_estimation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# sensitivity_report: issue 14's report of the 3-D Mini-MAST a-priori model (HTML, JSON, CSV).
add_executable(sensitivity_report sensitivity_report_main.cpp)
target_link_libraries(sensitivity_report
  PRIVATE holzer_sensitivity_report holzer_command_line fmt::fmt holzer_warnings)
install(TARGETS sensitivity_report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# damped_minimast: issue 15's complex roots of the Rayleigh-damped 3-D Mini-MAST.
add_library(holzer_damped_minimast STATIC damped_minimast.cpp)
target_include_directories(holzer_damped_minimast PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(holzer_damped_minimast
  PUBLIC holzer::core PRIVATE holzer_command_line nlohmann_json::nlohmann_json fmt::fmt
  holzer_warnings)
add_executable(damped_minimast damped_minimast_main.cpp)
target_link_libraries(damped_minimast PRIVATE holzer_damped_minimast holzer_warnings)
install(TARGETS damped_minimast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
