// Pair terms (method.md §1.4, §1.6, §1.7): identities the spec derives from the equations.
#include "slamsph/physics/boundary_terms.hpp"
#include "slamsph/physics/fluid_terms.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace slamsph;

TEST(FluidTerms, InterfaceTermVanishesForLikePhases) {
  EXPECT_EQ(interface_term(interface_coefficient(0.08, 1000.0, 1000.0), 5.0), 0.0);
  EXPECT_EQ(interface_term(interface_coefficient(0.08, 1.29, 1.29), -3.0), 0.0);
}

TEST(FluidTerms, InterfaceTermAcrossWaterAirIsEightPercent) {
  // density factor |(1000 - 1.29)/(1000 + 1.29)| = 0.99742 (method.md §1.4)
  const double bracket = 2.5;
  EXPECT_NEAR(interface_term(interface_coefficient(0.08, 1000.0, 1.29), bracket),
              0.08 * 0.99742 * bracket, 1e-5);
  EXPECT_GT(interface_term(interface_coefficient(0.08, 1.29, 1000.0), -bracket),
            0.0); // always repulsive
}

TEST(FluidTerms, LikePhaseViscosityIsMonaghanSignalVelocityForm) {
  // Pi = -8 (nu_bar/rho_bar)(v.x)/(r h) with nu_bar = alpha h v_sig / 8
  //    = -alpha v_sig (v . x_hat) / rho_bar
  const double alpha = 0.5, h = 0.00495, c = 14.0;
  const double nu = alpha * h * c / 8.0;
  const double rho_a = 1001.0, rho_b = 1003.0, r = 0.004, v_dot_x = -0.002;
  const double pi_ab =
      viscosity_term(like_phase_viscosity_ratio(nu, nu, rho_a, rho_b), v_dot_x, r, 8.0 / h);
  EXPECT_NEAR(pi_ab, -alpha * c * (v_dot_x / r) / (0.5 * (rho_a + rho_b)), 1e-15);
}

TEST(FluidTerms, PressureTermFromInverseDensitiesIsMonaghanRafieeForm) {
  // (P_a + P_b) / (rho_a rho_b), the multi-fluid form of paper eq. 3
  const double p_a = 5890.0, p_b = 12.5, rho_a = 1000.6, rho_b = 1.2905;
  EXPECT_NEAR(pressure_term(p_a, p_b, 1.0 / rho_a, 1.0 / rho_b), (p_a + p_b) / (rho_a * rho_b),
              1e-14 * (p_a + p_b) / (rho_a * rho_b));
}

TEST(FluidTerms, UnlikePhaseViscosityIsHarmonicDynamicViscosity) {
  // 2 nu_a nu_b / (nu_a rho_a + nu_b rho_b) = [2 mu_a mu_b / (mu_a + mu_b)] / (rho_a rho_b)
  const double nu_w = 4.3e-3, nu_a = 0.062, rho_w = 1000.0, rho_air = 1.29;
  const double mu_w = nu_w * rho_w, mu_a = nu_a * rho_air;
  EXPECT_NEAR(unlike_phase_viscosity_ratio(nu_w, nu_a, rho_w, rho_air),
              2 * mu_w * mu_a / (mu_w + mu_a) / (rho_w * rho_air), 1e-12);
}

TEST(FluidTerms, ViscosityFractionsAreTheRatiosOfEqsSevenAndEight) {
  // The pair loop's one-division forms: numerator / denominator is [nu/rho]_ab, and Pi_ab from the
  // fraction equals Pi_ab from the ratio, to a few roundings.
  const double nu_w = 4.3e-3, nu_a = 0.062, rho_w = 1000.0, rho_air = 1.29, r = 0.004;
  const double v_dot_x = -0.002, eight_over_h = 8.0 / 0.00495;
  for (const auto& [nu_1, nu_2, rho_1, rho_2] : {std::array{nu_w, nu_w * 1.1, rho_w, rho_w * 1.002},
                                                 std::array{nu_w, nu_a, rho_w, rho_air}}) {
    const ViscosityRatio like = like_phase_viscosity_fraction(nu_1, nu_2, rho_1, rho_2);
    const ViscosityRatio unlike = unlike_phase_viscosity_fraction(nu_1, nu_2, rho_1, rho_2);
    const double like_ratio = like_phase_viscosity_ratio(nu_1, nu_2, rho_1, rho_2);
    const double unlike_ratio = unlike_phase_viscosity_ratio(nu_1, nu_2, rho_1, rho_2);
    EXPECT_NEAR(like.numerator / like.denominator, like_ratio, 1e-15 * like_ratio);
    EXPECT_NEAR(unlike.numerator / unlike.denominator, unlike_ratio, 1e-15 * unlike_ratio);
    const double pi_ratio = viscosity_term(unlike_ratio, v_dot_x, r, eight_over_h);
    EXPECT_NEAR(viscosity_term(unlike, v_dot_x, r, eight_over_h), pi_ratio,
                1e-15 * std::abs(pi_ratio));
  }
}

