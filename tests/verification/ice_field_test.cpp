// Generated ice (issue 5): a broken field meets the requested concentration (lattice cell area over
// region area) within 1 % and the floe-size range, no two floes share a lattice cell or overlap, the
// same seed gives the same field, concentration 0.9 is reachable, blocked columns (the structure)
// stay free; a bonded floating sheet at equilibrium with ζ_b > 0 left alone is still after 10 s with
// no bond broken.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "brash/dem/cell_shape.h"
#include "brash/dem/dem_system.h"
#include "brash/dem/ice_field.h"

using namespace brash::dem;

namespace {

FloeFieldSpec spec(double c, double d_min, double d_max, double exponent = 0.0, std::uint64_t seed = 1) {
  FloeFieldSpec s;
  s.region = Region2{-12.0, -0.4, -4.0, 4.0};
  s.cell = 0.1;
  s.concentration = c;
  s.d_min = d_min;
  s.d_max = d_max;
  s.exponent = exponent;
  s.seed = seed;
  return s;
}

void expect_valid(const FloeField& f, const FloeFieldSpec& s) {
  EXPECT_NEAR(f.ice_fraction / s.concentration, 1.0, 0.01) << "ice fraction " << f.ice_fraction;
  std::set<std::pair<int, int>> cells;
  for (const Floe& floe : f.floes) {
    const double d = floe.diameter(s.cell);
    EXPECT_GE(d, s.d_min - 1e-9);
    EXPECT_LE(d, s.d_max + 1e-9);
    for (const auto& c : floe.cells) EXPECT_TRUE(cells.insert({c[0], c[1]}).second) << "a cell in two floes";
  }
  EXPECT_EQ(std::int64_t(cells.size()), f.n_cells);
  EXPECT_GT(f.polygon_fraction, 0.0);
}

}  // namespace

TEST(IceField, BrokenFieldMeetsConcentrationAndFloeSizes) {
  for (double c : {0.3, 0.5, 0.7, 0.9}) {
    const FloeFieldSpec s = spec(c, 0.5, 2.0);
    const FloeField f = generate_broken_field(s);
    SCOPED_TRACE("concentration " + std::to_string(c));
    expect_valid(f, s);
    EXPECT_GT(f.floes.size(), 10u);
  }
}

TEST(IceField, PowerLawSizesFavourSmallFloes) {
  const FloeFieldSpec s = spec(0.6, 0.4, 3.0, 1.5, 7);
  const FloeField f = generate_broken_field(s);
  expect_valid(f, s);
  int small = 0, large = 0;
  for (const Floe& floe : f.floes) (floe.diameter(s.cell) < 1.7 ? small : large)++;
  EXPECT_GT(small, large);
}

// The realized floe diameters follow the drawn truncated power law N(>d) ∝ d^−α on [d_min, d_max]:
// the Kolmogorov–Smirnov distance of the lattice floes' diameters from its CDF
// F(d) = (d_min^−α − d^−α)/(d_min^−α − d_max^−α) stays below the 5 % critical value 1.36/√n (for a
// decade of sizes at 70 % concentration; Voronoi cells gave 0.20 against 0.12 here, cutting the
// largest floes to half their size).
TEST(IceField, PowerLawSizesFollowTheDrawnDistribution) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FloeFieldSpec s = spec(0.7, 0.4, 2.4, 1.5, seed);
    const FloeField f = generate_broken_field(s);
    expect_valid(f, s);
    std::vector<double> d;
    for (const Floe& floe : f.floes) d.push_back(floe.diameter(s.cell));
    std::sort(d.begin(), d.end());
    const double a = std::pow(s.d_min, -s.exponent), b = std::pow(s.d_max, -s.exponent);
    double ks = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      const double F = (a - std::pow(d[k], -s.exponent)) / (a - b);
      ks = std::max(
          {ks, std::abs(double(k + 1) / double(d.size()) - F), std::abs(double(k) / double(d.size()) - F)});
    }
    SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(d.size()) + " floes");
    EXPECT_LT(ks, 1.36 / std::sqrt(double(d.size())));
    EXPECT_GT(d.back(), 1.6) << "the largest floes are made";
  }
}

TEST(IceField, SameSeedSameFieldOtherSeedOtherField) {
  const FloeField a = generate_broken_field(spec(0.7, 0.5, 2.0, 0.0, 3));
  const FloeField b = generate_broken_field(spec(0.7, 0.5, 2.0, 0.0, 3));
  const FloeField c = generate_broken_field(spec(0.7, 0.5, 2.0, 0.0, 4));
  ASSERT_EQ(a.floes.size(), b.floes.size());
  for (std::size_t k = 0; k < a.floes.size(); ++k) EXPECT_EQ(a.floes[k].cells, b.floes[k].cells);
  bool differs = a.floes.size() != c.floes.size();
  for (std::size_t k = 0; !differs && k < a.floes.size(); ++k) differs = a.floes[k].cells != c.floes[k].cells;
  EXPECT_TRUE(differs);
}

