// Scene: the particles and bodies a Case describes (method.md §1.5, §1.11), ready for the solver.
#pragma once

#include "slamsph/bodies/rigid_body.hpp"
#include "slamsph/case/case.hpp"
#include "slamsph/particles/particle_set.hpp"
#include "slamsph/physics/eos.hpp"

#include <array>
#include <vector>

namespace slamsph {

/// Axis-aligned box of the tank's innermost boundary layer: a fluid particle outside it has
/// passed through a wall.
template <int Dim>
struct TankGeometry {
  bool present = false;
  bool lid = false;
  Vec<Dim> inner_layer_lower{};
  Vec<Dim> inner_layer_upper{};
  // The dam-break gate (water.gate): a slab of wall layers x in [gate_inner_x, gate_outer_x]
  // from floor to lid, present until release.
  bool gate = false;
  double gate_inner_x = 0.0;
  double gate_outer_x = 0.0;
};

template <int Dim>
struct Scene {
  FluidParticles<Dim> fluid;
  SolidParticles<Dim> solids;
  std::vector<RigidBody<Dim>> bodies;
  std::array<PhaseConstants, phase_count> phases{};
  TankGeometry<Dim> tank;
  Vec<Dim> domain_lower{}; // every particle must stay inside [domain_lower, domain_upper)
  Vec<Dim> domain_upper{};
  double still_water_level = 0.0;

  const PhaseConstants& phase_of(Phase p) const { return phases[static_cast<int>(p)]; }
  std::size_t count(Phase p) const;
  std::size_t count_solids(bool bodies_only) const;
};

/// Per-phase constants from the case: rho_0, c, gamma, nu = alpha h c / 8, m = rho_0 dp^Dim.
template <int Dim>
std::array<PhaseConstants, phase_count> phase_constants(const Case& c);

/// Builds the 2D scene: tank walls (layers, full-block corners, optional lid), water block with
/// hydrostatic density, air lattice, and the plate as a filled rectangle of boundary particles.
Scene<2> build_scene(const Case& c);

} // namespace slamsph
