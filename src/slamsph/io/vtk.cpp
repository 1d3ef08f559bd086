#include "slamsph/io/vtk.hpp"
#include "slamsph/core/files.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace slamsph {

namespace {

// The raw appended block of a VTK XML file: each array as its byte count (UInt64) and its bytes,
// in the order added. The arrays are written from where they lie, not copied into one block.
struct AppendedArrays {
  std::uint64_t offset = 0; // where the next array starts in the block
  std::vector<std::pair<const char*, std::uint64_t>> arrays;

  // The array's DataArray element.
  template <class T>
  std::string add(const std::string& type, const std::string& name, int components,
                  const std::vector<T>& values) {
    const std::string element =
        fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                    "format=\"appended\" offset=\"{}\"/>\n",
                    type, name, components, offset);
    const std::uint64_t bytes = values.size() * sizeof(T);
    arrays.emplace_back(reinterpret_cast<const char*>(values.data()), bytes);
    offset += sizeof(bytes) + bytes;
    return element;
  }
  void write(std::ostream& out) const {
    for (const auto& [data, bytes] : arrays) {
      out.write(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
      out.write(data, static_cast<std::streamsize>(bytes));
    }
  }
};

} // namespace

void write_particles_vtp(const std::filesystem::path& path, const Scene<2>& scene) {
  const auto& f = scene.fluid;
  const auto& s = scene.solids;
  const std::size_t n = f.size() + s.size();
  std::vector<double> points, velocity;
  std::vector<double> pressure, density, alpha;
  std::vector<std::int32_t> kind;
  std::vector<std::int64_t> id, connectivity, offsets;
  points.reserve(3 * n);
  velocity.reserve(3 * n);
  for (std::size_t a = 0; a < f.size(); ++a) {
    points.insert(points.end(), {f.position[a][0], f.position[a][1], 0.0});
    velocity.insert(velocity.end(), {f.velocity[a][0], f.velocity[a][1], 0.0});
    pressure.push_back(tait_pressure(scene.phase_of(f.phase[a]), f.density[a]));
    density.push_back(f.density[a]);
    // (a particle's own alpha only with the viscosity switch, else its phase's)
    alpha.push_back(f.alpha.size() == f.size() ? f.alpha[a] : scene.phase_of(f.phase[a]).alpha);
    kind.push_back(f.phase[a] == Phase::water ? 0 : 1);
    id.push_back(f.id[a]);
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    points.insert(points.end(), {s.position[k][0], s.position[k][1], 0.0});
    velocity.insert(velocity.end(), {s.velocity(k)[0], s.velocity(k)[1], 0.0});
    pressure.push_back(0.0);
    density.push_back(s.density(k));
    alpha.push_back(0.0);
    kind.push_back(s.body[k] < 0 ? 2 : 3 + s.body[k]);
    id.push_back(s.id[k]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    connectivity.push_back(static_cast<std::int64_t>(i));
    offsets.push_back(static_cast<std::int64_t>(i + 1));
  }

  AppendedArrays appended;
  std::string point_data_xml;
  point_data_xml += appended.add("Float64", "velocity", 3, velocity);
  point_data_xml += appended.add("Float64", "pressure", 1, pressure);
  point_data_xml += appended.add("Float64", "density", 1, density);
  point_data_xml += appended.add("Float64", "alpha", 1, alpha);
  point_data_xml += appended.add("Int32", "kind", 1, kind);
  point_data_xml += appended.add("Int64", "id", 1, id);
  const std::string points_xml = appended.add("Float64", "Points", 3, points);
  std::string verts_xml = appended.add("Int64", "connectivity", 1, connectivity);
  verts_xml += appended.add("Int64", "offsets", 1, offsets);

  std::string header;
  header += "<?xml version=\"1.0\"?>\n";
  header += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
            "header_type=\"UInt64\">\n<PolyData>\n";
  header += fmt::format("<Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
                        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                        n);
  header +=
      "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n" + point_data_xml + "</PointData>\n";
  header += "<Points>\n" + points_xml + "</Points>\n";
  header += "<Verts>\n" + verts_xml + "</Verts>\n";
  header += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  // streamed: the arrays are not copied into one string with the header
  write_file_atomically(path, [&](std::ostream& out) {
    out << header;
    appended.write(out);
    out << "\n</AppendedData>\n</VTKFile>\n";
  });
}

void PvdCollection::add(double time, const std::string& relative_file) {
  frames_.emplace_back(time, relative_file);
  write();
}

void PvdCollection::reset(std::vector<std::pair<double, std::string>> frames) {
  frames_ = std::move(frames);
  write();
}

void PvdCollection::write() const {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                    "byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, file] : frames_)
    out +=
        fmt::format("<DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, file);
  out += "</Collection>\n</VTKFile>\n";
  write_file_atomically(path_, out);
}

} // namespace slamsph
