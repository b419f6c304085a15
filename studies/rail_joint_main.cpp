// rail_joint: seed 002's rail-joint study; runs with no arguments.
#include <iostream>

#include "studies/rail_joint.hpp"

int main(int argc, char** argv) {
  return holzer::studies::RunRailJoint(argc, argv, std::cout, std::cerr);
}
