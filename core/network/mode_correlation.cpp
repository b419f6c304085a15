#include "core/network/mode_correlation.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace holzer {

double NetworkExtent(const Network<double>& net) {
  if (net.nodes.empty()) return 1.0;
  Eigen::Vector3d lo = net.nodes[0].x, hi = net.nodes[0].x;
  for (const NetworkNode<double>& n : net.nodes) lo = lo.cwiseMin(n.x), hi = hi.cwiseMax(n.x);
  const double extent = (hi - lo).maxCoeff();
  return extent > 0.0 ? extent : 1.0;
}

Eigen::VectorXd MacVector(const NetworkMode& mode, double length, const std::vector<int>& nodes) {
  const Eigen::MatrixXd& u = mode.node_displacements;
  const int n = nodes.empty() ? static_cast<int>(u.rows()) : static_cast<int>(nodes.size());
  Eigen::VectorXd v(6 * n);
  for (int k = 0; k < n; ++k) {
    const int node = nodes.empty() ? k : nodes[k];
    v.segment<3>(6 * k) = u.row(node).head<3>();
    v.segment<3>(6 * k + 3) = length * u.row(node).segment<3>(3);
  }
  return v;
}

double Mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double d = a.squaredNorm() * b.squaredNorm();
  return d > 0.0 ? std::pow(a.dot(b), 2) / d : std::numeric_limits<double>::quiet_NaN();
}

ModeCorrelation CorrelateModes(const Network<double>& net, const std::vector<NetworkMode>& modes,
                               const std::vector<std::string>& sensors,
                               const Eigen::MatrixXd& measured) {
  const int ns = static_cast<int>(sensors.size()), nt = static_cast<int>(measured.cols());
  const int na = static_cast<int>(modes.size());
  if (measured.rows() != ns)
    throw std::invalid_argument("mode correlation: expected one row of shapes per sensor");
  ModeCorrelation out;
  out.model_at_sensors.resize(ns, na);
  for (int k = 0; k < ns; ++k) {
    const size_t dot = sensors[k].rfind('.');
    const std::string node = sensors[k].substr(0, dot), dof = sensors[k].substr(dot + 1);
    const int n = net.FindNode(node);
    if (n < 0)
      throw std::invalid_argument("sensor '" + sensors[k] + "': no node '" + node +
                                  "' in network '" + net.name + "'");
    const int c = NodeDofIndex(dof);
    if (c < 0) throw std::invalid_argument("sensor '" + sensors[k] + "': unknown DOF " + dof);
    for (int j = 0; j < na; ++j) out.model_at_sensors(k, j) = modes[j].node_displacements(n, c);
  }
  out.mac = Eigen::MatrixXd::Zero(nt, na);
  std::vector<std::tuple<double, int, int>> candidates;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < na; ++j) {
      if (!(modes[j].omega > 0.0)) continue;
      const double mac = Mac(measured.col(i), out.model_at_sensors.col(j));
      out.mac(i, j) = std::isnan(mac) ? 0.0 : mac;
      candidates.emplace_back(out.mac(i, j), i, j);
    }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  out.pair.assign(nt, -1);
  std::vector<bool> used(na, false);
  for (const auto& [mac, i, j] : candidates)
    if (out.pair[i] < 0 && !used[j]) out.pair[i] = j, used[j] = true;
  // COMAC over the pairs, each measured shape scaled by its modal scale factor.
  out.comac = Eigen::VectorXd::Zero(ns);
  Eigen::VectorXd cross = Eigen::VectorXd::Zero(ns), tt = cross, aa = cross;
  std::vector<int> paired;
  for (int i = 0; i < nt; ++i) {
    if (out.pair[i] < 0) continue;
    paired.push_back(i);
    const Eigen::VectorXd a = out.model_at_sensors.col(out.pair[i]);
    const Eigen::VectorXd t = measured.col(i) * (measured.col(i).dot(a) /
                                                 std::max(measured.col(i).squaredNorm(), 1e-300));
    cross += t.cwiseProduct(a).cwiseAbs();
    tt += t.cwiseAbs2();
    aa += a.cwiseAbs2();
  }
  for (int k = 0; k < ns; ++k)
    out.comac(k) = tt(k) * aa(k) > 0.0 ? cross(k) * cross(k) / (tt(k) * aa(k)) : 0.0;
  // SEREP cross-orthogonality of the pairs.
  const int np = static_cast<int>(paired.size());
  if (np > 0 && ns >= np) {
    Eigen::MatrixXd Phi(ns, np);
    for (int c = 0; c < np; ++c) Phi.col(c) = out.model_at_sensors.col(out.pair[paired[c]]);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Phi, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd sv = svd.singularValues();
    if (sv(np - 1) > 1e-12 * sv(0)) {
      const Eigen::MatrixXd pinv =
          svd.matrixV() * sv.cwiseInverse().asDiagonal() * svd.matrixU().transpose();  // np x ns
      const Eigen::MatrixXd Ms = pinv.transpose() * pinv;
      Eigen::MatrixXd T(ns, np);
      for (int c = 0; c < np; ++c) {
        Eigen::VectorXd t = measured.col(paired[c]);
        const double mass = t.dot(Ms * t);
        t /= std::sqrt(std::max(mass, 1e-300));
        if (t.dot(Ms * Phi.col(c)) < 0.0) t = -t;
        T.col(c) = t;
      }
      out.cross_orthogonality = T.transpose() * Ms * Phi;
    }
  }
  return out;
}

}  // namespace holzer
