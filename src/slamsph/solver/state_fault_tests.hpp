// Solver<Dim>::state_fault and any_state_fault, inline: the kick (solver.cpp) tests each particle
// in its own pass, and find_state_faults (state_checks.cpp) tests them all.
#pragma once

#include "slamsph/solver/solver.hpp"

#include <cmath>
#include <limits>

namespace slamsph {

// What check_state finds wrong with fluid particle a, the first of: a non-finite state, a
// position outside the domain, a density outside [0.5, 2] rho_0 (any_state_fault makes the same
// tests without the early returns: a test changed or added here belongs there too, or the kick
// would not look for it)
template <int Dim>
[[gnu::always_inline]] inline StateFault Solver<Dim>::state_fault(std::size_t a) const {
  const auto& f = scene_.fluid;
  bool finite = std::isfinite(f.density[a]);
  for (int d = 0; d < Dim; ++d)
    finite = finite && std::isfinite(f.velocity[a][d]) && std::isfinite(f.position[a][d]);
  if (!finite) return StateFault::non_finite;
  // comparisons only, no division (the kick tests every particle): the sort's own check catches
  // a particle on the rounding of the upper edge
  if (!fluid_grid_.within_bounds(f.position[a])) return StateFault::outside;
  const double rest_density = scene_.phase_of(f.phase[a]).rest_density;
  if (f.density[a] < 0.5 * rest_density || f.density[a] > 2.0 * rest_density)
    return StateFault::density;
  return StateFault::none;
}

template <int Dim>
bool Solver<Dim>::any_state_fault(std::size_t begin, std::size_t end) const {
  const auto& f = scene_.fluid;
  static_assert(phase_count == 2, "the rest density selected between two phases");
  const double water_rest_density = scene_.phase_of(Phase::water).rest_density;
  const double air_rest_density = scene_.phase_of(Phase::air).rest_density;
  const Vec<Dim> lower = fluid_grid_.lower(), upper = fluid_grid_.upper();
  constexpr double largest = std::numeric_limits<double>::max();
  const double* density = f.density.data();
  const double* velocity = f.velocity.data()->c.data();
  const double* position = f.position.data()->c.data();
  unsigned faulty = 0;
  for (std::size_t a = begin; a < end; ++a) {
    // state_fault's tests, each 1 where it fails: !(|x| <= largest) is 1 for a NaN and an
    // infinity (not finite), as !(x >= lower) is for a NaN
    unsigned fails = !(std::abs(density[a]) <= largest);
    for (std::size_t d = 0; d < Dim; ++d) {
      const double x = position[Dim * a + d];
      fails |= !(std::abs(velocity[Dim * a + d]) <= largest);
      fails |= !(x >= lower[static_cast<int>(d)]);
      fails |= !(x < upper[static_cast<int>(d)]);
    }
    const double rest_density = f.phase[a] == Phase::water ? water_rest_density : air_rest_density;
    fails |= !(density[a] >= 0.5 * rest_density);
    fails |= !(density[a] <= 2.0 * rest_density);
    faulty |= fails;
  }
  return faulty != 0;
}

} // namespace slamsph
