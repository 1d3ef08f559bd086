#include "slamsph/io/checkpoint_file.hpp"

#include "slamsph/core/files.hpp"

#include <fmt/format.h>

#include <cstring>
#include <optional>
#include <ostream>
#include <utility>

namespace slamsph {

namespace {
constexpr char magic[8] = {'S', 'L', 'A', 'M', 'S', 'P', 'H', 'C'};
} // namespace

std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t hash) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

void PayloadWriter::append(const char* data, std::size_t size) {
  size_ += size;
  if (!out_) return;
  checksum_ = fnv1a(data, size, checksum_);
  out_->write(data, static_cast<std::streamsize>(size));
}

std::string PayloadReader::get_string() {
  const auto size = get<std::uint64_t>();
  if (size > end_ - position_) throw CheckpointError("checkpoint is truncated");
  std::string text(bytes_.data() + position_, size);
  position_ += size;
  return text;
}

void PayloadReader::take(void* out, std::size_t size) {
  if (size > end_ - position_) throw CheckpointError("checkpoint is truncated");
  if (size == 0)
    return; // (an empty field, such as alpha without the viscosity switch: out may
            // be null, which memcpy may not be given even for 0 bytes)
  std::memcpy(out, bytes_.data() + position_, size);
  position_ += size;
}

void write_checkpoint_file(const std::filesystem::path& path, std::uint32_t format_version,
                           const std::function<void(PayloadWriter&)>& put_payload) {
  PayloadWriter counter;
  put_payload(counter);
  write_file_atomically(path, [&](std::ostream& out) {
    const std::uint32_t version = format_version;
    const std::uint64_t size = counter.size();
    out.write(magic, sizeof(magic));
    out.write(reinterpret_cast<const char*>(&version), sizeof(version));
    out.write(reinterpret_cast<const char*>(&size), sizeof(size));
    PayloadWriter payload(&out);
    put_payload(payload);
    if (payload.size() != size) throw std::logic_error("checkpoint payload changed its size");
    const std::uint64_t checksum = payload.checksum();
    out.write(reinterpret_cast<const char*>(&checksum), sizeof(checksum));
  });
}

PayloadReader read_checkpoint_file(const std::filesystem::path& path,
                                   std::uint32_t format_version) {
  std::optional<std::string> content = read_whole_file(path);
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
  if (version != format_version)
    throw CheckpointError(fmt::format("{}: checkpoint format version {} (this slamsph reads {})",
                                      path.string(), version, format_version));
  if (size != bytes.size() - header - sizeof(checksum))
    throw CheckpointError(fmt::format("{}: checkpoint is truncated", path.string()));
  std::memcpy(&checksum, bytes.data() + header + size, sizeof(checksum));
  if (checksum != fnv1a(bytes.data() + header, size))
    throw CheckpointError(
        fmt::format("{}: checkpoint checksum mismatch (file damaged)", path.string()));
  return PayloadReader(std::move(*content), header, header + size);
}

} // namespace slamsph
