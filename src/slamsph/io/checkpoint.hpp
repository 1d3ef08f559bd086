// Checkpoints: the complete state of a run (every particle field in full precision, bodies, the
// solver clock and the Verlet mid-step rates, output counters and event peaks), written atomically
// with a format version and a checksum, so that a resumed run continues bit for bit.
#pragma once

#include "slamsph/case/case.hpp"
#include "slamsph/observe/observers.hpp"
#include "slamsph/solver/solver.hpp"

#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace slamsph {

class CheckpointError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t checkpoint_format_version = 6; // 6: solids per body

/// Run-loop state that a resumed run needs to continue its output exactly.
struct RunProgress {
  std::uint64_t rows_written = 0;
  std::uint64_t frames_written = 0;
  std::uint64_t checkpoints_written = 0;
  bool release_recorded = false;
  std::string release_state_json = "null";
  std::vector<std::pair<double, std::string>> frames; // the .pvd entries
  std::uint64_t timeseries_bytes = 0;                 // length of timeseries.csv at the checkpoint
  double wall_seconds = 0.0;                          // run time before this process
  double closest_solid = std::numeric_limits<double>::infinity(); // min since the last row [m]
};

struct Checkpoint {
  std::uint64_t case_fingerprint = 0;
  SolverClock clock;
  FluidParticles<2> fluid;
  SolidParticles<2> solids;
  std::vector<RigidBody<2>> bodies;
  RunProgress progress;
  EventTracker events;
};

/// Identifies the physics of a case: the resolved case text without the output folder.
std::uint64_t case_fingerprint(const Case& c);

void write_checkpoint(const std::filesystem::path& path, std::uint64_t fingerprint,
                      const Solver<2>& solver, const RunProgress& progress,
                      const EventTracker& events);

/// Reads and verifies (magic, version, size, checksum) a checkpoint; throws CheckpointError.
Checkpoint read_checkpoint(const std::filesystem::path& path);

} // namespace slamsph
