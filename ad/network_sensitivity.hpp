// Sensitivities of a network's natural frequencies, for reports a structural engineer reads:
// the exact derivatives (ad/network_gradients.hpp), the normalised sensitivities
// (elasticities) e = (p / omega) d omega / d p, each parameter's rank per mode, a central
// difference of re-solved frequencies beside every exact derivative (the trust column), the
// modal assurance criterion between the modes, and what a frequency test can identify: the
// Fisher information of the frequencies in relative parameter units, its rank and condition,
// the parameters' posterior standard deviations and correlations.
//
// Repeated roots have no derivative of their own: their modes carry the directional
// derivatives (the rates of the branches a change of p alone splits off, ascending), marked
// `directional`; their elasticities are those rates, and the finite difference of sorted
// re-solved roots is not comparable (reported as not computed).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "ad/network_gradients.hpp"
#include "core/network/mode_correlation.hpp"
#include "core/network/network_modes.hpp"

namespace holzer {

/// The names among `names` that match any of the glob patterns (`*`, `?`, `[...]`, as in a
/// shell: `beam*.EI*`, `tip.*`), in the order of `names`; every pattern must match at least
/// one. Throws std::invalid_argument naming the pattern that matches nothing.
std::vector<std::string> MatchParameters(const std::vector<std::string>& names,
                                         const std::vector<std::string>& patterns);

/// The network with parameter `name` set to `value`, the others as given: what a finite
/// difference re-solves.
using NetworkVariant = std::function<Network<double>(const std::string& name, double value)>;

/// The parameters a sensitivity study varies: their names and values, the seeding of the
/// network on duals (ad/network_gradients.hpp) and the network at another value of one of
/// them. A network's own: NetworkParameterSet; a model file's (a planar file's member.L moves
/// the nodes beyond it): built from its LoadedModel.
struct ParameterSet {
  std::vector<std::string> names;
  Eigen::VectorXd values;
  NetworkSeeder seed;
  NetworkVariant variant;
};
/// The named parameters of net itself (Network::Parameter). Throws std::invalid_argument on
/// an unknown name.
ParameterSet NetworkParameterSet(const Network<double>& net, const std::vector<std::string>& names);

/// The five-point stencil (8 (f(h) - f(-h)) - (f(2h) - f(-2h))) / 12h from its four samples
/// (numbers, vectors or matrices): error h^4 f^(5) / 30, so that h can stay well above the
/// samples' rounding.
template <class V>
V FivePointDifference(const V& up, const V& down, const V& up2, const V& down2, double h) {
  return V((8.0 * (up - down) - (up2 - down2)) / (12.0 * h));
}

struct SensitivityOptions {
  /// Finite differences of re-solved frequencies (and shapes), five-point stencil
  /// (8 (f(h) - f(-h)) - (f(2h) - f(-2h))) / 12h at a relative step fd_step (of |p|; of the
  /// network's extent for a node coordinate at 0): error h^4 f^(5) / 30 against the re-solved
  /// roots' rounding / h; false: none.
  bool finite_differences = true;
  double fd_step = 1e-5;
  /// > 0: difference only this many parameters, those with the largest elasticity on any mode
  /// (a stated sample, for models with many parameters); 0: all.
  int fd_sample = 0;
  /// The frequencies' measurement standard deviation, relative (seed 001: 1 %).
  double sigma = 0.01;
  /// Points on members whose six displacements per mode (unit generalised mass) are studied
  /// too (NetworkModePointDerivatives), with their differences; empty: none.
  std::vector<NetworkMemberPoint> shape_points;
};

/// One mode's entries, per parameter (columns of the matrices below).
struct FrequencySensitivities {
  std::vector<std::string> names;
  Eigen::VectorXd values;  ///< the parameters' values
  NetworkModes modes;
  /// d omega_i / d p_j (rad/s per unit of p_j); directional derivatives for a repeated root.
  Eigen::MatrixXd d_omega;
  std::vector<bool> directional;  ///< per mode
  /// (p_j / omega_i) d omega_i / d p_j; NaN where p_j = 0 or omega_i = 0 (no relative change).
  Eigen::MatrixXd elasticity;
  /// Per mode, the parameters' indices by decreasing |elasticity| (those with an elasticity).
  std::vector<std::vector<int>> rank;
  /// Finite differences (five-point stencil) of the re-solved roots, rad/s per unit; NaN where
  /// not computed (a repeated root, a rigid mode, a parameter at 0 that is not
  /// a node coordinate: 0 there is a switch or a bound). fd_step: the h used per parameter.
  Eigen::MatrixXd fd_d_omega;
  Eigen::VectorXd fd_step;
  /// |exact - difference| in elasticity units (|p| / omega times the rad/s difference; per
  /// unit of p for a coordinate at 0, times the network's extent); NaN where not computed.
  Eigen::MatrixXd fd_agreement;
  int fd_solves = 0;      ///< re-solved frequency problems (four per parameter)
  int fd_parameters = 0;  ///< parameters differenced (all with a value, or the sample)
  /// With shape points: per mode the displacements at them and their exact derivatives
  /// (status and message for a rigid or repeated mode, which has no shape derivative), and per
  /// mode the finite differences of the re-solved shapes (rows point * 6 + dof, columns the
  /// parameters; the re-solved shape's sign taken as the mode's), NaN where not computed.
  std::vector<NetworkModePointGradients> shapes;
  std::vector<Eigen::MatrixXd> fd_shapes;
  /// MAC_ij = (phi_i . phi_j)^2 / (|phi_i|^2 |phi_j|^2) of the modes' node motions (MacVector
  /// with the network's extent).
  Eigen::MatrixXd mac;
};

/// Frequencies and modes of net for request, their derivatives with respect to the
/// parameters, elasticities, ranks, finite differences (re-solved on parameters.variant) and
/// the MAC. Throws std::invalid_argument on a bad option; the modes' own status is in
/// modes.status.
FrequencySensitivities NetworkFrequencySensitivities(const Network<double>& net,
                                                     const FrequencyRequest& request,
                                                     const ParameterSet& parameters,
                                                     const SensitivityOptions& options = {});

/// A transfer function's channel: a force (dof 0..2) or moment (3..5, global axes) at shape
/// point `input` of SensitivityOptions::shape_points to the displacement or rotation
/// `output_dof` at shape point `output`.
struct TransferChannel {
  int input = 0, input_dof = 0;
  int output = 0, output_dof = 0;
};

/// The peaks of a channel's receptance H(omega) = sum_k phi_k(o) phi_k(i) / (omega_k^2 -
/// omega^2) (seed 000 eq. 4.8 with unit generalised masses), per mode k: its residue r_k =
/// phi_k(o) phi_k(i), exact at the undamped model's root, and the peak that modal damping
/// zeta gives it alone, |H| = |r_k| / (2 zeta sqrt(1 - zeta^2) omega_k^2) at omega_k sqrt(1 - 2
/// zeta^2) (the single-mode estimate: the other modes' share is neglected, small for well
/// separated, lightly damped modes); and the generalised mass of the mode normalised to 1 at
/// the input, m_k = 1 / phi_k(i)^2 (the mass the driving point feels in mode k; infinite at a
/// node of the mode). Derivatives: d r = phi_o d phi_i + phi_i d phi_o from the shapes' exact
/// derivatives, peak elasticities p (d r / r - 2 d omega / omega) / dp (zeta held), d m = -2 m
/// d phi_i / phi_i; the finite difference of r from the re-solved shapes beside them. A repeated
/// root's residue is its group's sum (the projector on its subspace, which is unique) at its
/// first mode, with no derivative (NaN), the group's other modes NaN; rigid modes NaN.
struct TransferPeaks {
  double zeta = 0.01;
  /// channels x modes.
  Eigen::MatrixXd residue, peak, peak_hz, driving_mass;
  /// Per channel, modes x parameters (NaN where not defined).
  std::vector<Eigen::MatrixXd> d_residue, fd_d_residue, peak_elasticity, d_driving_mass;
};
/// Throws std::invalid_argument on a channel's point or DOF out of range or zeta outside
/// (0, 0.5).
TransferPeaks ModalTransferPeaks(const FrequencySensitivities& s,
                                 const std::vector<TransferChannel>& channels, double zeta);

/// What a frequency test can determine: the Fisher information F = E^T E / sigma^2 of the
/// elastic roots' frequencies in relative parameter units (E the elasticities, rows the roots,
/// a repeated root once by the mean of its branches, which a test sees as one frequency;
/// columns the parameters with a nonzero value), its singular values, rank (singular
/// values above 1e-10 of the largest, squared) and condition number, and the Gaussian
/// posterior without prior: relative standard deviations sqrt(diag(F^+)) (infinite along
/// directions F cannot see) and the correlation matrix.
struct FrequencyIdentifiability {
  std::vector<int> parameters;  ///< indices into FrequencySensitivities::names
  std::vector<int> modes;       ///< the roots used (a repeated root's first mode)
  double sigma = 0.01;
  Eigen::MatrixXd fisher;
  Eigen::VectorXd singular_values;  ///< of F, descending
  int rank = 0;
  double condition = 0.0;  ///< largest / smallest singular value of F (inf when rank-deficient)
  Eigen::VectorXd relative_std;  ///< per parameter; inf where not identifiable
  Eigen::MatrixXd correlation;   ///< NaN rows / columns for the unidentifiable
};
FrequencyIdentifiability FrequencyFisherInformation(const FrequencySensitivities& s, double sigma);

}  // namespace holzer
