// A 3-D network of members and rigid bodies (seed 001, "Basic formulation"): nodes in space,
// members between nodes (any orientation, rigid end offsets), rigid bodies with mass, full
// inertia tensor and c.g. offset at nodes, point springs and supports holding any subset of a
// node's six degrees of freedom. Every numeric property is addressable as NAME.PROPERTY.
//
// Node DOFs, global axes: (ux, uy, uz, rx, ry, rz). A member's end point is its node's position
// plus the end offset (a rigid link); its local frame is e_z from end a to end b, e_x the
// component of its reference vector normal to e_z, e_y = e_z x e_x (core/network/member3d.hpp).
// A body's c.g. lies at its node plus c; its inertia tensor J is about the c.g., global axes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "core/network/member3d.hpp"
#include "core/scalars.hpp"

namespace holzer {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;
template <class T>
using Vector6 = Eigen::Matrix<T, 6, 1>;

template <class T>
struct NetworkNode {
  std::string name;
  Vector3<T> x;  ///< position (NAME.x, NAME.y, NAME.z)
};

template <class T>
struct NetworkMember {
  std::string name;
  int node_a = -1, node_b = -1;
  Section<T> section;
  Vector3<T> ref;       ///< reference vector: its part normal to the axis is e_x
  Vector3<T> offset_a;  ///< from node a to end a (global)
  Vector3<T> offset_b;  ///< from node b to end b (global)
};

template <class T>
struct NetworkBody {
  std::string name;
  int node = -1;
  T m = T(0.0);
  T Jxx = T(0.0), Jyy = T(0.0), Jzz = T(0.0), Jxy = T(0.0), Jxz = T(0.0), Jyz = T(0.0);
  Vector3<T> c = Vector3<T>::Constant(T(0.0));  ///< c.g. offset from the node (global)
};

/// A point spring from a node to the ground: stiffness on each of its six DOFs (global axes),
/// and a dashpot beside it on each (c: force per velocity; the damped roots'
/// core/network/damped_network.hpp).
template <class T>
struct NetworkSpring {
  std::string name;
  int node = -1;
  Vector6<T> k = Vector6<T>::Constant(T(0.0));  ///< (kx, ky, kz, krx, kry, krz)
  Vector6<T> c = Vector6<T>::Constant(T(0.0));  ///< (cx, cy, cz, crx, cry, crz)
};

/// A dashpot between two nodes along the line from node a to node b (at distinct positions):
/// the force c (v_b - v_a) . e on node a along e, its opposite on node b (parameter NAME.c).
template <class T>
struct NetworkDamper {
  std::string name;
  int node_a = -1, node_b = -1;
  T c = T(0.0);
};

/// A point actuator at a node: the force u e on the node, or with torque the moment u e, for
/// the input u and the unit vector e along `direction` (global axes).
struct NetworkActuator {
  std::string name;
  int node = -1;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  bool torque = false;
};

/// A point sensor at a node: y = e . d^k/dt^k of the node's translation (with rotation, of its
/// rotation) for the unit vector e along `direction` (global axes); k = derivative: 0
/// displacement (rotation), 1 velocity (rate), 2 acceleration.
struct NetworkSensor {
  std::string name;
  int node = -1;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  bool rotation = false;
  int derivative = 0;
};

/// Static output feedback of one sensor on one actuator after an exact time delay tau >= 0,
/// u_actuator(t) = -gain y_sensor(t - tau) (all of a network's controllers together: u = -G y);
/// parameters NAME.gain, NAME.tau. With time factor e^(s t) a controller adds gain s^k
/// e^(-s tau) b c^T to the dynamic stiffness (b the actuator's, c the sensor's vector on the
/// node DOFs): collocated rate feedback (b = c, k = 1, tau = 0) is a dashpot of that value.
template <class T>
struct NetworkController {
  std::string name;
  int actuator = -1, sensor = -1;
  T gain = T(0.0);
  T tau = T(0.0);
};

/// A semi-infinite member (a tail, seed 002's infinite rail beyond a model) from a node along
/// `direction` to infinity: uniform, Euler-Bernoulli in both bending planes on its Winkler
/// foundations (EIx, EIy, m, kx, ky), with the axial and torsional rods (EA, m, kz; GJ, Ip,
/// krz), in its own frame: e_z along direction, e_x from ref as for a member; it starts at the
/// node plus offset (a rigid link). Its end stiffness (core/network/network_tails.hpp) is real
/// below every motion's cut-off sqrt(k / m) and complex above (radiation). Parameters
/// TAIL.PROPERTY with the member's property names.
template <class T>
struct NetworkTail {
  std::string name;
  int node = -1;
  Vector3<T> direction;
  Section<T> section;
  Vector3<T> ref;
  Vector3<T> offset;
};

struct NetworkSupport {
  int node = -1;
  std::array<bool, 6> fixed{};  ///< (ux, uy, uz, rx, ry, rz) held at zero
};

/// The six node DOFs by name: "ux", "uy", "uz", "rx", "ry", "rz".
inline constexpr const char* kNodeDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
/// The index 0..5 of a node DOF's name in kNodeDofNames; -1 for any other text.
inline int NodeDofIndex(const std::string& name) {
  for (int k = 0; k < 6; ++k)
    if (name == kNodeDofNames[k]) return k;
  return -1;
}

/// The node DOFs of a network in 3-D: all six solved.
inline constexpr std::array<bool, 6> kAllNodeDofs{true, true, true, true, true, true};

template <class T>
struct Network {
  std::string name;
  std::string units;
  std::vector<NetworkNode<T>> nodes;
  std::vector<NetworkMember<T>> members;
  std::vector<NetworkBody<T>> bodies;
  std::vector<NetworkSpring<T>> springs;
  std::vector<NetworkDamper<T>> dampers;
  std::vector<NetworkSupport> supports;
  /// Actuators, sensors and the feedback between them (the loop: a network with controllers is
  /// not self-adjoint, its roots complex).
  std::vector<NetworkActuator> actuators;
  std::vector<NetworkSensor> sensors;
  std::vector<NetworkController<T>> controllers;
  /// Semi-infinite members: a network with tails has a continuous spectrum (no natural
  /// frequencies); its responses are real below the tails' cut-offs and complex above.
  std::vector<NetworkTail<T>> tails;
  /// The node DOFs the network is solved in, the same at every node: all six in 3-D. A plane
  /// network solves its in-plane motions only, at the cost of a plane problem: (ux, uy, rz) for
  /// a frame in the x-y plane, (uy, rz) for a beam along x bending in x-y (a planar model file,
  /// core/io/model_file.hpp). Every member motion then lies wholly in the solved DOFs or wholly
  /// outside them (SolvedMotions; Validate checks it); those outside are not part of the
  /// problem, and neither are bodies' and springs' terms on unsolved DOFs.
  std::array<bool, 6> solved = kAllNodeDofs;

