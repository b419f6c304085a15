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

#include "core/frequencies.hpp"
#include "core/network/network_assembly.hpp"
#include "core/network/network_chains.hpp"

namespace holzer {

/// Structures of at most this many DOFs are factorised by a dense LU (no ordering and symbolic
/// analysis per factorisation: cheaper for small K).
inline constexpr int kDenseLuLimit = 60;

/// Factorises K by dense_lu (e.g. Eigen::PartialPivLU<Eigen::MatrixXd>) when `dense`, else by
/// sparse_lu; false when that failed: a sparse failure, or a zero or non-finite dense pivot.
template <class Matrix, class DenseLu, class SparseLu>
bool FactoriseK(const Matrix& K, bool dense, DenseLu* dense_lu, SparseLu* sparse_lu) {
  if (dense) {
    dense_lu->compute(typename DenseLu::MatrixType(K));
    const auto pivots = dense_lu->matrixLU().diagonal();
    return pivots.allFinite() && pivots.cwiseAbs().minCoeff() > 0.0;
  }
  sparse_lu->compute(K);
  return sparse_lu->info() == Eigen::Success;
}

/// A network with its runs of members merged (MergeUniformRuns).
struct MergedRuns {
  Network<double> net;
  std::vector<int> group;     ///< member of the network -> its merged member
  std::vector<double> start;  ///< the member's end a along its merged member, from its end a
  std::vector<int> node;      ///< node of the network -> merged node, -1 inside a run
  bool any = false;           ///< some run had more than one member
  /// merged member -> its chain in `chains` (a run condensed by transfer matrices), or -1 (a
  /// member, or a uniform run: one member of the run's length).
  std::vector<int> chain;
  std::vector<Chain> chains;
};

/// Merges every run of members joined head to tail (node_b of one is node_a of the next) at
/// nodes with exactly two member ends, no end offset, support or tail, and the same section
/// frame up to the rounding of the coordinates (256 eps max|x| / L in each entry of the
/// frames, L the shorter member's length):
/// - a run of equal sections without appendages and with nothing at its joints is one uniform
///   member of the run's length (exact);
/// - a run of Euler-Bernoulli members and rods without appendages (ChainableSection), whose
///   joints may carry bodies and springs that couple no two motions in the run's axes
///   (PointDecouplesMotions), is a chain: one member to the solver, its segments' stiffness
///   from transfer matrices (core/network/network_chains.hpp), so that many short distinct
///   members keep the roots' accuracy.
MergedRuns MergeUniformRuns(const Network<double>& net);

/// Chains have at least this many members; shorter runs with joints that are not uniform stay
/// members joined at nodes.
inline constexpr size_t kChainMinParts = 4;

/// The solver works on its own exact discretisation of the network at omega:
/// - runs of identical collinear members joined head to tail at plain nodes (two member ends,
///   no offset, body, spring, support or tail) are merged into one member (MergeUniformRuns):
///   a uniform beam cut into many short members is the same beam, and the short pieces' large
///   stiffness would only add rounding and work;
/// - then every (merged) member is split into pieces with NetworkBendingWaveLength <=
///   kNetworkSubdivisionLambda (no clamped-end bending pole of a piece near the working range;
///   rods whole, see network_assembly.hpp).
/// J0 of the pieces plus the negative pivots of an unpivoted LDL^T (any symmetric ordering:
/// Sylvester's law of inertia) is the count. The determinants it reports (Factor's det_sign
/// and log_abs_det, StableDeterminant) are det K times NetworkRodDeterminant: continuous
/// through the rods' poles, so regula falsi sees one smooth function next to them.
/// Vectors are handed out on the user-facing structure of StructureAt (the network's members
/// split, never merged), so that every member's parameters keep their own pieces for
/// derivatives; SolverCounts, Factor, StableDeterminant and RootConditioning are the solver's.
class NetworkOperator {
 public:
  explicit NetworkOperator(const Network<double>& net);

  const Network<double>& network() const { return net_; }
  /// The network the solver discretises: runs merged and chains condensed (MergeUniformRuns).
  const Network<double>& solver_network() const { return Runs().net; }
  /// The network's connected parts and their rigid-body modes (NetworkParts), computed once.
  const std::vector<NetworkPart>& Parts();
  /// Their sum: the number of zero frequencies.
  int RigidBodyModes();

