// Still water in a closed tank at the production c_W = 14 m/s (method.md §3 case 1, coarse):
// after settling, the kernel-interpolated pressure matches the exact still-water pressure of the
// compressed Tait water within 5 %, the bottom force carries the water's weight, and no particle
// has crossed a wall.
#include "slamsph/observe/observers.hpp"
#include "slamsph/solver/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slamsph;

namespace {

// Exact pressure of still Tait water whose column weighs rho_0 g depth per unit area on y = 0:
// dP/dy = -rho(P) g, so (1 + P/B)^((gamma-1)/gamma) falls linearly with y (docs/method.md C24).
double still_water_pressure(double y, double depth, double rho0, double sound_speed, double gamma,
                            double gravity) {
  const double b = rho0 * sound_speed * sound_speed / gamma;
  const double k = (gamma - 1.0) / gamma;
  const double base = std::pow(1.0 + rho0 * gravity * depth / b, k) - k * rho0 * gravity * y / b;
  return b * (std::pow(base, 1.0 / k) - 1.0);
}

} // namespace

TEST(StillWater, HydrostaticPressureAfterSettling) {
  const Case c = load_case_from_string(R"(
[tank]
width = 1.0
lid_height = 0.2
[water]
depth = 0.6
[air]
enabled = false
[plate]
enabled = false
[physics]
water_sound_speed = 14.0
[time]
settle = 1.0
damping_time = 0.5
end = 0.0
)",
                                       "still_water.toml", {"resolution.dp=0.02"});
  Solver<2> solver(build_scene(c), solver_settings(c));
  while (solver.time() < -1e-12)
    solver.step(std::min(solver.next_time_step(), -solver.time()));

  const Scene<2>& scene = solver.scene();
  for (double y : {0.2, 0.3, 0.4}) {
    const double expected = still_water_pressure(y, c.water_depth, c.water_density,
                                                 c.water_sound_speed, c.water_gamma, c.gravity);
    const double p = interpolate_pressure(scene, c.smoothing_length(), {0.0, y});
    EXPECT_NEAR(p, expected, 0.05 * expected) << "y = " << y;
  }
  // Vertical force of the water on the tank = its weight (per metre of span), within 5 %.
  double tank_force = 0.0;
  for (std::size_t k = 0; k < scene.solids.size(); ++k)
    tank_force += scene.solids.force[k][1];
  const double weight = scene.count(Phase::water) * scene.phases[0].particle_mass * c.gravity;
  EXPECT_NEAR(-tank_force, weight, 0.05 * weight);
  EXPECT_EQ(read_fluid(scene, c.dp, {0.0, -c.gravity}).penetrations, 0u);
}
