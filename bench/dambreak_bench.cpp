// Throughput driver of issue "performance": the DualSPHysics reference dam break (a 1 m x 2 m water
// column in a 4 m x 3 m tank, water only, our boundary-force walls, h = 1.5 dp) at dp = 0.0064
// (~49 k water particles) and 0.0032 (~195 k), and the P45 case with air at dp = 0.0033, each for a
// fixed number of steps, 5 repetitions, each in a process of its own (the program runs itself with
// --run). One JSON line per repetition; the medians at the end. No assertions: figures only.
//   bench_dambreak [--only dambreak|p45] [--repeats N] [--scale S]   (S scales the step counts)
//   bench_dambreak --sizes [--repeats N]   the dam break at ~10 k, 49 k, 195 k, 1 M and 2 M
//   --set key=value (repeatable) adds a case override to every run, e.g.
//   --set physics.viscosity=approaching
#include "slamsph/case/case.hpp"
#include "slamsph/solver/solver.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#ifndef SLAMSPH_SOURCE_DIR
#define SLAMSPH_SOURCE_DIR "."
#endif

namespace {

struct BenchCase {
  std::string label;
  std::string file;
  std::vector<std::string> overrides;
  int steps;
};

/// Pairs within 2h that one force evaluation visits: fluid-fluid (per fluid particle, both
/// directions, as the gather does), fluid-solid (fluid side) and solid-fluid (reaction pass).
struct PairCounts {
  double fluid_fluid = 0, fluid_solid = 0, solid_fluid = 0;
};

PairCounts count_pairs(const slamsph::Scene<2>& scene, double support) {
  using Key = long long;
  auto key = [&](const slamsph::Vec2& x) {
    return (static_cast<Key>(std::floor(x[0] / support)) << 32) ^
           static_cast<Key>(static_cast<std::uint32_t>(std::floor(x[1] / support)));
  };
  std::unordered_map<Key, std::vector<slamsph::Vec2>> fluid_cells, solid_cells;
  for (std::size_t a = 0; a < scene.fluid.size(); ++a)
    fluid_cells[key(scene.fluid.position[a])].push_back(scene.fluid.position[a]);
  for (std::size_t k = 0; k < scene.solids.size(); ++k)
    solid_cells[key(scene.solids.position[k])].push_back(scene.solids.position[k]);
  auto neighbours = [&](const slamsph::Vec2& x,
                        const std::unordered_map<Key, std::vector<slamsph::Vec2>>& cells,
                        bool skip_self) {
    double count = 0;
    const long long cx = static_cast<long long>(std::floor(x[0] / support));
    const long long cy = static_cast<long long>(std::floor(x[1] / support));
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const Key k = ((cx + dx) << 32) ^ static_cast<Key>(static_cast<std::uint32_t>(cy + dy));
        const auto it = cells.find(k);
        if (it == cells.end()) continue;
        for (const auto& y : it->second) {
          const double r = slamsph::norm(x - y);
          if (r < support && !(skip_self && r == 0.0)) ++count;
        }
      }
    return count;
  };
  PairCounts counts;
  for (std::size_t a = 0; a < scene.fluid.size(); ++a) {
    counts.fluid_fluid += neighbours(scene.fluid.position[a], fluid_cells, true);
    counts.fluid_solid += neighbours(scene.fluid.position[a], solid_cells, false);
  }
  for (std::size_t k = 0; k < scene.solids.size(); ++k)
    counts.solid_fluid += neighbours(scene.solids.position[k], fluid_cells, false);
  return counts;
}

// The run's peak resident set: the process's own, as each run has a process of its own.
double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1024.0 * static_cast<double>(usage.ru_maxrss); // ru_maxrss is in kB on Linux
}

