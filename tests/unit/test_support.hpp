// Helpers for tests that build small scenes.
#pragma once

#include "slamsph/case/case.hpp"
#include "slamsph/scene/scene.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace slamsph::test {

/// A case from TOML text plus overrides (tests read like a case file).
inline Case make_case(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_case_from_string(text, "test.toml", overrides);
}

/// Water, air, tank and a plate 5 mm above the water, all within each other's reach (dp 0.01);
/// `overrides` after the resolution.
inline Case plate_near_water(const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> all{"resolution.dp=0.01"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return make_case(R"(
[tank]
width = 0.4
lid_height = 0.1
[water]
depth = 0.1
[plate]
width = 0.2
mass = 27.7
drop_height = 0.005
[physics]
water_sound_speed = 14.0
)",
                   all);
}

/// The fluid's momentum rate from the solids, sum_a m_a (dv_a/dt - g), plus the solids' reactions:
/// zero to round-off when every fluid-solid pair force has its exact reaction. `scale` is
/// sum_a m_a |dv_a/dt - g|, the size the residual is measured against.
struct ReactionBalance {
  Vec2 residual;
  double scale = 0.0;
};

inline ReactionBalance reaction_balance(const Scene<2>& s, const Vec2& gravity) {
  ReactionBalance balance;
  for (std::size_t a = 0; a < s.fluid.size(); ++a) {
    const double m = s.phase_of(s.fluid.phase[a]).particle_mass;
    balance.residual += m * (s.fluid.acceleration[a] - gravity);
    balance.scale += m * norm(s.fluid.acceleration[a] - gravity);
  }
  for (std::size_t k = 0; k < s.solids.size(); ++k)
    balance.residual += s.solids.force[k];
  return balance;
}

/// Exact still water of the case's Tait water (docs/method.md C24) whose column weighs
/// rho_0 g depth per unit area on y = 0: dP/dy = -rho(P) g, so (1 + P/B)^k, k = (gamma-1)/gamma,
/// falls linearly with y, from its value at the bottom to 1 at the surface.
struct StillWater {
  double b, k, rho_g, bottom_power;
  StillWater(const Case& c, double depth)
      : b(c.water_density * c.water_sound_speed * c.water_sound_speed / c.water_gamma),
        k((c.water_gamma - 1.0) / c.water_gamma), rho_g(c.water_density * c.gravity),
        bottom_power(std::pow(1.0 + rho_g * depth / b, k)) {}
  double pressure(double y) const {
    return b * (std::pow(bottom_power - k * rho_g * y / b, 1.0 / k) - 1.0);
  }
  double surface() const { return (bottom_power - 1.0) * b / (k * rho_g); }
};

} // namespace slamsph::test
