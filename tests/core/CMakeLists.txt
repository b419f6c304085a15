holzer_add_test(test_core
  SOURCES test_beam_matrices.cpp test_frequencies.cpp test_modes.cpp test_transient.cpp
  LIBS holzer::core)
holzer_add_test(test_winkler_member SOURCES test_winkler_member.cpp LIBS holzer::ad)
holzer_add_test(test_axial_beam SOURCES test_axial_beam.cpp LIBS holzer::ad holzer::io)
holzer_add_test(test_response SOURCES test_response.cpp test_springs.cpp LIBS holzer::ad)
add_subdirectory(foundation)
holzer_add_test(test_network
  SOURCES network/test_network_frequencies.cpp network/test_network_modes.cpp
          network/test_network_foundation.cpp network/test_network_response.cpp
          network/test_plane_network.cpp network/test_network_tails.cpp
          network/test_network_chains.cpp network/test_damped_roots.cpp
          network/test_network_loop.cpp network/test_network_transfer.cpp
  LIBS holzer::ad holzer_test_fe)
holzer_add_test(test_planar_model_network SOURCES network/test_planar_model_network.cpp
  LIBS holzer::ad holzer::io)
target_compile_definitions(test_planar_model_network PRIVATE
  HOLZER_MODELS_DIR="${PROJECT_SOURCE_DIR}/studies/models")
holzer_add_test(test_network_appendage SOURCES network/test_network_appendage.cpp LIBS holzer::ad)
holzer_add_test(test_damped_fe SOURCES network/test_damped_fe.cpp LIBS holzer::ad holzer_test_fe)
# The 50-digit reference (Boost.Multiprecision, header-only from libboost-dev) at -O2: its
# arithmetic is the test's own.
find_package(Boost 1.74 REQUIRED)
holzer_add_test(test_chain_reference SOURCES network/test_chain_reference.cpp
  LIBS holzer::core Boost::headers)
target_compile_options(test_chain_reference PRIVATE -O2)
holzer_add_test(test_frame_reference SOURCES network/test_frame_reference.cpp
  LIBS holzer::core Boost::headers)
target_compile_options(test_frame_reference PRIVATE -O2)
holzer_add_test(test_timoshenko_beam SOURCES test_timoshenko_beam.cpp LIBS holzer::core)
holzer_add_test(test_tails SOURCES test_tails.cpp LIBS holzer::ad holzer::io)
