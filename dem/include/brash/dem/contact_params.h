#pragma once
// Per material pair contact parameters: effective moduli, friction, restitution and the damping
// ratio that realizes it (docs/design/PHYSICS.md §1.1). Unlike materials take the geometric means of μ and e
// unless a [[contact.pair]] override names the pair.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "brash/dem/cell_shape.h"
#include "brash/dem/contact_law.h"
#include "brash/dem/material.h"
#include "brash/dem/particles.h"

namespace brash::dem {

struct PairOverride {
  int material_a = -1;
  int material_b = -1;
  std::optional<double> friction;
  std::optional<double> restitution;
};

struct PairParams {
  double e_star = 0.0;       // effective Young's modulus E*
  double g_star = 0.0;       // effective shear modulus G*
  double friction = 0.0;     // μ
  double restitution = 1.0;  // e
  double gamma = 0.0;        // damping ratio realizing e with clipping
  double rolling_friction = 0.0;
  double rolling_damping = 0.0;
  bool cell_rolling = false;              // ContactSettings::cell_rolling
  double tangential_damping_scale = 0.0;  // √(k_t/S_n): hertz √(4G*/E*), linear √κ
  // p_c, Pa: local crushing (contact_kernel.h), the smaller of the two materials'; ∞ = elastic
  double crush_pressure = std::numeric_limits<double>::infinity();
  bool crush_face = true;  // the cap's area: the cell's face (true) or the contact's πR*δ
  // The rate law of the crushing material (Material; read by structure contacts only)
  double ductile_pressure = std::numeric_limits<double>::infinity();
  double creep_speed = 0.0;
  double creep_exponent = 3.0;
  bool valid = false;  // false for two rigid materials (no finite stiffness)
  bool crushing() const { return crush_pressure < std::numeric_limits<double>::infinity(); }
};

// A lattice cell's rolling lever ℓ_r (ContactBody::rolling_lever; docs/physics-choices.md "Rolling
// resistance of lattice cells"): with `cells` (two free lattice cells, or one against a wall or the
// structure) and cell rolling on, the smaller cell's half-width R_cell: a cell stands for a cube (or
// hexagonal prism) of ice, which tips only once the contact's resultant reaches the edge of its
// face, M = F_n·R. Otherwise 0: the pair's μ_r·R* (none with μ_r = 0).
inline double cell_rolling_lever(const PairParams& p, bool cells, double r_cell) {
  return p.cell_rolling && cells ? r_cell : 0.0;
}
// A free lattice cell: a cell of a sheet or of a floe that is not one rigid body.
inline bool free_cell(const ParticleStore& P, std::size_t i) { return P.lattice[i] != 0 && !P.rigid[i]; }
// The lever of particles i and j in contact, and of particle i against a wall or the structure.
inline double cell_rolling_lever(const PairParams& p, const ParticleStore& P, std::size_t i, std::size_t j) {
  return cell_rolling_lever(p, free_cell(P, i) && free_cell(P, j), std::min(P.radius[i], P.radius[j]));
}
inline double cell_rolling_lever(const PairParams& p, const ParticleStore& P, std::size_t i) {
  return cell_rolling_lever(p, free_cell(P, i), P.radius[i]);
}
// The crushing cap's face of particles i and j in contact, or of i against a wall or the structure
// (j < 0): the smaller cell's base area (cell_shape.h).
inline double crushing_face(const ParticleStore& P, std::size_t i, std::ptrdiff_t j = -1) {
  const double a = cell_base_area(P.lattice[i], P.radius[i]);
  return j < 0 ? a : std::min(a, cell_base_area(P.lattice[std::size_t(j)], P.radius[std::size_t(j)]));
}
inline bool has_rolling(const PairParams& p, double cell_lever) {
  return cell_lever > 0.0 || p.rolling_friction > 0.0;
}
// Model C's lever as the product μ·ρ: (μ_r, R*) of the pair, or (1, ℓ_r) with a cell's lever, and
// the spring's coefficient c, k_r = c·k_n·μ²·ρ²: model C's 2.25 for spheres (Ai et al. 2011), and
// 1/3 for a cell's face, the rotational stiffness of a face of width 2ℓ_r carrying the normal
// stiffness uniformly, k_n·(2ℓ_r)²/12 (Jiang, Yu & Harris 2005, Comput. Geotech. 32:340–357;
// docs/physics-choices.md "Rolling resistance of lattice cells"). The limit is μ·ρ·F_n.
struct RollingLever {
  double mu = 0.0, radius = 0.0;
  double coefficient = 2.25;
  double stiffness(double normal_stiffness) const {
    return coefficient * normal_stiffness * mu * mu * radius * radius;
  }
  double limit(double normal_force) const { return mu * radius * normal_force; }
};
inline constexpr double kFaceRollingCoefficient = 1.0 / 3.0;
inline RollingLever rolling_lever(const PairParams& p, double r_star, double cell_lever) {
  return cell_lever > 0.0 ? RollingLever{1.0, cell_lever, kFaceRollingCoefficient}
                          : RollingLever{p.rolling_friction, r_star};
}

class PairTable {
 public:
  PairTable() = default;
  PairTable(const std::vector<Material>& materials, const ContactSettings& settings,
            const std::vector<PairOverride>& overrides);

  const PairParams& operator()(int a, int b) const { return table_[a * n_ + b]; }
  int n_materials() const { return n_; }

 private:
  int n_ = 0;
  std::vector<PairParams> table_;
};

}  // namespace brash::dem
