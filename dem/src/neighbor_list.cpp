// Cell list + Verlet list (see neighbor_list.h).
#include "brash/dem/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "brash/dem/parallel.h"

namespace brash::dem {

CellGrid CellGrid::fit(const std::vector<Vec3>& x, double min_cell) {
  CellGrid g;
  if (x.empty()) return g;
  Vec3 lo = x[0], hi = x[0];
  for (const Vec3& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 span = (hi - lo).cwiseMax(Vec3::Constant(1e-300));
  double cell = std::max(min_cell, 1e-300);
  // At most ~2 cells per particle (and at least 64 allowed) so memory stays bounded.
  const double max_cells = std::max(64.0, 2.0 * double(x.size()));
  auto count = [&](double c) {
    return (std::floor(span.x() / c) + 1) * (std::floor(span.y() / c) + 1) * (std::floor(span.z() / c) + 1);
  };
  while (count(cell) > max_cells) cell *= 1.25;
  g.origin = lo;
  g.cell = cell;
  g.nx = int(std::floor(span.x() / cell)) + 1;
  g.ny = int(std::floor(span.y() / cell)) + 1;
  g.nz = int(std::floor(span.z() / cell)) + 1;
  return g;
}

void CellGrid::coords(const Vec3& p, int& ix, int& iy, int& iz) const {
  const Vec3 r = (p - origin) / cell;
  ix = std::clamp(int(std::floor(r.x())), 0, nx - 1);
  iy = std::clamp(int(std::floor(r.y())), 0, ny - 1);
  iz = std::clamp(int(std::floor(r.z())), 0, nz - 1);
}

std::vector<int> spatial_order(const std::vector<Vec3>& x, const CellGrid& grid) {
  const std::size_t n = x.size();
  // Cells by an index whose fastest axis has the fewest cells and whose slowest has the most (ties:
  // z, y, x from fastest), with the two slower axes cut into tiles of kTile × kTile cells: tile after
  // tile (the slowest axis's tiles slowest), and within a tile the same order. For ice, a sheet a
  // few spheres thick, the spheres of a column lie together (with x fastest and z slowest each
  // layer came whole, and every bond or contact between layers joined particles n/layers apart:
  // docs/performance.md, "Particles in column order"); the threads' shares are runs of tiles
  // across the sheet's longest side. The tiles keep a fixed block's share of pairs reaching into
  // other blocks at any size (docs/performance.md, "Particles in tiles"); without them a block was
  // part of one line of columns, and every pair across lines left it.
  const int counts[3] = {grid.nx, grid.ny, grid.nz};
  int axes[3] = {2, 1, 0};  // fastest first
  std::stable_sort(axes, axes + 3, [&](int a, int b) { return counts[a] < counts[b]; });
  // Tiles no wider than the grid (a sheet one cell wide keeps its exact cell count), so the keys
  // number less than 4× the cells (CellGrid::fit keeps those at most max(64, 2n)).
  const std::int64_t c0 = counts[axes[0]];
  const std::int64_t w1 = std::min(kTile, counts[axes[1]]), w2 = std::min(kTile, counts[axes[2]]);
  const std::int64_t tiles1 = (counts[axes[1]] + w1 - 1) / w1;
  const std::int64_t tiles2 = (counts[axes[2]] + w2 - 1) / w2;
  const std::int64_t keys = tiles2 * tiles1 * w1 * w2 * c0;
  std::vector<std::int64_t> key(n);
  std::vector<int> count(std::size_t(keys) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    grid.coords(x[i], c[0], c[1], c[2]);
    const std::int64_t a1 = c[axes[1]], a2 = c[axes[2]];
    const std::int64_t tile = (a2 / w2) * tiles1 + a1 / w1;
    key[i] = ((tile * w2 + a2 % w2) * w1 + a1 % w1) * c0 + c[axes[0]];
    ++count[std::size_t(key[i]) + 1];
  }
  for (std::int64_t k = 0; k < keys; ++k) count[std::size_t(k) + 1] += count[std::size_t(k)];
  std::vector<int> order(n);
  for (std::size_t i = 0; i < n; ++i) order[count[std::size_t(key[i])]++] = int(i);
  return order;
}

namespace {

// The cells the pair search bins into: the fitted grid's cubes, and along a periodic axis the box
// cut into n ≥ 3 equal cells that wrap around.
struct Bins {
  Vec3 origin = Vec3::Zero();
  double size[3] = {1.0, 1.0, 1.0};
  int n[3] = {1, 1, 1};
  bool wrap[3] = {false, false, false};

  void coords(const Vec3& p, int c[3]) const {
    for (int a = 0; a < 3; ++a) {
      const int k = int(std::floor((p[a] - origin[a]) / size[a]));
      c[a] = wrap[a] ? ((k % n[a]) + n[a]) % n[a] : std::clamp(k, 0, n[a] - 1);
    }
  }
  std::int64_t index(const int c[3]) const {
    return c[0] + std::int64_t(n[0]) * (c[1] + std::int64_t(n[1]) * c[2]);
  }
  std::int64_t count() const { return std::int64_t(n[0]) * n[1] * n[2]; }
};

Bins make_bins(const CellGrid& grid, const Periodic* periodic, double min_cell, std::size_t n_particles) {
  Bins b;
  b.origin = grid.origin;
  b.size[0] = b.size[1] = b.size[2] = grid.cell;
  b.n[0] = grid.nx, b.n[1] = grid.ny, b.n[2] = grid.nz;
  if (!periodic) return b;
  for (int a = 0; a < 3; ++a) {
    if (!periodic->on[a]) continue;
    const double L = periodic->hi[a] - periodic->lo[a];
    const double fit = std::floor(L / min_cell);
    const int cells = fit < 1e9 ? int(fit) : 1000000000;  // the budget below brings it down
    if (!(fit >= 3.0))
      throw std::invalid_argument("periodic box " + std::to_string(L) + " m long along axis " +
                                  std::to_string(a) + ": it must hold three neighbour cells of " +
                                  std::to_string(min_cell) + " m");
    b.origin[a] = periodic->lo[a];
    b.n[a] = cells;
    b.wrap[a] = true;
  }
  // As CellGrid::fit: at most ~2 cells per particle (at least 64), so a box far larger than the ice
  // cannot make the grid huge; wider cells only cost more candidate pairs.
  const double budget = std::max(64.0, 2.0 * double(n_particles));
  for (int a = 0; a < 3; ++a) {
    if (!b.wrap[a]) continue;
    while (double(b.n[0]) * b.n[1] * b.n[2] > budget && b.n[a] > 3) b.n[a] = std::max(3, b.n[a] / 2);
  }
  for (int a = 0; a < 3; ++a)
    if (b.wrap[a]) b.size[a] = (periodic->hi[a] - periodic->lo[a]) / b.n[a];
  return b;
}

}  // namespace

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& radius, double skin,
                         const CellGrid* fitted, const std::vector<int>* group, const Periodic* periodic) {
  const int n = int(x.size());
  double r_max = 0.0;
  for (double r : radius) r_max = std::max(r_max, r);
  grid = fitted ? *fitted : CellGrid::fit(x, 2.0 * r_max + skin);
  if (periodic && !periodic->any()) periodic = nullptr;
  const Bins bins = make_bins(grid, periodic, std::max(grid.cell, 2.0 * r_max + skin), x.size());

  // Particles of each cell (in index order).
  std::vector<int> cell_of(n);
  std::vector<int> cell_start(std::size_t(bins.count()) + 1, 0);
  for (int i = 0; i < n; ++i) {
    int c[3];
    bins.coords(x[i], c);
    cell_of[i] = int(bins.index(c));
    ++cell_start[cell_of[i] + 1];
  }
  for (std::int64_t c = 0; c < bins.count(); ++c) cell_start[c + 1] += cell_start[c];
  std::vector<int> cell_members(n);
  {
    std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
    for (int i = 0; i < n; ++i) cell_members[fill[cell_of[i]]++] = i;
  }

  // Two passes over the particles (count, then fill) so the pair order does not depend on threads.
  // emit(j, s): s = the shift of x[j]'s minimum image (zero without periodic axes).
  auto visit = [&](int i, auto&& emit) {
    int ci[3];
    bins.coords(x[i], ci);
    for (int dz = -1; dz <= 1; ++dz) {
      int c[3];
      c[2] = ci[2] + dz;
      if (bins.wrap[2])
        c[2] = (c[2] + bins.n[2]) % bins.n[2];
      else if (c[2] < 0 || c[2] >= bins.n[2])
        continue;
      for (int dy = -1; dy <= 1; ++dy) {
        c[1] = ci[1] + dy;
        if (bins.wrap[1])
          c[1] = (c[1] + bins.n[1]) % bins.n[1];
        else if (c[1] < 0 || c[1] >= bins.n[1])
          continue;
        for (int dx = -1; dx <= 1; ++dx) {
          c[0] = ci[0] + dx;
          if (bins.wrap[0])
            c[0] = (c[0] + bins.n[0]) % bins.n[0];
          else if (c[0] < 0 || c[0] >= bins.n[0])
            continue;
          const std::int64_t cell = bins.index(c);
          for (int k = cell_start[cell]; k < cell_start[cell + 1]; ++k) {
            const int j = cell_members[k];
            if (j <= i) continue;
            if (group && (*group)[i] >= 0 && (*group)[i] == (*group)[j]) continue;
            const double cut = radius[i] + radius[j] + skin;
            const Vec3 s = periodic ? periodic->image_shift(x[j] - x[i]) : Vec3::Zero();
            if (((x[j] + s) - x[i]).squaredNorm() < cut * cut) emit(j, s);
          }
        }
      }
    }
  };
  std::vector<int> row(n + 1, 0);
  parallel_region(n > kParallelMin, [&] {
#pragma omp for schedule(dynamic, 256)
    for (int i = 0; i < n; ++i) {
      int c = 0;
      visit(i, [&](int, const Vec3&) { ++c; });
      row[i + 1] = c;
    }
  });
  for (int i = 0; i < n; ++i) row[i + 1] += row[i];
  first.assign(row[n], 0);
  second.assign(row[n], 0);
  shift.assign(periodic ? std::size_t(row[n]) : 0, Vec3::Zero());
  parallel_region(n > kParallelMin, [&] {
#pragma omp for schedule(dynamic, 256)
    for (int i = 0; i < n; ++i) {
      int k = row[i];
      visit(i, [&](int j, const Vec3& s) {
        first[k] = i;
        second[k] = j;
        if (periodic) shift[std::size_t(k)] = s;
        ++k;
      });
      // Sort each row by j so the order is independent of the cell scan order as well (with its
      // shifts: a pair has one minimum image, the box holding three cells).
      if (!periodic) {
        std::sort(second.begin() + row[i], second.begin() + row[i + 1]);
      } else {
        static thread_local std::vector<std::pair<int, Vec3>> r;  // one per thread, not per row
        r.clear();
        for (int p = row[i]; p < row[i + 1]; ++p) r.emplace_back(second[p], shift[std::size_t(p)]);
        std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (int p = row[i]; p < row[i + 1]; ++p)
          second[p] = r[std::size_t(p - row[i])].first,
          shift[std::size_t(p)] = r[std::size_t(p - row[i])].second;
      }
    }
  });

  // Rows: the pairs whose first particle is i are row_start[i] … row_start[i+1]−1 (built row by row).
  row_start = std::move(row);
  // Second-role adjacency in pair order: the pairs whose second particle is i.
  const int n_pairs = int(first.size());
  second_offsets.assign(n + 1, 0);
  for (int p = 0; p < n_pairs; ++p) ++second_offsets[second[p] + 1];
  for (int i = 0; i < n; ++i) second_offsets[i + 1] += second_offsets[i];
  second_pairs.assign(second_offsets[n], 0);
  std::vector<int> fill(second_offsets.begin(), second_offsets.end() - 1);
  for (int p = 0; p < n_pairs; ++p) second_pairs[fill[second[p]]++] = p;
}

std::vector<std::pair<int, int>> brute_force_pairs(const std::vector<Vec3>& x,
                                                   const std::vector<double>& radius, double skin) {
  std::vector<std::pair<int, int>> out;
  const int n = int(x.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double cut = radius[i] + radius[j] + skin;
      if ((x[j] - x[i]).squaredNorm() < cut * cut) out.emplace_back(i, j);
    }
  }
  return out;
}

}  // namespace brash::dem
