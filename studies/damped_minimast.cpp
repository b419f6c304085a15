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
  app.Add("--output", output, "folder for roots.json");
  if (const int code = app.Parse(argc, argv, out, err); code >= 0) return code;
  if (!(o.f2_hz > o.f1_hz)) {
    err << "damped_minimast: expected --f1 < --f2, got " << o.f1_hz << " and " << o.f2_hz << "\n";
    return 2;
  }
  double alpha = 0.0, beta = 0.0;
  const Network<double> net = DampedMiniMast(o, &alpha, &beta);
  const DampedRoots r = DampedNetworkRoots(net, DefaultDampedRegion(2.0 * M_PI * o.fmax_hz));
  const std::vector<std::string> names = {"beam1.cx",  "beam1.eta", "beam2.cx",
                                          "beam2.eta", "beam1.EIx", "beam2.EIx"};
  const Eigen::MatrixXcd d = DampedRootDerivatives(net, r, names);
  const bool classical = o.tip_damper == 0.0;
  out << fmt::format(
      "Rayleigh damping alpha = {:.6g} 1/s, beta = {:.6g} s (zeta = {:.3g} at {:.4g} and {:.4g} "
      "Hz){}\n",
      alpha, beta, o.zeta, o.f1_hz, o.f2_hz,
      classical ? "" : fmt::format(", tip damper {:.6g} lbf s/ft", o.tip_damper));
  out << fmt::format(
      "region sigma [{:.4g}, {:.4g}] x |omega| <= {:.4g} rad/s: count {}, found {}\n",
      r.region.sigma_min, r.region.sigma_max, r.region.omega_max, r.count, r.found);
  out << fmt::format("{:>3}  {:>12}  {:>10}  {:>9}  {:<10} {:>4}  {}\n", "n", "Hz (Im s)", "zeta",
                     "precision", "kind", "mult",
                     classical ? "zeta - Rayleigh  d zeta / d (beam1.cx, beam1.eta)"
                               : "d zeta / d (beam1.cx, beam1.eta)");
  nlohmann::json roots = nlohmann::json::array();
  double worst = 0.0;
  for (size_t i = 0; i < r.roots.size(); ++i) {
    const DampedRoot& q = r.roots[i];
    const double a = std::abs(q.s);
    const auto zeta_rate = [&](Complex ds) { return DampingRatioRate(q.s, ds); };
    const auto d_zeta = [&](int j) { return zeta_rate(d(static_cast<Eigen::Index>(i), j)); };
    // A repeated pair: the rates of the branches each parameter splits off.
    const Eigen::MatrixXcd branches = q.multiplicity > 1 && !q.defective
                                          ? DampedRepeatedRootDerivatives(net, r, i, names)
                                          : Eigen::MatrixXcd();
    // Classical damping: |s| is the undamped omega_n and zeta its Rayleigh value.
    const double rayleigh = alpha / (2.0 * a) + beta * a / 2.0;
    if (classical) worst = std::max(worst, std::abs(q.zeta - rayleigh));
    out << fmt::format("{:>3}  {:>12.8g}  {:>10.6g}  {:>9.1e}  {:<10} {:>4}  ", i + 1, q.hz, q.zeta,
                       q.precision, q.kind.empty() ? "-" : q.kind, q.multiplicity);
    if (classical) out << fmt::format("{:+.1e}  ", q.zeta - rayleigh);
    if (q.multiplicity == 1 && !q.defective) {
      out << fmt::format("{:+.5g}, {:+.5g}\n", d_zeta(0), d_zeta(1));
    } else if (branches.size() > 0) {
      out << "branches:";
      for (Eigen::Index k = 0; k < branches.rows(); ++k)
        out << fmt::format(" ({:+.5g}, {:+.5g})", zeta_rate(branches(k, 0)),
                           zeta_rate(branches(k, 1)));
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
    if (q.multiplicity == 1 && !q.defective) {
      nlohmann::json dz = nlohmann::json::object();
      for (size_t j = 0; j < names.size(); ++j) dz[names[j]] = d_zeta(static_cast<int>(j));
      item["d_zeta"] = dz;
    } else if (branches.size() > 0) {
      nlohmann::json dz = nlohmann::json::object();
      for (size_t j = 0; j < names.size(); ++j) {
        nlohmann::json rates = nlohmann::json::array();
        for (Eigen::Index k = 0; k < branches.rows(); ++k)
          rates.push_back(zeta_rate(branches(k, static_cast<Eigen::Index>(j))));
        dz[names[j]] = rates;
      }
      item["d_zeta_branches"] = dz;
    }
    roots.push_back(item);
  }
  if (classical)
    out << fmt::format("largest |zeta - Rayleigh zeta(|s|)| over the roots: {:.1e}\n", worst);
  const std::string path = (std::filesystem::path(output) / "roots.json").string();
  std::error_code ec;
  std::filesystem::create_directories(output, ec);
  std::ofstream file(path);
  file << nlohmann::json{{"alpha", alpha},   {"beta", beta},     {"status", ToString(r.status)},
                         {"count", r.count}, {"found", r.found}, {"roots", roots}}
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
