#include "slamsph/tools/render/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace slamsph {

namespace {
std::uint8_t mix(std::uint8_t a, std::uint8_t b, double weight_of_b) {
  return static_cast<std::uint8_t>(std::lround(a + weight_of_b * (b - a)));
}
} // namespace

Rgb viridis(double fraction) {
  const double t = std::isnan(fraction) ? 0.0 : std::clamp(fraction, 0.0, 1.0);
  const double position = t * (viridis_anchors.size() - 1);
  const std::size_t below =
      std::min(static_cast<std::size_t>(position), viridis_anchors.size() - 2);
  const double weight = position - static_cast<double>(below);
  const Rgb& a = viridis_anchors[below];
  const Rgb& b = viridis_anchors[below + 1];
  return {mix(a.r, b.r, weight), mix(a.g, b.g, weight), mix(a.b, b.b, weight)};
}

} // namespace slamsph
