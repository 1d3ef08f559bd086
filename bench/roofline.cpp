// The machine's ceilings for docs/performance.md: double-precision arithmetic peak from an FMA
// loop (AVX2+FMA where the CPU has it, and the SSE2 baseline that the default build targets), and
// the copy bandwidth of a large array, each on 1 and on all threads; and, where the CPU has
// AVX-512, the throughput and the latency of an 8-lane multiply, division and square root (the
// pair sum's instructions), and the throughput of one pair group's mix of them, on 1 thread.
// Median of 5; figures only.
#include <immintrin.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

namespace {

constexpr int chains = 16;            // independent accumulators: enough to hide FMA latency
constexpr long iterations = 20000000; // per thread

template <class Loop>
double median_seconds(Loop&& loop) {
  std::vector<double> times;
  for (int r = 0; r < 5; ++r) {
    const auto start = std::chrono::steady_clock::now();
    loop();
    times.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[2];
}

// 16 chains x 4 lanes (AVX2) of a = a * b + c: 2 flops per lane per FMA.
__attribute__((target("avx2,fma"))) double fma_avx2(long n) {
  typedef double v4 __attribute__((vector_size(32)));
  v4 acc[chains];
  for (int i = 0; i < chains; ++i)
    acc[i] = v4{1.0 + i, 1.0, 1.0, 1.0};
  const v4 b = {0.999999, 0.999999, 0.999999, 0.999999}, c = {1e-7, 1e-7, 1e-7, 1e-7};
  for (long k = 0; k < n; ++k)
    for (int i = 0; i < chains; ++i)
      acc[i] = __builtin_ia32_vfmaddpd256(acc[i], b, c);
  double sum = 0;
  for (int i = 0; i < chains; ++i)
    sum += acc[i][0] + acc[i][1] + acc[i][2] + acc[i][3];
  return sum;
}

// The baseline x86-64 target (SSE2): 2 lanes, separate multiply and add.
double mul_add_sse2(long n) {
  typedef double v2 __attribute__((vector_size(16)));
  v2 acc[chains];
  for (int i = 0; i < chains; ++i)
    acc[i] = v2{1.0 + i, 1.0};
  const v2 b = {0.999999, 0.999999}, c = {1e-7, 1e-7};
  for (long k = 0; k < n; ++k)
    for (int i = 0; i < chains; ++i)
      acc[i] = acc[i] * b + c;
  double sum = 0;
  for (int i = 0; i < chains; ++i)
    sum += acc[i][0] + acc[i][1];
  return sum;
}

// Chains independent chains of one 8-lane double instruction (AVX-512): a = a * b, a = c / a or
// a = sqrt(a). 16 chains give the instruction's throughput, 1 chain its latency.
enum class Instruction { multiply, divide, square_root };
template <int Chains>
__attribute__((target("avx512f"))) double avx512_chains(long n, Instruction instruction) {
  __m512d acc[Chains];
  for (int i = 0; i < Chains; ++i)
    acc[i] = _mm512_set1_pd(1.0 + 1e-3 * i);
  const __m512d b = _mm512_set1_pd(0.9999999), c = _mm512_set1_pd(1.0000001);
  for (long k = 0; k < n; ++k)
    for (int i = 0; i < Chains; ++i)
      acc[i] = instruction == Instruction::multiply ? _mm512_mul_pd(acc[i], b)
               : instruction == Instruction::divide ? _mm512_div_pd(c, acc[i])
                                                    : _mm512_maskz_sqrt_pd(0xff, acc[i]);
  double sum = 0;
  for (int i = 0; i < Chains; ++i) {
    double lanes[8];
    _mm512_storeu_pd(lanes, acc[i]);
    for (const double lane : lanes)
      sum += lane;
  }
  return sum;
}

// ns per instruction: of the throughput (16 chains) or of the latency (1 chain)
template <int Chains>
double nanoseconds_per_instruction(Instruction instruction) {
  const long n = iterations / Chains;
  double sum = 0;
  const double seconds = median_seconds([&] { sum += avx512_chains<Chains>(n, instruction); });
  if (sum == 42.0) std::printf(" "); // keeps the loops from being optimised away
  return seconds * 1e9 / (static_cast<double>(n) * Chains);
}

// The instruction mix of one evaluated group of the pair sum's AVX-512 loop (docs/
// performance.md): 1 square root, 1 division, 20 multiplies and 16 adds per group, and with
// Permutes the 4 two-source permutes that split (x, y) pairs into lanes; each instruction in a
// stream of its own (4 groups per iteration, every stream independent of the others), so that
// only the instructions' throughput, and the pipes they share, limit it.
template <int Permutes>
__attribute__((target("avx512f"))) double avx512_pair_mix(long n) {
  __m512d roots[4], quotients[4], products[8], sums[8], shuffled[4];
  for (int i = 0; i < 4; ++i) {
    roots[i] = quotients[i] = shuffled[i] = _mm512_set1_pd(1.0 + 1e-3 * i);
  }
  for (int i = 0; i < 8; ++i)
    products[i] = sums[i] = _mm512_set1_pd(1.0 + 1e-3 * i);
  const __m512d factor = _mm512_set1_pd(0.9999999), numerator = _mm512_set1_pd(1.0000001);
  const __m512d increment = _mm512_set1_pd(1e-12);
  const __m512i even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
  for (long k = 0; k < n; ++k) {
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
      roots[i] = _mm512_maskz_sqrt_pd(0xff, roots[i]); // (the unmasked form warns in GCC 12)
      quotients[i] = _mm512_div_pd(numerator, quotients[i]);
    }
#pragma GCC unroll 80
    for (int i = 0; i < 4 * 20; ++i)
      products[i % 8] = _mm512_mul_pd(products[i % 8], factor);
#pragma GCC unroll 64
    for (int i = 0; i < 4 * 16; ++i)
      sums[i % 8] = _mm512_add_pd(sums[i % 8], increment);
#pragma GCC unroll 16
    for (int i = 0; i < 4 * Permutes; ++i)
      shuffled[i % 4] = _mm512_permutex2var_pd(shuffled[i % 4], even, factor);
  }
  __m512d total = _mm512_setzero_pd();
  for (int i = 0; i < 4; ++i)
    total = _mm512_add_pd(total, _mm512_add_pd(_mm512_add_pd(roots[i], quotients[i]), shuffled[i]));
  for (int i = 0; i < 8; ++i)
    total = _mm512_add_pd(total, _mm512_add_pd(products[i], sums[i]));
  double lanes[8];
  _mm512_storeu_pd(lanes, total);
  return lanes[0];
}

// ns per group of the mix above, on 1 thread
template <int Permutes>
double nanoseconds_per_pair_group() {
  const long n = iterations / 16;
  double sum = 0;
  const double seconds = median_seconds([&] { sum += avx512_pair_mix<Permutes>(n); });
  if (sum == 42.0) std::printf(" "); // keeps the loops from being optimised away
  return seconds * 1e9 / (4.0 * static_cast<double>(n));
}

double flops_per_second(int threads, bool avx2) {
  std::vector<double> sums(static_cast<std::size_t>(threads));
  const double seconds = median_seconds([&] {
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      sums[static_cast<std::size_t>(t)] =
          avx2 ? fma_avx2(iterations / 4) : mul_add_sse2(iterations / 4);
    }
  });
  if (sums[0] == 42.0) std::printf(" "); // keeps the loops from being optimised away
  const double lanes = avx2 ? 4.0 : 2.0;
  return threads * (iterations / 4.0) * chains * lanes * 2.0 / seconds;
}

