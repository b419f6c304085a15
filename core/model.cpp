#include "core/model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

namespace holzer {

SupportKind ParseSupportKind(const std::string& text) {
  if (text == "clamped") return SupportKind::kClamped;
  if (text == "pinned") return SupportKind::kPinned;
  if (text == "sliding") return SupportKind::kSliding;
  if (text == "free") return SupportKind::kFree;
  throw std::invalid_argument("expected a support kind (clamped, pinned, sliding, free), got '" +
                              text + "'");
}

const char* ToString(SupportKind kind) {
  switch (kind) {
    case SupportKind::kClamped:
      return "clamped";
    case SupportKind::kPinned:
      return "pinned";
    case SupportKind::kSliding:
      return "sliding";
    case SupportKind::kFree:
      return "free";
  }
  return "?";
}

template <class T>
int Model<T>::AddNode(const std::string& node_name) {
  const int found = FindNode(node_name);
  if (found >= 0) return found;
  nodes.push_back(node_name);
  return static_cast<int>(nodes.size()) - 1;
}

template <class T>
int Model<T>::FindNode(const std::string& node_name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i] == node_name) return static_cast<int>(i);
  return -1;
}

template <class T>
std::vector<std::string> Model<T>::ParameterNames() const {
  std::vector<std::string> names;
  for (const Member<T>& m : members)
    for (const char* p : {"L", "EI", "m", "k", "F0", "G"}) names.push_back(m.name + "." + p);
  for (const Body<T>& b : bodies)
    for (const char* p : {"m", "J", "rL", "rR", "kw", "kt"}) names.push_back(b.name + "." + p);
  for (const Tail<T>& t : tails)
    for (const char* p : {"EI", "m", "k"}) names.push_back(t.name + "." + p);
  return names;
}

namespace {
template <class T, class ModelT>
T* FindParameter(ModelT& model, const std::string& parameter_name) {
  const size_t dot = parameter_name.rfind('.');
  if (dot == std::string::npos) return nullptr;
  const std::string owner = parameter_name.substr(0, dot);
  const std::string property = parameter_name.substr(dot + 1);
  for (auto& m : model.members) {
    if (m.name != owner) continue;
    if (property == "L") return &m.beam.L;
    if (property == "EI") return &m.beam.EI;
    if (property == "m") return &m.beam.m;
    if (property == "k") return &m.beam.k;
    if (property == "F0") return &m.beam.F0;
    if (property == "G") return &m.beam.G;
    return nullptr;
  }
  for (auto& b : model.bodies) {
    if (b.name != owner) continue;
    if (property == "m") return &b.body.m;
    if (property == "J") return &b.body.J;
    if (property == "kw") return &b.body.kw;
    if (property == "kt") return &b.body.kt;
    if (property == "rL") return &b.body.rL;
    if (property == "rR") return &b.body.rR;
    return nullptr;
  }
  for (auto& t : model.tails) {
    if (t.name != owner) continue;
    if (property == "EI") return &t.EI;
    if (property == "m") return &t.m;
    if (property == "k") return &t.k;
    return nullptr;
  }
  return nullptr;
}

template <class T>
[[noreturn]] void ThrowUnknownParameter(const Model<T>& model, const std::string& name) {
  std::ostringstream os;
  os << "unknown parameter '" << name << "': expected NAME.PROPERTY, one of";
  for (const std::string& n : model.ParameterNames()) os << ' ' << n;
  throw std::invalid_argument(os.str());
}
}  // namespace

template <class T>
T& Model<T>::Parameter(const std::string& parameter_name) {
  T* p = FindParameter<T>(*this, parameter_name);
  if (!p) ThrowUnknownParameter(*this, parameter_name);
  return *p;
}

template <class T>
const T& Model<T>::Parameter(const std::string& parameter_name) const {
  const T* p = FindParameter<const T>(*this, parameter_name);
  if (!p) ThrowUnknownParameter(*this, parameter_name);
  return *p;
}