  int FindNode(const std::string& node_name) const;
  /// Index of the member called member_name, or -1.
  int FindMember(const std::string& member_name) const;
  /// All parameter names in model order: node x, y, z; member EA, GJ, EIx, EIy, m, Ip, F0,
  /// kGAx, kGAy, rIx, rIy, phi_a, omega_a, phi_t, omega_t, kx, ky, kz, krz, Gx, Gy, cx, cy, cz,
  /// crz, eta; body m, Jxx, Jyy, Jzz, Jxy, Jxz, Jyz, cx, cy, cz; spring kx, ky, kz, krx, kry,
  /// krz, cx, cy, cz, crx, cry, crz; damper c; tail: the member's; controller gain, tau.
  std::vector<std::string> ParameterNames() const;
  /// The parameter called name; throws std::invalid_argument naming the known ones if absent.
  T& Parameter(const std::string& parameter_name);
  const T& Parameter(const std::string& parameter_name) const;
  /// Throws std::invalid_argument on a bad model: property out of range, repeated name, bad
  /// index, zero-length member, reference vector along the axis, inertia tensor not positive
  /// semi-definite, a node touched by no member, a node supported twice; in a plane network
  /// (solved not all six) a member motion, body or spring that couples solved and unsolved DOFs
  /// or a spring on an unsolved DOF. The section properties of a motion that is not solved are
  /// only required to be finite and >= 0.
  void Validate() const;
  template <class U>
  Network<U> Cast() const;
};

/// The member's end points and local frame: rows of R are e_x, e_y, e_z (local = R global).
template <class T>
struct MemberGeometry {
  Vector3<T> end_a, end_b;
  T L;
  Matrix3<T> R;
};

/// The section frame of an axis along the unit vector ez: rows e_x (ref's part normal to
/// the axis, normalised), e_y = e_z x e_x, e_z.
template <class T>
Matrix3<T> SectionFrame(const Vector3<T>& ez, const Vector3<T>& ref) {
  using std::sqrt;
  Vector3<T> ex = ref - ref.dot(ez) * ez;
  ex /= sqrt(ex.dot(ex));
  Matrix3<T> R;
  R.row(0) = ex.transpose();
  R.row(1) = ez.cross(ex).transpose();
  R.row(2) = ez.transpose();
  return R;
}

template <class T>
MemberGeometry<T> Geometry(const Network<T>& net, int member) {
  using std::sqrt;
  const NetworkMember<T>& mem = net.members[member];
  MemberGeometry<T> g;
  g.end_a = net.nodes[mem.node_a].x + mem.offset_a;
  g.end_b = net.nodes[mem.node_b].x + mem.offset_b;
  const Vector3<T> axis = g.end_b - g.end_a;
  g.L = sqrt(axis.dot(axis));
  g.R = SectionFrame(Vector3<T>(axis / g.L), mem.ref);
  return g;
}

/// Gives every entry of M the derivative length of `zero` (a zero of the working scalar, e.g.
/// L * 0.0): structural zeros built as T(0.0), Zero() or Identity() carry EMPTY derivative
/// vectors, and Eigen's make_coherent cannot resize a lazy product expression, so products and
/// sums mixing them would add vectors of different lengths (undefined behaviour in Release).
/// No-op for double.
template <class T, int R, int C>
void MakeCoherent(Eigen::Matrix<T, R, C>& M, const T& zero) {
  for (int i = 0; i < M.rows(); ++i)
    for (int j = 0; j < M.cols(); ++j) M(i, j) = M(i, j) + zero;
}

/// [a]x: the matrix of the cross product a x (.).
template <class T>
Matrix3<T> Skew(const Vector3<T>& a) {
  Matrix3<T> S;
  S << T(0.0), -a(2), a(1), a(2), T(0.0), -a(0), -a(1), a(0), T(0.0);
  return S;
}

/// Rigid link from a node to a point at offset o: the point's (u, r) = [I -[o]x; 0 I] (u, r)
/// of the node (u_point = u + r x o).
template <class T>
Matrix6<T> RigidLink(const Vector3<T>& o) {
  Matrix6<T> E = Matrix6<T>::Identity();
  E.template topRightCorner<3, 3>() = -Skew(o);
  return E;
}

/// The 6 local displacements of a member end (or a tail's start) in the frame R at offset o
/// from its node, from the node's 6 global DOFs: blockdiag(R, R) E(o) (RigidLink). `zero`
/// carries the working scalar's derivative length (MakeCoherent).
template <class T>
Matrix6<T> EndTransformation(const Matrix3<T>& R, const Vector3<T>& o, const T& zero) {
  // blockdiag(R, R) [I -[o]x; 0 I] = [R, -R [o]x; 0, R], row i of -R [o]x being o x R_i
  // (r^T [o]x = (r x o)^T), written out: a 6x6 dual product costs 8 x more.
  Matrix6<T> E;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) E(r, c) = zero;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E(i, j) = E(i + 3, j + 3) = R(i, j) + zero;
  for (int i = 0; i < 3; ++i) {
    E(i, 3) = o(1) * R(i, 2) - o(2) * R(i, 1) + zero;
    E(i, 4) = o(2) * R(i, 0) - o(0) * R(i, 2) + zero;
    E(i, 5) = o(0) * R(i, 1) - o(1) * R(i, 0) + zero;
  }
  return E;
}

