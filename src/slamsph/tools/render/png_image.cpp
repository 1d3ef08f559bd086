#include "slamsph/tools/render/png_image.hpp"
#include "slamsph/core/files.hpp"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace slamsph {

static_assert(sizeof(Rgb) == 3, "Rgb must be three packed bytes: PNG rows are written directly");

RgbImage::RgbImage(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw PngError(fmt::format("image size {} x {} px: both must be positive", width, height));
  pixels_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), background);
}

void RgbImage::set(int x, int y, Rgb colour) {
  if (contains(x, y)) pixels_[index(x, y)] = colour;
}

void RgbImage::fill_rect(int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = std::max(y0, 0); y < std::min(y1, height_); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, width_); ++x)
      pixels_[index(x, y)] = colour;
}

void RgbImage::fill_disc(double cx, double cy, double radius, Rgb colour) {
  set(static_cast<int>(std::floor(cx)), static_cast<int>(std::floor(cy)), colour);
  const int x_first = static_cast<int>(std::floor(cx - radius));
  const int x_last = static_cast<int>(std::ceil(cx + radius));
  const int y_first = static_cast<int>(std::floor(cy - radius));
  const int y_last = static_cast<int>(std::ceil(cy + radius));
  for (int y = std::max(y_first, 0); y <= std::min(y_last, height_ - 1); ++y)
    for (int x = std::max(x_first, 0); x <= std::min(x_last, width_ - 1); ++x) {
      const double dx = x + 0.5 - cx;
      const double dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= radius * radius) pixels_[index(x, y)] = colour;
    }
}

void RgbImage::draw_line(double x0, double y0, double x1, double y1, Rgb colour, double thickness) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * length)));
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    fill_disc(x0 + s * (x1 - x0), y0 + s * (y1 - y0), 0.5 * thickness, colour);
  }
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  header.width = static_cast<png_uint_32>(image.width());
  header.height = static_cast<png_uint_32>(image.height());
  header.format = PNG_FORMAT_RGB;
  const void* rows = image.pixels().data();
  png_alloc_size_t bytes = 0;
  if (!png_image_write_to_memory(&header, nullptr, &bytes, 0, rows, 0, nullptr))
    throw PngError(fmt::format("{}: cannot encode PNG: {}", path.string(), header.message));
  std::string encoded(bytes, '\0');
  if (!png_image_write_to_memory(&header, encoded.data(), &bytes, 0, rows, 0, nullptr))
    throw PngError(fmt::format("{}: cannot encode PNG: {}", path.string(), header.message));
  encoded.resize(bytes);
  write_file_atomically(path, encoded);
}

RgbImage read_png(const std::filesystem::path& path) {
  png_image header{};
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&header, path.c_str()))
    throw PngError(fmt::format("{}: not a readable PNG: {}", path.string(), header.message));
  header.format = PNG_FORMAT_RGB;
  RgbImage image(static_cast<int>(header.width), static_cast<int>(header.height));
  const png_color background{255, 255, 255};
  if (!png_image_finish_read(&header, &background, image.pixels().data(), 0, nullptr)) {
    png_image_free(&header);
    throw PngError(fmt::format("{}: damaged PNG: {}", path.string(), header.message));
  }
  return image;
}

} // namespace slamsph
