// run_case: the whole pipeline for one case: scene -> step loop -> observers -> output files.
#pragma once

#include "slamsph/case/case.hpp"
#include "slamsph/observe/observers.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace slamsph {

struct RunOptions {
  std::filesystem::path output_directory; // empty: the case's output.directory
  bool progress = true;                   // progress line on stderr
  bool resume = false;                    // continue from output_directory/checkpoint.bin
};

struct RunResult {
  bool completed = false;
  std::string failure;                  // SimulationError message when the run stopped early
  int interrupted_by = 0;               // SIGINT or SIGTERM when the run was asked to stop
  bool stopped_after_touchdown = false; // time.stop_after_touchdown ended the run
  std::uint64_t steps = 0;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;
  std::size_t particles = 0;
  EventTracker events;
  std::filesystem::path output_directory;
};

/// Resolved-case figures printed by `slamsph check` (and at the start of a run).
std::string describe_case(const Case& c);

RunResult run_case(const Case& c, const RunOptions& options);

} // namespace slamsph
