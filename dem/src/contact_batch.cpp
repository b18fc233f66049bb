// Batched contact kernel (see contact_batch.h). Each entry point is compiled for AVX-512, AVX2 and
// the baseline instruction set and chosen at load time (GCC/Clang target_clones); with fused
// multiply-add contraction off (CMakeLists.txt) every version gives the same bits.
#include "brash/dem/contact_batch.h"

#include <cmath>
#include <limits>

#include "simd_clones.h"

namespace brash::dem {
namespace {

template <class Law, bool kCrush>
[[gnu::always_inline]] inline void forces(const Law& law_in, ContactBatch& B, double dt) {
  using kernel::V3;
  const Law law = law_in;
  const int n = B.size;
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    CoreContact in{V3{B.nx[c], B.ny[c], B.nz[c]},
                   B.overlap[c],
                   B.lever_i[c],
                   B.lever_j[c],
                   B.m_star[c],
                   B.r_star[c],
                   V3{B.vix[c], B.viy[c], B.viz[c]},
                   V3{B.wix[c], B.wiy[c], B.wiz[c]},
                   V3{B.vjx[c], B.vjy[c], B.vjz[c]},
                   V3{B.wjx[c], B.wjy[c], B.wjz[c]},
                   B.e_star[c],
                   B.g_star[c],
                   B.gamma[c],
                   B.friction[c],
                   B.tds[c],
                   B.crush[c],
                   B.crush_area[c],
                   std::numeric_limits<double>::infinity()};
    in.kick = V3{B.kx[c], B.ky[c], B.kz[c]};
    V3 xi{B.xix[c], B.xiy[c], B.xiz[c]};
    double plastic = B.plastic[c];
    const CoreResult r = contact_core<Law, kCrush>(law, in, dt, xi, plastic);
    if constexpr (kCrush) {
      B.plastic[c] = plastic;
      B.crushed[c] = r.crushed;
    }
    B.xix[c] = xi.x, B.xiy[c] = xi.y, B.xiz[c] = xi.z;
    B.fx[c] = r.force_i.x, B.fy[c] = r.force_i.y, B.fz[c] = r.force_i.z;
    B.tix[c] = r.torque_i.x, B.tiy[c] = r.torque_i.y, B.tiz[c] = r.torque_i.z;
    B.tjx[c] = r.torque_j.x, B.tjy[c] = r.torque_j.y, B.tjz[c] = r.torque_j.z;
    B.fn[c] = r.normal_force;
    B.sn[c] = r.normal_stiffness;
    B.dissipated[c] = r.dissipated;
  }
}

}  // namespace

BRASH_SIMD_CLONES void pair_geometry(ContactBatch& B) {
  const int n = B.size;
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const double dx = B.nx[c], dy = B.ny[c], dz = B.nz[c];
    const double r_i = B.lever_i[c], r_j = B.lever_j[c];
    const double r_sum = r_i + r_j;
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / dist;
    B.nx[c] = dx * inv, B.ny[c] = dy * inv, B.nz[c] = dz * inv;
    const double overlap = r_sum - dist;
    B.overlap[c] = overlap;
    B.lever_i[c] = r_i - 0.5 * overlap;
    B.lever_j[c] = r_j - 0.5 * overlap;
    const double inv_sum = B.m_star[c] + B.r_star[c];
    B.m_star[c] = 1.0 / inv_sum;
    B.r_star[c] = r_i * r_j / r_sum;
  }
}

#define BRASH_LAW_BATCH_DEFINITION(Type, kind)                                               \
  BRASH_SIMD_CLONES void batch_contact_forces(const Type& law, ContactBatch& b, double dt) { \
    if (b.crushing)                                                                          \
      forces<Type, true>(law, b, dt);                                                        \
    else                                                                                     \
      forces<Type, false>(law, b, dt);                                                       \
  }
BRASH_CONTACT_LAWS(BRASH_LAW_BATCH_DEFINITION, )
#undef BRASH_LAW_BATCH_DEFINITION

}  // namespace brash::dem
