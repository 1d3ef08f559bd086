// Would a compact neighbour list pay on this CPU? The pair sum evaluates every candidate of a
// group of 8 whose any lane lies within 2h: about 60 lanes for 27 neighbours in the dam break
// (docs/performance.md). A list of the neighbours alone needs about 4 groups instead of 7.5, but
// its lanes are no longer contiguous: each group's fields come in by AVX-512 gathers. This driver
// times, on one thread, for a particle of a square lattice (its 3 stencil rows of 27 candidates,
// as in the bulk of the dam break) and for a random cloud (bench/pair_clouds.hpp):
//   gather        the solver's pair sum (sum_fluid_pairs over the stencil's ranges)
//   list + sum    the list built for the call (an AVX-512 compress of each group's near lanes),
//                 then the listed neighbours summed 8 at a time with gathered fields
//   listed sum    the same sum over a list built beforehand (a list kept between steps, as a
//                 Verlet list would be, costs memory the 150 B per particle target does not have)
// The listed sum adds its lanes in another order, so its sums agree with the gather's to
// rounding only (checked: 1e-12 of the sum of the terms' magnitudes). JSON lines, medians of 5.
// Needs AVX-512 (it says so and stops where the machine has none). (The zero-masked forms of the
// intrinsics, all lanes: GCC 12 warns of the plain ones' undefined sources.)
#include "pair_clouds.hpp"
#include "slamsph/physics/kernel.hpp"
#include "slamsph/solver/fluid_pairs.hpp"

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using pair_bench::Cloud;
using slamsph::CandidatePhases;
using slamsph::CandidateRange;
using slamsph::FluidPairConstants;
using slamsph::FluidPairFields;
using slamsph::FluidPairParticle;
using slamsph::FluidPairSums;
using slamsph::Vec;
using slamsph::WendlandC2;

// The candidates of `ranges` within `radius_squared` of x_a, in order, as indices into `list`
// (room for the candidates + 8); returns how many.
__attribute__((target("avx512f,avx512vl"))) int build_list(const Vec<2>* position,
                                                           const Vec<2>& x_a, double radius_squared,
                                                           const CandidateRange* ranges,
                                                           int range_count, std::uint32_t* list) {
  const __m512d radius2 = _mm512_set1_pd(radius_squared);
  const __m512d xa = _mm512_set1_pd(x_a[0]), ya = _mm512_set1_pd(x_a[1]);
  const __m512i x_of_pairs = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
  const __m512i y_of_pairs = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  int count = 0;
  for (int range = 0; range < range_count; ++range)
    for (std::uint32_t group = ranges[range].begin; group < ranges[range].end; group += 8) {
      const double* xy = position[group].c.data();
      const __m512d low = _mm512_loadu_pd(xy), high = _mm512_loadu_pd(xy + 8);
      const __m512d x_ab = _mm512_sub_pd(xa, _mm512_permutex2var_pd(low, x_of_pairs, high));
      const __m512d y_ab = _mm512_sub_pd(ya, _mm512_permutex2var_pd(low, y_of_pairs, high));
      const __m512d r_squared = _mm512_add_pd(_mm512_mul_pd(x_ab, x_ab), _mm512_mul_pd(y_ab, y_ab));
      unsigned near = _mm512_cmp_pd_mask(r_squared, radius2, _CMP_LT_OQ);
      const std::uint32_t left = ranges[range].end - group;
      if (left < 8) near &= (1u << left) - 1u;
      const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(group)), lane);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(list + count),
                          _mm256_maskz_compress_epi32(static_cast<__mmask8>(near), index));
      count += __builtin_popcount(near);
    }
  return count;
}

// The 8 lanes' sum, in lane order.
__attribute__((target("avx512f"))) double sum_of_lanes(__m512d lanes) {
  alignas(64) double values[8];
  _mm512_store_pd(values, lanes);
  double sum = 0.0;
  for (const double value : values)
    sum += value;
  return sum;
}

