// A 5 x 7 bitmap font embedded in the code: digits, letters, and the punctuation of axis labels,
// units and titles. Text is drawn at an integer scale (each font pixel a scale x scale square).
#pragma once

#include "slamsph/tools/render/png_image.hpp"

#include <array>
#include <string_view>

namespace slamsph {

inline constexpr int glyph_columns = 5;
inline constexpr int glyph_rows = 7;
inline constexpr int glyph_advance = glyph_columns + 1; // one blank column between characters
inline constexpr int descender_rows = 2; // how far g, p, q, y hang below the other glyphs

/// Seven rows of five characters, '#' for ink, '.' for blank.
using Glyph = std::array<std::string_view, glyph_rows>;

/// The glyph of `c`; a hollow box for a character the font does not have.
const Glyph& glyph_of(char c);

/// Whether the font has a glyph of its own for `c`.
bool font_has(char c);

/// Whether `c` is drawn descender_rows lower than the others (g, p, q, y).
bool font_descends(char c);

/// Width and height in pixels of `text` drawn at `scale` (the height without descenders).
inline int text_width(std::string_view text, int scale) {
  return text.empty() ? 0 : (static_cast<int>(text.size()) * glyph_advance - 1) * scale;
}
inline int text_height(int scale) {
  return glyph_rows * scale;
}

/// Draws `text` with its top-left corner at (x, y).
void draw_text(RgbImage& image, int x, int y, std::string_view text, Rgb colour, int scale);

} // namespace slamsph
