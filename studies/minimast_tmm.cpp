#include "studies/minimast_tmm.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/io/model_file.hpp"
#include "core/network/network_modes.hpp"
#include "core/network/planar_network.hpp"
#include "core/reference_models.hpp"
#include "core/transient.hpp"
#include "optim/ipopt_solver.hpp"
#include "optim/levenberg_marquardt.hpp"
#include "optim/nlopt_solver.hpp"
#include "optim/problem.hpp"
#include "studies/command_line.hpp"
#include "studies/svg_plot.hpp"

namespace holzer::studies {

namespace {

// Seed 000 Table 5.1 (Hz): FEA, ERA and the paper's distributed-parameter estimate (DPA; the
// fourth DPA value is OCR'd as "б0.92", read 60.92). Seed 001 Table 1 bending, a priori.
constexpr double kFea[4] = {0.80, 6.16, 32.06, 44.86};
constexpr double kEra[4] = {0.86, 6.18, 32.39, 43.23};
constexpr double kDpa[4] = {0.77, 6.64, 29.77, 60.92};
constexpr double kPdemod[4] = {0.7577, 6.506, 28.05, 46.27};

/// y(t_j; theta) - y_meas_j over sigma for the seed's parameterisation (eq. 4.8).
struct RecordResiduals {
  std::vector<double> kappa, shape, times, measured;
  double sigma = 1.0;

