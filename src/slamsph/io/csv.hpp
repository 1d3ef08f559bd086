// TimeseriesWriter: one CSV row per output interval, flushed as it is written, so that a crash
// loses at most the row being formed. Header names carry SI units in brackets.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace slamsph {

class TimeseriesWriter {
public:
  /// A new file with its header.
  TimeseriesWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  /// Continues an existing file, cut back to its first `keep_bytes` bytes (resume).
  TimeseriesWriter(const std::filesystem::path& path, std::size_t column_count,
                   std::uint64_t keep_bytes);
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  void write_row(const std::vector<double>& values);
  std::size_t column_count() const { return columns_; }
  std::uint64_t bytes_written() const { return bytes_; }

private:
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::uint64_t bytes_ = 0;
};

} // namespace slamsph
