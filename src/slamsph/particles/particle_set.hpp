// Structure-of-arrays particle storage for fluids and solids, reordered by cell each step.
#pragma once

#include "slamsph/core/vec.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace slamsph {

enum class Phase : std::uint8_t { water = 0, air = 1 };
inline constexpr int phase_count = 2;

/// Fluid particles. Between steps `position`, `velocity`, `density` hold the state at step n,
/// `acceleration` and `density_rate` the mid-step rates F^{n-1/2}, D^{n-1/2} of the last step.
template <int Dim>
struct FluidParticles {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<Vec<Dim>> velocity_predicted; // v* = v^n + dt/2 F^{n-1/2}, for velocity terms
  std::vector<Vec<Dim>> acceleration;
  std::vector<double> density;
  std::vector<double> density_mid; // rho^{n+1/2}
  std::vector<double> density_rate;
  std::vector<double> pressure; // P(rho^{n+1/2}) of the last force evaluation
  std::vector<double> alpha;    // viscosity coefficient (constant per phase, or switched)
  std::vector<Phase> phase;
  std::vector<std::uint32_t> id; // stable identity across reorderings

  std::size_t size() const { return position.size(); }

  void add(const Vec<Dim>& x, Phase p, double rho) {
    position.push_back(x);
    velocity.push_back({});
    velocity_predicted.push_back({});
    acceleration.push_back({});
    density.push_back(rho);
    density_mid.push_back(rho);
    density_rate.push_back(0.0);
    pressure.push_back(0.0);
    alpha.push_back(std::numeric_limits<double>::quiet_NaN()); // the solver sets the phase value
    phase.push_back(p);
    id.push_back(static_cast<std::uint32_t>(id.size()));
  }

  /// Applies new[i] = old[order[i]] to the fields that the force pass reads: all but
  /// `acceleration`, `density_rate` and `pressure`, which it overwrites for every particle. The
  /// last step's rates F^{n-1/2} and D^{n-1/2} are read only by the drift, before the sort, so
  /// `acceleration` and `density_rate` serve as the permutations' scratch: afterwards they hold
  /// old buffers of other fields until the force pass overwrites them.
  void reorder_for_force_pass(const std::vector<std::uint32_t>& order);
  /// Frees the capacity that push_back left beyond size() (the scene is built particle by
  /// particle).
  void shrink_to_fit();
};

inline constexpr std::int32_t tank_body = -1;
inline constexpr std::int32_t gate_body = -2; // the dam-break gate, removed at release

/// Boundary-force particles: the tank (body = -1) and rigid bodies (body >= 0).
template <int Dim>
struct SolidParticles {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<Vec<Dim>> body_offset; // position relative to the body's reference point
  std::vector<Vec<Dim>> force;       // reaction from the fluid, F_k [N/m]
  std::vector<double> mass;
  std::vector<double> density;
  std::vector<std::int32_t> body;
  std::vector<std::uint32_t> id;

  std::size_t size() const { return position.size(); }

  void add(const Vec<Dim>& x, double m, double rho, std::int32_t body_index,
           const Vec<Dim>& offset) {
    position.push_back(x);
    velocity.push_back({});
    body_offset.push_back(offset);
    force.push_back({});
    mass.push_back(m);
    density.push_back(rho);
    body.push_back(body_index);
    id.push_back(static_cast<std::uint32_t>(id.size()));
  }

  /// Applies new[i] = old[order[i]] to all fields but `force`, which the reactions overwrite
  /// for every particle (with NaN where not computed) and which serves as the scratch of the
  /// vector fields' permutations.
  void reorder_for_force_pass(const std::vector<std::uint32_t>& order,
                              std::vector<double>& scalar_scratch);
  void shrink_to_fit();

  /// Removes the particles of one body (the gate at release); the others keep their order.
  void remove_body(std::int32_t body_index) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < size(); ++k) {
      if (body[k] == body_index) continue;
      position[kept] = position[k], velocity[kept] = velocity[k];
      body_offset[kept] = body_offset[k], force[kept] = force[k];
      mass[kept] = mass[k], density[kept] = density[k], body[kept] = body[k], id[kept] = id[k];
      ++kept;
    }
    position.resize(kept), velocity.resize(kept), body_offset.resize(kept), force.resize(kept);
    mass.resize(kept), density.resize(kept), body.resize(kept), id.resize(kept);
  }
};

namespace detail {
template <class T>
void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order,
             std::vector<T>& scratch) {
  scratch.resize(field.size());
  const std::size_t n = field.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    scratch[i] = field[order[i]];
  field.swap(scratch);
}
template <class T>
void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
  std::vector<T> scratch;
  permute(field, order, scratch);
}
} // namespace detail

template <int Dim>
void FluidParticles<Dim>::reorder_for_force_pass(const std::vector<std::uint32_t>& order) {
  detail::permute(position, order, acceleration);
  detail::permute(velocity, order, acceleration);
  detail::permute(velocity_predicted, order, acceleration);
  detail::permute(density, order, density_rate);
  detail::permute(density_mid, order, density_rate);
  detail::permute(alpha, order, density_rate);
  detail::permute(phase, order);
  detail::permute(id, order);
}

template <int Dim>
void FluidParticles<Dim>::shrink_to_fit() {
  position.shrink_to_fit(), velocity.shrink_to_fit(), velocity_predicted.shrink_to_fit();
  acceleration.shrink_to_fit(), density.shrink_to_fit(), density_mid.shrink_to_fit();
  density_rate.shrink_to_fit(), pressure.shrink_to_fit(), alpha.shrink_to_fit();
  phase.shrink_to_fit(), id.shrink_to_fit();
}

template <int Dim>
void SolidParticles<Dim>::reorder_for_force_pass(const std::vector<std::uint32_t>& order,
                                                 std::vector<double>& ss) {
  detail::permute(position, order, force);
  detail::permute(velocity, order, force);
  detail::permute(body_offset, order, force);
  detail::permute(mass, order, ss);
  detail::permute(density, order, ss);
  detail::permute(body, order);
  detail::permute(id, order);
}

template <int Dim>
void SolidParticles<Dim>::shrink_to_fit() {
  position.shrink_to_fit(), velocity.shrink_to_fit(), body_offset.shrink_to_fit();
  force.shrink_to_fit(), mass.shrink_to_fit(), density.shrink_to_fit();
  body.shrink_to_fit(), id.shrink_to_fit();
}

} // namespace slamsph
