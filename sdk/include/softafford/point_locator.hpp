// Finding the mesh element that contains a point (for markers and point references).
#pragma once

#include <vector>

#include "softafford/mesh.hpp"
#include "softafford/node_selection.hpp"
#include "softafford/types.hpp"

namespace softafford {

/// A uniform grid over the mesh's bounding box whose cells list the elements whose bounding
/// boxes overlap them (about one element per cell). Build once per mesh (O(elements)), then
/// each query tests only the elements of the cells near the point. Keeps a reference to the
/// mesh, which must outlive the locator and not change.
class PointLocator {
 public:
  explicit PointLocator(const Mesh& mesh);

  /// The element containing `point` (rest coordinates, size d) and its barycentric weights
  /// (see embedPoint). A point within `tolerance` (m) of the mesh but outside it is snapped to
  /// the closest point of the nearest element; for a surface mesh (triangles in 3D) the
  /// point is always projected onto the nearest triangle. Returns false if no element lies
  /// within `tolerance`. Throws std::invalid_argument if point.size() != d.
  bool locate(const Vector& point, EmbeddedPoint& out, double tolerance = 1e-9) const;

  const Mesh& mesh() const { return mesh_; }

 private:
  int cellOf(double x, int axis) const;  ///< clamped to the grid

  const Mesh& mesh_;
  int dimension_ = 0;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero();  ///< bounding box of the nodes
  Eigen::Vector3d upper_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d cell_size_ = Eigen::Vector3d::Ones();
  Eigen::Vector3i cells_ = Eigen::Vector3i::Ones();
  std::vector<int> cell_start_;     ///< CSR offsets, size cells + 1
  std::vector<int> cell_elements_;  ///< element ids per cell
};

}  // namespace softafford