/// The member's 12 local end displacements from its nodes' 12 global DOFs: d = T u,
/// T = blockdiag(EndTransformation at end a, at end b).
template <class T>
Matrix12<T> MemberTransformation(const Network<T>& net, int member, const MemberGeometry<T>& g) {
  const NetworkMember<T>& mem = net.members[member];
  const T zero = g.L * 0.0;
  Matrix12<T> Tm;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) Tm(r, c) = zero;
  Tm.template topLeftCorner<6, 6>() = EndTransformation(g.R, mem.offset_a, zero);
  Tm.template bottomRightCorner<6, 6>() = EndTransformation(g.R, mem.offset_b, zero);
  return Tm;
}

/// The member's transformation T (MemberTransformation) in double, into *Td, when its frame
/// and offsets carry no derivative (a parameter changes only its length or section, or moves
/// it rigidly): then T u and T^T f cost a dual times a double per entry. False otherwise.
template <class T>
bool ValueTransformation(const Network<T>& net, int member, const MemberGeometry<T>& g,
                         Matrix12<double>* Td) {
  const NetworkMember<T>& mem = net.members[member];
  for (int k = 0; k < 9; ++k)
    if (!IsConstant(g.R(k))) return false;
  for (int k = 0; k < 3; ++k)
    if (!IsConstant(mem.offset_a(k)) || !IsConstant(mem.offset_b(k))) return false;
  const auto value = [](const T& v) { return Value(v); };
  const Matrix3<double> R = g.R.unaryExpr(value);
  Td->setZero();
  Td->template topLeftCorner<6, 6>() =
      EndTransformation(R, Vector3<double>(mem.offset_a.unaryExpr(value)), 0.0);
  Td->template bottomRightCorner<6, 6>() =
      EndTransformation(R, Vector3<double>(mem.offset_b.unaryExpr(value)), 0.0);
  return true;
}

