#pragma once
// The frame carry and the relative motion of a parallel bond, shared by update_bond (bond.cpp) and
// the batched updates (bond_batch.cpp), so both give the same bits. Branch-free: the batch runs
// them in SIMD lanes.
#include "brash/dem/contact_kernel.h"

namespace brash::dem::bond_frame {

using kernel::cross;
using kernel::dot;
using kernel::V3;

// Carries a tangent-plane vector v of a bond from its old normal onto the new normal n: the
// smallest rotation taking the one onto the other (Rodrigues' formula with (1 − cos θ)/sin²θ =
// 1/(1 + cos θ), exact and stable unless n = −old; axis = old × n, c_turn = old·n; a half turn when
// flip), then a spin about n by the angle whose cosine and sine are c_spin and s_spin (when spin).
[[gnu::always_inline]] inline V3 carry(const V3& v, const V3& axis, const V3& n, double c_turn, double c_spin,
                                       double s_spin, bool flip, bool spin) {
  const double s = dot(axis, v) / (1.0 + c_turn);
  const V3 turned = (c_turn * v + cross(axis, v)) + s * axis;
  const V3 t{flip ? -v.x : turned.x, flip ? -v.y : turned.y, flip ? -v.z : turned.z};
  const V3 spun = c_spin * t + s_spin * cross(n, t);
  return V3{spin ? spun.x : t.x, spin ? spun.y : t.y, spin ? spun.z : t.z};
}

// Below |φ| = 1e-3 the series to φ⁴ equal cos φ and sin φ to round-off (next terms < 1e-18).
[[gnu::always_inline]] inline bool spin_series_holds(double phi) { return phi * phi < 1e-6; }
[[gnu::always_inline]] inline double cos_series(double phi) {
  const double p2 = phi * phi;
  return 1.0 - 0.5 * p2 * (1.0 - p2 / 12.0);
}
[[gnu::always_inline]] inline double sin_series(double phi) {
  const double p2 = phi * phi;
  return phi * (1.0 - p2 / 6.0 * (1.0 - p2 / 20.0));
}

// Whether the turn from old to n is a half turn (old = −n to round-off).
[[gnu::always_inline]] inline bool half_turn(double c_turn) { return c_turn <= -1.0 + 1e-12; }

// Relative velocity at the bond centre (lever = centre − x_a = x_b − centre) and relative angular
// velocity of b against a.
[[gnu::always_inline]] inline void relative(const V3& va, const V3& wa, const V3& vb, const V3& wb,
                                            const V3& lever, V3& v_rel, V3& w_rel) {
  v_rel = (vb - cross(wb, lever)) - (va + cross(wa, lever));
  w_rel = wb - wa;
}

}  // namespace brash::dem::bond_frame
