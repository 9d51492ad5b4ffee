#include "io/vtk_writer.hpp"

#include <fmt/format.h>

namespace cdem {

std::string particles_vtu(const std::vector<Vec3>& centres, const VtuFields& fields,
                          const std::vector<std::array<std::uint32_t, 2>>& links) {
  const std::size_t n = centres.size(), n_cells = n + links.size();
  std::string out;
  out.reserve(64 * n + 32 * links.size());
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += fmt::format("<UnstructuredGrid>\n<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n_cells);
  out += "<PointData>\n";
  for (const auto& [name, values] : fields.scalars) {
    out += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", name);
    for (double v : *values) out += fmt::format("{:.9g}\n", v);
    out += "</DataArray>\n";
  }
  for (const auto& [name, values] : fields.vectors) {
    out += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" format=\"ascii\">\n", name);
    for (const Vec3& v : *values) out += fmt::format("{:.9g} {:.9g} {:.9g}\n", v.x, v.y, v.z);
    out += "</DataArray>\n";
  }
  out += "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& c : centres) out += fmt::format("{:.12g} {:.12g} {:.12g}\n", c.x, c.y, c.z);
  out += "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("{}\n", i);
  for (const auto& l : links) out += fmt::format("{} {}\n", l[0], l[1]);
  out += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 1; i <= n; ++i) out += fmt::format("{}\n", i);
  for (std::size_t k = 1; k <= links.size(); ++k) out += fmt::format("{}\n", n + 2 * k);
  out += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out += "1\n";           // VTK_VERTEX
  for (std::size_t k = 0; k < links.size(); ++k) out += "3\n";  // VTK_LINE
  out += "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& steps) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : steps)
    out += fmt::format("<DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, file);
  out += "</Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace cdem
