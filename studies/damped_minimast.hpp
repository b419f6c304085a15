// damped_minimast: the 3-D Mini-MAST (seed 001's a-priori model, clamped at its base) with
// Rayleigh damping C = alpha M + beta K written into the exact members (issue 15): viscous
// damping alpha m per length on the translations and alpha Ip on the torsion, Kelvin-Voigt
// eta = beta on every stiffness, dashpots alpha m and alpha J from each body to the ground.
// alpha and beta give the damping ratio zeta at two frequencies (zeta(omega) = alpha / 2 omega +
// beta omega / 2). Classical damping: every undamped mode omega_n keeps its shape and becomes
// s = -zeta_n omega_n +- i omega_n sqrt(1 - zeta_n^2), zeta_n = zeta(omega_n), a closed form
// for every root the study prints. With --tip-damper C a lateral dashpot from the tip to the
// ground makes the damping non-classical (the roots then have no closed form).
//
// By default the beams carry seed 001's secondary mass (the diagonals and hinges, about 37.5 %
// of the truss weight, near 15 Hz: the appendage of the improved model, minimast_estimation)
// as distributed absorbers with their own damping ratio (zeta_a = zeta_t, 2 %): the damping is
// then not classical, roots accumulate at the absorbers' root, and a small square around it is
// left out of the region (core/network/damped_network.hpp). --absorber-phi 0 leaves them out.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/network/damped_network.hpp"

namespace holzer {
namespace studies {

struct DampedMiniMastOptions {
  double zeta = 0.01;                   ///< the damping ratio at f1 and f2
  double f1_hz = 0.7577, f2_hz = 50.0;  ///< where it is met exactly
  double fmax_hz = 100.0;               ///< roots below this
  double tip_damper = 0.0;              ///< lbf s / ft, along x at the tip; 0: none
  /// The absorbers on both beams (translations and torsion alike): fraction of m and Ip, their
  /// frequency and damping ratio; phi 0: none.
  double absorber_phi = 0.375, absorber_hz = 15.0, absorber_zeta = 0.02;
};

/// The clamped Mini-MAST with that damping; alpha and beta into *alpha, *beta when given.
Network<double> DampedMiniMast(const DampedMiniMastOptions& options, double* alpha = nullptr,
                               double* beta = nullptr);

/// The damping parameters of DampedMiniMast's network: each member's cx, cy, cz, crz, eta (and
/// zeta_a, zeta_t with absorbers), each body's dashpots BODY_damping.cx .. crz.
std::vector<std::string> DampingParameters(const Network<double>& net);

/// The study's two damping options as directions in those parameters (names.size() x 2): the
/// Rayleigh ratio zeta, of which every Rayleigh coefficient (alpha m, alpha Ip, alpha J, beta)
/// is a multiple, so d/d zeta = sum_p (p / zeta) d/dp; and the absorbers' ratio (every zeta_a
/// and zeta_t, 1 each).
Eigen::MatrixXd DampingOptionDirections(const Network<double>& net,
                                        const std::vector<std::string>& names, double zeta);

/// Parses the options (--zeta, --f1, --f2, --fmax, --tip-damper, --absorber-phi, --absorber-f,
/// --absorber-zeta, --output DIR), computes the
/// roots, prints them with their damping ratios (and, for classical damping, the closed form's
/// error) and the derivatives of each damping ratio with respect to the damping parameters,
/// and writes DIR/roots.json. Exit 0 on success, 1 on a numerical status, 2 on bad options.
int RunDampedMiniMast(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace studies
}  // namespace holzer
