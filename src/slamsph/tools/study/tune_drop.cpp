#include "slamsph/tools/study/tune_drop.hpp"

#include "slamsph/case/case.hpp"
#include "slamsph/core/files.hpp"
#include "slamsph/pipeline/run.hpp"
#include "slamsph/solver/solver.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace slamsph {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> with(std::vector<std::string> sets, const std::string& set) {
  sets.push_back(set);
  return sets;
}

/// The next drop height: the V ~ sqrt(H) step from one point, the secant from two.
double next_drop_height(const std::vector<TuneDropIteration>& history, double target) {
  const TuneDropIteration& last = history.back();
  if (last.touchdown_speed <= 0.01 * target) return 2.0 * last.drop_height; // barely fell
  if (history.size() == 1 || last.touchdown_speed == history[history.size() - 2].touchdown_speed)
    return last.drop_height * (target / last.touchdown_speed) * (target / last.touchdown_speed);
  const TuneDropIteration& before = history[history.size() - 2];
  const double slope =
      (last.touchdown_speed - before.touchdown_speed) / (last.drop_height - before.drop_height);
  const double next = last.drop_height - (last.touchdown_speed - target) / slope;
  return next > 0.0 ? next : 0.5 * last.drop_height;
}

} // namespace

TuneDropResult tune_drop(const TuneDropOptions& options) {
  if (!(options.impact_speed > 0.0))
    throw CaseError(
        fmt::format("tune-drop: --impact-speed must be > 0 (got {})", options.impact_speed));
  const Case original = load_case(options.case_file, options.overrides);
  if (!original.plate_enabled || original.plate_motion != "vertical")
    throw CaseError(fmt::format("{}: tune-drop needs a plate free to move vertically",
                                options.case_file.string()));
  // The default c_W follows the drop height (10 x free-fall speed): hold it at the case's value
  // so that every iteration runs the same physics.
  std::vector<std::string> fixed = options.overrides;
  if (original.explicit_keys.count("physics.water_sound_speed") == 0) {
    fixed.push_back(fmt::format("physics.water_sound_speed={:.17g}", original.water_sound_speed));
    if (options.progress)
      std::fprintf(stderr, "tune-drop: physics.water_sound_speed held at %.6g m/s (the case's)\n",
                   original.water_sound_speed);
  }
  fs::create_directories(options.output_directory);

  TuneDropResult result;
  double drop_height =
      options.impact_speed * options.impact_speed / (2.0 * original.gravity); // free fall
  std::string history_csv = "iteration,drop_height [m],touchdown_speed [m/s],touchdown_gap [m],"
                            "relative_error [-],wall_seconds [s]\n";
  if (options.progress)
    std::fprintf(stderr, "tune-drop: target touch-down speed %.6g m/s (tolerance %.3g %%)\n",
                 options.impact_speed, 100.0 * options.tolerance);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const Case c = load_case(
        options.case_file, with(with(fixed, fmt::format("plate.drop_height={:.17g}", drop_height)),
                                "time.stop_after_touchdown=true"));
    RunOptions run_options;
    run_options.output_directory =
        options.output_directory / fmt::format("iteration_{}", iteration);
    run_options.progress = false;
    const RunResult run = run_case(c, run_options);
    if (!run.completed)
      throw SimulationError(fmt::format("tune-drop: the run at drop height {:.6g} m stopped: {}",
                                        drop_height, run.failure));
    if (!run.events.touchdown_speed.seen)
      throw SimulationError(
          fmt::format("tune-drop: no touch-down in the run at drop height {:.6g} m "
                      "(time.end too short?)",
                      drop_height));
    result.history.push_back({drop_height, run.events.touchdown_speed.value,
                              run.events.touchdown_gap, run.wall_seconds});
    const double error = run.events.touchdown_speed.value / options.impact_speed - 1.0;
    history_csv += fmt::format("{},{:.10g},{:.10g},{:.10g},{:.6g},{:.3f}\n", iteration, drop_height,
                               run.events.touchdown_speed.value, run.events.touchdown_gap, error,
                               run.wall_seconds);
    if (options.progress)
      std::fprintf(stderr,
                   "tune-drop: iteration %d  drop height %.6f m  touch-down %.5f m/s  (%+.3f %%)  "
                   "gap %.4f m  %.0f s\n",
                   iteration, drop_height, run.events.touchdown_speed.value, 100.0 * error,
                   run.events.touchdown_gap, run.wall_seconds);
    if (std::abs(error) <= options.tolerance) {
      result.converged = true;
      break;
    }
    drop_height = next_drop_height(result.history, options.impact_speed);
  }
  write_file_atomically(options.output_directory / "tune_drop.csv", history_csv);
  result.drop_height = result.history.back().drop_height;
  result.touchdown_speed = result.history.back().touchdown_speed;
  if (result.converged) {
    Case tuned =
        load_case(options.case_file,
                  with(fixed, fmt::format("plate.drop_height={:.17g}", result.drop_height)));
    result.tuned_case = options.output_directory / "tuned.toml";
    std::string text =
        fmt::format("# tuned by slamsph tune-drop: touch-down {:.6g} m/s "
                    "(target {:.6g} m/s) from drop height {:.6g} m\n",
                    result.touchdown_speed, options.impact_speed, result.drop_height);
    text += resolved_case_toml(tuned);
    write_file_atomically(result.tuned_case, text);
  }
  return result;
}

} // namespace slamsph
