// Small file helpers shared by the writers.
#pragma once

#include <filesystem>
#include <string_view>

namespace slamsph {

/// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
/// (or a crash) never sees a half-written file.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

} // namespace slamsph