/// A tail's start point (node plus offset) and local frame (rows e_x, e_y, e_z; e_z along its
/// direction, e_x from its reference vector).
template <class T>
struct TailGeometry {
  Vector3<T> start;
  Matrix3<T> R;
};

template <class T>
TailGeometry<T> TailFrame(const Network<T>& net, int tail) {
  using std::sqrt;
  const NetworkTail<T>& t = net.tails[tail];
  TailGeometry<T> g;
  g.start = net.nodes[t.node].x + t.offset;
  g.R = SectionFrame(Vector3<T>(t.direction / sqrt(t.direction.dot(t.direction))), t.ref);
  return g;
}

/// The tail's 6 local start displacements from its node's 6 global DOFs (EndTransformation,
/// as a member's end a).
template <class T>
Matrix6<T> TailTransformation(const Network<T>& net, int tail, const TailGeometry<T>& g) {
  return EndTransformation(g.R, net.tails[tail].offset, T(g.R(0, 0) * 0.0));
}

/// The member motions that a network solving the node DOFs `solved` solves, from the member's
/// transformation Tm (MemberTransformation, values): motion p is solved when its local end
/// displacements (MotionSelection's rows of Tm) depend on a solved DOF. *coupled (if given)
/// receives true when a solved motion also depends on an unsolved DOF (a member out of the
/// network's plane). Entries below 1e-9 of the motion's largest count as zero.
MotionSet SolvedMotions(const std::array<bool, 6>& solved, const Matrix12<double>& Tm,
                        bool* coupled = nullptr);

/// The motions that net solves of a member whose transformation is Tm (kAllMotions in 3-D).
template <class T>
MotionSet SolvedMotions(const Network<T>& net, const Matrix12<T>& Tm) {
  if (net.solved == kAllNodeDofs) return kAllMotions;
  Matrix12<double> values;
  for (int r = 0; r < 12; ++r)
    for (int c = 0; c < 12; ++c) values(r, c) = Value(Tm(r, c));
  return SolvedMotions(net.solved, values);
}
/// The same for member `member` of net (its transformation computed here).
MotionSet SolvedMotions(const Network<double>& net, int member);
/// The motions of tail `tail` that net solves; *coupled as for a member.
template <class T>
MotionSet TailSolvedMotions(const Network<T>& net, int tail, bool* coupled = nullptr);