/// Runs this program again as `program --run index args...` and returns the one line that it
/// prints (empty if it failed; its errors go to stderr). Each run is a process of its own, so
/// that its peak memory is what a user's run of the case takes: in one process, a run's vectors
/// would grow on the heap that the runs before it left behind, and its peak would be theirs too
/// (the 195 k dam break after the 49 k one: 187 B per particle, against 152 B on its own).
std::string run_in_own_process(const char* program, std::size_t index, int argc, char** argv) {
  std::string index_text = std::to_string(index);
  std::vector<char*> arguments{const_cast<char*>(program), const_cast<char*>("--run"),
                               index_text.data()};
  for (int i = 1; i < argc; ++i)
    arguments.push_back(argv[i]);
  arguments.push_back(nullptr);
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) throw std::runtime_error("cannot make a pipe to a run");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_ends[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_ends[1]); // (its copy is the run's stdout)
  pid_t child = 0;
  const int spawned =
      posix_spawn(&child, "/proc/self/exe", &actions, nullptr, arguments.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_ends[1]);
  if (spawned != 0) {
    close(pipe_ends[0]);
    throw std::runtime_error(std::string("cannot start a run: ") + std::strerror(spawned));
  }
  std::string output;
  char buffer[4096];
  for (ssize_t got; (got = read(pipe_ends[0], buffer, sizeof(buffer))) != 0;) {
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) break;
    output.append(buffer, static_cast<std::size_t>(got));
  }
  close(pipe_ends[0]);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  return output;
}