  template <class T>
  bool operator()(const Eigen::Matrix<T, -1, 1>& theta, Eigen::Matrix<T, -1, 1>& r) const {
    // Overdamped or negative frequencies: not evaluable (the solvers back off).
    if (!(Value(theta(1)) >= 0.0) || !(Value(theta(0)) * kappa[0] > Value(theta(1)))) return false;
    const std::vector<T> y = SeedTransientResponse(kappa, shape, theta, times);
    for (size_t j = 0; j < times.size(); ++j) r(j) = (y[j] - measured[j]) / sigma;
    return true;
  }
};

struct SolverRun {
  std::string name;
  optim::Estimate estimate;
};

}  // namespace

int RunMinimastTmm(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CommandLine app{
      "minimast_tmm: seed 000's planar Mini-MAST study (frequencies beside Table 5.1, "
      "time-domain maximum-likelihood estimation of a, b, A_i, B_i)"};
  std::string model_file, format = "table", output_dir = "minimast_tmm_out";
  int n_modes = 4;
  double noise = 0.002, duration = 4.0, rate = 200.0, start_error = 0.002;
  unsigned seed = 20260;
  app.Add("--model", model_file, "model file (default: the built-in planar Mini-MAST)");
  app.AddFormat(format);
  app.Add("--output-dir", output_dir, "folder for record.csv and record.svg");
  app.Add("--modes", n_modes, "bending modes in the response").InRange(1, 8);
  app.Add("--noise", noise, "measurement noise standard deviation (ft)").Positive();
  app.Add("--duration", duration, "record length (s)").Positive();
  app.Add("--rate", rate, "sampling rate (Hz)").Positive();
  app.Add("--start-error", start_error, "relative error of the starting a").InRange(0.0, 0.05);
  app.Add("--seed", seed, "noise generator seed");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  Model<double> model;
  try {
    model = model_file.empty() ? MiniMastPlanar() : LoadModelFile(model_file);
    model.Validate();
  } catch (const std::exception& e) {
    err << "minimast_tmm: " << e.what() << '\n';
    return 2;
  }
  if (model.members.size() < 2 || model.bodies.empty()) {
    err << "minimast_tmm: expected a chain of at least two members ending at a body (the tip)\n";
    return 2;
  }
  // 1. Natural frequencies (Wittrick-Williams) beside the paper's table, and 2. the modal data
  // at the tip sensor (bay 18: the far end of the last member), on the one engine: the model's
  // plane network, modes of unit generalised mass signed as the planar modes are (the largest
  // node deflection w positive).
  const Network<double> net = PlanarModelNetwork(model);
  FrequencyRequest request;
  request.count = n_modes;
  const NetworkModes computed = ComputeNetworkModes(net, request);
  if (computed.status != ComputationStatus::kSuccess) {
    err << "minimast_tmm: natural frequencies: " << computed.message << '\n';
    return 1;
  }
  const FrequencyResult& freq = computed.frequencies;
  const int last = static_cast<int>(model.members.size()) - 1;
  const NetworkMemberPoint sensor{last, model.members[last].beam.L, -1};
  std::vector<NetworkMode> signed_modes = computed.modes;
  for (NetworkMode& mode : signed_modes) SignAsPlanarMode(&mode);
  const SensorModes<double> modes =
      NetworkSensorModes(net, signed_modes, sensor, Eigen::Vector3d::UnitY());  // w = uy

  const double a0 = std::sqrt(model.members[0].beam.EI / model.members[0].beam.m);
  std::vector<double> kappa;
  for (double w : freq.omega) kappa.push_back(w / a0);  // beta_i^2, eq. (4.6)
  // 3. The known parameter set and the noisy record (as Fig. 5.1: about +-0.1 ft at the tip).
  const int n = n_modes;
  Eigen::VectorXd truth(2 + 2 * n);
  truth(0) = 1.02 * a0;  // the "true" structure is 4 % stiffer than the a-priori model
  truth(1) = 0.12;       // 1/s: 2.5 % damping in mode 1
  const double tip_a[8] = {0.09, -0.012, 0.004, -0.002, 0.001, -0.0008, 0.0005, -0.0004};
  const double tip_b[8] = {0.01, 0.004, -0.002, 0.001, 0.0005, 0.0004, -0.0003, 0.0002};
  for (int i = 0; i < n; ++i) {
    truth(2 + i) = tip_a[i] / modes.shape[i];
    truth(2 + n + i) = tip_b[i] / modes.shape[i];
  }
  RecordResiduals residuals;
  residuals.kappa = kappa;
  residuals.shape = modes.shape;
  residuals.sigma = noise;
  const int samples = static_cast<int>(std::floor(duration * rate)) + 1;
  for (int j = 0; j < samples; ++j) residuals.times.push_back(j / rate);
  const std::vector<double> clean =
      SeedTransientResponse(kappa, modes.shape, truth, residuals.times);
  std::mt19937 generator(seed);
  std::normal_distribution<double> gauss(0.0, noise);
  for (double y : clean) residuals.measured.push_back(y + gauss(generator));
  // 4. The estimation problem, from a perturbed start.
  std::vector<optim::Parameter> parameters;
  parameters.push_back({"a", truth(0) * (1.0 + start_error), 0.9 * a0, 1.1 * a0, a0});
  parameters.push_back({"b", 1.6 * truth(1), 0.0, 5.0, 0.1});
  for (int i = 0; i < n; ++i)
    parameters.push_back(
        {fmt::format("A{}", i + 1), 0.7 * truth(2 + i), -1e9, 1e9, std::abs(truth(2 + i))});
  for (int i = 0; i < n; ++i)
    parameters.push_back(
        {fmt::format("B{}", i + 1), 0.5 * truth(2 + n + i), -1e9, 1e9, std::abs(truth(2 + n + i))});
  const optim::ScalarResidualProblem<RecordResiduals> problem(parameters, samples, residuals);
  std::vector<SolverRun> runs;
  runs.push_back({"levenberg_marquardt", optim::SolveLevenbergMarquardt(problem)});
  runs.push_back({"ipopt", optim::SolveIpopt(problem)});
  runs.push_back({"nlopt_lbfgs", optim::SolveNlopt(problem)});
  // BOBYQA's default first trust radius stalls it far from the optimum (xtol met after ~240
  // evaluations, 85 standard deviations away); 0.05 in scaled units lets it get there.
  optim::NloptOptions derivative_free = optim::NloptOptions::DerivativeFree();
  derivative_free.initial_step = 0.05;
  runs.push_back({"nlopt_bobyqa (derivative-free)", optim::SolveNlopt(problem, derivative_free)});
  bool all_converged = true;
  for (const SolverRun& run : runs)
    all_converged = all_converged && run.estimate.report.Converged();
  // 5. Record and fits: CSV and SVG.
  std::string files_note;
  try {
    std::filesystem::create_directories(output_dir);
    const std::string csv_path = output_dir + "/record.csv", svg_path = output_dir + "/record.svg";
    std::ofstream csv(csv_path);
    csv << "t_s,measured_ft,truth_ft";
    std::vector<std::vector<double>> fits;
    for (const SolverRun& run : runs) {
      csv << ",fit_" << run.name.substr(0, run.name.find(' ')) << "_ft";
      fits.push_back(SeedTransientResponse(kappa, modes.shape, run.estimate.x, residuals.times));
    }
    csv << '\n';
    for (int j = 0; j < samples; ++j) {
      csv << fmt::format("{:.6f},{:.9g},{:.9g}", residuals.times[j], residuals.measured[j],
                         clean[j]);
      for (const auto& f : fits) csv << fmt::format(",{:.9g}", f[j]);
      csv << '\n';
    }
    if (!csv) throw std::runtime_error("cannot write " + csv_path);
    Series measured{"measured (simulated, noise " + fmt::format("{:g}", noise) + " ft)",
                    residuals.times, residuals.measured, "#888888", true};
    Series truth_line{"truth", residuals.times, clean, "#2ca02c", false, 1.2};
    Series fit_line{"Levenberg-Marquardt fit", residuals.times, fits[0], "#d62728", false, 1.2};
    Panel full{"Mini-MAST bay 18 (tip) displacement: record and maximum-likelihood fit",
               "time (s)",
               "displacement (ft)",
               {measured, truth_line, fit_line}};
    Panel zoom = full;
    zoom.title = "first 0.5 s";
    zoom.x_min = 0.0, zoom.x_max = 0.5;
    std::vector<double> res_t, res_y;
    for (int j = 0; j < samples; ++j)
      res_t.push_back(residuals.times[j]), res_y.push_back(residuals.measured[j] - fits[0][j]);
    Panel resid{"residual of the fit (measured - fit)",
                "time (s)",
                "ft",
                {{"residual", res_t, res_y, "#1f77b4", true}}};
    WriteSvg(svg_path, {full, zoom, resid});
    files_note = csv_path + ", " + svg_path;
  } catch (const std::exception& e) {
    err << "minimast_tmm: " << e.what() << '\n';
    return 2;
  }
  // 6. Report.
  auto hz = [](double w) { return w / (2.0 * M_PI); };
  if (format == "json") {
    nlohmann::json j;
    j["model"] = model.name;
    j["units"] = model.units;
    nlohmann::json fj = nlohmann::json::array();
    for (int i = 0; i < n; ++i) {
      nlohmann::json row{{"n", i + 1}, {"hz", hz(freq.omega[i])}, {"rad_s", freq.omega[i]}};
      if (i < 4) {
        row["fea_hz"] = kFea[i], row["era_hz"] = kEra[i], row["dpa_hz"] = kDpa[i];
        row["pdemod_hz"] = kPdemod[i];
      }
      fj.push_back(row);
    }
    j["frequencies"] = fj;
    nlohmann::json ej = nlohmann::json::array();
    for (const SolverRun& run : runs) {
      nlohmann::json pj = nlohmann::json::array();
      for (size_t k = 0; k < parameters.size(); ++k)
        pj.push_back({{"name", parameters[k].name},
                      {"truth", truth(k)},
                      {"start", parameters[k].initial},
                      {"estimate", run.estimate.x(k)},
                      {"std", run.estimate.standard_deviation(k)}});
      const optim::SolveReport& r = run.estimate.report;
      ej.push_back({{"solver", run.name},
                    {"parameters", pj},
                    {"iterations", r.iterations},
                    {"evaluations", r.residual_evaluations + r.jacobian_evaluations},
                    {"residual_evaluations", r.residual_evaluations},
                    {"jacobian_evaluations", r.jacobian_evaluations},
                    {"status", optim::ToString(r.status)},
                    {"message", r.message},
                    {"final_cost", r.final_cost},
                    {"seconds", r.seconds}});
    }
    j["estimation"] = ej;
    j["record"] = {{"samples", samples},
                   {"duration_s", duration},
                   {"rate_hz", rate},
                   {"noise_ft", noise},
                   {"files", files_note}};
    out << j.dump(2) << '\n';
    return all_converged ? 0 : 1;
  }
  out << fmt::format("minimast_tmm: {} [{}]\n\n", model.name, model.units);
  out << "Bending natural frequencies (Hz): this model (Wittrick-Williams, exact members) beside\n"
         "seed 000 Table 5.1 (FEA, ERA, DPA = the paper's estimate) and seed 001 Table 1 (PDEMOD a "
         "priori)\n";
  out << fmt::format("{:>3} {:>11} {:>10} {:>7} {:>7} {:>7} {:>9} {:>9}\n", "n", "holzer Hz",
                     "rad/s", "FEA", "ERA", "DPA", "PDEMOD", "vs PDEMOD");
  for (int i = 0; i < n; ++i) {
    if (i < 4)
      out << fmt::format(
          "{:>3} {:>11.5f} {:>10.4f} {:>7.2f} {:>7.2f} {:>7.2f} {:>9.4f} {:>+8.3f}%\n", i + 1,
          hz(freq.omega[i]), freq.omega[i], kFea[i], kEra[i], kDpa[i], kPdemod[i],
          100.0 * (hz(freq.omega[i]) / kPdemod[i] - 1.0));
    else
      out << fmt::format("{:>3} {:>11.5f} {:>10.4f}\n", i + 1, hz(freq.omega[i]), freq.omega[i]);
  }
  out << fmt::format(
      "\nSimulated record: tip (bay 18) displacement, {} samples over {} s, noise {} ft;\n"
      "truth a = 1.02 sqrt(EI/m), b = {} 1/s; start: a {:+.1f} %, b x1.6, A x0.7, B x0.5.\n",
      samples, duration, noise, truth(1), 100.0 * start_error);
  for (const SolverRun& run : runs) {
    const optim::SolveReport& r = run.estimate.report;
    out << fmt::format(
        "\n{}: {}, {} iterations, {} residual + {} Jacobian evaluations, cost {:.6g} -> {:.6g}, "
        "{:.3f} s\n",
        run.name, optim::ToString(r.status), r.iterations, r.residual_evaluations,
        r.jacobian_evaluations, r.initial_cost, r.final_cost, r.seconds);
    if (!r.message.empty()) out << "  " << r.message << '\n';
    out << fmt::format("  {:>4} {:>14} {:>14} {:>12} {:>14} {:>8}\n", "", "truth", "estimate",
                       "std", "start", "(e-t)/std");
    for (size_t k = 0; k < parameters.size(); ++k) {
      const double s = run.estimate.standard_deviation(k);
      out << fmt::format("  {:>4} {:>14.7g} {:>14.7g} {:>12.4g} {:>14.7g} {:>+8.2f}\n",
                         parameters[k].name, truth(k), run.estimate.x(k), s, parameters[k].initial,
                         (run.estimate.x(k) - truth(k)) / s);
    }
  }
  out << "\nEstimated frequencies a kappa_i / 2 pi (Hz), Levenberg-Marquardt vs truth:";
  for (int i = 0; i < n; ++i)
    out << fmt::format(" {:.5f}/{:.5f}", hz(runs[0].estimate.x(0) * kappa[i]),
                       hz(truth(0) * kappa[i]));
  out << "\nFiles: " << files_note << '\n';
  return all_converged ? 0 : 1;
}

}  // namespace holzer::studies
