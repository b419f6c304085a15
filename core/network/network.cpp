#include "core/network/network.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <tuple>

namespace holzer {

namespace {

struct NamedScalar {
  std::string name;
  int kind;  // 0 node, 1 member, 2 body, 3 spring, 4 tail, 5 damper, 6 controller
  int index;
  int field;
};

const char* const kNodeFields[] = {"x", "y", "z"};
const char* const kMemberFields[] = {
    "EA",  "GJ",    "EIx",     "EIy",   "m",       "Ip",  "F0",    "kGAx",   "kGAy",  "rIx",
    "rIy", "phi_a", "omega_a", "phi_t", "omega_t", "kx",  "ky",    "kz",     "krz",   "Gx",
    "Gy",  "cx",    "cy",      "cz",    "crz",     "eta", "gamma", "zeta_a", "zeta_t"};
constexpr int kMemberFieldCount = sizeof(kMemberFields) / sizeof(kMemberFields[0]);
const char* const kBodyFields[] = {"m", "Jxx", "Jyy", "Jzz", "Jxy", "Jxz", "Jyz", "cx", "cy", "cz"};
const char* const kSpringFields[] = {"kx", "ky", "kz", "krx", "kry", "krz",
                                     "cx", "cy", "cz", "crx", "cry", "crz"};

template <class T>
T* Field(Network<T>& net, int kind, int index, int field) {
  switch (kind) {
    case 0:
      return &net.nodes[index].x(field);
    case 1:
    case 4: {
      Section<T>& s = kind == 1 ? net.members[index].section : net.tails[index].section;
      T* f[] = {&s.EA,   &s.GJ,  &s.EIx,   &s.EIy,    &s.m,       &s.Ip,    &s.F0,      &s.kGAx,
                &s.kGAy, &s.rIx, &s.rIy,   &s.phi_a,  &s.omega_a, &s.phi_t, &s.omega_t, &s.kx,
                &s.ky,   &s.kz,  &s.krz,   &s.Gx,     &s.Gy,      &s.cx,    &s.cy,      &s.cz,
                &s.crz,  &s.eta, &s.gamma, &s.zeta_a, &s.zeta_t};
      static_assert(sizeof(f) / sizeof(f[0]) == kMemberFieldCount);
      return f[field];
    }
    case 2: {
      NetworkBody<T>& b = net.bodies[index];
      T* f[] = {&b.m, &b.Jxx, &b.Jyy, &b.Jzz, &b.Jxy, &b.Jxz, &b.Jyz, &b.c(0), &b.c(1), &b.c(2)};
      return f[field];
    }
    case 3:
      return field < 6 ? &net.springs[index].k(field) : &net.springs[index].c(field - 6);
    case 5:
      return &net.dampers[index].c;
    default:  // 6
      return field == 0 ? &net.controllers[index].gain : &net.controllers[index].tau;
  }
}

template <class T>
std::vector<NamedScalar> AllParameters(const Network<T>& net) {
  std::vector<NamedScalar> out;
  for (size_t i = 0; i < net.nodes.size(); ++i)
    for (int f = 0; f < 3; ++f)
      out.push_back({net.nodes[i].name + "." + kNodeFields[f], 0, static_cast<int>(i), f});
  for (size_t i = 0; i < net.members.size(); ++i)
    for (int f = 0; f < kMemberFieldCount; ++f)
      out.push_back({net.members[i].name + "." + kMemberFields[f], 1, static_cast<int>(i), f});
  for (size_t i = 0; i < net.bodies.size(); ++i)
    for (int f = 0; f < 10; ++f)
      out.push_back({net.bodies[i].name + "." + kBodyFields[f], 2, static_cast<int>(i), f});
  for (size_t i = 0; i < net.springs.size(); ++i)
    for (int f = 0; f < 12; ++f)
      out.push_back({net.springs[i].name + "." + kSpringFields[f], 3, static_cast<int>(i), f});
  for (size_t i = 0; i < net.dampers.size(); ++i)
    out.push_back({net.dampers[i].name + ".c", 5, static_cast<int>(i), 0});
  for (size_t i = 0; i < net.tails.size(); ++i)
    for (int f = 0; f < kMemberFieldCount; ++f)
      out.push_back({net.tails[i].name + "." + kMemberFields[f], 4, static_cast<int>(i), f});
  for (size_t i = 0; i < net.controllers.size(); ++i)
    for (int f = 0; f < 2; ++f)
      out.push_back(
          {net.controllers[i].name + (f == 0 ? ".gain" : ".tau"), 6, static_cast<int>(i), f});
  return out;
}

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) text += (i ? ", " : "") + names[i];
  return text;
}

