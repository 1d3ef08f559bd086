// Synthetic candidate clouds around one particle a, and the pair sum's inputs on them, for the
// benches that time the pair sum on its own (bench/pair_groups.cpp, bench/compact_list.cpp).
#pragma once

#include "slamsph/physics/kernel.hpp"
#include "slamsph/solver/fluid_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace pair_bench {

using slamsph::CandidateRange;
using slamsph::Vec;

inline constexpr double dp = 0.0032;
inline constexpr double smoothing_length = 1.5 * dp;

struct Cloud {
  std::vector<Vec<2>> position;
  std::vector<CandidateRange> ranges;
};

// n candidates uniformly in the annulus from inner_factor * 2h to outer_factor * 2h around a (at
// (1, 1)), taken in ranges of range_length
inline Cloud random_cloud(int n, double inner_factor, double outer_factor, int range_length) {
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
inline Cloud lattice_cloud() {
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

// The pair sum's inputs over a cloud: water-like fields drawn at random (fixed seed), one fluid,
// and particle a at the cloud's centre.
struct PairSumInputs {
  std::vector<Vec<2>> velocity;
  std::vector<double> density, inverse_density, pressure, phase;
  slamsph::FluidPairFields<2> fields;
  slamsph::FluidPairConstants constants;
  slamsph::WendlandC2<2> kernel{smoothing_length};
  slamsph::FluidPairParticle<2> particle;

  explicit PairSumInputs(const Cloud& cloud) {
    const std::size_t n = cloud.position.size();
    velocity.resize(n);
    density.resize(n);
    inverse_density.resize(n);
    pressure.resize(n);
    phase.assign(n, 0.0);
    std::mt19937 generator(11);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (std::size_t b = 0; b < n; ++b) {
      velocity[b][0] = 0.01 * uniform(generator);
      velocity[b][1] = 0.01 * uniform(generator);
      density[b] = 1000.0 * (1.0 + 1e-3 * uniform(generator));
      inverse_density[b] = 1.0 / density[b];
      pressure[b] = 1000.0 * uniform(generator);
    }
    fields.position = cloud.position.data();
    fields.velocity = velocity.data();
    fields.density = density.data();
    fields.inverse_density = inverse_density.data();
    fields.pressure = pressure.data();
    fields.phase_index = phase.data();
    fields.count = n;
    constants.own_mass = 1000.0 * dp * dp;
    constants.other_mass = 1.2 * dp * dp;
    constants.r_min = 0.1 * smoothing_length;
    constants.eight_over_smoothing_length = 8.0 / smoothing_length;
    constants.own_nu = constants.other_nu = 1e-3;
    particle.position = Vec<2>{{1.0, 1.0}};
    particle.density = 1000.0;
    particle.inverse_density = 1e-3;
    particle.pressure = 10.0;
    particle.nu = 1e-3;
  }
  PairSumInputs(const PairSumInputs&) = delete; // fields point into the vectors
  PairSumInputs& operator=(const PairSumInputs&) = delete;
};

} // namespace pair_bench
