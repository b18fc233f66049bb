// Effective pair parameters (docs/design/PHYSICS.md §1.1): 1/E* = Σ(1−ν²)/E, 1/G* = Σ 2(2−ν)(1+ν)/E.
#include "brash/dem/contact_params.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "brash/dem/contact_law_registry.h"
#include "brash/dem/restitution_map.h"

namespace brash::dem {

PairTable::PairTable(const std::vector<Material>& materials, const ContactSettings& settings,
                     const std::vector<PairOverride>& overrides)
    : n_(static_cast<int>(materials.size())), table_(materials.size() * materials.size()) {
  const ContactLaw law = make_contact_law(settings);
  for (int a = 0; a < n_; ++a) {
    for (int b = 0; b < n_; ++b) {
      const Material& ma = materials[a];
      const Material& mb = materials[b];
      PairParams p;
      const double cn = ma.normal_compliance() + mb.normal_compliance();
      const double cs = ma.shear_compliance() + mb.shear_compliance();
      p.valid = cn > 0.0;
      p.e_star = p.valid ? 1.0 / cn : std::numeric_limits<double>::infinity();
      p.g_star = cs > 0.0 ? 1.0 / cs : std::numeric_limits<double>::infinity();
      p.friction = std::sqrt(ma.friction * mb.friction);
      p.restitution = std::sqrt(ma.restitution * mb.restitution);
      if (a == b) {
        p.friction = ma.friction;
        p.restitution = ma.restitution;
      }
      for (const PairOverride& o : overrides) {
        if ((o.material_a == a && o.material_b == b) || (o.material_a == b && o.material_b == a)) {
          if (o.friction) p.friction = *o.friction;
          if (o.restitution) p.restitution = *o.restitution;
        }
      }
      p.gamma = damping_for_restitution(settings.law, p.restitution);
      p.crush_pressure = std::min(ma.crushing_pressure, mb.crushing_pressure);
      const Material& crusher = ma.crushing_pressure <= mb.crushing_pressure ? ma : mb;
      p.crush_face = crusher.crushing_face;
      if (p.crushing()) {
        p.ductile_pressure = crusher.ductile_pressure;
        p.creep_speed = crusher.transition_speed;
        p.creep_exponent = crusher.creep_exponent;
      }
      p.rolling_friction = settings.rolling_friction;
      p.rolling_damping = settings.rolling_damping;
      p.cell_rolling = settings.cell_rolling;
      p.tangential_damping_scale =
          std::visit([&](const auto& l) { return l.tangential_damping_scale(p.e_star, p.g_star); }, law);
      table_[a * n_ + b] = p;
    }
  }
}

}  // namespace brash::dem
