#include "ad/network_gradients.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>

#include "core/network/network_assembly.hpp"

namespace holzer {

Eigen::MatrixXd NetworkFrequencyDerivativesSeeded(const Network<double>& net,
                                                  const Network<Dual>& seeded, int np,
                                                  const NetworkModes& modes,
                                                  std::vector<bool>* directional) {
  const int n_modes = static_cast<int>(modes.modes.size());
  Eigen::MatrixXd d_omega = Eigen::MatrixXd::Zero(n_modes, np);
  if (directional) directional->assign(n_modes, false);
  std::vector<int> counts;
  NetworkDofMap dofs;
  Network<Dual> pieces;
  for (int i = 0; i < n_modes;) {
    const NetworkMode& first = modes.modes[i];
    const int r = std::min(std::max(1, first.multiplicity), n_modes - i);
    if (first.kind == ModeKind::kRigid || first.omega == 0.0) {
      i += r;
      continue;
    }
    if (r < first.multiplicity) {
      // The request cut a repeated root: its subspace is incomplete, so no derivative.
      d_omega.middleRows(i, r).setConstant(std::numeric_limits<double>::quiet_NaN());
      if (directional)
        for (int k = 0; k < r; ++k) (*directional)[i + k] = true;
      i += r;
      continue;
    }
    Eigen::MatrixXd U(first.u.size(), r);
    for (int k = 0; k < r; ++k) U.col(k) = modes.modes[i + k].u;
    if (first.counts != counts) {  // roots on one discretisation share its structure
      counts = first.counts;
      dofs = NumberNetworkDofs(SubdivideNetwork(net, counts));
      pieces = SubdivideNetwork(seeded, counts);
    }
    const auto Q = NetworkBilinearForms(pieces, dofs, MakeVariable(first.omega, np + 1, np), U);
    auto derivative = [&](int a, int b, int direction) {
      const auto& d = Q(a, b).derivatives();
      return d.size() ? d(direction) : 0.0;
    };
    Eigen::MatrixXd B(r, r);
    for (int a = 0; a < r; ++a)
      for (int b = 0; b < r; ++b) B(a, b) = -derivative(a, b, np);
    for (int p = 0; p < np; ++p) {
      Eigen::MatrixXd A(r, r);
      for (int a = 0; a < r; ++a)
        for (int b = 0; b < r; ++b) A(a, b) = derivative(a, b, p);
      if (r == 1) {
        d_omega(i, p) = A(0, 0) / B(0, 0);
        continue;
      }
      // Repeated root: its directional derivatives, the eigenvalues of A x = lambda B x.
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(
          0.5 * (A + A.transpose()), 0.5 * (B + B.transpose()), Eigen::EigenvaluesOnly);
      for (int k = 0; k < r; ++k) d_omega(i + k, p) = eig.eigenvalues()(k);
    }
    if (directional)
      for (int k = 0; k < r; ++k) (*directional)[i + k] = r > 1;
    i += r;
  }
  return d_omega;
}

NetworkFrequencyGradients NetworkFrequencyDerivatives(const Network<double>& net,
                                                      const NetworkModes& modes,
                                                      const std::vector<std::string>& names,
                                                      const NetworkSeeder& seed) {
  const NetworkSeeder seeder = seed ? seed : OwnParameters(net);
  seeder(names, static_cast<int>(names.size()), 0);  // throws on an unknown name
  NetworkFrequencyGradients out;
  out.names = names;
  const int n_modes = static_cast<int>(modes.modes.size());
  out.d_omega = Eigen::MatrixXd::Zero(n_modes, static_cast<int>(names.size()));
  out.directional.assign(n_modes, false);
  for (int i = 0; i < n_modes; ++i)
    out.directional[i] = modes.modes[i].multiplicity > 1 && modes.modes[i].kind != ModeKind::kRigid;
  // One Dual pass per root and chunk of parameters; the last direction is omega.
  const int chunk = kMaxDerivatives - 1;
  for (size_t c0 = 0; c0 < names.size(); c0 += chunk) {
    const std::vector<std::string> part(names.begin() + c0,
                                        names.begin() + std::min(names.size(), c0 + chunk));
    const int np = static_cast<int>(part.size());
    out.d_omega.middleCols(c0, np) = NetworkFrequencyDerivativesSeeded(net, seeder(part, np + 1, 0),
                                                                       np, modes, &out.directional);
  }
  return out;
}

}  // namespace holzer
