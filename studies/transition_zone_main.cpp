// transition_zone: issue 5's transition-zone design; runs with no arguments.
#include <iostream>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "studies/transition_zone.hpp"

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // Every load position is a new SolveResponse whose sparse LU allocates and frees about a
  // megabyte of workspace; glibc's default policy hands that back to the kernel each time (heap
  // trim / munmap, a TLB flush), which was 60 % of an objective evaluation at Lt = 30 m
  // (88 ms -> 23 ms with the memory kept). Keep freed memory in the process.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
#endif
  return holzer::studies::RunTransitionZone(argc, argv, std::cout, std::cerr);
}
