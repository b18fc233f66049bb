// Broken floe fields and level sheets on a simple-cubic or hexagonal lattice (see ice_field.h).
#include "brash/dem/ice_field.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "brash/dem/cell_shape.h"

namespace brash::dem {
namespace {

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& u = p[k];
    const Vec2& v = p[(k + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

Vec2 polygon_centroid(const std::vector<Vec2>& p) {
  double a = 0.0;
  Vec2 c = Vec2::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& u = p[k];
    const Vec2& v = p[(k + 1) % p.size()];
    const double cross = u.x() * v.y() - v.x() * u.y();
    a += cross;
    c += cross * (u + v);
  }
  return a != 0.0 ? Vec2(c / (3.0 * a)) : p.front();
}

bool inside_convex(const std::vector<Vec2>& p, const Vec2& q) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2 e = p[(k + 1) % p.size()] - p[k];
    const Vec2 w = q - p[k];
    if (e.x() * w.y() - e.y() * w.x() < 0.0) return false;
  }
  return true;
}

// A floe diameter from the size distribution (inverse transform sampling).
double sample_diameter(SplitMix& rng, double d_min, double d_max, double exponent) {
  const double u = rng.uniform();
  if (exponent <= 0.0 || d_max <= d_min) return d_min + u * (d_max - d_min);
  const double a = std::pow(d_min, -exponent), b = std::pow(d_max, -exponent);
  return std::pow(a - u * (a - b), -1.0 / exponent);  // N(>d) ∝ d^−exponent, truncated
}

struct Lattice {
  Region2 region;
  double cell;
  int nx, ny;
  std::vector<std::uint8_t> blocked;  // per column
  int index(int i, int j) const { return i + nx * j; }
};

Lattice make_lattice(const Region2& r, double cell, const ColumnBlocked& blocked, bool hexagonal = false) {
  const double rows =
      hexagonal ? ((r.y1 - r.y0) / cell - 1.0) / (0.5 * std::sqrt(3.0)) + 1.0 : (r.y1 - r.y0) / cell;
  Lattice L{r, cell, int(std::floor((r.x1 - r.x0) / cell + 1e-9)), int(std::floor(rows + 1e-9)), {}};
  L.nx = std::max(L.nx, 0);
  L.ny = std::max(L.ny, 0);
  L.blocked.assign(std::size_t(L.nx) * L.ny, 0);
  for (int j = 0; j < L.ny; ++j)
    for (int i = 0; i < L.nx; ++i) {
      const Vec2 c = lattice_centre(r, cell, i, j, hexagonal);
      // A shifted row of the hexagonal lattice holds one cell fewer when the last would stick out.
      const bool outside = hexagonal && c.x() + 0.5 * cell > r.x1 + 1e-9 * cell;
      L.blocked[L.index(i, j)] = outside || (blocked && blocked(c.x(), c.y())) ? 1 : 0;
    }
  return L;
}

// The free lattice cells whose centres lie in convex polygon `poly`; marks them in `taken`.
std::vector<std::array<int, 2>> fill_polygon(const Lattice& L, const std::vector<Vec2>& poly,
                                             std::vector<std::uint8_t>& taken, bool mark) {
  std::vector<std::array<int, 2>> cells;
  if (poly.size() < 3) return cells;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec2& p : poly) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  const int i0 = std::max(0, int(std::floor((xmin - L.region.x0) / L.cell - 0.5))),
            i1 = std::min(L.nx - 1, int(std::ceil((xmax - L.region.x0) / L.cell)));
  const int j0 = std::max(0, int(std::floor((ymin - L.region.y0) / L.cell - 0.5))),
            j1 = std::min(L.ny - 1, int(std::ceil((ymax - L.region.y0) / L.cell)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int k = L.index(i, j);
      if (L.blocked[k] || taken[k]) continue;
      if (!inside_convex(poly, lattice_centre(L.region, L.cell, i, j))) continue;
      cells.push_back({i, j});
    }
  if (mark)
    for (const auto& c : cells) taken[L.index(c[0], c[1])] = 1;
  return cells;
}

std::vector<Vec2> scaled(const std::vector<Vec2>& poly, const Vec2& c, double s) {
  std::vector<Vec2> out(poly.size());
  for (std::size_t k = 0; k < poly.size(); ++k) out[k] = c + s * (poly[k] - c);
  return out;
}

struct Candidate {
  std::vector<Vec2> cell;  // Voronoi cell
  Vec2 centroid;
  double d_cell;  // equivalent diameter of the cell
  double target;  // rank-matched target diameter
};

}  // namespace

