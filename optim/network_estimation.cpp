#include "optim/network_estimation.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "ad/network_gradients.hpp"
#include "ad/network_response_gradients.hpp"
#include "core/network/network_assembly.hpp"

namespace holzer::optim {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
/// Windows stay this far (relative) from an appendage frequency (above kAppendageWindowMargin).
constexpr double kBranchMargin = 1e-3;

template <class T>
T Monomial(const ParameterMap& map, const Eigen::Matrix<T, Eigen::Dynamic, 1>& c, const T& one) {
  using std::pow;
  T v = one * map.coefficient;
  for (const auto& [j, power] : map.factors) {
    if (power == 1.0)
      v = v * c(j);
    else if (power == 2.0)
      v = v * c(j) * c(j);
    else
      v = v * pow(c(j), power);
  }
  return v;
}

/// Family of a root group (all its modes); false when mixed, coupled or rigid.
bool GroupFamily(const std::vector<NetworkMode>& modes, size_t first, int r, ModeFamily* family) {
  bool bending = true, torsion = true, axial = true;
  for (int k = 0; k < r; ++k) {
    const ModeKind kind = modes[first + k].kind;
    bending &= kind == ModeKind::kBendingX || kind == ModeKind::kBendingY;
    torsion &= kind == ModeKind::kTorsion;
    axial &= kind == ModeKind::kAxial;
  }
  if (bending) *family = ModeFamily::kBending;
  if (torsion) *family = ModeFamily::kTorsion;
  if (axial) *family = ModeFamily::kAxial;
  return bending || torsion || axial;
}

struct Branch {
  double lo = 0.0, hi = 0.0;         // window [rad/s]
  double limit = 0.0;                // the window may grow up to here
  std::vector<size_t> observations;  // indices into data.frequencies
};

/// One window of the spectrum: its root groups per family, in ascending order.
struct WindowModes {
  NetworkModes modes;
  std::map<ModeFamily, std::vector<std::pair<size_t, int>>> groups;  // (first mode, r)
};

bool ComputeWindow(const Network<double>& net, double lo, double hi, WindowModes* out,
                   std::string* error) {
  FrequencyRequest request;
  request.min_omega = lo;
  request.max_omega = hi;
  out->modes = ComputeNetworkModes(net, request);
  out->groups.clear();
  if (out->modes.status != ComputationStatus::kSuccess) {
    *error = "modes in [" + std::to_string(lo / kTwoPi) + ", " + std::to_string(hi / kTwoPi) +
             "] Hz: " + out->modes.message;
    return false;
  }
  const std::vector<NetworkMode>& m = out->modes.modes;
  for (size_t i = 0; i < m.size();) {
    const int r = std::min<int>(std::max(1, m[i].multiplicity), static_cast<int>(m.size() - i));
    ModeFamily family;
    if (m[i].kind != ModeKind::kRigid && GroupFamily(m, i, r, &family))
      out->groups[family].push_back({i, r});
    i += r;
  }
  return true;
}

/// MAC of a measured shape with the span of a root group's shapes at the measured DOFs.
double GroupMac(const std::vector<ShapeComponent>& shape, const std::vector<NetworkMode>& modes,
                size_t first, int r) {
  Eigen::VectorXd y(shape.size());
  Eigen::MatrixXd phi(shape.size(), r);
  for (size_t i = 0; i < shape.size(); ++i) {
    y(i) = shape[i].value;
    for (int k = 0; k < r; ++k)
      phi(i, k) = modes[first + k].node_displacements(shape[i].node, shape[i].dof);
  }
  const double yy = y.squaredNorm();
  if (!(yy > 0.0) || !(phi.norm() > 0.0)) return 0.0;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(phi);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(shape.size(), qr.rank());
  return (q.transpose() * y).squaredNorm() / yy;
}

}  // namespace

const char* ToString(ModeFamily family) {
  switch (family) {
    case ModeFamily::kBending:
      return "bending";
    case ModeFamily::kTorsion:
      return "torsion";
    case ModeFamily::kAxial:
      return "axial";
  }
  return "?";
}

