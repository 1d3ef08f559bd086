// Helpers for tests that build small scenes.
#pragma once

#include "slamsph/case/case.hpp"
#include "slamsph/scene/scene.hpp"

#include <string>
#include <vector>

namespace slamsph::test {

/// A case from TOML text plus overrides (tests read like a case file).
inline Case make_case(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_case_from_string(text, "test.toml", overrides);
}

/// The fluid's momentum rate from the solids, sum_a m_a (dv_a/dt - g), plus the solids' reactions:
/// zero to round-off when every fluid-solid pair force has its exact reaction. `scale` is
/// sum_a m_a |dv_a/dt - g|, the size the residual is measured against.
struct ReactionBalance {
  Vec2 residual;
  double scale = 0.0;
};

inline ReactionBalance reaction_balance(const Scene<2>& s, const Vec2& gravity) {
  ReactionBalance balance;
  for (std::size_t a = 0; a < s.fluid.size(); ++a) {
    const double m = s.phase_of(s.fluid.phase[a]).particle_mass;
    balance.residual += m * (s.fluid.acceleration[a] - gravity);
    balance.scale += m * norm(s.fluid.acceleration[a] - gravity);
  }
  for (std::size_t k = 0; k < s.solids.size(); ++k)
    balance.residual += s.solids.force[k];
  return balance;
}

} // namespace slamsph::test
