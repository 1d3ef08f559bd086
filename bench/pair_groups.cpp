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
// Double and float gather. One JSON line per case: ns per call, per group and per candidate,
// median of 5. No assertions: figures only.
#include "slamsph/solver/fluid_pairs.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using slamsph::CandidatePhases;
using slamsph::CandidateRange;
using slamsph::Vec;

constexpr double dp = 0.0032;
constexpr double smoothing_length = 1.5 * dp;

struct Cloud {
  std::vector<Vec<2>> position;
  std::vector<CandidateRange> ranges;
};

// n candidates uniformly in the annulus from inner_factor * 2h to outer_factor * 2h around a (at
// (1, 1)), taken in ranges of range_length
Cloud random_cloud(int n, double inner_factor, double outer_factor, int range_length) {
  Cloud cloud;
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double support = 2.0 * smoothing_length;
  while (static_cast<int>(cloud.position.size()) < n) {
    const double x = outer_factor * uniform(generator), y = outer_factor * uniform(generator);
    const double radius = std::hypot(x, y);
    if (radius >= inner_factor && radius <= outer_factor)
      cloud.position.push_back(Vec<2>{{1.0 + support * x, 1.0 + support * y}});
  }
  for (int begin = 0; begin < n; begin += range_length)
    cloud.ranges.push_back({static_cast<std::uint32_t>(begin),
                            static_cast<std::uint32_t>(std::min(n, begin + range_length))});
  return cloud;
}

// a at the centre of a lattice; its stencil: 3 rows of 3 cells of 3 x 3 particles (cell 3 dp >=
// 2h), each row one contiguous range of 27, the particles of a cell row-major
Cloud lattice_cloud() {
  Cloud cloud;
  for (int row = 0; row < 3; ++row) {
    const auto begin = static_cast<std::uint32_t>(cloud.position.size());
    for (int cell = 0; cell < 3; ++cell)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
          cloud.position.push_back(
              Vec<2>{{1.0 + (3 * cell + i - 4) * dp, 1.0 + (3 * row + j - 4) * dp}});
    cloud.ranges.push_back({begin, static_cast<std::uint32_t>(cloud.position.size())});
  }
  // padding far away, so that a range's last group can take its window inside the field
  for (int k = 0; k < 16; ++k)
    cloud.position.push_back(Vec<2>{{5.0, 5.0}});
  return cloud;
}

template <typename Real>
void measure(const std::string& label, const Cloud& cloud) {
  const std::size_t n = cloud.position.size();
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<slamsph::PairVelocity<2, Real>> velocity(n);
  std::vector<Real> density(n), inverse_density(n), pressure(n), phase(n, Real(0));
  for (std::size_t b = 0; b < n; ++b) {
    velocity[b][0] = Real(0.01 * uniform(generator));
    velocity[b][1] = Real(0.01 * uniform(generator));
    density[b] = Real(1000.0 * (1.0 + 1e-3 * uniform(generator)));
    inverse_density[b] = Real(1) / density[b];
    pressure[b] = Real(1000.0 * uniform(generator));
  }
  slamsph::FluidPairFields<2, Real> fields;
  fields.position = cloud.position.data();
  fields.velocity = velocity.data();
  fields.density = density.data();
  fields.inverse_density = inverse_density.data();
  fields.pressure = pressure.data();
  fields.phase_index = phase.data();
  fields.count = n;
  slamsph::FluidPairConstants constants;
  constants.own_mass = 1000.0 * dp * dp;
  constants.other_mass = 1.2 * dp * dp;
  constants.r_min = 0.1 * smoothing_length;
  constants.eight_over_smoothing_length = 8.0 / smoothing_length;
  constants.own_nu = constants.other_nu = double(Real(1e-3));
  const slamsph::WendlandC2<2> kernel(smoothing_length);
  slamsph::FluidPairParticle<2> particle;
  particle.position = Vec<2>{{1.0, 1.0}};
  particle.density = 1000.0;
  particle.inverse_density = 1e-3;
  particle.pressure = 10.0;
  particle.nu = 1e-3;

  constexpr int lanes = slamsph::pair_lanes_of<Real>;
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
          slamsph::sum_fluid_pairs(fields, constants, kernel, particle, cloud.ranges.data(),
                                   static_cast<int>(cloud.ranges.size()), CandidatePhases::own_only)
              .density_rate;
    }
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  const double ns_per_call = seconds[2] * 1e9 / static_cast<double>(calls);
  std::printf("{\"case\": \"%s\", \"pair_precision\": \"%s\", \"build\": \"%s\", \"lanes\": %d, "
              "\"groups_per_call\": %ld, \"ns_per_call\": %.1f, \"ns_per_group\": %.2f, "
              "\"ns_per_candidate\": %.3f}%s\n",
              label.c_str(), sizeof(Real) == 8 ? "double" : "float", slamsph::pair_sum_build(),
              lanes, groups, ns_per_call, ns_per_call / static_cast<double>(groups),
              ns_per_call / static_cast<double>(candidates), sink == 42.0 ? " " : "");
  std::fflush(stdout);
}

} // namespace

int main() {
  const int n = 8192;
  const Cloud near_one = random_cloud(n, 0.0, 0.95, n);
  const Cloud near_32 = random_cloud(n, 0.0, 0.95, 32);
  const Cloud near_27 = random_cloud(n, 0.0, 0.95, 27);
  const Cloud far_27 = random_cloud(n, 1.05, 1.5, 27);
  const Cloud lattice = lattice_cloud();
  measure<double>("near, one range", near_one);
  measure<double>("near, ranges of 32", near_32);
  measure<double>("near, ranges of 27", near_27);
  measure<double>("far, ranges of 27", far_27);
  measure<double>("lattice", lattice);
  measure<float>("near, one range", near_one);
  measure<float>("near, ranges of 32", near_32);
  measure<float>("near, ranges of 27", near_27);
  measure<float>("far, ranges of 27", far_27);
  measure<float>("lattice", lattice);
  return 0;
}
