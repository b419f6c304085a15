// minimast_tmm: seed 000's planar Mini-MAST study; runs with no arguments.
#include <iostream>

#include "studies/minimast_tmm.hpp"

int main(int argc, char** argv) {
  return holzer::studies::RunMinimastTmm(argc, argv, std::cout, std::cerr);
}
