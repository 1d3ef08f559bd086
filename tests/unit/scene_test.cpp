// The initial water column (docs/method.md C24): its rows are compressed as their hydrostatic
// density says, so each particle's volume m/rho is the area it occupies and the column's surface
// is the exact surface of still Tait water of the same mass.
#include "slamsph/physics/kernel.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace slamsph;

namespace {

Case still_water_case(double dp) {
  return test::make_case(R"(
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
)",
                         {"resolution.dp=" + std::to_string(dp)});
}

} // namespace

// Sum_b (m_b/rho_b) W_ab depends only on the lattice when the volumes m/rho match the spacing; a
// uniform lattice with hydrostatic density (2.8 % denser at the bottom) would let it fall by
// 2.7 % from the surface to the bottom, and the pressure gradient pick up the difference.
TEST(WaterColumn, KernelSumOfVolumesIsTheSameAtEveryDepth) {
  const double dp = 0.02;
  const Case c = still_water_case(dp);
  const Scene<2> scene = build_scene(c);
  const WendlandC2<2> kernel(c.smoothing_length());
  const double mass = scene.phase_of(Phase::water).particle_mass;
  const double margin = 2.0 * c.smoothing_length(); // interior: full kernel support in water
  double lowest = 1e300, highest = -1e300;
  std::size_t interior = 0;
  for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
    const Vec2& xa = scene.fluid.position[a];
    if (xa[1] < margin || xa[1] > scene.still_water_level - margin || std::abs(xa[0]) > 0.3)
      continue;
    double volume_sum = 0.0;
    for (std::size_t b = 0; b < scene.fluid.size(); ++b)
      volume_sum +=
          mass / scene.fluid.density[b] * kernel.value(norm(xa - scene.fluid.position[b]));
    lowest = std::min(lowest, volume_sum);
    highest = std::max(highest, volume_sum);
    ++interior;
  }
  ASSERT_GT(interior, 100u);
  EXPECT_LT(highest - lowest, 1e-3) << "kernel sum of volumes from " << lowest << " to " << highest;
}

// The surface of still Tait water of mass rho_0 g H per unit area, where the closed form of
// dP/dy = -rho(P) g reaches P = 0: y_s = B ((1 + rho_0 g H / B)^k - 1) / (k rho_0 g),
// k = (gamma - 1)/gamma. The rows sum the same integral by the midpoint rule (error O(dp^2)).
TEST(WaterColumn, SurfaceIsTheExactSurfaceOfCompressedWater) {
  for (double dp : {0.02, 0.01}) {
    const Case c = still_water_case(dp);
    const Scene<2> scene = build_scene(c);
    const double depth = std::round(c.water_depth / dp) * dp;
    const double exact_surface = test::StillWater(c, depth).surface();
    EXPECT_NEAR(scene.still_water_level, exact_surface, 0.01 * dp) << "dp = " << dp;
    // 8.3 mm below the uncompressed depth at c_W = 14: the compression is not negligible.
    EXPECT_GT(depth - scene.still_water_level, 0.008);
  }
}

// Air fills the tank above the compressed water without a void: in every water column the first
// air particle is one lattice spacing above the top water particle (the top row is compressed by
// only 0.05 %), where a lattice cut at rows * dp would leave 8.3 mm of empty space.
TEST(WaterColumn, AirStartsAtTheCompressedSurface) {
  const double dp = 0.02;
  Case c = still_water_case(dp);
  c.air_enabled = true;
  const Scene<2> scene = build_scene(c);
  std::size_t columns_checked = 0;
  for (int column = 10; column < 40; ++column) {
    const double column_x = -0.5 + (column + 0.5) * dp; // the lattice's columns (tank 1 m wide)
    double top_water = -1e300, lowest_air = 1e300;
    for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
      const Vec2& x = scene.fluid.position[a];
      if (std::abs(x[0] - column_x) > 0.25 * dp) continue;
      if (scene.fluid.phase[a] == Phase::water)
        top_water = std::max(top_water, x[1]);
      else
        lowest_air = std::min(lowest_air, x[1]);
    }
    if (top_water < -1e299 || lowest_air > 1e299) continue;
    EXPECT_NEAR(lowest_air - top_water, dp, 1e-3 * dp) << "column at x = " << column_x;
    EXPECT_NEAR(lowest_air, scene.still_water_level + 0.5 * dp, 1e-9);
    ++columns_checked;
  }
  EXPECT_GT(columns_checked, 20u);
}
