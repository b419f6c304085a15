// The transition_zone study: the track, the end check, a sweep over the transition length with
// Ipopt and NLopt from the same start, the design with a free length, CSV and SVG.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "studies/command_line.hpp"
#include "studies/svg_plot.hpp"
#include "studies/transition_zone.hpp"

namespace holzer::studies {

namespace {

/// Ipopt and NLopt must agree on the optimum objective to this (relative) for the study to
/// report success; the measured agreement is printed.
constexpr double kAgreementFailure = 1e-4;
/// Convergence test on the projected gradient of f / f(start) (optim/minimize.hpp).
constexpr double kProjectedGradient = 1e-5;
/// Refinement of the position grid for the reported maximum at each optimum.
constexpr double kRefinedSpacing = 0.02;

struct SolverRun {
  std::string solver;
  optim::Minimum minimum;
  TransitionEvaluation refined;  ///< at the optimum on the refined grid
};

struct SweepRow {
  double length = 0.0;
  double step_max = 0.0, linear_f = 0.0, linear_max = 0.0;
  std::vector<SolverRun> runs;
  double agreement = 0.0;     ///< |f_ipopt - f_nlopt| / f_ipopt
  double k_difference = 0.0;  ///< max_i |k_i ipopt - k_i nlopt| / k_stiff
};

TransitionDesign LinearGrading(const TransitionTrack& t, int n, double length) {
  TransitionDesign d;
  d.length = length;
  d.EI = t.EI;
  for (int i = 0; i < n; ++i) d.k.push_back(t.k_soft + (t.k_stiff - t.k_soft) * (i + 0.5) / n);
  return d;
}

TransitionEvaluation Refined(const TransitionTrack& track, const TransitionDesign& d) {
  TransitionTrack fine = track;
  fine.spacing = kRefinedSpacing;
  return EvaluateTransition(fine, d, TransitionVariables{},
                            PositionsPerSegment(fine, static_cast<int>(d.k.size()), d.length),
                            false);
}

/// Ipopt and NLopt from `start`; objective_scale > 0 fixes the scale of f (f of the linear
/// grading, so that a warm start keeps the tolerances' meaning), else f(start).
std::vector<SolverRun> Solve(const TransitionTrack& track, const TransitionDesign& start,
                             const TransitionVariables& variables, double objective_scale = 0.0) {
  const TransitionZoneProblem problem(track, start, variables, objective_scale);
  optim::MinimizeOptions options;
  // The gradient is accurate to ~1e-6 of f (rounding of the responses, see the test): tighter
  // Ipopt tolerances cannot be met. f is scaled to 1 at the start.
  options.tolerance = 1e-6;
  options.max_iterations = 200;
  options.projected_gradient_tolerance = kProjectedGradient;
  // Near the optimum the rounding of f defeats Ipopt's line search (at Lt = 30 m it spent 200
  // iterations and 4954 evaluations there, 205 s): stop at the first iterate that passes the
  // study's own convergence test instead.
  options.ipopt_stop_when_stationary = true;
  std::vector<SolverRun> runs;
  runs.push_back({"ipopt", optim::MinimizeIpopt(problem, options), {}});
  runs.push_back({"nlopt LD_SLSQP", optim::MinimizeNlopt(problem, options), {}});
  for (SolverRun& r : runs)
    if (r.minimum.x.size() == problem.NumParameters())
      r.refined = Refined(track, problem.Design(r.minimum.x));
  return runs;
}

nlohmann::json RunJson(const SolverRun& r, const TransitionVariables& v, int n) {
  nlohmann::json k = nlohmann::json::array();
  const Eigen::VectorXd& x = r.minimum.x;
  if (v.k)
    for (int i = 0; i < n && i < x.size(); ++i) k.push_back(x(i));
  nlohmann::json j = {{"solver", r.solver},
                      {"status", optim::ToString(r.minimum.report.status)},
                      {"message", r.minimum.report.message},
                      {"objective", r.minimum.f},
                      {"max_slope", r.refined.max_slope},
                      {"max_path_slope", 2.0 * r.refined.max_slope},
                      {"k", k},
                      {"iterations", r.minimum.report.iterations},
                      {"value_evaluations", r.minimum.report.residual_evaluations},
                      {"gradient_evaluations", r.minimum.report.jacobian_evaluations},
                      {"projected_gradient", r.minimum.projected_gradient},
                      {"seconds", r.minimum.report.seconds}};
  if (v.length && x.size() > 0) j["length"] = x(x.size() - 1);
  return j;
}

std::string KList(const Eigen::VectorXd& x, int n) {
  std::string s;
  for (int i = 0; i < n && i < x.size(); ++i) s += fmt::format(" {:5.3f}", x(i) / 1e8);
  return s;
}

}  // namespace

int RunTransitionZone(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CommandLine app{
      "transition_zone: a rail on a soft foundation meets a stiff one through a transition of n "
      "segments; the segments' moduli minimising the largest rail slope under the passing wheel "
      "(a smooth p-mean over load positions, exact gradients), by Ipopt and NLopt, swept over "
      "the transition length"};
  TransitionTrack track;
  int segments = 4;
  std::vector<double> lengths = {2, 5, 10, 20, 30};
  std::string format = "table", output_dir = "transition_zone_out";
  bool free_length = true;
  app.Add("--k-soft", track.k_soft, "foundation modulus before the transition (N/m^2)").Positive();
  app.Add("--k-stiff", track.k_stiff, "foundation modulus after the transition (N/m^2)").Positive();
  app.Add("--ei", track.EI, "rail bending stiffness (N m^2)").Positive();
  app.Add("--load", track.load, "wheel load (N), downwards").Positive();
  app.Add("--segments", segments, "number of transition segments n").InRange(1, 15);
  app.Add("--lengths", lengths, "transition lengths of the sweep (m)").Delimiter(',').Positive();
  app.Add("--spacing", track.spacing, "largest spacing of the load positions (m)").Positive();
  app.Add("--exponent", track.exponent, "p of the p-mean of theta^(2p)").InRange(1, 64);
  app.AddFlag("!--no-free-length", free_length, "skip the design with the length free");
  app.AddFormat(format);
  app.Add("--output-dir", output_dir, "folder for transition_zone.csv and .svg");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  const double b1 = TrackBeta(track.k_soft, track.EI), b2 = TrackBeta(track.k_stiff, track.EI);
  const double w1 = track.load * b1 / (2 * track.k_soft),
               w2 = track.load * b2 / (2 * track.k_stiff);
  TransitionVariables k_only;
  k_only.k_lower = std::min(track.k_soft, track.k_stiff);
  k_only.k_upper = std::max(track.k_soft, track.k_stiff);
  std::vector<SweepRow> rows;
  double end_effect = 0.0;
  std::vector<SolverRun> free_runs;
  TransitionVariables free_vars = k_only;
  free_vars.length = true;
  free_vars.length_lower = *std::min_element(lengths.begin(), lengths.end());
  free_vars.length_upper = *std::max_element(lengths.begin(), lengths.end());
  bool ok = true;
  try {
    // Sections long enough: the objective with free ends 1.5 x farther away.
    const TransitionDesign probe = LinearGrading(track, segments, lengths.front());
    const int per = PositionsPerSegment(track, segments, probe.length);
    TransitionTrack longer = track;
    longer.reach *= 1.5;
    const double f0 = EvaluateTransition(track, probe, k_only, per, false).objective;
    const double f1 = EvaluateTransition(longer, probe, k_only, per, false).objective;
    end_effect = std::abs(f1 - f0) / f0;
    // Each length starts from the optimum of the previous one (a warm start: the optimal
    // moduli change little with Lt), the first from the linear grading.
    std::vector<double> warm;
    for (double length : lengths) {
      SweepRow row;
      row.length = length;
      const TransitionDesign start = LinearGrading(track, segments, length);
      TransitionDesign step = start;
      std::fill(step.k.begin(), step.k.end(), track.k_soft);
      row.step_max = Refined(track, step).max_slope;
      const TransitionEvaluation linear = EvaluateTransition(
          track, start, k_only, PositionsPerSegment(track, segments, length), false);
      row.linear_f = linear.objective;
      row.linear_max = Refined(track, start).max_slope;
      TransitionDesign warm_start = start;
      if (!warm.empty()) warm_start.k = warm;
      row.runs = Solve(track, warm_start, k_only, linear.objective);
      const optim::Minimum& a = row.runs[0].minimum;
      const optim::Minimum& b = row.runs[1].minimum;
      row.agreement = std::abs(a.f - b.f) / a.f;
      for (int i = 0; i < segments && a.x.size() == segments && b.x.size() == segments; ++i)
        row.k_difference = std::max(row.k_difference, std::abs(a.x(i) - b.x(i)) / track.k_stiff);
      ok = ok && a.report.Converged() && b.report.Converged() && row.agreement <= kAgreementFailure;
      if (a.report.Converged() && a.x.size() == segments)
        warm.assign(a.x.data(), a.x.data() + segments);
      rows.push_back(row);
    }
    if (free_length) {
      // From the middle length with the moduli of the sweep's optimum nearest to it (a warm
      // start), f scaled by the linear grading there as before.
      const double middle = 0.5 * (free_vars.length_lower + free_vars.length_upper);
      const TransitionDesign linear = LinearGrading(track, segments, middle);
      TransitionDesign start = linear;
      double nearest = INFINITY;
      for (const SweepRow& r : rows) {
        const optim::Minimum& a = r.runs[0].minimum;
        if (a.report.Converged() && a.x.size() == segments &&
            std::abs(r.length - middle) < nearest) {
          nearest = std::abs(r.length - middle);
          start.k.assign(a.x.data(), a.x.data() + segments);
        }
      }
      free_runs = Solve(track, start, free_vars,
                        TransitionZoneProblem(track, linear, free_vars).ObjectiveScale());
      for (const SolverRun& r : free_runs) ok = ok && r.minimum.report.Converged();
    }
  } catch (const std::invalid_argument& e) {
    err << "transition_zone: " << e.what() << '\n';
    return 2;
  }
  // CSV and SVG.
  std::string files_note;
  try {
    std::filesystem::create_directories(output_dir);
    const std::string csv_path = output_dir + "/transition_zone.csv";
    const std::string svg_path = output_dir + "/transition_zone.svg";
    std::ofstream csv(csv_path);
    csv << "length_m,step_max_slope,linear_max_slope,ipopt_objective,nlopt_objective,"
           "ipopt_max_slope,nlopt_max_slope";
    for (int i = 1; i <= segments; ++i) csv << ",k" << i << "_N_m2";
    csv << '\n';
    for (const SweepRow& r : rows) {
      csv << fmt::format("{:g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", r.length,
                         r.step_max, r.linear_max, r.runs[0].minimum.f, r.runs[1].minimum.f,
                         r.runs[0].refined.max_slope, r.runs[1].refined.max_slope);
      for (int i = 0; i < segments; ++i) csv << fmt::format(",{:.10g}", r.runs[0].minimum.x(i));
      csv << '\n';
    }
    if (!csv) throw std::runtime_error("cannot write " + csv_path);
    Panel sweep{"largest rail slope under the wheel against transition length",
                "transition length Lt (m)",
                "max |theta| under the wheel (mrad)",
                {}};
    std::vector<double> x, step, linear, ipopt, nlopt;
    for (const SweepRow& r : rows) {
      x.push_back(r.length);
      step.push_back(1e3 * r.step_max);
      linear.push_back(1e3 * r.linear_max);
      ipopt.push_back(1e3 * r.runs[0].refined.max_slope);
      nlopt.push_back(1e3 * r.runs[1].refined.max_slope);
    }
    sweep.series.push_back({"no transition (step at Lt)", x, step, "#7f7f7f"});
    sweep.series.push_back({"linear grading of k", x, linear, "#2ca02c"});
    sweep.series.push_back({"optimum (Ipopt)", x, ipopt, "#1f77b4"});
    sweep.series.push_back({"optimum (NLopt SLSQP)", x, nlopt, "#d62728", true});
    std::vector<Panel> panels = {sweep};
    // The wheel path and slope at the middle length of the sweep.
    const SweepRow& mid = rows[rows.size() / 2];
    Panel path{fmt::format("rail slope under the wheel, Lt = {:g} m", mid.length),
               "s (m)",
               "theta under the wheel (mrad)",
               {}};
    TransitionDesign abrupt = LinearGrading(track, segments, mid.length);
    std::fill(abrupt.k.begin(), abrupt.k.end(), track.k_soft);
    const TransitionZoneProblem mid_problem(track, abrupt, k_only);
    const std::array<std::pair<const char*, TransitionDesign>, 3> designs = {
        std::pair{"no transition", abrupt},
        std::pair{"linear grading", LinearGrading(track, segments, mid.length)},
        std::pair{"optimum", mid_problem.Design(mid.runs[0].minimum.x)}};
    const std::array<const char*, 3> colors = {"#7f7f7f", "#2ca02c", "#1f77b4"};
    for (std::size_t i = 0; i < designs.size(); ++i) {
      const TransitionEvaluation e = Refined(track, designs[i].second);
      std::vector<double> th;
      for (double t : e.theta) th.push_back(1e3 * t);
      path.series.push_back({designs[i].first, e.s, th, colors[i]});
    }
    panels.push_back(path);
    WriteSvg(svg_path, panels);
    files_note = csv_path + ", " + svg_path;
  } catch (const std::exception& e) {
    err << "transition_zone: " << e.what() << '\n';
    return 2;
  }
  if (format == "json") {
    nlohmann::json j;
    j["track"] = {{"EI", track.EI},
                  {"k_soft", track.k_soft},
                  {"k_stiff", track.k_stiff},
                  {"load", track.load},
                  {"beta_soft", b1},
                  {"beta_stiff", b2},
                  {"w_soft", w1},
                  {"w_stiff", w2},
                  {"segments", segments},
                  {"spacing", track.spacing},
                  {"exponent", track.exponent}};
    j["end_effect"] = end_effect;
    j["convention"] =
        "SI; w positive downwards, theta = dw/dx under the wheel; path slope = 2 theta";
    nlohmann::json sj = nlohmann::json::array();
    for (const SweepRow& r : rows) {
      nlohmann::json runs = nlohmann::json::array();
      for (const SolverRun& run : r.runs) runs.push_back(RunJson(run, k_only, segments));
      sj.push_back({{"length", r.length},
                    {"step_max_slope", r.step_max},
                    {"linear_objective", r.linear_f},
                    {"linear_max_slope", r.linear_max},
                    {"runs", runs},
                    {"objective_agreement", r.agreement},
                    {"k_difference", r.k_difference}});
    }
    j["sweep"] = sj;
    if (free_length) {
      nlohmann::json fj = nlohmann::json::array();
      for (const SolverRun& run : free_runs) fj.push_back(RunJson(run, free_vars, segments));
      j["free_length"] = {{"length_bounds", {free_vars.length_lower, free_vars.length_upper}},
                          {"runs", fj}};
    }
    j["files"] = files_note;
    out << j.dump(2) << '\n';
    return ok ? 0 : 1;
  }
  out << fmt::format(
      "transition_zone: rail EI = {:g} N m^2 on k_soft = {:g} N/m^2 (beta {:.4f} 1/m, w under\n"
      "  the wheel {:.4f} mm) meeting k_stiff = {:g} N/m^2 (beta {:.4f} 1/m, w {:.4f} mm) through\n"
      "  {} equal segments of moduli k_i in [{:g}, {:g}]; wheel load {:g} N\n",
      track.EI, track.k_soft, b1, 1e3 * w1, track.k_stiff, b2, 1e3 * w2, segments, k_only.k_lower,
      k_only.k_upper, track.load);
  out << fmt::format(
      "Objective: p-mean (p = {}) of theta under the wheel over load positions {:g} m apart;\n"
      "  max |theta| on a {:g} m grid beside it (wheel path slope = 2 theta). Free ends {:g}/beta\n"
      "  beyond the last position: 1.5x longer sections change the objective by {:.1e}.\n",
      track.exponent, track.spacing, kRefinedSpacing, track.reach, end_effect);
  out << fmt::format("\n{:>6} {:>10} {:>10} {:>11} {:>11} {:>11} {:>9} {:>9} {:>6} {:>6}  {}\n",
                     "Lt m", "step", "linear", "Ipopt f", "NLopt f", "opt max", "f agree",
                     "k agree", "it I", "ev N", "k_i optimum (1e8 N/m^2, Ipopt)");
  out << fmt::format("{:>6} {:>10} {:>10} {:>11} {:>11} {:>11}\n", "", "max mrad", "max mrad",
                     "mrad", "mrad", "mrad");
  for (const SweepRow& r : rows) {
    const optim::Minimum& a = r.runs[0].minimum;
    const optim::Minimum& b = r.runs[1].minimum;
    out << fmt::format(
        "{:>6g} {:>10.5f} {:>10.5f} {:>11.7f} {:>11.7f} {:>11.6f} {:>9.1e} {:>9.1e} {:>6} {:>6} "
        "{}{}\n",
        r.length, 1e3 * r.step_max, 1e3 * r.linear_max, 1e3 * a.f, 1e3 * b.f,
        1e3 * r.runs[0].refined.max_slope, r.agreement, r.k_difference, a.report.iterations,
        b.report.iterations, KList(a.x, segments),
        a.report.Converged() && b.report.Converged() ? "" : "  (not converged)");
  }
  if (free_length) {
    out << fmt::format("\nLength free in [{:g}, {:g}] m with the moduli:\n", free_vars.length_lower,
                       free_vars.length_upper);
    for (const SolverRun& r : free_runs) {
      const Eigen::VectorXd& x = r.minimum.x;
      out << fmt::format("  {:<15} Lt = {:7.4f} m, f = {:.7f} mrad, max {:.6f} mrad, k_i{}; {}\n",
                         r.solver, x.size() > 0 ? x(x.size() - 1) : NAN, 1e3 * r.minimum.f,
                         1e3 * r.refined.max_slope, KList(x, segments), r.minimum.report.Summary());
    }
  }
  out << "\nFiles: " << files_note << '\n';
  if (!ok) err << "transition_zone: a solve did not converge or Ipopt and NLopt disagree\n";
  return ok ? 0 : 1;
}

}  // namespace holzer::studies