// The gather form's terms (one fluid, nu per phase, every pair viscous) over the listed
// neighbours, 8 at a time, each field loaded by a gather; the list is padded to whole groups.
__attribute__((target("avx512f,avx512vl"))) FluidPairSums<2>
listed_sum(const FluidPairFields<2>& fields, const FluidPairConstants& constants,
           const WendlandC2<2>& kernel, const FluidPairParticle<2>& particle, std::uint32_t* list,
           int count) {
  const int groups = (count + 7) / 8;
  for (int k = count; k < 8 * groups; ++k)
    list[k] = list[0]; // padding, weighted 0
  const double* position = fields.position[0].c.data();
  const double* velocity = fields.velocity[0].c.data();
  const __m512d x_a = _mm512_set1_pd(particle.position[0]);
  const __m512d y_a = _mm512_set1_pd(particle.position[1]);
  const __m512d vx_a = _mm512_set1_pd(particle.velocity[0]);
  const __m512d vy_a = _mm512_set1_pd(particle.velocity[1]);
  const __m512d rho_a = _mm512_set1_pd(particle.density);
  const __m512d inverse_rho_a = _mm512_set1_pd(particle.inverse_density);
  const __m512d p_a = _mm512_set1_pd(particle.pressure);
  const __m512d viscosity_factor =
      _mm512_set1_pd(-constants.eight_over_smoothing_length * (particle.nu + constants.own_nu));
  const __m512d mass = _mm512_set1_pd(constants.own_mass);
  const __m512d r_min = _mm512_set1_pd(constants.r_min);
  const __m512d half_inverse_h = _mm512_set1_pd(kernel.half_inverse_smoothing_length);
  const __m512d normalisation = _mm512_set1_pd(kernel.gradient_normalisation);
  const __m512d one = _mm512_set1_pd(1.0), zero = _mm512_setzero_pd();
  __m512d acceleration_x = zero, acceleration_y = zero, density_rate = zero;
  for (int group = 0; group < groups; ++group) {
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(list + 8 * group));
    const __m256i two_b = _mm256_add_epi32(b, b);
    const __m512d x_ab =
        _mm512_sub_pd(x_a, _mm512_mask_i32gather_pd(zero, 0xff, two_b, position, 8));
    const __m512d y_ab =
        _mm512_sub_pd(y_a, _mm512_mask_i32gather_pd(zero, 0xff, two_b, position + 1, 8));
    const __m512d r = _mm512_maskz_sqrt_pd(
        0xff, _mm512_add_pd(_mm512_mul_pd(x_ab, x_ab), _mm512_mul_pd(y_ab, y_ab)));
    const __m512d s =
        _mm512_maskz_max_pd(0xff, _mm512_sub_pd(one, _mm512_mul_pd(r, half_inverse_h)), zero);
    __m512d grad_factor = _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(normalisation, s), s), s);
    const int left = count - 8 * group;
    if (left < 8)
      grad_factor = _mm512_maskz_mov_pd(static_cast<__mmask8>((1u << left) - 1u), grad_factor);
    const __m512d v_dot_x = _mm512_add_pd(
        _mm512_mul_pd(_mm512_sub_pd(vx_a, _mm512_mask_i32gather_pd(zero, 0xff, two_b, velocity, 8)),
                      x_ab),
        _mm512_mul_pd(
            _mm512_sub_pd(vy_a, _mm512_mask_i32gather_pd(zero, 0xff, two_b, velocity + 1, 8)),
            y_ab));
    const __m512d inverse_rho_b =
        _mm512_mask_i32gather_pd(zero, 0xff, b, fields.inverse_density, 8);
    const __m512d rho_b = _mm512_mask_i32gather_pd(zero, 0xff, b, fields.density, 8);
    const __m512d p_b = _mm512_mask_i32gather_pd(zero, 0xff, b, fields.pressure, 8);
    density_rate = _mm512_add_pd(
        density_rate, _mm512_mul_pd(_mm512_mul_pd(rho_a, _mm512_mul_pd(mass, inverse_rho_b)),
                                    _mm512_mul_pd(grad_factor, v_dot_x)));
    __m512d bracket =
        _mm512_mul_pd(_mm512_add_pd(p_a, p_b), _mm512_mul_pd(inverse_rho_a, inverse_rho_b));
    bracket =
        _mm512_add_pd(bracket, _mm512_div_pd(_mm512_mul_pd(viscosity_factor, v_dot_x),
                                             _mm512_mul_pd(_mm512_add_pd(rho_a, rho_b),
                                                           _mm512_maskz_max_pd(0xff, r, r_min))));
    const __m512d force = _mm512_mul_pd(_mm512_mul_pd(mass, bracket), grad_factor);
    acceleration_x = _mm512_sub_pd(acceleration_x, _mm512_mul_pd(force, x_ab));
    acceleration_y = _mm512_sub_pd(acceleration_y, _mm512_mul_pd(force, y_ab));
  }
  FluidPairSums<2> sums;
  sums.acceleration[0] = sum_of_lanes(acceleration_x);
  sums.acceleration[1] = sum_of_lanes(acceleration_y);
  sums.density_rate = sum_of_lanes(density_rate);
  return sums;
}

