// Gauss-Legendre quadrature used for modal integrals along members.
#pragma once

namespace holzer {

/// 10-point Gauss-Legendre nodes and weights on [-1, 1]: exact for polynomials of degree 19.
/// On member pieces with beta L <= 2.5 the shape's Taylor remainder beyond that is < 1e-16.
inline constexpr int kGaussPoints = 10;
inline constexpr double kGaussX[kGaussPoints] = {
    -0.9739065285171717, -0.8650633666889845, -0.6794095682990244, -0.4333953941292472,
    -0.1488743389816312, 0.1488743389816312,  0.4333953941292472,  0.6794095682990244,
    0.8650633666889845,  0.9739065285171717};
inline constexpr double kGaussW[kGaussPoints] = {
    0.0666713443086881, 0.1494513491505806, 0.2190863625159820, 0.2692667193099963,
    0.2955242247147529, 0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
    0.1494513491505806, 0.0666713443086881};

}  // namespace holzer
