// A perceptual, colour-blind-safe colour map (viridis-like: dark purple -> blue -> green ->
// yellow), linearly interpolated between nine anchors.
#pragma once

#include "slamsph/tools/render/png_image.hpp"

#include <array>

namespace slamsph {

inline constexpr std::array<Rgb, 9> viridis_anchors = {{
    {68, 1, 84},
    {71, 44, 122},
    {59, 82, 139},
    {44, 114, 142},
    {33, 145, 140},
    {40, 174, 128},
    {94, 201, 98},
    {173, 220, 48},
    {253, 231, 37},
}};

/// The colour of `fraction` in [0, 1] (clamped; NaN gives the low end).
Rgb viridis(double fraction);

} // namespace slamsph
