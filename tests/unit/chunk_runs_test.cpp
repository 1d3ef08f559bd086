// ChunkRuns (solver/chunk_runs.hpp), the sharing out of the fluid pair pass: every chunk is taken
// exactly once, whatever the threads and however unequal their work; a thread takes its own run
// front to back before anything else; a run whose thread never comes is taken by the others.
#include "slamsph/solver/chunk_runs.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

using namespace slamsph;

TEST(ChunkRuns, OneThreadTakesItsRunInOrderThenTheOthersFromTheBack) {
  ChunkRuns runs({0, 4, 4, 7}, 10); // runs [0,4), [4,4), [4,7), [7,10)
  std::vector<std::size_t> taken;
  while (const auto chunk = runs.next(0))
    taken.push_back(*chunk);
  // its own run, then run 1 (empty), run 2 and run 3, each from its back
  EXPECT_EQ(taken, (std::vector<std::size_t>{0, 1, 2, 3, 6, 5, 4, 9, 8, 7}));
  EXPECT_FALSE(runs.next(2).has_value());
}

TEST(ChunkRuns, EveryChunkIsTakenOnceWhateverTheThreads) {
  constexpr std::size_t chunks = 5000;
  const int threads_before = omp_get_max_threads();
  for (const int threads : {1, 2, 3, 7}) {
    // runs of unequal length, and work that grows along the chunks, so that the threads steal
    std::vector<std::size_t> run_begin(static_cast<std::size_t>(threads));
    for (std::size_t t = 0; t < run_begin.size(); ++t)
      run_begin[t] = chunks * t * t / (run_begin.size() * run_begin.size());
    ChunkRuns runs(run_begin, chunks);
    std::vector<int> times_taken(chunks, 0);
    std::vector<int> taken_by(chunks, -1);
#pragma omp parallel num_threads(threads)
    {
      const auto thread = static_cast<std::size_t>(omp_get_thread_num());
      while (const auto chunk = runs.next(thread)) {
#pragma omp atomic
        ++times_taken[*chunk];
        taken_by[*chunk] = static_cast<int>(thread);
        if (*chunk % 64 == 0) std::this_thread::yield(); // uneven progress
      }
    }
    EXPECT_TRUE(std::all_of(times_taken.begin(), times_taken.end(), [](int k) { return k == 1; }))
        << threads << " threads";
    EXPECT_TRUE(std::none_of(taken_by.begin(), taken_by.end(), [](int t) { return t < 0; }))
        << threads << " threads";
  }
  omp_set_num_threads(threads_before);
}

TEST(ChunkRuns, RunsWhoseThreadsNeverComeAreTakenByTheOthers) {
  ChunkRuns runs({0, 3, 6}, 9); // three runs, but only thread 1 asks
  std::vector<std::size_t> taken;
  while (const auto chunk = runs.next(1))
    taken.push_back(*chunk);
  std::sort(taken.begin(), taken.end());
  EXPECT_EQ(taken, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(ChunkRuns, RunsOutOfOrderAreRefused) {
  EXPECT_THROW(ChunkRuns({0, 5, 3}, 9), std::invalid_argument);
  EXPECT_THROW(ChunkRuns({1, 5}, 9), std::invalid_argument);
  EXPECT_THROW(ChunkRuns({0, 10}, 9), std::invalid_argument);
}

TEST(ChunkRuns, RunsByParticleShareStartWhereTheStaticSharesStart) {
  // chunks of 10 particles each; two threads share 50 particles as [0, 25) and [25, 50)
  const auto first_particle = [](std::size_t chunk) { return 10 * chunk; };
  ChunkRuns runs = ChunkRuns::by_particle_share(5, 50, 2, first_particle);
  std::vector<std::size_t> taken;
  while (const auto chunk = runs.next(0))
    taken.push_back(*chunk);
  // thread 0's run is the chunks that start before particle 25; then run 1 from its back
  EXPECT_EQ(taken, (std::vector<std::size_t>{0, 1, 2, 4, 3}));
}

// for_each_chunk_of_particles, the per-particle passes' sharing out: every particle in exactly one
// call, each call one chunk [begin, end) of whole chunks (the last one short), for any number of
// threads and of particles, none at all included.
TEST(ForEachChunkOfParticles, EveryParticleIsInExactlyOneChunkWhateverTheThreads) {
  constexpr std::size_t chunk = 16;
  const int threads_before = omp_get_max_threads();
  for (const int threads : {1, 2, 3})
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{15}, std::size_t{16},
                                std::size_t{17}, std::size_t{1000}}) {
      omp_set_num_threads(threads);
      std::vector<int> times_visited(n, 0);
      std::atomic<int> broken_chunks{0}, unknown_threads{0};
      for_each_chunk_of_particles(
          n, chunk, [&](std::size_t begin, std::size_t end, std::size_t thread) {
            if (begin % chunk != 0 || end <= begin || end != std::min(n, begin + chunk))
              ++broken_chunks;
            if (thread >= static_cast<std::size_t>(threads)) ++unknown_threads;
            for (std::size_t a = begin; a < end; ++a) // (the calls' particles are disjoint)
              ++times_visited[a];
          });
      EXPECT_TRUE(
          std::all_of(times_visited.begin(), times_visited.end(), [](int k) { return k == 1; }))
          << threads << " threads, " << n << " particles";
      EXPECT_EQ(broken_chunks.load(), 0) << threads << " threads, " << n << " particles";
      EXPECT_EQ(unknown_threads.load(), 0) << threads << " threads, " << n << " particles";
    }
  omp_set_num_threads(threads_before);
}
