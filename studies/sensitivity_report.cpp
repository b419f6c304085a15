#include "studies/sensitivity_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "studies/network_vtk.hpp"
#include "studies/xml_text.hpp"

namespace holzer {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
/// The six rigid motions of the effective masses (NetworkParticipationFactors' order).
constexpr const char* kMotions[6] = {"x", "y", "z", "rx", "ry", "rz"};
using Json = nlohmann::json;

Json Number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::string Cell(double x, const char* format = "{:.6g}") {
  return std::isfinite(x) ? fmt::format(fmt::runtime(format), x) : std::string();
}

/// A diverging colour for v in [-1, 1]: blue (negative), white (0), red (positive).
std::string Diverging(double v) {
  if (!std::isfinite(v)) return "#dddddd";
  v = std::clamp(v, -1.0, 1.0);
  const int a = static_cast<int>(std::lround(255.0 * (1.0 - std::abs(v))));
  return v >= 0.0 ? fmt::format("#ff{:02x}{:02x}", a, a) : fmt::format("#{:02x}{:02x}ff", a, a);
}

/// A grey level for v in [0, 1]: white (0) to black (1).
std::string Grey(double v) {
  if (!std::isfinite(v)) return "#ffdddd";
  const int a = static_cast<int>(std::lround(255.0 * (1.0 - std::clamp(v, 0.0, 1.0))));
  return fmt::format("#{:02x}{:02x}{:02x}", a, a, a);
}

/// The parameters that have an elasticity for some mode (value not 0).
std::vector<int> RatedParameters(const FrequencySensitivities& s) {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(s.names.size()); ++j)
    if (s.values(j) != 0.0) out.push_back(j);
  return out;
}

/// A heat map of a matrix (rows x columns) with labels; colour(v) per cell.
template <class Colour>
std::string HeatMap(const Eigen::MatrixXd& m, const std::vector<std::string>& rows,
                    const std::vector<std::string>& columns, Colour colour, const char* title) {
  const int cell = 14, left = 150, top = 120;
  const int w = left + cell * static_cast<int>(columns.size()) + 10;
  const int h = top + cell * static_cast<int>(rows.size()) + 10;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"{}\" font-size=\"10\" font-family=\"sans-serif\">\n",
      w, h, title);
  for (size_t c = 0; c < columns.size(); ++c)
    svg +=
        fmt::format("<text transform=\"translate({},{}) rotate(-60)\">{}</text>\n",
                    left + cell * static_cast<int>(c) + cell / 2, top - 4, EscapeXml(columns[c]));
  for (size_t r = 0; r < rows.size(); ++r) {
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", left - 4,
                       top + cell * static_cast<int>(r) + cell - 3, EscapeXml(rows[r]));
    for (size_t c = 0; c < columns.size(); ++c)
      svg += fmt::format(
          "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"><title>{} / {}: "
          "{}</title></rect>\n",
          left + cell * static_cast<int>(c), top + cell * static_cast<int>(r), cell, cell,
          colour(m(r, c)), EscapeXml(rows[r]), EscapeXml(columns[c]), Cell(m(r, c), "{:.4g}"));
  }
  return svg + "</svg>\n";
}

/// Horizontal bars of the largest |elasticities| of one mode.
std::string Tornado(const FrequencySensitivities& s, int mode, int bars) {
  const std::vector<int>& rank = s.rank[mode];
  const int n = std::min(bars, static_cast<int>(rank.size()));
  const int row = 16, left = 110, width = 220, h = row * std::max(n, 1) + 24;
  double top = 0.0;
  for (int k = 0; k < n; ++k) top = std::max(top, std::abs(s.elasticity(mode, rank[k])));
  if (!(top > 0.0)) top = 1.0;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"tornado of mode {}\" font-size=\"10\" font-family=\"sans-serif\">\n",
      left + width + 60, h, mode + 1);
  const int axis = left + width / 2;
  svg += fmt::format("<line x1=\"{0}\" y1=\"4\" x2=\"{0}\" y2=\"{1}\" stroke=\"#444\"/>\n", axis,
                     h - 18);
  for (int k = 0; k < n; ++k) {
    const int j = rank[k];
    const double e = s.elasticity(mode, j);
    const int len = static_cast<int>(std::lround(std::abs(e) / top * (width / 2 - 4)));
    const int x = e >= 0.0 ? axis : axis - len;
    svg += fmt::format(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text><rect x=\"{}\" y=\"{}\" "
        "width=\"{}\" height=\"{}\" fill=\"{}\"><title>{}: {:.4g}</title></rect><text x=\"{}\" "
        "y=\"{}\">{:+.3f}</text>\n",
        left - 4, 8 + row * k + 9, EscapeXml(s.names[j]), x, 8 + row * k, std::max(len, 1), row - 4,
        e >= 0.0 ? "#d62728" : "#1f77b4", EscapeXml(s.names[j]), e, left + width + 4,
        8 + row * k + 9, e);
  }
  svg += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">elasticity (p / f) df/dp, "
      "|max| {:.3g}</text>\n",
      axis, h - 4, top);
  return svg + "</svg>\n";
}

/// An oblique projection of the network: each member drawn through its samples
/// (SampleMembers), undeformed (grey) and displaced by the mode's translations there from the
/// member's exact field (scaled to 8 % of the extent), so that a member's own bending shows.
std::string ModeDrawing(const Network<double>& net, const NetworkMode& mode, int index) {
  const int size = 180;
  const auto project = [](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(p.x() - 0.5 * p.y(), -(p.z() + 0.35 * p.y()));
  };
  const MemberSamples samples = SampleMembers(net);
  const Eigen::MatrixXd u = NetworkModeAtPoints(net, mode, samples.points);
  const size_t n = samples.positions.size();
  Eigen::Vector3d lo = samples.positions[0], hi = lo;
  for (const Eigen::Vector3d& x : samples.positions) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  const double umax = u.leftCols(3).cwiseAbs().maxCoeff();
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double a = umax > 0.0 ? 0.08 * extent / umax : 0.0;
  std::vector<Eigen::Vector2d> base(n), moved(n);
  Eigen::Vector2d plo(1e300, 1e300), phi(-1e300, -1e300);
  for (size_t i = 0; i < n; ++i) {
    base[i] = project(samples.positions[i]);
    moved[i] = project(samples.positions[i] + a * u.row(i).head<3>().transpose());
    plo = plo.cwiseMin(base[i]).cwiseMin(moved[i]);
    phi = phi.cwiseMax(base[i]).cwiseMax(moved[i]);
  }
  const double scale = (size - 10) / std::max((phi - plo).maxCoeff(), 1e-300);
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{0}\" role=\"img\" "
      "aria-label=\"mode {1}\">\n",
      size, index + 1);
  const int k = samples.per_member;
  for (const auto* points : {&base, &moved}) {
    const bool deformed = points == &moved;
    for (size_t m = 0; m < net.members.size(); ++m) {
      std::string line;
      for (int i = 0; i < k; ++i) {
        const Eigen::Vector2d p = (scale * ((*points)[m * k + i] - plo)).array() + 5.0;
        line += fmt::format("{}{:.1f},{:.1f}", i ? " " : "", p.x(), p.y());
      }
      svg +=
          fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"/>\n",
                      line, deformed ? "#d62728" : "#bbbbbb", deformed ? 1.2 : 0.8);
    }
  }
  return svg + "</svg>\n";
}

