// The pair sum's cost per group of candidates, on one thread, away from the rest of the step
// (docs/performance.md): sum_fluid_pairs over synthetic candidate clouds, each call on the same
// particle a, so that the candidates stay in L1 and every branch is learnt.
//   near, one range      every candidate within the support, all groups in one range: the
//                        loop in its steady state (no skipped group, no range ends)
//   near, ranges of 32   the same candidates in ranges of 4 full groups
//   near, ranges of 27   ranges of 3 full groups and a partial one, as the dam break's stencil
//                        rows of 27 candidates (3 cells of 3 x 3 particles)
//   far, ranges of 27    every candidate beyond the support: the skip tests alone
//   lattice              a particle of a square lattice (spacing dp, h = 1.5 dp) and its 3
//                        stencil rows of 27, as in the bulk of the dam break
// Each build of the pair engine this machine runs (the compiled lane loop for the baseline and
// AVX2, the AVX-512 vector type). One JSON line per case: ns per call, per group and per
// candidate, median of 5. No assertions: figures only.
#include "pair_clouds.hpp"
#include "slamsph/solver/fluid_pairs.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using pair_bench::Cloud;
using slamsph::CandidatePhases;
using slamsph::CandidateRange;

void measure(slamsph::PairBuild build, const std::string& label, const Cloud& cloud) {
  const pair_bench::PairSumInputs inputs(cloud);
  const auto& fields = inputs.fields;
  const auto& constants = inputs.constants;
  const auto& kernel = inputs.kernel;
  slamsph::FluidPairParticle<2> particle = inputs.particle;

  constexpr int lanes = slamsph::pair_lanes;
  long groups = 0, candidates = 0;
  for (const CandidateRange& range : cloud.ranges) {
    groups += (range.end - range.begin + lanes - 1) / lanes;
    candidates += range.end - range.begin;
  }
  const long calls = std::max(1000L, 20000000L / (groups * lanes));
  double sink = 0.0;
  std::vector<double> seconds;
  for (int repeat = 0; repeat < 5; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    for (long call = 0; call < calls; ++call) {
      particle.velocity[0] = 1e-12 * static_cast<double>(call & 7); // a new sum every call
      sink +=
          slamsph::sum_fluid_pairs(build, fields, constants, kernel, particle, cloud.ranges.data(),
                                   static_cast<int>(cloud.ranges.size()), CandidatePhases::own_only)
              .density_rate;
    }
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const double ns_per_call = seconds[2] * 1e9 / static_cast<double>(calls);
  std::printf("{\"case\": \"%s\", \"build\": \"%s\", \"lanes\": %d, "
              "\"groups_per_call\": %ld, \"ns_per_call\": %.1f, \"ns_per_group\": %.2f, "
              "\"ns_per_candidate\": %.3f}%s\n",
              label.c_str(), slamsph::name_of(build), lanes, groups, ns_per_call,
              ns_per_call / static_cast<double>(groups),
              ns_per_call / static_cast<double>(candidates), sink == 42.0 ? " " : "");
  std::fflush(stdout);
}

} // namespace

int main() {
  const int n = 8192;
  using pair_bench::lattice_cloud;
  using pair_bench::random_cloud;
  const Cloud near_one = random_cloud(n, 0.0, 0.95, n);
  const Cloud near_32 = random_cloud(n, 0.0, 0.95, 32);
  const Cloud near_27 = random_cloud(n, 0.0, 0.95, 27);
  const Cloud far_27 = random_cloud(n, 1.05, 1.5, 27);
  const Cloud lattice = lattice_cloud();
  for (const slamsph::PairBuild build : slamsph::pair_builds_available()) {
    measure(build, "near, one range", near_one);
    measure(build, "near, ranges of 32", near_32);
    measure(build, "near, ranges of 27", near_27);
    measure(build, "far, ranges of 27", far_27);
    measure(build, "lattice", lattice);
  }
  return 0;
}
