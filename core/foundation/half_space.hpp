// Surface settlement of a homogeneous elastic half-space (Boussinesq) under point loads and
// loads spread uniformly over rectangles, and the comparison of the Winkler rail's sleeper
// reactions with the half-space settlement they would produce (seed 002 eqs. 55-57).
//
// Point load P [N] on the surface of a half-space of Young's modulus E [Pa] and Poisson ratio nu:
//   w(r) = (1 - nu^2) P / (pi E r)                                          (1)
// which is the seed's eq. 55, (1 - nu) P / (2 pi G r), with G = E / (2 (1 + nu)); r [m] is the
// horizontal distance (seed eq. 56). A load spread uniformly (pressure q = F / (a b)) over a
// rectangle |x - xc| <= a/2, |y - yc| <= b/2 (seed eq. 57 for that distribution) settles
//   w(x, y) = (1 - nu^2) q / (pi E) * sum over the four corners of +-F(u, v),          (2)
//   F(u, v) = int_0^u int_0^v dxi deta / sqrt(xi^2 + eta^2)
//           = u asinh(v / |u|) + v asinh(u / |v|)   (odd in u and in v),
// with u, v the signed corner offsets from (x, y). The centre of a square of side a settles
// 4 asinh(1) / pi (1 - nu^2) q a / E = 1.1222 (1 - nu^2) q a / E (Timoshenko-Goodier).
// Sign convention: w and the loads positive downward (into the half-space).
#pragma once

#include <cmath>
#include <vector>

#include "core/foundation/winkler_closed_forms.hpp"

namespace holzer {

/// A homogeneous, isotropic elastic half-space: Young's modulus E [Pa], Poisson ratio nu.
template <class T>
struct HalfSpace {
  T E;
  T nu;
};

/// A surface load F [N] at (x, y) [m], spread uniformly over a rectangle of length a [m]
/// (along x, the rail) and width b [m] (along y); a = b = 0 is a point load.
template <class T>
struct SurfaceLoad {
  T x, y;
  T F;
  T a, b;
};

/// Boussinesq surface settlement [m] at distance r > 0 [m] from a point load P [N], eq. (1).
template <class T>
T BoussinesqSettlement(const HalfSpace<T>& hs, const T& P, const T& r) {
  return (1.0 - hs.nu * hs.nu) * P / (M_PI * hs.E * r);
}

namespace detail {
/// u asinh(v / |u|), odd in u and in v, zero at u = 0 (its limit).
template <class T>
T CornerTerm(const T& u, const T& v) {
  using std::abs;
  using std::log;
  using std::sqrt;
  if (Value(u) == 0.0) return detail::FoundationZero(u);
  const double sv = Value(v) < 0.0 ? -1.0 : 1.0;
  const T r = sqrt(u * u + v * v);
  return sv * u * log((sv * v + r) / abs(u));
}
/// F(u, v) of eq. (2).
template <class T>
T CornerIntegral(const T& u, const T& v) {
  return CornerTerm(u, v) + CornerTerm(v, u);
}
}  // namespace detail

/// Settlement [m] at the surface point (x, y) due to one surface load: eq. (1) for a point load
/// (a = b = 0; the point must not coincide with it), eq. (2) for a rectangle.
template <class T>
T SurfaceLoadSettlement(const HalfSpace<T>& hs, const SurfaceLoad<T>& load, const T& x,
                        const T& y) {
  using std::sqrt;
  const T dx = x - load.x, dy = y - load.y;
  if (Value(load.a) == 0.0 || Value(load.b) == 0.0) {
    return BoussinesqSettlement(hs, load.F, T(sqrt(dx * dx + dy * dy)));
  }
  const T x1 = -0.5 * load.a - dx, x2 = 0.5 * load.a - dx;  // corner offsets from (x, y)
  const T y1 = -0.5 * load.b - dy, y2 = 0.5 * load.b - dy;
  const T sum = detail::CornerIntegral(x2, y2) - detail::CornerIntegral(x1, y2) -
                detail::CornerIntegral(x2, y1) + detail::CornerIntegral(x1, y1);
  const T q = load.F / (load.a * load.b);
  return (1.0 - hs.nu * hs.nu) * q / (M_PI * hs.E) * sum;
}

/// Settlement [m] at (x, y) by superposition over a set of surface loads (not empty).
template <class T>
T HalfSpaceSettlement(const HalfSpace<T>& hs, const std::vector<SurfaceLoad<T>>& loads, const T& x,
                      const T& y) {
  T w = SurfaceLoadSettlement(hs, loads.front(), x, y);
  for (std::size_t i = 1; i < loads.size(); ++i) w = w + SurfaceLoadSettlement(hs, loads[i], x, y);
  return w;
}

/// One sleeper of the Winkler-vs-half-space comparison.
template <class T>
struct SleeperSettlement {
  T x;           ///< sleeper position along the rail [m]
  T reaction;    ///< sleeper load R = k w(x) * spacing [N] (foundation pressure over the bay)
  T winkler_w;   ///< Winkler deflection of the rail at the sleeper [m]
  T half_space;  ///< half-space settlement at the sleeper centre under all sleeper loads [m]
};

/// Seed 002 eqs. 55-57: the sleeper reactions of a Winkler solution, R_s = p(x_s) * spacing
/// with p = k w the foundation pressure of `rail(x)` (any callable returning RailResponse<T>,
/// e.g. a lambda over InfiniteBeamResponse or JoinedRailsResponse), placed on the half-space
/// as uniform loads over sleeper footprints of length `footprint_a` (along the rail) and width
/// `footprint_b` centred under the rail (y = 0), and the half-space settlement at each sleeper
/// centre beside the Winkler deflection there. `sleepers` must not be empty.
template <class T, class Rail>
std::vector<SleeperSettlement<T>> CompareWithHalfSpace(const Rail& rail,
                                                       const std::vector<T>& sleepers,
                                                       const T& spacing, const HalfSpace<T>& hs,
                                                       const T& footprint_a, const T& footprint_b) {
  std::vector<SleeperSettlement<T>> out;
  std::vector<SurfaceLoad<T>> loads;
  const T y0 = detail::FoundationZero(spacing);
  for (const T& xs : sleepers) {
    const RailResponse<T> r = rail(xs);
    out.push_back({xs, T(r.pressure * spacing), r.w, y0});
    loads.push_back({xs, y0, out.back().reaction, footprint_a, footprint_b});
  }
  for (SleeperSettlement<T>& s : out) s.half_space = HalfSpaceSettlement(hs, loads, s.x, y0);
  return out;
}

}  // namespace holzer