/// The test-correlation section: the pairs with their frequency errors and the changes of the
/// most influential parameters that would close them alone, COMAC, the MAC of test against
/// model and the cross-orthogonality.
void WriteTestCorrelationHtml(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  const ModeCorrelation& c = r.correlation;
  const int nt = static_cast<int>(r.test.hz.size());
  out << "<h2>Test correlation</h2>\n<p>" << nt << " measured modes at " << r.test.sensors.size()
      << " sensors (" << EscapeXml(r.test.source)
      << "), each paired with the model mode of largest MAC (each model mode once). Beside each "
         "frequency error, the parameters that move that frequency most, with the relative "
         "change of each that would close the error alone (error / elasticity).</p>\n";
  for (const std::string& note : r.test.notes) out << "<p>" << EscapeXml(note) << "</p>\n";
  const bool damped = !r.test.damping.empty();
  out << "<table><tr><th>test</th><th>Hz</th>" << (damped ? "<th>&zeta; %</th>" : "")
      << "<th>model</th><th>Hz</th><th>error %</th><th>MAC</th><th>XOR</th><th "
         "class=\"l\">would close it alone</th></tr>\n";
  int paired = 0;
  for (int i = 0; i < nt; ++i) {
    const int j = c.pair[i];
    if (j < 0) {
      out << fmt::format(
          "<tr><td>{}</td><td>{:.6g}</td>{}<td colspan=\"6\" class=\"l\">no model "
          "mode left to pair</td></tr>\n",
          i + 1, r.test.hz[i],
          damped ? "<td>" + Cell(100.0 * r.test.damping[i], "{:.3g}") + "</td>" : "");
      continue;
    }
    const double model_hz = s.modes.modes[j].omega / kTwoPi;
    const double error = model_hz / r.test.hz[i] - 1.0;
    std::string fixes;
    for (size_t k = 0; k < std::min<size_t>(3, s.rank[j].size()); ++k) {
      const int p = s.rank[j][k];
      fixes +=
          fmt::format("{} {:+.2f} %; ", EscapeXml(s.names[p]), -100.0 * error / s.elasticity(j, p));
    }
    const double xor_diag = c.cross_orthogonality.size() > 0
                                ? c.cross_orthogonality(paired, paired)
                                : std::numeric_limits<double>::quiet_NaN();
    ++paired;
    out << fmt::format(
        "<tr><td>{}</td><td>{:.6g}</td>{}<td>{}</td><td>{:.6g}</td><td>{:+.3f}</td><td>{:.4f}</td>"
        "<td>{}</td><td class=\"l\">{}</td></tr>\n",
        i + 1, r.test.hz[i],
        damped ? "<td>" + Cell(100.0 * r.test.damping[i], "{:.3g}") + "</td>" : "", j + 1, model_hz,
        100.0 * error, c.mac(i, j), Cell(xor_diag, "{:.4f}"), fixes);
  }
  out << "</table>\n<h3>COMAC per sensor</h3>\n<table><tr><th class=\"l\">sensor</th>"
         "<th>COMAC</th></tr>\n";
  for (size_t k = 0; k < r.test.sensors.size(); ++k)
    out << fmt::format("<tr><td class=\"l\">{}</td><td>{:.4f}</td></tr>\n",
                       EscapeXml(r.test.sensors[k]), c.comac(k));
  out << "</table>\n";
  std::vector<std::string> test_rows, model_columns;
  for (int i = 0; i < nt; ++i)
    test_rows.push_back(fmt::format("test {} ({:.4g} Hz)", i + 1, r.test.hz[i]));
  for (size_t j = 0; j < s.modes.modes.size(); ++j)
    model_columns.push_back(fmt::format("{} ({:.4g} Hz)", j + 1, s.modes.modes[j].omega / kTwoPi));
  out << "<h3>MAC of the measured against the model modes</h3>\n";
  out << HeatMap(
      c.mac, test_rows, model_columns, [](double v) { return Grey(v); }, "test MAC");
  if (c.cross_orthogonality.size() > 0) {
    out << "<h3>Cross-orthogonality of the pairs (SEREP mass at the sensors)</h3>\n";
    std::vector<std::string> pair_rows;
    for (int i = 0; i < nt; ++i)
      if (c.pair[i] >= 0) pair_rows.push_back(fmt::format("{} / {}", i + 1, c.pair[i] + 1));
    out << HeatMap(
        Eigen::MatrixXd(c.cross_orthogonality.cwiseAbs()), pair_rows, pair_rows,
        [](double v) { return Grey(v); }, "cross-orthogonality");
  } else {
    out << "<p>No cross-orthogonality: fewer sensors than pairs (the mass condensed to the "
           "sensors is not defined).</p>\n";
  }
}