/// The member's 12x12 dynamic stiffness on its nodes' global DOFs, T^T K_local T (of its
/// solved motions).
template <class T>
Matrix12<T> MemberGlobalStiffness(const Network<T>& net, int member, const T& omega) {
  const MemberGeometry<T> g = Geometry(net, member);
  const Matrix12<T> Tm = MemberTransformation(net, member, g);
  return Tm.transpose() *
         LocalDynamicStiffness(net.members[member].section, g.L, omega, SolvedMotions(net, Tm)) *
         Tm;
}

/// The body's 6x6 mass matrix on its node's DOFs: kinetic energy (1/2) v_cg^T m v_cg +
/// (1/2) w^T J w with v_cg = E(c) (u, r), so M = E^T blockdiag(m I, J) E.
template <class T>
Matrix6<T> BodyMassMatrix(const NetworkBody<T>& b) {
  // E^T diag(m I, J) E with E = RigidLink(c) = [I, -S; 0, I], S = [c]x (S^T = -S), written
  // out: [m I, -m S; m S, J - m S S] with -S S = |c|^2 I - c c^T (a 6x6 dual product costs
  // 15 x more).
  const T zero = b.m * 0.0;
  const Vector3<T> c(b.c(0) + zero, b.c(1) + zero, b.c(2) + zero);
  const Matrix3<T> S = Skew(c);
  Matrix3<T> J;
  J << b.Jxx, b.Jxy, b.Jxz, b.Jxy, b.Jyy, b.Jyz, b.Jxz, b.Jyz, b.Jzz;
  const T c2 = c.squaredNorm();
  Matrix6<T> M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      M(i, j) = i == j ? b.m + zero : zero;
      M(i, j + 3) = -b.m * S(i, j) + zero;
      M(i + 3, j) = b.m * S(i, j) + zero;
      M(i + 3, j + 3) = J(i, j) + b.m * ((i == j ? c2 : zero) - c(i) * c(j)) + zero;
    }
  return M;
}

/// The templates above instantiated once, in core/network/network.cpp (core/scalars.hpp).
#define HOLZER_NETWORK_INSTANCES(EXTERN, T)                                                     \
  EXTERN template MemberGeometry<T> Geometry(const Network<T>&, int);                           \
  EXTERN template Matrix12<T> MemberTransformation(const Network<T>&, int,                      \
                                                   const MemberGeometry<T>&);                   \
  EXTERN template Matrix12<T> MemberGlobalStiffness(const Network<T>&, int, const T&);          \
  EXTERN template Matrix6<T> BodyMassMatrix(const NetworkBody<T>&);                             \
  EXTERN template Matrix6<T> EndTransformation(const Matrix3<T>&, const Vector3<T>&, const T&); \
  EXTERN template TailGeometry<T> TailFrame(const Network<T>&, int);                            \
  EXTERN template Matrix6<T> TailTransformation(const Network<T>&, int, const TailGeometry<T>&);
HOLZER_EXTERN_INSTANCES(HOLZER_NETWORK_INSTANCES)

/// A copy of the network on Dual with the named parameters seeded as directions
/// first .. first + names.size() - 1 of n_directions.
Network<Dual> SeedParameters(const Network<double>& net, const std::vector<std::string>& names,
                             int n_directions, int first_direction = 0);

/// The network on Dual with named parameters seeded as SeedParameters does, by the names that
/// address the model: a network's own (SeedParameters on it), or those of the file it came from
/// (a planar file's member.L, body.kw: LoadedModel::Seeder, core/io/loaded_model.hpp).
using NetworkSeeder = std::function<Network<Dual>(const std::vector<std::string>& names,
                                                  int n_directions, int first_direction)>;

