// Batched bond updates (see bond_batch.h). batch_bond_updates is compiled for AVX-512, AVX2 and the
// baseline instruction set and chosen at load time; with fused multiply-add contraction off every
// version gives update_bond's bits (each expression below is bond.cpp's, in its order).
#include "brash/dem/bond_batch.h"

#include <algorithm>
#include <cmath>

#include "bond_frame.h"
#include "simd_clones.h"

namespace brash::dem {
namespace {

using bond_frame::carry;
using bond_frame::relative;
using kernel::cross;
using kernel::dot;
using kernel::V3;

// Component arrays of the particles (three doubles per particle), read by index.
struct Arrays {
  const double *x, *v, *w, *v_damp, *w_damp;
  const double* shift;  // by bond tag, or nullptr (BondParticles::shift)
};
[[gnu::always_inline]] inline V3 load3(const double* a, int i) {
  return V3{a[3 * i], a[3 * i + 1], a[3 * i + 2]};
}

template <bool Periodic>
[[gnu::always_inline]] inline void update_one(BondBatch& B, const Arrays& P, int c, double dt) {
  const int ia = B.ia[c], ib = B.ib[c];
  const V3 xa = load3(P.x, ia);
  V3 xb = load3(P.x, ib);
  if constexpr (Periodic) xb = xb + load3(P.shift, B.tag[c]);
  const V3 d = xb - xa;
  const double length = std::sqrt(dot(d, d));
  const V3 n{d.x / length, d.y / length, d.z / length};
  const V3 lever = 0.5 * d;
  const V3 va = load3(P.v, ia), wa = load3(P.w, ia), vb = load3(P.v, ib), wb = load3(P.w, ib);

  // 1. The frame carry.
  const double phi = 0.5 * dot(wa + wb, n) * dt;
  const V3 old{B.nx[c], B.ny[c], B.nz[c]};
  const V3 axis = cross(old, n);
  const double c_turn = dot(old, n);
  const bool flip = bond_frame::half_turn(c_turn), spin = phi != 0.0;
  const bool trig = !bond_frame::spin_series_holds(phi);  // cos and sin needed: update_bond does it
  const double c_spin = bond_frame::cos_series(phi), s_spin = bond_frame::sin_series(phi);
  V3 sf = carry(V3{B.sx[c], B.sy[c], B.sz[c]}, axis, n, c_turn, c_spin, s_spin, flip, spin);
  V3 bm = carry(V3{B.bx[c], B.by[c], B.bz[c]}, axis, n, c_turn, c_spin, s_spin, flip, spin);
  sf = sf - dot(sf, n) * n;
  bm = bm - dot(bm, n) * n;

  // 2. Increments.
  V3 v_rel, w_rel;
  relative(va, wa, vb, wb, lever, v_rel, w_rel);
  const V3 v_t = v_rel - dot(v_rel, n) * n;
  const double w_n = dot(w_rel, n);
  const V3 w_t = w_rel - w_n * n;
  sf = sf + (B.k_s[c] * dt) * v_t;
  bm = bm + (B.k_b[c] * dt) * w_t;
  const double twist = B.twist[c] + B.k_t[c] * dt * w_n;
  const double nf = B.k_n[c] * (length - B.length0[c]);
  const double rate_old = B.strain_rate[c];
  const double rate_new = rate_old + B.rate_weight[c] * (dot(v_rel, n) / B.length0[c] - rate_old);
  const double rate = B.rate_on[c] ? rate_new : rate_old;

  // 3. Whether it may fail (update_bond's tests at the smallest rate factor).
  const double sigma_n = nf / B.area[c];
  const double beta = B.moment_factor[c];
  const double bending = beta * (std::sqrt(dot(bm, bm)) * B.radius[c] / B.inertia[c]);
  const double tau = std::sqrt(dot(sf, sf)) / B.area[c] + beta * std::abs(twist) * B.radius[c] / B.polar[c];
  const double sigma_c = -sigma_n + bending;
  const bool may_fail = (sigma_n + bending >= B.tensile[c]) |
                        (tau >= std::max(0.0, B.cohesion_lo[c] - sigma_n * B.tan_friction[c])) |
                        (sigma_c >= B.compressive_lo[c]);

  // 4. Dashpots and the forces.
  V3 v_d, w_d;
  relative(load3(P.v_damp, ia), load3(P.w_damp, ia), load3(P.v_damp, ib), load3(P.w_damp, ib), lever, v_d,
           w_d);
  const double cn = B.c_n[c], cs = B.c_s[c], cb = B.c_b[c], ct = B.c_t[c];
  const double vn = dot(v_d, n);
  const V3 vt = v_d - vn * n;
  const double wn = dot(w_d, n);
  const V3 wt = w_d - wn * n;
  const V3 f_damp = (cn * vn) * n + cs * vt;
  const V3 m_damp = cb * wt + (ct * wn) * n;
  const double diss = dt * (cn * vn * vn + cs * dot(vt, vt) + cb * dot(wt, wt) + ct * wn * wn);
  const V3 force_a = (nf * n + sf) + f_damp;
  const V3 moment_a = (bm + twist * n) + m_damp;
  const V3 lt = cross(lever, force_a);
  const V3 torque_a = lt + moment_a, torque_b = lt - moment_a;

  B.nx[c] = n.x, B.ny[c] = n.y, B.nz[c] = n.z;
  B.sx[c] = sf.x, B.sy[c] = sf.y, B.sz[c] = sf.z;
  B.bx[c] = bm.x, B.by[c] = bm.y, B.bz[c] = bm.z;
  B.twist[c] = twist;
  B.strain_rate[c] = rate;
  B.normal_force[c] = nf;
  B.fx[c] = force_a.x, B.fy[c] = force_a.y, B.fz[c] = force_a.z;
  B.tax[c] = torque_a.x, B.tay[c] = torque_a.y, B.taz[c] = torque_a.z;
  B.tbx[c] = torque_b.x, B.tby[c] = torque_b.y, B.tbz[c] = torque_b.z;
  B.dissipated[c] = diss;
  B.scalar[c] = int(trig | may_fail);
}

}  // namespace

BRASH_SIMD_CLONES void batch_bond_updates(BondBatch& B, const BondParticles& particles, double dt) {
  if (B.size == 0) return;
  const Arrays P{particles.x->data(),      particles.v->data(),
                 particles.w->data(),      particles.v_damp->data(),
                 particles.w_damp->data(), particles.shift ? particles.shift->data() : nullptr};
  const int n = B.size;
  if (P.shift) {
#pragma omp simd
    for (int c = 0; c < n; ++c) update_one<true>(B, P, c, dt);
  } else {
#pragma omp simd
    for (int c = 0; c < n; ++c) update_one<false>(B, P, c, dt);
  }
}

}  // namespace brash::dem
