#pragma once
// Equivalent nodal loads of one particle–structure contact (docs/design/PHYSICS.md §3). A contact force F at p
// and a contact couple T act on the particle; −F at p and −T act on the structure. With the
// barycentric coordinates L_a of the closest point q and the lever arm e = p − q:
//
//     f_a = −L_a·F        m_a = L_a·(e × (−F) − T)        (a = 1, 2, 3)
//
// so Σ f_a = −F and Σ (x_a × f_a + m_a) = p × (−F) − T exactly (q = Σ L_a x_a).
#include <array>

#include "brash/coupling/sphere_triangle.h"

namespace brash::coupling {

struct NodalLoads {
  std::array<Vec3, 3> force;
  std::array<Vec3, 3> moment;
};

inline NodalLoads equivalent_nodal_loads(const std::array<double, 3>& bary, const Vec3& lever,
                                         const Vec3& force_on_particle, const Vec3& couple_on_particle) {
  NodalLoads out;
  const Vec3 m = lever.cross(-force_on_particle) - couple_on_particle;
  for (int a = 0; a < 3; ++a) {
    out.force[a] = -bary[a] * force_on_particle;
    out.moment[a] = bary[a] * m;
  }
  return out;
}

}  // namespace brash::coupling
