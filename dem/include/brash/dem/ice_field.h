#pragma once
// Ice bodies built from a simple-cubic (or, for level sheets, hexagonal) lattice of spheres (docs/design/PHYSICS.md §1 "Represented volume", §1.2):
// a broken floe field (a Voronoi tessellation of the region, cells shrunk and thinned to the requested
// concentration and floe sizes) or a level sheet filling the region; each filled with lattice spheres
// in `layers` layers and bonded within the floe. Reproducible from the seed.
//
// The lattice is one grid per body, anchored at the region's lower corner (cell centres at
// x0 + (i + ½)·2R, y0 + (j + ½)·2R): a cell belongs to at most one floe, so floes never overlap, and
// concentration is counted exactly in lattice cells.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "brash/dem/dem_system.h"

namespace brash::dem {

using Vec2 = Eigen::Vector2d;

struct Region2 {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  double area() const { return (x1 - x0) * (y1 - y0); }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// A lattice column (x, y of its centre) that may not hold ice (the structure, a wall).
using ColumnBlocked = std::function<bool(double x, double y)>;

struct FloeFieldSpec {
  Region2 region;
  double cell = 0.0;                // lattice pitch 2R, m
  double concentration = 0.7;       // lattice cell area / region area, in (0, 1)
  double d_min = 0.5, d_max = 2.0;  // floe equivalent-area diameters, m
  double exponent = 0.0;            // 0: uniform in d; > 0: N(>d) ∝ d^−exponent on [d_min, d_max]
  std::uint64_t seed = 1;
  ColumnBlocked blocked;  // may be empty
};

struct Floe {
  std::vector<std::array<int, 2>> cells;  // lattice indices (i, j)
  std::vector<Vec2> polygon;              // the shrunk Voronoi cell (counter-clockwise)
  double polygon_area = 0.0;
  double diameter(double cell) const;  // equivalent-area diameter of the lattice cells
};

struct FloeField {
  std::vector<Floe> floes;
  // The cells' lattice: simple-cubic (square in plan, pitch 2R), or hexagonal (a triangular lattice
  // in plan: rows √3·R apart, every other row shifted by R, each cell's six neighbours 2R away;
  // level sheets only; docs/ice-bodies.md "Hexagonal packing").
  bool hexagonal = false;
  double ice_fraction = 0.0;      // lattice cell area / region area
  double polygon_fraction = 0.0;  // floe polygon area / region area
  std::int64_t n_cells = 0;
};

// Clipped Voronoi cells of the seeds in the rectangle (counter-clockwise; one per seed, in seed order),
// from Boost.Polygon's Voronoi diagram (cell neighbours) and half-plane clipping.
std::vector<std::vector<Vec2>> voronoi_cells(const std::vector<Vec2>& seeds, const Region2& region);
// Power (Laguerre) cells of seeds with radii r_i, clipped to the region: the points nearer seed i in
// power distance |x − s_i|² − r_i² than any other, so two discs that do not overlap are split at
// their tangent line (a Voronoi bisector would cut a large disc beside a small one at the midpoint).
// Each seed is clipped against the seeds within 2·(r_i + r_max) + `reach` of it.
std::vector<std::vector<Vec2>> power_cells(const std::vector<Vec2>& seeds, const std::vector<double>& radii,
                                           const Region2& region, double reach);

// Throws std::invalid_argument (with what was asked and what is reachable) when the concentration cannot
// be met with floes in the size range.
FloeField generate_broken_field(const FloeFieldSpec& spec);
// Every unblocked lattice cell of the region, one floe; `hexagonal`: on the hexagonal lattice, the
// cells whose hexagons' inscribed circles lie in the region.
FloeField generate_level_sheet(const Region2& region, double cell, const ColumnBlocked& blocked,
                               bool hexagonal = false);

struct LatticeBodySpec {
  double radius = 0.0;  // R = thickness / (2·layers)
  int layers = 2;
  double z_bottom = 0.0;   // bottom of the lowest layer
  double density = 910.0;  // mass ρ·V_c and inertia per sphere (the cell's, cell_shape.h)
  int material = 0;
  Vec3 velocity = Vec3::Zero();
  bool bonded = true;  // bond the face neighbours within each floe (six, or eight on a hexagonal sheet)
  // Each floe one rigid body (its spheres `rigid`): the face neighbours are requested as bonds all
  // the same, which the system turns into covered faces (DemSystem::bodies), whatever `bonded` says.
  bool rigid = false;
  int bond_params = 0;
  ParticleId first_id = 0;
  int first_floe = 0;  // floe numbers continue across bodies
  // A turned lattice (generate_turned_level_sheet): its cells' centres and axes turned by `angle` (rad)
  // about the z axis through `pivot`; 0 = the lattice along x and y.
  double angle = 0.0;
  Vec2 pivot = Vec2::Zero();
  // A sheet that closes on itself across periodic faces (turned or not): period[a] = the lattice
  // step (Δi, Δj) from a cell to its image one box length further along world axis a (Δj even on the
  // hexagonal lattice, whose odd rows are shifted),
  // {0, 0} = open along a. A face neighbour missing beyond such a face is its image's cell; of two
  // cells one period apart (both on the region's closed edges) the upper is left out.
  std::array<std::array<int, 2>, 2> period{};
  Region2 faces;  // with a period: the region in the world frame, its edges the periodic faces
};

struct LatticeBody {
  std::vector<SphereInit> spheres;  // in generation order: floes, cells, layers (bottom up)
  std::vector<BondRequest> bonds;
};

// A level sheet on a lattice turned by `angle` (rad) about the region's centre: the cells of the turned
// lattice whose centres lie in `region` and are not blocked. Their indices (i, j) are those of the
// returned field's `lattice_region`, a region of the turned frame; build_lattice_body with that region,
// spec.angle = angle and spec.pivot = the region's centre places them.
struct TurnedSheet {
  FloeField field;
  Region2 lattice_region;
  Vec2 pivot = Vec2::Zero();
};
// `closed` (world x, y): the sheet closes across those faces of the region (LatticeBodySpec::period);
// its centres are then taken on [lo, hi) along them, and a hexagonal sheet is every lattice cell whose
// centre lies in the region. Every sheet closed across a face is built with this function, at θ = 0
// too (there a square sheet is generate_level_sheet's, cell for cell).
TurnedSheet generate_turned_level_sheet(const Region2& region, double cell, const ColumnBlocked& blocked,
                                        double angle, bool hexagonal = false,
                                        std::array<bool, 2> closed = {false, false});

LatticeBody build_lattice_body(const FloeField& field, const Region2& region, const LatticeBodySpec& spec);
// Adds the body's spheres and bonds to a system before initialize().
void add_lattice_body(DemSystem& system, const LatticeBody& body);

// Centre of lattice cell (i, j): square, or hexagonal (row j at y0 + R + j·√3·R, odd rows shifted by R).
inline Vec2 lattice_centre(const Region2& r, double cell, int i, int j, bool hexagonal = false) {
  if (hexagonal)
    return Vec2(r.x0 + (i + 0.5 + 0.5 * (j & 1)) * cell, r.y0 + (0.5 + 0.5 * std::sqrt(3.0) * j) * cell);
  return Vec2(r.x0 + (i + 0.5) * cell, r.y0 + (j + 0.5) * cell);
}

// Portable pseudo-random numbers (splitmix64): the same field from the same seed on any platform.
class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  std::uint64_t state() const { return s_; }
  void set_state(std::uint64_t s) { s_ = s; }

 private:
  std::uint64_t s_;
};

}  // namespace brash::dem
