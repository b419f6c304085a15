// Transition-zone design: model, load positions, objective and its exact gradient
// (derivation in transition_zone.hpp).
#include "studies/transition_zone.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "ad/network_response_gradients.hpp"
#include "core/network/planar_network.hpp"

namespace holzer::studies {

namespace {

/// One load position: member, distance along it, s from the transition start and, on a
/// transition segment, the fraction tau of the segment (x = tau Lt / n), else -1.
struct LoadPosition {
  int member = 0;
  double local = 0.0;
  double s = 0.0;
  double tau = -1.0;
};

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("transition zone: expected " + what);
}

void ValidateInput(const TransitionTrack& t, const TransitionDesign& d) {
  Require(t.EI > 0 && std::isfinite(t.EI), "track EI > 0");
  Require(t.m > 0 && std::isfinite(t.m), "track m > 0");
  Require(t.k_soft > 0 && std::isfinite(t.k_soft), "k_soft > 0");
  Require(t.k_stiff > 0 && std::isfinite(t.k_stiff), "k_stiff > 0");
  Require(t.load > 0 && std::isfinite(t.load), "load > 0");
  Require(t.approach > 0 && std::isfinite(t.approach), "approach > 0");
  Require(t.reach > 0 && std::isfinite(t.reach), "reach > 0");
  Require(t.spacing > 0 && std::isfinite(t.spacing), "spacing > 0");
  Require(t.exponent >= 1 && t.exponent <= 64, "1 <= exponent <= 64");
  Require(!d.k.empty(), "at least one transition segment (design.k not empty)");
  Require(d.length > 0 && std::isfinite(d.length), "transition length > 0");
  Require(d.EI > 0 && std::isfinite(d.EI), "transition EI > 0");
  for (double k : d.k) Require(k >= 0 && std::isfinite(k), "segment moduli k_i >= 0");
}

double SoftApproach(const TransitionTrack& t) { return t.approach / TrackBeta(t.k_soft, t.EI); }
double StiffApproach(const TransitionTrack& t) { return t.approach / TrackBeta(t.k_stiff, t.EI); }

std::vector<LoadPosition> Positions(const TransitionTrack& t, const TransitionDesign& d,
                                    const Model<double>& model, int per_segment) {
  const int n = static_cast<int>(d.k.size());
  const double a1 = SoftApproach(t), a2 = StiffApproach(t);
  const int n1 = static_cast<int>(std::ceil(a1 / t.spacing));
  const int n2 = static_cast<int>(std::ceil(a2 / t.spacing));
  const double l1 = model.members.front().beam.L, l = d.length / n;
  std::vector<LoadPosition> p;
  for (int j = n1 - 1; j >= 0; --j) {
    const double dist = (j + 0.5) * a1 / n1;
    p.push_back({0, l1 - dist, -dist, -1.0});
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < per_segment; ++j) {
      const double tau = (j + 0.5) / per_segment;
      p.push_back({i + 1, tau * l, (i + tau) * l, tau});
    }
  for (int j = 0; j < n2; ++j) {
    const double dist = (j + 0.5) * a2 / n2;
    p.push_back({n + 1, dist, d.length + dist, -1.0});
  }
  return p;
}

/// f = ref ((1/N) sum (v_j / ref)^(2p))^(1/(2p)) (the p-mean of |v|; ref > 0 only scales the
/// powers: f does not depend on it). Written once for the scalar.
template <class T>
T PMean(const std::vector<T>& v, int p, double ref) {
  using std::pow;
  T sum = 0.0 * v.front();
  for (const T& x : v) {
    const T r = x / ref;
    T r2p = r * r;
    T power = r2p;
    for (int k = 1; k < p; ++k) power = power * r2p;
    sum += power;
  }
  return ref * pow(sum / double(v.size()), 1.0 / (2.0 * p));
}

int VariableCount(const TransitionVariables& v, int n) {
  return (v.k ? n : 0) + (v.EI ? 1 : 0) + (v.length ? 1 : 0);
}

}  // namespace

double TrackBeta(double k, double EI) { return std::pow(k / (4.0 * EI), 0.25); }

Model<double> TransitionModel(const TransitionTrack& track, const TransitionDesign& design) {
  ValidateInput(track, design);
  const int n = static_cast<int>(design.k.size());
  const double l1 = SoftApproach(track) + track.reach / TrackBeta(track.k_soft, track.EI);
  const double l2 = StiffApproach(track) + track.reach / TrackBeta(track.k_stiff, track.EI);
  Model<double> model;
  model.name = "transition_zone";
  model.units = "SI (N, m, kg)";
  model.AddNode("soft_end");
  for (int i = 0; i <= n; ++i) model.AddNode("t" + std::to_string(i));
  model.AddNode("stiff_end");
  model.members.push_back({"soft", 0, 1, {l1, track.EI, track.m, track.k_soft}});
  for (int i = 0; i < n; ++i)
    model.members.push_back({"t" + std::to_string(i + 1),
                             i + 1,
                             i + 2,
                             {design.length / n, design.EI, track.m, design.k[i]}});
  model.members.push_back({"stiff", n + 1, n + 2, {l2, track.EI, track.m, track.k_stiff}});
  model.Validate();
  return model;
}

