#include "slamsph/io/checkpoint.hpp"

#include "slamsph/core/files.hpp"

#include <fmt/format.h>

#include <cstring>
#include <ostream>
#include <stdexcept>
#include <type_traits>

namespace slamsph {

namespace {

constexpr char magic[8] = {'S', 'L', 'A', 'M', 'S', 'P', 'H', 'C'};

// FNV-1a, 64 bit, continued from `hash` (a whole buffer: from fnv1a_basis)
constexpr std::uint64_t fnv1a_basis = 1469598103934665603ull;
std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t hash = fnv1a_basis) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

// Where the payload's bytes go: nowhere, only counted (the header gives the payload's size
// before it), or to the file, with their checksum. The payload is never held in memory: a
// copy of it would be as large as the particles themselves.
class Writer {
public:
  explicit Writer(std::ostream* out = nullptr) : out_(out) {}
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(values.size());
    append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put(const std::string& text) {
    put<std::uint64_t>(text.size());
    append(text.data(), text.size());
  }
  void put(const EventTracker::Peak& peak) {
    put(peak.value);
    put(peak.time);
    put<std::uint8_t>(peak.seen);
  }
  std::uint64_t size() const { return size_; }
  std::uint64_t checksum() const { return checksum_; }

private:
  void append(const char* data, std::size_t size) {
    size_ += size;
    if (!out_) return;
    checksum_ = fnv1a(data, size, checksum_);
    out_->write(data, static_cast<std::streamsize>(size));
  }
  std::ostream* out_;
  std::uint64_t size_ = 0;
  std::uint64_t checksum_ = fnv1a_basis;
};

class Reader {
public:
  Reader(const std::string& bytes, std::size_t begin, std::size_t end)
      : bytes_(bytes), position_(begin), end_(end) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    take(&value, sizeof(T));
    return value;
  }
  template <class T>
  void get(std::vector<T>& values) {
    const auto count = get<std::uint64_t>();
    if (count > (end_ - position_) / sizeof(T)) throw CheckpointError("checkpoint is truncated");
    values.resize(count);
    take(values.data(), count * sizeof(T));
  }
  std::string get_string() {
    const auto size = get<std::uint64_t>();
    if (size > end_ - position_) throw CheckpointError("checkpoint is truncated");
    std::string text(bytes_.data() + position_, size);
    position_ += size;
    return text;
  }
  EventTracker::Peak get_peak() {
    EventTracker::Peak peak;
    peak.value = get<double>();
    peak.time = get<double>();
    peak.seen = get<std::uint8_t>() != 0;
    return peak;
  }
  bool at_end() const { return position_ == end_; }

private:
  void take(void* out, std::size_t size) {
    if (size > end_ - position_) throw CheckpointError("checkpoint is truncated");
    if (size == 0)
      return; // (an empty field, such as alpha without the viscosity switch: out may
              // be null, which memcpy may not be given even for 0 bytes)
    std::memcpy(out, bytes_.data() + position_, size);
    position_ += size;
  }
  const std::string& bytes_;
  std::size_t position_;
  std::size_t end_;
};

template <class Io, class Particles>
void fluid_fields(Io& io, Particles& f) {
  io(f.position), io(f.velocity), io(f.velocity_predicted), io(f.acceleration), io(f.density),
      io(f.density_mid), io(f.density_rate), io(f.pressure), io(f.alpha), io(f.phase), io(f.id);
}

template <class Io, class Particles>
void solid_fields(Io& io, Particles& s) {
  io(s.position), io(s.body_offset), io(s.force), io(s.body), io(s.id), io(s.mass_of_body),
      io(s.density_of_body), io(s.velocity_of_body);
}

} // namespace

std::uint64_t case_fingerprint(const Case& c) {
  Case physics = c;
  physics.output_directory.clear();
  const std::string text = resolved_case_toml(physics);
  return fnv1a(text.data(), text.size());
}

