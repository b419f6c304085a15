// Rigid body in planar bending between two member ends (seed 000 section 2, Fig. 2.2).
//
// The body has mass m and rotary inertia J about its centre of gravity. The incoming member
// (the one on the side of smaller x) is attached at distance rL before the c.g., the outgoing
// member at distance rR after it (seed 000's r^L, r^R; r = rL + rR). The body's degrees of
// freedom are the c.g. displacement and the rotation: (w_cg, theta).
#pragma once

#include <Eigen/Core>

#include "core/euler_beam.hpp"
#include "core/scalars.hpp"

namespace holzer {

/// Inertial properties and attachment offsets of a planar rigid body.
template <class T>
struct BodyProperties {
  T m;            ///< mass
  T J;            ///< rotary inertia about the c.g.
  T rL;           ///< c.g. lies rL after the incoming member's end
  T rR;           ///< outgoing member's end lies rR after the c.g.
  T kw = T(0.0);  ///< grounding spring on w_cg (force per deflection; a sleeper, a mount)
  T kt = T(0.0);  ///< grounding spring on theta (moment per rotation)
};

/// Point matrix of the body: z^R = P z^L in the state z = (w, theta, M, V) (seed 000 eq. 2.19,
/// derived anew; grounding springs enter as m omega^2 -> m omega^2 - kw and J omega^2 ->
/// J omega^2 - kt):
///   w^R = w^L + r theta,   theta^R = theta^L,
///   V^R = V^L + (m omega^2 - kw) (w^L + rL theta),
///   M^R = M^L + r V^L + (m omega^2 - kw) (rR w^L + rL rR theta) - (J omega^2 - kt) theta.
/// det P = 1.
template <class T>
Matrix4<T> PointMatrix(const BodyProperties<T>& b, const T& omega) {
  const T w2 = omega * omega;
  const T r = b.rL + b.rR;
  const T zero(0.0), one(1.0);
  const T translation = b.m * w2 - b.kw, rotation = b.J * w2 - b.kt;
  Matrix4<T> P;
  P << one, r, zero, zero,                                               //
      zero, one, zero, zero,                                             //
      translation * b.rR, translation * b.rL * b.rR - rotation, one, r,  //
      translation, translation * b.rL, zero, one;
  return P;
}

}  // namespace holzer