template <typename Call>
double median_ns_per_call(long calls, Call&& call) {
  std::vector<double> seconds;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    for (long k = 0; k < calls; ++k)
      call(k);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds[2] * 1e9 / static_cast<double>(calls);
}

// Returns false where the listed sum disagrees with the gather beyond rounding.
bool measure(const std::string& label, const Cloud& cloud) {
  const std::size_t n = cloud.position.size();
  const pair_bench::PairSumInputs inputs(cloud);
  const FluidPairFields<2>& fields = inputs.fields;
  const FluidPairConstants& constants = inputs.constants;
  const WendlandC2<2>& kernel = inputs.kernel;
  FluidPairParticle<2> particle = inputs.particle;
  const int range_count = static_cast<int>(cloud.ranges.size());
  const double radius = 1.0001 * kernel.support_radius(); // the pair sum's skip radius
  std::vector<std::uint32_t> list(n + 8);
  const int listed = build_list(fields.position, particle.position, radius * radius,
                                cloud.ranges.data(), range_count, list.data());

  const FluidPairSums<2> gathered =
      slamsph::sum_fluid_pairs(fields, constants, kernel, particle, cloud.ranges.data(),
                               range_count, CandidatePhases::own_only);
  const FluidPairSums<2> summed =
      listed_sum(fields, constants, kernel, particle, list.data(), listed);
  const auto agrees = [](double a, double b) {
    return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), 1.0);
  };
  const bool same_sums = agrees(gathered.density_rate, summed.density_rate) &&
                         agrees(gathered.acceleration[0], summed.acceleration[0]) &&
                         agrees(gathered.acceleration[1], summed.acceleration[1]);

  const long calls = std::max(20000L, 20000000L / static_cast<long>(n));
  double sink = 0.0;
  const auto new_sum = [&](long k) { particle.velocity[0] = 1e-12 * static_cast<double>(k & 7); };
  const double gather_ns = median_ns_per_call(calls, [&](long k) {
    new_sum(k);
    sink += slamsph::sum_fluid_pairs(fields, constants, kernel, particle, cloud.ranges.data(),
                                     range_count, CandidatePhases::own_only)
                .density_rate;
  });
  const double list_and_sum_ns = median_ns_per_call(calls, [&](long k) {
    new_sum(k);
    const int count = build_list(fields.position, particle.position, radius * radius,
                                 cloud.ranges.data(), range_count, list.data());
    sink += listed_sum(fields, constants, kernel, particle, list.data(), count).density_rate;
  });
  const double listed_ns = median_ns_per_call(calls, [&](long k) {
    new_sum(k);
    sink += listed_sum(fields, constants, kernel, particle, list.data(), listed).density_rate;
  });
  std::printf("{\"case\": \"%s\", \"candidates\": %zu, \"neighbours\": %d, \"pair_sum_build\": "
              "\"%s\", \"gather_ns\": %.1f, \"list_and_sum_ns\": %.1f, \"listed_sum_ns\": %.1f, "
              "\"sums_agree\": %s}%s\n",
              label.c_str(), n, listed, slamsph::name_of(slamsph::pair_build_in_use()), gather_ns,
              list_and_sum_ns, listed_ns, same_sums ? "true" : "false", sink == 42.0 ? " " : "");
  std::fflush(stdout);
  return same_sums;
}

} // namespace

int main() {
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512vl")) {
    std::printf("bench_compact_list: this machine has no AVX-512, nothing to measure\n");
    return 0;
  }
  bool agree = measure("lattice", pair_bench::lattice_cloud());
  agree = measure("random, within 1.3 x 2h, ranges of 27",
                  pair_bench::random_cloud(4096, 0.0, 1.3, 27)) &&
          agree;
  return agree ? 0 : 1;
}
