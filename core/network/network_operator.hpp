// K(omega) of a 3-D network in double, factorised for Wittrick-Williams counting (the Operator
// of core/root_finder.hpp), and the null space of K at a natural frequency.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <utility>
#include <vector>

#include "core/assembly.hpp"
#include "core/frequencies.hpp"
#include "core/network/network_assembly.hpp"

namespace holzer {

/// The solver works on the network with every member split at omega into pieces with
/// NetworkBendingWaveLength <= kNetworkSubdivisionLambda (no clamped-end bending pole of a
/// piece near the working range, as for planar models; rods whole, see network_assembly.hpp);
/// J0 of the pieces plus the negative pivots of an unpivoted LDL^T (any symmetric ordering:
/// Sylvester's law of inertia) is the count. The determinants it reports (Factor's det_sign
/// and log_abs_det, StableDeterminant) are det K times NetworkRodDeterminant: continuous
/// through the rods' poles, so regula falsi sees one smooth function next to them.
class NetworkOperator {
 public:
  explicit NetworkOperator(const Network<double>& net);

  const Network<double>& network() const { return net_; }

  struct Structure {
    std::vector<int> counts;
    Network<double> net;
    NetworkDofMap dofs;
  };
  /// The subdivided network the solver uses at omega (vectors below live on its DOFs).
  const Structure& StructureAt(double omega);

  std::vector<int> SolverCounts(double omega) const;
  /// K(omega) assembled on the structure of `counts` (no factorisation, no count).
  const Eigen::SparseMatrix<double>& AssembleAt(double omega, const std::vector<int>& counts);
  Inertia Factor(double omega);
  Inertia Factor(double omega, const std::vector<int>& counts);
  /// (sign, log|.|) of det K(omega) NetworkRodDeterminant(omega), det K by a pivoted LU.
  std::pair<int, double> StableDeterminant(double omega, const std::vector<int>& counts);
  double RootConditioning(double omega);

  /// U^T K'(omega) U (K' = dK/domega, exact: each piece's local stiffness on Duals in omega
  /// alone, bodies -2 omega M) for vectors U (columns) on StructureAt(omega). The generalised
  /// mass matrix is -U^T K' U / (2 omega).
  Eigen::MatrixXd FrequencySlopes(double omega, const Eigen::MatrixXd& U);

  /// An orthonormal basis (columns) of the null space of K(omega) of the given dimension, on
  /// StructureAt(omega), by block inverse iteration and a Rayleigh-Ritz step;
  /// relative_residual receives max_j |K u_j| / max|K_ij|.
  Eigen::MatrixXd NullSpace(double omega, int dimension, double* relative_residual = nullptr);

  /// K(omega) of the current structure (assembled in double).
  const Eigen::SparseMatrix<double>& Matrix() const { return plan_.matrix; }

 private:
  /// The structure for counts: subdivided, numbered, and the assembly's plan (below).
  void Rebuild(const std::vector<int>& counts);
  /// The sparsity pattern of K on the structure and the updates that fill its values.
  void PlanAssembly();
  std::pair<int, double> StableDeterminantOfK(double omega, const std::vector<int>& counts);
  /// K(omega) of the current structure into matrix_'s values (pattern fixed by PlanAssembly).
  void Assemble(double omega);

  /// values[slot] += c K_local(local) of a piece: K_local's entry local (column-major 12x12)
  /// between two of its solved motions' end displacements, c the product of their
  /// transformation entries onto the two global DOFs of the slot (T^T K T term by term, zeros
  /// of T skipped: a plane network's piece costs its plane's 4x4 block).
  struct MemberUpdate {
    int slot, local;
    double c;
    int row, col;  ///< the slot's global DOFs
  };
  /// values[slot] += k - omega^2 m of the springs and bodies at a node.
  struct GroundUpdate {
    int slot;
    double k, m;
    int row, col;
  };

  /// A discretisation and its assembly plan.
  struct Plan {
    Structure structure;
    std::vector<MemberFrame> frames;  // of structure.net's members
    std::vector<std::vector<MemberUpdate>> updates;
    std::vector<GroundUpdate> ground;
    Eigen::SparseMatrix<double> matrix;  // full symmetric pattern of the structure
  };

  static constexpr int kDenseLuLimit = 60;
  /// Plans kept besides the current one: a root's bracket alternates between the
  /// discretisations of its two ends.
  static constexpr size_t kCachedPlans = 3;
  Network<double> net_;
  std::vector<MemberFrame> frames_;  // of net_'s members
  Plan plan_;
  std::vector<Plan> cache_;
  bool built_ = false;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  bool ldlt_analyzed_ = false;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> sparse_lu_;
  bool lu_analyzed_ = false;
};

/// The distinct appendage frequencies omega_a, omega_t of the network's members, ascending.
std::vector<double> AppendageFrequencies(const Network<double>& net);

/// An absorber frequency and the top of its band gap, the largest omega_0 / sqrt(1 - phi) of
/// the absorbers tuned to it: between the two the effective mass (or Ip) of those members is
/// negative, no waves travel in them, and the model's roots there are local modes of the bodies
/// on the locked members.
struct AppendageBand {
  double omega_0 = 0.0, gap_top = 0.0;
};
/// One band per distinct absorber frequency, ascending.
std::vector<AppendageBand> AppendageBands(const Network<double>& net);

/// A window must stay this far (relative) from every appendage frequency.
inline constexpr double kAppendageWindowMargin = 1e-4;

/// Throws std::invalid_argument unless the request can be answered for a network with
/// appendages: a window [min_omega, max_omega] that stays on one side of every omega_a (roots
/// accumulate there, EffectiveSection). Nothing is required without appendages.
void CheckAppendageWindow(const Network<double>& net, const FrequencyRequest& request);

/// Natural frequencies of a network (Wittrick-Williams, core/root_finder.hpp); with appendages
/// only in windows that pass CheckAppendageWindow.
FrequencyResult NetworkNaturalFrequencies(NetworkOperator& op, const FrequencyRequest& request);
FrequencyResult NetworkNaturalFrequencies(const Network<double>& net,
                                          const FrequencyRequest& request);

}  // namespace holzer
