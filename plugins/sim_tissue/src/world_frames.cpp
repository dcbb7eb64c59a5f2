#include "world_frames.hpp"

#include <cstdio>
#include <filesystem>

#include "softafford/config_error.hpp"

namespace softafford::sim_tissue {
namespace {

std::string stepFile(const std::string& series, int step) {
  char name[64];
  std::snprintf(name, sizeof(name), "world/%s_%06d.vtu", series.c_str(), step);
  return name;
}

}  // namespace

PvdSeries& WorldFrameWriter::series(const std::string& name) {
  auto it = series_.find(name);
  if (it == series_.end()) {
    const std::string path =
        (std::filesystem::path(directory_) / ("world_" + name + ".pvd")).string();
    it = series_.emplace(name, PvdSeries(path)).first;
  }
  return it->second;
}

void WorldFrameWriter::write(const std::string& directory, int step, double t,
                             const WorldFrame& frame) {
  if (frame.mesh == nullptr) throw RuntimeFault("sim_tissue: frame without a mesh");
  if (step == 0 || directory != directory_) {
    directory_ = directory;
    series_.clear();
  }
  const std::filesystem::path root(directory);
  const Mesh& mesh = *frame.mesh;
  const int d = mesh.dimension;

  auto add = [&](const std::string& name, auto&& write_file) {
    const std::string file = stepFile(name, step);
    write_file((root / file).string());
    series(name).add(t, file);
  };

  add("mesh", [&](const std::string& path) {
    const Vector displacement = frame.positions - mesh.rest;
    writeVtuMesh(path, mesh, frame.positions, {VtkField::vector("displacement", d, displacement)},
                 {VtkField::scalar(frame.strain_name, frame.strain)});
  });
  add("markers", [&](const std::string& path) { writeVtuPoints(path, d, frame.markers); });
  if (frame.marker_targets.size() > 0 && frame.marker_targets.allFinite())
    add("marker_targets",
        [&](const std::string& path) { writeVtuPoints(path, d, frame.marker_targets); });
  add("tools", [&](const std::string& path) { writeVtuPoints(path, d, frame.tools); });
}

}  // namespace softafford::sim_tissue
