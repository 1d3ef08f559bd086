// Field images of a run, drawn by slamsph itself (PNG, no X server, no Python): the particles of
// the frame nearest a time or an event, coloured by pressure or speed, with axes in metres, a
// colour bar, a title and optional velocity arrows.
#pragma once

#include <array>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace slamsph {

struct RenderOptions {
  std::filesystem::path run_directory;
  std::string field = "pressure"; // "pressure" [kPa] | "speed" [m/s]
  /// Each a time in s ("0.05") or an event of summary.json: "touchdown", "peak_acceleration",
  /// "max_air_speed".
  std::vector<std::string> at;
  std::optional<std::array<double, 4>> window; // x0, x1, y0, y1 [m]; default: all particles
  bool arrows = false; // velocity arrows of the fluid on a coarse regular subsample
  int width = 1200;    // image width [px]; the height follows the window's aspect ratio
  std::optional<std::pair<double, double>> range; // colour range in the bar's unit (kPa, m/s);
                                                  // default: 1st..99th percentile of the fluid
                                                  // in the window
  /// A .png file (one `at` only) or a folder; default RUN_DIR/images/<field>_<at>.png.
  std::filesystem::path output;
  /// Where notes go (the nearest frame is far from the requested time); nullptr: nowhere.
  std::ostream* messages = &std::cerr;
};

/// Bad options or a run folder that cannot be rendered; the message names the file or option
/// and what was expected. (A damaged frame throws FrameReadError, also a std::runtime_error.)
class RenderError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Renders one PNG per `at` entry from the frame nearest that time; returns the written paths.
std::vector<std::filesystem::path> render_run(const RenderOptions& options);

/// The frame times are at most this far from a request before a note says so [s].
inline constexpr double nearest_frame_note_threshold = 1e-4;

} // namespace slamsph
