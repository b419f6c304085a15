# holzer::io - model files (YAML: model_file.hpp planar, network_file.hpp 3-D) -> the engine's
# network (loaded_model.hpp, either kind).
# yaml-cpp is private: no yaml-cpp type appears in the public header.
add_library(holzer_io STATIC model_file.cpp network_file.cpp loaded_model.cpp measured_modes.cpp
  universal_file.cpp)
add_library(holzer::io ALIAS holzer_io)
set_target_properties(holzer_io PROPERTIES EXPORT_NAME io)
target_include_directories(holzer_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/holzer>)
target_link_libraries(holzer_io PUBLIC holzer::core PRIVATE yaml-cpp holzer_warnings)
install(TARGETS holzer_io EXPORT holzerTargets)
install(FILES model_file.hpp network_file.hpp loaded_model.hpp measured_modes.hpp
              universal_file.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holzer/core/io)
