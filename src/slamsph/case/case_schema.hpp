// The table of every case-file key: its dotted name, the Case member it sets, unit and meaning.
// Loading, --set overrides, the resolved-case writer and docs/case-file.md all read this table.
#pragma once

#include "slamsph/case/case.hpp"

#include <span>
#include <string>
#include <variant>
#include <vector>

namespace slamsph {

using KeyBinding = std::variant<double Case::*, int Case::*, bool Case::*, std::string Case::*,
                                std::vector<double> Case::*>;

struct KeySpec {
  const char* name; // dotted, e.g. "plate.drop_height"
  KeyBinding member;
  const char* unit; // SI unit, "-" when dimensionless
  const char* help;
  const char* derived; // non-null: how the default is derived when the key is not given
  std::vector<std::string> choices{}; // allowed values of a string key
};

std::span<const KeySpec> case_schema();
const KeySpec* find_key(const std::string& dotted_name);
/// Why a key that was removed no longer exists, or null for any other name.
const char* retired_key_reason(const std::string& dotted_name);
/// The valid key nearest to a misspelt one (by edit distance), for "did you mean".
std::string nearest_key(const std::string& dotted_name);

} // namespace slamsph
