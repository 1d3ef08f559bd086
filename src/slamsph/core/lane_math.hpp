// The operations that pair terms use besides + - * /, for one lane (a double, a bool mask). A
// SIMD lane type (solver/avx512_lanes.hpp) provides the same functions on whole vectors, so that
// every pair term is written once and instantiated on either.
#pragma once

#include <cmath>

// A function that a lane type passes through (a pair term, the kernel): always inlined, so that
// GCC inlines it into its SIMD caller, compiled for the caller's instruction set, before the lane
// type's operations are inlined into it (a generic function compiled on its own would be built
// for the baseline instruction set, unable to inline them).
#define SLAMSPH_LANE_FUNCTION [[gnu::always_inline]] inline

namespace slamsph {

// max(a, b) as std::max: a < b ? b : a (the same operand on ties and NaN in every lane type)
SLAMSPH_LANE_FUNCTION double maximum(double a, double b) {
  return a < b ? b : a;
}
// min(a, b) as std::min: b < a ? b : a
SLAMSPH_LANE_FUNCTION double minimum(double a, double b) {
  return b < a ? b : a;
}
SLAMSPH_LANE_FUNCTION double absolute(double a) {
  return std::abs(a);
}
SLAMSPH_LANE_FUNCTION double square_root(double a) {
  return std::sqrt(a);
}
// where `mask` ? if_set : if_clear
SLAMSPH_LANE_FUNCTION double select(bool mask, double if_set, double if_clear) {
  return mask ? if_set : if_clear;
}

} // namespace slamsph
