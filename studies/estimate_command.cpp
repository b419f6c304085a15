#include "studies/estimate_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "core/io/model_file.hpp"
#include "optim/estimation_file.hpp"
#include "optim/ipopt_solver.hpp"
#include "optim/levenberg_marquardt.hpp"
#include "optim/multistart.hpp"
#include "optim/network_estimation.hpp"
#include "optim/nlopt_solver.hpp"

namespace holzer {

namespace {

using Json = nlohmann::ordered_json;

optim::Estimate Solve(const optim::NetworkEstimationProblem& problem,
                      const EstimateOptions& options, std::string* note) {
  if (options.starts > 0) {
    optim::MultistartOptions m;
    m.starts = options.starts;
    const optim::MultistartResult r = optim::SolveMultistart(problem, m);
    *note = fmt::format("multistart: {} of {} local solves reached the best", r.reached_best,
                        r.solves.size());
    return r.best;
  }
  if (options.solver == "ipopt") return optim::SolveIpopt(problem);
  if (options.solver == "nlopt") {
    optim::NloptOptions o;
    o.algorithm = optim::NloptAlgorithm::kSlsqp;
    return optim::SolveNlopt(problem, o);
  }
  return optim::SolveLevenbergMarquardt(problem);
}

optim::NetworkPrediction Predict(const optim::NetworkEstimationData& d, const Eigen::VectorXd& c,
                                 const char* where) {
  optim::NetworkPrediction p;
  std::string error;
  if (!optim::PredictObservations(d, c, false, &p, &error))
    throw std::runtime_error(std::string("the model cannot be evaluated at the ") + where + ": " +
                             error);
  return p;
}

}  // namespace

int RunEstimate(const EstimateOptions& options, std::ostream& out, std::ostream& err) {
  if (options.starts > 0 && options.solver != "lm") {
    err << "holzer estimate: --starts runs Levenberg-Marquardt from each start; expected "
           "--solver lm with it, got --solver "
        << options.solver << "\n";
    return 2;
  }
  optim::NetworkEstimationData data;
  std::unique_ptr<optim::NetworkEstimationProblem> problem;
  try {
    data = optim::LoadEstimationFile(options.path);
    problem = std::make_unique<optim::NetworkEstimationProblem>(data);
    // --starts spreads points over the bounds: refuse infinite ones here, as bad input.
    if (options.starts > 0) optim::LatinHypercubeStarts(*problem, 1, 1);
  } catch (const std::invalid_argument& e) {
    err << "holzer estimate: " << e.what() << "\n";
    return 2;
  }
  Eigen::VectorXd prior(data.parameters.size());
  for (size_t j = 0; j < data.parameters.size(); ++j) prior(j) = data.parameters[j].prior;
  optim::NetworkPrediction at_prior, at_estimate;
  std::string note;
  optim::Estimate e;
  try {
    at_prior = Predict(data, prior, "prior");
    e = Solve(*problem, options, &note);
    if (e.x.size() == 0) {
      err << "holzer estimate: " << e.report.Summary() << ": " << e.report.message << "\n";
      return 1;
    }
    // Not converged: the point reached is still shown (its status in the solver line), and
    // the exit status says so.
    if (!e.report.Converged())
      err << "holzer estimate: " << e.report.Summary() << ": " << e.report.message << "\n";
    at_estimate = Predict(data, e.x, "estimate");
  } catch (const std::exception& ex) {
    err << "holzer estimate: " << ex.what() << "\n";
    return 1;
  }
  double sum = 0.0;
  for (size_t k = 0; k < data.frequencies.size(); ++k)
    sum += std::pow(at_estimate.hz[k] / data.frequencies[k].hz - 1.0, 2);
  const double rms =
      data.frequencies.empty() ? 0.0 : 100.0 * std::sqrt(sum / data.frequencies.size());
  const Eigen::MatrixXd corr = optim::Correlation(e.covariance);

  if (options.format == "json") {
    Json j;
    j["file"] = options.path;
    j["solver"] = e.report.Summary();
    j["converged"] = e.report.Converged();
    j["solver_message"] = e.report.message;
    if (!note.empty()) j["multistart"] = note;
    j["priors_in_cost"] = data.priors_in_cost;
    j["cost"] = e.report.final_cost;
    j["parameters"] = Json::array();
    for (size_t i = 0; i < data.parameters.size(); ++i) {
      const optim::EstimatedParameter& p = data.parameters[i];
      j["parameters"].push_back({{"name", p.name},
                                 {"prior", p.prior},
                                 {"estimate", e.x(i)},
                                 {"std", e.standard_deviation(i)},
                                 {"prior_sigmas", (e.x(i) - p.prior) / p.sigma}});
    }
    j["modes"] = Json::array();
    for (size_t k = 0; k < data.frequencies.size(); ++k) {
      const optim::FrequencyObservation& f = data.frequencies[k];
      j["modes"].push_back({{"kind", optim::ToString(f.family)},
                            {"order", f.order},
                            {"measured_hz", f.hz},
                            {"a_priori_model_hz", at_prior.hz[k]},
                            {"model_hz", at_estimate.hz[k]},
                            {"mac", f.shape.empty() ? Json(nullptr) : Json(at_estimate.mac[k])}});
    }
    j["statics"] = Json::array();
    for (size_t s = 0; s < data.statics.size(); ++s)
      j["statics"].push_back({{"name", data.statics[s].label},
                              {"dof", kNodeDofNames[data.statics[s].dof]},
                              {"measured", data.statics[s].measured},
                              {"a_priori_model", at_prior.static_values[s]},
                              {"model", at_estimate.static_values[s]}});
    j["rms_percent"] = rms;
    std::vector<std::vector<double>> c(corr.rows(), std::vector<double>(corr.cols()));
    for (Eigen::Index a = 0; a < corr.rows(); ++a)
      for (Eigen::Index b = 0; b < corr.cols(); ++b) c[a][b] = corr(a, b);
    j["correlation"] = c;
    out << j.dump(2) << "\n";
    return e.report.Converged() ? 0 : 1;
  }
  out << fmt::format("holzer estimate {} ({})\n", options.path,
                     data.priors_in_cost ? "maximum a posteriori: priors and data"
                                         : "maximum likelihood: data only");
  out << "   " << e.report.Summary() << "\n";
  // The first-order test's verdict: a local solver's optimum need not be the lowest one.
  out << "   " << e.report.message << "\n";
  if (e.report.Converged() && options.starts == 0)
    out << "   (a local optimum: --starts N searches N starts over the bounds for others)\n";
  if (!note.empty()) out << "   " << note << "\n";
  out << fmt::format("   {:<12} {:>14} {:>14} {:>12} {:>8}\n", "parameter", "a priori", "estimate",
                     "std", "sigmas");
  for (size_t i = 0; i < data.parameters.size(); ++i) {
    const optim::EstimatedParameter& p = data.parameters[i];
    out << fmt::format("   {:<12} {:>14.6g} {:>14.6g} {:>12.4g} {:>8.2f}\n", p.name, p.prior,
                       e.x(i), e.standard_deviation(i), (e.x(i) - p.prior) / p.sigma);
  }
  if (!data.frequencies.empty()) {
    out << fmt::format("   {:<12} {:>10} {:>10} {:>10} {:>8}\n", "mode", "measured", "a priori",
                       "model", "error %");
    for (size_t k = 0; k < data.frequencies.size(); ++k) {
      const optim::FrequencyObservation& f = data.frequencies[k];
      out << fmt::format("   {:<12} {:>10.4g} {:>10.4g} {:>10.4g} {:>8.2f}",
                         fmt::format("{} {}", optim::ToString(f.family), f.order), f.hz,
                         at_prior.hz[k], at_estimate.hz[k],
                         100.0 * (at_estimate.hz[k] / f.hz - 1.0))
          << (f.shape.empty() ? "" : fmt::format("   MAC {:.4f}", at_estimate.mac[k])) << "\n";
    }
    out << fmt::format("   RMS frequency error {:.2f} %\n", rms);
  }
  for (size_t s = 0; s < data.statics.size(); ++s)
    out << fmt::format("   {} ({}): measured {:.6g}, a priori {:.6g}, model {:.6g}\n",
                       data.statics[s].label, kNodeDofNames[data.statics[s].dof],
                       data.statics[s].measured, at_prior.static_values[s],
                       at_estimate.static_values[s]);
  out << "   correlation of the estimate:\n";
  for (Eigen::Index a = 0; a < corr.rows(); ++a) {
    out << fmt::format("   {:<12}", data.parameters[a].name);
    for (Eigen::Index b = 0; b < corr.cols(); ++b) out << fmt::format(" {:>6.2f}", corr(a, b));
    out << "\n";
  }
  return e.report.Converged() ? 0 : 1;
}

}  // namespace holzer