/// "NAME +0.500; ..." of the three entries (value, parameter) largest in magnitude, escaped
/// for HTML, each value in `format`.
std::string LargestThree(std::vector<std::pair<double, int>> e,
                         const std::vector<std::string>& names, const char* format = "{:+.3f}") {
  std::sort(e.begin(), e.end(),
            [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
  std::string top;
  for (size_t k = 0; k < std::min<size_t>(3, e.size()); ++k)
    top +=
        EscapeXml(names[e[k].second]) + " " + fmt::format(fmt::runtime(format), e[k].first) + "; ";
  return top;
}

/// A damped model's complex roots: per root its frequency, damping ratio and the three largest
/// normalised sensitivities of the damping ratio (p / zeta) d zeta / dp.
void WriteDampedRootsHtml(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  out << "<h2>Damped roots</h2>\n<p>The model is damped (" << EscapeXml(r.damping)
      << "): the sections above are its undamped counterpart's. Its complex roots s = &sigma; + "
         "i&omega; with Im s &ge; 0 below the highest frequency reported, every one certified "
         "by the argument principle (count "
      << r.damped.count << ", found " << r.damped.found << ", both half-planes"
      << (r.damped.status == ComputationStatus::kSuccess ? "" : ": " + EscapeXml(r.damped.message))
      << "), with the three largest elasticities of the damping ratio (p / &zeta;) "
         "d&zeta;/dp (none for a repeated or defective root).</p>\n"
      << "<table><tr><th>n</th><th>Hz</th><th>&zeta;</th><th>mult</th><th class=\"l\">kind</th>"
         "<th>precision</th><th class=\"l\">largest &zeta; elasticities</th></tr>\n";
  for (size_t i = 0; i < r.damped.roots.size(); ++i) {
    const DampedRoot& q = r.damped.roots[i];
    std::vector<std::pair<double, int>> e;
    for (size_t j = 0; j < s.names.size(); ++j) {
      const double d = r.d_zeta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      if (std::isfinite(d) && s.values(j) != 0.0 && q.zeta != 0.0)
        e.emplace_back(s.values(j) / q.zeta * d, static_cast<int>(j));
    }
    const std::string top = LargestThree(e, s.names);
    out << fmt::format(
        "<tr><td>{}</td><td>{:.8g}</td><td>{:.5g}</td><td>{}</td><td class=\"l\">{}</td>"
        "<td>{:.1e}</td><td class=\"l\">{}</td></tr>\n",
        i + 1, q.hz, q.zeta, q.multiplicity, EscapeXml(q.kind.empty() ? "-" : q.kind), q.precision,
        top);
  }
  out << "</table>\n";
}

/// True when mode i shows in channel c: a residue above 1e-10 of the channel's largest (the
/// others are zero but for rounding: modes that the input or output does not see).
bool Excited(const TransferPeaks& t, size_t c, size_t i) {
  double largest = 0.0;
  for (Eigen::Index k = 0; k < t.residue.cols(); ++k)
    if (std::isfinite(t.residue(c, k))) largest = std::max(largest, std::abs(t.residue(c, k)));
  return std::isfinite(t.residue(c, i)) && std::abs(t.residue(c, i)) > 1e-10 * largest;
}

/// The transfer-function peaks: per channel and mode the residue, the single-mode peak at the
/// stated modal damping and its frequency, the driving point's generalised mass, the peak's
/// three largest elasticities and the worst disagreement of the residue's finite differences
/// (in elasticity units, p / r).
void WriteTransferHtml(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  const TransferPeaks& t = r.transfers;
  out << fmt::format(
      "<h2>Transfer-function peaks</h2>\n<p>Receptances at unit generalised masses: per mode its "
      "residue r = &phi;(out) &phi;(in) (exact), the peak it gives alone at modal damping "
      "&zeta; = {:.3g}, |r| / (2 &zeta; &radic;(1 - &zeta;&sup2;) &omega;&sup2;) at &omega; "
      "&radic;(1 - 2 &zeta;&sup2;) (other modes neglected), the generalised mass of the mode "
      "normalised to 1 at the input, the peak's three largest elasticities (p / A) dA/dp "
      "(&zeta; held) and the worst disagreement of the residue's finite differences in units of "
      "p / r. A repeated root shows its group's residue (the subspace's) without "
      "derivatives; modes the channel does not see (residue below 1e-10 of its largest) are "
      "left out.</p>\n",
      t.zeta);
  for (size_t c = 0; c < r.transfer_labels.size(); ++c) {
    out << "<h3>" << EscapeXml(r.transfer_labels[c]) << "</h3>\n"
        << "<table><tr><th>mode</th><th>Hz</th><th>residue</th><th>peak</th><th>at Hz</th>"
           "<th>generalised mass</th><th class=\"l\">largest peak elasticities</th><th>worst "
           "check</th></tr>\n";
    for (size_t i = 0; i < s.modes.modes.size(); ++i) {
      const double res = t.residue(c, i);
      if (!Excited(t, c, i)) continue;
      std::vector<std::pair<double, int>> e;
      double worst = std::numeric_limits<double>::quiet_NaN();
      for (size_t j = 0; j < s.names.size(); ++j) {
        if (std::isfinite(t.peak_elasticity[c](i, j)))
          e.emplace_back(t.peak_elasticity[c](i, j), static_cast<int>(j));
        const double fd = t.fd_d_residue[c](i, j);
        if (std::isfinite(fd) && res != 0.0) {
          const double gap = std::abs((t.d_residue[c](i, j) - fd) * s.values(j) / res);
          worst = std::isfinite(worst) ? std::max(worst, gap) : gap;
        }
      }
      const std::string top = LargestThree(e, s.names);
      out << fmt::format(
          "<tr><td>{}</td><td>{:.8g}</td><td>{:.6g}</td><td>{:.6g}</td><td>{:.6g}</td><td>{}</td>"
          "<td class=\"l\">{}</td><td>{}</td></tr>\n",
          i + 1, s.modes.modes[i].omega / kTwoPi, res, t.peak(c, i), t.peak_hz(c, i),
          Cell(t.driving_mass(c, i), "{:.6g}"), top, Cell(worst, "{:.1e}"));
    }
    out << "</table>\n";
  }
}

}  // namespace

SensitivityReportOptions MiniMastReportOptions(const Network<double>& net, double fmax_hz,
                                               double sigma) {
  SensitivityReportOptions options;
  options.request.max_omega = kTwoPi * fmax_hz;
  options.sensitivity.sigma = sigma;
  options.source = "built-in MiniMastNetwork() (= studies/models/minimast.yaml)";
  options.sensitivity.shape_points = {NodeMemberPoint(net, net.FindNode("bay18"))};
  options.shape_labels = {"bay18"};
  options.transfers = {TransferChannel{0, 0, 0, 0}, TransferChannel{0, 5, 0, 5}};
  options.transfer_labels = {"bay18.ux -> bay18.ux", "bay18.rz -> bay18.rz"};
  return options;
}

SensitivityReport BuildSensitivityReport(const LoadedModel& model,
                                         const SensitivityReportOptions& options) {
  SensitivityReport report;
  report.model = model.name();
  report.units = model.units();
  report.source = options.source;
  report.shape_labels = options.shape_labels;
  report.network = model.network();
  // A damped model: the modes are its undamped counterpart's, its complex roots beside them.
  report.damping = FirstDamping(report.network);
  const Network<double> damped = report.network;
  if (!report.damping.empty()) report.network = WithoutDamping(report.network);
  const std::vector<std::string> all = model.ParameterNames();
  ParameterSet p;
  p.names = options.wrt.empty() ? all : MatchParameters(all, options.wrt);
  p.values.resize(static_cast<Eigen::Index>(p.names.size()));
  for (size_t j = 0; j < p.names.size(); ++j) p.values(j) = model.Parameter(p.names[j]);
  p.seed = model.Seeder();
  p.variant = [&model](const std::string& name, double value) {
    LoadedModel m = model;
    m.Parameter(name) = value;
    m.Validate();
    return WithoutDamping(m.network());
  };
  report.s = NetworkFrequencySensitivities(report.network, options.request, p, options.sensitivity);
  report.identifiability = FrequencyFisherInformation(report.s, options.sensitivity.sigma);
  if (!report.damping.empty()) {
    double top = options.request.max_omega;
    for (const NetworkMode& m : report.s.modes.modes) top = std::max(top, m.omega);
    report.damped = DampedNetworkRoots(damped, DefaultDampedRegion(1.05 * top));
    const Eigen::MatrixXcd ds = DampedRootDerivatives(damped, report.damped, p.names);
    report.d_zeta =
        Eigen::MatrixXd::Constant(ds.rows(), ds.cols(), std::numeric_limits<double>::quiet_NaN());
    for (Eigen::Index i = 0; i < ds.rows(); ++i)
      for (Eigen::Index j = 0; j < ds.cols(); ++j)
        report.d_zeta(i, j) = DampingRatioRate(report.damped.roots[i].s, ds(i, j));
  }
  if (options.compare) {
    const Network<double>& other = *options.compare;
    report.compare_model = other.name;
    report.compare_modes = ComputeNetworkModes(other, options.request);
    std::vector<int> here, there;  // the nodes both have, by name
    for (size_t n = 0; n < report.network.nodes.size(); ++n) {
      const int j = other.FindNode(report.network.nodes[n].name);
      if (j >= 0) here.push_back(static_cast<int>(n)), there.push_back(j);
    }
    report.common_nodes = static_cast<int>(here.size());
    if (here.empty())
      throw std::invalid_argument("model '" + other.name + "' has no node of model '" +
                                  report.model + "' (nodes are compared by name)");
    const double length = NetworkExtent(report.network);
    const auto& a = report.s.modes.modes;
    const auto& b = report.compare_modes.modes;
    report.compare_mac.resize(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i)
      for (size_t j = 0; j < b.size(); ++j)
        report.compare_mac(i, j) =
            Mac(MacVector(a[i], length, here), MacVector(b[j], length, there));
  }
  if (!options.deflections.empty()) {
    report.deflection_labels = options.deflection_labels;
    report.statics = NetworkResponseDerivatives(report.network, 0.0, options.static_loads,
                                                options.deflections, p.names, p.seed);
    const int no = static_cast<int>(options.deflections.size());
    const int np = static_cast<int>(p.names.size());
    report.fd_statics = Eigen::MatrixXd::Constant(no, np, std::numeric_limits<double>::quiet_NaN());
    const auto at = [&](int j, double value) {
      return NetworkResponseDerivatives(p.variant(p.names[j], value), 0.0, options.static_loads,
                                        options.deflections, {})
          .values;
    };
    for (int j = 0; j < np; ++j) {
      const double h = report.s.fd_step(j);
      if (!std::isfinite(h)) continue;
      try {
        const double v = p.values(j);
        report.fd_statics.col(j) = FivePointDifference<Eigen::VectorXd>(
            at(j, v + h), at(j, v - h), at(j, v + 2.0 * h), at(j, v - 2.0 * h), h);
      } catch (const std::invalid_argument&) {
        // outside the parameter's range: no difference
      }
    }
  }
  if (!options.transfers.empty()) {
    report.transfers = ModalTransferPeaks(report.s, options.transfers, options.transfer_zeta);
    report.transfer_labels = options.transfer_labels;
  }
  if (options.test) {
    report.test = *options.test;
    MatchTestNodes(report.network, &report.test);
    report.correlation = CorrelateModes(report.network, report.s.modes.modes, report.test.sensors,
                                        report.test.shapes);
    report.has_test = true;
  }
  try {
    report.rigid_mass = NetworkRigidMasses(report.network);
    for (const NetworkMode& mode : report.s.modes.modes) {
      const Eigen::Matrix<double, 6, 1> gamma = NetworkParticipationFactors(report.network, mode);
      report.participation.push_back(gamma);
      report.effective_mass.push_back(gamma.cwiseProduct(gamma));
    }
  } catch (const std::invalid_argument& e) {
    report.participation.clear();
    report.effective_mass.clear();
    report.effective_mass_note = e.what();
  }
  for (Eigen::Index i = 0; i < report.s.fd_agreement.rows(); ++i)
    for (Eigen::Index j = 0; j < report.s.fd_agreement.cols(); ++j)
      if (std::isfinite(report.s.fd_agreement(i, j))) {
        ++report.compared;
        report.worst_agreement = std::max(report.worst_agreement, report.s.fd_agreement(i, j));
      }
  return report;
}

void WriteSensitivityJson(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  Json doc;
  doc["model"] = r.model;
  doc["units"] = r.units;
  doc["source"] = r.source;
  doc["status"] = ToString(s.modes.status);
  if (!s.modes.message.empty()) doc["message"] = s.modes.message;
  Json parameters = Json::array();
  for (size_t j = 0; j < s.names.size(); ++j)
    parameters.push_back(
        {{"name", s.names[j]}, {"value", s.values(j)}, {"fd_step", Number(s.fd_step(j))}});
  doc["parameters"] = parameters;
  Json modes = Json::array();
  for (size_t i = 0; i < s.modes.modes.size(); ++i) {
    const NetworkMode& m = s.modes.modes[i];
    Json d = Json::object(), e = Json::object(), fd = Json::object(), agree = Json::object();
    for (size_t j = 0; j < s.names.size(); ++j) {
      d[s.names[j]] = Number(s.d_omega(i, j) / kTwoPi);
      e[s.names[j]] = Number(s.elasticity(i, j));
      fd[s.names[j]] = Number(s.fd_d_omega(i, j) / kTwoPi);
      agree[s.names[j]] = Number(s.fd_agreement(i, j));
    }
    Json rank = Json::array();
    for (int j : s.rank[i]) rank.push_back(s.names[j]);
    Json shape = Json::array();
    if (!s.shapes.empty()) {
      const NetworkModePointGradients& g = s.shapes[i];
      for (size_t k = 0; k < r.shape_labels.size(); ++k)
        for (int q = 0; q < 6; ++q) {
          Json entry = {{"at", r.shape_labels[k]},
                        {"dof", kNodeDofNames[q]},
                        {"value", Number(g.values(k, q))}};
          if (g.status == ComputationStatus::kSuccess) {
            Json d = Json::object(), fd = Json::object();
            for (size_t j = 0; j < s.names.size(); ++j) {
              d[s.names[j]] = Number(g.d_values[k](q, j));
              fd[s.names[j]] = Number(s.fd_shapes[i](6 * k + q, j));
            }
            entry["d"] = d;
            entry["fd"] = fd;
          } else {
            entry["note"] = g.message;
          }
          shape.push_back(entry);
        }
    }
    modes.push_back({{"n", i + 1},
                     {"hz", m.omega / kTwoPi},
                     {"kind", ToString(m.kind)},
                     {"multiplicity", m.multiplicity},
                     {"precision", s.modes.frequencies.relative_precision[i]},
                     {"directional", static_cast<bool>(s.directional[i])},
                     {"d_hz", d},
                     {"elasticity", e},
                     {"rank", rank},
                     {"fd_d_hz", fd},
                     {"fd_agreement", agree},
                     {"shape", shape}});
  }
  doc["modes"] = modes;
  Json mac = Json::array();
  for (Eigen::Index i = 0; i < s.mac.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < s.mac.cols(); ++j) row.push_back(Number(s.mac(i, j)));
    mac.push_back(row);
  }
  doc["mac"] = mac;
  if (!r.effective_mass.empty()) {
    Json masses = Json::array(), factors = Json::array();
    for (size_t i = 0; i < r.effective_mass.size(); ++i) {
      Json one = Json::object(), gamma = Json::object();
      for (int k = 0; k < 6; ++k)
        one[kMotions[k]] = r.effective_mass[i](k), gamma[kMotions[k]] = r.participation[i](k);
      masses.push_back(one);
      factors.push_back(gamma);
    }
    Json total = Json::object();
    for (int k = 0; k < 6; ++k) total[kMotions[k]] = r.rigid_mass(k);
    doc["effective_mass"] = {{"per_mode", masses},
                             {"participation", factors},
                             {"rigid", total},
                             {"about", {0.0, 0.0, 0.0}}};
  } else {
    doc["effective_mass"] = {{"note", r.effective_mass_note}};
  }
  if (r.has_test) {
    const ModeCorrelation& c = r.correlation;
    Json pairs = Json::array();
    for (size_t i = 0; i < r.test.hz.size(); ++i) {
      const int j = c.pair[i];
      Json p = {{"measured", i + 1}, {"measured_hz", r.test.hz[i]}};
      if (!r.test.damping.empty()) p["measured_damping"] = Number(r.test.damping[i]);
      if (j >= 0) {
        const double model_hz = s.modes.modes[j].omega / kTwoPi;
        p["model"] = j + 1;
        p["model_hz"] = model_hz;
        p["error_percent"] = 100.0 * (model_hz / r.test.hz[i] - 1.0);
        p["mac"] = c.mac(i, j);
      }
      pairs.push_back(p);
    }
    Json comac = Json::object();
    for (size_t k = 0; k < r.test.sensors.size(); ++k) comac[r.test.sensors[k]] = c.comac(k);
    doc["test"] = {
        {"source", r.test.source}, {"notes", r.test.notes}, {"pairs", pairs}, {"comac", comac}};
    if (c.cross_orthogonality.size() > 0) {
      Json xor_rows = Json::array();
      for (Eigen::Index a = 0; a < c.cross_orthogonality.rows(); ++a) {
        Json row = Json::array();
        for (Eigen::Index b = 0; b < c.cross_orthogonality.cols(); ++b)
          row.push_back(c.cross_orthogonality(a, b));
        xor_rows.push_back(row);
      }
      doc["test"]["cross_orthogonality"] = xor_rows;
    }
  }
  if (!r.compare_model.empty()) {
    Json hz = Json::array(), mac = Json::array();
    for (const NetworkMode& m : r.compare_modes.modes) hz.push_back(m.omega / kTwoPi);
    for (Eigen::Index i = 0; i < r.compare_mac.rows(); ++i) {
      Json row = Json::array();
      for (Eigen::Index j = 0; j < r.compare_mac.cols(); ++j) row.push_back(r.compare_mac(i, j));
      mac.push_back(row);
    }
    doc["compare"] = {
        {"model", r.compare_model}, {"hz", hz}, {"common_nodes", r.common_nodes}, {"mac", mac}};
  }
  if (!r.deflection_labels.empty()) {
    Json statics = Json::array();
    for (size_t o = 0; o < r.deflection_labels.size(); ++o) {
      const double y = r.statics.values(o);
      Json d = Json::object(), fd = Json::object(), e = Json::object();
      for (size_t j = 0; j < s.names.size(); ++j) {
        d[s.names[j]] = Number(r.statics.d_values(o, j));
        fd[s.names[j]] = Number(r.fd_statics(o, j));
        e[s.names[j]] =
            Number(y != 0.0 && s.values(j) != 0.0 ? s.values(j) / y * r.statics.d_values(o, j)
                                                  : std::numeric_limits<double>::quiet_NaN());
      }
      statics.push_back(
          {{"at", r.deflection_labels[o]}, {"value", y}, {"d", d}, {"fd", fd}, {"elasticity", e}});
    }
    doc["static"] = {{"status", ToString(r.statics.status)}, {"outputs", statics}};
  }
  if (!r.transfer_labels.empty()) {
    const TransferPeaks& t = r.transfers;
    Json channels = Json::array();
    for (size_t c = 0; c < r.transfer_labels.size(); ++c) {
      Json peaks = Json::array();
      for (size_t i = 0; i < s.modes.modes.size(); ++i) {
        if (!Excited(t, c, i)) continue;
        Json d = Json::object(), fd = Json::object(), e = Json::object(), dm = Json::object();
        for (size_t j = 0; j < s.names.size(); ++j) {
          d[s.names[j]] = Number(t.d_residue[c](i, j));
          fd[s.names[j]] = Number(t.fd_d_residue[c](i, j));
          e[s.names[j]] = Number(t.peak_elasticity[c](i, j));
          dm[s.names[j]] = Number(t.d_driving_mass[c](i, j));
        }
        peaks.push_back({{"mode", i + 1},
                         {"residue", t.residue(c, i)},
                         {"peak", t.peak(c, i)},
                         {"peak_hz", t.peak_hz(c, i)},
                         {"generalised_mass", Number(t.driving_mass(c, i))},
                         {"d_residue", d},
                         {"fd_d_residue", fd},
                         {"peak_elasticity", e},
                         {"d_generalised_mass", dm}});
      }
      channels.push_back({{"channel", r.transfer_labels[c]}, {"peaks", peaks}});
    }
    doc["transfers"] = {{"zeta", t.zeta}, {"channels", channels}};
  }
  if (!r.damping.empty()) {
    Json roots = Json::array();
    for (size_t i = 0; i < r.damped.roots.size(); ++i) {
      const DampedRoot& q = r.damped.roots[i];
      Json dz = Json::object(), e = Json::object();
      for (size_t j = 0; j < s.names.size(); ++j) {
        const double d = r.d_zeta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        dz[s.names[j]] = Number(d);
        e[s.names[j]] =
            Number(q.zeta != 0.0 && s.values(j) != 0.0 ? s.values(j) / q.zeta * d : std::nan(""));
      }
      roots.push_back({{"re", q.s.real()},
                       {"im", q.s.imag()},
                       {"hz", q.hz},
                       {"zeta", q.zeta},
                       {"multiplicity", q.multiplicity},
                       {"kind", q.kind},
                       {"defective", q.defective},
                       {"precision", q.precision},
                       {"d_zeta", dz},
                       {"zeta_elasticity", e}});
    }
    doc["damped"] = {{"damping", r.damping},
                     {"status", ToString(r.damped.status)},
                     {"count", r.damped.count},
                     {"found", r.damped.found},
                     {"roots", roots}};
  }
  doc["finite_differences"] = {{"compared", r.compared},
                               {"worst_agreement", r.worst_agreement},
                               {"solves", s.fd_solves},
                               {"parameters", s.fd_parameters}};
  const FrequencyIdentifiability& f = r.identifiability;
  Json std_dev = Json::object();
  for (size_t c = 0; c < f.parameters.size(); ++c)
    std_dev[s.names[f.parameters[c]]] = Number(f.relative_std(c));
  Json singular = Json::array();
  for (Eigen::Index k = 0; k < f.singular_values.size(); ++k)
    singular.push_back(f.singular_values(k));
  doc["identifiability"] = {{"sigma", f.sigma},
                            {"modes", f.modes.size()},
                            {"parameters", f.parameters.size()},
                            {"rank", f.rank},
                            {"condition", Number(f.condition)},
                            {"singular_values", singular},
                            {"relative_std", std_dev}};
  Json correlation = Json::array();
  for (Eigen::Index a = 0; a < f.correlation.rows(); ++a) {
    Json row = Json::array();
    for (Eigen::Index b = 0; b < f.correlation.cols(); ++b)
      row.push_back(Number(f.correlation(a, b)));
    correlation.push_back(row);
  }
  Json order = Json::array();
  for (int c : f.parameters) order.push_back(s.names[c]);
  doc["identifiability"]["correlation"] = correlation;
  doc["identifiability"]["correlation_order"] = order;
  out << doc.dump(2) << "\n";
}

