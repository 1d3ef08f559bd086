// VTK XML PolyData (.vtp, appended raw binary) of all particles, and the .pvd collection that
// gives ParaView the physical time of each frame. Both are written atomically.
#pragma once

#include "slamsph/scene/scene.hpp"

#include <filesystem>
#include <utility>
#include <vector>

namespace slamsph {

/// Particle kinds in the `kind` array: 0 water, 1 air, 2 tank, 3 + body index for bodies.
void write_particles_vtp(const std::filesystem::path& path, const Scene<2>& scene);

class PvdCollection {
public:
  explicit PvdCollection(std::filesystem::path path) : path_(std::move(path)) {}
  /// Adds a frame (file relative to the .pvd's folder) and rewrites the .pvd.
  void add(double time, const std::string& relative_file);
  /// Replaces the frame list (resume) and rewrites the .pvd.
  void reset(std::vector<std::pair<double, std::string>> frames);
  const std::vector<std::pair<double, std::string>>& frames() const { return frames_; }

private:
  void write() const;
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> frames_;
};

} // namespace slamsph