void write_checkpoint(const std::filesystem::path& path, std::uint64_t fingerprint,
                      const Solver<2>& solver, const RunProgress& progress,
                      const EventTracker& events) {
  const auto put_payload = [&](Writer& w) {
    w.put(fingerprint);
    const SolverClock clock = solver.clock();
    w.put(clock.time), w.put(clock.step_count), w.put(clock.last_time_step),
        w.put(clock.initial_time_step), w.put(clock.boundary_work);
    const Scene<2>& scene = solver.scene();
    auto put = [&](const auto& field) { w.put(field); };
    fluid_fields(put, scene.fluid);
    solid_fields(put, scene.solids);
    w.put<std::uint64_t>(scene.bodies.size());
    for (const auto& b : scene.bodies) {
      w.put(b.name), w.put(b.mass), w.put(b.position), w.put(b.velocity),
          w.put(b.velocity_predicted), w.put(b.acceleration), w.put(b.fluid_force),
          w.put(b.free_axes), w.put<std::uint8_t>(b.held), w.put(b.local_lower),
          w.put(b.local_upper), w.put(b.column_spacing);
    }
    w.put(progress.rows_written), w.put(progress.frames_written),
        w.put(progress.checkpoints_written), w.put<std::uint8_t>(progress.release_recorded),
        w.put(progress.release_state_json);
    w.put<std::uint64_t>(progress.frames.size());
    for (const auto& [time, file] : progress.frames)
      w.put(time), w.put(file);
    w.put(progress.timeseries_bytes), w.put(progress.wall_seconds), w.put(progress.closest_solid);
    w.put(events.touchdown_speed), w.put(events.touchdown_gap), w.put(events.peak_acceleration);
    w.put<std::uint64_t>(events.peak_pressure.size());
    for (const auto& peak : events.peak_pressure)
      w.put(peak);
    w.put<std::uint64_t>(events.peak_pressure_bottom.size());
    for (const auto& peak : events.peak_pressure_bottom)
      w.put(peak);
    w.put(events.max_air_speed), w.put<std::uint64_t>(events.max_penetrations);
    w.put(events.touchdown_max_air_speed), w.put(events.touchdown_max_air_location);
    w.put<std::uint8_t>(events.onset_seen ? 1 : 0);
    w.put(events.onset_time), w.put(events.onset_gap), w.put(events.onset_speed);
  };

  // magic, format version, payload size, payload, checksum of the payload
  Writer counter;
  put_payload(counter);
  write_file_atomically(path, [&](std::ostream& out) {
    const std::uint32_t version = checkpoint_format_version;
    const std::uint64_t size = counter.size();
    out.write(magic, sizeof(magic));
    out.write(reinterpret_cast<const char*>(&version), sizeof(version));
    out.write(reinterpret_cast<const char*>(&size), sizeof(size));
    Writer payload(&out);
    put_payload(payload);
    if (payload.size() != size) throw std::logic_error("checkpoint payload changed its size");
    const std::uint64_t checksum = payload.checksum();
    out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  });
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const std::optional<std::string> content = read_whole_file(path);
  if (!content)
    throw CheckpointError(fmt::format("{}: no checkpoint to resume from", path.string()));
  const std::string& bytes = *content;
  const std::size_t header = sizeof(magic) + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (bytes.size() < header + sizeof(std::uint64_t) ||
      std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
    throw CheckpointError(fmt::format("{}: not a slamsph checkpoint", path.string()));
  std::uint32_t version;
  std::uint64_t size, checksum;
  std::memcpy(&version, bytes.data() + sizeof(magic), sizeof(version));
  std::memcpy(&size, bytes.data() + sizeof(magic) + sizeof(version), sizeof(size));
  if (version != checkpoint_format_version)
    throw CheckpointError(fmt::format("{}: checkpoint format version {} (this slamsph reads {})",
                                      path.string(), version, checkpoint_format_version));
  if (size != bytes.size() - header - sizeof(checksum))
    throw CheckpointError(fmt::format("{}: checkpoint is truncated", path.string()));
  std::memcpy(&checksum, bytes.data() + header + size, sizeof(checksum));
  if (checksum != fnv1a(bytes.data() + header, size))
    throw CheckpointError(
        fmt::format("{}: checkpoint checksum mismatch (file damaged)", path.string()));

  Reader r(bytes, header, header + size);
  Checkpoint c;
  c.case_fingerprint = r.get<std::uint64_t>();
  c.clock.time = r.get<double>();
  c.clock.step_count = r.get<std::uint64_t>();
  c.clock.last_time_step = r.get<double>();
  c.clock.initial_time_step = r.get<double>();
  c.clock.boundary_work = r.get<double>();
  auto get = [&](auto& field) { r.get(field); };
  fluid_fields(get, c.fluid);
  solid_fields(get, c.solids);
  const auto body_count = r.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < body_count; ++i) {
    RigidBody<2> b;
    b.name = r.get_string();
    b.mass = r.get<double>();
    b.position = r.get<Vec2>();
    b.velocity = r.get<Vec2>();
    b.velocity_predicted = r.get<Vec2>();
    b.acceleration = r.get<Vec2>();
    b.fluid_force = r.get<Vec2>();
    b.free_axes = r.get<Vec2>();
    b.held = r.get<std::uint8_t>() != 0;
    b.local_lower = r.get<Vec2>();
    b.local_upper = r.get<Vec2>();
    b.column_spacing = r.get<double>();
    c.bodies.push_back(b);
  }
  c.progress.rows_written = r.get<std::uint64_t>();
  c.progress.frames_written = r.get<std::uint64_t>();
  c.progress.checkpoints_written = r.get<std::uint64_t>();
  c.progress.release_recorded = r.get<std::uint8_t>() != 0;
  c.progress.release_state_json = r.get_string();
  const auto frame_count = r.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < frame_count; ++i) {
    const double time = r.get<double>();
    c.progress.frames.emplace_back(time, r.get_string());
  }
  c.progress.timeseries_bytes = r.get<std::uint64_t>();
  c.progress.wall_seconds = r.get<double>();
  c.progress.closest_solid = r.get<double>();
  c.events.touchdown_speed = r.get_peak();
  c.events.touchdown_gap = r.get<double>();
  c.events.peak_acceleration = r.get_peak();
  c.events.peak_pressure.resize(r.get<std::uint64_t>());
  for (auto& peak : c.events.peak_pressure)
    peak = r.get_peak();
  c.events.peak_pressure_bottom.resize(r.get<std::uint64_t>());
  for (auto& peak : c.events.peak_pressure_bottom)
    peak = r.get_peak();
  c.events.max_air_speed = r.get_peak();
  c.events.max_penetrations = r.get<std::uint64_t>();
  c.events.touchdown_max_air_speed = r.get<double>();
  c.events.touchdown_max_air_location = r.get<Vec2>();
  c.events.onset_seen = r.get<std::uint8_t>() != 0;
  c.events.onset_time = r.get<double>();
  c.events.onset_gap = r.get<double>();
  c.events.onset_speed = r.get<double>();
  if (!r.at_end())
    throw CheckpointError(fmt::format("{}: checkpoint has trailing data", path.string()));
  return c;
}

} // namespace slamsph
