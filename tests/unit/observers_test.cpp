// Observers of the validation suite: phase mixing (method.md §3 case 4) on hand-built states.
#include "slamsph/observe/observers.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

using namespace slamsph;

namespace {

// A 20 x 20 lattice of spacing dp: water below y = water_rows dp, air above.
Scene<2> layered(double dp, int water_rows) {
  const Case c = test::make_case("[plate]\nenabled = false\n[tank]\nwidth = 1.0\n",
                                 {"resolution.dp=" + std::to_string(dp)});
  Scene<2> scene;
  scene.phases = phase_constants<2>(c);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const bool water = j < water_rows;
      scene.fluid.add({(i + 0.5) * dp, (j + 0.5) * dp}, water ? Phase::water : Phase::air,
                      water ? 1000.0 : 1.29);
    }
  return scene;
}

std::size_t index_at(const Scene<2>& scene, double x, double y) {
  for (std::size_t a = 0; a < scene.fluid.size(); ++a)
    if (norm(scene.fluid.position[a] - Vec2{x, y}) < 1e-9) return a;
  return scene.fluid.size();
}

} // namespace

TEST(PhaseMixing, AFlatInterfaceHasNoMixedParticles) {
  const double dp = 0.01;
  const PhaseMixing mixing = read_phase_mixing(layered(dp, 10), 2.0 * dp);
  EXPECT_EQ(mixing.air_in_water, 0u);
  EXPECT_EQ(mixing.water_in_air, 0u);
}

TEST(PhaseMixing, SingleParticlesOfOnePhaseInsideTheOtherAreCounted) {
  const double dp = 0.01;
  Scene<2> scene = layered(dp, 10);
  scene.fluid.phase[index_at(scene, 5.5 * dp, 3.5 * dp)] = Phase::air;     // one air in the water
  scene.fluid.phase[index_at(scene, 12.5 * dp, 16.5 * dp)] = Phase::water; // one droplet
  // A two-particle bubble is resolved (each has a neighbour of its own phase): not counted.
  scene.fluid.phase[index_at(scene, 14.5 * dp, 4.5 * dp)] = Phase::air;
  scene.fluid.phase[index_at(scene, 15.5 * dp, 4.5 * dp)] = Phase::air;
  const PhaseMixing mixing = read_phase_mixing(scene, 2.0 * dp);
  EXPECT_EQ(mixing.air_in_water, 1u);
  EXPECT_EQ(mixing.water_in_air, 1u);
}

// The water level's column tops use only dp-wide bins wholly inside the cut 3 dp off the walls. A
// wall column that leans out of the cut near the surface leaves its lower part in a bin the cut
// crosses; counted, that bin's top would sit 3 dp below the flat surface.
TEST(WaterLevel, ABinTheWallCutCrossesIsNotCounted) {
  const double dp = 0.01;
  Scene<2> scene = layered(dp, 10); // columns at (i + 1/2) dp, i = 0..19, tops at 9.5 dp
  scene.tank.present = true;
  scene.tank.inner_layer_lower = {-3.27 * dp, -1.0}; // the cut x_low = -0.27 dp: bin -1 is cut
  scene.tank.inner_layer_upper = {40.0 * dp, 1.0};
  for (int j = 0; j < 10; ++j) // the leaning column: in the cut below row 7, outside it above
    scene.fluid.add({(j < 7 ? -0.2 : -0.4) * dp, (j + 0.5) * dp}, Phase::water, 1000.0);
  const FluidReading reading = read_fluid(scene, dp, {0.0, -9.81});
  EXPECT_NEAR(reading.water_level_spread, 0.0, 1e-12);
  EXPECT_NEAR(reading.water_level, 10.0 * dp, 1e-12);
}