void WriteSensitivityCsv(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  out << "mode,hz,kind,multiplicity,directional,parameter,value,d_hz,elasticity,rank,fd_d_hz,"
         "fd_step,agreement\n";
  for (size_t i = 0; i < s.modes.modes.size(); ++i) {
    const NetworkMode& m = s.modes.modes[i];
    std::vector<int> rank_of(s.names.size(), 0);
    for (size_t k = 0; k < s.rank[i].size(); ++k) rank_of[s.rank[i][k]] = static_cast<int>(k) + 1;
    for (size_t j = 0; j < s.names.size(); ++j)
      out << fmt::format("{},{:.12g},{},{},{},{},{:.12g},{},{},{},{},{},{}\n", i + 1,
                         m.omega / kTwoPi, ToString(m.kind), m.multiplicity,
                         s.directional[i] ? "yes" : "no", s.names[j], s.values(j),
                         Cell(s.d_omega(i, j) / kTwoPi, "{:.10g}"), Cell(s.elasticity(i, j)),
                         rank_of[j] > 0 ? std::to_string(rank_of[j]) : std::string(),
                         Cell(s.fd_d_omega(i, j) / kTwoPi, "{:.10g}"), Cell(s.fd_step(j)),
                         Cell(s.fd_agreement(i, j), "{:.2e}"));
  }
}

