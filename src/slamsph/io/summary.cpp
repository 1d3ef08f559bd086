#include "slamsph/io/summary.hpp"
#include "slamsph/core/files.hpp"

namespace slamsph {
void write_json(const std::filesystem::path& path, const nlohmann::json& document) {
  write_file_atomically(path, document.dump(2) + "\n");
}
} // namespace slamsph
