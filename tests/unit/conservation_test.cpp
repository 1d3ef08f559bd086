// Conservation: a free patch of water and air keeps sum m v to round-off in either scheme (pair
// terms antisymmetric), and every fluid-solid pair force has its exact reaction on the solid
// particle.
#include "slamsph/solver/solver.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

using namespace slamsph;

namespace {

Scene<2> free_patch() {
  Case c =
      test::make_case("[plate]\nenabled = false\n[tank]\nwidth = 1.0\n", {"resolution.dp=0.01"});
  Scene<2> scene;
  scene.phases = phase_constants<2>(c);
  scene.domain_lower = {-1.0, -1.0};
  scene.domain_upper = {1.0, 1.0};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const bool water = j < 8;
      const double rest = water ? 1000.0 : 1.29;
      scene.fluid.add({(i + 0.5) * c.dp, (j + 0.5) * c.dp}, water ? Phase::water : Phase::air,
                      rest * (1.0 + 0.01 * jitter(rng)));
      scene.fluid.velocity.back() = {jitter(rng), jitter(rng)};
    }
  return scene;
}

Vec2 momentum(const Scene<2>& scene) {
  Vec2 p{};
  for (std::size_t a = 0; a < scene.fluid.size(); ++a)
    p += scene.phase_of(scene.fluid.phase[a]).particle_mass * scene.fluid.velocity[a];
  for (const auto& body : scene.bodies)
    p += body.mass * body.velocity;
  return p;
}

// Every fluid velocity component drawn uniformly from [-1, 1] m/s.
Scene<2> with_random_fluid_velocities(Scene<2> scene, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  for (auto& v : scene.fluid.velocity)
    v = {jitter(rng), jitter(rng)};
  return scene;
}

// plate_near_water with random fluid velocities and the plate released, moving down at 1 m/s.
struct ReleasedPlate {
  Scene<2> scene;
  SolverSettings<2> settings;
};
ReleasedPlate released_plate_near_water(unsigned seed) {
  const Case c = test::plate_near_water();
  ReleasedPlate released{with_random_fluid_velocities(build_scene(c), seed), solver_settings(c)};
  released.scene.bodies[0].velocity = {0.0, -1.0};
  released.settings.start_time = 0.0; // released: the plate moves
  return released;
}

double momentum_scale(const Scene<2>& scene) {
  double s = 0.0;
  for (std::size_t a = 0; a < scene.fluid.size(); ++a)
    s += scene.phase_of(scene.fluid.phase[a]).particle_mass * norm(scene.fluid.velocity[a]);
  return s;
}

} // namespace

// (the scheme, viscosity on approaching pairs only)
class FreePatch : public ::testing::TestWithParam<std::pair<Scheme, bool>> {};

TEST_P(FreePatch, MomentumIsConservedToRoundOff) {
  SolverSettings<2> settings;
  settings.smoothing_length = 0.015;
  settings.boundary = {0.02, 0.015, 1.5e-5};
  settings.gravity = {0.0, 0.0};
  settings.scheme = GetParam().first;
  settings.viscosity_approaching_only = GetParam().second;
  if (settings.scheme == Scheme::riemann) settings.cfl = 0.3; // the scheme's (docs/method.md R6a)
  settings.acceleration_factor = 0.0;
  Solver<2> solver(free_patch(), settings);
  const Vec2 before = momentum(solver.scene());
  const double scale = momentum_scale(solver.scene());
  for (int n = 0; n < 200; ++n)
    solver.step(solver.next_time_step());
  const Vec2 after = momentum(solver.scene());
  EXPECT_LT(norm(after - before), 1e-12 * scale) << "scale " << scale;
  // and the patch really moved: the test is not vacuous
  double kinetic_change = 0.0;
  for (std::size_t a = 0; a < solver.scene().fluid.size(); ++a)
    kinetic_change += norm(solver.scene().fluid.acceleration[a]);
  EXPECT_GT(kinetic_change, 1.0);
}

INSTANTIATE_TEST_SUITE_P(SchemesAndViscosityModes, FreePatch,
                         ::testing::Values(std::pair{Scheme::yan2017, false},
                                           std::pair{Scheme::yan2017, true},
                                           std::pair{Scheme::riemann, false}));

// (air_wall_viscosity, water_wall_viscosity)
class FluidSolid : public ::testing::TestWithParam<std::pair<bool, bool>> {};

TEST_P(FluidSolid, PairForcesAreEqualAndOpposite) {
  // Water, air, tank and plate close together, random velocities: the fluid's total momentum rate
  // from solids equals minus the sum of the reactions on the solid particles, with and without
  // the boundary viscosity on air or on water (physics.air_wall_viscosity and
  // physics.water_wall_viscosity, docs/method.md C18 and C20).
  auto [scene, settings] = released_plate_near_water(7);
  settings.air_wall_viscosity = GetParam().first;
  settings.water_wall_viscosity = GetParam().second;
  Solver<2> solver(std::move(scene), settings);
  solver.evaluate_rates();
  const test::ReactionBalance balance = test::reaction_balance(solver.scene(), settings.gravity);
  EXPECT_GT(balance.scale, 1.0);
  EXPECT_LT(norm(balance.residual), 1e-10 * balance.scale);
}

