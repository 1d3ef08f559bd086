// Fluid-solid terms: Monaghan-Kajtar boundary force (method.md §1.6, paper eq. 9) and the boundary
// viscosity (method.md §1.7). Both return the acceleration of the fluid particle a due to solid k;
// the solid receives -m_a times it.
#pragma once

#include "slamsph/core/vec.hpp"
#include "slamsph/physics/kernel.hpp"

namespace slamsph {

struct BoundaryTermConstants {
  double coefficient;      // 0.02 in B_ak = 0.02 c_a^2 / (m_a + m_k)
  double smoothing_length; // h (the same for fluid and boundary, paper)
  double r_min;            // guard on 1/r
};

// Boundary force (paper eq. 9): f_ak = m_k B_ak W_hat(r/h) x_ak / r^2, B_ak = 0.02 c_a^2/(m_a +
// m_k)
template <int Dim>
Vec<Dim> boundary_force(const BoundaryTermConstants& k, double sound_speed_a, double mass_a,
                        double mass_k, const Vec<Dim>& x_ak, double r) {
  const double strength = k.coefficient * sound_speed_a * sound_speed_a / (mass_a + mass_k);
  const double r_safe = std::max(r, k.r_min);
  return (mass_k * strength * boundary_force_shape(r / k.smoothing_length) / (r_safe * r_safe)) *
         x_ak;
}

// Boundary viscosity (method.md §1.7, "eq. 8 times 2", nu_k := nu_a):
// [nu/rho]_ak = 4 nu_a / (rho_a + rho_k);  Pi_ak = -8 [nu/rho]_ak (v_ak . x_ak)/(r h);
// f_ak = -m_k Pi_ak grad_a W_ak
template <int Dim>
Vec<Dim> boundary_viscous_force(const BoundaryTermConstants& k, const WendlandC2<Dim>& kernel,
                                double nu_a, double density_a, double density_k, double mass_k,
                                const Vec<Dim>& x_ak, const Vec<Dim>& v_ak, double r) {
  const double viscosity_ratio = 4.0 * nu_a / (density_a + density_k);
  const double r_safe = std::max(r, k.r_min);
  const double pi_ak = -8.0 * viscosity_ratio * dot(v_ak, x_ak) / (r_safe * k.smoothing_length);
  return (-mass_k * pi_ak * kernel.gradient_factor(r)) * x_ak;
}

} // namespace slamsph
