// Wall models: how a solid particle k acts on a fluid particle a, and the reaction on k. A wall
// model is one object with one pair term, used by the fluid's rates and by the solids' reactions
// alike (solver/fluid_rates.cpp, solver/wall_reactions.cpp), so that action equals reaction by
// construction: the force on k is -m_a times the acceleration it gives a.
#pragma once

#include "slamsph/core/vec.hpp"
#include "slamsph/physics/boundary_terms.hpp"
#include "slamsph/physics/kernel.hpp"

namespace slamsph {

/// What a wall pair term reads of the fluid particle a.
template <int Dim>
struct WallPairFluid {
  Vec<Dim> velocity;                // v*, the predicted velocity
  double density = 0.0;             // rho^{n+1/2}
  double mass = 0.0;                // m_a, its phase's
  double sound_speed = 0.0;         // c_a, its phase's
  double wall_nu = 0.0;             // nu_a of the boundary viscosity (0: free slip, C18/C20)
  double background_pressure = 0.0; // P_bg of its phase (docs/method.md C22)
};

/// What a wall pair term reads of the solid particle k (its body's mass, density and velocity).
template <int Dim>
struct WallPairSolid {
  Vec<Dim> velocity;
  double mass = 0.0, density = 0.0;
};

/// The paper's wall (method.md §1.6-1.8): the Monaghan-Kajtar boundary force (paper eq. 9) and
/// the boundary viscosity, with the slamsph options of a hard core (C17) and the background
/// pressure a solid carries (C22).
template <int Dim>
class MonaghanKajtarWall {
public:
  MonaghanKajtarWall(const BoundaryTermConstants& constants, const WendlandC2<Dim>& kernel,
                     bool background_pressure)
      : constants_(constants), kernel_(kernel), background_pressure_(background_pressure) {}

  /// Adds to `acceleration` the acceleration of a due to k, term by term, at x_ak = x_a - x_k,
  /// r = |x_ak| < 2h. ApproachingOnly: the viscosity only where v_ak . x_ak < 0 (method.md A5).
  template <bool ApproachingOnly>
  [[gnu::always_inline]] void
  add_fluid_acceleration(Vec<Dim>& acceleration, const WallPairFluid<Dim>& a,
                         const WallPairSolid<Dim>& k, const Vec<Dim>& x_ak, double r) const {
    acceleration += boundary_force(constants_, a.sound_speed, a.mass, k.mass, x_ak, r);
    acceleration += boundary_core_force(constants_, a.sound_speed, x_ak, r);
    if (background_pressure_)
      acceleration +=
          boundary_background_force(constants_, kernel_, a.background_pressure, a.density, x_ak, r);
    const Vec<Dim> v_ak = a.velocity - k.velocity;
    if (!ApproachingOnly || dot(v_ak, x_ak) < 0.0)
      acceleration += boundary_viscous_force(constants_, kernel_, a.wall_nu, a.density, k.density,
                                             k.mass, x_ak, v_ak, r);
  }

  /// The force of the pair on k: -m_a times the acceleration that k gives a.
  template <bool ApproachingOnly>
  [[gnu::always_inline]] Vec<Dim> solid_reaction(const WallPairFluid<Dim>& a,
                                                 const WallPairSolid<Dim>& k, const Vec<Dim>& x_ak,
                                                 double r) const {
    Vec<Dim> acceleration{};
    add_fluid_acceleration<ApproachingOnly>(acceleration, a, k, x_ak, r);
    return -(a.mass * acceleration);
  }

private:
  BoundaryTermConstants constants_;
  WendlandC2<Dim> kernel_;
  bool background_pressure_;
};

} // namespace slamsph