Network<double> MapNetwork(const NetworkEstimationData& data, const Eigen::VectorXd& c) {
  Network<double> net = data.base;
  for (const ParameterMap& map : data.map) net.Parameter(map.target) = Monomial(map, c, 1.0);
  return net;
}

Network<Dual> MapNetworkSeeded(const NetworkEstimationData& data, const Eigen::VectorXd& c) {
  const int n = static_cast<int>(c.size());
  Network<Dual> net = SeedParameters(data.base, {}, n + 1);
  Eigen::Matrix<Dual, Eigen::Dynamic, 1> cd(n);
  for (int j = 0; j < n; ++j) cd(j) = MakeVariable(c(j), n + 1, j);
  const Dual one = MakeConstant(1.0, n + 1);
  for (const ParameterMap& map : data.map) net.Parameter(map.target) = Monomial(map, cd, one);
  return net;
}

bool PredictObservations(const NetworkEstimationData& data, const Eigen::VectorXd& c,
                         bool with_derivatives, NetworkPrediction* out, std::string* error) {
  const int n = static_cast<int>(c.size());
  const Network<double> net = MapNetwork(data, c);
  net.Validate();
  // Observations by branch: the intervals between the appendage frequencies (accumulation
  // points), each observation in the one holding its measured frequency; an interval's modes
  // start above the band gap of the absorber frequency below it (the roots inside a gap are
  // local modes of the bodies, not modes of the structure's families).
  const std::vector<AppendageBand> bands = AppendageBands(net);
  std::vector<double> wa;
  for (const AppendageBand& band : bands) wa.push_back(band.omega_0);
  double top = 0.0;
  for (const FrequencyObservation& f : data.frequencies) top = std::max(top, kTwoPi * f.hz);
  std::vector<Branch> branches(wa.size() + 1);
  for (size_t i = 0; i < branches.size(); ++i) {
    branches[i].lo = i == 0 ? 0.0 : bands[i - 1].gap_top * (1.0 + kBranchMargin);
    branches[i].limit =
        i < wa.size() ? wa[i] * (1.0 - kBranchMargin) : std::max(64.0 * top, 4.0 * branches[i].lo);
  }
  for (size_t k = 0; k < data.frequencies.size(); ++k) {
    const double w = kTwoPi * data.frequencies[k].hz;
    const size_t i = std::upper_bound(wa.begin(), wa.end(), w) - wa.begin();
    branches[i].observations.push_back(k);
  }
  out->hz.assign(data.frequencies.size(), 0.0);
  out->mac.assign(data.frequencies.size(), std::numeric_limits<double>::quiet_NaN());
  out->d_hz = Eigen::MatrixXd::Zero(data.frequencies.size(), n);
  const Network<Dual> seeded = with_derivatives ? MapNetworkSeeded(data, c) : Network<Dual>();
  for (size_t bi = 0; bi < branches.size(); ++bi) {
    Branch& b = branches[bi];
    if (b.observations.empty()) continue;
    // Position of each observation among its family's model modes in this window: the order
    // itself below the first accumulation point; above one, the family's lowest observed order
    // there is its first mode (the accumulated roots below make absolute orders meaningless).
    std::map<ModeFamily, int> lowest;
    for (size_t k : b.observations) {
      const FrequencyObservation& f = data.frequencies[k];
      if (!lowest.count(f.family) || f.order < lowest[f.family]) lowest[f.family] = f.order;
    }
    auto position = [&](const FrequencyObservation& f) {
      return bi == 0 ? f.order : f.order - lowest[f.family] + 1;
    };
    double highest = 0.0;
    for (size_t k : b.observations) highest = std::max(highest, kTwoPi * data.frequencies[k].hz);
    b.hi = std::min(b.limit, std::max(1.5 * highest, b.lo * 1.01));
    WindowModes window;
    for (;;) {
      if (!ComputeWindow(net, b.lo, b.hi, &window, error)) return false;
      bool complete = true;
      for (size_t k : b.observations) {
        const FrequencyObservation& f = data.frequencies[k];
        complete &= static_cast<int>(window.groups[f.family].size()) >= position(f);
      }
      if (complete) break;
      if (b.hi >= b.limit) {
        char text[200];
        std::snprintf(text, sizeof(text),
                      "the model has too few modes of a measured family between %.4g and %.4g Hz",
                      b.lo / kTwoPi, b.hi / kTwoPi);
        *error = text;
        return false;
      }
      b.hi = std::min(b.limit, 2.0 * b.hi);
    }
    // The matched groups, and their derivatives in one pass over just those modes.
    NetworkModes matched;
    std::vector<std::pair<size_t, int>> slots;  // observation -> (first matched mode, r)
    for (size_t k : b.observations) {
      const FrequencyObservation& f = data.frequencies[k];
      const std::vector<std::pair<size_t, int>>& groups = window.groups[f.family];
      size_t chosen = position(f) - 1;
      if (!f.shape.empty()) {
        out->mac[k] = -1.0;
        for (size_t g = 0; g < groups.size(); ++g) {
          const double mac =
              GroupMac(f.shape, window.modes.modes, groups[g].first, groups[g].second);
          if (mac > out->mac[k]) out->mac[k] = mac, chosen = g;
        }
      }
      const auto [first, r] = groups[chosen];
      out->hz[k] = window.modes.modes[first].omega / kTwoPi;
      slots.push_back({matched.modes.size(), r});
      for (int i = 0; i < r; ++i) matched.modes.push_back(window.modes.modes[first + i]);
    }
    if (!with_derivatives) continue;
    const Eigen::MatrixXd d = NetworkFrequencyDerivativesSeeded(net, seeded, n, matched);
    for (size_t s = 0; s < b.observations.size(); ++s) {
      const auto [first, r] = slots[s];
      // A repeated root: the mean of its directional derivatives (the pair's mean frequency).
      out->d_hz.row(b.observations[s]) = d.middleRows(first, r).colwise().mean() / kTwoPi;
    }
  }
  // Statics: K(0) u = f, d = e^T u, d d / d c = -v^T K_c u with K v = e
  // (NetworkResponseDerivativesSeeded).
  out->static_values.assign(data.statics.size(), 0.0);
  out->d_static = Eigen::MatrixXd::Zero(data.statics.size(), n);
  if (data.statics.empty()) return true;
  const NetworkResponseSolver solver(net);  // K(0) factorised once for every case and adjoint
  const NetworkOperator::Structure& structure = solver.structure();
  for (size_t s = 0; s < data.statics.size(); ++s) {
    const StaticObservation& obs = data.statics[s];
    if (with_derivatives) {
      const NetworkResponseGradients g =
          NetworkResponseDerivativesSeeded(solver, seeded, n, obs.loads, {{obs.node, obs.dof}});
      if (g.status != ComputationStatus::kSuccess) {
        *error = "static case '" + obs.label + "': " + g.message;
        return false;
      }
      out->static_values[s] = g.values(0);
      out->d_static.row(s) = g.d_values.row(0);
      continue;
    }
    Eigen::VectorXd x;
    if (solver.Solve(NetworkLoadVector(structure.net, structure.dofs, obs.loads), &x, error) !=
        ComputationStatus::kSuccess) {
      *error = "static case '" + obs.label + "': " + *error;
      return false;
    }
    const int g = structure.dofs.node_dof[obs.node][obs.dof];
    out->static_values[s] = g >= 0 ? x(g) : 0.0;
  }
  return true;
}

