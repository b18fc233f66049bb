// The Verlet list finds exactly the pairs that brute force finds, over random sets and across
// rebuilds of a moving system.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <random>
#include <set>

#include "brash/dem/dem_system.h"
#include "brash/dem/neighbor_list.h"

using namespace brash::dem;

namespace {
std::set<std::pair<int, int>> as_set(const NeighborList& l) {
  std::set<std::pair<int, int>> s;
  for (std::size_t p = 0; p < l.n_pairs(); ++p) s.insert({l.first[p], l.second[p]});
  return s;
}
}  // namespace

TEST(NeighborList, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 50 + trial * 37;
    std::uniform_real_distribution<double> pos(-1.0, 1.0 + trial * 0.1), rad(0.01, 0.08);
    std::vector<Vec3> x(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i) {
      x[i] = Vec3(pos(rng), pos(rng), trial % 3 == 0 ? 0.0 : pos(rng));  // some sets flat
      r[i] = rad(rng);
    }
    if (trial == 5) x[3] = Vec3(1e4, -1e4, 50.0);  // a far outlier must not blow up the grid
    const double skin = 0.02;
    NeighborList list;
    list.build(x, r, skin);
    const auto brute = brute_force_pairs(x, r, skin);
    const std::set<std::pair<int, int>> want(brute.begin(), brute.end());
    EXPECT_EQ(as_set(list), want) << "trial " << trial;
    EXPECT_LE(list.grid.n_cells(), std::max<std::int64_t>(64, 2 * n) * 2);
    // Rows and second-role adjacency: each pair appears once in each.
    ASSERT_EQ(list.row_start.size(), std::size_t(n + 1));
    EXPECT_EQ(std::size_t(list.row_start[n]), list.n_pairs());
    EXPECT_EQ(list.second_pairs.size(), list.n_pairs());
    for (int i = 0; i < n; ++i)
      for (int p = list.row_start[i]; p < list.row_start[i + 1]; ++p) EXPECT_EQ(list.first[p], i);
    for (int i = 0; i < n; ++i)
      for (int e = list.second_offsets[i]; e < list.second_offsets[i + 1]; ++e)
        EXPECT_EQ(list.second[list.second_pairs[e]], i);
  }
}

TEST(NeighborList, SpatialOrderIsAPermutation) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(500);
  for (auto& p : x) p = Vec3(u(rng), u(rng), u(rng));
  const CellGrid g = CellGrid::fit(x, 0.1);
  std::vector<int> order = spatial_order(x, g);
  std::sort(order.begin(), order.end());
  for (int i = 0; i < 500; ++i) EXPECT_EQ(order[i], i);
}

// The order's contract (neighbor_list.h): the axis with the fewest cells runs fastest, the one with
// the most slowest. A sheet 20 × 10 × 3 cells (narrower than a tile: one tile holds it) with one
// point per cell, given in x-fastest order: the three points of each column (z) come together, the
// columns run along y (10 cells) within a slab of constant x (20 cells), and the slabs in x order.
TEST(NeighborList, SpatialOrderRunsAlongTheAxisOfFewestCellsFastest) {
  std::vector<Vec3> x;
  for (int iz = 0; iz < 3; ++iz)
    for (int iy = 0; iy < 10; ++iy)
      for (int ix = 0; ix < 20; ++ix) x.emplace_back(0.1 * ix + 0.05, 0.1 * iy + 0.05, 0.1 * iz + 0.05);
  const CellGrid g = CellGrid::fit(x, 0.1);
  ASSERT_EQ(g.nx, 20);
  ASSERT_EQ(g.ny, 10);
  ASSERT_EQ(g.nz, 3);
  const std::vector<int> order = spatial_order(x, g);
  for (int k = 0; k < int(order.size()); ++k) {
    int ix, iy, iz;
    g.coords(x[order[k]], ix, iy, iz);
    EXPECT_EQ(iz, k % 3) << k;
    EXPECT_EQ(iy, (k / 3) % 10) << k;
    EXPECT_EQ(ix, k / 30) << k;
  }
}

// The tiles (neighbor_list.h, kTile): a sheet of about (2 kTile + 3) × (kTile + 5) × 2 cells
// (x, y, z), points on a 0.1 m lattice given in x-fastest order. Expected, from the contract's words
// by a stable sort (not the counting sort under test): z fastest (fewest cells), then y, then x
// (most cells), in tiles of kTile × kTile cells over y and x; tile after tile, in y within a row of
// tiles across y and the rows in x order; cut at the grid's edge; ties in input order.
TEST(NeighborList, SpatialOrderRunsTileAfterTile) {
  const int nx = 2 * kTile + 3, ny = kTile + 5, nz = 2;
  std::vector<Vec3> x;
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) x.emplace_back(0.1 * ix + 0.05, 0.1 * iy + 0.05, 0.1 * iz + 0.05);
  const CellGrid g = CellGrid::fit(x, 0.1);
  ASSERT_GT(g.nx, 2 * kTile);  // three tiles across x
  ASSERT_GT(g.ny, kTile);      // two across y
  ASSERT_LT(g.nz, g.ny);
  std::vector<std::array<int, 5>> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    int ix, iy, iz;
    g.coords(x[i], ix, iy, iz);
    key[i] = {ix / kTile, iy / kTile, ix, iy, iz};
  }
  std::vector<int> expected(x.size());
  std::iota(expected.begin(), expected.end(), 0);
  std::stable_sort(expected.begin(), expected.end(), [&](int a, int b) { return key[a] < key[b]; });
  EXPECT_EQ(spatial_order(x, g), expected);
}

// A moving gas: at every rebuild the list equals brute force on the new positions, and between
// rebuilds every touching pair is in the list (the half-skin criterion holds).
TEST(NeighborList, CorrectAcrossRebuildsOfAMovingSystem) {
  Material m;
  m.name = "m";
  m.density = 1000;
  m.youngs_modulus = 1e7;
  m.poisson_ratio = 0.3;
  m.restitution = 0.8;
  m.friction = 0.3;
  DemSettings s;
  s.gravity = Vec3::Zero();
  DemSystem sys({m}, s);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.2, 0.2), v(-1.0, 1.0);
  int id = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) {
        SphereInit p;
        p.id = id++;
        p.position = Vec3(0.03 * i, 0.03 * j, 0.03 * k);
        p.velocity = Vec3(v(rng), v(rng), v(rng));
        p.radius = 0.01;
        p.mass = 1000 * 4.18879e-6;
        p.inertia = 0.4 * p.mass * 1e-4;
        sys.add_sphere(p);
      }
  sys.add_wall(Wall{Vec3(0, 0, -0.05), Vec3::UnitZ(), 0});
  sys.set_dt(2e-5);
  sys.initialize();
  std::int64_t rebuilds = sys.n_rebuilds();
  int checked = 0;
  for (int step = 0; step < 3000; ++step) {
    sys.step();
    const auto& P = sys.particles();
    if (sys.n_rebuilds() != rebuilds) {
      rebuilds = sys.n_rebuilds();
      const auto brute = brute_force_pairs(P.x, P.radius, sys.skin());
      const std::set<std::pair<int, int>> want(brute.begin(), brute.end());
      ASSERT_EQ(as_set(sys.neighbor_list()), want);
      ++checked;
    }
    if (step % 100 == 0) {
      const auto touching = brute_force_pairs(P.x, P.radius, 0.0);
      const auto listed = as_set(sys.neighbor_list());
      for (const auto& pr : touching) ASSERT_TRUE(listed.count(pr)) << "a touching pair is missing";
    }
  }
  EXPECT_GT(checked, 3);
}