TEST(IceField, BlockedColumnsStayFreeAndUnreachableConcentrationIsRefused) {
  FloeFieldSpec s = spec(0.7, 0.5, 2.0);
  s.region = Region2{-3.0, 3.0, -3.0, 3.0};  // around a pile of radius 0.4 at the origin
  s.blocked = [](double x, double y) { return std::hypot(x, y) < 0.45; };
  const FloeField f = generate_broken_field(s);
  expect_valid(f, s);
  for (const Floe& floe : f.floes)
    for (const auto& c : floe.cells) {
      const Vec2 p = lattice_centre(s.region, s.cell, c[0], c[1]);
      EXPECT_GE(std::hypot(p.x(), p.y()), 0.45);
    }
  const FloeField sheet = generate_level_sheet(s.region, s.cell, s.blocked);
  ASSERT_EQ(sheet.floes.size(), 1u);
  EXPECT_NEAR(sheet.ice_fraction, 1.0 - M_PI * 0.45 * 0.45 / 36.0, 0.01);
  // Floes between 3 and 4 m cannot fill 90 % of a 2 × 2 m region.
  FloeFieldSpec bad = spec(0.9, 3.0, 4.0);
  bad.region = Region2{0, 2, 0, 2};
  EXPECT_THROW(generate_broken_field(bad), std::invalid_argument);
}

TEST(IceField, LatticeBodyHasFaceNeighbourBondsWithinFloesOnly) {
  const FloeFieldSpec s = spec(0.5, 0.5, 1.0);
  const FloeField f = generate_broken_field(s);
  LatticeBodySpec b;
  b.radius = 0.05;
  b.layers = 2;
  const LatticeBody body = build_lattice_body(f, s.region, b);
  EXPECT_EQ(std::int64_t(body.spheres.size()), 2 * f.n_cells);
  std::int64_t expected = 0;  // vertical + in-plane face neighbours of each floe
  for (const Floe& floe : f.floes) {
    std::set<std::pair<int, int>> in;
    for (const auto& c : floe.cells) in.insert({c[0], c[1]});
    for (const auto& c : floe.cells) {
      expected += 1;  // between the two layers
      expected += 2 * (in.count({c[0] + 1, c[1]}) + in.count({c[0], c[1] + 1}));
    }
  }
  EXPECT_EQ(std::int64_t(body.bonds.size()), expected);
  for (const BondRequest& r : body.bonds) {
    const SphereInit& a = body.spheres[std::size_t(r.a)];
    const SphereInit& c = body.spheres[std::size_t(r.b)];
    EXPECT_EQ(a.floe, c.floe);
    EXPECT_NEAR((a.position - c.position).norm(), 0.1, 1e-12);
  }
}

// A turned lattice (lattice_angle; docs/ice-bodies.md "Turned lattice"): the cells of a lattice
// turned by θ about the region's centre whose centres lie in the region. Every centre lies in the
// region and outside the blocked disc; the count is the region's free area over the cell's to within
// one cell per cell of perimeter (the staircase edge); every in-plane bond is one cell long along
// (cos θ, sin θ) or (−sin θ, cos θ); every cell's axes are turned by θ (its faces, for the water's
// drag). θ = 0 gives the unturned sheet exactly.
TEST(IceField, TurnedLevelSheetFillsTheRegionWithTurnedCells) {
  const Region2 region{-4.0, 0.0, -2.0, 2.0};
  const double cell = 0.1, r_hole = 0.5;
  const ColumnBlocked blocked = [&](double x, double y) { return std::hypot(x, y) < r_hole + 0.5 * cell; };
  for (const double deg : {30.0, 45.0, -10.0}) {
    const double th = deg * M_PI / 180.0;
    const TurnedSheet t = generate_turned_level_sheet(region, cell, blocked, th);
    LatticeBodySpec b;
    b.radius = 0.5 * cell;
    b.layers = 2;
    b.angle = th;
    b.pivot = t.pivot;
    const LatticeBody body = build_lattice_body(t.field, t.lattice_region, b);
    ASSERT_EQ(std::int64_t(body.spheres.size()), 2 * t.field.n_cells);
    for (const SphereInit& s : body.spheres) {
      EXPECT_TRUE(region.contains(s.position.x(), s.position.y())) << deg << "°: " << s.position.transpose();
      EXPECT_GE(std::hypot(s.position.x(), s.position.y()), r_hole + 0.5 * cell - 1e-9) << deg << "°";
      const Vec3 ex = s.orientation * Vec3::UnitX();
      EXPECT_NEAR(ex.x(), std::cos(th), 1e-12);
      EXPECT_NEAR(ex.y(), std::sin(th), 1e-12);
    }
    const double free_area = region.area() - 0.5 * M_PI * std::pow(r_hole + 0.5 * cell, 2);
    const double perimeter = 2.0 * (4.0 + 4.0) + M_PI * r_hole;
    EXPECT_NEAR(double(t.field.n_cells), free_area / (cell * cell), perimeter / cell) << deg << "°";
    EXPECT_NEAR(t.field.ice_fraction, double(t.field.n_cells) * cell * cell / region.area(), 1e-12);
    int in_plane = 0;
    for (const BondRequest& r : body.bonds) {
      const Vec3 d = body.spheres[std::size_t(r.b)].position - body.spheres[std::size_t(r.a)].position;
      EXPECT_NEAR(d.norm(), cell, 1e-12);
      if (std::abs(d.z()) > 0.5 * cell) continue;
      ++in_plane;
      const double along = std::abs(d.x() * std::cos(th) + d.y() * std::sin(th)) / cell;
      const double across = std::abs(-d.x() * std::sin(th) + d.y() * std::cos(th)) / cell;
      EXPECT_NEAR(std::max(along, across), 1.0, 1e-12) << deg << "°";
      EXPECT_NEAR(std::min(along, across), 0.0, 1e-12) << deg << "°";
    }
    EXPECT_GT(in_plane, int(1.8 * double(body.spheres.size()))) << "about two in-plane bonds per sphere";
  }
  // θ = 0: the sheet of generate_level_sheet, sphere for sphere.
  const TurnedSheet t0 = generate_turned_level_sheet(region, cell, blocked, 0.0);
  const FloeField f0 = generate_level_sheet(region, cell, blocked);
  LatticeBodySpec b;
  b.radius = 0.5 * cell;
  const LatticeBody a = build_lattice_body(t0.field, t0.lattice_region, b),
                    c = build_lattice_body(f0, region, b);
  ASSERT_EQ(a.spheres.size(), c.spheres.size());
  for (std::size_t k = 0; k < a.spheres.size(); ++k)
    EXPECT_NEAR((a.spheres[k].position - c.spheres[k].position).norm(), 0.0, 1e-12);
}

