// Fuzz target: the Gmsh .msh reader (text -> Mesh). Any input gives a mesh or a MeshError
// naming the file ("fuzz.msh: ..." or "fuzz.msh:LINE: ..."). Hangs, crashes and other
// exceptions are findings.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "softafford/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softafford;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const Mesh mesh = readGmshText(text, "fuzz.msh");
    validateMesh(mesh, "fuzz.msh");
  } catch (const MeshError& e) {
    fuzz::expectLocated(e.what(), "fuzz.msh");
  }
  return 0;
}
