// The reorder before the force pass (particles/particle_set.hpp): every field that the force pass
// reads is permuted as new[i] = old[order[i]], while the fields it overwrites (the fluid's rates,
// the solids' reactions) serve as the permutations' scratch and keep their size.
#include "slamsph/particles/particle_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

using namespace slamsph;

namespace {

// A shuffled order of n (a few fixed points are likely; the other particles all move).
std::vector<std::uint32_t> shuffled_order(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 random(3);
  std::shuffle(order.begin(), order.end(), random);
  return order;
}

} // namespace

TEST(ParticleReorder, TheFluidFieldsTheForcePassReadsArePermuted) {
  constexpr std::size_t n = 1000;
  FluidParticles<2> fluid;
  for (std::size_t i = 0; i < n; ++i) {
    const double value = static_cast<double>(i);
    fluid.add({{value, -value}}, i % 3 == 0 ? Phase::air : Phase::water, 1000.0 + value);
    fluid.velocity[i] = {{2 * value, 3 * value}};
    fluid.velocity_predicted[i] = {{4 * value, 5 * value}};
    fluid.density_mid[i] = 2000.0 + value;
    fluid.alpha[i] = 0.5 + value;
    fluid.acceleration[i] = {{6 * value, 7 * value}}; // the rates of the last step
    fluid.density_rate[i] = 8 * value;
  }
  const FluidParticles<2> before = fluid;
  const std::vector<std::uint32_t> order = shuffled_order(n);
  fluid.reorder_for_force_pass(order);
  ASSERT_EQ(fluid.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t old = order[i];
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(fluid.position[i][d], before.position[old][d]) << i;
      EXPECT_EQ(fluid.velocity[i][d], before.velocity[old][d]) << i;
      EXPECT_EQ(fluid.velocity_predicted[i][d], before.velocity_predicted[old][d]) << i;
    }
    EXPECT_EQ(fluid.density[i], before.density[old]) << i;
    EXPECT_EQ(fluid.density_mid[i], before.density_mid[old]) << i;
    EXPECT_EQ(fluid.alpha[i], before.alpha[old]) << i;
    EXPECT_EQ(fluid.phase[i], before.phase[old]) << i;
    EXPECT_EQ(fluid.id[i], before.id[old]) << i;
  }
  // the scratch: the force pass overwrites these for every particle, so only the sizes matter
  EXPECT_EQ(fluid.acceleration.size(), n);
  EXPECT_EQ(fluid.density_rate.size(), n);
  EXPECT_EQ(fluid.pressure.size(), n);
}

TEST(ParticleReorder, TheSolidFieldsArePermuted) {
  constexpr std::size_t n = 700;
  SolidParticles<2> solids;
  for (std::size_t i = 0; i < n; ++i) {
    const double value = static_cast<double>(i);
    solids.add({{value, -value}}, 1.0 + value, 1000.0 + value, static_cast<std::int32_t>(i % 4) - 1,
               {{2 * value, 3 * value}});
    solids.velocity[i] = {{4 * value, 5 * value}};
    solids.force[i] = {{6 * value, 7 * value}};
  }
  const SolidParticles<2> before = solids;
  const std::vector<std::uint32_t> order = shuffled_order(n);
  std::vector<double> scalar_scratch;
  solids.reorder_for_force_pass(order, scalar_scratch);
  ASSERT_EQ(solids.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t old = order[i];
    for (int d = 0; d < 2; ++d) {
      EXPECT_EQ(solids.position[i][d], before.position[old][d]) << i;
      EXPECT_EQ(solids.velocity[i][d], before.velocity[old][d]) << i;
      EXPECT_EQ(solids.body_offset[i][d], before.body_offset[old][d]) << i;
    }
    EXPECT_EQ(solids.mass[i], before.mass[old]) << i;
    EXPECT_EQ(solids.density[i], before.density[old]) << i;
    EXPECT_EQ(solids.body[i], before.body[old]) << i;
    EXPECT_EQ(solids.id[i], before.id[old]) << i;
  }
  EXPECT_EQ(solids.force.size(), n); // the reactions overwrite it for every particle
}
