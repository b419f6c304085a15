// minimast_estimation: seed 001's Mini-MAST parameter estimation; runs with no arguments.
#include <iostream>

#include "studies/minimast_estimation.hpp"

int main(int argc, char** argv) {
  return holzer::studies::RunMinimastEstimation(argc, argv, std::cout, std::cerr);
}
