// The SIMD pair sum (solver/fluid_pairs.cpp) against the pair terms of paper eqs. 1, 3-8 summed
// one neighbour at a time, as the spec writes them: the grouping into lanes, the padding lanes,
// the evaluation of candidates outside the support and of a itself, and the one-division form of
// the viscosity may change the last bits of each term, and nothing else.
#include "slamsph/physics/fluid_terms.hpp"
#include "slamsph/solver/fluid_pairs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

using namespace slamsph;

namespace {

struct Cloud {
  std::vector<Vec<2>> position, velocity;
  std::vector<double> density, inverse_density, pressure, alpha, phase_index;
  std::vector<double> nu; // alpha h c / 8 of the particle's phase, as the pair sum reads it
};

constexpr double h = 0.01;
constexpr double rest_density[2] = {1000.0, 1.29};
constexpr double sound_speed[2] = {14.0, 140.0};
constexpr double particle_mass[2] = {1000.0 * 1e-4, 1.29 * 1e-4};
double nu_per_alpha(int phase) {
  return h * sound_speed[phase] / 8.0;
}

// n particles, about half air, in a square of side 5h (so that some candidates lie beyond 2h)
Cloud make_cloud(std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const int phase = unit(random) < 0.5 ? 0 : 1;
    c.position.push_back({{5 * h * unit(random), 5 * h * unit(random)}});
    c.velocity.push_back({{unit(random) - 0.5, unit(random) - 0.5}});
    const double rho = rest_density[phase] * (1.0 + 0.02 * (unit(random) - 0.5));
    c.density.push_back(rho);
    c.inverse_density.push_back(1.0 / rho);
    c.pressure.push_back(rest_density[phase] * 100.0 * (unit(random) - 0.3));
    c.alpha.push_back(0.05 + 0.5 * unit(random));
    c.phase_index.push_back(phase);
    c.nu.push_back(c.alpha.back() * nu_per_alpha(phase));
  }
  return c;
}

// Particle a of cloud c as the pair sum takes it (nu_a = alpha_a h c_a / 8).
FluidPairParticle<2> pair_particle_of(const Cloud& c, std::size_t a) {
  const int phase_a = static_cast<int>(c.phase_index[a]);
  return {c.position[a],        c.velocity[a], c.density[a],
          c.inverse_density[a], c.pressure[a], c.alpha[a] * h * sound_speed[phase_a] / 8.0,
          c.phase_index[a]};
}

FluidPairConstants constants_for(int phase, bool approaching_only,
                                 double background_pressure = 0.0) {
  FluidPairConstants k;
  k.own_mass = particle_mass[phase];
  k.other_mass = particle_mass[1 - phase];
  k.unlike_interface_coefficient = interface_coefficient(0.08, rest_density[0], rest_density[1]);
  k.r_min = 0.1 * h;
  k.eight_over_smoothing_length = 8.0 / h;
  k.approaching_only = approaching_only;
  k.background_pressure = background_pressure;
  return k;
}

struct Reference {
  Vec<2> acceleration;
  double density_rate = 0.0;
  Vec<2> acceleration_scale; // sum of |terms|, the size of the rounding the sum can carry
  double density_rate_scale = 0.0;
  // The same with the magnitudes taken before the cancellations inside each term (in v_ab . x_ab,
  // in P_a + P_b, and in s = 1 - q/2 of the kernel near the edge of its support, whose rounding
  // moves s^3 by 3 (q/2) / s roundings): the size of the rounding a sum from rounded inputs can
  // carry.
  Vec<2> acceleration_operand_scale;
  double density_rate_operand_scale = 0.0;
};

