#include "slamsph/solver/fluid_pairs.hpp"

#include "slamsph/physics/fluid_terms.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <type_traits>

// The sum (fluid_pairs_body.hpp) is built three times on x86-64 with GCC: for x86-64-v4
// (AVX-512), v3 (AVX2) and the baseline (SSE2). The AVX-512 build has its gather form written
// out in vectors (gather_avx512), whose test of whether a group has a candidate within reach
// compares all its lanes at once, as one mask (the same test with AVX2's movemask measured no
// gain over the minimum, docs/performance.md). Each call takes the
// best build the machine has. The whole build uses -ffp-contract=off, so every build rounds each
// operation alike and all give the same bits; their skip tests decide alike (docs/performance.md).
// (-DSLAMSPH_NO_PAIR_CLONES builds the baseline alone, to compare; so do other compilers.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) &&                             \
    !defined(SLAMSPH_NO_PAIR_CLONES)
#define SLAMSPH_PAIR_BUILDS_X86 1
#include <immintrin.h>
#endif

namespace slamsph {
namespace {

namespace baseline {
#include "slamsph/solver/fluid_pairs_body.hpp"
} // namespace baseline

#if defined(SLAMSPH_PAIR_BUILDS_X86)
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
namespace avx2 {
#include "slamsph/solver/fluid_pairs_body.hpp"
} // namespace avx2
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")
namespace avx512 {
#define SLAMSPH_PAIR_AVX512 1
#include "slamsph/solver/fluid_pairs_body.hpp"
#undef SLAMSPH_PAIR_AVX512
} // namespace avx512
#pragma GCC pop_options
#endif

enum class PairBuild { baseline, avx2, avx512 };

// The best build this machine runs. SLAMSPH_PAIR_BUILD=avx2 or baseline in the environment caps it
// (to compare the builds' bits: tests/cli/determinism.sh).
PairBuild pair_build() {
  static const PairBuild build = [] {
#if defined(SLAMSPH_PAIR_BUILDS_X86)
    const char* cap = std::getenv("SLAMSPH_PAIR_BUILD");
    const std::string_view limit = cap != nullptr ? cap : "";
    __builtin_cpu_init();
    if (limit != "avx2" && limit != "baseline" && __builtin_cpu_supports("x86-64-v4"))
      return PairBuild::avx512;
    if (limit != "baseline" && __builtin_cpu_supports("x86-64-v3")) return PairBuild::avx2;
#endif
    return PairBuild::baseline;
  }();
  return build;
}

} // namespace

const char* pair_sum_build() {
  switch (pair_build()) {
  case PairBuild::avx512:
    return "avx512";
  case PairBuild::avx2:
    return "avx2";
  case PairBuild::baseline:
    break;
  }
  return "baseline";
}

#if defined(SLAMSPH_PAIR_BUILDS_X86)
#define SLAMSPH_PAIR_DISPATCH(call)                                                                \
  switch (pair_build()) {                                                                          \
  case PairBuild::avx512:                                                                          \
    return avx512::call;                                                                           \
  case PairBuild::avx2:                                                                            \
    return avx2::call;                                                                             \
  case PairBuild::baseline:                                                                        \
    break;                                                                                         \
  }                                                                                                \
  return baseline::call
#else
#define SLAMSPH_PAIR_DISPATCH(call) return baseline::call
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
