// Water on particles (see water.h; docs/design/PHYSICS.md §1.3).
#include "brash/dem/water.h"

#include <algorithm>
#include <cmath>

namespace brash::dem {

double submerged_volume(std::uint8_t cell, double radius, double h) {
  if (cell != kSphereCell) return cell_base_area(cell, radius) * h;  // A_c·2R · h/(2R)
  return M_PI * h * h * (3.0 * radius - h) / 3.0;
}

double segment_area(double radius, double h) {
  if (h <= 0.0) return 0.0;
  if (h >= 2.0 * radius) return M_PI * radius * radius;
  const double c = radius - h;
  return radius * radius * std::acos(c / radius) - c * std::sqrt(std::max(0.0, 2.0 * radius * h - h * h));
}

double buoyancy_potential(const WaterSettings& w, std::uint8_t cell, double radius, double z) {
  if (!w.enabled) return 0.0;
  const double h = w.level - z + radius;  // unclamped depth of the particle's bottom
  if (h <= 0.0) return 0.0;
  const double R = radius, hc = std::min(h, 2.0 * R);
  // Φ(h) = ∫₀^h V_sub(s) ds, linear beyond full submersion.
  double phi;
  if (cell != kSphereCell) {
    const double A = cell_base_area(cell, R);
    phi = 0.5 * A * hc * hc;
    if (h > hc) phi += A * 2.0 * R * (h - hc);
  } else {
    phi = M_PI * (R * hc * hc * hc / 3.0 - hc * hc * hc * hc / 12.0);
    if (h > hc) phi += 4.0 / 3.0 * M_PI * R * R * R * (h - hc);
  }
  return w.density * w.gravity * phi;
}

namespace {
// The drag on one face of a cell with outward normal nf (world frame): form drag where the relative
// flow approaches it (w·n_f < 0) on its wetted area, plus skin drag on an exposed bottom face (ours;
// docs/physics-choices.md). A top face is wet only when the cell is under water, a bottom face as soon
// as it touches the water, a side face over the submerged depth (`side_wet`).
// Adds to `drag` in that order.
void add_face_drag(const WaterSettings& w, const Vec3& rel, const Vec3& nf, double base, double side_wet,
                   bool submerged, Vec3& drag) {
  const double rho = w.density;
  double area;
  if (nf.z() > 0.5) {
    area = submerged ? base : 0.0;
  } else if (nf.z() < -0.5) {
    area = base;
    const Vec3 tangential = rel - rel.dot(nf) * nf;
    drag += (0.5 * rho * w.skin_drag * base * tangential.norm()) * tangential;
  } else {
    area = side_wet;
  }
  const double wn = rel.dot(nf);
  if (wn < 0.0 && area > 0.0) drag += (0.5 * rho * w.form_drag * area * wn * wn) * (-nf);
}
}  // namespace

WaterLoad water_load(const WaterSettings& w, std::uint8_t cell, double radius, const Vec3& x, const Vec3& v,
                     const Vec3& omega, const Quat& q, std::uint8_t bonded_faces) {
  WaterLoad load;
  if (!w.enabled) return load;
  const double R = radius;
  const double h = submerged_depth(w, x.z(), R);
  if (h <= 0.0) return load;
  const double rho = w.density;
  const double volume = cell != kSphereCell ? cell_volume(cell, R) : 4.0 / 3.0 * M_PI * R * R * R;
  load.submerged_volume = submerged_volume(cell, R, h);
  load.added_mass = w.added_mass * rho * load.submerged_volume;
  const Vec3 rel = w.current - v;  // w = u − v
  Vec3 drag = Vec3::Zero();
  if (cell == kSphereCell) {
    drag = (0.5 * rho * w.drag * segment_area(R, h) * rel.norm()) * rel;
  } else {
    // Form and skin drag on each exposed face of the cell (a cube or a hexagonal prism). Each
    // opposite pair's normal is rotated once: −(q·n) is exactly q·(−n), since negation commutes with
    // every rounding.
    const double base = cell_base_area(cell, R), side = cell_side_area(cell, R) * (h / (2.0 * R));
    for (int p = 0; p < face_pair_count(cell); ++p) {
      const int f = pair_face(cell, p), g = opposite_face(cell, f);
      const bool open_f = !(bonded_faces & (1u << f)), open_g = !(bonded_faces & (1u << g));
      if (!open_f && !open_g) continue;
      const Vec3 n = q * face_normal(cell, f);
      if (open_f) add_face_drag(w, rel, n, base, side, h >= 2.0 * R, drag);
      if (open_g) add_face_drag(w, rel, Vec3(-n), base, side, h >= 2.0 * R, drag);
    }
  }
  load.drag = drag;
  load.force = drag + Vec3(0.0, 0.0, rho * w.gravity * load.submerged_volume);
  if (w.rotational_drag > 0.0) {
    load.torque =
        (-w.rotational_drag * rho * (R * R * R * R * R) * (load.submerged_volume / volume) * omega.norm()) *
        omega;
  }
  return load;
}

}  // namespace brash::dem
