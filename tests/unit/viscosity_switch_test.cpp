// Morris & Monaghan (1997) viscosity switch: without compression alpha relaxes to alpha_min with
// the time constant tau = h / (decay c); under compression it rises toward the phase's alpha.
#include "slamsph/solver/solver.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slamsph;

namespace {
Scene<2> block(double density_factor, double velocity_scale) {
  const Case c =
      test::make_case("[plate]\nenabled = false\n[tank]\nwidth = 1.0\n", {"resolution.dp=0.01"});
  Scene<2> scene;
  scene.phases = phase_constants<2>(c);
  scene.domain_lower = {-1.0, -1.0};
  scene.domain_upper = {1.0, 1.0};
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      const Vec2 x{(i - 5.5) * c.dp, (j - 5.5) * c.dp};
      scene.fluid.add(x, Phase::water, 1000.0 * density_factor);
      scene.fluid.velocity.back() = -velocity_scale * x; // uniform compression when > 0
    }
  return scene;
}

SolverSettings<2> switch_settings() {
  SolverSettings<2> s;
  s.smoothing_length = 0.015;
  s.boundary = {0.02, 0.015, 1.5e-5};
  s.gravity = {0.0, 0.0};
  s.acceleration_factor = 0.0;
  s.viscosity_switch = true;
  s.alpha_min = 0.05;
  s.switch_decay = 0.2;
  return s;
}
} // namespace

TEST(ViscositySwitch, RelaxesToAlphaMinWithoutCompression) {
  // A block at rest at rest density: D = 0, so alpha_{n+1} = alpha_n - dt (alpha_n -
  // alpha_min)/tau.
  Solver<2> solver(block(1.0, 0.0), switch_settings());
  const double dt = 1e-4, tau = 0.015 / (0.2 * solver.scene().phases[0].sound_speed);
  const int steps = 20;
  for (int n = 0; n < steps; ++n)
    solver.step(dt);
  const double expected = 0.05 + (0.5 - 0.05) * std::pow(1.0 - dt / tau, steps);
  // the centre particle, far from the free edges of the block (no spurious compression there)
  const auto& f = solver.scene().fluid;
  std::size_t centre = 0;
  for (std::size_t a = 0; a < f.size(); ++a)
    if (norm(f.position[a]) < norm(f.position[centre])) centre = a;
  EXPECT_NEAR(f.alpha[centre], expected, 1e-3 * 0.5);
  EXPECT_LT(f.alpha[centre], 0.5);
}

TEST(ViscositySwitch, RisesUnderCompression) {
  // From alpha_min, a uniform compression v = -k x (div v = -2k, so D/rho = 2k in the interior)
  // drives alpha up at the rate 2k (alpha_phase - alpha); at rest it stays at alpha_min.
  const double k = 200.0, dt = 1e-5;
  const int steps = 20;
  Solver<2> relaxed(block(1.0, 0.0), switch_settings());
  Solver<2> compressed(block(1.0, k), switch_settings());
  for (auto* solver : {&relaxed, &compressed})
    for (auto& alpha : solver->scene().fluid.alpha)
      alpha = 0.05;
  for (int n = 0; n < steps; ++n) {
    relaxed.step(dt);
    compressed.step(dt);
  }
  auto centre_alpha = [](const Solver<2>& solver) {
    const auto& f = solver.scene().fluid;
    std::size_t centre = 0;
    for (std::size_t a = 0; a < f.size(); ++a)
      if (norm(f.position[a]) < norm(f.position[centre])) centre = a;
    return f.alpha[centre];
  };
  // Without decay the rise would be 2k (0.5 - 0.05) t = 0.036; the decay toward alpha_min takes
  // back less than half of it over this time.
  EXPECT_NEAR(centre_alpha(relaxed), 0.05, 1e-12);
  EXPECT_GT(centre_alpha(compressed), 0.05 + 0.5 * 2 * k * 0.45 * steps * dt);
  EXPECT_LT(centre_alpha(compressed), 0.05 + 2 * k * 0.45 * steps * dt);
  for (double alpha : compressed.scene().fluid.alpha)
    EXPECT_LE(alpha, 0.5);
}
