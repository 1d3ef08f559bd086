// Tait equation of state (method.md §1.3): P(rho_0) = 0, dP/drho = c^2 at rho_0, inverse, and the
// internal energy consistent with P (du/drho = P/rho^2).
#include "slamsph/physics/eos.hpp"

#include <gtest/gtest.h>

using namespace slamsph;

namespace {
const PhaseConstants water{1000.0, 14.0, 7.0, 0.0, 0.0, 0.5, 0.0};
const PhaseConstants air{1.29, 200.4, 1.4, 0.0, 0.0, 0.5, 0.0};
} // namespace

TEST(Eos, ZeroGaugePressureAtRestDensity) {
  EXPECT_EQ(tait_pressure(water, 1000.0), 0.0);
  EXPECT_EQ(tait_pressure(air, 1.29), 0.0);
}

TEST(Eos, SoundSpeedIsSlopeAtRestDensity) {
  for (const auto& phase : {water, air}) {
    const double d = 1e-6 * phase.rest_density;
    const double slope = (tait_pressure(phase, phase.rest_density + d) -
                          tait_pressure(phase, phase.rest_density - d)) /
                         (2 * d);
    EXPECT_NEAR(slope, phase.sound_speed * phase.sound_speed, 1e-6 * slope);
  }
}

TEST(Eos, InverseRecoversDensity) {
  for (double pressure : {-500.0, 0.0, 5886.0, 2e4})
    EXPECT_NEAR(tait_pressure(water, tait_density(water, pressure)), pressure, 1e-8 * 2e4);
}

TEST(Eos, HydrostaticCompressionAtBottomMatchesSpec) {
  // method.md §1.3: (1 + rho g H / B)^(1/7) - 1 = 2.8 % at c_W = 14 for H = 0.6 m
  const double rho = tait_density(water, 1000.0 * 9.81 * 0.6);
  EXPECT_NEAR(rho / 1000.0 - 1.0, 0.028, 0.001);
}

TEST(Eos, InternalEnergyIsConsistentWithPressure) {
  for (const auto& phase : {water, air}) {
    EXPECT_NEAR(tait_internal_energy(phase, phase.rest_density), 0.0, 1e-12);
    const double rho = 1.01 * phase.rest_density, d = 1e-6 * rho;
    const double du =
        (tait_internal_energy(phase, rho + d) - tait_internal_energy(phase, rho - d)) / (2 * d);
    const double expected = tait_pressure(phase, rho) / (rho * rho);
    EXPECT_NEAR(du, expected, 1e-5 * std::abs(expected));
  }
}

TEST(Eos, InternalEnergyWithBackgroundIsConsistentWithTheMomentumPressure) {
  // docs/method.md C22: the momentum equation uses P + P_bg, so du/drho = (P + P_bg)/rho^2
  for (PhaseConstants phase : {water, air}) {
    phase.background_pressure = 3.4e3;
    EXPECT_NEAR(tait_internal_energy(phase, phase.rest_density), 0.0, 1e-12);
    for (const double ratio : {0.98, 1.01}) {
      const double rho = ratio * phase.rest_density, d = 1e-6 * rho;
      const double du =
          (tait_internal_energy(phase, rho + d) - tait_internal_energy(phase, rho - d)) / (2 * d);
      const double expected = (tait_pressure(phase, rho) + phase.background_pressure) / (rho * rho);
      EXPECT_NEAR(du, expected, 1e-5 * std::abs(expected));
    }
  }
}

TEST(Eos, PolytropicPowerAgreesWithPowForWholeAndFractionalExponents) {
  // repeated squaring for whole exponents: within a few ulp of pow; fractional ones are pow itself
  for (const double x : {0.97, 1.0, 1.00137, 1.3}) {
    for (const double gamma : {1.0, 2.0, 7.0, 16.0})
      EXPECT_NEAR(polytropic_power(x, gamma), std::pow(x, gamma), 1e-15 * std::pow(x, gamma));
    EXPECT_EQ(polytropic_power(x, 1.4), std::pow(x, 1.4));
  }
}