// Paper eqs. 1 and 3 with eqs. 4-8, term by term, over the neighbours inside the support.
// A background pressure P_bg (docs/method.md C22) is added to both pressures of every pair.
Reference reference_sum(const Cloud& c, std::size_t a, const std::vector<CandidateRange>& ranges,
                        bool approaching_only, double background_pressure) {
  const WendlandC2<2> kernel(h);
  const int phase_a = static_cast<int>(c.phase_index[a]);
  const double nu_a = c.alpha[a] * h * sound_speed[phase_a] / 8.0;
  const double interface = interface_coefficient(0.08, rest_density[0], rest_density[1]);
  Reference sum;
  for (const CandidateRange& range : ranges)
    for (std::size_t b = range.begin; b < range.end; ++b) {
      const Vec<2> x_ab = c.position[a] - c.position[b];
      const double r = std::sqrt(dot(x_ab, x_ab));
      if (b == a || r >= 2.0 * h) continue;
      const int phase_b = static_cast<int>(c.phase_index[b]);
      const Vec<2> grad_w = kernel.gradient(x_ab, r);
      const Vec<2> v_ab = c.velocity[a] - c.velocity[b];
      const double rho_a = c.density[a], rho_b = c.density[b];
      const double continuity =
          continuity_term(rho_a, particle_mass[phase_b] / rho_b, dot(v_ab, grad_w));
      sum.density_rate += continuity;
      sum.density_rate_scale += std::abs(continuity);
      const double q = r / h, edge = 1.0 - 0.5 * q;
      const double kernel_condition = 1.0 + 1.5 * q / edge;
      const double v_dot_x_operands =
          std::abs(v_ab[0] * x_ab[0]) + std::abs(v_ab[1] * x_ab[1]); // |v_ab . x_ab| at most
      sum.density_rate_operand_scale +=
          kernel_condition *
          std::abs(continuity_term(rho_a, particle_mass[phase_b] / rho_b,
                                   kernel.gradient_factor(r) * v_dot_x_operands));
      const double pressure_a = c.pressure[a] + background_pressure;
      const double pressure_b = c.pressure[b] + background_pressure;
      const double pressure = (pressure_a + pressure_b) / (rho_a * rho_b);
      double bracket = pressure;
      if (phase_a != phase_b) bracket += interface_term(interface, pressure);
      if (!approaching_only || dot(v_ab, x_ab) < 0.0) {
        const double nu_b = c.alpha[b] * h * sound_speed[phase_b] / 8.0;
        const double ratio = phase_a == phase_b
                                 ? like_phase_viscosity_ratio(nu_a, nu_b, rho_a, rho_b)
                                 : unlike_phase_viscosity_ratio(nu_a, nu_b, rho_a, rho_b);
        bracket += viscosity_term(ratio, dot(v_ab, x_ab), std::max(r, 0.1 * h), 8.0 / h);
      }
      const double bracket_operands =
          (std::abs(pressure_a) + std::abs(pressure_b)) / (rho_a * rho_b) * (1.0 + interface) +
          std::abs(viscosity_term(
              phase_a == phase_b
                  ? like_phase_viscosity_ratio(nu_a, c.alpha[b] * h * sound_speed[phase_b] / 8.0,
                                               rho_a, rho_b)
                  : unlike_phase_viscosity_ratio(nu_a, c.alpha[b] * h * sound_speed[phase_b] / 8.0,
                                                 rho_a, rho_b),
              v_dot_x_operands, std::max(r, 0.1 * h), 8.0 / h));
      for (int d = 0; d < 2; ++d) {
        const double term = -particle_mass[phase_b] * bracket * grad_w[d];
        sum.acceleration[d] += term;
        sum.acceleration_scale[d] += std::abs(term);
        sum.acceleration_operand_scale[d] +=
            kernel_condition * std::abs(particle_mass[phase_b] * bracket_operands * grad_w[d]);
      }
    }
  return sum;
}

// The cloud's fields rounded to float, as the solver's single-precision mirrors hold them.
struct SingleCloud {
  std::vector<std::array<float, 2>> velocity;
  std::vector<float> density, inverse_density, pressure, nu, phase_index;
  explicit SingleCloud(const Cloud& c) {
    for (std::size_t i = 0; i < c.position.size(); ++i) {
      velocity.push_back(
          {static_cast<float>(c.velocity[i][0]), static_cast<float>(c.velocity[i][1])});
      density.push_back(static_cast<float>(c.density[i]));
      inverse_density.push_back(static_cast<float>(c.inverse_density[i]));
      pressure.push_back(static_cast<float>(c.pressure[i]));
      // as the solver rounds it: float(alpha) float(h c / 8), in float
      nu.push_back(static_cast<float>(c.alpha[i]) *
                   static_cast<float>(nu_per_alpha(static_cast<int>(c.phase_index[i]))));
      phase_index.push_back(static_cast<float>(c.phase_index[i]));
    }
  }
};

