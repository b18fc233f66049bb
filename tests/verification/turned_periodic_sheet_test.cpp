// Sheets closed across a periodic face, along the axes or turned (LatticeBodySpec::period,
// docs/ice-bodies.md "Periodic sheets"). Along y the box is a lattice vector: on the square lattice
// n·2R unturned, n·2R·√2 turned by 45°, (2·2R, 1·2R)·n turned by atan(1/2); on the hexagonal lattice
// (rows √3·R apart, odd rows shifted by R) an even number of rows unturned, n·2R turned by 90° (its
// shifted rows then meet at the seam), and the row-pair step (m, 2m) turned by 30°. Identities of the
// closed lattice:
// - every bond joins face neighbours: its length at the minimum image is 2R (1e-9);
// - no two cells coincide across the face: any two spheres of a layer are at least 2R apart at the
//   minimum image (of a cell and its image one box length on, exactly one is made);
// - every cell more than three cells from the open x edges has its four (square) or six (hexagonal)
//   in-plane neighbours, the ones across the face included, and one neighbour in the other layer.
// With the period zeroed (an open sheet) the cells at the face miss neighbours: the control.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "brash/dem/ice_field.h"

using namespace brash::dem;

namespace {

constexpr double kCell = 0.1, kR = 0.05;

struct Sheet {
  LatticeBody body;
  double width = 0.0;
  int neighbours = 4;  // in-plane face neighbours of an interior cell
};

// A 2 m long sheet (x) across a y box of width W, its lattice turned by `deg`; closed along y with the
// lattice step `step` (the box length turned back into the lattice's frame), or open.
Sheet make_sheet(bool hex, double deg, double W, std::array<int, 2> step, bool closed) {
  const double th = deg * M_PI / 180.0;
  const Region2 region{-1.0, 1.0, -0.5 * W, 0.5 * W};
  LatticeBodySpec b;
  b.radius = kR;
  b.layers = 2;
  b.bonded = true;
  if (closed) {
    b.period[1] = step;
    b.faces = region;
  }
  Sheet s;
  s.width = W;
  s.neighbours = hex ? 6 : 4;
  if (th == 0.0 && !closed) {
    s.body = build_lattice_body(generate_level_sheet(region, kCell, {}, hex), region, b);
  } else {
    const TurnedSheet t = generate_turned_level_sheet(region, kCell, {}, th, hex, {false, closed});
    b.angle = th;
    b.pivot = t.pivot;
    s.body = build_lattice_body(t.field, t.lattice_region, b);
  }
  return s;
}

// A square sheet across a y box of `n` lattice steps (p, q), turned by atan2(q, p).
Sheet sheet(int p, int q, int n, bool closed) {
  return make_sheet(false, std::atan2(double(q), double(p)) * 180.0 / M_PI, n * std::hypot(p, q) * kCell,
                    {n * q, n * p}, closed);
}

Vec3 min_image(Vec3 d, double W) {
  d.y() -= W * std::round(d.y() / W);
  return d;
}

struct Census {
  double worst_length = 0.0;  // largest |L − 2R| over the bonds
  double closest = 1e9;       // smallest distance of two spheres in a layer
  int interior = 0, short_of_neighbours = 0;
};

Census census(const Sheet& s) {
  const auto& sp = s.body.spheres;
  Census c;
  std::vector<int> in_plane(sp.size(), 0), across(sp.size(), 0);
  for (const BondRequest& b : s.body.bonds) {
    const Vec3 d = min_image(sp[std::size_t(b.b)].position - sp[std::size_t(b.a)].position, s.width);
    c.worst_length = std::max(c.worst_length, std::abs(d.norm() - kCell));
    auto& count = std::abs(d.z()) > 0.5 * kCell ? across : in_plane;
    ++count[std::size_t(b.a)];
    ++count[std::size_t(b.b)];
  }
  for (std::size_t i = 0; i < sp.size(); ++i)
    for (std::size_t j = i + 1; j < sp.size(); ++j)
      if (std::abs(sp[i].position.z() - sp[j].position.z()) < 1e-9)
        c.closest = std::min(c.closest, min_image(sp[j].position - sp[i].position, s.width).norm());
  for (std::size_t i = 0; i < sp.size(); ++i) {
    if (std::abs(sp[i].position.x()) > 1.0 - 3.0 * kCell) continue;
    ++c.interior;
    if (in_plane[i] != s.neighbours || across[i] != 1) ++c.short_of_neighbours;
  }
  return c;
}

}  // namespace

