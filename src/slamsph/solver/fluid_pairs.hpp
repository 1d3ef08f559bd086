// The fluid-fluid pair sum of one particle (paper eqs. 1, 3-8): the solver's hot loop, written so
// that the compiler turns it into SIMD code, and compiled for several x86-64 levels with the best
// one chosen at run time (fluid_pairs.cpp).
#pragma once

#include "slamsph/core/vec.hpp"
#include "slamsph/physics/kernel.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace slamsph {

/// Candidates per SIMD group: one 64-byte vector of the pair arithmetic's type (8 doubles or 16
/// floats), a multiple of every vector width in use. Each lane keeps its own partial sums, added
/// in a fixed order at the end (lane order in double, a pairwise tree in float), so the sum order
/// depends on the particle order alone: not on threads, instruction set or memory alignment.
template <typename Real>
inline constexpr int pair_lanes_of = static_cast<int>(64 / sizeof(Real));

/// A velocity as the pair sum reads it: Vec<Dim> in double precision, Dim floats in single.
template <int Dim, typename Real>
using PairVelocity =
    std::conditional_t<std::is_same_v<Real, double>, Vec<Dim>, std::array<Real, Dim>>;

/// What the pair sum reads of every fluid particle, as structure-of-arrays pointers. Real is the
/// type of the pair arithmetic (docs/method.md C25): double, or float with the positions (and so
/// x_ab) still in double.
template <int Dim, typename Real = double>
struct FluidPairFields {
  const Vec<Dim>* position = nullptr;
  const PairVelocity<Dim, Real>* velocity = nullptr; // v*, the predicted velocity
  const Real* density = nullptr;                     // rho^{n+1/2}
  const Real* inverse_density = nullptr;
  const Real* pressure = nullptr;
  // nu_b = alpha_b h c_b / 8 per particle (with the viscosity switch); null where nu is
  // constant per phase: then FluidPairConstants::own_nu and other_nu
  const Real* nu = nullptr;
  const Real* phase_index = nullptr; // the phase as a Real: one lane width in the loop
  std::size_t count = 0;
};

/// The constants of the sum for one particle's phase ("own") and the other phase.
struct FluidPairConstants {
  double own_mass = 0.0, other_mass = 0.0;
  double unlike_interface_coefficient = 0.0; // eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)|
  double r_min = 0.0;                        // floor of r in the viscosity term
  double eight_over_smoothing_length = 0.0;
  bool approaching_only = false;    // viscosity only for v_ab . x_ab < 0
  double background_pressure = 0.0; // P_bg, added to both pressures of a pair (method.md C22)
  // nu_b of a b of a's phase and of the other phase, where FluidPairFields::nu is null: exactly
  // the value that a per-particle array in the pair arithmetic's type would hold
  double own_nu = 0.0, other_nu = 0.0;
};

/// The particle a whose sums are taken.
template <int Dim>
struct FluidPairParticle {
  Vec<Dim> position, velocity;
  double density = 0.0, inverse_density = 0.0, pressure = 0.0;
  double nu = 0.0; // alpha_a h c_a / 8
  double phase_index = 0.0;
};

/// A run of candidate particles [begin, end) (one stencil row of the cell grid).
struct CandidateRange {
  std::uint32_t begin = 0, end = 0;
};

template <int Dim>
struct FluidPairSums {
  Vec<Dim> acceleration;     // -sum_b m_b [ ... ] grad_a W_ab (paper eq. 3)
  double density_rate = 0.0; // rho_a sum_b (m_b / rho_b) v_ab . grad_a W_ab (paper eq. 1)
};

/// Where the symmetric pair sum adds the terms of both particles of each pair: the sums of every
/// fluid particle as structure-of-arrays, in the pair arithmetic's type, zero before the first
/// pair. A call may write whole groups of `lanes` particles only inside [write_begin, write_end)
/// (where no other thread writes meanwhile); outside it, only the particles of its ranges.
template <int Dim, typename Real>
struct FluidPairAccumulators {
  std::array<Real*, Dim> acceleration{};
  Real* density_rate = nullptr;
  std::size_t write_begin = 0, write_end = 0;
};

/// The build of the pair sums that runs on this machine: "avx512", "avx2" or "baseline" (all give
/// the same bits).
const char* pair_sum_build();

/// What the caller knows of the candidates' phases: `any`, or `own_only` where every candidate in
/// the ranges is of a's phase (a cell whose whole stencil holds one fluid). With own_only the sum
/// does not form the unlike-phase terms, and gives the same bits as with `any`.
enum class CandidatePhases { any, own_only };

/// The sums of particle a over the candidates in `ranges` (which may include a itself and
/// particles beyond the support: both add exactly zero), in double-precision arithmetic.
FluidPairSums<2> sum_fluid_pairs(const FluidPairFields<2>& fields,
                                 const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                                 const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                                 int range_count,
                                 CandidatePhases candidate_phases = CandidatePhases::any);

/// The same in single-precision arithmetic: x_ab is formed in double and rounded to float, and
/// the lanes' partial sums are added in a fixed pairwise tree, then returned in double
/// (docs/method.md C25).
FluidPairSums<2> sum_fluid_pairs(const FluidPairFields<2, float>& fields,
                                 const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                                 const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                                 int range_count,
                                 CandidatePhases candidate_phases = CandidatePhases::any);

/// The symmetric form (docs/method.md C26): every candidate in `ranges` has an index above a, so
/// each pair is evaluated once, by its lower index. Adds a's terms (paper eqs. 1, 3-8) and, equal
/// and opposite, b's terms to `accumulators`: b's as each group is done, a's lanes once all its
/// pairs are done, in the fixed order of the lanes (as in sum_fluid_pairs). candidate_phases as
/// in sum_fluid_pairs.
void add_fluid_pairs_symmetric(const FluidPairFields<2>& fields,
                               const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                               const FluidPairParticle<2>& particle, std::size_t a,
                               const CandidateRange* ranges, int range_count,
                               const FluidPairAccumulators<2, double>& accumulators,
                               CandidatePhases candidate_phases = CandidatePhases::any);
void add_fluid_pairs_symmetric(const FluidPairFields<2, float>& fields,
                               const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                               const FluidPairParticle<2>& particle, std::size_t a,
                               const CandidateRange* ranges, int range_count,
                               const FluidPairAccumulators<2, float>& accumulators,
                               CandidatePhases candidate_phases = CandidatePhases::any);

} // namespace slamsph
