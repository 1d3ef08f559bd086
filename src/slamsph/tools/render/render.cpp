#include "slamsph/tools/render/render.hpp"
#include "slamsph/tools/render/colormap.hpp"
#include "slamsph/tools/render/figure.hpp"
#include "slamsph/tools/render/font.hpp"
#include "slamsph/tools/render/png_image.hpp"
#include "slamsph/tools/render/vtp_reader.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

namespace slamsph {

namespace fs = std::filesystem;

namespace {

// ---- what to draw -------------------------------------------------------------------------

enum class Field { pressure, speed };

Field parse_field(const std::string& name) {
  if (name == "pressure") return Field::pressure;
  if (name == "speed") return Field::speed;
  throw RenderError(fmt::format("unknown field \"{}\": expected pressure or speed", name));
}

std::string bar_label(Field field) {
  return field == Field::pressure ? "p [kPa]" : "|v| [m/s]";
}

/// The particle's value in the colour bar's unit.
double field_value(Field field, const ParticleFrame& frame, std::size_t i) {
  if (field == Field::pressure) return frame.pressure[i] / 1000.0;
  return norm(frame.velocity[i]);
}

// ---- which time ---------------------------------------------------------------------------

/// Events of summary.json that carry a "time" [s].
const std::vector<std::string> known_events = {"touchdown", "peak_acceleration", "max_air_speed"};

struct Request {
  std::string label; // as given: "0.05" or an event name
  double time = 0.0; // [s]
  bool is_event = false;
};

std::optional<double> parse_time(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

nlohmann::json read_summary(const fs::path& path, const std::string& event) {
  std::ifstream in(path);
  if (!in)
    throw RenderError(
        fmt::format("{}: cannot open it (needed for the time of \"{}\")", path.string(), event));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw RenderError(fmt::format("{}: not valid JSON: {}", path.string(), error.what()));
  }
}

double event_time(const nlohmann::json& summary, const std::string& event, const fs::path& path) {
  if (!summary.contains(event))
    throw RenderError(
        fmt::format("{}: no \"{}\" entry (the case has no plate?)", path.string(), event));
  const nlohmann::json& entry = summary[event];
  if (entry.is_null())
    throw RenderError(
        fmt::format("{}: \"{}\" is null: the run never reached that event", path.string(), event));
  if (!entry.contains("time") || !entry["time"].is_number())
    throw RenderError(fmt::format("{}: expected a number at {}.time", path.string(), event));
  return entry["time"].get<double>();
}

std::vector<Request> resolve_requests(const RenderOptions& options) {
  if (options.at.empty())
    throw RenderError("nothing to render: give at least one time in s or event name");
  const fs::path summary_path = options.run_directory / "summary.json";
  std::optional<nlohmann::json> summary;
  std::vector<Request> requests;
  for (const std::string& at : options.at) {
    if (auto time = parse_time(at)) {
      requests.push_back({at, *time, false});
      continue;
    }
    if (std::find(known_events.begin(), known_events.end(), at) == known_events.end())
      throw RenderError(fmt::format("unknown event \"{}\": expected a time in s (e.g. 0.05) or "
                                    "one of touchdown, peak_acceleration, max_air_speed",
                                    at));
    if (!summary) summary = read_summary(summary_path, at);
    requests.push_back({at, event_time(*summary, at, summary_path), true});
  }
  return requests;
}

std::size_t nearest_frame(const std::vector<FrameListEntry>& frames, double time) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (std::abs(frames[i].time - time) < std::abs(frames[best].time - time)) best = i;
  return best;
}

double typical_frame_interval(const std::vector<FrameListEntry>& frames) {
  if (frames.size() < 2) return 0.0;
  return (frames.back().time - frames.front().time) / static_cast<double>(frames.size() - 1);
}

bool is_far(double frame_time, const Request& request) {
  return std::abs(frame_time - request.time) > nearest_frame_note_threshold;
}

void note_if_far(std::ostream* messages, const std::vector<FrameListEntry>& frames,
                 double frame_time, const Request& request) {
  if (!messages || !is_far(frame_time, request)) return;
  const double distance_ms = 1e3 * std::abs(frame_time - request.time);
  const char* side = frame_time > request.time ? "after" : "before";
  const std::string what = request.is_event
                               ? fmt::format("{} (t = {:.4f} s)", request.label, request.time)
                               : fmt::format("the requested t = {} s", request.label);
  *messages << fmt::format("slamsph render: nearest frame t = {:.4f} s, {:.1f} ms {} {}; frames "
                           "are about {:.1f} ms apart (output.snapshot_interval)\n",
                           frame_time, distance_ms, side, what,
                           1e3 * typical_frame_interval(frames));
}

// ---- particle spacing, window, colour range --------------------------------------------------

std::optional<double> resolved_dp(const fs::path& case_file) {
  if (!fs::exists(case_file)) return std::nullopt;
  try {
    const toml::table table = toml::parse_file(case_file.string());
    const std::optional<double> dp = table["resolution"]["dp"].value<double>();
    if (dp && *dp > 0.0 && std::isfinite(*dp)) return dp;
  } catch (const toml::parse_error&) {
  }
  return std::nullopt;
}

bool finite_position(const ParticleFrame& frame, std::size_t i) {
  return std::isfinite(frame.position[i][0]) && std::isfinite(frame.position[i][1]);
}

/// Median nearest-neighbour distance of a sample of fluid particles (all particles if there is
/// no fluid).
double estimated_spacing(const ParticleFrame& frame) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (finite_position(frame, i) && is_fluid_kind(frame.kind[i])) candidates.push_back(i);
  if (candidates.size() < 2)
    for (std::size_t i = 0; i < frame.size(); ++i)
      if (finite_position(frame, i)) candidates.push_back(i);
  if (candidates.size() < 2) return 0.01;
  constexpr std::size_t sample_size = 256;
  const std::size_t stride = std::max<std::size_t>(1, candidates.size() / sample_size);
  std::vector<double> nearest;
  for (std::size_t s = 0; s < candidates.size(); s += stride) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j : candidates) {
      const double d = norm(frame.position[j] - frame.position[candidates[s]]);
      if (j != candidates[s] && d > 0.0) best = std::min(best, d);
    }
    if (std::isfinite(best)) nearest.push_back(best);
  }
  if (nearest.empty()) return 0.01;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

