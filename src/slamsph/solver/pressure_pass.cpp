// Step 2's first pass: the pressure of every fluid particle from its mid-step density (Tait,
// method.md §1.3), with what the fluid pair engine reads of it besides the state.
#include "slamsph/solver/chunk_runs.hpp"
#include "slamsph/solver/solver.hpp"

namespace slamsph {

template <int Dim>
void Solver<Dim>::compute_pressure() {
  auto& f = scene_.fluid;
  const std::size_t n = f.size();
  // nu per particle only with the viscosity switch, else the phase's (FluidPairConstants::own_nu)
  const bool nu_per_particle = settings_.viscosity_switch;
  inverse_density_.resize(n);
  if (nu_per_particle) nu_.resize(n);
  phase_index_.resize(n);
  std::array<double, phase_count> nu_per_alpha_of{};
  for (int p = 0; p < phase_count; ++p)
    nu_per_alpha_of[static_cast<std::size_t>(p)] = phase_nu_per_alpha(p);
  // In shared chunks: an air particle's pressure costs a pow call and a water particle's four
  // multiplications, and the air lies above the water, so equal index ranges are unequal work.
  const auto set_fields_of_chunk = [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t a = begin; a < end; ++a) {
      f.pressure[a] = tait_pressure(scene_.phase_of(f.phase[a]), f.density_mid[a]);
      inverse_density_[a] = 1.0 / f.density_mid[a];
      // nu_b of every particle once per step, not in each of its pairs
      if (nu_per_particle)
        nu_[a] = alpha_of(a) * nu_per_alpha_of[static_cast<std::size_t>(f.phase[a])];
      phase_index_[a] = static_cast<double>(f.phase[a]);
    }
  };
  for_each_chunk_of_particles(n, particle_chunk, set_fields_of_chunk);
}

template void Solver<2>::compute_pressure();

} // namespace slamsph