TEST(BoundaryTerms, MassRatioFactorsOfSpecTable) {
  // f = 0.02 c^2 m_k/(m_a + m_k) W_hat / r; check the factor m_k/(m_a+m_k) at dp = 3.3 mm
  const double dp = 0.0033, db = dp / 3, h = 1.5 * dp;
  const BoundaryTermConstants k{0.02, h, 1e-3 * h};
  const Vec2 x{0.5 * h, 0.0};
  const double c = 14.0, r = 0.5 * h;
  const double unit = 0.02 * c * c * boundary_force_shape(0.5) / r;
  const double m_water = 1000 * dp * dp, m_tank = 1000 * db * db, m_air = 1.29 * dp * dp;
  EXPECT_NEAR(boundary_force(k, c, m_water, m_tank, x, r)[0] / unit, 0.100, 5e-4);
  EXPECT_NEAR(boundary_force(k, c, m_air, m_tank, x, r)[0] / unit, 0.989, 5e-4);
  const double m_plate = 9.55e-3;
  EXPECT_NEAR(boundary_force(k, c, m_water, m_plate, x, r)[0] / unit, 0.467, 1e-3);
}

TEST(BoundaryTerms, ForceIsGuardedAtZeroDistance) {
  const double h = 0.015;
  const BoundaryTermConstants k{0.02, h, 1e-3 * h};
  const Vec2 f = boundary_force(k, 14.0, 0.1, 0.01, Vec2{0.0, 0.0}, 0.0);
  EXPECT_TRUE(std::isfinite(f[0]) && std::isfinite(f[1]));
}

TEST(BoundaryTerms, ViscosityReducesToDoubledLikePairAtTank) {
  // [nu/rho]_ak = 4 nu_a/(rho_a + rho_k) = 2 nu/rho for water against the tank (rho_k = rho_W)
  const double h = 0.015, nu = 0.5 * h * 14 / 8;
  const BoundaryTermConstants k{0.02, h, 1e-3 * h};
  const WendlandC2<2> kernel(h);
  const Vec2 x{0.01, 0.0}, v{-0.1, 0.0};
  const double r = 0.01, m_k = 0.1;
  const Vec2 f = boundary_viscous_force(k, kernel, nu, 1000.0, 1000.0, m_k, x, v, r);
  const double pi_expected = -8.0 * (2.0 * nu / 1000.0) * dot(v, x) / (r * h);
  EXPECT_NEAR(f[0], -m_k * pi_expected * kernel.gradient_factor(r) * x[0], 1e-12);
}

TEST(BoundaryTerms, HeavierTankParticlesRaiseTheWaterFactorAsDocumented) {
  // docs/method.md C16: tank particles of 3 rho_W db^2 give m_k/(m_a+m_k) = 3/(9+3) = 0.25 for
  // water (against 0.10 at the paper's mass) and 0.9961 for air.
  const double dp = 0.0033, db = dp / 3, h = 1.5 * dp, c = 14.0, r = 0.5 * h;
  const BoundaryTermConstants k{0.02, h, 1e-3 * h};
  const Vec2 x{r, 0.0};
  const double unit = 0.02 * c * c * boundary_force_shape(0.5) / r;
  const double m_tank = 3 * 1000 * db * db;
  EXPECT_NEAR(boundary_force(k, c, 1000 * dp * dp, m_tank, x, r)[0] / unit, 0.25, 1e-12);
  EXPECT_NEAR(boundary_force(k, c, 1.29 * dp * dp, m_tank, x, r)[0] / unit,
              3 / (3 + 1.29 * 9 / 1000.0), 1e-12);
}

TEST(BoundaryTerms, HardCoreIsZeroOutsideContinuousAtItsRadiusAndRepulsive) {
  const double h = 0.015, core = 0.0025, c = 14.0;
  BoundaryTermConstants k{0.02, h, 1e-3 * h, core, 0.02};
  const Vec2 direction{0.6, 0.8};
  EXPECT_EQ(norm(boundary_core_force(k, c, 1.01 * core * direction, 1.01 * core)), 0.0);
  // Continuous at r_c: the force just inside tends to zero like (r_c/r)^12 - 1 ~ 12 (1 - r/r_c).
  const double r_in = (1 - 1e-6) * core;
  EXPECT_NEAR(norm(boundary_core_force(k, c, r_in * direction, r_in)), 0.02 * c * c * 12e-6 / core,
              1e-3 * 0.02 * c * c * 12e-6 / core);
  // Inside: repulsive (along x_ak), and at r_c / 2 equal to D (2^12 - 1) / r.
  const double r = 0.5 * core;
  const Vec2 f = boundary_core_force(k, c, r * direction, r);
  EXPECT_GT(dot(f, direction), 0.0);
  EXPECT_NEAR(norm(f), 0.02 * c * c * 4095.0 / r, 1e-9 * norm(f));
  k.core_radius = 0.0; // off
  EXPECT_EQ(norm(boundary_core_force(k, c, r * direction, r)), 0.0);
}
