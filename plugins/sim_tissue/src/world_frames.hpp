// ParaView frames of the simulated world: its mesh, markers, marker targets and tools.
//
// Into `directory` it writes `world_mesh.pvd`, `world_markers.pvd`, `world_marker_targets.pvd`
// and `world_tools.pvd`, each indexing per-step files `world/<series>_<step>.vtu`.
#pragma once

#include <map>
#include <string>

#include "softafford/mesh.hpp"
#include "softafford/types.hpp"
#include "softafford/vtk_writer.hpp"

namespace softafford::sim_tissue {

/// What one frame shows. Vectors are node-major, d per point, m.
struct WorldFrame {
  const Mesh* mesh = nullptr;
  Vector positions;  ///< d*n current node positions
  Vector strain;     ///< one per element
  std::string strain_name = "strain";
  Vector markers;         ///< d*e true marker positions
  Vector marker_targets;  ///< d*e; may be empty (then no target file is written)
  Vector tools;           ///< d*k tool positions
};

class WorldFrameWriter {
 public:
  /// Writes the frame of control step `step` at run time `t` (s). Step 0, or a new
  /// directory, starts the series afresh. Throws RuntimeFault on I/O errors.
  void write(const std::string& directory, int step, double t, const WorldFrame& frame);

 private:
  PvdSeries& series(const std::string& name);
  std::string directory_;
  std::map<std::string, PvdSeries> series_;
};

}  // namespace softafford::sim_tissue
