// The planar response on the one engine: PlanarModelNetwork, one NetworkPointProblem (the
// network split at the loads, loaded tails made members), K(omega) u = f solved once, and each
// requested point read from its piece's exact field (StructurePointState) or, beyond the
// loaded stretch of a tail, from the tail's own field (TailPointState); the twelve network
// quantities map to the planar (w, theta, M, V) by PlanarStateRows.
#include "core/response.hpp"

#include <limits>
#include <stdexcept>

#include "core/network/planar_network.hpp"

namespace holzer {

namespace {

/// The complex planar state of a point's twelve quantities (real and imaginary parts).
Vector4C PlanarComplexState(const Vector6<double>& u, const Vector6<double>& R,
                            const Vector6<double>& u_imag, const Vector6<double>& R_imag,
                            double direction) {
  Vector12<double> re, im;
  re << u, R;
  im << u_imag, R_imag;
  const Eigen::Matrix<double, 4, 12> S = PlanarStateRows(direction);
  return (S * re).cast<std::complex<double>>() +
         std::complex<double>(0.0, 1.0) * (S * im).cast<std::complex<double>>();
}

}  // namespace

const NetworkPointProblem& Response::Problem() const {
  if (problem_ == nullptr || status != ComputationStatus::kSuccess)
    throw std::logic_error("Response: no solution to read (" +
                           (message.empty() ? std::string("not solved") : message) + ")");
  return *problem_;
}

Vector4C Response::ComplexStateAt(int member, double x) const {
  if (member < 0 || member >= static_cast<int>(model.members.size()))
    throw std::invalid_argument("Response::StateAt: member index " + std::to_string(member) +
                                " out of range");
  const NetworkPointProblem& problem = Problem();
  const NetworkOperator::Structure& structure = problem.solver().structure();
  const NetworkPointProblem::Location at = problem.Locate({member, x, -1});
  Vector6<double> u, R, ui, Ri;
  StructurePointState(structure.net, structure.dofs, at.piece, omega, u_,
                      Vector3<double>(problem.DistributedOn(member)), at.z, &u, &R);
  StructurePointState(structure.net, structure.dofs, at.piece, omega, ui_,
                      Vector3<double>(Vector3<double>::Zero()), at.z, &ui, &Ri);
  return PlanarComplexState(u, R, ui, Ri, 1.0);
}

Vector4<double> Response::StateAt(int member, double x) const {
  return ComplexStateAt(member, x).real();
}

double Response::FoundationPressure(int member, double x) const {
  const Vector4<double> z = StateAt(member, x);
  const BeamProperties<double>& beam = model.members[member].beam;
  // Winkler k w, and the Pasternak layer's shear -G w'' = -G M / EI.
  return beam.k * z(0) - beam.G * z(2) / beam.EI;
}

Vector4C Response::ComplexTailStateAt(int tail, double s) const {
  if (tail < 0 || tail >= static_cast<int>(model.tails.size()))
    throw std::invalid_argument("Response::TailStateAt: tail index " + std::to_string(tail) +
                                " out of range");
  if (!(s >= 0.0) || !std::isfinite(s))
    throw std::invalid_argument("Response::TailStateAt: expected s >= 0, got " + std::to_string(s));
  const NetworkPointProblem& problem = Problem();
  const NetworkOperator::Structure& structure = problem.solver().structure();
  const NetworkTailsExpanded<double>& expanded = problem.expanded();
  const double d = model.tails[tail].direction;
  // On the loaded stretch made a member, or on the tail beyond it.
  if (expanded.near_member[tail] >= 0 && s <= expanded.near_length[tail]) {
    const NetworkPointProblem::Location at = problem.Locate({expanded.near_member[tail], s, -1});
    Vector6<double> u, R, ui, Ri;
    StructurePointState(structure.net, structure.dofs, at.piece, omega, u_,
                        Vector3<double>(Vector3<double>::Zero()), at.z, &u, &R);
    StructurePointState(structure.net, structure.dofs, at.piece, omega, ui_,
                        Vector3<double>(Vector3<double>::Zero()), at.z, &ui, &Ri);
    return PlanarComplexState(u, R, ui, Ri, d);
  }
  Vector6C u, R;
  TailPointState(structure.net, structure.dofs, tail, omega, u_, ui_,
                 s - expanded.near_length[tail], &u, &R);
  return PlanarComplexState(u.real(), R.real(), u.imag(), R.imag(), d);
}

Vector4<double> Response::TailStateAt(int tail, double s) const {
  return ComplexTailStateAt(tail, s).real();
}

Response SolveResponse(const Model<double>& model, const std::vector<PointLoad>& loads,
                       double omega) {
  return SolveResponse(model, LoadSet{loads, {}}, omega);
}

Response SolveResponse(const Model<double>& model, const LoadSet& loads, double omega) {
  model.Validate();
  Response r;
  r.omega = omega;
  r.model = model;
  const PlanarLoadsOnNetwork mapped = PlanarLoadsOf(model, loads);
  auto problem = std::make_shared<const NetworkPointProblem>(
      PlanarModelNetwork(model), omega, std::vector<NodeLoad>{}, mapped.points,
      std::vector<NetworkMemberPoint>{}, mapped.distributed);
  r.status = problem->solver().SolveComplex(problem->LoadVector(), &r.u_, &r.ui_, &r.message);
  r.complex_ = problem->solver().radiating();
  r.problem_ = std::move(problem);
  return r;
}

std::vector<Vector4<double>> InfluenceLine(const Model<double>& model, const MemberPoint& point,
                                           const std::vector<MemberPoint>& positions, double omega,
                                           const LoadSet& loads, std::string* message) {
  std::vector<PlanarPoint> at;
  for (const MemberPoint& p : positions) at.push_back({p.member, -1, p.x});
  return PlanarInfluenceLineOnNetwork(model, {point.member, -1, point.x}, at, omega, loads,
                                      message);
}

}  // namespace holzer