double Floe::diameter(double cell) const { return cell * std::sqrt(4.0 * double(cells.size()) / M_PI); }

FloeField generate_level_sheet(const Region2& region, double cell, const ColumnBlocked& blocked,
                               bool hexagonal) {
  const Lattice L = make_lattice(region, cell, blocked, hexagonal);
  FloeField field;
  field.hexagonal = hexagonal;
  Floe floe;
  for (int j = 0; j < L.ny; ++j)
    for (int i = 0; i < L.nx; ++i)
      if (!L.blocked[L.index(i, j)]) floe.cells.push_back({i, j});
  floe.polygon = {Vec2(region.x0, region.y0), Vec2(region.x1, region.y0), Vec2(region.x1, region.y1),
                  Vec2(region.x0, region.y1)};
  floe.polygon_area = region.area();
  field.n_cells = std::int64_t(floe.cells.size());
  field.ice_fraction =
      double(field.n_cells) * cell_base_area(hexagonal ? kHexCell : kCubeCell, 0.5 * cell) / region.area();
  field.polygon_fraction = 1.0;
  if (!floe.cells.empty()) field.floes.push_back(std::move(floe));
  return field;
}

TurnedSheet generate_turned_level_sheet(const Region2& region, double cell, const ColumnBlocked& blocked,
                                        double angle, bool hexagonal, std::array<bool, 2> closed) {
  TurnedSheet out;
  out.pivot = Vec2(0.5 * (region.x0 + region.x1), 0.5 * (region.y0 + region.y1));
  const Eigen::Rotation2Dd turn(angle);
  // The turned frame's region: the bounding box of the region's corners turned back, about the pivot.
  Region2& L = out.lattice_region;
  L = Region2{1e300, -1e300, 1e300, -1e300};
  for (const Vec2& c : {Vec2(region.x0, region.y0), Vec2(region.x1, region.y0), Vec2(region.x1, region.y1),
                        Vec2(region.x0, region.y1)}) {
    const Vec2 p = out.pivot + turn.inverse() * (c - out.pivot);
    L.x0 = std::min(L.x0, p.x()), L.x1 = std::max(L.x1, p.x());
    L.y0 = std::min(L.y0, p.y()), L.y1 = std::max(L.y1, p.y());
  }
  if (hexagonal && (closed[0] || closed[1])) {
    // A closed hexagonal sheet is the lattice's cells whose centres lie in the region: the bounding
    // box grows past it, so that no shortened row or missing top row (make_lattice's fit to the
    // region) leaves a gap at a seam, and is offset so that unturned (or quarter-turned) rows and
    // columns lie R/2 and √3R/2 off the faces, away from the round-off at a face.
    const double R = 0.5 * cell;
    L.x0 -= 4.5 * R, L.x1 += 2.0 * cell;
    L.y0 -= R + 1.5 * std::sqrt(3.0) * R, L.y1 += 2.0 * cell;
  }
  // Along a closed axis a centre is taken on [lo − tol, hi − tol): of a cell and its image one box
  // length on, exactly one, whatever the round-off at the faces. Along an open one on [lo, hi].
  const double tol = 1e-9 * cell;
  const auto within = [tol](double v, double lo, double hi, bool half_open) {
    return half_open ? v >= lo - tol && v < hi - tol : v >= lo && v <= hi;
  };
  const Vec2 pivot = out.pivot;
  const ColumnBlocked turned = [&region, closed, within, &blocked, turn, pivot](double x, double y) {
    const Vec2 p = pivot + turn * (Vec2(x, y) - pivot);
    const bool inside =
        within(p.x(), region.x0, region.x1, closed[0]) && within(p.y(), region.y0, region.y1, closed[1]);
    return !inside || (blocked && blocked(p.x(), p.y()));
  };
  out.field = generate_level_sheet(L, cell, turned, hexagonal);
  out.field.ice_fraction = double(out.field.n_cells) *
                           cell_base_area(hexagonal ? kHexCell : kCubeCell, 0.5 * cell) / region.area();
  if (!out.field.floes.empty()) {
    Floe& f = out.field.floes.front();
    f.polygon = {Vec2(region.x0, region.y0), Vec2(region.x1, region.y0), Vec2(region.x1, region.y1),
                 Vec2(region.x0, region.y1)};
    f.polygon_area = region.area();
  }
  return out;
}

