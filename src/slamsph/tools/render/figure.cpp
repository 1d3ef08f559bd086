#include "slamsph/tools/render/figure.hpp"
#include "slamsph/tools/render/colormap.hpp"
#include "slamsph/tools/render/font.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamsph {

namespace {

// Margins in font pixels (a glyph is 5 x 7 of them, glyph_advance wide with its gap).
constexpr int left_margin = 9 * glyph_advance;   // tick labels like "-0.125" and the tick marks
constexpr int right_margin = 15 * glyph_advance; // gap, colour bar, its tick labels
constexpr int top_margin = 30;                   // title, then "y [m]" and the colour bar's label
constexpr int bottom_margin = 28;                // tick labels, "x [m]", the arrow legend
constexpr int reference_width_per_scale = 600;   // 1200 px wide draws the font at scale 2
constexpr int min_plot_width = 100;

constexpr Rgb frame_colour = black;
constexpr Rgb label_colour = black;

int tick_length(int scale) {
  return 3 * scale;
}

} // namespace

FigureLayout figure_layout(const PlotWindow& window, int image_width) {
  FigureLayout layout;
  layout.window = window;
  const int s =
      std::max(1, (image_width + reference_width_per_scale / 2) / reference_width_per_scale);
  layout.font_scale = s;
  layout.image_width = image_width;
  layout.plot_left = left_margin * s;
  layout.plot_top = top_margin * s;
  layout.plot_width = image_width - (left_margin + right_margin) * s;
  if (layout.plot_width < min_plot_width)
    throw std::invalid_argument(fmt::format("image width {} px leaves {} px for the plot: give "
                                            "at least {} px",
                                            image_width, layout.plot_width,
                                            (left_margin + right_margin) + min_plot_width));
  const double plot_height = layout.plot_width * window.height() / window.width();
  if (!(plot_height + (top_margin + bottom_margin) * s <= max_image_height))
    throw std::invalid_argument(
        fmt::format("window {} x {} m at {} px wide makes an image over {} px tall: give a "
                    "wider window or a smaller width",
                    window.width(), window.height(), image_width, max_image_height));
  layout.plot_height = std::max(1, static_cast<int>(std::lround(plot_height)));
  layout.image_height = layout.plot_bottom() + bottom_margin * s;
  layout.bar_left = layout.plot_right() + 3 * glyph_advance * s;
  layout.bar_width = 2 * glyph_advance * s;
  return layout;
}

std::vector<double> nice_ticks(double low, double high, int about) {
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high)) return {low};
  const double raw = (high - low) / std::max(1, about);
  const int exponent = static_cast<int>(std::floor(std::log10(raw)));
  const double relative = raw / std::pow(10.0, exponent);
  const double factor = relative < 1.5 ? 1.0 : relative < 3.0 ? 2.0 : relative < 7.0 ? 5.0 : 10.0;
  // k * factor / 10^-e rounds to the nearest double of the decimal value (0.6, not 3 * 0.2).
  const auto tick = [&](double k) {
    const double value = exponent < 0 ? k * factor / std::pow(10.0, -exponent)
                                      : k * factor * std::pow(10.0, exponent);
    return value == 0.0 ? 0.0 : value; // no -0
  };
  const double spacing = tick(1.0);
  const double tolerance = 1e-9 * spacing;
  std::vector<double> ticks;
  for (double k = std::ceil((low - tolerance) / spacing); tick(k) <= high + tolerance; k += 1.0)
    ticks.push_back(tick(k));
  return ticks;
}

std::string tick_label(double value, double spacing) {
  const int decimals =
      spacing > 0 ? std::max(0, static_cast<int>(-std::floor(std::log10(spacing) + 1e-9))) : 3;
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0; // no "-0.00"
  return fmt::format("{:.{}f}", value, decimals);
}

void clear_margins(RgbImage& image, const FigureLayout& layout, Rgb background) {
  const int w = image.width(), h = image.height();
  image.fill_rect(0, 0, w, layout.plot_top, background);
  image.fill_rect(0, layout.plot_bottom(), w, h, background);
  image.fill_rect(0, 0, layout.plot_left, h, background);
  image.fill_rect(layout.plot_right(), 0, w, h, background);
}