std::string SolvedDofNames(const std::array<bool, 6>& solved) {
  std::vector<std::string> names;
  for (int k = 0; k < 6; ++k)
    if (solved[k]) names.push_back(kNodeDofNames[k]);
  return names.empty() ? "none" : Join(names);
}

}  // namespace

MotionSet SolvedMotions(const std::array<bool, 6>& solved, const Matrix12<double>& Tm,
                        bool* coupled) {
  MotionSet out{};
  if (coupled != nullptr) *coupled = false;
  // Per row of T, its largest entry on solved and on unsolved node DOFs.
  std::array<double, 12> in_rows{}, out_rows{};
  for (int c = 0; c < 12; ++c) {
    std::array<double, 12>& rows = solved[c % 6] ? in_rows : out_rows;
    for (int r = 0; r < 12; ++r) rows[r] = std::max(rows[r], std::abs(Tm(r, c)));
  }
  for (int p = 0; p < kMemberMotions; ++p) {
    const MotionDofs sel = MotionSelection(static_cast<MemberMotion>(p));
    double in = 0.0, out_of = 0.0;
    for (int r = 0; r < sel.size; ++r) {
      in = std::max(in, in_rows[sel.index[r]]);
      out_of = std::max(out_of, out_rows[sel.index[r]]);
    }
    const double tiny = 1e-9 * std::max(in, out_of);
    out[p] = in > tiny;
    if (coupled != nullptr && out[p] && out_of > tiny) *coupled = true;
  }
  return out;
}

MotionSet SolvedMotions(const Network<double>& net, int member) {
  if (net.solved == kAllNodeDofs) return kAllMotions;
  return SolvedMotions(net.solved, MemberTransformation(net, member, Geometry(net, member)));
}

template <class T>
MotionSet TailSolvedMotions(const Network<T>& net, int tail, bool* coupled) {
  if (coupled != nullptr) *coupled = false;
  if (net.solved == kAllNodeDofs) return kAllMotions;
  const Matrix6<T> Tt = TailTransformation(net, tail, TailFrame(net, tail));
  Matrix12<double> T2 = Matrix12<double>::Zero();  // both "ends" at the start
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) T2(r, c) = T2(r + 6, c + 6) = Value(Tt(r, c));
  return SolvedMotions(net.solved, T2, coupled);
}
template MotionSet TailSolvedMotions(const Network<double>&, int, bool*);
template MotionSet TailSolvedMotions(const Network<Dual>&, int, bool*);

template <class T>
int Network<T>::FindNode(const std::string& node_name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == node_name) return static_cast<int>(i);
  return -1;
}

template <class T>
int Network<T>::FindMember(const std::string& member_name) const {
  for (size_t i = 0; i < members.size(); ++i)
    if (members[i].name == member_name) return static_cast<int>(i);
  return -1;
}

template <class T>
std::vector<std::string> Network<T>::ParameterNames() const {
  std::vector<std::string> names;
  for (const NamedScalar& p : AllParameters(*this)) names.push_back(p.name);
  return names;
}

template <class T>
T& Network<T>::Parameter(const std::string& parameter_name) {
  for (const NamedScalar& p : AllParameters(*this))
    if (p.name == parameter_name) return *Field(*this, p.kind, p.index, p.field);
  throw std::invalid_argument("unknown parameter '" + parameter_name +
                              "'; known: " + Join(ParameterNames()));
}

template <class T>
const T& Network<T>::Parameter(const std::string& parameter_name) const {
  return const_cast<Network<T>*>(this)->Parameter(parameter_name);
}

