#include "studies/damped_minimast.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/network/reference_networks.hpp"
#include "studies/command_line.hpp"
#include "studies/damped_roots_json.hpp"

namespace holzer {
namespace studies {

Network<double> DampedMiniMast(const DampedMiniMastOptions& o, double* alpha_out,
                               double* beta_out) {
  // zeta(w) = alpha / 2w + beta w / 2 equal to zeta at w1 and w2.
  const double w1 = 2.0 * M_PI * o.f1_hz, w2 = 2.0 * M_PI * o.f2_hz;
  const double alpha = 2.0 * o.zeta * w1 * w2 / (w1 + w2), beta = 2.0 * o.zeta / (w1 + w2);
  if (alpha_out != nullptr) *alpha_out = alpha;
  if (beta_out != nullptr) *beta_out = beta;
  Network<double> net = ClampedMiniMastNetwork();
  net.name = "minimast_damped";
  for (NetworkMember<double>& m : net.members) {
    Section<double>& s = m.section;
    s.cx = s.cy = s.cz = alpha * s.m;
    s.crz = alpha * s.Ip;
    s.eta = beta;
    if (o.absorber_phi > 0.0) {
      s.phi_a = s.phi_t = o.absorber_phi;
      s.omega_a = s.omega_t = 2.0 * M_PI * o.absorber_hz;
      s.zeta_a = s.zeta_t = o.absorber_zeta;
    }
  }
  for (const NetworkBody<double>& b : net.bodies) {
    NetworkSpring<double> d;
    d.name = b.name + "_damping";
    d.node = b.node;
    d.k.setZero();
    d.c << alpha * b.m, alpha * b.m, alpha * b.m, alpha * b.Jxx, alpha * b.Jyy, alpha * b.Jzz;
    net.springs.push_back(d);
  }
  if (o.tip_damper > 0.0) {
    NetworkSpring<double> d;
    d.name = "tip_damper";
    d.node = net.FindNode("bay18");
    d.k.setZero();
    d.c.setZero();
    d.c(0) = o.tip_damper;
    net.springs.push_back(d);
  }
  return net;
}

std::vector<std::string> DampingParameters(const Network<double>& net) {
  std::vector<std::string> names;
  for (const NetworkMember<double>& m : net.members) {
    for (const char* f : {"cx", "cy", "cz", "crz", "eta"}) names.push_back(m.name + "." + f);
    if (m.section.omega_a > 0.0) names.push_back(m.name + ".zeta_a");
    if (m.section.omega_t > 0.0) names.push_back(m.name + ".zeta_t");
  }
  for (const NetworkBody<double>& b : net.bodies)
    for (const char* f : {"cx", "cy", "cz", "crx", "cry", "crz"})
      names.push_back(b.name + "_damping." + f);
  return names;
}

Eigen::MatrixXd DampingOptionDirections(const Network<double>& net,
                                        const std::vector<std::string>& names, double zeta) {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(names.size()), 2);
  for (size_t j = 0; j < names.size(); ++j) {
    const std::string& n = names[j];
    const bool absorber = n.size() > 7 && (n.compare(n.size() - 7, 7, ".zeta_a") == 0 ||
                                           n.compare(n.size() - 7, 7, ".zeta_t") == 0);
    // Every Rayleigh coefficient is proportional to zeta: d/d zeta = (p / zeta) d/dp.
    out(static_cast<Eigen::Index>(j), absorber ? 1 : 0) = absorber ? 1.0 : net.Parameter(n) / zeta;
  }
  return out;
}

int RunDampedMiniMast(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  DampedMiniMastOptions o;
  std::string output = "damped_minimast_out";
  CommandLine app{
      "damped_minimast: complex roots of the Rayleigh-damped 3-D Mini-MAST (clamped), every "
      "one certified, with the damping ratios' derivatives"};
  app.Add("--zeta", o.zeta, "damping ratio at f1 and f2").InRange(1e-6, 0.5);
  app.Add("--f1", o.f1_hz, "first frequency where zeta holds (Hz)").Positive();
  app.Add("--f2", o.f2_hz, "second frequency where zeta holds (Hz)").Positive();
  app.Add("--fmax", o.fmax_hz, "roots below this frequency (Hz)").InRange(1.0, 500.0);
  app.Add("--tip-damper", o.tip_damper,
          "a lateral dashpot (x) from the tip to the ground, lbf s/ft (0: none)")
      .InRange(0.0, 1e6);
  app.Add("--absorber-phi", o.absorber_phi,
          "fraction of the beams' mass in damped absorbers (0: none, classical damping)")
      .InRange(0.0, 0.9);
  app.Add("--absorber-f", o.absorber_hz, "the absorbers' frequency (Hz)").InRange(0.01, 1e4);
  app.Add("--absorber-zeta", o.absorber_zeta, "the absorbers' damping ratio").InRange(1e-6, 0.9);
  app.Add("--output", output, "folder for roots.json");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  if (!(o.f2_hz > o.f1_hz)) {
    err << "damped_minimast: expected --f1 < --f2, got " << o.f1_hz << " and " << o.f2_hz << "\n";
    return 2;
  }
  double alpha = 0.0, beta = 0.0;
  const Network<double> net = DampedMiniMast(o, &alpha, &beta);
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(2.0 * M_PI * o.fmax_hz));
  const bool absorbers = o.absorber_phi > 0.0;
  std::vector<std::string> names = DampingParameters(net);
  const Eigen::MatrixXd knobs = DampingOptionDirections(net, names, o.zeta);
  for (const char* n : {"beam1.EIx", "beam2.EIx"}) names.push_back(n);
  Eigen::MatrixXd directions = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(names.size()), 2);
  directions.topRows(knobs.rows()) = knobs;
  const Eigen::MatrixXcd d = DampedRootDerivatives(net, r, names);
  const Eigen::MatrixXcd d_options = d * directions.cast<Complex>();
  Eigen::MatrixXd parameters_and_options(directions.rows(), directions.rows() + directions.cols());
  parameters_and_options << Eigen::MatrixXd::Identity(directions.rows(), directions.rows()),
      directions;
  const bool classical = o.tip_damper == 0.0 && !absorbers;
  out << fmt::format(
      "Rayleigh damping alpha = {:.6g} 1/s, beta = {:.6g} s (zeta = {:.3g} at {:.4g} and {:.4g} "
      "Hz){}{}\n",
      alpha, beta, o.zeta, o.f1_hz, o.f2_hz,
      o.tip_damper == 0.0 ? "" : fmt::format(", tip damper {:.6g} lbf s/ft", o.tip_damper),
      absorbers ? fmt::format(", absorbers phi = {:.4g} at {:.4g} Hz with zeta_a = {:.3g}",
                              o.absorber_phi, o.absorber_hz, o.absorber_zeta)
                : "");
  out << fmt::format(
      "region sigma [{:.4g}, {:.4g}] x |omega| <= {:.4g} rad/s: count {}, found {}\n",
      r.region.sigma_min, r.region.sigma_max, r.region.omega_max, r.count, r.found);
  for (const std::string& note : r.notes) out << "  " << note << "\n";
  for (const DampedExclusion& e : r.excluded)
    out << fmt::format(
        "left out: |Re, Im (s - s_a)| <= {:.3g} around the absorbers' root s_a = {:.6g}{:+.6g}i "
        "({:.6g} Hz) and its conjugate (roots accumulate there); {} roots found next to it\n",
        e.half_width, e.center.real(), e.center.imag(), e.center.imag() / (2.0 * M_PI),
        e.roots_near);
  out << fmt::format("{:>3}  {:>12}  {:>10}  {:>9}  {:<10} {:>4}  {}d zeta / d (zeta{})\n", "n",
                     "Hz (Im s)", "zeta", "precision", "kind", "mult",
                     classical ? "zeta - Rayleigh  " : "", absorbers ? ", absorber zeta" : "");
  const int shown = absorbers ? 2 : 1;
  nlohmann::json roots = nlohmann::json::array();
  double worst = 0.0;
  for (size_t i = 0; i < r.roots.size(); ++i) {
    const DampedRoot& q = r.roots[i];
    const double a = std::abs(q.s);
    const auto zeta_rate = [&](Complex ds) { return DampingRatioRate(q.s, ds); };
    const auto d_zeta = [&](int j) { return zeta_rate(d(static_cast<Eigen::Index>(i), j)); };
    // A repeated pair: the rates of the branches each parameter, and each option, splits off
    // (one pencil per direction, its forms computed once: the parameters' own directions,
    // then the options').
    const bool repeated = q.multiplicity > 1 && !q.defective;
    Eigen::MatrixXcd branches, option_branches;
    if (repeated) {
      const Eigen::MatrixXcd all =
          DampedRepeatedRootDerivatives(net, r, i, names, &parameters_and_options);
      branches = all.leftCols(directions.rows());
      option_branches = all.rightCols(directions.cols());
    }
    // Classical damping: |s| is the undamped omega_n and zeta its Rayleigh value.
    const double rayleigh = alpha / (2.0 * a) + beta * a / 2.0;
    if (classical) worst = std::max(worst, std::abs(q.zeta - rayleigh));
    out << fmt::format("{:>3}  {:>12.8g}  {:>10.6g}  {:>9.1e}  {:<10} {:>4}  ", i + 1, q.hz, q.zeta,
                       q.precision, q.kind.empty() ? "-" : q.kind, q.multiplicity);
    if (classical) out << fmt::format("{:+.1e}  ", q.zeta - rayleigh);
    // A rate far below rounding (a damping the mode does not see) as 0.
    const auto rate = [&](Complex ds) {
      const double z = zeta_rate(ds);
      return std::abs(ds) < 1e-13 * a ? 0.0 : z;
    };
    if (q.multiplicity == 1 && !q.defective) {
      for (int j = 0; j < shown; ++j)
        out << fmt::format("{}{:+.5g}", j ? ", " : "",
                           rate(d_options(static_cast<Eigen::Index>(i), j)));
      out << "\n";
    } else if (repeated) {
      out << "branches:";
      for (Eigen::Index k = 0; k < option_branches.rows(); ++k) {
        out << " (";
        for (int j = 0; j < shown; ++j)
          out << fmt::format("{}{:+.5g}", j ? ", " : "", rate(option_branches(k, j)));
        out << ")";
      }
      out << "\n";
    } else {
      out << "(defective: no derivative)\n";
    }
    nlohmann::json item = {{"re", q.s.real()},
                           {"im", q.s.imag()},
                           {"hz", q.hz},
                           {"zeta", q.zeta},
                           {"multiplicity", q.multiplicity},
                           {"kind", q.kind},
                           {"precision", q.precision}};
    const char* const options[] = {"zeta", "absorber_zeta"};
    if (q.multiplicity == 1 && !q.defective) {
      nlohmann::json dz = nlohmann::json::object(), dk = nlohmann::json::object();
      for (size_t j = 0; j < names.size(); ++j) dz[names[j]] = d_zeta(static_cast<int>(j));
      for (int j = 0; j < shown; ++j)
        dk[options[j]] = zeta_rate(d_options(static_cast<Eigen::Index>(i), j));
      item["d_zeta"] = dz;
      item["d_zeta_options"] = dk;
    } else if (repeated) {
      const auto rates = [&](const Eigen::MatrixXcd& b, Eigen::Index j) {
        nlohmann::json out = nlohmann::json::array();
        for (Eigen::Index k = 0; k < b.rows(); ++k) out.push_back(zeta_rate(b(k, j)));
        return out;
      };
      nlohmann::json dz = nlohmann::json::object(), dk = nlohmann::json::object();
      for (size_t j = 0; j < names.size(); ++j)
        dz[names[j]] = rates(branches, static_cast<Eigen::Index>(j));
      for (int j = 0; j < shown; ++j) dk[options[j]] = rates(option_branches, j);
      item["d_zeta_branches"] = dz;
      item["d_zeta_options_branches"] = dk;
    }
    roots.push_back(item);
  }
  if (classical)
    out << fmt::format("largest |zeta - Rayleigh zeta(|s|)| over the roots: {:.1e}\n", worst);
  const std::string path = (std::filesystem::path(output) / "roots.json").string();
  std::error_code ec;
  std::filesystem::create_directories(output, ec);
  std::ofstream file(path);
  file << nlohmann::json{{"alpha", alpha},
                         {"beta", beta},
                         {"absorber_phi", absorbers ? o.absorber_phi : 0.0},
                         {"absorber_hz", o.absorber_hz},
                         {"absorber_zeta", o.absorber_zeta},
                         {"status", ToString(r.status)},
                         {"count", r.count},
                         {"found", r.found},
                         {"excluded", ExclusionsJson<nlohmann::json>(r.excluded)},
                         {"roots", roots}}
              .dump(2)
       << "\n";
  if (!file) {
    err << "damped_minimast: cannot write " << path << "\n";
    return 1;
  }
  out << "written: " << path << "\n";
  if (r.status != ComputationStatus::kSuccess) {
    err << "damped_minimast: " << r.message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace studies
}  // namespace holzer
