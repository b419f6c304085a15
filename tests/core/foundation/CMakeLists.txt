holzer_add_test(test_foundation
  SOURCES test_winkler_closed_forms.cpp
  LIBS holzer::core)
