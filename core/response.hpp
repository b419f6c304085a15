// Static (omega = 0) and steady harmonic response of a planar model to concentrated and
// distributed loads: deflection, slope, bending moment, shear and foundation pressure anywhere,
// on the one engine (the model's plane network).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"
#include "core/semi_infinite.hpp"
#include "core/status.hpp"

namespace holzer {

/// A concentrated force (in the +w direction) and moment (in the +theta direction) acting at
/// distance x (0 <= x <= L) from the first end of member `member`: amplitudes of a load
/// varying as cos(omega t), or static at omega = 0.
struct PointLoad {
  int member = 0;
  double x = 0.0;
  double force = 0.0;
  double moment = 0.0;
  /// >= 0: the load acts on tail `tail` of the model at distance x >= 0 from its node
  /// (`member` is ignored).
  int tail = -1;
};

/// A uniform distributed force q (force per length, +w direction) over the whole member.
struct DistributedLoad {
  int member = 0;
  double q = 0.0;
};

struct LoadSet {
  std::vector<PointLoad> points;
  std::vector<DistributedLoad> distributed;
};

class NetworkPointProblem;

/// The response of a planar model to a LoadSet, answered by the one engine: the model's plane
/// network (core/network/planar_network.hpp) solved once (NetworkPointProblem: split at the
/// loads, loaded tails made members), and any point read afterwards from the exact field of
/// the piece or tail it lies on. States are (w, theta, M, V) in the planar convention of
/// core/euler_beam.hpp: w = uy, theta = rz, M = EI w'', V = EI w'''.
class Response {
 public:
  ComputationStatus status = ComputationStatus::kSuccess;
  std::string message;
  double omega = 0.0;
  Model<double> model;  ///< the model solved

  /// True above a tail's cut-off (a radiating, complex response: w(t) = Re((w + i w_imag)
  /// e^(i omega t)) for loads F cos(omega t)).
  bool IsComplex() const { return complex_; }
  /// (w, theta, M, V) at x along member `member` of the model (the real part, i.e. the
  /// in-phase amplitude, when the response is complex). Throws std::invalid_argument for a
  /// point off the model and std::logic_error when the response did not solve.
  Vector4<double> StateAt(int member, double x) const;
  /// Foundation pressure k w - G w'' at x (Winkler and Pasternak; force per length on the
  /// foundation, in the +w direction).
  double FoundationPressure(int member, double x) const;
  /// Complex amplitudes (w, theta, M, V) at x (imaginary part 0 for a real response):
  /// amplitude abs(), phase arg() against the load's cos(omega t).
  Vector4C ComplexStateAt(int member, double x) const;
  /// (w, theta, M, V) at distance s >= 0 along tail `tail` from its node (real part).
  Vector4<double> TailStateAt(int tail, double s) const;
  Vector4C ComplexTailStateAt(int tail, double s) const;

 private:
  friend Response SolveResponse(const Model<double>& model, const LoadSet& loads, double omega);
  const NetworkPointProblem& Problem() const;
  std::shared_ptr<const NetworkPointProblem> problem_;
  Eigen::VectorXd u_, ui_;  ///< the network's response, real and imaginary parts
  bool complex_ = false;
};

/// Solves the response to the loads. Throws std::invalid_argument for a bad model, a load off
/// its member or on an unknown member or tail; a singular K (omega at a natural frequency, a
/// tail at its cut-off) comes back as status kNumericalIssue with a message. Point loads at
/// a member end act at that end (an offset body feels the moment).
Response SolveResponse(const Model<double>& model, const LoadSet& loads, double omega = 0.0);
Response SolveResponse(const Model<double>& model, const std::vector<PointLoad>& loads,
                       double omega = 0.0);

/// A point along a member of the model.
struct MemberPoint {
  int member = 0;
  double x = 0.0;
};

/// Influence line: the state (w, theta, M, V) at `point` for a unit force (+w) placed at each
/// of `positions` in turn (static, or harmonic at omega), with `loads` acting as well (e.g. the
/// other wheels of a set; leave empty for the pure influence line). Entry i is NaN-filled with
/// a message in *message if that solve reports a non-success status.
std::vector<Vector4<double>> InfluenceLine(const Model<double>& model, const MemberPoint& point,
                                           const std::vector<MemberPoint>& positions,
                                           double omega = 0.0, const LoadSet& loads = {},
                                           std::string* message = nullptr);

}  // namespace holzer
