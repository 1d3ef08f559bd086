#include "slamsph/tools/render/vtp_reader.hpp"

#include "slamsph/core/files.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace slamsph {

namespace {

static_assert(std::endian::native == std::endian::little,
              "the frame reader copies little-endian binary blocks directly");

std::string read_frame_file(const std::filesystem::path& path) {
  std::optional<std::string> content = read_whole_file(path);
  if (!content) throw FrameReadError(fmt::format("{}: cannot open the file", path.string()));
  return std::move(*content);
}

/// The text of the XML element that starts at `start` ('<' up to and including '>').
std::string_view element_at(std::string_view text, std::size_t start) {
  const std::size_t end = text.find('>', start);
  return text.substr(start, end == std::string_view::npos ? text.size() - start : end - start + 1);
}

std::optional<std::string_view> find_attribute(std::string_view element, std::string_view name) {
  const std::string key = fmt::format(" {}=\"", name);
  const std::size_t start = element.find(key);
  if (start == std::string_view::npos) return std::nullopt;
  const std::size_t value_start = start + key.size();
  const std::size_t value_end = element.find('"', value_start);
  if (value_end == std::string_view::npos) return std::nullopt;
  return element.substr(value_start, value_end - value_start);
}

std::string_view attribute(std::string_view element, std::string_view name,
                           const std::filesystem::path& path) {
  if (auto value = find_attribute(element, name)) return *value;
  throw FrameReadError(
      fmt::format("{}: expected attribute {}=\"...\" in {}", path.string(), name, element));
}

template <class Number>
Number parse_number(std::string_view text, std::string_view what,
                    const std::filesystem::path& path) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size())
    throw FrameReadError(
        fmt::format("{}: {} = \"{}\" is not a valid number", path.string(), what, text));
  return value;
}

void expect_attribute(std::string_view element, std::string_view name, std::string_view expected,
                      const std::filesystem::path& path) {
  const std::string_view value = attribute(element, name, path);
  if (value != expected)
    throw FrameReadError(fmt::format("{}: {}=\"{}\", expected \"{}\" (a slamsph frame)",
                                     path.string(), name, value, expected));
}

struct ArrayInfo {
  std::string type;
  int components = 0;
  std::uint64_t offset = 0;
};

struct VtpLayout {
  std::size_t points = 0;
  std::map<std::string, ArrayInfo, std::less<>> arrays;
  std::size_t data_start = 0; // first byte after the '_' that opens the appended data
};

std::size_t find_or_throw(std::string_view text, std::string_view what, std::size_t from,
                          const std::filesystem::path& path) {
  const std::size_t at = text.find(what, from);
  if (at == std::string_view::npos)
    throw FrameReadError(
        fmt::format("{}: expected {} (truncated or not a VTK PolyData file)", path.string(), what));
  return at;
}

std::map<std::string, ArrayInfo, std::less<>> parse_data_arrays(std::string_view header,
                                                                const std::filesystem::path& path) {
  std::map<std::string, ArrayInfo, std::less<>> arrays;
  for (std::size_t at = header.find("<DataArray"); at != std::string_view::npos;
       at = header.find("<DataArray", at + 1)) {
    const std::string_view element = element_at(header, at);
    expect_attribute(element, "format", "appended", path);
    ArrayInfo info;
    info.type = attribute(element, "type", path);
    info.components = parse_number<int>(attribute(element, "NumberOfComponents", path),
                                        "NumberOfComponents", path);
    info.offset = parse_number<std::uint64_t>(attribute(element, "offset", path), "offset", path);
    arrays[std::string(attribute(element, "Name", path))] = info;
  }
  return arrays;
}