double particle_spacing(const fs::path& run_directory, const ParticleFrame& frame) {
  if (auto dp = resolved_dp(run_directory / "case.resolved.toml")) return *dp;
  return estimated_spacing(frame);
}

PlotWindow bounding_box(const ParticleFrame& frame, double padding) {
  PlotWindow box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!finite_position(frame, i)) continue;
    box.x0 = std::min(box.x0, frame.position[i][0]);
    box.x1 = std::max(box.x1, frame.position[i][0]);
    box.y0 = std::min(box.y0, frame.position[i][1]);
    box.y1 = std::max(box.y1, frame.position[i][1]);
  }
  return {box.x0 - padding, box.x1 + padding, box.y0 - padding, box.y1 + padding};
}

std::size_t count_inside(const ParticleFrame& frame, const PlotWindow& window) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (window.contains(frame.position[i][0], frame.position[i][1])) ++count;
  return count;
}

PlotWindow choose_window(const RenderOptions& options, const ParticleFrame& frame, double dp,
                         const fs::path& frame_file) {
  const PlotWindow window = options.window ? PlotWindow{(*options.window)[0], (*options.window)[1],
                                                        (*options.window)[2], (*options.window)[3]}
                                           : bounding_box(frame, 0.5 * dp);
  if (!(window.width() > 0.0) || !(window.height() > 0.0) || !std::isfinite(window.width()) ||
      !std::isfinite(window.height()))
    throw RenderError(fmt::format("window x0,x1,y0,y1 = {},{},{},{} m is empty: expected "
                                  "x0 < x1 and y0 < y1",
                                  window.x0, window.x1, window.y0, window.y1));
  if (count_inside(frame, window) == 0) {
    const PlotWindow all = bounding_box(frame, 0.0);
    throw RenderError(fmt::format("{}: no particle inside the window x0,x1,y0,y1 = {},{},{},{} m "
                                  "(the particles span x {} .. {}, y {} .. {} m)",
                                  frame_file.string(), window.x0, window.x1, window.y0, window.y1,
                                  all.x0, all.x1, all.y0, all.y1));
  }
  return window;
}

