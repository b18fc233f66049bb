// libFuzzer target: the mesh reader (a gmsh .msh file → TriangleMesh, through gmsh's API). Any
// input must give a mesh or a std::exception with a message; the input is written to a private
// temporary file because gmsh reads files. Crashes found become files in tests/regression/mesh/.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "brash/fem/mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/brash_fuzz_mesh_" + std::to_string(getpid()) + ".msh";
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    (void)brash::fem::read_gmsh(path);
  } catch (const std::exception&) {
  }
  return 0;
}