// The sum in double precision: a few roundings per term, summed in another order, are 1e-13 of
// the sum of |terms|. In single precision (docs/method.md C25): about 20 roundings of the unit
// roundoff 6e-8 per term (x_ab and every field rounded to float, then the arithmetic), and a few
// more in each lane's running sum and in the tree that adds the lanes, so 3e-6 of the sum of
// |terms| (measured: between 3e-7 and 3e-6 of it).
void expect_sums_match(const Cloud& c, const std::vector<CandidateRange>& ranges,
                       bool approaching_only, double background_pressure = 0.0,
                       bool single_precision = false) {
  FluidPairFields<2> fields{c.position.data(),        c.velocity.data(), c.density.data(),
                            c.inverse_density.data(), c.pressure.data(), c.nu.data(),
                            c.phase_index.data(),     c.position.size()};
  const SingleCloud single(c);
  FluidPairFields<2, float> single_fields{c.position.data(),         single.velocity.data(),
                                          single.density.data(),     single.inverse_density.data(),
                                          single.pressure.data(),    single.nu.data(),
                                          single.phase_index.data(), c.position.size()};
  const double tolerance = single_precision ? 3e-6 : 1e-13;
  const WendlandC2<2> kernel(h);
  for (std::size_t a = 0; a < c.position.size(); ++a) {
    const int phase_a = static_cast<int>(c.phase_index[a]);
    const FluidPairParticle<2> particle = pair_particle_of(c, a);
    const FluidPairConstants k = constants_for(phase_a, approaching_only, background_pressure);
    const int count = static_cast<int>(ranges.size());
    const FluidPairSums<2> sums =
        single_precision ? sum_fluid_pairs(single_fields, k, kernel, particle, ranges.data(), count)
                         : sum_fluid_pairs(fields, k, kernel, particle, ranges.data(), count);
    const Reference expected = reference_sum(c, a, ranges, approaching_only, background_pressure);
    EXPECT_NEAR(sums.density_rate, expected.density_rate, tolerance * expected.density_rate_scale)
        << "particle " << a;
    for (int d = 0; d < 2; ++d)
      EXPECT_NEAR(sums.acceleration[d], expected.acceleration[d],
                  tolerance * expected.acceleration_scale[d])
          << "particle " << a << ", component " << d;
  }
}

} // namespace

TEST(FluidPairs, SumMatchesTermByTermSumOverRangesOfEveryLength) {
  const Cloud c = make_cloud(61, 7);
  // lengths 0, 1, 7, 8, 9, 16 and 20: full groups, partial groups, a range that starts at 0 and
  // one that ends at n, with particle a inside some of them
  const std::vector<CandidateRange> ranges{{0, 9},   {9, 9},   {10, 11}, {11, 18},
                                           {18, 26}, {26, 42}, {41, 61}};
  expect_sums_match(c, ranges, false);
  expect_sums_match(c, ranges, true);
}

TEST(FluidPairs, SumWithBackgroundPressureMatchesTermByTermSum) {
  // P_bg of the order of the pressures in the cloud, so that a background added once instead of
  // twice, or left out of the interface term, is far outside the tolerance
  const Cloud c = make_cloud(61, 13);
  const std::vector<CandidateRange> ranges{{0, 9}, {10, 29}, {29, 61}};
  expect_sums_match(c, ranges, false, 2.0e3);
  expect_sums_match(c, ranges, true, 2.0e3);
}

TEST(FluidPairs, SumMatchesWithFewerParticlesThanLanes) {
  const Cloud c = make_cloud(5, 11);
  expect_sums_match(c, {{0, 5}}, false);
  expect_sums_match(c, {{0, 2}, {2, 5}}, true);
}

