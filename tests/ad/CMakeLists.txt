holzer_add_test(test_ad SOURCES test_frequency_gradients.cpp test_mode_gradients.cpp
                        test_response_gradients.cpp LIBS holzer::ad)
holzer_add_test(test_network_gradients
  SOURCES test_network_gradients.cpp test_network_response_gradients.cpp LIBS holzer::ad)
holzer_add_test(test_network_sensitivity SOURCES test_network_sensitivity.cpp LIBS holzer::ad)
