// Helpers for the mesh tests: temporary files and mesh sums.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "softafford/mesh.hpp"

namespace softafford::mesh_test {

/// A per-process temporary folder, removed at exit.
inline const std::filesystem::path& tempDir() {
  struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("softafford_mesh_tests_" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

/// Writes `text` to a fresh file in tempDir(); returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  static std::atomic<int> counter{0};
  const auto& dir = tempDir();
  const auto path = dir / (std::to_string(counter++) + "_" + name);
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path.string();
}

inline double totalMeasure(const Mesh& mesh) {
  double sum = 0;
  for (int e = 0; e < mesh.elementCount(); ++e) sum += mesh.elementMeasure(e);
  return sum;
}

}  // namespace softafford::mesh_test
