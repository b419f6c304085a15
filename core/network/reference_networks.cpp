#include "core/network/reference_networks.hpp"

#include <stdexcept>
#include <string>

namespace holzer {

Network<double> MiniMastNetwork() {
  Network<double> net;
  net.name = "minimast";
  net.units = "length: ft, mass: slug, time: s, force: lbf";
  const double L = 66.24;
  net.nodes = {
      {"base", {0.0, 0.0, 0.0}}, {"bay10", {0.0, 0.0, L * 10.0 / 18.0}}, {"bay18", {0.0, 0.0, L}}};
  const Section<double> s{10530000.0, 2163465.0, 27565000.0, 27565000.0, 0.1075, 0.27};
  const Eigen::Vector3d ref = Eigen::Vector3d::UnitX(), zero = Eigen::Vector3d::Zero();
  net.members.push_back({"beam1", 0, 1, s, ref, zero, zero});
  net.members.push_back({"beam2", 1, 2, s, ref, zero, zero});
  auto body = [&](const char* name, int node, double m, double radius) {
    NetworkBody<double> b;
    b.name = name;
    b.node = node;
    b.m = m;
    b.Jxx = b.Jyy = m * radius * radius;
    b.Jzz = b.Jxx + b.Jyy;
    b.c = zero;
    return b;
  };
  NetworkBody<double> base = body("body1", 0, 999999999.0, 0.0);
  base.Jxx = base.Jyy = base.Jzz = 1e15;
  net.bodies = {base, body("body2", 1, 3.391, 0.5), body("body3", 2, 10.36, 1.5)};
  return net;
}

Network<double> ClampedMiniMastNetwork() {
  Network<double> net = MiniMastNetwork();
  net.bodies.erase(net.bodies.begin());
  NetworkSupport clamp;
  clamp.node = 0;
  clamp.fixed.fill(true);
  net.supports.push_back(clamp);
  return net;
}

Network<double> SpaceTrussTower(int bays, double a) {
  if (bays < 1) throw std::invalid_argument("SpaceTrussTower: expected bays >= 1");
  Network<double> net;
  net.name = "space truss tower";
  const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int level = 0; level <= bays; ++level)
    for (int c = 0; c < 4; ++c)
      net.nodes.push_back({"n" + std::to_string(level) + "_" + std::to_string(c),
                           Eigen::Vector3d(a * corner[c][0], a * corner[c][1], a * level)});
  // A steel-like tube, SI units: EA, GJ, EI, EI, m, Ip.
  const Section<double> s{4.2e7, 1.6e4, 2.1e4, 2.1e4, 1.6, 1.6e-3};
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  auto node = [](int level, int c) { return 4 * level + (c % 4); };
  auto add = [&](int na, int nb) {
    const Eigen::Vector3d axis = net.nodes[nb].x - net.nodes[na].x;
    const Eigen::Vector3d ref =
        std::abs(axis.normalized().z()) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    net.members.push_back({"m" + std::to_string(net.members.size()), na, nb, s, ref, zero, zero});
  };
  for (int level = 0; level < bays; ++level)
    for (int c = 0; c < 4; ++c) {
      add(node(level, c), node(level + 1, c));          // leg
      add(node(level + 1, c), node(level + 1, c + 1));  // horizontal at the top of the bay
      add(node(level, c), node(level + 1, c + 1));      // face diagonal
    }
  NetworkSupport clamp;
  clamp.fixed.fill(true);
  for (int c = 0; c < 4; ++c) {
    clamp.node = node(0, c);
    net.supports.push_back(clamp);
  }
  // The base ring has no members of its own: join it (rigidly held anyway) by its horizontals.
  for (int c = 0; c < 4; ++c) add(node(0, c), node(0, c + 1));
  return net;
}

}  // namespace holzer
