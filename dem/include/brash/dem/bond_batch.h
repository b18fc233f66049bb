#pragma once
// Many bond updates at once: update_bond's inputs gathered into one array per component
// (structure of arrays), so that the loop over the bonds runs in SIMD lanes, as ContactBatch does
// for contacts. The numbers are update_bond's (the same operations in the same order; no fused
// multiply-add) for every bond the batch completes.
//
// The batch does the common case only, without branches: a bond that does not break and whose
// spin over the step is below the series limit of the frame carry. A bond that may fail (its
// stresses reach a strength at the smallest rate factor) or spins faster is flagged `scalar`, its
// stored state left untouched; the caller then runs update_bond for it. A caller pushes bonds
// with increment dt > 0 (update_bond's start-up call, dt = 0, is done one by one), calls
// batch_bond_updates, then, in the order it pushed them, either store(c, bond) and the results,
// or update_bond.
#include "brash/dem/bond.h"
#include "brash/dem/types.h"

namespace brash::dem {

struct BondBatch {
  static constexpr int kCapacity = 64;  // about 36 kB
  int size = 0;
  bool full() const { return size == kCapacity; }

  int tag[kCapacity];
  // Kinematics: d = x_b − x_a; velocities over the step and at the force time.
  alignas(64) double dx[kCapacity], dy[kCapacity], dz[kCapacity];
  alignas(64) double vax[kCapacity], vay[kCapacity], vaz[kCapacity], wax[kCapacity], way[kCapacity], waz[kCapacity];
  alignas(64) double vbx[kCapacity], vby[kCapacity], vbz[kCapacity], wbx[kCapacity], wby[kCapacity], wbz[kCapacity];
  alignas(64) double pax[kCapacity], pay[kCapacity], paz[kCapacity], qax[kCapacity], qay[kCapacity], qaz[kCapacity];
  alignas(64) double pbx[kCapacity], pby[kCapacity], pbz[kCapacity], qbx[kCapacity], qby[kCapacity], qbz[kCapacity];
  // Bond state, read and replaced by its update: normal, shear force, bending and twisting moment,
  // filtered strain rate; and the elastic normal force it forms.
  alignas(64) double nx[kCapacity], ny[kCapacity], nz[kCapacity];
  alignas(64) double sx[kCapacity], sy[kCapacity], sz[kCapacity], bx[kCapacity], by[kCapacity], bz[kCapacity];
  alignas(64) double twist[kCapacity], strain_rate[kCapacity], normal_force[kCapacity];
  // Constants of the bond: geometry, stiffnesses, dashpots, and of its parameter set: the tensile
  // strength, the cohesion and compressive strength at the smallest rate factor, tan φ, and the
  // strain-rate filter's weight min(1, dt/τ) (rate_on = 0: no rate dependence).
  alignas(64) double length0[kCapacity], area[kCapacity], radius[kCapacity], inertia[kCapacity], polar[kCapacity];
  alignas(64) double k_n[kCapacity], k_s[kCapacity], k_b[kCapacity], k_t[kCapacity];
  alignas(64) double c_n[kCapacity], c_s[kCapacity], c_b[kCapacity], c_t[kCapacity];
  alignas(64) double tensile[kCapacity], cohesion_lo[kCapacity], compressive_lo[kCapacity], tan_friction[kCapacity];
  alignas(64) double rate_weight[kCapacity];
  alignas(64) int rate_on[kCapacity];
  // Results: force on a, torques on a and b, energy dissipated over the step; scalar = 1 where
  // update_bond must do the bond instead.
  alignas(64) double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  alignas(64) double tax[kCapacity], tay[kCapacity], taz[kCapacity], tbx[kCapacity], tby[kCapacity], tbz[kCapacity];
  alignas(64) double dissipated[kCapacity];
  alignas(64) int scalar[kCapacity];

  // Bond `bond` (intact) with tag t, over a step of dt > 0.
  void push(int t, const Bond& bond, const BondParams& p, const BondConstants& k, const BondDampers& d,
            const BondKinematics& kin, double dt);
  // Writes contact c's updated state into `bond` (only where scalar[c] == 0).
  void store(int c, Bond& bond) const;
  // Contact c's result (only where scalar[c] == 0).
  BondResult result(int c) const;
};

// The update of every bond of the batch (see above).
void batch_bond_updates(BondBatch& b, double dt);

}  // namespace brash::dem
