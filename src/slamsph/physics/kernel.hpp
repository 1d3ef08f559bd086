// Smoothing kernels (method.md §1.1): Wendland C2 with support 2h for every SPH sum, and the
// dimensionless 1D-shaped function W_hat(q) of the paper's eq. (2) for the boundary force.
#pragma once

#include "slamsph/core/constants.hpp"
#include "slamsph/core/lane_math.hpp"
#include "slamsph/core/vec.hpp"

#include <algorithm>

namespace slamsph {

/// Wendland C2 kernel in Dim dimensions, support radius 2h.
template <int Dim>
struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3, "Wendland C2 is defined here for 2D and 3D");

  double smoothing_length;
  double normalisation;                 // alpha_d / h^Dim
  double inverse_smoothing_length;      // 1/h, so that q = r/h needs no division in the pair loop
  double gradient_normalisation;        // -5 alpha_d / h^2 (gradient_factor below)
  double half_inverse_smoothing_length; // 1/(2h), exactly half of 1/h

  explicit WendlandC2(double h)
      : smoothing_length(h), normalisation(alpha(h)), inverse_smoothing_length(1.0 / h),
        gradient_normalisation(-5.0 * alpha(h) / (h * h)),
        half_inverse_smoothing_length(0.5 * inverse_smoothing_length) {}

  static constexpr double alpha(double h) {
    if constexpr (Dim == 2)
      return 7.0 / (4.0 * pi * h * h);
    else
      return 21.0 / (16.0 * pi * h * h * h);
  }

  double support_radius() const { return 2.0 * smoothing_length; }

  // W(r,h) = alpha_d (1 - q/2)^4 (1 + 2q), 0 <= q <= 2
  double value(double r) const {
    const double q = r / smoothing_length;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    const double s2 = s * s;
    return normalisation * s2 * s2 * (1.0 + 2.0 * q);
  }

  /// Scalar F(r) with grad_a W_ab = F(r) * x_ab:  F = -5 alpha_d / h^2 (1 - q/2)^3.
  /// (The factor q of dW/dq cancels against 1/r, so F is regular at r = 0.)
  double gradient_factor(double r) const {
    const double q = r * inverse_smoothing_length;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return gradient_normalisation * s * s * s;
  }

  /// The same F(r) without a branch, for SIMD pair loops: (1 - q/2) is clamped at zero, so F is
  /// exactly zero for q >= 2. T is a lane type (core/lane_math.hpp): a double or a SIMD vector.
  /// (q/2 as r times half of 1/h: the same rounded product as (r/2)(1/h), one product fewer.)
  template <typename T>
  [[gnu::always_inline]] T gradient_factor_unchecked(T r) const {
    const T s = maximum(T(1.0) - r * T(half_inverse_smoothing_length), T(0.0));
    return T(gradient_normalisation) * s * s * s;
  }

  Vec<Dim> gradient(const Vec<Dim>& x_ab, double r) const { return gradient_factor(r) * x_ab; }
};

// Boundary-force function (paper eq. 2): W_hat(q) = (1 - q/2)^3 (1 + 3q/2), 0 <= q <= 2
inline double boundary_force_shape(double q) {
  if (q >= 2.0) return 0.0;
  const double s = 1.0 - 0.5 * q;
  return s * s * s * (1.0 + 1.5 * q);
}

} // namespace slamsph