void WriteTransferCsv(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  const TransferPeaks& t = r.transfers;
  out << "channel,mode,hz,residue,peak,peak_hz,generalised_mass,parameter,d_residue,"
         "fd_d_residue,peak_elasticity,d_generalised_mass\n";
  for (size_t c = 0; c < r.transfer_labels.size(); ++c)
    for (size_t i = 0; i < s.modes.modes.size(); ++i) {
      if (!Excited(t, c, i)) continue;
      for (size_t j = 0; j < s.names.size(); ++j)
        out << fmt::format(
            "{},{},{:.12g},{:.12g},{:.12g},{:.12g},{},{},{},{},{},{}\n", r.transfer_labels[c],
            i + 1, s.modes.modes[i].omega / kTwoPi, t.residue(c, i), t.peak(c, i), t.peak_hz(c, i),
            Cell(t.driving_mass(c, i), "{:.12g}"), s.names[j],
            Cell(t.d_residue[c](i, j), "{:.10g}"), Cell(t.fd_d_residue[c](i, j), "{:.10g}"),
            Cell(t.peak_elasticity[c](i, j)), Cell(t.d_driving_mass[c](i, j), "{:.10g}"));
    }
}

void WriteSensitivityTable(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  out << fmt::format("model {} ({}): {} modes, {} parameters\n", r.model,
                     r.units.empty() ? "units not declared" : r.units, s.modes.modes.size(),
                     s.names.size());
  if (!r.damping.empty())
    out << "damped (" << r.damping
        << "): the modes below are its undamped counterpart's; its complex roots follow them\n";
  out << fmt::format("{:>4}  {:>14}  {:<10}  largest elasticities (p / f) df/dp\n", "n", "Hz",
                     "kind");
  for (size_t i = 0; i < s.modes.modes.size(); ++i) {
    const NetworkMode& m = s.modes.modes[i];
    std::string top;
    for (size_t k = 0; k < std::min<size_t>(5, s.rank[i].size()); ++k)
      top += fmt::format("  {} {:+.3f}", s.names[s.rank[i][k]], s.elasticity(i, s.rank[i][k]));
    out << fmt::format("{:>4}  {:>14.8g}  {:<10}{}{}\n", i + 1, m.omega / kTwoPi, ToString(m.kind),
                       s.directional[i] ? " *" : "", top);
  }
  const FrequencyIdentifiability& f = r.identifiability;
  out << fmt::format(
      "finite differences: {} parameters differenced, {} entries compared, worst |exact - "
      "difference| {:.1e} (elasticity units), {} re-solves\n",
      s.fd_parameters, r.compared, r.worst_agreement, s.fd_solves);
  out << fmt::format(
      "frequency test (sigma {:.3g} relative): Fisher information of {} modes in {} parameters, "
      "rank {}, condition {:.3g}\n",
      f.sigma, f.modes.size(), f.parameters.size(), f.rank, f.condition);
  if (!r.damping.empty()) {
    out << fmt::format("damped roots (count {}, found {}): n, Hz, zeta, multiplicity, kind\n",
                       r.damped.count, r.damped.found);
    for (size_t i = 0; i < r.damped.roots.size(); ++i) {
      const DampedRoot& q = r.damped.roots[i];
      out << fmt::format("{:>4}  {:>14.8g}  {:>10.5g}  {:>2}  {}\n", i + 1, q.hz, q.zeta,
                         q.multiplicity, q.kind.empty() ? "-" : q.kind);
    }
  }
  for (size_t c = 0; c < r.transfer_labels.size(); ++c) {
    const TransferPeaks& t = r.transfers;
    out << fmt::format("receptance {} (zeta {:.3g}): mode, residue, single-mode peak at Hz\n",
                       r.transfer_labels[c], t.zeta);
    for (size_t i = 0; i < s.modes.modes.size(); ++i)
      if (Excited(t, c, i))
        out << fmt::format("{:>4}  {:>14.6e}  {:>14.6e}  {:>12.6g}\n", i + 1, t.residue(c, i),
                           t.peak(c, i), t.peak_hz(c, i));
  }
  if (std::find(s.directional.begin(), s.directional.end(), true) != s.directional.end())
    out << "*: a repeated root: its entries are directional derivatives (the rates of the\n"
           "branches a change of that parameter alone splits off, ascending).\n";
}

