// The same data as a network, meshed as a conventional finite-element model
// (tests/support/frame_fe.hpp): the independent method the exact network is checked against.
#pragma once

#include <Eigen/LU>
#include <array>
#include <cmath>

#include "core/network/network.hpp"
#include "tests/support/frame_fe.hpp"

namespace holzer {

inline test::FeModel ToFe(const Network<double>& net, int elements_per_member) {
  test::FeModel fe;
  for (const auto& n : net.nodes) fe.nodes.push_back(n.x);
  for (const auto& m : net.members) {
    test::FeMember e;
    e.a = m.node_a;
    e.b = m.node_b;
    const Section<double>& s = m.section;
    e.s.EA = s.EA, e.s.GJ = s.GJ, e.s.EIx = s.EIx, e.s.EIy = s.EIy, e.s.m = s.m, e.s.Ip = s.Ip;
    e.s.kGAx = s.kGAx, e.s.kGAy = s.kGAy, e.s.rIx = s.rIx, e.s.rIy = s.rIy;
    e.ref = m.ref;
    e.offset_a = m.offset_a;
    e.offset_b = m.offset_b;
    e.elements = elements_per_member;
    fe.members.push_back(e);
  }
  for (const auto& b : net.bodies) {
    test::FeBody e;
    e.node = b.node;
    e.mb = b.m;
    e.Jcg << b.Jxx, b.Jxy, b.Jxz, b.Jxy, b.Jyy, b.Jyz, b.Jxz, b.Jyz, b.Jzz;
    e.c = b.c;
    fe.bodies.push_back(e);
  }
  for (const auto& s : net.springs) {
    test::FeSpring e;
    e.node = s.node;
    for (int k = 0; k < 6; ++k) e.k[k] = s.k(k);
    fe.springs.push_back(e);
  }
  for (const auto& s : net.supports) fe.supports.push_back({s.node, s.fixed});
  return fe;
}

/// FE frequencies with n and 2n elements per member, Richardson-extrapolated with order p
/// (the linear axial/torsion elements' order 2 governs networks; see frame_fe.hpp).
inline Eigen::VectorXd ExtrapolatedFe(const Network<double>& net, int n, int count,
                                      double order = 2.0) {
  const Eigen::VectorXd coarse = test::FeNaturalFrequencies(ToFe(net, n), count, false).omega;
  const Eigen::VectorXd fine = test::FeNaturalFrequencies(ToFe(net, 2 * n), count, false).omega;
  const double f = std::pow(2.0, order);
  return (f * fine - coarse) / (f - 1.0);
}

/// FE frequencies on three meshes (n[0] < n[1] < n[2] elements per member) extrapolated with
/// the error model w_n = w + a h^2 + b h^4, h = 1 / n (Richardson in two orders at once): for
/// networks whose modes stretch or twist the members (linear elements, order 2) and bend them
/// (cubic elements, order 4) alike, where one two-mesh formula leaves the other order behind.
/// The residual is O(h^6).
inline Eigen::VectorXd ExtrapolatedFe3(const Network<double>& net, const std::array<int, 3>& n,
                                       int count) {
  Eigen::Matrix3d A;
  Eigen::MatrixXd y(3, count);
  for (int r = 0; r < 3; ++r) {
    const double h2 = 1.0 / (double(n[r]) * n[r]);
    A.row(r) << 1.0, h2, h2 * h2;
    y.row(r) = test::FeNaturalFrequencies(ToFe(net, n[r]), count, false).omega.transpose();
  }
  return A.partialPivLu().solve(y).row(0).transpose();
}

}  // namespace holzer
