// Square-lattice sheets closed across a periodic face, along the axes or turned (LatticeBodySpec::
// period, docs/ice-bodies.md "Periodic sheets"). Along y the box is a lattice vector: n·2R unturned,
// n·2R·√2 turned by 45°, (2·2R, 1·2R)·n turned by atan(1/2). Identities of the closed lattice:
// - every bond joins face neighbours: its length at the minimum image is 2R (1e-9);
// - no two cells coincide across the face: any two spheres of a layer are at least 2R apart at the
//   minimum image (the generator's cells on both closed edges of the region, one period apart, are
//   one cell);
// - every cell more than two cells from the open x edges has its four in-plane neighbours, the ones
//   across the face included, and one neighbour in the other layer.
// With the period zeroed (an open sheet) the cells at the face miss neighbours: the control.
#include <gtest/gtest.h>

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
};

// A 2 m long sheet (x) across a y box of `n` lattice steps (p, q) turned by atan2(q, p); closed or not.
Sheet sheet(int p, int q, int n, bool closed) {
  const double th = std::atan2(double(q), double(p)), W = n * std::hypot(p, q) * kCell;
  const Region2 region{-1.0, 1.0, -0.5 * W, 0.5 * W};
  LatticeBodySpec b;
  b.radius = kR;
  b.layers = 2;
  b.bonded = true;
  if (closed) {
    // The box length along y turned back by θ, in cells: (W·sin θ, W·cos θ)/2R = n·(q, p).
    b.period[1] = {n * q, n * p};
    b.faces = region;
  }
  Sheet s;
  s.width = W;
  if (th == 0.0) {
    s.body = build_lattice_body(generate_level_sheet(region, kCell, {}), region, b);
  } else {
    const TurnedSheet t = generate_turned_level_sheet(region, kCell, {}, th);
    b.angle = th;
    b.pivot = t.pivot;
    s.body = build_lattice_body(t.field, t.lattice_region, b);
  }
  return s;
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
    if (std::abs(sp[i].position.x()) > 1.0 - 2.5 * kCell * std::sqrt(2.0)) continue;
    ++c.interior;
    if (in_plane[i] != 4 || across[i] != 1) ++c.short_of_neighbours;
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
