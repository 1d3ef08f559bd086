// CellGrid<Dim>: uniform cells of edge >= 2h over a fixed domain; a stable counting sort orders
// particles by cell (x fastest), so that the 3 cells of each stencil row form one contiguous range.
#pragma once

#include "slamsph/core/vec.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <omp.h>
#include <vector>

namespace slamsph {

/// A run of candidate particles [begin, end) (one stencil row of the cell grid).
struct CandidateRange {
  std::uint32_t begin = 0, end = 0;
};

/// The working arrays of CellGrid::sort besides the particles' cells: each thread's counts and
/// then cursors per cell, and each thread's particles in its range of cells. Grids of the same
/// cells may share one (the solver's fluid and solid grids), since a sort leaves nothing in it.
struct CellSortScratch {
  std::vector<std::uint32_t> block_cursor; // [block][cell]
  std::vector<std::uint32_t> block_total;
};

template <int Dim>
class CellGrid {
public:
  CellGrid() = default;
  CellGrid(const Vec<Dim>& lower, const Vec<Dim>& upper, double min_cell_size) : lower_(lower) {
    cell_count_total_ = 1;
    for (int d = 0; d < Dim; ++d) {
      const double extent = upper[d] - lower[d];
      counts_[d] = std::max(1, static_cast<int>(std::floor(extent / min_cell_size)));
      cell_size_[d] = extent / counts_[d];
      cell_count_total_ *= static_cast<std::size_t>(counts_[d]);
    }
    cell_start_.assign(cell_count_total_ + 1, 0);
    upper_ = this->upper();
  }

  const Vec<Dim>& lower() const { return lower_; }
  Vec<Dim> upper() const {
    Vec<Dim> u = lower_;
    for (int d = 0; d < Dim; ++d)
      u[d] += counts_[d] * cell_size_[d];
    return u;
  }
  /// Whether x lies in the box [lower, upper) by comparisons alone (no division): contains(x) up
  /// to the rounding of the upper edge, for the per-step state check.
  bool within_bounds(const Vec<Dim>& x) const {
    bool inside = true;
    for (int d = 0; d < Dim; ++d)
      inside = inside && x[d] >= lower_[d] && x[d] < upper_[d]; // false for NaN
    return inside;
  }
  bool contains(const Vec<Dim>& x) const {
    std::array<int, Dim> cell;
    return coordinates_inside(x, cell);
  }

  std::array<int, Dim> cell_coordinates(const Vec<Dim>& x) const {
    std::array<int, Dim> cell{};
    for (int d = 0; d < Dim; ++d) {
      const int i = static_cast<int>(std::floor((x[d] - lower_[d]) / cell_size_[d]));
      cell[d] = std::clamp(i, 0, counts_[d] - 1);
    }
    return cell;
  }
  /// Whether x lies in the grid, (x - lower) / cell size in [0, counts) on every axis (contains),
  /// and if so its cell_coordinates(x) in `cell`: one division per axis for both.
  bool coordinates_inside(const Vec<Dim>& x, std::array<int, Dim>& cell) const {
    std::array<int, Dim> inside{};
    for (int d = 0; d < Dim; ++d) {
      const double s = (x[d] - lower_[d]) / cell_size_[d];
      if (!(s >= 0.0 && s < counts_[d])) return false; // also false for NaN
      inside[d] = static_cast<int>(s);                 // = floor(s), s >= 0
    }
    cell = inside;
    return true;
  }
  std::size_t linear_index(const std::array<int, Dim>& cell) const {
    std::size_t index = 0;
    for (int d = Dim - 1; d >= 0; --d)
      index = index * counts_[d] + static_cast<std::size_t>(cell[d]);
    return index;
  }