/// The number after `"key": ` in a JSON line.
double json_number(const std::string& line, const std::string& key) {
  const std::string quoted = "\"" + key + "\": ";
  const std::size_t at = line.find(quoted);
  if (at == std::string::npos) throw std::runtime_error("a run's line lacks " + key + ": " + line);
  return std::strtod(line.c_str() + at + quoted.size(), nullptr);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

/// One run of a case, in this process: builds the scene, steps it, prints one JSON line.
void run_once(const BenchCase& bench, const std::vector<std::string>& extra_overrides,
              double scale) {
  std::vector<std::string> overrides = bench.overrides;
  overrides.insert(overrides.end(), extra_overrides.begin(), extra_overrides.end());
  const slamsph::Case c = slamsph::load_case(bench.file, overrides);
  const int steps = std::max(1, static_cast<int>(std::lround(bench.steps * scale)));
  slamsph::Solver<2> solver(slamsph::build_scene(c), slamsph::solver_settings(c));
  const auto& scene = solver.scene();
  const std::size_t fluid = scene.fluid.size();
  const std::size_t total = fluid + scene.solids.size();
  // the tank's reactions as a run computes them: for the steps that end on a timeseries
  // row (the row at the start is written)
  const double start_time = solver.time();
  std::uint64_t rows_written = 1;
  const auto row_due_at = [&](double t) {
    return t >= start_time + static_cast<double>(rows_written) * c.output_interval - 1e-12;
  };
  const auto start = std::chrono::steady_clock::now();
  for (int n = 0; n < steps; ++n) {
    const double dt = solver.next_time_step();
    solver.set_tank_reactions(row_due_at(solver.time() + dt));
    solver.step(dt);
    if (row_due_at(solver.time())) ++rows_written;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double peak_bytes = peak_rss_bytes();
  // the pairs counted on the initial scene, built again after the run, so that the counting's
  // cell map is not part of the run's peak memory
  const PairCounts pairs = count_pairs(slamsph::build_scene(c), 2.0 * c.smoothing_length());
  const double fluid_rate = static_cast<double>(fluid) * steps / seconds;
  const double pair_rate =
      (pairs.fluid_fluid + pairs.fluid_solid + pairs.solid_fluid) * steps / seconds;
  std::printf("{\"case\": \"%s\", \"dp\": %g, \"threads\": %d, "
              "\"fluid_particles\": %zu, "
              "\"particles\": %zu, \"steps\": %d, \"wall_seconds\": %.3f, "
              "\"fluid_particle_steps_per_second\": %.4g, \"pair_interactions_per_second\": %.4g, "
              "\"mean_fluid_neighbours\": %.2f, \"mean_solid_neighbours_of_fluid\": %.2f, "
              "\"bytes_per_particle\": %.1f}\n",
              bench.label.c_str(), c.dp, omp_get_max_threads(), fluid, total, steps, seconds,
              fluid_rate, pair_rate, pairs.fluid_fluid / static_cast<double>(fluid),
              pairs.fluid_solid / static_cast<double>(fluid),
              peak_bytes / static_cast<double>(total));
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
  const std::string source = SLAMSPH_SOURCE_DIR;
  const std::vector<std::string> dam_break{
      "tank.width=4.0", "tank.lid_height=1.0", "water.depth=2.0",           "water.width=1.0",
      "time.settle=0",  "water.gate=false",    "output.snapshot_interval=0"};
  auto with = [](std::vector<std::string> sets, const std::string& set) {
    sets.push_back(set);
    return sets;
  };
  std::vector<BenchCase> cases{
      {"dambreak", source + "/cases/dam_break.toml", with(dam_break, "resolution.dp=0.0064"), 1000},
      {"dambreak", source + "/cases/dam_break.toml", with(dam_break, "resolution.dp=0.0032"), 250},
      {"p45", source + "/cases/plate_drop.toml", {"resolution.dp=0.0033"}, 200},
  };
  std::string only;
  std::vector<std::string> extra_overrides;
  int repeats = 5;
  double scale = 1.0;
  long run_index = -1; // --run k (the bench's own): this process is one run of case k
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--sizes")) {
      // The dam break from ~10 k to ~2 M water particles (the "flat from 10 k to 2 M"),
      // each for about 6e7 particle-steps (~10 s at 6 M/s).
      cases.clear();
      for (const double dp : {0.0141, 0.0064, 0.0032, 0.0014, 0.001}) {
        const double water_particles = 2.0 / (dp * dp); // the 1 m x 2 m column
        const int steps = std::max(20, static_cast<int>(std::lround(6e7 / water_particles)));
        cases.push_back({"dambreak", source + "/cases/dam_break.toml",
                         with(dam_break, "resolution.dp=" + std::to_string(dp)), steps});
      }
    } else if (!std::strcmp(argv[i], "--run") && i + 1 < argc)
      run_index = std::stol(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
      only = argv[++i];
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--scale") && i + 1 < argc)
      scale = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--set") && i + 1 < argc)
      extra_overrides.emplace_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_dambreak [--sizes] [--only dambreak|p45] [--repeats N] "
                           "[--scale S] [--set key=value ...]\n");
      return 2;
    }
  }
  try {
    if (run_index >= 0) {
      if (static_cast<std::size_t>(run_index) >= cases.size())
        throw std::runtime_error("no case " + std::to_string(run_index));
      run_once(cases[static_cast<std::size_t>(run_index)], extra_overrides, scale);
      return 0;
    }
    for (std::size_t index = 0; index < cases.size(); ++index) {
      if (!only.empty() && cases[index].label != only) continue;
      std::vector<double> fluid_rates, pair_rates;
      double dp = 0.0;
      for (int r = 0; r < repeats; ++r) {
        const std::string line = run_in_own_process(argv[0], index, argc, argv);
        if (line.empty()) throw std::runtime_error("a run failed (its error is above)");
        std::fputs(line.c_str(), stdout);
        std::fflush(stdout);
        dp = json_number(line, "dp");
        fluid_rates.push_back(json_number(line, "fluid_particle_steps_per_second"));
        pair_rates.push_back(json_number(line, "pair_interactions_per_second"));
      }
      std::printf("median %s dp = %g: %.4g fluid particle-steps/s, %.4g pair interactions/s "
                  "(%d runs)\n",
                  cases[index].label.c_str(), dp, median(fluid_rates), median(pair_rates), repeats);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dambreak: %s\n", e.what());
    return 2;
  }
  return 0;
}