TEST(FluidPairs, SinglePrecisionSumMatchesTermByTermSumInDouble) {
  // 16 lanes: ranges of lengths 0, 1, 15, 16, 17 and 40, and clouds smaller than a group
  const Cloud c = make_cloud(89, 17);
  const std::vector<CandidateRange> ranges{{0, 15},  {15, 15}, {15, 16},
                                           {16, 32}, {32, 49}, {49, 89}};
  for (const bool approaching_only : {false, true}) {
    expect_sums_match(c, ranges, approaching_only, 0.0, true);
    expect_sums_match(c, ranges, approaching_only, 2.0e3, true);
  }
  const Cloud small = make_cloud(12, 19);
  expect_sums_match(small, {{0, 12}}, false, 0.0, true);
  expect_sums_match(small, {{0, 5}, {5, 12}}, true, 0.0, true);
}

TEST(FluidPairs, CandidatesBeyondTheSupportAddNothing) {
  // a second cloud far away (> 2h) joined to the candidates leaves every sum bit-identical
  Cloud c = make_cloud(24, 3);
  const Cloud far = make_cloud(24, 5);
  for (std::size_t i = 0; i < far.position.size(); ++i) {
    c.position.push_back(far.position[i] + Vec<2>{{1.0, 0.0}});
    c.velocity.push_back(far.velocity[i]);
    c.density.push_back(far.density[i]);
    c.inverse_density.push_back(far.inverse_density[i]);
    c.pressure.push_back(far.pressure[i]);
    c.alpha.push_back(far.alpha[i]);
    c.nu.push_back(far.nu[i]);
    c.phase_index.push_back(far.phase_index[i]);
  }
  FluidPairFields<2> fields{c.position.data(),        c.velocity.data(), c.density.data(),
                            c.inverse_density.data(), c.pressure.data(), c.nu.data(),
                            c.phase_index.data(),     c.position.size()};
  const WendlandC2<2> kernel(h);
  const std::vector<CandidateRange> near_only{{0, 24}}, with_far{{0, 48}};
  for (std::size_t a = 0; a < 24; ++a) {
    const int phase_a = static_cast<int>(c.phase_index[a]);
    const FluidPairParticle<2> particle = pair_particle_of(c, a);
    const FluidPairConstants k = constants_for(phase_a, false);
    const FluidPairSums<2> near_sums =
        sum_fluid_pairs(fields, k, kernel, particle, near_only.data(), 1);
    const FluidPairSums<2> all_sums =
        sum_fluid_pairs(fields, k, kernel, particle, with_far.data(), 1);
    EXPECT_EQ(near_sums.density_rate, all_sums.density_rate);
    EXPECT_EQ(near_sums.acceleration, all_sums.acceleration);
  }
}

TEST(FluidPairs, GroupsBeyondTheSupportAreSkippedAndNoOtherIs) {
  // A strip 80 particles long, about 0.35 h apart along x: for most particles most groups of 8 lie
  // wholly beyond 2h (the gather skips them), and the groups at the edge of the support have some
  // lanes inside and some outside. Every sum must still be its term-by-term sum: a group skipped
  // with a neighbour in it would leave out a whole term.
  Cloud c = make_cloud(80, 31);
  std::mt19937 random(37);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < c.position.size(); ++i)
    c.position[i] = {
        {h * (0.35 * static_cast<double>(i) + 0.3 * unit(random)), 0.3 * h * unit(random)}};
  const std::vector<CandidateRange> ranges{{0, 80}};
  std::size_t groups = 0, groups_beyond = 0;
  for (std::size_t a = 0; a < c.position.size(); ++a)
    for (std::size_t group = 0; group < 80; group += 8, ++groups) {
      bool beyond = true;
      for (std::size_t b = group; b < group + 8; ++b)
        beyond = beyond && norm(c.position[a] - c.position[b]) >= 2.0 * h;
      groups_beyond += beyond ? 1 : 0;
    }
  ASSERT_GT(groups_beyond, groups / 2) << "most groups must lie beyond the support";
  for (const bool approaching_only : {false, true}) {
    expect_sums_match(c, ranges, approaching_only);
    expect_sums_match(c, ranges, approaching_only, 0.0, true);
  }
}