int PositionsPerSegment(const TransitionTrack& track, int segments, double reference_length) {
  Require(segments >= 1, "at least one segment");
  Require(reference_length > 0 && std::isfinite(reference_length), "a reference length > 0");
  Require(track.spacing > 0, "spacing > 0");
  return std::max(1, static_cast<int>(std::ceil(reference_length / segments / track.spacing)));
}

TransitionEvaluation EvaluateTransition(const TransitionTrack& track,
                                        const TransitionDesign& design,
                                        const TransitionVariables& variables,
                                        int positions_per_segment, bool gradient) {
  Require(positions_per_segment >= 1, "positions_per_segment >= 1");
  const Model<double> model = TransitionModel(track, design);
  const int n = static_cast<int>(design.k.size());
  const std::vector<LoadPosition> positions =
      Positions(track, design, model, positions_per_segment);
  const int nv = VariableCount(variables, n);
  // Names differentiated: the load's position first, then per segment k, EI, L.
  std::vector<std::string> names = {"load0.s"};
  for (int i = 1; i <= n; ++i) {
    const std::string seg = "t" + std::to_string(i);
    if (variables.k) names.push_back(seg + ".k");
    if (variables.EI) names.push_back(seg + ".EI");
    if (variables.length) names.push_back(seg + ".L");
  }
  // On the one engine: the model's plane network, differentiated in the model's names.
  const Network<double> net = PlanarModelNetwork(model);
  const NetworkSeeder seeder = PlanarModelSeeder(model);
  TransitionEvaluation e;
  std::vector<Dual> theta_dual;
  for (const LoadPosition& p : positions) {
    MemberPointLoad load;  // the wheel, downwards: -w = -y
    load.at = {p.member, p.local, -1};
    load.load(1) = -track.load;
    double w = 0.0, theta = 0.0;
    if (!gradient) {
      const NetworkPointResponse r = NetworkResponseAtPoints(net, 0.0, {}, {load}, {load.at});
      if (r.status != ComputationStatus::kSuccess) {
        e.status = r.status;
        e.message = "load at s = " + std::to_string(p.s) + " m: " + r.message;
        return e;
      }
      w = -r.point_displacements(0, 1);  // w = uy, theta = rz
      theta = -r.point_displacements(0, 5);
    } else {
      // d theta_down / d name under the load, moving with it.
      const NetworkPointGradients g =
          NetworkPointResponseDerivatives(net, 0.0, {}, {load}, {{{}, 0}}, {}, names, seeder);
      if (g.status != ComputationStatus::kSuccess) {
        e.status = g.status;
        e.message = "load at s = " + std::to_string(p.s) + " m: " + g.message;
        return e;
      }
      w = -g.values(0, 1);
      theta = -g.values(0, 5);
      const Eigen::VectorXd d = -g.d_values[0].row(5).transpose();
      e.curvature.push_back(2.0 * d(0));  // w_P'' = 2 d theta(s; s) / ds
      // Chain onto the variables.
      DualVector dv = DualVector::Zero(nv);
      const std::size_t k = 1;
      const int per = (variables.k ? 1 : 0) + (variables.EI ? 1 : 0) + (variables.length ? 1 : 0);
      for (int i = 0; i < n; ++i) {
        std::size_t q = k + static_cast<std::size_t>(i * per);
        if (variables.k) dv(i) = d(q++);
        if (variables.EI) dv((variables.k ? n : 0)) += d(q++);
        if (variables.length) {
          // Every segment is Lt / n long; a load on segment i sits at tau Lt / n.
          dv(nv - 1) += d(q++) / n;
          if (p.tau >= 0 && p.member == i + 1) dv(nv - 1) += p.tau / n * d(0);
        }
      }
      theta_dual.push_back(Dual(theta, dv));
    }
    e.s.push_back(p.s);
    e.w.push_back(w);
    e.theta.push_back(theta);
  }
  double ref = 0.0;
  for (std::size_t j = 0; j < e.theta.size(); ++j)
    if (std::abs(e.theta[j]) > ref) {
      ref = std::abs(e.theta[j]);
      e.max_position = e.s[j];
    }
  e.max_slope = ref;
  for (double c : e.curvature) e.max_curvature = std::max(e.max_curvature, std::abs(c));
  if (ref == 0.0) {  // uniform track to rounding: f = 0, gradient 0 by symmetry
    e.objective = 0.0;
    if (gradient) e.gradient = Eigen::VectorXd::Zero(nv);
    return e;
  }
  if (gradient) {
    const Dual f = PMean(theta_dual, track.exponent, ref);
    e.objective = f.value();
    e.gradient =
        f.derivatives().size() == nv ? Eigen::VectorXd(f.derivatives()) : Eigen::VectorXd::Zero(nv);
  } else {
    e.objective = PMean(e.theta, track.exponent, ref);
  }
  return e;
}