  /// Stable counting sort by cell: order[new] = old. Afterwards, once the caller has reordered its
  /// arrays with `order`, cell c holds the particles [cell_start[c], cell_start[c+1]). Returns the
  /// lowest index of a particle outside the grid (sorted into the first cell), or n if none.
  /// The threads count and place contiguous blocks of particles, the blocks in order, and take
  /// the prefix over cells in contiguous ranges of cells: a stable sort has one result, so `order`
  /// does not depend on the thread count.
  [[nodiscard]] std::size_t sort(const std::vector<Vec<Dim>>& positions,
                                 std::vector<std::uint32_t>& order) {
    return sort(positions, order, cell_of_particle_, sort_scratch_);
  }
  /// The same, with each particle's cell kept meanwhile in `cells` (resized to n) and the other
  /// working arrays in `scratch`, which the caller lends: `cells` may be a field of doubles that
  /// is dead until the force pass (a cell number below 2^32 is exact in a double), so that the
  /// grid keeps no array of its own per particle or per cell and thread.
  template <class CellNumber>
  [[nodiscard]] std::size_t sort(const std::vector<Vec<Dim>>& positions,
                                 std::vector<std::uint32_t>& order, std::vector<CellNumber>& cells,
                                 CellSortScratch& scratch) {
    std::vector<std::uint32_t>& block_cursor = scratch.block_cursor;
    std::vector<std::uint32_t>& block_total = scratch.block_total;
    const std::size_t n = positions.size();
    cells.resize(n);
    order.resize(n);
    std::size_t first_outside = n;
#pragma omp parallel reduction(min : first_outside)
    {
      const std::size_t blocks = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t block = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t begin = n * block / blocks, end = n * (block + 1) / blocks;
#pragma omp single
      {
        block_cursor.resize(blocks * cell_count_total_); // [block][cell]: counts, then cursors
        block_total.resize(blocks);
      } // implicit barrier
      std::uint32_t* cursor = block_cursor.data() + block * cell_count_total_;
      std::fill(cursor, cursor + cell_count_total_, 0u);
      for (std::size_t i = begin; i < end; ++i) {
        std::array<int, Dim> coordinates{}; // the first cell for a particle outside
        if (!coordinates_inside(positions[i], coordinates))
          first_outside = std::min(first_outside, i);
        const auto cell = static_cast<std::uint32_t>(linear_index(coordinates));
        cells[i] = static_cast<CellNumber>(cell);
        ++cursor[cell];
      }
#pragma omp barrier
      // cell_start_[c] = the particles of all cells before c; each block's cursor of cell c
      // starts after those of c in the blocks before it. Each thread takes a contiguous range of
      // cells: its particles first, then, after those of the ranges before it, the prefix.
      const std::size_t cells_begin = cell_count_total_ * block / blocks;
      const std::size_t cells_end = cell_count_total_ * (block + 1) / blocks;
      std::uint32_t range_total = 0;
      for (std::size_t c = cells_begin; c < cells_end; ++c)
        for (std::size_t b = 0; b < blocks; ++b)
          range_total += block_cursor[b * cell_count_total_ + c];
      block_total[block] = range_total;
#pragma omp barrier
      std::uint32_t total = 0;
      for (std::size_t b = 0; b < block; ++b)
        total += block_total[b];
      for (std::size_t c = cells_begin; c < cells_end; ++c) {
        cell_start_[c] = total;
        for (std::size_t b = 0; b < blocks; ++b) {
          std::uint32_t& count = block_cursor[b * cell_count_total_ + c];
          const std::uint32_t block_count = count;
          count = total;
          total += block_count;
        }
      }
      if (block + 1 == blocks) cell_start_[cell_count_total_] = total;
#pragma omp barrier
      for (std::size_t i = begin; i < end; ++i)
        order[cursor[static_cast<std::uint32_t>(cells[i])]++] = static_cast<std::uint32_t>(i);
    }
    return first_outside;
  }

  /// Frees what only sort() uses (the particles' cells and the blocks' counts), for a grid that
  /// is sorted again only rarely; the next sort() makes them anew.
  void release_sort_scratch() { // (the swaps free the memory; `= {}` would keep the capacity)
    std::vector<std::uint32_t>().swap(cell_of_particle_);
    std::vector<std::uint32_t>().swap(sort_scratch_.block_cursor);
    std::vector<std::uint32_t>().swap(sort_scratch_.block_total);
  }

  /// Rows of cells in the stencil: each is one contiguous range of particles.
  static constexpr int stencil_rows = Dim == 2 ? 3 : 9;

  /// Calls visit(begin, end) for each contiguous range of particles in the 3^Dim cells around x.
  template <class Visit>
  void for_each_neighbour_range(const Vec<Dim>& x, Visit&& visit) const {
    for_each_neighbour_range_of_cell(cell_coordinates(x), visit);
  }

  /// The same for the 3^Dim cells around the cell with coordinates `centre`: the ranges of every
  /// particle of that cell, found once for all of them.
  template <class Visit>
  void for_each_neighbour_range_of_cell(const std::array<int, Dim>& centre, Visit&& visit) const {
    const int x_low = std::max(centre[0] - 1, 0);
    const int x_high = std::min(centre[0] + 1, counts_[0] - 1);
    for (int row = 0; row < stencil_rows; ++row) {
      std::array<int, Dim> cell = centre;
      int offset = row;
      bool inside = true;
      for (int d = 1; d < Dim; ++d) {
        cell[d] = centre[d] + offset % 3 - 1;
        offset /= 3;
        if (cell[d] < 0 || cell[d] >= counts_[d]) inside = false;
      }
      if (!inside) continue;
      cell[0] = x_low;
      const std::size_t first = linear_index(cell);
      const std::size_t last = first + static_cast<std::size_t>(x_high - x_low);
      visit(cell_start_[first], cell_start_[last + 1]);
    }
  }

  /// The particles of cell number c (after a sort): [cell_begin(c), cell_begin(c + 1)).
  std::uint32_t cell_begin(std::size_t cell) const {
    return cell_start_[cell];
  }
  /// The coordinates of cell number c (the inverse of linear_index).
  std::array<int, Dim> coordinates_of_cell(std::size_t cell) const {
    std::array<int, Dim> coordinates{};
    for (int d = 0; d < Dim; ++d) {
      coordinates[d] = static_cast<int>(cell % static_cast<std::size_t>(counts_[d]));
      cell /= static_cast<std::size_t>(counts_[d]);
    }
    return coordinates;
  }
  /// Whether `other` has the same cells (so that cell coordinates of one serve the other).
  bool same_cells_as(const CellGrid& other) const {
    return lower_ == other.lower_ && cell_size_ == other.cell_size_ && counts_ == other.counts_;
  }

  std::size_t cell_count() const {
    return cell_count_total_;
  }
  const std::array<int, Dim>& counts() const {
    return counts_;
  }

private:
  Vec<Dim> lower_{};
  Vec<Dim> upper_{}; // upper(), kept for within_bounds
  std::array<double, Dim> cell_size_{};
  std::array<int, Dim> counts_{};
  std::size_t cell_count_total_ = 0;
  std::vector<std::uint32_t> cell_start_;
  // the sort's working arrays, where the caller lends none
  std::vector<std::uint32_t> cell_of_particle_;
  CellSortScratch sort_scratch_;
};

} // namespace slamsph
