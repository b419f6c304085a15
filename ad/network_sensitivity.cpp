#include "ad/network_sensitivity.hpp"

#include <fnmatch.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/network/network_operator.hpp"
#include "core/network/network_response.hpp"

namespace holzer {

std::vector<std::string> MatchParameters(const std::vector<std::string>& names,
                                         const std::vector<std::string>& patterns) {
  std::vector<bool> taken(names.size(), false);
  for (const std::string& pattern : patterns) {
    bool any = false;
    for (size_t i = 0; i < names.size(); ++i)
      if (fnmatch(pattern.c_str(), names[i].c_str(), 0) == 0) taken[i] = any = true;
    if (!any)
      throw std::invalid_argument("parameter pattern '" + pattern +
                                  "' matches no parameter of the model (see 'holzer params')");
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < names.size(); ++i)
    if (taken[i]) out.push_back(names[i]);
  return out;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// True when name is NODE.x, NODE.y or NODE.z of a node of net.
bool IsNodeCoordinate(const Network<double>& net, const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string property = name.substr(dot + 1), owner = name.substr(0, dot);
  if (property != "x" && property != "y" && property != "z") return false;
  return std::any_of(net.nodes.begin(), net.nodes.end(),
                     [&](const NetworkNode<double>& n) { return n.name == owner; });
}

Eigen::MatrixXd ModalAssurance(const std::vector<NetworkMode>& modes, double length) {
  const int n = static_cast<int>(modes.size());
  Eigen::MatrixXd mac = Eigen::MatrixXd::Zero(n, n);
  std::vector<Eigen::VectorXd> phi(n);
  for (int i = 0; i < n; ++i) phi[i] = MacVector(modes[i], length);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) mac(i, j) = Mac(phi[i], phi[j]);
  return mac;
}

}  // namespace

ParameterSet NetworkParameterSet(const Network<double>& net,
                                 const std::vector<std::string>& names) {
  ParameterSet p;
  p.names = names;
  p.values.resize(static_cast<Eigen::Index>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) p.values(j) = net.Parameter(names[j]);
  p.seed = OwnParameters(net);
  p.variant = [net](const std::string& name, double value) {
    Network<double> out = net;
    out.Parameter(name) = value;
    return out;
  };
  return p;
}

