#include "slamsph/solver/fluid_pairs.hpp"

#include "slamsph/physics/fluid_terms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <type_traits>

// The sum (fluid_pairs_body.hpp) is built twice on x86-64 with GCC:
// - for x86-64-v4 (AVX-512), whose skip test compares all lanes of a group at once, and
// - "portable": compiled for v3 (AVX2) and the baseline (target clones, the loader picks).
// Each call takes the AVX-512 build where the machine has it. The whole build uses
// -ffp-contract=off, so every version rounds each operation alike and all give the same bits; the
// skip tests decide alike (docs/performance.md).
// (-DSLAMSPH_NO_PAIR_CLONES builds the baseline alone, to compare; so do other compilers.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) &&                             \
    !defined(SLAMSPH_NO_PAIR_CLONES)
#define SLAMSPH_PAIR_BUILDS_AVX512 1
#include <immintrin.h>
#endif

namespace slamsph {
namespace {

namespace portable {
#if defined(SLAMSPH_PAIR_BUILDS_AVX512)
#define SLAMSPH_PAIR_TARGETS __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SLAMSPH_PAIR_TARGETS
#endif
#include "slamsph/solver/fluid_pairs_body.hpp"
#undef SLAMSPH_PAIR_TARGETS
} // namespace portable

#if defined(SLAMSPH_PAIR_BUILDS_AVX512)
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")
namespace avx512 {
#define SLAMSPH_PAIR_TARGETS
#define SLAMSPH_PAIR_AVX512 1
#include "slamsph/solver/fluid_pairs_body.hpp"
#undef SLAMSPH_PAIR_AVX512
#undef SLAMSPH_PAIR_TARGETS
} // namespace avx512
#pragma GCC pop_options

// Whether the machine runs x86-64-v4 code; SLAMSPH_PAIR_BUILD=portable in the environment says no
// (to compare the builds' bits: tests/cli/determinism.sh).
bool machine_has_avx512() {
  static const bool has = [] {
    const char* forced = std::getenv("SLAMSPH_PAIR_BUILD");
    if (forced != nullptr && std::string_view(forced) == "portable") return false;
    __builtin_cpu_init();
    return __builtin_cpu_supports("x86-64-v4") != 0;
  }();
  return has;
}
#endif

} // namespace

bool pair_sum_uses_avx512() {
#if defined(SLAMSPH_PAIR_BUILDS_AVX512)
  return machine_has_avx512();
#else
  return false;
#endif
}

#if defined(SLAMSPH_PAIR_BUILDS_AVX512)
#define SLAMSPH_PAIR_DISPATCH(call) return machine_has_avx512() ? avx512::call : portable::call
#else
#define SLAMSPH_PAIR_DISPATCH(call) return portable::call
#endif

FluidPairSums<2> sum_fluid_pairs(const FluidPairFields<2>& fields,
                                 const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                                 const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                                 int range_count, CandidatePhases candidate_phases) {
  SLAMSPH_PAIR_DISPATCH(
      gather(fields, constants, kernel, particle, ranges, range_count, candidate_phases));
}

FluidPairSums<2> sum_fluid_pairs(const FluidPairFields<2, float>& fields,
                                 const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                                 const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                                 int range_count, CandidatePhases candidate_phases) {
  SLAMSPH_PAIR_DISPATCH(
      gather(fields, constants, kernel, particle, ranges, range_count, candidate_phases));
}

void add_fluid_pairs_symmetric(const FluidPairFields<2>& fields,
                               const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                               const FluidPairParticle<2>& particle, std::size_t a,
                               const CandidateRange* ranges, int range_count,
                               const FluidPairAccumulators<2, double>& accumulators,
                               CandidatePhases candidate_phases) {
  SLAMSPH_PAIR_DISPATCH(symmetric(fields, constants, kernel, particle, a, ranges, range_count,
                                  accumulators, candidate_phases));
}

void add_fluid_pairs_symmetric(const FluidPairFields<2, float>& fields,
                               const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                               const FluidPairParticle<2>& particle, std::size_t a,
                               const CandidateRange* ranges, int range_count,
                               const FluidPairAccumulators<2, float>& accumulators,
                               CandidatePhases candidate_phases) {
  SLAMSPH_PAIR_DISPATCH(symmetric(fields, constants, kernel, particle, a, ranges, range_count,
                                  accumulators, candidate_phases));
}

#undef SLAMSPH_PAIR_DISPATCH

} // namespace slamsph