  struct Structure {
    std::vector<int> counts;
    Network<double> net;
    NetworkDofMap dofs;
  };
  /// The user-facing structure at omega: each member of the network split into
  /// NetworkSubdivisionCounts pieces (vectors below live on its DOFs).
  const Structure& StructureAt(double omega);

  /// The solver's discretisation at omega (pieces per merged member); pass it to Factor and
  /// StableDeterminant to keep det K one continuous function across a bracket.
  std::vector<int> SolverCounts(double omega) const;
  /// K(omega) assembled on the user-facing structure of `counts` (StructureAt(omega).counts;
  /// no factorisation, no count).
  const Eigen::SparseMatrix<double>& AssembleAt(double omega, const std::vector<int>& counts);
  Inertia Factor(double omega);
  Inertia Factor(double omega, const std::vector<int>& counts);
  /// (sign, log|.|) of det K(omega) NetworkRodDeterminant(omega), det K by a pivoted LU.
  std::pair<int, double> StableDeterminant(double omega, const std::vector<int>& counts);
  /// What the null vector u of K(omega) at a root says about the root's rounding: the
  /// assembled K's bound and the Rayleigh step of the strain form (RootRounding).
  RootRounding RootConditioning(double omega);
  /// What the rounding of RootConditioning comes from: a compression above
  /// kPreloadCancellation of a member's Euler load pi^2 EI / L^2 -> kIllConditioned; else by
  /// the shares of |u|^T |K| |u| at the root: rods (axial, torsion) -> kStiffAxial; bending of
  /// pieces with beta l below kShortPieceBetaL -> kShortMembers; otherwise kIllConditioned.
  PrecisionIssue RoundingIssue(double omega);
  static constexpr double kShortPieceBetaL = 0.5;
  static constexpr double kPreloadCancellation = 0.1;

  /// U^T K'(omega) U (K' = dK/domega, exact: each piece's local stiffness on Duals in omega
  /// alone, bodies -2 omega M) for vectors U (columns) on StructureAt(omega). The generalised
  /// mass matrix is -U^T K' U / (2 omega).
  Eigen::MatrixXd FrequencySlopes(double omega, const Eigen::MatrixXd& U);

  /// A basis (columns) of the null space of K(omega) of the given dimension, on
  /// StructureAt(omega): block inverse iteration and a Rayleigh-Ritz step on the solver's K,
  /// read back onto the user-facing structure from the exact fields of the solver's pieces
  /// (orthonormal on the solver's DOFs); relative_residual receives max_j |K u_j| / max|K_ij|
  /// of the solver's K.
  Eigen::MatrixXd NullSpace(double omega, int dimension, double* relative_residual = nullptr);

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

  /// A piece that is a segment [s0, s1] of a chain (chain < 0: a member's own piece).
  struct ChainPiece {
    int chain = -1;
    double s0 = 0.0, s1 = 0.0;
  };
  /// A discretisation and its assembly plan.
  struct Plan {
    Structure structure;
    std::vector<MemberFrame> frames;       // of structure.net's members
    std::vector<ChainPiece> chain_pieces;  // of structure.net's members
    const std::vector<Chain>* chains = nullptr;
    std::vector<std::vector<MemberUpdate>> updates;
    std::vector<GroundUpdate> ground;
    Eigen::SparseMatrix<double> matrix;  // full symmetric pattern of the structure
  };

