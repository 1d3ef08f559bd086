// Fluid-fluid pair terms of the paper's multi-fluid WCSPH scheme ("yan2017": method.md §1.2,
// §1.4). Each function is one equation of the spec, written once for any lane type T: a double
// (one pair) or a SIMD vector of pairs (solver/avx512_lanes.hpp), with Mask a bool or a lane
// mask. The pair engine in solver/ evaluates yan2017_fluid_pair over the cell-list ranges. Every
// function of a lane type is always_inline (SLAMSPH_LANE_FUNCTION: the reason is in
// core/lane_math.hpp).
#pragma once

#include "slamsph/core/lane_math.hpp"

#include <cmath>

namespace slamsph {

// Continuity, volume form (paper eq. 1, MR2012): d rho_a/dt += rho_a (m_b/rho_b) v_ab . grad_a W_ab
template <typename T>
SLAMSPH_LANE_FUNCTION T continuity_term(T density_a, T volume_b, T v_ab_dot_grad_w) {
  return density_a * volume_b * v_ab_dot_grad_w;
}

// Pressure term (paper eq. 3): (P_a + P_b) / (rho_a rho_b), from the particles' 1/rho (computed
// once per particle and step, so the pair loop does not divide).
template <typename T>
SLAMSPH_LANE_FUNCTION T pressure_term(T pressure_a, T pressure_b, T inverse_density_a,
                                      T inverse_density_b) {
  return (pressure_a + pressure_b) * (inverse_density_a * inverse_density_b);
}

// Interface coefficient (MR2012, paper eq. 4): eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)|, a
// constant per pair of phases (zero for like phases).
inline double interface_coefficient(double epsilon, double rest_density_a, double rest_density_b) {
  return epsilon * std::abs((rest_density_a - rest_density_b) / (rest_density_a + rest_density_b));
}

// Interface term (MR2012, paper eq. 4): R_ab = eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)| |pressure
// term|, given the pair's interface coefficient.
template <typename T>
SLAMSPH_LANE_FUNCTION T interface_term(T interface_coefficient_ab, T pressure_term_ab) {
  return interface_coefficient_ab * absolute(pressure_term_ab);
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

// The ratios above are the equations as the paper writes them; the pair term uses the fractions
// below, which the unit tests check against them: [nu/rho]_ab of eqs. 7-8 as numerator /
// denominator, so that a pair of either kind (both forms evaluated, one selected, no branch)
// divides once: like phases (nu_a + nu_b) / (rho_a + rho_b), unlike phases
// 2 nu_a nu_b / (nu_a rho_a + nu_b rho_b).
template <typename T = double>
struct ViscosityRatio {
  T numerator;
  T denominator;
};
template <typename T>
SLAMSPH_LANE_FUNCTION ViscosityRatio<T> like_phase_viscosity_fraction(T nu_a, T nu_b, T density_a,
                                                                      T density_b) {
  return {nu_a + nu_b, density_a + density_b};
}
template <typename T>
SLAMSPH_LANE_FUNCTION ViscosityRatio<T> unlike_phase_viscosity_fraction(T nu_a, T nu_b, T density_a,
                                                                        T density_b) {
  return {T(2.0) * nu_a * nu_b, nu_a * density_a + nu_b * density_b};
}
// where `mask` ? if_set : if_clear, for both parts
template <typename T, typename Mask>
SLAMSPH_LANE_FUNCTION ViscosityRatio<T> select(Mask mask, const ViscosityRatio<T>& if_set,
                                               const ViscosityRatio<T>& if_clear) {
  return {select(mask, if_set.numerator, if_clear.numerator),
          select(mask, if_set.denominator, if_clear.denominator)};
}

// Viscosity (paper eq. 6): Pi_ab = -8 [nu/rho]_ab (v_ab . x_ab) / (r h), given 8/h
inline double viscosity_term(double viscosity_ratio, double v_ab_dot_x_ab, double r,
                             double eight_over_smoothing_length) {
  return -eight_over_smoothing_length * viscosity_ratio * v_ab_dot_x_ab / r;
}

// The same with [nu/rho]_ab as a fraction: one division for the ratio and 1/r together.
template <typename T>
SLAMSPH_LANE_FUNCTION T viscosity_term(const ViscosityRatio<T>& viscosity_ratio, T v_ab_dot_x_ab,
                                       T r, T eight_over_smoothing_length) {
  return -eight_over_smoothing_length * viscosity_ratio.numerator * v_ab_dot_x_ab /
         (viscosity_ratio.denominator * r);
}

/// What the pair terms read of one particle of a pair: rho, 1/rho, P and nu = alpha h c / 8.
/// For particle a, `pressure` is P_a + 2 P_bg: the background pressure of a and of b, added once
/// (docs/method.md C22; P_bg = 0 in the paper).
template <typename T>
struct FluidPairState {
  T density, inverse_density, pressure, nu;
};

/// The constants of the pair terms, by a's phase ("own") and the other phase.
template <typename T>
struct Yan2017PairConstants {
  T own_mass, other_mass;
  T unlike_interface_coefficient; // eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)|
  T r_min;                        // floor of r in the viscosity term
  T eight_over_smoothing_length;
};

/// One pair's terms for a: d rho_a/dt += density_rate, dv_a/dt -= force_factor x_ab.
template <typename T>
struct FluidPairRates {
  T density_rate;
  T force_factor;
};

/// The paper's pair a-b (eqs. 1, 3-8), given the geometry: r = |x_ab|, grad_a W_ab =
/// grad_factor x_ab and v_ab . x_ab; like_phase: b is of a's phase. ApproachingOnly: viscosity
/// only where v_ab . x_ab < 0 (method.md A5). OwnPhaseOnly: every b is of a's phase, so the
/// unlike-phase forms, which would be selected for no b, are not formed (the same bits).
template <bool ApproachingOnly, bool OwnPhaseOnly, typename T, typename Mask>
SLAMSPH_LANE_FUNCTION FluidPairRates<T>
yan2017_fluid_pair(const Yan2017PairConstants<T>& k, const FluidPairState<T>& a,
                   const FluidPairState<T>& b, Mask like_phase, T r, T grad_factor, T v_dot_x) {
  const T mass_b = OwnPhaseOnly ? k.own_mass : select(like_phase, k.own_mass, k.other_mass);
  FluidPairRates<T> rates;
  // Continuity (paper eq. 1): rho_a (m_b/rho_b) v_ab . grad_a W_ab
  rates.density_rate =
      continuity_term(a.density, mass_b * b.inverse_density, grad_factor * v_dot_x);
  // Pressure term (paper eq. 3)
  const T pressure_ab = pressure_term(a.pressure, b.pressure, a.inverse_density, b.inverse_density);
  T bracket = pressure_ab;
  // Interface term (paper eq. 4), +0 for like phases (which leaves the bracket's bits as they are)
  if constexpr (!OwnPhaseOnly)
    bracket +=
        interface_term(select(like_phase, T(0.0), k.unlike_interface_coefficient), pressure_ab);
  // Viscosity (paper eqs. 6-8), with r floored at r_min
  const ViscosityRatio<T> like = like_phase_viscosity_fraction(a.nu, b.nu, a.density, b.density);
  ViscosityRatio<T> ratio = like;
  if constexpr (!OwnPhaseOnly)
    ratio =
        select(like_phase, like, unlike_phase_viscosity_fraction(a.nu, b.nu, a.density, b.density));
  const T viscous =
      viscosity_term(ratio, v_dot_x, maximum(r, k.r_min), k.eight_over_smoothing_length);
  if constexpr (ApproachingOnly)
    bracket += select(v_dot_x < T(0.0), viscous, T(0.0));
  else
    bracket += viscous;
  // Momentum (paper eq. 3): dv_a/dt = -sum_b m_b [ ... ] grad_a W_ab
  rates.force_factor = mass_b * bracket * grad_factor;
  return rates;
}

} // namespace slamsph
