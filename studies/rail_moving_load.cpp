#include "studies/rail_moving_load.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/foundation/dynamic_closed_forms.hpp"
#include "core/foundation/winkler_closed_forms.hpp"
#include "core/scalars.hpp"
#include "studies/command_line.hpp"
#include "studies/svg_plot.hpp"

namespace holzer::studies {

namespace {

/// Speed ratios v / v_cr of the table.
constexpr std::array<double, 19> kSpeedRatios = {0.0, 0.1,  0.2, 0.3,  0.4,  0.5, 0.6,
                                                 0.7, 0.8,  0.9, 0.95, 0.99, 1.0, 1.05,
                                                 1.1, 1.25, 1.5, 1.75, 2.0};
/// Damping ratios xi = c / (2 sqrt(k m)) of the table (0: undamped).
constexpr std::array<double, 5> kDampingRatios = {0.0, 0.05, 0.1, 0.2, 0.3};
/// Plot: speed ratio grid, and the deflection shapes at three speeds for xi = kShapeDamping.
constexpr int kCurvePoints = 100;
constexpr double kCurveMaxRatio = 2.0;
constexpr double kShapeDamping = 0.1;
constexpr std::array<double, 3> kShapeRatios = {0.5, 1.0, 1.5};
constexpr double kShapeHalfWidth = 6.0;  // m
constexpr int kShapeIntervals = 400;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Peak of the steady state for one speed ratio and damping ratio; NaN where no steady state
/// exists (undamped at or above v_cr).
struct Peak {
  double amplification = kNaN;
  double zeta = kNaN;  ///< where the peak lies, m (negative: behind the load)
};

Peak PeakAt(const WinklerBeam<double>& rail, double m, double P, double xi, double ratio) {
  if (xi == 0.0 && ratio >= 1.0) return {};
  const MovingLoadPeak p = MovingLoadDampedPeak(rail, m, xi, P, ratio * CriticalSpeed(rail, m));
  return {p.w / (P * WinklerBeta(rail) / (2.0 * rail.k)), p.zeta};
}

/// The exact gradient of the amplification at one speed ratio and damping ratio with respect
/// to (v, k, EI, m, xi), per unit of each (core/foundation/dynamic_closed_forms.hpp, eqs. (4),
/// (5), on Duals).
struct Sensitivity {
  double ratio = 0.0, xi = 0.0, amplification = 0.0;
  Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();  ///< d/dv, k, EI, m, xi
};

Sensitivity SensitivityAt(double EI, double k, double m, double xi, double ratio) {
  const int n = 5;
  const WinklerBeam<Dual> rail{MakeVariable(EI, n, 2), MakeVariable(k, n, 1)};
  const Dual md = MakeVariable(m, n, 3);
  const double v = ratio * CriticalSpeed(WinklerBeam<double>{EI, k}, m);
  const Dual a =
      MovingLoadDampedAmplificationAtSpeed(rail, md, MakeVariable(xi, n, 4), MakeVariable(v, n, 0));
  Sensitivity s;
  s.ratio = ratio;
  s.xi = xi;
  s.amplification = a.value();
  s.d = a.derivatives();
  return s;
}

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string Cell(double v, const char* spec = "{:10.4f}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : fmt::format("{:>10}", "-");
}

}  // namespace

int RunRailMovingLoad(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CommandLine app{
      "rail_moving_load: a constant load moving steadily along an infinite rail on a Winkler "
      "foundation: critical speed, dynamic amplification against speed for foundation damping "
      "ratios, deflection shapes in the moving frame"};
  std::string format = "table", output_dir = "rail_moving_load_out";
  double EI = 6.4e6, k = 4e7, m = 60.0, P = 1e5;
  app.Add("--ei", EI, "rail bending stiffness (N m^2)").Positive();
  app.Add("--k", k, "Winkler foundation modulus (N/m^2)").Positive();
  app.Add("--m", m, "rail mass per length (kg/m)").Positive();
  app.Add("--load", P, "wheel load (N), positive downwards").Positive();
  app.AddFormat(format);
  app.Add("--output-dir", output_dir, "folder for rail_moving_load.csv and rail_moving_load.svg");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  const WinklerBeam<double> rail{EI, k};
  const double v_cr = CriticalSpeed(rail, m), beta = WinklerBeta(rail);
  const double static_w = P * beta / (2.0 * k);
  // 1. The table.
  std::vector<std::vector<Peak>> table;
  bool ok = true;
  for (double ratio : kSpeedRatios) {
    std::vector<Peak> row;
    for (double xi : kDampingRatios) {
      row.push_back(PeakAt(rail, m, P, xi, ratio));
      const bool defined = !(xi == 0.0 && ratio >= 1.0);
      if (defined && !std::isfinite(row.back().amplification)) ok = false;
    }
    table.push_back(row);
  }
  if (!ok) err << "rail_moving_load: a steady state that should exist came out non-finite\n";
  // Exact sensitivities of the amplification at the shapes' damping ratio.
  std::vector<Sensitivity> sensitivities;
  for (double ratio : kShapeRatios)
    sensitivities.push_back(SensitivityAt(EI, k, m, kShapeDamping, ratio));
  // 2. Curves and shapes: CSV and SVG.
  std::string files_note;
  try {
    std::vector<double> ratios;
    for (int i = 0; i <= kCurvePoints; ++i) ratios.push_back(kCurveMaxRatio * i / kCurvePoints);
    std::vector<std::vector<double>> curves(kDampingRatios.size());
    for (std::size_t d = 0; d < kDampingRatios.size(); ++d)
      for (double r : ratios)
        curves[d].push_back(PeakAt(rail, m, P, kDampingRatios[d], r).amplification);
    std::filesystem::create_directories(output_dir);
    const std::string csv_path = output_dir + "/rail_moving_load.csv";
    const std::string svg_path = output_dir + "/rail_moving_load.svg";
    std::ofstream csv(csv_path);
    csv << "speed_ratio,speed_m_s";
    for (double xi : kDampingRatios) csv << fmt::format(",amplification_xi_{:g}", xi);
    csv << '\n';
    for (std::size_t i = 0; i < ratios.size(); ++i) {
      csv << fmt::format("{:.4f},{:.6g}", ratios[i], ratios[i] * v_cr);
      for (const auto& c : curves)
        csv << (std::isfinite(c[i]) ? fmt::format(",{:.12g}", c[i]) : ",");
      csv << '\n';
    }
    if (!csv) throw std::runtime_error("cannot write " + csv_path);
    const std::array<const char*, 5> colors = {"#000000", "#1f77b4", "#d62728", "#2ca02c",
                                               "#9467bd"};
    Panel amplification{fmt::format("dynamic amplification of the peak deflection (v_cr = {:.1f} "
                                    "m/s)",
                                    v_cr),
                        "v / v_cr",
                        "peak w / static peak w",
                        {}};
    for (std::size_t d = 0; d < kDampingRatios.size(); ++d) {
      Series s{fmt::format("xi = {:g}", kDampingRatios[d]), {}, {}, colors[d]};
      for (std::size_t i = 0; i < ratios.size(); ++i)
        if (std::isfinite(curves[d][i]) && curves[d][i] < 12.0) {
          s.x.push_back(ratios[i]);
          s.y.push_back(curves[d][i]);
        }
      amplification.series.push_back(s);
    }
    amplification.y_min = 0.0;
    amplification.y_max = 12.0;
    Panel shapes{fmt::format("steady-state deflection in the moving frame, xi = {:g} (load at "
                             "zeta = 0, moving to +zeta)",
                             kShapeDamping),
                 "zeta = x - v t (m)",
                 "deflection, positive downwards (mm)",
                 {}};
    for (std::size_t c = 0; c < kShapeRatios.size(); ++c) {
      const MovingLoadField f =
          MakeMovingLoadField(rail, m, kShapeDamping, P, kShapeRatios[c] * v_cr);
      Series s{fmt::format("v / v_cr = {:g}", kShapeRatios[c]), {}, {}, colors[c + 1]};
      for (int i = 0; i <= kShapeIntervals; ++i) {
        const double z = -kShapeHalfWidth + 2.0 * kShapeHalfWidth * i / kShapeIntervals;
        s.x.push_back(z);
        s.y.push_back(1e3 * f.At(z).w);
      }
      shapes.series.push_back(s);
    }
    WriteSvg(svg_path, {amplification, shapes});
    files_note = csv_path + ", " + svg_path;
  } catch (const std::exception& e) {
    err << "rail_moving_load: " << e.what() << '\n';
    return 2;
  }
  const char* note =
      "undamped (xi = 0): amplification 1 / sqrt(1 - (v/v_cr)^2) below v_cr; at v = v_cr no "
      "steady state (unbounded); above v_cr the undamped steady state is not unique (waves "
      "ahead and behind, no decay) and is not reported; with damping a decaying steady state "
      "exists at every speed (eq. (3) of dynamic_closed_forms.hpp)";
  if (format == "json") {
    nlohmann::json j;
    j["rail"] = {{"EI", EI}, {"k", k}, {"m", m}, {"load", P}, {"beta", beta}};
    j["critical_speed"] = {{"m_s", v_cr}, {"km_h", 3.6 * v_cr}};
    j["static_peak_w"] = static_w;
    j["damping_ratios"] = kDampingRatios;
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t i = 0; i < kSpeedRatios.size(); ++i) {
      nlohmann::json amp = nlohmann::json::array(), lag = nlohmann::json::array();
      for (const Peak& p : table[i]) {
        amp.push_back(Number(p.amplification));
        lag.push_back(Number(p.zeta));
      }
      const double r = kSpeedRatios[i];
      rows.push_back(
          {{"speed_ratio", r},
           {"speed_m_s", r * v_cr},
           {"undamped_closed_form", Number(r < 1.0 ? 1.0 / std::sqrt(1.0 - r * r) : kNaN)},
           {"amplification", amp},
           {"peak_zeta_m", lag}});
    }
    j["rows"] = rows;
    nlohmann::json sj = nlohmann::json::array();
    for (const Sensitivity& x : sensitivities)
      sj.push_back({{"speed_ratio", x.ratio},
                    {"xi", x.xi},
                    {"amplification", x.amplification},
                    {"d_v", x.d(0)},
                    {"d_k", x.d(1)},
                    {"d_EI", x.d(2)},
                    {"d_m", x.d(3)},
                    {"d_xi", x.d(4)}});
    j["sensitivities"] = sj;
    j["note"] = note;
    j["files"] = files_note;
    out << j.dump(2) << '\n';
    return ok ? 0 : 1;
  }
  out << fmt::format(
      "rail_moving_load: EI = {:g} N m^2, k = {:g} N/m^2, m = {:g} kg/m, P = {:g} N, beta = {:.6f} "
      "1/m\n",
      EI, k, m, P, beta);
  out << fmt::format(
      "critical speed v_cr = (4 k EI / m^2)^(1/4) = {:.4f} m/s ({:.1f} km/h); static peak "
      "deflection P beta / (2k) = {:.4f} mm\n\n",
      v_cr, 3.6 * v_cr, 1e3 * static_w);
  out << "dynamic amplification (peak steady-state deflection / static peak), damping ratio xi = "
         "c / (2 sqrt(k m)):\n";
  out << fmt::format("{:>7} {:>9} {:>10}", "v/v_cr", "v (m/s)", "1/sqrt(..)");
  for (double xi : kDampingRatios) out << fmt::format(" {:>10}", fmt::format("xi = {:g}", xi));
  out << fmt::format(" {:>12}\n", "lag xi=0.1 m");
  for (std::size_t i = 0; i < kSpeedRatios.size(); ++i) {
    const double r = kSpeedRatios[i];
    out << fmt::format("{:7.2f} {:9.2f} {}", r, r * v_cr,
                       Cell(r < 1.0 ? 1.0 / std::sqrt(1.0 - r * r) : kNaN));
    for (const Peak& p : table[i]) out << ' ' << Cell(p.amplification);
    out << fmt::format(" {:>12}\n", Cell(table[i][2].zeta, "{:12.4f}"));
  }
  out << fmt::format(
      "\nexact sensitivities of the amplification A at xi = {:g}, as elasticities (p / A) dA/dp "
      "(xi held fixed):\n",
      kShapeDamping);
  out << fmt::format("{:>7} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "v/v_cr", "A", "v", "k",
                     "EI", "m", "xi");
  for (const Sensitivity& x : sensitivities) {
    const double v = x.ratio * v_cr;
    out << fmt::format("{:7.2f} {:10.4f} {:10.4f} {:10.4f} {:10.4f} {:10.4f} {:10.4f}\n", x.ratio,
                       x.amplification, v * x.d(0) / x.amplification, k * x.d(1) / x.amplification,
                       EI * x.d(2) / x.amplification, m * x.d(3) / x.amplification,
                       x.xi * x.d(4) / x.amplification);
  }
  out << '\n' << note << ".\nfiles: " << files_note << '\n';
  return ok ? 0 : 1;
}

}  // namespace holzer::studies