FrequencySensitivities NetworkFrequencySensitivities(const Network<double>& net,
                                                     const FrequencyRequest& request,
                                                     const ParameterSet& parameters,
                                                     const SensitivityOptions& options) {
  if (!(options.fd_step > 0.0 && options.fd_step <= 1e-2))
    throw std::invalid_argument(
        "sensitivity: expected a relative finite-difference step in (0, 1e-2], got " +
        std::to_string(options.fd_step));
  if (parameters.values.size() != static_cast<Eigen::Index>(parameters.names.size()))
    throw std::invalid_argument("sensitivity: expected one value per parameter");
  FrequencySensitivities s;
  s.names = parameters.names;
  s.values = parameters.values;
  const int np = static_cast<int>(s.names.size());
  s.modes = ComputeNetworkModes(net, request);
  const int nm = static_cast<int>(s.modes.modes.size());
  const NetworkFrequencyGradients g =
      NetworkFrequencyDerivatives(net, s.modes, s.names, parameters.seed);
  s.d_omega = g.d_omega;
  s.directional = g.directional;
  s.mac = ModalAssurance(s.modes.modes, NetworkExtent(net));
  // Elasticities and ranks.
  s.elasticity = Eigen::MatrixXd::Constant(nm, np, kNaN);
  s.rank.assign(nm, {});
  for (int i = 0; i < nm; ++i) {
    const double w = s.modes.modes[i].omega;
    for (int j = 0; j < np; ++j)
      if (w > 0.0 && s.values(j) != 0.0) s.elasticity(i, j) = s.values(j) / w * s.d_omega(i, j);
    for (int j = 0; j < np; ++j)
      if (!std::isnan(s.elasticity(i, j))) s.rank[i].push_back(j);
    std::stable_sort(s.rank[i].begin(), s.rank[i].end(), [&](int a, int b) {
      return std::abs(s.elasticity(i, a)) > std::abs(s.elasticity(i, b));
    });
  }
  // The trust column: finite differences of re-solved roots, the same count of roots so that
  // the indices correspond (roots that cross within 2 h show as disagreement, not silence).
  s.fd_d_omega = Eigen::MatrixXd::Constant(nm, np, kNaN);
  s.fd_agreement = Eigen::MatrixXd::Constant(nm, np, kNaN);
  s.fd_step = Eigen::VectorXd::Constant(np, kNaN);
  const std::vector<NetworkMemberPoint>& points = options.shape_points;
  const int nq = 6 * static_cast<int>(points.size());
  if (!points.empty()) {
    for (int i = 0; i < nm; ++i) {
      const NetworkMode& mode = s.modes.modes[i];
      if (mode.omega > 0.0 && mode.multiplicity == 1) {
        s.shapes.push_back(
            NetworkModePointDerivatives(net, mode, points, s.names, parameters.seed));
      } else {
        NetworkModePointGradients none;
        none.status = ComputationStatus::kNumericalIssue;
        none.message = mode.omega > 0.0 ? "a repeated root: no shape derivative of its own"
                                        : "a rigid mode: no shape derivative";
        none.omega = mode.omega;
        none.values = NetworkModeAtPoints(net, mode, points);
        s.shapes.push_back(none);
      }
      s.fd_shapes.push_back(Eigen::MatrixXd::Constant(nq, np, kNaN));
    }
  }
  if (!options.finite_differences || nm == 0) return s;
  const NetworkVariant variant = parameters.variant;
  if (!variant) throw std::invalid_argument("sensitivity: finite differences need a variant");
  FrequencyRequest again = request;
  again.count = nm, again.max_omega = 0.0, again.min_omega = 0.0;
  const double extent = NetworkExtent(net);
  // One re-solve at p + offset: the roots, and the shapes at the points (sign-aligned with the
  // mode's) as columns; false when the model refuses the value or the roots are not all there.
  struct Sample {
    Eigen::VectorXd omega;
    Eigen::MatrixXd shapes;  // nq x nm
  };
  // The points on a varied network: a point at a member's end b moves with it (as
  // NetworkModePointDerivatives differentiates it), the others keep their s.
  const auto moved = [&](const Network<double>& at) {
    std::vector<NetworkMemberPoint> out = points;
    for (NetworkMemberPoint& q : out)
      if (AtMemberEndB(net, q)) q.s = Geometry(at, q.member).L;
    return out;
  };
  const auto sample = [&](int j, double value, Sample* out) {
    try {
      const Network<double> at = variant(s.names[j], value);
      ++s.fd_solves;
      if (points.empty()) {
        const FrequencyResult f = NetworkNaturalFrequencies(at, again);
        if (f.omega.size() != static_cast<size_t>(nm)) return false;
        out->omega = Eigen::Map<const Eigen::VectorXd>(f.omega.data(), nm);
        return true;
      }
      const NetworkModes m = ComputeNetworkModes(at, again);
      if (m.modes.size() != static_cast<size_t>(nm)) return false;
      out->omega.resize(nm);
      out->shapes = Eigen::MatrixXd::Constant(nq, nm, kNaN);
      for (int i = 0; i < nm; ++i) {
        out->omega(i) = m.modes[i].omega;
        if (s.shapes[i].status != ComputationStatus::kSuccess) continue;
        const Eigen::MatrixXd& base = s.modes.modes[i].node_displacements;
        const double sign =
            (m.modes[i].node_displacements.array() * base.array()).sum() < 0 ? -1.0 : 1.0;
        const Eigen::MatrixXd q = sign * NetworkModeAtPoints(at, m.modes[i], moved(at));
        for (size_t k = 0; k < points.size(); ++k)
          out->shapes.col(i).segment<6>(6 * k) = q.row(k).head<6>();
      }
      return true;
    } catch (const std::invalid_argument&) {
      return false;  // p + offset is outside the parameter's range: no difference (NaN stays)
    }
  };
  // The parameters differenced: every one with a value (or a node coordinate), or a stated
  // sample of them, those with the largest elasticity (|p| or the extent times |d omega / d p|
  // over omega) on any mode.
  std::vector<std::pair<double, int>> candidates;
  for (int j = 0; j < np; ++j) {
    const double p = s.values(j);
    if (p == 0.0 && !IsNodeCoordinate(net, s.names[j])) continue;
    const double scale = p != 0.0 ? std::abs(p) : extent;
    double largest = 0.0;
    for (int i = 0; i < nm; ++i)
      if (s.modes.modes[i].omega > 0.0)
        largest = std::max(largest, scale * std::abs(s.d_omega(i, j)) / s.modes.modes[i].omega);
    candidates.emplace_back(largest, j);
  }
  if (options.fd_sample > 0 && static_cast<int>(candidates.size()) > options.fd_sample) {
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    candidates.resize(options.fd_sample);
  }
  std::vector<bool> differenced(np, false);
  for (const auto& c : candidates) differenced[c.second] = true;
  s.fd_parameters = static_cast<int>(candidates.size());
  for (int j = 0; j < np; ++j) {
    const double p = s.values(j);
    if (!differenced[j]) continue;
    const double scale = p != 0.0 ? std::abs(p) : extent;
    const double h = options.fd_step * scale;
    Sample up, down, up2, down2;
    if (!sample(j, p + h, &up) || !sample(j, p - h, &down) || !sample(j, p + 2.0 * h, &up2) ||
        !sample(j, p - 2.0 * h, &down2))
      continue;
    s.fd_step(j) = h;
    const Eigen::VectorXd d = FivePointDifference(up.omega, down.omega, up2.omega, down2.omega, h);
    for (int i = 0; i < nm; ++i) {
      const double w = s.modes.modes[i].omega;
      if (s.directional[i] || !(w > 0.0)) continue;
      s.fd_d_omega(i, j) = d(i);
      s.fd_agreement(i, j) = std::abs(s.d_omega(i, j) - s.fd_d_omega(i, j)) * scale / w;
    }
    if (!points.empty()) {
      const Eigen::MatrixXd ds =
          FivePointDifference(up.shapes, down.shapes, up2.shapes, down2.shapes, h);
      for (int i = 0; i < nm; ++i) s.fd_shapes[i].col(j) = ds.col(i);
    }
  }
  return s;
}

