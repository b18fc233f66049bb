#pragma once
// The checks a .msh file passes before gmsh reads it (gmsh_mesh.cpp). gmsh 4.8's reader crashes or
// exhausts memory, instead of throwing, on some malformed files; tests/fuzz/fuzz_mesh found them and
// tests/regression/mesh/ keeps each.
#include <cstdint>
#include <istream>
#include <string>

namespace brash::fem {

// Reads the rest of the file after its $MeshFormat line and throws MeshError "path:line: what" at the
// first thing gmsh would not survive:
//  - $MeshFormat not exactly as gmsh writes it (version 2.2 or 4.x, file type 0 or 1, data size 8);
//  - a section keyword with bytes after it on its line (gmsh matches the keyword's prefix);
//  - a count in a section header larger than the file could hold (gigabytes allocated);
//  - a $PhysicalNames line without a dimension 0–3 and a tag;
//  - in ASCII $Nodes and $Elements (2.2 and 4.x): a line that is not whole integers where tags are
//    expected, a node block or element line of the wrong length, an element naming a node tag the
//    $Nodes section does not define (gmsh's getMeshVertexByTag crashed on one).
// Binary files (file type 1) are checked up to their $MeshFormat only.
void check_msh_file(std::istream& in, const std::string& path, std::uintmax_t file_bytes);

}  // namespace brash::fem
