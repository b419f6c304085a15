// holzer SUBCOMMAND MODEL.yaml [options]: the general driver (see driver.hpp).
#include <iostream>

#include "studies/driver.hpp"

int main(int argc, char** argv) { return holzer::RunHolzer(argc, argv, std::cout, std::cerr); }
