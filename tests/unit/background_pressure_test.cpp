// Background pressure (physics.background_pressure, docs/method.md C22): it adds nothing inside a
// uniform fluid, the tank walls carry it (P_bg per unit length of wall under a fluid at rest on
// the scene's lattice), and the wall term has its exact reaction on the solids.
#include "slamsph/solver/solver.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

using namespace slamsph;

namespace {

constexpr double background = 1.0e3; // P_bg [Pa]

// A closed tank, 0.5 m x 0.5 m, with air at rest density on the dp lattice whose first row lies
// dp/2 inside the wall faces (the lattice the scene gives water), no gravity.
Case closed_air_box() {
  return test::make_case(R"(
[tank]
width = 0.5
lid_height = 0.5
[water]
enabled = false
depth = 0.0
[plate]
enabled = false
[physics]
water_sound_speed = 14.0
gravity = 0.0
)",
                         {"resolution.dp=0.02"});
}

Scene<2> air_lattice_scene(const Case& c) {
  Scene<2> scene = build_scene(c);
  scene.fluid = {};
  const double offset = c.wall_layer_offset * c.dp;
  const Vec<2> face_lower = scene.tank.inner_layer_lower + Vec<2>{{offset, offset}};
  const Vec<2> face_upper = scene.tank.inner_layer_upper - Vec<2>{{offset, offset}};
  const double air_density = scene.phase_of(Phase::air).rest_density;
  for (double x = face_lower[0] + 0.5 * c.dp; x < face_upper[0]; x += c.dp)
    for (double y = face_lower[1] + 0.5 * c.dp; y < face_upper[1]; y += c.dp)
      scene.fluid.add({x, y}, Phase::air, air_density);
  return scene;
}

// The rates of the scene with the background pressure off and on (it is the phases' P_bg; the
// settings, with the solids' carried volume, are the same).
std::pair<Solver<2>, Solver<2>> without_and_with(const Case& c) {
  const SolverSettings<2> settings = solver_settings(c);
  Scene<2> scene = air_lattice_scene(c);
  Scene<2> background_scene = scene;
  for (auto& phase : background_scene.phases)
    phase.background_pressure = background;
  std::pair<Solver<2>, Solver<2>> solvers{Solver<2>(std::move(scene), settings),
                                          Solver<2>(std::move(background_scene), settings)};
  solvers.first.evaluate_rates();
  solvers.second.evaluate_rates();
  return solvers;
}

} // namespace

TEST(BackgroundPressure, TheWallCarriesItAndTheBulkFeelsNothing) {
  const Case c = closed_air_box();
  ASSERT_GT(solver_settings(c).boundary.carried_volume, 0.0);
  const auto [plain, with_background] = without_and_with(c);
  const auto& s0 = plain.scene();
  const auto& s1 = with_background.scene();
  const double h = c.smoothing_length();
  const double offset = c.wall_layer_offset * c.dp;
  const double face_left = s0.tank.inner_layer_lower[0] + offset;
  const double face_right = s0.tank.inner_layer_upper[0] - offset;
  const double face_bottom = s0.tank.inner_layer_lower[1] + offset;

  // The bottom wall's particles whose 2h neighbourhood holds only the regular lattice (none of
  // the side walls' fluid columns cut it off): the background part of their reactions is the
  // push of P_bg on that length of wall.
  double pushed_length = 0.0, background_force = 0.0;
  const double spacing = c.boundary_spacing();
  ASSERT_EQ(s0.solids.size(), s1.solids.size());
  for (std::size_t k = 0; k < s0.solids.size(); ++k) {
    const Vec<2> x = s0.solids.position[k];
    ASSERT_EQ(x, s1.solids.position[k]);
    if (x[1] < face_bottom && x[0] > face_left + 2.0 * h && x[0] < face_right - 2.0 * h &&
        x[1] > face_bottom - offset - 0.5 * spacing) { // the innermost layer gives the length
      pushed_length += spacing;
    }
    if (x[1] < face_bottom && x[0] > face_left + 2.0 * h && x[0] < face_right - 2.0 * h)
      background_force += s1.solids.force[k][1] - s0.solids.force[k][1];
  }
  ASSERT_GT(pushed_length, 0.3);
  // Pushed down by P_bg per unit length. The tolerance: the wall's spacing is stretched by 0.1 %
  // to fit the tank exactly, so its particles slide against the fluid lattice along the wall,
  // and the lattice sums of the calibration (done for aligned lattices) change by a few tenths of
  // a percent with that alignment: 1 %.
  EXPECT_NEAR(-background_force / pushed_length, background, 0.01 * background);

  // Inside, farther than 2h from every face, P_bg adds no acceleration (the lattice is symmetric
  // about every particle): zero to round-off of the pressure term, of size P_bg / (rho dp).
  const double air_density = s0.phase_of(Phase::air).rest_density;
  const double scale = background / (air_density * c.dp);
  std::size_t inside = 0;
  for (std::size_t a = 0; a < s0.fluid.size(); ++a) {
    const Vec<2> x = s0.fluid.position[a];
    ASSERT_EQ(x, s1.fluid.position[a]);
    const double from_faces = std::min({x[0] - face_left, face_right - x[0], x[1] - face_bottom,
                                        s0.tank.inner_layer_upper[1] - offset - x[1]});
    if (from_faces < 2.0 * h + c.dp) continue;
    ++inside;
    EXPECT_LT(norm(s1.fluid.acceleration[a] - s0.fluid.acceleration[a]), 1e-10 * scale)
        << "particle at " << x[0] << ", " << x[1];
  }
  EXPECT_GT(inside, 100u);
}

TEST(BackgroundPressure, WallTermIsEqualAndOpposite) {
  // The closed box with a random velocity field: the fluid's momentum rate from the solids equals
  // minus the solids' reactions, with the background term on.
  Case c = closed_air_box();
  c.background_pressure = background;
  Scene<2> scene = air_lattice_scene(c); // its phases carry c's background pressure
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
    scene.fluid.velocity[a] = {jitter(rng), jitter(rng)};
    scene.fluid.position[a] += 0.2 * c.dp * Vec<2>{{jitter(rng), jitter(rng)}};
  }
  const SolverSettings<2> settings = solver_settings(c);
  ASSERT_EQ(scene.phases[0].background_pressure, background);
  ASSERT_GT(settings.boundary.carried_volume, 0.0);
  Solver<2> solver(std::move(scene), settings);
  solver.evaluate_rates();
  const test::ReactionBalance balance = test::reaction_balance(solver.scene(), settings.gravity);
  EXPECT_GT(balance.scale, 1.0);
  EXPECT_LT(norm(balance.residual), 1e-10 * balance.scale);
}
