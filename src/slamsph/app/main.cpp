// The slamsph command line: run, check, keys, sweep, tune-drop, render.
#include "slamsph/case/case.hpp"
#include "slamsph/pipeline/checkpoint.hpp"
#include "slamsph/pipeline/run.hpp"
#include "slamsph/solver/solver.hpp"
#include "slamsph/tools/render/render.hpp"
#include "slamsph/tools/study/sweep.hpp"
#include "slamsph/tools/study/tune_drop.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace {

constexpr int exit_bad_input = 2;
constexpr int exit_simulation_failed = 3;

// The notes of keys that were set but mean nothing in the chosen scheme, on stderr.
void print_warnings(const slamsph::Case& c) {
  for (const std::string& warning : c.warnings)
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
}

int run_command(const std::string& case_file, const std::vector<std::string>& overrides,
                const std::string& out_dir, bool quiet, bool force, const std::string& resume_dir) {
  namespace fs = std::filesystem;
  if (!resume_dir.empty() && (!case_file.empty() || !overrides.empty() || !out_dir.empty()))
    throw slamsph::CaseError("--resume RUN_DIR continues a run with its own case.resolved.toml: "
                             "give no case file, --set or --out with it");
  if (resume_dir.empty() && case_file.empty())
    throw slamsph::CaseError("run: give a case file, or --resume RUN_DIR");
  const bool resume = !resume_dir.empty();
  const slamsph::Case c = resume ? slamsph::load_case(fs::path(resume_dir) / "case.resolved.toml")
                                 : slamsph::load_case(case_file, overrides);
  const fs::path folder = resume            ? fs::path(resume_dir)
                          : out_dir.empty() ? fs::path(c.output_directory)
                                            : fs::path(out_dir);
  if (!resume && !force &&
      (fs::exists(folder / "summary.json") || fs::exists(folder / "timeseries.csv")))
    throw slamsph::CaseError(fmt::format("{}: the folder holds another run; use --force to "
                                         "overwrite it, --out to choose another folder, or "
                                         "--resume {} to continue it",
                                         folder.string(), folder.string()));
  if (!resume) print_warnings(c);
  if (!quiet) std::fputs(slamsph::describe_case(c).c_str(), stdout);
  std::fflush(stdout);
  slamsph::RunOptions options;
  options.output_directory = folder;
  options.progress = !quiet;
  options.resume = resume;
  const slamsph::RunResult result = slamsph::run_case(c, options);
  if (result.interrupted_by != 0) {
    std::fprintf(stderr,
                 "slamsph: interrupted by signal %d at t = %.6g s; outputs and a checkpoint are in "
                 "%s\nslamsph: continue with: slamsph run --resume %s\n",
                 result.interrupted_by, result.simulated_time,
                 result.output_directory.string().c_str(),
                 result.output_directory.string().c_str());
    return 128 + result.interrupted_by;
  }
  if (!result.completed) {
    std::fprintf(stderr, "slamsph: run stopped: %s\n", result.failure.c_str());
    std::fprintf(stderr, "slamsph: the state at failure is the last frame in %s\n",
                 (result.output_directory / "particles.pvd").string().c_str());
    return exit_simulation_failed;
  }
  const auto& ev = result.events;
  std::printf("done: %llu steps in %.1f s (%.3g particle-steps/s)\n",
              static_cast<unsigned long long>(result.steps), result.wall_seconds,
              result.wall_seconds > 0
                  ? result.particles * static_cast<double>(result.steps) / result.wall_seconds
                  : 0.0);
  if (ev.touchdown_speed.seen)
    std::printf(
        "touch-down speed %.4g m/s at t = %.4g s (gap %.4g m); peak acceleration %.4g m/s^2 "
        "(%.3g g) at t = %.4g s\n",
        ev.touchdown_speed.value, ev.touchdown_speed.time, ev.touchdown_gap,
        ev.peak_acceleration.value, ev.peak_acceleration.value / c.gravity,
        ev.peak_acceleration.time);
  if (ev.max_penetrations > 0)
    std::printf("warning: up to %zu fluid particles were found past a wall or inside the plate\n",
                ev.max_penetrations);
  std::printf("results in %s\n", result.output_directory.string().c_str());
  return 0;
}

