// The frame around a field image: where the plot area sits in the picture, axes in metres with
// ticks and numeric labels, a colour bar with its label, a title.
#pragma once

#include "slamsph/tools/render/png_image.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace slamsph {

/// The part of the plane shown, in metres.
struct PlotWindow {
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

/// Pixel geometry of a figure: margins for the title, the axes' labels and the colour bar
/// around a plot area with the window's aspect ratio.
struct FigureLayout {
  PlotWindow window;
  int font_scale = 1;
  int image_width = 0, image_height = 0;
  int plot_left = 0, plot_top = 0, plot_width = 0, plot_height = 0;
  int bar_left = 0, bar_width = 0;

  double pixels_per_metre() const { return plot_width / window.width(); }
  /// Continuous pixel coordinates (pixel centres at half-integers) of a point in metres.
  double pixel_x(double x) const { return plot_left + (x - window.x0) * pixels_per_metre(); }
  double pixel_y(double y) const { return plot_top + (window.y1 - y) * pixels_per_metre(); }
  int plot_right() const { return plot_left + plot_width; }
  int plot_bottom() const { return plot_top + plot_height; }
};

inline constexpr int max_image_height = 20000;

/// The layout of an image `image_width` pixels wide showing `window`. Throws std::invalid_argument
/// when the width leaves no room for the plot or the height would exceed max_image_height.
FigureLayout figure_layout(const PlotWindow& window, int image_width);

/// Round tick values (1, 2 or 5 times a power of ten apart) covering [low, high].
std::vector<double> nice_ticks(double low, double high, int about = 6);

/// A tick value with as many decimals as the tick spacing needs ("0.25", "-1", "0").
std::string tick_label(double value, double spacing);

/// Paints everything outside the plot area with the background (clips what was drawn there).
void clear_margins(RgbImage& image, const FigureLayout& layout, Rgb background = white);

/// Plot frame, ticks and labels on the left and bottom axes, "x [m]" and "y [m]".
void draw_axes(RgbImage& image, const FigureLayout& layout);

struct ColourBar {
  double low = 0.0, high = 1.0; // values at the bottom and the top, in the label's unit
  std::string label;            // e.g. "p [kPa]"
};

/// The colour map as a vertical bar to the right of the plot, ticks, labels, and `bar.label`.
void draw_colour_bar(RgbImage& image, const FigureLayout& layout, const ColourBar& bar);

/// `title` centred above the plot.
void draw_title(RgbImage& image, const FigureLayout& layout, std::string_view title);

/// An arrow from (x0, y0) to (x1, y1) in pixels, black on a white halo so it reads on any colour.
void draw_arrow(RgbImage& image, double x0, double y0, double x1, double y1, int scale);

} // namespace slamsph
