// Mathematical constants. Physical constants live in the Case, never here.
#pragma once

#include <numbers>

namespace slamsph {
inline constexpr double pi = std::numbers::pi;
} // namespace slamsph
