#include "slamsph/io/csv.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace slamsph {

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path,
                                   const std::vector<std::string>& columns)
    : columns_(columns.size()) {
  file_ = std::fopen(path.string().c_str(), "w");
  if (!file_) throw std::runtime_error(fmt::format("cannot create {}", path.string()));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i)
    header += (i ? "," : "") + columns[i];
  header += "\n";
  std::fputs(header.c_str(), file_);
  std::fflush(file_);
  bytes_ = header.size();
}

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, std::size_t column_count,
                                   std::uint64_t keep_bytes)
    : columns_(column_count), bytes_(keep_bytes) {
  std::error_code error;
  if (std::filesystem::file_size(path, error) < keep_bytes || error)
    throw std::runtime_error(fmt::format("{} is shorter than at the checkpoint", path.string()));
  std::filesystem::resize_file(path, keep_bytes);
  file_ = std::fopen(path.string().c_str(), "a");
  if (!file_) throw std::runtime_error(fmt::format("cannot append to {}", path.string()));
}

TimeseriesWriter::~TimeseriesWriter() {
  if (file_) std::fclose(file_);
}

void TimeseriesWriter::write_row(const std::vector<double>& values) {
  if (values.size() != columns_)
    throw std::logic_error(
        fmt::format("timeseries row has {} values for {} columns", values.size(), columns_));
  std::string row;
  for (std::size_t i = 0; i < values.size(); ++i)
    row += fmt::format("{}{:.10g}", i ? "," : "", values[i]);
  row += "\n";
  // One fputs + fflush per row: the file only ever ends in complete rows or one partial row.
  std::fputs(row.c_str(), file_);
  std::fflush(file_);
  bytes_ += row.size();
}

} // namespace slamsph
