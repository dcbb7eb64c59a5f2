#include "softafford/vtk_writer.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "softafford/config_error.hpp"

namespace softafford {
namespace {

namespace fs = std::filesystem;

constexpr int kVtkVertex = 1;
constexpr int kVtkTriangle = 5;
constexpr int kVtkTetra = 10;

void checkField(const VtkField& field, Index count, const std::string& path) {
  if (field.components < 1 || field.values.size() != field.components * count)
    throw RuntimeFault(path + ": VTK field '" + field.name + "' has " +
                       std::to_string(field.values.size()) + " values, expected " +
                       std::to_string(field.components) + " x " + std::to_string(count));
}

std::ofstream openForWriting(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw RuntimeFault("cannot write VTK file " + path);
  out.precision(12);
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw RuntimeFault("error while writing VTK file " + path);
}

void writeNumbers(std::ostream& out, const Vector& values, int per_line) {
  for (Index i = 0; i < values.size(); ++i) {
    out << values[i];
    out << (((i + 1) % per_line == 0 || i + 1 == values.size()) ? '\n' : ' ');
  }
}

void writeFields(std::ostream& out, const char* tag, const std::vector<VtkField>& fields) {
  if (fields.empty()) return;
  out << "      <" << tag << ">\n";
  for (const VtkField& field : fields) {
    out << "        <DataArray type=\"Float64\" Name=\"" << field.name << "\" NumberOfComponents=\""
        << field.components << "\" format=\"ascii\">\n";
    writeNumbers(out, field.values, std::max(field.components, 1));
    out << "        </DataArray>\n";
  }
  out << "      </" << tag << ">\n";
}

void writePoints(std::ostream& out, int dimension, const Vector& points) {
  const Index count = dimension > 0 ? points.size() / dimension : 0;
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Index i = 0; i < count; ++i) {
    for (int k = 0; k < 3; ++k) {
      out << (k < dimension ? points[dimension * i + k] : 0.0);
      out << (k == 2 ? '\n' : ' ');
    }
  }
  out << "        </DataArray>\n      </Points>\n";
}

void writeHeader(std::ostream& out, Index points, Index cells) {
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells << "\">\n";
}

void writeFooter(std::ostream& out) {
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

/// Cells given as connectivity rows (all of the same VTK type).
void writeCells(std::ostream& out, const Eigen::MatrixXi& connectivity, int vtk_type) {
  const Index cells = connectivity.rows();
  const Index per_cell = connectivity.cols();
  out << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Index c = 0; c < cells; ++c) {
    for (Index k = 0; k < per_cell; ++k)
      out << connectivity(c, k) << (k + 1 == per_cell ? '\n' : ' ');
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (Index c = 0; c < cells; ++c) out << (c + 1) * per_cell << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (Index c = 0; c < cells; ++c) out << vtk_type << '\n';
  out << "        </DataArray>\n      </Cells>\n";
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

}  // namespace

VtkField VtkField::scalar(std::string name, Vector values) {
  return VtkField{std::move(name), 1, std::move(values)};
}

VtkField VtkField::vector(std::string name, int dimension, const Vector& values) {
  const Index count = dimension > 0 ? values.size() / dimension : 0;
  Vector padded = Vector::Zero(3 * count);
  for (Index i = 0; i < count; ++i)
    for (int k = 0; k < std::min(dimension, 3); ++k) padded[3 * i + k] = values[dimension * i + k];
  return VtkField{std::move(name), 3, std::move(padded)};
}

void writeVtuMesh(const std::string& path, const Mesh& mesh, const Vector& positions,
                  const std::vector<VtkField>& point_data, const std::vector<VtkField>& cell_data) {
  const Vector& points = positions.size() == 0 ? mesh.rest : positions;
  if (points.size() != mesh.rest.size())
    throw RuntimeFault(path + ": " + std::to_string(points.size()) + " coordinates for a mesh of " +
                       std::to_string(mesh.rest.size()));
  const Index n = mesh.nodeCount();
  const Index cells = mesh.elementCount();
  for (const VtkField& f : point_data) checkField(f, n, path);
  for (const VtkField& f : cell_data) checkField(f, cells, path);
  const int type = mesh.element_type == ElementType::Tetrahedron ? kVtkTetra : kVtkTriangle;

  std::ofstream out = openForWriting(path);
  writeHeader(out, n, cells);
  writeFields(out, "PointData", point_data);
  writeFields(out, "CellData", cell_data);
  writePoints(out, mesh.dimension, points);
  writeCells(out, mesh.elements, type);
  writeFooter(out);
  finish(out, path);
}

void writeVtuPoints(const std::string& path, int dimension, const Vector& points,
                    const std::vector<VtkField>& point_data) {
  if (dimension < 1 || dimension > 3 || points.size() % dimension != 0)
    throw RuntimeFault(path + ": point set of " + std::to_string(points.size()) +
                       " coordinates is not a multiple of dimension " + std::to_string(dimension));
  const Index n = points.size() / dimension;
  for (const VtkField& f : point_data) checkField(f, n, path);
  Eigen::MatrixXi vertices(n, 1);
  for (Index i = 0; i < n; ++i) vertices(i, 0) = static_cast<int>(i);

  std::ofstream out = openForWriting(path);
  writeHeader(out, n, n);
  writeFields(out, "PointData", point_data);
  writePoints(out, dimension, points);
  writeCells(out, vertices, kVtkVertex);
  writeFooter(out);
  finish(out, path);
}

void PvdSeries::add(double time, const std::string& file) {
  auto same_time = [&](const auto& entry) { return entry.first == time; };
  auto it = std::find_if(entries_.begin(), entries_.end(), same_time);
  if (it != entries_.end())
    it->second = file;
  else
    entries_.emplace_back(time, file);

  const std::string temporary = path_ + ".tmp";
  {
    std::ofstream out = openForWriting(temporary);
    out.precision(15);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const auto& [t, name] : entries_)
      out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\""
          << xmlEscape(name) << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    finish(out, temporary);
  }
  std::error_code ec;
  fs::rename(temporary, path_, ec);
  if (ec) throw RuntimeFault("cannot write " + path_ + ": " + ec.message());
}

}  // namespace softafford