std::filesystem::path own_executable(const char* argv0) {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::absolute(argv0) : self;
}

int tune_drop_command(const slamsph::TuneDropOptions& options) {
  const slamsph::TuneDropResult result = slamsph::tune_drop(options);
  std::printf("iteration  drop_height [m]  touchdown_speed [m/s]  error [%%]\n");
  for (std::size_t i = 0; i < result.history.size(); ++i) {
    const auto& it = result.history[i];
    std::printf("%9zu  %15.6f  %21.5f  %+9.3f\n", i, it.drop_height, it.touchdown_speed,
                100.0 * (it.touchdown_speed / options.impact_speed - 1.0));
  }
  if (!result.converged) {
    std::fprintf(stderr,
                 "slamsph: tune-drop did not reach %.3g %% in %d iterations (history in %s)\n",
                 100.0 * options.tolerance, options.max_iterations,
                 (options.output_directory / "tune_drop.csv").string().c_str());
    return exit_simulation_failed;
  }
  std::printf("drop height %.6f m gives touch-down %.5f m/s; tuned case: %s\n", result.drop_height,
              result.touchdown_speed, result.tuned_case.string().c_str());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"slamsph: air-water-plate SPH for water impact with trapped air"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));

  std::string case_file, out_dir;
  std::vector<std::string> overrides;
  bool quiet = false, force = false;
  auto* run = app.add_subcommand("run", "Run a case");
  std::string resume_dir;
  run->add_option("case", case_file, "Case file (TOML)");
  run->add_option("--resume", resume_dir, "Continue the run in RUN_DIR from its last checkpoint");
  run->add_option("--out", out_dir, "Run folder (default: output.directory of the case)");
  run->add_option("--set", overrides, "Override a key: --set dotted.key=value (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--quiet", quiet, "No progress output");
  run->add_flag("--force", force, "Overwrite a run folder that holds another run");

  auto* check = app.add_subcommand("check", "Print the resolved case and run nothing");
  check->add_option("case", case_file, "Case file (TOML)")->required();
  check->add_option("--set", overrides, "Override a key: --set dotted.key=value (repeatable)");

  bool markdown = false;
  auto* keys = app.add_subcommand("keys", "List every case-file key with unit and default");
  keys->add_flag("--markdown", markdown, "Markdown table (docs/case-file.md)");

  slamsph::SweepOptions sweep_options;
  std::string sweep_case;
  std::vector<std::string> vary;
  auto* sweep = app.add_subcommand(
      "sweep", "Run a grid of cases (--vary key=v1,v2,...); finished runs are skipped");
  sweep->add_option("case", sweep_case, "Case file (TOML)")->required();
  sweep->add_option("--vary", vary, "dotted.key=v1,v2,... (repeatable: the grid is the product)")
      ->required();
  sweep->add_option("--set", sweep_options.overrides, "Override a key in every run (repeatable)");
  sweep->add_option("--jobs", sweep_options.jobs, "Runs at a time")->check(CLI::Range(1, 256));
  sweep->add_option("--threads", sweep_options.threads, "Threads per run (default: cores / jobs)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--out", sweep_options.output_directory,
                    "Sweep folder (default: runs/sweep_<case name>)");
  sweep->add_flag("--quiet", quiet, "No progress output");

  slamsph::TuneDropOptions tune_options;
  std::string tune_case;
  auto* tune = app.add_subcommand(
      "tune-drop", "Find the drop height that gives a touch-down speed (secant iteration)");
  tune->add_option("case", tune_case, "Case file (TOML)")->required();
  tune->add_option("--impact-speed", tune_options.impact_speed, "Wanted touch-down speed [m/s]")
      ->required();
  tune->add_option("--tolerance", tune_options.tolerance, "Relative tolerance (default 0.005)")
      ->check(CLI::Range(1e-6, 0.5));
  tune->add_option("--max-iterations", tune_options.max_iterations, "Iteration limit")
      ->check(CLI::Range(1, 100));
  tune->add_option("--set", tune_options.overrides, "Override a key (repeatable)");
  tune->add_option("--out", tune_options.output_directory,
                   "Folder of the iteration runs and tuned.toml (default: runs/tune_<case name>)");
  tune->add_flag("--quiet", quiet, "No progress output");

  slamsph::RenderOptions render_options;
  std::vector<double> render_window, render_range;
  auto* render =
      app.add_subcommand("render", "PNG image of a run's particles coloured by pressure or speed");
  render->add_option("run", render_options.run_directory, "Run folder")->required();
  render->add_option("--field", render_options.field, "pressure | speed")
      ->check(CLI::IsMember({"pressure", "speed"}));
  render
      ->add_option("--at", render_options.at,
                   "Time [s] or event (touchdown, peak_acceleration, max_air_speed); repeatable")
      ->required();
  render->add_option("--window", render_window, "Zoom window x0,x1,y0,y1 [m]")
      ->delimiter(',')
      ->expected(4);
  render->add_option("--range", render_range, "Colour range lo,hi (kPa or m/s)")
      ->delimiter(',')
      ->expected(2);
  render->add_flag("--arrows", render_options.arrows, "Velocity arrows of the fluid");
  render->add_option("--width", render_options.width, "Image width [px]")
      ->check(CLI::Range(200, 10000));
  render->add_option("--out", render_options.output,
                     "PNG file (one --at) or folder (default RUN_DIR/images)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : exit_bad_input;
  }
  if (threads > 0) omp_set_num_threads(threads);

  try {
    if (*run) return run_command(case_file, overrides, out_dir, quiet, force, resume_dir);
    if (*check) {
      const slamsph::Case c = slamsph::load_case(case_file, overrides);
      print_warnings(c);
      std::fputs(slamsph::describe_case(c).c_str(), stdout);
      return 0;
    }
    if (*sweep) {
      sweep_options.case_file = sweep_case;
      for (const auto& axis : vary)
        sweep_options.axes.push_back(slamsph::parse_sweep_axis(axis));
      if (sweep_options.output_directory.empty())
        sweep_options.output_directory =
            "runs/sweep_" + slamsph::load_case(sweep_case, sweep_options.overrides).name;
      sweep_options.executable = own_executable(argv[0]);
      sweep_options.progress = !quiet;
      return slamsph::run_sweep(sweep_options);
    }
    if (*tune) {
      tune_options.case_file = tune_case;
      if (tune_options.output_directory.empty())
        tune_options.output_directory =
            "runs/tune_" + slamsph::load_case(tune_case, tune_options.overrides).name;
      tune_options.progress = !quiet;
      return tune_drop_command(tune_options);
    }
    if (*render) {
      if (render_window.size() == 4)
        render_options.window = std::array<double, 4>{render_window[0], render_window[1],
                                                      render_window[2], render_window[3]};
      if (render_range.size() == 2) render_options.range = {render_range[0], render_range[1]};
      try {
        for (const auto& path : slamsph::render_run(render_options))
          std::printf("%s\n", path.string().c_str());
      } catch (const std::runtime_error& error) {
        std::fprintf(stderr, "slamsph: error: %s\n", error.what());
        return exit_bad_input;
      }
      return 0;
    }
    if (*keys) {
      std::fputs(slamsph::case_keys_markdown().c_str(), stdout);
      return 0;
    }
  } catch (const slamsph::CheckpointError& error) {
    std::fprintf(stderr, "slamsph: error: %s\n", error.what());
    return exit_bad_input;
  } catch (const slamsph::CaseError& error) {
    std::fprintf(stderr, "slamsph: error: %s\n", error.what());
    return exit_bad_input;
  } catch (const slamsph::SimulationError& error) {
    std::fprintf(stderr, "slamsph: error: %s\n", error.what());
    return exit_simulation_failed;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "slamsph: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
