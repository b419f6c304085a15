#include "studies/rail_joint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/foundation/joined_rails.hpp"
#include "core/foundation/small_parameter.hpp"
#include "core/foundation/winkler_closed_forms.hpp"
#include "core/model.hpp"
#include "core/response.hpp"
#include "studies/command_line.hpp"
#include "studies/svg_plot.hpp"

namespace holzer::studies {

namespace {

/// Free length of the network model beyond the load and the joint, in units of 1/beta of each
/// rail: the free ends are e^-30 ~ 1e-13 away.
constexpr double kNetworkReach = 30.0;
/// Mass per length of the network members [kg/m]: required by the model, unused at omega = 0.
constexpr double kNetworkMass = 60.0;
/// Largest relative exact-vs-network difference before the study reports a failure (the
/// agreement itself is ~1e-10; this only catches a broken method).
constexpr double kAgreementFailure = 1e-6;
/// The three load positions of the study [m].
constexpr std::array<double, 3> kLoadPositions = {0.0, 1.0, -1.0};
/// Plot range and resolution along the rail [m].
constexpr double kPlotHalfWidth = 5.0;
constexpr int kPlotIntervals = 400;
/// Halvings of the step in the small-parameter table: |eps| = 0.5, 0.25, ..., 0.5 / 2^6.
constexpr int kHalvings = 7;

/// Deflection [m] (load direction) and bending moment [N m] (sagging) at one point.
struct PointValues {
  double w = 0.0;
  double M = 0.0;
};

/// One load case: exact joined-rails and network values at the joint and under the load.
struct CaseResult {
  double load_x = 0.0;
  PointValues joint, under_load;          ///< exact (seed 002 eqs. 27-38)
  PointValues net_joint, net_under_load;  ///< network model (core/response.hpp)
  double max_relative_difference = 0.0;
};

double RelativeDifference(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0.0 ? 0.0 : std::abs(a - b) / scale;
}

/// The network cross-check: free-free finite members on the Winkler foundation, rail 1 from
/// x = -L1 to the joint, rail 2 from the joint to x = +L2, a node at the joint and one at the
/// load, L_i = 30 / beta_i beyond the load. The load acts downwards, i.e. force -P in holzer's
/// +w-up convention; hence w (load direction) = -w_holzer and, since holzer's M = EI w_up'' =
/// -EI w_down'', M (sagging) = +M_holzer (checked against Hetenyi's M(0) = +P / (4 beta) with
/// equal rails in tests/studies/test_rail_joint.cpp).
struct NetworkSolution {
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  PointValues joint, under_load;
};

NetworkSolution SolveNetwork(double ei1, double ei2, double k, double P, double load_x) {
  const double b1 = WinklerBeta(WinklerBeam<double>{ei1, k});
  const double b2 = WinklerBeta(WinklerBeam<double>{ei2, k});
  const double left = kNetworkReach / b1 + std::max(0.0, -load_x);
  const double right = kNetworkReach / b2 + std::max(0.0, load_x);
  std::vector<std::pair<double, std::string>> nodes = {{-left, "left_end"}, {0.0, "joint"}};
  if (load_x != 0.0) nodes.push_back({load_x, "load"});
  nodes.push_back({right, "right_end"});
  std::sort(nodes.begin(), nodes.end());
  Model<double> model;
  model.name = "rail_joint_network";
  model.units = "SI (N, m, kg)";
  for (const auto& n : nodes) model.AddNode(n.second);
  std::vector<double> starts;  // x of each member's first end
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const double a = nodes[i].first, b = nodes[i + 1].first;
    const double ei = 0.5 * (a + b) < 0.0 ? ei1 : ei2;
    model.members.push_back({nodes[i].second + "-" + nodes[i + 1].second, static_cast<int>(i),
                             static_cast<int>(i + 1),
                             BeamProperties<double>{b - a, ei, kNetworkMass, k}});
    starts.push_back(a);
  }
  model.Validate();
  auto member_from = [&](double x) {
    return static_cast<int>(std::find(starts.begin(), starts.end(), x) - starts.begin());
  };
  const Response r = SolveResponse(model, {PointLoad{member_from(load_x), 0.0, -P, 0.0}});
  NetworkSolution s;
  s.status = r.status;
  s.message = r.message;
  if (r.status != ComputationStatus::kSuccess) return s;
  auto at = [&](double x) {
    const Vector4<double> z = r.StateAt(member_from(x), 0.0);
    return PointValues{-z(0), z(2)};
  };
  s.joint = at(0.0);
  s.under_load = at(load_x);
  return s;
}

PointValues Exact(const JoinedRailsSolution<double>& s, double x) {
  const RailResponse<double> r = JoinedRailsResponse(s, x);
  return PointValues{r.w, r.moment};
}

/// One row of the exact vs small-parameter table (values at the joint).
struct SmallParameterRow {
  double ratio = 0.0;  ///< EI2 / EI1
  double eps = 0.0;    ///< EI2 / EI1 - 1
  bool study = false;  ///< the study's own step
  bool halving = false;
  PointValues exact;
  std::array<double, 3> w_error{}, M_error{};  ///< relative errors of orders 0, 1, 2
  /// Observed orders of the order-1 and order-2 errors against the previous halving row
  /// (log2 of the error ratio); NaN when not a halving row or the first one.
  std::array<double, 2> w_order{}, M_order{};
};

/// The table for a load at load_x (0: at the joint; seed 002's method takes any load position),
/// errors of the joint values.
std::vector<SmallParameterRow> SmallParameterTable(double ei1, double ei2, double k, double P,
                                                   double load_x) {
  const WinklerBeam<double> base{ei1, k};
  const std::vector<WheelLoad<double>> loads = {{load_x, P}};
  const StepKind kind = StepKind::kBendingStiffness;
  const SmallParameterExpansion<double> at_joint = SmallParameterResponse(base, loads, kind, 0.0);
  const double study_eps = ei2 / ei1 - 1.0;
  const double sign = study_eps > 0.0 ? 1.0 : -1.0;
  std::vector<SmallParameterRow> rows;
  for (int n = 0; n < kHalvings; ++n) {
    SmallParameterRow row;
    row.eps = sign * 0.5 / std::pow(2.0, n);
    row.halving = true;
    rows.push_back(row);
  }
  auto same = [&](const SmallParameterRow& r) { return std::abs(r.eps - study_eps) < 1e-12; };
  auto found = std::find_if(rows.begin(), rows.end(), same);
  if (found != rows.end()) {
    found->study = true;
  } else {
    SmallParameterRow row;
    row.eps = study_eps;
    row.study = true;
    rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const SmallParameterRow& a, const SmallParameterRow& b) {
                     return std::abs(a.eps) > std::abs(b.eps);
                   });
  const SmallParameterRow* previous = nullptr;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (SmallParameterRow& row : rows) {
    row.ratio = 1.0 + row.eps;
    const JoinedRailsSolution<double> exact =
        SolveJoinedRails(SteppedRails(base, kind, row.eps), loads);
    row.exact = Exact(exact, 0.0);
    const SmallParameterErrors e =
        CompareSmallParameter(base, loads, kind, row.eps, {0.0}, {at_joint});
    for (int n = 0; n < 3; ++n) {
      row.w_error[n] = e.w[n] / std::abs(row.exact.w);
      row.M_error[n] = e.moment[n] / std::abs(row.exact.M);
    }
    row.w_order = {nan, nan};
    row.M_order = {nan, nan};
    if (!row.halving) continue;
    if (previous != nullptr) {
      for (int n = 0; n < 2; ++n) {
        row.w_order[n] = std::log2(previous->w_error[n + 1] / row.w_error[n + 1]);
        row.M_order[n] = std::log2(previous->M_error[n + 1] / row.M_error[n + 1]);
      }
    }
    previous = &row;
  }
  return rows;
}

