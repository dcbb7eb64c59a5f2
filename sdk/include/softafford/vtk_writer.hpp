// ParaView output: VTK XML unstructured grids (.vtu, ASCII) and .pvd time-series indices.
//
// Coordinates are written in m; 2D points and 2D vectors are padded with z = 0 so ParaView
// shows them in the xy plane. All writers throw RuntimeFault when a file cannot be written.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "softafford/mesh.hpp"
#include "softafford/types.hpp"

namespace softafford {

/// One data array attached to points or cells: `values` holds `components` numbers per
/// point (or cell), entity-major, so its size is components * count.
struct VtkField {
  std::string name;
  int components = 1;
  Vector values;

  /// A scalar field (one number per entity).
  static VtkField scalar(std::string name, Vector values);
  /// A vector field from d-component data (d = 2 or 3), padded to 3 components.
  static VtkField vector(std::string name, int dimension, const Vector& values);
};

/// Writes `mesh` deformed to `positions` (d*n, m; the rest positions if empty) as a .vtu
/// file: triangles (VTK type 5) or tetrahedra (type 10), with point and cell data.
void writeVtuMesh(const std::string& path, const Mesh& mesh, const Vector& positions,
                  const std::vector<VtkField>& point_data = {},
                  const std::vector<VtkField>& cell_data = {});

/// Writes a point set (d*count positions, m) as a .vtu of VTK_VERTEX cells (type 1), one per
/// point, so ParaView can render it with glyphs.
void writeVtuPoints(const std::string& path, int dimension, const Vector& points,
                    const std::vector<VtkField>& point_data = {});

/// A ParaView .pvd collection: one dataset file per time step. Every add() rewrites the whole
/// index (to a temporary file, then renamed), so the series is readable after each frame.
class PvdSeries {
 public:
  PvdSeries() = default;
  explicit PvdSeries(std::string pvd_path) : path_(std::move(pvd_path)) {}

  const std::string& path() const { return path_; }
  /// Adds (or, for a time already listed, replaces) the dataset `file` at `time` (s);
  /// `file` is relative to the .pvd's folder. Writes the index.
  void add(double time, const std::string& file);
  /// Forgets all entries (the file is rewritten by the next add()).
  void clear() { entries_.clear(); }
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace softafford