FloeField generate_broken_field(const FloeFieldSpec& spec) {
  const Region2& R = spec.region;
  const double c = spec.concentration, cell = spec.cell;
  if (!(c > 0.0 && c < 1.0)) throw std::invalid_argument("concentration must lie in (0, 1)");
  if (!(spec.d_min > 0.0 && spec.d_max >= spec.d_min))
    throw std::invalid_argument("floe_size must be [d_min, d_max] with 0 < d_min ≤ d_max");
  if (!(cell > 0.0) || R.area() <= 0.0) throw std::invalid_argument("empty region or lattice");
  const Lattice L = make_lattice(R, cell, spec.blocked);
  SplitMix rng(spec.seed * 0x2545F4914F6CDD1Dull + 0x1234567ull);

  // 1. Target diameters until their discs cover c·A, placed as seeds by dart throwing with an
  //    exclusion distance ∝ the two targets (relaxed where a seed does not fit), largest first.
  std::vector<double> targets;
  double covered = 0.0;
  while (covered < c * R.area() && targets.size() < 2000000) {
    const double d = sample_diameter(rng, spec.d_min, spec.d_max, spec.exponent);
    targets.push_back(d);
    covered += 0.25 * M_PI * d * d;
  }
  std::sort(targets.begin(), targets.end(), std::greater<double>());
  std::vector<Vec2> seeds;
  std::vector<double> seed_d;
  {
    const double gcell = std::max(spec.d_max, 1e-9);
    const int gx = std::max(1, int(std::ceil((R.x1 - R.x0) / gcell))),
              gy = std::max(1, int(std::ceil((R.y1 - R.y0) / gcell)));
    std::vector<std::vector<int>> grid(std::size_t(gx) * gy);
    for (double d : targets) {
      double beta = 1.0;
      for (int attempt = 0; attempt < 400; ++attempt) {
        if (attempt > 0 && attempt % 40 == 0) beta *= 0.8;
        const Vec2 p(R.x0 + rng.uniform() * (R.x1 - R.x0), R.y0 + rng.uniform() * (R.y1 - R.y0));
        const int cx = std::min(gx - 1, int((p.x() - R.x0) / gcell)),
                  cy = std::min(gy - 1, int((p.y() - R.y0) / gcell));
        bool ok = true;
        for (int yy = std::max(0, cy - 1); yy <= std::min(gy - 1, cy + 1) && ok; ++yy)
          for (int xx = std::max(0, cx - 1); xx <= std::min(gx - 1, cx + 1) && ok; ++xx)
            for (int s : grid[std::size_t(xx) + std::size_t(gx) * yy])
              if ((seeds[s] - p).norm() < beta * 0.5 * (d + seed_d[s])) {
                ok = false;
                break;
              }
        if (!ok) continue;
        grid[std::size_t(cx) + std::size_t(gx) * cy].push_back(int(seeds.size()));
        seeds.push_back(p);
        seed_d.push_back(d);
        break;
      }
    }
  }

  // 2. Voronoi cells, rank-matched to the targets (largest target to largest cell).
  // Sizes from a power law span a decade: power cells (seed radius ½·target) keep a large floe's
  // cell as large as its target beside small ones; for uniform sizes the Voronoi cells realize the
  // targets (docs/ice-bodies.md, "Floe sizes").
  std::vector<double> seed_r(seed_d.size());
  for (std::size_t k = 0; k < seed_d.size(); ++k) seed_r[k] = 0.5 * seed_d[k];
  const std::vector<std::vector<Vec2>> cells =
      spec.exponent > 0.0 ? power_cells(seeds, seed_r, R, spec.d_max) : voronoi_cells(seeds, R);
  std::vector<Candidate> cand;
  for (const auto& poly : cells) {
    const double a = polygon_area(poly);
    if (poly.size() < 3 || a <= 0.0) continue;
    cand.push_back(Candidate{poly, polygon_centroid(poly), std::sqrt(4.0 * a / M_PI), 0.0});
  }
  std::sort(cand.begin(), cand.end(),
            [](const Candidate& a, const Candidate& b) { return a.d_cell > b.d_cell; });
  std::vector<double> sorted = seed_d;
  std::sort(sorted.begin(), sorted.end(), std::greater<double>());
  for (std::size_t k = 0; k < cand.size(); ++k) cand[k].target = sorted[std::min(k, sorted.size() - 1)];
  // Thinning order: a seeded random permutation (floes are dropped in this order).
  std::vector<int> order(cand.size());
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[std::size_t(rng.next() % k)]);

  // 3. Shrink each cell about its centroid to d = clamp(α·target, d_min, d_max) (never beyond the
  //    cell), fill it, and correct the scale until the lattice floe lies in [d_min, d_max].
  auto build = [&](double alpha, std::size_t keep) {
    FloeField field;
    std::vector<std::uint8_t> taken(L.blocked.size(), 0);
    std::vector<std::uint8_t> kept(cand.size(), 0);
    for (std::size_t k = 0; k < keep && k < order.size(); ++k) kept[order[k]] = 1;
    double poly_area = 0.0;
    for (std::size_t k = 0; k < cand.size(); ++k) {
      if (!kept[k]) continue;
      const Candidate& cd = cand[k];
      const double d = std::clamp(alpha * cd.target, spec.d_min, spec.d_max);
      double s = std::min(1.0, d / cd.d_cell);
      std::vector<std::array<int, 2>> got;
      std::vector<Vec2> poly;
      for (int it = 0; it < 8; ++it) {
        poly = scaled(cd.cell, cd.centroid, s);
        got = fill_polygon(L, poly, taken, false);
        const double d_lat = cell * std::sqrt(4.0 * double(got.size()) / M_PI);
        if (d_lat > spec.d_max) {
          s *= 0.98 * spec.d_max / d_lat;
        } else if (d_lat < spec.d_min && s < 1.0) {
          s = std::min(1.0, s * 1.02 * spec.d_min / std::max(d_lat, 0.5 * cell));
        } else {
          break;
        }
      }
      const double d_lat = cell * std::sqrt(4.0 * double(got.size()) / M_PI);
      if (got.empty() || d_lat < spec.d_min - 1e-12 || d_lat > spec.d_max + 1e-12) continue;
      for (const auto& g : got) taken[L.index(g[0], g[1])] = 1;
      Floe f;
      f.cells = std::move(got);
      f.polygon = std::move(poly);
      f.polygon_area = polygon_area(f.polygon);
      poly_area += f.polygon_area;
      field.n_cells += std::int64_t(f.cells.size());
      field.floes.push_back(std::move(f));
    }
    field.ice_fraction = double(field.n_cells) * cell * cell / R.area();
    field.polygon_fraction = poly_area / R.area();
    return field;
  };
  const std::int64_t target_cells = std::llround(c * R.area() / (cell * cell));
  // Thin (drop floes) until the smallest sizes do not overshoot; then bisect α.
  std::size_t keep = cand.size();
  if (build(0.0, keep).n_cells > target_cells) {
    std::size_t lo = 0, hi = keep;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (build(0.0, mid).n_cells > target_cells ? hi : lo) = mid;
    }
    keep = lo;
  }
  FloeField best = build(1e6, keep);
  if (best.n_cells < target_cells) {
    std::ostringstream os;
    os.precision(3);
    os << "concentration " << c << " is not reachable with floe_size [" << spec.d_min << ", " << spec.d_max
       << "] m in this region and lattice (at most " << best.ice_fraction
       << "); widen floe_size or lower the concentration";
    throw std::invalid_argument(os.str());
  }
  double a_lo = 0.0, a_hi = 1e6;
  std::int64_t best_err = std::abs(best.n_cells - target_cells);
  for (int it = 0; it < 60 && best_err > 0; ++it) {
    const double mid = it < 20 ? std::sqrt(std::max(a_lo, 1e-6) * a_hi) : 0.5 * (a_lo + a_hi);
    FloeField f = build(mid, keep);
    const std::int64_t count = f.n_cells;
    const std::int64_t err = std::abs(count - target_cells);
    if (err < best_err) {
      best_err = err;
      best = std::move(f);
    }
    (count > target_cells ? a_hi : a_lo) = mid;
  }
  return best;
}