/// The network without its members (everything else copied): the start of a network whose
/// members are rebuilt (split, subdivided) without copying the old ones first.
template <class T>
Network<T> WithoutMembers(const Network<T>& net) {
  Network<T> out;
  out.name = net.name;
  out.units = net.units;
  out.nodes = net.nodes;
  out.bodies = net.bodies;
  out.springs = net.springs;
  out.dampers = net.dampers;
  out.supports = net.supports;
  out.tails = net.tails;
  out.solved = net.solved;
  out.actuators = net.actuators;
  out.sensors = net.sensors;
  out.controllers = net.controllers;
  return out;
}

/// The first damping element of the network ("member 'beam' (cx)", "spring 'mount' (cz)",
/// "damper 'strut'", "controller 'loop' (feedback)"), or "" when it has none: a damped or
/// controlled network's roots are complex (core/network/damped_network.hpp), the undamped
/// solver refuses it.
std::string FirstDamping(const Network<double>& net);

/// The network with every damping property and controller gain times t: 0 gives its undamped,
/// open-loop counterpart (the continuation of core/network/damped_network.hpp ramps t from 0
/// to 1).
Network<double> ScaledDamping(const Network<double>& net, double t);
inline Network<double> WithoutDamping(const Network<double>& net) {
  return ScaledDamping(net, 0.0);
}

/// SeedParameters on net as a NetworkSeeder.
NetworkSeeder OwnParameters(const Network<double>& net);

/// `seed`, or without one OwnParameters(net), after checking that it knows `names` (throws
/// std::invalid_argument naming the known ones for an unknown name).
NetworkSeeder CheckedSeeder(const Network<double>& net, const NetworkSeeder& seed,
                            const std::vector<std::string>& names);

template <class T>
template <class U>
Network<U> Network<T>::Cast() const {
  auto v3 = [](const Vector3<T>& v) {
    return Vector3<U>(ScalarCast<U>(v(0)), ScalarCast<U>(v(1)), ScalarCast<U>(v(2)));
  };
  Network<U> out;
  out.name = name;
  out.units = units;
  out.supports = supports;
  out.solved = solved;
  // Reserved: an entity on duals is kilobytes, a reallocation copies them all.
  out.nodes.reserve(nodes.size());
  out.members.reserve(members.size());
  out.bodies.reserve(bodies.size());
  out.springs.reserve(springs.size());
  out.tails.reserve(tails.size());
  for (const auto& n : nodes) out.nodes.push_back({n.name, v3(n.x)});
  for (const auto& m : members)
    out.members.push_back({m.name, m.node_a, m.node_b,
                           MapSection<U>(m.section, [](const T& v) { return ScalarCast<U>(v); }),
                           v3(m.ref), v3(m.offset_a), v3(m.offset_b)});
  for (const auto& b : bodies)
    out.bodies.push_back({b.name, b.node, ScalarCast<U>(b.m), ScalarCast<U>(b.Jxx),
                          ScalarCast<U>(b.Jyy), ScalarCast<U>(b.Jzz), ScalarCast<U>(b.Jxy),
                          ScalarCast<U>(b.Jxz), ScalarCast<U>(b.Jyz), v3(b.c)});
  for (const auto& s : springs) {
    Vector6<U> k, c;
    for (int i = 0; i < 6; ++i) k(i) = ScalarCast<U>(s.k(i)), c(i) = ScalarCast<U>(s.c(i));
    out.springs.push_back({s.name, s.node, k, c});
  }
  for (const auto& d : dampers)
    out.dampers.push_back({d.name, d.node_a, d.node_b, ScalarCast<U>(d.c)});
  out.actuators = actuators;
  out.sensors = sensors;
  for (const auto& c : controllers)
    out.controllers.push_back(
        {c.name, c.actuator, c.sensor, ScalarCast<U>(c.gain), ScalarCast<U>(c.tau)});
  for (const auto& t : tails)
    out.tails.push_back({t.name, t.node, v3(t.direction),
                         MapSection<U>(t.section, [](const T& v) { return ScalarCast<U>(v); }),
                         v3(t.ref), v3(t.offset)});
  return out;
}

extern template struct Network<double>;
extern template struct Network<Dual>;

}  // namespace holzer
