// Tait equation of state per phase (method.md §1.3, paper eq. 5). The pressure it gives is the
// gauge pressure; the optional background pressure P_bg (docs/method.md C22, none in the paper) is
// added where the pressure drives the motion.
#pragma once

#include <cmath>

namespace slamsph {

struct PhaseConstants {
  double rest_density;        // rho_0 [kg/m^3]
  double sound_speed;         // c [m/s]
  double polytropic_exponent; // gamma [-]
  double kinematic_viscosity; // nu = alpha h c / 8 [m^2/s] (method.md §1.4, A6)
  double particle_mass;       // rho_0 dp^Dim [kg/m in 2D]
  double alpha;               // the phase's viscosity coefficient (the switch's maximum)
  double background_pressure; // P_bg [Pa], the same in both phases (0: none, the paper)

  /// B = rho_0 c^2 / gamma [Pa]
  double stiffness() const {
    return rest_density * sound_speed * sound_speed / polytropic_exponent;
  }
};

// x^gamma, by repeated squaring when gamma is a whole number from 1 to 16 (water's 7: four
// multiplications instead of a pow call), otherwise std::pow.
inline double polytropic_power(double x, double gamma) {
  const int whole = static_cast<int>(gamma);
  if (whole < 1 || whole > 16 || static_cast<double>(whole) != gamma) return std::pow(x, gamma);
  double result = 1.0, factor = x;
  for (int bits = whole; bits != 0; bits >>= 1) {
    if (bits & 1) result *= factor;
    factor *= factor;
  }
  return result;
}

// Tait: P = rho_0 c^2 / gamma [ (rho / rho_0)^gamma - 1 ]
inline double tait_pressure(const PhaseConstants& phase, double density) {
  return phase.stiffness() *
         (polytropic_power(density / phase.rest_density, phase.polytropic_exponent) - 1.0);
}

// Inverse Tait: rho = rho_0 (1 + P / B)^(1/gamma)
inline double tait_density(const PhaseConstants& phase, double pressure) {
  return phase.rest_density *
         std::pow(1.0 + pressure / phase.stiffness(), 1.0 / phase.polytropic_exponent);
}

// Specific internal energy relative to rho_0 (method.md §1.10), du/dt = (P + P_bg)/rho^2 drho/dt:
// u = B/rho_0 [ (rho/rho_0)^(gamma-1)/(gamma-1) + rho_0/rho - gamma/(gamma-1) ]
//     + P_bg (1/rho_0 - 1/rho)
inline double tait_internal_energy(const PhaseConstants& phase, double density) {
  const double g = phase.polytropic_exponent;
  const double ratio = density / phase.rest_density;
  const double tait = phase.stiffness() / phase.rest_density *
                      (std::pow(ratio, g - 1.0) / (g - 1.0) + 1.0 / ratio - g / (g - 1.0));
  if (phase.background_pressure == 0.0) return tait;
  return tait + phase.background_pressure * (1.0 / phase.rest_density - 1.0 / density);
}

} // namespace slamsph
