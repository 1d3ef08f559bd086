#include "slamsph/core/files.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace slamsph {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", temporary.string()));
    write(out);
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("error while writing {}", temporary.string()));
  }
  std::filesystem::rename(temporary, path);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

std::optional<std::string> read_whole_file(const std::filesystem::path& path) {
  std::error_code error; // (a directory opens, and its "size" is no file's)
  if (!std::filesystem::is_regular_file(path, error)) return std::nullopt;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  // read into a string of the file's size: a stream buffer and its copy would hold it twice
  const std::streamoff size = in.tellg();
  if (size < 0) return std::nullopt;
  std::string content(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(content.data(), size);
  if (in.gcount() != size) return std::nullopt;
  return content;
}

} // namespace slamsph
