// Helpers for tests that build small scenes.
#pragma once

#include "slamsph/case/case.hpp"

#include <string>
#include <vector>

namespace slamsph::test {

/// A case from TOML text plus overrides (tests read like a case file).
inline Case make_case(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_case_from_string(text, "test.toml", overrides);
}

} // namespace slamsph::test