TransitionZoneProblem::TransitionZoneProblem(TransitionTrack track, TransitionDesign start,
                                             TransitionVariables variables, double objective_scale)
    : track_(std::move(track)), start_(std::move(start)), variables_(variables) {
  ValidateInput(track_, start_);
  Require(variables_.k || variables_.EI || variables_.length, "at least one design variable");
  const int n = static_cast<int>(start_.k.size());
  Require(!variables_.k || (0 <= variables_.k_lower && variables_.k_lower <= variables_.k_upper),
          "0 <= k_lower <= k_upper");
  Require(!variables_.EI || (0 < variables_.EI_lower && variables_.EI_lower <= variables_.EI_upper),
          "0 < EI_lower <= EI_upper");
  Require(!variables_.length ||
              (0 < variables_.length_lower && variables_.length_lower <= variables_.length_upper),
          "0 < length_lower <= length_upper");
  if (variables_.k)
    for (int i = 0; i < n; ++i)
      parameters_.push_back({"k" + std::to_string(i + 1), start_.k[i], variables_.k_lower,
                             variables_.k_upper, track_.k_stiff});
  if (variables_.EI)
    parameters_.push_back({"EI_t", start_.EI, variables_.EI_lower, variables_.EI_upper, track_.EI});
  if (variables_.length)
    parameters_.push_back({"Lt", start_.length, variables_.length_lower, variables_.length_upper,
                           variables_.length_upper});
  positions_per_segment_ =
      PositionsPerSegment(track_, n, variables_.length ? variables_.length_upper : start_.length);
  if (objective_scale > 0.0 && std::isfinite(objective_scale)) {
    objective_scale_ = objective_scale;
    return;
  }
  const TransitionEvaluation e0 =
      EvaluateTransition(track_, start_, variables_, positions_per_segment_, false);
  objective_scale_ =
      e0.status == ComputationStatus::kSuccess && e0.objective > 0 ? e0.objective : 1.0;
  if (e0.status == ComputationStatus::kSuccess) {  // the minimisers start here
    value_x_.resize(static_cast<Eigen::Index>(parameters_.size()));
    for (std::size_t j = 0; j < parameters_.size(); ++j) value_x_(j) = parameters_[j].initial;
    value_f_ = e0.objective;
  }
}

TransitionDesign TransitionZoneProblem::Design(const Eigen::VectorXd& x) const {
  Require(x.size() == static_cast<Eigen::Index>(parameters_.size()),
          std::to_string(parameters_.size()) + " variables, got " + std::to_string(x.size()));
  TransitionDesign d = start_;
  int j = 0;
  if (variables_.k)
    for (double& k : d.k) k = x(j++);
  if (variables_.EI) d.EI = x(j++);
  if (variables_.length) d.length = x(j++);
  return d;
}

TransitionEvaluation TransitionZoneProblem::Evaluate(const Eigen::VectorXd& x,
                                                     bool gradient) const {
  return EvaluateTransition(track_, Design(x), variables_, positions_per_segment_, gradient);
}

bool TransitionZoneProblem::Value(const Eigen::VectorXd& x, double* f, std::string* error) const {
  if (gradient_x_.size() == x.size() && gradient_x_ == x) {
    *f = gradient_f_;
    return true;
  }
  if (value_x_.size() == x.size() && value_x_ == x) {
    *f = value_f_;
    return true;
  }
  const TransitionEvaluation e = Evaluate(x, false);
  if (e.status != ComputationStatus::kSuccess) {
    if (error != nullptr) *error = e.message;
    return false;
  }
  *f = e.objective;
  value_x_ = x;
  value_f_ = e.objective;
  return true;
}

bool TransitionZoneProblem::Gradient(const Eigen::VectorXd& x, double* f, Eigen::VectorXd* g,
                                     std::string* error) const {
  if (gradient_x_.size() == x.size() && gradient_x_ == x) {
    *f = gradient_f_;
    *g = gradient_g_;
    return true;
  }
  const TransitionEvaluation e = Evaluate(x, true);
  if (e.status != ComputationStatus::kSuccess) {
    if (error != nullptr) *error = e.message;
    return false;
  }
  *f = e.objective;
  *g = e.gradient;
  gradient_x_ = x;
  gradient_f_ = e.objective;
  gradient_g_ = e.gradient;
  return true;
}

}  // namespace holzer::studies