VtpLayout parse_layout(std::string_view text, const std::filesystem::path& path) {
  const std::string_view file_element = element_at(text, find_or_throw(text, "<VTKFile", 0, path));
  expect_attribute(file_element, "type", "PolyData", path);
  expect_attribute(file_element, "byte_order", "LittleEndian", path);
  expect_attribute(file_element, "header_type", "UInt64", path);
  const std::size_t appended = find_or_throw(text, "<AppendedData encoding=\"raw\">", 0, path);
  const std::size_t underscore = find_or_throw(text, "_", appended, path);
  const std::string_view header = text.substr(0, appended);
  VtpLayout layout;
  const std::string_view piece = element_at(header, find_or_throw(header, "<Piece", 0, path));
  layout.points =
      parse_number<std::size_t>(attribute(piece, "NumberOfPoints", path), "NumberOfPoints", path);
  if (layout.points > text.size())
    throw FrameReadError(fmt::format("{}: NumberOfPoints = {} cannot fit in a file of {} bytes",
                                     path.string(), layout.points, text.size()));
  layout.arrays = parse_data_arrays(header, path);
  layout.data_start = underscore + 1;
  return layout;
}

template <class T>
std::vector<T> read_array(std::string_view text, const VtpLayout& layout, std::string_view name,
                          std::string_view type, int components,
                          const std::filesystem::path& path) {
  const auto found = layout.arrays.find(name);
  if (found == layout.arrays.end())
    throw FrameReadError(fmt::format("{}: expected a DataArray Name=\"{}\"", path.string(), name));
  const ArrayInfo& info = found->second;
  if (info.type != type || info.components != components)
    throw FrameReadError(fmt::format("{}: DataArray \"{}\" is {} x {}, expected {} x {}",
                                     path.string(), name, info.type, info.components, type,
                                     components));
  const std::uint64_t count = static_cast<std::uint64_t>(layout.points) * components;
  const std::uint64_t start = layout.data_start + info.offset;
  std::uint64_t bytes = 0;
  if (info.offset > text.size() || start + sizeof(bytes) > text.size())
    throw FrameReadError(fmt::format("{}: DataArray \"{}\" lies past the end of the file "
                                     "(truncated)",
                                     path.string(), name));
  std::memcpy(&bytes, text.data() + start, sizeof(bytes));
  if (bytes != count * sizeof(T))
    throw FrameReadError(fmt::format("{}: DataArray \"{}\" holds {} bytes, expected {} "
                                     "({} points x {} x {} bytes)",
                                     path.string(), name, bytes, count * sizeof(T), layout.points,
                                     components, sizeof(T)));
  if (start + sizeof(bytes) + bytes > text.size())
    throw FrameReadError(fmt::format("{}: DataArray \"{}\" is cut short by the end of the file "
                                     "(truncated)",
                                     path.string(), name));
  std::vector<T> values(count);
  std::memcpy(values.data(), text.data() + start + sizeof(bytes), bytes);
  return values;
}

/// x, y of each point of a three-component array.
std::vector<Vec2> planar(const std::vector<double>& xyz) {
  std::vector<Vec2> result(xyz.size() / 3);
  for (std::size_t i = 0; i < result.size(); ++i)
    result[i] = {{xyz[3 * i], xyz[3 * i + 1]}};
  return result;
}

} // namespace

ParticleFrame read_particles_vtp(const std::filesystem::path& path) {
  const std::string text = read_frame_file(path);
  const VtpLayout layout = parse_layout(text, path);
  ParticleFrame frame;
  frame.position = planar(read_array<double>(text, layout, "Points", "Float64", 3, path));
  frame.velocity = planar(read_array<double>(text, layout, "velocity", "Float64", 3, path));
  frame.pressure = read_array<double>(text, layout, "pressure", "Float64", 1, path);
  frame.density = read_array<double>(text, layout, "density", "Float64", 1, path);
  frame.kind = read_array<std::int32_t>(text, layout, "kind", "Int32", 1, path);
  frame.id = read_array<std::int64_t>(text, layout, "id", "Int64", 1, path);
  return frame;
}

std::vector<FrameListEntry> read_pvd(const std::filesystem::path& path) {
  const std::string text = read_frame_file(path);
  std::vector<FrameListEntry> frames;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::string_view element = element_at(text, at);
    FrameListEntry entry;
    entry.time = parse_number<double>(attribute(element, "timestep", path), "timestep", path);
    entry.file = path.parent_path() / std::string(attribute(element, "file", path));
    frames.push_back(std::move(entry));
  }
  if (frames.empty())
    throw FrameReadError(
        fmt::format("{}: expected at least one <DataSet .../> frame", path.string()));
  return frames;
}

} // namespace slamsph
