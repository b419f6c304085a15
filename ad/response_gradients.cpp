// Derivatives of a planar model's response, answered by the one engine: the model's plane
// network (core/network/planar_network.hpp) and NetworkPointResponseDerivatives
// (ad/network_response_gradients.hpp), whose forward derivatives at the solution are
//   K u' = f' - K' u                                                                    (1)
// on the response's factorisation, in complex arithmetic where a tail radiates,
//   K u' = f' - (K_r' u_r - K_i' u_i) - i (K_r' u_i + K_i' u_r),                          (2)
// then the state at the point on duals from the exact field (3). The planar names map onto
// the network's: load<j>.force = load<j>.Fy, load<j>.moment = load<j>.Mz, load<j>.x =
// load<j>.s, dload<j>.q = dload<j>.qy; the model's own parameters through PlanarModelSeeder.
// Amplitude and phase follow by the chain rule: d|z| = (Re z d Re z + Im z d Im z) / |z|,
// d arg z = (Re z d Im z - Im z d Re z) / |z|^2.                                           (4)
#include "ad/response_gradients.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ad/network_response_gradients.hpp"
#include "core/network/planar_network.hpp"

namespace holzer {

namespace {

/// The network's name of a planar name (the load names renamed, the model's kept).
std::string NetworkName(const std::string& name) {
  const size_t dot = name.find('.');
  if (dot == std::string::npos) return name;
  const std::string head = name.substr(0, dot), property = name.substr(dot + 1);
  const bool load = head.rfind("load", 0) == 0, dload = head.rfind("dload", 0) == 0;
  if (load && property == "force") return head + ".Fy";
  if (load && property == "moment") return head + ".Mz";
  if (load && property == "x") return head + ".s";
  if (dload && property == "q") return head + ".qy";
  return name;
}

/// The state gradient at a planar point (or under point load at_load) on the one engine.
StateGradient PlanarStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                  const PlanarPoint& point, const std::vector<std::string>& names,
                                  int at_load) {
  model.Validate();
  if (at_load >= static_cast<int>(loads.points.size()))
    throw std::invalid_argument("ResponseStateGradient: no point load " + std::to_string(at_load));
  const PlanarLoadsOnNetwork mapped = PlanarLoadsOf(model, loads);
  NetworkResponsePoint at;
  at.load = at_load;
  PlanarPoint planar = point;
  if (at_load >= 0) {
    const PointLoad& l = loads.points[at_load];
    planar = {l.tail >= 0 ? -1 : l.member, l.tail, l.x};
  } else {
    at.at = PlanarPointOnNetwork(model, point);
  }
  std::vector<std::string> network_names;
  for (const std::string& name : names) network_names.push_back(NetworkName(name));
  const NetworkPointGradients g =
      NetworkPointResponseDerivatives(PlanarModelNetwork(model), omega, {}, mapped.points, {at},
                                      mapped.distributed, network_names, PlanarModelSeeder(model));
  StateGradient out;
  out.status = g.status;
  out.message = g.message;
  out.d_state = out.d_state_imag = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, names.size());
  if (g.status != ComputationStatus::kSuccess) return out;
  const Eigen::Matrix<double, 4, 12> S = PlanarStateRows(PlanarPointDirection(model, planar));
  out.is_complex = g.complex;
  out.state = S * g.values.row(0).transpose();
  out.state_imag = S * g.values_imag.row(0).transpose();
  out.d_state = S * g.d_values[0];
  out.d_state_imag = S * g.d_values_imag[0];
  return out;
}

}  // namespace

Vector4<double> StateGradient::Amplitude() const {
  Vector4<double> a;
  for (int i = 0; i < 4; ++i) a(i) = std::hypot(state(i), state_imag(i));
  return a;
}

Eigen::Matrix<double, 4, Eigen::Dynamic> StateGradient::DAmplitude() const {  // (4)
  const Vector4<double> a = Amplitude();
  Eigen::Matrix<double, 4, Eigen::Dynamic> d(4, d_state.cols());
  for (int i = 0; i < 4; ++i) {
    if (a(i) == 0.0) {
      d.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    d.row(i) = (state(i) * d_state.row(i) + state_imag(i) * d_state_imag.row(i)) / a(i);
  }
  return d;
}

Vector4<double> StateGradient::Phase() const {
  Vector4<double> phase;
  for (int i = 0; i < 4; ++i) phase(i) = std::atan2(state_imag(i), state(i));
  return phase;
}

Eigen::Matrix<double, 4, Eigen::Dynamic> StateGradient::DPhase() const {  // (4)
  Eigen::Matrix<double, 4, Eigen::Dynamic> d(4, d_state.cols());
  for (int i = 0; i < 4; ++i) {
    const double a2 = state(i) * state(i) + state_imag(i) * state_imag(i);
    if (a2 == 0.0) {
      d.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    d.row(i) = (state(i) * d_state_imag.row(i) - state_imag(i) * d_state.row(i)) / a2;
  }
  return d;
}

StateGradient ResponseStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                    int member, double x, const std::vector<std::string>& names,
                                    int at_load) {
  return PlanarStateGradient(model, loads, omega, {member, -1, x}, names, at_load);
}

StateGradient TailStateGradient(const Model<double>& model, const LoadSet& loads, double omega,
                                int tail, double s, const std::vector<std::string>& names) {
  if (tail < 0 || tail >= static_cast<int>(model.tails.size()))
    throw std::invalid_argument("TailStateGradient: tail index " + std::to_string(tail) +
                                " out of range");
  return PlanarStateGradient(model, loads, omega, {-1, tail, s}, names, -1);
}

}  // namespace holzer