double percentile(std::vector<double> values, double fraction) {
  const std::size_t index =
      static_cast<std::size_t>(std::lround(fraction * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + index, values.end());
  return values[index];
}

/// The bar's range: the option, or the 1st..99th percentile of the fluid in the window; never
/// empty.
std::pair<double, double> colour_range(const RenderOptions& options, Field field,
                                       const ParticleFrame& frame, const PlotWindow& window) {
  if (options.range) {
    if (!(options.range->second > options.range->first))
      throw RenderError(fmt::format("colour range {},{} is empty: expected low < high",
                                    options.range->first, options.range->second));
    return *options.range;
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const double value = field_value(field, frame, i);
    if (is_fluid_kind(frame.kind[i]) && std::isfinite(value) &&
        window.contains(frame.position[i][0], frame.position[i][1]))
      values.push_back(value);
  }
  if (values.empty()) return {0.0, 1.0};
  double low = percentile(values, 0.01), high = percentile(values, 0.99);
  if (!(high - low > 1e-12 * std::max(1.0, std::abs(low)))) {
    low -= 0.5 * std::max(1.0, std::abs(low));
    high = low + std::max(1.0, std::abs(low));
  }
  return {low, high};
}

// ---- drawing -------------------------------------------------------------------------------

constexpr Rgb tank_grey{170, 170, 170};
constexpr Rgb body_grey{100, 100, 100};
constexpr Rgb missing_value_colour{255, 0, 255}; // a non-finite field value stands out

Rgb particle_colour(Field field, const ParticleFrame& frame, std::size_t i,
                    const std::pair<double, double>& range) {
  if (frame.kind[i] == kind_tank) return tank_grey;
  if (!is_fluid_kind(frame.kind[i])) return body_grey;
  const double value = field_value(field, frame, i);
  if (!std::isfinite(value)) return missing_value_colour;
  return viridis((value - range.first) / (range.second - range.first));
}

/// Air first, then water, then the solids on top.
int drawing_layer(std::int32_t kind) {
  return kind == kind_air ? 0 : kind == kind_water ? 1 : 2;
}

void draw_particles(RgbImage& image, const FigureLayout& layout, const ParticleFrame& frame,
                    Field field, const std::pair<double, double>& range, double dp) {
  const double radius = std::max(0.5, 0.5 * dp * layout.pixels_per_metre());
  for (int layer = 0; layer < 3; ++layer)
    for (std::size_t i = 0; i < frame.size(); ++i) {
      if (drawing_layer(frame.kind[i]) != layer || !finite_position(frame, i)) continue;
      image.fill_disc(layout.pixel_x(frame.position[i][0]), layout.pixel_y(frame.position[i][1]),
                      radius, particle_colour(field, frame, i, range));
    }
}

/// One fluid particle per cell of a regular grid `spacing` pixels wide: the one nearest the
/// cell's centre.
std::vector<std::size_t> arrow_subsample(const FigureLayout& layout, const ParticleFrame& frame,
                                         double spacing) {
  std::map<std::pair<int, int>, std::pair<double, std::size_t>> best_in_cell;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (!is_fluid_kind(frame.kind[i]) ||
        !layout.window.contains(frame.position[i][0], frame.position[i][1]) ||
        !std::isfinite(norm(frame.velocity[i])))
      continue;
    const double u = (layout.pixel_x(frame.position[i][0]) - layout.plot_left) / spacing;
    const double v = (layout.pixel_y(frame.position[i][1]) - layout.plot_top) / spacing;
    const std::pair<int, int> cell{static_cast<int>(u), static_cast<int>(v)};
    const double offset = std::hypot(u - cell.first - 0.5, v - cell.second - 0.5);
    auto [entry, inserted] = best_in_cell.try_emplace(cell, offset, i);
    if (!inserted && offset < entry->second.first) entry->second = {offset, i};
  }
  std::vector<std::size_t> chosen;
  for (const auto& [cell, entry] : best_in_cell)
    chosen.push_back(entry.second);
  return chosen;
}

void draw_arrow_legend(RgbImage& image, const FigureLayout& layout, double length_px,
                       double speed) {
  const int s = layout.font_scale;
  const double y = layout.plot_bottom() + 20.0 * s;
  const double x = layout.bar_left;
  draw_arrow(image, x, y, x + length_px, y, s);
  draw_text(image, static_cast<int>(x + length_px) + 3 * s, static_cast<int>(y) - 3 * s,
            fmt::format("{:.3g} m/s", speed), black, s);
}

