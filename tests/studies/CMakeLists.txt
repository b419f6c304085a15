# tests for studies: model files (core/io) and the holzer driver, through RunHolzer.
holzer_add_test(test_studies
  SOURCES test_model_file.cpp test_driver.cpp test_sensitivity_command.cpp
    test_universal_file.cpp test_roots_command.cpp test_frf_command.cpp
  LIBS holzer_driver holzer::io nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(test_studies PRIVATE
  HOLZER_MODELS_DIR="${PROJECT_SOURCE_DIR}/studies/models")

holzer_add_test(test_minimast_tmm
  SOURCES test_minimast_tmm.cpp
  LIBS holzer_studies nlohmann_json::nlohmann_json)

holzer_add_test(test_rail_joint
  SOURCES test_rail_joint.cpp
  LIBS holzer_rail_joint nlohmann_json::nlohmann_json)

holzer_add_test(test_transition_zone
  SOURCES test_transition_zone.cpp
  LIBS holzer_transition_zone nlohmann_json::nlohmann_json)
holzer_add_test(test_network_file SOURCES test_network_file.cpp
  LIBS holzer::io holzer_minimast_pdemod)
target_compile_definitions(test_network_file PRIVATE
  HOLZER_MODELS_DIR="${PROJECT_SOURCE_DIR}/studies/models")

holzer_add_test(test_rail_moving_load
  SOURCES test_rail_moving_load.cpp
  LIBS holzer_rail_moving_load nlohmann_json::nlohmann_json)

holzer_add_test(test_minimast_estimation
  SOURCES test_minimast_estimation.cpp
  LIBS holzer_minimast_estimation nlohmann_json::nlohmann_json)

holzer_add_test(test_estimation_file
  SOURCES test_estimation_file.cpp
  LIBS holzer_driver holzer_minimast_estimation nlohmann_json::nlohmann_json)
target_compile_definitions(test_estimation_file PRIVATE
  HOLZER_MODELS_DIR="${PROJECT_SOURCE_DIR}/studies/models")

# The sensitivity report rendered in headless Chromium (scripts/setup-debian.sh --tests):
# no console message, every figure of non-zero size; the screenshot stays in the build folder
# (tests/studies/sensitivity_report_render/report.png).
add_test(NAME SensitivityReportRendersInChromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_report.sh $<TARGET_FILE:sensitivity_report>
          ${CMAKE_CURRENT_BINARY_DIR}/sensitivity_report_render)

holzer_add_test(test_damped_minimast SOURCES test_damped_minimast.cpp
  LIBS holzer_damped_minimast)