  /// The solver's plan for counts (pieces per merged member), from the cache when it has it.
  void Rebuild(const std::vector<int>& counts);
  /// The user-facing structure's plan for counts (pieces per member of the network); the
  /// solver's plan itself when no run was merged.
  Plan& UserPlan(const std::vector<int>& counts);
  /// `base` subdivided by counts, numbered, and the assembly's plan (below) into *plan; with
  /// `runs` (the solver's), a chain's pieces are its segments.
  static void BuildPlan(const Network<double>& base, const std::vector<int>& counts, Plan* plan,
                        const MergedRuns* runs = nullptr);
  /// The local 12x12 dynamic stiffness of piece m of the plan (a chain's segment or a member's
  /// piece).
  template <class T>
  static Matrix12<T> PieceStiffness(const Plan& plan, size_t m, const T& omega);
  /// The Wittrick-Williams clamped count J0 of piece m.
  static int PieceClampedCount(const Plan& plan, size_t m, double omega);
  /// det K's pole factor of the plan: its pieces' MemberRodDeterminant, its chain segments'
  /// ChainSegmentPoleFactor, as (sign, log |.|).
  static std::pair<int, double> PoleFactor(const Plan& plan, double omega);
  /// The sparsity pattern of K on the plan's structure and the updates that fill its values.
  static void PlanAssembly(Plan* plan);
  /// K(omega) of the plan's structure into its matrix's values (pattern fixed by PlanAssembly).
  static void Assemble(Plan& plan, double omega);
  static Eigen::MatrixXd Slopes(const Plan& plan, double omega, const Eigen::MatrixXd& U);
  /// u^T K'(omega) u (Slopes of one vector) and the sum over the pieces of
  /// max(1, (|end_a| + |end_b|) / L) |L u^T dK/dL u| (max-norms of the ends' coordinates), at
  /// fixed sections (a chain's segment: its length moved at its end b, by a central
  /// difference): the lengths' share of RootRounding.
  static std::pair<double, double> SlopeAndLengthSensitivity(const Plan& plan, double omega,
                                                             const Eigen::VectorXd& u);
  /// u^T K(omega) u of the plan, summed piece by piece in the pieces' local frames (d = T u_e),
  /// each rod's share in strain form (S / L) x cot x (d_a - d_b)^2 + 2 RodTranslationStiffness
  /// d_a d_b: no term is of the size of a stiff rod's S / L unless the rod is strained. Returns
  /// (q, magnitude): its rounding is a few eps times the magnitude, the sum of the terms'
  /// absolute values and of the rods' S / L |d_a - d_b| times the rounding of d_a, d_b. A
  /// chain's segments are summed plainly (their rods come from transfer products).
  template <class T>
  static std::pair<double, double> StrainFormQuotient(const Plan& plan, double omega,
                                                      const Eigen::VectorXd& u);
  /// Null space of the plan's K(omega) on its own DOFs (NullSpace's iteration).
  static Eigen::MatrixXd PlanNullSpace(Plan& plan, double omega, int dimension,
                                       double* relative_residual);
  /// A vector of the solver's structure read back onto the user-facing structure `user`.
  Eigen::MatrixXd ReadBack(double omega, const Plan& user, const Eigen::MatrixXd& U) const;
  std::pair<int, double> StableDeterminantOfK(double omega, const std::vector<int>& counts);

  /// Plans kept besides the current one (a root's bracket alternates between the
  /// discretisations of its two ends, and the isolation of the roots revisits those of the
  /// spectrum below): at most kCachedPlans, and at least 2 within kPlanCacheUpdates updates
  /// (~32 bytes each) in all.
  static constexpr size_t kCachedPlans = 16;
  static constexpr size_t kPlanCacheUpdates = size_t(1) << 22;
  /// The solver's network (MergeUniformRuns), merged on first use: a response solver that
  /// only assembles the user-facing structure never needs it.
  const MergedRuns& Runs() const;
  Network<double> net_;
  std::vector<MemberFrame> frames_;  // of net_'s members
  mutable MergedRuns runs_;
  mutable std::vector<MemberFrame> solver_frames_;  // of runs_.net's members
  mutable bool runs_found_ = false;
  Plan plan_;  // the solver's current plan
  std::vector<Plan> cache_;
  bool built_ = false;
  Plan user_plan_;
  bool user_built_ = false;
  std::vector<NetworkPart> parts_;
  bool parts_found_ = false;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
  bool ldlt_analyzed_ = false;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> sparse_lu_;
  bool lu_analyzed_ = false;
  Eigen::MatrixXd dense_;  // K of a small structure, for dense_lu_
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu_;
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

/// Wittrick-Williams count: the number of natural frequencies of op's network strictly below
/// omega.
int CountBelow(NetworkOperator& op, double omega);

/// Natural frequencies of a network (Wittrick-Williams, core/root_finder.hpp); with appendages
/// only in windows that pass CheckAppendageWindow.
FrequencyResult NetworkNaturalFrequencies(NetworkOperator& op, const FrequencyRequest& request);
FrequencyResult NetworkNaturalFrequencies(const Network<double>& net,
                                          const FrequencyRequest& request);

}  // namespace holzer
