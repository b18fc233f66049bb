#include "brash/app/setup/ice_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "brash/app/errors.h"

namespace brash::app {

bool Obstacles::near_axis(const dem::Vec3& c, double r, double reach) const {
  return cylinder && c.z() + r > z_lo && c.z() - r < z_hi && std::hypot(c.x(), c.y()) < reach + r;
}

bool Obstacles::blocks(const dem::Vec3& c, double r) const {
  if (near_axis(c, r, radius)) return true;
  for (const WallSpec& w : walls)
    if ((c - w.point).dot(w.normal) < r) return true;
  return false;
}

bool Obstacles::overlaps_shell(const dem::Vec3& c, double r) const {
  const double r_mid = radius - half_thickness;
  return near_axis(c, r, radius) &&
         std::abs(std::hypot(c.x(), c.y()) - r_mid) < half_thickness + r * (1.0 - 1e-9);
}

dem::Vec3 body_velocity(const Scene& scene, const IceSpec& body) {
  if (body.velocity) return *body.velocity;
  return scene.water.present ? scene.water.settings.current : dem::Vec3::Zero();
}

double body_z_bottom(const Scene& scene, const IceSpec& body) {
  if (!scene.water.present) return -0.5 * body.thickness;
  const double rho_i = scene.materials[std::size_t(body.material)].density;
  return scene.water.settings.level - rho_i / scene.water.settings.density * body.thickness;
}

namespace {
constexpr double kFitGap = 0.025;   // the fitted front cell's gap to the skin, in R
constexpr double kFitCells = 10.0;  // the shift fades to zero over this many cells behind the front

// front = "fit" (docs/physics-choices.md "Fitted front"): each row of the sheet (cells of one y, all
// layers) whose front faces the cylinder is drawn out along the drift `dir` (±1 along x): its front
// cell moves to kFitGap·R off the skin and the cells behind it by a share that falls linearly to 0
// over kFitCells cells, so the bonds there are longer by at most (gap ≤ one cell)/kFitCells and
// start free of stress (they are made from these positions). A row whose front lies more than a
// cell from the skin is not facing it and stays.
void fit_front(std::vector<dem::SphereInit>& spheres, double R, double skin_radius, double dir) {
  const double cell = 2.0 * R, reach = skin_radius + (1.0 + kFitGap) * R;
  std::map<long, double> front;  // row (y / cell) → the front-most centre along the drift
  auto row = [&](const dem::SphereInit& s) { return std::lround(std::floor(s.position.y() / cell)); };
  for (const dem::SphereInit& s : spheres) {
    if (dir * s.position.x() > 0.0) continue;  // downstream of the axis
    auto [it, fresh] = front.try_emplace(row(s), s.position.x());
    if (!fresh && dir * (s.position.x() - it->second) > 0.0) it->second = s.position.x();
  }
  for (dem::SphereInit& s : spheres) {
    const auto it = front.find(row(s));
    const double y = s.position.y();
    if (it == front.end() || dir * s.position.x() > 0.0 || std::abs(y) >= reach) continue;
    const double target = -dir * std::sqrt(reach * reach - y * y);
    const double gap = dir * (target - it->second);
    if (!(gap > 0.0) || gap > cell) continue;
    const double behind = dir * (it->second - s.position.x());
    s.position.x() += dir * gap * std::max(0.0, 1.0 - behind / (kFitCells * cell));
  }
}
// A bonded level sheet whose region reaches both faces of a periodic axis closes on itself there:
// its last cells bond to its first (docs/ice-bodies.md "Periodic sheets"). The region must then be
// the box along that axis, and the box length a lattice vector, so the seam has the lattice's
// pitch: a whole number of cells 2R, or for a lattice turned by θ, L·cos θ/2R and L·sin θ/2R whole
// numbers (L = n·2R·√2 at 45°). Returns each periodic axis's lattice step (Δi, Δj).
std::array<std::array<int, 2>, 2> sheet_period(const Scene& scene, const IceSpec& body,
                                               const dem::Region2& region, double cell) {
  std::array<std::array<int, 2>, 2> period{};
  if (body.kind != IceKind::level) return period;
  const double theta = body.lattice_angle * M_PI / 180.0;
  for (int a = 0; a < 2; ++a) {
    if (!scene.domain.periodic[std::size_t(a)]) continue;
    const std::array<double, 2>& box = a == 0 ? scene.domain.x : scene.domain.y;
    const double lo = a == 0 ? region.x0 : region.y0, hi = a == 0 ? region.x1 : region.y1;
    if (lo > box[0] + cell || hi < box[1] - cell) continue;  // an open sheet inside the box
    if (!body.bonded) continue;                              // loose cells: nothing to close
    const char* axis = a == 0 ? "x" : "y";
    const double length = box[1] - box[0];
    std::ostringstream os;
    os << body.where << ": region." << axis << " = [" << lo << ", " << hi
       << "] reaches the periodic faces of domain." << axis << " = [" << box[0] << ", " << box[1] << "]: ";
    // The box length along the axis in the lattice's frame (turned back by θ), in columns 2R and rows
    // (2R, or √3·R on the hexagonal lattice, where the row step must be even: its odd rows are shifted).
    const double row = body.hexagonal ? 0.5 * std::sqrt(3.0) * cell : cell;
    const double di = (a == 0 ? std::cos(theta) : std::sin(theta)) * length / cell;
    const double dj = (a == 0 ? -std::sin(theta) : std::cos(theta)) * length / row;
    const long wi = std::lround(di), wj = std::lround(dj);
    const bool whole = std::abs(di - double(wi)) < 1e-6 && std::abs(dj - double(wj)) < 1e-6 &&
                       !(body.hexagonal && (wj & 1L));
    if (std::abs(lo - box[0]) > 1e-9 * length || std::abs(hi - box[1]) > 1e-9 * length || !whole ||
        length / cell < 3.0 - 1e-9) {
      if (body.hexagonal) {
        const double step = a == 0 ? cell : 2.0 * row;  // unturned: columns along x, row pairs along y
        const double n = length / step;
        os << "a hexagonal sheet across them must span the box exactly, and the box length must be a lattice "
              "vector with an even row step: L·cos θ/2R and L·sin θ/(√3·R) whole numbers, the second even "
              "(here "
           << std::abs(di) << " and " << std::abs(dj) << "; unturned, L = n·"
           << (a == 0 ? "2R = n·" : "2√3·R = n·") << step << " m, e.g. "
           << double(std::max(a == 0 ? 3L : 2L, std::lround(n))) * step << " m)";
      } else if (theta == 0.0) {
        const double n = length / cell;
        os << "a sheet across them must span the box exactly and hold a whole number (at least 3) of cells 2R = "
           << cell << " m (the box holds " << n << "; e.g. " << double(std::max(3L, std::lround(n))) * cell
           << " m)";
      } else {
        os << "a sheet turned by lattice_angle = " << body.lattice_angle
           << " across them must span the box exactly, and the box length must be a lattice vector: L·cos θ/2R "
              "and L·sin θ/2R whole numbers (here "
           << std::abs(a == 0 ? di : dj) << " and " << std::abs(a == 0 ? dj : di)
           << "; at 45°, L = n·2R·√2 = n·" << cell * std::sqrt(2.0) << " m)";
      }
      throw InputError(os.str());
    }
    period[std::size_t(a)] = {int(wi), int(wj)};
  }
  return period;
}
}  // namespace

GeneratedBody generate_body(const Scene& scene, const IceSpec& body, const dem::Region2& region,
                            std::uint64_t seed, const Obstacles& obstacles, dem::ParticleId first_id,
                            int first_floe, int bond_params_index) {
  GeneratedBody out;
  const double R = body.thickness / (2.0 * body.layers), cell = 2.0 * R;
  out.z_bottom = body_z_bottom(scene, body);
  const double z_bottom = out.z_bottom;
  const int layers = body.layers;
  // A column is blocked when any of its spheres would overlap or lie inside the structure or a wall.
  dem::ColumnBlocked blocked = [&, R, z_bottom, layers](double x, double y) {
    for (int k = 0; k < layers; ++k)
      if (obstacles.blocks(dem::Vec3(x, y, z_bottom + R + cell * k), R)) return true;
    return false;
  };
  const std::array<std::array<int, 2>, 2> period = sheet_period(scene, body, region, cell);
  const std::array<bool, 2> closed{period[0] != std::array<int, 2>{}, period[1] != std::array<int, 2>{}};
  // Turned sheets and sheets closed across a face are the lattice's cells picked by centre.
  const bool turn = body.kind == IceKind::level && (body.lattice_angle != 0.0 || closed[0] || closed[1]);
  dem::TurnedSheet turned;
  try {
    if (turn) {
      turned = dem::generate_turned_level_sheet(region, cell, blocked, body.lattice_angle * M_PI / 180.0,
                                                body.hexagonal, closed);
      out.field = std::move(turned.field);
    } else if (body.kind == IceKind::level) {
      out.field = dem::generate_level_sheet(region, cell, blocked, body.hexagonal);
    } else {
      dem::FloeFieldSpec fs;
      fs.region = region;
      fs.cell = cell;
      fs.concentration = body.concentration;
      fs.d_min = body.floe_min;
      fs.d_max = body.floe_max;
      fs.exponent = body.floe_exponent;
      fs.seed = seed;
      fs.blocked = blocked;
      out.field = dem::generate_broken_field(fs);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError(body.where + ": " + e.what());
  }
  dem::LatticeBodySpec ls;
  ls.radius = R;
  ls.layers = body.layers;
  ls.z_bottom = z_bottom;
  ls.density = scene.materials[std::size_t(body.material)].density;
  ls.material = body.material;
  ls.velocity = body_velocity(scene, body);
  ls.bonded = body.bonded;
  ls.rigid = body.rigid_floes;
  ls.bond_params = bond_params_index;
  ls.first_id = first_id;
  ls.first_floe = first_floe;
  ls.period = period;
  ls.faces = region;
  if (turn) {
    ls.angle = body.lattice_angle * M_PI / 180.0;
    ls.pivot = turned.pivot;
  }
  out.lattice = dem::build_lattice_body(out.field, turn ? turned.lattice_region : region, ls);
  if (body.fit_front) {
    const double drift = body_velocity(scene, body).x();
    if (!obstacles.cylinder)
      throw InputError(body.where + ": front = \"fit\" needs a [structure] cylinder to fit the front to");
    if (drift == 0.0)
      throw InputError(body.where +
                       ": front = \"fit\" needs a drift along x (the body's velocity or "
                       "water.current has no x component)");
    fit_front(out.lattice.spheres, R, obstacles.radius, drift > 0.0 ? 1.0 : -1.0);
  }
  if (body.pusher) {
    // The spheres within one cell of the upstream edge move at the pusher's velocity (docs/design/PHYSICS.md §1.3).
    const dem::Vec3 v = *body.pusher;
    const int axis = std::abs(v.y()) > std::abs(v.x()) ? 1 : 0;
    double front =
        v[axis] >= 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (const dem::SphereInit& s : out.lattice.spheres)
      front = v[axis] >= 0.0 ? std::min(front, s.position[axis]) : std::max(front, s.position[axis]);
    // With sides, also the first and last rows across the push (the sheet's side edges).
    const int across = 1 - axis;
    double side_low = std::numeric_limits<double>::infinity(), side_high = -side_low;
    for (const dem::SphereInit& s : out.lattice.spheres) {
      side_low = std::min(side_low, s.position[across]);
      side_high = std::max(side_high, s.position[across]);
    }
    auto on_side = [&](const dem::SphereInit& s) {
      return body.pusher_sides &&
             (s.position[across] - side_low < 0.5 * cell || side_high - s.position[across] < 0.5 * cell);
    };
    // The first column of cells: within half a cell of the front, or 3/4 of a cell on a hexagonal
    // sheet (whose rows are staggered by half a cell along x).
    const double reach = (body.hexagonal ? 0.75 : 0.5) * cell;
    for (dem::SphereInit& s : out.lattice.spheres) {
      if (std::abs(s.position[axis] - front) < reach || on_side(s)) {
        s.fixed = true;
        s.rigid = false;  // it pushes its rigid floe by contact
        s.velocity = v;
      }
    }
    if (body.rigid_floes) {  // the requests that only cover faces within a rigid floe stay
      std::vector<char> rigid_id;
      for (const dem::SphereInit& s : out.lattice.spheres) {
        const std::size_t k = std::size_t(s.id - first_id);
        if (rigid_id.size() <= k) rigid_id.resize(k + 1, 0);
        rigid_id[k] = s.rigid ? 1 : 0;
      }
      auto rigid = [&](dem::ParticleId id) { return rigid_id[std::size_t(id - first_id)] != 0; };
      std::vector<dem::BondRequest> kept;
      for (const dem::BondRequest& b : out.lattice.bonds)
        if (rigid(b.a) && rigid(b.b)) kept.push_back(b);
      out.lattice.bonds.swap(kept);
    }
  }
  return out;
}

}  // namespace brash::app
