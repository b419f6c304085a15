#include "core/reference_models.hpp"

#include <stdexcept>

namespace holzer {

Model<double> UniformCantilever(int n_members, double L, double EI, double m) {
  if (n_members < 1) throw std::invalid_argument("UniformCantilever: expected n_members >= 1");
  Model<double> model;
  model.name = "uniform cantilever";
  // Names n0..nN are distinct: appended without AddNode's search (linear per node).
  for (int i = 0; i <= n_members; ++i) model.nodes.push_back("n" + std::to_string(i));
  for (int i = 0; i < n_members; ++i)
    model.members.push_back({"m" + std::to_string(i), i, i + 1, {L / n_members, EI, m}});
  model.supports.push_back({0, SupportKind::kClamped});
  return model;
}

Model<double> MiniMastPlanar() {
  Model<double> model;
  model.name = "minimast_planar";
  model.units = "length ft, mass slug, time s, force lbf";
  model.AddNode("base");
  model.AddNode("bay10");
  model.AddNode("bay18");
  const double L = 66.24, EI = 27565000.0, m = 0.1075;
  model.members.push_back({"beam1", 0, 1, {L * 10.0 / 18.0, EI, m}});
  model.members.push_back({"beam2", 1, 2, {L * 8.0 / 18.0, EI, m}});
  model.bodies.push_back({"bay10", 1, {3.391, 3.391 * 0.5 * 0.5, 0.0, 0.0}});
  model.bodies.push_back({"tip", 2, {10.36, 10.36 * 1.5 * 1.5, 0.0, 0.0}});
  model.supports.push_back({0, SupportKind::kClamped});
  return model;
}

Model<double> MiniMastPlanarWithOffsets() {
  Model<double> model = MiniMastPlanar();
  model.name = "minimast_planar with offsets";
  model.bodies[0].body.rL = 0.4;
  model.bodies[0].body.rR = 0.3;
  model.bodies[1].body.rL = 0.8;
  return model;
}

}  // namespace holzer