LatticeBody build_lattice_body(const FloeField& field, const Region2& region, const LatticeBodySpec& spec) {
  const auto is_period = [](const std::array<int, 2>& p) { return p[0] != 0 || p[1] != 0; };
  const bool closed = is_period(spec.period[0]) || is_period(spec.period[1]);
  // On the hexagonal lattice (odd rows shifted by R) a step with an even Δj is a translation.
  for (const auto& P : spec.period)
    if (field.hexagonal && (P[1] & 1))
      throw std::invalid_argument("a hexagonal sheet closed across periodic faces needs an even row step Δj");
  for (int a = 0; a < 2; ++a)
    if (is_period(spec.period[a]) && std::hypot(spec.period[a][0], spec.period[a][1]) < 3.0)
      throw std::invalid_argument(
          "a sheet closed across periodic faces needs at least 3 cells along the axis");
  LatticeBody body;
  const double R = spec.radius, cell = 2.0 * R;
  const bool hex = field.hexagonal;
  const std::uint8_t shape = hex ? kHexCell : kCubeCell;
  const double mass = hex ? spec.density * cell_volume(shape, R) : spec.density * cell * cell * cell;
  const Eigen::Rotation2Dd turn(spec.angle);
  const Quat axes(Eigen::AngleAxisd(spec.angle, Vec3::UnitZ()));
  ParticleId id = spec.first_id;
  const auto world = [&](int i, int j) {
    const Vec2 p = lattice_centre(region, cell, i, j, hex);
    return spec.angle != 0.0 ? Vec2(spec.pivot + turn * (p - spec.pivot)) : p;
  };
  for (std::size_t f = 0; f < field.floes.size(); ++f) {
    const Floe& whole = field.floes[f];
    // Lattice index (i, j) → the cell's place in generation order, for the face-neighbour bonds.
    std::vector<std::pair<std::array<int, 2>, int>> where;
    const auto find_exact = [&where](int i, int j) -> int {
      const auto it =
          std::lower_bound(where.begin(), where.end(), std::make_pair(std::array<int, 2>{i, j}, -1));
      return (it != where.end() && it->first[0] == i && it->first[1] == j) ? it->second : -1;
    };
    const auto index_cells = [&where](const std::vector<std::array<int, 2>>& cells) {
      where.resize(cells.size());
      for (std::size_t n = 0; n < cells.size(); ++n) where[n] = {cells[n], int(n)};
      std::sort(where.begin(), where.end());
    };
    Floe trimmed;
    if (closed) {  // a cell one period above another is its image: left out
      index_cells(whole.cells);
      for (const auto& c : whole.cells) {
        bool image = false;
        for (const auto& P : spec.period)
          image = image || (is_period(P) && find_exact(c[0] - P[0], c[1] - P[1]) >= 0);
        if (!image) trimmed.cells.push_back(c);
      }
    }
    const Floe& floe = closed ? trimmed : whole;
    const ParticleId floe_first = id;
    for (const auto& c : floe.cells) {
      const Vec2 p = world(c[0], c[1]);
      for (int k = 0; k < spec.layers; ++k) {
        SphereInit s;
        s.id = id++;
        s.position = Vec3(p.x(), p.y(), spec.z_bottom + R + cell * k);
        s.velocity = spec.velocity;
        s.radius = R;
        if (spec.angle != 0.0) s.orientation = axes;
        s.mass = mass;
        s.inertia = cell_inertia_factor(shape) * mass * R * R;  // the cell's (cube: (2R)²·m/6 = 2/3·m·R²)
        s.material = spec.material;
        s.floe = spec.first_floe + int(f);
        s.lattice = true;
        s.hexagonal = hex;
        s.rigid = spec.rigid;
        body.spheres.push_back(s);
      }
    }
    if (!spec.bonded && !spec.rigid) continue;
    index_cells(floe.cells);
    // A neighbour beyond a periodic face of the region is its image's cell, one period back (or on);
    // so is one on the upper face (left out above as the image of one on the lower face).
    const double tol = 1e-9 * cell;
    const double lo[2] = {spec.faces.x0 + tol, spec.faces.y0 + tol},
                 hi[2] = {spec.faces.x1 - tol, spec.faces.y1 - tol};
    auto find = [&](int i, int j) -> int {
      const int n = find_exact(i, j);
      if (n >= 0 || !closed) return n;
      const Vec2 p = world(i, j);
      for (int a = 0; a < 2; ++a) {
        const std::array<int, 2>& P = spec.period[std::size_t(a)];
        if (!is_period(P)) continue;
        if (p[a] > hi[a]) return find_exact(i - P[0], j - P[1]);
        if (p[a] < lo[a]) return find_exact(i + P[0], j + P[1]);
      }
      return -1;
    };
    for (std::size_t n = 0; n < floe.cells.size(); ++n) {
      const int i = floe.cells[n][0], j = floe.cells[n][1];
      for (int k = 0; k < spec.layers; ++k) {
        const ParticleId self = floe_first + ParticleId(n) * spec.layers + k;
        if (k + 1 < spec.layers) body.bonds.push_back(BondRequest{self, self + 1, spec.bond_params});
        // Each in-plane neighbour once: east and north (square); east, north-east and north-west
        // (hexagonal: the row above is shifted by +R when j is odd, −R when even).
        const int odd = j & 1;
        const int neighbours[3] = {find(i + 1, j), hex ? find(i + odd, j + 1) : find(i, j + 1),
                                   hex ? find(i + odd - 1, j + 1) : -1};
        for (int nb : neighbours)
          if (nb >= 0)
            body.bonds.push_back(
                BondRequest{self, floe_first + ParticleId(nb) * spec.layers + k, spec.bond_params});
      }
    }
  }
  return body;
}

void add_lattice_body(DemSystem& system, const LatticeBody& body) {
  for (const SphereInit& s : body.spheres) system.add_sphere(s);
  for (const BondRequest& b : body.bonds) system.add_bond(b);
}

}  // namespace brash::dem