void WriteSensitivityHtml(const SensitivityReport& r, std::ostream& out) {
  const FrequencySensitivities& s = r.s;
  const FrequencyIdentifiability& f = r.identifiability;
  const int nm = static_cast<int>(s.modes.modes.size());
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<title>holzer sensitivity report: " << EscapeXml(r.model) << "</title>\n"
      << "<style>body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em}"
         "table{border-collapse:collapse;font-size:12px}td,th{border:1px solid #ccc;padding:2px "
         "6px;text-align:right}th{background:#f4f4f4}.l{text-align:left}.figs{display:flex;"
         "flex-wrap:wrap;gap:8px}.fig{border:1px solid #ddd;padding:4px;font-size:12px;"
         "width:555px;display:flex;flex-wrap:wrap;align-items:flex-start}.fig b{width:100%}"
         "</style>\n</head>\n<body>\n";
  out << "<h1>Sensitivity of the natural frequencies of " << EscapeXml(r.model) << "</h1>\n";
  out << "<p>Units: " << EscapeXml(r.units.empty() ? "not declared" : r.units)
      << (r.source.empty() ? "" : ". Model file: " + EscapeXml(r.source)) << ". " << nm
      << " modes, " << s.names.size() << " parameters. Status: " << ToString(s.modes.status)
      << ". Exact derivatives by implicit differentiation at each root; elasticity e = (p / f) "
         "df/dp (a 1 % change of p moves f by e %). Beside each, a five-point finite difference of "
         "re-solved frequencies: "
      << s.fd_parameters << " parameters differenced (those with a value"
      << (s.fd_parameters < static_cast<int>(RatedParameters(s).size())
              ? ", a sample: the largest elasticities"
              : "")
      << "), " << r.compared << " entries compared, worst |exact - difference| "
      << fmt::format("{:.1e}", r.worst_agreement) << " in elasticity units.</p>\n";
  // Modes.
  out << "<h2>Modes</h2>\n<table><tr><th>n</th><th>Hz</th><th class=\"l\">kind</th>"
         "<th>multiplicity</th><th>precision</th><th class=\"l\">largest elasticities</th></tr>\n";
  for (int i = 0; i < nm; ++i) {
    const NetworkMode& m = s.modes.modes[i];
    std::string top;
    for (size_t k = 0; k < std::min<size_t>(4, s.rank[i].size()); ++k)
      top += fmt::format("{} {:+.3f}; ", EscapeXml(s.names[s.rank[i][k]]),
                         s.elasticity(i, s.rank[i][k]));
    out << fmt::format(
        "<tr><td>{}</td><td>{:.8g}</td><td class=\"l\">{}</td><td>{}{}</td><td>{:.1e}</td>"
        "<td class=\"l\">{}</td></tr>\n",
        i + 1, m.omega / kTwoPi, ToString(m.kind), m.multiplicity,
        s.directional[i] ? " (directional)" : "", s.modes.frequencies.relative_precision[i], top);
  }
  out << "</table>\n";
  if (std::find(s.directional.begin(), s.directional.end(), true) != s.directional.end())
    out << "<p>A repeated root has no derivative of its own: its modes carry the directional "
           "derivatives, the rates at which the branches split off when that parameter alone "
           "changes (ascending); a finite difference of sorted roots does not measure them.</p>\n";
  // Heat map of the elasticities.
  const std::vector<int> rated = RatedParameters(s);
  std::vector<std::string> rows, columns;
  for (int i = 0; i < nm; ++i)
    rows.push_back(fmt::format("{} ({:.4g} Hz)", i + 1, s.modes.modes[i].omega / kTwoPi));
  Eigen::MatrixXd E(nm, rated.size());
  double emax = 0.0;
  for (size_t c = 0; c < rated.size(); ++c) {
    columns.push_back(s.names[rated[c]]);
    for (int i = 0; i < nm; ++i) {
      E(i, c) = s.elasticity(i, rated[c]);
      if (std::isfinite(E(i, c))) emax = std::max(emax, std::abs(E(i, c)));
    }
  }
  if (!(emax > 0.0)) emax = 1.0;
  out << "<h2>Elasticities: modes against parameters</h2>\n<p>Red positive, blue negative, "
         "full colour at |e| = "
      << fmt::format("{:.3g}", emax) << "; grey: not defined (p = 0 or a rigid mode).</p>\n";
  out << HeatMap(
      E, rows, columns, [emax](double v) { return Diverging(v / emax); }, "elasticities");
  // Tornado charts and mode drawings.
  out << "<h2>Each mode: shape and its largest elasticities</h2>\n<div class=\"figs\">\n";
  for (int i = 0; i < nm; ++i) {
    out << fmt::format("<div class=\"fig\"><b>mode {}: {:.6g} Hz, {}</b>\n", i + 1,
                       s.modes.modes[i].omega / kTwoPi, ToString(s.modes.modes[i].kind));
    out << ModeDrawing(r.network, s.modes.modes[i], i);
    if (s.rank[i].empty())
      out << "<p>No elasticity: a rigid mode (0 Hz) or no parameter with a value.</p>\n";
    else
      out << Tornado(s, i, 8);
    out << "</div>\n";
  }
  out << "</div>\n";
  // Effective modal masses.
  out << "<h2>Effective modal masses</h2>\n";
  if (r.effective_mass.empty()) {
    out << "<p>Not computed: " << EscapeXml(r.effective_mass_note) << "</p>\n";
  } else {
    out << "<p>Gamma<sup>2</sup> of each mode (unit generalised mass) in the rigid motions of the "
           "whole model: translations along x, y, z (mass) and rotations about the global axes "
           "through the origin (moment of inertia), with the running sum as a percentage of the "
           "model's own (the masses at held DOFs never participate).</p>\n<table><tr><th>n</th>"
           "<th>Hz</th>";
    for (const char* k : kMotions) out << "<th>" << k << "</th><th>sum %</th>";
    out << "</tr>\n";
    Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < nm; ++i) {
      sum += r.effective_mass[i];
      out << fmt::format("<tr><td>{}</td><td>{:.6g}</td>", i + 1, s.modes.modes[i].omega / kTwoPi);
      for (int k = 0; k < 6; ++k)
        out << fmt::format("<td>{:.4g}</td><td>{:.1f}</td>", r.effective_mass[i](k),
                           r.rigid_mass(k) > 0.0 ? 100.0 * sum(k) / r.rigid_mass(k) : 0.0);
      out << "</tr>\n";
    }
    out << "<tr><th class=\"l\" colspan=\"2\">the model's</th>";
    for (int k = 0; k < 6; ++k) out << fmt::format("<td>{:.4g}</td><td>100</td>", r.rigid_mass(k));
    out << "</tr>\n</table>\n";
  }
  if (!r.deflection_labels.empty()) {
    out << "<h2>Static deflections</h2>\n<p>Under the given node loads: each deflection, its "
           "three largest elasticities (p / y) dy/dp, and the worst disagreement of the "
           "finite differences in those units.</p>\n<table><tr><th class=\"l\">at</th>"
           "<th>value</th><th class=\"l\">largest elasticities</th><th>worst check</th></tr>\n";
    for (size_t o = 0; o < r.deflection_labels.size(); ++o) {
      const double y = r.statics.values(o);
      std::vector<std::pair<double, int>> e;
      double worst = 0.0;
      for (size_t j = 0; j < s.names.size(); ++j) {
        if (s.values(j) == 0.0 || y == 0.0) continue;
        const double scale = std::abs(s.values(j) / y);
        e.emplace_back(s.values(j) / y * r.statics.d_values(o, j), static_cast<int>(j));
        if (std::isfinite(r.fd_statics(o, j)))
          worst = std::max(worst, std::abs(r.statics.d_values(o, j) - r.fd_statics(o, j)) * scale);
      }
      const std::string top = LargestThree(e, s.names);
      out << fmt::format(
          "<tr><td class=\"l\">{}</td><td>{:.6g}</td><td class=\"l\">{}</td>"
          "<td>{:.1e}</td></tr>\n",
          EscapeXml(r.deflection_labels[o]), y, top, worst);
    }
    out << "</table>\n";
  }
  if (!r.damping.empty()) WriteDampedRootsHtml(r, out);
  if (!r.transfer_labels.empty()) WriteTransferHtml(r, out);
  if (r.has_test) WriteTestCorrelationHtml(r, out);
  if (!r.compare_model.empty()) {
    out << "<h2>Against model " << EscapeXml(r.compare_model) << "</h2>\n<p>MAC of these modes "
        << "(rows) against its modes (columns), translations and rotations (times the model's "
           "extent) at the "
        << r.common_nodes << " nodes both models have (by name); white 0, black 1.</p>\n";
    std::vector<std::string> there;
    for (size_t j = 0; j < r.compare_modes.modes.size(); ++j)
      there.push_back(
          fmt::format("{} ({:.4g} Hz)", j + 1, r.compare_modes.modes[j].omega / kTwoPi));
    out << HeatMap(
        r.compare_mac, rows, there, [](double v) { return Grey(v); },
        "MAC against the second model");
  }
  // MAC.
  out << "<h2>Modal assurance criterion between the modes</h2>\n<p>MAC of the node "
         "translations and rotations (times the model's extent), white 0, black 1.</p>\n";
  out << HeatMap(
      s.mac, rows, rows, [](double v) { return Grey(v); }, "MAC");
  // Identifiability.
  out << "<h2>What a frequency test can determine</h2>\n";
  out << fmt::format(
      "<p>Fisher information of the {} simple elastic frequencies, each measured to {:.3g} "
      "(relative), in the {} parameters with a value (relative units): rank {}, condition "
      "{:.3g}. A parameter along a direction the frequencies cannot see has no finite "
      "posterior standard deviation.</p>\n",
      f.modes.size(), f.sigma, f.parameters.size(), f.rank, f.condition);
  out << "<table><tr><th class=\"l\">parameter</th><th>value</th><th>posterior std "
         "(relative)</th></tr>\n";
  for (size_t c = 0; c < f.parameters.size(); ++c)
    out << fmt::format("<tr><td class=\"l\">{}</td><td>{:.6g}</td><td>{}</td></tr>\n",
                       EscapeXml(s.names[f.parameters[c]]), s.values(f.parameters[c]),
                       std::isfinite(f.relative_std(c)) ? fmt::format("{:.3g}", f.relative_std(c))
                                                        : std::string("not identifiable"));
  out << "</table>\n";
  if (f.rank > 0) {
    std::vector<std::string> labels;
    for (int c : f.parameters) labels.push_back(s.names[c]);
    out << "<h3>Posterior correlations of the identifiable parameters</h3>\n<p>Red +1, blue -1, "
           "grey: not identifiable.</p>\n";
    out << HeatMap(
        f.correlation, labels, labels, [](double v) { return Diverging(v); },
        "posterior correlations");
  }
  // The full table, per mode.
  out << "<h2>Every derivative, with its finite-difference check</h2>\n";
  for (int i = 0; i < nm; ++i) {
    out << fmt::format("<details><summary>mode {} ({:.8g} Hz)</summary>\n", i + 1,
                       s.modes.modes[i].omega / kTwoPi);
    out << "<table><tr><th class=\"l\">parameter</th><th>value</th><th>d Hz / d p</th>"
           "<th>elasticity</th><th>difference d Hz / d p</th><th>step</th><th>agreement</th>"
           "</tr>\n";
    for (size_t j = 0; j < s.names.size(); ++j)
      out << fmt::format(
          "<tr><td class=\"l\">{}</td><td>{:.6g}</td><td>{}</td><td>{}</td><td>{}</td><td>{}"
          "</td><td>{}</td></tr>\n",
          EscapeXml(s.names[j]), s.values(j), Cell(s.d_omega(i, j) / kTwoPi, "{:.8g}"),
          Cell(s.elasticity(i, j), "{:.5g}"), Cell(s.fd_d_omega(i, j) / kTwoPi, "{:.8g}"),
          Cell(s.fd_step(j), "{:.2g}"), Cell(s.fd_agreement(i, j), "{:.1e}"));
    out << "</table></details>\n";
  }
  if (!s.shapes.empty()) {
    out << "<h2>Mode shapes at points, with their sensitivities</h2>\n<p>Displacements at unit "
           "generalised mass (global axes) and, for each, the three parameters with the largest "
           "normalised sensitivity (p / max |shape at the points|) d/dp, with the largest "
           "disagreement of the finite differences in the same units.</p>\n";
    for (int i = 0; i < nm; ++i) {
      const NetworkModePointGradients& g = s.shapes[i];
      out << fmt::format("<details><summary>mode {} ({:.8g} Hz){}</summary>\n", i + 1,
                         s.modes.modes[i].omega / kTwoPi,
                         g.status == ComputationStatus::kSuccess ? "" : ": " + g.message);
      const double top = std::max(g.values.leftCols(6).cwiseAbs().maxCoeff(), 1e-300);
      out << "<table><tr><th class=\"l\">at</th><th>dof</th><th>value</th>"
             "<th class=\"l\">largest sensitivities</th><th>worst check</th></tr>\n";
      for (size_t k = 0; k < r.shape_labels.size(); ++k)
        for (int q = 0; q < 6; ++q) {
          std::string top3, check;
          if (g.status == ComputationStatus::kSuccess) {
            std::vector<std::pair<double, int>> e;
            double worst = 0.0;
            for (size_t j = 0; j < s.names.size(); ++j) {
              const double scale = s.values(j) != 0.0 ? std::abs(s.values(j)) : 1.0;
              e.emplace_back(scale / top * g.d_values[k](q, j), static_cast<int>(j));
              const double fd = s.fd_shapes[i](6 * k + q, j);
              if (std::isfinite(fd))
                worst = std::max(worst, std::abs(g.d_values[k](q, j) - fd) * scale / top);
            }
            top3 = LargestThree(e, s.names, "{:+.3g}");
            check = fmt::format("{:.1e}", worst);
          }
          out << fmt::format(
              "<tr><td class=\"l\">{}</td><td>{}</td><td>{:.6g}</td><td class=\"l\">{}</td>"
              "<td>{}</td></tr>\n",
              EscapeXml(r.shape_labels[k]), kNodeDofNames[q], g.values(k, q), top3, check);
        }
      out << "</table></details>\n";
    }
  }
  out << "<p>Produced by holzer (studies/sensitivity_report.cpp).</p>\n</body>\n</html>\n";
}