// Also turned by 30° (lattice_angle): bonds along the turned axes start free of stress, the bonded
// faces are the cells' own (turned) faces, so the water sees the same exposed faces, and the sheet
// stays as still. So does a hexagonal sheet (packing = "hexagonal"), unturned and turned by 20°.
TEST(IceField, BondedFloatingSheetAtEquilibriumStaysStill) {
  for (const auto& [deg, hex] : {std::pair{0.0, false}, {30.0, false}, {0.0, true}, {20.0, true}}) {
    Material ice{"ice", 910, 1e9, 0.33, 0.3, 0.2, false, -5};
    DemSettings st;
    st.gravity = Vec3(0, 0, -9.81);
    st.water.enabled = true;
    st.water.density = 1025;
    DemSystem sys({ice}, st);
    const Region2 region{0, 0.6, 0, 0.6};
    BondParams bp;
    bp.youngs_modulus = 1e8;
    bp.shear_modulus = 1e8 / 2.66;
    bp.damping_ratio = 0.2;
    bp.tensile_strength = 0.6e6;
    bp.cohesion = 1.0e6;
    bp.friction_angle = 30 * M_PI / 180;
    LatticeBodySpec spec;
    spec.radius = 0.05;
    spec.layers = 2;
    spec.z_bottom = -910.0 / 1025.0 * 0.2;  // the floating equilibrium
    spec.bond_params = sys.add_bond_params(bp);
    LatticeBody body;
    if (deg == 0.0) {
      body = build_lattice_body(generate_level_sheet(region, 0.1, {}, hex), region, spec);
    } else {
      const TurnedSheet t = generate_turned_level_sheet(region, 0.1, {}, deg * M_PI / 180.0, hex);
      spec.angle = deg * M_PI / 180.0;
      spec.pivot = t.pivot;
      body = build_lattice_body(t.field, t.lattice_region, spec);
    }
    add_lattice_body(sys, body);
    sys.initialize();
    // Every bond covers a face of each of its cells: two cells share at most one face pair.
    std::int64_t covered = 0;
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      covered += std::int64_t(__builtin_popcount(sys.particles().faces[i]));
    EXPECT_EQ(covered, 2 * std::int64_t(sys.bonds().size())) << deg << "°";
    for (std::size_t i = 0; i < sys.particles().size(); ++i)
      EXPECT_EQ(sys.particles().lattice[i], hex ? kHexCell : kCubeCell);
    for (std::size_t i = 0; i < sys.particles().size(); ++i) {  // the cells' axes, turned
      const Vec3 ex = sys.particles().q[i] * Vec3::UnitX();
      EXPECT_NEAR(std::atan2(ex.y(), ex.x()), deg * M_PI / 180.0, 1e-12);
    }
    sys.set_dt(0.25 * sys.estimate_time_step(0.1).dt_crit);
    while (sys.time() < 10.0) sys.step();
    EXPECT_LT(sys.max_speed(), 1e-4) << deg << "°" << (hex ? " hexagonal" : "");
    EXPECT_EQ(sys.n_bonds_broken(), 0) << deg << "°";
  }
}