namespace {

void draw_frame(RgbImage& image, int left, int top, int right, int bottom, int thickness) {
  image.fill_rect(left - thickness, top - thickness, right + thickness, top, frame_colour);
  image.fill_rect(left - thickness, bottom, right + thickness, bottom + thickness, frame_colour);
  image.fill_rect(left - thickness, top, left, bottom, frame_colour);
  image.fill_rect(right, top, right + thickness, bottom, frame_colour);
}

/// How many ticks fit along `pixels` with about `pixels_per_tick` between them (2 to 8).
int tick_count_for(int pixels, int pixels_per_tick) {
  return std::clamp(pixels / std::max(1, pixels_per_tick), 2, 8);
}

double tick_spacing(const std::vector<double>& ticks) {
  return ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
}

void draw_bottom_axis(RgbImage& image, const FigureLayout& layout) {
  const int s = layout.font_scale;
  const auto ticks = nice_ticks(layout.window.x0, layout.window.x1,
                                tick_count_for(layout.plot_width, 10 * glyph_advance * s));
  for (double x : ticks) {
    const int px = static_cast<int>(std::lround(layout.pixel_x(x)));
    image.fill_rect(px - s / 2, layout.plot_bottom(), px - s / 2 + s,
                    layout.plot_bottom() + tick_length(s) + s, frame_colour);
    const std::string label = tick_label(x, tick_spacing(ticks));
    draw_text(image, px - text_width(label, s) / 2, layout.plot_bottom() + tick_length(s) + 3 * s,
              label, label_colour, s);
  }
  const std::string name = "x [m]";
  draw_text(image, layout.plot_left + (layout.plot_width - text_width(name, s)) / 2,
            layout.plot_bottom() + tick_length(s) + 6 * s + text_height(s), name, label_colour, s);
}

void draw_left_axis(RgbImage& image, const FigureLayout& layout) {
  const int s = layout.font_scale;
  const auto ticks = nice_ticks(layout.window.y0, layout.window.y1,
                                tick_count_for(layout.plot_height, 4 * text_height(s)));
  for (double y : ticks) {
    const int py = static_cast<int>(std::lround(layout.pixel_y(y)));
    image.fill_rect(layout.plot_left - tick_length(s) - s, py - s / 2, layout.plot_left,
                    py - s / 2 + s, frame_colour);
    const std::string label = tick_label(y, tick_spacing(ticks));
    draw_text(image, layout.plot_left - tick_length(s) - 3 * s - text_width(label, s),
              py - text_height(s) / 2, label, label_colour, s);
  }
  draw_text(image, layout.plot_left - text_width("y [m]", s) / 2,
            layout.plot_top - 2 * text_height(s) - 3 * s, "y [m]", label_colour, s);
}

} // namespace

void draw_axes(RgbImage& image, const FigureLayout& layout) {
  draw_frame(image, layout.plot_left, layout.plot_top, layout.plot_right(), layout.plot_bottom(),
             layout.font_scale);
  draw_bottom_axis(image, layout);
  draw_left_axis(image, layout);
}

void draw_colour_bar(RgbImage& image, const FigureLayout& layout, const ColourBar& bar) {
  const int s = layout.font_scale;
  const int top = layout.plot_top, bottom = layout.plot_bottom();
  const int left = layout.bar_left, right = layout.bar_left + layout.bar_width;
  for (int y = top; y < bottom; ++y)
    image.fill_rect(left, y, right, y + 1, viridis((bottom - y - 0.5) / (bottom - top)));
  draw_frame(image, left, top, right, bottom, std::max(1, s / 2));
  const auto ticks =
      nice_ticks(bar.low, bar.high, tick_count_for(bottom - top, 4 * text_height(s)));
  for (double value : ticks) {
    const double fraction = (value - bar.low) / (bar.high - bar.low);
    const int py = static_cast<int>(std::lround(bottom - fraction * (bottom - top)));
    // Ticks reach into the bar, so that a tick beside its label never reads as a minus sign.
    image.fill_rect(right - tick_length(s), py - s / 2, right, py - s / 2 + s, frame_colour);
    draw_text(image, right + 3 * s, py - text_height(s) / 2, tick_label(value, tick_spacing(ticks)),
              label_colour, s);
  }
  draw_text(image, left, top - 2 * text_height(s), bar.label, label_colour, s);
}

void draw_title(RgbImage& image, const FigureLayout& layout, std::string_view title) {
  const int s = layout.font_scale;
  draw_text(image, layout.plot_left + (layout.plot_width - text_width(title, s)) / 2,
            text_height(s) / 2 + s, title, label_colour, s);
}

void draw_arrow(RgbImage& image, double x0, double y0, double x1, double y1, int scale) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  if (length < 1.0) return;
  const double ux = (x1 - x0) / length, uy = (y1 - y0) / length;
  const double head = std::min(0.35 * length, 4.0 * scale);
  const double back_x = x1 - head * ux, back_y = y1 - head * uy;
  const double side_x = -0.5 * head * uy, side_y = 0.5 * head * ux;
  const auto strokes = [&](Rgb colour, double thickness) {
    image.draw_line(x0, y0, x1, y1, colour, thickness);
    image.draw_line(x1, y1, back_x + side_x, back_y + side_y, colour, thickness);
    image.draw_line(x1, y1, back_x - side_x, back_y - side_y, colour, thickness);
  };
  strokes(white, 1.0 + 2.0 * scale);
  strokes(black, scale);
}

} // namespace slamsph
