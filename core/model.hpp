// The structural model: named nodes, Euler-Bernoulli members between nodes, rigid bodies at
// nodes and supports, with every numeric property addressable as NAME.PROPERTY.
// A model of doubles is cast to a model of dual numbers with Cast<Dual>() and seeded there.
#pragma once

#include <string>
#include <vector>

#include "core/euler_beam.hpp"
#include "core/rigid_body.hpp"
#include "core/scalars.hpp"
#include "core/semi_infinite.hpp"

namespace holzer {

/// Boundary condition at a node: which of (w, theta) are held at zero.
enum class SupportKind {
  kClamped,  ///< w = theta = 0
  kPinned,   ///< w = 0 (simply supported)
  kSliding,  ///< theta = 0 (guided: shear-free, slope-free)
  kFree,     ///< nothing held
};

/// Parses "clamped" | "pinned" | "sliding" | "free"; throws std::invalid_argument otherwise.
SupportKind ParseSupportKind(const std::string& text);
const char* ToString(SupportKind kind);

/// An Euler-Bernoulli member from node_a (x = 0) to node_b (x = L).
template <class T>
struct Member {
  std::string name;
  int node_a = -1, node_b = -1;
  BeamProperties<T> beam;
};

/// A rigid body whose c.g. is the reference point of its node; the member ending at the node
/// attaches rL before the c.g., the member starting there rR after it.
template <class T>
struct Body {
  std::string name;
  int node = -1;
  BodyProperties<T> body;
};

struct Support {
  int node = -1;
  SupportKind kind = SupportKind::kFree;
};

/// A structural model on the scalar T (double or Dual).
template <class T>
struct Model {
  std::string name;
  std::string units;  ///< declared unit system, reported as given (never converted)
  std::vector<std::string> nodes;
  std::vector<Member<T>> members;
  std::vector<Body<T>> bodies;
  std::vector<Support> supports;
  /// Semi-infinite members at nodes (core/semi_infinite.hpp); a model with tails has a
  /// continuous spectrum (no natural frequencies) and a complex response above their cut-off.
  std::vector<Tail<T>> tails;

  /// Index of the node called name, adding it if new.
  int AddNode(const std::string& node_name);
  /// Index of the node called name, or -1.
  int FindNode(const std::string& node_name) const;

  /// All parameter names, "member.L", "member.EI", "member.m", "member.k", "member.F0" (axial
  /// preload), "member.G" (Pasternak shear modulus), "body.m", "body.J",
  /// "body.kw", "body.kt",
  /// "body.rL", "body.rR", "tail.EI", "tail.m", "tail.k", in model order.
  std::vector<std::string> ParameterNames() const;
  /// The parameter called name; throws std::invalid_argument naming the known ones if absent.
  T& Parameter(const std::string& parameter_name);
  const T& Parameter(const std::string& parameter_name) const;

  /// Throws std::invalid_argument if a property is out of range (L, EI > 0; m, k, G >= 0; F0
  /// finite; body m, J >= 0),
  /// a name repeats, an index is invalid, or a node carries two bodies or two supports.
  void Validate() const;

  /// The same model on scalar U (values only).
  template <class U>
  Model<U> Cast() const;
};

template <class T>
template <class U>
Model<U> Model<T>::Cast() const {
  Model<U> out;
  out.name = name;
  out.units = units;
  out.nodes = nodes;
  out.supports = supports;
  out.members.reserve(members.size());  // members on duals: no reallocation
  out.bodies.reserve(bodies.size());
  out.tails.reserve(tails.size());
  for (const Member<T>& m : members) {
    out.members.push_back(
        {m.name,
         m.node_a,
         m.node_b,
         {ScalarCast<U>(m.beam.L), ScalarCast<U>(m.beam.EI), ScalarCast<U>(m.beam.m),
          ScalarCast<U>(m.beam.k), ScalarCast<U>(m.beam.F0), ScalarCast<U>(m.beam.G)}});
  }
  for (const Body<T>& b : bodies) {
    out.bodies.push_back(
        {b.name,
         b.node,
         {ScalarCast<U>(b.body.m), ScalarCast<U>(b.body.J), ScalarCast<U>(b.body.rL),
          ScalarCast<U>(b.body.rR), ScalarCast<U>(b.body.kw), ScalarCast<U>(b.body.kt)}});
  }
  for (const Tail<T>& t : tails)
    out.tails.push_back(
        {t.name, t.node, t.direction, ScalarCast<U>(t.EI), ScalarCast<U>(t.m), ScalarCast<U>(t.k)});
  return out;
}

/// A copy of the model on Dual with the named parameters seeded as directions 0..n-1 of
/// n_directions (n_directions >= names.size(); extra directions stay zero).
Model<Dual> SeedParameters(const Model<double>& model, const std::vector<std::string>& names,
                           int n_directions, int first_direction = 0);

extern template struct Model<double>;
extern template struct Model<Dual>;

}  // namespace holzer
