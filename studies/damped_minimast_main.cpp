// damped_minimast: the Rayleigh-damped 3-D Mini-MAST's complex roots (issue 15); runs with no
// arguments.
#include <iostream>

#include "studies/damped_minimast.hpp"

int main(int argc, char** argv) {
  return holzer::studies::RunDampedMiniMast(argc, argv, std::cout, std::cerr);
}
