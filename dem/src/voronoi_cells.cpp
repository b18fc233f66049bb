// Clipped Voronoi cells (see ice_field.h): Boost.Polygon's Voronoi diagram gives each seed's
// neighbours; the region rectangle is clipped by the bisector half-plane of each neighbour.
#include <algorithm>
#include <boost/polygon/voronoi.hpp>
#include <cmath>
#include <stdexcept>

#include "brash/dem/ice_field.h"

namespace brash::dem {
namespace {

// Sutherland–Hodgman: the part of convex polygon `poly` with (p − m)·d ≤ 0.
std::vector<Vec2> clip_half_plane(const std::vector<Vec2>& poly, const Vec2& m, const Vec2& d) {
  std::vector<Vec2> out;
  out.reserve(poly.size() + 1);
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % n];
    const double fa = (a - m).dot(d), fb = (b - m).dot(d);
    if (fa <= 0.0) out.push_back(a);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
  }
  return out;
}

}  // namespace

std::vector<std::vector<Vec2>> voronoi_cells(const std::vector<Vec2>& seeds, const Region2& r) {
  using boost::polygon::voronoi_diagram;
  const std::size_t n = seeds.size();
  const std::vector<Vec2> rect{Vec2(r.x0, r.y0), Vec2(r.x1, r.y0), Vec2(r.x1, r.y1), Vec2(r.x0, r.y1)};
  std::vector<std::vector<Vec2>> cells(n, rect);
  if (n <= 1) return cells;
  // Integer input for Boost (its predicates are exact on 32-bit integers): 2^28 steps across the region.
  const double extent = std::max(r.x1 - r.x0, r.y1 - r.y0);
  const double scale = double(1 << 28) / extent;
  std::vector<boost::polygon::point_data<int>> pts(n);
  for (std::size_t k = 0; k < n; ++k)
    pts[k] = boost::polygon::point_data<int>(int(std::lround((seeds[k].x() - r.x0) * scale)),
                                             int(std::lround((seeds[k].y() - r.y0) * scale)));
  voronoi_diagram<double> vd;
  boost::polygon::construct_voronoi(pts.begin(), pts.end(), &vd);
  for (const auto& cell : vd.cells()) {
    const std::size_t i = cell.source_index();
    const auto* edge = cell.incident_edge();
    if (!edge) continue;
    std::vector<Vec2> poly = rect;
    const auto* e = edge;
    do {
      const std::size_t j = e->twin()->cell()->source_index();
      if (j != i) {
        const Vec2 d = seeds[j] - seeds[i];
        poly = clip_half_plane(poly, 0.5 * (seeds[i] + seeds[j]), d);
      }
      e = e->next();
    } while (e != edge && !poly.empty());
    cells[i] = std::move(poly);
  }
  return cells;
}

std::vector<std::vector<Vec2>> power_cells(const std::vector<Vec2>& seeds, const std::vector<double>& radii,
                                           const Region2& r, double reach) {
  const std::size_t n = seeds.size();
  const std::vector<Vec2> rect{Vec2(r.x0, r.y0), Vec2(r.x1, r.y0), Vec2(r.x1, r.y1), Vec2(r.x0, r.y1)};
  std::vector<std::vector<Vec2>> cells(n, rect);
  double r_max = 0.0;
  for (double x : radii) r_max = std::max(r_max, x);
  // Seeds binned at the largest search distance; each cell is clipped by every seed in its 3 × 3 bins.
  const double bin = std::max(2.0 * (2.0 * r_max) + reach, 1e-9);
  const int gx = std::max(1, int(std::ceil((r.x1 - r.x0) / bin))),
            gy = std::max(1, int(std::ceil((r.y1 - r.y0) / bin)));
  std::vector<std::vector<std::size_t>> grid(std::size_t(gx) * gy);
  auto bin_of = [&](const Vec2& p, int& bx, int& by) {
    bx = std::clamp(int((p.x() - r.x0) / bin), 0, gx - 1);
    by = std::clamp(int((p.y() - r.y0) / bin), 0, gy - 1);
  };
  for (std::size_t k = 0; k < n; ++k) {
    int bx, by;
    bin_of(seeds[k], bx, by);
    grid[std::size_t(bx) + std::size_t(gx) * by].push_back(k);
  }
  for (std::size_t i = 0; i < n; ++i) {
    int bx, by;
    bin_of(seeds[i], bx, by);
    std::vector<Vec2> poly = rect;
    for (int yy = std::max(0, by - 1); yy <= std::min(gy - 1, by + 1) && !poly.empty(); ++yy)
      for (int xx = std::max(0, bx - 1); xx <= std::min(gx - 1, bx + 1) && !poly.empty(); ++xx)
        for (std::size_t j : grid[std::size_t(xx) + std::size_t(gx) * yy]) {
          if (j == i) continue;
          const Vec2 d = seeds[j] - seeds[i];
          const double dd = d.squaredNorm();
          if (dd <= 0.0) continue;
          // |x − s_i|² − r_i² = |x − s_j|² − r_j² on the line through s_i + t·d, normal d.
          const double t = 0.5 + (radii[i] * radii[i] - radii[j] * radii[j]) / (2.0 * dd);
          poly = clip_half_plane(poly, seeds[i] + t * d, d);
          if (poly.empty()) break;
        }
    cells[i] = std::move(poly);
  }
  return cells;
}

}  // namespace brash::dem
