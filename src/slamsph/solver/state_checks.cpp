// The checks of the state after each step: a non-finite value, a particle outside the domain, a
// density out of range, a collapsing time step. The run stops with the particle and the quantity.
#include "slamsph/solver/solver.hpp"
#include "slamsph/solver/state_fault_tests.hpp"

#include <fmt/format.h>

namespace slamsph {

#pragma omp declare reduction(lowest:StateFaults                                                   \
                              : omp_out.merge(omp_in)) initializer(omp_priv = omp_orig)

template <int Dim>
StateFaults Solver<Dim>::find_state_faults() const {
  const std::size_t n = scene_.fluid.size();
  StateFaults faults = StateFaults::none(n);
#pragma omp parallel for schedule(static) reduction(lowest : faults)
  for (std::size_t a = 0; a < n; ++a)
    faults.offer(state_fault(a), a);
  return faults;
}

// Stops the run at the first (lowest-index) offending particle of each check, so that the report
// does not depend on the threads, and when the time step has collapsed.
template <int Dim>
void Solver<Dim>::check_state(const StateFaults& faults) const {
  const std::size_t n = scene_.fluid.size();
  if (faults.non_finite < n)
    fail_particle(faults.non_finite, "has a non-finite position, velocity or density");
  if (faults.outside < n) fail_particle(faults.outside, "left the domain");
  if (faults.density < n) fail_particle(faults.density, "has a density outside [0.5, 2] rho_0");
  if (step_count_ > 0 && initial_time_step_ > 0.0 && last_time_step_ < 1e-4 * initial_time_step_)
    throw SimulationError(fmt::format("t = {:.6g} s, step {}: the time step collapsed to {:.3g} s "
                                      "(initial {:.3g} s): accelerations are diverging",
                                      time_, step_count_, last_time_step_, initial_time_step_));
}

template <int Dim>
void Solver<Dim>::fail_particle(std::size_t a, const std::string& what) const {
  const auto& f = scene_.fluid;
  std::string position, velocity;
  for (int d = 0; d < Dim; ++d) {
    position += fmt::format("{}{:.6g}", d ? ", " : "", f.position[a][d]);
    velocity += fmt::format("{}{:.6g}", d ? ", " : "", f.velocity[a][d]);
  }
  throw SimulationError(fmt::format(
      "t = {:.6g} s, step {}: fluid particle {} ({}) {}: position ({}) m, velocity ({}) m/s, "
      "density {:.6g} kg/m^3",
      time_, step_count_, f.id[a], f.phase[a] == Phase::water ? "water" : "air", what, position,
      velocity, f.density[a]));
}

template StateFaults Solver<2>::find_state_faults() const;
template void Solver<2>::check_state(const StateFaults&) const;
template void Solver<2>::fail_particle(std::size_t, const std::string&) const;

} // namespace slamsph
