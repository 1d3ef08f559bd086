// TimeseriesWriter: one CSV row per output interval, flushed as it is written, so that a crash
// loses at most the row being formed. Header names carry SI units in brackets.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace slamsph {

class TimeseriesWriter {
public:
  TimeseriesWriter(const std::filesystem::path& path, const std::vector<std::string>& columns);
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  void write_row(const std::vector<double>& values);
  std::size_t column_count() const { return columns_; }

private:
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
};

} // namespace slamsph
