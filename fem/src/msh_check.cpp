#include "msh_check.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "brash/fem/mesh.h"

namespace brash::fem {
namespace {

// Nodes per element of the gmsh element types a surface or line mesh uses (gmsh's MSH format
// documentation, "elm-type"); other types are checked for defined node tags only.
int nodes_of_type(long long type) {
  switch (type) {
    case 1:
      return 2;  // 2-node line
    case 2:
      return 3;  // 3-node triangle
    case 3:
      return 4;  // 4-node quadrangle
    case 4:
      return 4;  // 4-node tetrahedron
    case 8:
      return 3;  // 3-node line
    case 9:
      return 6;  // 6-node triangle
    case 10:
      return 9;  // 9-node quadrangle
    case 15:
      return 1;  // point
    case 16:
      return 8;  // 8-node quadrangle
    default:
      return -1;
  }
}

class Reader {
 public:
  Reader(std::istream& in, const std::string& path, std::uintmax_t file_bytes)
      : in_(in), path_(path), bound_(10.0 * double(file_bytes) + 1000.0) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw MeshError(path_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_no_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  void need(std::string& line, const std::string& what) {
    if (!next(line)) fail(what + ": the file ends");
  }
  // The whitespace-separated integers of a line; fails unless every token is one.
  std::vector<long long> integers(const std::string& line, const std::string& what) const {
    std::vector<long long> out;
    std::istringstream ss(line);
    for (std::string tok; ss >> tok;) {
      long long v = 0;
      const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (ec != std::errc() || end != tok.data() + tok.size())
        fail(what + ": expected whole numbers, read '" + tok + "'");
      out.push_back(v);
    }
    return out;
  }
  // The numbers of a line, each finite; fails on anything else.
  std::vector<double> numbers(const std::string& line, const std::string& what) const {
    std::vector<double> out;
    std::istringstream ss(line);
    for (std::string tok; ss >> tok;) {
      double v = 0.0;
      const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
      if (ec != std::errc() || end != tok.data() + tok.size() || !std::isfinite(v))
        fail(what + ": expected numbers, read '" + tok + "'");
      out.push_back(v);
    }
    return out;
  }
  void count(double v, const std::string& section) const {
    if (!(std::abs(v) <= bound_) || v < 0.0)
      fail(section + ": a count of " + std::to_string(v) + " in a file this size");
  }

  int line_no() const { return line_no_; }
  void set_line_no(int n) { line_no_ = n; }

 private:
  std::istream& in_;
  std::string path_;
  double bound_;
  int line_no_ = 1;  // the $MeshFormat line was read by the caller
};

void physical_names(Reader& r, long long n) {
  // Every line up to $EndPhysicalNames, not only the count's: gmsh reads the names as a stream of
  // numbers and strings, so a line the count leaves out may still be read as a name.
  const std::string expected = "$PhysicalNames: expected 'dimension tag \"name\"' with dimension 0 to 3";
  long long k = 0;
  for (std::string line;;) {
    r.need(line, "$PhysicalNames (no $EndPhysicalNames)");
    if (line.rfind("$EndPhysicalNames", 0) == 0) break;
    long long dim = -1, tag = 0;
    if (!(std::istringstream(line) >> dim >> tag) || dim < 0 || dim > 3 ||
        line.find('\0') != std::string::npos)
      r.fail(expected);
    ++k;
  }
  if (k < n) r.fail("$PhysicalNames: fewer names than its count");
}

// MSH 4: blocks "dim tag parametric n", then n tag lines, then n coordinate lines.
void nodes4(Reader& r, const std::vector<long long>& header, std::unordered_set<long long>& tags) {
  if (header.size() != 4) r.fail("$Nodes: expected 'blocks nodes min-tag max-tag'");
  std::string line;
  long long total = 0;
  for (long long b = 0; b < header[0]; ++b) {
    r.need(line, "$Nodes");
    const std::vector<long long> h = r.integers(line, "$Nodes block header");
    if (h.size() != 4 || h[0] < 0 || h[0] > 3 || h[2] < 0 || h[2] > 1 || h[3] < 0)
      r.fail("$Nodes: expected a block header 'dimension entity parametric count'");
    r.count(double(h[3]), "$Nodes block");
    std::vector<long long> block;
    for (long long k = 0; k < h[3]; ++k) {
      r.need(line, "$Nodes");
      const std::vector<long long> t = r.integers(line, "$Nodes tag");
      if (t.size() != 1 || t[0] < 1) r.fail("$Nodes: expected one positive node tag on the line");
      block.push_back(t[0]);
    }
    const std::size_t width = 3 + (h[2] ? std::size_t(h[0]) : 0);
    for (long long k = 0; k < h[3]; ++k) {
      r.need(line, "$Nodes");
      if (r.numbers(line, "$Nodes coordinates").size() != width)
        r.fail("$Nodes: expected " + std::to_string(width) + " coordinates on the line");
    }
    tags.insert(block.begin(), block.end());
    total += h[3];
  }
  if (total != header[1])
    r.fail("$Nodes: the blocks hold " + std::to_string(total) + " nodes, the header says " +
           std::to_string(header[1]));
}

// MSH 4: blocks "dim tag type n", then n lines "element-tag node-tags…".
void elements4(Reader& r, const std::vector<long long>& header, const std::unordered_set<long long>& tags) {
  if (header.size() != 4) r.fail("$Elements: expected 'blocks elements min-tag max-tag'");
  std::string line;
  long long total = 0;
  for (long long b = 0; b < header[0]; ++b) {
    r.need(line, "$Elements");
    const std::vector<long long> h = r.integers(line, "$Elements block header");
    if (h.size() != 4 || h[0] < 0 || h[0] > 3 || h[3] < 0)
      r.fail("$Elements: expected a block header 'dimension entity type count'");
    r.count(double(h[3]), "$Elements block");
    const int per = nodes_of_type(h[2]);
    for (long long k = 0; k < h[3]; ++k) {
      r.need(line, "$Elements");
      const std::vector<long long> e = r.integers(line, "$Elements");
      if (e.size() < 2 || (per > 0 && e.size() != std::size_t(per) + 1))
        r.fail("$Elements: expected an element tag and " +
               (per > 0 ? std::to_string(per) : std::string("its")) + " node tags on the line");
      for (std::size_t n = 1; n < e.size(); ++n)
        if (!tags.count(e[n])) r.fail("$Elements: node " + std::to_string(e[n]) + " is not in $Nodes");
    }
    total += h[3];
  }
  if (total != header[1])
    r.fail("$Elements: the blocks hold " + std::to_string(total) + " elements, the header says " +
           std::to_string(header[1]));
}

// MSH 2.2: n lines "tag x y z".
void nodes2(Reader& r, const std::vector<long long>& header, std::unordered_set<long long>& tags) {
  if (header.size() != 1) r.fail("$Nodes: expected the number of nodes");
  std::string line;
  for (long long k = 0; k < header[0]; ++k) {
    r.need(line, "$Nodes");
    const std::vector<double> v = r.numbers(line, "$Nodes");
    if (v.size() != 4 || !(v[0] >= 1 && v[0] <= 9e18) || v[0] != std::floor(v[0]))
      r.fail("$Nodes: expected 'tag x y z'");
    tags.insert((long long)v[0]);
  }
}

// MSH 2.2: n lines "tag type n-tags tags… node-tags…".
void elements2(Reader& r, const std::vector<long long>& header, const std::unordered_set<long long>& tags) {
  if (header.size() != 1) r.fail("$Elements: expected the number of elements");
  std::string line;
  for (long long k = 0; k < header[0]; ++k) {
    r.need(line, "$Elements");
    const std::vector<long long> e = r.integers(line, "$Elements");
    if (e.size() < 3 || e[2] < 0 || e[2] > (long long)e.size() || e.size() < std::size_t(3 + e[2]) + 1)
      r.fail("$Elements: expected 'tag type number-of-tags tags… nodes…'");
    const int per = nodes_of_type(e[1]);
    const std::size_t first = std::size_t(3 + e[2]);
    if (per > 0 && e.size() != first + std::size_t(per))
      r.fail("$Elements: expected " + std::to_string(per) + " node tags for element type " +
             std::to_string(e[1]));
    for (std::size_t n = first; n < e.size(); ++n)
      if (!tags.count(e[n])) r.fail("$Elements: node " + std::to_string(e[n]) + " is not in $Nodes");
  }
}

}  // namespace

void check_msh_file(std::istream& in, const std::string& path, std::uintmax_t file_bytes) {
  Reader r(in, path, file_bytes);
  std::string line;
  double version = 0.0;
  {
    int file_type = -1, data_size = 0;
    if (!r.next(line) || !(std::istringstream(line) >> version >> file_type >> data_size) ||
        !((version >= 2.2 && version < 3.0) || (version >= 4.0 && version < 5.0)) ||
        (file_type != 0 && file_type != 1) || data_size != 8) {
      r.fail(
          "$MeshFormat: expected 'version file-type data-size' (version 2.2 or 4.x, file type 0 or 1, size 8)");
    }
    if (!r.next(line) || line.rfind("$EndMeshFormat", 0) != 0) r.fail("expected $EndMeshFormat");
    if (file_type == 1) return;  // binary sections: gmsh's own checks
  }
  const bool v4 = version >= 4.0;
  std::unordered_set<long long> node_tags;
  bool have_nodes = false;
  while (r.next(line)) {
    if (line.empty() || line[0] != '$' || line.rfind("$End", 0) == 0) continue;
    // gmsh matches a section by its keyword's first characters, whatever follows on the line, so a
    // header such as "$PhysicalNames<bytes>" would be read as that section: the keyword must stand
    // alone on its line, as gmsh writes it.
    std::string section;
    for (const char* keyword : {"$PhysicalNames", "$Entities", "$Nodes", "$Elements"})
      if (line.rfind(keyword, 0) == 0) section = keyword;
    if (section.empty()) continue;
    if (line != section) r.fail("expected " + section + " alone on its line");
    r.need(line, section + " (its header line)");
    const std::vector<double> counts = r.numbers(line, section + " header");
    if (counts.empty()) r.fail(section + ": expected counts on its header line");
    for (double v : counts) r.count(v, section);
    if (section == "$PhysicalNames") {
      physical_names(r, (long long)counts[0]);
    } else if (section == "$Nodes") {
      (v4 ? nodes4 : nodes2)(r, r.integers(line, "$Nodes header"), node_tags);
      have_nodes = true;
    } else if (section == "$Elements") {
      if (!have_nodes) r.fail("$Elements before $Nodes");
      (v4 ? elements4 : elements2)(r, r.integers(line, "$Elements header"), node_tags);
    }
  }
}

}  // namespace brash::fem
