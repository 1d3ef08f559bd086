// Fluid-solid terms: Monaghan-Kajtar boundary force (method.md §1.6, paper eq. 9) and the boundary
// viscosity (method.md §1.7). Both return the acceleration of the fluid particle a due to solid k;
// the solid receives -m_a times it.
#pragma once

#include "slamsph/core/vec.hpp"
#include "slamsph/physics/kernel.hpp"

namespace slamsph {

// The terms are always inlined: they sit in the fluid-solid pair loops, where a call would return
// a Vec through memory (the build contracts no operation into an FMA, so inlining rounds alike).

struct BoundaryTermConstants {
  double coefficient;            // 0.02 in B_ak = 0.02 c_a^2 / (m_a + m_k)
  double smoothing_length;       // h (the same for fluid and boundary, paper)
  double r_min;                  // guard on 1/r
  double core_radius = 0.0;      // r_c of the hard core [m]; 0: no core
  double core_coefficient = 0.0; // D = core_coefficient c_a^2
  double carried_volume = 0.0;   // V_k of a solid particle in the background term (C22)
};

// Boundary force (paper eq. 9): f_ak = m_k B_ak W_hat(r/h) x_ak / r^2, B_ak = 0.02 c_a^2/(m_a +
// m_k)
template <int Dim>
[[gnu::always_inline]] inline Vec<Dim>
boundary_force(const BoundaryTermConstants& k, double sound_speed_a, double mass_a, double mass_k,
               const Vec<Dim>& x_ak, double r) {
  const double strength = k.coefficient * sound_speed_a * sound_speed_a / (mass_a + mass_k);
  const double r_safe = std::max(r, k.r_min);
  return (mass_k * strength * boundary_force_shape(r / k.smoothing_length) / (r_safe * r_safe)) *
         x_ak;
}

// Hard core of the wall force (slamsph option, docs/method.md §2 C17): a Lennard-Jones-type
// repulsion inside r_c, f_ak = D [(r_c/r)^12 - 1] x_ak / r^2 for r < r_c, D = coefficient c_a^2.
// Zero and continuous at r_c; a central pair force, so momentum and energy are kept.
template <int Dim>
[[gnu::always_inline]] inline Vec<Dim> boundary_core_force(const BoundaryTermConstants& k,
                                                           double sound_speed_a,
                                                           const Vec<Dim>& x_ak, double r) {
  if (r >= k.core_radius) return {};
  const double r_safe = std::max(r, k.r_min);
  const double ratio_squared = (k.core_radius / r_safe) * (k.core_radius / r_safe);
  const double ratio_12 =
      ratio_squared * ratio_squared * ratio_squared * ratio_squared * ratio_squared * ratio_squared;
  const double strength = k.core_coefficient * sound_speed_a * sound_speed_a;
  return (strength * (ratio_12 - 1.0) / (r_safe * r_safe)) * x_ak;
}

// Background pressure carried by a solid (slamsph option, docs/method.md C22): the solid particle
// k enters the pressure term (paper eq. 3) as a fluid particle of volume V_k at pressure P_bg:
// f_ak = -V_k (P_bg + P_bg) / rho_a grad_a W_ak, a repulsion; the solid receives -m_a f_ak.
template <int Dim>
[[gnu::always_inline]] inline Vec<Dim>
boundary_background_force(const BoundaryTermConstants& k, const WendlandC2<Dim>& kernel,
                          double background_pressure, double density_a, const Vec<Dim>& x_ak,
                          double r) {
  return (-k.carried_volume * 2.0 * background_pressure / density_a * kernel.gradient_factor(r)) *
         x_ak;
}

// V_k of docs/method.md C22 for a flat wall of `layers` rows of solid particles spaced
// `solid_spacing`, the innermost `wall_offset` outside the face, under fluid rows spaced
// `fluid_spacing` whose first row lies fluid_spacing/2 inside the face (the lattice the scene
// places), in 2D. A background pressure pushes the fluid rows next to the wall towards it, because
// their kernels reach past the face: by sum_j sum_b V_b (grad_a W_ab . n) over the rows j within
// 2h of the wall. V_k is chosen so that the wall's push sum_j sum_k V_k (grad_a W_ak . n) on the
// same rows is as large: on that lattice the wall then carries P_bg per unit length, as the
// integral of the continuum pressure term over the half-space gives.
inline double wall_carried_volume(const WendlandC2<2>& kernel, double fluid_spacing,
                                  double solid_spacing, double wall_offset, int layers) {
  const double support = kernel.support_radius();
  double fluid_push = 0.0, wall_push = 0.0; // both as sum grad_a W . n (n into the fluid)
  for (int row = 0; (row + 0.5) * fluid_spacing < support + fluid_spacing; ++row) {
    const double y_a = (row + 0.5) * fluid_spacing;
    const int fluid_columns = static_cast<int>(support / fluid_spacing) + 1;
    for (int other = 0; (other + 0.5) * fluid_spacing < y_a + support; ++other)
      for (int column = -fluid_columns; column <= fluid_columns; ++column) {
        const Vec<2> x_ab{{-column * fluid_spacing, y_a - (other + 0.5) * fluid_spacing}};
        const double r = std::sqrt(dot(x_ab, x_ab));
        if (r > 0.0 && r < support)
          fluid_push += fluid_spacing * fluid_spacing * kernel.gradient_factor(r) * x_ab[1];
      }
    const int solid_columns = static_cast<int>(support / solid_spacing) + 1;
    for (int layer = 0; layer < layers; ++layer)
      for (int column = -solid_columns; column <= solid_columns; ++column) {
        const Vec<2> x_ak{{column * solid_spacing, y_a + wall_offset + layer * solid_spacing}};
        const double r = std::sqrt(dot(x_ak, x_ak));
        if (r < support) wall_push += kernel.gradient_factor(r) * x_ak[1];
      }
  }
  // fluid_push > 0 (the fluid lies above each row's deficit), wall_push < 0
  return wall_push < 0.0 ? -fluid_push / wall_push : 0.0;
}

// Boundary viscosity (method.md §1.7, "eq. 8 times 2", nu_k := nu_a):
// [nu/rho]_ak = 4 nu_a / (rho_a + rho_k);  Pi_ak = -8 [nu/rho]_ak (v_ak . x_ak)/(r h);
// f_ak = -m_k Pi_ak grad_a W_ak
template <int Dim>
[[gnu::always_inline]] inline Vec<Dim>
boundary_viscous_force(const BoundaryTermConstants& k, const WendlandC2<Dim>& kernel, double nu_a,
                       double density_a, double density_k, double mass_k, const Vec<Dim>& x_ak,
                       const Vec<Dim>& v_ak, double r) {
  const double viscosity_ratio = 4.0 * nu_a / (density_a + density_k);
  const double r_safe = std::max(r, k.r_min);
  const double pi_ak = -8.0 * viscosity_ratio * dot(v_ak, x_ak) / (r_safe * k.smoothing_length);
  return (-mass_k * pi_ak * kernel.gradient_factor(r)) * x_ak;
}

} // namespace slamsph
