#pragma once
// Neighbour search: a cell list sorts the particles spatially and finds every pair closer than
// R_i + R_j + skin; the resulting Verlet (half) list is reused until some particle has moved more
// than half the skin since the build (docs/design/ARCHITECTURE.md "Data"; Allen & Tildesley, ch. 5).
#include <array>
#include <cstdint>
#include <vector>

#include "brash/dem/types.h"

#include <cmath>

namespace brash::dem {

// Periodic axes of a box (domain.periodic): a particle leaving one face re-enters at the other, and
// pairs meet across the faces at their minimum image.
struct Periodic {
  std::array<bool, 3> on{false, false, false};
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // the box's bounds along the periodic axes
  bool any() const { return on[0] || on[1] || on[2]; }
  // The whole box lengths that bring each periodic component of d into [−L/2, L/2]: the minimum
  // image of x_j seen from x_i is x_j + image_shift(x_j − x_i).
  Vec3 image_shift(const Vec3& d) const {
    Vec3 s = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
      if (on[a]) s[a] = -(hi[a] - lo[a]) * std::round(d[a] / (hi[a] - lo[a]));
    return s;
  }
  // The shift by whole box lengths that brings x into [lo, hi) along the periodic axes.
  Vec3 wrap_shift(const Vec3& x) const {
    Vec3 s = Vec3::Zero();
    for (int a = 0; a < 3; ++a)
      if (on[a]) s[a] = -(hi[a] - lo[a]) * std::floor((x[a] - lo[a]) / (hi[a] - lo[a]));
    return s;
  }
};

// A uniform grid over the particles' bounding box; cells at least `min_cell` wide, and widened so
// the grid never has more than a few cells per particle (a particle flung far away cannot make it
// huge).
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double cell = 1.0;
  int nx = 1, ny = 1, nz = 1;

  static CellGrid fit(const std::vector<Vec3>& x, double min_cell);
  std::int64_t n_cells() const { return std::int64_t(nx) * ny * nz; }
  void coords(const Vec3& p, int& ix, int& iy, int& iz) const;
  std::int64_t index(int ix, int iy, int iz) const {
    return ix + std::int64_t(nx) * (iy + std::int64_t(ny) * iz);
  }
};

// Stable counting sort of the particles by cell: order[k] is the old index of new index k. The
// cells are ordered with the axis of fewest cells fastest and that of most cells slowest, the two
// slower axes in tiles of kTile × kTile cells (tile after tile, the slowest axis's tiles slowest;
// the same order within a tile).
constexpr int kTile = 32;
std::vector<int> spatial_order(const std::vector<Vec3>& x, const CellGrid& grid);

class NeighborList {
 public:
  // Pairs (i < j) with |x_i − x_j| < R_i + R_j + skin, in an order that depends only on the input.
  // The particles should already be in spatial_order for cache locality (not needed for correctness).
  // `grid`: a grid already fitted to x with cells ≥ 2·R_max + skin (the one the spatial sort used);
  // nullptr fits a new one. `group`: particles with the same group ≥ 0 make no pair (the spheres of
  // one rigid body); nullptr or −1: no exclusion. `periodic`: pairs across the periodic faces too,
  // at their minimum image (`shift`); each periodic axis must hold three cells of 2·R_max + skin
  // (std::invalid_argument otherwise).
  void build(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
             const CellGrid* grid = nullptr, const std::vector<int>* group = nullptr,
             const Periodic* periodic = nullptr);

  std::size_t n_pairs() const { return first.size(); }
  std::vector<int> first, second;  // the pair's two particle indices, first < second
  // Periodic only (else empty): per pair the whole box lengths to add to x[second] − x[first].
  std::vector<Vec3> shift;

  // Pairs are stored row by row: those with first == i are row_start[i] … row_start[i+1]−1.
  std::vector<int> row_start;  // size n+1
  // For each particle, the pairs in which it is the second particle, in pair order.
  std::vector<int> second_offsets;  // size n+1
  std::vector<int> second_pairs;

  CellGrid grid;
};

// Brute-force O(n²) pair search with the same criterion (tests).
std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Vec3>& x,
                                                   const std::vector<double>& radius, double skin);

}  // namespace brash::dem
