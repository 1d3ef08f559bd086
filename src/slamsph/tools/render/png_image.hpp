// A small RGB raster with the drawing primitives the field images need, and PNG files through
// libpng's simplified API (no setjmp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace slamsph {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

inline constexpr Rgb white{255, 255, 255};
inline constexpr Rgb black{0, 0, 0};

class PngError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Row-major RGB pixels, (0, 0) top left. Drawing outside the image is clipped silently.
class RgbImage {
public:
  RgbImage(int width, int height, Rgb background = white);

  int width() const { return width_; }
  int height() const { return height_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  Rgb at(int x, int y) const { return pixels_[index(x, y)]; }
  void set(int x, int y, Rgb colour);
  /// Fills the pixels with x0 <= x < x1, y0 <= y < y1.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb colour);
  /// Fills every pixel whose centre lies within `radius` of (cx, cy) (pixel units, pixel centres
  /// at half-integers), and always the pixel that holds the centre.
  void fill_disc(double cx, double cy, double radius, Rgb colour);
  /// A line `thickness` pixels wide from (x0, y0) to (x1, y1).
  void draw_line(double x0, double y0, double x1, double y1, Rgb colour, double thickness = 1.0);
  const std::vector<Rgb>& pixels() const { return pixels_; }
  std::vector<Rgb>& pixels() { return pixels_; }

private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  int width_;
  int height_;
  std::vector<Rgb> pixels_;
};

/// Writes an 8-bit RGB PNG atomically (temporary file, then rename). Throws PngError.
void write_png(const std::filesystem::path& path, const RgbImage& image);

/// Reads any PNG as 8-bit RGB (alpha composited on white). Throws PngError naming the file.
RgbImage read_png(const std::filesystem::path& path);

} // namespace slamsph