namespace {

// The cloud with every field but the positions rounded to float and back.
Cloud rounded_to_float(const Cloud& c) {
  Cloud rounded = c;
  const auto round = [](double value) { return double(static_cast<float>(value)); };
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    for (int d = 0; d < 2; ++d)
      rounded.velocity[i][d] = round(c.velocity[i][d]);
    rounded.density[i] = round(c.density[i]);
    rounded.inverse_density[i] = round(c.inverse_density[i]);
    rounded.pressure[i] = round(c.pressure[i]);
    rounded.alpha[i] = round(c.alpha[i]);
    rounded.nu[i] = rounded.alpha[i] * nu_per_alpha(static_cast<int>(c.phase_index[i]));
  }
  return rounded;
}

// The fields the pair sum reads of cloud c: the cloud's own in double, `single` (c rounded) in
// float.
template <typename Real>
FluidPairFields<2, Real> pair_fields_of(const Cloud& c, const SingleCloud& single) {
  const std::size_t n = c.position.size();
  if constexpr (std::is_same_v<Real, float>)
    return {c.position.data(),         single.velocity.data(),
            single.density.data(),     single.inverse_density.data(),
            single.pressure.data(),    single.nu.data(),
            single.phase_index.data(), n};
  else
    return {c.position.data(), c.velocity.data(), c.density.data(),     c.inverse_density.data(),
            c.pressure.data(), c.nu.data(),       c.phase_index.data(), n};
}

// The symmetric form (docs/method.md C26) over a whole cloud: each a takes the candidates after
// it, split into two ranges, and the totals of every particle are compared with its own gathered
// term-by-term sum over the whole cloud. write_everywhere false makes every partial group add b's
// terms lane by lane, true lets them all add in place.
template <typename Real>
void expect_symmetric_sums_match(const Cloud& cloud, bool approaching_only, bool write_everywhere,
                                 double background_pressure = 0.0) {
  // In float the fields are those of the cloud rounded to float, and so is the reference: the
  // rounding of the inputs alone can move a term with cancelling pressures (P_a close to -P_b)
  // far more than its share of the sum of |terms|.
  const Cloud c = std::is_same_v<Real, float> ? rounded_to_float(cloud) : cloud;
  const std::size_t n = c.position.size();
  const SingleCloud single(c);
  FluidPairFields<2, Real> fields = pair_fields_of<Real>(c, single);
  std::array<std::vector<Real>, 2> acceleration{std::vector<Real>(n), std::vector<Real>(n)};
  std::vector<Real> density_rate(n);
  FluidPairAccumulators<2, Real> accumulators{{acceleration[0].data(), acceleration[1].data()},
                                              density_rate.data(),
                                              0,
                                              write_everywhere ? n : 0};
  const WendlandC2<2> kernel(h);
  for (std::size_t a = 0; a < n; ++a) {
    const int phase_a = static_cast<int>(c.phase_index[a]);
    const FluidPairParticle<2> particle = pair_particle_of(c, a);
    const auto split = static_cast<std::uint32_t>((a + 1 + n) / 2 + a % 3);
    const std::uint32_t middle = std::min<std::uint32_t>(split, static_cast<std::uint32_t>(n));
    const std::vector<CandidateRange> ranges{{static_cast<std::uint32_t>(a + 1), middle},
                                             {middle, static_cast<std::uint32_t>(n)}};
    add_fluid_pairs_symmetric(fields, constants_for(phase_a, approaching_only, background_pressure),
                              kernel, particle, a, ranges.data(), 2, accumulators);
  }
  // Double: a few roundings per term, as in the gathered sum, of the sum of |terms|. Float: about
  // 20 roundings of 6e-8 per term (see expect_sums_match) and one per addition to the running
  // total of b, which takes up to n terms one by one, of the sum of the terms' operands.
  constexpr bool single_precision = std::is_same_v<Real, float>;
  const double tolerance = single_precision ? (20.0 + double(n)) * 6e-8 : 1e-13;
  const std::vector<CandidateRange> everything{{0, static_cast<std::uint32_t>(n)}};
  for (std::size_t a = 0; a < n; ++a) {
    const Reference expected =
        reference_sum(c, a, everything, approaching_only, background_pressure);
    const double density_rate_scale =
        single_precision ? expected.density_rate_operand_scale : expected.density_rate_scale;
    EXPECT_NEAR(density_rate[a], expected.density_rate, tolerance * density_rate_scale)
        << "particle " << a;
    for (int d = 0; d < 2; ++d) {
      const double acceleration_scale = single_precision ? expected.acceleration_operand_scale[d]
                                                         : expected.acceleration_scale[d];
      EXPECT_NEAR(acceleration[static_cast<std::size_t>(d)][a], expected.acceleration[d],
                  tolerance * acceleration_scale)
          << "particle " << a << ", component " << d;
    }
  }
}

} // namespace

