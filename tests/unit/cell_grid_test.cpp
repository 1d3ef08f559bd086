// CellGrid (neighbors/cell_grid.hpp): the stencil ranges of the gather pair sum hold every
// neighbour within 2h once; the sort is the one stable sort by cell on any number of threads.
#include "slamsph/neighbors/cell_grid.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

using namespace slamsph;

namespace {

constexpr double support = 0.02; // 2h

// Particles scattered over a 0.3 m x 0.2 m domain, with a cluster in one corner and an empty
// band, so that cells and rows of very different fill and the domain's edges all occur; sorted
// by cell, as the solver sorts them.
struct SortedCloud {
  CellGrid<2> grid;
  std::vector<Vec<2>> position;
};

SortedCloud make_sorted_cloud(unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec<2>> scattered;
  for (int i = 0; i < 1500; ++i) {
    const double y = 0.2 * unit(random);
    if (y > 0.08 && y < 0.12) continue; // the empty band: rows without particles
    scattered.push_back({{0.3 * unit(random), y}});
  }
  for (int i = 0; i < 300; ++i)
    scattered.push_back(
        {{0.299 * (1.0 - 0.05 * unit(random)), 0.199 * (1.0 - 0.05 * unit(random))}});
  SortedCloud cloud{CellGrid<2>({{0.0, 0.0}}, {{0.3, 0.2}}, support), {}};
  std::vector<std::uint32_t> order;
  if (cloud.grid.sort(scattered, order) != scattered.size()) ADD_FAILURE() << "all lie inside";
  for (const std::uint32_t old : order)
    cloud.position.push_back(scattered[old]);
  return cloud;
}

bool within_support(const Vec<2>& a, const Vec<2>& b) {
  const Vec<2> x = a - b;
  return dot(x, x) < support * support;
}

} // namespace

TEST(CellGrid, StencilRangesHoldEveryNeighbourOnce) {
  const SortedCloud cloud = make_sorted_cloud(3);
  const std::size_t n = cloud.position.size();
  for (std::size_t a = 0; a < n; ++a) {
    std::vector<int> seen(n, 0);
    cloud.grid.for_each_neighbour_range(cloud.position[a],
                                        [&](std::uint32_t begin, std::uint32_t end) {
                                          for (std::uint32_t b = begin; b < end; ++b)
                                            ++seen[b];
                                        });
    for (std::size_t b = 0; b < n; ++b) {
      ASSERT_LE(seen[b], 1) << "candidate " << b << " of particle " << a << " visited twice";
      if (within_support(cloud.position[a], cloud.position[b])) {
        ASSERT_EQ(seen[b], 1) << "neighbour " << b << " of particle " << a << " missed";
      }
    }
  }
}

TEST(CellGrid, SortIsTheStableSortByCellOnAnyNumberOfThreads) {
  // The reference: particles by cell, and within a cell by their old index (a stable sort).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec<2>> scattered;
  for (int i = 0; i < 5000; ++i)
    scattered.push_back({{0.3 * unit(random), 0.2 * unit(random) * unit(random)}});
  CellGrid<2> grid({{0.0, 0.0}}, {{0.3, 0.2}}, support);
  std::vector<std::uint32_t> expected(scattered.size());
  for (std::uint32_t i = 0; i < expected.size(); ++i)
    expected[i] = i;
  std::stable_sort(expected.begin(), expected.end(), [&](std::uint32_t i, std::uint32_t j) {
    return grid.linear_index(grid.cell_coordinates(scattered[i])) <
           grid.linear_index(grid.cell_coordinates(scattered[j]));
  });
  const int threads_before = omp_get_max_threads();
  for (const int threads : {1, 2, 3, 7}) {
    omp_set_num_threads(threads);
    std::vector<std::uint32_t> order;
    ASSERT_EQ(grid.sort(scattered, order), scattered.size()) << threads << " threads";
    EXPECT_EQ(order, expected) << threads << " threads";
    for (std::size_t cell = 0; cell < grid.cell_count(); ++cell)
      for (std::uint32_t k = grid.cell_begin(cell); k < grid.cell_begin(cell + 1); ++k)
        ASSERT_EQ(grid.linear_index(grid.cell_coordinates(scattered[order[k]])), cell);
    ASSERT_EQ(grid.cell_begin(grid.cell_count()), scattered.size());
    // a grid sorted rarely frees the sort's working arrays in between: the next sort is the same
    grid.release_sort_scratch();
    std::vector<std::uint32_t> order_after_release;
    ASSERT_EQ(grid.sort(scattered, order_after_release), scattered.size()) << threads;
    EXPECT_EQ(order_after_release, expected) << threads << " threads, after the release";
    // the particles' cells kept in a buffer the caller lends (the solver's dead pressure field,
    // as doubles), and the other working arrays in a scratch that another grid's sort of other
    // particles has just used: the same order
    std::vector<double> lent_cells;
    CellSortScratch shared_scratch;
    CellGrid<2> other_grid({{0.0, 0.0}}, {{0.3, 0.2}}, support);
    std::vector<std::uint32_t> other_order;
    const std::vector<Vec<2>> others(scattered.rbegin(), scattered.rbegin() + 700);
    ASSERT_EQ(other_grid.sort(others, other_order, lent_cells, shared_scratch), others.size());
    std::vector<std::uint32_t> order_with_lent_cells;
    ASSERT_EQ(grid.sort(scattered, order_with_lent_cells, lent_cells, shared_scratch),
              scattered.size());
    EXPECT_EQ(order_with_lent_cells, expected) << threads << " threads, the cells lent";
    EXPECT_EQ(lent_cells.size(), scattered.size());
  }
  // particles outside the grid: the lowest index is reported, whichever thread meets it
  scattered[4100] = {{0.1, -0.01}};
  scattered[2600] = {{0.31, 0.1}};
  scattered[3900] = {{0.1, std::nan("")}};
  for (const int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    std::vector<std::uint32_t> order;
    EXPECT_EQ(grid.sort(scattered, order), 2600u) << threads << " threads";
  }
  omp_set_num_threads(threads_before);
}
