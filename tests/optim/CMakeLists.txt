# optim tests (ctest -R optim): every suite name starts with "optim_".
holzer_add_test(test_optim
  SOURCES test_problems.cpp test_problem.cpp test_report.cpp test_solvers.cpp
          test_monte_carlo.cpp test_multistart.cpp
  LIBS holzer::optim)

holzer_add_test(test_optim_minimize
  SOURCES test_minimize.cpp
  LIBS holzer::optim)

holzer_add_test(test_optim_network_estimation
  SOURCES test_network_estimation.cpp
  LIBS holzer::optim)