TransferPeaks ModalTransferPeaks(const FrequencySensitivities& s,
                                 const std::vector<TransferChannel>& channels, double zeta) {
  if (!(zeta > 0.0 && zeta < 0.5))
    throw std::invalid_argument("transfer peaks: expected a modal damping ratio in (0, 0.5), got " +
                                std::to_string(zeta));
  const int nm = static_cast<int>(s.modes.modes.size()), np = static_cast<int>(s.names.size());
  const int nc = static_cast<int>(channels.size());
  const int npoints = s.shapes.empty() ? 0 : static_cast<int>(s.shapes[0].values.rows());
  for (const TransferChannel& c : channels)
    if (c.input < 0 || c.input >= npoints || c.output < 0 || c.output >= npoints ||
        c.input_dof < 0 || c.input_dof > 5 || c.output_dof < 0 || c.output_dof > 5)
      throw std::invalid_argument("transfer peaks: a channel's point or DOF is out of range");
  TransferPeaks t;
  t.zeta = zeta;
  t.residue = t.peak = t.peak_hz = t.driving_mass = Eigen::MatrixXd::Constant(nc, nm, kNaN);
  const Eigen::MatrixXd none = Eigen::MatrixXd::Constant(nm, np, kNaN);
  t.d_residue = t.fd_d_residue = t.peak_elasticity = t.d_driving_mass =
      std::vector<Eigen::MatrixXd>(nc, none);
  const double amplification = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
  const double shift = std::sqrt(1.0 - 2.0 * zeta * zeta);
  for (int c = 0; c < nc; ++c) {
    const TransferChannel& ch = channels[c];
    for (int k = 0; k < nm;) {
      const NetworkMode& mode = s.modes.modes[k];
      const int group = std::max(1, mode.multiplicity);
      if (!(mode.omega > 0.0) || mode.kind == ModeKind::kRigid) {
        k += group;
        continue;
      }
      double r = 0.0;
      for (int g = k; g < std::min(nm, k + group); ++g)
        r += s.shapes[g].values(ch.output, ch.output_dof) *
             s.shapes[g].values(ch.input, ch.input_dof);
      const double w = mode.omega;
      t.residue(c, k) = r;
      t.peak(c, k) = std::abs(r) * amplification / (w * w);
      t.peak_hz(c, k) = w * shift / (2.0 * M_PI);
      const NetworkModePointGradients& g = s.shapes[k];
      const double phi_i = g.values(ch.input, ch.input_dof);
      if (group == 1) t.driving_mass(c, k) = 1.0 / (phi_i * phi_i);
      if (group == 1 && g.status == ComputationStatus::kSuccess) {
        const double phi_o = g.values(ch.output, ch.output_dof);
        const Eigen::RowVectorXd d_in = g.d_values[ch.input].row(ch.input_dof);
        const Eigen::RowVectorXd d_out = g.d_values[ch.output].row(ch.output_dof);
        t.d_residue[c].row(k) = phi_o * d_in + phi_i * d_out;
        t.d_driving_mass[c].row(k) = -2.0 * t.driving_mass(c, k) / phi_i * d_in;
        for (int j = 0; j < np; ++j) {
          t.peak_elasticity[c](k, j) =
              s.values(j) * (t.d_residue[c](k, j) / r - 2.0 * s.d_omega(k, j) / w);
          const double fd_in = s.fd_shapes[k](6 * ch.input + ch.input_dof, j);
          const double fd_out = s.fd_shapes[k](6 * ch.output + ch.output_dof, j);
          t.fd_d_residue[c](k, j) = phi_o * fd_in + phi_i * fd_out;
        }
      }
      k += group;
    }
  }
  return t;
}