template <class T>
void Network<T>::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  auto finite = [](const T& v) { return std::isfinite(Value(v)); };
  std::set<std::string> names;
  auto unique = [&](const std::string& name, const char* what) {
    if (name.empty()) fail(std::string(what) + ": expected a name, got an empty one");
    if (!names.insert(name).second) fail(std::string(what) + " '" + name + "': name repeats");
  };
  if (solved == std::array<bool, 6>{}) fail("network '" + name + "': no DOF is solved");
  std::set<std::string> node_names;
  for (const auto& n : nodes) {
    if (!node_names.insert(n.name).second) fail("node '" + n.name + "': name repeats");
    for (int i = 0; i < 3; ++i)
      if (!finite(n.x(i))) fail("node '" + n.name + "': expected finite coordinates");
  }
  const int n_nodes = static_cast<int>(nodes.size());
  std::vector<int> touched(nodes.size(), 0);
  for (const auto& m : members) {
    unique(m.name, "member");
    const std::string where = "member '" + m.name + "'";
    if (m.node_a < 0 || m.node_a >= n_nodes || m.node_b < 0 || m.node_b >= n_nodes)
      fail(where + ": node index out of range");
    if (m.node_a == m.node_b) fail(where + ": expected two different nodes");
    ++touched[m.node_a], ++touched[m.node_b];
    const Vector3<T> axis = nodes[m.node_b].x + m.offset_b - nodes[m.node_a].x - m.offset_a;
    const double L = std::sqrt(Value(axis.dot(axis)));
    if (!(L > 0.0) || !std::isfinite(L)) fail(where + ": expected end points apart (length > 0)");
    const Vector3<T> ez = axis / T(L);
    const double ref = std::sqrt(Value(m.ref.dot(m.ref)));
    const Vector3<T> normal = m.ref - m.ref.dot(ez) * ez;
    if (!(ref > 0.0) || std::sqrt(Value(normal.dot(normal))) < 1e-6 * ref)
      fail(where + ": expected a reference vector not along the member axis");
    // The motions solved (all in 3-D); a plane network's members must lie in its plane.
    MotionSet solved_motions = kAllMotions;
    if (solved != kAllNodeDofs) {
      const int index = static_cast<int>(&m - members.data());
      const Matrix12<T> Tm = MemberTransformation(*this, index, Geometry(*this, index));
      Matrix12<double> values;
      for (int r = 0; r < 12; ++r)
        for (int c = 0; c < 12; ++c) values(r, c) = Value(Tm(r, c));
      bool coupled = false;
      solved_motions = SolvedMotions(solved, values, &coupled);
      if (coupled)
        fail(where + ": lies out of the plane of the DOFs the network solves (" +
             SolvedDofNames(solved) + "): a motion of it moves both solved and unsolved DOFs");
    }
    auto needed = [&](std::initializer_list<MemberMotion> of) {
      for (const MemberMotion p : of)
        if (solved_motions[static_cast<int>(p)]) return true;
      return false;
    };
    const Section<T>& s = m.section;
    using M = MemberMotion;
    const std::tuple<const char*, T, bool> positive[] = {{"EA", s.EA, needed({M::kAxial})},
                                                         {"GJ", s.GJ, needed({M::kTorsion})},
                                                         {"EIx", s.EIx, needed({M::kBendingX})},
                                                         {"EIy", s.EIy, needed({M::kBendingY})}};
    for (const auto& [key, v, in_problem] : positive) {
      if (in_problem && (!(Value(v) > 0.0) || !finite(v)))
        fail(where + ": expected " + key + " > 0 (finite), got " + std::to_string(Value(v)));
      if (!in_problem && (!(Value(v) >= 0.0) || !finite(v)))
        fail(where + ": expected " + key + " >= 0 (finite; its motion is not solved), got " +
             std::to_string(Value(v)));
    }
    // m = 0 or Ip = 0: a massless member, exact as its static stiffness in those motions.
    const std::pair<const char*, T> non_negative[] = {
        {"m", s.m},     {"Ip", s.Ip},   {"kGAx", s.kGAx},  {"kGAy", s.kGAy}, {"rIx", s.rIx},
        {"rIy", s.rIy}, {"kx", s.kx},   {"ky", s.ky},      {"kz", s.kz},     {"krz", s.krz},
        {"Gx", s.Gx},   {"Gy", s.Gy},   {"cx", s.cx},      {"cy", s.cy},     {"cz", s.cz},
        {"crz", s.crz}, {"eta", s.eta}, {"gamma", s.gamma}};
    for (const auto& [key, v] : non_negative)
      if (!(Value(v) >= 0.0) || !finite(v))
        fail(where + ": expected " + key + " >= 0 (finite), got " + std::to_string(Value(v)));
    if (!finite(s.F0)) fail(where + ": expected a finite F0");
    for (auto [phi, omega, pn, on] : {std::tuple{s.phi_a, s.omega_a, "phi_a", "omega_a"},
                                      std::tuple{s.phi_t, s.omega_t, "phi_t", "omega_t"}}) {
      if (!(Value(omega) >= 0.0) || !finite(omega))
        fail(where + ": expected " + on + " >= 0 (finite; 0: no appendage), got " +
             std::to_string(Value(omega)));
      if (!(Value(phi) >= 0.0 && Value(phi) < 1.0))
        fail(where + ": expected the appendage fraction 0 <= " + pn + " < 1, got " +
             std::to_string(Value(phi)));
      if (Value(phi) > 0.0 && !(Value(omega) > 0.0))
        fail(where + ": an appendage (" + pn + " > 0) needs its natural frequency " + on + " > 0");
    }
    for (auto [zeta, omega, zn, on] : {std::tuple{s.zeta_a, s.omega_a, "zeta_a", "omega_a"},
                                       std::tuple{s.zeta_t, s.omega_t, "zeta_t", "omega_t"}}) {
      if (!(Value(zeta) >= 0.0 && Value(zeta) < 1.0))
        fail(where + ": expected the absorbers' damping ratio 0 <= " + zn +
             " < 1 (overdamped absorbers are not provided), got " + std::to_string(Value(zeta)));
      if (Value(zeta) > 0.0 && !(Value(omega) > 0.0))
        fail(where + ": absorber damping " + zn + " > 0 needs an appendage (" + on + " > 0)");
    }
    if ((Value(s.rIx) > 0.0 && !(Value(s.kGAx) > 0.0)) ||
        (Value(s.rIy) > 0.0 && !(Value(s.kGAy) > 0.0)))
      fail(where +
           ": rotary inertia rIx / rIy needs the Timoshenko member: give kGAx / kGAy "
           "> 0 too (a Rayleigh beam, rotary inertia without shear, is not provided)");
    if (Value(s.F0) != 0.0 && (Value(s.kGAx) > 0.0 || Value(s.kGAy) > 0.0))
      fail(where +
           ": an axial preload F0 with Timoshenko shear (kGAx, kGAy > 0) is not "
           "provided: the preloaded member is Euler-Bernoulli");
    for (auto [kGA, k, G, plane] :
         {std::tuple{s.kGAx, s.kx, s.Gx, "x"}, std::tuple{s.kGAy, s.ky, s.Gy, "y"}})
      if (Value(kGA) > 0.0 && (Value(k) > 0.0 || Value(G) > 0.0))
        fail(where + ": a foundation k" + plane + " / G" + plane + " with Timoshenko shear kGA" +
             plane +
             " > 0 is not provided: the member on a foundation is Euler-Bernoulli in that plane");
  }
  for (int i = 0; i < n_nodes; ++i)
    if (!touched[i]) fail("node '" + nodes[i].name + "': no member touches it");
  for (const auto& b : bodies) {
    unique(b.name, "body");
    const std::string where = "body '" + b.name + "'";
    if (b.node < 0 || b.node >= n_nodes) fail(where + ": node index out of range");
    if (!(Value(b.m) >= 0.0) || !finite(b.m)) fail(where + ": expected m >= 0 (finite)");
    Eigen::Matrix3d J;
    J << Value(b.Jxx), Value(b.Jxy), Value(b.Jxz), Value(b.Jxy), Value(b.Jyy), Value(b.Jyz),
        Value(b.Jxz), Value(b.Jyz), Value(b.Jzz);
    if (!J.allFinite()) fail(where + ": expected a finite inertia tensor");
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues();
    if (ev.minCoeff() < -1e-12 * std::max(1.0, ev.cwiseAbs().maxCoeff()))
      fail(where + ": expected a positive semi-definite inertia tensor (eigenvalues " +
           std::to_string(ev(0)) + ", " + std::to_string(ev(1)) + ", " + std::to_string(ev(2)) +
           ")");
    for (int i = 0; i < 3; ++i)
      if (!finite(b.c(i))) fail(where + ": expected a finite c.g. offset");
    const Matrix6<T> M = BodyMassMatrix(b);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c)
        if (solved[r] && !solved[c] && Value(M(r, c)) != 0.0)
          fail(where + ": its inertia couples the solved DOF " + kNodeDofNames[r] +
               " to the unsolved " + kNodeDofNames[c] + " (the network solves " +
               SolvedDofNames(solved) + "): put its c.g. and principal axes in the plane");
  }
  for (const auto& s : springs) {
    unique(s.name, "spring");
    if (s.node < 0 || s.node >= n_nodes) fail("spring '" + s.name + "': node index out of range");
    for (int i = 0; i < 6; ++i) {
      if (!(Value(s.k(i)) >= 0.0) || !finite(s.k(i)))
        fail("spring '" + s.name + "': expected stiffnesses >= 0 (finite)");
      if (!solved[i] && Value(s.k(i)) != 0.0)
        fail("spring '" + s.name + "': a stiffness on " + kNodeDofNames[i] +
             ", which the network does not solve (it solves " + SolvedDofNames(solved) + ")");
      if (!(Value(s.c(i)) >= 0.0) || !finite(s.c(i)))
        fail("spring '" + s.name + "': expected dashpots c >= 0 (finite)");
      if (!solved[i] && Value(s.c(i)) != 0.0)
        fail("spring '" + s.name + "': a dashpot on " + kNodeDofNames[i] +
             ", which the network does not solve (it solves " + SolvedDofNames(solved) + ")");
    }
  }
  for (const auto& d : dampers) {
    unique(d.name, "damper");
    const std::string where = "damper '" + d.name + "'";
    if (d.node_a < 0 || d.node_a >= n_nodes || d.node_b < 0 || d.node_b >= n_nodes)
      fail(where + ": node index out of range");
    if (!(Value(d.c) >= 0.0) || !finite(d.c)) fail(where + ": expected c >= 0 (finite)");
    const Vector3<T> e = nodes[d.node_b].x - nodes[d.node_a].x;
    if (!(std::sqrt(Value(e.dot(e))) > 0.0))
      fail(where +
           ": expected its two nodes at distinct positions (it acts along the line "
           "between them)");
  }
  // A point actuator's or sensor's direction: finite, nonzero, within the solved DOFs.
  const auto point = [&](const std::string& where, int node, const Eigen::Vector3d& e,
                         bool rotational) {
    if (node < 0 || node >= n_nodes) fail(where + ": node index out of range");
    if (!e.allFinite() || !(e.norm() > 0.0)) fail(where + ": expected a finite, nonzero direction");
    for (int k = 0; k < 3; ++k)
      if (e(k) != 0.0 && !solved[(rotational ? 3 : 0) + k])
        fail(where + ": its direction has a component along " +
             kNodeDofNames[(rotational ? 3 : 0) + k] + ", which this network does not solve");
  };
  for (const NetworkActuator& a : actuators) {
    unique(a.name, "actuator");
    point("actuator '" + a.name + "'", a.node, a.direction, a.torque);
  }
  for (const NetworkSensor& s : sensors) {
    unique(s.name, "sensor");
    point("sensor '" + s.name + "'", s.node, s.direction, s.rotation);
    if (s.derivative < 0 || s.derivative > 2)
      fail("sensor '" + s.name +
           "': expected the derivative 0 (displacement), 1 (velocity) or 2 (acceleration), got " +
           std::to_string(s.derivative));
  }
  for (const auto& c : controllers) {
    unique(c.name, "controller");
    const std::string where = "controller '" + c.name + "'";
    if (c.actuator < 0 || c.actuator >= static_cast<int>(actuators.size()))
      fail(where + ": actuator index out of range");
    if (c.sensor < 0 || c.sensor >= static_cast<int>(sensors.size()))
      fail(where + ": sensor index out of range");
    if (!finite(c.gain)) fail(where + ": expected a finite gain");
    if (!(Value(c.tau) >= 0.0) || !finite(c.tau))
      fail(where + ": expected a delay tau >= 0 (finite), got " + std::to_string(Value(c.tau)));
  }
  for (size_t i = 0; i < tails.size(); ++i) {
    const NetworkTail<T>& t = tails[i];
    unique(t.name, "tail");
    const std::string where = "tail '" + t.name + "'";
    if (t.node < 0 || t.node >= n_nodes) fail(where + ": node index out of range");
    for (int k = 0; k < 3; ++k)
      if (!finite(t.direction(k)) || !finite(t.ref(k)) || !finite(t.offset(k)))
        fail(where + ": expected a finite direction, reference vector and offset");
    const double d = std::sqrt(Value(t.direction.dot(t.direction)));
    if (!(d > 0.0)) fail(where + ": expected a direction (a nonzero vector)");
    const Vector3<T> ez = t.direction / T(d);
    const Vector3<T> normal = t.ref - t.ref.dot(ez) * ez;
    const double ref = std::sqrt(Value(t.ref.dot(t.ref)));
    if (!(ref > 0.0) || std::sqrt(Value(normal.dot(normal))) < 1e-6 * ref)
      fail(where + ": expected a reference vector not along the tail's direction");
    bool coupled = false;
    const MotionSet motions = TailSolvedMotions(*this, static_cast<int>(i), &coupled);
    if (coupled)
      fail(where + ": lies out of the plane of the DOFs the network solves (" +
           SolvedDofNames(solved) + ")");
    const Section<T>& s = t.section;
    using M = MemberMotion;
    auto solved_motion = [&](M p) { return motions[static_cast<int>(p)]; };
    const std::tuple<const char*, T, bool> positive[] = {
        {"EA", s.EA, solved_motion(M::kAxial)},
        {"GJ", s.GJ, solved_motion(M::kTorsion)},
        {"EIx", s.EIx, solved_motion(M::kBendingX)},
        {"EIy", s.EIy, solved_motion(M::kBendingY)},
        {"m", s.m,
         solved_motion(M::kBendingX) || solved_motion(M::kBendingY) || solved_motion(M::kAxial)},
        {"Ip", s.Ip, solved_motion(M::kTorsion)}};
    for (const auto& [key, v, in_problem] : positive)
      if ((in_problem && !(Value(v) > 0.0)) || !(Value(v) >= 0.0) || !finite(v))
        fail(where + ": expected " + key + (in_problem ? " > 0" : " >= 0") + " (finite), got " +
             std::to_string(Value(v)));
    for (const auto& [key, v] :
         {std::pair<const char*, T>{"kx", s.kx}, {"ky", s.ky}, {"kz", s.kz}, {"krz", s.krz}})
      if (!(Value(v) >= 0.0) || !finite(v))
        fail(where + ": expected " + key + " >= 0 (finite), got " + std::to_string(Value(v)));
    for (const auto& [key, v] : {std::pair<const char*, T>{"F0", s.F0},
                                 {"kGAx", s.kGAx},
                                 {"kGAy", s.kGAy},
                                 {"rIx", s.rIx},
                                 {"rIy", s.rIy},
                                 {"phi_a", s.phi_a},
                                 {"omega_a", s.omega_a},
                                 {"phi_t", s.phi_t},
                                 {"omega_t", s.omega_t},
                                 {"Gx", s.Gx},
                                 {"Gy", s.Gy},
                                 {"cx", s.cx},
                                 {"cy", s.cy},
                                 {"cz", s.cz},
                                 {"crz", s.crz},
                                 {"eta", s.eta},
                                 {"gamma", s.gamma},
                                 {"zeta_a", s.zeta_a},
                                 {"zeta_t", s.zeta_t}})
      if (Value(v) != 0.0)
        fail(where + ": " + key +
             " is not provided on a tail (an Euler-Bernoulli member on Winkler foundations "
             "without preload, appendage or damping)");
  }
  std::vector<int> supported(nodes.size(), 0);
  for (const auto& s : supports) {
    if (s.node < 0 || s.node >= n_nodes) fail("support: node index out of range");
    if (supported[s.node]++) fail("node '" + nodes[s.node].name + "': supported twice");
  }
}