template <class T>
void Model<T>::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  auto check_positive = [&](const std::string& name, const T& v) {
    if (!(Value(v) > 0.0) || !std::isfinite(Value(v)))
      fail("parameter " + name + ": expected a finite value > 0, got " + std::to_string(Value(v)));
  };
  auto check_non_negative = [&](const std::string& name, const T& v) {
    if (!(Value(v) >= 0.0) || !std::isfinite(Value(v)))
      fail("parameter " + name + ": expected a finite value >= 0, got " + std::to_string(Value(v)));
  };
  const int n_nodes = static_cast<int>(nodes.size());
  std::unordered_set<std::string> seen;
  auto check_unique = [&](const std::string& name) {
    if (name.empty()) fail("a member or body has an empty name");
    if (!seen.insert(name).second)
      fail("name '" + name + "' is used twice: members, bodies and tails need unique names");
  };
  if (members.empty() && tails.empty()) fail("the model has no members and no tails");
  for (const Member<T>& m : members) {
    check_unique(m.name);
    if (m.node_a < 0 || m.node_a >= n_nodes || m.node_b < 0 || m.node_b >= n_nodes)
      fail("member " + m.name + ": node index out of range");
    if (m.node_a == m.node_b) fail("member " + m.name + ": both ends at node " + nodes[m.node_a]);
    check_positive(m.name + ".L", m.beam.L);
    check_positive(m.name + ".EI", m.beam.EI);
    check_non_negative(m.name + ".m", m.beam.m);  // 0: a massless member (static in bending)
    check_non_negative(m.name + ".k", m.beam.k);
    check_non_negative(m.name + ".G", m.beam.G);
    if (!std::isfinite(Value(m.beam.F0)))
      fail("parameter " + m.name + ".F0: expected a finite axial force, got " +
           std::to_string(Value(m.beam.F0)));
  }
  std::vector<int> body_at(n_nodes, 0), support_at(n_nodes, 0);
  for (const Body<T>& b : bodies) {
    check_unique(b.name);
    if (b.node < 0 || b.node >= n_nodes) fail("body " + b.name + ": node index out of range");
    if (++body_at[b.node] > 1) fail("node " + nodes[b.node] + " carries more than one body");
    check_non_negative(b.name + ".m", b.body.m);
    check_non_negative(b.name + ".J", b.body.J);
    check_non_negative(b.name + ".kw", b.body.kw);
    check_non_negative(b.name + ".kt", b.body.kt);
    if (!std::isfinite(Value(b.body.rL)) || !std::isfinite(Value(b.body.rR)))
      fail("body " + b.name + ": offsets rL, rR must be finite");
  }
  std::vector<int> tail_at(2 * n_nodes, 0);
  for (const Tail<T>& t : tails) {
    check_unique(t.name);
    if (t.node < 0 || t.node >= n_nodes) fail("tail " + t.name + ": node index out of range");
    if (t.direction != 1 && t.direction != -1)
      fail("tail " + t.name + ": expected direction +1 (to x -> +inf) or -1 (to x -> -inf), got " +
           std::to_string(t.direction));
    if (++tail_at[2 * t.node + (t.direction > 0)] > 1)
      fail("node " + nodes[t.node] + " carries two tails in the same direction");
    check_positive(t.name + ".EI", t.EI);
    check_positive(t.name + ".m", t.m);
    check_non_negative(t.name + ".k", t.k);
  }
  for (const Support& s : supports) {
    if (s.node < 0 || s.node >= n_nodes) fail("support: node index out of range");
    if (++support_at[s.node] > 1) fail("node " + nodes[s.node] + " has more than one support");
  }
}

Model<Dual> SeedParameters(const Model<double>& model, const std::vector<std::string>& names,
                           int n_directions, int first_direction) {
  if (n_directions > kMaxDerivatives)
    throw std::invalid_argument("SeedParameters: " + std::to_string(n_directions) +
                                " directions, a Dual holds at most " +
                                std::to_string(kMaxDerivatives) + " (seed in chunks)");
  Model<Dual> out = model.Cast<Dual>();
  // Every parameter starts with a zero derivative vector of the common length.
  for (Member<Dual>& m : out.members)
    for (Dual* v : {&m.beam.L, &m.beam.EI, &m.beam.m, &m.beam.k, &m.beam.F0, &m.beam.G})
      v->derivatives() = DualVector::Zero(n_directions);
  for (Body<Dual>& b : out.bodies)
    for (Dual* v : {&b.body.m, &b.body.J, &b.body.rL, &b.body.rR, &b.body.kw, &b.body.kt})
      v->derivatives() = DualVector::Zero(n_directions);
  for (Tail<Dual>& t : out.tails)
    for (Dual* v : {&t.EI, &t.m, &t.k}) v->derivatives() = DualVector::Zero(n_directions);
  if (first_direction < 0 || first_direction + static_cast<int>(names.size()) > n_directions)
    throw std::invalid_argument("SeedParameters: " + std::to_string(names.size()) +
                                " parameters do not fit in " + std::to_string(n_directions) +
                                " directions from " + std::to_string(first_direction));
  for (size_t i = 0; i < names.size(); ++i) {
    Dual& p = out.Parameter(names[i]);
    p.derivatives()(first_direction + static_cast<int>(i)) = 1.0;
  }
  return out;
}

template struct Model<double>;
template struct Model<Dual>;

}  // namespace holzer
