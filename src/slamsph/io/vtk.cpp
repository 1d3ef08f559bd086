#include "slamsph/io/vtk.hpp"
#include "slamsph/io/files.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <string>

namespace slamsph {

namespace {

struct AppendedData {
  std::string xml;
  std::string blob;

  template <class T>
  void add(const std::string& type, const std::string& name, int components,
           const std::vector<T>& values) {
    xml += fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                       "format=\"appended\" offset=\"{}\"/>\n",
                       type, name, components, blob.size());
    const std::uint64_t bytes = values.size() * sizeof(T);
    blob.append(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
    blob.append(reinterpret_cast<const char*>(values.data()), bytes);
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
    alpha.push_back(f.alpha[a]);
    kind.push_back(f.phase[a] == Phase::water ? 0 : 1);
    id.push_back(f.id[a]);
  }
  for (std::size_t k = 0; k < s.size(); ++k) {
    points.insert(points.end(), {s.position[k][0], s.position[k][1], 0.0});
    velocity.insert(velocity.end(), {s.velocity[k][0], s.velocity[k][1], 0.0});
    pressure.push_back(0.0);
    density.push_back(s.density[k]);
    alpha.push_back(0.0);
    kind.push_back(s.body[k] < 0 ? 2 : 3 + s.body[k]);
    id.push_back(s.id[k]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    connectivity.push_back(static_cast<std::int64_t>(i));
    offsets.push_back(static_cast<std::int64_t>(i + 1));
  }

  AppendedData point_data;
  point_data.add("Float64", "velocity", 3, velocity);
  point_data.add("Float64", "pressure", 1, pressure);
  point_data.add("Float64", "density", 1, density);
  point_data.add("Float64", "alpha", 1, alpha);
  point_data.add("Int32", "kind", 1, kind);
  point_data.add("Int64", "id", 1, id);
  AppendedData rest;
  rest.blob = std::move(point_data.blob);
  rest.add("Float64", "Points", 3, points);
  const std::string points_xml = rest.xml;
  rest.xml.clear();
  rest.add("Int64", "connectivity", 1, connectivity);
  rest.add("Int64", "offsets", 1, offsets);

  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<PolyData>\n";
  out += fmt::format("<Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" "
                     "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                     n);
  out +=
      "<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n" + point_data.xml + "</PointData>\n";
  out += "<Points>\n" + points_xml + "</Points>\n";
  out += "<Verts>\n" + rest.xml + "</Verts>\n";
  out += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  out += rest.blob;
  out += "\n</AppendedData>\n</VTKFile>\n";
  write_file_atomically(path, out);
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