double copy_bytes_per_second(int threads) {
  const std::size_t n = 64u << 20; // 64 Mi doubles = 512 MiB per array
  std::vector<double> from(n, 1.0), to(n, 0.0);
  const double seconds = median_seconds([&] {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long chunk = 0; chunk < 64; ++chunk) {
      const std::size_t begin = n / 64 * chunk;
      std::memcpy(to.data() + begin, from.data() + begin, n / 64 * sizeof(double));
    }
  });
  return 2.0 * n * sizeof(double) / seconds; // read + write
}

} // namespace

int main() {
  const int all = omp_get_max_threads();
  const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  for (int threads : {1, all}) {
    std::printf("{\"threads\": %d, \"sse2_mul_add_gflops\": %.2f", threads,
                flops_per_second(threads, false) / 1e9);
    if (has_avx2) std::printf(", \"avx2_fma_gflops\": %.2f", flops_per_second(threads, true) / 1e9);
    std::printf(", \"copy_gb_per_s\": %.2f}\n", copy_bytes_per_second(threads) / 1e9);
    std::fflush(stdout);
    if (all == 1) break;
  }
  if (__builtin_cpu_supports("avx512f")) {
    for (const bool latency : {false, true}) {
      const auto time = [&](Instruction instruction) {
        return latency ? nanoseconds_per_instruction<1>(instruction)
                       : nanoseconds_per_instruction<chains>(instruction);
      };
      std::printf("{\"threads\": 1, \"avx512_ns_per_instruction\": \"%s\", \"multiply\": %.3f, "
                  "\"divide\": %.3f, \"square_root\": %.3f}\n",
                  latency ? "latency (1 chain)" : "throughput (16 chains)",
                  time(Instruction::multiply), time(Instruction::divide),
                  time(Instruction::square_root));
      std::fflush(stdout);
    }
    std::printf(
        "{\"threads\": 1, \"avx512_pair_group_mix_ns\": \"1 sqrt, 1 div, 20 mul, 16 add per "
        "group\", \"arithmetic\": %.3f, \"with_4_permutes\": %.3f}\n",
        nanoseconds_per_pair_group<0>(), nanoseconds_per_pair_group<4>());
    std::fflush(stdout);
  }
  return 0;
}