TEST(FluidPairs, SymmetricSumGivesEveryParticleItsTermByTermSum) {
  // ranges of every length from 0 to n - 1 and partial groups at every offset, in both lane widths
  const Cloud c = make_cloud(61, 23);
  for (const bool approaching_only : {false, true})
    for (const bool write_everywhere : {false, true}) {
      expect_symmetric_sums_match<double>(c, approaching_only, write_everywhere);
      expect_symmetric_sums_match<float>(c, approaching_only, write_everywhere);
    }
  expect_symmetric_sums_match<double>(c, false, true, 2.0e3);
  expect_symmetric_sums_match<float>(c, false, false, 2.0e3);
  const Cloud small = make_cloud(7, 29); // fewer particles than lanes
  expect_symmetric_sums_match<double>(small, false, true);
  expect_symmetric_sums_match<float>(small, true, false);
}

namespace {

// The sums of every particle of c, gathered and symmetric, with nu read per particle or, where
// `per_phase` is set, selected from FluidPairConstants::own_nu and other_nu (fields.nu null).
template <typename Real>
std::vector<double> every_sum(const Cloud& c, bool per_phase) {
  const std::size_t n = c.position.size();
  const SingleCloud single(c);
  FluidPairFields<2, Real> fields = pair_fields_of<Real>(c, single);
  if (per_phase) fields.nu = nullptr;
  // nu of a phase as the per-particle arrays hold it: in double alpha (h c / 8), in float
  // float(alpha) float(h c / 8)
  const auto phase_nu = [&](int phase) {
    const double alpha = phase == 0 ? 0.5 : 0.3; // the cloud's alpha of each phase
    return std::is_same_v<Real, float>
               ? double(static_cast<float>(alpha) * static_cast<float>(nu_per_alpha(phase)))
               : alpha * nu_per_alpha(phase);
  };
  std::array<std::vector<Real>, 2> acceleration{std::vector<Real>(n), std::vector<Real>(n)};
  std::vector<Real> density_rate(n);
  const FluidPairAccumulators<2, Real> accumulators{
      {acceleration[0].data(), acceleration[1].data()}, density_rate.data(), 0, n};
  const WendlandC2<2> kernel(h);
  const std::vector<CandidateRange> everything{{0, static_cast<std::uint32_t>(n)}};
  std::vector<double> sums;
  for (std::size_t a = 0; a < n; ++a) {
    const int phase_a = static_cast<int>(c.phase_index[a]);
    const FluidPairParticle<2> particle = pair_particle_of(c, a);
    FluidPairConstants k = constants_for(phase_a, false);
    k.own_nu = phase_nu(phase_a);
    k.other_nu = phase_nu(1 - phase_a);
    const FluidPairSums<2> gathered =
        sum_fluid_pairs(fields, k, kernel, particle, everything.data(), 1);
    sums.insert(sums.end(),
                {gathered.acceleration[0], gathered.acceleration[1], gathered.density_rate});
    const std::vector<CandidateRange> after_a{
        {static_cast<std::uint32_t>(a + 1), static_cast<std::uint32_t>(n)}};
    add_fluid_pairs_symmetric(fields, k, kernel, particle, a, after_a.data(), 1, accumulators);
  }
  for (std::size_t a = 0; a < n; ++a)
    sums.insert(sums.end(),
                {double(acceleration[0][a]), double(acceleration[1][a]), double(density_rate[a])});
  return sums;
}

} // namespace