void WriteSensitivityFiles(const SensitivityReport& report, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, auto writer) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream file(path);
    if (!file) throw std::runtime_error("cannot write " + path);
    writer(report, file);
    if (!file) throw std::runtime_error("cannot write " + path);
  };
  write("report.html", WriteSensitivityHtml);
  write("report.json", WriteSensitivityJson);
  write("report.csv", WriteSensitivityCsv);
  if (!report.transfer_labels.empty()) write("transfers.csv", WriteTransferCsv);
  // ParaView: the undeformed network, and each mode shape on the same points.
  write("network.vtk", [](const SensitivityReport& r, std::ostream& out) {
    WriteNetworkVtk(out, r.network, "holzer " + r.model + ": network");
  });
  for (size_t i = 0; i < report.s.modes.modes.size(); ++i) {
    const NetworkMode& mode = report.s.modes.modes[i];
    write(fmt::format("mode_{:02d}.vtk", i + 1),
          [&](const SensitivityReport& r, std::ostream& out) {
            WriteNetworkVtk(out, r.network,
                            fmt::format("holzer {}: mode {}, {:.8g} Hz, {}", r.model, i + 1,
                                        mode.omega / kTwoPi, ToString(mode.kind)),
                            &mode);
          });
  }
}

}  // namespace holzer
