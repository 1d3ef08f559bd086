#include "slamsph/solver/fluid_pairs.hpp"

#include "slamsph/physics/fluid_terms.hpp"

#include <algorithm>
#include <cmath>

// The sum is compiled for x86-64-v4 (AVX-512), v3 (AVX2) and the baseline, and the loader picks
// the best the machine has. The whole build uses -ffp-contract=off, so every version rounds each
// operation alike and all give the same bits.
// (-DSLAMSPH_NO_PAIR_CLONES builds the baseline alone, to compare.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) &&                             \
    !defined(SLAMSPH_NO_PAIR_CLONES)
#define SLAMSPH_PAIR_CLONES                                                                        \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SLAMSPH_PAIR_CLONES
#endif

namespace slamsph {
namespace {

template <int Dim, bool ApproachingOnly>
[[gnu::always_inline]] inline FluidPairSums<Dim>
sum_fluid_pairs_of(const FluidPairFields<Dim>& fields, const FluidPairConstants& constants,
                   const WendlandC2<Dim>& kernel, const FluidPairParticle<Dim>& particle,
                   const CandidateRange* ranges, int range_count) {
  const Vec<Dim>* position = fields.position;
  const Vec<Dim>* velocity = fields.velocity;
  const double* density = fields.density;
  const double* inverse_density = fields.inverse_density;
  const double* pressure = fields.pressure;
  const double* alpha = fields.alpha;
  const double* phase_index = fields.phase_index;
  const Vec<Dim> x_a = particle.position;
  const Vec<Dim> v_a = particle.velocity;
  const double rho_a = particle.density;
  const double inverse_rho_a = particle.inverse_density;
  // The background pressure P_bg of a and of every b, added here once (docs/method.md C22; 0 in
  // the paper): the pressure and interface terms see (P_a + P_bg) + (P_b + P_bg)
  const double p_a = particle.pressure + 2.0 * constants.background_pressure;
  const double nu_a = particle.nu;
  const double phase_a = particle.phase_index;
  // local copies: a select between two loads from memory would keep a branch in the loop
  const double own_mass = constants.own_mass, other_mass = constants.other_mass;
  const double own_nu_per_alpha = constants.own_nu_per_alpha;
  const double other_nu_per_alpha = constants.other_nu_per_alpha;
  const double unlike_interface_coefficient = constants.unlike_interface_coefficient;
  const double r_min = constants.r_min;
  const double eight_over_h = constants.eight_over_smoothing_length;

  std::array<std::array<double, pair_lanes>, Dim> acceleration_lanes{};
  std::array<double, pair_lanes> density_rate_lanes{};
  // One candidate b in one lane; in_range is 1, or 0 for a lane that only pads a group.
  const auto add_pair = [&](int lane, std::size_t b, double in_range)
      __attribute__((always_inline)) {
    Vec<Dim> x_ab;
    for (int d = 0; d < Dim; ++d)
      x_ab[d] = x_a[d] - position[b][d];
    const double r = std::sqrt(dot(x_ab, x_ab));
    // grad_a W_ab = grad_factor x_ab: zero outside the support, and x_ab = 0 for b = a
    const double grad_factor = in_range * kernel.gradient_factor_unchecked(r);
    Vec<Dim> v_ab;
    for (int d = 0; d < Dim; ++d)
      v_ab[d] = v_a[d] - velocity[b][d];
    const double v_dot_x = dot(v_ab, x_ab);
    const double rho_b = density[b];
    const double inverse_rho_b = inverse_density[b];
    const bool like_phase = phase_index[b] == phase_a;
    const double mass_b = like_phase ? own_mass : other_mass;
    const double nu_b = alpha[b] * (like_phase ? own_nu_per_alpha : other_nu_per_alpha);

    density_rate_lanes[lane] +=
        continuity_term(rho_a, mass_b * inverse_rho_b, grad_factor * v_dot_x);

    const double pressure_ab = pressure_term(p_a, pressure[b], inverse_rho_a, inverse_rho_b);
    double bracket = pressure_ab;
    bracket += interface_term(like_phase ? 0.0 : unlike_interface_coefficient, pressure_ab);
    // both forms are evaluated and one is selected, so that the loop has no branch
    const ViscosityRatio like_ratio = like_phase_viscosity_fraction(nu_a, nu_b, rho_a, rho_b);
    const ViscosityRatio unlike_ratio = unlike_phase_viscosity_fraction(nu_a, nu_b, rho_a, rho_b);
    const double viscous = viscosity_term(like_phase ? like_ratio : unlike_ratio, v_dot_x,
                                          std::max(r, r_min), eight_over_h);
    bracket += (!ApproachingOnly || v_dot_x < 0.0) ? viscous : 0.0;
    // Momentum (paper eq. 3): dv_a/dt = -sum_b m_b [ ... ] grad_a W_ab
    for (int d = 0; d < Dim; ++d)
      acceleration_lanes[d][lane] -= mass_b * bracket * grad_factor * x_ab[d];
  };

  const std::size_t n = fields.count;
  for (int range = 0; range < range_count; ++range) {
    const std::size_t end = ranges[range].end;
    std::size_t first = ranges[range].begin; // 64-bit indices: the loads are seen as contiguous
    for (; first + pair_lanes <= end; first += pair_lanes) {
#pragma omp simd
      for (int lane = 0; lane < pair_lanes; ++lane)
        add_pair(lane, first + static_cast<std::size_t>(lane), 1.0);
    }
    if (first == end) continue;
    if (n >= pair_lanes) {
      // The range's last, partial group, as the pair_lanes particles that end where the range
      // ends (or start at 0): contiguous loads, and the lanes outside [first, end) count zero.
      const std::size_t group =
          std::min<std::size_t>(end >= pair_lanes ? end - pair_lanes : 0, n - pair_lanes);
      const int lane_first = static_cast<int>(first - group);
      const int lane_end = static_cast<int>(end - group);
#pragma omp simd
      for (int lane = 0; lane < pair_lanes; ++lane)
        add_pair(lane, group + static_cast<std::size_t>(lane),
                 ((lane >= lane_first) & (lane < lane_end)) ? 1.0 : 0.0);
    } else { // fewer fluid particles than lanes: one lane per remaining candidate
      const int remaining = static_cast<int>(end - first);
      for (int lane = 0; lane < remaining; ++lane)
        add_pair(lane, first + static_cast<std::size_t>(lane), 1.0);
    }
  }

  FluidPairSums<Dim> sums;
  for (int lane = 0; lane < pair_lanes; ++lane) {
    for (int d = 0; d < Dim; ++d)
      sums.acceleration[d] += acceleration_lanes[d][lane];
    sums.density_rate += density_rate_lanes[lane];
  }
  return sums;
}

} // namespace

SLAMSPH_PAIR_CLONES
FluidPairSums<2> sum_fluid_pairs(const FluidPairFields<2>& fields,
                                 const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                                 const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                                 int range_count) {
  if (constants.approaching_only)
    return sum_fluid_pairs_of<2, true>(fields, constants, kernel, particle, ranges, range_count);
  return sum_fluid_pairs_of<2, false>(fields, constants, kernel, particle, ranges, range_count);
}

} // namespace slamsph
