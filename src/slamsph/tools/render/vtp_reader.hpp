// Reads back the particle frames a run writes (src/slamsph/io/vtk.cpp): .vtp PolyData with
// appended raw little-endian binary and UInt64 block headers, and the .pvd list of frame times.
#pragma once

#include "slamsph/core/vec.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace slamsph {

/// Values of the `kind` array (io/vtk.hpp): 0 water, 1 air, 2 tank, 3 + body index for bodies.
inline constexpr std::int32_t kind_water = 0;
inline constexpr std::int32_t kind_air = 1;
inline constexpr std::int32_t kind_tank = 2;

inline bool is_fluid_kind(std::int32_t kind) {
  return kind == kind_water || kind == kind_air;
}

/// One frame: every particle, fluids first then solids, in the order of the file.
struct ParticleFrame {
  std::vector<Vec2> position;   // [m] (the file's z is dropped)
  std::vector<Vec2> velocity;   // [m/s]
  std::vector<double> pressure; // [Pa], 0 for solids
  std::vector<double> density;  // [kg/m^3]
  std::vector<std::int32_t> kind;
  std::vector<std::int64_t> id;

  std::size_t size() const { return position.size(); }
};

/// A frame file that is missing, truncated, damaged or not in the expected layout.
class FrameReadError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Reads a .vtp frame. Throws FrameReadError naming the file and what was expected.
ParticleFrame read_particles_vtp(const std::filesystem::path& path);

struct FrameListEntry {
  double time = 0.0;          // physical time [s]
  std::filesystem::path file; // resolved against the .pvd's folder
};

/// Reads the frame list of a .pvd collection, in file order. Throws FrameReadError.
std::vector<FrameListEntry> read_pvd(const std::filesystem::path& path);

} // namespace slamsph
