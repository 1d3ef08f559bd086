// RigidBody<Dim>: a body of boundary-force particles driven by the summed fluid reactions plus
// gravity (method.md §1.8). Translation only for now; `free_axes` constrains the motion
// (the plate: vertical only, A18). Rotation would add an orientation and angular velocity here and
// rotate `body_offset` of the body's particles in `place_particles`.
#pragma once

#include "slamsph/core/vec.hpp"
#include "slamsph/particles/particle_set.hpp"

#include <string>

namespace slamsph {

template <int Dim>
struct RigidBody {
  std::string name;
  double mass = 0.0;             // M [kg/m]
  Vec<Dim> position{};           // reference point (centre of the particle rectangle) [m]
  Vec<Dim> velocity{};           // V^n
  Vec<Dim> velocity_predicted{}; // V* = V^n + dt/2 A^{n-1/2}
  Vec<Dim> acceleration{};       // A^{n+1/2} of the last step (dV/dt)
  Vec<Dim> fluid_force{};        // sum of particle reactions of the last step [N/m]
  Vec<Dim> free_axes{};          // 1 where the body may move, 0 where constrained
  bool held = false;             // held in place (settling stage, or a fixed body)
  Vec<Dim> local_lower{};        // bounding box of its particles, relative to `position`
  Vec<Dim> local_upper{};
  double column_spacing = 0.0; // spacing of particle columns (for strip-force probes)

  Vec<Dim> lower() const { return position + local_lower; }
  Vec<Dim> upper() const { return position + local_upper; }

  // dX/dt = V, M dV/dt = sum_k F_k + M g, restricted to the free axes (paper eqs. 11-12)
  Vec<Dim> acceleration_from(const Vec<Dim>& force, const Vec<Dim>& gravity) const {
    Vec<Dim> a = force * (1.0 / mass) + gravity;
    for (int d = 0; d < Dim; ++d)
      a[d] *= free_axes[d];
    return a;
  }
};

/// Moves the particles of `body_index` rigidly with the body and gives them `velocity`.
template <int Dim>
void place_particles(SolidParticles<Dim>& solids, int body_index, const RigidBody<Dim>& body,
                     const Vec<Dim>& velocity) {
  const std::size_t n = solids.size();
  for (std::size_t k = 0; k < n; ++k)
    if (solids.body[k] == body_index) solids.position[k] = body.position + solids.body_offset[k];
  solids.set_body_velocity(body_index, velocity);
}

} // namespace slamsph
