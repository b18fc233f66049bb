#pragma once
// Many bond updates at once: the bonds' state and constants gathered into one array per component
// (structure of arrays), the particles' kinematics read by index, so that the loop over the bonds
// runs in SIMD lanes, as ContactBatch does for contacts. The numbers are update_bond's (the same operations in the same order; no fused
// multiply-add) for every bond the batch completes.
//
// The batch does the common case only, without branches: a bond that does not break and whose
// spin over the step is below the series limit of the frame carry. A bond that may fail (its
// stresses reach a strength at the smallest rate factor) or spins faster is flagged `scalar`, its
// stored state left untouched; the caller then runs update_bond for it. A caller pushes bonds
// with increment dt > 0 (update_bond's start-up call, dt = 0, is done one by one), calls
// batch_bond_updates, then, in the order it pushed them, either store(c, bond) and the results,
// or update_bond.
#include <algorithm>

#include "brash/dem/bond.h"
#include "brash/dem/types.h"

namespace brash::dem {

struct BondBatch {
  static constexpr int kCapacity = 64;  // about 22 kB
  int size = 0;
  bool full() const { return size == kCapacity; }

  int tag[kCapacity];
  // The particles' indices (their kinematics are read in the loop: BondParticles).
  alignas(64) int ia[kCapacity], ib[kCapacity];
  // Bond state, read and replaced by its update: normal, shear force, bending and twisting moment,
  // filtered strain rate; and the elastic normal force it forms.
  alignas(64) double nx[kCapacity], ny[kCapacity], nz[kCapacity];
  alignas(64) double sx[kCapacity], sy[kCapacity], sz[kCapacity], bx[kCapacity], by[kCapacity], bz[kCapacity];
  alignas(64) double twist[kCapacity], strain_rate[kCapacity], normal_force[kCapacity];
  // Constants of the bond: geometry, stiffnesses, dashpots, and of its parameter set: the tensile
  // strength, the cohesion and compressive strength at the smallest rate factor, tan φ, the moment
  // factor β, and the strain-rate filter's weight min(1, dt/τ) (rate_on = 0: no rate dependence).
  alignas(64) double length0[kCapacity], area[kCapacity], radius[kCapacity], inertia[kCapacity],
      polar[kCapacity];
  alignas(64) double k_n[kCapacity], k_s[kCapacity], k_b[kCapacity], k_t[kCapacity];
  alignas(64) double c_n[kCapacity], c_s[kCapacity], c_b[kCapacity], c_t[kCapacity];
  alignas(64) double tensile[kCapacity], cohesion_lo[kCapacity], compressive_lo[kCapacity],
      tan_friction[kCapacity], moment_factor[kCapacity];
  alignas(64) double rate_weight[kCapacity];
  alignas(64) int rate_on[kCapacity];
  // Results: force on a, torques on a and b, energy dissipated over the step; scalar = 1 where
  // update_bond must do the bond instead.
  alignas(64) double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  alignas(64) double tax[kCapacity], tay[kCapacity], taz[kCapacity], tbx[kCapacity], tby[kCapacity],
      tbz[kCapacity];
  alignas(64) double dissipated[kCapacity];
  alignas(64) int scalar[kCapacity];

  // Bond `bond` (intact) between particles a and b, with tag t, over a step of dt > 0.
  void push(int t, const Bond& bond, const BondParams& p, const BondConstants& k, const BondDampers& d, int a,
            int b, double dt);
  // Writes bond c's updated state into `bond` (only where scalar[c] == 0).
  void store(int c, Bond& bond) const;
  // Bond c's result (only where scalar[c] == 0).
  BondResult result(int c) const;
};

inline void BondBatch::push(int t, const Bond& bond, const BondParams& p, const BondConstants& k,
                            const BondDampers& d, int a, int b, double dt) {
  const int c = size++;
  tag[c] = t;
  ia[c] = a, ib[c] = b;
  nx[c] = bond.normal.x(), ny[c] = bond.normal.y(), nz[c] = bond.normal.z();
  sx[c] = bond.shear_force.x(), sy[c] = bond.shear_force.y(), sz[c] = bond.shear_force.z();
  bx[c] = bond.bend_moment.x(), by[c] = bond.bend_moment.y(), bz[c] = bond.bend_moment.z();
  twist[c] = bond.twist_moment;
  strain_rate[c] = bond.strain_rate;
  length0[c] = bond.length0, area[c] = bond.area, radius[c] = bond.radius;
  inertia[c] = bond.inertia, polar[c] = bond.polar;
  k_n[c] = bond.k_n, k_s[c] = bond.k_s, k_b[c] = bond.k_b, k_t[c] = bond.k_t;
  c_n[c] = d.c_n, c_s[c] = d.c_s, c_b[c] = d.c_b, c_t[c] = d.c_t;
  tensile[c] = p.tensile_strength;
  cohesion_lo[c] = k.cohesion_lo;
  compressive_lo[c] = k.compressive_lo;
  tan_friction[c] = k.tan_friction;
  moment_factor[c] = p.moment_factor;
  rate_on[c] = p.rate_transition > 0.0;
  rate_weight[c] = rate_on[c] ? std::min(1.0, dt / p.rate_time) : 0.0;
}

inline void BondBatch::store(int c, Bond& bond) const {
  bond.normal = Vec3(nx[c], ny[c], nz[c]);
  bond.shear_force = Vec3(sx[c], sy[c], sz[c]);
  bond.bend_moment = Vec3(bx[c], by[c], bz[c]);
  bond.twist_moment = twist[c];
  bond.strain_rate = strain_rate[c];
  bond.normal_force = normal_force[c];
}

inline BondResult BondBatch::result(int c) const {
  BondResult r;
  r.forces.force_a = Vec3(fx[c], fy[c], fz[c]);
  r.forces.torque_a = Vec3(tax[c], tay[c], taz[c]);
  r.forces.torque_b = Vec3(tbx[c], tby[c], tbz[c]);
  r.dissipated = dissipated[c];
  return r;
}

// The particles' state the bonds read, as arrays indexed by particle: positions, velocities over the
// step (the half-step velocities of velocity Verlet), and velocities at the force time for the
// dashpots (BondKinematics).
// `shift` (by bond tag; nullptr without periodic faces): the box lengths that bring end b to its
// minimum image (BondNetwork::shift).
struct BondParticles {
  const Vec3 *x, *v, *w, *v_damp, *w_damp;
  const Vec3* shift = nullptr;
};

// The update of every bond of the batch (see above).
void batch_bond_updates(BondBatch& b, const BondParticles& particles, double dt);

}  // namespace brash::dem
