holzer_add_test(test_core
  SOURCES test_beam_matrices.cpp test_frequencies.cpp test_modes.cpp test_transient.cpp
  LIBS holzer::core)
add_subdirectory(foundation)