nlohmann::json Json(const PointValues& p) { return {{"w", p.w}, {"M", p.M}}; }

/// NaN (no order) as JSON null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string Order(double v) { return std::isfinite(v) ? fmt::format("{:6.2f}", v) : "     -"; }

}  // namespace

int RunRailJoint(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CommandLine app{
      "rail_joint: seed 002's rail joint, a heavy rail (x < 0) joined at x = 0 to a lighter one "
      "(x > 0) on a Winkler foundation, wheel load at x = 0, +1 m, -1 m: exact joined solution "
      "beside a network model, the exact vs small-parameter table, plots along the rail"};
  std::string format = "table", output_dir = "rail_joint_out";
  double ei1 = 6.4e6, ei2 = 4.5e6, k = 4e7, P = 1e5;
  app.Add("--ei1", ei1, "bending stiffness of rail 1 on x < 0 (N m^2)").Positive();
  app.Add("--ei2", ei2, "bending stiffness of rail 2 on x > 0 (N m^2)").Positive();
  app.Add("--k", k, "Winkler foundation modulus of both rails (N/m^2)").Positive();
  app.Add("--load", P, "wheel load (N), positive downwards").Positive();
  app.AddFormat(format);
  app.Add("--output-dir", output_dir, "folder for rail_joint.csv and rail_joint.svg");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  const JoinedRails<double> rails{{ei1, k}, {ei2, k}};
  const double b1 = WinklerBeta(rails.rail1), b2 = WinklerBeta(rails.rail2);
  // 1. The three load cases: exact and network.
  std::vector<CaseResult> cases;
  std::vector<JoinedRailsSolution<double>> solutions;
  double worst = 0.0;
  for (double xp : kLoadPositions) {
    solutions.push_back(SolveJoinedRails(rails, {{xp, P}}));
    CaseResult c;
    c.load_x = xp;
    c.joint = Exact(solutions.back(), 0.0);
    c.under_load = Exact(solutions.back(), xp);
    NetworkSolution net;
    try {
      net = SolveNetwork(ei1, ei2, k, P, xp);
    } catch (const std::exception& e) {
      err << "rail_joint: network model: " << e.what() << '\n';
      return 1;
    }
    if (net.status != ComputationStatus::kSuccess) {
      err << "rail_joint: network model, load at " << xp << " m: " << ToString(net.status) << ": "
          << net.message << '\n';
      return 1;
    }
    c.net_joint = net.joint;
    c.net_under_load = net.under_load;
    for (const auto& [a, b] : {std::pair{c.joint, c.net_joint}, {c.under_load, c.net_under_load}})
      c.max_relative_difference = std::max(
          {c.max_relative_difference, RelativeDifference(a.w, b.w), RelativeDifference(a.M, b.M)});
    if (!std::isfinite(c.joint.w + c.joint.M + c.under_load.w + c.under_load.M + c.net_joint.w +
                       c.net_joint.M + c.net_under_load.w + c.net_under_load.M))
      c.max_relative_difference = std::numeric_limits<double>::infinity();
    worst = std::max(worst, c.max_relative_difference);
    cases.push_back(c);
  }
  // 2. Exact vs small parameter (rail 1 as the base rail, EI step), for each load position.
  std::vector<std::vector<SmallParameterRow>> tables;
  for (double xp : kLoadPositions) tables.push_back(SmallParameterTable(ei1, ei2, k, P, xp));
  const std::vector<SmallParameterRow>& table = tables.front();
  // 3. Curves along the rail (exact): CSV and SVG.
  std::string files_note;
  try {
    std::vector<double> xs;
    for (int i = 0; i <= kPlotIntervals; ++i)
      xs.push_back(-kPlotHalfWidth + 2.0 * kPlotHalfWidth * i / kPlotIntervals);
    std::vector<std::vector<double>> w(cases.size()), M(cases.size());
    for (std::size_t c = 0; c < cases.size(); ++c)
      for (double x : xs) {
        const PointValues p = Exact(solutions[c], x);
        w[c].push_back(p.w);
        M[c].push_back(p.M);
      }
    std::filesystem::create_directories(output_dir);
    const std::string csv_path = output_dir + "/rail_joint.csv";
    const std::string svg_path = output_dir + "/rail_joint.svg";
    std::ofstream csv(csv_path);
    csv << "x_m";
    for (const CaseResult& c : cases) csv << fmt::format(",w_m_load_at_{:+g}", c.load_x);
    for (const CaseResult& c : cases) csv << fmt::format(",M_Nm_load_at_{:+g}", c.load_x);
    csv << '\n';
    for (std::size_t i = 0; i < xs.size(); ++i) {
      csv << fmt::format("{:.6f}", xs[i]);
      for (const auto& v : w) csv << fmt::format(",{:.12g}", v[i]);
      for (const auto& v : M) csv << fmt::format(",{:.12g}", v[i]);
      csv << '\n';
    }
    if (!csv) throw std::runtime_error("cannot write " + csv_path);
    const std::array<const char*, 3> colors = {"#1f77b4", "#d62728", "#2ca02c"};
    Panel deflection{"rail deflection (exact joined rails; EI1 on x < 0, EI2 on x > 0)",
                     "x (m)",
                     "deflection, positive downwards (mm)",
                     {}};
    Panel moment{"bending moment (positive sagging)", "x (m)", "M (kN m)", {}};
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const std::string label = fmt::format("load at x = {:g} m", cases[c].load_x);
      std::vector<double> wmm, mk;
      for (double v : w[c]) wmm.push_back(1e3 * v);
      for (double v : M[c]) mk.push_back(1e-3 * v);
      deflection.series.push_back({label, xs, wmm, colors[c]});
      moment.series.push_back({label, xs, mk, colors[c]});
    }
    WriteSvg(svg_path, {deflection, moment});
    files_note = csv_path + ", " + svg_path;
  } catch (const std::exception& e) {
    err << "rail_joint: " << e.what() << '\n';
    return 2;
  }
  const bool ok = worst <= kAgreementFailure;
  if (!ok)
    err << fmt::format(
        "rail_joint: exact and network solutions differ by {:.3g} (relative), above {:g}\n", worst,
        kAgreementFailure);
  // 4. Report.
  if (format == "json") {
    nlohmann::json j;
    j["rails"] = {{"EI1", ei1}, {"EI2", ei2}, {"k", k}, {"load", P}, {"beta1", b1}, {"beta2", b2}};
    j["convention"] = "SI units; w positive in the load direction, M positive sagging";
    nlohmann::json cj = nlohmann::json::array();
    for (const CaseResult& c : cases)
      cj.push_back({{"load_x", c.load_x},
                    {"joint", Json(c.joint)},
                    {"under_load", Json(c.under_load)},
                    {"network",
                     {{"joint", Json(c.net_joint)},
                      {"under_load", Json(c.net_under_load)},
                      {"max_relative_difference", c.max_relative_difference}}}});
    j["cases"] = cj;
    auto rows_json = [&](const std::vector<SmallParameterRow>& rows) {
      nlohmann::json tj = nlohmann::json::array();
      for (const SmallParameterRow& r : rows)
        tj.push_back({{"ratio", r.ratio},
                      {"eps", r.eps},
                      {"study", r.study},
                      {"exact_joint", Json(r.exact)},
                      {"w_relative_error", r.w_error},
                      {"M_relative_error", r.M_error},
                      {"w_order", {Number(r.w_order[0]), Number(r.w_order[1])}},
                      {"M_order", {Number(r.M_order[0]), Number(r.M_order[1])}}});
      return tj;
    };
    j["small_parameter"] = {
        {"base", "rail 1 (EI1, k) with a step EI1 (1 + eps) on x > 0, load P at x = 0"},
        {"errors", "relative to the exact joint value; entries for orders 0, 1, 2"},
        {"orders", "observed orders of the order-1 and order-2 errors between halvings of eps"},
        {"rows", rows_json(table)}};
    nlohmann::json off = nlohmann::json::array();
    for (std::size_t c = 1; c < tables.size(); ++c)
      off.push_back({{"load_x", kLoadPositions[c]}, {"rows", rows_json(tables[c])}});
    j["small_parameter_off_joint"] = off;
    j["files"] = files_note;
    out << j.dump(2) << '\n';
    return ok ? 0 : 1;
  }
  out << fmt::format(
      "rail_joint: rail 1 (x < 0) EI1 = {:g} N m^2, rail 2 (x > 0) EI2 = {:g} N m^2, "
      "k = {:g} N/m^2,\n  beta1 = {:.6f} 1/m, beta2 = {:.6f} 1/m, wheel load P = {:g} N\n",
      ei1, ei2, k, b1, b2, P);
  out << "\nDeflection w (m, positive in the load direction) and bending moment M (N m, positive\n"
         "sagging): exact joined semi-infinite rails (seed 002 eqs. 27-38) beside the network\n"
         "model (finite Winkler members, free ends 30/beta beyond the load), relative "
         "difference\n";
  out << fmt::format("{:>7} {:>10} {:>16} {:>16} {:>9} {:>16} {:>16} {:>9}\n", "load x", "point",
                     "w exact", "w network", "rel diff", "M exact", "M network", "rel diff");
  for (const CaseResult& c : cases) {
    for (int p = 0; p < 2; ++p) {
      const PointValues& e = p == 0 ? c.joint : c.under_load;
      const PointValues& n = p == 0 ? c.net_joint : c.net_under_load;
      out << fmt::format(
          "{:>+7.2f} {:>10} {:>16.10e} {:>16.10e} {:>9.2e} {:>16.10e} {:>16.10e} "
          "{:>9.2e}\n",
          c.load_x, p == 0 ? "joint" : "under load", e.w, n.w, RelativeDifference(e.w, n.w), e.M,
          n.M, RelativeDifference(e.M, n.M));
    }
  }
  out << "\nExact vs small-parameter method (seed 002 eqs. 49-53; base rail 1, step EI1 (1 + eps)\n"
         "on x > 0): relative errors of the joint values for orders 0, 1, 2, and the observed\n"
         "order of the order-1 and order-2 errors between halvings of eps (expected 2 and 3),\n"
         "for the load at the joint and off it\n";
  for (std::size_t c = 0; c < tables.size(); ++c) {
    out << fmt::format("load at x = {:g} m\n", kLoadPositions[c]);
    out << fmt::format(
        "{:>9} {:>10} {:>10} {:>10} {:>10} {:>6} {:>6}  {:>10} {:>10} {:>10} {:>6} "
        "{:>6}\n",
        "EI2/EI1", "eps", "w err 0", "w err 1", "w err 2", "p1", "p2", "M err 0", "M err 1",
        "M err 2", "p1", "p2");
    for (const SmallParameterRow& r : tables[c])
      out << fmt::format(
          "{:>9.6f} {:>+10.6f} {:>10.3e} {:>10.3e} {:>10.3e} {} {}  {:>10.3e} "
          "{:>10.3e} {:>10.3e} {} {}{}\n",
          r.ratio, r.eps, r.w_error[0], r.w_error[1], r.w_error[2], Order(r.w_order[0]),
          Order(r.w_order[1]), r.M_error[0], r.M_error[1], r.M_error[2], Order(r.M_order[0]),
          Order(r.M_order[1]), r.study ? "  <- study" : "");
  }
  out << "\nFiles: " << files_note << '\n';
  return ok ? 0 : 1;
}

}  // namespace holzer::studies
