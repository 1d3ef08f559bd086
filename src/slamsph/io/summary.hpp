// summary.json writer (atomic).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace slamsph {
void write_json(const std::filesystem::path& path, const nlohmann::json& document);
} // namespace slamsph