INSTANTIATE_TEST_SUITE_P(WallViscosity, FluidSolid,
                         ::testing::Values(std::pair{true, true}, std::pair{false, true},
                                           std::pair{true, false}));

class PhaseSlip : public ::testing::TestWithParam<Phase> {};

TEST_P(PhaseSlip, RemovesOnlyThatPhasesBoundaryViscosity) {
  // physics.<phase>_wall_viscosity = false: that phase's particles next to a moving plate lose the
  // boundary viscosity (their acceleration changes), the other phase keeps its own (unchanged to
  // the bit).
  const Phase slipping = GetParam();
  const Case c = test::plate_near_water();
  std::vector<std::vector<Vec2>> accelerations;
  std::vector<Phase> phases;
  for (const bool wall_viscosity : {true, false}) {
    Scene<2> scene = build_scene(c);
    scene.bodies[0].velocity = {0.3, -1.0};
    SolverSettings<2> settings = solver_settings(c);
    settings.start_time = 0.0;
    (slipping == Phase::air ? settings.air_wall_viscosity : settings.water_wall_viscosity) =
        wall_viscosity;
    Solver<2> solver(std::move(scene), settings);
    solver.evaluate_rates();
    std::vector<Vec2> by_id(solver.scene().fluid.size());
    phases.assign(by_id.size(), Phase::water);
    for (std::size_t a = 0; a < by_id.size(); ++a) {
      by_id[solver.scene().fluid.id[a]] = solver.scene().fluid.acceleration[a];
      phases[solver.scene().fluid.id[a]] = solver.scene().fluid.phase[a];
    }
    accelerations.push_back(by_id);
  }
  std::size_t slipping_changed = 0;
  for (std::size_t i = 0; i < phases.size(); ++i) {
    if (phases[i] != slipping)
      EXPECT_EQ(norm(accelerations[0][i] - accelerations[1][i]), 0.0) << "particle " << i;
    else if (norm(accelerations[0][i] - accelerations[1][i]) > 0.0)
      ++slipping_changed;
  }
  EXPECT_GT(slipping_changed, 10u);
}

INSTANTIATE_TEST_SUITE_P(WallViscosity, PhaseSlip, ::testing::Values(Phase::air, Phase::water));

TEST(TankReactions, SkippingThemLeavesTheMotionAndTheBodiesForcesUnchanged) {
  // Between the output rows a run skips the reactions on the tank's particles (nothing reads
  // them, and nothing moves the tank). The fluid, the plate and the plate particles' reactions
  // must come out bit for bit as with every reaction computed, the skipped ones must read as NaN
  // (not as a stale value), and the step that computes them again must give the same values.
  auto [scene, settings] = released_plate_near_water(5);
  Solver<2> every_step(scene, settings);
  Solver<2> skipping(std::move(scene), settings);
  skipping.set_tank_reactions(false);
  for (int step = 0; step < 3; ++step) {
    const double dt = every_step.next_time_step();
    ASSERT_EQ(dt, skipping.next_time_step());
    every_step.step(dt);
    skipping.step(dt);
  }
  const auto& all = every_step.scene();
  const auto& some = skipping.scene();
  ASSERT_EQ(all.fluid.position, some.fluid.position);
  EXPECT_EQ(all.fluid.velocity, some.fluid.velocity);
  EXPECT_EQ(all.fluid.density, some.fluid.density);
  EXPECT_EQ(all.bodies[0].position, some.bodies[0].position);
  EXPECT_EQ(all.bodies[0].velocity, some.bodies[0].velocity);
  EXPECT_EQ(all.bodies[0].fluid_force, some.bodies[0].fluid_force);
  ASSERT_NE(all.bodies[0].fluid_force, Vec2{}) << "the plate is in contact: not vacuous";
  std::size_t tank_particles = 0;
  for (std::size_t k = 0; k < all.solids.size(); ++k) {
    if (all.solids.body[k] >= 0) {
      EXPECT_EQ(all.solids.force[k], some.solids.force[k]) << "plate particle " << k;
    } else {
      ++tank_particles;
      EXPECT_TRUE(std::isnan(some.solids.force[k][0]) && std::isnan(some.solids.force[k][1]))
          << "tank particle " << k;
    }
  }
  ASSERT_GT(tank_particles, 0u);
  skipping.set_tank_reactions(true);
  const double dt = every_step.next_time_step();
  every_step.step(dt);
  skipping.step(dt);
  EXPECT_EQ(all.solids.force, some.solids.force);
  const test::ReactionBalance balance = test::reaction_balance(some, settings.gravity);
  EXPECT_GT(balance.scale, 1.0);
  EXPECT_LT(norm(balance.residual), 1e-10 * balance.scale);
}
