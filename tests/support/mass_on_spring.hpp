// Test support: one degree of freedom as a network, M s^2 + c s + k, for the damped-root, loop
// and transfer-function tests.
#pragma once

#include "core/network/network.hpp"

namespace holzer::test {

/// A mass M (body "mass") on a massless rod "spring" of axial stiffness k (EA / L, L = 1) with
/// a dashpot "dashpot" c to the ground, the network solving uz only.
inline Network<double> MassOnSpring(double k, double M, double c) {
  Network<double> net;
  net.name = "sdof";
  net.solved = {false, false, true, false, false, false};
  net.nodes = {{"ground", {0, 0, 0}}, {"mass", {0, 0, 1}}};
  NetworkMember<double> m;
  m.name = "spring", m.node_a = 0, m.node_b = 1;
  m.section = Section<double>{k, 0.0, 0.0, 0.0, 0.0, 0.0};
  m.ref = {1, 0, 0}, m.offset_a.setZero(), m.offset_b.setZero();
  net.members = {m};
  NetworkBody<double> body;
  body.name = "mass", body.node = 1, body.m = M;
  net.bodies = {body};
  NetworkSpring<double> dashpot;
  dashpot.name = "dashpot", dashpot.node = 1, dashpot.c(2) = c;
  net.springs = {dashpot};
  NetworkSupport support;
  support.node = 0, support.fixed.fill(true);
  net.supports = {support};
  return net;
}

}  // namespace holzer::test