/// Arrows are scaled so that the 95th percentile of the subsample's speeds is 0.9 grid cells
/// long (a few fast outliers do not shrink the rest), and capped at two cells.
void draw_velocity_arrows(RgbImage& image, const FigureLayout& layout, const ParticleFrame& frame) {
  const double spacing = std::max(12.0, layout.plot_width / 40.0);
  const std::vector<std::size_t> chosen = arrow_subsample(layout, frame, spacing);
  if (chosen.empty()) return;
  std::vector<double> speeds;
  for (std::size_t i : chosen)
    speeds.push_back(norm(frame.velocity[i]));
  const double reference_speed = percentile(speeds, 0.95);
  if (!(reference_speed > 0.0)) return;
  const double reference_length = 0.9 * spacing;
  const double longest = 2.0 * spacing;
  const double shortest = 2.0 * layout.font_scale; // shorter arrows would be only their halo
  for (std::size_t i : chosen) {
    const double length =
        std::min(longest, reference_length * norm(frame.velocity[i]) / reference_speed);
    if (length < shortest) continue;
    const Vec2 direction = (1.0 / norm(frame.velocity[i])) * frame.velocity[i];
    const double x = layout.pixel_x(frame.position[i][0]);
    const double y = layout.pixel_y(frame.position[i][1]);
    draw_arrow(image, x, y, x + length * direction[0], y - length * direction[1],
               layout.font_scale);
  }
  clear_margins(image, layout);
  draw_arrow_legend(image, layout, reference_length, reference_speed);
}

std::string title_text(Field field, const Request& request, double frame_time) {
  const std::string name = field == Field::pressure ? "pressure" : "speed";
  const std::string time = fmt::format("{}, t = {:.4f} s", name, frame_time);
  if (request.is_event && is_far(frame_time, request))
    return fmt::format("{} ({} at {:.4f} s)", time, request.label, request.time);
  if (request.is_event) return fmt::format("{} ({})", time, request.label);
  if (is_far(frame_time, request)) return fmt::format("{} (requested {} s)", time, request.label);
  return time;
}

// ---- where it goes -------------------------------------------------------------------------

std::string file_name_part(const std::string& text) {
  std::string safe = text;
  for (char& c : safe)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return safe;
}

fs::path output_path(const RenderOptions& options, const Request& request) {
  const std::string name = fmt::format("{}_{}.png", options.field, file_name_part(request.label));
  if (options.output.empty()) return options.run_directory / "images" / name;
  if (options.output.extension() == ".png" && !fs::is_directory(options.output)) {
    if (options.at.size() != 1)
      throw RenderError(fmt::format("output {} names one file but {} times were requested: give "
                                    "a folder",
                                    options.output.string(), options.at.size()));
    return options.output;
  }
  return options.output / name;
}

void write_image(const fs::path& path, const RgbImage& image) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  write_png(path, image);
}

// ---- one image -----------------------------------------------------------------------------

fs::path render_request(const RenderOptions& options, Field field, const Request& request,
                        const std::vector<FrameListEntry>& frames) {
  const FrameListEntry& entry = frames[nearest_frame(frames, request.time)];
  note_if_far(options.messages, frames, entry.time, request);
  const ParticleFrame frame = read_particles_vtp(entry.file);
  const double dp = particle_spacing(options.run_directory, frame);
  const PlotWindow window = choose_window(options, frame, dp, entry.file);
  FigureLayout layout;
  try {
    layout = figure_layout(window, options.width);
  } catch (const std::invalid_argument& error) {
    throw RenderError(error.what());
  }
  const auto range = colour_range(options, field, frame, window);
  RgbImage image(layout.image_width, layout.image_height);
  draw_particles(image, layout, frame, field, range, dp);
  clear_margins(image, layout);
  if (options.arrows) draw_velocity_arrows(image, layout, frame);
  draw_axes(image, layout);
  draw_colour_bar(image, layout, {range.first, range.second, bar_label(field)});
  draw_title(image, layout, title_text(field, request, entry.time));
  const fs::path path = output_path(options, request);
  write_image(path, image);
  return path;
}

std::vector<FrameListEntry> read_frame_list(const fs::path& run_directory) {
  if (!fs::is_directory(run_directory))
    throw RenderError(
        fmt::format("{}: no such run folder (expected the output folder of slamsph run)",
                    run_directory.string()));
  const fs::path pvd = run_directory / "particles.pvd";
  if (!fs::exists(pvd))
    throw RenderError(fmt::format("{}: not found (expected the frame list a run writes with "
                                  "output.snapshot_interval > 0)",
                                  pvd.string()));
  return read_pvd(pvd);
}

} // namespace

std::vector<fs::path> render_run(const RenderOptions& options) {
  const Field field = parse_field(options.field);
  const std::vector<FrameListEntry> frames = read_frame_list(options.run_directory);
  const std::vector<Request> requests = resolve_requests(options);
  std::vector<fs::path> written;
  for (const Request& request : requests)
    written.push_back(render_request(options, field, request, frames));
  return written;
}

} // namespace slamsph