Network<Dual> SeedParameters(const Network<double>& net, const std::vector<std::string>& names,
                             int n_directions, int first_direction) {
  if (n_directions > kMaxDerivatives)
    throw std::invalid_argument("SeedParameters: " + std::to_string(n_directions) +
                                " directions, a Dual holds at most " +
                                std::to_string(kMaxDerivatives) + " (seed in chunks)");
  if (first_direction < 0 || first_direction + static_cast<int>(names.size()) > n_directions)
    throw std::invalid_argument("SeedParameters: " + std::to_string(names.size()) +
                                " parameters do not fit in " + std::to_string(n_directions) +
                                " directions from " + std::to_string(first_direction));
  Network<Dual> out = net.Cast<Dual>();
  for (const NamedScalar& p : AllParameters(out))
    Field(out, p.kind, p.index, p.field)->derivatives() = DualVector::Zero(n_directions);
  for (NetworkMember<Dual>& m : out.members)  // geometry that is not a parameter
    for (int i = 0; i < 3; ++i)
      for (Dual* v : {&m.ref(i), &m.offset_a(i), &m.offset_b(i)})
        v->derivatives() = DualVector::Zero(n_directions);
  for (NetworkTail<Dual>& t : out.tails)
    for (int i = 0; i < 3; ++i)
      for (Dual* v : {&t.direction(i), &t.ref(i), &t.offset(i)})
        v->derivatives() = DualVector::Zero(n_directions);
  for (size_t i = 0; i < names.size(); ++i)
    out.Parameter(names[i]).derivatives()(first_direction + static_cast<int>(i)) = 1.0;
  return out;
}

