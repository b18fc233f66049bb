#pragma once
// Per material pair contact parameters: effective moduli, friction, restitution and the damping
// ratio that realizes it (docs/design/PHYSICS.md §1.1). Unlike materials take the geometric means of μ and e
// unless a [[contact.pair]] override names the pair.
#include <limits>
#include <optional>
#include <vector>

#include "brash/dem/contact_law.h"
#include "brash/dem/material.h"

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
inline bool has_rolling(const PairParams& p, double cell_lever) {
  return cell_lever > 0.0 || p.rolling_friction > 0.0;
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