NetworkEstimationProblem::NetworkEstimationProblem(NetworkEstimationData data)
    : data_(std::move(data)) {
  const int n = static_cast<int>(data_.parameters.size());
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("network estimation: " + what);
  };
  for (const EstimatedParameter& p : data_.parameters) {
    if (!(p.sigma > 0.0) || !std::isfinite(p.sigma))
      bad("parameter '" + p.name + "': expected a prior sigma > 0 (finite)");
    if (!std::isfinite(p.prior) || p.prior < p.lower || p.prior > p.upper)
      bad("parameter '" + p.name + "': expected a finite prior inside its bounds");
    const double scale = std::max(std::abs(p.prior), p.sigma);
    parameters_.push_back({p.name, p.prior, p.lower, p.upper, scale});
  }
  for (const ParameterMap& m : data_.map) {
    data_.base.Parameter(m.target);  // throws naming the known parameters
    for (const auto& [j, power] : m.factors)
      if (j < 0 || j >= n || !std::isfinite(power))
        bad("map of '" + m.target + "': factor index " + std::to_string(j) + " out of range");
  }
  for (const FrequencyObservation& f : data_.frequencies)
    if (f.order < 1 || !(f.hz > 0.0) || !(f.sigma > 0.0))
      bad(std::string("a ") + ToString(f.family) +
          " frequency observation: expected order >= 1, hz > 0, sigma > 0");
  for (const FrequencyObservation& f : data_.frequencies)
    for (const ShapeComponent& c : f.shape)
      if (c.node < 0 || c.node >= static_cast<int>(data_.base.nodes.size()) || c.dof < 0 ||
          c.dof > 5 || !std::isfinite(c.value))
        bad(std::string("a ") + ToString(f.family) +
            " frequency observation's shape: expected components at nodes of the network, dof "
            "0..5, finite values");
  for (const StaticObservation& s : data_.statics)
    if (s.node < 0 || s.node >= static_cast<int>(data_.base.nodes.size()) || s.dof < 0 ||
        s.dof > 5 || !(s.sigma > 0.0) || !std::isfinite(s.measured))
      bad("static observation '" + s.label +
          "': expected a node of the network, dof 0..5, a finite value and sigma > 0");
  data_.base.Validate();
}

