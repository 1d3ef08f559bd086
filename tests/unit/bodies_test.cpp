// Rigid plate and walls: exact free fall in an empty tank, holding during settling, and a particle
// thrown at a wall is turned back without crossing it.
#include "slamsph/solver/solver.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace slamsph;

namespace {
const char* empty_tank = R"(
[tank]
width = 1.0
lid_height = 1.0
[water]
enabled = false
[air]
enabled = false
[plate]
width = 0.45
mass = 62.5
drop_height = 0.6
[physics]
water_sound_speed = 14.0
)";
} // namespace

TEST(Plate, FreeFallInEmptyTankIsExact) {
  const Case c = test::make_case(empty_tank, {"resolution.dp=0.01", "time.settle=0"});
  Solver<2> solver(build_scene(c), solver_settings(c));
  const double y0 = solver.scene().bodies[0].position[1];
  while (solver.time() < 0.1 - 1e-12)
    solver.step(std::min(solver.next_time_step(), 0.1 - solver.time()));
  const auto& plate = solver.scene().bodies[0];
  const double t = solver.time(), g = c.gravity;
  EXPECT_NEAR(plate.velocity[1], -g * t, 1e-6 * g * t);
  EXPECT_NEAR(plate.position[1] - y0, -0.5 * g * t * t, 1e-6 * 0.5 * g * t * t);
  EXPECT_EQ(plate.velocity[0], 0.0); // vertical translation only
}

TEST(Plate, HeldDuringSettlingThenReleased) {
  const Case c = test::make_case(empty_tank, {"resolution.dp=0.02", "time.settle=0.05"});
  Solver<2> solver(build_scene(c), solver_settings(c));
  const double y0 = solver.scene().bodies[0].position[1];
  while (solver.time() < -1e-9)
    solver.step(std::min(solver.next_time_step(), -solver.time()));
  EXPECT_EQ(solver.scene().bodies[0].position[1], y0);
  EXPECT_EQ(solver.scene().bodies[0].velocity[1], 0.0);
  while (solver.time() < 0.05 - 1e-12)
    solver.step(std::min(solver.next_time_step(), 0.05 - solver.time()));
  EXPECT_NEAR(solver.scene().bodies[0].velocity[1], -c.gravity * solver.time(), 1e-9);
}

class WallThrow : public ::testing::TestWithParam<Vec2> {};

TEST_P(WallThrow, ParticleIsTurnedBackAndNeverCrosses) {
  // One water particle thrown at 2 m/s at the tank wall (production c_W = 14, no gravity).
  const Case c = test::make_case(R"(
[tank]
width = 0.3
lid_height = 0.2
[water]
enabled = false
[air]
enabled = false
[plate]
enabled = false
[physics]
gravity = 0.0
water_sound_speed = 14.0
)",
                                 {"resolution.dp=0.01", "time.settle=0"});
  Scene<2> scene = build_scene(c);
  const Vec2 direction = GetParam();
  scene.fluid.add(Vec2{0.0, 0.1} + 0.05 * direction, Phase::water, 1000.0);
  scene.fluid.velocity.back() = 2.0 * direction;
  const TankGeometry<2> tank = scene.tank;
  Solver<2> solver(std::move(scene), solver_settings(c));
  double closest = 1e9;
  while (solver.time() < 0.15) {
    solver.step(solver.next_time_step());
    const Vec2 x = solver.scene().fluid.position[0];
    closest = std::min({closest, x[0] - tank.inner_layer_lower[0], tank.inner_layer_upper[0] - x[0],
                        x[1] - tank.inner_layer_lower[1], tank.inner_layer_upper[1] - x[1]});
  }
  EXPECT_GT(closest, 0.0) << "the particle reached the innermost wall layer";
  EXPECT_LT(dot(solver.scene().fluid.velocity[0], direction), 0.0) << "not turned back";
}

INSTANTIATE_TEST_SUITE_P(Walls, WallThrow,
                         ::testing::Values(Vec2{0.0, -1.0}, Vec2{-1.0, 0.0}, Vec2{1.0, 0.0},
                                           Vec2{-0.70710678, -0.70710678}));
