add_library(holzer_ad STATIC response_gradients.cpp
                              network_gradients.cpp network_response_gradients.cpp
                              network_sensitivity.cpp)
add_library(holzer::ad ALIAS holzer_ad)
set_target_properties(holzer_ad PROPERTIES EXPORT_NAME ad)
target_include_directories(holzer_ad PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/holzer>)
target_link_libraries(holzer_ad PUBLIC holzer::core Eigen3::Eigen PRIVATE holzer_warnings)
install(TARGETS holzer_ad EXPORT holzerTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/holzer/ad
        FILES_MATCHING PATTERN "*.hpp")