TEST(FluidPairs, NuOfEachPhaseGivesTheBitsOfNuPerParticle) {
  // Without the viscosity switch alpha, and so nu, is the phase's: the sum selects it instead of
  // reading it per particle. The two phases' nu differ (alpha 0.5 and 0.3, c 14 and 140 m/s), so
  // a select of the wrong phase changes the sums.
  Cloud c = make_cloud(61, 31);
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    const int phase = static_cast<int>(c.phase_index[i]);
    c.alpha[i] = phase == 0 ? 0.5 : 0.3;
    c.nu[i] = c.alpha[i] * nu_per_alpha(phase);
  }
  EXPECT_EQ(every_sum<double>(c, true), every_sum<double>(c, false));
  EXPECT_EQ(every_sum<float>(c, true), every_sum<float>(c, false));
}

namespace {

// The gathered sums of every particle of c over the whole cloud, told `candidate_phases`, with nu
// read per particle or (per_phase_nu) selected from the constants, as raw bits.
// (ranges: the candidates, all of c in one range where empty)
template <typename Real>
std::vector<std::uint64_t> gathered_bits(const Cloud& c, CandidatePhases candidate_phases,
                                         bool approaching_only, bool per_phase_nu,
                                         std::vector<CandidateRange> ranges = {},
                                         double background_pressure = 0.0) {
  const std::size_t n = c.position.size();
  const SingleCloud single(c);
  FluidPairFields<2, Real> fields = pair_fields_of<Real>(c, single);
  if (per_phase_nu) fields.nu = nullptr;
  const WendlandC2<2> kernel(h);
  if (ranges.empty()) ranges = {{0, static_cast<std::uint32_t>(n)}};
  std::vector<std::uint64_t> bits;
  for (std::size_t a = 0; a < n; ++a) {
    const int phase_a = static_cast<int>(c.phase_index[a]);
    FluidPairConstants k = constants_for(phase_a, approaching_only, background_pressure);
    k.own_nu = 0.3 * nu_per_alpha(phase_a);
    k.other_nu = 0.3 * nu_per_alpha(1 - phase_a);
    const FluidPairSums<2> sums =
        sum_fluid_pairs(fields, k, kernel, pair_particle_of(c, a), ranges.data(),
                        static_cast<int>(ranges.size()), candidate_phases);
    for (const double value : {sums.acceleration[0], sums.acceleration[1], sums.density_rate})
      bits.push_back(std::bit_cast<std::uint64_t>(value));
  }
  return bits;
}

// The same with the symmetric form: each a over the candidates after it, the totals' bits.
template <typename Real>
std::vector<std::uint64_t> symmetric_bits(const Cloud& c, CandidatePhases candidate_phases,
                                          bool approaching_only) {
  const std::size_t n = c.position.size();
  const SingleCloud single(c);
  const FluidPairFields<2, Real> fields = pair_fields_of<Real>(c, single);
  std::array<std::vector<Real>, 2> acceleration{std::vector<Real>(n), std::vector<Real>(n)};
  std::vector<Real> density_rate(n);
  const FluidPairAccumulators<2, Real> accumulators{
      {acceleration[0].data(), acceleration[1].data()}, density_rate.data(), 0, n};
  const WendlandC2<2> kernel(h);
  for (std::size_t a = 0; a < n; ++a) {
    const std::vector<CandidateRange> after_a{
        {static_cast<std::uint32_t>(a + 1), static_cast<std::uint32_t>(n)}};
    add_fluid_pairs_symmetric(
        fields, constants_for(static_cast<int>(c.phase_index[a]), approaching_only), kernel,
        pair_particle_of(c, a), a, after_a.data(), 1, accumulators, candidate_phases);
  }
  std::vector<std::uint64_t> bits;
  for (std::size_t a = 0; a < n; ++a)
    for (const Real value : {acceleration[0][a], acceleration[1][a], density_rate[a]})
      bits.push_back(std::bit_cast<std::uint64_t>(double(value)));
  return bits;
}

// make_cloud(n, seed) with every particle of the one fluid `phase`.
Cloud one_fluid_cloud(std::size_t n, unsigned seed, int phase) {
  Cloud c = make_cloud(n, seed);
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    c.phase_index[i] = phase;
    c.nu[i] = c.alpha[i] * nu_per_alpha(phase);
  }
  return c;
}

} // namespace

