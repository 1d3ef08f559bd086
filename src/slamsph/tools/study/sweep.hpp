// Parameter sweeps (`slamsph sweep`) and the summary figures read back from finished runs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace slamsph {

/// One --vary argument: "dotted.key=v1,v2,..." (a value in brackets may hold commas).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};
SweepAxis parse_sweep_axis(const std::string& argument);

/// One point of the grid: the (key, value) of every axis, and its run folder.
struct SweepPoint {
  std::vector<std::pair<std::string, std::string>> settings;
  std::filesystem::path folder;
  std::vector<std::string> overrides() const; // "key=value" for --set
};

/// The Cartesian product of the axes, first axis slowest, with folder names built from the
/// settings ("plate.width=0.45__air.enabled=false") under `root`.
std::vector<SweepPoint> sweep_grid(const std::vector<SweepAxis>& axes,
                                   const std::filesystem::path& root);

/// The headline figures of one run folder, read from its summary.json (absent values empty).
struct RunFigures {
  std::string status; // completed | interrupted | failed | missing
  std::optional<double> touchdown_speed, touchdown_time, touchdown_gap, touchdown_air_speed;
  std::optional<double> onset_gap, peak_acceleration, max_air_speed, wall_seconds;
  std::vector<std::optional<double>> peak_pressure; // p1, p2, ... [Pa]
  std::optional<double> max_penetrations;
};
RunFigures read_run_figures(const std::filesystem::path& run_folder);

struct SweepOptions {
  std::filesystem::path case_file;
  std::vector<SweepAxis> axes;
  std::vector<std::string> overrides; // --set applied to every run
  std::filesystem::path output_directory;
  int jobs = 1;
  int threads = 0;                  // threads per run; 0: cores / jobs (at least 1)
  std::filesystem::path executable; // the slamsph binary that runs each point
  bool progress = true;
};

/// Runs every grid point (finished runs are skipped, interrupted ones resumed), then writes
/// output_directory/sweep.csv. Returns the process exit code (0: every run completed).
int run_sweep(const SweepOptions& options);

/// Writes sweep.csv for the given points (one row per point, the varied keys first).
void write_sweep_csv(const std::filesystem::path& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepPoint>& points);

} // namespace slamsph
