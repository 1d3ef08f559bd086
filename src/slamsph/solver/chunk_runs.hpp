// Work in chunks shared out among threads for a loop whose results do not depend on which thread
// does which chunk (the fluid pair pass): each thread first takes its own contiguous run of
// chunks, front to back; a thread whose run is done takes chunks from the back of the others'.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <omp.h>
#include <optional>
#include <stdexcept>
#include <vector>

namespace slamsph {

/// A thread so keeps the data of its own run (the particles that a schedule(static) pass over all
/// particles gives it) in its cache, except for the chunks it hands to a thread with less work;
/// a dynamic schedule would deal the chunks out to the threads in turn.
class ChunkRuns {
public:
  /// One run per thread: run t is [run_begin[t], run_begin[t + 1]), the last ends at `chunks`
  /// (run_begin[0] = 0 and not decreasing). A run whose thread never comes is taken by the others.
  ChunkRuns(const std::vector<std::size_t>& run_begin, std::size_t chunks)
      : count_(run_begin.size()), runs_(std::make_unique<Run[]>(run_begin.size())) {
    if (chunks > UINT32_MAX) throw std::length_error("ChunkRuns: more than 2^32 chunks");
    for (std::size_t t = 0; t < count_; ++t) {
      const std::size_t end = t + 1 < count_ ? run_begin[t + 1] : chunks;
      if (run_begin[t] > end || (t == 0 && run_begin[0] != 0))
        throw std::invalid_argument("ChunkRuns: the runs must cover the chunks in order");
      runs_[t].range.store(pack(run_begin[t], end));
    }
  }

  /// Runs for `team` threads over `chunks` chunks of particles in their order, chunk j's starting
  /// at first_particle(j) (not decreasing): thread t's run starts at the first chunk that starts
  /// at or after particles t / team, the share of the particles that schedule(static) gives it.
  template <class FirstParticle>
  static ChunkRuns by_particle_share(std::size_t chunks, std::size_t particles, std::size_t team,
                                     FirstParticle first_particle) {
    std::vector<std::size_t> run_begin(team);
    for (std::size_t t = 0; t < team; ++t) {
      const std::size_t share_begin = particles * t / team;
      std::size_t low = 0, high = chunks;
      while (low < high) {
        const std::size_t middle = (low + high) / 2;
        if (first_particle(middle) < share_begin)
          low = middle + 1;
        else
          high = middle;
      }
      run_begin[t] = low;
    }
    return ChunkRuns(run_begin, chunks);
  }

  /// The next chunk for `thread` (below the number of runs), or none once every chunk is taken.
  std::optional<std::size_t> next(std::size_t thread) {
    if (const auto own = take(runs_[thread], true)) return own;
    for (std::size_t k = 1; k < count_; ++k)
      if (const auto other = take(runs_[(thread + k) % count_], false)) return other;
    return std::nullopt;
  }

private:
  // a run [front, back) in one word, so that its owner (at the front) and the others (at the
  // back) never take the same chunk
  struct alignas(64) Run {
    std::atomic<std::uint64_t> range{0};
  };
  static std::uint64_t pack(std::uint64_t front, std::uint64_t back) { return back << 32 | front; }
  static std::optional<std::size_t> take(Run& run, bool from_front) {
    std::uint64_t range = run.range.load(std::memory_order_relaxed);
    for (;;) {
      const std::uint64_t front = range & UINT32_MAX, back = range >> 32;
      if (front >= back) return std::nullopt;
      const std::uint64_t taken = from_front ? front : back - 1;
      const std::uint64_t rest = from_front ? pack(front + 1, back) : pack(front, back - 1);
      if (run.range.compare_exchange_weak(range, rest, std::memory_order_relaxed))
        return static_cast<std::size_t>(taken);
    }
  }
  std::size_t count_;
  std::unique_ptr<Run[]> runs_;
};

/// The chunk of the per-particle passes shared out among the threads (for_each_chunk_of_particles):
/// about 100 chunks at 195 k particles, enough for a thread with less work to take some.
inline constexpr std::size_t particle_chunk = 2048;

/// body(begin, end, thread) over the particles [0, n) in chunks of `chunk`, on every thread of
/// the team: each thread first the chunks of its own share of the particles (the share that
/// schedule(static) gives it), then chunks from the back of another's. For a pass whose results
/// do not depend on which thread does which chunk. (A thread that runs slower than the others on a
/// shared machine then hands on part of its share rather than keeping the others waiting.)
template <class Body>
void for_each_chunk_of_particles(std::size_t n, std::size_t chunk, Body&& body) {
  const int team = omp_get_max_threads();
  ChunkRuns runs =
      ChunkRuns::by_particle_share((n + chunk - 1) / chunk, n, static_cast<std::size_t>(team),
                                   [chunk](std::size_t j) { return j * chunk; });
#pragma omp parallel num_threads(team)
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    while (const std::optional<std::size_t> next = runs.next(thread)) {
      const std::size_t begin = *next * chunk;
      body(begin, begin + chunk < n ? begin + chunk : n, thread);
    }
  }
}

} // namespace slamsph