TEST(TurnedPeriodicSheet, ClosedSquareLatticesHaveEveryNeighbourAcrossTheFace) {
  struct Case {
    int p, q, n;
  };
  for (const Case k : {Case{1, 0, 20}, Case{1, 1, 14}, Case{2, 1, 8}}) {
    const Census closed = census(sheet(k.p, k.q, k.n, true));
    const Census open = census(sheet(k.p, k.q, k.n, false));
    SCOPED_TRACE("lattice step (" + std::to_string(k.p) + ", " + std::to_string(k.q) + ")");
    std::printf("step (%d, %d): %zu spheres (open %zu), interior %d, open short %d of %d, closest %.6f\n",
                k.p, k.q, sheet(k.p, k.q, k.n, true).body.spheres.size(),
                sheet(k.p, k.q, k.n, false).body.spheres.size(), closed.interior, open.short_of_neighbours,
                open.interior, closed.closest);
    EXPECT_LT(closed.worst_length, 1e-9 * kCell);
    EXPECT_GT(closed.closest, kCell * (1.0 - 1e-9));
    EXPECT_GT(closed.interior, 100);
    EXPECT_EQ(closed.short_of_neighbours, 0);
    EXPECT_GT(open.short_of_neighbours, 10) << "the control: an open sheet misses neighbours at the face";
  }
}

// Hexagonal sheets: 12 row pairs unturned (W = 12·√3·2R), 20 columns turned by 90° (W = 20·2R), and
// the row-pair step (5, 10) turned by 30° (W = 10·2R).
TEST(TurnedPeriodicSheet, ClosedHexagonalLatticesHaveEveryNeighbourAcrossTheFace) {
  struct Case {
    double deg, W;
    std::array<int, 2> step;
  };
  for (const Case k : {Case{0.0, 12 * std::sqrt(3.0) * kCell, {0, 24}}, Case{90.0, 20 * kCell, {20, 0}},
                       Case{30.0, 10 * kCell, {5, 10}}}) {
    const Sheet closed_sheet = make_sheet(true, k.deg, k.W, k.step, true);
    const Census closed = census(closed_sheet);
    const Census open = census(make_sheet(true, k.deg, k.W, k.step, false));
    SCOPED_TRACE("hexagonal, turned by " + std::to_string(k.deg));
    std::printf("hexagonal %.0f deg: %zu spheres, interior %d, open short %d of %d, closest %.6f\n", k.deg,
                closed_sheet.body.spheres.size(), closed.interior, open.short_of_neighbours, open.interior,
                closed.closest);
    EXPECT_LT(closed.worst_length, 1e-9 * kCell);
    EXPECT_GT(closed.closest, kCell * (1.0 - 1e-9));
    EXPECT_GT(closed.interior, 100);
    EXPECT_EQ(closed.short_of_neighbours, 0);
    // The closed sheet fills the box: one cell per (2R)²·√3/2 of it, to within the open x edges' rows.
    const double cells = double(closed_sheet.body.spheres.size()) / 2.0;
    EXPECT_NEAR(cells, 2.0 * k.W / (kCell * kCell * 0.5 * std::sqrt(3.0)), 2.0 * k.W / kCell);
    EXPECT_GT(open.short_of_neighbours, 10) << "the control: an open sheet misses neighbours at the face";
  }
}

// An odd row step is no translation of the hexagonal lattice (its odd rows are shifted by R).
TEST(TurnedPeriodicSheet, AnOddHexagonalRowStepIsRefused) {
  EXPECT_THROW(make_sheet(true, 0.0, 11 * std::sqrt(3.0) * kCell, {0, 11}, true), std::invalid_argument);
}
