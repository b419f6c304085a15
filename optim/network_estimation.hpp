// Bayesian model updating of a 3-D network from measured natural frequencies and static
// deflections (seed 001, "Parameter Estimation"): the maximum a-posteriori estimate of the
// unknowns c minimises
//   J(c) = sum_j ((c_j - c_j,prior) / sigma_j)^2 + sum_k ((f_k(c) - f_k,meas) / sigma_k)^2
//          + sum_s ((d_s(c) - d_s,meas) / sigma_s)^2                                   (1)
// (seed 001's weighted sum of squared differences with W^-1 = diag(1 / sigma^2): a-priori
// values, modal frequencies, static deflections), a LeastSquaresProblem whose residual vector is
// the whitened differences and whose Jacobian is exact: d omega / d c at each root by implicit
// differentiation (simple roots; a repeated root by the mean of its directional derivatives,
// the derivative of the pair's mean frequency), d d / d c = -v^T K_c u with K v = e (adjoint).
// The solvers of optim/ (Levenberg-Marquardt, Ipopt, NLopt) then give the estimate and the
// posterior covariance (J^T J)^-1.
//
// Measured modes are matched to model modes by family (bending: x and y, a symmetric pair
// counted once; torsion; axial) and order, never by global index, so a mode that changes place
// in the spectrum during the iterations stays matched. With appendages (distributed absorbers
// at omega_a or omega_t, core/network/member3d.hpp) roots accumulate at each absorber
// frequency: orders count within the interval between two of them that holds the measured
// frequency (a measured mode below the lowest is the k-th of its family from 0, one above it
// the k-th above it, and so on). Roots inside a band gap (omega_a .. omega_a / sqrt(1 - phi),
// negative effective mass) are local modes of the bodies on the locked members and are not
// matched: an interval's modes start at the gap top. Where a shape is measured, the mode of the
// family with the largest MAC is matched instead (FrequencyObservation).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/network/network.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/network_response.hpp"
#include "optim/problem.hpp"

namespace holzer::optim {

/// An unknown c_j with its Gaussian prior and bounds.
struct EstimatedParameter {
  std::string name;
  double prior = 0.0;
  double sigma = 1.0;  ///< prior standard deviation (> 0)
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// A network parameter (net.ParameterNames()) as a monomial of the unknowns:
/// value = coefficient * prod_j c_j^power_j (e.g. a body's Jxx = m r^2 from unknowns m, r).
struct ParameterMap {
  std::string target;
  double coefficient = 1.0;
  std::vector<std::pair<int, double>> factors;  ///< (index j of c, power)
};

enum class ModeFamily { kBending, kTorsion, kAxial };
/// "bending", "torsion", "axial".
const char* ToString(ModeFamily family);

/// The order-th (1-based) mode of a family. Above an appendage frequency the lowest order
/// observed in an interval between two of them is that interval's first mode of the family
/// (orders above it follow); below the lowest, orders are absolute.
/// One measured component of a mode shape: node_displacements(node, dof), any common scale.
struct ShapeComponent {
  int node = -1;
  int dof = 0;  ///< 0..5: ux, uy, uz, rx, ry, rz
  double value = 0.0;
};

/// With a measured shape, the model mode is chosen by MAC instead: among the family's root
/// groups in the window (which reaches at least the order-th), the one whose shapes at the
/// measured DOFs span the measured shape best, MAC = |P y|^2 / |y|^2 with P the projection onto
/// the group's shapes there (for a simple root (y . phi)^2 / (|y|^2 |phi|^2)).
struct FrequencyObservation {
  ModeFamily family = ModeFamily::kBending;
  int order = 1;
  double hz = 0.0;                    ///< measured frequency [Hz]
  double sigma = 0.0;                 ///< its standard deviation [Hz] (> 0)
  std::vector<ShapeComponent> shape;  ///< measured shape (empty: match by order)
};

/// A static displacement component under static loads: node_displacements(node, dof).
struct StaticObservation {
  std::string label;
  std::vector<NodeLoad> loads;
  int node = -1;
  int dof = 0;  ///< 0..5: ux, uy, uz, rx, ry, rz
  double measured = 0.0;
  double sigma = 0.0;  ///< (> 0)
};

struct NetworkEstimationData {
  Network<double> base;  ///< every parameter not in `map` keeps its value here
  std::vector<EstimatedParameter> parameters;
  std::vector<ParameterMap> map;
  std::vector<FrequencyObservation> frequencies;
  std::vector<StaticObservation> statics;
  /// false: maximum likelihood, the cost is the data misfit alone (no prior terms in (1));
  /// the priors then only start the search and scale the unknowns, and the bounds still hold.
  bool priors_in_cost = true;
};

/// The model's predictions at c, with their derivatives when asked.
struct NetworkPrediction {
  std::vector<double> hz;             ///< per frequency observation
  std::vector<double> mac;            ///< per frequency observation with a shape (else NaN)
  std::vector<double> static_values;  ///< per static observation
  Eigen::MatrixXd d_hz;               ///< frequencies x parameters
  Eigen::MatrixXd d_static;           ///< statics x parameters
};

/// The network at c (every mapped parameter set from c).
Network<double> MapNetwork(const NetworkEstimationData& data, const Eigen::VectorXd& c);
/// The same on Duals of width c.size() + 1 whose first c.size() directions are d / d c_j (the
/// last is free for omega); every entry carries the full width.
Network<Dual> MapNetworkSeeded(const NetworkEstimationData& data, const Eigen::VectorXd& c);

/// Predictions of every observation at c; false and a message when the model cannot be
/// evaluated (a matched mode missing from the spectrum, a solver status other than success).
bool PredictObservations(const NetworkEstimationData& data, const Eigen::VectorXd& c,
                         bool with_derivatives, NetworkPrediction* out, std::string* error);

/// (1) as a least-squares problem: residuals ordered priors (when priors_in_cost), frequencies,
/// statics.
class NetworkEstimationProblem : public LeastSquaresProblem {
 public:
  /// Throws std::invalid_argument on bad data (sigma <= 0, unknown target, bad index, a prior
  /// outside its bounds, an observation order < 1).
  explicit NetworkEstimationProblem(NetworkEstimationData data);

  const std::vector<Parameter>& parameters() const override { return parameters_; }
  int NumResiduals() const override;
  bool Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, std::string* error) const override;
  bool Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& J,
                std::string* error) const override;

  const NetworkEstimationData& data() const { return data_; }

 private:
  bool Evaluate(const Eigen::VectorXd& x, bool jacobian, Eigen::VectorXd& r, Eigen::MatrixXd* J,
                std::string* error) const;
  NetworkEstimationData data_;
  std::vector<Parameter> parameters_;
};

/// The parameters' correlation matrix from a covariance (NaN where a variance is not finite).
Eigen::MatrixXd Correlation(const Eigen::MatrixXd& covariance);

}  // namespace holzer::optim