std::string FirstDamping(const Network<double>& net) {
  for (const NetworkMember<double>& m : net.members) {
    const Section<double>& s = m.section;
    const std::pair<const char*, double> fields[] = {
        {"cx", s.cx},   {"cy", s.cy},       {"cz", s.cz},         {"crz", s.crz},
        {"eta", s.eta}, {"gamma", s.gamma}, {"zeta_a", s.zeta_a}, {"zeta_t", s.zeta_t}};
    for (const auto& [key, v] : fields)
      if (v != 0.0) return "member '" + m.name + "' (" + key + ")";
  }
  for (const NetworkSpring<double>& s : net.springs)
    for (int k = 0; k < 6; ++k)
      if (s.c(k) != 0.0) return "spring '" + s.name + "' (" + kSpringFields[6 + k] + ")";
  for (const NetworkDamper<double>& d : net.dampers)
    if (d.c != 0.0) return "damper '" + d.name + "'";
  for (const NetworkController<double>& c : net.controllers)
    if (c.gain != 0.0) return "controller '" + c.name + "' (feedback)";
  return "";
}

Network<double> ScaledDamping(const Network<double>& net, double t) {
  Network<double> out = net;
  for (NetworkMember<double>& m : out.members)
    for (double* v : {&m.section.cx, &m.section.cy, &m.section.cz, &m.section.crz, &m.section.eta,
                      &m.section.gamma, &m.section.zeta_a, &m.section.zeta_t})
      *v *= t;
  for (NetworkSpring<double>& s : out.springs) s.c *= t;
  for (NetworkDamper<double>& d : out.dampers) d.c *= t;
  for (NetworkController<double>& c : out.controllers) c.gain *= t;
  return out;
}

NetworkSeeder OwnParameters(const Network<double>& net) {
  return [net](const std::vector<std::string>& names, int n_directions, int first_direction) {
    return SeedParameters(net, names, n_directions, first_direction);
  };
}

NetworkSeeder CheckedSeeder(const Network<double>& net, const NetworkSeeder& seed,
                            const std::vector<std::string>& names) {
  NetworkSeeder seeder = seed ? seed : OwnParameters(net);
  // Seeding throws on an unknown name; in chunks, as a Dual holds kMaxDerivatives directions.
  for (size_t c0 = 0; c0 < names.size(); c0 += kMaxDerivatives) {
    const std::vector<std::string> part(
        names.begin() + c0, names.begin() + std::min(names.size(), c0 + kMaxDerivatives));
    seeder(part, static_cast<int>(part.size()), 0);
  }
  return seeder;
}

template struct Network<double>;
template struct Network<Dual>;
HOLZER_INSTANTIATE(HOLZER_NETWORK_INSTANCES, double)
HOLZER_INSTANTIATE(HOLZER_NETWORK_INSTANCES, Dual)

}  // namespace holzer
