#include "studies/minimast_estimation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/network/network_response.hpp"
#include "core/network/reference_networks.hpp"
#include "optim/ipopt_solver.hpp"
#include "optim/levenberg_marquardt.hpp"
#include "optim/multistart.hpp"
#include "optim/network_estimation.hpp"
#include "optim/nlopt_solver.hpp"
#include "studies/command_line.hpp"
#include "studies/svg_plot.hpp"

namespace holzer::studies {

namespace {

using optim::EstimatedParameter;
using optim::FrequencyObservation;
using optim::ModeFamily;
using optim::NetworkEstimationData;
using optim::ParameterMap;

/// Seed 001's measured modes, in the paper's order (bending 1, torsion 1, bending 2, ...), and
/// its two measured sets [Hz]: frequency response (with Table 2's first estimate) and the
/// ERA-improved values (with its improved model); the paper's RMS figures.
struct MeasuredMode {
  ModeFamily family;
  int order;
};
constexpr MeasuredMode kModes[] = {{ModeFamily::kBending, 1}, {ModeFamily::kTorsion, 1},
                                   {ModeFamily::kBending, 2}, {ModeFamily::kTorsion, 2},
                                   {ModeFamily::kBending, 3}, {ModeFamily::kTorsion, 3},
                                   {ModeFamily::kBending, 4}, {ModeFamily::kTorsion, 4},
                                   {ModeFamily::kTorsion, 5}, {ModeFamily::kBending, 5}};
constexpr double kFrequencyResponseHz[] = {0.86, 3.9,  6.2,  22.7, 30.9,
                                           43.5, 40.0, 67.2, 67.0, 69.5};
constexpr double kEraHz[] = {0.864, 4.19, 6.15, 22.89, 31.77, 38.06, 41.80, 51.55, 67.27, 67.09};
constexpr double kPaperFirstEstimateHz[] = {0.79, 3.86, 6.64, 20.7, 28.6,
                                            43.7, 47.2, 61.5, 84.8, 87.6};
constexpr double kPaperImprovedHz[] = {0.81,  4.20, 6.85,  21.57, 27.18,
                                       36.68, 43.7, 53.39, 70.32, 73.5};
constexpr double kPaperRmsFirst = 14.2, kPaperRmsImproved = 7.5, kPaperRmsFiniteElement = 6.4;
constexpr int kNumModes = 10;
/// Seed 001: standard deviations of 1 % for frequencies and mass characteristics, 2 % for EI
/// and GJ, 4 % for the radii of gyration r18, r10.
constexpr double kFrequencySigma = 0.01;
/// The requirement for the last stage.
constexpr double kRequiredRms = 7.5, kRequiredPriorSigmas = 3.0;
/// The static test: a tip force along x [lbf].
constexpr double kTipForce = 100.0;

struct Unknown {
  EstimatedParameter p;
  std::vector<ParameterMap> targets;
};

/// Appends an unknown with a prior sigma rel_sigma * prior and bounds [0.2, 5] x prior, mapped
/// to `targets` (network parameters = coefficient * c); returns its index.
int Add(std::vector<Unknown>* u, const std::string& name, double prior, double rel_sigma,
        const std::vector<std::string>& targets, double coefficient = 1.0) {
  const int j = static_cast<int>(u->size());
  Unknown x;
  x.p.name = name;
  x.p.prior = prior;
  x.p.sigma = rel_sigma * prior;
  x.p.lower = 0.2 * prior;
  x.p.upper = 5.0 * prior;
  for (const std::string& target : targets) {
    ParameterMap m;
    m.target = target;
    m.coefficient = coefficient;
    m.factors = {{j, 1.0}};
    x.targets.push_back(m);
  }
  u->push_back(x);
  return j;
}

/// The fields of both beams.
std::vector<std::string> Beams(const std::vector<std::string>& fields) {
  std::vector<std::string> out;
  for (const char* beam : {"beam1", "beam2"})
    for (const std::string& f : fields) out.push_back(std::string(beam) + "." + f);
  return out;
}

/// A body's radius of gyration r (4 % prior): Jxx = Jyy = m r^2, Jzz = 2 m r^2 (seed 001's
/// input), m the unknown at mass_index.
void AddRadius(std::vector<Unknown>* u, const std::string& name, double prior,
               const std::string& body, int mass_index) {
  const int j = Add(u, name, prior, 0.04, {});
  for (auto [field, c] : {std::pair{"Jxx", 1.0}, std::pair{"Jyy", 1.0}, std::pair{"Jzz", 2.0}})
    (*u)[j].targets.push_back({body + "." + field, c, {{mass_index, 1.0}, {j, 2.0}}});
}

/// The unknowns of seed 001 (EI, EA, GJ, m/L, m18, m10, I_psi/L, r18, r10) and, for the
/// improved model, the shear stiffness GA and the appendage (mass fraction, frequency).
std::vector<Unknown> Unknowns(bool improved) {
  std::vector<Unknown> u;
  Add(&u, "EI", 27565000.0, 0.02, Beams({"EIx", "EIy"}));
  Add(&u, "EA", 10530000.0, 0.02, Beams({"EA"}));
  Add(&u, "GJ", 2163465.0, 0.02, Beams({"GJ"}));
  Add(&u, "m/L", 0.1075, 0.01, Beams({"m"}));
  const int m18 = Add(&u, "m18", 10.36, 0.01, {"body3.m"});
  const int m10 = Add(&u, "m10", 3.391, 0.01, {"body2.m"});
  const int ip = Add(&u, "I_psi/L", 0.27, 0.01, Beams({"Ip"}));
  AddRadius(&u, "r18", 1.5, "body3", m18);
  AddRadius(&u, "r10", 0.5, "body2", m10);
  if (!improved) return u;
  // Timoshenko: shear stiffness of both planes; the section's rotary inertia is half the polar
  // one (a section symmetric in x and y), mapped from I_psi/L.
  const int ga = Add(&u, "GA", 5.0e6, 0.5, Beams({"kGAx", "kGAy"}));
  u[ga].p.lower = 1e5;
  u[ga].p.upper = 1e9;
  for (const std::string& target : Beams({"rIx", "rIy"}))
    u[ip].targets.push_back({target, 0.5, {{ip, 1.0}}});
  // Appendage: diagonals and hinges, about 37.5 % of the truss weight, near 15 Hz, coupled to
  // bending, axial and torsion (seed 001): one absorber fraction and frequency for m and Ip.
  const int phi = Add(&u, "phi_a", 0.375, 0.1, Beams({"phi_a", "phi_t"}));
  u[phi].p.upper = 0.9;
  Add(&u, "f_a", 15.0, 0.1, Beams({"omega_a", "omega_t"}), 2.0 * M_PI);
  return u;
}

/// bounded: every unknown held within 3 prior sigmas (the condition as a constraint).
NetworkEstimationData Data(bool improved, const double* measured_hz, bool with_static,
                           bool bounded = false) {
  NetworkEstimationData d;
  // Clamped at the base: the 1e9 slug base body of the PDEMOD input stands for this (the two
  // agree to 1e-7, tests/core/network/test_network_modes.cpp), and statics need supports.
  d.base = ClampedMiniMastNetwork();
  for (Unknown& u : Unknowns(improved)) {
    if (bounded) {
      u.p.lower = std::max(u.p.lower, u.p.prior - kRequiredPriorSigmas * u.p.sigma);
      u.p.upper = std::min(u.p.upper, u.p.prior + kRequiredPriorSigmas * u.p.sigma);
    }
    d.parameters.push_back(u.p);
    for (const ParameterMap& m : u.targets) d.map.push_back(m);
  }
  for (int k = 0; k < kNumModes; ++k)
    d.frequencies.push_back(
        {kModes[k].family, kModes[k].order, measured_hz[k], kFrequencySigma * measured_hz[k], {}});
  if (with_static) {
    // Seed 001 derived EI from static deflection tests and treated it as measured (2 %); the
    // paper prints no deflection, so the static datum here is that test's equivalent: the tip
    // deflection of the a-priori cantilever under a 100 lbf tip force, with a 2 % sigma.
    optim::StaticObservation s;
    s.label = "tip deflection under 100 lbf";
    NodeLoad load;
    load.node = 2;
    load.load(0) = kTipForce;
    s.loads = {load};
    s.node = 2;
    s.dof = 0;
    s.measured =
        NetworkStaticDeflection(ClampedMiniMastNetwork(), s.loads).node_displacements(2, 0);
    s.sigma = 0.02 * s.measured;
    d.statics.push_back(s);
  }
  return d;
}

double RmsPercent(const std::vector<double>& model, const double* measured) {
  double sum = 0.0;
  for (int k = 0; k < kNumModes; ++k) sum += std::pow((model[k] - measured[k]) / measured[k], 2);
  return 100.0 * std::sqrt(sum / kNumModes);
}

std::string ModeLabel(int k) {
  return std::string(optim::ToString(kModes[k].family)) + " " + std::to_string(kModes[k].order);
}

optim::NetworkPrediction Predict(const NetworkEstimationData& d, const Eigen::VectorXd& c) {
  optim::NetworkPrediction p;
  std::string error;
  if (!optim::PredictObservations(d, c, false, &p, &error))
    throw std::runtime_error("model evaluation failed: " + error);
  return p;
}

Eigen::VectorXd Priors(const NetworkEstimationData& d) {
  Eigen::VectorXd c(d.parameters.size());
  for (size_t j = 0; j < d.parameters.size(); ++j) c(j) = d.parameters[j].prior;
  return c;
}

/// How a stage obtains its parameters.
enum class Fit {
  kPrior,     ///< the a-priori values
  kBayes,     ///< the maximum a-posteriori estimate (1) by Levenberg-Marquardt from the prior
  kLeastRms,  ///< the least misfit inside the bounds (no prior terms), multistart
};

/// Latin-hypercube starts of the least-misfit stage, besides the prior.
constexpr int kMultistarts = 8;

EstimationStage Stage(const std::string& name, const std::string& data_name,
                      const NetworkEstimationData& d, const double* measured, Fit fit) {
  EstimationStage s;
  s.name = name;
  s.data = data_name;
  const Eigen::VectorXd prior = Priors(d);
  Eigen::VectorXd c = prior, sd(prior.size());
  for (size_t j = 0; j < d.parameters.size(); ++j) sd(j) = d.parameters[j].sigma;
  Eigen::MatrixXd covariance = sd.cwiseAbs2().asDiagonal();
  if (fit != Fit::kPrior) {
    const optim::NetworkEstimationProblem problem(d);
    optim::Estimate e;
    if (fit == Fit::kBayes) {
      e = optim::SolveLevenbergMarquardt(problem);
      s.solver_summary = e.report.Summary();
    } else {
      optim::MultistartOptions options;
      options.starts = kMultistarts;
      const optim::MultistartResult m = optim::SolveMultistart(problem, options);
      e = m.best;
      s.solver_summary = fmt::format(
          "multistart from the prior and {} Latin-hypercube points: {} "
          "of {} reached the best; best {}",
          kMultistarts, m.reached_best, m.solves.size(), e.report.Summary());
    }
    if (e.x.size() == 0 || !e.report.Converged())
      throw std::runtime_error(name + ": " + e.report.Summary() + " " + e.report.message);
    c = e.x;
    sd = e.standard_deviation;
    covariance = e.covariance;
  }
  const optim::NetworkPrediction at_estimate = Predict(d, c);
  const std::vector<double>& model = at_estimate.hz;
  const std::vector<double> prior_model = Predict(d, prior).hz;
  for (size_t j = 0; j < d.parameters.size(); ++j) {
    const EstimatedParameter& p = d.parameters[j];
    s.parameters.push_back({p.name, p.prior, c(j), sd(j), (c(j) - p.prior) / p.sigma});
  }
  for (int k = 0; k < kNumModes; ++k)
    s.modes.push_back({ModeLabel(k), measured[k], prior_model[k], model[k]});
  s.rms_percent = RmsPercent(model, measured);
  s.rms_era_percent = RmsPercent(model, kEraHz);
  const Eigen::MatrixXd corr = optim::Correlation(covariance);
  for (Eigen::Index i = 0; i < corr.rows(); ++i) {
    s.correlation.emplace_back();
    for (Eigen::Index j = 0; j < corr.cols(); ++j) s.correlation.back().push_back(corr(i, j));
  }
  if (!d.statics.empty()) {
    s.static_model = at_estimate.static_values[0];
    s.static_measured = d.statics[0].measured;
  }
  return s;
}

void PrintStage(const EstimationStage& s, std::ostream& out) {
  out << fmt::format("\n== {} ({})\n", s.name, s.data);
  if (!s.solver_summary.empty()) out << "   " << s.solver_summary << "\n";
  out << fmt::format("   {:<9} {:>14} {:>14} {:>12} {:>8}\n", "parameter", "a priori", "estimate",
                     "std", "sigmas");
  for (const EstimationParameterRow& p : s.parameters)
    out << fmt::format("   {:<9} {:>14.6g} {:>14.6g} {:>12.4g} {:>8.2f}\n", p.name, p.prior,
                       p.estimate, p.std, p.prior_sigmas);
  out << fmt::format("   {:<11} {:>10} {:>10} {:>10} {:>8}\n", "mode", "measured", "a priori",
                     "model", "error %");
  for (const EstimationModeRow& m : s.modes)
    out << fmt::format("   {:<11} {:>10.4g} {:>10.4g} {:>10.4g} {:>8.2f}\n", m.kind, m.measured_hz,
                       m.prior_model_hz, m.model_hz,
                       100.0 * (m.model_hz - m.measured_hz) / m.measured_hz);
  out << fmt::format("   RMS error {:.2f} % against its data, {:.2f} % against the ERA set\n",
                     s.rms_percent, s.rms_era_percent);
  if (s.static_measured != 0.0)
    out << fmt::format("   static tip deflection under {} lbf: model {:.5g} ft, datum {:.5g} ft\n",
                       kTipForce, s.static_model, s.static_measured);
}

}  // namespace

optim::NetworkEstimationData MinimastEstimationData(bool improved) {
  return improved ? Data(true, kEraHz, true) : Data(false, kFrequencyResponseHz, true);
}

std::vector<EstimationStage> RunMinimastEstimationStages() {
  std::vector<EstimationStage> stages;
  stages.push_back(Stage("a priori Euler model", "none (a priori); measured: frequency response",
                         Data(false, kFrequencyResponseHz, true), kFrequencyResponseHz,
                         Fit::kPrior));
  stages.push_back(Stage("Euler model estimated", "frequency response + static",
                         Data(false, kFrequencyResponseHz, true), kFrequencyResponseHz,
                         Fit::kBayes));
  stages.push_back(Stage("Timoshenko + appendage model estimated", "ERA + static",
                         Data(true, kEraHz, true), kEraHz, Fit::kBayes));
  // Diagnostic: the least RMS error any parameter set reaches with every unknown held within
  // 3 prior sigmas (the condition as bounds; frequencies alone, no prior terms).
  NetworkEstimationData bounded = Data(true, kEraHz, false, true);
  bounded.priors_in_cost = false;
  stages.push_back(Stage("Timoshenko + appendage model, least RMS within 3 prior sigmas",
                         "ERA (maximum likelihood inside the bounds)", bounded, kEraHz,
                         Fit::kLeastRms));
  return stages;
}

int RunMinimastEstimation(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CommandLine app{"minimast_estimation: seed 001's Bayesian updating of the 3-D Mini-MAST"};
  std::string format = "table", svg = "minimast_estimation.svg";
  app.AddFormat(format);
  app.Add("--svg", svg, "picture of measured vs model frequencies ('' for none)");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  std::vector<EstimationStage> stages;
  try {
    stages = RunMinimastEstimationStages();
  } catch (const std::exception& e) {
    err << "minimast_estimation: " << e.what() << "\n";
    return 1;
  }
  // The stage is the unconstrained estimate (index 2); the bounded one follows it.
  const EstimationStage& last = stages[2];
  double worst_sigmas = 0.0;
  for (const EstimationParameterRow& p : last.parameters)
    worst_sigmas = std::max(worst_sigmas, std::abs(p.prior_sigmas));
  const bool met = last.rms_percent < kRequiredRms && worst_sigmas <= kRequiredPriorSigmas;
  if (format == "json") {
    nlohmann::json j;
    j["stages"] = nlohmann::json::array();
    for (const EstimationStage& s : stages) {
      nlohmann::json st{{"name", s.name},
                        {"data", s.data},
                        {"rms_percent", s.rms_percent},
                        {"rms_era_percent", s.rms_era_percent}};
      st["parameters"] = nlohmann::json::array();
      for (const EstimationParameterRow& p : s.parameters)
        st["parameters"].push_back({{"name", p.name},
                                    {"prior", p.prior},
                                    {"estimate", p.estimate},
                                    {"std", p.std},
                                    {"prior_sigmas", p.prior_sigmas}});
      st["modes"] = nlohmann::json::array();
      for (const EstimationModeRow& m : s.modes)
        st["modes"].push_back({{"kind", m.kind},
                               {"measured_hz", m.measured_hz},
                               {"a_priori_model_hz", m.prior_model_hz},
                               {"model_hz", m.model_hz}});
      st["correlation"] = s.correlation;
      j["stages"].push_back(st);
    }
    j["paper_rms_percent"] = {{"first_estimated_model", kPaperRmsFirst},
                              {"improved_model", kPaperRmsImproved},
                              {"finite_element_model", kPaperRmsFiniteElement}};
    j["requirement_met"] = met;
    out << j.dump(2) << "\n";
  } else {
    out << "minimast_estimation: seed 001's Mini-MAST, Bayesian updating (priors, measured "
           "frequencies, static tip deflection)\n";
    for (const EstimationStage& s : stages) PrintStage(s, out);
    out << fmt::format(
        "\nRMS vs the paper: first estimate {:.2f} % (paper {:.1f} %), improved {:.2f} % vs ERA "
        "(paper {:.1f} %; its finite element model {:.1f} %); largest change {:.2f} prior "
        "sigmas; the least RMS with every unknown within 3 prior sigmas is {:.2f} %\n",
        stages[1].rms_percent, kPaperRmsFirst, last.rms_percent, kPaperRmsImproved,
        kPaperRmsFiniteElement, worst_sigmas, stages[3].rms_percent);
  }
  if (!svg.empty()) {
    std::vector<Panel> panels;
    for (ModeFamily family : {ModeFamily::kBending, ModeFamily::kTorsion}) {
      Panel panel;
      panel.title = std::string("Mini-MAST ") + optim::ToString(family) + " modes";
      panel.x_label = "mode order";
      panel.y_label = "frequency [Hz]";
      Series era{"ERA measured", {}, {}, "#000000", true};
      Series fr{"frequency response measured", {}, {}, "#7f7f7f", true};
      Series euler{"Euler estimated (stage 2)", {}, {}, "#1f77b4"};
      Series improved{"Timoshenko + appendage (stage 3)", {}, {}, "#d62728"};
      Series paper{"paper's improved model", {}, {}, "#2ca02c"};
      for (int k = 0; k < kNumModes; ++k) {
        if (kModes[k].family != family) continue;
        const double x = kModes[k].order;
        era.x.push_back(x), era.y.push_back(kEraHz[k]);
        fr.x.push_back(x), fr.y.push_back(kFrequencyResponseHz[k]);
        euler.x.push_back(x), euler.y.push_back(stages[1].modes[k].model_hz);
        improved.x.push_back(x), improved.y.push_back(last.modes[k].model_hz);
        paper.x.push_back(x), paper.y.push_back(kPaperImprovedHz[k]);
      }
      panel.series = {era, fr, euler, improved, paper};
      panels.push_back(panel);
    }
    try {
      WriteSvg(svg, panels);
    } catch (const std::exception& e) {
      err << "minimast_estimation: " << e.what() << "\n";
      return 1;
    }
  }
  if (!met) {
    err << fmt::format(
        "minimast_estimation: requirement missed: RMS {:.2f} % (need < {:.1f} %), largest change "
        "{:.2f} prior sigmas (need <= {:.0f}); within {:.0f} prior sigmas the least RMS is {:.2f} "
        "%\n",
        last.rms_percent, kRequiredRms, worst_sigmas, kRequiredPriorSigmas, kRequiredPriorSigmas,
        stages[3].rms_percent);
    return 1;
  }
  return 0;
}

}  // namespace holzer::studies