int NetworkEstimationProblem::NumResiduals() const {
  return static_cast<int>((data_.priors_in_cost ? data_.parameters.size() : 0) +
                          data_.frequencies.size() + data_.statics.size());
}

bool NetworkEstimationProblem::Residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                         std::string* error) const {
  return Evaluate(x, false, r, nullptr, error);
}

bool NetworkEstimationProblem::Jacobian(const Eigen::VectorXd& x, Eigen::VectorXd& r,
                                        Eigen::MatrixXd& J, std::string* error) const {
  return Evaluate(x, true, r, &J, error);
}

bool NetworkEstimationProblem::Evaluate(const Eigen::VectorXd& x, bool jacobian, Eigen::VectorXd& r,
                                        Eigen::MatrixXd* J, std::string* error) const {
  std::string message;
  NetworkPrediction p;
  bool ok = false;
  try {
    ok = PredictObservations(data_, x, jacobian, &p, &message);
  } catch (const std::exception& e) {
    message = e.what();
  }
  if (!ok) {
    if (error) *error = message;
    return false;
  }
  const int n = static_cast<int>(x.size());
  r.resize(NumResiduals());
  if (J) J->setZero(NumResiduals(), n);
  int row = 0;
  for (int j = 0; j < (data_.priors_in_cost ? n : 0); ++j, ++row) {
    const EstimatedParameter& prior = data_.parameters[j];
    r(row) = (x(j) - prior.prior) / prior.sigma;
    if (J) (*J)(row, j) = 1.0 / prior.sigma;
  }
  for (size_t k = 0; k < data_.frequencies.size(); ++k, ++row) {
    const FrequencyObservation& f = data_.frequencies[k];
    r(row) = (p.hz[k] - f.hz) / f.sigma;
    if (J) J->row(row) = p.d_hz.row(k) / f.sigma;
  }
  for (size_t s = 0; s < data_.statics.size(); ++s, ++row) {
    const StaticObservation& obs = data_.statics[s];
    r(row) = (p.static_values[s] - obs.measured) / obs.sigma;
    if (J) J->row(row) = p.d_static.row(s) / obs.sigma;
  }
  return true;
}

Eigen::MatrixXd Correlation(const Eigen::MatrixXd& covariance) {
  const Eigen::VectorXd s = covariance.diagonal().cwiseSqrt();
  Eigen::MatrixXd out(covariance.rows(), covariance.cols());
  for (Eigen::Index i = 0; i < out.rows(); ++i)
    for (Eigen::Index j = 0; j < out.cols(); ++j) out(i, j) = covariance(i, j) / (s(i) * s(j));
  return out;
}

}  // namespace holzer::optim
