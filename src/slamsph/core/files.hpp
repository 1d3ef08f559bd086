// Small file helpers: atomic writes (temporary file, then rename) and whole-file reads.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>

namespace slamsph {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// (or a crash) never sees a half-written file.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);
/// The same for a file that `write` streams to the temporary file (a checkpoint, without a copy
/// of it in memory).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

/// The whole content of a file (binary), or nothing when it cannot be opened; the caller says
/// what the file was for.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

} // namespace slamsph
