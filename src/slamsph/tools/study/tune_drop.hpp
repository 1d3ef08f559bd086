// `slamsph tune-drop`: the drop height that gives a wanted touch-down speed, by secant iteration
// on runs that stop shortly after touch-down (time.stop_after_touchdown).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace slamsph {

struct TuneDropOptions {
  std::filesystem::path case_file;
  std::vector<std::string> overrides;
  double impact_speed = 0.0; // wanted touch-down speed [m/s]
  double tolerance = 0.005;  // relative
  int max_iterations = 10;
  std::filesystem::path output_directory;
  bool progress = true;
};

struct TuneDropIteration {
  double drop_height = 0.0;     // [m]
  double touchdown_speed = 0.0; // [m/s]
  double touchdown_gap = 0.0;   // [m]
  double wall_seconds = 0.0;
};

struct TuneDropResult {
  bool converged = false;
  double drop_height = 0.0;
  double touchdown_speed = 0.0;
  std::vector<TuneDropIteration> history;
  std::filesystem::path tuned_case; // output_directory/tuned.toml
};

/// Secant iteration on f(H) = V_td(H) - V: H0 = V^2/2g (free fall), H1 = H0 (V/V_td(H0))^2,
/// then secant steps until |f| <= tolerance V. Throws SimulationError/CaseError from the runs.
TuneDropResult tune_drop(const TuneDropOptions& options);

} // namespace slamsph
