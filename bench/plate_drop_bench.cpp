// Throughput driver: the P45 case with air at dp = 0.005 for 200 steps, 5 repetitions; prints one
// JSON line per repetition and the median particle-steps per second. No assertions: figures only.
//   bench_plate_drop [CASE.toml] [--set key=value ...] [--steps N] [--repeats N]
#include "slamsph/case/case.hpp"
#include "slamsph/solver/solver.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifndef SLAMSPH_SOURCE_DIR
#define SLAMSPH_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  std::string case_file = std::string(SLAMSPH_SOURCE_DIR) + "/cases/plate_drop.toml";
  std::vector<std::string> overrides{"resolution.dp=0.005"};
  int steps = 200, repeats = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--set") && i + 1 < argc)
      overrides.emplace_back(argv[++i]);
    else if (!std::strcmp(argv[i], "--steps") && i + 1 < argc)
      steps = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::stoi(argv[++i]);
    else
      case_file = argv[i];
  }
  try {
    const slamsph::Case c = slamsph::load_case(case_file, overrides);
    std::vector<double> rates;
    for (int r = 0; r < repeats; ++r) {
      slamsph::Solver<2> solver(slamsph::build_scene(c), slamsph::solver_settings(c));
      const std::size_t fluid = solver.scene().fluid.size();
      const std::size_t total = fluid + solver.scene().solids.size();
      const auto start = std::chrono::steady_clock::now();
      for (int n = 0; n < steps; ++n)
        solver.step(solver.next_time_step());
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = static_cast<double>(total) * steps / seconds;
      rates.push_back(rate);
      std::printf(
          "{\"case\": \"%s\", \"dp\": %g, \"threads\": %d, \"fluid_particles\": %zu, "
          "\"particles\": %zu, \"steps\": %d, \"wall_seconds\": %.4f, "
          "\"particle_steps_per_second\": %.4g, \"fluid_particle_steps_per_second\": %.4g}\n",
          c.name.c_str(), c.dp, omp_get_max_threads(), fluid, total, steps, seconds, rate,
          static_cast<double>(fluid) * steps / seconds);
      std::fflush(stdout);
    }
    std::sort(rates.begin(), rates.end());
    std::printf("median particle-steps per second: %.4g (%d runs)\n", rates[rates.size() / 2],
                repeats);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_plate_drop: %s\n", e.what());
    return 2;
  }
  return 0;
}
