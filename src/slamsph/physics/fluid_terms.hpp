// Fluid-fluid pair terms of the multi-fluid WCSPH method (method.md §1.2, §1.4).
// Each function is one equation of the spec; the pair loop in solver/ sums them.
#pragma once

#include <cmath>

namespace slamsph {

// Continuity, volume form (paper eq. 1, MR2012): d rho_a/dt += rho_a (m_b/rho_b) v_ab . grad_a W_ab
template <typename Real>
inline Real continuity_term(Real density_a, Real volume_b, Real v_ab_dot_grad_w) {
  return density_a * volume_b * v_ab_dot_grad_w;
}

// Pressure term (paper eq. 3): (P_a + P_b) / (rho_a rho_b), from the particles' 1/rho (computed
// once per particle and step, so the pair loop does not divide).
template <typename Real>
inline Real pressure_term(Real pressure_a, Real pressure_b, Real inverse_density_a,
                          Real inverse_density_b) {
  return (pressure_a + pressure_b) * (inverse_density_a * inverse_density_b);
}

// Interface coefficient (MR2012, paper eq. 4): eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)|, a
// constant per pair of phases (zero for like phases).
inline double interface_coefficient(double epsilon, double rest_density_a, double rest_density_b) {
  return epsilon * std::abs((rest_density_a - rest_density_b) / (rest_density_a + rest_density_b));
}

// Interface term (MR2012, paper eq. 4): R_ab = eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)| |pressure
// term|, given the pair's interface coefficient.
template <typename Real>
inline Real interface_term(Real interface_coefficient_ab, Real pressure_term_ab) {
  return interface_coefficient_ab * std::abs(pressure_term_ab);
}

// [nu/rho] for like phases (paper eqs. 6-7): nu_bar / rho_bar, nu_bar = alpha h v_sig / 8,
// v_sig = (c_a + c_b)/2, i.e. nu_bar = (nu_a + nu_b)/2 with nu_i = alpha h c_i / 8.
inline double like_phase_viscosity_ratio(double nu_a, double nu_b, double density_a,
                                         double density_b) {
  return (0.5 * (nu_a + nu_b)) / (0.5 * (density_a + density_b));
}

// [nu/rho] for unlike phases (paper eq. 8, Cleary-Monaghan harmonic form, method.md A6):
// 2 nu_a nu_b / (nu_a rho_a + nu_b rho_b)
inline double unlike_phase_viscosity_ratio(double nu_a, double nu_b, double density_a,
                                           double density_b) {
  return 2.0 * nu_a * nu_b / (nu_a * density_a + nu_b * density_b);
}

// The ratios above are the equations as the paper writes them; the pair loop uses the fractions
// below, which the unit tests check against them.
// [nu/rho]_ab of eqs. 7-8 as numerator / denominator, so that a SIMD pair loop that evaluates
// both forms and selects one divides once: like phases (nu_a + nu_b) / (rho_a + rho_b), unlike
// phases 2 nu_a nu_b / (nu_a rho_a + nu_b rho_b).
// (Real is double, or float for the single-precision pair sum.)
template <typename Real = double>
struct ViscosityRatio {
  Real numerator;
  Real denominator;
};
template <typename Real>
inline ViscosityRatio<Real> like_phase_viscosity_fraction(Real nu_a, Real nu_b, Real density_a,
                                                          Real density_b) {
  return {nu_a + nu_b, density_a + density_b};
}
template <typename Real>
inline ViscosityRatio<Real> unlike_phase_viscosity_fraction(Real nu_a, Real nu_b, Real density_a,
                                                            Real density_b) {
  return {Real(2) * nu_a * nu_b, nu_a * density_a + nu_b * density_b};
}

// Viscosity (paper eq. 6): Pi_ab = -8 [nu/rho]_ab (v_ab . x_ab) / (r h), given 8/h
inline double viscosity_term(double viscosity_ratio, double v_ab_dot_x_ab, double r,
                             double eight_over_smoothing_length) {
  return -eight_over_smoothing_length * viscosity_ratio * v_ab_dot_x_ab / r;
}

// The same with [nu/rho]_ab as a fraction: one division for the ratio and 1/r together.
template <typename Real>
inline Real viscosity_term(const ViscosityRatio<Real>& viscosity_ratio, Real v_ab_dot_x_ab, Real r,
                           Real eight_over_smoothing_length) {
  return -eight_over_smoothing_length * viscosity_ratio.numerator * v_ab_dot_x_ab /
         (viscosity_ratio.denominator * r);
}

} // namespace slamsph