TEST(FluidPairs, OneFluidStencilGivesTheBitsOfTheGeneralSum) {
  // Told that every candidate is of a's phase (a cell whose stencil holds one fluid), the sum
  // leaves out the unlike-phase terms (the interface term, the harmonic viscosity, the selects).
  // Over a cloud of one fluid, water and then air, it must give every bit of the general sum, in
  // both precisions, gathered and symmetric, with and without the approaching-only viscosity, nu
  // per particle or per phase.
  for (const int phase : {0, 1}) {
    const Cloud c = one_fluid_cloud(61, 41, phase);
    for (const bool approaching_only : {false, true})
      for (const bool per_phase_nu : {false, true}) {
        EXPECT_EQ(
            gathered_bits<double>(c, CandidatePhases::own_only, approaching_only, per_phase_nu),
            gathered_bits<double>(c, CandidatePhases::any, approaching_only, per_phase_nu))
            << "phase " << phase;
        EXPECT_EQ(
            gathered_bits<float>(c, CandidatePhases::own_only, approaching_only, per_phase_nu),
            gathered_bits<float>(c, CandidatePhases::any, approaching_only, per_phase_nu))
            << "phase " << phase;
      }
    for (const bool approaching_only : {false, true}) {
      EXPECT_EQ(symmetric_bits<double>(c, CandidatePhases::own_only, approaching_only),
                symmetric_bits<double>(c, CandidatePhases::any, approaching_only))
          << "phase " << phase;
      EXPECT_EQ(symmetric_bits<float>(c, CandidatePhases::own_only, approaching_only),
                symmetric_bits<float>(c, CandidatePhases::any, approaching_only))
          << "phase " << phase;
    }
  }
  // The same over ranges of every length (as SumMatchesTermByTermSumOverRangesOfEveryLength), with
  // and without a background pressure: full and partial groups, a range that starts at 0 and one
  // that ends at n. (In the AVX-512 build the gather is code of its own, gather_avx512; its bits
  // against the other builds' are tests/cli/determinism.sh's.)
  const std::vector<CandidateRange> ranges{{0, 9},   {9, 9},   {10, 11}, {11, 18},
                                           {18, 26}, {26, 42}, {41, 61}};
  for (const int phase : {0, 1})
    for (const double background_pressure : {0.0, 2.0e3}) {
      const Cloud c = one_fluid_cloud(61, 43, phase);
      for (const bool approaching_only : {false, true})
        for (const bool per_phase_nu : {false, true}) {
          EXPECT_EQ(gathered_bits<double>(c, CandidatePhases::own_only, approaching_only,
                                          per_phase_nu, ranges, background_pressure),
                    gathered_bits<double>(c, CandidatePhases::any, approaching_only, per_phase_nu,
                                          ranges, background_pressure))
              << "phase " << phase << ", P_bg " << background_pressure;
          EXPECT_EQ(gathered_bits<float>(c, CandidatePhases::own_only, approaching_only,
                                         per_phase_nu, ranges, background_pressure),
                    gathered_bits<float>(c, CandidatePhases::any, approaching_only, per_phase_nu,
                                         ranges, background_pressure))
              << "phase " << phase << ", P_bg " << background_pressure;
        }
    }
  // Over a cloud of both fluids the unlike-phase terms matter: the comparison above can fail.
  const Cloud mixed = make_cloud(61, 41);
  EXPECT_NE(gathered_bits<double>(mixed, CandidatePhases::own_only, false, false),
            gathered_bits<double>(mixed, CandidatePhases::any, false, false));
  EXPECT_NE(symmetric_bits<float>(mixed, CandidatePhases::own_only, false),
            symmetric_bits<float>(mixed, CandidatePhases::any, false));
}