FrequencyIdentifiability FrequencyFisherInformation(const FrequencySensitivities& s, double sigma) {
  if (!(sigma > 0.0 && std::isfinite(sigma)))
    throw std::invalid_argument("identifiability: expected a relative standard deviation > 0");
  FrequencyIdentifiability out;
  out.sigma = sigma;
  const int nm = static_cast<int>(s.modes.modes.size());
  for (int j = 0; j < static_cast<int>(s.names.size()); ++j)
    if (s.values(j) != 0.0) out.parameters.push_back(j);
  // One row per elastic root; a repeated root (which a test sees as one frequency) once, by
  // the mean of its branches, whose derivative is the mean of the directional ones.
  std::vector<int> size;
  for (int i = 0; i < nm;) {
    const int r = std::max(1, s.modes.modes[i].multiplicity);
    if (s.modes.modes[i].omega > 0.0) out.modes.push_back(i), size.push_back(std::min(r, nm - i));
    i += r;
  }
  const int n = static_cast<int>(out.parameters.size());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(out.modes.size(), n);
  for (size_t r = 0; r < out.modes.size(); ++r)
    for (int c = 0; c < n; ++c) {
      for (int k = 0; k < size[r]; ++k)
        E(r, c) += s.elasticity(out.modes[r] + k, out.parameters[c]);
      E(r, c) /= size[r];
    }
  out.fisher = E.transpose() * E / (sigma * sigma);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(out.fisher);
  const Eigen::VectorXd lambda = eig.eigenvalues().reverse();  // descending
  const Eigen::MatrixXd V = eig.eigenvectors().rowwise().reverse();
  out.singular_values = lambda.cwiseMax(0.0);
  const double top = n > 0 ? out.singular_values(0) : 0.0;
  const double tol = 1e-10 * top;
  out.rank = 0;
  for (int k = 0; k < n; ++k) out.rank += out.singular_values(k) > tol;
  out.condition = out.rank == n && n > 0 ? top / out.singular_values(n - 1)
                                         : std::numeric_limits<double>::infinity();
  // Posterior covariance F^+ on the identifiable directions; a parameter with a component
  // along a direction F cannot see has no finite standard deviation.
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < out.rank; ++k)
    C.noalias() += V.col(k) * V.col(k).transpose() / out.singular_values(k);
  out.relative_std.resize(n);
  std::vector<bool> seen(n, true);
  for (int c = 0; c < n; ++c) {
    double blind = 0.0;
    for (int k = out.rank; k < n; ++k) blind = std::max(blind, std::abs(V(c, k)));
    seen[c] = blind < 1e-6;
    out.relative_std(c) = seen[c] ? std::sqrt(C(c, c)) : std::numeric_limits<double>::infinity();
  }
  out.correlation = Eigen::MatrixXd::Constant(n, n, kNaN);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      if (seen[a] && seen[b]) out.correlation(a, b) = C(a, b) / std::sqrt(C(a, a) * C(b, b));
  return out;
}

}  // namespace holzer
