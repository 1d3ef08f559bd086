// The slamsph command line: run, check, keys.
#include "slamsph/case/case.hpp"
#include "slamsph/io/checkpoint.hpp"
#include "slamsph/solver/run.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace {

constexpr int exit_bad_input = 2;
constexpr int exit_simulation_failed = 3;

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
      std::fputs(slamsph::describe_case(c).c_str(), stdout);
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
  } catch (const std::exception& error) {
    std::fprintf(stderr, "slamsph: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
