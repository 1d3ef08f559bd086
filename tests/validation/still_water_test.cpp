// Still water in a closed tank at the production c_W = 14 m/s (method.md §3 case 1, coarse):
// after settling, the kernel-interpolated pressure matches the exact still-water pressure of the
// compressed Tait water within 5 %, the bottom force carries the water's weight, and no particle
// has crossed a wall.
#include "../unit/test_support.hpp"
#include "slamsph/observe/observers.hpp"
#include "slamsph/solver/solver.hpp"

#include <gtest/gtest.h>

using namespace slamsph;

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
    // exact for the compressed Tait water (docs/method.md C24)
    const double expected = test::StillWater(c, c.water_depth).pressure(y);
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
